"""Reading a description file's TOML: sections that name their unknown fields, checked numbers and
names, and what a description may say (plausible ranges, the names its expressions may use).

Every problem raises one :class:`DescriptionError` naming the file, the field and what is allowed.
The loaders of the description's parts (:mod:`uavtools.describe.loader` and the modules it uses, the
propulsion kinds in :mod:`uavtools.describe.propulsion`) read their sections with :class:`Section`.
"""

from __future__ import annotations

import math
from typing import Any, Iterable, Optional, Union

from ..errors import InputError
from .values import Location, Polynomial, Scalar, Table1D

__all__ = ["DescriptionError", "Section", "AERO_VARIABLES", "GEOMETRY_CONSTANTS", "THROTTLE", "PLAUSIBLE",
           "type_name", "number", "within", "identifier", "python_name"]

#: Flight variables a regressor may use (angles rad, rates non-dimensional: phat = p b/(2V),
#: qhat = q c/(2V), rhat = r b/(2V), alphadot_hat = alphadot c/(2V); airspeed m/s,
#: advance_ratio = the propeller's J as JSBSim computes it); the aircraft's surfaces (their
#: positions, rad) come on top.
AERO_VARIABLES = ("alpha", "beta", "phat", "qhat", "rhat", "alphadot_hat", "airspeed", "advance_ratio")
#: name of the saturation-only actuator that feeds the propulsion
THROTTLE = "throttle"
#: Constants every regressor may use: b, c, S (SI), AR = b^2/S, pi.
GEOMETRY_CONSTANTS = ("b", "c", "S", "AR", "pi")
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


class Section:
    """One table of the file; remembers which keys were read so that unknown ones can be named."""

    def __init__(self, raw: Any, path: str, file: str):
        self.file, self.path = file, path
        if not isinstance(raw, dict):
            self.fail("", f"must be a table, got {type_name(raw)}")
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

    def section(self, key: str, default: Any = ...) -> "Section":
        return Section(self.get(key, default), self.where(key), self.file)

    def string(self, key: str, default: Any = ...) -> str:
        value = self.get(key, default)
        if not isinstance(value, str):
            self.fail(key, f"must be a string, got {type_name(value)}")
        bad = next((ch for ch in value if ch in _FORBIDDEN_CHARACTERS), None)
        if bad is not None:
            self.fail(key, f"holds the control character {bad!r} at position {value.index(bad)}; "
                           "a description string may hold printable text, tabs and newlines only")
        return value

    def number(self, key: str, *, minimum: Optional[float] = None, positive: bool = False,
               default: Any = ...) -> float:
        value = self.get(key, default)
        return number(value, self, key, minimum=minimum, positive=positive)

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
        xyz = [number(v, q, f"value[{i}]") for i, v in enumerate(value)]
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
            self.fail(key, f"must be a non-empty list of numbers, got {type_name(value)}")
        return [number(v, self, f"{key}[{i}]") for i, v in enumerate(value)]

    def finish(self, allowed: Optional[Iterable[str]] = None):
        """Fail on keys that were not read (unknown fields)."""
        unknown = sorted(set(self.raw) - self.used)
        if unknown:
            names = sorted(allowed) if allowed is not None else sorted(self.used)
            self.fail(unknown[0], f"unknown field; allowed here: {', '.join(names)}")


def type_name(value: Any) -> str:
    """The TOML-ish name of ``value``'s type for messages (``table`` for a dict)."""
    return type(value).__name__ if not isinstance(value, dict) else "table"


def number(value: Any, section: Section, key: str, *, minimum: Optional[float] = None,
           positive: bool = False) -> float:
    """``value`` (field ``key`` of ``section``) as a finite float, positive or at least ``minimum``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        section.fail(key, f"must be a number, got {type_name(value)} {value!r}")
    value = float(value)
    if not math.isfinite(value):
        section.fail(key, f"must be a finite number, got {value}")
    if positive and not value > 0:
        section.fail(key, f"must be positive (> 0), got {value}")
    if minimum is not None and value < minimum:
        section.fail(key, f"must be >= {minimum}, got {value}")
    return value


def within(section: Section, key: str, value: float, low: float, high: float, unit: str,
           what: str) -> None:
    """Fail unless ``low <= value <= high`` (a plausibility bound of :data:`PLAUSIBLE`)."""
    if not low <= value <= high:
        section.fail(key, f"{value:g} {unit} is not a plausible {what}; allowed {low:g}..{high:g} {unit}")


def identifier(s: Section, key: str) -> str:
    """The string ``key`` of ``s``, a name that can become a file name (letters, digits, '_', '-')."""
    value = s.string(key)
    if not value.replace("_", "").replace("-", "").isalnum():
        s.fail(key, f"must be letters, digits, '_' or '-' (it becomes a file name), got {value!r}")
    return value


def python_name(s: Section, name: str) -> str:
    """``name`` (a key of ``s``) if it is a name expressions can use (letters, digits, '_')."""
    if not name.isidentifier():
        s.fail(name, "must be a name of letters, digits and '_' not starting with a digit")
    return name

