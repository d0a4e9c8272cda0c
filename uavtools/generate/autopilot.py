"""The autopilot as a JSBSim system (``Systems/autopilot.xml``) for the aircraft that have autopilot
gains (:mod:`uavtools.describe.autopilot`): the heading, altitude and airspeed hold and select of
:mod:`uavtools.control.autopilot`, with its gains and limits, for the ``jsbsim`` program and
FlightGear.

Driven by properties: FlightGear's ``/autopilot/settings/heading-bug-deg`` (true heading) and
``/autopilot/settings/target-altitude-ft`` (above sea level) and ``/autopilot/settings/target-speed-kt``
(true airspeed), uavtools' switches ``/autopilot/uavtools/heading-hold``, ``altitude-hold`` and
``speed-hold`` (0 or 1: each channel runs only when on), and the trim the loops hold about,
``/autopilot/uavtools/trim-theta-rad``, ``trim-beta-rad`` and ``trim-thrust`` (a script from a trim
sets them; ``uavtools script --autopilot``). The airspeed channel writes the thrust input's own
property (trim + PI within its range) while it runs. Its
outputs are normalised commands ``ap/elevator-cmd-norm``, ``ap/aileron-cmd-norm``,
``ap/rudder-cmd-norm`` that the flight controls add to the pilot's (as JSBSim's own c172x does),
through the surfaces' JSBSim servos.

The loops, as in Python (perturbations of the trim, ``Δ``)::

    phi_ref  = phi_trim + k_psi atan2(sin e, cos e), e = bug - psi, the turn within +-bank_max, at
               most bank_rate_max
    Δroll    = PI_phi(phi_ref - phi) - k_p p                      within +-surface_max
    Δyaw     = -k_r s/(s + a) r + PI_beta(beta_trim - beta)        within +-surface_max
    hdot_ref = a/(s + a) k_h (h_target - h)  within +-vs_max, changing at most vertical_acceleration_max
    theta_ref = theta_trim + PI_vs(hdot_ref - hdot)               within +-pitch_max of the trim
    Δpitch   = PI_theta(theta_ref - theta) - k_q q                within +-surface_max

    Δthrust  = PI_V(V_target - V)                                 within the input's range

JSBSim integrates its PI terms at its own rate with no sensor delay and without the Python law's
conditional anti-windup; the VOR and ILS modes stay in Python (they need the receiver: the ``jsbsim``
program has no radio). Switched off, a channel's commands go to 0 (the airspeed channel leaves the
thrust input where it last put it, as an autothrottle does) and its integrators keep their state:
engaging again resumes them.
"""

from __future__ import annotations

import math
from typing import Mapping

from lxml import etree

from ..describe.model import AircraftDescription
from ..fdm import properties as P
from ..fdm.units import M_PER_FT
from .interface_file import input_properties
from .xmltree import sub

__all__ = ["autopilot_system", "autopilot_thrust_system", "AUTOPILOT_SYSTEM", "AUTOPILOT_THRUST_SYSTEM"]

AUTOPILOT_SYSTEM, AUTOPILOT_THRUST_SYSTEM = "autopilot", "autopilot-thrust"
#: ft/s per knot
KT_TO_FPS = 1852.0 / 3600.0 / M_PER_FT
#: how fast a rate-limited command (the bank, the climb) closes on its target where the limit does
#: not hold it, 1/s
SLEW_RAD_S = 50.0


def _norm_gain(d: AircraftDescription, role: str) -> float:
    """rad of the role's input per unit of its normalised pilot command (the flight controls' gain)."""
    spec = d.inputs[d.inputs.by_role(role)]
    full = spec.maximum if spec.pilot_sense > 0 else -spec.minimum
    return spec.pilot_sense * full


def _gain(channel, name: str, source: str, gain: float, low=None, high=None, output=None):
    g = sub(channel, "pure_gain", name=P.autopilot_signal(name))
    sub(g, "input", source)
    sub(g, "gain", repr(float(gain)))
    if low is not None:
        clip = sub(g, "clipto")
        sub(clip, "min", repr(float(low)))
        sub(clip, "max", repr(float(high)))
    if output:
        sub(g, "output", output)
    return P.autopilot_signal(name)


def _summer(channel, name: str, inputs, low=None, high=None) -> str:
    s = sub(channel, "summer", name=P.autopilot_signal(name))
    for prop in inputs:
        sub(s, "input", prop)
    if low is not None:
        clip = sub(s, "clipto")
        sub(clip, "min", repr(float(low)))
        sub(clip, "max", repr(float(high)))
    return P.autopilot_signal(name)


def _slewed(channel, name: str, source: str, rate: float) -> str:
    """``source`` followed at most at ``rate`` per second: the rate is the gap times
    :data:`SLEW_RAD_S`, limited (JSBSim's actuator would jump to its input the first time its
    channel runs)."""
    gap = _summer(channel, f"{name}-gap", (source, f"-{P.autopilot_signal(name)}"))
    slew = _gain(channel, f"{name}-rate", gap, SLEW_RAD_S, -rate, rate)
    i = sub(channel, "integrator", name=P.autopilot_signal(name))
    sub(i, "input", slew)
    sub(i, "c1", "1.0")
    return P.autopilot_signal(name)


def _pi(channel, name: str, source: str, k: float, w_i: float) -> str:
    p = sub(channel, "pid", name=P.autopilot_signal(name))
    sub(p, "input", source)
    sub(p, "kp", repr(float(k)))
    sub(p, "ki", repr(float(k * w_i)))
    sub(p, "kd", "0.0")
    return P.autopilot_signal(name)


def autopilot_system(d: AircraftDescription, gains: Mapping[str, Mapping[str, float]],
                     limits: Mapping[str, float]) -> etree._Element:
    """``Systems/autopilot.xml`` of aircraft ``d`` with its autopilot ``gains`` and ``limits``."""
    root = etree.Element("system", name=f"{d.name} autopilot")
    sub(root, "documentation",
        "Heading and altitude hold and select of uavtools.control.autopilot (gains designed on the linear "
        "model, uavtools/describe/data/autopilot/gains.toml). Set /autopilot/settings/heading-bug-deg (true) "
        "and target-altitude-ft (above sea level), /autopilot/uavtools/trim-theta-rad and trim-beta-rad "
        "(the trim), then /autopilot/uavtools/heading-hold and altitude-hold to 1.")
    for prop, value in ((P.AUTOPILOT_HEADING_BUG_DEG, 0.0), (P.AUTOPILOT_TARGET_ALTITUDE_FT, 0.0),
                        (P.AUTOPILOT_HEADING_HOLD, 0.0), (P.AUTOPILOT_ALTITUDE_HOLD, 0.0),
                        (P.AUTOPILOT_TRIM_THETA_RAD, 0.0), (P.AUTOPILOT_TRIM_BETA_RAD, 0.0),
                        (P.AUTOPILOT_TRIM_PHI_RAD, 0.0),
                        (P.AUTOPILOT_TARGET_SPEED_KT, 0.0), (P.AUTOPILOT_SPEED_HOLD, 0.0),
                        (P.AUTOPILOT_TRIM_THRUST, 0.0)):
        sub(root, "property", prop, value=repr(value))
    surface = limits["surface_rad"]
    phi, theta, psi = P.ATTITUDE_RAD
    p, q, r = P.BODY_RATES_RAD_S
    # lateral: heading -> bank -> aileron, the yaw damper and the sideslip -> rudder
    lateral = sub(root, "channel", name="autopilot heading", execute=P.AUTOPILOT_HEADING_HOLD)
    f = sub(lateral, "fcs_function", name=P.autopilot_signal("heading-deviation-rad"))
    fn = sub(f, "function")
    atan2 = sub(fn, "atan2")
    for trig in ("sin", "cos"):
        t = sub(atan2, trig)
        diff = sub(t, "difference")
        prod = sub(diff, "product")
        sub(prod, "property", P.AUTOPILOT_HEADING_BUG_DEG)
        sub(prod, "value", repr(math.pi / 180.0))
        sub(diff, "property", psi)
    g = gains["heading"]
    bank = limits["bank_rad"]
    turn = _gain(lateral, "bank-cmd-turn-rad", P.autopilot_signal("heading-deviation-rad"), g["k"], -bank, bank)
    unlimited = _summer(lateral, "bank-cmd-unlimited-rad", (P.AUTOPILOT_TRIM_PHI_RAD, turn))
    _slewed(lateral, "bank-cmd-rad", unlimited, limits["bank_rate_rad_s"])
    error = _summer(lateral, "bank-deviation-rad", (P.autopilot_signal("bank-cmd-rad"), f"-{phi}"))
    roll_pi = _pi(lateral, "roll-pi", error, gains["roll"]["k"], gains["roll"]["w_i"])
    damping = _gain(lateral, "roll-rate-feedback", p, -gains["roll_rate"]["k"])
    delta = _summer(lateral, "roll-delta-rad", (roll_pi, damping), -surface, surface)
    _gain(lateral, "roll-cmd-raw-norm", delta, 1.0 / _norm_gain(d, "roll"))
    if d.inputs.by_role("yaw") is not None:
        w = sub(lateral, "washout_filter", name=P.autopilot_signal("yaw-rate-washout"))
        sub(w, "input", r)
        sub(w, "c1", repr(float(gains["yaw_damper"]["a"])))
        damper = _gain(lateral, "yaw-damper-rad", P.autopilot_signal("yaw-rate-washout"), -gains["yaw_damper"]["k"])
        slip = _summer(lateral, "sideslip-deviation-rad", (P.AUTOPILOT_TRIM_BETA_RAD, f"-{P.BETA_RAD}"))
        slip_pi = _pi(lateral, "sideslip-pi", slip, gains["sideslip"]["k"], gains["sideslip"]["w_i"])
        yaw = _summer(lateral, "yaw-delta-rad", (damper, slip_pi), -surface, surface)
        _gain(lateral, "yaw-cmd-raw-norm", yaw, 1.0 / _norm_gain(d, "yaw"))
    # longitudinal: altitude -> vertical speed -> pitch -> elevator (ft and ft/s in JSBSim)
    vertical = sub(root, "channel", name="autopilot altitude", execute=P.AUTOPILOT_ALTITUDE_HOLD)
    vs_fps = limits["vertical_speed_mps"] / M_PER_FT
    altitude_error = _summer(vertical, "altitude-deviation-ft", (P.AUTOPILOT_TARGET_ALTITUDE_FT, f"-{P.H_SL_FT}"))
    target = _gain(vertical, "climb-target-fps", altitude_error, gains["altitude"]["k"], -vs_fps, vs_fps)
    lag = sub(vertical, "lag_filter", name=P.autopilot_signal("climb-filtered-fps"))
    sub(lag, "input", target)
    sub(lag, "c1", repr(float(gains["altitude"]["a"])))
    climb = _slewed(vertical, "climb-cmd-fps", P.autopilot_signal("climb-filtered-fps"),
                    limits["vertical_acceleration_mps2"] / M_PER_FT)
    climb_error = _summer(vertical, "climb-deviation-fps", (climb, f"-{P.H_DOT_FPS}"))
    vs = gains["vertical_speed"]
    # rad per m/s -> rad per ft/s
    vs_pi = _pi(vertical, "pitch-cmd-pi", climb_error, vs["k"] * M_PER_FT, vs["w_i"])
    pitch_limit = limits["pitch_rad"]
    pitch_delta = _gain(vertical, "pitch-cmd-delta-rad", vs_pi, 1.0, -pitch_limit, pitch_limit)
    pitch_cmd = _summer(vertical, "pitch-cmd-rad", (P.AUTOPILOT_TRIM_THETA_RAD, pitch_delta))
    pitch_error = _summer(vertical, "pitch-deviation-rad", (pitch_cmd, f"-{theta}"))
    pitch_pi = _pi(vertical, "pitch-pi", pitch_error, gains["pitch"]["k"], gains["pitch"]["w_i"])
    pitch_damping = _gain(vertical, "pitch-rate-feedback", q, -gains["pitch_rate"]["k"])
    elevator = _summer(vertical, "pitch-delta-rad", (pitch_pi, pitch_damping), -surface, surface)
    _gain(vertical, "pitch-cmd-raw-norm", elevator, 1.0 / _norm_gain(d, "pitch"))
    # what the flight controls add: each command while its channel is engaged, 0 once it is not
    # (a channel switched off stops and holds its last values)
    outputs = sub(root, "channel", name="autopilot outputs")
    for role, hold in (("roll", P.AUTOPILOT_HEADING_HOLD), ("yaw", P.AUTOPILOT_HEADING_HOLD),
                       ("pitch", P.AUTOPILOT_ALTITUDE_HOLD)):
        if d.inputs.by_role(role) is None:
            continue
        f = sub(outputs, "fcs_function", name=P.autopilot_signal(f"{role}-cmd-norm"))
        prod = sub(sub(f, "function"), "product")
        sub(prod, "property", P.autopilot_signal(f"{role}-cmd-raw-norm"))
        sub(prod, "property", hold)
        sub(f, "output", P.autopilot_command_norm(P.PILOT_COMMAND[role][0]))
    return root


def autopilot_thrust_system(d: AircraftDescription, gains: Mapping[str, Mapping[str, float]]):
    """``Systems/autopilot-thrust.xml``: the airspeed (true) by the thrust input, trim + PI within the
    input's range, written to the input's own property while the channel runs (it replaces the
    script's or the pilot's value). Loaded after the propulsion systems, which declare that property
    with its default; None for an aircraft without a thrust input."""
    thrust = d.inputs.by_role("thrust")
    if thrust is None or "airspeed" not in gains:
        return None
    root = etree.Element("system", name=f"{d.name} autopilot thrust")
    sub(root, "documentation", "The airspeed hold of the autopilot (Systems/autopilot.xml declares its settings).")
    spec = d.inputs[thrust]
    speed = sub(root, "channel", name="autopilot airspeed", execute=P.AUTOPILOT_SPEED_HOLD)
    f = sub(speed, "fcs_function", name=P.autopilot_signal("airspeed-deviation-fps"))
    diff = sub(sub(f, "function"), "difference")
    prod = sub(diff, "product")
    sub(prod, "property", P.AUTOPILOT_TARGET_SPEED_KT)
    sub(prod, "value", repr(KT_TO_FPS))
    sub(diff, "property", P.AIRSPEED_FPS)
    g = gains["airspeed"]
    speed_pi = _pi(speed, "thrust-pi", P.autopilot_signal("airspeed-deviation-fps"), g["k"] * M_PER_FT, g["w_i"])
    command = _summer(speed, "thrust-cmd", (P.AUTOPILOT_TRIM_THRUST, speed_pi), spec.minimum, spec.maximum)
    for prop in input_properties(d)[thrust]:
        _gain(speed, f"thrust-out-{prop.rsplit('/', 1)[-1]}", command, 1.0, output=prop)
    return root
