"""Linearization benchmark: trim + full linearization + reduced models + mode tables, against JSBSim's
FGLinearization on the same aircraft, measured in the same run.

* uavtools: median over ``--repeat`` runs of the whole chain for the Ultra Stick at 17 m/s (and for the
  c172x at 45 m/s), on a reused plant (loading the aircraft is reported apart).
* FGLinearization: one run each at the uavtools trim, in a child process with a timeout (it takes
  minutes on the Ultra Stick and returns NaN, see the JSBSim notes).

Run:  python benchmarks/linearize_benchmark.py [--json] [--repeat N] [--timeout S]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import statistics
import sys
import time

import numpy as np

import uavtools as ut
from uavtools.fdm import open_plant
from uavtools.linearization import linearize


def chain(plant, target):
    started = time.perf_counter()
    result = ut.trim(plant, target)
    models = linearize(result)
    models.modes()
    models.transfer_functions()
    return time.perf_counter() - started, result, models


def _fglinearization(aircraft, root, target, queue):
    import jsbsim
    plant = open_plant(aircraft, root, "flat")
    result = ut.trim(plant, target)
    plant.apply(result.x, result.u)
    started = time.perf_counter()
    lin = jsbsim.FGLinearization(plant.fdm)
    elapsed = time.perf_counter() - started
    A = np.array(lin.system_matrix)
    queue.put({"time_s": elapsed, "finite": bool(np.all(np.isfinite(A))),
               "dt_after": plant.fdm.get_delta_t()})


def fglinearization(aircraft, root, target, timeout_s):
    queue = mp.get_context("spawn").Queue()
    process = mp.get_context("spawn").Process(target=_fglinearization,
                                              args=(aircraft, root, target, queue))
    started = time.perf_counter()
    process.start()
    process.join(timeout_s)
    if process.is_alive():
        process.terminate()
        process.join()
        return {"time_s": None, "timed_out_after_s": timeout_s}
    try:
        out = queue.get(timeout=5)
    except Exception:
        return {"time_s": None, "failed": True, "wall_s": time.perf_counter() - started}
    return out


def measure(aircraft, root, target, repeat):
    started = time.perf_counter()
    plant = open_plant(aircraft, root, "flat")
    load_s = time.perf_counter() - started
    times = []
    for _ in range(repeat):
        elapsed, result, models = chain(plant, target)
        times.append(elapsed)
    modes = [m for m in models.modes() if m.model == "full"]
    return {"load_s": load_s, "median_s": statistics.median(times), "min_s": min(times),
            "trim_s": result.wall_time_s, "linearize_s": models.wall_time_s,
            "modes": [(m.name, m.real, m.imag) for m in modes]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--repeat", type=int, default=20, help="runs of the uavtools chain")
    parser.add_argument("--timeout", type=float, default=120.0,
                        help="seconds FGLinearization may take per aircraft")
    args = parser.parse_args(argv)
    cases = {"UltraStick25e": (None, {"V_s": 17.0}), "FASER": (None, {"V_s": 23.0}),
             "c172x": ("jsbsim", {"V_s": 45.0, "h": 1000.0})}
    report = {}
    for name, (root, target) in cases.items():
        ours = measure(name, root, target, args.repeat)
        theirs = fglinearization(name, root, target, args.timeout)
        ratio = (theirs["time_s"] / ours["median_s"]) if theirs.get("time_s") else None
        report[name] = {"uavtools": ours, "FGLinearization": theirs, "speedup": ratio}
    if args.json:
        print(json.dumps(report))
        return 0
    for name, r in report.items():
        ours, theirs = r["uavtools"], r["FGLinearization"]
        print(f"{name}: uavtools trim + linearize + reduced models + modes: median "
              f"{1e3 * ours['median_s']:.1f} ms (trim {1e3 * ours['trim_s']:.1f} ms, linearization "
              f"{1e3 * ours['linearize_s']:.1f} ms; aircraft load {1e3 * ours['load_s']:.0f} ms once)")
        if theirs.get("time_s") is not None:
            print(f"  FGLinearization: {theirs['time_s']:.2f} s, finite: {theirs['finite']}, dt left at "
                  f"{theirs['dt_after']:g}; ratio FGLinearization / uavtools = {r['speedup']:.0f}")
        else:
            print(f"  FGLinearization: no result within {theirs.get('timed_out_after_s', '?')} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
