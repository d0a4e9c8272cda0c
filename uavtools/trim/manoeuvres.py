"""Named trim targets for the standard manoeuvres (UMN setup alternatives and the FDC ACTRIM cases).

Each helper returns a plain target mapping for :func:`uavtools.trim.trim`; extra fields (``h``,
``psi``, fixed inputs, ...) pass through ``**extra``. SI units, radians.
"""

from __future__ import annotations

from typing import Optional

__all__ = ["straight_and_level", "climb", "level_turn", "climbing_turn", "sideslip", "pull_up",
           "steady_roll", "skidding_turn"]


def straight_and_level(V_s: float, **extra) -> dict:
    """Wings-level flight at airspeed ``V_s`` (m/s), gamma = 0."""
    return {"V_s": V_s, "gamma": 0.0, **extra}


def climb(V_s: float, gamma: float, **extra) -> dict:
    """Straight climb (gamma > 0) or descent (gamma < 0) at ``V_s``; gamma in rad."""
    return {"V_s": V_s, "gamma": gamma, **extra}


def level_turn(V_s: float, psidot: float, **extra) -> dict:
    """Coordinated level turn (beta = 0) at turn rate ``psidot`` (rad/s, > 0 to the right)."""
    return {"V_s": V_s, "gamma": 0.0, "psidot": psidot, **extra}


def climbing_turn(V_s: float, gamma: float, psidot: float, **extra) -> dict:
    """Coordinated helical climb or descent: flight-path angle ``gamma`` and turn rate ``psidot``."""
    return {"V_s": V_s, "gamma": gamma, "psidot": psidot, **extra}


def sideslip(V_s: float, beta: float, **extra) -> dict:
    """Steady-heading sideslip at ``beta`` (rad): rudder against aileron, wing down, psidot = 0."""
    return {"V_s": V_s, "gamma": 0.0, "beta": beta, **extra}


def pull_up(V_s: float, thetadot: Optional[float] = None, q: Optional[float] = None,
            **extra) -> dict:
    """Steady pull-up (> 0) or push-over (< 0) through level flight: ``thetadot`` or ``q`` (rad/s).

    The snapshot where the flight path is horizontal (gamma = 0) with the pitch rate held.
    """
    if (thetadot is None) == (q is None):
        raise ValueError("pull_up: give exactly one of thetadot and q")
    return {"V_s": V_s, "gamma": 0.0, **({"thetadot": thetadot} if q is None else {"q": q}), **extra}


def steady_roll(V_s: float, phidot: Optional[float] = None, p: Optional[float] = None,
                **extra) -> dict:
    """Steady roll at ``phidot`` or ``p`` (rad/s) through wings level, gamma = 0."""
    if (phidot is None) == (p is None):
        raise ValueError("steady_roll: give exactly one of phidot and p")
    return {"V_s": V_s, "gamma": 0.0, **({"phidot": phidot} if p is None else {"p": p}), **extra}


def skidding_turn(V_s: float, psidot: float, beta: float, **extra) -> dict:
    """FDC "skidding turn": level turn at ``psidot`` with a prescribed sideslip ``beta`` (rad)."""
    return {"V_s": V_s, "gamma": 0.0, "psidot": psidot, "beta": beta, **extra}
