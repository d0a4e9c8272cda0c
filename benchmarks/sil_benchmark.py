"""SIL benchmark: real-time factor of a 60 s Ultra Stick run with a controller in the loop.

Runs, all from the same trim with the same sensors, servos, UMN phi-step references and logging,
beside JSBSim's steps alone (bare JSBSim, the baseline of ``simulate_benchmark.py``):

* open loop: no controller (sensors evaluated once for the whole run, the baseline);
* null controller: a Python controller that returns no command (the cost of the closed loop
  itself: sensors every frame, the delay line, the call);
* Python baseline: the UMN baseline law in Python;
* C baseline: the same law as C flight code through ctypes.

The controller's own share of a run is the time spent in its ``step`` calls (measured around each
call) over the run's time; the null controller's run shows what the closed loop costs besides the
controller (sensors every frame, the delay line, the servos moving). Medians of ``--repeat`` runs
in one process.

Run:  python benchmarks/sil_benchmark.py [--json] [--repeat N]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import uavtools as ut
from uavtools.control import Baseline, FlightCode
from uavtools.control.references import umn_phi_steps
from uavtools.simulation import simulate
from uavtools.simulation.runner import DEFAULT_JSBSIM_RATE_HZ

DURATION_S = 60.0


class Timed:
    """A controller with the time of its ``step`` calls added up."""

    def __init__(self, inner):
        self.inner, self.step_s = inner, 0.0
        self.name = getattr(inner, "name", type(inner).__name__)
        if hasattr(inner, "step_vector"):
            self.step_vector = self._timed_vector

    def reset(self, config):
        self.inner.reset(config)

    def step(self, t, sensors, references):
        started = time.perf_counter()
        commands = self.inner.step(t, sensors, references)
        self.step_s += time.perf_counter() - started
        return commands

    def _timed_vector(self, t, sensors, references):
        started = time.perf_counter()
        commands = self.inner.step_vector(t, sensors, references)
        self.step_s += time.perf_counter() - started
        return commands


class Null:
    """A controller that commands nothing."""

    def reset(self, config):
        pass

    def step(self, t, sensors, references):
        return {}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    plant = result.plant
    references = umn_phi_steps()
    controllers = {"open_loop": None, "null_controller": Null, "python_baseline": Baseline,
                   "c_baseline": lambda: FlightCode("baseline")}

    def run(make):
        controller = Timed(make()) if make else None
        started = time.perf_counter()
        log = simulate(trim=result, plant=plant, controller=controller,
                       references=references if controller else None, duration=DURATION_S, seed=1)
        elapsed = time.perf_counter() - started
        assert log.status == "completed", log.message
        return elapsed, (controller.step_s if controller else 0.0)

    def bare():
        """JSBSim's steps alone from the same trim at the same rate (the baseline)."""
        plant.apply(result.x, result.u)
        plant.set_integration(1.0 / DEFAULT_JSBSIM_RATE_HZ)
        fdm = plant.fdm
        started = time.perf_counter()
        for _ in range(int(round(DURATION_S * DEFAULT_JSBSIM_RATE_HZ))):
            fdm.run()
        return time.perf_counter() - started

    run(controllers["c_baseline"])                     # builds the C library, warms up
    times = {k: [] for k in ("bare_jsbsim", *controllers)}
    steps = {k: [] for k in controllers}
    for _ in range(args.repeat):
        times["bare_jsbsim"].append(bare())
        for name, make in controllers.items():
            elapsed, step_s = run(make)
            times[name].append(elapsed)
            steps[name].append(step_s / elapsed)
    median = {k: statistics.median(v) for k, v in times.items()}
    share = {k: statistics.median(steps[k]) for k in ("null_controller", "python_baseline", "c_baseline")}
    report = {"duration_s": DURATION_S, "frame_rate_hz": 50.0, "median_wall_s": median,
              "real_time_factor": {k: DURATION_S / v for k, v in median.items()},
              "ratio_to_open_loop": {k: v / median["open_loop"] for k, v in median.items()},
              "ratio_to_bare_jsbsim": {k: v / median["bare_jsbsim"] for k, v in median.items()},
              "controller_share_of_run": share,
              "per_frame_us": {k: v / (DURATION_S * 50.0) * 1e6 for k, v in median.items()}}
    if args.json:
        print(json.dumps(report))
        return 0
    print(f"60 s Ultra Stick SIL run, 50 Hz, UMN phi steps (medians of {args.repeat}):")
    for k, v in median.items():
        print(f"  {k:<16} {v * 1e3:8.1f} ms  real-time factor {DURATION_S / v:6.0f}  "
              f"x{report['ratio_to_bare_jsbsim'][k]:.2f} of bare JSBSim  "
              f"x{report['ratio_to_open_loop'][k]:.2f} of open loop  {report['per_frame_us'][k]:6.1f} us/frame")
    for k, v in share.items():
        print(f"  {k}: its step calls take {100 * v:.1f} % of its run")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
