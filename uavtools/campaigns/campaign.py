""":func:`campaign`: expand a specification, run its cases on an executor, keep every record."""

from __future__ import annotations

import dataclasses
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Union

from .. import strict_json
from ..errors import InputError
from ..files import remove_stale_temporaries, write_text_atomic
from ..validate import whole_number
from .cases import check_case
from .executors import run_dask, run_processes, run_serial
from .kinds import case_kind
from .report import record_units, summarize, write_plots
from .spec import CampaignSpec, load_spec
from .store import flat_row, open_folder, read_records, write_record, write_table

__all__ = ["campaign", "CampaignResult"]


@dataclass
class CampaignResult:
    """The records of a campaign, and how it ran.

    Attributes
    ----------
    spec : CampaignSpec
    records : list of dict
        One per case that has a record, in index order (see :func:`uavtools.campaigns.cases.run_case`).
    missing : list of str
        Ids of cases with no record (lost with a dead worker, or interrupted): ``--resume`` runs them.
    folder : pathlib.Path or None
    executor : str
        ``serial``, ``processes`` or ``dask``.
    workers : int
    ran : int
        Cases run by this call (the others were recorded before: ``--resume``).
    wall_time_s : float
    reasons : list of str
        Why cases are missing.

    Examples
    --------
    >>> from uavtools.campaigns import campaign
    >>> result = campaign({"campaign": {"name": "demo"}, "case": {"kind": "trim", "target": {"V_s": 17.0}}},
    ...                   workers=1, progress=False)
    >>> result.folder is None, len(result.records), result.records[0]["status"]
    (True, 1, 'ok')
    """

    spec: CampaignSpec
    records: list
    missing: list
    folder: Optional[Path]
    executor: str
    workers: int
    ran: int
    wall_time_s: float
    reasons: list = field(default_factory=list)

    @property
    def rows(self) -> list[dict]:
        """The records as flat rows (the columns of ``results.parquet``)."""
        return [flat_row(r) for r in self.records]

    @property
    def cases_per_second(self) -> float:
        return self.ran / self.wall_time_s if self.wall_time_s > 0 else float("inf")

    def summary(self) -> dict:
        """:func:`uavtools.campaigns.report.summarize` of the rows."""
        return summarize(self.rows)

    def to_dict(self) -> dict:
        return {"name": self.spec.name, "kind": self.spec.kind, "cases": self.spec.case_count,
                "recorded": len(self.records), "missing": self.missing, "ran": self.ran,
                "executor": self.executor, "workers": self.workers, "wall_time_s": self.wall_time_s,
                "cases_per_second": self.cases_per_second, "folder": str(self.folder) if self.folder else None,
                "reasons": self.reasons, "summary": self.summary()}

    def write_plots(self, folder: Union[str, Path]) -> list[Path]:
        """The PNG plots of :func:`uavtools.campaigns.report.write_plots` (every metric, one figure
        per group, units from the case kind and the records)."""
        return write_plots(folder, self.rows, [d.name for d in self.spec.dispersions],
                           [d.name for d in self.spec.dispersions if d.grid is not None], self.spec.name,
                           units=record_units(self.records), kind=self.spec.kind)


class _Progress:
    """A one-line progress bar with ETA on stderr (only on a terminal, unless asked)."""

    def __init__(self, total: int, show: Optional[bool]):
        self.total, self.done = total, 0
        self.show = sys.stderr.isatty() if show is None else show
        self.started = time.perf_counter()

    def add(self, n: int) -> None:
        self.done += n
        if not self.show or not self.total:
            return
        elapsed = time.perf_counter() - self.started
        eta = elapsed / self.done * (self.total - self.done) if self.done else float("nan")
        bar = int(30 * self.done / self.total)
        sys.stderr.write(f"\r[{'#' * bar}{'.' * (30 - bar)}] {self.done}/{self.total} cases, "
                         f"{elapsed:.0f} s, ETA {eta:.0f} s ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.show and self.total:
            sys.stderr.write("\n")


def _check_before_the_start(spec, cases) -> None:
    """What can be checked before the first case, so that a campaign that can never work fails at
    once: every case's trim target within its physical ranges, and what the case kind checks
    (:attr:`~uavtools.campaigns.kinds.CaseKind.preflight`: a sil campaign's controller)."""
    from ..fdm.session import ground_elevation
    from ..trimming.target import Heights, TrimTargetError, check_target_ranges
    heights = Heights(ground_elevation(spec.planet, spec.terrain_elevation_m))
    base = dict(spec.case.get("target", {}))
    for case in cases:
        target = dict(base)
        target.update({k[len("target."):]: v for k, v in case.parameters.items() if k.startswith("target.")})
        try:
            check_target_ranges({k: v for k, v in target.items() if isinstance(v, (int, float))}, heights)
        except TrimTargetError as exc:
            if exc.field is None:
                raise InputError(f"target.{exc} (case {case.case_id})") from None
            raise InputError(f"{exc.problem} (case {case.case_id})", field=f"target.{exc.field}") from None
    kind = case_kind(spec.kind)
    if kind.preflight is not None:
        kind.preflight(spec)


def campaign(spec, out: Union[str, Path, None] = None, *, workers: Optional[int] = None,
             dask=None, resume: bool = False, progress: Optional[bool] = None,
             plots: bool = True, allow_code: bool = False) -> CampaignResult:
    """Run a campaign: every case of ``spec``, on local processes or a Dask cluster.

    Parameters
    ----------
    spec : str, pathlib.Path, mapping or CampaignSpec
        A TOML file, its tables, or a loaded spec (:mod:`uavtools.campaigns.spec`).
    out : str or pathlib.Path, optional
        The results folder (:mod:`uavtools.campaigns.store`); None keeps the records in memory only.
    workers : int, optional
        Local worker processes (default: every core; 1 runs the cases in this process).
    dask : str or distributed.Client, optional
        Run on this Dask scheduler (``tcp://host:8786``) instead of local processes.
    resume : bool
        Continue the campaign in ``out``: run only the cases with no record.
    progress : bool, optional
        Progress bar on stderr (default: when stderr is a terminal).
    plots : bool
        Write ``plots/*.png`` into ``out`` at the end.
    allow_code : bool
        Let the specification's controller load a library or import a module (the caller's consent:
        a specification is data and alone can name only built-in and registered controllers).

    Returns
    -------
    CampaignResult

    Raises
    ------
    InputError
        For a wrong specification (naming its field), a results folder that holds another campaign,
        an unreachable Dask scheduler.
    KeyboardInterrupt
        After cancelling the cases not started: the finished ones are recorded, ``resume`` goes on.

    Examples
    --------
    >>> from uavtools.campaigns import campaign
    >>> result = campaign({"campaign": {"name": "demo", "aircraft": "UltraStick25e", "seed": 1},
    ...                    "case": {"kind": "trim", "target": {"gamma": 0.0}},
    ...                    "dispersions": {"target.V_s": {"grid": [15.0, 19.0]}}},
    ...                   workers=1, progress=False)
    >>> result.ran, result.missing, result.executor
    (2, [], 'serial')
    >>> for record in result.records:
    ...     print(record["case_id"], record["status"], f"throttle {record['trim']['input.throttle']:.3f}")
    c000000 ok throttle 0.465
    c000001 ok throttle 0.687
    """
    spec = load_spec(spec)
    from ..validate import file_path
    out = file_path("out", out, optional=True)
    if not isinstance(allow_code, bool):
        raise InputError(f"True or False, not {allow_code!r}", field="allow_code")
    spec = dataclasses.replace(spec, allow_code=allow_code)
    if workers is None:
        workers = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    workers = whole_number("workers", workers, low=1, high=4096)
    if resume and out is None:
        raise InputError("needs the results folder (out) of the campaign to resume", field="resume")
    cases = spec.cases()
    _check_before_the_start(spec, cases)
    checked = set()
    for case in cases:                   # one case of every aircraft: a misnamed term fails now
        aircraft = case.parameters.get("aircraft", spec.aircraft)
        if aircraft not in checked:
            checked.add(aircraft)
            check_case(spec, case)
    folder = open_folder(out, spec, resume) if out is not None else None
    recorded = read_records(folder, (c.case_id for c in cases)) if folder is not None else {}
    chunks: dict[int, list] = {}
    for case in cases:
        chunks.setdefault(case.chunk, []).append(case)
    work = [(members, [c.case_id for c in members if c.case_id in recorded])
            for members in chunks.values() if any(c.case_id not in recorded for c in members)]
    todo = sum(len(m) - len(r) for m, r in work)
    records = dict(recorded)
    bar = _Progress(todo, progress)
    ran = 0

    def on_records(batch):
        nonlocal ran
        for record in batch:
            if folder is not None and not (folder / "cases" / f"{record['case_id']}.json").exists():
                write_record(folder, record)       # a worker that could not see the folder
            records[record["case_id"]] = record
        ran += len(batch)
        bar.add(len(batch))

    started = time.perf_counter()
    target = str(folder.resolve()) if folder is not None else None     # workers have their own cwd
    try:
        if dask is not None:
            executor, report = "dask", run_dask(spec, work, target, on_records, dask)
        elif workers == 1 or len(work) <= 1:
            executor, report = "serial", run_serial(spec, work, target, on_records)
        else:
            executor, report = "processes", run_processes(spec, work, target, on_records,
                                                          min(workers, len(work)))
    finally:
        bar.close()
    wall = time.perf_counter() - started
    if folder is not None:        # records a worker wrote before its chunk was lost count too
        records.update(read_records(folder, (c.case_id for c in cases if c.case_id not in records)))
        # a worker the broken pool terminated in the middle of a record's write left its temporary
        remove_stale_temporaries(folder / "cases")
    ordered = [records[c.case_id] for c in cases if c.case_id in records]
    missing = [c.case_id for c in cases if c.case_id not in records]
    used = report.workers or (1 if executor == "serial" else workers)      # a cluster's own count
    result = CampaignResult(spec, ordered, missing, folder, executor, used, ran, wall, report.reasons)
    if folder is not None:
        write_table(folder / "results.parquet", ordered)
        write_text_atomic(folder / "summary.json", strict_json.dumps(result.to_dict()) + "\n")
        if plots and ordered:
            result.write_plots(folder / "plots")
    return result
