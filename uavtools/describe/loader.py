"""Read and validate aircraft description files (TOML) into :class:`AircraftDescription` objects.

Every problem stops loading with one :class:`DescriptionError` that names the file, the field and
what is allowed. A description may define named variants (``[variants.NAME]``) whose dotted keys
replace parts of the base description; variant ``NAME`` of aircraft ``A`` is called ``A_NAME``.
"""

from __future__ import annotations

import copy
import json
import math
import tomllib
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Optional, Union

import numpy as np

from ..errors import InputError
from ..files import read_capped_text
from ..state import TRIM_FLIGHT_FIELDS
from ..state_sets import STATE_SETS
from .controls import ROLES, ControlRegistry, InputSpec
from .expressions import Binary, ExpressionError, Number, lookups_in, names_in, parse_expression, substitute
from .model import (
    Actuator,
    AeroTable,
    AeroTerm,
    AircraftDescription,
    Analysis,
    CoefficientTermsPropulsion,
    ElectricPropulsion,
    Fuel,
    Geometry,
    GroundContact,
    InitialCondition,
    Location,
    MassProperties,
    Motor,
    NoPropulsion,
    Parameter,
    Polynomial,
    Propeller,
    PropulsionInput,
    PropulsionQuantity,
    Scalar,
    Sensor,
    Sensors,
    Table1D,
    Table2D,
    TableAxis,
    TableEngine,
    TableEnginePropulsion,
    TermsAerodynamics,
    ThrottleLimits,
    propeller_of,
)

__all__ = ["DescriptionError", "load_description", "builtin_names", "load_builtin",
           "builtin_descriptions", "AERO_VARIABLES", "PROPULSION_KINDS", "MAX_DESCRIPTION_BYTES",
           "MAX_TABLE_DATA_BYTES", "PLAUSIBLE"]

#: Flight variables a regressor may use (angles rad, rates non-dimensional: phat = p b/(2V),
#: qhat = q c/(2V), rhat = r b/(2V), alphadot_hat = alphadot c/(2V); airspeed m/s,
#: advance_ratio = the propeller's J as JSBSim computes it); the aircraft's surfaces (their
#: positions, rad) come on top.
AERO_VARIABLES = ("alpha", "beta", "phat", "qhat", "rhat", "alphadot_hat", "airspeed", "advance_ratio")
#: name of the saturation-only actuator that feeds the propulsion
THROTTLE = "throttle"
#: Constants every regressor may use: b, c, S (SI), AR = b^2/S, pi.
GEOMETRY_CONSTANTS = ("b", "c", "S", "AR", "pi")

_FORCE_COEFFICIENTS = {"wind": ("CL", "CD", "CY"), "body": ("CX", "CY", "CZ")}
_MOMENT_COEFFICIENTS = ("Cl", "Cm", "Cn")
_SENSOR_CHANNELS = ("p", "q", "r", "ax", "ay", "az", "ias", "h", "alpha", "beta", "hx", "hy", "hz",
                    "Pd", "Ps")
_IC_FIELDS = {"u": "m/s", "v": "m/s", "w": "m/s", "altitude": "m", "phi": "rad", "theta": "rad",
              "psi": "rad", "latitude": "rad", "longitude": "rad", "elevator": "rad"}
_DATA_PACKAGE = "uavtools.describe.data"
#: largest description file read (bytes; the built-in ones are below 30 kB)
MAX_DESCRIPTION_BYTES = 4 * 2 ** 20
#: largest table data file read (bytes; FASER's is 0.2 MB)
MAX_TABLE_DATA_BYTES = 32 * 2 ** 20
#: physically plausible ranges (SI) of the quantities checked at load: a description outside them
#: is a typing error (a unit slip, a missing exponent), not an aircraft
PLAUSIBLE = {
    "mass": (1e-3, 1e6),                       # kg: a 1 g micro air vehicle .. a wide-body airliner
    "span": (0.01, 100.0), "chord": (0.001, 50.0), "area": (1e-5, 2000.0),   # m, m, m^2
    "area_ratio": (0.2, 5.0),                  # S / (b c): mean chord against reference chord
    "radius_of_gyration": (0.01, 2.0),         # sqrt(I/m) in spans
    "offset_from_cg": 5.0,                     # spans: reference point, propeller, ground contacts
    "location": 1e4,                           # m: any location coordinate
    "aero_value": 1e6,                         # |value| of an aerodynamic term or table entry
    "altitude": (0.0, 30000.0),                # m: initial height
    "speed": 340.0,                            # m/s: |u|, |v|, |w| of the initial condition
    "power": 1e8, "omega": 1e5, "torque": 1e6,  # W, rad/s, N m: motor limits
    "propeller_radius": (0.005, 10.0),         # m
    "servo_bandwidth": 1e3, "servo_rate": 1e3,  # Hz, rad/s
    "surface_travel": math.pi,                 # rad: |position limit|
    "sample_time": (1e-5, 10.0),               # s
}
#: characters a description string may hold: no control characters but tab and newline (XML 1.0
#: has no other; they also break the comments the generator writes)
_FORBIDDEN_CHARACTERS = {chr(c) for c in range(32) if chr(c) not in "\t\n"} | {"\x7f", "\ufffe", "\uffff"}


class DescriptionError(InputError):
    """A description file is not valid. The message names the file, the field and what is allowed."""

    def __init__(self, file: str, field: str, problem: str):
        self.file, self.field, self.problem = file, field, problem
        super().__init__(f"{file}: {field}: {problem}")


class _Section:
    """One table of the file; remembers which keys were read so that unknown ones can be named."""

    def __init__(self, raw: Any, path: str, file: str):
        self.file, self.path = file, path
        if not isinstance(raw, dict):
            self.fail("", f"must be a table, got {_kind(raw)}")
        self.raw, self.used = raw, set()

    def fail(self, key: str, problem: str):
        raise DescriptionError(self.file, self.where(key), problem)

    def where(self, key: str) -> str:
        return ".".join(p for p in (self.path, key) if p)

    def has(self, key: str) -> bool:
        return key in self.raw

    def get(self, key: str, default: Any = ...) -> Any:
        if key not in self.raw:
            if default is ...:
                self.fail(key, "missing value")
            return default
        self.used.add(key)
        return self.raw[key]

    def section(self, key: str, default: Any = ...) -> "_Section":
        return _Section(self.get(key, default), self.where(key), self.file)

    def string(self, key: str, default: Any = ...) -> str:
        value = self.get(key, default)
        if not isinstance(value, str):
            self.fail(key, f"must be a string, got {_kind(value)}")
        bad = next((ch for ch in value if ch in _FORBIDDEN_CHARACTERS), None)
        if bad is not None:
            self.fail(key, f"holds the control character {bad!r} at position {value.index(bad)}; "
                           "a description string may hold printable text, tabs and newlines only")
        return value

    def number(self, key: str, *, minimum: Optional[float] = None, positive: bool = False,
               default: Any = ...) -> float:
        value = self.get(key, default)
        return _number(value, self, key, minimum=minimum, positive=positive)

    def quantity(self, key: str, unit: str, *, minimum: Optional[float] = None,
                 positive: bool = False) -> Scalar:
        """A ``{value, unit, source}`` table with the given SI unit."""
        q = self.section(key)
        value = q.number("value", minimum=minimum, positive=positive)
        q.expect_unit(unit)
        source = q.source()
        q.finish()
        return Scalar(value, unit, source)

    def expect_unit(self, unit: str):
        given = self.string("unit")
        if given != unit:
            self.fail("unit", f"must be {unit!r} (SI, angles in rad), got {given!r}")

    def source(self) -> str:
        source = self.string("source")
        if not source.strip() or "\n" in source:
            self.fail("source", "must be a one-line note naming where the number comes from")
        return source

    def vector3(self, key: str, unit: str) -> Location:
        """A location ``{value = [x, y, z], unit, frame, source}``, returned in body axes."""
        q = self.section(key)
        value = q.get("value")
        if not (isinstance(value, list) and len(value) == 3):
            q.fail("value", f"must be a list of 3 numbers [x, y, z], got {value!r}")
        xyz = [_number(v, q, f"value[{i}]") for i, v in enumerate(value)]
        for i, v in enumerate(xyz):
            if abs(v) > PLAUSIBLE["location"]:
                q.fail(f"value[{i}]", f"{v:g} m is not a location on an aircraft "
                                      f"(|x|, |y|, |z| <= {PLAUSIBLE['location']:g} m)")
        q.expect_unit(unit)
        frame = q.string("frame")
        if frame == "body":
            body = tuple(xyz)
        elif frame == "structural":
            body = (-xyz[0], xyz[1], -xyz[2])
        else:
            q.fail("frame", f"must be 'body' (x fwd, y right, z down) or 'structural' "
                            f"(JSBSim: x aft, y right, z up), got {frame!r}")
        source = q.source()
        q.finish()
        return Location(body, source)

    def curve(self, key: str, unit: str, x_name: str) -> Union[Polynomial, Table1D]:
        """``{polynomial = [...]}`` (highest power first) or ``{table = {<x_name> = [...], value = [...]}}``."""
        q = self.section(key)
        q.expect_unit(unit)
        source = q.source()
        if q.has("polynomial") == q.has("table"):
            q.fail("", "give exactly one of 'polynomial' (coefficients, highest power first) "
                       f"or 'table' ({{{x_name} = [...], value = [...]}})")
        if q.has("polynomial"):
            coefficients = q.numbers("polynomial")
            q.finish()
            return Polynomial(tuple(coefficients), unit, source)
        t = q.section("table")
        x = t.numbers(x_name)
        y = t.numbers("value")
        t.finish()
        q.finish()
        if len(x) < 2:
            t.fail(x_name, "needs at least 2 breakpoints")
        if len(x) != len(y):
            t.fail("value", f"has {len(y)} entries but {x_name} has {len(x)} breakpoints; "
                            "the table must have one value per breakpoint")
        for i in range(1, len(x)):
            if not x[i] > x[i - 1]:
                t.fail(x_name, f"breakpoints must be strictly increasing; entry {i} ({x[i]}) "
                               f"is not greater than entry {i - 1} ({x[i - 1]})")
        return Table1D(tuple(x), tuple(y), unit, source)

    def numbers(self, key: str) -> list[float]:
        value = self.get(key)
        if not isinstance(value, list) or not value:
            self.fail(key, f"must be a non-empty list of numbers, got {_kind(value)}")
        return [_number(v, self, f"{key}[{i}]") for i, v in enumerate(value)]

    def finish(self, allowed: Optional[Iterable[str]] = None):
        """Fail on keys that were not read (unknown fields)."""
        unknown = sorted(set(self.raw) - self.used)
        if unknown:
            names = sorted(allowed) if allowed is not None else sorted(self.used)
            self.fail(unknown[0], f"unknown field; allowed here: {', '.join(names)}")


def _kind(value: Any) -> str:
    return type(value).__name__ if not isinstance(value, dict) else "table"


def _number(value: Any, section: _Section, key: str, *, minimum: Optional[float] = None,
            positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        section.fail(key, f"must be a number, got {_kind(value)} {value!r}")
    value = float(value)
    if not math.isfinite(value):
        section.fail(key, f"must be a finite number, got {value}")
    if positive and not value > 0:
        section.fail(key, f"must be positive (> 0), got {value}")
    if minimum is not None and value < minimum:
        section.fail(key, f"must be >= {minimum}, got {value}")
    return value


def _within(section: _Section, key: str, value: float, low: float, high: float, unit: str,
            what: str) -> None:
    """Fail unless ``low <= value <= high`` (a plausibility bound of :data:`PLAUSIBLE`)."""
    if not low <= value <= high:
        section.fail(key, f"{value:g} {unit} is not a plausible {what}; allowed {low:g}..{high:g} {unit}")


# --------------------------------------------------------------------------------------------------
# sections

def _mass_properties(s: _Section, geometry: Geometry) -> MassProperties:
    m = MassProperties(
        mass=s.quantity("mass", "kg", positive=True),
        cg=s.vector3("cg", "m"),
        Ixx=s.quantity("Ixx", "kg*m^2", positive=True),
        Iyy=s.quantity("Iyy", "kg*m^2", positive=True),
        Izz=s.quantity("Izz", "kg*m^2", positive=True),
        Ixz=s.quantity("Ixz", "kg*m^2"),
        fuel=_fuel(s.section("fuel")) if s.has("fuel") else None,
    )
    s.finish()
    _within(s, "mass", m.mass.value, *PLAUSIBLE["mass"], "kg", "aircraft mass")
    if m.fuel is not None:
        full = m.mass.value + m.fuel.capacity.value
        _within(s, "fuel.capacity", full, *PLAUSIBLE["mass"], "kg", "mass with full fuel")
        if m.fuel.cg_full.body_m[1] != m.cg.body_m[1]:
            s.fail("fuel.cg_full", "the fuel may move the CG in the plane of symmetry only: its y must "
                                   f"equal cg's ({m.cg.body_m[1]:g} m)")
        _check_inertia(s, "fuel", full, m.fuel.Ixx_full.value, m.fuel.Iyy_full.value,
                       m.fuel.Izz_full.value, m.fuel.Ixz_full.value, geometry, "_full")
    _check_inertia(s, "", m.mass.value, m.Ixx.value, m.Iyy.value, m.Izz.value, m.Ixz.value, geometry)
    return m


def _fuel(s: _Section) -> Fuel:
    """``[mass_properties.fuel]``: capacity, load-time fuel, the full aircraft's CG and inertia."""
    fuel = Fuel(capacity=s.quantity("capacity", "kg", positive=True),
                initial=s.quantity("initial", "kg", minimum=0.0),
                cg_full=s.vector3("cg_full", "m"),
                Ixx_full=s.quantity("Ixx_full", "kg*m^2", positive=True),
                Iyy_full=s.quantity("Iyy_full", "kg*m^2", positive=True),
                Izz_full=s.quantity("Izz_full", "kg*m^2", positive=True),
                Ixz_full=s.quantity("Ixz_full", "kg*m^2"))
    s.finish()
    if fuel.initial.value > fuel.capacity.value:
        s.fail("initial", f"{fuel.initial.value:g} kg exceeds the capacity ({fuel.capacity.value:g} kg)")
    return fuel


def _check_inertia(s: _Section, prefix: str, mass: float, ixx: float, iyy: float, izz: float,
                   ixz: float, geometry: Geometry, suffix: str = "") -> None:
    """A physical, plausible inertia tensor for ``mass`` (fields named ``prefix.Ixx<suffix>``)."""
    def key(name):
        return f"{prefix}.{name}{suffix}" if prefix else name
    if not (ixx + iyy >= izz and iyy + izz >= ixx and izz + ixx >= iyy):
        s.fail(key("Izz"), "the principal moments violate the triangle inequality "
                           "(Ixx + Iyy >= Izz etc.): no physical body has them")
    if ixx * izz <= ixz ** 2:
        s.fail(key("Ixz"), f"|Ixz| must be below sqrt(Ixx*Izz) = {math.sqrt(ixx * izz):.6g} "
                           "for a positive-definite inertia tensor")
    span = geometry.span.value
    low, high = PLAUSIBLE["radius_of_gyration"]
    for name, inertia in (("Ixx", ixx), ("Iyy", iyy), ("Izz", izz)):
        radius = math.sqrt(inertia / mass)
        if not low * span <= radius <= high * span:
            s.fail(key(name), f"{inertia:g} kg*m^2 gives a radius of gyration sqrt({name}/mass) = "
                              f"{radius:.4g} m, not plausible for a span of {span:g} m (allowed "
                              f"{low:g}..{high:g} spans: {name} within {mass * (low * span) ** 2:.4g}.."
                              f"{mass * (high * span) ** 2:.4g} kg*m^2)")


def _geometry(s: _Section) -> Geometry:
    g = Geometry(chord=s.quantity("chord", "m", positive=True),
                 span=s.quantity("span", "m", positive=True),
                 area=s.quantity("area", "m^2", positive=True))
    s.finish()
    _within(s, "span", g.span.value, *PLAUSIBLE["span"], "m", "wing span")
    _within(s, "chord", g.chord.value, *PLAUSIBLE["chord"], "m", "reference chord")
    _within(s, "area", g.area.value, *PLAUSIBLE["area"], "m^2", "wing area")
    ratio = g.area.value / (g.span.value * g.chord.value)
    low, high = PLAUSIBLE["area_ratio"]
    if not low <= ratio <= high:
        s.fail("area", f"area / (span * chord) = {ratio:.4g}: the mean chord S/b = "
                       f"{g.area.value / g.span.value:.4g} m is not within {low:g}..{high:g} times the "
                       f"reference chord {g.chord.value:g} m; check the units of span, chord and area")
    return g


def _aerodynamics(s: _Section, geometry: Geometry, base_dir: Optional[Path],
                  surfaces: tuple = (), propulsion_names: tuple = ()) -> TermsAerodynamics:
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
        parameters[_name(params_section, name)] = Parameter(value, unit, p.source(), runtime)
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
        auxiliary[_name(a, name)] = _terms(a, name, known, tables, variables, constants)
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


def _name(s: _Section, name: str) -> str:
    if not name.isidentifier():
        s.fail(name, "must be a name of letters, digits and '_' not starting with a digit")
    return name


def _terms(c: _Section, name: str, known: set, tables: dict, variables, constants: dict) -> tuple:
    terms_raw = c.get(name)
    if not isinstance(terms_raw, list) or not terms_raw:
        c.fail(name, "must be a non-empty list of terms {regressor, value, source}")
    terms = []
    for i, raw in enumerate(terms_raw):
        t = _Section(raw, c.where(f"{name}[{i}]"), c.file)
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


def _tables(s: _Section, base_dir: Optional[Path]) -> dict[str, AeroTable]:
    tables = {}
    files: dict[Path, dict] = {}
    for name in list(s.raw):
        t = s.section(name)
        _name(s, name)
        axes_raw = t.get("axes")
        if not isinstance(axes_raw, list) or not axes_raw:
            t.fail("axes", "must be a non-empty list of {name, unit, breakpoints, extend_to}")
        axes = []
        for i, raw in enumerate(axes_raw):
            x = _Section(raw, t.where(f"axes[{i}]"), t.file)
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
            d = _Section(data_raw, t.where("data"), t.file)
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


def _table_data_path(d: _Section, base_dir: Path, file_name: str) -> Path:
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


def _propulsion(s: _Section):
    """The ``[propulsion]`` section: a tagged union on ``kind`` (see :data:`PROPULSION_KINDS`)."""
    kind = s.string("kind")
    if kind not in PROPULSION_KINDS:
        s.fail("kind", f"must be one of {', '.join(PROPULSION_KINDS)}, got {kind!r}")
    return PROPULSION_KINDS[kind](s)


def _no_propulsion(s: _Section) -> NoPropulsion:
    note = s.string("note", "")
    s.finish(["kind", "note"])
    return NoPropulsion(note)


def _electric_propeller(s: _Section) -> ElectricPropulsion:
    note = s.string("note", "")
    m = s.section("motor")
    motor = Motor(
        name=_identifier(m, "name"),
        power=m.curve("power", "W", "throttle"),
        power_min=m.quantity("power_min", "W", minimum=0.0),
        power_max=m.quantity("power_max", "W", positive=True),
        omega_min=m.quantity("omega_min", "rad/s", positive=True),
        omega_max=m.quantity("omega_max", "rad/s", positive=True),
        torque_max=m.quantity("torque_max", "N*m", positive=True),
    )
    m.finish()
    _within(m, "power_max", motor.power_max.value, 0.0, PLAUSIBLE["power"], "W", "motor power")
    _within(m, "omega_max", motor.omega_max.value, 0.0, PLAUSIBLE["omega"], "rad/s", "motor speed")
    _within(m, "torque_max", motor.torque_max.value, 0.0, PLAUSIBLE["torque"], "N*m", "motor torque")
    if motor.power_max.value <= motor.power_min.value:
        m.fail("power_max", f"must exceed power_min ({motor.power_min.value} W)")
    if motor.omega_max.value <= motor.omega_min.value:
        m.fail("omega_max", f"must exceed omega_min ({motor.omega_min.value} rad/s)")
    propeller = _propeller(s.section("propeller"))
    s.finish()
    return ElectricPropulsion(motor, propeller, note)


def _propeller(p: _Section) -> Propeller:
    """``[propulsion.propeller]``: a fixed-pitch propeller with CT(J), CP(J)."""
    j_range = p.section("advance_ratio_range")
    j_values = j_range.numbers("value")
    j_range.expect_unit("1")
    j_range.source()
    j_range.finish()
    if len(j_values) != 2 or not j_values[0] < j_values[1]:
        j_range.fail("value", f"must be [J_min, J_max] with J_min < J_max, got {j_values}")
    sign_section = p.section("reaction_torque_sign")
    sign = sign_section.number("value")
    sign_section.expect_unit("1")
    sign_section.source()
    sign_section.finish()
    if sign not in (1.0, -1.0):
        sign_section.fail("value", f"must be +1 or -1, got {sign}")
    propeller = Propeller(
        name=_identifier(p, "name"),
        radius=p.quantity("radius", "m", positive=True),
        inertia=p.quantity("inertia", "kg*m^2", positive=True),
        thrust_coefficient=p.curve("thrust_coefficient", "1", "J"),
        power_coefficient=p.curve("power_coefficient", "1", "J"),
        advance_ratio_range=(j_values[0], j_values[1]),
        location=p.vector3("location", "m"),
        reaction_torque_sign=int(sign),
    )
    p.finish()
    _within(p, "radius", propeller.radius.value, *PLAUSIBLE["propeller_radius"], "m", "propeller radius")
    for key, curve in (("thrust_coefficient", propeller.thrust_coefficient),
                       ("power_coefficient", propeller.power_coefficient)):
        if isinstance(curve, Table1D) and not (curve.breakpoints[0] <= j_values[0]
                                               and j_values[1] <= curve.breakpoints[-1]):
            p.fail("advance_ratio_range", f"[{j_values[0]:g}, {j_values[1]:g}] reaches beyond the "
                   f"{key} table ({curve.breakpoints[0]:g}..{curve.breakpoints[-1]:g})")
    return propeller


def _table2d(s: _Section, key: str, unit: str, rows: tuple, columns: tuple) -> Table2D:
    """``{value = [[...], ...], unit, source}``: one row per speed, one column per manifold
    pressure."""
    q = s.section(key)
    raw = q.get("value")
    if not isinstance(raw, list) or len(raw) != len(rows):
        q.fail("value", f"must be a list of {len(rows)} rows (one per speed_rpm breakpoint), got "
                        f"{len(raw) if isinstance(raw, list) else _kind(raw)}")
    values = []
    for i, row in enumerate(raw):
        if not isinstance(row, list) or len(row) != len(columns):
            q.fail(f"value[{i}]", f"must be a row of {len(columns)} numbers (one per "
                                  "manifold_pressure_kPa breakpoint)")
        values.append(tuple(_number(v, q, f"value[{i}][{j}]", minimum=0.0) for j, v in enumerate(row)))
    q.expect_unit(unit)
    source = q.source()
    q.finish()
    return Table2D("speed", "rpm", rows, "manifold_pressure", "kPa", columns, tuple(values), unit, source)


def _axis(s: _Section, key: str) -> tuple:
    values = s.numbers(key)
    if len(values) < 2 or any(not b > a for a, b in zip(values, values[1:])):
        s.fail(key, f"must be at least 2 strictly increasing breakpoints, got {values}")
    if values[0] < 0.0:
        s.fail(key, f"must be >= 0, got {values[0]}")
    return tuple(values)


def _quantity(q: _Section, name: str, known: set, allowed: str, where: str,
              unit: Optional[str] = None) -> PropulsionQuantity:
    """A propulsion quantity ``{expression, unit, source}``: the expression parsed, every name in it
    one of ``known`` (``allowed`` says which they may be), no table look-ups (not available
    ``where``), and the unit ``unit`` (any, where None)."""
    text = q.string("expression")
    try:
        expr = parse_expression(text)
    except ExpressionError as exc:
        q.fail("expression", str(exc))
    unknown = sorted(names_in(expr) - known)
    if unknown:
        q.fail("expression", f"unknown name {unknown[0]!r}; allowed: {allowed}")
    if lookups_in(expr):
        q.fail("expression", f"table look-ups are not available {where}")
    if unit is None:
        unit = q.string("unit")
    else:
        q.expect_unit(unit)
    quantity = PropulsionQuantity(name, text, expr, unit, q.source())
    q.finish()
    return quantity


def _named_parameters(p_section: _Section, reserved: Iterable[str] = (), why: str = "") -> dict:
    """``{NAME = {value, unit, source}}``: named constants of a propulsion model (none of the
    ``reserved`` names, for the reason ``why``)."""
    parameters = {}
    for name in list(p_section.raw):
        if name in reserved:
            p_section.fail(name, why)
        p = p_section.section(name)
        parameters[_name(p_section, name)] = Parameter(p.number("value"), p.string("unit"), p.source())
        p.finish()
    p_section.finish()
    return parameters


def _table_engine_propeller(s: _Section) -> TableEnginePropulsion:
    """``kind = "table_engine_propeller"``: AeroSim's piston engine (power and fuel-flow tables of
    speed and manifold pressure) and a fixed-pitch propeller."""
    note = s.string("note", "")
    e = s.section("engine")
    name = _identifier(e, "name")
    rows = _axis(e, "speed_rpm")
    columns = _axis(e, "manifold_pressure_kPa")
    parameters = _named_parameters(
        e.section("parameters", {}), ("throttle", "p", "T", "pi"),
        "this name is the throttle, the static pressure, the temperature or pi of the engine's "
        "expressions; a parameter needs another")

    def expression(key: str, unit: str, names: set):
        known = names | set(parameters) | {"pi"}
        return _quantity(e.section(key), key, known, ", ".join(sorted(known)), "here", unit)
    manifold = expression("manifold_pressure", "kPa", {"throttle", "p", "T"})
    correction = expression("correction", "1", {"p", "T"})
    engine = TableEngine(name=name,
                         power=_table2d(e, "power", "W", rows, columns),
                         fuel_flow=_table2d(e, "fuel_flow", "g/h", rows, columns),
                         manifold_pressure=manifold, correction=correction, parameters=parameters,
                         inertia=e.quantity("inertia", "kg*m^2", minimum=0.0))
    e.finish()
    _within(e, "power", engine.power.maximum, 0.0, PLAUSIBLE["power"], "W", "engine power")
    if not engine.power.maximum > 0.0:
        e.fail("power", "the table holds no power (all entries 0)")
    _within(e, "speed_rpm", rows[-1] * math.pi / 30.0, 0.0, PLAUSIBLE["omega"], "rad/s", "engine speed")
    propeller = _propeller(s.section("propeller"))
    s.finish()
    return TableEnginePropulsion(engine, propeller, note)


def _coefficient_terms(s: _Section) -> CoefficientTermsPropulsion:
    """``kind = "coefficient_terms"``: propulsion through aerodynamic-coefficient terms (FDC)."""
    note = s.string("note", "")
    inputs = {}
    i_section = s.section("inputs")
    for name in list(i_section.raw):
        _name(i_section, name)
        c = i_section.section(name)
        command = PropulsionInput(name, c.string("unit"), c.number("minimum"), c.number("maximum"),
                                  c.source())
        c.finish()
        if not command.minimum < command.maximum:
            c.fail("maximum", f"must exceed minimum ({command.minimum})")
        inputs[name] = command
    i_section.finish()
    if not inputs:
        s.fail("inputs", "needs at least one propulsion command, e.g. n = { unit = \"rpm\", ... }")
    parameters = _named_parameters(s.section("parameters", {}))
    known = set(AERO_VARIABLES) | set(GEOMETRY_CONSTANTS) | {"rho"} | set(inputs) | set(parameters)
    quantities = {}
    q_section = s.section("quantities")
    for name in list(q_section.raw):
        if name in known:
            q_section.fail(name, "a propulsion quantity needs a name that is not a flight variable, "
                                 "constant, propulsion command or parameter")
        quantities[name] = _quantity(
            q_section.section(_name(q_section, name)), name, known,
            f"flight variables {', '.join(AERO_VARIABLES)}, rho (air density, kg/m^3), constants "
            f"{', '.join(GEOMETRY_CONSTANTS)}, the propulsion commands {', '.join(inputs)}, the "
            "parameters and the quantities before this one", "in propulsion quantities")
        known.add(name)
    q_section.finish()
    if not quantities:
        s.fail("quantities", "needs at least one quantity the aerodynamic terms use (e.g. dpt)")
    s.finish()
    return CoefficientTermsPropulsion(inputs, quantities, parameters, note)


#: propulsion kind -> loader of its section (each kind is its own dataclass in ``model``)
PROPULSION_KINDS = {"electric_propeller": _electric_propeller, "none": _no_propulsion,
                    "coefficient_terms": _coefficient_terms,
                    "table_engine_propeller": _table_engine_propeller}
#: the propulsion kinds that are commanded through a throttle actuator (``actuators.throttle``)
THROTTLE_KINDS = ("electric_propeller", "table_engine_propeller")


def _analysis(s: _Section) -> Analysis:
    """The ``[analysis]`` section: the state set and the aircraft's own trim defaults."""
    state_set = s.string("state_set", "umn")
    if state_set not in STATE_SETS:
        s.fail("state_set", f"must be one of {', '.join(STATE_SETS)}, got {state_set!r}")
    d = s.section("trim_defaults", {})
    defaults = {}
    for name in list(d.raw):
        if name not in TRIM_FLIGHT_FIELDS:
            d.fail(name, f"not a trim flight field; fields: {', '.join(TRIM_FLIGHT_FIELDS)}")
        value = d.get(name)
        defaults[name] = None if value == "free" else _number(value, d, name)
    d.finish()
    note = s.string("note", "")
    s.finish()
    return Analysis(state_set, defaults, note)


def _identifier(s: _Section, key: str) -> str:
    value = s.string(key)
    if not value.replace("_", "").replace("-", "").isalnum():
        s.fail(key, f"must be letters, digits, '_' or '-' (it becomes a file name), got {value!r}")
    return value


def _actuators(s: _Section) -> tuple[dict[str, Actuator], Optional[ThrottleLimits]]:
    """Surface servos (any names) and the optional throttle saturation."""
    s.string("source_note", "")
    actuators = {}
    for name in [k for k in s.raw if k not in (THROTTLE, "source_note")]:
        _name(s, name)
        a = s.section(name)
        dynamics = a.get("bandwidth", "none"), a.get("rate_limit", "none")
        if (dynamics[0] == "none") != (dynamics[1] == "none"):
            a.fail("bandwidth", "give both bandwidth and rate_limit (a servo), or neither / 'none' "
                                "(no servo dynamics: the surface follows its command)")
        servo = dynamics[0] != "none"
        actuator = Actuator(name, a.number("bandwidth", positive=True) if servo else math.inf,
                            a.number("rate_limit", positive=True) if servo else math.inf,
                            a.number("position_min"), a.number("position_max"), a.source())
        a.finish()
        if servo:
            _within(a, "bandwidth", actuator.bandwidth_hz, 0.0, PLAUSIBLE["servo_bandwidth"], "Hz",
                    "servo bandwidth")
            _within(a, "rate_limit", actuator.rate_limit_rad_s, 0.0, PLAUSIBLE["servo_rate"], "rad/s",
                    "servo rate limit")
        for key, value in (("position_min", actuator.position_min_rad),
                           ("position_max", actuator.position_max_rad)):
            _within(a, key, value, -PLAUSIBLE["surface_travel"], PLAUSIBLE["surface_travel"], "rad",
                    "surface deflection")
        if not (actuator.position_min_rad <= 0.0 <= actuator.position_max_rad
                and actuator.position_min_rad < actuator.position_max_rad):
            a.fail("position_max", "position limits must satisfy position_min <= 0 <= position_max, "
                                   f"min < max (rad), got [{actuator.position_min_rad}, "
                                   f"{actuator.position_max_rad}]")
        actuators[name] = actuator
    throttle = None
    if s.has(THROTTLE):
        t = s.section(THROTTLE)
        throttle = ThrottleLimits(t.number("position_min"), t.number("position_max"), t.source())
        t.finish()
        if not 0.0 <= throttle.position_min < throttle.position_max <= 1.0:
            t.fail("position_max", "throttle limits must satisfy 0 <= position_min < position_max <= 1")
    s.finish()
    return actuators, throttle


def _inputs(s: _Section, actuators: dict, direct: dict) -> ControlRegistry:
    """The ``[inputs]`` registry: each input drives actuators with gains (see
    :mod:`uavtools.describe.controls`); unit and range follow from the actuators it drives.

    ``direct`` are the propulsion commands (the throttle, the Beaver's ``n`` and ``pz``): name ->
    (minimum, maximum, unit); an input drives one of them alone."""
    s.string("note", "")
    specs = []
    roles: dict[str, str] = {}
    for name in [k for k in s.raw if k != "note"]:
        _name(s, name)
        i = s.section(name)
        drives_section = i.section("drives")
        drives = {}
        for target in list(drives_section.raw):
            if target not in direct and target not in actuators:
                drives_section.fail(target, f"no such actuator or propulsion command; actuators: "
                                            f"{', '.join(list(actuators) + list(direct)) or '(none)'}")
            gain = drives_section.number(target)
            if gain == 0.0:
                drives_section.fail(target, "a gain must not be 0")
            drives[target] = gain
        drives_section.finish()
        if not drives:
            i.fail("drives", "must name at least one actuator with its gain, e.g. { elevator = 1.0 }")
        if any(t in direct for t in drives) and len(drives) > 1:
            i.fail("drives", "a propulsion command (throttle, ...) is driven alone by its input, not "
                             "together with surfaces or another command")
        role = i.get("role", None)
        if role is not None:
            if role not in ROLES:
                i.fail("role", f"must be one of {', '.join(ROLES)}, got {role!r}")
            if role in roles:
                i.fail("role", f"role {role!r} is already the role of input {roles[role]!r}")
            roles[role] = name
        sense = i.number("pilot_sense", default=1.0)
        if sense not in (1.0, -1.0):
            i.fail("pilot_sense", f"must be +1 or -1, got {sense}")
        low, high = _input_range(i, drives, actuators, direct)
        trim = i.get("trim", "free")
        if trim == "free":
            trim = None
        else:
            trim = _number(trim, i, "trim")
            if not low <= trim <= high:
                i.fail("trim", f"must be 'free' or a value within {low:g}..{high:g}, got {trim}")
        linear = i.get("linear_model", True)
        if not isinstance(linear, bool):
            i.fail("linear_model", f"must be true or false, got {linear!r}")
        target = next(iter(drives))
        unit = direct[target][2] if target in direct else "rad"
        specs.append(InputSpec(name, unit, low, high, drives, role, sense, trim, linear, i.source()))
        i.finish()
    s.finish()
    registry = ControlRegistry(specs, tuple(actuators))
    for surface in actuators:
        if registry.own_input(surface) is None:
            s.fail("", f"surface {surface!r} needs an input that drives it alone with gain 1 (its "
                       "position command), e.g. " + surface + " = { drives = { " + surface + " = 1.0 }, ... }")
        pilots = [spec.name for spec in specs if spec.role and surface in spec.drives]
        if len(pilots) > 1:
            s.fail(pilots[1], f"surface {surface!r} is driven by two inputs with a role "
                              f"({', '.join(pilots)}); at most one may carry the pilot command")
    for command in direct:
        if not any(command in spec.drives for spec in specs):
            s.fail("", f"the propulsion command {command!r} needs an input, e.g. {command} = "
                       f"{{ drives = {{ {command} = 1.0 }} }}")
    return registry


def _input_range(i: _Section, drives: dict, actuators: dict, direct: dict) -> tuple[float, float]:
    """The range of an input in which every actuator it drives stays within its limits."""
    low, high = -math.inf, math.inf
    for target, gain in drives.items():
        if target in direct:
            a_min, a_max = direct[target][0], direct[target][1]
        else:
            a_min, a_max = actuators[target].position_min_rad, actuators[target].position_max_rad
        lo, hi = sorted((a_min / gain, a_max / gain))
        low, high = max(low, lo), min(high, hi)
    if not low < high:
        i.fail("drives", f"no input value keeps every actuator within its limits ({low:g}..{high:g})")
    return low, high


def _sensors(s: _Section) -> Sensors:
    noise_on = s.quantity("noise_on", "1")
    sample_time = s.quantity("sample_time", "s", positive=True)
    _within(s, "sample_time", sample_time.value, *PLAUSIBLE["sample_time"], "s", "sensor sample time")
    note = s.string("note", "")
    channels = {}
    for name in _SENSOR_CHANNELS:
        if not s.has(name):
            continue
        c = s.section(name)
        seed = c.number("seed", minimum=0)
        if seed != int(seed):
            c.fail("seed", f"must be a whole number, got {seed}")
        channels[name] = Sensor(name, c.number("noise_psd", minimum=0.0), c.number("bias"),
                                c.number("scale_factor"), int(seed), c.string("unit"), c.source())
        c.finish()
    s.finish(list(_SENSOR_CHANNELS) + ["noise_on", "sample_time", "note"])
    return Sensors(noise_on.value >= 0.5, sample_time.value, channels, note)


def _ground_contacts(s: _Section) -> tuple[tuple[GroundContact, ...], str]:
    note = s.string("note", "")
    contacts = []
    for name in [k for k in s.raw if k != "note"]:
        c = s.section(name)
        kind = c.string("kind")
        if kind not in ("BOGEY", "STRUCTURE"):
            c.fail("kind", f"must be 'BOGEY' or 'STRUCTURE', got {kind!r}")
        xyz = c.get("location")
        if not (isinstance(xyz, list) and len(xyz) == 3):
            c.fail("location", f"must be [x, y, z] in body axes (m), got {xyz!r}")
        body = tuple(_number(v, c, f"location[{i}]") for i, v in enumerate(xyz))
        contact = GroundContact(name, kind, Location(body, c.source()),
                                c.number("spring", positive=True), c.number("damping", minimum=0.0),
                                c.number("static_friction", minimum=0.0),
                                c.number("dynamic_friction", minimum=0.0),
                                c.number("rolling_friction", minimum=0.0))
        c.finish()
        contacts.append(contact)
    s.finish()
    if not contacts:
        s.fail("", "needs at least one contact point (JSBSim refuses an aircraft without one)")
    return tuple(contacts), note


def _initial_condition(s: _Section) -> InitialCondition:
    note = s.string("note", "")
    values = {}
    for name, unit in _IC_FIELDS.items():
        if s.has(name):
            values[name] = s.quantity(name, unit)
    s.finish(list(_IC_FIELDS) + ["note"])
    for required in ("u", "altitude"):
        if required not in values:
            s.fail(required, "missing value")
    ranges = {"altitude": (*PLAUSIBLE["altitude"], "m", "initial height above the ground"),
              "u": (1e-3, PLAUSIBLE["speed"], "m/s", "initial forward speed"),
              "v": (-PLAUSIBLE["speed"], PLAUSIBLE["speed"], "m/s", "initial body speed"),
              "w": (-PLAUSIBLE["speed"], PLAUSIBLE["speed"], "m/s", "initial body speed"),
              "phi": (-math.pi, math.pi, "rad", "bank angle"),
              "theta": (-0.5 * math.pi, 0.5 * math.pi, "rad", "pitch angle"),
              "psi": (-2 * math.pi, 2 * math.pi, "rad", "heading"),
              "latitude": (-0.5 * math.pi, 0.5 * math.pi, "rad", "latitude"),
              "longitude": (-2 * math.pi, 2 * math.pi, "rad", "longitude"),
              "elevator": (-0.5 * math.pi, 0.5 * math.pi, "rad", "elevator position")}
    for name, q in values.items():
        _within(s, name, q.value, *ranges[name])
    return InitialCondition(values, note)


# --------------------------------------------------------------------------------------------------
# files and variants

def _apply_variant(raw: dict, variant: str, file: str) -> tuple[dict, str]:
    variants = raw.get("variants", {})
    if variant not in variants:
        raise DescriptionError(file, f"variants.{variant}",
                               f"no such variant; defined: {', '.join(sorted(variants)) or '(none)'}")
    merged = copy.deepcopy({k: v for k, v in raw.items() if k != "variants"})
    overrides = dict(variants[variant])
    for key in ("title", "data_version", "data_date"):
        if key in overrides:
            merged["aircraft"][key] = overrides.pop(key)
    note = overrides.pop("note", "")
    for dotted, value in overrides.items():
        parts = dotted.split(".")
        target = merged
        for i, part in enumerate(parts[:-1]):
            if not isinstance(target.get(part), dict):
                raise DescriptionError(file, f"variants.{variant}.{dotted}",
                                       f"replaces nothing: {'.'.join(parts[:i + 1])} is not a "
                                       "table of the base description")
            target = target[part]
        if parts[-1] not in target:
            raise DescriptionError(file, f"variants.{variant}.{dotted}",
                                   "replaces nothing: the base description has no such field")
        target[parts[-1]] = value
    return merged, note


def _from_raw(raw: dict, file: str, source_file: Optional[Path], variant: Optional[str]):
    top = _Section(raw, "", file)
    variant_note = ""
    if variant is not None:
        raw, variant_note = _apply_variant(raw, variant, file)
        top = _Section(raw, "", file)
    else:
        top.get("variants", {})
    a = top.section("aircraft")
    name = _identifier(a, "name")
    title = a.string("title")
    data_version = a.string("data_version")
    data_date = a.string("data_date")
    description = a.string("description", "")
    a.finish()
    geometry = _geometry(top.section("geometry"))
    mass = _mass_properties(top.section("mass_properties"), geometry)
    actuators, throttle = _actuators(top.section("actuators"))
    propulsion = _propulsion(top.section("propulsion"))
    if (throttle is None) == (propulsion.kind in THROTTLE_KINDS):
        top.fail("actuators.throttle", "propulsion kinds "
                 f"{', '.join(THROTTLE_KINDS)} need a throttle actuator and the others have none; "
                 f"kind here: {propulsion.kind!r}")
    direct = {THROTTLE: (throttle.position_min, throttle.position_max, "1")} if throttle else {}
    if isinstance(propulsion, CoefficientTermsPropulsion):
        direct.update({n: (c.minimum, c.maximum, c.unit) for n, c in propulsion.inputs.items()})
    inputs = _inputs(top.section("inputs"), actuators, direct)
    extra = tuple(propulsion.quantities) if isinstance(propulsion, CoefficientTermsPropulsion) else ()
    aero = _aerodynamics(top.section("aerodynamics"), geometry,
                         source_file.parent if source_file is not None else None, tuple(actuators),
                         extra)
    sensors = _sensors(top.section("sensors"))
    contacts, contacts_note = _ground_contacts(top.section("ground_contacts"))
    ic = _initial_condition(top.section("initial_condition"))
    analysis = _analysis(top.section("analysis", {}))
    top.finish(["aircraft", "mass_properties", "geometry", "aerodynamics", "propulsion",
                "actuators", "inputs", "sensors", "ground_contacts", "initial_condition", "analysis",
                "variants"])
    _check_layout(top, geometry, mass, aero, propulsion, contacts)
    if variant is not None:
        name = f"{name}_{variant}"
    return AircraftDescription(name, title, data_version, data_date, description, mass, geometry,
                               aero, propulsion, actuators, throttle, sensors, ic, inputs, contacts,
                               contacts_note, source_file, variant, variant_note, analysis=analysis)


def _check_layout(top: _Section, geometry: Geometry, mass: MassProperties, aero, propulsion,
                  contacts) -> None:
    """The points of the aircraft lie within a few spans of its CG; a propeller is lighter than a
    disc of the aircraft's whole mass at its tip."""
    span, cg = geometry.span.value, np.array(mass.cg.body_m)
    limit = PLAUSIBLE["offset_from_cg"] * span
    points = [("aerodynamics.reference_point", aero.reference_point.body_m)]
    prop = propeller_of(propulsion)
    if prop is not None:
        points.append(("propulsion.propeller.location", prop.location.body_m))
        if prop.inertia.value > mass.mass.value * prop.radius.value ** 2:
            top.fail("propulsion.propeller.inertia", f"{prop.inertia.value:g} kg*m^2 exceeds the whole "
                     f"aircraft mass at the propeller tip (m R^2 = "
                     f"{mass.mass.value * prop.radius.value ** 2:.4g} kg*m^2)")
    points += [(f"ground_contacts.{c.name}.location", c.location.body_m) for c in contacts]
    for field, xyz in points:
        distance = float(np.linalg.norm(np.array(xyz) - cg))
        if distance > limit:
            top.fail(field, f"lies {distance:.4g} m from the CG, more than {PLAUSIBLE['offset_from_cg']:g} "
                            f"spans ({limit:.4g} m); check the unit and the frame")


def _check_variants(raw: dict, file: str) -> None:
    variants = raw.get("variants", {})
    if not isinstance(variants, dict):
        raise DescriptionError(file, "variants", f"must be a table of [variants.NAME] tables, got {_kind(variants)}")
    for name, value in variants.items():
        if not isinstance(value, dict):
            raise DescriptionError(file, f"variants.{name}", "must be a table of replaced fields "
                                   f"(dotted keys), got {_kind(value)} {str(value)[:40]!r}")
        if not name.replace("_", "").isalnum():
            raise DescriptionError(file, f"variants.{name}", "a variant name is letters, digits and '_' "
                                   "(it becomes part of the aircraft name)")


def load_description(path: Union[str, Path], variant: Optional[str] = None) -> AircraftDescription:
    """Load and validate one description file.

    Parameters
    ----------
    path : str or pathlib.Path
        A TOML description file.
    variant : str, optional
        Name of a ``[variants.NAME]`` table to apply; the aircraft is then called ``<name>_<variant>``.

    Returns
    -------
    AircraftDescription

    Raises
    ------
    DescriptionError
        If the file cannot be read or any field is missing, unknown or out of range.
    """
    if not isinstance(path, (str, Path)):
        raise DescriptionError(str(path), "(file)", f"must be a path (str or pathlib.Path), not "
                               f"{type(path).__name__}")
    path = Path(path)

    def fail(problem):
        raise DescriptionError(str(path), "(file)", problem)
    text = read_capped_text(path, MAX_DESCRIPTION_BYTES, "description file", fail)
    return loads_description(text, file=str(path), variant=variant, source_file=path)


def loads_description(text: str, file: str = "<string>", variant: Optional[str] = None,
                      source_file: Optional[Path] = None) -> AircraftDescription:
    """Like :func:`load_description`, from TOML text; ``file`` names it in error messages.

    Table data files (``data = {file, key}``) are read beside ``source_file``, else in the working
    directory.
    """
    if not isinstance(text, str):
        raise DescriptionError(file, "(file)", f"the description must be TOML text, not {type(text).__name__}")
    if len(text) > MAX_DESCRIPTION_BYTES:
        raise DescriptionError(file, "(file)", f"{len(text)} characters; a description has at most "
                               f"{MAX_DESCRIPTION_BYTES} (put large tables in a data file)")
    if variant is not None and not isinstance(variant, str):
        raise DescriptionError(file, "variants", f"a variant is named by a string, not {variant!r}")
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise DescriptionError(file, "(syntax)", f"not valid TOML: {exc}") from None
    except RecursionError:
        raise DescriptionError(file, "(syntax)", "not valid TOML: nested too deeply") from None
    _check_variants(raw, file)
    return _from_raw(raw, file, source_file, variant)


def builtin_names() -> list[str]:
    """Names of the description files shipped with uavtools (without variants)."""
    data = resources.files(_DATA_PACKAGE)
    return sorted(p.name[:-5] for p in data.iterdir() if p.name.endswith(".toml"))


def _builtin_path(name: str) -> Path:
    path = Path(str(resources.files(_DATA_PACKAGE).joinpath(f"{name}.toml")))
    if not path.is_file():
        raise DescriptionError(f"{name}.toml", "(file)",
                               f"no built-in description {name!r}; built-in: {', '.join(builtin_names())}")
    return path


def load_builtin(name: str) -> AircraftDescription:
    """Load a built-in aircraft by name; ``"<base>_<variant>"`` selects a variant."""
    if not isinstance(name, str):
        raise InputError(f"name: a built-in aircraft's name (one of {', '.join(builtin_names())}), not {name!r}")
    if name in builtin_names():
        return load_description(_builtin_path(name))
    for base in builtin_names():
        if name.startswith(base + "_"):
            return load_description(_builtin_path(base), variant=name[len(base) + 1:])
    raise DescriptionError(f"{name}.toml", "(file)",
                           f"no built-in aircraft {name!r}; built-in: {', '.join(builtin_descriptions_names())}")


def builtin_descriptions() -> list[AircraftDescription]:
    """Every built-in aircraft with each of its variants."""
    result = []
    for base in builtin_names():
        path = _builtin_path(base)
        result.append(load_description(path))
        raw = tomllib.loads(path.read_text(encoding="utf-8"))
        for variant in sorted(raw.get("variants", {})):
            result.append(load_description(path, variant))
    return result


def builtin_descriptions_names() -> list[str]:
    """Names of all built-in aircraft, variants included."""
    return [d.name for d in builtin_descriptions()]
