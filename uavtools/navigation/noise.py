"""Beam noise: localizer and glide-path bends as filtered noise with the ICAO CAT I amplitudes.

ICAO Annex 10 Volume I gives the bends' amplitudes (95 % probability), not their spectrum:

* localizer, Facility Performance Category I (3.1.3.4.2): 0.031 DDM from the coverage limit to point
  A (4 NM, 7.4 km, before the threshold), decreasing linearly to 0.015 DDM at point B (3500 ft, 1050
  m, before the threshold) and 0.015 DDM from there to the threshold;
* glide path, Category I (3.1.5.4.2): 0.035 DDM from the coverage limit to point C (where the path
  is 30 m above the threshold's horizontal plane).

A bend is a fixed feature of the ground station's field (multipath off terrain and buildings), so
the noise here is a function of the distance to the threshold, not of time: a unit first-order
Gauss-Markov process along the approach, ``x(s + ds) = e^(-ds/L) x(s) + sqrt(1 - e^(-2 ds/L)) w``,
drawn on a 10 m grid from the seed and interpolated, scaled to a standard deviation of the ICAO
amplitude over 1.96 (the 95 % bound of a normal distribution). Its correlation length ``L`` is a
project choice (default 500 m: bends of a few hundred metres' wavelength; at 45 m/s about 0.1 Hz).
Two runs with the same seed fly the same bends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..validate import real_number

__all__ = ["BeamNoise", "localizer_bend_ddm_95", "glide_path_bend_ddm_95", "POINT_A_M", "POINT_B_M",
           "POINT_C_HEIGHT_M"]

#: ICAO ILS points before the threshold: A 4 NM, B 3500 ft; C where the path is 30 m high
POINT_A_M, POINT_B_M, POINT_C_HEIGHT_M = 7408.0, 1066.8, 30.0
LOCALIZER_BEND_OUTER, LOCALIZER_BEND_INNER, GLIDE_PATH_BEND = 0.031, 0.015, 0.035
#: the 95 % bound of a normal distribution, in standard deviations
Z_95 = 1.959963984540054
GRID_M, NOISE_RANGE_M = 10.0, 50000.0


def localizer_bend_ddm_95(distance_m: float) -> float:
    """The CAT I localizer bend amplitude (95 %) at ``distance_m`` before the threshold, DDM."""
    if distance_m >= POINT_A_M:
        return LOCALIZER_BEND_OUTER
    if distance_m <= POINT_B_M:
        return LOCALIZER_BEND_INNER
    share = (distance_m - POINT_B_M) / (POINT_A_M - POINT_B_M)
    return LOCALIZER_BEND_INNER + share * (LOCALIZER_BEND_OUTER - LOCALIZER_BEND_INNER)


def glide_path_bend_ddm_95(distance_m: float, glide_path_rad: float, glide_path_distance_m: float) -> float:
    """The CAT I glide path bend amplitude (95 %) at ``distance_m`` before the threshold, DDM: 0.035
    out from point C, none inside it (CAT I sets no limit there)."""
    height = (distance_m + glide_path_distance_m) * math.tan(glide_path_rad)
    return GLIDE_PATH_BEND if height >= POINT_C_HEIGHT_M else 0.0


@dataclass
class BeamNoise:
    """Seeded bends of a localizer and a glide path (see the module notes).

    Parameters
    ----------
    seed : int
        The bends' seed.
    correlation_length_m : float
        ``L``, m (default 500).
    scale : float
        A factor on the ICAO amplitudes (1: bends at the CAT I limits; 0: none).

    Examples
    --------
    >>> from uavtools.navigation import BeamNoise
    >>> ddm = BeamNoise(seed=1).localizer_ddm(5000.0)
    >>> ddm == BeamNoise(seed=1).localizer_ddm(5000.0), abs(ddm) < 0.1
    (True, True)
    """

    seed: int = 0
    correlation_length_m: float = 500.0
    scale: float = 1.0
    _series: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        real_number("beam noise correlation length", self.correlation_length_m, low=10.0, high=1e5, unit="m")
        real_number("beam noise scale", self.scale, low=0.0, high=10.0, unit="1")
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            from ..errors import InputError
            raise InputError(f"must be a whole number >= 0, not {self.seed!r}", field="beam noise seed")
        rng = np.random.default_rng([int(self.seed), 0x1A5])
        n = int(NOISE_RANGE_M / GRID_M) + 1
        white = rng.standard_normal((2, n))
        rho = math.exp(-GRID_M / self.correlation_length_m)
        gain = math.sqrt(1.0 - rho * rho)
        from scipy.signal import lfilter
        # x[k] = rho x[k-1] + gain w[k], x[0] = w[0]: stationary from the first sample
        series = lfilter([gain], [1.0, -rho], white[:, 1:], axis=1, zi=rho * white[:, :1])[0]
        self._series = np.hstack([white[:, :1], series])

    def _unit(self, channel: int, distance_m: float) -> float:
        if not math.isfinite(distance_m):
            from ..errors import InputError
            raise InputError(f"must be a finite distance before the threshold, not {distance_m!r}",
                             field="beam noise distance")
        s = min(max(distance_m, 0.0), NOISE_RANGE_M) / GRID_M
        k = min(int(s), self._series.shape[1] - 2)
        f = s - k
        return float((1.0 - f) * self._series[channel, k] + f * self._series[channel, k + 1])

    def localizer_ddm(self, distance_m: float) -> float:
        """The localizer bend at ``distance_m`` before the threshold, DDM."""
        return self.scale * localizer_bend_ddm_95(distance_m) / Z_95 * self._unit(0, distance_m)

    def glide_path_ddm(self, distance_m: float, glide_path_rad: float, glide_path_distance_m: float) -> float:
        """The glide path bend at ``distance_m`` before the threshold, DDM."""
        amplitude = glide_path_bend_ddm_95(distance_m, glide_path_rad, glide_path_distance_m)
        return self.scale * amplitude / Z_95 * self._unit(1, distance_m)
