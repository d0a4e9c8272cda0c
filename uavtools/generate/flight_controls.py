"""The flight-control systems of a generated aircraft, from its input registry.

* ``Systems/external-inputs.xml``: the properties the Python layer writes (all 0 by default, so CLI
  and FlightGear runs are unaffected): the body-axis turbulence rates, the runtime parameters of the
  aerodynamics, and one direct input (rad) per surface-driving input of the registry.
* ``Systems/flight-controls.xml``: per surface, position = servo(pilot command x deflection limit) +
  sum of gain x direct input over the inputs driving it. The pilot path is JSBSim's standard command
  of the role of the (one) input with a role that drives the surface, times its ``pilot_sense`` and
  gain, through a JSBSim actuator with the surface's servo data (for CLI and FlightGear flying); the
  direct inputs bypass it (uavtools models the servo itself).
"""

from __future__ import annotations

import math

from lxml import etree

from ..describe.model import AircraftDescription
from ..fdm import properties as P
from .functions import number_text
from .xmltree import comment, sub

__all__ = ["external_inputs", "flight_controls"]


def _system(d: AircraftDescription, title: str) -> etree._Element:
    return etree.Element("system", name=f"{d.name} {title}")


def _surface_inputs(d: AircraftDescription):
    """The inputs that drive surfaces (they get direct-input properties), in registry order."""
    return [spec for spec in d.inputs if set(spec.drives) <= set(d.actuators)]


def external_inputs(d: AircraftDescription) -> etree._Element:
    """``Systems/external-inputs.xml``."""
    root = _system(d, "external inputs")
    sub(root, "documentation",
        "Inputs the Python layer writes (all 0 by default, so CLI and FlightGear runs are unaffected): "
        "body-axis turbulence rates added to the rates the aerodynamics sees (rad/s, UMN sign), the "
        "runtime parameters of the aerodynamics, and one direct input per surface-driving input of the "
        "description (rad, its signs), which adds gain x value to the surfaces it drives.")
    for prop in P.TURBULENCE_RATE_RAD_S.values():
        sub(root, "property", prop, value="0")
    runtime = {k: v for k, v in d.aerodynamics.parameters.items() if v.runtime}
    if runtime:
        comment(root, "runtime parameters of the aerodynamic model (may be changed while flying)")
    for name, parameter in runtime.items():
        comment(root, f"{name} [{parameter.unit}]: {parameter.source}")
        sub(root, "property", P.parameter(name), value=number_text(parameter.value))
    for spec in _surface_inputs(d):
        sub(root, "property", P.direct_input_rad(spec.name), value="0")
    if d.aerodynamics.uses("alphadot_hat"):
        comment(root, "alphadot of the alphadot terms: JSBSim's own aero/alphadot-rad_sec (0), or "
                      "alphadot-set-rad_sec (1: the plant's evaluation, which solves for alphadot)")
        sub(root, "property", P.ALPHADOT_EXTERNAL, value="0")
        sub(root, "property", P.ALPHADOT_SET_RAD_S, value="0")
    return root


def flight_controls(d: AircraftDescription, autopilot: bool = False) -> etree._Element:
    """``Systems/flight-controls.xml``; with ``autopilot``, the pitch, roll and yaw commands add the
    autopilot's (``ap/<command>-cmd-norm``, :mod:`uavtools.generate.autopilot`)."""
    root = _system(d, "flight controls")
    sub(root, "documentation",
        "Surface position = servo(normalised command x limit) + direct inputs (rad). The servo on the "
        "normalised path is JSBSim's actuator (lag = 2 pi BW, rate limit, clip), for CLI and FlightGear "
        "flying; the direct inputs bypass it (uavtools models the UMN servo itself). Signs (UMN): "
        "elevator +TED, rudder +TEL, ailerons and flaps +TED; aileron-cmd-norm +1 rolls right.")
    summed = set()
    surface_inputs = _surface_inputs(d)
    for name, actuator in d.actuators.items():
        channel = sub(root, "channel", name=name)
        stem = P.surface_stem(name)
        pilot = next((spec for spec in surface_inputs if spec.role in P.PILOT_COMMAND
                      and name in spec.drives), None)
        position_inputs = []
        if pilot is not None:
            command, command_prop, trim_prop, (low, high) = P.PILOT_COMMAND[pilot.role]
            norm_sum = f"fcs/{command}-cmd-sum-norm"
            if command not in summed:  # shared by the surfaces the command drives
                s = sub(channel, "summer", name=f"{command}-cmd-sum-norm")
                sub(s, "input", command_prop)
                if trim_prop:
                    sub(s, "input", trim_prop)
                if autopilot and pilot.role in ("pitch", "roll", "yaw"):
                    sub(s, "input", P.autopilot_command_norm(command))
                clip = sub(s, "clipto")
                sub(clip, "min", low)
                sub(clip, "max", high)
                summed.add(command)
            # a full pilot command moves the input to the end of its range in the pilot's sense
            full = pilot.maximum if pilot.pilot_sense > 0 else -pilot.minimum
            g = sub(channel, "pure_gain", name=f"{stem}-norm-cmd-rad")
            sub(g, "input", norm_sum)
            sub(g, "gain", pilot.pilot_sense * pilot.drives[name] * full)
            a = sub(channel, "actuator", name=f"{stem}-servo-rad")
            comment(a, f"{actuator.source}")
            sub(a, "input", f"fcs/{stem}-norm-cmd-rad")
            if math.isfinite(actuator.bandwidth_hz):      # else: no servo dynamics, only the clip
                sub(a, "lag", 2.0 * math.pi * actuator.bandwidth_hz)
                sub(a, "rate_limit", actuator.rate_limit_rad_s)
            clip = sub(a, "clipto")
            sub(clip, "min", actuator.position_min_rad)
            sub(clip, "max", actuator.position_max_rad)
            position_inputs.append(f"fcs/{stem}-servo-rad")
        for spec in surface_inputs:
            gain = spec.drives.get(name)
            if gain is None:
                continue
            if abs(gain) == 1.0:
                position_inputs.append(("-" if gain < 0 else "") + P.direct_input_rad(spec.name))
                continue
            g = sub(channel, "pure_gain", name=f"{stem}-{spec.name.replace('_', '-')}-rad")
            sub(g, "input", P.direct_input_rad(spec.name))
            sub(g, "gain", gain)
            position_inputs.append(f"fcs/{stem}-{spec.name.replace('_', '-')}-rad")
        s = sub(channel, "summer", name=f"{stem}-position")
        for prop in position_inputs:
            sub(s, "input", prop)
        sub(s, "output", P.surface_position_rad(name))
        n = sub(channel, "pure_gain", name=f"{stem}-position-norm")
        sub(n, "input", P.surface_position_rad(name))
        sub(n, "gain", 1.0 / max(actuator.position_max_rad, -actuator.position_min_rad))
        sub(n, "output", P.surface_position_norm(name))
    if "aileron" in d.actuators and not {"l_aileron", "r_aileron"} & set(d.actuators):
        # one aileron deflection for both wings (the Beaver's deltaa: + rolls left wing down, the
        # right aileron down): FlightGear animates the left and the right one
        channel = sub(root, "channel", name="aileron-sides")
        for side, gain in (("left", -1.0), ("right", 1.0)):
            g = sub(channel, "pure_gain", name=f"{side}-aileron-position-norm")
            sub(g, "input", P.surface_position_norm("aileron"))
            sub(g, "gain", gain)
            sub(g, "output", P.surface_position_norm(f"{side[0]}_aileron"))
    flaps = d.inputs.by_role("flap")
    flap_surfaces = [s for s in d.inputs[flaps].drives if s in d.actuators] if flaps else []
    if len(flap_surfaces) > 1:
        channel = sub(root, "channel", name="flap-mean")
        f = sub(channel, "fcs_function", name="flap-mean-position")
        fn = sub(f, "function")
        product = sub(fn, "product")
        sub(product, "value", 1.0 / len(flap_surfaces))
        s = sub(product, "sum")
        for surface in flap_surfaces:
            sub(s, "property", P.surface_position_rad(surface))
        sub(f, "output", P.FLAP_POS_RAD)
        first = d.actuators[flap_surfaces[0]]
        n = sub(channel, "pure_gain", name="flap-mean-position-norm")
        sub(n, "input", P.FLAP_POS_RAD)
        sub(n, "gain", 1.0 / max(first.position_max_rad, -first.position_min_rad))
        sub(n, "output", P.FLAP_POS_NORM)
    return root
