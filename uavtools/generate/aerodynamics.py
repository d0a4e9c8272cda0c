"""The ``<aerodynamics>`` element: the description's terms as JSBSim functions.

Each coefficient (and auxiliary quantity) is a ``<function>`` summing value x regressor, the
regressors translated by :mod:`uavtools.generate.functions` and the table look-ups by
:mod:`uavtools.generate.tables`; constants and non-runtime parameters are folded in. The rates the
regressors see are the air-relative body rates plus the turbulence rates the Python layer writes.
Forces act on JSBSim's LIFT/DRAG/SIDE (``force_axes = "wind"``) or X/Y/Z (``"body"``) axes, moments
about the aero reference point in body axes.
"""

from __future__ import annotations

import math

from lxml import etree

from ..describe.expressions import Binary, Number, names_in, substitute
from ..describe.model import AircraftDescription
from ..fdm import properties as P
from ..fdm.units import M_PER_FT
from .functions import expression_element, number_text
from .propulsion import propulsion_part
from .tables import TableLookups
from .xmltree import comment, sub

__all__ = ["aerodynamics_element"]

_AXES = {"wind": (("DRAG", "CD"), ("SIDE", "CY"), ("LIFT", "CL")),
         "body": (("X", "CX"), ("Y", "CY"), ("Z", "CZ"))}
_MOMENTS = (("ROLL", "Cl", P.SPAN_FT), ("PITCH", "Cm", P.CHORD_FT), ("YAW", "Cn", P.SPAN_FT))


def _names(d: AircraftDescription):
    """The numbers folded in (constants, parameters) and the property of every other name."""
    g = d.geometry
    aero = d.aerodynamics
    constants = {"b": g.span.value, "c": g.chord.value, "S": g.area.value,
                 "AR": g.aspect_ratio, "pi": math.pi}
    constants.update({k: v.value for k, v in aero.parameters.items() if not v.runtime})
    variables = {"alpha": P.ALPHA_RAD, "beta": P.BETA_RAD, "airspeed": P.AIRSPEED_MPS,
                 "advance_ratio": P.ADVANCE_RATIO}
    variables.update(P.RATE_HAT)
    variables["alphadot_hat"] = P.ALPHADOT_HAT
    variables.update({s: P.surface_position_rad(s) for s in d.actuators})
    variables.update({k: P.parameter(k) for k, v in aero.parameters.items() if v.runtime})
    variables.update({a: P.auxiliary(a) for a in aero.auxiliary})
    variables.update({c: P.coefficient(c) for c in aero.coefficients})
    return constants, variables


def _alphadot_functions(el: etree._Element) -> None:
    """``alphadot_hat = alphadot c/(2V)``: JSBSim's own alphadot in flight, the plant's when set."""
    f = sub(el, "function", name=P.ALPHADOT_USED_RAD_S)
    sub(f, "description", "alphadot of the alphadot terms: JSBSim's aero/alphadot-rad_sec (from the "
                          "body accelerations of the step before), or alphadot-set-rad_sec where "
                          "alphadot-external = 1 (uavtools' plant, which solves the implicit equation)")
    total = sub(f, "sum")
    product = sub(total, "product")
    sub(product, "property", P.ALPHADOT_EXTERNAL)
    sub(product, "property", P.ALPHADOT_SET_RAD_S)
    product = sub(total, "product")
    difference = sub(product, "difference")
    sub(difference, "value", 1)
    sub(difference, "property", P.ALPHADOT_EXTERNAL)
    sub(product, "property", P.ALPHADOT_RAD_S)
    f = sub(el, "function", name=P.ALPHADOT_HAT)
    sub(f, "description", "alphadot_hat = alphadot * c/(2V)")
    product = sub(f, "product")
    sub(product, "property", P.ALPHADOT_USED_RAD_S)
    sub(product, "property", P.C_OVER_2V)


def aerodynamics_element(d: AircraftDescription) -> etree._Element:
    """The ``<aerodynamics>`` element of aircraft ``d``."""
    aero = d.aerodynamics
    constants, variables = _names(d)
    el = etree.Element("aerodynamics")
    if aero.note:
        sub(el, "documentation", aero.note)
    # non-dimensional rates of the air-relative body rates plus the externally supplied turbulence
    for hat, rate, aero_rate, scale in (("phat", "p", P.P_AERO, P.B_OVER_2V),
                                         ("qhat", "q", P.Q_AERO, P.C_OVER_2V),
                                         ("rhat", "r", P.R_AERO, P.B_OVER_2V)):
        f = sub(el, "function", name=P.RATE_HAT[hat])
        sub(f, "description", f"{hat} = ({rate}_aero + {rate}_turbulence) * {scale.split('/')[1]}")
        product = sub(f, "product")
        sub(product, "property", scale)
        s = sub(product, "sum")
        sub(s, "property", aero_rate)
        sub(s, "property", P.TURBULENCE_RATE_RAD_S[rate])
    if aero.uses("alphadot_hat"):
        _alphadot_functions(el)
    quantities = d.propulsion.aerodynamic_quantities().values()
    if aero.uses("airspeed") or any("airspeed" in names_in(q.expr) for q in quantities):
        f = sub(el, "function", name=P.AIRSPEED_MPS)
        product = sub(f, "product")
        sub(product, "property", P.AIRSPEED_FPS)
        sub(product, "value", M_PER_FT)
    propulsion_part(d).aerodynamic_functions(d, el, variables)    # the propulsion's (P, dpt, ...)
    lookups = TableLookups(aero.tables, variables.__getitem__)
    for kind, group in (("auxiliary", aero.auxiliary), ("coefficient", aero.coefficients)):
        for name, terms in group.items():
            expressions = []
            for term in terms:
                product = term.regressor if term.value == 1.0 else Binary("*", Number(term.value),
                                                                          term.regressor)
                expr = substitute(product, constants)
                lookups.prepare(expr)
                expressions.append(expr)
            lookups.emit_arguments(el)
            prop = P.auxiliary(name) if kind == "auxiliary" else P.coefficient(name)
            f = sub(el, "function", name=prop)
            sub(f, "description", f"{name} = sum of value * regressor"
                + (" (auxiliary quantity)" if kind == "auxiliary" else ""))
            total = sub(f, "sum")
            for term, expr in zip(terms, expressions):
                comment(total, f"{number_text(term.value)} * {term.regressor_text}: {term.source}")
                total.append(expression_element(expr, variables.__getitem__, lookups.element))
            if len(terms) == 1:  # JSBSim's <sum> takes two or more arguments
                sub(total, "value", 0.0)
    for axis, coefficient in _AXES[aero.force_axes]:
        a = sub(el, "axis", name=axis)
        f = sub(a, "function", name=f"aero/force/{axis.lower()}-lbs")
        product = sub(f, "product")
        sub(product, "property", P.QBAR_PSF)
        sub(product, "property", P.WING_AREA_SQFT)
        sub(product, "property", P.coefficient(coefficient))
    for axis, coefficient, length in _MOMENTS:
        a = sub(el, "axis", name=axis, frame="BODY")
        f = sub(a, "function", name=f"aero/moment/{axis.lower()}-lbsft")
        product = sub(f, "product")
        sub(product, "property", P.QBAR_PSF)
        sub(product, "property", P.WING_AREA_SQFT)
        sub(product, "property", length)
        sub(product, "property", P.coefficient(coefficient))
    return el
