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
                        help="the per-frame cost of each stage of the everything-on run instead")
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
        breakdown = per_frame_breakdown(lambda: run(True), int(round(DURATION_S * 50.0)))
        if args.json:
            print(json.dumps({"per_frame_us": breakdown}))
        else:
            print("everything on, per frame (us; stage timers cost about 0.1 us each, subtracted):")
            for k, v in breakdown.items():
                print(f"  {k:<28} {v:7.2f}")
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


def per_frame_breakdown(run, frames: int) -> dict:
    """Wall time per frame of each stage of the per-frame loop, from timers around the stage
    methods (JSBSim's steps timed inside the actuator stage), the timers' own cost subtracted."""
    from uavtools.fdm import frame as frame_module
    from uavtools.simulation import stages
    totals, calls = {}, {}

    def timed(name, function):
        def wrapper(*a, **k):
            started = time.perf_counter()
            try:
                return function(*a, **k)
            finally:
                totals[name] = totals.get(name, 0.0) + time.perf_counter() - started
                calls[name] = calls.get(name, 0) + 1
        return wrapper

    overhead_calls = 200000
    noop = timed("noop", lambda: None)
    started = time.perf_counter()
    for _ in range(overhead_calls):
        noop()
    timer_s = (time.perf_counter() - started) / overhead_calls    # a timed call of nothing
    patched = [(stages.AirStage, "step"), (stages.CommandStage, "frame"), (stages.ActuatorStage, "frame"),
               (frame_module.FrameReader, "read")]
    originals = [(cls, name, getattr(cls, name)) for cls, name in patched]
    init = frame_module.InputWriter.__init__

    def writer_init(self, *a, **k):
        init(self, *a, **k)
        self.step = timed("jsbsim steps", self.step)
    run()                                                        # warm-up
    try:
        for cls, name, function in originals:
            setattr(cls, name, timed(f"{cls.__name__}.{name}", function))
        frame_module.InputWriter.__init__ = writer_init
        totals.clear()
        calls.clear()
        wall = run()
    finally:
        for cls, name, function in originals:
            setattr(cls, name, function)
        frame_module.InputWriter.__init__ = init
    per_frame = {name: (totals[name] - calls[name] * timer_s) / frames * 1e6 for name in totals}
    steps = per_frame.get("jsbsim steps", 0.0)
    per_frame["ActuatorStage.frame"] -= steps + calls.get("jsbsim steps", 0) / frames * timer_s * 1e6
    rest = wall / frames * 1e6 - sum(per_frame.values()) - sum(calls.values()) / frames * timer_s * 1e6
    per_frame["loop, log, checks, set-up"] = rest
    per_frame["total"] = wall / frames * 1e6
    return {("servos (ActuatorStage.frame without the steps)" if k == "ActuatorStage.frame" else k): v
            for k, v in per_frame.items()}


if __name__ == "__main__":
    sys.exit(main())
