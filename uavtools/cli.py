"""The ``uavtools`` command line: sub-commands over the describe -> generate -> run pipeline.

Every command that produces numbers takes ``--json`` (one JSON object on stdout, SI units, radians);
errors go to stderr as one line and the exit status is non-zero.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Optional, Sequence

from . import __version__
from .describe import DescriptionError, builtin_descriptions, load_description

__all__ = ["main"]


def _descriptions(args) -> list:
    if args.description:
        return [load_description(p, variant=v) for p in args.description
                for v in ([None] + list(args.variant or []))]
    return builtin_descriptions()


def _cmd_build(args) -> int:
    from .generate import build
    report = build(args.out, _descriptions(args))
    if args.json:
        print(json.dumps({"root": str(report.root), "aircraft": list(report.aircraft),
                          "files": [{"path": p, "bytes": n} for p, n in report.files],
                          "changed": list(report.changed)}))
    else:
        print(f"JSBSim root: {report.root}")
        print(f"aircraft:    {', '.join(report.aircraft)}")
        width = max(len(p) for p, _ in report.files)
        for path, size in report.files:
            mark = "written" if path in report.changed else "unchanged"
            print(f"  {path:<{width}}  {size:>8} B  {mark}")
    return 0


def _cmd_check(args) -> int:
    from .check import check_aircraft
    results = check_aircraft(args.aircraft or None, root=args.root, schema_dir=args.schema_dir,
                             planet=args.planet)
    ok = all(r.ok for r in results)
    if args.json:
        print(json.dumps({"ok": ok, "aircraft": [r.as_dict() for r in results]}))
    else:
        for r in results:
            status = "ok" if r.ok else "FAILED"
            print(f"{r.aircraft}: {status}")
            print(f"  mass {r.mass_kg:.4f} kg, Ixx {r.inertia_kgm2[0][0]:.5f}, Iyy "
                  f"{r.inertia_kgm2[1][1]:.5f}, Izz {r.inertia_kgm2[2][2]:.5f}, "
                  f"J13 {r.inertia_kgm2[0][2]:+.5f} kg m^2")
            print(f"  schema: {r.schema}")
            for problem in r.problems:
                print(f"  problem: {problem}")
    return 0 if ok else 1


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="uavtools", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"uavtools {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = commands.add_parser("build", help="generate the JSBSim XML tree from the aircraft descriptions")
    p.add_argument("--out", type=Path, default=None,
                   help="JSBSim root to write (default: the project's aircraft_xml/)")
    p.add_argument("--description", type=Path, action="append",
                   help="a description file to build instead of the built-in aircraft (repeatable)")
    p.add_argument("--variant", action="append",
                   help="with --description: also build this named variant (repeatable)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_build)

    p = commands.add_parser("check", help="load aircraft in JSBSim: warnings, mass properties, schema")
    p.add_argument("aircraft", nargs="*", help="aircraft names (default: every built-in aircraft)")
    p.add_argument("--root", default=None, help="JSBSim root (default: aircraft_xml/; 'jsbsim' = wheel data)")
    p.add_argument("--schema-dir", type=Path, default=None,
                   help="folder with JSBSim.xsd etc. (default: $JSBSIM_SCHEMA_DIR; skipped if unset)")
    p.add_argument("--planet", choices=("flat", "wgs84"), default="flat",
                   help="flat: non-rotating WGS84 (UMN assumptions); wgs84: JSBSim's rotating Earth")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_check)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        return args.run(args)
    except DescriptionError as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        return 2
    except (OSError, RuntimeError, ValueError) as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        return 1
