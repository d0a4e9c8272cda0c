"""The aircraft's starting point: its ``script_start`` initial condition, read through JSBSim.

The trim holds heading and height where this puts them (UMN: psi and Ze known), starts from its
airspeed, and the flat-Earth origin (``Xe = Ye = 0``) is its position. Aircraft without one (JSBSim's
stock aircraft) start from :data:`DEFAULT_INITIAL`.
"""

from __future__ import annotations

import atexit
import os
import tempfile

from ..files import temporary_name
from ..layout import SCRIPT_START_IC, aircraft_folder
from . import properties as P
from .units import M_PER_FT

__all__ = ["initial_condition_of", "DEFAULT_INITIAL", "CANONICAL_IC_XML", "canonical_ic_file"]

#: where a trim holds heading and height, and starts its speed, for an aircraft without a
#: ``script_start`` initial condition (UMN setup: h = 100 m)
DEFAULT_INITIAL = {"latitude": 0.0, "longitude": 0.0, "h": 100.0, "psi": 0.0, "V_s": 20.0}


def initial_condition_of(session) -> dict:
    """Latitude, longitude (rad), height ``h`` (m), heading ``psi`` (rad) and airspeed ``V_s`` (m/s)
    of the aircraft's ``script_start`` IC, else :data:`DEFAULT_INITIAL`. Read through JSBSim's own IC
    loader, once per session."""
    cached = getattr(session, "initial", None)
    if cached is not None:
        return cached
    values = dict(DEFAULT_INITIAL)
    if (aircraft_folder(session.root, session.aircraft) / f"{SCRIPT_START_IC}.xml").is_file():
        f = session.fdm
        session.activate()
        if f.load_ic(SCRIPT_START_IC, True):
            values = {"latitude": f[P.IC["latitude_rad"]], "longitude": f[P.IC["longitude_rad"]],
                      "h": f[P.IC[session.height_ic_key]] * M_PER_FT, "psi": f[P.IC["psi_rad"]],
                      "V_s": f[P.IC["airspeed_fps"]] * M_PER_FT}
    session.initial = values
    return values


#: the initial condition every :meth:`uavtools.fdm.plant.Plant.reset` starts from: at rest, level, heading north, over
#: the pole at JSBSim's reference radius (any fixed point serves: JSBSim converts each new ``ic/``
#: value from the position, orientation and velocity it holds, so they must start the same)
CANONICAL_IC_XML = b"""<?xml version="1.0"?>
<initialize name="uavtools-canonical" version="2.0">
  <position frame="ECEF"><x unit="FT">20925646.325459313</x><y unit="FT">0</y><z unit="FT">0</z></position>
  <orientation unit="RAD" frame="LOCAL"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orientation>
  <velocity unit="FT/SEC" frame="BODY"><x>0</x><y>0</y><z>0</z></velocity>
  <attitude_rate unit="RAD/SEC" frame="BODY"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></attitude_rate>
</initialize>
"""
_CANONICAL_IC_PATH: dict = {}


def canonical_ic_file() -> str:
    """The path of :data:`CANONICAL_IC_XML`, written once per process into the temporary folder
    (removed at exit; a killed process's copy is a stale temporary, removed by the next)."""
    path = _CANONICAL_IC_PATH.get("path")
    if path is None or not os.path.exists(path):
        path = os.path.join(tempfile.gettempdir(), temporary_name("uavtools-ic", False, ".xml"))
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
        with os.fdopen(fd, "wb") as handle:
            handle.write(CANONICAL_IC_XML)
        _CANONICAL_IC_PATH["path"] = path
        atexit.register(lambda: os.path.exists(path) and os.unlink(path))
    return path
