"""The one writer of JSBSim initial-condition files (``<initialize>``), from SI values.

Used for every aircraft's ``script_start.xml`` and for trim results (``TrimResult.write_initial_condition``).
Speeds and heights are written in ft and ft/s, converted exactly: JSBSim's own metre -> foot factor
has 9 significant digits, so ``unit="M"`` would move a value by up to 5e-10 relative.
"""

from __future__ import annotations

from typing import Mapping, Optional, Sequence

from lxml import etree

from ..errors import InputError
from ..fdm.units import M_PER_FT
from .functions import number_text
from .xmltree import comment, serialize, sub

__all__ = ["initial_condition_xml", "IC_FIELDS"]

#: field -> (JSBSim tag, unit written, SI unit): the order of the file
IC_FIELDS = {"u": ("ubody", "FT/SEC", "m/s"), "v": ("vbody", "FT/SEC", "m/s"),
             "w": ("wbody", "FT/SEC", "m/s"), "latitude": ("latitude", "RAD", "rad"),
             "longitude": ("longitude", "RAD", "rad"), "elevation": ("elevation", "FT", "m"),
             "altitude": ("altitude", "FT", "m"), "altitude_msl": ("altitudeMSL", "FT", "m"),
             "phi": ("phi", "RAD", "rad"), "theta": ("theta", "RAD", "rad"),
             "psi": ("psi", "RAD", "rad"), "p": ("p", "RAD/SEC", "rad/s"),
             "q": ("q", "RAD/SEC", "rad/s"), "r": ("r", "RAD/SEC", "rad/s")}


def initial_condition_xml(name: str, values: Mapping[str, float], comments: Sequence[str] = (),
                          sources: Optional[Mapping[str, str]] = None) -> bytes:
    """A JSBSim ``<initialize>`` file.

    Parameters
    ----------
    name : str
        The ``name`` attribute.
    values : mapping
        Any of :data:`IC_FIELDS` in SI units and rad (``altitude``: height above the terrain, m;
        ``altitude_msl``: above sea level, instead, on a planet without ground; ``elevation``: the
        terrain's height above sea level; ``latitude`` geodetic).
    comments : sequence of str
        Comments at the top of the file.
    sources : mapping, optional
        Field -> source note, written as a comment before the field.

    Returns
    -------
    bytes
        The file content.
    """
    unknown = [k for k in values if k not in IC_FIELDS]
    if unknown:
        raise InputError(f"unknown fields {unknown}; allowed: {', '.join(IC_FIELDS)}", field="initial condition")
    root = etree.Element("initialize", name=name)
    for text in comments:
        comment(root, text)
    comment(root, "speeds and height in ft, converted exactly (JSBSim's own m->ft factor has 9 digits)")
    for key, (tag, unit, si_unit) in IC_FIELDS.items():
        if key not in values:
            continue
        value = float(values[key])
        if sources and key in sources:
            comment(root, f"{key} = {number_text(value)} {si_unit}: {sources[key]}")
        written = value / M_PER_FT if unit.startswith("FT") else value
        attributes = {"unit": unit, "type": "geodetic"} if key == "latitude" else {"unit": unit}
        sub(root, tag, written + 0.0, **attributes)
    return serialize(root)
