"""The discrete building blocks of the UMN flight-control laws, at the controller's sample time.

Each block is also written in C (``flightcode/uavtools_blocks.c``) with the same operations in the
same order, so that the Python and the C laws agree to the last bit (the C code is compiled without
floating-point contraction). The continuous designs are discretised exactly where UMN discretised
them by zero-order hold: the yaw-damper washout ``k s/(s + a)`` becomes ``k (z - 1)/(z - e^{-aT})``
(UMN at 0.02 s: ``[0.065, -0.065]/[1, -0.9607894391523232]``), the altitude and airspeed filter
``a/(s + a)`` becomes ``(1 - e^{-aT})/(z - e^{-aT})`` (UMN: ``[0, 0.0392]/[1, -0.9608]``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["PILoop", "Washout", "LowPass", "clip", "wrap_angle"]


def clip(value: float, low: float, high: float) -> float:
    """``value`` limited to ``[low, high]``.

    Examples
    --------
    >>> from uavtools.control.blocks import clip
    >>> clip(1.5, -1.0, 1.0), clip(-0.2, -1.0, 1.0)
    (1.0, -0.2)
    """
    return low if value < low else (high if value > high else value)


def wrap_angle(angle_rad: float) -> float:
    """``angle_rad`` wrapped to [-pi, pi] (IEEE remainder, as C's ``remainder``).

    Examples
    --------
    >>> import math
    >>> from uavtools.control.blocks import wrap_angle
    >>> round(wrap_angle(3 * math.pi / 2), 6)
    -1.570796
    """
    return math.remainder(angle_rad, 2.0 * math.pi)


@dataclass
class PILoop:
    """``u = kp e + ki I - kd rate``, limited to ``[low, high]``; ``I`` integrates ``e`` by forward
    Euler with the UMN conditional anti-windup: it stops while the output is saturated and the
    error would drive it further into the limit.

    Parameters
    ----------
    kp, ki, kd : float
        Proportional, integral and rate gains (UMN: negative for the attitude loops).
    low, high : float
        Output limits (perturbations about trim).
    dt_s : float
        Sample time, s.
    integral : float
        The integrator's initial value.

    Examples
    --------
    >>> from uavtools.control.blocks import PILoop
    >>> loop = PILoop(kp=2.0, ki=1.0, kd=0.0, low=-0.5, high=0.5, dt_s=0.02)
    >>> [round(loop.update(0.1), 4) for _ in range(3)]
    [0.2, 0.202, 0.204]
    >>> round(loop.integral, 4)
    0.006
    >>> loop.update(1.0), round(loop.integral, 4)
    (0.5, 0.006)
    """

    kp: float
    ki: float
    kd: float
    low: float
    high: float
    dt_s: float
    integral: float = 0.0

    def update(self, error: float, rate: float = 0.0) -> float:
        """The output for this sample; the integrator then advances."""
        u = self.kp * error + self.ki * self.integral - self.kd * rate
        push = self.ki * error
        if not ((u > self.high and push > 0.0) or (u < self.low and push < 0.0)):
            self.integral = self.integral + self.dt_s * error
        return clip(u, self.low, self.high)


@dataclass
class Washout:
    """``y = k s/(s + a) x`` discretised by ZOH: ``y[k] = p y[k-1] + k x[k] - k x[k-1]``, ``p =
    e^{-a dt}``; starts in steady state at ``x0`` (output 0).

    Parameters
    ----------
    gain : float
        ``k``.
    pole_rad_s : float
        ``a``, rad/s.
    dt_s : float
        Sample time, s.
    x0 : float
        The input it starts in steady state with.

    Examples
    --------
    >>> from uavtools.control.blocks import Washout
    >>> washout = Washout(gain=1.0, pole_rad_s=2.0, dt_s=0.02)
    >>> [round(washout.update(1.0), 4) for _ in range(3)]
    [1.0, 0.9608, 0.9231]
    """

    gain: float
    pole_rad_s: float
    dt_s: float
    x0: float = 0.0

    def __post_init__(self):
        self.p = math.exp(-self.pole_rad_s * self.dt_s)
        self.x_prev, self.y = self.x0, 0.0

    def update(self, x: float) -> float:
        self.y = self.p * self.y + self.gain * x - self.gain * self.x_prev
        self.x_prev = x
        return self.y


@dataclass
class LowPass:
    """``y = a/(s + a) x`` discretised by ZOH: ``y[k] = p y[k-1] + (1 - p) x[k-1]``; starts in
    steady state at ``x0``.

    Parameters
    ----------
    pole_rad_s : float
        ``a``, rad/s.
    dt_s : float
        Sample time, s.
    x0 : float
        The input (and output) it starts in steady state with.

    Examples
    --------
    >>> from uavtools.control.blocks import LowPass
    >>> low_pass = LowPass(pole_rad_s=2.0, dt_s=0.02)
    >>> [round(low_pass.update(1.0), 4) for _ in range(3)]
    [0.0, 0.0392, 0.0769]
    """

    pole_rad_s: float
    dt_s: float
    x0: float = 0.0

    def __post_init__(self):
        self.p = math.exp(-self.pole_rad_s * self.dt_s)
        self.b = 1.0 - self.p
        self.x_prev, self.y = self.x0, self.x0

    def update(self, x: float) -> float:
        self.y = self.p * self.y + self.b * self.x_prev
        self.x_prev = x
        return self.y
