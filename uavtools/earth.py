"""The Earth models uavtools flies over: WGS84 constants, WGS84 normal gravity, and planets.

SI units, radians. A leaf module: the JSBSim adapter turns a :class:`Planet` into JSBSim's planet XML
(:mod:`uavtools.fdm.planets`); nothing here knows JSBSim.

* **WGS84 normal gravity** (NIMA TR8350.2, 3rd ed., eqs. 4-1 and 4-3): Somigliana's closed formula on
  the ellipsoid, ``gamma = gamma_e (1 + k sin^2 phi) / sqrt(1 - e^2 sin^2 phi)``, and the Taylor
  series above it, ``gamma_h = gamma [1 - 2 (1 + f + m - 2 f sin^2 phi) h / a + 3 h^2 / a^2]``. This is
  the gravity of the UMN model (Aerospace Blockset "WGS84 Gravity Model", Taylor series).
* **"flat"**: the UMN flat, non-rotating Earth as JSBSim can carry it, a non-rotating sphere of the
  WGS84 equatorial radius with no J2, so gravity points along the local vertical whatever the
  heading; its GM is chosen so that gravity on the ground below the flat-Earth origin equals the WGS84
  normal gravity there (:func:`flat_planet`). Above the ground it falls as 1/r^2.
* **"wgs84"**: JSBSim's own rotating WGS84 Earth (with J2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["WGS84_A_M", "WGS84_F", "WGS84_E2", "WGS84_GM_M3_S2", "WGS84_OMEGA_RAD_S",
           "WGS84_GAMMA_EQUATOR", "WGS84_GAMMA_POLE", "normal_gravity", "Planet", "flat_planet",
           "WGS84", "PLANET_NAMES"]

# NIMA TR8350.2 (3rd edition, amendment 1, 2000), tables 3.1, 3.3 and 3.4
WGS84_A_M = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_GM_M3_S2 = 3.986004418e14
WGS84_OMEGA_RAD_S = 7.292115e-5
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)
WGS84_GAMMA_EQUATOR = 9.7803253359       # m/s^2
WGS84_GAMMA_POLE = 9.8321849378          # m/s^2
_B = WGS84_A_M * (1.0 - WGS84_F)
#: Somigliana's constant k = b gamma_p / (a gamma_e) - 1 (TR8350.2 table 3.4)
_K = 0.00193185265241
#: m = omega^2 a^2 b / GM (TR8350.2 table 3.4)
_M = 0.00344978650684

#: the planets a plant can be opened on
PLANET_NAMES = ("flat", "wgs84", "fdc")
#: FDC (Rauw): standard gravity and the Earth radius of its inverse-square gravity law
FDC_G0_M_S2 = 9.80665
FDC_EARTH_RADIUS_M = 6371020.0


def normal_gravity(latitude_rad: float, height_m: float = 0.0) -> float:
    """WGS84 normal gravity at a geodetic latitude and a height above the ellipsoid, m/s^2.

    Parameters
    ----------
    latitude_rad : float
        Geodetic latitude, rad.
    height_m : float
        Height above the ellipsoid, m (the Taylor series holds for the lower atmosphere).

    Returns
    -------
    float
        The magnitude of gravity (attraction plus the centrifugal part of the Earth's rotation).
    """
    s2 = math.sin(latitude_rad) ** 2
    gamma = WGS84_GAMMA_EQUATOR * (1.0 + _K * s2) / math.sqrt(1.0 - WGS84_E2 * s2)
    return gamma * (1.0 - 2.0 * (1.0 + WGS84_F + _M - 2.0 * WGS84_F * s2) * height_m / WGS84_A_M
                    + 3.0 * height_m ** 2 / WGS84_A_M ** 2)


@dataclass(frozen=True)
class Planet:
    """A planet JSBSim can load: an ellipsoid (or sphere), its GM, rotation and J2.

    ``builtin``: JSBSim's own Earth, used as it is (no planet file is loaded).
    """

    name: str
    equatorial_radius_m: float
    polar_radius_m: float
    eccentricity_squared: float
    gm_m3_s2: float
    rotation_rate_rad_s: float
    j2: float
    description: str
    builtin: bool = False

    def radii_of_curvature(self, latitude_rad: float, height_m: float = 0.0) -> tuple[float, float]:
        """Meridian and normal radius of curvature at a latitude, plus a height, m."""
        e2 = self.eccentricity_squared
        a = self.equatorial_radius_m
        s2 = math.sin(latitude_rad) ** 2
        return a * (1.0 - e2) / (1.0 - e2 * s2) ** 1.5 + height_m, a / math.sqrt(1.0 - e2 * s2) + height_m

    def surface_gravity_m_s2(self) -> float:
        """GM / R^2 at the equatorial radius (a sphere's gravity on its surface), m/s^2."""
        return self.gm_m3_s2 / self.equatorial_radius_m ** 2


WGS84 = Planet("wgs84", WGS84_A_M, _B, WGS84_E2, WGS84_GM_M3_S2, WGS84_OMEGA_RAD_S, 1.08262982131e-3,
               "JSBSim's rotating WGS84 Earth with J2 (its default)", builtin=True)


def fdc_planet() -> Planet:
    """Delft's FDC Earth: flat and non-rotating, with ``g = 9.80665 (Re/(Re + H))^2``, ``Re =
    6 371 020 m`` (FDC eqs. 3.24-3.31 as ``../shared/reference/beaver.json`` records them): a
    non-rotating sphere of radius Re with ``GM = g0 Re^2`` and no J2, whose gravity is exactly that law.

    Returns
    -------
    Planet
    """
    return Planet("fdc", FDC_EARTH_RADIUS_M, FDC_EARTH_RADIUS_M, 0.0,
                  FDC_G0_M_S2 * FDC_EARTH_RADIUS_M ** 2, 0.0, 0.0,
                  "FDC Earth: non-rotating sphere of radius 6371020 m, no J2, GM = 9.80665 m/s^2 x "
                  "Re^2, so that g = 9.80665 (Re/(Re + H))^2 as in the FDC toolbox")


def flat_planet(origin_latitude_rad: float) -> Planet:
    """The stand-in for the UMN flat, non-rotating Earth about an origin at ``origin_latitude_rad``.

    A non-rotating sphere of radius a (WGS84), J2 = 0, with GM = gamma(phi_0, 0) a^2: gravity on the
    ground below the origin is the WGS84 normal gravity there (9.80597 m/s^2 at the UMN field,
    44.7258 deg N), along the local vertical. At height h it is gamma(phi_0, 0) (a / (a + h))^2,
    which differs from WGS84's gamma(phi_0, h) by 2 h / a (f + m - 2 f sin^2 phi_0) gamma (1.1e-6
    m/s^2 at 100 m), and it does not change with latitude as the aircraft moves (WGS84: 8e-6 m/s^2
    per km north at 45 deg).

    Parameters
    ----------
    origin_latitude_rad : float
        Geodetic latitude of the flat-Earth origin (``Xe = Ye = 0``), rad.

    Returns
    -------
    Planet
    """
    gravity = normal_gravity(origin_latitude_rad, 0.0)
    return Planet("flat", WGS84_A_M, WGS84_A_M, 0.0, gravity * WGS84_A_M ** 2, 0.0, 0.0,
                  "Non-rotating sphere with the WGS84 equatorial radius and no J2, GM = WGS84 normal "
                  f"gravity at latitude {math.degrees(origin_latitude_rad):.7f} deg ({gravity:.9f} "
                  "m/s^2) x a^2: gravity along the local vertical, no Earth-rate terms; the closest "
                  "JSBSim gets to the UMN flat, non-rotating Earth")


def planet_named(name: str, origin_latitude_rad: float) -> Planet:
    """The planet called ``name`` (:data:`PLANET_NAMES`) for an aircraft starting at
    ``origin_latitude_rad`` (the flat planet's gravity is that latitude's)."""
    if name == "flat":
        return flat_planet(origin_latitude_rad)
    if name == "wgs84":
        return WGS84
    if name == "fdc":
        return fdc_planet()
    from .errors import InputError
    raise InputError(f"{name!r} is not known; allowed: {', '.join(PLANET_NAMES)}", field="planet")
