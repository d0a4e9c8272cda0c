"""Sensor models with the UMN semantics: ``y = scale_factor * x + bias + noise`` when noise is on,
``y = x`` when it is off (bias and scale factor are bypassed then, as in ``Sensors_Lib.mdl``).

The UMN noise values are the noise *power* of Simulink's band-limited white noise at its sample time;
a sample then has ``sigma = sqrt(noise_psd / sample_time)`` (0.02 s: e.g. 1e-6 -> 0.00707 rad/s). The
runner draws one noise sample per frame with ``sigma = sqrt(noise_psd / frame_period)``, which keeps
the noise power when the frame rate is not 50 Hz. One numpy Generator per run, from one seed; the
samples of a run are drawn in one block per channel before it starts (:meth:`SensorSuite.draw_noise`).

:func:`sensor_truth` and :meth:`SensorSuite.measure` work on numbers (one frame, inside a closed-loop
run) and on numpy arrays (a whole run at once) alike, with the same arithmetic.

Channels (body axes, SI; the magnetometer in nT):

* gyros ``p q r``: body rates plus the turbulence rates;
* accelerometers ``ax ay az``: (aerodynamic + propulsive force) / mass at the CG;
* magnetometer ``hx hy hz``: the environment's NED field rotated into body axes (the UMN 2014 block
  passed the NED vector unrotated, a quirk fixed in its 2015 revision; uavtools rotates);
* air data ``ias`` (the true airspeed, as UMN), ``h`` (height above ground), ``alpha``, ``beta``,
  ``Pd`` (dynamic pressure, kPa) and ``Ps`` (static pressure, kPa);
* GPS ``lat lon alt`` (rad, rad, m) and ``vn ve vd`` (m/s), noise-free unless configured;
* attitude ``phi theta psi`` (rad): the UMN sensor bus carries the true Euler angles (no noise; the
  navigation solution the flight code would have).

:data:`SIL_SENSORS` is the UMN flight-software sensor vector (``SIL_Sim``'s 19 inputs, in order).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Optional

import numpy as np

__all__ = ["SensorChannel", "SensorSuite", "sensor_truth", "frame_truth", "body_to_ned", "ned_to_body", "CHANNELS",
           "CHANNEL_UNITS", "SIL_SENSORS", "FRAME_SIGNALS"]

CHANNEL_UNITS = {"p": "rad/s", "q": "rad/s", "r": "rad/s", "ax": "m/s^2", "ay": "m/s^2",
                 "az": "m/s^2", "hx": "nT", "hy": "nT", "hz": "nT", "ias": "m/s", "h": "m",
                 "alpha": "rad", "beta": "rad", "Pd": "kPa", "Ps": "kPa", "lat": "rad", "lon": "rad",
                 "alt": "m", "vn": "m/s", "ve": "m/s", "vd": "m/s", "phi": "rad", "theta": "rad",
                 "psi": "rad"}
CHANNELS = tuple(CHANNEL_UNITS)
#: the UMN SIL sensor vector: the 19 values the flight code reads, in its order
SIL_SENSORS = ("phi", "theta", "psi", "p", "q", "r", "ax", "ay", "az", "h", "ias", "alpha", "beta",
               "lat", "lon", "alt", "vn", "ve", "vd")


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

    def draw_noise(self, frames: int, frame_period_s: float, rng: np.random.Generator) -> dict:
        """The noise of every channel for ``frames`` frames, one block per channel in
        :data:`CHANNELS` order (0.0 for a channel without noise; empty with noise off).

        Parameters
        ----------
        frames : int
            Number of frames.
        frame_period_s : float
            Time between frames, s (the noise power is kept whatever the rate).
        rng : numpy.random.Generator
            The run's generator.

        Returns
        -------
        dict
        """
        if not self.noise_on:
            return {}
        noise = {}
        for name in CHANNELS:
            c = self.channels.get(name, SensorChannel(name))
            noise[name] = rng.standard_normal((frames,)) * c.sigma(frame_period_s) if c.noise_psd else 0.0
        return noise

    def frame_measurer(self, noise: Mapping[str, object], field_ned):
        """The sensors of one frame of a closed-loop run, as a list: ``f(signals, gust, k)`` ->
        the outputs of frame ``k`` in :data:`CHANNELS` order, with the arithmetic of
        :func:`sensor_truth` and :meth:`measure` (the same numbers, without a dictionary a frame).

        Parameters
        ----------
        noise : mapping
            From :meth:`draw_noise`.
        field_ned : sequence of float
            The magnetic field, NED, nT.

        Returns
        -------
        callable
            ``f(signals, gust, k)``: ``signals`` the frame's SI values in
            :data:`FRAME_SIGNALS` order, ``gust`` the body gust and turbulence rates in its air
            data (u v w p q r), ``k`` the frame.
        """
        truth = frame_truth(field_ned)
        if not self.noise_on:
            return lambda signals, gust, k: truth(signals, gust)
        plan = []
        for name in CHANNELS:
            c = self.channels.get(name, SensorChannel(name))
            n = noise.get(name, 0.0)
            plan.append((c.scale_factor, c.bias, n.tolist() if isinstance(n, np.ndarray) else None,
                         n if not isinstance(n, np.ndarray) else 0.0))

        def measure(signals, gust, k):
            return [scale * x + bias + (series[k] if series is not None else constant)
                    for x, (scale, bias, series, constant) in zip(truth(signals, gust), plan)]
        return measure

    def measure(self, truth: Mapping[str, object], noise: Mapping[str, object]) -> dict:
        """Sensor outputs for true values (numbers of one frame, or arrays of a whole run).

        Parameters
        ----------
        truth : mapping
            Channel -> true value(s) (:func:`sensor_truth`).
        noise : mapping
            Channel -> noise sample(s) of the same shape (from :meth:`draw_noise`).

        Returns
        -------
        dict
        """
        out = {}
        for name in CHANNELS:
            if name not in truth:
                continue
            x = truth[name]
            if not self.noise_on:
                out[name] = x.copy() if isinstance(x, np.ndarray) else x
                continue
            c = self.channels.get(name, SensorChannel(name))
            out[name] = c.scale_factor * x + c.bias + noise[name]
        return out


def body_to_ned(phi, theta, psi, cos=math.cos, sin=math.sin):
    """The body -> NED rotation of 3-2-1 Euler angles as nested rows (numbers or arrays)."""
    cf, sf, ct, st, cp, sp = cos(phi), sin(phi), cos(theta), sin(theta), cos(psi), sin(psi)
    return ((ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp),
            (ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp),
            (-st, sf * ct, cf * ct))


def ned_to_body(phi: float, theta: float, psi: float, ned) -> tuple[float, float, float]:
    """A NED vector in body axes, ``R_b->n^T v``, in plain floats (the same digits on every
    machine: a BLAS matrix product rounds differently from one numpy build to the next).

    Parameters
    ----------
    phi, theta, psi : float
        3-2-1 Euler angles, rad.
    ned : sequence of float
        The vector's north, east and down components.

    Returns
    -------
    tuple of float
        Its body x, y and z components.
    """
    R = body_to_ned(phi, theta, psi)
    n, e, d = (float(a) for a in ned)
    return tuple(R[0][i] * n + R[1][i] * e + R[2][i] * d for i in range(3))


#: the SI signals of a frame that :func:`frame_truth` takes, in its order
FRAME_SIGNALS = ("p", "q", "r", "ax", "ay", "az", "phi", "theta", "psi", "V_s", "h", "alpha", "beta",
                 "qbar", "p_static", "lat", "lon", "vn", "ve", "vd")


def frame_truth(field_ned):
    """:func:`sensor_truth` for one frame of numbers, as a list: ``f(signals, gust)`` -> the true
    value of every channel in :data:`CHANNELS` order, the same arithmetic (``signals`` in
    :data:`FRAME_SIGNALS` order, ``gust`` the body gust u v w and the turbulence rates p q r)."""
    fn, fe, fd = (float(v) for v in field_ned)

    def truth(signals, gust):
        p, q, r, ax, ay, az, phi, theta, psi, V, h, alpha, beta, qbar, ps, lat, lon, vn, ve, vd = signals
        # body_to_ned's rows, its columns taken here: R^T field
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = body_to_ned(phi, theta, psi)
        return [p + gust[3], q + gust[4], r + gust[5], ax, ay, az,
                r00 * fn + r10 * fe + r20 * fd, r01 * fn + r11 * fe + r21 * fd, r02 * fn + r12 * fe + r22 * fd,
                V, h, alpha, beta, qbar / 1000.0, ps / 1000.0, lat, lon, h, vn, ve, vd, phi, theta, psi]
    return truth


def sensor_truth(s: Mapping[str, object], field_ned, cos=math.cos, sin=math.sin) -> dict:
    """The true value of every channel from a frame's signals (numbers, or arrays with numpy's
    ``cos`` and ``sin``).

    Parameters
    ----------
    s : mapping
        The frame's signals (SI): ``p q r turb_p turb_q turb_r ax ay az phi theta psi V_s h alpha
        beta qbar p_static lat lon vn ve vd``.
    field_ned : sequence of float
        The magnetic field, NED, nT.
    cos, sin : callable
        ``math.cos``/``math.sin`` for numbers, ``numpy.cos``/``numpy.sin`` for arrays.

    Returns
    -------
    dict
        Channel -> true value (gyros include the turbulence rates, the magnetometer is the field in
        body axes, ``ias`` the true airspeed, ``Pd`` and ``Ps`` in kPa).
    """
    R = body_to_ned(s["phi"], s["theta"], s["psi"], cos, sin)
    fn, fe, fd = field_ned
    return {"p": s["p"] + s["turb_p"], "q": s["q"] + s["turb_q"], "r": s["r"] + s["turb_r"],
            "ax": s["ax"], "ay": s["ay"], "az": s["az"],
            "hx": R[0][0] * fn + R[1][0] * fe + R[2][0] * fd,
            "hy": R[0][1] * fn + R[1][1] * fe + R[2][1] * fd,
            "hz": R[0][2] * fn + R[1][2] * fe + R[2][2] * fd,
            "ias": s["V_s"], "h": s["h"], "alpha": s["alpha"], "beta": s["beta"],
            "Pd": s["qbar"] / 1000.0, "Ps": s["p_static"] / 1000.0, "lat": s["lat"], "lon": s["lon"],
            "alt": s["h"], "vn": s["vn"], "ve": s["ve"], "vd": s["vd"],
            "phi": s["phi"], "theta": s["theta"], "psi": s["psi"]}
