"""Case kind ``approach``: an ILS approach flown by the autopilot from a start before the runway to
the decision height (:func:`uavtools.control.approach.fly_approach`) on the case's plant (its
airframe dispersions), in the case's wind and turbulence, with its seed (turbulence, sensor noise and, with ``beam_noise``, the beam bends). The
start can be dispersed (``approach.start_offset_m``, ``approach.start_distance_m``,
``approach.start_height_m``, ``approach.intercept_rad``); the approach airspeed is the case trim's.

Its metrics are the localizer and glide-slope deviations at 1000, 500 and 200 ft
(``gate_200ft.localizer_dots`` ...), the capture times, ``reached_decision_height`` and
``in_window`` (1 or 0: within one dot of both beams at 200 ft), and the surface activity.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

from ...errors import InputError
from ..fields import boolean, table
from ..flight import case_environment, keep_log, load_environment, stage_values
from ..parameters import APPROACH_START_UNITS, parameter
from . import ALL_STAGES, CaseKind, CaseOutcome, CaseRun

#: (column pattern, SI unit) of the metrics
APPROACH_UNITS = (("metric.gate_*.*_dots", "1"), ("metric.gate_*.*_uA", "uA"), ("metric.gate_*.*_ddm", "1"),
                  ("metric.gate_*.*_rad", "rad"), ("metric.gate_*.*_m", "m"), ("metric.gate_*.time_s", "s"),
                  ("metric.*_captured_s", "s"), ("metric.reached_decision_height", "1"),
                  ("metric.in_window", "1"), ("metric.*.rms_rate_rad_s", "rad/s"),
                  ("metric.*.max_change_rad", "rad"))
_RUNWAY_FIELDS = ("latitude_rad", "longitude_rad", "heading_rad", "elevation_m", "glide_path_rad")


def _load(raw: Mapping[str, Any]) -> dict:
    case: dict[str, Any] = {"keep_logs": boolean(raw.get("keep_logs", False), "case.keep_logs"),
                            "beam_noise": boolean(raw.get("beam_noise", False), "case.beam_noise")}
    case["environment"] = load_environment(raw)
    start = table(raw.get("start", {}), "case.start")
    for k, v in start.items():
        if k not in APPROACH_START_UNITS:
            raise InputError(f"not a start field; those are {', '.join(APPROACH_START_UNITS)}", field=f"case.start.{k}")
        start[k] = parameter(f"approach.{k}", f"case.start.{k}").check(v, f"case.start.{k}")
    case["start"] = start
    runway = raw.get("runway")
    if runway is not None:
        runway = table(runway, "case.runway")
        unknown = sorted(set(runway) - set(_RUNWAY_FIELDS))
        if unknown or not {"latitude_rad", "longitude_rad", "heading_rad"} <= set(runway):
            raise InputError(f"latitude_rad, longitude_rad, heading_rad (and elevation_m, glide_path_rad), "
                             f"not {sorted(runway)}", field="case.runway")
        from ...navigation import Runway
        Runway(**runway)                    # checked now, with the field named
    case["runway"] = runway
    return case


def _run(run: CaseRun) -> CaseOutcome:
    from ...control.approach import default_runway, fly_approach
    from ...navigation import Runway
    spec, case = run.spec, run.case
    base = spec.case
    plant = run.plant
    runway = (Runway(**{"elevation_m": plant.session.terrain_elevation_m or 0.0, **base["runway"]})
              if base["runway"] else default_runway(plant.aircraft, plant.planet, plant.spec.root))
    if not base["runway"] and plant.planet != "fdc":
        import dataclasses
        runway = dataclasses.replace(runway, elevation_m=plant.session.terrain_elevation_m or 0.0)
    start = {**base["start"], **{k.split(".", 1)[1]: v for k, v in stage_values(case, "approach").items()}}
    env = case_environment(base.get("environment", {}), stage_values(case, "environment"))
    result = fly_approach(plant.aircraft, runway, airspeed_mps=run.trim.state["V_s"], env=env,
                          seed=int(case.parameters["seed"]), beam_noise=base["beam_noise"], plant=plant, **start)
    metrics: dict[str, float] = {"reached_decision_height": float(result.reached_decision_height),
                                 "in_window": float(result.in_window)}
    for gate, values in result.gates.items():
        for key, value in values.items():
            metrics[f"gate_{gate}.{key}"] = value
    for t, event in result.events:
        metrics[f"{event.replace(' ', '_')}_s"] = t
    for surface, values in result.surface_activity.items():
        for key, value in values.items():
            metrics[f"{surface}.{key}"] = value
    status = "ok" if result.reached_decision_height else "diverged"
    reason = "" if result.reached_decision_height else f"did not reach 200 ft: {result.log.message}"
    metrics = {k: v for k, v in metrics.items() if math.isfinite(v)}
    return CaseOutcome(status, reason, metrics=metrics, log_path=keep_log(run, result.log))


KIND = CaseKind(name="approach", description="an ILS approach flown by the autopilot to the decision height",
                load=_load, run=_run,
                fields={"runway": "the runway (latitude_rad, longitude_rad, heading_rad, elevation_m, "
                                  "glide_path_rad; default 10 km north of the aircraft)",
                        "start": "the start (start_distance_m, start_height_m, start_offset_m, intercept_rad)",
                        "beam_noise": "fly the ICAO CAT I beam bends (default false)",
                        "keep_logs": "write every case's log to logs/<case id>.npz (default false)",
                        "environment": "the environment parameters of every case (wind, gust, turbulence), SI"},
                units=APPROACH_UNITS, metrics_title="approach metrics",
                stages=(ALL_STAGES - {"sensors", "servos"}) | {"approach"}, order=4)
