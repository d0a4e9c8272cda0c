"""Stability and control derivative tables: names, units, physical ranges, reading them from CSV or
TOML, and the aerodynamic terms they make.

The model is AeroSim's (and the Rauf et al. 2011 Table I's): lift and drag in wind axes, side force
and the body moments about the aerodynamic reference point, every derivative per rad, the rate
terms per ``p b/(2V)``, ``q c/(2V)``, ``r b/(2V)`` and ``alphadot c/(2V)``::

    CL = CL0 + CLa alpha + CLde de + CLdf df + CLalphadot alphadot_hat + CLq qhat
    CD = CDmin + (CL - CLmind)^2 / (pi AR osw) + CDde |de| + CDda |da| + CDdr |dr| + CDdf |df|
    CY = CYbeta beta + CYda da + CYdr dr + CYp phat + CYr rhat
    Cl = Clbeta beta + Clda da + Cldr dr + Clp phat + Clr rhat
    Cm = Cm0 + Cma alpha + Cmde de + Cmdf df + Cmalphadot alphadot_hat + Cmq qhat
    Cn = Cnbeta beta + Cnda da + Cndr dr + Cnp phat + Cnr rhat

``de da dr df`` are the controls of the base aircraft's inputs of the roles pitch, roll, yaw and
flap, as it defines them. Pure Python; nothing here knows JSBSim.
"""

from __future__ import annotations

import csv
import io
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Optional

from ..errors import InputError
from ..files import read_capped_text

__all__ = ["DerivativeSpec", "Derivative", "DERIVATIVES", "REQUIRED", "ALIASES", "canonical_name",
           "read_derivative_table", "parse_derivative_table", "DerivativeTableError", "per_rad",
           "missing_required", "consistency_problems", "CONSISTENCY_RATIOS"]

_DEG_PER_RAD = 180.0 / math.pi
#: largest derivative table read (bytes)
MAX_TABLE_BYTES = 2 ** 20


class DerivativeTableError(InputError):
    """A derivative table that cannot be read: the message names the file, line and field."""


@dataclass(frozen=True)
class DerivativeSpec:
    """One derivative of the model: the coefficient it builds, its regressor, whether it is per
    angle (per rad / per deg) and its physical range per rad."""

    name: str
    coefficient: str          # CL CD CY Cl Cm Cn, or "parameter" (CLmind, osw)
    regressor: str            # alpha, beta, de da dr df, |de| ..., phat qhat rhat alphadot_hat, 1
    per_angle: bool
    low: float
    high: float
    meaning: str


def _d(name, coefficient, regressor, per_angle, low, high, meaning):
    return DerivativeSpec(name, coefficient, regressor, per_angle, low, high, meaning)


#: every derivative of the model, by its AeroSim / Rauf et al. name. Ranges per rad: wide enough for
#: any airframe, narrow enough that a per-degree value given as per-radian (57.3 times too small)
#: or the reverse lands outside where that can be told apart
DERIVATIVES: dict[str, DerivativeSpec] = {s.name: s for s in (
    _d("CL0", "CL", "1", False, -1.0, 2.0, "lift coefficient at zero alpha"),
    _d("CLa", "CL", "alpha", True, 1.0, 8.0, "lift-curve slope"),
    _d("CLde", "CL", "de", True, -2.0, 2.0, "lift per elevator"),
    _d("CLdf", "CL", "df", True, -3.0, 3.0, "lift per flap"),
    _d("CLalphadot", "CL", "alphadot_hat", True, -30.0, 30.0, "lift per alphadot c/(2V)"),
    _d("CLq", "CL", "qhat", True, -40.0, 40.0, "lift per q c/(2V)"),
    _d("CDmin", "CD", "1", False, 0.0, 0.5, "minimum drag coefficient"),
    _d("CDde", "CD", "|de|", True, 0.0, 1.0, "drag per |elevator|"),
    _d("CDda", "CD", "|da|", True, 0.0, 1.0, "drag per |aileron|"),
    _d("CDdr", "CD", "|dr|", True, 0.0, 1.0, "drag per |rudder|"),
    _d("CDdf", "CD", "|df|", True, 0.0, 2.0, "drag per |flap|"),
    _d("CLmind", "parameter", "CL_minD", False, -1.0, 2.0, "lift coefficient of minimum drag"),
    _d("osw", "parameter", "e_oswald", False, 0.3, 1.2, "Oswald efficiency"),
    _d("CYbeta", "CY", "beta", True, -5.0, 1.0, "side force per sideslip"),
    _d("CYda", "CY", "da", True, -2.0, 2.0, "side force per aileron"),
    _d("CYdr", "CY", "dr", True, -2.0, 2.0, "side force per rudder"),
    _d("CYp", "CY", "phat", True, -5.0, 5.0, "side force per p b/(2V)"),
    _d("CYr", "CY", "rhat", True, -5.0, 5.0, "side force per r b/(2V)"),
    _d("Clbeta", "Cl", "beta", True, -2.0, 1.0, "dihedral effect"),
    _d("Clda", "Cl", "da", True, -2.0, 2.0, "roll per aileron"),
    _d("Cldr", "Cl", "dr", True, -2.0, 2.0, "roll per rudder"),
    _d("Clp", "Cl", "phat", True, -5.0, 0.5, "roll damping"),
    _d("Clr", "Cl", "rhat", True, -5.0, 5.0, "roll per r b/(2V)"),
    _d("Cm0", "Cm", "1", False, -2.0, 2.0, "pitching moment at zero alpha"),
    _d("Cma", "Cm", "alpha", True, -15.0, 5.0, "pitch stiffness"),
    _d("Cmde", "Cm", "de", True, -5.0, 5.0, "pitch per elevator"),
    _d("Cmdf", "Cm", "df", True, -5.0, 5.0, "pitch per flap"),
    _d("Cmalphadot", "Cm", "alphadot_hat", True, -100.0, 30.0, "pitch per alphadot c/(2V)"),
    _d("Cmq", "Cm", "qhat", True, -150.0, 5.0, "pitch damping"),
    _d("Cnbeta", "Cn", "beta", True, -1.0, 2.0, "weathercock stability"),
    _d("Cnda", "Cn", "da", True, -2.0, 2.0, "yaw per aileron"),
    _d("Cndr", "Cn", "dr", True, -2.0, 2.0, "yaw per rudder"),
    _d("Cnp", "Cn", "phat", True, -5.0, 5.0, "yaw per p b/(2V)"),
    _d("Cnr", "Cn", "rhat", True, -5.0, 1.0, "yaw damping"),
)}
#: the derivatives without which the model has no lift, no drag, no pitch, roll or yaw stiffness and
#: damping, or no elevator, aileron and rudder authority
REQUIRED = ("CL0", "CLa", "CDmin", "Cm0", "Cma", "Cmde", "Cmq", "CYbeta", "Clbeta", "Clda", "Clp",
            "Cnbeta", "Cndr", "Cnr")

_PREFIXES = ("CL", "CD", "CY", "Cl", "Cm", "Cn")
_SUFFIXES = {"0": "0", "o": "0", "a": "a", "alpha": "a", "alfa": "a", "b": "beta", "beta": "beta",
             "de": "de", "deltae": "de", "dele": "de", "elevator": "de", "da": "da", "deltaa": "da",
             "dela": "da", "aileron": "da", "dr": "dr", "deltar": "dr", "delr": "dr", "rudder": "dr",
             "df": "df", "deltaf": "df", "delf": "df", "flap": "df", "p": "p", "q": "q", "r": "r",
             "alphadot": "alphadot", "adot": "alphadot", "ad": "alphadot", "alfadot": "alphadot",
             "min": "min", "mind": "mind"}
#: other spellings of the names (DATCOM's, Beard & McLain's C_L_alpha style): alias -> name
ALIASES = {"CLA": "CLa", "CMA": "Cma", "CYB": "CYbeta", "CNB": "Cnbeta", "CLB": "Clbeta",
           "CLQ": "CLq", "CMQ": "Cmq", "CLAD": "CLalphadot", "CMAD": "Cmalphadot", "CLP": "Clp",
           "CYP": "CYp", "CNP": "Cnp", "CNR": "Cnr", "CLR": "Clr", "CDMIN": "CDmin",
           "Cell": "Cl", "e": "osw", "oswald": "osw", "CLminD": "CLmind"}


def canonical_name(text: str) -> Optional[str]:
    """The model's name of a derivative spelled ``text`` (``CLa``, ``C_L_alpha``, ``CL_alpha``,
    ``CMQ`` ...), or None. Case matters where it tells roll (``Cl``) from lift (``CL``)."""
    name = text.strip()
    if name in DERIVATIVES:
        return name
    if name in ALIASES and ALIASES[name] in DERIVATIVES:
        return ALIASES[name]
    compact = name.replace("_", "")
    if compact.startswith("Cell"):
        compact = "Cl" + compact[4:]
    if compact in DERIVATIVES:
        return compact
    for prefix in _PREFIXES:
        if compact.startswith(prefix) and len(compact) > len(prefix):
            suffix = _SUFFIXES.get(compact[len(prefix):].lower())
            if suffix is None:
                continue
            candidate = prefix + suffix
            if candidate == "CDmind":
                continue
            if candidate in DERIVATIVES:
                return candidate
            if candidate == "CLmind":
                return "CLmind"
    return None


_PER_RAD = {"per-rad", "per rad", "1/rad", "/rad", "rad^-1", "rad-1", "perrad", "per_rad", "1/radian",
            "per radian"}
_PER_DEG = {"per-deg", "per deg", "1/deg", "/deg", "deg^-1", "deg-1", "perdeg", "per_deg", "1/degree",
            "per degree"}
_NONE = {"1", "-", "", "none", "dimensionless"}


def per_rad(spec: DerivativeSpec, value: float, unit: str, where: str) -> float:
    """``value`` given in ``unit`` as per rad, checked against the physical range of ``spec``."""
    u = unit.strip().lower()
    if spec.per_angle:
        if u in _PER_RAD:
            converted = value
        elif u in _PER_DEG:
            converted = value * _DEG_PER_RAD
        else:
            raise DerivativeTableError(f"{spec.name}: unit {unit!r}: {spec.name} ({spec.meaning}) "
                                       "is per angle: give per-rad or per-deg", field=where)
    else:
        if u not in _NONE:
            raise DerivativeTableError(f"{spec.name}: unit {unit!r}: {spec.name} ({spec.meaning}) "
                                       "is dimensionless: give 1 (or leave the unit empty)", field=where)
        converted = value
    if not math.isfinite(converted):
        raise DerivativeTableError(f"{spec.name}: {value!r} is not a finite number", field=where)
    if not spec.low <= converted <= spec.high:
        hint = ""
        if spec.per_angle and u in _PER_RAD and spec.low <= value * _DEG_PER_RAD <= spec.high:
            hint = (f"; read as per-deg it would be {value * _DEG_PER_RAD:.4g} per rad, within the "
                    "range: a per-degree value labelled per-rad?")
        elif spec.per_angle and u in _PER_DEG and spec.low <= value <= spec.high:
            hint = "; read as per-rad it is within the range: a per-radian value labelled per-deg?"
        raise DerivativeTableError(
            f"{spec.name} = {converted:.6g}{' per rad' if spec.per_angle else ''} is outside "
            f"the physical range {spec.low:g}..{spec.high:g}{' per rad' if spec.per_angle else ''} of "
            f"{spec.meaning}{hint}", field=where)
    return converted


@dataclass(frozen=True)
class Derivative:
    """A derivative read from a table: its value per rad (or dimensionless), where it came from."""

    name: str
    value: float
    source: str
    line: int


def _number(text: str, where: str, name: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise DerivativeTableError(f"{name}: value {text!r} is not a number", field=where) from None
    if not math.isfinite(value):
        raise DerivativeTableError(f"{name}: value {text!r} is not a finite number", field=where)
    return value


def _resolve(raw_name: str, where: str) -> DerivativeSpec:
    name = canonical_name(raw_name)
    if name is None:
        raise DerivativeTableError(f"unknown derivative {raw_name!r}; known names: "
                                   f"{' '.join(DERIVATIVES)} (and C_L_alpha-style spellings)", field=where)
    return DERIVATIVES[name]


def _add(found: dict, spec: DerivativeSpec, value: float, source: str, line: int, where: str) -> None:
    if spec.name in found:
        raise DerivativeTableError(f"{spec.name} given twice (first on line "
                                   f"{found[spec.name].line})", field=where)
    found[spec.name] = Derivative(spec.name, value, source, line)


def _parse_csv(text: str, file: str, default_source: str) -> dict[str, Derivative]:
    found: dict[str, Derivative] = {}
    reader = csv.reader(io.StringIO(text))
    try:
        rows = list(reader)
    except csv.Error as exc:
        raise DerivativeTableError(f"not a CSV row: {exc}", field=f"{file}:{reader.line_num}") from None
    first = True
    for number, row in enumerate(rows, start=1):
        cells = [c.strip() for c in row]
        if not cells or not any(cells) or cells[0].startswith("#"):
            continue
        where = f"{file}:{number}"
        if first and cells[0].lower() in ("name", "derivative"):
            first = False
            continue                                    # the header line
        first = False
        if len(cells) < 2:
            raise DerivativeTableError(f"a row is name, value, unit[, source]; got {row!r}", field=where)
        spec = _resolve(cells[0], where)
        value = _number(cells[1], where, spec.name)
        unit = cells[2] if len(cells) > 2 else ("per-rad" if spec.per_angle else "1")
        if len(cells) > 2 and spec.per_angle and not cells[2]:
            raise DerivativeTableError(f"{spec.name}: the unit is empty; give per-rad or per-deg", field=where)
        source = cells[3] if len(cells) > 3 and cells[3] else default_source
        _add(found, spec, per_rad(spec, value, unit, where), source, number, where)
    return found


def _where(text: str, file: str, key: str) -> str:
    """``file:line`` of the line that sets ``key`` (``file`` alone where it is not found)."""
    pattern = re.compile(rf'^\s*("?{re.escape(key)}"?\s*[=.]|\[[^\]]*\b{re.escape(key)}"?\s*\])',
                         re.MULTILINE)
    match = pattern.search(text)
    return f"{file}:{text.count(chr(10), 0, match.start()) + 1}" if match else file


def _parse_toml(text: str, file: str, default_source: str) -> dict[str, Derivative]:
    try:
        raw = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, ValueError, RecursionError) as exc:
        raise DerivativeTableError(f"not valid TOML: {exc}", field=file) from None
    unknown = sorted(set(raw) - {"derivatives", "unit", "source"})
    if unknown:
        raise DerivativeTableError(f"{unknown[0]}: unknown field; "
                                   "allowed: derivatives, unit (the default unit), source",
                                   field=_where(text, file, unknown[0]))
    default_unit = raw.get("unit", "per-rad")
    source = raw.get("source", default_source)
    if not isinstance(default_unit, str) or not isinstance(source, str):
        key = "unit" if not isinstance(default_unit, str) else "source"
        raise DerivativeTableError(f"{key} must be a string", field=_where(text, file, key))
    table = raw.get("derivatives")
    if not isinstance(table, dict) or not table:
        raise DerivativeTableError("needs a [derivatives] table of NAME = value or "
                                   "NAME = {{ value, unit, source }}", field=file)
    found: dict[str, Derivative] = {}
    for raw_name, entry in table.items():
        where = _where(text, file, raw_name)
        line = int(where.rsplit(":", 1)[1]) if where != file else 0
        spec = _resolve(raw_name, where)
        unit, entry_source = (default_unit if spec.per_angle else "1"), source
        if isinstance(entry, dict):
            extra = sorted(set(entry) - {"value", "unit", "source"})
            if extra:
                raise DerivativeTableError(f"{raw_name}.{extra[0]}: unknown field; allowed: "
                                           "value, unit, source", field=where)
            if "value" not in entry:
                raise DerivativeTableError(f"{raw_name}: missing value", field=where)
            unit = entry.get("unit", unit)
            entry_source = entry.get("source", entry_source)
            entry = entry["value"]
        if isinstance(entry, bool) or not isinstance(entry, (int, float)):
            raise DerivativeTableError(f"{raw_name}: value must be a number, got "
                                       f"{type(entry).__name__}", field=where)
        try:
            entry = float(entry)
        except OverflowError:
            raise DerivativeTableError(f"{raw_name}: {str(entry)[:20]}... is too large", field=where) from None
        if not isinstance(unit, str) or not isinstance(entry_source, str):
            raise DerivativeTableError(f"{raw_name}: unit and source must be strings, got "
                                       f"{type(unit).__name__} and {type(entry_source).__name__}", field=where)
        _add(found, spec, per_rad(spec, entry, unit, where), entry_source, line, where)
    return found


def parse_derivative_table(text: str, file: str = "<table>", kind: Optional[str] = None,
                           default_source: Optional[str] = None) -> dict[str, Derivative]:
    """Read a derivative table.

    Parameters
    ----------
    text : str
        CSV (``name, value, unit[, source]`` per row; ``#`` comments, an optional header) or TOML
        (``[derivatives]`` with ``NAME = value`` or ``NAME = {value, unit, source}``; top-level
        ``unit`` and ``source`` defaults).
    file : str
        Name used in the messages.
    kind : {"csv", "toml"}, optional
        Default from the file name's suffix (``.toml``: TOML, else CSV).
    default_source : str, optional
        The source of rows that name none (default: the file name).

    Returns
    -------
    dict
        Canonical name -> :class:`Derivative` (per rad).

    Raises
    ------
    DerivativeTableError
        Naming the line: an unknown name, a name given twice, a value that is not a number, a
        unit that does not fit the derivative, a value outside its physical range.
    """
    kind = kind or ("toml" if file.lower().endswith(".toml") else "csv")
    source = default_source or f"table {Path(file).name}"
    return (_parse_toml if kind == "toml" else _parse_csv)(text, file, source)


def read_derivative_table(path: Path, default_source: Optional[str] = None) -> dict[str, Derivative]:
    """:func:`parse_derivative_table` of a file (UTF-8, at most 1 MiB).

    Parameters
    ----------
    path : pathlib.Path
        A ``.csv`` or ``.toml`` table.
    default_source : str, optional
        The source of rows that name none (default: the file name).

    Returns
    -------
    dict
        Canonical name -> :class:`Derivative` (per rad).
    """
    def fail(problem):
        raise DerivativeTableError(problem)
    text = read_capped_text(path, MAX_TABLE_BYTES, "derivative table", fail, encoding="utf-8-sig")
    return parse_derivative_table(text, str(path), default_source=default_source)


def missing_required(found: Mapping[str, object]) -> list[str]:
    """The required derivatives (:data:`REQUIRED`) that ``found`` lacks, in that order."""
    return [n for n in REQUIRED if n not in found]


#: ratios that physics ties together, with the band a conventional airframe falls in (generous: a
#: per-degree value labelled per radian is 57.3 times off, far outside). Each: (name, numerator,
#: denominator, the denominator's divisor, low, high, what ties them): the ratio is
#: numerator / (denominator / divisor). Measured on the built-in airframes and Rauf et al.'s
#: Table I: Cmq/Cma 4.8..19, Clp/(CLa/12) 1.1..1.3, Cnr/Cnbeta -1.3..-2.5, Cmde/Cma 0.28..1.2.
CONSISTENCY_RATIOS = (
    ("Cmq/Cma", "Cmq", "Cma", 1.0, 1.0, 100.0, "pitch damping against stiffness: about twice the tail arm in "
                                               "chords"),
    ("Clp/(CLa/12)", "Clp", "CLa", 12.0, -5.0, -0.2, "roll damping against the lift slope (strip theory: "
                                                     "-CLa/12 for a rectangular wing)"),
    ("Cnr/Cnbeta", "Cnr", "Cnbeta", 1.0, -15.0, -0.15, "yaw damping against weathercock stiffness: the fin's arm"),
    ("Cmde/Cma", "Cmde", "Cma", 1.0, 0.03, 10.0, "elevator power against stiffness: the tail volume"),
)
#: derivatives that damp a motion: negative on any airframe
DAMPING = ("Cmq", "Clp", "Cnr")


def consistency_problems(values: Mapping[str, float]) -> list[str]:
    """What in a set of derivatives (per rad) does not fit together: a damping derivative of the
    wrong sign, or a ratio of :data:`CONSISTENCY_RATIOS` outside its band, naming the entries and,
    where a factor of 57.3 on one of them would bring the ratio into its band, that one.

    Parameters
    ----------
    values : mapping
        Derivative name -> value per rad (or 1).

    Returns
    -------
    list of str
        One line per problem (empty: consistent).
    """
    problems = [f"{n} = {values[n]:g} is a damping derivative and must be negative" for n in DAMPING
                if n in values and values[n] >= 0.0]
    deg = 180.0 / math.pi
    failures = []
    for label, top, bottom, divisor, low, high, why in CONSISTENCY_RATIOS:
        if top not in values or bottom not in values or values[bottom] == 0.0:
            continue
        ratio = values[top] / (values[bottom] / divisor)
        if low <= ratio <= high:
            continue
        suspects = [name for name in (top, bottom)
                    if any(low <= ratio * f <= high for f in ((deg, 1 / deg) if name == top else (1 / deg, deg)))]
        failures.append((label, top, bottom, low, high, why, ratio, suspects))
    # an entry in more than one failing ratio is the one to doubt
    counts: dict = {}
    for failure in failures:
        for name in failure[7]:
            counts[name] = counts.get(name, 0) + 1
    for label, top, bottom, low, high, why, ratio, suspects in failures:
        common = [n for n in suspects if counts[n] > 1]
        named = common or suspects
        hint = (f"; {' or '.join(named)} per degree labelled per radian (or the reverse)?" if named else "")
        problems.append(f"{label} = {ratio:.3g}, outside {low:g}..{high:g} ({why}): {top} {values[top]:g}, "
                        f"{bottom} {values[bottom]:g}{hint}")
    return problems
