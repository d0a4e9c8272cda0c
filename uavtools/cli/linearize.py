"""The model commands: ``linearize`` (trim, then the linear models and their modes) and ``xdot``
(the state derivatives at a given state and inputs, FDC's ``sfun``)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Sequence

from .options import (
    PLANETS,
    STATE_SET_CHOICES,
    STATE_SET_HELP,
    add_json_option,
    add_plant_options,
    add_target_options,
    add_terrain_option,
    name_values,
    plant_from,
    print_json,
    quantity_type,
    tolerance_type,
    trim_for,
)
from .table import Command
from .trim import format_trim

__all__ = ["commands"]


def _add_linearize_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e",
                   help="aircraft name in the JSBSim root (default: UltraStick25e)")
    add_target_options(p, input_names)
    add_plant_options(p)
    p.add_argument("--tolerance", type=tolerance_type(), default=1e-9,
                   help="trim tolerance, SI, in (0, 0.01] (default 1e-9)")
    p.add_argument("--step", type=quantity_type("--step", "1", False, 0.0, 0.1, True), default=1e-5,
                   help="finite-difference step relative to each variable's scale, in (0, 0.1) "
                        "(default 1e-5)")
    p.add_argument("--state-set", choices=STATE_SET_CHOICES, default=None, help=STATE_SET_HELP)
    p.add_argument("--mat", type=Path, help="also write linmodel, longmod, spmod, latmod to this .mat")
    p.add_argument("--plot", type=Path, metavar="DIR", help="write a pole map and Bode plots (PNG) here")
    add_json_option(p)


def _cmd_linearize(args) -> int:
    from ..linearization import linearize
    result = trim_for(args, plant_from(args))
    models = linearize(result, relative_step=args.step, state_set=args.state_set)
    if args.mat:
        models.save_mat(args.mat)
    if args.plot:
        from ..linearization.plots import write_plots
        write_plots(models, args.plot)
    if args.json:
        print(models.to_json())
    else:
        print(format_trim(result))
        print()
        print(models.format())
    return 0


def _add_xdot_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--state", action="append", default=[], metavar="NAME=VALUE",
                   help="a state value, SI or with a unit (every state of the set, repeatable)")
    p.add_argument("--inputs", action="append", default=[], metavar="NAME=VALUE",
                   help="an input value in its unit (repeatable; omitted ones take their trim default)")
    p.add_argument("--state-set", choices=STATE_SET_CHOICES, default=None, help=STATE_SET_HELP)
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--planet", choices=PLANETS, default="flat",
                   help="flat, wgs84, or fdc (FDC's Earth, no ground: H from sea level)")
    add_terrain_option(p)
    add_json_option(p)


def _cmd_xdot(args) -> int:
    from ..fdm import open_plant
    from ..state import UNITS
    from ..state_derivatives import derivatives
    from ..state_sets import AEROSIM_UNITS, FDC_UNITS
    plant = open_plant(args.aircraft, args.root, args.planet, terrain_elevation_m=args.terrain_elevation)
    state = name_values(args.state, "--state", {**UNITS, **FDC_UNITS, **AEROSIM_UNITS})
    inputs = name_values(args.inputs, "--inputs", {n: c.unit for n, c in plant.inputs.items()})
    result = derivatives(plant, state, inputs, state_set=args.state_set)
    if args.json:
        print_json(result)
        return 0
    print(f"state derivatives of {result['aircraft']} ({result['state_set']} state set, SI, rad):")
    for (name, value), (dname, dvalue) in zip(result["state"].items(), result["derivatives"].items()):
        print(f"  {name:<13} {value:>16.9g}   {dname:<17} {dvalue:>16.9g}")
    print("inputs: " + ", ".join(f"{k} = {v:g}" for k, v in result["inputs"].items()))
    return 0


def commands() -> tuple[Command, ...]:
    """The ``linearize`` and ``xdot`` commands."""
    return (
        Command("linearize", "trim, then linear models, transfer functions and modes", _add_linearize_arguments,
                _cmd_linearize,
                description="Trim to a target, then linearize by central differences on JSBSim's "
                            "derivatives: the full UMN model, the truncated longitudinal, short-period and "
                            "lateral models, and the mode table. Exit 2 for a bad target, 3 if it cannot be "
                            "trimmed.",
                field_options={"tolerance": "--tolerance", "relative_step": "--step"}),
        Command("xdot", "state derivatives at a given state and inputs (FDC sfun)", _add_xdot_arguments,
                _cmd_xdot,
                description="Evaluate the state derivatives at a state and inputs, nothing integrated "
                            "(FDC: xdot = sfun(t, x, u, 1))."),
    )
