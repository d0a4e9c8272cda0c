"""Translate regressor expressions into JSBSim function XML (``<sum>``, ``<product>``, ...)."""

from __future__ import annotations

from typing import Callable, Optional

from lxml import etree

from ..describe.expressions import Binary, Call, Expr, Lookup, Name, Number, Unary

__all__ = ["number_text", "function_element", "expression_element", "polynomial_expr"]


def number_text(x: float) -> str:
    """Shortest text that reads back as exactly the same double."""
    x = float(x)
    if x == 0.0:
        return "0"
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def _flatten(op: str, expr: Expr) -> list[Expr]:
    if isinstance(expr, Binary) and expr.op == op:
        return _flatten(op, expr.left) + _flatten(op, expr.right)
    return [expr]


_FUNCTION_TAGS = {"deg": "todegrees", "rad": "toradians"}


def expression_element(expr: Expr, property_of: Callable[[str], str],
                       lookup_of: Optional[Callable[[Lookup], etree._Element]] = None
                       ) -> etree._Element:
    """The JSBSim function element computing ``expr``.

    ``property_of(name)`` maps names to properties; ``lookup_of(lookup)`` builds the element of a
    table look-up (see :mod:`uavtools.generate.tables`).
    """
    if isinstance(expr, Number):
        el = etree.Element("value")
        el.text = number_text(expr.value)
        return el
    if isinstance(expr, Name):
        el = etree.Element("property")
        el.text = property_of(expr.name)
        return el
    if isinstance(expr, Unary):
        return _node("product", [Number(-1.0), expr.operand], property_of, lookup_of)
    if isinstance(expr, Binary):
        if expr.op in "+*":
            return _node("sum" if expr.op == "+" else "product", _flatten(expr.op, expr),
                         property_of, lookup_of)
        tag = {"-": "difference", "/": "quotient", "^": "pow"}[expr.op]
        return _node(tag, [expr.left, expr.right], property_of, lookup_of)
    if isinstance(expr, Lookup):
        if lookup_of is None:
            raise TypeError(f"table look-up {expr.table}.{expr.output}() needs a lookup_of builder")
        return lookup_of(expr)
    if isinstance(expr, Call):
        if expr.function == "sign":  # JSBSim has no sign(); (x > 0) - (x < 0)
            positive, negative = etree.Element("gt"), etree.Element("lt")
            for el in (positive, negative):
                el.append(expression_element(expr.arguments[0], property_of, lookup_of))
                el.append(expression_element(Number(0.0), property_of))
            diff = etree.Element("difference")
            diff.extend([positive, negative])
            return diff
        return _node(_FUNCTION_TAGS.get(expr.function, expr.function), list(expr.arguments),
                     property_of, lookup_of)
    raise TypeError(f"not an expression: {expr!r}")


def _node(tag: str, operands: list[Expr], property_of, lookup_of=None) -> etree._Element:
    el = etree.Element(tag)
    for operand in operands:
        el.append(expression_element(operand, property_of, lookup_of))
    return el


def function_element(tag: str, name: str | None, expr: Expr, property_of,
                     description: str | None = None) -> etree._Element:
    """A ``<function>`` (or other ``tag``) element wrapping ``expr``."""
    el = etree.Element(tag)
    if name:
        el.set("name", name)
    if description:
        d = etree.SubElement(el, "description")
        d.text = description
    el.append(expression_element(expr, property_of))
    return el


def polynomial_expr(coefficients, variable: str) -> Expr:
    """Horner form of a polynomial (coefficients highest power first) in ``variable``."""
    expr: Expr = Number(float(coefficients[0]))
    for c in coefficients[1:]:
        expr = Binary("+", Binary("*", expr, Name(variable)), Number(float(c)))
    return expr

