"""Case kind ``trim``: the trim of the aircraft at the case's target, nothing more.

Its record is the trim every case records (:func:`uavtools.campaigns.cases.run_case`).
"""

from __future__ import annotations

from typing import Any, Mapping

from . import CaseKind, CaseOutcome, CaseRun


def _load(raw: Mapping[str, Any]) -> dict:
    return {}


def _run(run: CaseRun) -> CaseOutcome:
    return CaseOutcome()


KIND = CaseKind(name="trim", description="the trim at the case's target", load=_load, run=_run, order=0)
