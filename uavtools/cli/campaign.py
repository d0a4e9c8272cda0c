"""The ``campaign`` command: envelope sweeps and Monte Carlo runs from a TOML specification."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Sequence

from ..errors import EXIT_FAILURE, EXIT_INTERRUPTED, InputError
from .options import add_json_option, print_json
from .table import Command

__all__ = ["commands"]


def _add_arguments(p: argparse.ArgumentParser, input_names: Sequence[str]) -> None:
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
    add_json_option(p)


def _cmd_campaign(args) -> int:
    from ..campaigns import campaign, describe_parameters
    if args.parameters:
        rows = describe_parameters()
        if args.json:
            print_json({"parameters": rows})
        else:
            for r in rows:
                print(f"  {r['name']:<26} {r['stage']:<12} {r['unit'] or '-':<8} {r['description']}")
        return 0
    if args.spec is None:
        raise InputError("give the campaign specification (a TOML file), or --parameters", field="SPEC")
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
        print_json(result.to_dict())
    else:
        print(f"campaign {result.spec.name}: {result.spec.case_count} {result.spec.kind} cases, "
              f"{result.ran} run now in {result.wall_time_s:.3g} s ({result.cases_per_second:.3g} cases/s, "
              f"{result.executor}, {result.workers} worker{'s' if result.workers > 1 else ''})")
        print("  status: " + ", ".join(f"{k} {v}" for k, v in sorted(summary["status"].items())))
        print(f"  {'result (ok cases, SI)':<40} {'mean':>11} {'std':>11} {'min':>11} {'max':>11}")
        for name, m in summary["metrics"].items():
            print(f"  {name:<40} {m['mean']:>11.5g} {m['std']:>11.5g} {m['min']:>11.5g} {m['max']:>11.5g}")
        print(f"  records, results.parquet, summary.json{'' if args.no_plots else ' and plots'} in {result.folder}")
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


def commands() -> tuple[Command, ...]:
    """The ``campaign`` command."""
    return (Command("campaign", "envelope sweeps and Monte Carlo runs from a TOML specification", _add_arguments,
                    _cmd_campaign),)
