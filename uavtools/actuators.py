"""Servo models the UMN way: a first-order lag with the rate limit inside the loop and integrator
(position) limits, starting at its input.

    ydot = clip(omega (u - y), -rate_limit, +rate_limit),  y held within [position_min, position_max]

with omega = 2 pi bandwidth (UMN: 8 Hz, 150 deg/s, +/-25 deg). For a command held over an interval the
solution is exact: a constant-rate segment while |omega (u - y)| exceeds the rate limit, then the
exponential approach; the position limits stop the (monotone) motion. The throttle has no dynamics,
only its 0..1 saturation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

__all__ = ["Servo", "ServoBank", "servo_step", "servo_constants", "SETTLED_RAD"]

#: a servo this close to its command (rad) is at it
SETTLED_RAD = 1e-12


def servo_step(y: float, u: float, omega: float, rate_limit: float, low: float, high: float,
               h: float) -> float:
    """Exact position after ``h`` seconds from ``y`` with the command ``u`` held (an infinite
    ``omega``: no servo dynamics, the command within the limits)."""
    if omega == math.inf:
        return min(max(u, low), high)
    e = u - y
    if e == 0.0:
        return min(max(y, low), high)
    sign = 1.0 if e > 0 else -1.0
    knee = rate_limit / omega                 # |u - y| below which the lag is not rate limited
    if abs(e) > knee:
        t1 = (abs(e) - knee) / rate_limit
        if h <= t1:
            return min(max(y + sign * rate_limit * h, low), high)
        h -= t1
        e = sign * knee
    remaining = e * math.exp(-omega * h)
    if abs(remaining) < SETTLED_RAD:
        remaining = 0.0                        # settled: snap, so that idle servos cost nothing
    return min(max(u - remaining, low), high)


def servo_constants(omega: float, rate_limit: float, low: float, high: float,
                    h: float) -> tuple[float, float, float, float]:
    """What :func:`servo_step` computes from the servo alone for a step of ``h`` seconds: the
    error below which the lag is not rate limited (``rate_limit / omega``), the lag's decay over
    the step (``exp(-omega h)``) and the position limits; a loop that moves servos every step
    computes them once (``y = clip(u - (u - y) decay)`` while ``|u - y| <= knee``, with
    servo_step's own rounding)."""
    return rate_limit / omega, math.exp(-omega * h), low, high


@dataclass(frozen=True)
class Servo:
    """One surface servo: bandwidth (Hz), rate limit (rad/s), position limits (rad)."""

    name: str
    bandwidth_hz: float
    rate_limit_rad_s: float
    position_min_rad: float
    position_max_rad: float

    @property
    def omega_rad_s(self) -> float:
        return 2 * math.pi * self.bandwidth_hz

    @property
    def time_constant_s(self) -> float:
        return 1.0 / self.omega_rad_s


class ServoBank:
    """The servos of an aircraft, one per individual surface, with their positions.

    Parameters
    ----------
    servos : mapping of str to Servo
        By surface (``elevator rudder l_aileron r_aileron l_flap r_flap``).
    """

    def __init__(self, servos: Mapping[str, Servo]):
        self.servos = dict(servos)
        self.positions: dict[str, float] = {name: 0.0 for name in self.servos}

    @classmethod
    def from_description(cls, description) -> "ServoBank":
        """The actuators of an :class:`~uavtools.describe.model.AircraftDescription`."""
        return cls({name: Servo(name, a.bandwidth_hz, a.rate_limit_rad_s, a.position_min_rad,
                                a.position_max_rad) for name, a in description.actuators.items()})

    def start(self, commands: Mapping[str, float]) -> None:
        """Start every servo at its command (UMN: the integrators start at the input)."""
        for name, servo in self.servos.items():
            self.positions[name] = min(max(float(commands.get(name, 0.0)), servo.position_min_rad),
                                       servo.position_max_rad)

    def advance(self, commands: Mapping[str, float], h: float) -> dict:
        """Move every servo for ``h`` seconds with ``commands`` held; returns the positions."""
        for name, servo in self.servos.items():
            u = commands.get(name, 0.0)
            y = self.positions[name]
            if u != y:
                self.positions[name] = servo_step(y, u, servo.omega_rad_s, servo.rate_limit_rad_s,
                                                  servo.position_min_rad, servo.position_max_rad, h)
        return self.positions
