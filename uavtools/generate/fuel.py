"""Fuel that burns and moves the CG and inertia (``mass_properties.fuel``) in JSBSim.

The description's model is AeroSim's: mass, CG and inertia about the CG linear in the fuel mass f
between empty (f = 0) and full (f = F, the capacity). JSBSim's mass balance is physical instead: the
empty aircraft plus point masses, each counted with the parallel-axis term about the moving total
CG. Its point masses' weights and locations are properties an FCS may write every step, so the
linear model is carried exactly by point masses alone:

* the **fuel** point mass, weight f, at ``r(f) = cg_e + (m_e + f) dc / F`` (``dc`` = full minus
  empty CG): the total CG is then ``cg_e + (f/F) dc``, AeroSim's;
* with that, JSBSim's inertia about the CG is ``J_e + m_e f (m_e + f)/F^2 PA(dc)`` (``PA(v) =
  |v|^2 I - v v^T``), not AeroSim's ``J_e + (f/F) dJ``. The difference ``R(f)`` is quadratic in
  f and comes from five **inertia pairs**: two point masses of constant weight ``w`` each at
  ``cg_e +- d_k(f) e_k``, along x, y, z and the two diagonals of the x-z plane. A pair adds no
  mass moment about cg_e and ``2 w d_k^2 (I - e_k e_k^T)`` of inertia; the five squared
  distances follow linearly from ``R(f)`` plus a constant offset ``K`` that keeps them positive
  over 0..F, and ``K`` is taken off the empty aircraft's base inertia.

The pairs' weight is part of the empty mass (the empty weight JSBSim is given is ``m_e - 10 w``,
and the pairs sit about the empty CG), so the empty aircraft and every fuel state are exactly the
description's. AeroSim's increments are not those of any added mass (the Aerosonde's dIxx exceeds
dIyy + dIzz), which is why moving masses are needed and not one fuel tank.

``Systems/fuel.xml``: the fuel mass ``initial-kg - burned-kg`` (clipped to 0..F), ``burned-kg``
the integral of the engine's fuel flow; ``hold = 1`` sets ``burned-kg`` to 0 and keeps it there (the
plant holds it for trim and linearization).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from lxml import etree

from ..describe.model import AircraftDescription, MassProperties
from ..errors import InputError
from ..fdm import properties as P
from ..fdm.units import KG_PER_LBM, M_PER_IN
from .functions import number_text
from .propulsion import propulsion_part
from .xmltree import comment, location, sub

__all__ = ["FuelLayout", "fuel_layout", "pointmass_elements", "fuel_system", "PAIR_SHARE"]

#: each of the ten inertia-pair masses weighs this share of the empty mass
PAIR_SHARE = 1.0 / 40.0
#: the smallest squared-distance term of a pair, as a share of the empty inertia's trace
_MARGIN_SHARE = 1e-3
_DIRECTIONS = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0),
               "xzp": (1 / math.sqrt(2), 0.0, 1 / math.sqrt(2)),
               "xzm": (1 / math.sqrt(2), 0.0, -1 / math.sqrt(2))}


#: (JSBSim structural axis, body index, sign): structural x aft, y right, z up
_STRUCTURAL_AXES = (("X", 0, -1.0), ("Y", 1, 1.0), ("Z", 2, -1.0))


def _pa(v: np.ndarray) -> np.ndarray:
    return float(v @ v) * np.eye(3) - np.outer(v, v)


def _s_from_q(q: np.ndarray) -> np.ndarray:
    """The second moment S of a point-mass inertia Q (Q = tr(S) I - S)."""
    return 0.5 * np.trace(q) * np.eye(3) - q


@dataclass(frozen=True)
class FuelLayout:
    """How the fuel and the inertia pairs are placed (SI, body axes)."""

    empty_weight_kg: float
    base_inertia_kgm2: np.ndarray
    cg_empty_m: np.ndarray
    fuel_location_m: tuple[np.ndarray, np.ndarray]          # r(f) = r0 + f r1
    pair_weight_kg: float
    #: direction name -> (unit vector, (c0, c1, c2)): 2 w d^2 = c0 + c1 f + c2 f^2
    pairs: dict

    def pair_distance_m(self, name: str, fuel_kg: float) -> float:
        c0, c1, c2 = self.pairs[name][1]
        s = c0 + fuel_kg * (c1 + fuel_kg * c2)
        return math.sqrt(max(s, 0.0) / (2.0 * self.pair_weight_kg))


def fuel_layout(m: MassProperties) -> FuelLayout:
    """The point masses that carry ``m.fuel`` (see the module notes)."""
    fuel = m.fuel
    F, me = fuel.capacity.value, m.mass.value
    cg_e = np.array(m.cg.body_m)
    dc = np.array(fuel.cg_full.body_m) - cg_e
    dJ = fuel.inertia_full_kgm2() - m.inertia_tensor_kgm2()
    pa = _pa(dc)
    linear = _s_from_q(dJ / F - (me / F) ** 2 * pa)        # S_R(f) = f linear + f^2 quadratic
    quadratic = _s_from_q(-me / F ** 2 * pa)

    def extreme(i, j, pick):
        candidates = [0.0, F]
        if quadratic[i, j] != 0.0:
            vertex = -linear[i, j] / (2.0 * quadratic[i, j])
            if 0.0 < vertex < F:
                candidates.append(vertex)
        return pick(f * linear[i, j] + f * f * quadratic[i, j] for f in candidates)

    margin = _MARGIN_SHARE * float(np.trace(m.inertia_tensor_kgm2()))
    b = max(abs(extreme(0, 2, min)), abs(extreme(0, 2, max))) + margin
    a = np.array([b + max(0.0, -extreme(0, 0, min)) + margin,
                  max(0.0, -extreme(1, 1, min)) + margin,
                  b + max(0.0, -extreme(2, 2, min)) + margin])
    s_k = np.diag(a)
    offset = np.trace(s_k) * np.eye(3) - s_k                # K: the pairs' inertia at f = 0

    def coefficients(constant, entry, sign=1.0):
        i, j = entry
        return (constant, sign * linear[i, j], sign * quadratic[i, j])

    pairs = {"x": coefficients(a[0] - b, (0, 0)), "y": coefficients(a[1], (1, 1)),
             "z": coefficients(a[2] - b, (2, 2)), "xzp": coefficients(b, (0, 2)),
             "xzm": coefficients(b, (0, 2), -1.0)}
    weight = PAIR_SHARE * me
    base = m.inertia_tensor_kgm2() - offset
    if np.min(np.linalg.eigvalsh(base)) <= 0.0:
        raise InputError(f"the fuel's inertia increments ({np.diag(dJ).round(6)} "
                         "kg m^2) need more inertia than the empty aircraft has to carry them in "
                         "JSBSim's point masses; check Ixx_full .. Izz_full against Ixx .. Izz",
                         field="mass_properties.fuel")
    return FuelLayout(empty_weight_kg=me - 10 * weight,
                      base_inertia_kgm2=base,
                      cg_empty_m=cg_e, fuel_location_m=(cg_e + me * dc / F, dc / F),
                      pair_weight_kg=weight,
                      pairs={k: (np.array(_DIRECTIONS[k]), v) for k, v in pairs.items()})


def _points(layout: FuelLayout, fuel_kg: float) -> list[tuple[str, float, np.ndarray]]:
    """(name, weight kg, body location m) of every point mass at ``fuel_kg``."""
    r0, r1 = layout.fuel_location_m
    points = [("fuel", fuel_kg, r0 + fuel_kg * r1)]
    for name, (direction, _) in layout.pairs.items():
        d = layout.pair_distance_m(name, fuel_kg)
        for sign, tag in ((1.0, "p"), (-1.0, "m")):
            points.append((f"fuel-inertia-{name}{tag}", layout.pair_weight_kg,
                           layout.cg_empty_m + sign * d * direction))
    return points


def pointmass_elements(mass: etree._Element, d: AircraftDescription) -> None:
    """Append the point masses (at the load-time fuel) to the ``<mass_balance>`` element."""
    layout = fuel_layout(d.mass_properties)
    fuel = d.mass_properties.fuel
    comment(mass, f"fuel: {number_text(fuel.capacity.value)} kg capacity ({fuel.capacity.source}); "
                  "point mass 0 is the fuel, 1..10 the inertia pairs that make the inertia AeroSim's "
                  "linear interpolation (uavtools.generate.fuel); Systems/fuel.xml moves them")
    for name, weight_kg, body in _points(layout, fuel.initial.value):
        pm = sub(mass, "pointmass", name=name)
        sub(pm, "weight", weight_kg / KG_PER_LBM, unit="LBS")
        # in inches, as the FCS writes them (JSBSim's own m->in factor has 9 digits)
        location(pm, (-body[0] / M_PER_IN, body[1] / M_PER_IN, -body[2] / M_PER_IN), unit="IN")


def fuel_system(d: AircraftDescription) -> etree._Element:
    """``Systems/fuel.xml``: the fuel mass and the point masses that follow it."""
    m = d.mass_properties
    fuel = m.fuel
    layout = fuel_layout(m)
    root = etree.Element("system", name=f"{d.name} fuel")
    sub(root, "documentation",
        "Fuel mass = initial-kg - burned-kg, within 0..capacity; burned-kg integrates the engine's "
        "fuel flow (hold = 1 keeps it at 0). Point mass 0 (the fuel) and the five inertia pairs "
        "1..10 move with it so that JSBSim's mass, CG and inertia are the description's linear "
        "interpolation between empty and full (uavtools.generate.fuel).")
    comment(root, f"initial fuel: {fuel.initial.source}")
    sub(root, "property", P.FUEL_INITIAL_KG, value=number_text(fuel.initial.value))
    sub(root, "property", P.FUEL_HOLD, value="0")
    sub(root, "property", P.FUEL_BURNED_KG, value="0")
    channel = sub(root, "channel", name="fuel")
    f = sub(channel, "fcs_function", name=P.FUEL_FLOW_KG_S)
    comment(f, "the engine's fuel flow, g/h -> kg/s")
    product = sub(sub(f, "function"), "product")
    flow_gph = propulsion_part(d).fuel_flow_property()
    if flow_gph is not None:
        sub(product, "property", flow_gph)
        sub(product, "value", 1.0 / 3.6e6)
    else:                                         # an engine that burns no fuel
        sub(product, "value", 0.0)
        sub(product, "value", 1.0)                # <product> takes two or more arguments
    f = sub(channel, "fcs_function", name=P.FUEL_BURNED_KG)
    comment(f, "burned = (1 - hold) (burned + flow dt): explicit Euler with JSBSim's step of the "
               "moment (simulation/dt, 0 in run_ic); an FCS integrator would keep the step of the "
               "load and cannot be reset")
    product = sub(sub(f, "function"), "product")
    difference = sub(product, "difference")
    sub(difference, "value", 1.0)
    sub(difference, "property", P.FUEL_HOLD)
    total = sub(product, "sum")
    sub(total, "property", P.FUEL_BURNED_KG)
    step = sub(total, "product")
    sub(step, "property", P.FUEL_FLOW_KG_S)
    sub(step, "property", P.SIMULATION_DT_S)
    f = sub(channel, "fcs_function", name=P.FUEL_MASS_KG)
    difference = sub(sub(f, "function"), "difference")
    sub(difference, "property", P.FUEL_INITIAL_KG)
    sub(difference, "property", P.FUEL_BURNED_KG)
    clip = sub(f, "clipto")
    sub(clip, "min", 0.0)
    sub(clip, "max", fuel.capacity.value)

    def coordinate(fcs_name, index, axis, frame, offset_m, variable, slope_m):
        """Point mass ``index``'s structural coordinate along ``axis``, inches: ``frame * (offset +
        slope * variable) / 0.0254`` (``frame`` -1 where the structural axis is the body's reversed)."""
        f = sub(channel, "fcs_function", name=fcs_name)
        s = sub(sub(f, "function"), "sum")
        sub(s, "value", frame * offset_m / M_PER_IN)
        p = sub(s, "product")
        sub(p, "property", variable)
        sub(p, "value", frame * slope_m / M_PER_IN)
        sub(f, "output", P.pointmass_location(index, axis))

    f = sub(channel, "fcs_function", name="propulsion/fuel/fuel-weight-lbs")
    product = sub(sub(f, "function"), "product")
    sub(product, "property", P.FUEL_MASS_KG)
    sub(product, "value", 1.0 / KG_PER_LBM)
    sub(f, "output", P.pointmass_weight(0))
    r0, r1 = layout.fuel_location_m
    for axis, k, frame in _STRUCTURAL_AXES:
        if r1[k] != 0.0:
            coordinate(f"propulsion/fuel/fuel-{axis.lower()}-inches", 0, axis, frame, r0[k],
                       P.FUEL_MASS_KG, r1[k])
    index = 1
    for name, (direction, (c0, c1, c2)) in layout.pairs.items():
        prop = f"propulsion/fuel/inertia-{name}-distance-m"
        f = sub(channel, "fcs_function", name=prop)
        comment(f, f"d = sqrt((c0 + c1 f + c2 f^2) / (2 w)), w = {number_text(layout.pair_weight_kg)} kg")
        fn = sub(f, "function")
        root_el = sub(fn, "sqrt")
        top = sub(root_el, "max")
        total = sub(top, "sum")
        sub(total, "value", c0 / (2 * layout.pair_weight_kg))
        p = sub(total, "product")
        sub(p, "property", P.FUEL_MASS_KG)
        sub(p, "value", c1 / (2 * layout.pair_weight_kg))
        p = sub(total, "product")
        sub(p, "property", P.FUEL_MASS_KG)
        sub(p, "property", P.FUEL_MASS_KG)
        sub(p, "value", c2 / (2 * layout.pair_weight_kg))
        sub(top, "value", 0.0)
        for sign in (1.0, -1.0):
            for axis, k, frame in _STRUCTURAL_AXES:
                if direction[k] != 0.0:
                    coordinate(f"propulsion/fuel/pointmass-{index}-{axis.lower()}-inches", index, axis,
                               frame, layout.cg_empty_m[k], prop, sign * direction[k])
            index += 1
    return root
