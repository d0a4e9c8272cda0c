"""A new aircraft description from a base aircraft and new aerodynamics: a table of stability and
control derivatives (:mod:`uavtools.describe.derivatives`) or a Digital DATCOM output
(:mod:`uavtools.describe.datcom`).

The base aircraft's mass, geometry, propulsion, actuators, inputs, sensors, ground contacts and
initial condition are kept (with their sources); its aerodynamics is replaced. The new
aerodynamics is AeroSim's model (see :mod:`uavtools.describe.derivatives`): lift, drag and side
force in wind axes, moments in body axes about the base's aerodynamic reference point. The controls
``de da dr df`` are the base's inputs of the roles pitch, roll, yaw and flap: an input that drives
surfaces ``s`` with gains ``g`` is ``sum(g s) / sum(g^2)`` of them (``elevator``; the UMN combined
aileron ``(r_aileron - l_aileron)/2``). Derivatives not in the table are absent terms, and say so.
"""

from __future__ import annotations

import copy
import math
import tomllib
from pathlib import Path
from typing import Mapping, Optional, Union

from ..errors import InputError
from ..files import read_capped_text, write_text_atomic
from .datcom import DatcomCase, read_datcom
from .derivatives import DERIVATIVES, Derivative, consistency_problems, missing_required, read_derivative_table
from .loader import MAX_DESCRIPTION_BYTES, _builtin_path, builtin_names, loads_description
from .toml_writer import dumps
from .variants import apply_variant

__all__ = ["base_description_raw", "derivatives_description", "datcom_description",
           "write_description", "import_derivatives", "import_datcom", "select_case", "DescriptionImportError"]

_ROLES = {"de": "pitch", "da": "roll", "dr": "yaw", "df": "flap"}
_ORDER = ("CL", "CD", "CY", "Cl", "Cm", "Cn")


class DescriptionImportError(InputError):
    """An import that cannot be done (the base lacks an input a derivative needs, ...)."""


def base_description_raw(base: str) -> tuple[dict, str]:
    """The raw description (TOML data) of a built-in aircraft (``"<name>[_<variant>]"``) or of a
    description file, with its variant applied, and the label it goes by."""
    if not isinstance(base, (str, Path)) or str(base) == "":
        raise DescriptionImportError(f"a built-in aircraft's name or a description file, not {base!r}", field="base")
    base = str(base)
    path = Path(base)
    if base.endswith(".toml") or path.is_file():
        if not path.exists():
            raise DescriptionImportError(f"no description file {base}", field="--base")

        def fail(problem: str):
            raise DescriptionImportError(f"{problem}", field="--base")
        # the project's capped reader: a huge file, a FIFO or a device is refused unread
        text = read_capped_text(path, MAX_DESCRIPTION_BYTES, "base description", fail)
        loads_description(text, str(path), source_file=path)     # a valid description, or its error
        raw = tomllib.loads(text)
        return {k: v for k, v in raw.items() if k != "variants"}, str(path)
    names = builtin_names()
    for name in names:
        if base == name or base.startswith(name + "_"):
            text = _builtin_path(name).read_text(encoding="utf-8")
            raw = tomllib.loads(text)
            if base != name:
                raw, _ = apply_variant(raw, base[len(name) + 1:], f"{name}.toml")
            return {k: v for k, v in raw.items() if k != "variants"}, base
    raise DescriptionImportError(f"{base!r} is neither a description file nor a built-in aircraft; "
                       f"built-in: {', '.join(names)}", field="--base")


def _signed_sum(drives: Mapping[str, float]) -> str:
    """``g1*s1 + g2*s2 ...`` with unit gains written as signs."""
    text = ""
    for surface, gain in drives.items():
        magnitude = abs(float(gain))
        term = surface if magnitude == 1.0 else f"{magnitude!r}*{surface}"
        text += (" - " if gain < 0 else " + ") + term if text else ("-" if gain < 0 else "") + term
    return text


def _controls(raw: dict) -> dict[str, str]:
    """``de da dr df`` -> the regressor text of the base's input of that role: for an input that
    drives surfaces s with gains g, sum(g s)/sum(g^2) (the least-squares inverse of s = g u)."""
    out = {}
    for symbol, role in _ROLES.items():
        spec = next((v for v in raw.get("inputs", {}).values()
                     if isinstance(v, dict) and v.get("role") == role), None)
        if spec is None:
            continue
        drives = spec["drives"]
        norm = sum(float(g) ** 2 for g in drives.values())
        total = _signed_sum(drives)
        if norm == 1.0:
            out[symbol] = total
        else:
            out[symbol] = f"({total})/{int(norm) if norm == int(norm) else repr(norm)}"
    return out


def _regressor(spec_regressor: str, controls: Mapping[str, str], name: str) -> str:
    if spec_regressor in ("de", "da", "dr", "df"):
        return _control(spec_regressor, controls, name)
    if spec_regressor.startswith("|"):
        return f"abs({_control(spec_regressor[1:-1], controls, name)})"
    return spec_regressor


def _control(symbol: str, controls: Mapping[str, str], name: str) -> str:
    if symbol not in controls:
        raise DescriptionImportError(f"the base aircraft has no input of the role {_ROLES[symbol]} "
                           f"for {symbol}; drop {name} or choose a base with such an input", field=name)
    return controls[symbol]


def _term(regressor: str, value: float, source: str) -> dict:
    return {"regressor": regressor, "value": float(value), "source": source}


def _header(raw: dict, what: str) -> str:
    return (f"Aircraft description written by `uavtools import` ({what}).\n"
            "The mass, geometry, propulsion, actuators, inputs, sensors, ground contacts and initial "
            "condition are the base aircraft's,\nwith their sources; the aerodynamics is the imported "
            "one. Every number carries its source.")


def _new_raw(raw: dict, name: str, title: str, version: str, description: str) -> dict:
    new = copy.deepcopy(raw)
    aircraft = new["aircraft"]
    aircraft.update(name=name, title=title, data_version=version, description=description)
    return new


def derivatives_description(derivatives: Mapping[str, Derivative], base: str, name: str,
                            table_label: str) -> tuple[dict, str]:
    """The raw description of ``base`` with the aerodynamics of a derivative table.

    Parameters
    ----------
    derivatives : mapping of str to Derivative
        The table (:func:`~uavtools.describe.derivatives.read_derivative_table`).
    base : str
        A built-in aircraft (``name[_variant]``) or a description file.
    name : str
        The new aircraft's name.
    table_label : str
        How the table is named in the notes and sources.

    Returns
    -------
    raw : dict
        The description as TOML data.
    header : str
        The comment at the top of its file.

    Raises
    ------
    DescriptionImportError
        Missing required derivatives; a control derivative the base has no input for.
    """
    missing = missing_required(derivatives)
    if missing:
        raise DescriptionImportError(f"missing required derivatives: {', '.join(missing)} "
                           "(without them the model has no lift, drag, stiffness, damping or control "
                           "authority)", field=table_label)
    raw, base_label = base_description_raw(base)
    controls = _controls(raw)
    base_aero = raw["aerodynamics"]
    base_parameters = base_aero.get("parameters", {})
    parameters = {}
    for key, alias in (("CL_minD", "CLmind"), ("e_oswald", "osw")):
        if alias in derivatives:
            d = derivatives[alias]
            parameters[key] = {"value": d.value, "unit": "1", "source": d.source}
        elif key in base_parameters:
            parameters[key] = dict(base_parameters[key])
            parameters[key]["source"] = f"base {base_label}: {base_parameters[key]['source']}"
        elif key == "CL_minD":
            parameters[key] = {"value": 0.0, "unit": "1",
                               "source": "project: not in the table nor the base; the polar about CL = 0"}
        else:
            raise DescriptionImportError(f"osw (the Oswald efficiency of the drag polar) is neither "
                               f"in the table nor a parameter e_oswald of the base {base_label}", field=table_label)
    coefficients: dict[str, list] = {c: [] for c in _ORDER}
    absent = []
    for spec in DERIVATIVES.values():
        if spec.coefficient == "parameter":
            continue
        if spec.name not in derivatives:
            absent.append(spec.name)
            continue
        d = derivatives[spec.name]
        coefficients[spec.coefficient].append(
            _term(_regressor(spec.regressor, controls, spec.name), d.value, d.source))
        if spec.name == "CDmin":
            coefficients["CD"].append(_term("(CL - CL_minD)^2/(pi*AR*e_oswald)", 1.0,
                                            "drag polar of the imported model (AR = b^2/S)"))
    note = (f"Imported from {table_label}: AeroSim's linear-derivative model (lift and drag in wind "
            "axes, the drag a parabolic polar about CL_minD; moments about the reference point; "
            "qhat = q c/(2V), alphadot_hat = alphadot c/(2V), phat = p b/(2V), rhat = r b/(2V)). Not "
            f"in the table, so absent (0): {', '.join(absent) or 'none'}.")
    new = _new_raw(raw, name, f"{raw['aircraft']['title']} with the derivatives of {table_label}",
                   "imported", f"{base_label} with the aerodynamics of {table_label}")
    new["aerodynamics"] = _aerodynamics(base_aero, base_label, note, coefficients, table_label,
                                        parameters=parameters)
    return new, _header(new, f"derivatives of {table_label} on the base {base_label}")


def _aerodynamics(base_aero: dict, base_label: str, note: str, coefficients: dict, label: str,
                  **sections) -> dict:
    """The ``[aerodynamics]`` of an import: AeroSim's axes, the base's reference point, every
    coefficient (an empty one as a zero term), and the further sections (parameters, tables)."""
    for c in _ORDER:
        if not coefficients[c]:
            coefficients[c].append(_term("1", 0.0, f"no {c} data in {label}"))
    reference = dict(base_aero["reference_point"])
    reference["source"] = f"base {base_label}: {reference['source']}"
    return {"kind": "terms", "force_axes": "wind", "moment_axes": "body", "reference_point": reference,
            "note": note, **sections, "coefficients": coefficients}


def datcom_description(cases: list[DatcomCase], base: str, name: str, file_label: str,
                       mach: Optional[float] = None,
                       extra: Optional[Mapping[str, Derivative]] = None,
                       extra_label: str = "") -> tuple[dict, str]:
    """The raw description of ``base`` with the aerodynamics of a DATCOM output: alpha tables of
    CL, CD, Cm and of every derivative DATCOM gives per alpha, the control slopes of its symmetric
    deflection block, and ``extra`` derivatives (a table) for what DATCOM does not give.

    Parameters
    ----------
    cases : list of DatcomCase
        The flight conditions of the file (:func:`~uavtools.describe.datcom.read_datcom`).
    base : str
        A built-in aircraft (``name[_variant]``) or a description file.
    name : str
        The new aircraft's name.
    file_label : str
        How the DATCOM file is named in the notes and sources.
    mach : float, optional
        The flight condition to use (default the first).
    extra : mapping of str to Derivative, optional
        Derivatives DATCOM does not give (aileron, rudder).
    extra_label : str
        How that table is named in the messages.

    Returns
    -------
    raw : dict
        The description as TOML data.
    header : str
        The comment at the top of its file.

    Raises
    ------
    DescriptionImportError
        No flight condition at ``mach``; a required derivative neither in the file nor in
        ``extra``; an ``extra`` derivative the file already gives.
    """
    case = select_case(cases, mach, file_label)
    extra = dict(extra or {})
    given = {"CL0": "CL", "CLa": "CL", "CDmin": "CD", "Cm0": "CM", "Cma": "CM"}
    given.update({"CYbeta": "CYB", "Clbeta": "CLB", "Cnbeta": "CNB", "CLq": "CLQ", "Cmq": "CMQ",
                  "CLalphadot": "CLAD", "Cmalphadot": "CMAD", "Clp": "CLP", "CYp": "CYP", "Cnp": "CNP",
                  "Cnr": "CNR", "Clr": "CLR"})
    has = {n for n, column in given.items() if column in case.static or column in case.dynamic}
    has |= set(case.control)
    twice = sorted(set(extra) & has)
    if twice:
        raise DescriptionImportError(f"{', '.join(twice)} also given by {file_label}; give in the "
                           "table only what DATCOM does not", field=extra_label)
    missing = [n for n in missing_required({**{k: 1 for k in has}, **extra})]
    if missing:
        raise DescriptionImportError(f"missing required derivatives: {', '.join(missing)}; DATCOM "
                           "gives no aileron or rudder derivatives (and the elevator only with a "
                           "symmetric deflection case): add them with --derivatives TABLE", field=file_label)
    raw, base_label = base_description_raw(base)
    controls = _controls(raw)
    base_aero = raw["aerodynamics"]
    source = f"DATCOM {Path(file_label).name} Mach {case.mach:g}"
    alpha_rad = [math.radians(a) for a in case.alpha_deg]
    static_outputs = [c for c in ("CL", "CD", "CM", "CYB", "CNB", "CLB") if c in case.static]
    tables = {"datcom_static": {
        "source": f"{source}, static table (line {case.line}): CL CD CM and the derivatives per rad",
        "note": "alpha in rad; held beyond the DATCOM alphas (JSBSim holds table ends)",
        "outputs": static_outputs,
        "axes": [{"name": "alpha", "unit": "rad", "breakpoints": alpha_rad,
                  "extend_to": [alpha_rad[0], alpha_rad[-1]]}],
        "data": [[case.static[c][i] for c in static_outputs] for i in range(len(alpha_rad))]}}
    dynamic_outputs = [c for c in ("CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR")
                       if c in case.dynamic]
    if dynamic_outputs:
        dyn_alpha = [math.radians(a) for a in case.dynamic_alpha_deg]
        tables["datcom_dynamic"] = {
            "source": f"{source}, dynamic derivatives per rad (rates per q c/(2V), p b/(2V), r b/(2V), "
                      "alphadot c/(2V))",
            "note": "alpha in rad; held beyond the DATCOM alphas",
            "outputs": dynamic_outputs,
            "axes": [{"name": "alpha", "unit": "rad", "breakpoints": dyn_alpha,
                      "extend_to": [dyn_alpha[0], dyn_alpha[-1]]}],
            "data": [[case.dynamic[c][i] for c in dynamic_outputs] for i in range(len(dyn_alpha))]}

    def table_term(table, output, regressor, what):
        lookup = f"{table}.{output}(alpha)"
        return _term(lookup if regressor == "1" else f"{lookup}*{regressor}", 1.0,
                     f"{source}: {output} per alpha ({what})")

    coefficients = {c: [] for c in _ORDER}
    coefficients["CL"].append(table_term("datcom_static", "CL", "1", "the lift coefficient"))
    coefficients["CD"].append(table_term("datcom_static", "CD", "1", "the drag coefficient"))
    coefficients["Cm"].append(table_term("datcom_static", "CM", "1", "the pitching moment"))
    for output, coefficient, regressor in (("CYB", "CY", "beta"), ("CLB", "Cl", "beta"),
                                           ("CNB", "Cn", "beta")):
        if output in case.static:
            coefficients[coefficient].append(table_term("datcom_static", output, regressor, "per beta"))
    for output, coefficient, regressor in (("CLQ", "CL", "qhat"), ("CMQ", "Cm", "qhat"),
                                           ("CLAD", "CL", "alphadot_hat"), ("CMAD", "Cm", "alphadot_hat"),
                                           ("CLP", "Cl", "phat"), ("CYP", "CY", "phat"),
                                           ("CNP", "Cn", "phat"), ("CNR", "Cn", "rhat"),
                                           ("CLR", "Cl", "rhat")):
        if output in case.dynamic:
            coefficients[coefficient].append(table_term("datcom_dynamic", output, regressor, "per rate"))
    for derivative, value in case.control.items():
        spec = DERIVATIVES[derivative]
        coefficients[spec.coefficient].append(
            _term(_regressor(spec.regressor, controls, derivative), value,
                  f"{source}: symmetric deflection block, slope through 0 of "
                  f"{', '.join(f'{d:g}' for d in case.control_deflections_deg)} deg"))
    for derivative, d in extra.items():
        spec = DERIVATIVES[derivative]
        if spec.coefficient == "parameter":
            raise DescriptionImportError(f"{derivative}: DATCOM gives CD per alpha; no drag polar "
                               "parameter applies", field=extra_label)
        coefficients[spec.coefficient].append(_term(_regressor(spec.regressor, controls, derivative),
                                                    d.value, d.source))
    filled = f" DATCOM left blank and taken from the nearest alpha: {'; '.join(case.filled)}." if case.filled else ""
    reference = (f" DATCOM's moment reference centre (HORIZ, VERT) {case.moment_reference}: the "
                 "moments are taken about the base's reference point, check they agree."
                 if case.moment_reference else "")
    note = (f"Imported from {source}: CL, CD, Cm and the derivatives DATCOM gives per alpha as alpha "
            "tables (per rad), lift and drag in wind axes, moments about the reference point."
            f"{reference}{filled}{' ' + ' '.join(case.notes) if case.notes else ''}")
    new = _new_raw(raw, name, f"{raw['aircraft']['title']} with DATCOM aerodynamics",
                   "imported", f"{base_label} with the aerodynamics of {source}")
    new["aerodynamics"] = _aerodynamics(base_aero, base_label, note, coefficients, file_label,
                                        tables=tables)
    return new, _header(new, f"{source} on the base {base_label}")


def select_case(cases: list[DatcomCase], mach: Optional[float], file_label: str) -> DatcomCase:
    """The flight condition at ``mach`` (default the first), or a message listing those there are.

    Parameters
    ----------
    cases : list of DatcomCase
    mach : float, optional
    file_label : str
        How the file is named in the message.

    Returns
    -------
    DatcomCase
    """
    if mach is None:
        return cases[0]
    if not math.isfinite(mach):
        raise DescriptionImportError(f"must be a finite Mach number, got {mach!r}", field="--mach")
    matching = [c for c in cases if abs(c.mach - mach) <= 1e-6]
    if not matching:
        raise DescriptionImportError(f"{file_label} has the Mach numbers "
                           f"{', '.join(sorted({f'{c.mach:g}' for c in cases}))}", field=f"--mach {mach:g}")
    if len(matching) > 1:
        raise DescriptionImportError(f"{file_label} has {len(matching)} flight conditions at "
                           f"Mach {mach:g} (altitudes {', '.join(f'{c.altitude:g}' for c in matching)}); "
                           "give a file with one", field=f"--mach {mach:g}")
    return matching[0]


def write_description(raw: dict, header: str, path: Union[str, Path]):
    """Check the description loads, then write it atomically.

    Parameters
    ----------
    raw : dict
        The description as TOML data.
    header : str
        Comment lines for the top of the file.
    path : str or pathlib.Path
        The ``.toml`` to write.

    Returns
    -------
    AircraftDescription
        The description as loaded from the text written.
    """
    path = Path(path)
    text = dumps(raw, header)
    description = loads_description(text, str(path), source_file=path)
    write_text_atomic(path, text)
    return description


def check_output(output: Union[str, Path], inputs, force: bool) -> None:
    """The description file to write must not be one of the ``inputs`` (the base description, the
    tables), whatever ``force`` says, nor an existing file unless ``force``.

    Raises
    ------
    DescriptionImportError
    """
    from ..validate import file_path
    path = file_path("output", output)
    for given in inputs:
        if given is not None and Path(given).exists() and path.exists() and path.resolve() == Path(given).resolve():
            raise DescriptionImportError(f"{output} is an input of the import ({given}); the import never "
                                         "writes over its inputs: give another file", field="-o")
    if path.exists() and not force:
        raise DescriptionImportError(f"{output} exists; the import does not replace a file it did not "
                                     "create: give another file, or --force to replace it", field="-o")


def import_derivatives(table: Union[str, Path], base: str, output: Union[str, Path],
                       name: Optional[str] = None, force: bool = False, accept_inconsistent: bool = False):
    """``uavtools import derivatives``: read the table, write the new description.

    Parameters
    ----------
    table : str or pathlib.Path
        A CSV or TOML derivative table.
    base : str
        The aircraft whose mass, geometry and propulsion are kept (built-in name or file).
    output : str or pathlib.Path
        The description to write.
    name : str, optional
        The new aircraft's name (default: the output file's stem).
    force : bool
        Replace an existing ``output`` (never an input: :func:`check_output`).
    accept_inconsistent : bool
        Import a table whose derivatives do not fit together
        (:func:`~uavtools.describe.derivatives.consistency_problems`); refused otherwise.

    Returns
    -------
    description : AircraftDescription
    derivatives : dict of str to Derivative
        The table as read (per rad).
    """
    from ..validate import file_path
    file_path("table", table)
    check_output(output, (table, base), force)
    derivatives = read_derivative_table(Path(table))
    problems = consistency_problems({n: d.value for n, d in derivatives.items()})
    if problems and not accept_inconsistent:
        raise DescriptionImportError("the derivatives do not fit together: "
                                     + "; ".join(problems) + " (check the units; --accept-inconsistent "
                                     "imports it as it is)", field=Path(table).name)
    name = name or Path(output).stem
    raw, header = derivatives_description(derivatives, base, name, Path(table).name)
    return write_description(raw, header, output), derivatives


def import_datcom(file: Union[str, Path], base: str, output: Union[str, Path],
                  name: Optional[str] = None, mach: Optional[float] = None,
                  derivatives: Optional[Union[str, Path]] = None, force: bool = False):
    """``uavtools import datcom``: read the DATCOM output (and a table for what it lacks), write
    the new description.

    Parameters
    ----------
    file : str or pathlib.Path
        The DATCOM ``for006.dat``.
    base : str
        The aircraft whose mass, geometry and propulsion are kept (built-in name or file).
    output : str or pathlib.Path
        The description to write.
    name : str, optional
        The new aircraft's name (default: the output file's stem).
    mach : float, optional
        The flight condition to use (default the first).
    derivatives : str or pathlib.Path, optional
        A derivative table for what DATCOM does not give.
    force : bool
        Replace an existing ``output`` (never an input: :func:`check_output`).

    Returns
    -------
    description : AircraftDescription
    case : DatcomCase
        The flight condition used.
    """
    from ..validate import file_path
    file_path("file", file)
    file_path("derivatives", derivatives, optional=True)
    check_output(output, (file, base, derivatives), force)
    cases = read_datcom(Path(file))
    extra = read_derivative_table(Path(derivatives)) if derivatives else None
    name = name or Path(output).stem
    raw, header = datcom_description(cases, base, name, str(file), mach, extra,
                                     Path(derivatives).name if derivatives else "")
    return write_description(raw, header, output), select_case(cases, mach, str(file))
