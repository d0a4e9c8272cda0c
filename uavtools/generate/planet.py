"""Planet files for JSBSim's ``load_planet``.

The UMN model flies over a flat, non-rotating Earth with WGS84 gravity and no centrifugal term.
JSBSim cannot be flat, but with a non-rotating WGS84 ellipsoid its equations of motion lose every
Earth-rate term and its gravity (WGS84 with J2, gravitational only) is what the UMN model uses; the
remaining difference is the curvature of the local frame, V/R ~ 3e-6 rad/s at 17 m/s.
"""

from __future__ import annotations

from lxml import etree

from .xmltree import comment, serialize, sub

__all__ = ["PLANETS", "planet_files", "planet_path"]

#: planet name -> file, relative to the JSBSim root. "wgs84" is JSBSim's default (no file).
PLANETS = {"flat": "planets/wgs84-nonrotating.xml"}

WGS84_SEMIMAJOR_M = 6378137.0
WGS84_SEMIMINOR_M = 6356752.314245
WGS84_GM_M3_S2 = 3.986004418e14
JSBSIM_DEFAULT_J2 = 1.0826266836e-3   # FGInertial's default, to keep the default gravity field


def _nonrotating() -> etree._Element:
    root = etree.Element("planet", name="WGS84, not rotating")
    sub(root, "description", "WGS84 ellipsoid, gravity and J2 as JSBSim's default planet, rotation "
                             "rate 0: the non-rotating Earth the UMN model assumes")
    comment(root, "JSBSim.xsd asks for every child of <planet> (xs:all), so the radii appear under "
                  "both names and a marker property and function are declared")
    sub(root, "property", "planet/uavtools-nonrotating", value="1")
    function = sub(root, "function", name="planet/uavtools-rotation-rate-rad_sec")
    sub(function, "value", 0.0)
    comment(root, "WGS84 defining parameters (NIMA TR8350.2)")
    sub(root, "semimajor_axis", WGS84_SEMIMAJOR_M, unit="M")
    sub(root, "semiminor_axis", WGS84_SEMIMINOR_M, unit="M")
    sub(root, "equatorial_radius", WGS84_SEMIMAJOR_M, unit="M")
    sub(root, "polar_radius", WGS84_SEMIMINOR_M, unit="M")
    sub(root, "rotation_rate", 0.0, unit="RAD/SEC")
    sub(root, "GM", WGS84_GM_M3_S2, unit="M3/SEC2")
    sub(root, "J2", JSBSIM_DEFAULT_J2)
    return root


def planet_files() -> dict[str, bytes]:
    return {PLANETS["flat"]: serialize(_nonrotating())}


def planet_path(root, planet: str):
    """Absolute path of a planet file under ``root``, or None for JSBSim's default WGS84."""
    from pathlib import Path
    if planet == "wgs84":
        return None
    if planet not in PLANETS:
        raise ValueError(f"planet: {planet!r} is not known; allowed: wgs84, {', '.join(PLANETS)}")
    return Path(root) / PLANETS[planet]
