"""Case kind ``simulate``: an open-loop flight from the trim (an optional doublet on one input),
with the case's environment, sensors and servos; its metrics are the flight's extremes
(:func:`~uavtools.campaigns.flight.flight_metrics`)."""

from __future__ import annotations

from typing import Any, Mapping

from ...errors import InputError
from ..fields import finite_number, no_unknown_keys, positive, table
from ..flight import (
    FLIGHT_FIELDS,
    FLIGHT_METRIC_UNITS,
    flight_arguments,
    flight_metrics,
    flight_status,
    keep_log,
    load_flight_fields,
)
from . import ALL_STAGES, CaseKind, CaseOutcome, CaseRun

_DOUBLET_KEYS = {"input", "start_s", "duration_s", "amplitude"}


def _load(raw: Mapping[str, Any]) -> dict:
    case = load_flight_fields(raw)
    if "doublet" in raw:
        d = table(raw["doublet"], "case.doublet")
        no_unknown_keys(d, _DOUBLET_KEYS, "case.doublet")
        if not isinstance(d.get("input"), str):
            raise InputError("the name of an input of the aircraft", field="case.doublet.input")
        case["doublet"] = {"input": d["input"],
                           "start_s": positive(d.get("start_s", 1.0), "case.doublet.start_s", 1e6, "s"),
                           "duration_s": positive(d.get("duration_s", 1.0), "case.doublet.duration_s", 1e6, "s"),
                           "amplitude": finite_number(d.get("amplitude"), "case.doublet.amplitude")}
    return case


def _run(run: CaseRun) -> CaseOutcome:
    from ...simulation import Doublet, simulate
    plant, d = run.plant, run.spec.case.get("doublet")
    signal = None
    if d is not None:
        if d["input"] not in plant.inputs:
            raise InputError(f"{d['input']!r} is not an input of {plant.aircraft}; "
                             f"its inputs: {', '.join(plant.input_names)}", field="case.doublet.input")
        signal = Doublet(d["input"], d["start_s"], d["duration_s"], d["amplitude"])
    log = simulate(**flight_arguments(run), inputs=signal)
    status, reason = flight_status(log)
    return CaseOutcome(status, reason, metrics=flight_metrics(log), log_path=keep_log(run, log))


KIND = CaseKind(name="simulate", description="an open-loop flight from the trim (optionally a doublet)",
                load=_load, run=_run,
                fields={**FLIGHT_FIELDS, "doublet": "an open-loop doublet"},
                units=FLIGHT_METRIC_UNITS, metrics_title="simulation metrics", stages=ALL_STAGES, order=2)
