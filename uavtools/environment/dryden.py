"""Dryden turbulence per MIL-F-8785C, with the angular components in the +q +r form.

Low altitude (h <= 1000 ft AGL), from the wind speed at 20 ft ``W20``::

    sigma_w = 0.1 W20,   sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4
    L_w = h,             L_u = L_v = h / (0.177 + 0.000823 h)^1.2          (h, L in ft)

Forming filters (temporal, V the airspeed, b the span), driven by white noise of intensity pi so that
the one-sided spectra are |H(j omega)|^2::

    H_u = sigma_u sqrt(2 L_u / (pi V)) / (1 + L_u s / V)
    H_v = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) L_v s / V) / (1 + L_v s / V)^2          (w alike)
    H_p = sigma_w sqrt(0.8 / V) (pi / (4 b))^(1/6) / (L_w^(1/3) (1 + 4 b s / (pi V)))
    H_q = (s / V) / (1 + 4 b s / (pi V)) H_w           (+q)
    H_r = (s / V) / (1 + 3 b s / (pi V)) H_v           (+r)

The filters are discretised **exactly** for the sample time (state transition e^{AT} and the noise
covariance by Van Loan's method), so the samples have the Dryden variances and correlations whatever
the step. The series is generated for the trim airspeed and height (the field is frozen at that
condition; the UMN block re-evaluates it with the current V and h every step). Above 1000 ft AGL the
MIL-F-8785C medium/high-altitude model (probability-of-exceedance table) would apply: it is not
implemented, and :class:`DrydenTurbulence` refuses a height above 1000 ft rather than return the
wrong intensity.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from ..errors import InputError

__all__ = ["DrydenTurbulence", "dryden_low_altitude", "FT", "LOW_ALTITUDE_LIMIT_M"]

FT = 0.3048
LOW_ALTITUDE_LIMIT_M = 1000 * FT
_MIN_HEIGHT_M = 10 * FT            # MIL-F-8785C's low-altitude model starts at 10 ft


def dryden_low_altitude(height_m: float, wind20_mps: float) -> dict:
    """MIL-F-8785C low-altitude intensities (m/s) and scale lengths (m) at ``height_m`` AGL.

    Parameters
    ----------
    height_m : float
        Height above ground, m (below 10 ft: the 10 ft values).
    wind20_mps : float
        Wind speed at 20 ft, m/s.

    Returns
    -------
    dict
        ``sigma_u sigma_v sigma_w`` (m/s) and ``L_u L_v L_w`` (m).

    Examples
    --------
    >>> from uavtools.environment import dryden_low_altitude
    >>> {k: round(v, 2) for k, v in dryden_low_altitude(100.0, 2.0).items()}
    {'sigma_u': 0.28, 'sigma_v': 0.28, 'sigma_w': 0.2, 'L_u': 262.79, 'L_v': 262.79, 'L_w': 100.0}
    """
    h_ft = max(height_m, _MIN_HEIGHT_M) / FT
    factor = 0.177 + 0.000823 * h_ft
    sigma_w = 0.1 * wind20_mps
    sigma_uv = sigma_w / factor ** 0.4
    L_w = h_ft * FT
    L_uv = h_ft / factor ** 1.2 * FT
    return {"sigma_u": sigma_uv, "sigma_v": sigma_uv, "sigma_w": sigma_w,
            "L_u": L_uv, "L_v": L_uv, "L_w": L_w}


def _first_order(gain: float, tau: float):
    """gain / (1 + tau s) as (A, B, C)."""
    return np.array([[-1 / tau]]), np.array([[gain / tau]]), np.array([[1.0]])


def _dryden_second_order(sigma: float, L: float, V: float, angular_tau: float):
    """States of sigma sqrt(L/(pi V)) (1 + sqrt3 L s/V)/(1 + L s/V)^2 and of the rate filter
    (s/V)/(1 + angular_tau s) on its output. Returns A, B, C (rows: velocity, rate)."""
    T = L / V
    k = sigma * math.sqrt(L / (math.pi * V))
    a = math.sqrt(3.0) * T
    # controllable form of k (1 + a s) / (T s + 1)^2 = k (1 + a s) / (T^2 s^2 + 2 T s + 1)
    A = np.array([[0.0, 1.0, 0.0], [-1 / T ** 2, -2 / T, 0.0], [0.0, 0.0, -1 / angular_tau]])
    B = np.array([[0.0], [1.0], [0.0]])
    c_vel = np.array([k / T ** 2, k * a / T ** 2, 0.0])
    # rate = (s/V) y / (1 + tau s): x3' = (y - x3)/tau, rate = (y - x3) / (V tau)
    A[2, :] += c_vel / angular_tau
    c_rate = (c_vel - np.array([0.0, 0.0, 1.0])) / (V * angular_tau)
    return A, B, np.vstack([c_vel, c_rate])


def _discretise(A, B, intensity: float, T: float):
    """Exact discrete transition and process-noise covariance (Van Loan)."""
    n = A.shape[0]
    M = np.zeros((2 * n, 2 * n))
    M[:n, :n] = -A
    M[:n, n:] = B @ B.T * intensity
    M[n:, n:] = A.T
    E = expm(M * T)
    Phi = E[n:, n:].T
    Q = Phi @ E[:n, n:]
    Q = 0.5 * (Q + Q.T)
    return Phi, Q


def _stationary(Phi, Q):
    """Stationary covariance of x+ = Phi x + w, w ~ N(0, Q)."""
    from scipy.linalg import solve_discrete_lyapunov
    return solve_discrete_lyapunov(Phi, Q)


@dataclass
class DrydenTurbulence:
    """Dryden turbulence (MIL-F-8785C, low altitude, +q +r) for one flight condition.

    Parameters
    ----------
    wind20_mps : float
        Wind speed at 20 ft, m/s (UMN ``TurbWindSpeed``, 2 m/s).
    airspeed_mps : float
        Airspeed the field is frozen at, m/s.
    height_m : float
        Height above ground, m (10 ft .. 1000 ft).
    span_m : float
        Wingspan b, m.
    sample_time_s : float
        Sample time of the series, s.

    Attributes
    ----------
    intensities : dict
        ``sigma_u sigma_v sigma_w`` (m/s) and ``L_u L_v L_w`` (m).

    Examples
    --------
    >>> import numpy as np
    >>> from uavtools.environment import DrydenTurbulence
    >>> dryden = DrydenTurbulence(wind20_mps=2.0, airspeed_mps=17.0, height_m=100.0, span_m=1.27,
    ...                           sample_time_s=0.02)
    >>> {k: round(v, 3) for k, v in dryden.intensities.items() if k.startswith("sigma")}
    {'sigma_u': 0.276, 'sigma_v': 0.276, 'sigma_w': 0.2}
    >>> series = dryden.series(500, np.random.default_rng(0))
    >>> sorted(series), series["w"].shape
    (['p', 'q', 'r', 'u', 'v', 'w'], (500,))
    """

    wind20_mps: float
    airspeed_mps: float
    height_m: float
    span_m: float
    sample_time_s: float

    def __post_init__(self):
        for name in ("wind20_mps", "airspeed_mps", "height_m", "span_m", "sample_time_s"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value)):
                raise InputError(f"must be a finite number, not {value!r}", field=f"turbulence {name}")
        if self.wind20_mps < 0:
            raise InputError(f"must be >= 0, not {self.wind20_mps}", field="turbulence wind20_mps")
        if self.airspeed_mps <= 0 or self.span_m <= 0 or self.sample_time_s <= 0:
            raise InputError("airspeed, span and sample time must be > 0", field="turbulence")
        if self.height_m > LOW_ALTITUDE_LIMIT_M:
            raise InputError(f"{self.height_m:g} m is above 1000 ft AGL, where "
                             "MIL-F-8785C's medium/high-altitude model applies (not implemented)",
                             field="turbulence height_m")
        #: the flight condition, the key of the filter designs made once per condition
        self._condition = (float(self.wind20_mps), float(self.airspeed_mps), float(self.height_m),
                           float(self.span_m), float(self.sample_time_s))
        intensities, channels, discrete = _design(*self._condition)
        self.intensities, self._channels, self._discrete = dict(intensities), list(channels), list(discrete)

    def standard_deviations(self) -> dict:
        """Stationary standard deviations of u v w (m/s) and p q r (rad/s) of the discrete series."""
        out = {n: 0.0 for n in ("u", "v", "w", "p", "q", "r")}
        if not self._channels:
            return out
        for names, Phi, Q, C in self._discrete:
            P = _stationary(Phi, Q)
            for name, row in zip(names.split(), C):
                out[name] = float(math.sqrt(row @ P @ row))
        return out

    def series(self, frames: int, rng: np.random.Generator) -> dict:
        """``frames`` samples of u v w (m/s) and p q r (rad/s), body axes, stationary from the start.

        Each filter runs over a lead-in of 20 of its slowest time constants first (so its start is
        drawn from the stationary distribution to within e^-20); ``scipy.signal.lfilter`` does the
        recursion.
        """
        from scipy.signal import lfilter
        out = {n: np.zeros(frames) for n in ("u", "v", "w", "p", "q", "r")}
        if not self._channels or frames == 0:
            return out
        for (names, _, _, _), (n, lead, filters) in zip(self._discrete, _series_filters(*self._condition)):
            noise = rng.standard_normal((lead + frames, n))
            for name, per_input in zip(names.split(), filters):
                y = np.zeros(lead + frames)
                for j, (num, den) in enumerate(per_input):
                    y += lfilter(num, den, noise[:, j])
                # x_{k+1} = Phi x_k + L e_k: the output at k sees the noise up to k - 1
                out[name] = np.concatenate([[0.0], y[:-1]])[lead:]
        return out


@functools.lru_cache(maxsize=64)
def _design(wind20_mps: float, V: float, height_m: float, b: float, T: float):
    """Intensities, continuous filters (names, A, B, C) and their exact discretisation (names, Phi,
    Q, C) of one flight condition, made once per condition (a campaign or a benchmark flies the
    same condition many times; the arrays are only read)."""
    intensities = dryden_low_altitude(height_m, wind20_mps)
    i = intensities
    channels = []
    if wind20_mps == 0:
        return intensities, channels, []
    # u: first order
    A, B, C = _first_order(i["sigma_u"] * math.sqrt(2 * i["L_u"] / (math.pi * V)), i["L_u"] / V)
    channels.append(("u",) + (A, B, C))
    # v with r (+r form), w with q (+q form)
    A, B, C = _dryden_second_order(i["sigma_v"], i["L_v"], V, 3 * b / (math.pi * V))
    channels.append(("v r",) + (A, B, C))
    A, B, C = _dryden_second_order(i["sigma_w"], i["L_w"], V, 4 * b / (math.pi * V))
    channels.append(("w q",) + (A, B, C))
    # p: first order
    gain = i["sigma_w"] * math.sqrt(0.8 / V) * (math.pi / (4 * b)) ** (1 / 6) / i["L_w"] ** (1 / 3)
    A, B, C = _first_order(gain, 4 * b / (math.pi * V))
    channels.append(("p",) + (A, B, C))
    discrete = [(names, *_discretise(A, B, math.pi, T), C) for names, A, B, C in channels]
    return intensities, channels, discrete


@functools.lru_cache(maxsize=64)
def _series_filters(wind20_mps: float, V: float, height_m: float, b: float, T: float):
    """Per discrete channel: its order, the lead-in (20 of its slowest time constants, in samples)
    and, per output and noise input, the transfer function (num, den) that ``lfilter`` runs."""
    from scipy.signal import ss2tf
    out = []
    for names, Phi, Q, C in _design(wind20_mps, V, height_m, b, T)[2]:
        n = Phi.shape[0]
        L = np.linalg.cholesky(Q + 1e-30 * np.eye(n))
        slowest = max(-1.0 / np.log(np.max(np.abs(np.linalg.eigvals(Phi)))), 1.0)
        lead = int(math.ceil(20 * slowest))
        filters = []
        for row in C:
            per_input = []
            for j in range(n):
                num, den = ss2tf(Phi, L[:, [j]], row[None, :], np.zeros((1, 1)))
                per_input.append((num[0], den))
            filters.append(per_input)
        out.append((n, lead, filters))
    return out
