"""Trim benchmark: uavtools' trim against JSBSim's own trim on the same XML, over a grid.

Grid: V_s 12..30 m/s step 2 (FASER, ``--aircraft FASER``: 14..32 m/s; the Beaver, ``--aircraft
Beaver``: 35..55 m/s with psidot 0/3/6/9 deg/s; the Aerosonde, ``--aircraft Aerosonde``: 18..30 m/s
with psidot 0/5/10/15 deg/s, at its load-time 2 kg of fuel), gamma -6..+6 deg step 3, psidot 0/10/20/30 deg/s
(200 points), plus beta 5 and 10 deg at level flight for every V_s (20
points). A failed point counts
as *infeasible* only with a certificate (``TrimError.limits``): a converged trim with the throttle at
an end and gamma freed, or the elevator at a stop and V_s freed, that reaches less than the target
(the steepest climb there is, the slowest speed the elevator can hold). Every other failure is a
solver failure.

Baseline, measured in the same run: JSBSim's ``do_simple_trim`` (full mode, turn mode with the
equivalent bank for psidot) on the same grid, and on a c172x grid where JSBSim's trim works.
Times are reported as medians and ratios, not enforced.

The floor: the cost of one evaluation (JSBSim's ``run_ic`` and the property reads and writes of
the plant), measured on its own with the propeller already at the speed asked for and with it
placed afresh, times the evaluations a median trim makes of each kind; the median trim over that
floor is the solver's own overhead (its algebra and bookkeeping in Python).

Run:  python benchmarks/trim_benchmark.py [--aircraft UltraStick25e|FASER|Beaver|Aerosonde] [--json] [--quick]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time

import numpy as np

from uavtools.fdm import open_plant
from uavtools.fdm.initial import initial_condition_of
from uavtools.fdm.jsbsim_trim import jsbsim_trim
from uavtools.fdm.session import open_fdm
from uavtools.trimming import TrimError, trim

DEG = math.pi / 180.0


SPEEDS = {"UltraStick25e": (12, 30), "FASER": (14, 32), "Beaver": (35, 55), "Aerosonde": (18, 30)}
#: turn rates of the grid, deg/s (the Beaver turns slower: 9 deg/s at 45 m/s is a 35 deg bank)
TURN_RATES = {"UltraStick25e": (0, 10, 20, 30), "FASER": (0, 10, 20, 30), "Beaver": (0, 3, 6, 9),
              "Aerosonde": (0, 5, 10, 15)}


def grid(quick: bool = False, aircraft: str = "UltraStick25e"):
    low, high = SPEEDS[aircraft]
    speeds = range(low, high + 1, 2) if not quick else (low, (low + high) // 2, high)
    points = [{"V_s": float(V), "gamma": g * DEG, "psidot": w * DEG}
              for V in speeds for g in (-6, -3, 0, 3, 6) for w in TURN_RATES[aircraft]]
    points += [{"V_s": float(V), "gamma": 0.0, "beta": b * DEG} for V in speeds for b in (5, 10)]
    return points


def run_uavtools(points, plant):
    rows = []
    for target in points:
        started = time.perf_counter()
        placed = getattr(plant.engine, "placements", 0)
        try:
            result = trim(plant, target)
            rows.append({"target": target, "ok": True, "time_s": result.wall_time_s,
                         "max_residual": result.max_residual, "evaluations": result.evaluations,
                         "placements": getattr(plant.engine, "placements", 0) - placed})
        except TrimError as error:
            elapsed = time.perf_counter() - started
            rows.append({"target": target, "ok": False, "time_s": elapsed,
                         "infeasible": "; ".join(str(f) for f in error.limits) or None,
                         "reason": str(error)})
    return rows


def run_jsbsim(points, session, ic):
    rows = []
    for target in points:
        outcome = jsbsim_trim(session, {**target, "h": ic["h"], "psi": ic["psi"]},
                              latitude=ic["latitude"], longitude=ic["longitude"])
        rows.append({"target": target, "ok": outcome.success, "time_s": outcome.wall_time_s})
    return rows


def evaluation_cost(plant, repeat: int = 2000) -> dict:
    """Seconds per evaluation at the straight-and-level trim, alternating between two neighbouring
    points as a trim's differences do: an electric aircraft's with the propeller already at the
    speed asked for (only the airframe state changes) and with it placed afresh (the speed
    alternating by 1e-6 of itself); another engine's with the throttle alternating by 1e-6 (the
    engine marched to its new equilibrium). The least of 5 runs."""
    result = trim(plant, {"V_s": 17.0 if plant.engine.has_speed_state else 45.0})
    x, u = result.x.tolist(), result.u.tolist()
    x_other, u_other = list(x), list(u)
    x_other[6] *= 1.0 + 1e-6                      # body u
    speed = list(x)
    if plant.engine.has_speed_state:
        speed[-1] *= 1.0 + 1e-6
    else:
        u_other[plant.input_names.index(plant.registry.by_role("thrust"))] *= 1.0 + 1e-6

    def best(points):
        runs = []
        for _ in range(5):
            started = time.perf_counter()
            for k in range(repeat):
                plant.evaluate(*points[k % 2])
            runs.append((time.perf_counter() - started) / repeat)
        return min(runs)
    if not plant.engine.has_speed_state:
        return {"evaluation_s": best(((x, u), (x, u_other)))}
    return {"evaluation_s": best(((x, u), (x_other, u))), "placed_evaluation_s": best(((x, u), (speed, u)))}


def floor_of(rows, cost) -> float:
    """The median trim's evaluations times the cost of one (placed ones at their own cost)."""
    solved = [r for r in rows if r["ok"]]
    if not solved:
        return float("nan")
    n = statistics.median(r["evaluations"] for r in solved)
    placed = statistics.median(r.get("placements", 0) for r in solved)
    return (n - placed) * cost["evaluation_s"] + placed * cost.get("placed_evaluation_s", 0.0)


def percentile(values, q):
    return float(np.percentile(values, q)) if values else float("nan")


def summary(ours, theirs):
    feasible = [r for r in ours if r["ok"] or not r.get("infeasible")]
    solved = [r for r in ours if r["ok"]]
    times = [r["time_s"] for r in solved]
    jsb_ok = [r for r in theirs if r["ok"]]
    jsb_times = [r["time_s"] for r in theirs]
    jsb_on_feasible = [t for t, o in zip(theirs, ours) if o["ok"]]
    return {
        "points": len(ours),
        "certified_infeasible": len(ours) - len(feasible),
        "feasible": len(feasible),
        "uavtools_success_rate": len(solved) / len(feasible) if feasible else float("nan"),
        "uavtools_median_s": statistics.median(times) if times else float("nan"),
        "uavtools_p95_s": percentile(times, 95),
        "uavtools_max_residual": max((r["max_residual"] for r in solved), default=float("nan")),
        "uavtools_median_evaluations": statistics.median([r["evaluations"] for r in solved])
        if solved else float("nan"),
        "jsbsim_success_rate": len(jsb_ok) / len(theirs) if theirs else float("nan"),
        "jsbsim_success_rate_on_feasible": (sum(t["ok"] for t in jsb_on_feasible) / len(jsb_on_feasible))
        if jsb_on_feasible else float("nan"),
        "jsbsim_median_s": statistics.median(jsb_times) if jsb_times else float("nan"),
        "time_ratio_uavtools_to_jsbsim": (statistics.median(times) / statistics.median(jsb_times))
        if times and jsb_times else float("nan"),
        "solver_failures": [r["target"] for r in ours if not r["ok"] and not r.get("infeasible")],
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--quick", action="store_true", help="a smaller grid (for a smoke run)")
    parser.add_argument("--aircraft", choices=sorted(SPEEDS), default="UltraStick25e",
                        help="the uavtools aircraft of the grid (default UltraStick25e)")
    args = parser.parse_args(argv)

    plant = open_plant(args.aircraft)
    points = grid(args.quick, args.aircraft)
    ours = run_uavtools(points, plant)
    ic = initial_condition_of(plant.session)
    theirs = run_jsbsim(points, open_fdm(args.aircraft), ic)
    ultrastick = summary(ours, theirs)
    cost = evaluation_cost(plant)
    ultrastick.update(evaluation_cost=cost, floor_s=floor_of(ours, cost),
                      median_placements=statistics.median(r.get("placements", 0) for r in ours if r["ok"]))

    c172_points = [{"V_s": float(V), "gamma": g * DEG} for V in (35, 40, 45, 50, 55)
                   for g in (-3, 0, 3)][: 3 if args.quick else None]
    c172_plant = open_plant("c172x", "jsbsim")
    c172_ours = run_uavtools([{**p, "h": 1000.0} for p in c172_points], c172_plant)
    c172_theirs = run_jsbsim(c172_points, open_fdm("c172x", root="jsbsim"),
                             {"h": 1000.0, "psi": 0.0, "latitude": 0.0, "longitude": 0.0})
    c172 = summary(c172_ours, c172_theirs)
    cost = evaluation_cost(c172_plant, repeat=50)
    c172.update(evaluation_cost=cost, floor_s=floor_of(c172_ours, cost), median_placements=0)
    report = {args.aircraft: ultrastick, "c172x": c172}
    if args.json:
        print(json.dumps(report))
        return 0
    for name, s in report.items():
        print(f"{name}: {s['points']} points, {s['certified_infeasible']} certified infeasible, "
              f"{s['feasible']} feasible")
        print(f"  uavtools: success {100 * s['uavtools_success_rate']:.1f} % of feasible, median "
              f"{1e3 * s['uavtools_median_s']:.1f} ms, 95th percentile {1e3 * s['uavtools_p95_s']:.1f} ms, "
              f"max residual {s['uavtools_max_residual']:.1e}, median "
              f"{s['uavtools_median_evaluations']:.0f} JSBSim evaluations")
        print(f"  JSBSim do_trim: success {100 * s['jsbsim_success_rate']:.1f} % of all points "
              f"({100 * s['jsbsim_success_rate_on_feasible']:.1f} % of those uavtools trims), median "
              f"{1e3 * s['jsbsim_median_s']:.1f} ms")
        print(f"  time ratio uavtools / JSBSim (medians): {s['time_ratio_uavtools_to_jsbsim']:.2f}")
        cost = s["evaluation_cost"]
        placed = (f", {1e6 * cost['placed_evaluation_s']:.0f} us with the propeller placed"
                  if "placed_evaluation_s" in cost else "")
        print(f"  one evaluation: {1e6 * cost['evaluation_s']:.0f} us{placed}; floor of the median "
              f"trim ({s['uavtools_median_evaluations']:.0f} evaluations, {s['median_placements']:.0f} "
              f"placed) {1e3 * s['floor_s']:.2f} ms; median / floor "
              f"{s['uavtools_median_s'] / s['floor_s']:.2f}")
        for target in s["solver_failures"]:
            print(f"  solver failure: {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
