"""The control-system sections of a description: ``[actuators]`` (surface servos and the throttle
saturation), ``[inputs]`` (the input registry) and ``[sensors]``."""

from __future__ import annotations

import math
from typing import Optional

from .input_registry import ROLES, ControlRegistry, InputSpec
from .model import Actuator, Sensor, Sensors, ThrottleLimits
from .sections import PLAUSIBLE, THROTTLE, Section, number, python_name, within

__all__ = ["load_actuators", "load_inputs", "load_sensors"]

_SENSOR_CHANNELS = ("p", "q", "r", "ax", "ay", "az", "ias", "h", "alpha", "beta", "hx", "hy", "hz",
                    "Pd", "Ps")


def load_actuators(s: Section) -> tuple[dict[str, Actuator], Optional[ThrottleLimits]]:
    """Surface servos (any names) and the optional throttle saturation."""
    s.string("source_note", "")
    actuators = {}
    for name in [k for k in s.raw if k not in (THROTTLE, "source_note")]:
        python_name(s, name)
        a = s.section(name)
        dynamics = a.get("bandwidth", "none"), a.get("rate_limit", "none")
        if (dynamics[0] == "none") != (dynamics[1] == "none"):
            a.fail("bandwidth", "give both bandwidth and rate_limit (a servo), or neither / 'none' "
                                "(no servo dynamics: the surface follows its command)")
        servo = dynamics[0] != "none"
        actuator = Actuator(name, a.number("bandwidth", positive=True) if servo else math.inf,
                            a.number("rate_limit", positive=True) if servo else math.inf,
                            a.number("position_min"), a.number("position_max"), a.source())
        a.finish()
        if servo:
            within(a, "bandwidth", actuator.bandwidth_hz, 0.0, PLAUSIBLE["servo_bandwidth"], "Hz",
                    "servo bandwidth")
            within(a, "rate_limit", actuator.rate_limit_rad_s, 0.0, PLAUSIBLE["servo_rate"], "rad/s",
                    "servo rate limit")
        for key, value in (("position_min", actuator.position_min_rad),
                           ("position_max", actuator.position_max_rad)):
            within(a, key, value, -PLAUSIBLE["surface_travel"], PLAUSIBLE["surface_travel"], "rad",
                    "surface deflection")
        if not (actuator.position_min_rad <= 0.0 <= actuator.position_max_rad
                and actuator.position_min_rad < actuator.position_max_rad):
            a.fail("position_max", "position limits must satisfy position_min <= 0 <= position_max, "
                                   f"min < max (rad), got [{actuator.position_min_rad}, "
                                   f"{actuator.position_max_rad}]")
        actuators[name] = actuator
    throttle = None
    if s.has(THROTTLE):
        t = s.section(THROTTLE)
        throttle = ThrottleLimits(t.number("position_min"), t.number("position_max"), t.source())
        t.finish()
        if not 0.0 <= throttle.position_min < throttle.position_max <= 1.0:
            t.fail("position_max", "throttle limits must satisfy 0 <= position_min < position_max <= 1")
    s.finish()
    return actuators, throttle


def load_inputs(s: Section, actuators: dict, direct: dict) -> ControlRegistry:
    """The ``[inputs]`` registry: each input drives actuators with gains (see
    :mod:`uavtools.describe.input_registry`); unit and range follow from the actuators it drives.

    ``direct`` are the propulsion commands (the throttle, the Beaver's ``n`` and ``pz``): name ->
    (minimum, maximum, unit); an input drives one of them alone."""
    s.string("note", "")
    specs = []
    roles: dict[str, str] = {}
    for name in [k for k in s.raw if k != "note"]:
        python_name(s, name)
        i = s.section(name)
        drives_section = i.section("drives")
        drives = {}
        for target in list(drives_section.raw):
            if target not in direct and target not in actuators:
                drives_section.fail(target, f"no such actuator or propulsion command; actuators: "
                                            f"{', '.join(list(actuators) + list(direct)) or '(none)'}")
            gain = drives_section.number(target)
            if gain == 0.0:
                drives_section.fail(target, "a gain must not be 0")
            drives[target] = gain
        drives_section.finish()
        if not drives:
            i.fail("drives", "must name at least one actuator with its gain, e.g. { elevator = 1.0 }")
        if any(t in direct for t in drives) and len(drives) > 1:
            i.fail("drives", "a propulsion command (throttle, ...) is driven alone by its input, not "
                             "together with surfaces or another command")
        role = i.get("role", None)
        if role is not None:
            if role not in ROLES:
                i.fail("role", f"must be one of {', '.join(ROLES)}, got {role!r}")
            if role in roles:
                i.fail("role", f"role {role!r} is already the role of input {roles[role]!r}")
            roles[role] = name
        sense = i.number("pilot_sense", default=1.0)
        if sense not in (1.0, -1.0):
            i.fail("pilot_sense", f"must be +1 or -1, got {sense}")
        low, high = _input_range(i, drives, actuators, direct)
        trim = i.get("trim", "free")
        if trim == "free":
            trim = None
        else:
            trim = number(trim, i, "trim")
            if not low <= trim <= high:
                i.fail("trim", f"must be 'free' or a value within {low:g}..{high:g}, got {trim}")
        linear = i.get("linear_model", True)
        if not isinstance(linear, bool):
            i.fail("linear_model", f"must be true or false, got {linear!r}")
        target = next(iter(drives))
        unit = direct[target][2] if target in direct else "rad"
        specs.append(InputSpec(name, unit, low, high, drives, role, sense, trim, linear, i.source()))
        i.finish()
    s.finish()
    registry = ControlRegistry(specs, tuple(actuators))
    for surface in actuators:
        if registry.own_input(surface) is None:
            s.fail("", f"surface {surface!r} needs an input that drives it alone with gain 1 (its "
                       "position command), e.g. " + surface + " = { drives = { " + surface + " = 1.0 }, ... }")
        pilots = [spec.name for spec in specs if spec.role and surface in spec.drives]
        if len(pilots) > 1:
            s.fail(pilots[1], f"surface {surface!r} is driven by two inputs with a role "
                              f"({', '.join(pilots)}); at most one may carry the pilot command")
    for command in direct:
        if not any(command in spec.drives for spec in specs):
            s.fail("", f"the propulsion command {command!r} needs an input, e.g. {command} = "
                       f"{{ drives = {{ {command} = 1.0 }} }}")
    return registry


def _input_range(i: Section, drives: dict, actuators: dict, direct: dict) -> tuple[float, float]:
    """The range of an input in which every actuator it drives stays within its limits."""
    low, high = -math.inf, math.inf
    for target, gain in drives.items():
        if target in direct:
            a_min, a_max = direct[target][0], direct[target][1]
        else:
            a_min, a_max = actuators[target].position_min_rad, actuators[target].position_max_rad
        lo, hi = sorted((a_min / gain, a_max / gain))
        low, high = max(low, lo), min(high, hi)
    if not low < high:
        i.fail("drives", f"no input value keeps every actuator within its limits ({low:g}..{high:g})")
    return low, high


def load_sensors(s: Section) -> Sensors:
    """``[sensors]``: the noise switch, the sample time and the channels given."""
    noise_on = s.quantity("noise_on", "1")
    sample_time = s.quantity("sample_time", "s", positive=True)
    within(s, "sample_time", sample_time.value, *PLAUSIBLE["sample_time"], "s", "sensor sample time")
    note = s.string("note", "")
    channels = {}
    for name in _SENSOR_CHANNELS:
        if not s.has(name):
            continue
        c = s.section(name)
        seed = c.number("seed", minimum=0)
        if seed != int(seed):
            c.fail("seed", f"must be a whole number, got {seed}")
        channels[name] = Sensor(name, c.number("noise_psd", minimum=0.0), c.number("bias"),
                                c.number("scale_factor"), int(seed), c.string("unit"), c.source())
        c.finish()
    s.finish(list(_SENSOR_CHANNELS) + ["noise_on", "sample_time", "note"])
    return Sensors(noise_on.value >= 0.5, sample_time.value, channels, note)
