"""The commands for the programs outside uavtools: ``script`` (a JSBSim script for the ``jsbsim``
program) and ``fgfs`` (the FlightGear command that shows ``simulate --flightgear`` live); the
``HOST:PORT`` option and the fgfs command line ``simulate`` uses too."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Sequence

from ..errors import InputError, UavtoolsError
from .options import (
    add_environment_options,
    add_json_option,
    add_plant_options,
    add_target_options,
    positive_time_type,
    print_json,
    quantity_type,
    target_from,
    whole_type,
)
from .table import Command

__all__ = ["commands", "host_port", "fgfs_command"]


def host_port(text: str, option: str) -> tuple[str, int]:
    """``HOST:PORT`` (or ``PORT``) -> (host, port); the host defaults to the loopback."""
    host, sep, port = text.rpartition(":")
    host = host if sep else "127.0.0.1"
    try:
        number = int(port)
    except ValueError:
        number = 0
    if not host or not 0 < number < 65536:
        raise InputError(f"{text!r}: give HOST:PORT with a port 1..65535, e.g. 127.0.0.1:5550", field=option)
    return host, number


def fgfs_command(aircraft: str, port: int, root=None) -> list[str]:
    """The fgfs command line that shows a uavtools run streamed to ``port`` (FGNetFDM, UDP)."""
    from ..fdm.session import resolve_root
    folder = resolve_root(root) / "aircraft"
    return ["fgfs", f"--fg-aircraft={folder.resolve()}", f"--aircraft={aircraft}", "--fdm=null",
            f"--native-fdm=socket,in,50,127.0.0.1,{port},udp", "--disable-sound",
            "--disable-real-weather-fetch", "--disable-terrasync", "--timeofday=noon"]


def _add_script_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    add_target_options(p, input_names)
    add_plant_options(p)
    p.add_argument("-o", "--output", type=Path, default=None, help="the script file (NAME.xml)")
    p.add_argument("--force", action="store_true",
                   help="replace an existing NAME_ic.xml that uavtools did not write")
    p.add_argument("--doublet", action="append", default=[], metavar="INPUT:AMPLITUDE@START[:DURATION]",
                   help="a doublet after the release (repeatable), e.g. elevator:2deg@1:1")
    p.add_argument("--step", action="append", default=[], metavar="INPUT:AMPLITUDE@START",
                   help="a step after the release (repeatable), e.g. throttle:0.1@2")
    add_environment_options(p)
    p.add_argument("--end", type=positive_time_type("--end", 86400.0), default=60.0,
                   help="flight after the release, s (default 60)")
    p.add_argument("--rate", type=quantity_type("--rate", "1", False, 1.0, 10000.0), default=100.0,
                   help="JSBSim steps per second (default 100; run with --simulation-rate of it)")
    p.add_argument("--csv-rate", type=quantity_type("--csv-rate", "1", False, 0.0, 10000.0, True),
                   default=50.0, help="CSV rows per second (default 50)")
    p.add_argument("--release", type=positive_time_type("--release", 60.0), default=4.0,
                   help="propeller spin-up with the airframe frozen before the release, s (default 4)")
    p.add_argument("--autopilot", default=None, metavar="heading=H,altitude=A,airspeed=V",
                   help="engage the aircraft's generated autopilot at the release: heading (true; rad, "
                        "or e.g. 270deg), altitude above the ground (m, or e.g. 400ft) and true airspeed "
                        "(m/s, or e.g. 90kt); each default the trim's (Beaver, UltraStick25e and its variants)")
    p.add_argument("--catalog", action="store_true",
                   help="write the project's committed scripts (scripts/) instead")
    p.add_argument("--out-folder", type=Path, default=None, help="with --catalog: the folder (default: the project's scripts/)")
    add_json_option(p)


def _autopilot_settings(text):
    """``heading=270deg,altitude=120,airspeed=40`` -> {"heading": rad, "altitude": m, "airspeed": m/s};
    None for no option."""
    if text is None:
        return None
    from ..quantities import parse_quantity
    units = {"heading": "rad", "altitude": "m", "airspeed": "m/s"}
    out = {}
    for item in filter(None, (part.strip() for part in str(text).split(","))):
        name, sep, value = item.partition("=")
        if not sep or name.strip() not in units:
            raise InputError(f"{item!r}: give heading=H, altitude=A and/or airspeed=V, separated by commas",
                             field="--autopilot")
        if name.strip() in out:
            raise InputError(f"{name.strip()} is given twice", field="--autopilot")
        out[name.strip()] = parse_quantity(value.strip(), units[name.strip()], f"--autopilot {name.strip()}")
    return out


def _cmd_script(args) -> int:
    from ..simulation.jsbsim_script import make_script, parse_signal, write_project_scripts
    if args.catalog:
        paths = write_project_scripts(args.out_folder, root=args.root)
        if args.json:
            print_json({"written": [str(p) for p in paths]})
        else:
            print("written: " + ", ".join(p.name for p in paths))
        return 0
    if args.output is None:
        raise InputError("give the script file to write (NAME.xml), or --catalog", field="-o")
    if getattr(args, "fuel", None) is not None:
        raise InputError("a JSBSim script starts with the aircraft's load-time fuel (its "
                         "description's mass_properties.fuel.initial); build a description with "
                         "another initial fuel for another", field="--fuel")
    from ..fdm import open_plant
    if args.planet not in ("flat", "wgs84"):
        raise InputError("a JSBSim script flies on the jsbsim program's rotating WGS84 Earth: give "
                         "--planet wgs84 or leave it out", field="--planet")
    plant = open_plant(args.aircraft, args.root, "wgs84", terrain_elevation_m=getattr(args, "terrain_elevation", 0.0) or 0.0)
    units = {n: c.unit for n, c in plant.inputs.items()}
    signals = [parse_signal("doublet", t, units) for t in args.doublet] + \
              [parse_signal("step", t, units) for t in args.step]
    files = make_script(plant, target_from(args, plant), args.output, signals=signals,
                        wind_speed_mps=args.wind_speed, wind_from_rad=args.wind_from,
                        turbulence_w20_mps=args.turbulence or None, end_s=args.end, rate_hz=args.rate,
                        csv_rate_hz=args.csv_rate, release_s=args.release, root=args.root,
                        force=args.force, autopilot=_autopilot_settings(args.autopilot))
    if args.json:
        print_json({"script": str(files.script), "initial_condition": str(files.initial_condition),
                    "trim": files.trim.to_dict(), "release_s": files.case.release_s,
                    "end_s": files.case.end_s, "dt_s": files.case.dt_s, "run_command": files.run_command})
    else:
        print(f"written: {files.script} and {files.initial_condition}")
        print(f"trim of {files.trim.aircraft} on the rotating WGS84 Earth: V_s "
              f"{files.trim.state['V_s']:.6g} m/s, h {files.trim.state['h']:.6g} m; released at "
              f"t = {files.case.release_s:g} s")
        print(f"run it: {files.run_command}")
    return 0


def _add_fgfs_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--port", type=whole_type("--port", 1, 65535), default=5550)
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--launch", action="store_true", help="run fgfs instead of printing the command")
    add_json_option(p)


def _cmd_fgfs(args) -> int:
    command = fgfs_command(args.aircraft, args.port, args.root)
    if args.json:
        print_json({"command": command})
    elif not args.launch:
        print(" ".join(command))
    if args.launch:
        import shutil
        import subprocess
        if shutil.which("fgfs") is None:
            raise UavtoolsError("fgfs: FlightGear is not installed (Debian/Ubuntu: apt-get install flightgear)")
        return subprocess.call(command)
    return 0


def commands() -> tuple[Command, ...]:
    """The ``script`` and ``fgfs`` commands."""
    return (
        Command("script", "a JSBSim script that flies the aircraft from a trim", _add_script_arguments,
                _cmd_script,
                description="Trim on the rotating WGS84 Earth the jsbsim program uses and write a JSBSim "
                            "script plus its initial-condition file: the trimmed inputs, the propeller spun "
                            "up with the airframe frozen, doublets, steps, wind, JSBSim turbulence, a CSV of "
                            "the UMN signals (SI) in --outputpath."),
        Command("fgfs", "the fgfs command that shows 'simulate --flightgear' live", _add_fgfs_arguments,
                _cmd_fgfs,
                description="Print (or run, --launch) the FlightGear command that displays a run streamed "
                            "by 'uavtools simulate --flightgear': the aircraft's package, no flight model of "
                            "its own, the native FDM socket on the loopback."),
    )
