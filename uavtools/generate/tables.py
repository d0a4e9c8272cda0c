"""Table look-ups of any dimension as JSBSim functions, with linear extrapolation.

JSBSim tables have at most three axes and hold their end values, while a description's tables may have
more axes and are extrapolated linearly (the UMN Simulink ``Interpolation n-D`` behaviour). A look-up
``T.out(x1, ..., xn)`` is therefore written as the exact multilinear sum

    T(x) = sum over i3..in of  w3[i3](x3) * ... * wn[in](xn) * T2[i3..in](x1, x2)

where ``T2[i3..in]`` is a 2-D JSBSim table of the slice ``data[:, :, i3, ..., in, out]`` (1-D for a
one-axis table) and ``wk[i]`` is the interpolation weight of breakpoint ``i`` of axis ``k`` as a 1-D
JSBSim table. Linear extrapolation comes from one extra breakpoint at each end of every axis, at the
axis' ``extend_to``, holding the linearly continued values; inside that range every JSBSim
interpolation is then exactly the multilinear one, beyond it the values are held. Slices that are
identically zero are left out.

Arguments that are not plain variables are computed once into helper properties
(``aero/table-argument/a<k>``), because a JSBSim table looks up properties only.
"""

from __future__ import annotations

import itertools
from typing import Callable

import numpy as np
from lxml import etree

from ..describe.expressions import Expr, Lookup, Name, Number, lookups_in, to_text
from ..describe.model import AeroTable, TableAxis
from ..fdm import properties as P
from .functions import expression_element, number_text
from .xmltree import comment, comment_element, sub

__all__ = ["TableLookups", "extended_breakpoints"]


def extended_breakpoints(axis: TableAxis) -> np.ndarray:
    """The axis' breakpoints with ``extend_to`` added at the ends where it lies outside them."""
    bp = list(axis.breakpoints)
    low, high = axis.extend_to
    return np.array(([low] if low < bp[0] else []) + bp + ([high] if high > bp[-1] else []))


def _weight_matrix(axis: TableAxis, points) -> np.ndarray:
    """W[j, i] = weight of breakpoint i at points[j]."""
    return np.array([axis.weights(x) for x in points])


def _weighted_sum(weights: np.ndarray, values: np.ndarray, axis: int) -> np.ndarray:
    """``sum_i weights[j, i] * values[..., i, ...]`` along ``axis``, as separately rounded products
    added in breakpoint order: the same digits with every numpy and BLAS (``tensordot`` goes
    through BLAS, whose kernels fuse multiply-adds differently from one build to the next, and the
    generated XML must be byte-identical wherever it is built)."""
    moved = np.moveaxis(values, axis, 0)
    total = np.zeros((weights.shape[0],) + moved.shape[1:])
    for i in range(weights.shape[1]):
        w = weights[:, i].reshape((-1,) + (1,) * (moved.ndim - 1))
        total = total + w * moved[i][np.newaxis]
    return np.moveaxis(total, 0, axis)


class TableLookups:
    """Builds the elements of the table look-ups of one aerodynamics section.

    Parameters
    ----------
    tables : mapping
        The description's tables by name.
    property_of : callable
        Maps a name of a regressor to its JSBSim property.
    """

    def __init__(self, tables: dict[str, AeroTable], property_of: Callable[[str], str]):
        self.tables = tables
        self.property_of = property_of
        self._argument_property: dict[Expr, str] = {}
        self._pending: list[tuple[str, Expr]] = []

    # -- helper properties of the arguments -----------------------------------------------------------
    def prepare(self, expr: Expr) -> None:
        """Register the arguments of every look-up in ``expr`` (inner ones first)."""
        for lookup in reversed(lookups_in(expr)):
            head = min(2, len(self.tables[lookup.table].axes))
            for k, argument in enumerate(lookup.arguments):
                if isinstance(argument, Name) or argument in self._argument_property:
                    continue
                if isinstance(argument, Number) and k >= head:
                    continue   # a constant weight, folded in by element()
                name = P.table_argument(len(self._argument_property) + 1)
                self._argument_property[argument] = name
                self._pending.append((name, argument))

    def emit_arguments(self, parent: etree._Element) -> None:
        """Write the helper functions registered since the last call (before their first use)."""
        for name, argument in self._pending:
            f = sub(parent, "function", name=name)
            sub(f, "description", f"table argument {to_text(argument)}")
            f.append(expression_element(argument, self.property_of, self.element))
        self._pending = []

    def _argument(self, argument: Expr) -> str:
        if isinstance(argument, Name):
            return self.property_of(argument.name)
        return self._argument_property[argument]

    # -- the look-up ----------------------------------------------------------------------------
    def element(self, lookup: Lookup) -> etree._Element:
        """The function element of ``lookup`` (its arguments must have been prepared)."""
        table = self.tables[lookup.table]
        k = table.outputs.index(lookup.output)
        data = table.data[..., k]
        axes, arguments = table.axes, lookup.arguments
        head = min(2, len(axes))
        terms = []
        for index in itertools.product(*(range(len(a.breakpoints)) for a in axes[head:])):
            values = data[(slice(None),) * head + index]
            if not np.any(values):
                continue
            factors = []
            constant = 1.0
            for axis, argument, i in zip(axes[head:], arguments[head:], index):
                if isinstance(argument, Number):
                    constant *= float(axis.weights(argument.value)[i])
                else:
                    factors.append(self._weight_table(axis, i, self._argument(argument)))
            if constant == 0.0:
                continue
            grid = self._grid_table(axes[:head], arguments[:head], values)
            if not factors and constant == 1.0:
                terms.append(grid)
                continue
            product = etree.Element("product")
            if constant != 1.0:
                sub(product, "value", constant)
            product.extend(factors)
            product.append(grid)
            terms.append(product)
        note = f"{table.name}.{lookup.output}: {table.source}"
        if not terms:
            el = etree.Element("value")
            el.text = "0"
            return el
        if len(terms) == 1:
            el = terms[0]
            el.insert(0, comment_element(note))
            return el
        total = etree.Element("sum")
        comment(total, note)
        total.extend(terms)
        return total

    def _grid_table(self, axes, arguments, values: np.ndarray) -> etree._Element:
        points = [extended_breakpoints(a) for a in axes]
        extended = values
        for n, (axis, x) in enumerate(zip(axes, points)):
            extended = _weighted_sum(_weight_matrix(axis, x), extended, n)
        table = etree.Element("table")
        if len(axes) == 1:
            sub(table, "independentVar", self._argument(arguments[0]))
            data = sub(table, "tableData")
            data.text = "\n" + "".join(f"{number_text(a):>24} {number_text(b)}\n"
                                       for a, b in zip(points[0], extended))
            return table
        sub(table, "independentVar", self._argument(arguments[0]), lookup="row")
        sub(table, "independentVar", self._argument(arguments[1]), lookup="column")
        data = sub(table, "tableData")
        lines = [" " * 24 + "".join(f" {number_text(c):>24}" for c in points[1])]
        for r, row in zip(points[0], extended):
            lines.append(f"{number_text(r):>24}" + "".join(f" {number_text(v):>24}" for v in row))
        data.text = "\n" + "\n".join(lines) + "\n"
        return table

    def _weight_table(self, axis: TableAxis, i: int, argument_property: str) -> etree._Element:
        bp = axis.breakpoints
        n = len(bp)
        points = [bp[j] for j in range(max(i - 1, 0), min(i + 2, n))]
        if i <= 1 and axis.extend_to[0] < bp[0]:
            points.insert(0, axis.extend_to[0])
        if i >= n - 2 and axis.extend_to[1] > bp[-1]:
            points.append(axis.extend_to[1])
        points = sorted(set(points))
        table = etree.Element("table")
        sub(table, "independentVar", argument_property)
        data = sub(table, "tableData")
        data.text = "\n" + "".join(f"{number_text(x):>24} {number_text(axis.weights(x)[i])}\n"
                                   for x in points)
        return table
