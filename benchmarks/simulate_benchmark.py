"""Simulation benchmark: real-time factor of a 60 s Ultra Stick run at 50 Hz frames.

* everything on: Dryden turbulence, a 1-cosine gust, steady wind, sensors, servos, an elevator
  doublet, logging;
* everything off: no environment, no sensors, no servos (logging stays: it is the output);
* bare JSBSim: ``fdm.run()`` alone at the same JSBSim rate and integrators, from the same trim
  (the baseline).

The three runs alternate ``--repeat`` times in the same process. Medians and the least of the
runs are reported, with their ratios to the baseline: on a machine shared with other work the
least time of each (the run another process disturbed least) gives the steadier ratio.

Run:  python benchmarks/simulate_benchmark.py [--json] [--repeat N] [--jsbsim-rate HZ]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from array import array

import uavtools as ut
from uavtools.environment import DiscreteGust, Environment, SteadyWind, Turbulence
from uavtools.simulation import Doublet, simulate

DURATION_S = 60.0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--repeat", type=int, default=9)
    parser.add_argument("--jsbsim-rate", type=float, default=None,
                        help="JSBSim steps per second (default: the project default)")
    parser.add_argument("--breakdown", action="store_true",
                        help="where the time of the everything-on run goes instead (as fractions of "
                             "the bare steps)")
    args = parser.parse_args(argv)
    from uavtools.simulation.runner import DEFAULT_JSBSIM_RATE_HZ
    rate = args.jsbsim_rate or DEFAULT_JSBSIM_RATE_HZ
    result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    env = Environment(wind=SteadyWind(3.0, math.radians(30)), turbulence=Turbulence(2.0),
                      gust=DiscreteGust(5.0, (10.0, 10.0, 10.0), (0.5, 0.5, 1.0)))
    doublet = Doublet("elevator", 2.0, 1.0, math.radians(2))

    def bare():
        plant = result.plant
        plant.apply(result.x, result.u)
        fdm = plant.fdm
        plant.set_integration(1.0 / rate)
        started = time.perf_counter()
        for _ in range(int(round(DURATION_S * rate))):
            fdm.run()
        return time.perf_counter() - started

    def run(on: bool):
        started = time.perf_counter()
        log = simulate(trim=result, inputs=doublet if on else None, env=env if on else None,
                       sensors="default" if on else None, actuators="default" if on else None,
                       duration=DURATION_S, jsbsim_rate=rate, seed=1)
        elapsed = time.perf_counter() - started
        assert log.status == "completed", log.message
        return elapsed

    if args.breakdown:
        breakdown = run_breakdown(lambda: run(True), bare, int(round(DURATION_S * 50.0)), args.repeat)
        if args.json:
            print(json.dumps(breakdown))
        else:
            print(f"everything on, where the time of a 60 s run goes (medians of {args.repeat} runs, "
                  "each beside a bare JSBSim run):")
            for k, v in breakdown["parts"].items():
                print(f"  {k:<44} {v['us_per_frame']:7.2f} us/frame  {v['of_bare']:6.3f} x bare")
        return 0
    times = {"bare_jsbsim": [], "everything_off": [], "everything_on": []}
    for _ in range(args.repeat):
        times["bare_jsbsim"].append(bare())
        times["everything_off"].append(run(False))
        times["everything_on"].append(run(True))
    median = {k: statistics.median(v) for k, v in times.items()}
    least = {k: min(v) for k, v in times.items()}
    rtf = {k: DURATION_S / v for k, v in median.items()}
    report = {"jsbsim_rate_hz": rate, "frame_rate_hz": 50.0, "duration_s": DURATION_S,
              "median_wall_s": median, "least_wall_s": least, "real_time_factor": rtf,
              "slowdown_vs_bare": {k: median[k] / median["bare_jsbsim"] for k in median},
              "slowdown_vs_bare_least": {k: least[k] / least["bare_jsbsim"] for k in least}}
    if args.json:
        print(json.dumps(report))
        return 0
    print(f"60 s Ultra Stick run, 50 Hz frames, JSBSim at {rate:g} Hz ({args.repeat} runs each, "
          "alternating):")
    for k in ("bare_jsbsim", "everything_off", "everything_on"):
        print(f"  {k:<15} median {median[k] * 1e3:7.1f} ms (real-time factor {rtf[k]:5.0f}, "
              f"x{report['slowdown_vs_bare'][k]:.2f} of bare JSBSim); least {least[k] * 1e3:7.1f} ms "
              f"(x{report['slowdown_vs_bare_least'][k]:.2f})")
    return 0


def run_breakdown(run, bare, frames: int, repeat: int) -> dict:
    """Where the everything-on run's time goes, from timers around the run's parts (set-up before
    the frames, the frames, the log after them) and JSBSim's own steps timed alone (``bare``) in
    the same process, medians of ``repeat`` runs; each part per frame and as a fraction of the
    bare steps. The frames' Python work is the frames less the bare steps; its two per-frame
    pieces, the frame read and the environment step, are timed alone on the run's own objects."""
    from uavtools.simulation import runner

    parts = {k: [] for k in ("jsbsim_steps", "frames_python", "frame_read", "environment", "setup", "log", "total")}
    loop, log_time, probes = {}, {}, {}
    fly, make_log = runner._Run._fly_open_loop, runner._Run._log

    def timed_fly(self, reader, air, commands, actuator, rows, applied, row):
        probes.update(reader=reader, air=air, row=row)
        started = time.perf_counter()
        try:
            return fly(self, reader, air, commands, actuator, rows, applied, row)
        finally:
            loop["s"] = time.perf_counter() - started

    def timed_log(self, *a, **k):
        started = time.perf_counter()
        try:
            return make_log(self, *a, **k)
        finally:
            log_time["s"] = time.perf_counter() - started

    run()                                                        # warm-up
    runner._Run._fly_open_loop, runner._Run._log = timed_fly, timed_log
    try:
        for _ in range(repeat):
            steps = bare()
            total = run()
            parts["jsbsim_steps"].append(steps)
            parts["frames_python"].append(loop["s"] - steps)
            parts["log"].append(log_time["s"])
            parts["setup"].append(total - loop["s"] - log_time["s"])
            parts["total"].append(total)
            reader, air, row = probes["reader"], probes["air"], probes["row"]
            rows = array("d")
            started = time.perf_counter()
            for _ in range(frames):
                rows.fromlist(reader.read())
            parts["frame_read"].append(time.perf_counter() - started)
            started = time.perf_counter()
            for k in range(frames):
                air.step(k, 0.0, row[0], row[1], row[2], 17.0)
            parts["environment"].append(time.perf_counter() - started)
    finally:
        runner._Run._fly_open_loop, runner._Run._log = fly, make_log
    median = {k: statistics.median(v) for k, v in parts.items()}
    labels = {"jsbsim_steps": "JSBSim's steps (bare, the baseline)",
              "frames_python": "the frames' Python work (frames - steps)",
              "frame_read": "  of it: the frame read and log (alone)",
              "environment": "  of it: the environment step (alone)",
              "setup": "set-up (environment series, noise, stages)",
              "log": "the log (SI, sensors, derived)", "total": "total"}
    return {"frames": frames, "parts": {labels[k]: {"us_per_frame": v / frames * 1e6,
                                                    "of_bare": v / median["jsbsim_steps"]}
                                        for k, v in median.items()}}


if __name__ == "__main__":
    sys.exit(main())
