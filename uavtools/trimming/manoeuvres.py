"""Named trim targets for the standard manoeuvres (UMN setup alternatives and the FDC ACTRIM cases).

Each helper returns a plain target mapping for :func:`uavtools.trim`. SI units, radians; every
helper takes ``**extra`` fields (``h``, ``psi``, held inputs, ...) that pass into the target.
"""

from __future__ import annotations

from typing import Optional

from ..errors import InputError

__all__ = ["straight_and_level", "climb", "level_turn", "climbing_turn", "sideslip", "pull_up",
           "steady_roll", "skidding_turn"]

_COMMON = """
    V_s : float
        True airspeed, m/s."""
_EXTRA = """
    **extra : float or None
        Further target fields (``h``, ``psi``, held inputs, ...).

    Returns
    -------
    dict
        The target."""


def _doc(summary: str, fields: str = "") -> str:
    return f"{summary}\n\n    Parameters\n    ----------{_COMMON}{fields}{_EXTRA}\n    "


def straight_and_level(V_s: float, **extra) -> dict:
    return {"V_s": V_s, "gamma": 0.0, **extra}


def climb(V_s: float, gamma: float, **extra) -> dict:
    return {"V_s": V_s, "gamma": gamma, **extra}


def level_turn(V_s: float, psidot: float, **extra) -> dict:
    return {"V_s": V_s, "gamma": 0.0, "psidot": psidot, **extra}


def climbing_turn(V_s: float, gamma: float, psidot: float, **extra) -> dict:
    return {"V_s": V_s, "gamma": gamma, "psidot": psidot, **extra}


def sideslip(V_s: float, beta: float, **extra) -> dict:
    return {"V_s": V_s, "gamma": 0.0, "beta": beta, **extra}


def pull_up(V_s: float, thetadot: Optional[float] = None, q: Optional[float] = None,
            **extra) -> dict:
    if (thetadot is None) == (q is None):
        raise InputError("give exactly one of thetadot and q", field="pull_up")
    return {"V_s": V_s, "gamma": 0.0, **({"thetadot": thetadot} if q is None else {"q": q}), **extra}


def steady_roll(V_s: float, phidot: Optional[float] = None, p: Optional[float] = None,
                **extra) -> dict:
    if (phidot is None) == (p is None):
        raise InputError("give exactly one of phidot and p", field="steady_roll")
    return {"V_s": V_s, "gamma": 0.0, **({"phidot": phidot} if p is None else {"p": p}), **extra}


def skidding_turn(V_s: float, psidot: float, beta: float, **extra) -> dict:
    return {"V_s": V_s, "gamma": 0.0, "psidot": psidot, "beta": beta, **extra}


_GAMMA = """
    gamma : float
        Flight-path angle, rad (> 0 climbing)."""
_PSIDOT = """
    psidot : float
        Turn rate, rad/s (> 0 to the right)."""
_BETA = """
    beta : float
        Sideslip angle, rad."""
straight_and_level.__doc__ = _doc("Wings-level flight, gamma = 0.") + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.straight_and_level(17.0, h=300.0)
    {'V_s': 17.0, 'gamma': 0.0, 'h': 300.0}
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0, h=300.0))
    >>> print(f"h {result.state['h']:.3f} m, level: {abs(result.state['gamma']) < 1e-9}")
    h 300.000 m, level: True
    """
climb.__doc__ = _doc("Straight climb (gamma > 0) or descent (gamma < 0).", _GAMMA) + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.climb(17.0, 0.05)
    {'V_s': 17.0, 'gamma': 0.05}
    >>> result = ut.trim("UltraStick25e", ut.climb(17.0, 0.05))
    >>> print(f"gamma {result.state['gamma']:.4f} rad, throttle {result.inputs['throttle']:.3f}")
    gamma 0.0500 rad, throttle 0.657
    """
level_turn.__doc__ = _doc("Coordinated (beta = 0) level turn.", _PSIDOT) + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.level_turn(17.0, 0.2)
    {'V_s': 17.0, 'gamma': 0.0, 'psidot': 0.2}
    >>> result = ut.trim("UltraStick25e", ut.level_turn(17.0, 0.2))
    >>> print(f"bank {result.state['phi']:.3f} rad, coordinated: {abs(result.state['beta']) < 1e-9}")
    bank 0.333 rad, coordinated: True
    """
climbing_turn.__doc__ = _doc("Coordinated helical climb or descent.", _GAMMA + _PSIDOT) + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.climbing_turn(17.0, 0.05, 0.2)
    {'V_s': 17.0, 'gamma': 0.05, 'psidot': 0.2}
    >>> ut.trim("UltraStick25e", ut.climbing_turn(17.0, 0.05, 0.2)).converged
    True
    """
sideslip.__doc__ = _doc("Steady-heading sideslip: rudder against aileron, wing down, psidot = 0.",
                        _BETA) + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.sideslip(17.0, 0.05)
    {'V_s': 17.0, 'gamma': 0.0, 'beta': 0.05}
    >>> result = ut.trim("UltraStick25e", ut.sideslip(17.0, 0.05))
    >>> print(f"rudder {result.inputs['rudder']:.3f} rad, bank {result.state['phi']:.3f} rad")
    rudder 0.019 rad, bank 0.066 rad
    """
pull_up.__doc__ = _doc(
    "Steady pull-up (> 0) or push-over (< 0) at the instant the flight path is level; give one of "
    "``thetadot`` and ``q``.", """
    thetadot : float, optional
        Pitch-attitude rate, rad/s.
    q : float, optional
        Body pitch rate, rad/s.""") + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.pull_up(17.0, q=0.1)
    {'V_s': 17.0, 'gamma': 0.0, 'q': 0.1}
    >>> ut.pull_up(17.0)
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: pull_up: give exactly one of thetadot and q
    """
steady_roll.__doc__ = _doc(
    "Steady roll through wings level, gamma = 0; give one of ``phidot`` and ``p``.", """
    phidot : float, optional
        Bank-angle rate, rad/s.
    p : float, optional
        Body roll rate, rad/s.""") + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.steady_roll(17.0, p=0.2)
    {'V_s': 17.0, 'gamma': 0.0, 'p': 0.2}
    """
skidding_turn.__doc__ = _doc("FDC 'skidding turn': a level turn with a prescribed sideslip.",
                             _PSIDOT + _BETA) + """
    Examples
    --------
    >>> import uavtools as ut
    >>> ut.skidding_turn(17.0, 0.2, 0.02)
    {'V_s': 17.0, 'gamma': 0.0, 'psidot': 0.2, 'beta': 0.02}
    """
