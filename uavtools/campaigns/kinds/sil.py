"""Case kind ``sil``: a flight from the trim with a flight-control law in the loop (software in the
loop) tracking UMN's roll-angle steps, in the case's environment, through its sensors and servos;
its metrics are the tracking metrics of every loop whose reference moves
(:func:`~uavtools.control.metrics.tracking_metrics`) and the flight's extremes."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

from ...errors import InputError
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

#: (column pattern, SI unit) of the tracking metrics: times in s, overshoot in % of the step, the
#: errors and steps in the unit of their loop (angles rad, height m, airspeed m/s)
TRACKING_UNITS = (("metric.*.start_s", "s"), ("metric.*.rise_time_s", "s"),
                  ("metric.*.settling_time_s", "s"), ("metric.*.overshoot_pct", "%"),
                  ("metric.phi.*", "rad"), ("metric.theta.*", "rad"), ("metric.psi.*", "rad"),
                  ("metric.h.*", "m"), ("metric.ias.*", "m/s"))


def _load(raw: Mapping[str, Any]) -> dict:
    case = load_flight_fields(raw)
    controller = raw.get("controller", "baseline")
    if not isinstance(controller, str) or not controller:
        raise InputError(f"a controller name, not {controller!r}", field="case.controller")
    from ...control.sil import CONTROLLER_NAMES, controller_form, registered_controllers
    if controller_form(controller) == "unknown":
        raise InputError(f"{controller!r} is not a controller; give one of "
                         f"{', '.join(CONTROLLER_NAMES + tuple(registered_controllers()))} (or, with "
                         "--allow-code, a library path or package.module:Class)", field="case.controller")
    case["controller"] = controller
    return case


def check_controller(controller: str, allow_code: bool) -> None:
    """A sil campaign's controller, before any case: code only with the caller's consent, a module's
    class made once (a controller class, or the one-line refusal), a library that exists, a
    compiler for the C flight code."""
    from ...control.sil import controller_form, controller_from
    form = controller_form(controller)
    if form in ("library", "module") and not allow_code:
        raise InputError(f"{controller!r} loads code; a campaign "
                         "specification runs it only with --allow-code on the command line "
                         "(allow_code=True)", field="case.controller")
    if form == "module":
        controller_from(controller, allow_code=True)
    elif form == "library" and not Path(controller).is_file():
        raise InputError(f"{controller!r} is not a file (a controller library "
                         "implementing uavtools_controller.h)", field="case.controller")
    elif form == "c-law":
        from ...control.cbuild import find_compiler
        if find_compiler() is None:
            raise InputError(f"{controller!r} is the C flight code and no C "
                             "compiler was found ($CC, cc, gcc or clang): install one, or use the Python law "
                             f"{controller[:-2]!r}", field="case.controller")


def _preflight(spec) -> None:
    check_controller(spec.case["controller"], spec.allow_code)


def _run(run: CaseRun) -> CaseOutcome:
    from ...control.metrics import tracking_metrics
    from ...control.references import umn_phi_steps
    from ...control.sil import controller_from
    from ...simulation import simulate
    from ...simulation.controller import SIL_REFERENCES
    from ...simulation.signals import sample
    spec = run.spec
    references = umn_phi_steps()
    log = simulate(**flight_arguments(run, sensors_always=True),
                   controller=controller_from(spec.case["controller"], allow_code=spec.allow_code),
                   references=references)
    table = sample(references, log.time, SIL_REFERENCES)
    values = {n: table[:, i] for i, n in enumerate(SIL_REFERENCES)}
    metrics: dict[str, float] = {}
    for loop, m in tracking_metrics(log, values, run.trim.state).items():
        metrics[f"{loop}.rms_error"] = m["rms_error"]
        metrics[f"{loop}.max_error"] = m["max_error"]
        for key, value in (m["step"] or {}).items():
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                metrics[f"{loop}.{key}"] = value
    metrics.update(flight_metrics(log))
    status, reason = flight_status(log)
    return CaseOutcome(status, reason, metrics=metrics, log_path=keep_log(run, log))


KIND = CaseKind(name="sil", description="a flight with a flight-control law in the loop (software in the loop)",
                load=_load, run=_run, fields={**FLIGHT_FIELDS, "controller": "a controller"},
                units=TRACKING_UNITS + FLIGHT_METRIC_UNITS, metrics_title="SIL metrics",
                stages=ALL_STAGES, preflight=_preflight, order=3)
