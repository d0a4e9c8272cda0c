"""Run every benchmark of this folder, one after the other, each against its own baseline.

Each benchmark measures uavtools against a baseline taken in the same run (JSBSim's own trim and
FGLinearization, bare JSBSim stepping, a plain loop, the pacing alone) and reports ratios; nothing
here is enforced. ``--quick`` runs each with a small size (a smoke run of a few minutes whose ratios
are noisier); without it the full sizes take about 25 minutes on two cores.

Run:  python benchmarks/run_all.py [--quick] [--only NAME ...] [--json]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent

#: each benchmark and the arguments of its quick run
BENCHMARKS = {
    "trim": ["--quick"],
    "linearize": ["--repeat", "3", "--timeout", "20"],
    "simulate": ["--repeat", "3"],
    "sil": ["--repeat", "1"],
    "sweep": ["--points", "100"],
    "campaign": ["--sil-cases", "10", "--sweep-points", "50", "--no-dask"],
    "pil": ["--duration", "5"],
    "stock_aircraft": ["--only", "c172p", "737", "--no-fglin"],
}


def script(name: str) -> Path:
    return HERE / (f"{name}.py" if name == "stock_aircraft" else f"{name}_benchmark.py")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes: a smoke run of a few minutes")
    parser.add_argument("--only", nargs="+", choices=sorted(BENCHMARKS), metavar="NAME",
                        help=f"only these ({', '.join(BENCHMARKS)})")
    parser.add_argument("--json", action="store_true", help="print one JSON object: each benchmark's own")
    args = parser.parse_args(argv)
    names = args.only or list(BENCHMARKS)
    results: dict[str, object] = {}
    failed = []
    for name in names:
        command = [sys.executable, str(script(name))] + (BENCHMARKS[name] if args.quick else [])
        if args.json:
            command.append("--json")
        else:
            print(f"== {name}: {' '.join(command[1:])}", flush=True)
        start = time.perf_counter()
        run = subprocess.run(command, stdout=subprocess.PIPE if args.json else None, text=True)
        wall_s = time.perf_counter() - start
        if run.returncode != 0:
            failed.append(name)
        if args.json:
            try:
                results[name] = {"wall_time_s": wall_s, "exit": run.returncode, "result": json.loads(run.stdout)}
            except json.JSONDecodeError:
                results[name] = {"wall_time_s": wall_s, "exit": run.returncode, "result": None}
        else:
            print(f"== {name}: exit {run.returncode}, {wall_s:.1f} s\n", flush=True)
    if args.json:
        print(json.dumps(results))
    elif failed:
        print(f"failed: {', '.join(failed)}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
