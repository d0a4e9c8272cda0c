"""The trim commands: ``trim`` (one target) and ``sweep`` (trim and linearize over airspeed, UMN
example2); :func:`format_trim`, the table of a trim result."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Sequence

from ..errors import EXIT_NO_TRIM, UavtoolsError
from ..quantities import parse_quantity
from ..validate import real_number
from .options import (
    add_json_option,
    add_plant_options,
    add_target_options,
    plant_from,
    print_json,
    target_from,
    tolerance_type,
    trim_for,
)
from .table import Command

__all__ = ["commands", "format_trim"]


def format_trim(result) -> str:
    """A readable table of a trim result: target, state, inputs (angles also in deg), residuals."""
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


def _add_trim_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e",
                   help="aircraft name in the JSBSim root (default: UltraStick25e)")
    add_target_options(p, input_names)
    add_plant_options(p)
    p.add_argument("--tolerance", type=tolerance_type(), default=1e-9,
                   help="largest residual accepted, SI, in (0, 0.01] (default 1e-9)")
    p.add_argument("--mat", type=Path, help="also write the UMN TrimCondition struct to this .mat file")
    p.add_argument("--ic", type=Path, help="also write a JSBSim initial-condition file here")
    add_json_option(p)


def _cmd_trim(args) -> int:
    result = trim_for(args, plant_from(args), json_best=args.json)
    if args.mat:
        result.save_mat(args.mat)
    if args.ic:
        result.write_initial_condition(args.ic)
    if args.json:
        print(result.to_json())
    else:
        print(format_trim(result))
    return 0


def _speed_range(text: str) -> list:
    """``12:30:1`` (start:stop:step, inclusive) or ``12,15,17`` -> list of speeds (m/s, or each
    with a unit of speed); at most MAX_SWEEP_POINTS of them, each above 0 and at most MAX_AIRSPEED_MPS (Mach 5 at sea level)."""
    from ..simulation.workflows import MAX_SWEEP_POINTS
    from ..trimming.target import MAX_AIRSPEED_MPS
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


def _add_sweep_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    add_target_options(p, input_names, replace={"V_s": {
        "type": _speed_range, "help": "airspeeds: start:stop:step (inclusive) or a,b,c, m/s",
        "default": _speed_range("12:30:1")}})
    add_plant_options(p)
    p.add_argument("--plot", type=Path, metavar="DIR", help="write sweep_trim.png and sweep_modes.png")
    add_json_option(p)


def _cmd_sweep(args) -> int:
    from ..simulation.workflows import airspeed_sweep
    plant = plant_from(args)
    target = {k: v for k, v in target_from(args, plant).items() if k != "V_s"}
    result = airspeed_sweep(plant, args.V_s, target=target,
                            progress=None if not args.json else False)
    if args.plot:
        result.write_plots(args.plot)
    if args.json:
        print_json(result.to_dict())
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


def commands() -> tuple[Command, ...]:
    """The ``trim`` and ``sweep`` commands."""
    return (
        Command("trim", "trim an aircraft to a target (UMN trim_UAV fields)", _add_trim_arguments, _cmd_trim,
                description="Trim to a target: the state, inputs and residuals of every steady-state "
                            "equation. Exit 2 for a bad target, 3 if no trim exists within the limits.",
                field_options={"tolerance": "--tolerance"}),
        Command("sweep", "UMN example2: trim and linearize over airspeed", _add_sweep_arguments, _cmd_sweep,
                description="Trim and linearize at every airspeed; trim values and mode frequencies and "
                            "damping against airspeed.",
                field_options={"speeds": "--V_s"}),
    )
