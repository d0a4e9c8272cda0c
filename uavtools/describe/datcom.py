"""Reading USAF Digital DATCOM output (``for006.dat``): the static and dynamic derivative tables per
angle of attack and the symmetric control-deflection increments.

What is read, per flight condition (a ``MACH ... ALTITUDE`` line):

* the static block ``ALPHA CD CL CM CN CA XCP CLA CMA CYB CNB CLB`` (the "CHARACTERISTICS AT ANGLE
  OF ATTACK AND IN SIDESLIP" page): coefficients per alpha, and the derivatives per degree or per
  radian as the ``DERIVATIVE (PER DEGREE)`` / ``(PER RADIAN)`` line above says;
* the dynamic block ``ALPHA CLQ CMQ CLAD CMAD CLP CYP CNP CNR CLR`` ("DYNAMIC DERIVATIVES"), with its
  own per-degree / per-radian line;
* the symmetric flap or elevator block ``DELTA D(CL) D(CM) ...`` ("HIGH LIFT AND CONTROL DEVICES"):
  increments at each deflection (deg), fitted to a slope per rad through zero: the elevator's where
  the page title names a tail (``TAIL``/``ELEVATOR``), else the wing flap's.

Flight conditions are told apart by Mach number and altitude; where one prints a table twice (a
configuration build-up prints its components first), the later page is used and reported.

DATCOM leaves a column blank where it does not compute a value (the lateral derivatives beyond the
low-alpha range, or printed once for all alphas) and writes ``NDM``/``NA``: such entries are taken
as the nearest printed value of the column (and reported). Values are assigned to columns by their
position under the header, as DATCOM prints them in fixed columns. Pure Python.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from ..errors import InputError
from ..files import read_capped_text

__all__ = ["DatcomCase", "DatcomError", "parse_datcom", "read_datcom", "STATIC_COLUMNS",
           "DYNAMIC_COLUMNS", "MAX_DATCOM_BYTES"]

STATIC_COLUMNS = ("ALPHA", "CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB")
DYNAMIC_COLUMNS = ("ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR")
#: static columns that are derivatives (converted per degree -> per radian)
_STATIC_DERIVATIVES = ("CLA", "CMA", "CYB", "CNB", "CLB")
_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")
_MISSING = {"NDM", "NA", "N/A", "***"}
_DEG_PER_RAD = 180.0 / math.pi
#: largest DATCOM output read (bytes)
MAX_DATCOM_BYTES = 2 ** 24


class DatcomError(InputError):
    """A DATCOM file that cannot be read: the message names the file and the line."""


@dataclass
class DatcomCase:
    """One flight condition of a DATCOM run.

    Attributes
    ----------
    mach : float
    line : int
        Line of its flight-condition row.
    alpha_deg : list of float
        The angles of attack of the static block.
    static : dict of str to list
        ``CL CD CM`` (dimensionless) and ``CLA CMA CYB CNB CLB`` (per rad) per alpha.
    dynamic : dict of str to list
        ``CLQ CMQ CLAD CMAD CLP CYP CNP CNR CLR`` per rad, per alpha of ``dynamic_alpha_deg``.
    control : dict of str to float
        ``CLde``, ``Cmde`` (a tail control's page) or ``CLdf``, ``Cmdf`` (a wing flap's) per rad from
        the symmetric deflection block, if there is one.
    filled : list of str
        Entries taken from the nearest printed value, as ``"CYB at alpha 12"``.
    altitude : float
        Of the flight-condition row, in the file's unit.
    moment_reference : tuple
        The moment reference centre (HORIZ, VERT) of the flight-condition row, in the file's unit.
    notes : list of str
        Pages that replaced an earlier one of the same flight condition (a configuration build-up
        prints its components first).
    """

    mach: float
    line: int
    altitude: float = 0.0
    moment_reference: tuple = ()
    alpha_deg: list = field(default_factory=list)
    static: dict = field(default_factory=dict)
    dynamic_alpha_deg: list = field(default_factory=list)
    dynamic: dict = field(default_factory=dict)
    control: dict = field(default_factory=dict)
    control_deflections_deg: list = field(default_factory=list)
    filled: list = field(default_factory=list)
    notes: list = field(default_factory=list)


def _strip(line: str) -> str:
    """The line without its FORTRAN carriage-control character (column 1 of every line DATCOM
    writes: ``1`` new page, ``0`` blank line before, blank, ``+``)."""
    return line[1:]


def _tokens(line: str) -> list[tuple[str, int, int]]:
    """(text, start, end) of the blank-separated tokens."""
    return [(m.group(0), m.start(), m.end()) for m in re.finditer(r"\S+", line)]


def _header(line: str, columns: tuple) -> Optional[list[tuple[str, int, int]]]:
    text = _strip(line).replace("D(CL MAX)", "D(CLMAX)").replace("D(CD MIN)", "D(CDMIN)")
    tokens = _tokens(" " + text)
    names = [t[0] for t in tokens]
    if names[:len(columns)] == list(columns) or (columns[0] == "DELTA" and names[:3] == list(columns[:3])):
        return tokens
    return None


def _row(line: str, header, file: str, number: int) -> Optional[dict]:
    """The values of a table row by column, or None where the line is not a row."""
    text = " " + _strip(line)
    tokens = _tokens(text)
    if not tokens or not _NUMBER.match(tokens[0][0]):
        return None
    centres = [(name, 0.5 * (start + end)) for name, start, end in header]
    values = {}
    for token, start, end in tokens:
        centre = 0.5 * (start + end)
        name = min(centres, key=lambda c: abs(c[1] - centre))[0]
        if name in values:
            raise DatcomError(f"two values under column {name} ({token!r}): the row "
                              "does not line up with its header", field=f"{file}:{number}")
        if token.upper() in _MISSING:
            values[name] = None
            continue
        if not _NUMBER.match(token):
            raise DatcomError(f"{token!r} under column {name} is not a number", field=f"{file}:{number}")
        value = float(token)
        if not math.isfinite(value):
            raise DatcomError(f"{token!r} under column {name} is not finite", field=f"{file}:{number}")
        values[name] = value
    return values


def _unit_factor(lines: list[str], index: int, file: str) -> float:
    """Per-degree (57.3) or per-radian (1) factor from the nearest unit line above ``index``."""
    for k in range(index - 1, max(-1, index - 12), -1):
        upper = lines[k].upper()
        if "PER DEGREE" in upper:
            return _DEG_PER_RAD
        if "PER RADIAN" in upper:
            return 1.0
        if "MACH" in upper and "ALTITUDE" in upper:
            break                         # the page's flight condition: no unit line on this page
    raise DatcomError("no 'PER DEGREE' or 'PER RADIAN' line above this table: "
                      "the unit of its derivatives is unknown", field=f"{file}:{index + 1}")


def _condition_above(lines: list[str], index: int, file: str) -> tuple[float, float, tuple, int, str]:
    """Mach, altitude, moment reference centre, line and page title of the flight condition
    nearest above ``index``."""
    for k in range(index - 1, -1, -1):
        if "MACH" in lines[k].upper() and "ALTITUDE" in lines[k].upper():
            title = " ".join(lines[j].strip() for j in range(max(0, k - 4), k)).upper()
            for j in range(k + 1, min(k + 6, index)):
                tokens = _strip(lines[j]).split()
                if tokens and _NUMBER.match(tokens[0]):
                    numbers = []
                    for t in tokens:
                        if not _NUMBER.match(t):
                            raise DatcomError(f"{t!r} in the flight-condition row is "
                                              "not a number", field=f"{file}:{j + 1}")
                        numbers.append(float(t))
                    if not all(map(math.isfinite, numbers)) or len(numbers) < 2:
                        raise DatcomError("a flight-condition row needs the Mach "
                                          "number and the altitude", field=f"{file}:{j + 1}")
                    reference = tuple(numbers[-2:]) if len(numbers) >= 10 else ()
                    return numbers[0], numbers[1], reference, j + 1, title
            raise DatcomError("a flight-condition header without its value row", field=f"{file}:{k + 1}")
    raise DatcomError("no flight-condition (MACH ALTITUDE ...) line above this "
                      "table", field=f"{file}:{index + 1}")


def _table(lines, start, header, file) -> tuple[list[dict], int]:
    rows, k = [], start
    while k < len(lines):
        stripped = _strip(lines[k]).strip()
        if not stripped:
            if rows:
                break
            k += 1
            continue
        row = _row(lines[k], header, file, k + 1)
        if row is None:
            break
        if "ALPHA" in row and row["ALPHA"] is None:
            raise DatcomError("a row without its angle of attack", field=f"{file}:{k + 1}")
        rows.append(row)
        k += 1
    if not rows:
        raise DatcomError("a table header with no rows under it", field=f"{file}:{start}")
    return rows, k


def _columns(rows: list[dict], names: tuple, factor: dict, file: str, line: int,
             filled: list) -> dict:
    alpha = [r["ALPHA"] for r in rows]
    out = {}
    for name in names:
        given = [(i, r.get(name)) for i, r in enumerate(rows) if r.get(name) is not None]
        if not given:
            continue
        column = []
        for i in range(len(rows)):
            value = rows[i].get(name)
            if value is None:
                nearest = min(given, key=lambda g: abs(g[0] - i))
                value = nearest[1]
                filled.append(f"{name} at alpha {alpha[i]:g} deg (from alpha {alpha[nearest[0]]:g})")
            column.append(value * factor.get(name, 1.0))
        out[name] = column
    return out


def _alpha_table(lines: list[str], k: int, header, file: str, columns: tuple, derivatives: tuple,
                 filled: list) -> tuple[list, dict, int]:
    """The table under the header on line ``k``: its alphas (increasing), its columns (the
    ``derivatives`` per rad, from the page's unit line), and the line after it."""
    factor = _unit_factor(lines, k, file)
    rows, end = _table(lines, k + 1, header, file)
    alpha = [r["ALPHA"] for r in rows]
    if any(not b > a for a, b in zip(alpha, alpha[1:])):
        raise DatcomError(f"the angles of attack must increase down the table, got {alpha}", field=f"{file}:{k + 2}")
    return alpha, _columns(rows, columns, {n: factor for n in derivatives}, file, k + 1, filled), end


#: how far the CLA column may be from the CL table's own slope (ratio), before the unit line is doubted
_SLOPE_AGREEMENT = 3.0


def _check_unit_line(case: "DatcomCase", file: str, k: int) -> None:
    """Cross-check the page's unit line with the file's own numbers: the CLA column (per rad, as
    the line says) against the slope of the CL column over alpha. A CLA 57.3 times off says the
    line does not fit the numbers (PER RADIAN printed over per-degree values, or the reverse)."""
    alpha = [math.radians(a) for a in case.alpha_deg]
    cl, cla = case.static.get("CL"), case.static.get("CLA")
    if not cla or len(alpha) < 2:
        return
    slopes = [(b - a) / (y - x) for a, b, x, y in zip(cl, cl[1:], alpha, alpha[1:])]
    slope = sorted(slopes)[len(slopes) // 2]                      # the median: robust to the stall
    given = sorted(cla)[len(cla) // 2]
    if slope <= 0.0 or given <= 0.0:
        return
    ratio = given / slope
    if not 1.0 / _SLOPE_AGREEMENT <= ratio <= _SLOPE_AGREEMENT:
        hint = ("the numbers look per degree: is the unit line PER RADIAN where they are per degree?"
                if abs(math.log(ratio * 180.0 / math.pi)) < math.log(_SLOPE_AGREEMENT) else
                "the numbers look per radian: is the unit line PER DEGREE where they are per radian?"
                if abs(math.log(ratio / (180.0 / math.pi))) < math.log(_SLOPE_AGREEMENT) else
                "check the unit line and the CLA column")
        raise DatcomError(f"the CLA column read with the page's unit line is {given:.4g} per rad, "
                          f"but the CL column rises {slope:.4g} per rad over alpha ({ratio:.3g} times): {hint}",
                          field=f"{file}:{k + 1}")


def parse_datcom(text: str, file: str = "for006.dat") -> list[DatcomCase]:
    """The flight conditions of a DATCOM output, in file order.

    Parameters
    ----------
    text : str
        The content of a ``for006.dat``.
    file : str
        Name used in the messages.

    Returns
    -------
    list of DatcomCase
        One per Mach number with a static table.

    Raises
    ------
    DatcomError
        Naming the line: a row that does not line up with its header, a value that is not a
        number, a table without its unit line or its flight condition, no static table at all.
    """
    lines = text.splitlines()
    cases: dict[tuple, DatcomCase] = {}
    order: list = []
    seen: dict = {}

    def case_for(index, page: str):
        mach, altitude, reference, line, title = _condition_above(lines, index, file)
        key = (mach, altitude)
        if key not in cases:
            cases[key] = DatcomCase(mach, line, altitude, reference)
            order.append(key)
        case = cases[key]
        if page in seen.setdefault(key, {}):
            case.notes.append(f"the {page} table of line {index + 1} replaces the one of line "
                              f"{seen[key][page] + 1} (the later configuration)")
        seen[key][page] = index
        return case, title

    k = 0
    while k < len(lines):
        line = lines[k]
        static = _header(line, STATIC_COLUMNS[:4])
        dynamic = None if static else _header(line, DYNAMIC_COLUMNS[:3])
        control = None if static or dynamic else _header(line, ("DELTA", "D(CL)", "D(CM)"))
        if static:
            case, _ = case_for(k, "static")
            case.alpha_deg, case.static, end = _alpha_table(lines, k, static, file, STATIC_COLUMNS[1:],
                                                            _STATIC_DERIVATIVES, case.filled)
            for required in ("CL", "CD", "CM"):
                if required not in case.static:
                    raise DatcomError(f"the static table has no {required} values", field=f"{file}:{k + 1}")
            _check_unit_line(case, file, k)
            k = end
            continue
        if dynamic:
            case, _ = case_for(k, "dynamic")
            case.dynamic_alpha_deg, case.dynamic, k = _alpha_table(
                lines, k, dynamic, file, DYNAMIC_COLUMNS[1:], DYNAMIC_COLUMNS[1:], case.filled)
            continue
        if control:
            case, title = case_for(k, "deflection")
            # a tail surface's page (elevator) or a wing flap's
            names = (("CLde", "Cmde") if "TAIL" in title or "ELEVATOR" in title else ("CLdf", "Cmdf"))
            rows, end = _table(lines, k + 1, control, file)
            deltas = [r.get("DELTA") for r in rows]
            if any(d is None for d in deltas):
                raise DatcomError("a deflection row without its DELTA", field=f"{file}:{k + 2}")
            radians = [math.radians(d) for d in deltas]
            norm = sum(d * d for d in radians)
            if norm == 0.0:
                raise DatcomError("the deflections are all 0: no control slope", field=f"{file}:{k + 2}")
            case.control = {}
            for column, name in zip(("D(CL)", "D(CM)"), names):
                values = [r.get(column) for r in rows]
                if any(v is None for v in values):
                    raise DatcomError(f"a deflection row without its {column}", field=f"{file}:{k + 2}")
                case.control[name] = sum(d * v for d, v in zip(radians, values)) / norm
            case.control_deflections_deg = deltas
            k = end
            continue
        k += 1
    result = [cases[m] for m in order]
    if not any(c.static for c in result):
        raise DatcomError("no static table (a header 'ALPHA CD CL CM ...' under a "
                          "'CHARACTERISTICS AT ANGLE OF ATTACK' page): not a DATCOM for006 output?", field=file)
    return [c for c in result if c.static]


def read_datcom(path: Path) -> list[DatcomCase]:
    """:func:`parse_datcom` of a file (at most 16 MiB; DATCOM writes ASCII).

    Parameters
    ----------
    path : pathlib.Path
        The ``for006.dat``.

    Returns
    -------
    list of DatcomCase
    """
    def fail(problem):
        raise DatcomError(problem)
    text = read_capped_text(path, MAX_DATCOM_BYTES, "DATCOM output", fail, encoding="ascii")
    return parse_datcom(text, str(path))
