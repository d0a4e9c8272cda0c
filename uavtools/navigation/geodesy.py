"""Geodetic positions, Earth-centred Earth-fixed vectors and local north-east-down frames on a
planet's ellipsoid (WGS84 by default; the ``flat`` and ``fdc`` planets are spheres, so a simulation's
own latitudes are placed on its own planet): the straight-line geometry radio beams follow.

* ``geodetic_to_ecef``: the closed form (NIMA TR8350.2 eq. 4-14): ``N = a / sqrt(1 - e^2 sin^2
  lat)``, ``x = (N + h) cos lat cos lon``, ``y = (N + h) cos lat sin lon``, ``z = (N (1 - e^2) + h)
  sin lat``;
* ``ecef_to_geodetic``: the fixed-point iteration on the latitude (converged to 1e-15 rad within a
  few steps at any height an aircraft flies);
* ``ned_rotation``: the rows of the ECEF -> local NED rotation at a geodetic latitude and longitude.
"""

from __future__ import annotations

import math
from typing import Sequence

from ..earth import WGS84, Planet

__all__ = ["geodetic_to_ecef", "ecef_to_geodetic", "ned_rotation", "ned_offset", "offset_position"]


def geodetic_to_ecef(latitude_rad: float, longitude_rad: float, height_m: float,
                     planet: Planet = WGS84) -> tuple[float, float, float]:
    """The ECEF position (m) of a geodetic position (height above the planet's ellipsoid, m).

    Parameters
    ----------
    latitude_rad, longitude_rad : float
        Geodetic latitude and longitude, rad.
    height_m : float
        Height above the ellipsoid, m.
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    x, y, z : float
        Earth-centred Earth-fixed position, m.

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import geodetic_to_ecef
    >>> [round(v, 3) for v in geodetic_to_ecef(0.0, 0.0, 0.0)]
    [6378137.0, 0.0, 0.0]
    >>> [round(v, 3) for v in geodetic_to_ecef(math.pi / 2, 0.0, 0.0)]
    [0.0, 0.0, 6356752.314]
    """
    a, e2 = planet.equatorial_radius_m, planet.eccentricity_squared
    s, c = math.sin(latitude_rad), math.cos(latitude_rad)
    n = a / math.sqrt(1.0 - e2 * s * s)
    return ((n + height_m) * c * math.cos(longitude_rad), (n + height_m) * c * math.sin(longitude_rad),
            (n * (1.0 - e2) + height_m) * s)


def ecef_to_geodetic(x: float, y: float, z: float, planet: Planet = WGS84) -> tuple[float, float, float]:
    """Latitude, longitude (rad) and height above the planet's ellipsoid (m) of an ECEF position.

    Parameters
    ----------
    x, y, z : float
        Earth-centred Earth-fixed position, m.
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    latitude_rad, longitude_rad, height_m : float
        Geodetic latitude and longitude (rad) and height above the ellipsoid (m).

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import ecef_to_geodetic, geodetic_to_ecef
    >>> ecef = geodetic_to_ecef(math.radians(45.0), math.radians(-93.0), 300.0)
    >>> latitude, longitude, height = ecef_to_geodetic(*ecef)
    >>> round(math.degrees(latitude), 9), round(math.degrees(longitude), 9), round(height, 6)
    (45.0, -93.0, 300.0)
    """
    a, e2 = planet.equatorial_radius_m, planet.eccentricity_squared
    p = math.hypot(x, y)
    longitude = math.atan2(y, x)
    latitude = math.atan2(z, p * (1.0 - e2))
    for _ in range(20):
        s = math.sin(latitude)
        n = a / math.sqrt(1.0 - e2 * s * s)
        previous, latitude = latitude, math.atan2(z + e2 * n * s, p)
        if abs(latitude - previous) < 1e-15:
            break
    s, c = math.sin(latitude), math.cos(latitude)
    n = a / math.sqrt(1.0 - e2 * s * s)
    height = p / c - n if abs(c) > 1e-3 else z / s - n * (1.0 - e2)
    return latitude, longitude, height


def ned_rotation(latitude_rad: float, longitude_rad: float) -> tuple:
    """The rows of the rotation from ECEF to the local north-east-down frame at a position."""
    sl, cl = math.sin(latitude_rad), math.cos(latitude_rad)
    so, co = math.sin(longitude_rad), math.cos(longitude_rad)
    return ((-sl * co, -sl * so, cl), (-so, co, 0.0), (-cl * co, -cl * so, -sl))


def ned_offset(origin: Sequence[float], position: Sequence[float],
               planet: Planet = WGS84) -> tuple[float, float, float]:
    """The straight-line vector from ``origin`` to ``position`` (each latitude, longitude in rad,
    height m) in the north-east-down frame at ``origin``, m.

    Parameters
    ----------
    origin, position : sequence of 3 float
        Latitude, longitude (rad) and height above the ellipsoid (m).
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    north_m, east_m, down_m : float
        The vector, m.

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import ned_offset, offset_position
    >>> origin = (math.radians(45.0), math.radians(-93.0), 0.0)
    >>> [round(v, 6) for v in ned_offset(origin, offset_position(origin, 1000.0, -500.0, -100.0))]
    [1000.0, -500.0, -100.0]
    """
    o, q = geodetic_to_ecef(*origin, planet=planet), geodetic_to_ecef(*position, planet=planet)
    d = (q[0] - o[0], q[1] - o[1], q[2] - o[2])
    return tuple(r[0] * d[0] + r[1] * d[1] + r[2] * d[2] for r in ned_rotation(origin[0], origin[1]))


def offset_position(origin: Sequence[float], north_m: float, east_m: float, down_m: float,
                    planet: Planet = WGS84) -> tuple[float, float, float]:
    """The geodetic position at a straight-line NED offset from ``origin`` (the inverse of
    :func:`ned_offset`).

    Parameters
    ----------
    origin : sequence of 3 float
        Latitude, longitude (rad) and height above the ellipsoid (m).
    north_m, east_m, down_m : float
        The offset in the north-east-down frame at ``origin``, m.
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    latitude_rad, longitude_rad, height_m : float
        The position (rad, rad, m above the ellipsoid).

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import offset_position
    >>> latitude, longitude, height = offset_position((math.radians(45.0), 0.0, 0.0), 1000.0, 0.0, 0.0)
    >>> print(f"{math.degrees(latitude):.6f} deg N, {height:.3f} m")
    45.008998 deg N, 0.079 m
    """
    o = geodetic_to_ecef(*origin, planet=planet)
    rows = ned_rotation(origin[0], origin[1])
    offset = (north_m, east_m, down_m)
    d = tuple(sum(rows[i][j] * offset[i] for i in range(3)) for j in range(3))
    return ecef_to_geodetic(o[0] + d[0], o[1] + d[1], o[2] + d[2], planet)
