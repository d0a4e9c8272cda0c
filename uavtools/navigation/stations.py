"""Radio navigation stations a user places: a runway with its ILS (localizer and glide path), a VOR,
a DME.

Standards (ICAO Annex 10 Volume I, 3.1 and 3.3, CAT I):

* **Localizer**: on the runway centreline beyond the stop end; its course sector (at most 6 deg
  wide) is set so that DDM 0.155 falls 105 m either side of the centreline at the threshold (the
  nominal displacement sensitivity 0.00145 DDM per metre there, 3.1.3.7.1: 0.155/0.00145 = 106.9 m).
  Coverage: +-10 deg of the course line to 46.3 km (25 NM) and +-35 deg to 31.5 km (17 NM).
* **Glide path**: beside the runway, typically 300 m past the threshold, so that the path crosses
  the threshold at the ILS reference datum height (15 m for 3 deg); DDM 0.0875 at 0.12 theta below
  or above the path (3.1.5.6.2, CAT I); coverage +-8 deg of the localizer course line to 18.5 km
  (10 NM), between 0.45 theta and 1.75 theta above the horizontal (3.1.5.3). Glide path angles
  2-4 deg; uavtools refuses 0 and anything above 10 deg.
* **VOR**: radials from the station; above it a cone of silence (no usable bearing; 50 deg from the
  vertical here, a settable value: receivers lose the bearing somewhere between 30 and 60 deg).
* **DME**: slant range to the station.

Positions are WGS84 geodetic: latitude and longitude in rad, heights in m above the ellipsoid.
Headings are true, rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from ..validate import real_number

__all__ = ["Runway", "Vor", "Dme", "MAX_GLIDE_PATH_RAD"]

#: the steepest glide path accepted (ICAO glide paths are 2-4 deg; steep approaches 5.5-7.5 deg)
MAX_GLIDE_PATH_RAD = math.radians(10.0)
#: the lowest and the highest station or aircraft height accepted, m (a position inside the Earth
#: is refused)
LOWEST_HEIGHT_M, HIGHEST_HEIGHT_M = -500.0, 30000.0


def checked_position(field: str, latitude_rad, longitude_rad, height_m) -> tuple[float, float, float]:
    """A geodetic position (rad, rad, m) checked: latitude within +-90 deg, longitude within +-360
    deg, height from :data:`LOWEST_HEIGHT_M` to :data:`HIGHEST_HEIGHT_M`; errors name ``field``."""
    lat = real_number(f"{field} latitude", latitude_rad, low=-math.pi / 2, high=math.pi / 2, unit="rad")
    lon = real_number(f"{field} longitude", longitude_rad, low=-2 * math.pi, high=2 * math.pi, unit="rad")
    h = real_number(f"{field} height", height_m, low=LOWEST_HEIGHT_M, high=HIGHEST_HEIGHT_M, unit="m")
    return lat, lon, h


@dataclass(frozen=True)
class Runway:
    """A runway and its ILS.

    Parameters
    ----------
    latitude_rad, longitude_rad : float
        The threshold, geodetic.
    heading_rad : float
        The landing direction, true.
    elevation_m : float
        The threshold's height above the ellipsoid.
    glide_path_rad : float
        The glide path angle (default 3 deg).
    localizer_distance_m : float
        The localizer antenna's distance beyond the threshold along the heading (default 3300 m:
        a 3000 m runway and 300 m to the antenna).
    glide_path_distance_m : float
        The glide path antenna's distance past the threshold (default 300 m); its reference point is
        on the centreline there, at the threshold's height.
    localizer_half_width_m : float
        Half the course sector at the threshold (ICAO: 105 m; default 0.155 / 0.00145 m).

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Runway
    >>> runway = Runway(math.radians(44.88), math.radians(-93.22), heading_rad=math.radians(300.0))
    >>> round(math.degrees(runway.glide_path_rad), 3), runway.localizer_distance_m
    (3.0, 3300.0)
    >>> round(math.degrees(runway.localizer_half_sector_rad), 3)
    1.855
    >>> Runway(0.78, -1.63, heading_rad=0.0, glide_path_rad=0.0)
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: runway glide path: must be above 0 and at most ...
    """

    latitude_rad: float
    longitude_rad: float
    heading_rad: float
    elevation_m: float = 0.0
    glide_path_rad: float = math.radians(3.0)
    localizer_distance_m: float = 3300.0
    glide_path_distance_m: float = 300.0
    localizer_half_width_m: float = 0.155 / 0.00145

    def __post_init__(self):
        checked_position("runway", self.latitude_rad, self.longitude_rad, self.elevation_m)
        real_number("runway heading", self.heading_rad, low=-2 * math.pi, high=2 * math.pi, unit="rad")
        gp = real_number("runway glide path", self.glide_path_rad, unit="rad")
        if not 0.0 < gp <= MAX_GLIDE_PATH_RAD:
            raise InputError(f"must be above 0 and at most {math.degrees(MAX_GLIDE_PATH_RAD):g} deg "
                             f"({MAX_GLIDE_PATH_RAD:.4f} rad), not {math.degrees(gp):g} deg",
                             field="runway glide path")
        real_number("runway localizer distance", self.localizer_distance_m, low=100.0, high=10000.0, unit="m")
        real_number("runway glide path distance", self.glide_path_distance_m, low=0.0, high=2000.0, unit="m")
        real_number("runway localizer half width", self.localizer_half_width_m, low=10.0, high=500.0, unit="m")

    @property
    def threshold(self) -> tuple[float, float, float]:
        return (self.latitude_rad, self.longitude_rad, self.elevation_m)

    @property
    def localizer_half_sector_rad(self) -> float:
        """Half the localizer's course sector: its half width at the threshold seen from the
        antenna, at most 3 deg (a 6 deg sector)."""
        return min(math.atan2(self.localizer_half_width_m, self.localizer_distance_m), math.radians(3.0))


@dataclass(frozen=True)
class Vor:
    """A VOR at a position (its radials true), with its cone of silence.

    Parameters
    ----------
    latitude_rad, longitude_rad : float
        The station, geodetic.
    elevation_m : float
        Its height above the ellipsoid.
    cone_half_angle_rad : float
        Half the cone of silence above it, from the vertical (default 50 deg).

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Vor
    >>> vor = Vor(math.radians(45.0), math.radians(-93.0), elevation_m=250.0)
    >>> [round(v, 4) for v in vor.position]
    [0.7854, -1.6232, 250.0]
    """

    latitude_rad: float
    longitude_rad: float
    elevation_m: float = 0.0
    cone_half_angle_rad: float = math.radians(50.0)

    def __post_init__(self):
        checked_position("vor", self.latitude_rad, self.longitude_rad, self.elevation_m)
        real_number("vor cone half angle", self.cone_half_angle_rad, low=0.0, high=math.pi / 2, unit="rad")

    @property
    def position(self) -> tuple[float, float, float]:
        return (self.latitude_rad, self.longitude_rad, self.elevation_m)


@dataclass(frozen=True)
class Dme:
    """A DME at a position.

    Parameters
    ----------
    latitude_rad, longitude_rad : float
        The station, geodetic.
    elevation_m : float
        Its height above the ellipsoid.

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Dme
    >>> dme = Dme(math.radians(45.0), math.radians(-93.0))
    >>> round(dme.elevation_m, 1)
    0.0
    >>> Dme(math.radians(95.0), 0.0)
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: dme latitude: must be a number in [-1.5708, 1.5708] rad, not 1.65806
    """

    latitude_rad: float
    longitude_rad: float
    elevation_m: float = 0.0

    def __post_init__(self):
        checked_position("dme", self.latitude_rad, self.longitude_rad, self.elevation_m)

    @property
    def position(self) -> tuple[float, float, float]:
        return (self.latitude_rad, self.longitude_rad, self.elevation_m)
