"""The ``uavtools`` command line: sub-commands over the describe -> generate -> run pipeline.

Every command that produces numbers takes ``--json`` (one JSON object on stdout, SI units, radians).
Errors go to stderr as one line; the exit status is 2 for bad input (a description field, an option,
a trim target), 3 for a target with no trim within the limits, 1 for any other failure uavtools
detects (an aircraft JSBSim cannot load, a file that cannot be written), 130 on Ctrl-C. Anything else
is a bug and shows its traceback.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
from pathlib import Path
from typing import Optional, Sequence

from . import __version__, strict_json
from .errors import EXIT_BAD_INPUT, EXIT_FAILURE, EXIT_INTERRUPTED, EXIT_NO_TRIM, UavtoolsError
from .quantities import parse_quantity
from .validate import real_number, whole_number

__all__ = ["main"]

#: SI unit of every flight field of a trim target
_FIELD_UNITS = {"V_s": "m/s", "alpha": "rad", "beta": "rad", "gamma": "rad", "phi": "rad",
                "theta": "rad", "psi": "rad", "phidot": "rad/s", "thetadot": "rad/s", "psidot": "rad/s",
                "p": "rad/s", "q": "rad/s", "r": "rad/s", "h": "m"}
#: the inputs JSBSim's stock aircraft have (uavtools.fdm.controls), always options
_STANDARD_INPUTS = ("throttle", "elevator", "rudder", "aileron", "flap")
_PLANETS = ("flat", "wgs84", "fdc")
#: the API field an error message starts with -> the option of the command that sets it
_FIELD_OPTIONS = {
    "simulate": {"duration": "--time", "inputs": "--doublet", "env.gust": "--gust-start",
                 "doublet start": "--doublet-start", "doublet duration": "--doublet-duration",
                 "doublet amplitude": "--doublet", "tolerance": "--tolerance"},
    "doublet": {"run_time": "--time", "start": "--start", "duration": "--duration",
                "amplitude": "--amplitude", "surface": "--surface", "tolerance": "--tolerance"},
    "trim": {"tolerance": "--tolerance"},
    "linearize": {"tolerance": "--tolerance", "relative_step": "--step"},
    "sweep": {"speeds": "--V_s"},
    "pil": {"duration": "--time", "env.gust": "--gust-start", "references": "--reference"},
    "sil": {"duration": "--time", "controller_rate": "--controller-rate", "env.gust": "--gust-start",
            "references": "--reference", "tolerance": "--tolerance"},
}


def _print_json(obj) -> None:
    """One strict JSON object on stdout (NaN and infinities as null)."""
    print(strict_json.dumps(obj))


def _descriptions(args) -> list:
    from .describe import builtin_descriptions, load_description
    if args.description:
        return [load_description(p, variant=v) for p in args.description
                for v in ([None] + list(args.variant or []))]
    return builtin_descriptions()


def _cmd_build(args) -> int:
    from .generate import build
    report = build(args.out, _descriptions(args))
    if args.json:
        _print_json({"root": str(report.root), "aircraft": list(report.aircraft),
                     "files": [{"path": p, "bytes": n} for p, n in report.files],
                     "changed": list(report.changed), "removed": list(report.removed)})
    else:
        print(f"JSBSim root: {report.root}")
        print(f"aircraft:    {', '.join(report.aircraft)}")
        width = max(len(p) for p, _ in report.files)
        for path, size in report.files:
            mark = "written" if path in report.changed else "unchanged"
            print(f"  {path:<{width}}  {size:>8} B  {mark}")
        for path in report.removed:
            print(f"  {path}  removed (an earlier build wrote it, this one does not)")
    return 0


def _cmd_import(args) -> int:
    from .describe import importer
    if args.source == "derivatives":
        description, derivatives = importer.import_derivatives(args.file, args.base, args.output, args.name,
                                                               force=args.force,
                                                               accept_inconsistent=args.accept_inconsistent)
        read = {n: d.value for n, d in derivatives.items()}
        extra = {}
    else:
        description, case = importer.import_datcom(args.file, args.base, args.output, args.name,
                                                   args.mach, args.derivatives, force=args.force)
        read = {}
        extra = {"mach": case.mach, "alpha_rad": [math.radians(a) for a in case.alpha_deg],
                 "control": dict(case.control), "filled": list(case.filled)}
    built = None
    if args.build is not None:
        from .generate import build
        built = build(args.build, [description]).root
    if args.json:
        _print_json({"aircraft": description.name, "description": str(args.output),
                     "base": args.base, "derivatives_per_rad": read, **extra,
                     "built": str(built) if built else None})
    else:
        print(f"aircraft {description.name}: {args.output} written (base {args.base})")
        from .describe.derivatives import DERIVATIVES
        for name, value in read.items():
            print(f"  {name:<12} {value:>12.6g}{' per rad' if DERIVATIVES[name].per_angle else ''}")
        if extra:
            print(f"  DATCOM Mach {extra['mach']:g}, {len(extra['alpha_rad'])} angles of attack")
            for item in extra["filled"]:
                print(f"  blank in DATCOM, nearest alpha used: {item}")
        if built:
            print(f"JSBSim files in {built}: uavtools trim {description.name} --root {built}")
        else:
            print(f"next: uavtools build --description {args.output} --out ROOT; "
                  f"uavtools trim {description.name} --root ROOT")
    return 0


def _cmd_check(args) -> int:
    from .check import check_aircraft
    results = check_aircraft(args.aircraft or None, root=args.root, schema_dir=args.schema_dir,
                             planet=args.planet)
    ok = all(r.ok for r in results)
    if args.json:
        _print_json({"ok": ok, "aircraft": [r.as_dict() for r in results]})
    else:
        for r in results:
            status = "ok" if r.ok else "FAILED"
            print(f"{r.aircraft}: {status}")
            if r.mass_kg is not None:
                print(f"  mass {r.mass_kg:.4f} kg, Ixx {r.inertia_kgm2[0][0]:.5f}, Iyy "
                      f"{r.inertia_kgm2[1][1]:.5f}, Izz {r.inertia_kgm2[2][2]:.5f}, "
                      f"J13 {r.inertia_kgm2[0][2]:+.5f} kg m^2")
            else:
                print("  not loaded")
            print(f"  schema: {r.schema}")
            for problem in r.problems:
                print(f"  problem: {problem}")
    return 0 if ok else 1


#: the state sets of ``linearize`` and ``xdot`` (:mod:`uavtools.state_sets`)
STATE_SET_CHOICES = ("umn", "fdc", "aerosim")
STATE_SET_HELP = ("umn: phi theta psi p q r u v w Xe Ye Ze (+ engine_speed); fdc: V alpha beta p q r psi "
                  "theta phi xe ye H; aerosim: the umn states with h = -Ze and Omega (the AeroSim "
                  "models: longitudinal u w q theta h Omega, lateral v p r phi psi); default: the "
                  "aircraft's")


def _quantity_type(field: str, unit: str, allow_free: bool = True, low: float = -math.inf,
                   high: float = math.inf, low_open: bool = False):
    """argparse type: a number in ``unit`` or with a unit of its dimension (or ``none``), within
    ``low..high``."""
    def convert(text: str):
        try:
            value = parse_quantity(text, unit, field, allow_free=allow_free)
            return value if value is None else real_number(field, value, low=low, high=high,
                                                           low_open=low_open, unit=unit)
        except UavtoolsError as exc:      # argparse puts "argument --FIELD: " in front
            raise argparse.ArgumentTypeError(str(exc).removeprefix(f"{field}: ")) from None
    convert.__name__ = f"{field} [{unit}]"
    return convert


def _whole_type(field: str, low: int, high: int):
    """argparse type: a whole number in ``low..high``."""
    def convert(text: str) -> int:
        try:
            return whole_number(field, int(text.strip()), low=low, high=high)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a whole number in {low}..{high}, "
                                             f"not {text!r}") from None
    convert.__name__ = field
    return convert


def _root_input_names(argv: Sequence[str]) -> list[str]:
    """Input names of every aircraft in the JSBSim root the command line names (their interface
    files), plus JSBSim's standard ones: each becomes a ``--NAME`` trim target option."""
    from .describe.interface import AircraftInterface
    from .layout import INTERFACE_FILE, MAX_INTERFACE_BYTES, default_root
    root = None
    for i, token in enumerate(argv):
        if token == "--root" and i + 1 < len(argv):
            root = argv[i + 1]
        elif token.startswith("--root="):
            root = token.split("=", 1)[1]
    folder = Path(root) if root not in (None, "jsbsim") else (default_root() if root is None else None)
    names = list(_STANDARD_INPUTS)
    if folder is not None and (folder / "aircraft").is_dir():
        for path in sorted((folder / "aircraft").glob(f"*/{INTERFACE_FILE}")):
            try:
                if not path.is_file() or path.stat().st_size > MAX_INTERFACE_BYTES:
                    continue        # not read here: the plant reports it when it is opened
                content = json.loads(path.read_text(encoding="utf-8"))
                interface = AircraftInterface.from_dict(content["interface"])
            except (OSError, ValueError, KeyError, TypeError):
                continue        # the plant reports a broken interface file when it is opened
            names += [n for n in interface.inputs.names if n not in names]
    return [n for n in names if n not in _FIELD_UNITS and n.isidentifier()]


def _add_target_options(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    group = p.add_argument_group(
        "trim target (UMN trim_UAV fields and the aircraft's inputs; SI units and radians, or with a "
        "unit of the field, e.g. 5deg, 20deg/s, 33kt, 300ft; 'none' frees a defaulted field; write "
        "negative values as --gamma=-3deg)")
    for name, unit in _FIELD_UNITS.items():
        group.add_argument(f"--{name}", type=_quantity_type(name, unit), default=argparse.SUPPRESS,
                           metavar="X", help=f"{name} [{unit}]")
    for name in input_names:
        group.add_argument(f"--{name}", dest=f"input:{name}", default=argparse.SUPPRESS, metavar="X",
                           help=f"input {name} (in its unit: rad for surfaces, 1 for a throttle)")
    p.add_argument("--root", default=None,
                   help="JSBSim root (default: the built-in aircraft; 'jsbsim' = the data in the jsbsim wheel)")
    p.add_argument("--planet", choices=_PLANETS, default="flat",
                   help="flat: non-rotating sphere, WGS84 normal gravity of the origin along the "
                        "vertical (UMN flat Earth, default); wgs84: rotating Earth; fdc: Delft FDC's "
                        "non-rotating Earth, g = 9.80665 (Re/(Re+H))^2")
    p.add_argument("--aero-parameter", action="append", default=[], metavar="NAME=VALUE",
                   help="set a runtime parameter of the aerodynamic model first (repeatable; "
                        "FASER: AsymmetryOn, J_input, J_from_propeller)")
    p.add_argument("--fuel", type=_quantity_type("--fuel", "kg", False, 0.0), default=None,
                   metavar="MASS", help="fuel on board, kg or with a unit (e.g. 2kg, 1500g); the "
                                        "mass, CG and inertia follow it (aircraft with fuel: Aerosonde)")


def _plant_for(args):
    """The open plant of the command, with the ``--aero-parameter`` settings applied."""
    from .errors import InputError
    from .fdm import open_plant
    plant = open_plant(args.aircraft, args.root, args.planet)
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
            raise InputError(f"--aero-parameter: {exc}") from None
    return plant


def _target_from(args, plant) -> dict:
    """The trim target of the options: flight fields as parsed, inputs in the aircraft's units."""
    target = {name: getattr(args, name) for name in _FIELD_UNITS if hasattr(args, name)}
    for key, text in vars(args).items():
        if key.startswith("input:"):
            name = key[len("input:"):]
            unit = plant.inputs[name].unit if name in plant.inputs else "1"
            target[name] = parse_quantity(text, unit, f"--{name}", allow_free=True)
    return target


class _NoTrim(Exception):
    """The target of a command has no trim; the message is already printed."""


def _trim_for(args, plant, json_best: bool = False):
    """Trim to the command's target options; on failure print the reason and raise _NoTrim."""
    from .trimming import TrimError, trim
    try:
        return trim(plant, _target_from(args, plant), tolerance=getattr(args, "tolerance", 1e-9))
    except TrimError as exc:
        if json_best:
            _print_json({**exc.best.to_dict(), "error": str(exc)})
        print(f"uavtools: error: {exc}", file=sys.stderr)
        raise _NoTrim from None


@contextlib.contextmanager
def _trim_error_exits():
    """Around a run that trims first: a TrimError prints its reason and exits 3 (_NoTrim)."""
    from .trimming import TrimError
    try:
        yield
    except TrimError as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        raise _NoTrim from None


def _cmd_trim(args) -> int:
    result = _trim_for(args, _plant_for(args), json_best=args.json)
    if args.mat:
        result.save_mat(args.mat)
    if args.ic:
        result.write_initial_condition(args.ic)
    if args.json:
        print(result.to_json())
    else:
        print(format_trim(result))
    return 0


def _cmd_linearize(args) -> int:
    from .linearization import linearize
    result = _trim_for(args, _plant_for(args))
    models = linearize(result, relative_step=args.step, state_set=args.state_set)
    if args.mat:
        models.save_mat(args.mat)
    if args.plot:
        from .linearization.plots import write_plots
        write_plots(models, args.plot)
    if args.json:
        print(models.to_json())
    else:
        print(format_trim(result))
        print()
        print(models.format())
    return 0


def _speed_range(text: str) -> list:
    """``12:30:1`` (start:stop:step, inclusive) or ``12,15,17`` -> list of speeds (m/s, or each
    with a unit of speed); at most MAX_SWEEP_POINTS of them, each in (0, 340] m/s."""
    from .simulation.workflows import MAX_SWEEP_POINTS
    from .trimming.target import MAX_AIRSPEED_MPS
    hint = "give start:stop:step (e.g. 12:30:1) or a list 12,15,17 in m/s"

    def speed(part: str) -> float:
        value = parse_quantity(part, "m/s", "--V_s")
        return real_number("--V_s", value, low=0.0, low_open=True, high=MAX_AIRSPEED_MPS, unit="m/s")
    try:
        if ":" in text:
            parts = text.split(":")
            if len(parts) != 3:
                raise argparse.ArgumentTypeError(f"--V_s: {text!r}: {hint}")
            start, stop = speed(parts[0]), speed(parts[1])
            step = real_number("--V_s step", parse_quantity(parts[2], "m/s", "--V_s step"), low=0.0,
                               low_open=True, unit="m/s")
            if stop < start:
                raise argparse.ArgumentTypeError(f"--V_s: {text!r}: stop below start; {hint}")
            count = math.floor((stop - start) / step + 1e-9) + 1
            if count > MAX_SWEEP_POINTS:
                raise argparse.ArgumentTypeError(
                    f"--V_s: {text!r} is {count:.4g} airspeeds; a sweep has at most {MAX_SWEEP_POINTS} "
                    "(each is a trim and a linearization): give a larger step")
            return [start + i * step for i in range(int(count))]
        speeds = [speed(x) for x in text.split(",")]
        if len(speeds) > MAX_SWEEP_POINTS:
            raise argparse.ArgumentTypeError(f"--V_s: {len(speeds)} airspeeds; at most {MAX_SWEEP_POINTS}")
        return speeds
    except UavtoolsError as exc:
        raise argparse.ArgumentTypeError(f"{exc}; {hint}") from None


def _cmd_doublet(args) -> int:
    from .simulation.workflows import doublet_response
    from .trimming import TrimError
    plant = _plant_for(args)
    if args.surface is None:
        args.surface = plant.registry.by_role("pitch") or plant.input_names[0]
    if args.surface not in plant.inputs:
        from .errors import InputError
        raise InputError(f"--surface: {args.surface!r} is not an input of {plant.aircraft}; its "
                         f"inputs: {', '.join(plant.input_names)}")
    amplitude = parse_quantity(args.amplitude, plant.inputs[args.surface].unit, "--amplitude")
    try:
        response = doublet_response(plant, _target_from(args, plant), surface=args.surface,
                                    amplitude=amplitude, start=args.start, duration=args.duration,
                                    run_time=args.time)
    except TrimError as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        return EXIT_NO_TRIM
    if args.plot:
        response.write_plots(args.plot)
    if args.csv:
        response.log.save_csv(args.csv)
    if args.json:
        _print_json(response.to_dict())
    else:
        print(f"{response.surface} doublet on {response.trim.aircraft} at V_s "
              f"{response.trim.state['V_s']:.4g} m/s: largest |linear - nonlinear| / peak")
        for model, errors in response.errors.items():
            print(f"  {model:<13} " + "  ".join(f"{o} {100 * e:5.2f} %" for o, e in errors.items()))
    return 0


def _cmd_sweep(args) -> int:
    from .simulation.workflows import airspeed_sweep
    plant = _plant_for(args)
    target = {k: v for k, v in _target_from(args, plant).items() if k != "V_s"}
    result = airspeed_sweep(plant, args.V_s, target=target,
                            progress=None if not args.json else False)
    if args.plot:
        result.write_plots(args.plot)
    if args.json:
        _print_json(result.to_dict())
    else:
        thrust, pitch = result.roles.get("thrust"), result.roles.get("pitch")
        print(f"{'V_s':>6} {'alpha deg':>10} {thrust or '-':>9} {(pitch or '-') + ' deg':>13}  "
              "modes (wn rad/s, zeta)")
        for row in result.rows:
            if not row["ok"]:
                print(f"{row['V_s']:6.2f}  no trim: {row['error'].split(':', 1)[-1].strip()[:70]}")
                continue
            modes = ", ".join(f"{n} {m['wn']:.3g}/{m['zeta']:.2f}" for n, m in sorted(row["modes"].items()))
            print(f"{row['V_s']:6.2f} {math.degrees(row['alpha']):10.3f} "
                  f"{row.get(thrust, math.nan):9.4f} {math.degrees(row.get(pitch, math.nan)):13.3f}  "
                  f"{modes}")
        print(f"{len(result.rows)} points in {result.wall_time_s:.3g} s ({result.points_per_second:.4g} "
              f"points/s, {result.evaluations / len(result.rows):.3g} JSBSim evaluations a point)")
    return 0 if any(r["ok"] for r in result.rows) else EXIT_NO_TRIM


def _cmd_campaign(args) -> int:
    from .campaigns import campaign, describe_parameters
    if args.parameters:
        rows = describe_parameters()
        if args.json:
            _print_json({"parameters": rows})
        else:
            for r in rows:
                print(f"  {r['name']:<26} {r['stage']:<12} {r['unit'] or '-':<8} {r['description']}")
        return 0
    if args.spec is None:
        from .errors import InputError
        raise InputError("SPEC: give the campaign specification (a TOML file), or --parameters")
    out = args.out if args.out is not None else Path(f"{args.spec.stem}-results")
    try:
        result = campaign(args.spec, out, workers=args.workers, dask=args.dask, resume=args.resume,
                          allow_code=args.allow_code,
                          progress=False if args.json else None, plots=not args.no_plots)
    except KeyboardInterrupt:
        print(f"uavtools: interrupted; the finished cases are recorded in {out}: finish with "
              f"'uavtools campaign {args.spec} --out {out} --resume'", file=sys.stderr)
        return EXIT_INTERRUPTED
    summary = result.summary()
    if args.json:
        _print_json(result.to_dict())
    else:
        print(f"campaign {result.spec.name}: {result.spec.case_count} {result.spec.kind} cases, "
              f"{result.ran} run now in {result.wall_time_s:.3g} s ({result.cases_per_second:.3g} cases/s, "
              f"{result.executor}, {result.workers} worker{'s' if result.workers > 1 else ''})")
        print("  status: " + ", ".join(f"{k} {v}" for k, v in sorted(summary["status"].items())))
        print(f"  {'result (ok cases, SI)':<40} {'mean':>11} {'std':>11} {'min':>11} {'max':>11}")
        for name, m in summary["metrics"].items():
            print(f"  {name:<40} {m['mean']:>11.5g} {m['std']:>11.5g} {m['min']:>11.5g} {m['max']:>11.5g}")
        print(f"  records, results.parquet, summary.json and plots in {result.folder}")
    if result.missing:
        print(f"uavtools: error: {len(result.missing)} cases not run ({'; '.join(result.reasons) or 'interrupted'}); "
              f"run again with --resume", file=sys.stderr)
        return EXIT_FAILURE
    statuses = summary["status"]
    if result.records and not statuses.get("ok"):
        worst = max((k for k in statuses if k != "ok"), key=statuses.get)
        reason = next((r.get("reason") for r in result.records if r.get("status") == worst and r.get("reason")), "")
        print(f"uavtools: error: every case failed ({', '.join(f'{k} {v}' for k, v in sorted(statuses.items()))})"
              + (f"; the first {worst}: {reason}" if reason else ""), file=sys.stderr)
        return EXIT_FAILURE
    return 0


def _cmd_pil(args) -> int:
    from .control.references import combine, parse_reference
    from .pil import parse_link, run_pil
    parse_link(args.link)                       # a bad --link fails before the trim
    plant = _plant_for(args)
    references = combine(parse_reference(text) for text in args.reference) if args.reference else None
    if not args.json:
        print(f"waiting for the flight software on {args.link} (e.g. 'uavtools flightcode --link "
              f"{args.link}')", file=sys.stderr)
    with _trim_error_exits():
        result = run_pil(plant, args.link, wire=args.wire, target=_target_from(args, plant),
                         references=references, duration=args.time, env=_environment(args), seed=args.seed,
                         frame_rate=args.frame_rate, paced=not args.lockstep,
                         sensor_delay_frames=args.sensor_delay, failsafe_after_s=args.failsafe_after,
                         failsafe_throttle=args.failsafe_throttle, connect_timeout_s=args.connect_timeout,
                         mavlink_channels=_mavlink_channels(args.mavlink_channels),
                         allow_reconnect=args.allow_reconnect)
    if args.csv:
        result.log.save_csv(args.csv)
    if args.json:
        _print_json(result.to_dict())
    else:
        link = result.link
        print(f"{result.trim.aircraft} PIL over {args.link} ({result.wire}, "
              f"{'paced' if result.paced else 'lock-step'}): {result.log.status} {result.log.message} "
              f"({len(result.log)} frames)")
        print(f"  sensor packets {link['sensor_packets']}, commands answered {link['commands_answered']}, "
              f"lost {link['commands_lost']}, late {link['commands_late']}, out of order "
              f"{link['commands_out_of_order']}, rejected {sum(link['packets_rejected'].values())}")
        lat, late = link["latency_s"], link["frame_lateness_s"]
        print(f"  loop latency ms: median {lat['median'] * 1e3:.3f}, p99 {lat['p99'] * 1e3:.3f}, max "
              f"{lat['max'] * 1e3:.3f}; frame lateness ms: p99 {late['p99'] * 1e3:.3f}, max "
              f"{late['max'] * 1e3:.3f}; frames late {link['frames_late']}")
        for e in link["events"]:
            print(f"  t = {e['t']:8.3f} s  {e['event']}")
    if result.log.status != "completed":
        print(f"uavtools: error: {result.log.message}", file=sys.stderr)
        return EXIT_NO_TRIM
    return 0


def _mavlink_channels(text):
    """``--mavlink-channels 0=aileron,1=elevator:-1,...`` -> {channel: (input, scale)}."""
    if text is None:
        return None
    from .errors import InputError
    out = {}
    for item in text.split(","):
        channel, sep, rest = item.partition("=")
        name, _, scale = rest.partition(":")
        try:
            index, factor = int(channel), float(scale) if scale else 1.0
        except ValueError:
            index, factor = -1, 0.0
        if not sep or not name or not 0 <= index < 16 or not math.isfinite(factor):
            raise InputError(f"--mavlink-channels: {item!r}: give CHANNEL=INPUT[:SCALE] with a channel "
                             "0..15, e.g. 0=aileron,1=elevator,2=rudder,3=throttle")
        out[index] = (name, factor)
    return out


def _cmd_flightcode(args) -> int:
    from .control.sil import controller_from
    from .pil.flightcode import serve_flightcode
    from .pil.links import parse_link
    address = parse_link(args.link)
    if args.build_board is not None:
        from .control.cbuild import board_program
        from .errors import InputError
        law = args.controller[:-2] if args.controller.endswith("-c") else args.controller
        if address.kind != "udp" or ":" in address.host:
            raise InputError("--build-board: the board program speaks UDP over IPv4; give --link "
                             "udp:HOST:PORT with an IPv4 host")
        program, parameters = board_program(law, args.build_board, args.aircraft)
        run = [str(program), address.host, str(address.port), str(parameters)]
        if args.json:
            _print_json({"program": str(program), "parameters": str(parameters), "run": run})
        else:
            print(f"built {program} with the {args.aircraft} gains in {parameters}; run it:\n  {' '.join(run)}")
        return 0
    controller = controller_from(args.controller, allow_code=args.allow_code)
    if not args.json:
        print(f"flight code {args.controller} on {address}: waiting for the simulation", file=sys.stderr)
    report = serve_flightcode(address, controller, idle_timeout_s=args.idle_timeout, on_configured=lambda c: print(
        f"flight code {args.controller}: configured by the simulation ({c.aircraft}, {1.0 / c.frame_period_s:g} Hz)",
        file=sys.stderr, flush=True))
    if args.json:
        _print_json(dict(report))
    else:
        print(f"flight code {args.controller}: {report['configs']} run(s), {report['answered']} sensor "
              f"packets answered, rejected {report['rejected'] or 'none'}; stopped: {report['reason']}")
    return 0


def _cmd_icd(args) -> int:
    from .fdm import open_plant
    from .simulation.icd import icd_rows, write_icd
    plant = open_plant(args.aircraft, args.root)
    paths = write_icd(args.out, plant)
    rows = icd_rows(plant)
    if args.json:
        _print_json({"aircraft": plant.aircraft, "files": [str(p) for p in paths],
                          "signals": rows})
    else:
        for row in rows:
            print(f"{row['index']:4d} {row['name']:<18} {row['unit']:<8} {row['description']}")
        print("written: " + ", ".join(str(p) for p in paths))
    return 0


def _cmd_inputs(args) -> int:
    from .fdm import open_plant
    plant = open_plant(args.aircraft, args.root, args.planet)
    specs = [c.spec for c in plant.inputs.values()]
    if args.json:
        _print_json({"aircraft": plant.aircraft, "inputs": [s.to_dict() for s in specs],
                          "surfaces": list(plant.registry.surfaces),
                          "state": list(plant.state_names), "outputs": list(plant.output_names)})
        return 0
    print(f"inputs of {plant.aircraft} (trim: held value unless targeted, or free):")
    for s in specs:
        drives = ", ".join(f"{a} {g:+g}" for a, g in s.drives.items()) or "-"
        trim = "free" if s.trim is None else f"{s.trim:g}"
        print(f"  {s.name:<11} {s.minimum:>9.4g} .. {s.maximum:<9.4g} {s.unit:<30} role "
              f"{s.role or '-':<7} trim {trim:<5} drives {drives}")
    print(f"state: {' '.join(plant.state_names)}")
    return 0


def _cmd_simulate(args) -> int:
    import numpy as np

    from .simulation import Doublet, simulate
    plant = _plant_for(args)
    result = _trim_for(args, plant)
    env = _environment(args)
    pace = None
    if args.flightgear:
        host, port = _host_port(args.flightgear, "--flightgear")
        plant.stream_flightgear(host, port, 50.0)
        pace = 1.0
        print(f"streaming FGNetFDM to {host}:{port} in real time; view it with: "
              f"{' '.join(_fgfs_command(plant.aircraft, port))}", file=sys.stderr)
    signal = None
    if args.doublet:
        name, text = args.doublet
        if name not in plant.inputs:
            from .errors import InputError
            raise InputError(f"--doublet: {name!r} is not an input of {plant.aircraft}; its inputs: "
                             f"{', '.join(plant.input_names)}")
        signal = Doublet(name, args.doublet_start, args.doublet_duration,
                         parse_quantity(text, plant.inputs[name].unit, "--doublet amplitude"))
    log = simulate(trim=result, plant=plant, inputs=signal, env=env, duration=args.time, seed=args.seed,
                   actuators=None if args.no_actuators else "default",
                   sensors=None if args.no_sensors else "default", pace=pace)
    if args.flightgear:
        plant.stop_output()
    if args.csv:
        log.save_csv(args.csv)
    if args.npz:
        log.save_npz(args.npz)
    summary = {k: {"min": float(np.min(log[k])), "max": float(np.max(log[k])), "final": float(log[k][-1])}
               for k in ("V_s", "alpha", "beta", "h", "phi", "theta", "q", "p", "r") if len(log)}
    if args.json:
        _print_json({"aircraft": result.aircraft, "status": log.status, "message": log.message,
                          "frames": len(log), "summary": summary})
    else:
        print(f"{result.aircraft}: {log.status} {log.message} ({len(log)} frames)")
        for k, v in summary.items():
            print(f"  {k:<6} min {v['min']:+.5g}  max {v['max']:+.5g}  final {v['final']:+.5g}")
    if log.status != "completed":
        print(f"uavtools: error: {log.message}", file=sys.stderr)
        return EXIT_NO_TRIM
    return 0


def _environment(args):
    """The Environment of the --wind-speed/--wind-from, --gust and --turbulence options."""
    from .environment import DiscreteGust, Environment, SteadyWind, Turbulence
    return Environment(
        wind=SteadyWind(args.wind_speed, args.wind_from) if args.wind_speed else None,
        gust=DiscreteGust(args.gust_start, (args.gust_length,) * 3, tuple(args.gust)) if args.gust else None,
        turbulence=Turbulence(args.turbulence) if args.turbulence else None)


def _cmd_sil(args) -> int:
    from .control.references import combine, parse_reference
    from .control.sil import loads_code, run_sil
    plant = _plant_for(args)
    references = combine(parse_reference(text) for text in args.reference) if args.reference else None
    run = dict(target=_target_from(args, plant), references=references, duration=args.time,
               env=_environment(args), seed=args.seed, controller_rate=args.controller_rate,
               sensor_delay_frames=args.sensor_delay, allow_code=args.allow_code)
    with _trim_error_exits():
        if args.allow_code and loads_code(args.controller):
            # a user library or module: in a child process, so that a crash in it is one line here
            result = _in_child(run_sil, (plant, args.controller), run, f"controller {args.controller!r}")
        else:
            result = run_sil(plant, args.controller, **run)
    log = result.log
    if args.csv:
        log.save_csv(args.csv)
    if args.npz:
        log.save_npz(args.npz)
    if args.plot:
        result.write_plots(args.plot)
    if args.json:
        _print_json(result.to_dict())
    else:
        print(f"{result.trim.aircraft} with {result.controller}: {log.status} {log.message} "
              f"({len(log)} frames, {len(log) / log.metadata['frame_rate_hz']:g} s)")
        print(f"  {'loop':<6} {'rms error':>10} {'max error':>10} {'rise s':>8} {'overshoot %':>12} {'settling s':>11}")
        for loop, m in result.metrics.items():
            scale = 180 / math.pi if loop in ("phi", "theta", "psi") else 1.0
            step = m["step"] or {}

            def show(v, fmt):
                return format(v, fmt) if v is not None else "-"
            print(f"  {loop:<6} {m['rms_error'] * scale:>10.4g} {m['max_error'] * scale:>10.4g} "
                  f"{show(step.get('rise_time_s'), '8.3f'):>8} {show(step.get('overshoot_pct'), '12.2f'):>12} "
                  f"{show(step.get('settling_time_s'), '11.3f'):>11}")
        print("  (angles in deg, h in m, ias in m/s; step metrics of each loop's first step)")
    if log.status != "completed":
        print(f"uavtools: error: {log.message}", file=sys.stderr)
        return EXIT_NO_TRIM
    return 0


def _in_child(function, args, kwargs, what: str):
    """``function(*args, **kwargs)`` in a forked child process; its result, its UavtoolsError as
    this process's, or one InputError line if the child died (a signal from user code)."""
    import multiprocessing
    import signal as signals

    from .errors import InputError
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)

    def child():
        import faulthandler
        faulthandler.disable()              # the parent's one line says it, not a stack dump
        try:
            send.send(("ok", function(*args, **kwargs)))
        except UavtoolsError as exc:
            send.send(("error", exc))
        except BaseException as exc:        # user code's own exception: one line in the parent
            send.send(("error", InputError(f"{what}: {type(exc).__name__}: {exc}")))
    process = context.Process(target=child, daemon=True)
    process.start()
    send.close()
    try:
        outcome = receive.recv()
    except EOFError:
        outcome = None
    process.join()
    if outcome is None:
        code = process.exitcode
        how = (f"signal {signals.Signals(-code).name}" if code is not None and code < 0 else f"exit status {code}")
        raise InputError(f"{what} crashed the run ({how}); nothing was written")
    kind, value = outcome
    if kind == "error":
        raise value
    return value


def _cmd_checkcases(args) -> int:
    from .checkcases import run_checkcases
    report = run_checkcases(args.aircraft or None, root=args.root, folder=args.folder, update=args.update)
    if args.json:
        _print_json(report.to_dict())
    else:
        if args.update:
            print("updated: " + ", ".join(report.updated))
            title = (f"{len(report.rows)} numbers changed from the stored cases by more than half "
                     "their tolerance")
        else:
            title = f"{report.checked} numbers checked"
        print(f"check cases: {title}; {'all within tolerance' if report.ok else 'FAILED'}")
        if report.rows:
            print(f"  {'aircraft':<14} {'case':<8} {'quantity':<34} {'stored':>15} {'now':>15} "
                  f"{'difference':>11} {'limit':>9}")
        for r in report.rows:
            def show(v, fmt):
                return format(v, fmt) if isinstance(v, float) else str(v)
            mark = "" if r["ok"] else "  <- beyond"
            print(f"  {r['aircraft']:<14} {r['case']:<8} {r['quantity']:<34} {show(r['stored'], '15.9g'):>15} "
                  f"{show(r['now'], '15.9g'):>15} {show(r['difference'], '11.2e'):>11} "
                  f"{show(r['limit'], '9.1e'):>9}{mark}")
    return 0 if (report.ok or args.update) else EXIT_FAILURE


def _name_values(items, field: str, units: dict) -> dict:
    """``NAME=VALUE`` options as {name: SI value} (a value may carry a unit of the name's field)."""
    out = {}
    for item in items:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep or not name:
            from .errors import InputError
            raise InputError(f"{field}: {item!r} must be NAME=VALUE")
        out[name] = parse_quantity(text, units.get(name, "1"), f"{field} {name}")
    return out


def _cmd_xdot(args) -> int:
    from .fdm import open_plant
    from .state import UNITS
    from .state_derivatives import derivatives
    from .state_sets import AEROSIM_UNITS, FDC_UNITS
    plant = open_plant(args.aircraft, args.root, args.planet)
    state = _name_values(args.state, "--state", {**UNITS, **FDC_UNITS, **AEROSIM_UNITS})
    inputs = _name_values(args.inputs, "--inputs", {n: c.unit for n, c in plant.inputs.items()})
    result = derivatives(plant, state, inputs, state_set=args.state_set)
    if args.json:
        _print_json(result)
        return 0
    print(f"state derivatives of {result['aircraft']} ({result['state_set']} state set, SI, rad):")
    for (name, value), (dname, dvalue) in zip(result["state"].items(), result["derivatives"].items()):
        print(f"  {name:<13} {value:>16.9g}   {dname:<17} {dvalue:>16.9g}")
    print("inputs: " + ", ".join(f"{k} = {v:g}" for k, v in result["inputs"].items()))
    return 0


def _cmd_script(args) -> int:
    from .simulation.jsbsim_script import make_script, parse_signal, write_project_scripts
    if args.catalog:
        paths = write_project_scripts(args.out_folder, root=args.root)
        if args.json:
            _print_json({"written": [str(p) for p in paths]})
        else:
            print("written: " + ", ".join(p.name for p in paths))
        return 0
    from .errors import InputError
    if args.output is None:
        raise InputError("-o: give the script file to write (NAME.xml), or --catalog")
    if getattr(args, "fuel", None) is not None:
        raise InputError("--fuel: a JSBSim script starts with the aircraft's load-time fuel (its "
                         "description's mass_properties.fuel.initial); build a description with "
                         "another initial fuel for another")
    from .fdm import open_plant
    plant = open_plant(args.aircraft, args.root, "wgs84")
    units = {n: c.unit for n, c in plant.inputs.items()}
    signals = [parse_signal("doublet", t, units) for t in args.doublet] + \
              [parse_signal("step", t, units) for t in args.step]
    files = make_script(plant, _target_from(args, plant), args.output, signals=signals,
                        wind_speed_mps=args.wind_speed, wind_from_rad=args.wind_from,
                        turbulence_w20_mps=args.turbulence or None, end_s=args.end, rate_hz=args.rate,
                        csv_rate_hz=args.csv_rate, release_s=args.release, root=args.root,
                        force=args.force)
    if args.json:
        _print_json({"script": str(files.script), "initial_condition": str(files.initial_condition),
                     "trim": files.trim.to_dict(), "release_s": files.case.release_s,
                     "end_s": files.case.end_s, "dt_s": files.case.dt_s, "run_command": files.run_command})
    else:
        print(f"written: {files.script} and {files.initial_condition}")
        print(f"trim of {files.trim.aircraft} on the rotating WGS84 Earth: V_s "
              f"{files.trim.state['V_s']:.6g} m/s, h {files.trim.state['h']:.6g} m; released at "
              f"t = {files.case.release_s:g} s")
        print(f"run it: {files.run_command}")
    return 0


def _host_port(text: str, option: str) -> tuple[str, int]:
    """``HOST:PORT`` (or ``PORT``) -> (host, port); the host defaults to the loopback."""
    from .errors import InputError
    host, sep, port = text.rpartition(":")
    host = host if sep else "127.0.0.1"
    try:
        number = int(port)
    except ValueError:
        number = 0
    if not host or not 0 < number < 65536:
        raise InputError(f"{option}: {text!r}: give HOST:PORT with a port 1..65535, e.g. 127.0.0.1:5550")
    return host, number


def _fgfs_command(aircraft: str, port: int, root=None) -> list[str]:
    """The fgfs command line that shows a uavtools run streamed to ``port`` (FGNetFDM, UDP)."""
    from .fdm.session import resolve_root
    folder = resolve_root(root) / "aircraft"
    return ["fgfs", f"--fg-aircraft={folder.resolve()}", f"--aircraft={aircraft}", "--fdm=null",
            f"--native-fdm=socket,in,50,127.0.0.1,{port},udp", "--disable-sound",
            "--disable-real-weather-fetch", "--disable-terrasync", "--timeofday=noon"]


def _cmd_fgfs(args) -> int:
    command = _fgfs_command(args.aircraft, args.port, args.root)
    if args.json:
        _print_json({"command": command})
    elif not args.launch:
        print(" ".join(command))
    if args.launch:
        import shutil
        import subprocess
        if shutil.which("fgfs") is None:
            from .errors import UavtoolsError
            raise UavtoolsError("fgfs: FlightGear is not installed (Debian/Ubuntu: apt-get install flightgear)")
        return subprocess.call(command)
    return 0


def format_trim(result) -> str:
    """A readable table of a trim result."""
    units = result.units()
    lines = [f"trim of {result.aircraft} ({result.planet} Earth): "
             f"{'converged' if result.converged else 'NOT converged'} in {result.iterations} "
             f"iterations, {result.evaluations} JSBSim evaluations, {result.wall_time_s * 1e3:.1f} ms",
             "target: " + ", ".join(f"{k} = {v:.6g}" for k, v in result.target.items())]
    fuel = result.to_dict().get("fuel_kg")
    if fuel is not None:
        lines.append(f"fuel on board: {fuel:.6g} kg")
    lines += ["", "state:"]
    for k, v in result.state.items():
        extra = f"   ({math.degrees(v):.4f} deg)" if units.get(k) == "rad" and k not in (
            "latitude", "longitude") else ""
        extra = f"   ({v * 30 / math.pi:.1f} rpm)" if k == "engine_speed" else extra
        lines.append(f"  {k:<13} {v:>16.9g} {units.get(k, ''):<7}{extra}")
    lines.append("inputs:")
    for k, v in result.inputs.items():
        extra = f"   ({math.degrees(v):.4f} deg)" if units.get(k) == "rad" else ""
        lines.append(f"  {k:<13} {v:>16.9g} {units.get(k, ''):<7}{extra}")
    lines.append(f"residuals (max {result.max_residual:.2e}):")
    for k, v in result.residuals.items():
        lines.append(f"  {k:<16} {v:>12.3e}")
    return "\n".join(lines)


def _as_option(command: Optional[str], message: str) -> str:
    """An error message that starts with an API field, with the command's option for it."""
    field, sep, rest = message.partition(": ")
    option = _FIELD_OPTIONS.get(command or "", {}).get(field)
    return f"{option}: {rest}" if sep and option else message


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (no usage dump) and exit status 2."""

    def error(self, message):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _positive(field: str, high: float = 3.2e7):
    """argparse type: a time > 0 s (or with a unit of time), at most ``high``."""
    return _quantity_type(field, "s", False, 0.0, high, low_open=True)


def _tolerance_type():
    from .trimming.solver import MAX_TOLERANCE
    return _quantity_type("--tolerance", "1", False, 0.0, MAX_TOLERANCE, low_open=True)


def _add_environment_options(p: argparse.ArgumentParser) -> None:
    from .environment import MAX_TURBULENCE_WIND20_MPS
    from .environment.winds import MAX_GUST_LENGTH_M, MAX_WIND_MPS
    p.add_argument("--wind-speed", type=_quantity_type("--wind-speed", "m/s", False, 0.0, MAX_WIND_MPS),
                   default=0.0, help=f"steady wind, m/s (0..{MAX_WIND_MPS:g})")
    p.add_argument("--wind-from", type=_quantity_type("--wind-from", "rad", False, -2 * math.pi, 2 * math.pi),
                   default=0.0, help="direction the wind blows from, rad (or e.g. 30deg)")
    p.add_argument("--gust", type=_quantity_type("--gust", "m/s", False, -MAX_WIND_MPS, MAX_WIND_MPS),
                   nargs=3, metavar=("U", "V", "W"), help="1-cosine gust on the body axes, m/s")
    p.add_argument("--gust-start", type=_quantity_type("--gust-start", "s", False, 0.0), default=1.0,
                   help="gust start, s (within the run; default 1)")
    p.add_argument("--gust-length", type=_quantity_type("--gust-length", "m", False, 0.0, MAX_GUST_LENGTH_M),
                   default=10.0, help="gust length, m (default 10)")
    p.add_argument("--turbulence", type=_quantity_type("--turbulence", "m/s", False, 0.0,
                                                       MAX_TURBULENCE_WIND20_MPS),
                   default=0.0, help="Dryden: wind speed at 20 ft, m/s (MIL-F-8785C: light 7.7, "
                                     f"moderate 15.4, severe 23.2; at most {MAX_TURBULENCE_WIND20_MPS:g})")


def _parser(input_names: Sequence[str] = _STANDARD_INPUTS) -> argparse.ArgumentParser:
    parser = _Parser(prog="uavtools", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"uavtools {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                     parser_class=_Parser)

    p = commands.add_parser("build", help="generate the JSBSim XML tree from the aircraft descriptions")
    p.add_argument("--out", type=Path, default=None,
                   help="JSBSim root to write (default: the project's aircraft_xml/ in a source tree, "
                        "./aircraft_xml for an installed package)")
    p.add_argument("--description", type=Path, action="append",
                   help="a description file to build instead of the built-in aircraft (repeatable)")
    p.add_argument("--variant", action="append",
                   help="with --description: also build this named variant (repeatable)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_build)

    p = commands.add_parser("import", help="a new aircraft from a derivative table or a DATCOM output",
                            description="Write a new aircraft description: the base aircraft's mass, "
                                        "geometry and propulsion with imported aerodynamics. Exit 2 "
                                        "for a bad table or file (the message names the line).")
    sources = p.add_subparsers(dest="source", required=True, metavar="SOURCE", parser_class=_Parser)
    for source, help_text in (("derivatives", "a table of stability and control derivatives (CSV or "
                                              "TOML: name, value, unit per-rad/per-deg[, source])"),
                              ("datcom", "a Digital DATCOM output file (for006.dat)")):
        q = sources.add_parser(source, help=help_text)
        q.add_argument("file", type=Path, help="the table" if source == "derivatives" else "for006.dat")
        q.add_argument("--base", required=True,
                       help="the aircraft whose mass, geometry and propulsion are kept: a built-in "
                            "name (Aerosonde, UltraStick25e, ...) or a description file")
        q.add_argument("-o", "--output", type=Path, required=True, help="the description to write (.toml)")
        q.add_argument("--force", action="store_true",
                       help="replace an existing output file (never one of the import's inputs)")
        if source == "derivatives":     # the DATCOM import cross-checks its own unit lines instead
            q.add_argument("--accept-inconsistent", action="store_true",
                           help="import derivatives that do not fit together (damping signs, Cmq/Cma, Clp/CLa, "
                                "Cnr/Cnbeta, Cmde/Cma: the signature of a per-degree value labelled per radian)")
        q.add_argument("--name", default=None, help="the new aircraft's name (default: the file stem)")
        q.add_argument("--build", type=Path, default=None, metavar="ROOT",
                       help="also generate its JSBSim files into this root")
        if source == "datcom":
            q.add_argument("--mach", type=_quantity_type("--mach", "1", False, 0.0), default=None,
                           help="the flight condition (default: the first)")
            q.add_argument("--derivatives", type=Path, default=None, metavar="TABLE",
                           help="a derivative table for what DATCOM does not give (aileron, rudder)")
        q.add_argument("--json", action="store_true", help="print one JSON object")
        q.set_defaults(run=_cmd_import)

    p = commands.add_parser("check", help="load aircraft in JSBSim: warnings, mass properties, schema")
    p.add_argument("aircraft", nargs="*", help="aircraft names (default: every built-in aircraft)")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft; 'jsbsim' = wheel data)")
    p.add_argument("--schema-dir", type=Path, default=None,
                   help="folder with JSBSim.xsd etc. (default: $JSBSIM_SCHEMA_DIR; skipped if unset)")
    p.add_argument("--planet", choices=_PLANETS, default="flat",
                   help="flat: non-rotating sphere (UMN flat Earth); wgs84: JSBSim's rotating Earth; "
                        "fdc: FDC's non-rotating Earth")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_check)

    p = commands.add_parser("inputs", help="the inputs of an aircraft: units, ranges, roles, trim rules",
                            description="List an aircraft's inputs (its registry): unit, range, what "
                                        "each drives, its role and its trim default.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft; 'jsbsim' = wheel data)")
    p.add_argument("--planet", choices=_PLANETS, default="flat")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_inputs)

    p = commands.add_parser("trim", help="trim an aircraft to a target (UMN trim_UAV fields)",
                            description="Trim to a target: the state, inputs and residuals of every "
                                        "steady-state equation. Exit 2 for a bad target, 3 if no "
                                        "trim exists within the limits.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e",
                   help="aircraft name in the JSBSim root (default: UltraStick25e)")
    _add_target_options(p, input_names)
    p.add_argument("--tolerance", type=_tolerance_type(), default=1e-9,
                   help="largest residual accepted, SI, in (0, 0.01] (default 1e-9)")
    p.add_argument("--mat", type=Path, help="also write the UMN TrimCondition struct to this .mat file")
    p.add_argument("--ic", type=Path, help="also write a JSBSim initial-condition file here")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_trim)

    p = commands.add_parser("linearize", help="trim, then linear models, transfer functions and modes",
                            description="Trim to a target, then linearize by central differences on "
                                        "JSBSim's derivatives: the full UMN model, the truncated "
                                        "longitudinal, short-period and lateral models, and the mode "
                                        "table. Exit 2 for a bad target, 3 if it cannot be trimmed.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e",
                   help="aircraft name in the JSBSim root (default: UltraStick25e)")
    _add_target_options(p, input_names)
    p.add_argument("--tolerance", type=_tolerance_type(), default=1e-9,
                   help="trim tolerance, SI, in (0, 0.01] (default 1e-9)")
    p.add_argument("--step", type=_quantity_type("--step", "1", False, 0.0, 0.1, True), default=1e-5,
                   help="finite-difference step relative to each variable's scale, in (0, 0.1) "
                        "(default 1e-5)")
    p.add_argument("--state-set", choices=STATE_SET_CHOICES, default=None, help=STATE_SET_HELP)
    p.add_argument("--mat", type=Path, help="also write linmodel, longmod, spmod, latmod to this .mat")
    p.add_argument("--plot", type=Path, metavar="DIR", help="write a pole map and Bode plots (PNG) here")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_linearize)

    p = commands.add_parser("doublet", help="UMN example1: a doublet, nonlinear against the linear models",
                            description="Trim, linearize, fly a doublet through the servos and compare "
                                        "the nonlinear response with the full and the decoupled "
                                        "linear models.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    _add_target_options(p, input_names)
    p.add_argument("--surface", default=None,
                   help="the input that gets the doublet, one with a role (UMN: elevator, aileron, "
                        "rudder, throttle; default the aircraft's pitch input: elevator, deltae)")
    p.add_argument("--amplitude", default="2deg",
                   help="doublet amplitude in the input's unit, e.g. 2deg (throttle: 0..1); default 2deg")
    p.add_argument("--start", type=_positive("--start"), default=1.0, help="doublet start, s (default 1)")
    p.add_argument("--duration", type=_positive("--duration"), default=1.0,
                   help="doublet length, s (default 1)")
    p.add_argument("--time", type=_positive("--time"), default=10.0, help="simulated time, s (default 10)")
    p.add_argument("--plot", type=Path, metavar="DIR", help="write the comparison plot (PNG) here")
    p.add_argument("--csv", type=Path, help="write the nonlinear log as CSV")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_doublet)

    p = commands.add_parser("sweep", help="UMN example2: trim and linearize over airspeed",
                            description="Trim and linearize at every airspeed; trim values and mode "
                                        "frequencies and damping against airspeed.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    _add_target_options(p, input_names)
    for action in p._actions:
        if action.dest == "V_s":
            action.type = _speed_range
            action.help = "airspeeds: start:stop:step (inclusive) or a,b,c, m/s"
            action.default = _speed_range("12:30:1")
    p.add_argument("--plot", type=Path, metavar="DIR", help="write sweep_trim.png and sweep_modes.png")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_sweep)

    p = commands.add_parser("simulate", help="fly from a trim: doublet, wind, gust, turbulence, sensors")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    _add_target_options(p, input_names)
    p.add_argument("--time", type=_positive("--time"), default=10.0, help="simulated time, s")
    p.add_argument("--seed", type=_whole_type("--seed", 0, 2 ** 63 - 1), default=0,
                   help="seed of the run's random numbers (a whole number >= 0)")
    p.add_argument("--doublet", nargs=2, metavar=("INPUT", "AMPLITUDE"),
                   help="a doublet on INPUT (e.g. elevator 2deg)")
    p.add_argument("--doublet-start", type=_quantity_type("--doublet-start", "s", False, 0.0), default=1.0,
                   help="doublet start, s (within the run; default 1)")
    p.add_argument("--doublet-duration", type=_positive("--doublet-duration"), default=1.0,
                   help="doublet length, s (default 1)")
    _add_environment_options(p)
    p.add_argument("--flightgear", nargs="?", const="127.0.0.1:5550", default=None, metavar="HOST:PORT",
                   help="stream the run to FlightGear (FGNetFDM over UDP, default 127.0.0.1:5550), "
                        "paced to real time; see 'uavtools fgfs'")
    p.add_argument("--no-actuators", action="store_true", help="surfaces follow the commands at once")
    p.add_argument("--no-sensors", action="store_true", help="no sensor outputs")
    p.add_argument("--csv", type=Path, help="write the log as CSV")
    p.add_argument("--npz", type=Path, help="write the log as NPZ")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_simulate)

    p = commands.add_parser("sil", help="software in the loop: a flight-control law flies the aircraft",
                            description="Trim, then fly with a controller in the loop (UMN SIL_Sim): "
                                        "the UMN baseline, heading or LQR law in Python or C, a "
                                        "controller library (.so, the C ABI of uavtools_controller.h) "
                                        "or package.module:Class. Prints the tracking metrics; writes "
                                        "the log and plots.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    _add_target_options(p, input_names)
    p.add_argument("--controller", default="baseline",
                   help="baseline, heading, lqr (Python), baseline-c, heading-c, lqr-c (C), a registered "
                        "controller, or with --allow-code a .so path or package.module:Class (default baseline)")
    p.add_argument("--allow-code", action="store_true",
                   help="let --controller load a library or import a Python module (it runs in a child "
                        "process: a crash in it is reported in one line)")
    p.add_argument("--reference", action="append", default=[], metavar="SPEC",
                   help="reference command (repeatable): NAME=step:AMPLITUDE@START, "
                        "NAME=doublet:AMPLITUDE@START:DURATION (NAME phi, theta, psi, h, ias, ...; "
                        "e.g. phi=step:10deg@1), or umn-phi-steps (the default), doublet-phi-theta")
    p.add_argument("--time", "--duration", dest="time", type=_positive("--time"), default=60.0,
                   help="simulated time, s (default 60)")
    p.add_argument("--controller-rate", type=_quantity_type("--controller-rate", "1", False, 0.0, 1e5, True),
                   default=None, help="controller rate, Hz (default the 50 Hz frame rate; 50 must be "
                                      "a whole multiple of it, e.g. 25)")
    p.add_argument("--sensor-delay", type=_whole_type("--sensor-delay", 0, 1000), default=2,
                   help="sensor delay in controller samples (UMN: 2)")
    p.add_argument("--seed", type=_whole_type("--seed", 0, 2 ** 63 - 1), default=0,
                   help="seed of the run's random numbers")
    _add_environment_options(p)
    p.add_argument("--csv", type=Path, help="write the log as CSV")
    p.add_argument("--npz", type=Path, help="write the log as NPZ")
    p.add_argument("--plot", type=Path, metavar="DIR", help="write sil_tracking.png and sil_surfaces.png")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_sil)

    p = commands.add_parser("checkcases", help="re-run the stored check cases (UMN model_check) and compare",
                            description="Re-run trim, modes, a doublet and a SIL run of each aircraft "
                                        "with stored cases (checkcases/) and compare; exit 1 if a "
                                        "number is beyond its tolerance. --update stores this run.")
    p.add_argument("aircraft", nargs="*", help="aircraft (default: every one with stored cases)")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--folder", type=Path, default=None, help="stored cases (default: the project's checkcases/, or the installed package's copy)")
    p.add_argument("--update", action="store_true", help="rewrite the stored cases from this run")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_checkcases)

    p = commands.add_parser("xdot", help="state derivatives at a given state and inputs (FDC sfun)",
                            description="Evaluate the state derivatives at a state and inputs, "
                                        "nothing integrated (FDC: xdot = sfun(t, x, u, 1)).")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--state", action="append", default=[], metavar="NAME=VALUE",
                   help="a state value, SI or with a unit (every state of the set, repeatable)")
    p.add_argument("--inputs", action="append", default=[], metavar="NAME=VALUE",
                   help="an input value in its unit (repeatable; omitted ones take their trim default)")
    p.add_argument("--state-set", choices=STATE_SET_CHOICES, default=None,
                   help=STATE_SET_HELP)
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--planet", choices=_PLANETS, default="flat")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_xdot)

    p = commands.add_parser("script", help="a JSBSim script that flies the aircraft from a trim",
                            description="Trim on the rotating WGS84 Earth the jsbsim program uses and "
                                        "write a JSBSim script plus its initial-condition file: the "
                                        "trimmed inputs, the propeller spun up with the airframe "
                                        "frozen, doublets, steps, wind, JSBSim turbulence, a CSV of "
                                        "the UMN signals (SI) in --outputpath.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    _add_target_options(p, input_names)
    p.add_argument("-o", "--output", type=Path, default=None, help="the script file (NAME.xml)")
    p.add_argument("--force", action="store_true",
                   help="replace an existing NAME_ic.xml that uavtools did not write")
    p.add_argument("--doublet", action="append", default=[], metavar="INPUT:AMPLITUDE@START[:DURATION]",
                   help="a doublet after the release (repeatable), e.g. elevator:2deg@1:1")
    p.add_argument("--step", action="append", default=[], metavar="INPUT:AMPLITUDE@START",
                   help="a step after the release (repeatable), e.g. throttle:0.1@2")
    _add_environment_options(p)
    p.add_argument("--end", type=_positive("--end", 86400.0), default=60.0,
                   help="flight after the release, s (default 60)")
    p.add_argument("--rate", type=_quantity_type("--rate", "1", False, 1.0, 10000.0), default=100.0,
                   help="JSBSim steps per second (default 100; run with --simulation-rate of it)")
    p.add_argument("--csv-rate", type=_quantity_type("--csv-rate", "1", False, 0.0, 10000.0, True),
                   default=50.0, help="CSV rows per second (default 50)")
    p.add_argument("--release", type=_positive("--release", 60.0), default=4.0,
                   help="propeller spin-up with the airframe frozen before the release, s (default 4)")
    p.add_argument("--catalog", action="store_true",
                   help="write the project's committed scripts (scripts/) instead")
    p.add_argument("--out-folder", type=Path, default=None, help="with --catalog: the folder (default: the project's scripts/)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_script)

    p = commands.add_parser("fgfs", help="the fgfs command that shows 'simulate --flightgear' live",
                            description="Print (or run, --launch) the FlightGear command that displays "
                                        "a run streamed by 'uavtools simulate --flightgear': the "
                                        "aircraft's package, no flight model of its own, the native "
                                        "FDM socket on the loopback.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--port", type=_whole_type("--port", 1, 65535), default=5550)
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--launch", action="store_true", help="run fgfs instead of printing the command")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_fgfs)

    p = commands.add_parser("campaign", help="envelope sweeps and Monte Carlo runs from a TOML specification")
    p.add_argument("spec", nargs="?", type=Path, default=None, help="the campaign specification (TOML)")
    p.add_argument("--out", type=Path, default=None, help="results folder (default: SPEC-results)")
    p.add_argument("--workers", type=int, default=None, help="local worker processes (default: every core)")
    p.add_argument("--dask", default=None, metavar="SCHEDULER_ADDRESS",
                   help="run on a Dask cluster (tcp://host:8786) instead of local processes")
    p.add_argument("--resume", action="store_true", help="finish the campaign in --out: run the cases "
                   "with no record")
    p.add_argument("--no-plots", action="store_true", help="no PNG plots at the end")
    p.add_argument("--allow-code", action="store_true",
                   help="let the specification's controller load a library or import a Python module "
                        "(a specification alone can name only built-in and registered controllers)")
    p.add_argument("--parameters", action="store_true", help="list the parameters a campaign can disperse")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_campaign)

    p = commands.add_parser("pil", help="processor in the loop: the plant in real time, flight software on a link",
                            description="Trim, then fly paced to the wall clock, sending the sensor packet "
                                        "every frame over the link and applying the latest command packet "
                                        "(UMN-style packet or MAVLink 2 HIL). Reports jitter, latency and "
                                        "packet loss.")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    _add_target_options(p, input_names)
    p.add_argument("--link", default="udp:127.0.0.1:5600",
                   help="udp:HOST:PORT (bound here; default udp:127.0.0.1:5600, the loopback) or "
                        "serial:DEVICE:BAUD")
    p.add_argument("--wire", choices=("umn", "mavlink"), default="umn", help="wire format (default umn)")
    p.add_argument("--lockstep", action="store_true", help="not paced: every frame waits for its answer "
                   "(the SIL run, bit for bit; UMN wire)")
    p.add_argument("--time", "--duration", dest="time", type=_positive("--time"), default=60.0,
                   help="simulated time, s (default 60)")
    p.add_argument("--frame-rate", type=_quantity_type("--frame-rate", "1", False, 0.0, 1000.0, True),
                   default=50.0, help="frames (sensor packets) per second (default 50)")
    p.add_argument("--reference", action="append", default=[], metavar="SPEC",
                   help="reference command sent to the flight code (as for 'sil'; default umn-phi-steps)")
    p.add_argument("--sensor-delay", type=_whole_type("--sensor-delay", 0, 1000), default=2,
                   help="sensor delay before the link, frames (UMN: 2)")
    p.add_argument("--failsafe-after", type=_quantity_type("--failsafe-after", "s", False, 0.0, 3600.0, True),
                   default=0.5, help="time without a fresh command before the failsafe, s (default 0.5)")
    p.add_argument("--failsafe-throttle", type=_quantity_type("--failsafe-throttle", "1", False, 0.0, 1.0),
                   default=None, help="failsafe throttle, 0..1 (default its trim value)")
    p.add_argument("--connect-timeout", type=_quantity_type("--connect-timeout", "s", False, 0.0, 3600.0, True),
                   default=30.0, help="how long to wait for the flight software, s (default 30)")
    p.add_argument("--mavlink-channels", default=None, metavar="MAP",
                   help="MAVLink HIL_ACTUATOR_CONTROLS channel -> input: CHANNEL=INPUT[:SCALE],... "
                        "(default 0=aileron,1=elevator,2=rudder,3=throttle)")
    p.add_argument("--allow-reconnect", action="store_true",
                   help="pick up flight software that restarted (a hello from a new address) once the "
                        "link is lost (failsafe); without it the run stays bound to its first peer and "
                        "refuses every other sender")
    p.add_argument("--seed", type=_whole_type("--seed", 0, 2 ** 63 - 1), default=0,
                   help="seed of the run's random numbers")
    _add_environment_options(p)
    p.add_argument("--csv", type=Path, help="write the log as CSV")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_pil)

    p = commands.add_parser("flightcode", help="run a SIL controller as external flight software on a PIL link")
    p.add_argument("--link", default="udp:127.0.0.1:5600",
                   help="the simulation's link: udp:HOST:PORT or serial:DEVICE:BAUD (default udp:127.0.0.1:5600)")
    p.add_argument("--controller", default="baseline",
                   help="baseline, heading, lqr (Python), baseline-c, heading-c, lqr-c (C), a registered "
                        "controller, or with --allow-code a .so path or package.module:Class (default baseline)")
    p.add_argument("--allow-code", action="store_true",
                   help="let --controller load a library or import a Python module")
    p.add_argument("--idle-timeout", type=_quantity_type("--idle-timeout", "s", False, 0.0, 1e6, True),
                   default=10.0, help="stop after this long without a packet, s (default 10)")
    p.add_argument("--build-board", type=Path, default=None, metavar="DIR",
                   help="build the C law (--controller baseline-c, heading-c, lqr-c) as a standalone "
                        "program that speaks the UMN-style packet over UDP, as a flight board would, into DIR")
    p.add_argument("--aircraft", default="UltraStick25e", help="--build-board: whose gains (default UltraStick25e)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_flightcode)

    p = commands.add_parser("icd", help="the list of logged signals as CSV and .xlsx")
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--out", type=Path, default=Path("."), help="output folder (default: here)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_icd)
    return parser


def _output_reader_gone() -> bool:
    """Whether standard output is a pipe whose reader has closed it (poll reports an error there)."""
    import select
    try:
        poller = select.poll()
        poller.register(sys.stdout.fileno(), select.POLLOUT)
        return any(events & (select.POLLERR | select.POLLHUP) for _, events in poller.poll(0))
    except (AttributeError, OSError, ValueError):     # no fileno (captured), no poll (Windows)
        return False


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the command line; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = None
    try:
        try:
            args = _parser(_root_input_names(argv)).parse_args(argv)
        except SystemExit as exc:         # a usage error (one line printed), --help, --version
            return exc.code if isinstance(exc.code, int) else EXIT_BAD_INPUT
        return args.run(args)
    except _NoTrim:
        return EXIT_NO_TRIM
    except BrokenPipeError as exc:
        if _output_reader_gone():
            # the reader of the output went away (uavtools ... | head): no message, and none at
            # exit when Python flushes stdout again
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return EXIT_FAILURE
        print(f"uavtools: error: {exc}", file=sys.stderr)      # another pipe than the output
        return EXIT_FAILURE
    except UavtoolsError as exc:
        print(f"uavtools: error: {_as_option(getattr(args, 'command', None), str(exc))}", file=sys.stderr)
        return exc.exit_code
    except OSError as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    except KeyboardInterrupt:
        print("uavtools: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
