"""What the commands share: the argparse types (numbers with units, whole numbers, times), the trim
target options, the plant options (``--root``, ``--planet``, ``--aero-parameter``, ``--fuel``), the
environment options, ``--json`` output and the trim of a command's target.

Every option value is in SI units and radians once parsed (:func:`uavtools.quantities.parse_quantity`
reads ``5deg``, ``33kt``, ``300ft``); a value out of its range is a usage error naming the option.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import sys
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Sequence

from .. import strict_json
from ..errors import EXIT_BAD_INPUT, EXIT_DIVERGED, EXIT_NO_TRIM, InputError, UavtoolsError
from ..quantities import parse_quantity
from ..validate import real_number, whole_number

__all__ = ["Parser", "print_json", "quantity_type", "whole_type", "positive_time_type", "tolerance_type",
           "FIELD_UNITS", "STANDARD_INPUTS", "PLANETS", "STATE_SET_CHOICES", "STATE_SET_HELP",
           "root_input_names", "add_target_options", "add_plant_options", "add_environment_options",
           "add_json_option", "plant_from", "target_from", "environment_from", "name_values", "NoTrim",
           "trim_for", "trim_error_exits", "run_exit_status"]

#: SI unit of every flight field of a trim target
FIELD_UNITS = {"V_s": "m/s", "alpha": "rad", "beta": "rad", "gamma": "rad", "phi": "rad",
               "theta": "rad", "psi": "rad", "phidot": "rad/s", "thetadot": "rad/s", "psidot": "rad/s",
               "p": "rad/s", "q": "rad/s", "r": "rad/s", "h": "m"}
#: the inputs JSBSim's stock aircraft have (uavtools.fdm.input_properties), always options
STANDARD_INPUTS = ("throttle", "elevator", "rudder", "aileron", "flap")
PLANETS = ("flat", "wgs84", "fdc")
#: the state sets of ``linearize`` and ``xdot`` (:mod:`uavtools.state_sets`)
STATE_SET_CHOICES = ("umn", "fdc", "aerosim")
STATE_SET_HELP = ("umn: phi theta psi p q r u v w Xe Ye Ze (+ engine_speed); fdc: V alpha beta p q r psi "
                  "theta phi xe ye H; aerosim: the umn states with h = -Ze and Omega (the AeroSim "
                  "models: longitudinal u w q theta h Omega, lateral v p r phi psi); default: the "
                  "aircraft's")
#: ``dest`` prefix of an aircraft input's target option (its value is parsed in the input's unit)
_INPUT_DEST = "input:"
#: the exit status of a run that stopped early, by ``SimulationLog.status`` (any other: 3)
_RUN_EXIT = {"diverged": EXIT_DIVERGED}


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (no usage dump) and exit status 2."""

    def error(self, message):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def print_json(obj) -> None:
    """One strict JSON object on stdout (NaN and infinities as null)."""
    print(strict_json.dumps(obj))


def add_json_option(p: argparse.ArgumentParser) -> None:
    """``--json``: print one JSON object (SI units, radians) instead of the table."""
    p.add_argument("--json", action="store_true", help="print one JSON object")


# --- argparse types ----------------------------------------------------------------------------------

def _problem(exc: UavtoolsError, field: str) -> str:
    """The message of ``exc`` without the ``field`` it names (argparse names the option itself)."""
    message = str(exc)
    named = getattr(exc, "field", None) or field
    return message.removeprefix(f"{named}: ")


def quantity_type(field: str, unit: str, allow_free: bool = True, low: float = -math.inf,
                  high: float = math.inf, low_open: bool = False) -> Callable[[str], Optional[float]]:
    """argparse type: a number in ``unit`` or with a unit of its dimension (or ``none`` if
    ``allow_free``), within ``low..high``; the value in ``unit``."""
    def convert(text: str):
        try:
            value = parse_quantity(text, unit, field, allow_free=allow_free)
            return value if value is None else real_number(field, value, low=low, high=high,
                                                           low_open=low_open, unit=unit)
        except UavtoolsError as exc:      # argparse puts "argument --FIELD: " in front
            raise argparse.ArgumentTypeError(_problem(exc, field)) from None
    convert.__name__ = f"{field} [{unit}]"
    return convert


def whole_type(field: str, low: int, high: int) -> Callable[[str], int]:
    """argparse type: a whole number in ``low..high``."""
    def convert(text: str) -> int:
        try:
            return whole_number(field, int(text.strip()), low=low, high=high)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a whole number in {low}..{high}, "
                                             f"not {text!r}") from None
    convert.__name__ = field
    return convert


def positive_time_type(field: str, high_s: float = 3.2e7) -> Callable[[str], float]:
    """argparse type: a time > 0 s (or with a unit of time), at most ``high_s``."""
    return quantity_type(field, "s", False, 0.0, high_s, low_open=True)


def tolerance_type() -> Callable[[str], float]:
    """argparse type of ``--tolerance``: a residual in (0, MAX_TOLERANCE]."""
    from ..trimming.solver import MAX_TOLERANCE
    return quantity_type("--tolerance", "1", False, 0.0, MAX_TOLERANCE, low_open=True)


# --- the trim target and the plant ---------------------------------------------------------------------

def root_input_names(argv: Sequence[str]) -> list[str]:
    """Input names of every aircraft in the JSBSim root the command line names (their interface
    files), plus JSBSim's standard ones: each becomes a ``--NAME`` trim target option.

    An interface file that cannot be read is passed over here: the plant reports it when the
    command opens the aircraft. JSBSim is not loaded.
    """
    from ..fdm.aircraft_link import read_link
    from ..layout import default_root
    root = None
    for i, token in enumerate(argv):
        if token == "--root" and i + 1 < len(argv):
            root = argv[i + 1]
        elif token.startswith("--root="):
            root = token.split("=", 1)[1]
    folder = Path(root) if root not in (None, "jsbsim") else (default_root() if root is None else None)
    names = list(STANDARD_INPUTS)
    if folder is not None and (folder / "aircraft").is_dir():
        for aircraft in sorted(p.name for p in (folder / "aircraft").iterdir() if p.is_dir()):
            try:
                link = read_link(folder, aircraft)      # None: no interface file (a stock aircraft)
            except (UavtoolsError, OSError):
                continue
            if link is not None:
                names += [n for n in link.interface.inputs.names if n not in names]
    return [n for n in names if n not in FIELD_UNITS and n.isidentifier()]


def add_target_options(p: argparse.ArgumentParser, input_names: Sequence[str],
                       replace: Optional[Mapping[str, Mapping[str, Any]]] = None) -> None:
    """The trim target options: every flight field (``--V_s``, ``--gamma``, ...) and an option
    per aircraft input (``--throttle``, ...).

    Parameters
    ----------
    p : argparse.ArgumentParser
    input_names : sequence of str
        The inputs of the aircraft in the root (:func:`root_input_names`).
    replace : mapping of str to mapping, optional
        A flight field's ``add_argument`` settings that differ from a single target value (e.g.
        ``sweep``'s ``--V_s``, a list of airspeeds: ``{"V_s": {"type": ..., "help": ...,
        "default": ...}}``).
    """
    replace = replace or {}
    group = p.add_argument_group(
        "trim target (UMN trim_UAV fields and the aircraft's inputs; SI units and radians, or with a "
        "unit of the field, e.g. 5deg, 20deg/s, 33kt, 300ft; 'none' frees a defaulted field; write "
        "negative values as --gamma=-3deg)")
    for name, unit in FIELD_UNITS.items():
        settings = {"type": quantity_type(name, unit), "default": argparse.SUPPRESS, "metavar": "X",
                    "help": f"{name} [{unit}]", **replace.get(name, {})}
        group.add_argument(f"--{name}", **settings)
    for name in input_names:
        group.add_argument(f"--{name}", dest=f"{_INPUT_DEST}{name}", default=argparse.SUPPRESS, metavar="X",
                           help=f"input {name} (in its unit: rad for surfaces, 1 for a throttle)")
    group.add_argument("--engine-throttle", action="append", default=[], metavar="I=X",
                       help="engine I's own throttle of a multi-engine aircraft (repeatable; engine "
                            "I's command is --throttle plus it): --engine-throttle 1=0 trims with "
                            "engine 1 at idle, the ganged throttle held at 0 and the other engines' "
                            "throttles free (the UMN rule for combined inputs)")
    from ..trimming.solver import DEFAULT_TIME_LIMIT_S
    p.add_argument("--time-limit", type=time_limit_type, default=DEFAULT_TIME_LIMIT_S, metavar="S",
                   help=f"give the trim up after S seconds of CPU time, its diagnosis included (default "
                        f"{DEFAULT_TIME_LIMIT_S:g}; 'none': no limit)")


def time_limit_type(text: str) -> Optional[float]:
    """argparse type of ``--time-limit``: a time > 0 s, at most a day, or ``none``."""
    if text.strip().lower() == "none":
        return None
    return positive_time_type("--time-limit", 86400.0)(text)


#: the option of each plant field an error may name, for every command with the plant options
PLANT_FIELD_OPTIONS = {"terrain_elevation_m": "--terrain-elevation"}


def target_field_options() -> dict:
    """The option of each trim target's flight field (``--h`` for ``h``), for every command that
    takes a target."""
    from ..trimming.target import FLIGHT_FIELDS
    return {name: f"--{name}" for name in FLIGHT_FIELDS}


def add_plant_options(p: argparse.ArgumentParser) -> None:
    """``--root``, ``--planet``, ``--terrain-elevation``, ``--aero-parameter``, ``--fuel`` and
    ``--define``: the plant a command flies."""
    p.add_argument("--root", default=None,
                   help="JSBSim root (default: the built-in aircraft; 'jsbsim' = the data in the jsbsim wheel)")
    p.add_argument("--planet", choices=PLANETS, default="flat",
                   help="flat: non-rotating sphere, WGS84 normal gravity of the origin along the "
                        "vertical (UMN flat Earth, default); wgs84: rotating Earth; fdc: Delft FDC's "
                        "non-rotating Earth, g = 9.80665 (Re/(Re+H))^2, with no ground (h is the "
                        "height above sea level, FDC's H)")
    add_terrain_option(p)
    p.add_argument("--aero-parameter", action="append", default=[], metavar="NAME=VALUE",
                   help="set a runtime parameter of the aerodynamic model first (repeatable; "
                        "FASER: AsymmetryOn, J_input, J_from_propeller)")
    p.add_argument("--fuel", type=quantity_type("--fuel", "kg", False, 0.0), default=None,
                   metavar="MASS", help="fuel on board, kg or with a unit (e.g. 2kg, 1500g); the "
                                        "mass, CG and inertia follow it (aircraft with fuel: Aerosonde)")
    p.add_argument("--define", action="append", default=[], metavar="PROP=VALUE",
                   help="give a property the aircraft reads but neither it nor JSBSim defines (one "
                        "FlightGear sets, e.g. /controls/flight/wing-fold=0) a value (repeatable)")


def add_terrain_option(p: argparse.ArgumentParser) -> None:
    """``--terrain-elevation M``: the ground's height above sea level."""
    from ..fdm.session import TERRAIN_ELEVATION_RANGE_M
    p.add_argument("--terrain-elevation", type=quantity_type("--terrain-elevation", "m", False,
                                                             *TERRAIN_ELEVATION_RANGE_M),
                   default=0.0, metavar="HEIGHT",
                   help="the ground's height above sea level, m or with a unit (e.g. 300m, 1000ft; "
                        "-500 m to 9000 m, default 0); h is the height above it. Not on the fdc "
                        "planet, which has no ground")


def plant_from(args: argparse.Namespace):
    """The open plant of the command (aircraft, ``--root``, ``--planet``) with its ``--fuel`` and
    ``--aero-parameter`` settings applied."""
    from ..fdm import open_plant
    plant = open_plant(args.aircraft, args.root, args.planet, define=definitions_from(args),
                       terrain_elevation_m=getattr(args, "terrain_elevation", 0.0))
    if getattr(args, "fuel", None) is not None:
        plant.set_fuel_mass_kg(args.fuel)
    for item in getattr(args, "aero_parameter", []):
        name, sep, text = item.partition("=")
        if not sep:
            raise InputError(f"--aero-parameter must be NAME=VALUE with a number, got {item!r}")
        value = parse_quantity(text, "1", f"--aero-parameter {name.strip()}")
        try:
            plant.set_aero_parameter(name.strip(), value)
        except UavtoolsError as exc:
            raise InputError(f"{exc}", field="--aero-parameter") from None
    return plant


def definitions_from(args: argparse.Namespace) -> Optional[dict]:
    """The ``--define PROP=VALUE`` options as a mapping (None without any)."""
    out = {}
    for item in getattr(args, "define", []) or []:
        name, sep, text = item.partition("=")
        if not sep or not name.strip():
            raise InputError(f"must be PROP=VALUE with a number, got {item!r}", field="--define")
        out[name.strip()] = parse_quantity(text, "1", f"--define {name.strip()}")
    return out or None


def target_from(args: argparse.Namespace, plant) -> dict:
    """The trim target of the options: flight fields as parsed, inputs in the aircraft's units."""
    target = {name: getattr(args, name) for name in FIELD_UNITS if hasattr(args, name)}
    for key, text in vars(args).items():
        if key.startswith(_INPUT_DEST):
            name = key[len(_INPUT_DEST):]
            unit = plant.inputs[name].unit if name in plant.inputs else "1"
            target[name] = parse_quantity(text, unit, f"--{name}", allow_free=True)
    for item in getattr(args, "engine_throttle", []):
        target.update([engine_throttle_target(item, plant)])
    return target


def engine_throttle_target(item: str, plant) -> tuple[str, Optional[float]]:
    """``--engine-throttle I=X`` as the target field ``throttle[I]`` and its value."""
    from ..fdm.input_properties import engine_throttle
    index, sep, text = item.partition("=")
    engines = len(plant.registry.commands)       # each engine's throttle command (input_properties)
    allowed = (f"I is an engine of {plant.aircraft}: 0..{engines - 1}" if engines else
               f"{plant.aircraft} has {'one engine: use --throttle' if 'throttle' in plant.inputs else 'no engine'}")
    if not sep or not index.strip().isdigit():
        raise InputError(f"must be I=X (an engine number and its throttle), got {item!r}; {allowed}",
                         field="--engine-throttle")
    name = engine_throttle(int(index))
    if name not in plant.inputs:
        raise InputError(f"no engine {int(index)}: {allowed}", field="--engine-throttle")
    return name, parse_quantity(text, "1", f"--engine-throttle {index.strip()}", allow_free=True)


class NoTrim(Exception):
    """The target of a command has no trim; the message is already printed (exit status 3)."""


def trim_for(args: argparse.Namespace, plant, json_best: bool = False):
    """Trim to the command's target options; on failure print the reason (and with ``json_best``
    the best point as JSON on stdout) and raise :class:`NoTrim`."""
    from ..trimming import TrimError, trim
    from ..trimming.solver import DEFAULT_TIME_LIMIT_S
    try:
        return trim(plant, target_from(args, plant), tolerance=getattr(args, "tolerance", 1e-9),
                    time_limit_s=getattr(args, "time_limit", DEFAULT_TIME_LIMIT_S))
    except TrimError as exc:
        if json_best:
            print_json({**exc.best.to_dict(), "error": str(exc)})
        print(f"uavtools: error: {exc}", file=sys.stderr)
        raise NoTrim from None


@contextlib.contextmanager
def trim_error_exits():
    """Around a run that trims first: a TrimError prints its reason and raises :class:`NoTrim`."""
    from ..trimming import TrimError
    try:
        yield
    except TrimError as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        raise NoTrim from None


def run_exit_status(log) -> int:
    """The exit status of a run's log: 0 if it completed, else its message on stderr and 4 for a
    divergence (:data:`~uavtools.errors.EXIT_DIVERGED`) or 3 for any other early stop."""
    if log.status == "completed":
        return 0
    print(f"uavtools: error: {log.message}", file=sys.stderr)
    return _RUN_EXIT.get(log.status, EXIT_NO_TRIM)


# --- the environment --------------------------------------------------------------------------------

def add_environment_options(p: argparse.ArgumentParser) -> None:
    """``--wind-speed``, ``--wind-from``, ``--gust``, ``--gust-start``, ``--gust-length``,
    ``--turbulence``."""
    from ..environment import MAX_TURBULENCE_WIND20_MPS
    from ..environment.winds import MAX_GUST_LENGTH_M, MAX_WIND_MPS
    p.add_argument("--wind-speed", type=quantity_type("--wind-speed", "m/s", False, 0.0, MAX_WIND_MPS),
                   default=0.0, help=f"steady wind, m/s (0..{MAX_WIND_MPS:g})")
    p.add_argument("--wind-from", type=quantity_type("--wind-from", "rad", False, -2 * math.pi, 2 * math.pi),
                   default=0.0, help="direction the wind blows from, rad (or e.g. 30deg)")
    p.add_argument("--gust", type=quantity_type("--gust", "m/s", False, -MAX_WIND_MPS, MAX_WIND_MPS),
                   nargs=3, metavar=("U", "V", "W"), help="1-cosine gust on the body axes, m/s")
    p.add_argument("--gust-start", type=quantity_type("--gust-start", "s", False, 0.0), default=1.0,
                   help="gust start, s (within the run; default 1)")
    p.add_argument("--gust-length", type=quantity_type("--gust-length", "m", False, 0.0, MAX_GUST_LENGTH_M),
                   default=10.0, help="gust length, m (default 10)")
    p.add_argument("--turbulence", type=quantity_type("--turbulence", "m/s", False, 0.0,
                                                      MAX_TURBULENCE_WIND20_MPS),
                   default=0.0, help="Dryden: wind speed at 20 ft, m/s (MIL-F-8785C: light 7.7, "
                                     f"moderate 15.4, severe 23.2; at most {MAX_TURBULENCE_WIND20_MPS:g})")


def environment_from(args: argparse.Namespace):
    """The Environment of the ``--wind-speed``/``--wind-from``, ``--gust`` and ``--turbulence``
    options."""
    from ..environment import DiscreteGust, Environment, SteadyWind, Turbulence
    return Environment(
        wind=SteadyWind(args.wind_speed, args.wind_from) if args.wind_speed else None,
        gust=DiscreteGust(args.gust_start, (args.gust_length,) * 3, tuple(args.gust)) if args.gust else None,
        turbulence=Turbulence(args.turbulence) if args.turbulence else None)


def name_values(items: Sequence[str], option: str, units: Mapping[str, str]) -> dict:
    """``NAME=VALUE`` options as {name: SI value} (a value may carry a unit of the name's field)."""
    out = {}
    for item in items:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise InputError(f"{item!r} must be NAME=VALUE", field=option)
        out[name] = parse_quantity(text, units.get(name, "1"), f"{option} {name}")
    return out
