"""JSBSim scripts (``<runscript>``) that fly an aircraft from a trim with the ``jsbsim`` program.

A script starts from its trimmed initial-condition file (written beside it), sets the trimmed inputs
through the aircraft's own input properties (the direct surface inputs, the throttle), and holds the
airframe frozen (the four integrator selectors at 0) while the propeller spins up to the trimmed
speed: JSBSim cannot set a propeller speed in an initial condition. At ``release_s`` the integrators
go back to second-order Adams-Bashforth (the Python runner's) and the airframe flies; signals
(doublets, steps) are timed from the release. A steady wind (NED) blows from the start (the
initial condition's ground velocity is the trimmed air velocity plus it); JSBSim's own Milspec
Dryden turbulence is switched on at the release. A CSV log of the UMN signals (SI units; the time column
is JSBSim's, the release is at ``release_s``) goes to the folder given by ``--outputpath``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional, Sequence

from lxml import etree

from ..fdm import properties as P
from ..fdm.units import M_PER_FT
from .functions import number_text
from .xmltree import comment, serialize, sub

__all__ = ["ScriptSignal", "ScriptCase", "script_xml", "LOGGED"]

#: (column name, property, factor to SI) of the CSV log
LOGGED = (("V_s_mps", P.AIRSPEED_FPS, M_PER_FT), ("alpha_rad", P.ALPHA_RAD, 1.0),
          ("beta_rad", P.BETA_RAD, 1.0), ("phi_rad", P.ATTITUDE_RAD[0], 1.0),
          ("theta_rad", P.ATTITUDE_RAD[1], 1.0), ("psi_rad", P.ATTITUDE_RAD[2], 1.0),
          ("p_rad_s", P.BODY_RATES_RAD_S[0], 1.0), ("q_rad_s", P.BODY_RATES_RAD_S[1], 1.0),
          ("r_rad_s", P.BODY_RATES_RAD_S[2], 1.0), ("h_m", P.H_AGL_FT, M_PER_FT))
#: the Python runner's integrators (fdm.session.DEFAULT_INTEGRATORS): Adams-Bashforth 2
_RELEASED_INTEGRATOR = 3


@dataclass(frozen=True)
class ScriptSignal:
    """A doublet (+A for duration/2, -A for duration/2) or a step on an input, from ``start_s``
    after the release."""

    kind: str                 # "doublet" or "step"
    input: str
    amplitude: float
    start_s: float
    duration_s: float = 0.0


@dataclass(frozen=True)
class ScriptCase:
    """Everything a script needs, in SI units (the writer converts)."""

    aircraft: str
    name: str
    description: str
    initialize: str                           # <use initialize>: relative to the aircraft folder
    inputs: dict                              # input -> trimmed value
    input_properties: dict                    # input -> the JSBSim properties it writes
    end_s: float
    dt_s: float
    csv_rate_hz: float
    release_s: float = 4.0
    signals: Sequence[ScriptSignal] = ()
    wind_ned_mps: Optional[tuple] = None
    turbulence_w20_mps: Optional[float] = None
    turbulence_severity: int = 3
    logged_extra: Sequence[tuple] = field(default_factory=tuple)   # (column, property, factor)
    #: the generated autopilot engaged at the release: heading_rad (true), altitude_m (above sea
    #: level), airspeed_mps (true) and the trim it holds about (theta_rad, beta_rad, phi_rad, thrust: the
    #: thrust input's trim, None for no airspeed hold); None: off
    autopilot: Optional[dict] = None


def _event(run, name: str, time_s: float, sets: Sequence[tuple]) -> None:
    event = sub(run, "event", name=name)
    sub(event, "condition", f"simulation/sim-time-sec ge {number_text(time_s)}")
    for prop, value in sets:
        sub(event, "set", name=prop, value=number_text(value))


def script_xml(case: ScriptCase) -> bytes:
    """The ``<runscript>`` of ``case``."""
    root = etree.Element("runscript", name=case.name)
    sub(root, "description", case.description)
    sub(root, "use", aircraft=case.aircraft, initialize=case.initialize)
    run = sub(root, "run", start="0", end=number_text(case.end_s), dt=number_text(case.dt_s))
    comment(run, "t = 0: the trimmed inputs, the airframe frozen (integrators 0) while the propeller "
                 f"spins up; released at t = {number_text(case.release_s)} s (Adams-Bashforth 2)")
    trim_sets = [(prop, value) for name, value in case.inputs.items()
                 for prop in case.input_properties[name]]
    if case.wind_ned_mps is not None:   # from the start: the propeller spins up in the trimmed air
        trim_sets += [(prop, v / M_PER_FT) for prop, v in zip(P.WIND_NED_FPS, case.wind_ned_mps)]
    _event(run, "trimmed inputs, airframe frozen", 0.0,
           trim_sets + [(prop, 0) for prop in P.INTEGRATORS])
    release_sets = [(prop, _RELEASED_INTEGRATOR) for prop in P.INTEGRATORS]
    if case.turbulence_w20_mps is not None:
        release_sets += [(P.TURBULENCE_TYPE, P.TURBULENCE_MILSPEC),
                         (P.TURBULENCE_W20_FPS, case.turbulence_w20_mps / M_PER_FT),
                         (P.TURBULENCE_SEVERITY, case.turbulence_severity)]
    if case.autopilot is not None:
        ap = case.autopilot
        release_sets += [(P.AUTOPILOT_TRIM_THETA_RAD, ap["theta_rad"]), (P.AUTOPILOT_TRIM_BETA_RAD, ap["beta_rad"]),
                         (P.AUTOPILOT_TRIM_PHI_RAD, ap["phi_rad"]),
                         (P.AUTOPILOT_HEADING_BUG_DEG, math.degrees(ap["heading_rad"])),
                         (P.AUTOPILOT_TARGET_ALTITUDE_FT, ap["altitude_m"] / M_PER_FT),
                         (P.AUTOPILOT_HEADING_HOLD, 1), (P.AUTOPILOT_ALTITUDE_HOLD, 1)]
        if ap.get("thrust") is not None:
            release_sets += [(P.AUTOPILOT_TRIM_THRUST, ap["thrust"]),
                             (P.AUTOPILOT_TARGET_SPEED_KT, ap["airspeed_mps"] / (1852.0 / 3600.0)),
                             (P.AUTOPILOT_SPEED_HOLD, 1)]
    _event(run, "release" + (", the autopilot engaged" if case.autopilot is not None else ""), case.release_s,
           release_sets)
    for k, s in enumerate(case.signals):
        props = case.input_properties[s.input]
        trim = case.inputs[s.input]
        start = case.release_s + s.start_s
        if s.kind == "step":
            _event(run, f"step {k + 1}: {s.input} {number_text(s.amplitude)}", start,
                   [(prop, trim + s.amplitude) for prop in props])
            continue
        _event(run, f"doublet {k + 1}: {s.input} +{number_text(abs(s.amplitude))}", start,
               [(prop, trim + s.amplitude) for prop in props])
        _event(run, f"doublet {k + 1}: {s.input} -{number_text(abs(s.amplitude))}",
               start + s.duration_s / 2, [(prop, trim - s.amplitude) for prop in props])
        _event(run, f"doublet {k + 1}: {s.input} back to trim", start + s.duration_s,
               [(prop, trim) for prop in props])
    output = sub(root, "output", name=f"{case.name}.csv", type="CSV", rate=number_text(case.csv_rate_hz))
    for column, prop, factor in tuple(LOGGED) + tuple(case.logged_extra):
        if factor == 1.0:
            sub(output, "property", prop, caption=column)
            continue
        f = sub(output, "function", name=f"uavtools/log/{column}")
        product = sub(f, "product")
        sub(product, "property", prop)
        sub(product, "value", factor)
    return serialize(root)
