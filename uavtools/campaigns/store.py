"""A campaign's results folder: one record per finished case, the manifest, the results table.

::

    RESULTS/
      campaign.json       the expanded specification, its digest, the package versions
      cases/c000042.json  one record per finished case, written atomically as the case finishes
      logs/c000042.npz    the case's full log (``case.keep_logs``)
      results.parquet     every record as one row (written at the end, atomically)
      summary.json        counts by status and statistics of every metric
      plots/*.png

A record is only ever seen whole: it is written to a temporary file, synced, and renamed. A
resumed campaign reads the records there are and runs the cases that have none.
"""

from __future__ import annotations

import json
import os
import platform
from pathlib import Path
from typing import Iterable, Mapping, Optional, Union

from .. import strict_json
from ..errors import InputError
from ..files import TEMPORARY_SUFFIX, remove_stale_temporaries, temporary_name, write_atomic, write_text_atomic
from .spec import CampaignSpec

__all__ = ["open_folder", "read_records", "write_record", "write_table", "flat_row", "MANIFEST"]

MANIFEST = "campaign.json"


def _versions() -> dict:
    import jsbsim
    import numpy

    from .. import __version__
    return {"uavtools": __version__, "jsbsim": jsbsim.__version__, "numpy": numpy.__version__,
            "python": platform.python_version()}


def open_folder(folder: Union[str, Path], spec: CampaignSpec, resume: bool) -> Path:
    """Make (or, with ``resume``, reopen) the results folder of ``spec``.

    Parameters
    ----------
    folder : str or pathlib.Path
    spec : CampaignSpec
    resume : bool
        Reopen a folder that holds this campaign.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    InputError
        If the folder holds another campaign, or a campaign and ``resume`` is off.
    """
    folder = Path(folder)
    manifest = folder / MANIFEST
    if manifest.exists():
        try:
            old = json.loads(manifest.read_text())
        except (OSError, ValueError):
            raise InputError(f"{manifest} exists but is not a campaign manifest; choose another "
                             "folder", field="--out") from None
        if not resume:
            raise InputError(f"{folder} already holds campaign {old.get('name')!r}; pass --resume "
                             "to finish it, or choose another folder", field="--out")
        if old.get("digest") != spec.digest:
            raise InputError(f"{folder} holds a campaign of another specification (digest "
                             f"{str(old.get('digest'))[:12]}, this one {spec.digest[:12]}); resume it with "
                             "the specification it was started with", field="--resume")
    elif resume and folder.exists() and any(folder.iterdir()):
        raise InputError(f"{folder} holds no campaign ({MANIFEST} is missing)", field="--resume")
    elif folder.exists() and not folder.is_dir():
        raise InputError(f"{folder} is not a folder; choose a new folder for the results", field="--out")
    elif folder.exists() and any(folder.iterdir()):
        # a folder that is not a campaign's: its summary.json, results.parquet or plots/ are the
        # user's, and a campaign would replace them
        raise InputError(f"{folder} exists and holds files that are not a campaign's ({MANIFEST} is "
                         "missing); choose a new or empty folder", field="--out")
    (folder / "cases").mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(folder / "cases")
    if not manifest.exists():
        write_text_atomic(manifest, json.dumps(
            {"name": spec.name, "digest": spec.digest, "cases": spec.case_count, "spec": spec.to_dict(),
             "versions": _versions()}, indent=1, sort_keys=True) + "\n")
    return folder


def write_record(folder: Path, record: Mapping) -> None:
    """Write one case's record atomically (``cases/<case id>.json``): a synced temporary file and a
    rename. Unlike :func:`~uavtools.files.write_atomic` it does not scan the folder for stale
    temporaries at every write (a campaign's folder holds thousands of records: that is done once,
    when the folder is opened) and does not sync the folder (a record lost with the machine's power
    is run again by ``--resume``)."""
    path = Path(folder) / "cases" / f"{record['case_id']}.json"
    tmp = path.parent / temporary_name(path.name)
    try:
        with open(tmp, "xb") as f:
            f.write((strict_json.dumps(record) + "\n").encode())
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.lexists(tmp):
            os.unlink(tmp)
        raise


def read_records(folder: Union[str, Path], ids: Optional[Iterable[str]] = None) -> dict[str, dict]:
    """The records in ``folder`` by case id (temporary files are never read).

    Parameters
    ----------
    folder : str or pathlib.Path
    ids : iterable of str, optional
        The case ids of the campaign: other files are ignored.
    """
    wanted = set(ids) if ids is not None else None
    records = {}
    for path in sorted((Path(folder) / "cases").glob("c*.json")):
        if path.name.endswith(TEMPORARY_SUFFIX) or (wanted is not None and path.stem not in wanted):
            continue
        try:
            record = json.loads(path.read_text())
        except (OSError, ValueError):
            continue           # unreadable (a disk error): the case runs again
        if isinstance(record, dict) and record.get("case_id") == path.stem:
            records[path.stem] = record
    return records


def flat_row(record: Mapping) -> dict:
    """One record as a flat row: ``case_id index chunk status reason wall_time_s log_path`` and
    ``param.<name>``, ``trim.<field>``, ``mode.<model>.<mode>.<wn|zeta|real|imag>``,
    ``metric.<name>`` columns."""
    row = {k: record.get(k) for k in ("case_id", "index", "chunk", "status", "reason", "wall_time_s",
                                       "log_path")}
    for prefix, key in (("param", "parameters"), ("trim", "trim"), ("mode", "modes"), ("metric", "metrics")):
        for name, value in (record.get(key) or {}).items():
            row[f"{prefix}.{name}"] = value
    return row


def write_table(path: Union[str, Path], records: Iterable[Mapping]) -> Path:
    """Every record as one row of a Parquet table (pyarrow), written atomically.

    Parameters
    ----------
    path : str or pathlib.Path
    records : iterable of dict
        The records (:func:`uavtools.campaigns.cases.run_case`).

    Returns
    -------
    pathlib.Path
    """
    import pyarrow as pa
    import pyarrow.parquet as pq
    rows = [flat_row(r) for r in sorted(records, key=lambda r: r["index"])]
    columns: dict[str, None] = {}
    for row in rows:
        columns.update(dict.fromkeys(row))
    table = pa.Table.from_pylist([{c: _cell(row.get(c)) for c in columns} for row in rows])
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    path = Path(path)
    write_atomic(path, sink.getvalue().to_pybytes())
    return path


def _cell(value):
    """Mixed types in a column are not Parquet: numbers as floats (None for NaN), text as text."""
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, (int, float)):
        v = float(value)
        return v if v == v else None
    return value
