"""Steady wind, the 1-cosine discrete gust, and the magnetic field: the UMN ``Env`` minus turbulence.

* **Steady wind** (inertial, NED): ``W = -speed [cos(from), sin(from), 0]``, blowing *from* the
  direction ``from_direction_rad`` (UMN ``WindSpeed``, ``WindDir``).
* **Discrete gust** per body axis (Aerospace Blockset "Discrete Wind Gust Model", MIL-F-8785C):
  with ``x`` the distance flown since ``start_time_s`` (the integral of the airspeed),
  ``v = 0`` for x < 0, ``v = amplitude/2 (1 - cos(pi x / length))`` for 0 <= x <= length, and
  ``v = amplitude`` beyond: a 1-cosine ramp to a step.
* **Magnetic field**: a fixed NED vector in nT (JSBSim's magnetometer is not reproducible). The
  default is the IGRF-10 (2005) dipole evaluated at the UMN field (44.7258 N, 93.0750 W), a
  documented approximation of the WMM-2005 field the UMN model uses; give the vector of your site
  for real work.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from ..errors import InputError
from ..validate import real_number

__all__ = ["SteadyWind", "DiscreteGust", "MagneticField", "dipole_field_ned"]

#: IGRF-10 epoch 2005 degree-1 Gauss coefficients, nT
IGRF2005_G10, IGRF2005_G11, IGRF2005_H11 = -29556.8, -1671.8, 5080.0
_EARTH_REFERENCE_RADIUS_M = 6371200.0


#: strongest steady wind or gust accepted, m/s (the strongest surface gust measured is 113 m/s)
MAX_WIND_MPS = 100.0
#: longest gust ramp, m
MAX_GUST_LENGTH_M = 1e4


def _finite(name, value, low=-math.inf, high=math.inf, unit=""):
    real_number(name, value, low=low, high=high, unit=unit)


@dataclass(frozen=True)
class SteadyWind:
    """Steady horizontal wind of ``speed_mps`` blowing from ``from_direction_rad`` (0 = from north).

    Parameters
    ----------
    speed_mps : float
        Wind speed, m/s (>= 0).
    from_direction_rad : float
        The direction it blows from, rad, true (0 from north, pi/2 from east).

    Examples
    --------
    >>> import math
    >>> from uavtools.environment import SteadyWind
    >>> wind = SteadyWind(speed_mps=5.0, from_direction_rad=math.radians(90.0))
    >>> [round(v, 3) + 0.0 for v in wind.ned_mps().tolist()]
    [0.0, -5.0, 0.0]
    """

    speed_mps: float = 0.0
    from_direction_rad: float = 0.0

    def __post_init__(self):
        _finite("wind speed_mps", self.speed_mps, 0.0, MAX_WIND_MPS, "m/s")
        _finite("wind from_direction_rad", self.from_direction_rad, -2 * math.pi, 2 * math.pi, "rad")

    def ned_mps(self) -> np.ndarray:
        """The air mass velocity in NED, m/s."""
        d = self.from_direction_rad
        return -self.speed_mps * np.array([math.cos(d), math.sin(d), 0.0])


@dataclass(frozen=True)
class DiscreteGust:
    """1-cosine gust on the body axes (UMN ``GustStartTime``, ``GustLength``, ``GustAmplitude``).

    ``length_m`` and ``amplitude_mps`` are per axis [x, y, z]; a zero length gives a step.

    Parameters
    ----------
    start_time_s : float
        When the gust starts, s.
    length_m : sequence of 3 float
        The distance flown over which each axis's gust builds up, m.
    amplitude_mps : sequence of 3 float
        Each axis's gust velocity once built up, m/s.

    Examples
    --------
    >>> from uavtools.environment import DiscreteGust
    >>> gust = DiscreteGust(start_time_s=1.0, length_m=(10.0, 10.0, 20.0), amplitude_mps=(0.0, 0.0, 2.0))
    >>> [round(v, 3) for v in gust.body_mps(10.0)]
    [0.0, 0.0, 1.0]
    >>> gust.body_mps(-1.0), gust.body_mps(20.0)
    ((0.0, 0.0, 0.0), (0.0, 0.0, 2.0))
    """

    start_time_s: float = 0.0
    length_m: Sequence[float] = (1.0, 1.0, 1.0)
    amplitude_mps: Sequence[float] = (1.0, 1.0, 1.0)

    def __post_init__(self):
        _finite("gust start_time_s", self.start_time_s, 0.0, 3.2e7, "s")
        for name, low, high, unit in (("length_m", 0.0, MAX_GUST_LENGTH_M, "m"),
                                      ("amplitude_mps", -MAX_WIND_MPS, MAX_WIND_MPS, "m/s")):
            values = getattr(self, name)
            if isinstance(values, (str, bytes)) or not hasattr(values, "__len__") or len(values) != 3:
                raise InputError(f"needs three values [x, y, z], got {values!r:.40}", field=f"gust {name}")
            for v in values:
                _finite(f"gust {name}", v, low, high, unit)
        object.__setattr__(self, "_longest_m", float(max(self.length_m)))
        object.__setattr__(self, "_full_mps", tuple(float(a) for a in self.amplitude_mps))

    def body_mps(self, distance_m: float) -> tuple[float, float, float]:
        """Gust velocity (u, v, w) after flying ``distance_m`` since the start (negative: not yet)."""
        if distance_m >= self._longest_m:         # the gust fully developed (most frames)
            return self._full_mps
        out = []
        for length, amplitude in zip(self.length_m, self.amplitude_mps):
            if distance_m < 0:
                out.append(0.0)
            elif distance_m >= length:
                out.append(float(amplitude))
            else:
                out.append(0.5 * amplitude * (1.0 - math.cos(math.pi * distance_m / length)))
        return tuple(out)


def dipole_field_ned(latitude_rad: float, longitude_rad: float, height_m: float = 0.0) -> np.ndarray:
    """Geomagnetic field (NED, nT) of the IGRF-2005 centred dipole, spherical Earth.

    Parameters
    ----------
    latitude_rad, longitude_rad : float
        The position, rad (geocentric on the spherical Earth).
    height_m : float
        Height above the reference radius, m.

    Returns
    -------
    numpy.ndarray
        North, east, down components, nT.

    Examples
    --------
    >>> import math
    >>> from uavtools.environment import dipole_field_ned
    >>> [round(v) for v in dipole_field_ned(math.radians(45.0), math.radians(-93.0))]
    [17375, 1935, 48850]
    """
    r = _EARTH_REFERENCE_RADIUS_M + height_m
    colat = math.pi / 2 - latitude_rad
    a_r3 = (_EARTH_REFERENCE_RADIUS_M / r) ** 3
    g, c, s = IGRF2005_G10, IGRF2005_G11 * math.cos(longitude_rad), IGRF2005_H11 * math.sin(longitude_rad)
    # B = -grad V, V = a (a/r)^2 [g10 cos(colat) + (g11 cos lon + h11 sin lon) sin(colat)]
    radial = 2 * a_r3 * (g * math.cos(colat) + (c + s) * math.sin(colat))          # B_r (up)
    theta = a_r3 * (g * math.sin(colat) - (c + s) * math.cos(colat))               # B_colat (south)
    east = a_r3 * (IGRF2005_G11 * math.sin(longitude_rad) - IGRF2005_H11 * math.cos(longitude_rad))
    return np.array([-theta, east, -radial])


@dataclass(frozen=True)
class MagneticField:
    """A fixed magnetic field vector in NED, nT.

    Parameters
    ----------
    ned_nT : tuple of 3 float
        North, east, down components, nT (default the IGRF-2005 dipole at the UMN field,
        :func:`dipole_field_ned`).
    source : str
        Where the numbers come from.

    Examples
    --------
    >>> from uavtools.environment import MagneticField
    >>> [round(v) for v in MagneticField().ned_nT]
    [17493, 1942, 48680]
    """

    ned_nT: tuple = field(default_factory=lambda: tuple(dipole_field_ned(
        math.radians(44.7258357), math.radians(-93.07501316))))
    source: str = "IGRF-10 (2005) dipole at the UMN field 44.7258 N 93.0750 W (approximates WMM-2005)"

    def __post_init__(self):
        if len(self.ned_nT) != 3:
            raise InputError("needs three values [north, east, down]", field="magnetic field ned_nT")
        for v in self.ned_nT:
            _finite("magnetic field ned_nT", v)
