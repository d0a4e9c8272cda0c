"""Planets for JSBSim's ``load_planet``, written from an :class:`uavtools.earth.Planet`.

``planet="flat"`` is the UMN flat, non-rotating Earth about the aircraft's origin
(:func:`uavtools.earth.flat_planet`): the plant writes its planet file when it opens the aircraft
(JSBSim reads it at once) and loads it before the aircraft, as JSBSim requires. ``"wgs84"`` keeps
JSBSim's own rotating Earth.
"""

from __future__ import annotations

import os
import tempfile
from typing import Optional

from lxml import etree

from ..earth import Planet, planet_named
from ..files import remove_stale_temporaries, temporary_name
from .units import M_PER_FT

__all__ = ["planet_for", "planet_xml", "load_planet"]


def planet_for(name: str, origin_latitude_rad: float) -> Planet:
    """The planet called ``name`` for an aircraft starting at ``origin_latitude_rad``
    (:func:`uavtools.earth.planet_named`)."""
    return planet_named(name, origin_latitude_rad)


def _sub(parent, tag, text, **attributes):
    el = etree.SubElement(parent, tag, attributes)
    el.text = text if isinstance(text, str) else repr(float(text))
    return el


def planet_xml(planet: Planet) -> bytes:
    """The JSBSim ``<planet>`` file of ``planet`` (valid against JSBSim.xsd)."""
    root = etree.Element("planet", name=planet.name)
    _sub(root, "description", planet.description)
    root.append(etree.Comment(" JSBSim.xsd asks for every child of <planet> (xs:all), so the radii "
                              "appear under both names and a marker property and function are "
                              "declared "))
    _sub(root, "property", "planet/uavtools-planet", value="1")
    function = etree.SubElement(root, "function", name="planet/uavtools-rotation-rate-rad_sec")
    _sub(function, "value", planet.rotation_rate_rad_s)
    root.append(etree.Comment(" radii in ft and GM in ft^3/s^2, converted exactly (JSBSim's own "
                              "m -> ft factor has 9 digits) "))
    a_ft, b_ft = planet.equatorial_radius_m / M_PER_FT, planet.polar_radius_m / M_PER_FT
    _sub(root, "semimajor_axis", a_ft, unit="FT")
    _sub(root, "semiminor_axis", b_ft, unit="FT")
    _sub(root, "equatorial_radius", a_ft, unit="FT")
    _sub(root, "polar_radius", b_ft, unit="FT")
    _sub(root, "rotation_rate", planet.rotation_rate_rad_s, unit="RAD/SEC")
    _sub(root, "GM", planet.gm_m3_s2 / M_PER_FT ** 3, unit="FT3/SEC2")
    _sub(root, "J2", planet.j2)
    etree.indent(root, space="  ")
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)


_STALE_REMOVED = False


def load_planet(fdm, planet: Planet) -> Optional[str]:
    """Load ``planet`` into a fresh FGFDMExec (before its aircraft); None for JSBSim's own Earth,
    else a problem message."""
    if planet.builtin:
        return None
    global _STALE_REMOVED
    folder = tempfile.gettempdir()
    if not _STALE_REMOVED:            # planet files of killed processes, once per process
        remove_stale_temporaries(folder)
        _STALE_REMOVED = True
    path = os.path.join(folder, temporary_name("uavtools-planet", hidden=False, extension=".xml"))
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(planet_xml(planet))
        if not fdm.load_planet(path, False):
            return f"planet: JSBSim could not load the {planet.name!r} planet"
    finally:
        os.unlink(path)
    return None
