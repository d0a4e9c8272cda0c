"""Propulsion kind ``electric_propeller``: an electric motor with its speed controller driving a
fixed-pitch propeller (the UMN Ultra Stick's). Generator part:
:mod:`uavtools.generate.propulsion.electric`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..sections import PLAUSIBLE, Section, identifier, within
from ..values import Curve, Scalar
from .propeller import Propeller, load_propeller
from .registry import PropulsionKind, PropulsionModel, register

__all__ = ["Motor", "ElectricPropulsion", "load", "KIND"]


@dataclass(frozen=True)
class Motor:
    """Electric motor with its speed controller.

    Shaft power P = clip(power(throttle), power_min, power_max); torque
    tau = min(P / clip(omega, omega_min, omega_max), torque_max).
    """

    name: str
    power: Curve
    power_min: Scalar
    power_max: Scalar
    omega_min: Scalar
    omega_max: Scalar
    torque_max: Scalar

    def shaft_power_W(self, throttle: float) -> float:
        """Commanded shaft power for a throttle setting (clipped to 0..1), W."""
        t = min(max(throttle, 0.0), 1.0)
        return float(np.clip(self.power(t), self.power_min.value, self.power_max.value))

    def torque_Nm(self, throttle: float, omega_rad_s: float) -> float:
        """Motor torque at a throttle setting and shaft speed, N m."""
        omega = min(max(omega_rad_s, self.omega_min.value), self.omega_max.value)
        return min(self.shaft_power_W(throttle) / omega, self.torque_max.value)


@dataclass(frozen=True)
class ElectricPropulsion(PropulsionModel):
    """``kind = "electric_propeller"``: an electric motor with its speed controller driving a
    fixed-pitch propeller; the throttle actuator commands the motor."""

    motor: Motor
    propeller: Propeller
    note: str = ""
    kind = "electric_propeller"


def load(s: Section) -> ElectricPropulsion:
    """The ``[propulsion]`` section of kind ``electric_propeller``: ``[propulsion.motor]`` and
    ``[propulsion.propeller]``."""
    note = s.string("note", "")
    m = s.section("motor")
    motor = Motor(
        name=identifier(m, "name"),
        power=m.curve("power", "W", "throttle"),
        power_min=m.quantity("power_min", "W", minimum=0.0),
        power_max=m.quantity("power_max", "W", positive=True),
        omega_min=m.quantity("omega_min", "rad/s", positive=True),
        omega_max=m.quantity("omega_max", "rad/s", positive=True),
        torque_max=m.quantity("torque_max", "N*m", positive=True),
    )
    m.finish()
    within(m, "power_max", motor.power_max.value, 0.0, PLAUSIBLE["power"], "W", "motor power")
    within(m, "omega_max", motor.omega_max.value, 0.0, PLAUSIBLE["omega"], "rad/s", "motor speed")
    within(m, "torque_max", motor.torque_max.value, 0.0, PLAUSIBLE["torque"], "N*m", "motor torque")
    if motor.power_max.value <= motor.power_min.value:
        m.fail("power_max", f"must exceed power_min ({motor.power_min.value} W)")
    if motor.omega_max.value <= motor.omega_min.value:
        m.fail("omega_max", f"must exceed omega_min ({motor.omega_min.value} rad/s)")
    propeller = load_propeller(s.section("propeller"))
    s.finish()
    return ElectricPropulsion(motor, propeller, note)


KIND = register(PropulsionKind(ElectricPropulsion, load, "uavtools.generate.propulsion.electric:ElectricPart",
                               throttle=True))
