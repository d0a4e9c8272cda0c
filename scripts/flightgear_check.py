"""Real-client check: fly a generated aircraft hands-off in FlightGear (headless) and read it back.

Installs nothing itself. Needs ``fgfs`` (Debian 12: ``apt-get install flightgear``), ``Xvfb`` and
``dbus-run-session`` (``apt-get install xvfb dbus-x11``) and, for the screenshot, ImageMagick's
``import``. Starts ``fgfs`` under Xvfb with Mesa's softpipe renderer (llvmpipe freezes it after an
in-air start) in its own session, in the air at the cruise of the aircraft's initial condition, reads
airspeed, altitude, attitude and rpm over FlightGear's telnet property server on the loopback every
few seconds of simulated time, takes a screenshot, and stops FlightGear with its children.

Run:  python scripts/flightgear_check.py [AIRCRAFT] [--seconds 60] [--out DIR] [--json]
Exit: 0 flew (airborne, airspeed, height and bank near the start throughout), 1 it did not, 77 no
FlightGear here (what a skipped test reports).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]
SKIP = 77
PROPERTIES = {"time_s": "/sim/time/elapsed-sec", "airspeed_kt": "/velocities/airspeed-kt",
              "altitude_ft": "/position/altitude-ft", "roll_deg": "/orientation/roll-deg",
              "pitch_deg": "/orientation/pitch-deg", "heading_deg": "/orientation/heading-deg",
              "rpm": "/engines/engine/rpm", "running": "/engines/engine/running",
              "fdm_initialized": "/sim/fdm-initialized"}


def start_xvfb(display=None, timeout_s: float = 60.0):
    """Start Xvfb (800x600) and wait until it accepts clients; (process, display). Without a
    ``display`` Xvfb picks a free one (``-displayfd``), so that a second check started while the
    first one's server is still going away does not find the display taken."""
    command = ["Xvfb", "-screen", "0", "800x600x24", "-nolisten", "tcp"]
    read_end, write_end = os.pipe()
    try:
        if display is None:
            command += ["-displayfd", str(write_end)]
        else:
            command.insert(1, display)
        xvfb = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True, pass_fds=(write_end,))
        os.close(write_end)
        write_end = None
        if display is None:
            ready, text = time.time() + timeout_s, b""
            os.set_blocking(read_end, False)
            while not text.endswith(b"\n") and time.time() < ready and xvfb.poll() is None:
                try:
                    text += os.read(read_end, 64)
                except BlockingIOError:
                    time.sleep(0.1)
            if not text.strip().isdigit():
                xvfb.kill()
                raise RuntimeError(f"Xvfb did not start (exit {xvfb.poll()})")
            display = ":" + text.decode().strip()
        else:
            time.sleep(2.0)
        return xvfb, display
    finally:
        os.close(read_end)
        if write_end is not None:
            os.close(write_end)


def read_properties(port: int, paths, deadline_s: float = 20.0) -> dict:
    """One telnet connection: ``data`` mode, one ``get`` per path (one line each), ``quit``."""
    values = {}
    with socket.create_connection(("127.0.0.1", port), timeout=deadline_s) as s:
        s.settimeout(deadline_s)
        stream = s.makefile("rwb", buffering=0)
        stream.write(b"data\r\n")
        for name, path in paths.items():
            stream.write(f"get {path}\r\n".encode())
            line = stream.readline().decode(errors="replace").strip()
            values[name] = line
        stream.write(b"quit\r\n")
    return values


def _number(text: str):
    try:
        return float(text)
    except ValueError:
        return {"true": 1.0, "false": 0.0}.get(text.lower())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("aircraft", nargs="?", default="UltraStick25e")
    parser.add_argument("--seconds", type=float, default=60.0, help="hands-off flight, simulated s")
    parser.add_argument("--out", type=Path, default=None, help="folder for the log, the screenshot, fgfs output")
    parser.add_argument("--port", type=int, default=5501, help="telnet port on the loopback")
    parser.add_argument("--display", default=None,
                        help="X display to start Xvfb on (default: a free one, chosen by Xvfb)")
    parser.add_argument("--load-timeout", type=float, default=1500.0,
                        help="wall-clock s for loading and the flight (FlightGear under Xvfb with a "
                             "software renderer flies at about a fifth of real time)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    path = os.environ.get("PATH", "") + os.pathsep + "/usr/games"      # Debian installs fgfs there
    missing = [p for p in ("fgfs", "Xvfb", "dbus-run-session") if shutil.which(p, path=path) is None]
    if missing:
        print(f"flightgear check: skipped, not installed: {', '.join(missing)} "
              "(apt-get install flightgear xvfb dbus-x11)", file=sys.stderr)
        return SKIP
    sys.path.insert(0, str(PROJECT))
    from uavtools.describe import load_builtin
    d = load_builtin(args.aircraft)
    ic = d.initial_condition.values
    speed_kt = ic["u"].value * 3600.0 / 1852.0
    altitude_ft = max(ic["altitude"].value, 30.0) / 0.3048
    heading_deg = (ic["psi"].value * 180 / 3.141592653589793) % 360 if "psi" in ic else 0.0
    out = args.out or Path(tempfile.mkdtemp(prefix="uavtools-fg-"))
    out.mkdir(parents=True, exist_ok=True)
    fg_home = Path(tempfile.mkdtemp(prefix="uavtools-fghome-"))
    xvfb, display = start_xvfb(args.display)
    env = dict(os.environ, DISPLAY=display, FG_HOME=str(fg_home), GALLIUM_DRIVER="softpipe")
    command = ["dbus-run-session", "--", shutil.which("fgfs", path=path), f"--fg-aircraft={PROJECT / 'aircraft_xml' / 'aircraft'}",
               f"--aircraft={args.aircraft}", "--in-air", f"--altitude={altitude_ft:.0f}",
               f"--vc={speed_kt:.1f}", f"--heading={heading_deg:.1f}", "--disable-sound",
               "--disable-splash-screen", "--disable-terrasync", "--disable-real-weather-fetch",
               "--wind=0@0", "--turbulence=0", "--timeofday=noon", "--geometry=800x600",
               "--prop:/sim/current-view/view-number=1",          # the chase view: the model shows
               f"--telnet=socket,bi,10,127.0.0.1,{args.port},tcp"]
    log_file = open(out / "fgfs.log", "w")
    fgfs = subprocess.Popen(command, env=env, stdout=log_file, stderr=subprocess.STDOUT, start_new_session=True)
    samples, status = [], "did not start"
    try:
        started = time.time()
        start_sim = None
        while time.time() - started < args.load_timeout:
            time.sleep(2.0)
            if fgfs.poll() is not None:
                status = f"fgfs exited with {fgfs.returncode}"
                break
            try:
                values = read_properties(args.port, PROPERTIES)
            except OSError:
                continue
            row = {k: _number(v) for k, v in values.items()}
            # flying: the FDM initialised and its first frame run (before it, the airspeed reads 0)
            if not row.get("fdm_initialized") or row.get("time_s") is None or not row.get("airspeed_kt"):
                continue
            if start_sim is None:
                start_sim = row["time_s"]
            row["t_s"] = row["time_s"] - start_sim
            row["wall_s"] = round(time.time() - started, 1)
            samples.append(row)
            if row["t_s"] >= args.seconds:
                status = "flew"
                break
        else:
            status = "timed out"
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", "-display", display, str(out / "screenshot.png")],
                           timeout=60, capture_output=True)
    finally:
        for process in (fgfs, xvfb):
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        log_file.close()
        shutil.rmtree(fg_home, ignore_errors=True)
    first = samples[0] if samples else {}
    ok = status == "flew" and all(
        abs(r["roll_deg"]) < 10.0 and abs(r["airspeed_kt"] - first["airspeed_kt"]) < 0.15 * speed_kt
        and abs(r["altitude_ft"] - first["altitude_ft"]) < max(50.0, 0.2 * altitude_ft) for r in samples)
    report = {"aircraft": args.aircraft, "status": status, "ok": bool(ok), "start": {
        "airspeed_kt": speed_kt, "altitude_ft": altitude_ft, "heading_deg": heading_deg},
        "samples": samples, "screenshot": str(out / "screenshot.png"), "log": str(out / "fgfs.log")}
    (out / "flightgear_check.json").write_text(json.dumps(report, indent=1))
    if args.json:
        print(json.dumps(report))
    else:
        print(f"{args.aircraft} in FlightGear: {status}; {'OK' if ok else 'NOT OK'}")
        for r in samples:
            print(f"  t {r['t_s']:6.1f} s  airspeed {r['airspeed_kt']:6.1f} kt  altitude {r['altitude_ft']:7.1f} ft  "
                  f"roll {r['roll_deg']:+7.2f} deg  pitch {r['pitch_deg']:+6.2f} deg  rpm {r['rpm']}")
        print(f"  screenshot: {out / 'screenshot.png'}; fgfs output: {out / 'fgfs.log'}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
