"""Sweep benchmark: trim + linearize points per second along an airspeed sweep (continuation).

``uavtools.simulation.workflows.airspeed_sweep`` of the Ultra Stick 25e, level flight, ``--points``
airspeeds evenly from 14 to 22 m/s (default 1000): each trim starts from its neighbours (the last
two trims extrapolated in airspeed, with the last trim's Jacobian). Baseline, measured in the same
run on the same plant: the same points trimmed cold (no ``initial``) and linearized, on every
``--baseline-every``-th point (default 10), scaled per point. Reported: wall time, points per
second, JSBSim evaluations per point (trim and linearization together) and the ratio to the
baseline; not enforced.

Run:  python benchmarks/sweep_benchmark.py [--points N] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

import uavtools as ut
from uavtools.fdm.plant import plant_for
from uavtools.linearization import linearize
from uavtools.simulation.workflows import airspeed_sweep


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1000)
    parser.add_argument("--baseline-every", type=int, default=10)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    speeds = np.linspace(14.0, 22.0, args.points).tolist()
    plant = plant_for("UltraStick25e")
    ut.trim(plant, {"V_s": 17.0})                                  # warm the plant up
    sweep = airspeed_sweep(plant, speeds, progress=False)
    cold = speeds[::args.baseline_every]
    started, before = time.perf_counter(), plant.evaluations
    for V in cold:
        linearize(ut.trim(plant, {"V_s": V}))
    cold_s_per_point = (time.perf_counter() - started) / len(cold)
    cold_evaluations = (plant.evaluations - before) / len(cold)
    report = {"aircraft": "UltraStick25e", "points": len(speeds),
              "converged": sum(1 for r in sweep.rows if r["ok"]),
              "wall_time_s": sweep.wall_time_s, "points_per_second": sweep.points_per_second,
              "evaluations_per_point": sweep.evaluations / len(speeds),
              "baseline_cold_points_per_second": 1.0 / cold_s_per_point,
              "baseline_cold_evaluations_per_point": cold_evaluations,
              "speedup_vs_cold": sweep.points_per_second * cold_s_per_point}
    if args.json:
        print(json.dumps(report))
    else:
        print(f"sweep of {report['points']} points ({report['converged']} trimmed): "
              f"{report['wall_time_s']:.2f} s, {report['points_per_second']:.1f} points/s, "
              f"{report['evaluations_per_point']:.1f} evaluations a point")
        print(f"cold trims (baseline, every {args.baseline_every}th point): "
              f"{report['baseline_cold_points_per_second']:.1f} points/s, "
              f"{report['baseline_cold_evaluations_per_point']:.1f} evaluations a point; "
              f"continuation {report['speedup_vs_cold']:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
