"""A navigation receiver for a controller: the ILS, VOR and DME signals from the GPS position
channels of each controller sample, on the plant's planet over its terrain, with the stations'
beam noise (:mod:`uavtools.navigation.noise`) if given.

The GPS channels ``lat lon alt`` are the plant's (``alt`` is the height above its ground); the
receiver adds the terrain elevation to have the height above the ellipsoid (or the sphere of the
``flat`` planet, :func:`uavtools.earth.planet_named`) that the stations are placed on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Mapping

from ..earth import planet_named
from .signals import (
    GLIDE_SLOPE_DDM_AT_012,
    GLIDE_SLOPE_DDM_FULL,
    GLIDE_SLOPE_DDM_HELD,
    LOCALIZER_DDM_FULL,
    LOCALIZER_DDM_HALF_SECTOR,
    LOCALIZER_DDM_HELD,
    GlideSlopeSignal,
    LocalizerSignal,
    dme_range_m,
    glide_slope,
    held,
    indicator,
    localizer,
    runway_coordinates,
    vor_signal,
)
from .stations import Dme

__all__ = ["NavigationReceiver", "VorTrack"]


@dataclass(frozen=True)
class VorTrack:
    """A VOR course as a track to fly: the course deviation (rad), the distance right of the
    course line (m, with the DME's range), the slant range (m) and whether the bearing is there.

    Attributes
    ----------
    deviation_rad : float
        Course deviation, rad (> 0: right of the course line).
    lateral_m : float
        Distance right of the course line, m.
    range_m : float
        Slant range to the VOR's DME, m.
    valid : bool
        Whether a bearing is there.
    """

    deviation_rad: float
    lateral_m: float
    range_m: float
    valid: bool


class NavigationReceiver:
    """The signals at a controller sample's position (see the module notes).

    Parameters
    ----------
    config : ControllerConfig
        Its ``planet`` and ``terrain_elevation_m``; the trim sensors' latitude sets the flat
        planet's origin.
    runway : Runway, optional
    vor : Vor, optional
        With a DME at it.
    beam_noise : BeamNoise, optional
    """

    def __init__(self, config, runway=None, vor=None, beam_noise=None):
        self.planet = planet_named(config.planet, float(config.trim_sensors.get("lat", 0.0)))
        self.elevation_m = float(config.terrain_elevation_m or 0.0)
        self.runway, self.vor_station, self.beam_noise = runway, vor, beam_noise
        self.vor_dme = Dme(*vor.position) if vor is not None else None

    def position(self, sensors: Mapping[str, float]) -> tuple[float, float, float]:
        """(latitude, longitude rad, height m above the planet's surface) of the GPS channels."""
        return (sensors["lat"], sensors["lon"], sensors["alt"] + self.elevation_m)

    def localizer(self, t: float, sensors: Mapping[str, float]) -> LocalizerSignal:
        """The localizer signal, with its bend."""
        position = self.position(sensors)
        signal = localizer(self.runway, position, self.planet)
        if self.beam_noise is None:
            return signal
        along, _, _ = runway_coordinates(self.runway, position, self.planet)
        bend = self.beam_noise.localizer_ddm(-along)
        angle = signal.angle_rad + bend * self.runway.localizer_half_sector_rad / LOCALIZER_DDM_HALF_SECTOR
        distance = self.runway.localizer_distance_m - along
        # the bent DDM held where the beam's is (ICAO: 0.180 beyond the linear sector)
        ddm = held(signal.ddm + bend, LOCALIZER_DDM_HELD)
        current, dots = indicator(ddm, LOCALIZER_DDM_FULL)
        return replace(signal, angle_rad=angle, ddm=ddm, current_uA=current, dots=dots,
                       lateral_m=distance * math.tan(angle))

    def glide_slope(self, t: float, sensors: Mapping[str, float]) -> GlideSlopeSignal:
        """The glide slope signal, with its bend."""
        position = self.position(sensors)
        signal = glide_slope(self.runway, position, self.planet)
        if self.beam_noise is None:
            return signal
        along, right, _ = runway_coordinates(self.runway, position, self.planet)
        runway = self.runway
        bend = self.beam_noise.glide_path_ddm(-along, runway.glide_path_rad, runway.glide_path_distance_m)
        shift = bend * 0.12 * runway.glide_path_rad / GLIDE_SLOPE_DDM_AT_012
        horizontal = math.hypot(runway.glide_path_distance_m - along, right)
        ddm = held(signal.ddm + bend, GLIDE_SLOPE_DDM_HELD)
        current, dots = indicator(ddm, GLIDE_SLOPE_DDM_FULL)
        return replace(signal, deviation_rad=signal.deviation_rad + shift, ddm=ddm, current_uA=current,
                       dots=dots, vertical_m=signal.vertical_m + horizontal * math.tan(shift))

    def vor(self, sensors: Mapping[str, float], course_rad: float) -> VorTrack:
        """The VOR course ``course_rad`` (true) as a track."""
        position = self.position(sensors)
        signal = vor_signal(self.vor_station, position, course_rad, self.planet)
        slant = dme_range_m(self.vor_dme, position, self.planet)
        horizontal = slant * math.cos(signal.elevation_rad)
        return VorTrack(signal.deviation_rad, horizontal * math.sin(signal.deviation_rad), slant, signal.valid)
