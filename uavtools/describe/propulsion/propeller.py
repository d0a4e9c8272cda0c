"""The fixed-pitch propeller that several propulsion kinds drive: its model and the loader of its
``[propulsion.propeller]`` section."""

from __future__ import annotations

from dataclasses import dataclass

from ..sections import PLAUSIBLE, Section, identifier, within
from ..values import Curve, Location, Scalar, Table1D

__all__ = ["Propeller", "load_propeller"]


@dataclass(frozen=True)
class Propeller:
    """Fixed-pitch propeller: CT(J), CP(J) with J held inside ``advance_ratio_range``."""

    name: str
    radius: Scalar
    inertia: Scalar
    thrust_coefficient: Curve
    power_coefficient: Curve
    advance_ratio_range: tuple[float, float]
    location: Location
    reaction_torque_sign: int

    @property
    def diameter_m(self) -> float:
        """2 R, m."""
        return 2.0 * self.radius.value


def load_propeller(p: Section) -> Propeller:
    """``[propulsion.propeller]``: a fixed-pitch propeller with CT(J), CP(J)."""
    j_range = p.section("advance_ratio_range")
    j_values = j_range.numbers("value")
    j_range.expect_unit("1")
    j_range.source()
    j_range.finish()
    if len(j_values) != 2 or not j_values[0] < j_values[1]:
        j_range.fail("value", f"must be [J_min, J_max] with J_min < J_max, got {j_values}")
    sign_section = p.section("reaction_torque_sign")
    sign = sign_section.number("value")
    sign_section.expect_unit("1")
    sign_section.source()
    sign_section.finish()
    if sign not in (1.0, -1.0):
        sign_section.fail("value", f"must be +1 or -1, got {sign}")
    propeller = Propeller(
        name=identifier(p, "name"),
        radius=p.quantity("radius", "m", positive=True),
        inertia=p.quantity("inertia", "kg*m^2", positive=True),
        thrust_coefficient=p.curve("thrust_coefficient", "1", "J"),
        power_coefficient=p.curve("power_coefficient", "1", "J"),
        advance_ratio_range=(j_values[0], j_values[1]),
        location=p.vector3("location", "m"),
        reaction_torque_sign=int(sign),
    )
    p.finish()
    within(p, "radius", propeller.radius.value, *PLAUSIBLE["propeller_radius"], "m", "propeller radius")
    for key, curve in (("thrust_coefficient", propeller.thrust_coefficient),
                       ("power_coefficient", propeller.power_coefficient)):
        if isinstance(curve, Table1D) and not (curve.breakpoints[0] <= j_values[0]
                                               and j_values[1] <= curve.breakpoints[-1]):
            p.fail("advance_ratio_range", f"[{j_values[0]:g}, {j_values[1]:g}] reaches beyond the "
                   f"{key} table ({curve.breakpoints[0]:g}..{curve.breakpoints[-1]:g})")
    return propeller
