"""Planet files for JSBSim's ``load_planet``.

The UMN model flies over a flat, non-rotating Earth, gravity along the local vertical. JSBSim cannot
be flat; the closest it gets is a **non-rotating sphere**: its equations of motion lose every
Earth-rate term and gravity (GM/r^2, radial) points exactly along the local vertical, so the heading
cannot change the dynamics. (On the WGS84 ellipsoid JSBSim's gravitational attraction points
0.1 deg away from the geodetic vertical at the UMN field: a 0.017 m/s^2 horizontal component that
turns with the heading.) The sphere has the WGS84 equatorial radius and GM; gravity is 9.798 m/s^2 at
100 m, against 9.806 m/s^2 WGS84 normal gravity at the UMN field (0.08 %). What remains of the
curvature is the turn of the local frame, V/R ~ 3e-6 rad/s at 17 m/s.
"""

from __future__ import annotations

from lxml import etree

from .xmltree import comment, serialize, sub

__all__ = ["PLANETS", "planet_files", "planet_path"]

#: planet name -> file, relative to the JSBSim root. "wgs84" is JSBSim's default (no file).
PLANETS = {"flat": "planets/sphere-nonrotating.xml"}

WGS84_SEMIMAJOR_M = 6378137.0
WGS84_SEMIMINOR_M = 6356752.314245
WGS84_GM_M3_S2 = 3.986004418e14
#: radius of the "flat" planet's sphere
SPHERE_RADIUS_M = WGS84_SEMIMAJOR_M


def _nonrotating() -> etree._Element:
    root = etree.Element("planet", name="sphere, not rotating")
    sub(root, "description", "Non-rotating sphere with the WGS84 equatorial radius and GM, no J2: "
                             "gravity along the local vertical, no Earth-rate terms; the closest "
                             "JSBSim gets to the UMN flat, non-rotating Earth")
    comment(root, "JSBSim.xsd asks for every child of <planet> (xs:all), so the radii appear under "
                  "both names and a marker property and function are declared")
    sub(root, "property", "planet/uavtools-nonrotating", value="1")
    function = sub(root, "function", name="planet/uavtools-rotation-rate-rad_sec")
    sub(function, "value", 0.0)
    comment(root, "WGS84 equatorial radius and GM (NIMA TR8350.2)")
    sub(root, "semimajor_axis", SPHERE_RADIUS_M, unit="M")
    sub(root, "semiminor_axis", SPHERE_RADIUS_M, unit="M")
    sub(root, "equatorial_radius", SPHERE_RADIUS_M, unit="M")
    sub(root, "polar_radius", SPHERE_RADIUS_M, unit="M")
    sub(root, "rotation_rate", 0.0, unit="RAD/SEC")
    sub(root, "GM", WGS84_GM_M3_S2, unit="M3/SEC2")
    sub(root, "J2", 0.0)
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
