"""The flight commands: ``simulate`` (fly from a trim: a doublet, wind, gust, turbulence, sensors,
optionally streamed to FlightGear) and ``doublet`` (UMN example1: a doublet, the nonlinear response
against the linear models)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Sequence

from ..errors import EXIT_NO_TRIM, InputError
from ..quantities import parse_quantity
from .external import fgfs_command, host_port
from .options import (
    add_environment_options,
    add_json_option,
    add_plant_options,
    add_target_options,
    environment_from,
    plant_from,
    positive_time_type,
    print_json,
    quantity_type,
    run_exit_status,
    target_from,
    trim_for,
    whole_type,
)
from .table import Command

__all__ = ["commands"]


def _add_simulate_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    add_target_options(p, input_names)
    add_plant_options(p)
    p.add_argument("--time", type=positive_time_type("--time"), default=10.0, help="simulated time, s")
    p.add_argument("--seed", type=whole_type("--seed", 0, 2 ** 63 - 1), default=0,
                   help="seed of the run's random numbers (a whole number >= 0)")
    p.add_argument("--doublet", nargs=2, metavar=("INPUT", "AMPLITUDE"),
                   help="a doublet on INPUT (e.g. elevator 2deg)")
    p.add_argument("--doublet-start", type=quantity_type("--doublet-start", "s", False, 0.0), default=1.0,
                   help="doublet start, s (within the run; default 1)")
    p.add_argument("--doublet-duration", type=positive_time_type("--doublet-duration"), default=1.0,
                   help="doublet length, s (default 1)")
    add_environment_options(p)
    p.add_argument("--flightgear", nargs="?", const="127.0.0.1:5550", default=None, metavar="HOST:PORT",
                   help="stream the run to FlightGear (FGNetFDM over UDP, default 127.0.0.1:5550), "
                        "paced to real time; see 'uavtools fgfs'")
    p.add_argument("--no-actuators", action="store_true", help="surfaces follow the commands at once")
    p.add_argument("--no-sensors", action="store_true", help="no sensor outputs")
    p.add_argument("--csv", type=Path, help="write the log as CSV")
    p.add_argument("--npz", type=Path, help="write the log as NPZ")
    add_json_option(p)


def _cmd_simulate(args) -> int:
    import numpy as np

    from ..simulation import Doublet, simulate
    plant = plant_from(args)
    result = trim_for(args, plant)
    env = environment_from(args)
    pace = None
    if args.flightgear:
        host, port = host_port(args.flightgear, "--flightgear")
        plant.stream_flightgear(host, port, 50.0)
        pace = 1.0
        print(f"streaming FGNetFDM to {host}:{port} in real time; view it with: "
              f"{' '.join(fgfs_command(plant.aircraft, port))}", file=sys.stderr)
    signal = None
    if args.doublet:
        name, text = args.doublet
        if name not in plant.inputs:
            raise InputError(f"{name!r} is not an input of {plant.aircraft}; its inputs: "
                             f"{', '.join(plant.input_names)}", field="--doublet")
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
        print_json({"aircraft": result.aircraft, "status": log.status, "message": log.message,
                    "frames": len(log), "summary": summary})
    else:
        print(f"{result.aircraft}: {log.status} {log.message} ({len(log)} frames)")
        for k, v in summary.items():
            print(f"  {k:<6} min {v['min']:+.5g}  max {v['max']:+.5g}  final {v['final']:+.5g}")
    return run_exit_status(log)


def _add_doublet_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    add_target_options(p, input_names)
    add_plant_options(p)
    p.add_argument("--surface", default=None,
                   help="the input that gets the doublet, one with a role (UMN: elevator, aileron, "
                        "rudder, throttle; default the aircraft's pitch input: elevator, deltae)")
    p.add_argument("--amplitude", default="2deg",
                   help="doublet amplitude in the input's unit, e.g. 2deg (throttle: 0..1); default 2deg")
    p.add_argument("--start", type=positive_time_type("--start"), default=1.0, help="doublet start, s (default 1)")
    p.add_argument("--duration", type=positive_time_type("--duration"), default=1.0,
                   help="doublet length, s (default 1)")
    p.add_argument("--time", type=positive_time_type("--time"), default=10.0, help="simulated time, s (default 10)")
    p.add_argument("--plot", type=Path, metavar="DIR", help="write the comparison plot (PNG) here")
    p.add_argument("--csv", type=Path, help="write the nonlinear log as CSV")
    add_json_option(p)


def _cmd_doublet(args) -> int:
    from ..simulation.workflows import doublet_response
    from ..trimming import TrimError
    plant = plant_from(args)
    if args.surface is None:
        args.surface = plant.registry.by_role("pitch") or plant.input_names[0]
    if args.surface not in plant.inputs:
        raise InputError(f"{args.surface!r} is not an input of {plant.aircraft}; its "
                         f"inputs: {', '.join(plant.input_names)}", field="--surface")
    amplitude = parse_quantity(args.amplitude, plant.inputs[args.surface].unit, "--amplitude")
    try:
        response = doublet_response(plant, target_from(args, plant), surface=args.surface,
                                    amplitude=amplitude, start=args.start, doublet_duration=args.duration,
                                    run_time=args.time)
    except TrimError as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        return EXIT_NO_TRIM
    if args.plot:
        response.write_plots(args.plot)
    if args.csv:
        response.log.save_csv(args.csv)
    if args.json:
        print_json(response.to_dict())
    else:
        print(f"{response.surface} doublet on {response.trim.aircraft} at V_s "
              f"{response.trim.state['V_s']:.4g} m/s: largest |linear - nonlinear| / peak")
        for model, errors in response.errors.items():
            print(f"  {model:<13} " + "  ".join(f"{o} {100 * e:5.2f} %" for o, e in errors.items()))
    return 0


def commands() -> tuple[Command, ...]:
    """The ``simulate`` and ``doublet`` commands."""
    return (
        Command("doublet", "UMN example1: a doublet, nonlinear against the linear models", _add_doublet_arguments,
                _cmd_doublet,
                description="Trim, linearize, fly a doublet through the servos and compare the nonlinear "
                            "response with the full and the decoupled linear models.",
                field_options={"run_time": "--time", "start": "--start", "doublet_duration": "--duration",
                               "duration": "--time",
                               "amplitude": "--amplitude", "surface": "--surface", "tolerance": "--tolerance"}),
        Command("simulate", "fly from a trim: doublet, wind, gust, turbulence, sensors", _add_simulate_arguments,
                _cmd_simulate,
                field_options={"duration": "--time", "inputs": "--doublet", "env.gust": "--gust-start",
                               "doublet start": "--doublet-start", "doublet duration": "--doublet-duration",
                               "doublet amplitude": "--doublet", "tolerance": "--tolerance"}),
    )
