"""PIL benchmark: loop latency and frame jitter of paced runs on loopback, both wire formats.

For each frame rate (50 and 200 Hz) and wire (the UMN-style packet with ``uavtools flightcode
--controller baseline`` in a second process; MAVLink 2 HIL with a pymavlink peer in a second
process), a ``--duration`` (default 60 s) paced run of the Ultra Stick 25e. Baseline, measured in
the same run: the same paced run with the baseline law in-process (no link), whose frame lateness is
the pacing's own. Reported: frame lateness p99 and max, frames late (more than a frame period), the
loop latency (sensor packet out to the command that answers it: median, p99, max), commands lost
or late. Goal (issue 18): p99 lateness under 2 ms and no missed frame at 50 Hz. Not enforced.

Run:  python benchmarks/pil_benchmark.py [--duration S] [--json]
"""

from __future__ import annotations

import argparse
import json
import socket
import subprocess
import sys
import time

import numpy as np

from uavtools.control.sil import controller_from
from uavtools.fdm.plant import plant_for
from uavtools.pil import run_pil
from uavtools.simulation import simulate
from uavtools.simulation.settings import default_jsbsim_rate
from uavtools.trimming import trim

_PEER = r"""
import sys, time
from pymavlink import mavutil
m = mavutil.mavlink_connection(f"udpout:127.0.0.1:{sys.argv[1]}", source_system=2, dialect="common")
last, idle = 0.0, time.time()
while time.time() - idle < 5:
    if time.time() - last > 0.5:
        m.mav.heartbeat_send(1, 0, 0, 0, 4); last = time.time()
    msg = m.recv_match(blocking=True, timeout=0.05)
    if msg is None or msg.get_type() != "HIL_SENSOR":
        continue
    idle = time.time()
    c = [0.0] * 16; c[1] = -0.1; c[3] = 0.57
    m.mav.hil_actuator_controls_send(msg.time_usec, c, 0, 0)
"""


class _Lateness:
    """The baseline law in-process, recording how late each frame's step is."""

    def __init__(self):
        self.law = controller_from("baseline")
        self.lateness = []
        self.start = None

    def reset(self, config):
        self.law.reset(config)

    def step(self, t, sensors, references):
        now = time.perf_counter()
        if self.start is None:
            self.start = now - t
        self.lateness.append(max(0.0, now - self.start - t))
        return self.law.step(t, sensors, references)


def _port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _baseline(duration: float, rate: float) -> dict:
    from uavtools.control.references import umn_phi_steps
    plant = plant_for("UltraStick25e")
    law = _Lateness()
    simulate(trim=trim(plant, {}), plant=plant, duration=duration, frame_rate=rate, controller=law,
             references=umn_phi_steps(), pace=1.0, jsbsim_rate=default_jsbsim_rate(rate))
    late = np.array(law.lateness)
    return {"frame_lateness_s": {"p99": float(np.percentile(late, 99)), "max": float(late.max())},
            "frames_late": int(np.sum(late > 1.0 / rate))}


def _link_run(wire: str, duration: float, rate: float) -> dict:
    port = _port()
    if wire == "umn":
        peer = subprocess.Popen([sys.executable, "-m", "uavtools", "flightcode", "--link",
                                 f"udp:127.0.0.1:{port}", "--idle-timeout", "5", "--json"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    else:
        peer = subprocess.Popen([sys.executable, "-c", _PEER, str(port)], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
    try:
        result = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", wire=wire, duration=duration,
                         frame_rate=rate, paced=True, failsafe_after_s=duration + 1.0)
    finally:
        peer.wait(timeout=30)
    link = result.link
    return {k: link[k] for k in ("frame_lateness_s", "frames_late", "latency_s", "commands_lost",
                                 "commands_late", "sensor_packets")}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=60.0)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    rows = []
    for rate in (50.0, 200.0):
        rows.append({"rate_hz": rate, "wire": "none (in-process baseline)", **_baseline(args.duration, rate)})
        for wire in ("umn", "mavlink"):
            rows.append({"rate_hz": rate, "wire": wire, **_link_run(wire, args.duration, rate)})
    if args.json:
        print(json.dumps({"duration_s": args.duration, "runs": rows}))
        return 0
    print(f"paced runs of {args.duration:g} s on loopback (ms)")
    print(f"  {'rate':>5} {'wire':<27} {'late p99':>9} {'late max':>9} {'frames late':>12} "
          f"{'lat median':>11} {'lat p99':>8} {'lost':>5} {'late cmds':>10}")
    for r in rows:
        lat = r.get("latency_s", {})
        print(f"  {r['rate_hz']:5g} {r['wire']:<27} {r['frame_lateness_s']['p99'] * 1e3:9.3f} "
              f"{r['frame_lateness_s']['max'] * 1e3:9.3f} {r['frames_late']:12d} "
              f"{lat.get('median', float('nan')) * 1e3:11.3f} {lat.get('p99', float('nan')) * 1e3:8.3f} "
              f"{r.get('commands_lost', 0):5d} {r.get('commands_late', 0):10d}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
