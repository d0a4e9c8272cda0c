"""Check cases (UMN ``model_check``): stored reference results of each aircraft, re-run and compared.

Every aircraft with a file ``checkcases/<aircraft>.json`` is re-run through four cases:

* ``trim``: straight and level at the aircraft's initial speed: state and inputs;
* ``modes``: the longitudinal and lateral modes of its linear models: natural frequency, damping;
* ``doublet``: the nonlinear response to a 2 deg elevator doublet (1 s at 1 s, through the servos):
  V_s, alpha, q, theta, h every 0.5 s for 8 s;
* ``sil``: the Python baseline controller flying UMN's phi steps for 12 s in still air: phi, theta,
  p and the aileron and elevator commands every 0.5 s.

Each number is compared with the stored one within ``abs + rel * |stored|`` of its case
(:data:`TOLERANCES`); the report lists every difference beyond half of it and fails on one beyond
it. ``update=True`` rewrites the files (atomically) from this run and reports what changed. The
results are deterministic, so the tolerances are tight: they absorb the last bits of another BLAS
or libm, not a model change.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Sequence, Union

from .errors import InputError
from .files import write_text_atomic
from .layout import default_checkcases, source_tree

__all__ = ["run_checkcases", "CheckcaseReport", "TOLERANCES", "compute_cases"]

#: case -> (absolute, relative) tolerance
TOLERANCES = {"trim": (1e-8, 1e-7), "modes": (1e-7, 1e-6), "doublet": (1e-6, 1e-6), "sil": (1e-6, 1e-6)}
_DOUBLET_OUTPUTS = ("V_s", "alpha", "q", "theta", "h")
_SIL_OUTPUTS = ("phi", "theta", "p", "cmd_l_aileron", "cmd_elevator")
_SAMPLE_S = 0.5
#: modes slower than this (the heading's, the height's zero eigenvalue) are checked by wn only
ZERO_MODE_RAD_S = 1e-6


def compute_cases(aircraft: str, root=None) -> dict:
    """This run's results of every case for ``aircraft`` (plain numbers, JSON-ready)."""
    from .control.references import umn_phi_steps
    from .control.sil import run_sil
    from .fdm.plant import plant_for
    from .linearization import linearize
    from .simulation import Doublet, simulate
    from .trimming import trim
    plant = plant_for(aircraft, root)
    result = trim(plant, {})
    cases = {"trim": {**{f"state.{k}": v for k, v in result.state.items()},
                      **{f"inputs.{k}": v for k, v in result.inputs.items()}}}
    models = linearize(result)
    modes = {}
    for m in models.modes():
        if m.model in ("longitudinal", "lateral", "symmetric", "asymmetric"):
            modes[f"{m.model}.{m.name}.wn"] = m.wn
            if m.wn > ZERO_MODE_RAD_S:    # a zero mode's damping is the sign of its roundoff
                modes[f"{m.model}.{m.name}.zeta"] = m.zeta
    cases["modes"] = modes
    pitch = next(s.name for s in plant.registry if s.role == "pitch")
    log = simulate(trim=result, plant=plant, inputs=Doublet(pitch, 1.0, 1.0, math.radians(2.0)),
                   duration=8.0, sensors=None)
    every = int(round(_SAMPLE_S * log.metadata["frame_rate_hz"]))
    cases["doublet"] = {f"{o}@{t:g}": float(log[o][k]) for o in _DOUBLET_OUTPUTS
                        for k, t in zip(range(0, len(log), every), log.time[::every])}
    sil = run_sil(plant, "baseline", references=umn_phi_steps(), duration=12.0).log
    cases["sil"] = {f"{o}@{t:g}": float(sil[o][k]) for o in _SIL_OUTPUTS
                    for k, t in zip(range(0, len(sil), every), sil.time[::every])}
    return cases


@dataclass
class CheckcaseReport:
    """The comparison of one run with the stored cases."""

    rows: list = field(default_factory=list)        # dicts: aircraft case quantity stored now diff limit ok
    checked: int = 0
    updated: list = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(r["ok"] for r in self.rows)

    def to_dict(self) -> dict:
        return {"ok": self.ok, "checked": self.checked, "differences": self.rows,
                "updated": self.updated}


def _compare(aircraft: str, stored: dict, now: dict, report: CheckcaseReport) -> None:
    for case, values in stored.items():
        tol_abs, tol_rel = TOLERANCES[case]
        for quantity, reference in values.items():
            report.checked += 1
            value = now.get(case, {}).get(quantity)
            if value is None or reference is None:
                if value is not reference:
                    report.rows.append({"aircraft": aircraft, "case": case, "quantity": quantity,
                                        "stored": reference, "now": value, "difference": None,
                                        "limit": None, "ok": False})
                continue
            limit = tol_abs + tol_rel * abs(reference)
            difference = value - reference
            if not math.isfinite(value) or abs(difference) > limit / 2:
                report.rows.append({"aircraft": aircraft, "case": case, "quantity": quantity,
                                    "stored": reference, "now": value, "difference": difference,
                                    "limit": limit, "ok": bool(math.isfinite(value) and abs(difference) <= limit)})
        for quantity in set(now.get(case, {})) - set(values):
            report.rows.append({"aircraft": aircraft, "case": case, "quantity": quantity, "stored": None,
                                "now": now[case][quantity], "difference": None, "limit": None, "ok": False})


def run_checkcases(aircraft: Optional[Sequence[str]] = None, root=None,
                   folder: Union[str, Path, None] = None, update: bool = False) -> CheckcaseReport:
    """Re-run the stored check cases and compare (or, with ``update``, store this run's).

    Parameters
    ----------
    aircraft : sequence of str, optional
        Default: every aircraft with a stored file (with ``update``: that, or the names given).
    root : str or pathlib.Path, optional
        JSBSim root of the aircraft (default: the built-in aircraft, :func:`uavtools.layout.default_root`).
    folder : str or pathlib.Path, optional
        Where the stored cases are (default :func:`uavtools.layout.default_checkcases`: the
        project's ``checkcases/``, or the installed package's copy).
    update : bool
        Rewrite the stored files from this run.

    Returns
    -------
    CheckcaseReport
    """
    if folder is None and update and source_tree() is None:
        raise InputError("an installed package's stored check cases are not rewritten; give the "
                         "folder to store this run's cases in (--folder)", field="folder")
    folder = Path(folder) if folder is not None else default_checkcases()
    names = list(aircraft or sorted(p.stem for p in folder.glob("*.json")))
    if not names:
        raise InputError(f"no stored cases in {folder} (run with --update and aircraft names)", field="checkcases")
    report = CheckcaseReport()
    for name in names:
        path = folder / f"{name}.json"
        now = compute_cases(name, root)
        if update:
            previous = json.loads(path.read_text(encoding="utf-8"))["cases"] if path.is_file() else {}
            _compare(name, previous, now, report)
            write_text_atomic(path, json.dumps({"aircraft": name, "note": "uavtools check cases "
                                                "(uavtools checkcases --update); SI units, rad",
                                                "cases": now}, indent=1) + "\n")
            report.updated.append(str(path))
            continue
        if not path.is_file():
            raise InputError(f"no stored cases for {name} ({path}); store them with --update", field="checkcases")
        try:
            stored = json.loads(path.read_text(encoding="utf-8"))["cases"]
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise InputError(f"{path} is not a check-case file ({exc})", field="checkcases") from None
        _compare(name, stored, now, report)
    return report
