"""The aircraft's starting point: its ``script_start`` initial condition, read through JSBSim.

The trim holds heading and height where this puts them (UMN: psi and Ze known), starts from its
airspeed, and the flat-Earth origin (``Xe = Ye = 0``) is its position. Aircraft without one (JSBSim's
stock aircraft) start from :data:`DEFAULT_INITIAL`.
"""

from __future__ import annotations

from ..layout import SCRIPT_START_IC, aircraft_folder
from . import properties as P
from .units import M_PER_FT

__all__ = ["initial_condition_of", "DEFAULT_INITIAL"]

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
                      "h": f[P.IC["height_agl_ft"]] * M_PER_FT, "psi": f[P.IC["psi_rad"]],
                      "V_s": f[P.IC["airspeed_fps"]] * M_PER_FT}
    session.initial = values
    return values
