"""The ``[aerodynamics]`` section: coefficients as sums of value x regressor terms, the auxiliary
quantities before them, named parameters and gridded tables (inline or from a JSON data file)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Optional

import numpy as np

from ..files import read_capped_text
from .expressions import Binary, ExpressionError, Number, lookups_in, names_in, parse_expression, substitute
from .model import AeroTable, AeroTerm, Geometry, Parameter, TableAxis, TermsAerodynamics
from .sections import AERO_VARIABLES, GEOMETRY_CONSTANTS, PLAUSIBLE, Section, python_name

__all__ = ["load_aerodynamics", "MAX_TABLE_DATA_BYTES"]

_FORCE_COEFFICIENTS = {"wind": ("CL", "CD", "CY"), "body": ("CX", "CY", "CZ")}
_MOMENT_COEFFICIENTS = ("Cl", "Cm", "Cn")
#: largest table data file read (bytes; FASER's is 0.2 MB)
MAX_TABLE_DATA_BYTES = 32 * 2 ** 20


def load_aerodynamics(s: Section, geometry: Geometry, base_dir: Optional[Path],
                          surfaces: tuple = (), propulsion_names: tuple = ()) -> TermsAerodynamics:
    """The ``[aerodynamics]`` section of ``kind = "terms"``.

    Parameters
    ----------
    s : Section
    geometry : Geometry
        Its b, c, S (and AR) are constants the regressors may use.
    base_dir : pathlib.Path or None
        Where table data files are read (the description's folder; None: the working directory).
    surfaces : tuple of str
        The surfaces (their positions are flight variables of the terms).
    propulsion_names : tuple of str
        The propulsion's quantities the terms may use
        (:meth:`~uavtools.describe.propulsion.PropulsionModel.aerodynamic_quantities`).
    """
    kind = s.string("kind")
    if kind != "terms":
        s.fail("kind", f"must be 'terms' (coefficients as sums of value*regressor), got {kind!r}")
    force_axes = s.string("force_axes")
    if force_axes not in _FORCE_COEFFICIENTS:
        s.fail("force_axes", f"must be one of {', '.join(_FORCE_COEFFICIENTS)}, got {force_axes!r}")
    moment_axes = s.string("moment_axes")
    if moment_axes != "body":
        s.fail("moment_axes", f"must be 'body', got {moment_axes!r}")
    reference_point = s.vector3("reference_point", "m")
    note = s.string("note", "")
    params_section = s.section("parameters", {})
    parameters = {}
    for name in list(params_section.raw):
        p = params_section.section(name)
        value = p.number("value")
        if abs(value) > PLAUSIBLE["aero_value"]:
            p.fail("value", f"{value:g} is not a plausible parameter of an aerodynamic model "
                            f"(|value| <= {PLAUSIBLE['aero_value']:g})")
        unit = p.string("unit")
        runtime = p.get("runtime", False)
        if not isinstance(runtime, bool):
            p.fail("runtime", f"must be true or false, got {runtime!r}")
        parameters[python_name(params_section, name)] = Parameter(value, unit, p.source(), runtime)
        p.finish()
    params_section.finish()
    tables = _tables(s.section("tables", {}), base_dir)
    constants = {"b": geometry.span.value, "c": geometry.chord.value, "S": geometry.area.value,
                 "AR": geometry.span.value ** 2 / geometry.area.value, "pi": math.pi}
    constants.update({k: p.value for k, p in parameters.items() if not p.runtime})
    coefficient_names = _FORCE_COEFFICIENTS[force_axes] + _MOMENT_COEFFICIENTS
    variables = AERO_VARIABLES + tuple(surfaces) + tuple(propulsion_names)
    known = set(variables) | set(GEOMETRY_CONSTANTS) | set(parameters)
    for name in parameters:
        if name in set(variables) | set(GEOMETRY_CONSTANTS) | set(tables):
            params_section.fail(name, "this name is already a flight variable, constant or table")
    a = s.section("auxiliary", {})
    auxiliary = {}
    for name in list(a.raw):
        if name in known or name in coefficient_names or name in tables:
            a.fail(name, "an auxiliary quantity needs a name that is not a flight variable, "
                         "constant, parameter, table or coefficient")
        auxiliary[python_name(a, name)] = _terms(a, name, known, tables, variables, constants)
        known.add(name)
    a.finish()
    c = s.section("coefficients")
    coefficients = {}
    for name in coefficient_names:  # in this order: a coefficient may use the ones before it
        coefficients[name] = _terms(c, name, known, tables, variables, constants)
        known.add(name)
    c.finish(coefficient_names)
    s.finish()
    return TermsAerodynamics(force_axes, moment_axes, reference_point, parameters, coefficients, note,
                             auxiliary, tables)



def _terms(c: Section, name: str, known: set, tables: dict, variables, constants: dict) -> tuple:
    terms_raw = c.get(name)
    if not isinstance(terms_raw, list) or not terms_raw:
        c.fail(name, "must be a non-empty list of terms {regressor, value, source}")
    terms = []
    for i, raw in enumerate(terms_raw):
        t = Section(raw, c.where(f"{name}[{i}]"), c.file)
        text = t.string("regressor")
        try:
            expr = parse_expression(text)
        except ExpressionError as exc:
            t.fail("regressor", str(exc))
        unknown = sorted(names_in(expr) - known)
        if unknown:
            t.fail("regressor", f"unknown name {unknown[0]!r}; allowed: flight variables and "
                   f"surfaces {', '.join(variables)}, constants {', '.join(GEOMETRY_CONSTANTS)}, the "
                   "parameters, and the auxiliary quantities and coefficients defined before this "
                   f"one ({', '.join(sorted(known - set(variables) - set(GEOMETRY_CONSTANTS))) or 'none'})")
        for lookup in lookups_in(expr):
            table = tables.get(lookup.table)
            if table is None:
                t.fail("regressor", f"{lookup.table}.{lookup.output}(): no table {lookup.table!r}; "
                                    f"tables: {', '.join(tables) or '(none)'}")
            if lookup.output not in table.outputs:
                t.fail("regressor", f"{lookup.table}.{lookup.output}(): table {lookup.table} has "
                                    f"no output {lookup.output!r}; outputs: {', '.join(table.outputs)}")
            if len(lookup.arguments) != len(table.axes):
                t.fail("regressor", f"{lookup.table}.{lookup.output}() takes {len(table.axes)} "
                                    f"arguments ({', '.join(f'{x.name} [{x.unit}]' for x in table.axes)}), "
                                    f"got {len(lookup.arguments)}")
        value = t.number("value")
        if abs(value) > PLAUSIBLE["aero_value"]:
            t.fail("value", f"{value:g} is not a plausible aerodynamic derivative "
                            f"(|value| <= {PLAUSIBLE['aero_value']:g})")
        try:      # what the generator folds (constants, non-runtime parameters) must have a value
            substitute(Binary("*", Number(value), expr), constants)
        except ExpressionError as exc:
            t.fail("regressor", f"{text[:60]!r}: {exc}")
        terms.append(AeroTerm(text, expr, value, t.source()))
        t.finish()
    return tuple(terms)


def _tables(s: Section, base_dir: Optional[Path]) -> dict[str, AeroTable]:
    tables = {}
    files: dict[Path, dict] = {}
    for name in list(s.raw):
        t = s.section(name)
        python_name(s, name)
        axes_raw = t.get("axes")
        if not isinstance(axes_raw, list) or not axes_raw:
            t.fail("axes", "must be a non-empty list of {name, unit, breakpoints, extend_to}")
        axes = []
        for i, raw in enumerate(axes_raw):
            x = Section(raw, t.where(f"axes[{i}]"), t.file)
            bp = x.numbers("breakpoints")
            if len(bp) < 2:
                x.fail("breakpoints", "needs at least 2 breakpoints")
            for k in range(1, len(bp)):
                if not bp[k] > bp[k - 1]:
                    x.fail("breakpoints", f"must be strictly increasing; entry {k} ({bp[k]}) is not "
                                          f"greater than entry {k - 1} ({bp[k - 1]})")
            ext = x.numbers("extend_to")
            if len(ext) != 2 or not (ext[0] <= bp[0] and ext[1] >= bp[-1]):
                x.fail("extend_to", f"must be [low, high] with low <= {bp[0]} and high >= {bp[-1]} "
                                    "(the range over which the table is extrapolated linearly)")
            axes.append(TableAxis(x.string("name"), x.string("unit"), tuple(bp), (ext[0], ext[1])))
            x.finish()
        outputs = t.get("outputs")
        if not (isinstance(outputs, list) and outputs and all(isinstance(o, str) and o.isidentifier()
                                                              for o in outputs)):
            t.fail("outputs", "must be a non-empty list of output names")
        if len(set(outputs)) != len(outputs):
            t.fail("outputs", "names must be unique")
        source = t.source()
        note = t.string("note", "")
        data_raw = t.get("data")
        if isinstance(data_raw, dict):
            d = Section(data_raw, t.where("data"), t.file)
            file_name, key = d.string("file"), d.string("key")
            d.finish()
            path = _table_data_path(d, base_dir or Path.cwd(), file_name)
            if path not in files:
                text = read_capped_text(path, MAX_TABLE_DATA_BYTES, "table data file",
                                    lambda problem: d.fail("file", problem))
                try:
                    files[path] = json.loads(text)
                except (ValueError, RecursionError) as exc:
                    d.fail("file", f"table data file {file_name} is not valid JSON: {exc}")
            if not isinstance(files[path], dict) or key not in files[path]:
                d.fail("key", f"no entry {key!r} in {path.name}")
            data_raw = files[path][key]
        try:
            data = np.array(data_raw, dtype=float)
        except (TypeError, ValueError):
            t.fail("data", "must be a nested list of numbers (axes first, outputs last)")
        shape = tuple(len(x.breakpoints) for x in axes) + (len(outputs),)
        if data.shape != shape:
            t.fail("data", f"has shape {data.shape}, expected {shape} "
                           f"({' x '.join(x.name for x in axes)} x outputs)")
        if not np.all(np.isfinite(data)):
            t.fail("data", "holds a value that is not a finite number")
        if data.size and np.max(np.abs(data)) > PLAUSIBLE["aero_value"]:
            t.fail("data", f"holds {float(np.max(np.abs(data))):g}, not a plausible aerodynamic value "
                           f"(|value| <= {PLAUSIBLE['aero_value']:g})")
        data.setflags(write=False)
        tables[name] = AeroTable(name, tuple(axes), tuple(outputs), data, source, note)
        t.finish()
    s.finish()
    return tables


def _table_data_path(d: Section, base_dir: Path, file_name: str) -> Path:
    """The table data file ``file_name``: a file inside the description's folder, named relative
    to it (no absolute path, no '..', no link that leads out of the folder)."""
    relative = Path(file_name)
    if not file_name or relative.is_absolute() or ".." in relative.parts or "\\" in file_name:
        d.fail("file", f"{file_name!r}: must be the name of a file in the description's folder (or a "
                       "sub-folder), relative to it; absolute paths and '..' are not allowed")
    folder = base_dir.resolve()
    path = (folder / relative)
    if not path.resolve().is_relative_to(folder):
        d.fail("file", f"{file_name!r}: leads out of the description's folder {folder} (a link?); "
                       "table data must be inside it")
    return path
