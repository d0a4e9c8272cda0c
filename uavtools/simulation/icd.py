"""The signal list (ICD) of a run: every logged signal with unit and description, as CSV and as an
.xlsx workbook (openpyxl) - the equivalent of UMN's ``busnames2excel``."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Union

from ..fdm.plant import plant_for
from ..files import write_atomic
from .runner import signal_catalog

__all__ = ["icd_rows", "write_icd"]

_GROUPS = (("sensor_", "sensors"), ("cmd_", "inputs"), ("gust_", "environment"), ("turb_", "environment"),
           ("wind_", "environment"), ("mag_", "environment"), ("_pos", "surfaces"))


def icd_rows(aircraft="UltraStick25e", root=None) -> list[dict]:
    """One row per signal a run of ``aircraft`` logs: index, name, group, unit, description.

    Parameters
    ----------
    aircraft : str or Plant
        The aircraft (its inputs and surfaces decide some of the signals).
    root : str or pathlib.Path, optional
        JSBSim root.

    Returns
    -------
    list of dict
    """
    rows = []
    for i, channel in enumerate(signal_catalog(plant_for(aircraft, root))):
        group = "state and air data"
        for marker, name in _GROUPS:
            if marker in channel.name:
                group = name
                break
        rows.append({"index": i, "name": channel.name, "group": group, "unit": channel.unit,
                     "description": channel.description})
    return rows


def write_icd(folder: Union[str, Path], aircraft="UltraStick25e", root=None) -> list[Path]:
    """Write ``icd.csv`` and ``icd.xlsx`` into ``folder`` (atomically).

    Parameters
    ----------
    folder : str or pathlib.Path
        Output folder (created).
    aircraft : str or Plant
        The aircraft.
    root : str or pathlib.Path, optional
        JSBSim root.

    Returns
    -------
    list of pathlib.Path
    """
    from openpyxl import Workbook
    from openpyxl.styles import Font
    folder = Path(folder)
    rows = icd_rows(aircraft, root)
    fields = ["index", "name", "group", "unit", "description"]
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=fields, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    csv_path = folder / "icd.csv"
    write_atomic(csv_path, text.getvalue().encode())
    book = Workbook()
    sheet = book.active
    sheet.title = "signals"
    sheet.append(fields)
    for cell in sheet[1]:
        cell.font = Font(bold=True)
    for row in rows:
        sheet.append([row[f] for f in fields])
    for column, width in zip("ABCDE", (7, 22, 20, 9, 60)):
        sheet.column_dimensions[column].width = width
    buffer = io.BytesIO()
    book.save(buffer)
    xlsx_path = folder / "icd.xlsx"
    write_atomic(xlsx_path, buffer.getvalue())
    return [csv_path, xlsx_path]
