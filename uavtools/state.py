"""The flight state, inputs and outputs in the UMN order, SI units and radians.

This is the vocabulary the numeric core (trim, linearization, simulation) shares; the inputs are
each aircraft's own (its registry, :mod:`uavtools.describe.input_registry`). Nothing here knows about
JSBSim; :mod:`uavtools.fdm.plant` maps it onto JSBSim properties.

State vector (UMN ``UAV_NL`` order, Stevens & Lewis symbols)::

    phi theta psi    Euler angles (3-2-1), rad
    p q r            body angular rates relative to the Earth, rad/s
    u v w            body velocity relative to the Earth, m/s (equal to the air-relative velocity in
                     still air)
    Xe Ye Ze         position north, east, down of the trim origin, m (Ze = -altitude)
    engine_speed     propeller shaft speed Omega, rad/s (absent for aircraft without a propeller)

Outputs (the 14 root outports of ``UAV_NL``)::

    V_s beta alpha h phi theta psi p q r gamma ax ay az

``ax ay az`` are the body-axis specific force of aerodynamics and propulsion, what an accelerometer at
the centre of gravity reads (m/s^2); ``h`` is the height above the ground, ``gamma`` the flight-path
angle of the velocity relative to the Earth.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np

__all__ = ["STATE_NAMES", "DERIVATIVE_NAMES", "OUTPUT_NAMES", "UNITS", "velocity_body", "wind_axes",
           "euler_rates", "state_vector", "TRIM_FLIGHT_FIELDS", "STATE_INDEX", "OUTPUT_INDEX",
           "EULER_ANGLES", "BODY_RATES", "BODY_VELOCITY", "POSITION_NED", "ENGINE_SPEED"]

STATE_NAMES = ("phi", "theta", "psi", "p", "q", "r", "u", "v", "w", "Xe", "Ye", "Ze", "engine_speed")
DERIVATIVE_NAMES = ("phidot", "thetadot", "psidot", "pdot", "qdot", "rdot", "udot", "vdot", "wdot",
                    "Xedot", "Yedot", "Zedot", "engine_speed_dot")
OUTPUT_NAMES = ("V_s", "beta", "alpha", "h", "phi", "theta", "psi", "p", "q", "r", "gamma",
                "ax", "ay", "az")
#: position of each state in a state vector (STATE_NAMES order; its derivative has the same position
#: in a derivative vector, DERIVATIVE_NAMES order) and of each output in an output vector
STATE_INDEX: Mapping[str, int] = {name: i for i, name in enumerate(STATE_NAMES)}
OUTPUT_INDEX: Mapping[str, int] = {name: i for i, name in enumerate(OUTPUT_NAMES)}
#: the groups of a state (or derivative) vector, as slices: ``x[BODY_VELOCITY]`` is (u, v, w)
EULER_ANGLES = slice(STATE_INDEX["phi"], STATE_INDEX["psi"] + 1)       # phi theta psi, rad
BODY_RATES = slice(STATE_INDEX["p"], STATE_INDEX["r"] + 1)             # p q r, rad/s
BODY_VELOCITY = slice(STATE_INDEX["u"], STATE_INDEX["w"] + 1)          # u v w, m/s
POSITION_NED = slice(STATE_INDEX["Xe"], STATE_INDEX["Ze"] + 1)         # Xe Ye Ze, m
#: the propeller shaft speed's position (the last state; absent for aircraft without a propeller)
ENGINE_SPEED = STATE_INDEX["engine_speed"]
#: the flight fields of a trim target (UMN ``trim_UAV``; the inputs come on top)
TRIM_FLIGHT_FIELDS = ("V_s", "alpha", "beta", "gamma", "phi", "theta", "psi", "phidot", "thetadot",
                      "psidot", "p", "q", "r", "h")

UNITS: Mapping[str, str] = {
    "phi": "rad", "theta": "rad", "psi": "rad", "p": "rad/s", "q": "rad/s", "r": "rad/s",
    "u": "m/s", "v": "m/s", "w": "m/s", "Xe": "m", "Ye": "m", "Ze": "m", "engine_speed": "rad/s",
    "V_s": "m/s", "alpha": "rad", "beta": "rad", "gamma": "rad", "h": "m",
    "ax": "m/s^2", "ay": "m/s^2", "az": "m/s^2",
    "phidot": "rad/s", "thetadot": "rad/s", "psidot": "rad/s",
    "pdot": "rad/s^2", "qdot": "rad/s^2", "rdot": "rad/s^2",
    "udot": "m/s^2", "vdot": "m/s^2", "wdot": "m/s^2",
    "Xedot": "m/s", "Yedot": "m/s", "Zedot": "m/s", "engine_speed_dot": "rad/s^2",
}


def velocity_body(V_s: float, alpha: float, beta: float) -> tuple[float, float, float]:
    """Body velocity (u, v, w) from airspeed, angle of attack and sideslip.

    ``alpha = atan2(w, u)`` and ``beta = asin(v / V)`` (Stevens & Lewis eq. 2.3-6).
    """
    return (V_s * math.cos(alpha) * math.cos(beta), V_s * math.sin(beta),
            V_s * math.sin(alpha) * math.cos(beta))


def wind_axes(u: float, v: float, w: float) -> tuple[float, float, float]:
    """(V_s, alpha, beta) from the body velocity; the inverse of :func:`velocity_body`."""
    V = math.sqrt(u * u + v * v + w * w)
    return V, math.atan2(w, u), (math.asin(v / V) if V > 0 else 0.0)


def euler_rates(phi: float, theta: float, p: float, q: float, r: float) -> tuple[float, float, float]:
    """Euler-angle rates (phidot, thetadot, psidot) from body rates (Stevens & Lewis eq. 1.4-4)."""
    s, c = math.sin(phi), math.cos(phi)
    return (p + (q * s + r * c) * math.tan(theta), q * c - r * s, (q * s + r * c) / math.cos(theta))


def state_vector(values: Mapping[str, float], names=STATE_NAMES) -> np.ndarray:
    """Pack named state values into a vector in ``names`` order (missing names are 0)."""
    return np.array([float(values.get(n, 0.0)) for n in names])
