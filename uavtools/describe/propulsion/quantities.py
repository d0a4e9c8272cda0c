"""What several propulsion kinds share: commands other than a throttle and named quantities given as
expressions (with their loaders), and the named constants of a propulsion model."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Optional

from ..expressions import Expr, ExpressionError, lookups_in, names_in, parse_expression
from ..sections import Section, python_name
from ..values import Parameter

__all__ = ["PropulsionInput", "PropulsionQuantity", "load_quantity", "load_parameters"]


@dataclass(frozen=True)
class PropulsionInput:
    """A command of the propulsion other than a throttle (the Beaver's engine speed ``n`` in rpm,
    manifold pressure ``pz`` in inHg): saturated to its range, in its own unit."""

    name: str
    unit: str
    minimum: float
    maximum: float
    source: str


@dataclass(frozen=True)
class PropulsionQuantity:
    """A named quantity of the propulsion model, an expression of the propulsion inputs, the flight
    variables, the air density ``rho`` (kg/m^3), the parameters and the quantities before it."""

    name: str
    text: str
    expr: Expr
    unit: str
    source: str


def load_quantity(q: Section, name: str, known: set, allowed: str, where: str,
                  unit: Optional[str] = None) -> PropulsionQuantity:
    """A propulsion quantity ``{expression, unit, source}``: the expression parsed, every name in it
    one of ``known`` (``allowed`` says which they may be), no table look-ups (not available
    ``where``), and the unit ``unit`` (any, where None)."""
    text = q.string("expression")
    try:
        expr = parse_expression(text)
    except ExpressionError as exc:
        q.fail("expression", str(exc))
    unknown = sorted(names_in(expr) - known)
    if unknown:
        q.fail("expression", f"unknown name {unknown[0]!r}; allowed: {allowed}")
    if lookups_in(expr):
        q.fail("expression", f"table look-ups are not available {where}")
    if unit is None:
        unit = q.string("unit")
    else:
        q.expect_unit(unit)
    quantity = PropulsionQuantity(name, text, expr, unit, q.source())
    q.finish()
    return quantity


def load_parameters(p_section: Section, reserved: Iterable[str] = (), why: str = "") -> dict:
    """``{NAME = {value, unit, source}}``: named constants of a propulsion model (none of the
    ``reserved`` names, for the reason ``why``)."""
    parameters = {}
    for name in list(p_section.raw):
        if name in reserved:
            p_section.fail(name, why)
        p = p_section.section(name)
        parameters[python_name(p_section, name)] = Parameter(p.number("value"), p.string("unit"), p.source())
        p.finish()
    p_section.finish()
    return parameters

