"""The airframe sections of a description: ``[geometry]``, ``[mass_properties]`` (with the fuel and
the checks of a physical inertia) and ``[ground_contacts]``."""

from __future__ import annotations

import math

from .model import Fuel, Geometry, GroundContact, Location, MassProperties
from .sections import PLAUSIBLE, Section, number, within

__all__ = ["load_geometry", "load_mass_properties", "load_ground_contacts"]


def load_geometry(s: Section) -> Geometry:
    """``[geometry]``: the reference chord, span and area (plausible for one another)."""
    g = Geometry(chord=s.quantity("chord", "m", positive=True),
                 span=s.quantity("span", "m", positive=True),
                 area=s.quantity("area", "m^2", positive=True))
    s.finish()
    within(s, "span", g.span.value, *PLAUSIBLE["span"], "m", "wing span")
    within(s, "chord", g.chord.value, *PLAUSIBLE["chord"], "m", "reference chord")
    within(s, "area", g.area.value, *PLAUSIBLE["area"], "m^2", "wing area")
    ratio = g.area.value / (g.span.value * g.chord.value)
    low, high = PLAUSIBLE["area_ratio"]
    if not low <= ratio <= high:
        s.fail("area", f"area / (span * chord) = {ratio:.4g}: the mean chord S/b = "
                       f"{g.area.value / g.span.value:.4g} m is not within {low:g}..{high:g} times the "
                       f"reference chord {g.chord.value:g} m; check the units of span, chord and area")
    return g


def load_mass_properties(s: Section, geometry: Geometry) -> MassProperties:
    """``[mass_properties]``: mass, CG, inertia (physical, plausible for the span) and the fuel."""
    m = MassProperties(
        mass=s.quantity("mass", "kg", positive=True),
        cg=s.vector3("cg", "m"),
        Ixx=s.quantity("Ixx", "kg*m^2", positive=True),
        Iyy=s.quantity("Iyy", "kg*m^2", positive=True),
        Izz=s.quantity("Izz", "kg*m^2", positive=True),
        Ixz=s.quantity("Ixz", "kg*m^2"),
        fuel=_fuel(s.section("fuel")) if s.has("fuel") else None,
    )
    s.finish()
    within(s, "mass", m.mass.value, *PLAUSIBLE["mass"], "kg", "aircraft mass")
    if m.fuel is not None:
        full = m.mass.value + m.fuel.capacity.value
        within(s, "fuel.capacity", full, *PLAUSIBLE["mass"], "kg", "mass with full fuel")
        if m.fuel.cg_full.body_m[1] != m.cg.body_m[1]:
            s.fail("fuel.cg_full", "the fuel may move the CG in the plane of symmetry only: its y must "
                                   f"equal cg's ({m.cg.body_m[1]:g} m)")
        _check_inertia(s, "fuel", full, m.fuel.Ixx_full.value, m.fuel.Iyy_full.value,
                       m.fuel.Izz_full.value, m.fuel.Ixz_full.value, geometry, "_full")
    _check_inertia(s, "", m.mass.value, m.Ixx.value, m.Iyy.value, m.Izz.value, m.Ixz.value, geometry)
    return m


def _fuel(s: Section) -> Fuel:
    """``[mass_properties.fuel]``: capacity, load-time fuel, the full aircraft's CG and inertia."""
    fuel = Fuel(capacity=s.quantity("capacity", "kg", positive=True),
                initial=s.quantity("initial", "kg", minimum=0.0),
                cg_full=s.vector3("cg_full", "m"),
                Ixx_full=s.quantity("Ixx_full", "kg*m^2", positive=True),
                Iyy_full=s.quantity("Iyy_full", "kg*m^2", positive=True),
                Izz_full=s.quantity("Izz_full", "kg*m^2", positive=True),
                Ixz_full=s.quantity("Ixz_full", "kg*m^2"))
    s.finish()
    if fuel.initial.value > fuel.capacity.value:
        s.fail("initial", f"{fuel.initial.value:g} kg exceeds the capacity ({fuel.capacity.value:g} kg)")
    return fuel


def _check_inertia(s: Section, prefix: str, mass: float, ixx: float, iyy: float, izz: float,
                   ixz: float, geometry: Geometry, suffix: str = "") -> None:
    """A physical, plausible inertia tensor for ``mass`` (fields named ``prefix.Ixx<suffix>``)."""
    def key(name):
        return f"{prefix}.{name}{suffix}" if prefix else name
    if not (ixx + iyy >= izz and iyy + izz >= ixx and izz + ixx >= iyy):
        s.fail(key("Izz"), "the principal moments violate the triangle inequality "
                           "(Ixx + Iyy >= Izz etc.): no physical body has them")
    if ixx * izz <= ixz ** 2:
        s.fail(key("Ixz"), f"|Ixz| must be below sqrt(Ixx*Izz) = {math.sqrt(ixx * izz):.6g} "
                           "for a positive-definite inertia tensor")
    span = geometry.span.value
    low, high = PLAUSIBLE["radius_of_gyration"]
    for name, inertia in (("Ixx", ixx), ("Iyy", iyy), ("Izz", izz)):
        radius = math.sqrt(inertia / mass)
        if not low * span <= radius <= high * span:
            s.fail(key(name), f"{inertia:g} kg*m^2 gives a radius of gyration sqrt({name}/mass) = "
                              f"{radius:.4g} m, not plausible for a span of {span:g} m (allowed "
                              f"{low:g}..{high:g} spans: {name} within {mass * (low * span) ** 2:.4g}.."
                              f"{mass * (high * span) ** 2:.4g} kg*m^2)")


def load_ground_contacts(s: Section) -> tuple[tuple[GroundContact, ...], str]:
    """``[ground_contacts]``: the contact points (at least one) and the section's note."""
    note = s.string("note", "")
    contacts = []
    for name in [k for k in s.raw if k != "note"]:
        c = s.section(name)
        kind = c.string("kind")
        if kind not in ("BOGEY", "STRUCTURE"):
            c.fail("kind", f"must be 'BOGEY' or 'STRUCTURE', got {kind!r}")
        xyz = c.get("location")
        if not (isinstance(xyz, list) and len(xyz) == 3):
            c.fail("location", f"must be [x, y, z] in body axes (m), got {xyz!r}")
        body = tuple(number(v, c, f"location[{i}]") for i, v in enumerate(xyz))
        contact = GroundContact(name, kind, Location(body, c.source()),
                                c.number("spring", positive=True), c.number("damping", minimum=0.0),
                                c.number("static_friction", minimum=0.0),
                                c.number("dynamic_friction", minimum=0.0),
                                c.number("rolling_friction", minimum=0.0))
        c.finish()
        contacts.append(contact)
    s.finish()
    if not contacts:
        s.fail("", "needs at least one contact point (JSBSim refuses an aircraft without one)")
    return tuple(contacts), note
