"""The ``import`` command: a new aircraft description from a derivative table or a DATCOM output."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Sequence

from .options import Parser, add_json_option, print_json, quantity_type
from .table import Command

__all__ = ["commands"]

#: the sources ``import`` reads, with their help line
_SOURCES = (("derivatives", "a table of stability and control derivatives (CSV or TOML: name, value, unit "
                            "per-rad/per-deg[, source])"),
            ("datcom", "a Digital DATCOM output file (for006.dat)"))


def _add_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    sources = p.add_subparsers(dest="source", required=True, metavar="SOURCE", parser_class=Parser)
    for source, help_text in _SOURCES:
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
            q.add_argument("--mach", type=quantity_type("--mach", "1", False, 0.0), default=None,
                           help="the flight condition (default: the first)")
            q.add_argument("--derivatives", type=Path, default=None, metavar="TABLE",
                           help="a derivative table for what DATCOM does not give (aileron, rudder)")
        add_json_option(q)


def _cmd_import(args) -> int:
    from ..describe import importer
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
        from ..generate import build
        built = build(args.build, [description]).root
    if args.json:
        print_json({"aircraft": description.name, "description": str(args.output),
                    "base": args.base, "derivatives_per_rad": read, **extra,
                    "built": str(built) if built else None})
    else:
        print(f"aircraft {description.name}: {args.output} written (base {args.base})")
        from ..describe.derivatives import DERIVATIVES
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


def commands() -> tuple[Command, ...]:
    """The ``import`` command."""
    return (Command("import", "a new aircraft from a derivative table or a DATCOM output", _add_arguments,
                    _cmd_import,
                    description="Write a new aircraft description: the base aircraft's mass, geometry and "
                                "propulsion with imported aerodynamics. Exit 2 for a bad table or file (the "
                                "message names the line)."),)
