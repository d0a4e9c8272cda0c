"""An ILS approach flown by the autopilot (:mod:`uavtools.control.autopilot`) from a trimmed start to
the decision height, and its assessment.

The aircraft starts trimmed straight and level on the extended centreline (or ``start_offset_m``
right of it, heading ``intercept_rad`` towards it), ``start_distance_m`` before the threshold, below
the glide path (by default at 80 % of the path's height there: the glide slope is captured from
below, as published approaches are flown). The autopilot flies the selected heading and height with
the localizer and the glide slope armed, captures and tracks both, and holds the airspeed. The
runway's threshold is on the plant's ground (its terrain elevation is the runway's), on the plant's
planet; on the ``fdc`` planet, which has no ground, heights are above sea level.

The report gives the localizer and glide-slope deviations (dots, DDM, angles, metres) where the
aircraft passes 1000, 500 and 200 ft above the threshold, the capture times and the surface
activity between the glide-slope capture and the decision height. The deviations are the aircraft's
geometric position against the nominal beams (:mod:`uavtools.navigation.signals`); with beam noise
the autopilot flew the bent beams. The window at the decision height (200 ft, ICAO CAT I) is the
stabilised-approach criterion of the Flight Safety Foundation (ALAR Tool Kit, Briefing Note 7.1:
within one dot of the localizer and of the glide slope); :data:`WINDOW_DOTS`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Union

import numpy as np

from ..environment.dryden import LOW_ALTITUDE_LIMIT_M
from ..errors import InputError
from ..validate import real_number
from .autopilot import Autopilot, AutopilotModes

__all__ = ["fly_approach", "ApproachResult", "GATE_HEIGHTS_FT", "DECISION_HEIGHT_M", "WINDOW_DOTS",
           "default_runway"]

FT = 0.3048
#: where the deviations are reported, ft above the threshold
GATE_HEIGHTS_FT = (1000.0, 500.0, 200.0)
#: the CAT I decision height, m (200 ft)
DECISION_HEIGHT_M = 200.0 * FT
#: the window at the decision height: within one dot on both beams (FSF ALAR Briefing Note 7.1)
WINDOW_DOTS = 1.0
#: the start height's share of the glide path's height at the start distance
START_HEIGHT_SHARE = 0.8


def default_runway(aircraft: str, planet: str = "flat", root=None):
    """A runway heading north whose threshold is 10 km north of the aircraft's initial position,
    on its ground (the aircraft's ``script_start`` latitude and longitude)."""
    from ..earth import planet_named
    from ..fdm.initial import initial_condition_of
    from ..fdm.session import open_fdm
    from ..navigation import Runway, offset_position
    session = open_fdm(aircraft, root=root, planet=planet)
    ic = initial_condition_of(session)
    model = planet_named(planet, ic["latitude"])
    lat, lon, _ = offset_position((ic["latitude"], ic["longitude"], 0.0), 10000.0, 0.0, 0.0, model)
    return Runway(lat, lon, 0.0, 0.0)


@dataclass
class ApproachResult:
    """An approach: its trim, log, autopilot events, the signals along it and the gates."""

    aircraft: str
    runway: object
    trim: object
    log: object
    events: list
    signals: dict
    height_above_threshold_m: np.ndarray
    gates: dict
    reached_decision_height: bool
    surface_activity: dict
    start: dict = field(default_factory=dict)

    @property
    def in_window(self) -> bool:
        """Whether the aircraft reached the decision height within :data:`WINDOW_DOTS` on both beams."""
        gate = self.gates.get("200ft")
        return bool(self.reached_decision_height and gate is not None
                    and abs(gate["localizer_dots"]) <= WINDOW_DOTS and abs(gate["glide_slope_dots"]) <= WINDOW_DOTS)

    def to_dict(self) -> dict:
        """The JSON object of ``uavtools approach --json`` (SI, rad)."""
        return {"aircraft": self.aircraft, "runway": {
                    "latitude_rad": self.runway.latitude_rad, "longitude_rad": self.runway.longitude_rad,
                    "heading_rad": self.runway.heading_rad, "elevation_m": self.runway.elevation_m,
                    "glide_path_rad": self.runway.glide_path_rad},
                "start": self.start, "status": self.log.status, "message": self.log.message,
                "reached_decision_height": self.reached_decision_height, "in_window": self.in_window,
                "window_dots": WINDOW_DOTS,
                "captures": {event: t for t, event in self.events}, "gates": self.gates,
                "surface_activity": self.surface_activity,
                "duration_s": float(self.log.time[-1]) if len(self.log) else 0.0}

    def format(self) -> str:
        """The table of ``uavtools approach``."""
        lines = [f"ILS approach of {self.aircraft}: start {self.start['distance_m'] / 1000:.2f} km out, "
                 f"{self.start['height_m']:.0f} m above the threshold, {self.start['airspeed_mps']:g} m/s",
                 "captures:"]
        lines += [f"  {event:<24} t = {t:7.2f} s" for t, event in self.events] or ["  (none)"]
        lines.append("deviations     localizer: dots      uA     angle deg   right m | glide slope: dots      "
                     "uA    dev deg    above m")
        for name, gate in self.gates.items():
            lines.append(f"  {name:<8}  {gate['localizer_dots']:+15.3f} {gate['localizer_current_uA']:+7.1f} "
                         f"{math.degrees(gate['localizer_angle_rad']):+9.4f} {gate['localizer_lateral_m']:+9.2f} | "
                         f"{gate['glide_slope_dots']:+17.3f} {gate['glide_slope_current_uA']:+7.1f} "
                         f"{math.degrees(gate['glide_slope_deviation_rad']):+9.4f} {gate['glide_slope_vertical_m']:+9.2f}")
        lines.append("surface activity (glide-slope capture to the decision height): rms rate, largest "
                     "change from trim")
        for name, act in self.surface_activity.items():
            lines.append(f"  {name:<10} {math.degrees(act['rms_rate_rad_s']):8.3f} deg/s "
                         f"{math.degrees(act['max_change_rad']):8.3f} deg")
        verdict = ("within" if self.in_window else "OUTSIDE") if self.reached_decision_height else "did not reach"
        lines.append(f"decision height 200 ft: {verdict} the window (+-{WINDOW_DOTS:g} dot on both beams)")
        return "\n".join(lines)

    def write_plots(self, folder: Union[str, Path]) -> list[Path]:
        """``approach_vertical.png`` (height against the distance to the threshold, with the glide
        path and its one-dot and full-scale edges), ``approach_horizontal.png`` (distance right of
        the centreline, with the localizer's) and ``approach_deviations.png`` (dots against time)."""
        from ..plotting import pyplot, save_png
        plt = pyplot()
        folder = Path(folder)
        runway, s = self.runway, self.signals
        distance = -s["runway_along_m"] / 1000.0
        written = []
        fig, ax = plt.subplots(figsize=(9, 4.5))
        reach = np.linspace(0.0, max(np.nanmax(distance), 0.1), 50)
        theta = runway.glide_path_rad
        for share, style, label in ((0.0, "k-", "glide path"), (0.12, "k--", "one dot"), (0.24, "k:", "full scale")):
            for sign in ((1,) if share == 0 else (1, -1)):
                angle = theta * (1 + sign * share)
                ax.plot(reach, (reach * 1000.0 + runway.glide_path_distance_m) * np.tan(angle), style,
                        lw=0.8, label=label if sign == 1 else None)
        ax.plot(distance, self.height_above_threshold_m, "C0", label="aircraft")
        ax.axhline(DECISION_HEIGHT_M, color="C3", lw=0.8, label="decision height 200 ft")
        written.append(_profile(fig, ax, "height above the threshold [m]",
                                f"{self.aircraft}: vertical profile against the glide slope",
                                folder / "approach_vertical.png"))
        fig, ax = plt.subplots(figsize=(9, 4.5))
        half = runway.localizer_half_sector_rad
        for share, style, label in ((0.5, "k--", "one dot"), (1.0, "k:", "full scale")):
            for sign in (1, -1):
                ax.plot(reach, sign * (reach * 1000.0 + runway.localizer_distance_m) * np.tan(share * half),
                        style, lw=0.8, label=label if sign == 1 else None)
        ax.plot(distance, s["runway_right_m"], "C0", label="aircraft")
        ax.axhline(0.0, color="k", lw=0.8)
        written.append(_profile(fig, ax, "right of the centreline [m]",
                                f"{self.aircraft}: horizontal profile against the localizer",
                                folder / "approach_horizontal.png"))
        fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
        t = s["time"]
        for ax, name, label in ((axes[0], "localizer_dots", "localizer [dots, + fly left]"),
                                (axes[1], "glide_slope_dots", "glide slope [dots, + fly down]")):
            valid = s[name.replace("dots", "valid")]
            ax.plot(t, np.where(valid, s[name], np.nan), "C0")
            for time_s, event in self.events:
                ax.axvline(time_s, color="C2", lw=0.8)
                ax.annotate(event, (time_s, 0), fontsize=7, rotation=90, va="bottom")
            ax.axhspan(-WINDOW_DOTS, WINDOW_DOTS, color="C2", alpha=0.1)
            ax.set_ylabel(label)
            ax.grid(True)
        axes[-1].set_xlabel("time [s]")
        fig.suptitle(f"{self.aircraft}: deviations (green band: one dot)")
        written.append(save_png(fig, folder / "approach_deviations.png"))
        return written


def _profile(fig, ax, ylabel: str, title: str, path: Path) -> Path:
    """A profile against the distance before the threshold (the approach from the left), saved."""
    from ..plotting import save_png
    ax.set_xlabel("distance before the threshold [km]")
    ax.set_ylabel(ylabel)
    ax.invert_xaxis()
    ax.grid(True)
    ax.legend(fontsize=7)
    fig.suptitle(title)
    return save_png(fig, path)


def _gate(signals: dict, heights: np.ndarray, first: int, height_m: float) -> Optional[dict]:
    """The signals where the aircraft first descends through ``height_m`` after row ``first``
    (from above it to at or below it), interpolated between the two rows either side; None if it
    does not."""
    above, below = heights[first:-1] > height_m, heights[first + 1:] <= height_m
    crossing = np.nonzero(above & below)[0]
    if crossing.size == 0:
        return None
    k = first + 1 + int(crossing[0])
    f = (heights[k - 1] - height_m) / (heights[k - 1] - heights[k])
    out = {}
    for name in ("localizer_dots", "localizer_current_uA", "localizer_ddm", "localizer_angle_rad",
                 "localizer_lateral_m", "glide_slope_dots", "glide_slope_current_uA", "glide_slope_ddm",
                 "glide_slope_deviation_rad", "glide_slope_vertical_m", "threshold_distance_m"):
        values = signals[name]
        out[name] = float(values[k - 1] + f * (values[k] - values[k - 1]))
    out["time_s"] = float(signals["time"][k - 1] + f * (signals["time"][k] - signals["time"][k - 1]))
    return out


def _surface_activity(log, registry, trim, start: int, stop: int) -> dict:
    out = {}
    dt = float(log.time[1] - log.time[0]) if len(log) > 1 else 1.0
    for spec in registry:
        if spec.role not in ("pitch", "roll", "yaw"):
            continue
        for surface in spec.drives:
            column = f"{surface}_pos"
            if column not in log.names or surface in out:
                continue
            x = np.asarray(log[column], dtype=float)[start:stop + 1]
            if x.size < 2:
                continue
            rate = np.diff(x) / dt
            out[surface] = {"rms_rate_rad_s": float(np.sqrt(np.mean(rate ** 2))),
                            "max_change_rad": float(np.max(np.abs(x - trim.surfaces.get(surface, x[0]))))}
    return out


def fly_approach(aircraft: str = "Beaver", runway=None, *, start_distance_m: float = 10000.0,
                 start_height_m: Optional[float] = None, start_offset_m: float = 0.0,
                 intercept_rad: Optional[float] = None, airspeed_mps: Optional[float] = None,
                 env=None, seed: int = 0, beam_noise: bool = False, planet: str = "flat", root=None,
                 plant=None, settings=None, **options) -> ApproachResult:
    """Fly an ILS approach with the autopilot (see the module notes).

    Parameters
    ----------
    aircraft : str
        An aircraft with autopilot gains (``Beaver``, ``UltraStick25e``).
    runway : Runway, optional
        Default :func:`default_runway`.
    start_distance_m : float
        The start's distance before the threshold, m (1 to 30 km).
    start_height_m : float, optional
        The start's height above the threshold, m (default 80 % of the glide path's there).
    start_offset_m : float
        The start's distance right of the extended centreline, m.
    intercept_rad : float, optional
        The start heading's angle towards the centreline (default 30 deg with an offset, else 0).
    airspeed_mps : float, optional
        The approach speed (default the aircraft's autopilot design speed).
    env : Environment, optional
        Wind and turbulence.
    seed : int
        The run's seed (turbulence, sensor noise) and the beam noise's.
    beam_noise : bool
        Fly the beams with the ICAO CAT I bends (:class:`uavtools.navigation.BeamNoise`).
    planet : {"flat", "wgs84", "fdc"}
    root : optional
        The JSBSim root.
    plant : Plant, optional
        A plant to fly (a campaign's, with its dispersions): its ground must be at the runway's
        elevation; its origin moves to the start. Default one opened for the approach.
    settings : RunSettings, optional
    **options : RunSettings fields

    Returns
    -------
    ApproachResult
    """
    from ..describe.autopilot import design_spec
    from ..earth import planet_named
    from ..fdm.initial import initial_condition_of
    from ..fdm.plant import Plant
    from ..fdm.session import ground_elevation, open_fdm
    from ..navigation import BeamNoise, Runway, offset_position, signals_along
    from ..simulation.runner import simulate
    from ..simulation.settings import RunSettings, merged_settings
    from ..trimming import trim as trim_to
    if plant is not None:
        aircraft, planet = plant.aircraft, plant.planet
    spec = design_spec(aircraft)
    if runway is not None and not isinstance(runway, Runway):
        raise InputError(f"a uavtools.navigation.Runway, not {type(runway).__name__}", field="runway")
    runway = runway if runway is not None else default_runway(aircraft, planet, root)
    if planet != "fdc":
        ground_elevation(planet, runway.elevation_m, "runway elevation")
    distance = real_number("start distance", start_distance_m, low=1000.0, high=30000.0, unit="m")
    offset = real_number("start offset", start_offset_m, low=-5000.0, high=5000.0, unit="m")
    path_height = (distance + runway.glide_path_distance_m) * math.tan(runway.glide_path_rad)
    height = (START_HEIGHT_SHARE * path_height if start_height_m is None else
              real_number("start height", start_height_m, low=DECISION_HEIGHT_M * 2, high=3000.0, unit="m"))
    if env is not None and env.turbulence is not None and height > LOW_ALTITUDE_LIMIT_M:
        raise InputError(f"is {height:.0f} m ({height / FT:.0f} ft) above the threshold; turbulence here is "
                         "MIL-F-8785C's low-altitude Dryden model, which holds up to 1000 ft: start lower "
                         f"(a start distance of {LOW_ALTITUDE_LIMIT_M / START_HEIGHT_SHARE / math.tan(runway.glide_path_rad) - runway.glide_path_distance_m:.0f} m or less, "
                         "or a start height)", field="start height")
    V = spec.airspeed_mps if airspeed_mps is None else real_number("airspeed", airspeed_mps, low=1.0, high=200.0,
                                                                    unit="m/s")
    if height > path_height:
        raise InputError(f"is {height:.0f} m, above the glide path there ({path_height:.0f} m at "
                         f"{distance:.0f} m): the autopilot captures the glide slope from below", field="start height")
    if intercept_rad is None:
        intercept = math.radians(30.0) if offset else 0.0
    elif not offset:
        raise InputError("needs a start offset (a start on the centreline flies the runway heading)", field="intercept")
    else:
        intercept = real_number("intercept", intercept_rad, low=0.0, high=math.radians(90.0), unit="rad")
    heading = runway.heading_rad + (-math.copysign(intercept, offset) if offset else 0.0)
    heading = heading % (2.0 * math.pi)
    # the plant: its ground at the runway's elevation, its origin at the start
    terrain = 0.0 if planet == "fdc" else runway.elevation_m
    if plant is None:
        session = open_fdm(aircraft, root=root, planet=planet, terrain_elevation_m=terrain)
    else:
        session = plant.session
        if planet != "fdc" and abs((session.terrain_elevation_m or 0.0) - terrain) > 1e-9:
            raise InputError(f"is {runway.elevation_m:g} m and the plant's ground "
                             f"{session.terrain_elevation_m:g} m: put the threshold on the ground "
                             "(terrain_elevation_m)", field="runway elevation")
    model = planet_named(planet, initial_condition_of(session)["latitude"])
    c, s = math.cos(runway.heading_rad), math.sin(runway.heading_rad)
    lat, lon, _ = offset_position(runway.threshold, -distance * c - offset * s, -distance * s + offset * c,
                                  0.0, model)
    if plant is None:
        plant = Plant(session, origin_latitude_rad=lat, origin_longitude_rad=lon)
    else:
        plant.origin_latitude_rad, plant.origin_longitude_rad = lat, lon
    h_start = height + runway.elevation_m - (terrain or 0.0)
    start = trim_to(plant, {"V_s": V, "h": h_start, "psi": heading})
    modes = AutopilotModes("localizer", "glide_slope", True, heading_rad=heading, altitude_m=h_start,
                           airspeed_mps=V)
    noise = BeamNoise(seed) if beam_noise else None
    autopilot = Autopilot(modes, runway=runway, beam_noise=noise)
    flight_time = (distance + abs(offset)) / V
    run = merged_settings(settings, {**options, **({"env": env} if env is not None else {}), "seed": seed},
                          default=RunSettings(duration=min(1.6 * flight_time + 60.0, 3600.0)),
                          caller="fly_approach", parameters=())
    log = simulate(trim=start, plant=plant, controller=autopilot, settings=run)
    heights = (np.asarray(log["h"], dtype=float) + (terrain or 0.0)) - runway.elevation_m
    captured = {event: t for t, event in autopilot.events}
    first = 0
    if "glide slope captured" in captured:
        first = int(np.searchsorted(log.time, captured["glide slope captured"]))
    # what follows the decision height (the flight into the runway) is not assessed: the signals
    # stop 2 s after the aircraft passes it
    passed = np.nonzero(heights[first:] <= DECISION_HEIGHT_M)[0]
    rows = min(len(log), first + int(passed[0]) + int(2.0 * run.frame_rate) + 1) if passed.size else len(log)
    signals = signals_along(log, runway, rows=rows)
    heights = heights[:rows]
    signals["time"] = log.time[:rows]
    gates = {}
    for feet in GATE_HEIGHTS_FT:
        gate = _gate(signals, heights, first, feet * FT) if "glide slope captured" in captured else None
        if gate is not None:
            gates[f"{feet:g}ft"] = gate
    reached = "200ft" in gates
    stop = int(np.searchsorted(log.time, gates["200ft"]["time_s"])) if reached else rows - 1
    activity = _surface_activity(log, plant.registry, start, first, stop)
    return ApproachResult(aircraft, runway, start, log, list(autopilot.events), signals, heights, gates, reached,
                          activity, {"distance_m": distance, "height_m": height, "offset_m": offset,
                                     "heading_rad": heading, "airspeed_mps": V})

