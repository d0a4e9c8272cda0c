"""Sensor models with the UMN semantics: ``y = scale_factor * x + bias + noise`` when noise is on,
``y = x`` when it is off (bias and scale factor are bypassed then, as in ``Sensors_Lib.mdl``).

The UMN noise values are the noise *power* of Simulink's band-limited white noise at its sample time;
a sample then has ``sigma = sqrt(noise_psd / sample_time)`` (0.02 s: e.g. 1e-6 -> 0.00707 rad/s). The
runner draws one noise sample per frame with ``sigma = sqrt(noise_psd / frame_period)``, which keeps
the noise power when the frame rate is not 50 Hz. One numpy Generator per run, from one seed.

Channels (body axes, SI; the magnetometer in nT):

* gyros ``p q r``: body rates plus the turbulence rates;
* accelerometers ``ax ay az``: (aerodynamic + propulsive force) / mass at the CG;
* magnetometer ``hx hy hz``: the environment's NED field rotated into body axes (the UMN 2014 block
  passed the NED vector unrotated, a quirk fixed in its 2015 revision; uavtools rotates);
* air data ``ias`` (the true airspeed, as UMN), ``h`` (height above ground), ``alpha``, ``beta``,
  ``Pd`` (dynamic pressure, kPa) and ``Ps`` (static pressure, kPa);
* GPS ``lat lon alt`` (rad, rad, m) and ``vn ve vd`` (m/s), noise-free unless configured.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Optional

import numpy as np

__all__ = ["SensorChannel", "SensorSuite", "CHANNELS", "CHANNEL_UNITS"]

CHANNEL_UNITS = {"p": "rad/s", "q": "rad/s", "r": "rad/s", "ax": "m/s^2", "ay": "m/s^2",
                 "az": "m/s^2", "hx": "nT", "hy": "nT", "hz": "nT", "ias": "m/s", "h": "m",
                 "alpha": "rad", "beta": "rad", "Pd": "kPa", "Ps": "kPa", "lat": "rad", "lon": "rad",
                 "alt": "m", "vn": "m/s", "ve": "m/s", "vd": "m/s"}
CHANNELS = tuple(CHANNEL_UNITS)


@dataclass(frozen=True)
class SensorChannel:
    """One channel: noise power (per the UMN sample-time convention), bias, scale factor."""

    name: str
    noise_psd: float = 0.0
    bias: float = 0.0
    scale_factor: float = 1.0
    unit: str = ""

    def sigma(self, sample_time_s: float) -> float:
        """Standard deviation of one noise sample at ``sample_time_s``."""
        return math.sqrt(self.noise_psd / sample_time_s)


@dataclass
class SensorSuite:
    """All channels, and whether noise (with bias and scale factor) is on.

    Parameters
    ----------
    channels : mapping of str to SensorChannel
    noise_on : bool
        UMN ``NoiseOn``; off returns the true values.
    """

    channels: Mapping[str, SensorChannel] = field(default_factory=dict)
    noise_on: bool = True

    @classmethod
    def from_description(cls, description, noise_on: Optional[bool] = None) -> "SensorSuite":
        """The sensors of an aircraft description (GPS channels noise-free)."""
        s = description.sensors
        channels = {name: SensorChannel(name, c.noise_psd, c.bias, c.scale_factor,
                                        CHANNEL_UNITS.get(name, c.unit))
                    for name, c in s.channels.items() if name in CHANNEL_UNITS}
        for name in CHANNELS:
            channels.setdefault(name, SensorChannel(name, unit=CHANNEL_UNITS[name]))
        on = bool(s.noise_on) if noise_on is None else bool(noise_on)
        return cls(channels, on)

    def measure(self, truth: Mapping[str, np.ndarray], frame_period_s: float,
                rng: np.random.Generator) -> dict:
        """Sensor outputs for true-value series (every channel in ``truth``), vectorised over time."""
        out = {}
        for name in CHANNELS:
            if name not in truth:
                continue
            x = np.asarray(truth[name], dtype=float)
            c = self.channels.get(name, SensorChannel(name))
            if not self.noise_on:
                out[name] = x.copy()
                continue
            noise = rng.standard_normal(x.shape) * c.sigma(frame_period_s) if c.noise_psd else 0.0
            out[name] = c.scale_factor * x + c.bias + noise
        return out
