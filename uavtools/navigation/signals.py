"""The signals of ILS, VOR and DME stations at an aircraft position (ICAO Annex 10 Volume I, CAT I;
the stations' standards are in :mod:`uavtools.navigation.stations`).

Geometry: straight lines from each antenna (radio beams), in the local north-east-down frame of the
runway threshold or the station (:mod:`uavtools.navigation.geodesy`).

* **Localizer**: the angle at the antenna between the course line (pointing to the approach) and
  the aircraft, positive when the aircraft is right of the centreline seen in the landing
  direction (the side where the 150 Hz tone predominates: the needle says fly left).
  ``DDM = 0.155 angle / half sector``, linear up to 0.180 and held there out to the coverage edge
  (ICAO asks for at least 0.155 beyond the linear sector); no signal behind the antenna (its back
  course) or outside coverage.
* **Glide slope**: the elevation angle above the horizontal at the glide path's reference point;
  the deviation from the path angle theta is positive above the path (90 Hz predominating: fly
  down); ``DDM = 0.0875 deviation / (0.12 theta)``, linear up to 0.22 and held; no signal outside
  its sector.
* **Cockpit indicator** (ICAO Annex 10 Attachment C 2.7: a standard deflection of 150 uA at DDM
  0.155 for the localizer and 0.175 for the glide path): the current ``150 DDM / 0.155`` (or
  ``/ 0.175``) uA, and dots at 75 uA a dot (two dots full scale, the usual flight display).
* **VOR**: the radial (bearing of the aircraft from the station, true), the bearing to it, the
  TO/FROM sense and the course deviation for a selected course (positive with the aircraft right of
  the course line in its direction of flight), 2 deg a dot (10 deg full scale, 5 dots); no bearing
  inside the cone of silence.
* **DME**: the slant range.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Optional, Sequence

from ..earth import WGS84, Planet, planet_named
from ..errors import InputError
from ..validate import real_number
from .geodesy import ned_offset, offset_position
from .stations import Dme, Runway, Vor, checked_position

__all__ = ["LocalizerSignal", "GlideSlopeSignal", "VorSignal", "localizer", "glide_slope", "vor_signal", "runway_coordinates", "indicator", "held",
           "dme_range_m", "navaid_signals", "signals_along", "LOCALIZER_DDM_FULL", "GLIDE_SLOPE_DDM_FULL", "MAX_STATION_DISTANCE_M"]

#: ICAO: the localizer's DDM at its half course sector, and the glide path's at 0.12 theta
LOCALIZER_DDM_HALF_SECTOR, GLIDE_SLOPE_DDM_AT_012 = 0.155, 0.0875
#: the DDM of a standard (full-scale) deflection, 150 uA
LOCALIZER_DDM_FULL, GLIDE_SLOPE_DDM_FULL = 0.155, 0.175
FULL_SCALE_UA, UA_PER_DOT = 150.0, 75.0
#: the DDM at which each signal's linear part ends (held beyond)
LOCALIZER_DDM_HELD, GLIDE_SLOPE_DDM_HELD = 0.180, 0.22
#: coverage: localizer +-10 deg to 46.3 km and +-35 deg to 31.5 km, up to 7 deg above the horizontal;
#: glide path +-8 deg to 18.5 km between 0.45 and 1.75 theta
LOCALIZER_COVERAGE = ((math.radians(10.0), 46300.0), (math.radians(35.0), 31500.0))
LOCALIZER_TOP_RAD = math.radians(7.0)
GLIDE_SLOPE_AZIMUTH_RAD, GLIDE_SLOPE_RANGE_M = math.radians(8.0), 18500.0
GLIDE_SLOPE_LOW, GLIDE_SLOPE_HIGH = 0.45, 1.75
#: the VOR's course deviation a dot
VOR_RAD_PER_DOT = math.radians(2.0)
#: farther than this from a station the question makes no sense (an antipode): refused, m
MAX_STATION_DISTANCE_M = 1.0e6


class _Signal:
    """What every signal record does: give itself as a plain dictionary (JSON, SI, rad)."""

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class LocalizerSignal(_Signal):
    """Angle (rad, positive right of the centreline), DDM, indicator current (uA), dots, distance
    right of the centreline (m), and whether the signal is there.

    Attributes
    ----------
    angle_rad : float
        Angle at the antenna from the course line, rad (> 0: right of the centreline).
    ddm : float
        Difference in depth of modulation (> 0: right, fly left).
    current_uA, dots : float
        The cockpit indicator: current (uA) and dots.
    lateral_m : float
        Distance right of the centreline, m.
    valid : bool
        Whether the signal is there (in coverage, in front of the antenna).
    """

    angle_rad: float
    ddm: float
    current_uA: float
    dots: float
    lateral_m: float
    valid: bool


@dataclass(frozen=True)
class GlideSlopeSignal(_Signal):
    """Deviation above the path (rad), elevation angle at the reference point (rad), DDM, current
    (uA), dots, height above the path (m) and whether the signal is there.

    Attributes
    ----------
    deviation_rad : float
        Elevation angle minus the glide path angle, rad (> 0: above the path).
    angle_rad : float
        Elevation angle at the glide path's reference point, rad.
    ddm : float
        Difference in depth of modulation (> 0: above, fly down).
    current_uA, dots : float
        The cockpit indicator: current (uA) and dots.
    vertical_m : float
        Height above the glide path, m.
    valid : bool
        Whether the signal is there (in its sector).
    """

    deviation_rad: float
    angle_rad: float
    ddm: float
    current_uA: float
    dots: float
    vertical_m: float
    valid: bool


@dataclass(frozen=True)
class VorSignal(_Signal):
    """Radial and bearing to the station (rad, true, 0..2 pi), ``"TO"`` or ``"FROM"``, the course
    deviation (rad) and dots for the selected course, the elevation angle above the station (rad),
    and whether a bearing is there (outside the cone of silence).

    Attributes
    ----------
    radial_rad, bearing_to_rad : float
        Bearing of the aircraft from the station and of the station from the aircraft, rad, true.
    to_from : str
        ``"TO"`` or ``"FROM"`` for the selected course.
    deviation_rad, dots : float
        Course deviation, rad (> 0: right of the course line) and dots.
    elevation_rad : float
        Elevation angle of the aircraft above the station, rad.
    valid : bool
        Whether a bearing is there (outside the cone of silence).
    """

    radial_rad: float
    bearing_to_rad: float
    to_from: str
    deviation_rad: float
    dots: float
    elevation_rad: float
    valid: bool


def _aircraft(position: Sequence[float]) -> tuple[float, float, float]:
    if len(position) != 3:
        raise InputError("must be latitude, longitude (rad) and height (m)", field="position")
    return checked_position("position", *position)


def _offset(station: Sequence[float], position: Sequence[float], what: str,
            planet: Planet = WGS84) -> tuple[float, float, float]:
    d = ned_offset(station, _aircraft(position), planet)
    distance = math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
    if distance > MAX_STATION_DISTANCE_M:
        raise InputError(f"is {distance / 1000:.0f} km from the {what}; its signals are defined within "
                         f"{MAX_STATION_DISTANCE_M / 1000:.0f} km (the other side of the Earth has none)",
                         field="position")
    return d


def _runway_axes(runway: Runway, d):
    """(along the landing direction, right of it, up) components of a threshold-frame offset."""
    c, s = math.cos(runway.heading_rad), math.sin(runway.heading_rad)
    return d[0] * c + d[1] * s, -d[0] * s + d[1] * c, -d[2]


def runway_coordinates(runway: Runway, position: Sequence[float], planet: Planet = WGS84) -> tuple[float, float, float]:
    """``position`` in the runway's axes from its threshold: (m along the landing direction, m right
    of the centreline, m up); an aircraft on the approach is at a negative distance along.

    Parameters
    ----------
    runway : Runway
        The runway.
    position : sequence of 3 float
        The aircraft's latitude, longitude (rad) and height above the ellipsoid (m).
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    along_m, right_m, up_m : float
        The straight-line offset from the threshold in the runway's axes, m.

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Runway, offset_position, runway_coordinates
    >>> runway = Runway(math.radians(44.88), math.radians(-93.22), heading_rad=math.radians(90.0))
    >>> position = offset_position(runway.threshold, 20.0, -1000.0, -50.0)
    >>> [round(v, 3) for v in runway_coordinates(runway, position)]
    [-1000.0, -20.0, 50.0]
    """
    return _runway_axes(runway, _offset(runway.threshold, position, "runway threshold", planet))


def indicator(ddm: float, full_scale_ddm: float) -> tuple[float, float]:
    """The cockpit indicator of a DDM: (current uA, dots), full scale ``full_scale_ddm`` at
    :data:`FULL_SCALE_UA`, :data:`UA_PER_DOT` a dot."""
    current = FULL_SCALE_UA * ddm / full_scale_ddm
    return current, current / UA_PER_DOT


def held(x: float, limit: float) -> float:
    """``x`` held within +-``limit`` (a DDM beyond its linear part)."""
    return max(-limit, min(limit, x))


def localizer(runway: Runway, position: Sequence[float], planet: Planet = WGS84) -> LocalizerSignal:
    """The localizer's signal at ``position`` (latitude, longitude rad, height m on ``planet``).

    Parameters
    ----------
    runway : Runway
        The runway whose localizer it is.
    position : sequence of 3 float
        The aircraft's latitude, longitude (rad) and height above the ellipsoid (m).
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    LocalizerSignal

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Runway, localizer, offset_position
    >>> runway = Runway(math.radians(44.88), math.radians(-93.22), heading_rad=0.0)
    >>> position = offset_position(runway.threshold, -3000.0, 50.0, -160.0)
    >>> signal = localizer(runway, position)
    >>> print(f"{signal.lateral_m:.1f} m right, {signal.dots:.2f} dots, valid {signal.valid}")
    50.0 m right, 0.49 dots, valid True
    """
    along, right, up = _runway_axes(runway, _offset(runway.threshold, position, "runway threshold", planet))
    ahead = runway.localizer_distance_m - along          # in front of the antenna, towards the approach
    angle = math.atan2(right, ahead)
    horizontal = math.hypot(ahead, right)
    ddm = held(LOCALIZER_DDM_HALF_SECTOR * angle / runway.localizer_half_sector_rad, LOCALIZER_DDM_HELD)
    slant = math.hypot(horizontal, up)
    covered = ahead > 0.0 and any(abs(angle) <= width and slant <= reach for width, reach in LOCALIZER_COVERAGE)
    valid = covered and math.atan2(up, horizontal) <= LOCALIZER_TOP_RAD
    return LocalizerSignal(angle, ddm, *indicator(ddm, LOCALIZER_DDM_FULL), right, bool(valid))


def glide_slope(runway: Runway, position: Sequence[float], planet: Planet = WGS84) -> GlideSlopeSignal:
    """The glide slope's signal at ``position`` (latitude, longitude rad, height m on ``planet``).

    Parameters
    ----------
    runway : Runway
        The runway whose glide path it is.
    position : sequence of 3 float
        The aircraft's latitude, longitude (rad) and height above the ellipsoid (m).
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    GlideSlopeSignal

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Runway, glide_slope, offset_position
    >>> runway = Runway(math.radians(44.88), math.radians(-93.22), heading_rad=0.0)
    >>> signal = glide_slope(runway, offset_position(runway.threshold, -3000.0, 0.0, -200.0))
    >>> print(f"{signal.vertical_m:.1f} m above the path, at {math.degrees(signal.angle_rad):.3f} deg")
    27.1 m above the path, at 3.468 deg
    >>> signal.dots > 0, signal.valid
    (True, True)
    """
    along, right, up = _runway_axes(runway, _offset(runway.threshold, position, "runway threshold", planet))
    ahead = runway.glide_path_distance_m - along         # from the reference point towards the approach
    horizontal = math.hypot(ahead, right)
    angle = math.atan2(up, horizontal)
    theta = runway.glide_path_rad
    deviation = angle - theta
    ddm = held(GLIDE_SLOPE_DDM_AT_012 * deviation / (0.12 * theta), GLIDE_SLOPE_DDM_HELD)
    valid = (ahead > 0.0 and abs(math.atan2(right, ahead)) <= GLIDE_SLOPE_AZIMUTH_RAD
             and horizontal <= GLIDE_SLOPE_RANGE_M and GLIDE_SLOPE_LOW * theta <= angle <= GLIDE_SLOPE_HIGH * theta)
    return GlideSlopeSignal(deviation, angle, ddm, *indicator(ddm, GLIDE_SLOPE_DDM_FULL),
                            up - horizontal * math.tan(theta), bool(valid))


def _wrap(angle: float) -> float:
    """An angle in (-pi, pi]."""
    wrapped = math.fmod(angle + math.pi, 2.0 * math.pi)
    return (wrapped + 2.0 * math.pi if wrapped <= 0.0 else wrapped) - math.pi


def vor_signal(station: Vor, position: Sequence[float], course_rad: float = 0.0,
               planet: Planet = WGS84) -> VorSignal:
    """The VOR's signal at ``position`` for the selected course ``course_rad`` (true).

    Parameters
    ----------
    station : Vor
        The VOR.
    position : sequence of 3 float
        The aircraft's latitude, longitude (rad) and height above the ellipsoid (m).
    course_rad : float
        The selected course, rad, true.
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    VorSignal

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Vor, offset_position, vor_signal
    >>> vor = Vor(math.radians(45.0), math.radians(-93.0))
    >>> position = offset_position(vor.position, 0.0, 10000.0, -1000.0)
    >>> signal = vor_signal(vor, position, course_rad=math.radians(90.0))
    >>> print(f"radial {math.degrees(signal.radial_rad):.1f} deg {signal.to_from}, {signal.dots:.2f} dots")
    radial 90.0 deg FROM, 0.00 dots
    """
    course = real_number("course", course_rad, low=-2 * math.pi, high=2 * math.pi, unit="rad")
    north, east, down = _offset(station.position, position, "VOR", planet)
    radial = math.atan2(east, north) % (2.0 * math.pi)
    elevation = math.atan2(-down, math.hypot(north, east))
    from_side = abs(_wrap(radial - course)) <= math.pi / 2
    deviation = _wrap(radial - course) if from_side else _wrap(course + math.pi - radial)
    valid = elevation < math.pi / 2 - station.cone_half_angle_rad and math.hypot(north, east) > 0.0
    return VorSignal(radial, (radial + math.pi) % (2.0 * math.pi), "FROM" if from_side else "TO",
                     deviation, deviation / VOR_RAD_PER_DOT, elevation, bool(valid))


def dme_range_m(station: Dme, position: Sequence[float], planet: Planet = WGS84) -> float:
    """The slant range from the DME to ``position``, m.

    Parameters
    ----------
    station : Dme
        The DME.
    position : sequence of 3 float
        The aircraft's latitude, longitude (rad) and height above the ellipsoid (m).
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    float
        The straight-line distance, m.

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Dme, dme_range_m, offset_position
    >>> dme = Dme(math.radians(45.0), math.radians(-93.0))
    >>> round(dme_range_m(dme, offset_position(dme.position, 3000.0, 4000.0, 0.0)), 3)
    5000.0
    """
    d = _offset(station.position, position, "DME", planet)
    return math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)


def navaid_signals(runway: Runway, position: Sequence[float], vor: Optional[Vor] = None,
                   course_rad: float = 0.0, planet: Planet = WGS84) -> dict:
    """Every signal at ``position``: the localizer, the glide slope, the DME at the localizer (a
    DME paired with the ILS), the horizontal distance to the threshold and the position in the
    runway's axes (:func:`runway_coordinates`), and the VOR with a DME if one is given; SI units
    and rad.

    Parameters
    ----------
    runway : Runway
        The runway and its ILS.
    position : sequence of 3 float
        The aircraft's latitude, longitude (rad) and height above the ellipsoid (m).
    vor : Vor, optional
        A VOR (with a DME) to add.
    course_rad : float
        The VOR course selected, rad, true.
    planet : Planet
        The ellipsoid (:mod:`uavtools.earth`; default WGS84).

    Returns
    -------
    dict
        ``localizer`` and ``glide_slope`` (each signal as a dict), ``ils_dme_m``,
        ``threshold_distance_m``, ``runway_along_m``, ``runway_right_m``, and with a VOR ``vor``
        and ``vor_dme_m``.

    Examples
    --------
    >>> import math
    >>> from uavtools.navigation import Runway, navaid_signals, offset_position
    >>> runway = Runway(math.radians(44.88), math.radians(-93.22), heading_rad=0.0)
    >>> signals = navaid_signals(runway, offset_position(runway.threshold, -3000.0, 0.0, -157.0))
    >>> sorted(signals)
    ['glide_slope', 'ils_dme_m', 'localizer', 'runway_along_m', 'runway_right_m', 'threshold_distance_m']
    >>> round(signals["ils_dme_m"], 1), round(signals["threshold_distance_m"], 1)
    (6302.0, 3000.0)
    """
    out = {"localizer": localizer(runway, position, planet).to_dict(),
           "glide_slope": glide_slope(runway, position, planet).to_dict()}
    c, s = math.cos(runway.heading_rad), math.sin(runway.heading_rad)
    antenna = offset_position(runway.threshold, runway.localizer_distance_m * c,
                              runway.localizer_distance_m * s, 0.0, planet)
    out["ils_dme_m"] = dme_range_m(Dme(*antenna), position, planet)
    along, right, _ = runway_coordinates(runway, position, planet)
    out["threshold_distance_m"] = math.hypot(along, right)
    out["runway_along_m"], out["runway_right_m"] = along, right
    if vor is not None:
        out["vor"] = vor_signal(vor, position, course_rad, planet).to_dict()
        out["vor_dme_m"] = dme_range_m(Dme(*vor.position), position, planet)
    return out


def signals_along(log, runway: Runway, vor: Optional[Vor] = None, course_rad: float = 0.0,
                  rows: Optional[int] = None) -> dict:
    """The signals at every row of a simulation log, as arrays by name (``localizer_ddm``,
    ``glide_slope_deviation_rad``, ``ils_dme_m``, ...), on the log's own planet (its latitudes are
    that planet's) with the log's heights over its terrain; the stations are placed on that planet
    too.

    Parameters
    ----------
    log : SimulationLog
    runway : Runway
    vor : Vor, optional
    course_rad : float
        The VOR course selected (true).
    rows : int, optional
        Only the first ``rows`` rows (default all).

    Returns
    -------
    dict of str to numpy.ndarray
    """
    import numpy as np
    latitudes, longitudes, heights = (np.asarray(log[name], dtype=float)[:rows] for name in ("lat", "lon", "h"))
    planet = planet_named(log.metadata.get("planet", "flat"), float(latitudes[0]))
    heights = heights + (log.metadata.get("terrain_elevation_m") or 0.0)
    columns: dict = {}
    finite = np.isfinite(latitudes) & np.isfinite(longitudes) & np.isfinite(heights)
    rows = np.nonzero(finite)[0]
    for position in zip(latitudes[rows].tolist(), longitudes[rows].tolist(), heights[rows].tolist()):
        for group, values in navaid_signals(runway, position, vor, course_rad, planet).items():
            items = values.items() if isinstance(values, dict) else ((None, values),)
            for key, value in items:
                name = group if key is None else f"{group}_{key}"
                columns.setdefault(name, []).append(value)
    out = {}
    for name, values in columns.items():
        # a row without a position (the last of a diverged run) has no signal: NaN, or not valid
        kind = bool if isinstance(values[0], bool) else (object if isinstance(values[0], str) else float)
        column = np.full(len(latitudes), False if kind is bool else (None if kind is object else math.nan),
                         dtype=kind)
        column[rows] = values
        out[name] = column
    return out
