"""The SI unit of every column of a campaign's results (the report's axes), as data.

A column's unit comes from, first match wins: the records' own ``units`` (the aircraft's inputs,
``trim.input.<name>``), the case kind's :attr:`~uavtools.campaigns.kinds.CaseKind.units` patterns,
:data:`TRIM_UNITS` (the trim every case records), the dispersed parameters
(:mod:`~uavtools.campaigns.parameters`).
"""

from __future__ import annotations

from fnmatch import fnmatchcase
from typing import Iterable, Mapping, Optional

from ..errors import InputError
from ..state import UNITS

__all__ = ["TRIM_UNITS", "column_unit", "column_units", "record_units", "UNKNOWN_UNIT"]

#: (column pattern, SI unit) of the trim every record keeps: the state (rad, m/s, m, rad/s) and
#: the solver's largest residual (its equations mix m/s^2 and rad/s^2)
TRIM_UNITS = (("trim.max_residual", "SI, mixed"),
              *((f"trim.{name}", unit) for name, unit in UNITS.items()))
#: what an axis says of a column no table knows
UNKNOWN_UNIT = "unit unknown"


def record_units(records: Iterable[Mapping]) -> dict[str, str]:
    """The ``units`` the records give (column -> unit; the first record naming a column wins)."""
    out: dict[str, str] = {}
    for record in records:
        for column, unit in (record.get("units") or {}).items():
            out.setdefault(column, unit)
    return out


def column_unit(column: str, kind: Optional[str] = None, units: Optional[Mapping[str, str]] = None) -> str:
    """The SI unit of one result column (``1`` for a ratio or a count, :data:`UNKNOWN_UNIT` where
    no table knows it).

    Parameters
    ----------
    column : str
        ``param.<name>``, ``trim.<field>``, ``mode.<model>.<mode>.<wn|zeta|real|imag>``,
        ``metric.<name>``.
    kind : str, optional
        The campaign's case kind (its units patterns).
    units : mapping, optional
        Column -> unit known from the records (:func:`record_units`).
    """
    if units and column in units:
        return units[column]
    patterns: tuple = ()
    if kind is not None:
        from .kinds import case_kind
        try:
            patterns = tuple(case_kind(kind).units)
        except InputError:          # a kind this process does not know: no units of its own
            patterns = ()
    for pattern, unit in patterns + TRIM_UNITS:
        if fnmatchcase(column, pattern):
            return unit
    if column.startswith("param."):
        from .parameters import parameter
        try:
            return parameter(column[len("param."):]).unit or "1"
        except InputError:
            return UNKNOWN_UNIT
    return UNKNOWN_UNIT


def column_units(columns: Iterable[str], kind: Optional[str] = None,
                 units: Optional[Mapping[str, str]] = None) -> dict[str, str]:
    """:func:`column_unit` of every column."""
    return {c: column_unit(c, kind, units) for c in columns}
