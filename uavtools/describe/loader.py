"""Read and validate aircraft description files (TOML) into :class:`AircraftDescription` objects.

Every problem stops loading with one :class:`DescriptionError` that names the file, the field and
what is allowed. A description may define named variants (``[variants.NAME]``) whose dotted keys
replace parts of the base description; variant ``NAME`` of aircraft ``A`` is called ``A_NAME``.

The sections are read by their own modules: :mod:`.load_airframe` (geometry, mass, ground contacts),
:mod:`.load_aerodynamics`, :mod:`.load_systems` (actuators, inputs, sensors), the propulsion kinds
(:mod:`uavtools.describe.propulsion`, a registry of kinds) and :mod:`.variants`; the reading itself
(sections, numbers, plausible ranges) is :mod:`.sections`.
"""

from __future__ import annotations

import math
import tomllib
from importlib import resources
from pathlib import Path
from typing import Optional, Union

import numpy as np

from ..errors import InputError
from ..files import read_capped_text
from ..state import TRIM_FLIGHT_FIELDS
from ..state_sets import STATE_SETS
from .load_aerodynamics import MAX_TABLE_DATA_BYTES, load_aerodynamics
from .load_airframe import load_geometry, load_ground_contacts, load_mass_properties
from .load_systems import load_actuators, load_inputs, load_sensors
from .model import AircraftDescription, Analysis, Geometry, InitialCondition, MassProperties, propeller_of
from .propulsion import load_propulsion, propulsion_kind, throttle_kinds
from .sections import AERO_VARIABLES, PLAUSIBLE, THROTTLE, DescriptionError, Section, identifier, number, within
from .variants import apply_variant, check_variants

__all__ = ["DescriptionError", "load_description", "builtin_names", "load_builtin",
           "builtin_descriptions", "AERO_VARIABLES", "MAX_DESCRIPTION_BYTES",
           "MAX_TABLE_DATA_BYTES", "PLAUSIBLE"]

_IC_FIELDS = {"u": "m/s", "v": "m/s", "w": "m/s", "altitude": "m", "phi": "rad", "theta": "rad",
              "psi": "rad", "latitude": "rad", "longitude": "rad", "elevator": "rad"}
_DATA_PACKAGE = "uavtools.describe.data"
#: largest description file read (bytes; the built-in ones are below 30 kB)
MAX_DESCRIPTION_BYTES = 4 * 2 ** 20


def _initial_condition(s: Section) -> InitialCondition:
    """The ``[initial_condition]`` section: the start of the CLI scripts (u and altitude required)."""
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
        within(s, name, q.value, *ranges[name])
    return InitialCondition(values, note)


def _analysis(s: Section) -> Analysis:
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
        defaults[name] = None if value == "free" else number(value, d, name)
    d.finish()
    note = s.string("note", "")
    s.finish()
    return Analysis(state_set, defaults, note)


def _from_raw(raw: dict, file: str, source_file: Optional[Path],
              variant: Optional[str]) -> AircraftDescription:
    """The description in the parsed TOML ``raw`` (with ``variant`` applied), section by section."""
    top = Section(raw, "", file)
    variant_note = ""
    if variant is not None:
        raw, variant_note = apply_variant(raw, variant, file)
        top = Section(raw, "", file)
    else:
        top.get("variants", {})
    a = top.section("aircraft")
    name = identifier(a, "name")
    title = a.string("title")
    data_version = a.string("data_version")
    data_date = a.string("data_date")
    description = a.string("description", "")
    a.finish()
    geometry = load_geometry(top.section("geometry"))
    mass = load_mass_properties(top.section("mass_properties"), geometry)
    actuators, throttle = load_actuators(top.section("actuators"))
    propulsion = load_propulsion(top.section("propulsion"))
    if (throttle is None) == propulsion_kind(propulsion.kind).throttle:
        top.fail("actuators.throttle", "propulsion kinds "
                 f"{', '.join(throttle_kinds())} need a throttle actuator and the others have none; "
                 f"kind here: {propulsion.kind!r}")
    direct = {THROTTLE: (throttle.position_min, throttle.position_max, "1")} if throttle else {}
    direct.update({n: (c.minimum, c.maximum, c.unit) for n, c in propulsion.commands().items()})
    inputs = load_inputs(top.section("inputs"), actuators, direct)
    extra = tuple(propulsion.aerodynamic_quantities())
    aero = load_aerodynamics(top.section("aerodynamics"), geometry,
                             source_file.parent if source_file is not None else None, tuple(actuators),
                             extra)
    sensors = load_sensors(top.section("sensors"))
    contacts, contacts_note = load_ground_contacts(top.section("ground_contacts"))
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


def _check_layout(top: Section, geometry: Geometry, mass: MassProperties, aero, propulsion,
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

    Examples
    --------
    >>> from importlib import resources
    >>> from uavtools import load_description
    >>> path = resources.files("uavtools.describe.data").joinpath("UltraStick25e.toml")
    >>> aircraft = load_description(path)
    >>> aircraft.name, sorted(aircraft.actuators)[:3]
    ('UltraStick25e', ['elevator', 'l_aileron', 'l_flap'])
    >>> mass = aircraft.mass_properties.mass
    >>> print(mass.value, mass.unit, "from", mass.source)
    1.959 kg from r765 AC.Mass ('Thor')
    >>> load_description(path, variant="doc2011").name
    'UltraStick25e_doc2011'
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

    Parameters
    ----------
    text : str
        The description, TOML.
    file : str
        What error messages call it.
    variant : str, optional
        Name of a ``[variants.NAME]`` table to apply; the aircraft is then called ``<name>_<variant>``.
    source_file : pathlib.Path, optional
        The file the text came from (its folder holds the table data files).

    Returns
    -------
    AircraftDescription

    Raises
    ------
    DescriptionError
        If any field is missing, unknown or out of range (naming ``file`` and the field).

    Examples
    --------
    >>> from importlib import resources
    >>> from uavtools.describe import loads_description
    >>> text = resources.files("uavtools.describe.data").joinpath("UltraStick25e.toml").read_text()
    >>> loads_description(text, "UltraStick25e.toml").name
    'UltraStick25e'
    >>> loads_description(text.replace('name = "UltraStick25e"', 'name = ""', 1), "mine.toml")
    Traceback (most recent call last):
        ...
    uavtools.describe.sections.DescriptionError: mine.toml: aircraft.name: must be letters, digits, '_' or '-' ...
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
    check_variants(raw, file)
    return _from_raw(raw, file, source_file, variant)


def builtin_names() -> list[str]:
    """Names of the description files shipped with uavtools (without variants).

    Returns
    -------
    list of str
        Sorted.

    Examples
    --------
    >>> from uavtools.describe import builtin_names
    >>> builtin_names()
    ['Aerosonde', 'Beaver', 'FASER', 'UltraStick25e']
    """
    data = resources.files(_DATA_PACKAGE)
    return sorted(p.name[:-5] for p in data.iterdir() if p.name.endswith(".toml"))


def _builtin_path(name: str) -> Path:
    path = Path(str(resources.files(_DATA_PACKAGE).joinpath(f"{name}.toml")))
    if not path.is_file():
        raise DescriptionError(f"{name}.toml", "(file)",
                               f"no built-in description {name!r}; built-in: {', '.join(builtin_names())}")
    return path


def load_builtin(name: str) -> AircraftDescription:
    """Load a built-in aircraft by name; ``"<base>_<variant>"`` selects a variant.

    Parameters
    ----------
    name : str
        A name of :func:`builtin_names`, or ``<name>_<variant>`` for one of its
        ``[variants.NAME]`` tables.

    Returns
    -------
    AircraftDescription

    Raises
    ------
    DescriptionError
        For a name that is no built-in aircraft (the message lists them).

    Examples
    --------
    >>> from uavtools import load_builtin
    >>> aircraft = load_builtin("UltraStick25e")
    >>> aircraft.name, aircraft.variant
    ('UltraStick25e', None)
    >>> load_builtin("UltraStick25e_doc2011").variant
    'doc2011'
    """
    if not isinstance(name, str):
        raise InputError(f"a built-in aircraft's name (one of {', '.join(builtin_names())}), not {name!r}",
                         field="name")
    if name in builtin_names():
        return load_description(_builtin_path(name))
    for base in builtin_names():
        if name.startswith(base + "_"):
            return load_description(_builtin_path(base), variant=name[len(base) + 1:])
    raise DescriptionError(f"{name}.toml", "(file)",
                           f"no built-in aircraft {name!r}; built-in: {', '.join(builtin_descriptions_names())}")


def builtin_descriptions() -> list[AircraftDescription]:
    """Every built-in aircraft with each of its variants.

    Returns
    -------
    list of AircraftDescription
        In :func:`builtin_names` order, each aircraft followed by its variants.

    Examples
    --------
    >>> from uavtools import builtin_descriptions
    >>> [d.name for d in builtin_descriptions()]
    ['Aerosonde', 'Beaver', 'FASER', 'UltraStick25e', 'UltraStick25e_doc2011']
    """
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
