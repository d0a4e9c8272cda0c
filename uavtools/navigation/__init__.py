"""Radio navigation: ILS (localizer, glide slope), VOR and DME signals at an aircraft position, for
stations the user places (:mod:`.stations`, :mod:`.signals`, :mod:`.geodesy`)."""

from .geodesy import ecef_to_geodetic, geodetic_to_ecef, ned_offset, offset_position
from .noise import BeamNoise
from .receiver import NavigationReceiver, VorTrack
from .signals import (
    GlideSlopeSignal,
    LocalizerSignal,
    VorSignal,
    dme_range_m,
    glide_slope,
    localizer,
    navaid_signals,
    runway_coordinates,
    signals_along,
    vor_signal,
)
from .stations import Dme, Runway, Vor

__all__ = ["Runway", "Vor", "Dme", "localizer", "glide_slope", "vor_signal", "dme_range_m", "navaid_signals", "signals_along",
           "LocalizerSignal", "GlideSlopeSignal", "VorSignal", "geodetic_to_ecef", "ecef_to_geodetic",
           "ned_offset", "offset_position", "runway_coordinates", "BeamNoise", "NavigationReceiver", "VorTrack"]
