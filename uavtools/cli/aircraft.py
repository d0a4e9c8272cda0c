"""The aircraft commands: ``build`` (descriptions -> JSBSim XML), ``check`` (load in JSBSim),
``checkcases`` (re-run the stored check cases), ``inputs`` (an aircraft's registry) and ``icd`` (the
logged signals)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Sequence

from ..errors import EXIT_FAILURE
from .options import PLANETS, add_json_option, print_json
from .table import Command

__all__ = ["commands"]


def _descriptions(args) -> list:
    from ..describe import builtin_descriptions, load_description
    if args.description:
        return [load_description(p, variant=v) for p in args.description
                for v in ([None] + list(args.variant or []))]
    return builtin_descriptions()


def _add_build_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("--out", type=Path, default=None,
                   help="JSBSim root to write (default: the project's aircraft_xml/ in a source tree, "
                        "./aircraft_xml for an installed package)")
    p.add_argument("--description", type=Path, action="append",
                   help="a description file to build instead of the built-in aircraft (repeatable)")
    p.add_argument("--variant", action="append",
                   help="with --description: also build this named variant (repeatable)")
    add_json_option(p)


def _cmd_build(args) -> int:
    from ..generate import build
    report = build(args.out, _descriptions(args))
    if args.json:
        print_json({"root": str(report.root), "aircraft": list(report.aircraft),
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


def _add_check_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="*", help="aircraft names (default: every built-in aircraft)")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft; 'jsbsim' = wheel data)")
    p.add_argument("--schema-dir", type=Path, default=None,
                   help="folder with JSBSim.xsd etc. (default: $JSBSIM_SCHEMA_DIR; skipped if unset)")
    p.add_argument("--planet", choices=PLANETS, default="flat",
                   help="flat: non-rotating sphere (UMN flat Earth); wgs84: JSBSim's rotating Earth; "
                        "fdc: FDC's non-rotating Earth")
    add_json_option(p)


def _cmd_check(args) -> int:
    from ..check import check_aircraft
    results = check_aircraft(args.aircraft or None, root=args.root, schema_dir=args.schema_dir,
                             planet=args.planet)
    ok = all(r.ok for r in results)
    if args.json:
        print_json({"ok": ok, "aircraft": [r.as_dict() for r in results]})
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


def _add_inputs_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft; 'jsbsim' = wheel data)")
    p.add_argument("--planet", choices=PLANETS, default="flat")
    add_json_option(p)


def _cmd_inputs(args) -> int:
    from ..fdm import open_plant
    plant = open_plant(args.aircraft, args.root, args.planet)
    specs = [c.spec for c in plant.inputs.values()]
    if args.json:
        print_json({"aircraft": plant.aircraft, "inputs": [s.to_dict() for s in specs],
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


def _add_checkcases_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="*", help="aircraft (default: every one with stored cases)")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--folder", type=Path, default=None, help="stored cases (default: the project's checkcases/, or the installed package's copy)")
    p.add_argument("--update", action="store_true", help="rewrite the stored cases from this run")
    add_json_option(p)


def _cmd_checkcases(args) -> int:
    from ..checkcases import run_checkcases
    report = run_checkcases(args.aircraft or None, root=args.root, folder=args.folder, update=args.update)
    if args.json:
        print_json(report.to_dict())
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


def _add_icd_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
    p.add_argument("aircraft", nargs="?", default="UltraStick25e")
    p.add_argument("--root", default=None, help="JSBSim root (default: the built-in aircraft)")
    p.add_argument("--out", type=Path, default=Path("."), help="output folder (default: here)")
    add_json_option(p)


def _cmd_icd(args) -> int:
    from ..fdm import open_plant
    from ..simulation.icd import icd_rows, write_icd
    plant = open_plant(args.aircraft, args.root)
    paths = write_icd(args.out, plant)
    rows = icd_rows(plant)
    if args.json:
        print_json({"aircraft": plant.aircraft, "files": [str(p) for p in paths], "signals": rows})
    else:
        for row in rows:
            print(f"{row['index']:4d} {row['name']:<18} {row['unit']:<8} {row['description']}")
        print("written: " + ", ".join(str(p) for p in paths))
    return 0


def commands() -> tuple[Command, ...]:
    """The aircraft commands (their handlers as the module holds them now)."""
    return (
        Command("build", "generate the JSBSim XML tree from the aircraft descriptions", _add_build_arguments,
                _cmd_build),
        Command("check", "load aircraft in JSBSim: warnings, mass properties, schema", _add_check_arguments,
                _cmd_check),
        Command("inputs", "the inputs of an aircraft: units, ranges, roles, trim rules", _add_inputs_arguments,
                _cmd_inputs,
                description="List an aircraft's inputs (its registry): unit, range, what each drives, its "
                            "role and its trim default."),
        Command("checkcases", "re-run the stored check cases (UMN model_check) and compare",
                _add_checkcases_arguments, _cmd_checkcases,
                description="Re-run trim, modes, a doublet and a SIL run of each aircraft with stored "
                            "cases (checkcases/) and compare; exit 1 if a number is beyond its "
                            "tolerance. --update stores this run."),
        Command("icd", "the list of logged signals as CSV and .xlsx", _add_icd_arguments, _cmd_icd),
    )
