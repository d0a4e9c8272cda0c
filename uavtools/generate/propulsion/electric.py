"""The generator part of propulsion kind ``electric_propeller``: an electric motor with its speed
controller and a fixed-pitch propeller (the model: :mod:`uavtools.describe.propulsion.electric`).

Files, relative to the aircraft folder::

    Engines/<motor>.xml        <electric_engine> of the rated power (the upper power limit)
    Engines/<propeller>.xml    <propeller version="1.1"> with the CT and CP tables
    Systems/motor.xml          the motor and speed-controller map (torque law, limits)

JSBSim's electric engine delivers P_rated * throttle-pos-norm and the propeller applies P/omega as
torque; ``Systems/motor.xml`` makes that torque the UMN motor torque (see :func:`motor_system`). The
throttle input writes JSBSim's standard ``fcs/throttle-cmd-norm``.
"""

from __future__ import annotations

import math
from typing import Optional

from lxml import etree

from ...describe.input_registry import InputSpec
from ...describe.model import AircraftDescription, Polynomial
from ...describe.propulsion.electric import ElectricPropulsion
from ...fdm import properties as P
from ...fdm.units import JSBSIM_W_PER_HP, W_PER_HP
from ..functions import expression_element, number_text, polynomial_expr
from ..xmltree import comment, sub
from .base import PropulsionPart
from .propeller import JSBSIM_PROP_OMEGA_FLOOR_RAD_S, propeller_file, thruster_element

__all__ = ["ElectricPart", "engine_file", "motor_system"]


class ElectricPart(PropulsionPart):
    """The generator part of ``electric_propeller``."""

    kind = ElectricPropulsion.kind

    def element(self, d: AircraftDescription) -> etree._Element:
        """The ``<propulsion>`` element of the aircraft file."""
        propulsion = etree.Element("propulsion")
        thruster_element(propulsion, d.propulsion.motor.name, d.propulsion.propeller)
        return propulsion

    def files(self, d: AircraftDescription) -> dict[str, etree._Element]:
        """Engine, propeller and system files, relative to the aircraft folder."""
        prop = d.propulsion
        return {f"Engines/{prop.motor.name}.xml": engine_file(d),
                f"Engines/{prop.propeller.name}.xml": propeller_file(d),
                "Systems/motor.xml": motor_system(d)}

    def systems(self, d: AircraftDescription) -> list[str]:
        return ["motor"]

    def input_properties(self, spec: InputSpec) -> list[str]:
        """The throttle input drives JSBSim's standard throttle command."""
        return [P.THROTTLE_CMD]

    def throttle_position_property(self) -> Optional[str]:
        """The throttle after its saturation."""
        return P.MOTOR_THROTTLE



def engine_file(d: AircraftDescription) -> etree._Element:
    motor = d.propulsion.motor
    root = etree.Element("electric_engine", name=motor.name)
    comment(root, f"rated power = the upper power limit: {motor.power_max.source}. The throttle "
                  "position is the shaft power fraction P/P_rated that Systems/motor.xml computes.")
    sub(root, "power", motor.power_max.value, unit="WATTS")
    return root



def motor_system(d: AircraftDescription) -> etree._Element:
    """``Systems/motor.xml``: tau = P(throttle) / clip(omega, omega_min, omega_max), limited to the
    speed controller's torque, delivered by commanding P = tau max(omega, 0.01 rad/s)."""
    motor, throttle = d.propulsion.motor, d.throttle
    root = etree.Element("system", name=f"{d.name} motor and speed controller")
    sub(root, "documentation",
        "JSBSim's electric engine delivers P_rated * throttle-pos-norm and the propeller applies "
        "P/omega as torque. This channel makes that torque the motor torque of the UMN model, "
        "tau = P(throttle) / clip(omega, omega_min, omega_max), limited to the speed controller's "
        f"torque_max = {number_text(motor.torque_max.value)} N m, by commanding "
        "P = tau * max(omega, 0.01 rad/s). At a standing start the torque is therefore torque_max, "
        "not JSBSim's unbounded P/0.01.")
    channel = sub(root, "channel", name="motor")
    f = sub(channel, "fcs_function", name="motor-throttle-norm")
    comment(f, throttle.source)
    fn = sub(f, "function")
    sub(fn, "property", P.THROTTLE_CMD)
    clip = sub(f, "clipto")
    sub(clip, "min", throttle.position_min)
    sub(clip, "max", throttle.position_max)

    f = sub(channel, "fcs_function", name="motor-power-cmd-watts")
    comment(f, f"{motor.power.source}; limits: {motor.power_min.source}; {motor.power_max.source}")
    fn = sub(f, "function")
    if isinstance(motor.power, Polynomial):
        fn.append(expression_element(polynomial_expr(motor.power.coefficients, "t"),
                                     {"t": P.MOTOR_THROTTLE}.__getitem__))
    else:
        table = sub(fn, "table")
        sub(table, "independentVar", P.MOTOR_THROTTLE, lookup="row")
        data = sub(table, "tableData")
        data.text = "\n" + "".join(f"{number_text(a):>10} {number_text(b)}\n"
                                   for a, b in zip(motor.power.breakpoints, motor.power.values))
    clip = sub(f, "clipto")
    sub(clip, "min", motor.power_min.value)
    sub(clip, "max", motor.power_max.value)

    f = sub(channel, "fcs_function", name="motor-omega-rad_sec")
    fn = sub(f, "function")
    product = sub(fn, "product")
    sub(product, "property", P.PROPELLER_RPM)
    sub(product, "value", math.pi / 30.0)

    f = sub(channel, "fcs_function", name="motor-torque-nm")
    comment(f, f"omega limits: {motor.omega_min.source}; {motor.omega_max.source}")
    comment(f, f"torque limit: {motor.torque_max.source}")
    fn = sub(f, "function")
    minimum = sub(fn, "min")
    quotient = sub(minimum, "quotient")
    sub(quotient, "property", P.MOTOR_POWER_CMD_W)
    omega_max = sub(quotient, "max")
    omega_min = sub(omega_max, "min")
    sub(omega_min, "property", P.MOTOR_OMEGA_RAD_S)
    sub(omega_min, "value", motor.omega_max.value)
    sub(omega_max, "value", motor.omega_min.value)
    sub(minimum, "value", motor.torque_max.value)

    f = sub(channel, "fcs_function", name="motor-shaft-power-norm")
    fn = sub(f, "function")
    product = sub(fn, "product")
    sub(product, "property", P.MOTOR_TORQUE_NM)
    floor = sub(product, "max")
    sub(floor, "property", P.MOTOR_OMEGA_RAD_S)
    sub(floor, "value", JSBSIM_PROP_OMEGA_FLOOR_RAD_S)
    comment(product, "x 745.7/745.69987: JSBSim turns watts into hp with 745.7, the propeller hp into "
                     "ft lbf/s with 550; this makes the delivered power exact")
    sub(product, "value", JSBSIM_W_PER_HP / W_PER_HP / motor.power_max.value)
    clip = sub(f, "clipto")
    sub(clip, "min", 0)
    sub(clip, "max", 1)
    sub(f, "output", P.THROTTLE_POS)
    return root
