"""State sets: the UMN state (the plant's own) and the FDC one, and the conversions between them.

* ``umn``: ``phi theta psi p q r u v w Xe Ye Ze`` (+ ``engine_speed`` for an aircraft with a
  propeller state), the order of the UMN ``UAV_NL`` model and of :class:`uavtools.fdm.plant.Plant`;
* ``fdc``: ``V alpha beta p q r psi theta phi xe ye H``, the state of Delft's FDC toolbox (Rauw):
  airspeed, angle of attack and sideslip instead of the body velocity, the Euler angles in the order
  psi theta phi, the position north and east and the altitude ``H = -Ze``;
* ``aerosim``: the UMN states with the height ``h = -Ze`` and the engine speed named ``Omega``, the
  states AeroSim's trim and linearization script prints (longitudinal ``u w q theta h Omega``,
  lateral ``v p r phi psi``).

In still air u v w are the air-relative velocity, so ``u = V cos(alpha) cos(beta)``, ``v = V
sin(beta)``, ``w = V sin(alpha) cos(beta)``. The derivatives follow by the chain rule, and a linear
model ``(A, B, C, D)`` in the UMN states becomes ``(G A G^-1, G B, C G^-1, D)`` with ``G`` the
Jacobian of the conversion at the operating point: exact for a trim, where the body accelerations
vanish (the kinematic states may move: a turn, a climb). Pure numpy; nothing here knows JSBSim.
"""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

from .errors import InputError
from .state import STATE_NAMES

__all__ = ["STATE_SETS", "FDC_STATES", "FDC_DERIVATIVES", "UMN_DERIVATIVES", "fdc_from_umn",
           "umn_from_fdc", "fdc_derivatives", "fdc_jacobian", "state_names", "AEROSIM_RENAME",
           "AEROSIM_UNITS", "aerosim_jacobian", "aerosim_from_umn", "umn_from_aerosim"]

STATE_SETS = ("umn", "fdc", "aerosim")
#: aerosim state set: UMN state -> (its name, factor)
AEROSIM_RENAME = {"Ze": ("h", -1.0), "engine_speed": ("Omega", 1.0)}
AEROSIM_UNITS = {"h": "m", "Omega": "rad/s"}
FDC_STATES = ("V", "alpha", "beta", "p", "q", "r", "psi", "theta", "phi", "xe", "ye", "H")
FDC_DERIVATIVES = tuple(f"{n}dot" for n in FDC_STATES)
UMN_DERIVATIVES = tuple(f"{n}dot" for n in STATE_NAMES)
FDC_UNITS = {"V": "m/s", "alpha": "rad", "beta": "rad", "p": "rad/s", "q": "rad/s", "r": "rad/s",
             "psi": "rad", "theta": "rad", "phi": "rad", "xe": "m", "ye": "m", "H": "m"}


def state_names(state_set: str, umn_names: Sequence[str] = STATE_NAMES) -> tuple[str, ...]:
    """The states of ``state_set`` for a plant whose (UMN) states are ``umn_names``."""
    if state_set == "umn":
        return tuple(umn_names)
    if state_set == "fdc":
        return FDC_STATES + tuple(n for n in umn_names if n not in STATE_NAMES[:12])
    if state_set == "aerosim":
        return tuple(AEROSIM_RENAME.get(n, (n, 1.0))[0] for n in umn_names)
    raise InputError(f"must be one of {', '.join(STATE_SETS)}, not {state_set!r}", field="state_set")


def fdc_from_umn(x: Mapping[str, float]) -> dict[str, float]:
    """The FDC state of a UMN state (still air)."""
    u, v, w = x["u"], x["v"], x["w"]
    V = math.sqrt(u * u + v * v + w * w)
    return {"V": V, "alpha": math.atan2(w, u), "beta": math.asin(v / V) if V > 0 else 0.0,
            "p": x["p"], "q": x["q"], "r": x["r"], "psi": x["psi"], "theta": x["theta"],
            "phi": x["phi"], "xe": x["Xe"], "ye": x["Ye"], "H": -x["Ze"]}


def umn_from_fdc(x: Mapping[str, float]) -> dict[str, float]:
    """The UMN state of an FDC state (still air)."""
    V, alpha, beta = x["V"], x["alpha"], x["beta"]
    return {"phi": x["phi"], "theta": x["theta"], "psi": x["psi"], "p": x["p"], "q": x["q"],
            "r": x["r"], "u": V * math.cos(alpha) * math.cos(beta), "v": V * math.sin(beta),
            "w": V * math.sin(alpha) * math.cos(beta), "Xe": x["xe"], "Ye": x["ye"], "Ze": -x["H"]}


def fdc_derivatives(x: Mapping[str, float], xdot: Mapping[str, float]) -> dict[str, float]:
    """The FDC state derivatives (``Vdot alphadot ... Hdot``) from a UMN state and its derivatives
    (``udot`` ...)."""
    u, v, w = x["u"], x["v"], x["w"]
    ud, vd, wd = xdot["udot"], xdot["vdot"], xdot["wdot"]
    V2 = u * u + v * v + w * w
    V = math.sqrt(V2)
    uw2 = u * u + w * w
    Vdot = (u * ud + v * vd + w * wd) / V
    return {"Vdot": Vdot, "alphadot": (u * wd - w * ud) / uw2,
            "betadot": (V * vd - v * Vdot) / (V * math.sqrt(uw2)),
            "pdot": xdot["pdot"], "qdot": xdot["qdot"], "rdot": xdot["rdot"],
            "psidot": xdot["psidot"], "thetadot": xdot["thetadot"], "phidot": xdot["phidot"],
            "xedot": xdot["Xedot"], "yedot": xdot["Yedot"], "Hdot": -xdot["Zedot"]}


def fdc_jacobian(x: Mapping[str, float], umn_names: Sequence[str] = STATE_NAMES) -> np.ndarray:
    """``G = d x_fdc / d x_umn`` at the UMN state ``x``, rows in :func:`state_names` ``("fdc")``
    order and columns in ``umn_names`` order (extra states, e.g. ``engine_speed``, map to
    themselves)."""
    rows = state_names("fdc", umn_names)
    column = {n: i for i, n in enumerate(umn_names)}
    G = np.zeros((len(rows), len(umn_names)))
    u, v, w = x["u"], x["v"], x["w"]
    V2 = u * u + v * v + w * w
    V = math.sqrt(V2)
    uw2 = u * u + w * w
    uw = math.sqrt(uw2)
    partials = {
        "V": {"u": u / V, "v": v / V, "w": w / V},
        "alpha": {"u": -w / uw2, "w": u / uw2},
        "beta": {"u": -u * v / (V2 * uw), "v": uw / V2, "w": -w * v / (V2 * uw)},
        "p": {"p": 1.0}, "q": {"q": 1.0}, "r": {"r": 1.0}, "psi": {"psi": 1.0},
        "theta": {"theta": 1.0}, "phi": {"phi": 1.0}, "xe": {"Xe": 1.0}, "ye": {"Ye": 1.0},
        "H": {"Ze": -1.0}}
    for i, name in enumerate(rows):
        for state, value in partials.get(name, {name: 1.0}).items():
            G[i, column[state]] = value
    return G


def aerosim_jacobian(umn_names: Sequence[str] = STATE_NAMES) -> np.ndarray:
    """``G = d x_aerosim / d x_umn``: diagonal, -1 for the height."""
    return np.diag([AEROSIM_RENAME.get(n, (n, 1.0))[1] for n in umn_names])


def aerosim_from_umn(x: Mapping[str, float]) -> dict[str, float]:
    """The aerosim-set values of UMN states (or of their derivatives, keyed ``<state>dot``)."""
    out = {}
    for name, value in x.items():
        stem, dot = (name[:-3], "dot") if name.endswith("dot") and name[:-3] in AEROSIM_RENAME else (name, "")
        new, factor = AEROSIM_RENAME.get(stem, (stem, 1.0))
        out[new + dot] = factor * value
    return out


def umn_from_aerosim(x: Mapping[str, float]) -> dict[str, float]:
    """The UMN states of aerosim-set values."""
    back = {new: (old, factor) for old, (new, factor) in AEROSIM_RENAME.items()}
    return {back.get(n, (n, 1.0))[0]: back.get(n, (n, 1.0))[1] * v for n, v in x.items()}
