"""What a simulation reads from JSBSim every frame, and the winds it writes.

:class:`FrameReader` reads one row of JSBSim values per frame through cached property nodes and
converts the rows to SI at the end (:meth:`FrameReader.to_si`); :class:`AirWriter` writes the steady
wind (through JSBSim's IC), the gust velocity (NED) and the turbulence rates (body axes) the Python
environment computes. Names, units and descriptions of the signals are here, with their JSBSim
properties; the numeric core never sees a property string.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from . import properties as P
from .units import KGM3_PER_SLUGFT3, M_PER_FT, N_PER_LBF, PA_PER_PSF

__all__ = ["FrameReader", "FrameSignal", "AirWriter", "STATE_SIGNALS"]


@dataclass(frozen=True)
class FrameSignal:
    """One signal read every frame: log name, property, scale to SI, SI unit, description."""

    name: str
    prop: str
    scale: float
    unit: str
    description: str


_AIRFRAME = (
    FrameSignal("phi", P.ATTITUDE_RAD[0], 1.0, "rad", "bank angle"),
    FrameSignal("theta", P.ATTITUDE_RAD[1], 1.0, "rad", "pitch angle"),
    FrameSignal("psi", P.ATTITUDE_RAD[2], 1.0, "rad", "heading"),
    FrameSignal("p", P.BODY_RATES_RAD_S[0], 1.0, "rad/s", "body roll rate"),
    FrameSignal("q", P.BODY_RATES_RAD_S[1], 1.0, "rad/s", "body pitch rate"),
    FrameSignal("r", P.BODY_RATES_RAD_S[2], 1.0, "rad/s", "body yaw rate"),
    FrameSignal("u", P.BODY_VELOCITY_FPS[0], M_PER_FT, "m/s", "body x velocity over ground"),
    FrameSignal("v", P.BODY_VELOCITY_FPS[1], M_PER_FT, "m/s", "body y velocity over ground"),
    FrameSignal("w", P.BODY_VELOCITY_FPS[2], M_PER_FT, "m/s", "body z velocity over ground"),
    FrameSignal("lat", P.LATITUDE_RAD, 1.0, "rad", "geodetic latitude"),
    FrameSignal("lon", P.LONGITUDE_RAD, 1.0, "rad", "longitude"),
    FrameSignal("h", P.H_AGL_FT, M_PER_FT, "m", "height above ground"),
)
_ENGINE_SPEED = FrameSignal("engine_speed", P.PROPELLER_RPM, math.pi / 30, "rad/s", "propeller speed")
_AIR_DATA = (
    FrameSignal("V_s", P.AIRSPEED_FPS, M_PER_FT, "m/s", "true airspeed"),
    FrameSignal("alpha", P.ALPHA_RAD, 1.0, "rad", "angle of attack (air-relative)"),
    FrameSignal("beta", P.BETA_RAD, 1.0, "rad", "sideslip angle (air-relative)"),
    FrameSignal("gamma", P.GAMMA_RAD, 1.0, "rad", "flight-path angle over ground"),
    FrameSignal("vn", P.VELOCITY_NED_FPS[0], M_PER_FT, "m/s", "north velocity over ground"),
    FrameSignal("ve", P.VELOCITY_NED_FPS[1], M_PER_FT, "m/s", "east velocity over ground"),
    FrameSignal("vd", P.VELOCITY_NED_FPS[2], M_PER_FT, "m/s", "down velocity over ground"),
    FrameSignal("fx_aero", P.AERO_FORCE_LBS[0], N_PER_LBF, "N", "aerodynamic x force"),
    FrameSignal("fy_aero", P.AERO_FORCE_LBS[1], N_PER_LBF, "N", "aerodynamic y force"),
    FrameSignal("fz_aero", P.AERO_FORCE_LBS[2], N_PER_LBF, "N", "aerodynamic z force"),
    FrameSignal("fx_prop", P.PROP_FORCE_LBS[0], N_PER_LBF, "N", "propeller x force"),
    FrameSignal("fy_prop", P.PROP_FORCE_LBS[1], N_PER_LBF, "N", "propeller y force"),
    FrameSignal("fz_prop", P.PROP_FORCE_LBS[2], N_PER_LBF, "N", "propeller z force"),
    FrameSignal("qbar", P.QBAR_PSF, PA_PER_PSF, "Pa", "dynamic pressure"),
    FrameSignal("p_static", P.STATIC_PRESSURE_PSF, PA_PER_PSF, "Pa", "static pressure"),
    FrameSignal("rho", P.DENSITY_SLUGFT3, KGM3_PER_SLUGFT3, "kg/m^3", "air density"),
)
#: the signals whose NaN ends a run (the airframe state and the engine speed)
STATE_SIGNALS = tuple(s.name for s in _AIRFRAME) + ("engine_speed",)


def _signals(plant) -> list[FrameSignal]:
    """The signals of ``plant``'s aircraft: airframe, engine speed (if it has a propeller), air data,
    forces, the position of every surface and the throttle after its saturation."""
    pm = plant.fdm.get_property_manager()
    signals = list(_AIRFRAME)
    if pm.hasNode(P.PROPELLER_RPM):
        signals.append(_ENGINE_SPEED)
    signals += _AIR_DATA
    surfaces = plant.surface_positions()
    link = plant.session.link
    for name in surfaces:
        prop = link.surface_positions[name] if link is not None else P.surface_position_rad(name)
        signals.append(FrameSignal(f"{name}_pos", prop, 1.0, "rad", f"{name} position"))
    if link is not None:
        throttle = link.throttle_position
    else:
        throttle = P.THROTTLE_POS if plant.fdm.get_propulsion().get_num_engines() else None
    if throttle is not None and pm.hasNode(throttle):
        signals.append(FrameSignal("throttle_pos", throttle, 1.0, "1", "throttle after saturation"))
    return signals


class FrameReader:
    """Reads the frame signals of a plant, one row (JSBSim units) per call.

    Parameters
    ----------
    plant : Plant
        The aircraft.

    Attributes
    ----------
    signals : list of FrameSignal
    index : dict of str to int
        Column of each signal in a row.
    """

    def __init__(self, plant):
        self.signals = _signals(plant)
        self.index = {s.name: i for i, s in enumerate(self.signals)}
        pm = plant.fdm.get_property_manager()
        self._getters = [pm.get_node(s.prop, False).get_double_value for s in self.signals]
        self.state_columns = [self.index[n] for n in STATE_SIGNALS if n in self.index]

    def read(self) -> list[float]:
        """One row of raw JSBSim values, in :attr:`signals` order."""
        return [g() for g in self._getters]

    def scale(self, name: str) -> float:
        """Factor from the raw value of signal ``name`` to SI."""
        return self.signals[self.index[name]].scale

    def to_si(self, rows: np.ndarray) -> dict:
        """Rows (frames x signals, raw) as SI arrays by name."""
        rows = np.asarray(rows, dtype=float).reshape(len(rows), len(self.signals))
        return {s.name: rows[:, j] * s.scale for j, s in enumerate(self.signals)}


class AirWriter:
    """Writes the Python environment's winds into JSBSim (SI in, JSBSim units out).

    Parameters
    ----------
    plant : Plant
        The aircraft.
    """

    def __init__(self, plant):
        self.fdm = plant.fdm
        pm = self.fdm.get_property_manager()
        self._gust = [pm.get_node(p, True).set_double_value for p in P.GUST_NED_FPS]
        self.has_turbulence_rates = all(pm.hasNode(p) for p in P.TURBULENCE_RATE_RAD_S.values())
        self._rates = [pm.get_node(p).set_double_value for p in P.TURBULENCE_RATE_RAD_S.values()] \
            if self.has_turbulence_rates else []

    def set_steady_wind(self, ned_mps: Sequence[float]) -> None:
        """A horizontal steady wind (NED, m/s) through JSBSim's IC, which ``run_ic`` applies."""
        north, east = float(ned_mps[0]), float(ned_mps[1])
        speed = math.hypot(north, east)
        self.fdm[P.IC["wind_speed_fps"]] = speed / M_PER_FT
        self.fdm[P.IC["wind_to_deg"]] = math.degrees(math.atan2(east, north)) if speed else 0.0

    def set_gust_ned(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        """Air-mass velocity on top of the steady wind, NED, m/s."""
        g = self._gust
        g[0](north_mps / M_PER_FT)
        g[1](east_mps / M_PER_FT)
        g[2](down_mps / M_PER_FT)

    def set_turbulence_rates(self, p: float, q: float, r: float) -> None:
        """Body-axis turbulence rates added to what the aerodynamics sees (uavtools aircraft), rad/s."""
        rates = self._rates
        rates[0](p)
        rates[1](q)
        rates[2](r)

    def calm(self) -> None:
        """No gust and no turbulence rates (the steady wind is left as it is)."""
        self.set_gust_ned(0.0, 0.0, 0.0)
        if self.has_turbulence_rates:
            self.set_turbulence_rates(0.0, 0.0, 0.0)

    def still_air(self) -> None:
        """No wind, gust or turbulence (the trim and the linearization evaluate still air)."""
        f = self.fdm
        f[P.IC["wind_speed_fps"]] = 0.0
        for prop in P.GUST_NED_FPS + P.WIND_NED_FPS:
            f[prop] = 0.0
        if self.has_turbulence_rates:
            self.set_turbulence_rates(0.0, 0.0, 0.0)
