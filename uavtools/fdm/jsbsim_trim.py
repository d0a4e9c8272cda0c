"""JSBSim's own trim (``FGTrim`` through ``simulation/do_simple_trim``), as an independent reference.

Used by the tests and the trim benchmark to compare with :func:`uavtools.trim`. JSBSim trims one
axis at a time: alpha, throttle and pitch trim (longitudinal), plus phi, aileron and rudder (full),
or with a turn rate g tan(phi) / V (turn mode). Its tolerances are 1e-3 ft/s^2 on the body
accelerations and 1e-4 rad/s^2 on the angular ones (``../shared/notes/jsbsim-1.3.3-facts.md``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Mapping

import jsbsim

from ..errors import InputError
from . import properties as P
from .engines import jsbsim_engine_kinds, start_engines
from .session import Session
from .units import M_PER_FT

__all__ = ["JSBSimTrim", "jsbsim_trim", "JSBSIM_TRIM_TOLERANCE", "TRIM_MODE"]

#: FGTrim's convergence tolerances in SI: body accelerations m/s^2, angular accelerations rad/s^2
JSBSIM_TRIM_TOLERANCE = {"udot": 1e-3 * M_PER_FT, "vdot": 1e-3 * M_PER_FT, "wdot": 1e-3 * M_PER_FT,
                         "pdot": 1e-4, "qdot": 1e-4, "rdot": 1e-4}
TRIM_MODE = {"longitudinal": 0, "full": 1, "turn": 5}
_G = 9.80665


@dataclass(frozen=True)
class JSBSimTrim:
    """Outcome of one JSBSim trim.

    Attributes
    ----------
    success : bool
    wall_time_s : float
    mode : str
    values : dict
        After a success: ``alpha beta phi theta V_s gamma engine_speed`` (rad, m/s, rad/s),
        ``throttle`` (command), ``pitch_trim``/``elevator_norm`` (normalised command),
        ``elevator_position`` (rad), ``aileron_norm``, ``rudder_norm`` and the accelerations
        ``udot vdot wdot`` (m/s^2), ``pdot qdot rdot`` (rad/s^2).
    message : str
    """

    success: bool
    wall_time_s: float
    mode: str
    values: dict
    message: str = ""


def jsbsim_trim(session: Session, target: Mapping[str, float], *, latitude: float = 0.0,
                longitude: float = 0.0) -> JSBSimTrim:
    """Run JSBSim's trim on ``session``.

    The mode is ``turn`` when ``psidot`` is non-zero (with the bank g tan(phi) / V = psidot as its
    input), otherwise ``full``.

    Parameters
    ----------
    session : Session
        An open FDM; its state is changed.
    target : mapping
        ``V_s`` (required), ``gamma``, ``h``, ``psi``, ``beta``, ``psidot`` (SI, rad); other fields
        are not JSBSim trim options and raise ``InputError``.
    latitude, longitude : float
        Geodetic position, rad.

    Returns
    -------
    JSBSimTrim
    """
    allowed = {"V_s", "gamma", "h", "psi", "beta", "psidot"}
    extra = set(target) - allowed
    if extra:
        raise InputError(f"not a JSBSim trim option (allowed: "
                         f"{', '.join(sorted(allowed))})", field=', '.join(sorted(extra)))
    f = session.fdm
    session.activate()
    V = float(target["V_s"])
    psidot = float(target.get("psidot", 0.0))
    mode = "turn" if psidot else "full"
    # JSBSim's models as loaded (full tanks, filters at rest), as a fresh JSBSim trims: a run
    # before on the same session would otherwise have burned fuel (stock aircraft do not hold it)
    f.reset_to_initial_conditions(2)
    f[P.IC["latitude_rad"]] = latitude
    f[P.IC["longitude_rad"]] = longitude
    f[P.IC[session.height_ic_key]] = float(target.get("h", 100.0)) / M_PER_FT
    f[P.IC["psi_rad"]] = float(target.get("psi", 0.0))
    f[P.IC["phi_rad"]] = math.atan(psidot * V / _G) if psidot else 0.0
    f[P.IC["airspeed_fps"]] = V / M_PER_FT
    f[P.IC["beta_rad"]] = float(target.get("beta", 0.0))
    f[P.IC["gamma_rad"]] = float(target.get("gamma", 0.0))
    for name in ("p_rad_s", "q_rad_s", "r_rad_s"):
        f[P.IC[name]] = 0.0
    if any(kind != "electric_engine" for kind in jsbsim_engine_kinds(session)):
        # combustion engines run, as JSBSim's trim expects (an electric engine needs no start),
        # started once JSBSim's models have seen the IC: started before any pass, the c310's
        # pistons stall at once
        f.run_ic()
        start_engines(f)
    f.run_ic()
    started = time.perf_counter()
    try:
        f[P.DO_SIMPLE_TRIM] = TRIM_MODE[mode]
        success, message = True, ""
    except jsbsim.TrimFailureError as exc:
        success, message = False, str(exc) or "Trim Failed"
    elapsed = time.perf_counter() - started
    values = {}
    if success:
        pitch, roll, yaw = (P.PILOT_COMMAND[role] for role in ("pitch", "roll", "yaw"))
        values = {
            "alpha": f[P.ALPHA_RAD], "beta": f[P.BETA_RAD], "phi": f[P.ATTITUDE_RAD[0]],
            "theta": f[P.ATTITUDE_RAD[1]], "V_s": f[P.AIRSPEED_FPS] * M_PER_FT,
            "gamma": f[P.GAMMA_RAD],
            "engine_speed": (f[P.PROPELLER_RPM] * math.pi / 30.0
                             if f.get_property_manager().hasNode(P.PROPELLER_RPM) else 0.0),
            "throttle": (f[P.THROTTLE_CMD] if f.get_property_manager().hasNode(P.THROTTLE_CMD)
                         else None),
            "pitch_trim": f[pitch[2]],
            "elevator_norm": f[pitch[2]] + f[pitch[1]],
            "elevator_position": f[P.surface_position_rad("elevator")],
            "aileron_norm": f[roll[2]] + f[roll[1]],
            "rudder_norm": f[yaw[2]] + f[yaw[1]],
        }
        for name, prop in zip(("udot", "vdot", "wdot"), P.BODY_ACCEL_FPS2):
            values[name] = f[prop] * M_PER_FT
        for name, prop in zip(("pdot", "qdot", "rdot"), P.ANGULAR_ACCEL_RAD_S2):
            values[name] = f[prop]
    return JSBSimTrim(success, elapsed, mode, values, message)
