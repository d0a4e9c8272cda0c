"""Real-client check: fly a generated aircraft hands-off in FlightGear (headless) and compare the flight
with the wheel's JSBSim flying the same start.

What is measured is the package, not the machine:

* **Sampled by simulated time.** The aircraft flies from a copy of its package whose aero file (the
  one ``NAME-set.xml`` names) has one more element, a JSBSim ``<output>`` that JSBSim 2020.3 inside
  FlightGear writes every 1/20 s of *simulated* time, whatever FlightGear's frame rate (about 1 frame
  per second under Xvfb's software renderer, fewer on a loaded machine).
* **Against a prediction from FlightGear's own start.** FlightGear starts in the air and trims with
  its JSBSim; the first trimmed row of the log (the state, the propeller speed, the pilot inputs and
  trims FlightGear holds hands-off, the integrators) becomes a JSBSim initial condition and script,
  and the wheel's ``jsbsim`` program (JSBSim 1.3.3, the reference) flies it: the airframe frozen while
  the propeller settles (``SPIN_UP_S``), then released for the same simulated time. FlightGear's own
  ``JSBSim`` program (2020.3) flies the same script where it is installed, which splits the difference
  into FlightGear's host (FlightGear against its JSBSim alone) and the JSBSim versions (2020.3 against
  1.3.3).
* **In FlightGear's air.** FlightGear writes its own weather into its JSBSim every frame, whatever
  ``/environment/params/control-fdm-atmosphere`` says (its default: 20 C and a dew point, blended in
  over the first half minute). The log carries what JSBSim made of it (the temperature bias, the
  sea-level pressure, the dew point) and the prediction replays each of its changes; the check
  reports how far the predicted air (temperature, pressure, density) is from FlightGear's, and
  the largest wind (none is asked for).

Bounds (:data:`BOUNDS`): FlightGear's bank, pitch, airspeed and height over the flight against the
wheel's prediction, no further apart than JSBSim 2020.3's own program is from the wheel on the same
script. Measured by this check (2026-12-21), largest |2020.3 - wheel| over 60 s for the Ultra Stick /
FASER: bank 1.81 / 0.20 deg, pitch 0.34 / 0.31 deg, airspeed 0.059 / 0.074 m/s, height 3.96 / 4.76 m
(the 1.9 deg of the bank after a 12 deg excitation that ``tests/test_flightgear.py`` measures is of
the same size); the bounds are the larger of each pair, rounded up. FlightGear itself came within
0.54 / 0.08 deg, 0.20 / 0.21 deg, 0.025 / 0.035 m/s and 0.32 / 0.13 m (its JSBSim runs on
FlightGear's WGS84 ground, the standalone 2020.3 program on its own Earth model). The plain aircraft
without the 2020.3 compensation departs by 195 deg in 30 s (the Ultra Stick): the bounds tell a
package that flies from one that does not.

Installs nothing itself. Needs ``fgfs`` (Debian 12: ``apt-get install flightgear``), ``Xvfb`` and
``dbus-run-session`` (``apt-get install xvfb dbus-x11``) and, for the screenshot, ImageMagick's
``import``. FlightGear runs under Xvfb with Mesa's softpipe renderer (llvmpipe freezes it after an
in-air start), in its own session, and is stopped with its children.

With ``--autopilot-turn DEG`` and/or ``--autopilot-climb M`` it checks the generated autopilot
instead (:mod:`uavtools.generate.autopilot`): two simulated seconds after the start it sets, over
telnet, the heading bug to the heading plus the turn, the target altitude to the height plus the
climb and the trim the loops hold about (that row's pitch, sideslip and thrust input), engages heading,
altitude and airspeed hold (the row's airspeed), and reports how far heading, height and airspeed are
from the selection over the last 10 s (:data:`HOLD_BOUNDS`).

Run:  python scripts/flightgear_check.py [AIRCRAFT] [--seconds 60] [--out DIR] [--json]
          [--autopilot-turn DEG] [--autopilot-climb M]
Exit: 0 flew and agrees with the prediction (or held the autopilot's selection), 1 it did not, 77 no
FlightGear here (what a skipped test reports).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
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
ROOT = PROJECT / "aircraft_xml"
SKIP = 77
FT = 0.3048
KT = 1852.0 / 3600.0
#: simulated seconds the prediction holds the airframe while the propeller settles at the start's
#: airspeed and throttle (JSBSim 2020.3 floors the propeller inertia at 1e-3 slug ft^2: its rotor
#: settles about ten times slower than the wheel's)
SPIN_UP_S = 20.0
#: what FlightGear's JSBSim logs, by simulated time
LOG_RATE_HZ = 20
#: JSBSim properties logged (the state, the pilot inputs FlightGear holds, the integrators, the air)
STATE = ("velocities/u-fps", "velocities/v-fps", "velocities/w-fps", "velocities/p-rad_sec",
         "velocities/q-rad_sec", "velocities/r-rad_sec", "attitude/phi-rad", "attitude/theta-rad",
         "attitude/psi-rad", "position/h-sl-ft", "position/lat-geod-deg", "position/long-gc-deg")
PILOT = ("fcs/throttle-cmd-norm", "fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm",
         "fcs/pitch-trim-cmd-norm", "fcs/roll-trim-cmd-norm", "fcs/yaw-trim-cmd-norm", "fcs/flap-cmd-norm")
INTEGRATORS = ("simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
               "simulation/integrator/position/rotational", "simulation/integrator/position/translational")
#: the air FlightGear gives its JSBSim (its own weather: JSBSim's temperature bias, sea-level pressure
#: and dew point), which the prediction replays (:func:`air_changes`)
AIR = ("atmosphere/delta-T", "atmosphere/P-sl-psf", "atmosphere/dew-point-R")
LOGGED = STATE + PILOT + INTEGRATORS + AIR + (
    "velocities/vt-fps", "propulsion/engine/propeller-rpm", "simulation/dt", "atmosphere/T-R",
    "atmosphere/P-psf", "atmosphere/rho-slugs_ft3", "atmosphere/wind-north-fps", "atmosphere/wind-east-fps",
    "atmosphere/wind-down-fps", "aero/beta-rad")
#: the generated autopilot (uavtools.generate.autopilot), engaged over telnet with --autopilot-turn
#: and --autopilot-climb this many simulated seconds after FlightGear's trimmed start
ENGAGE_AFTER_S = 2.0
AUTOPILOT = {"heading_bug_deg": "/autopilot/settings/heading-bug-deg",
             "target_altitude_ft": "/autopilot/settings/target-altitude-ft",
             "trim_theta_rad": "/autopilot/uavtools/trim-theta-rad", "trim_beta_rad": "/autopilot/uavtools/trim-beta-rad",
             "trim_phi_rad": "/autopilot/uavtools/trim-phi-rad",
             "heading_hold": "/autopilot/uavtools/heading-hold", "altitude_hold": "/autopilot/uavtools/altitude-hold",
             "trim_thrust": "/autopilot/uavtools/trim-thrust", "target_speed_kt": "/autopilot/settings/target-speed-kt",
             "speed_hold": "/autopilot/uavtools/speed-hold"}
#: what a hold is: within these of the selection over the last 10 s of the flight
HOLD_BOUNDS = {"heading_deg": 2.0, "altitude_m": 3.0, "airspeed_mps": 0.5}
def air_changes(flown: list[dict], t0: float) -> list[tuple[float, dict]]:
    """(time from the start, row) of every row of FlightGear's log whose air differs from the row
    before: FlightGear changes its air in steps (about once a second while its weather settles)."""
    changes = []
    for before, row in zip(flown, flown[1:]):
        if any(row[p] != before[p] for p in AIR):
            changes.append((row["Time"] - t0, row))
    return changes


#: quantity compared -> (how it is computed from a log row, unit of the report)
COMPARED = {"bank_deg": (lambda r: math.degrees(r["attitude/phi-rad"]), "deg"),
            "pitch_deg": (lambda r: math.degrees(r["attitude/theta-rad"]), "deg"),
            "airspeed_mps": (lambda r: r["velocities/vt-fps"] * FT, "m/s"),
            "height_m": (lambda r: r["position/h-sl-ft"] * FT, "m")}
#: largest |FlightGear - wheel| allowed over the flight (see the module notes for where they come from)
BOUNDS = {"bank_deg": 2.0, "pitch_deg": 0.4, "airspeed_mps": 0.1, "height_m": 5.0}
#: largest relative difference of the replayed air from FlightGear's (temperature, pressure, density)
AIR_TOLERANCE = 1e-3
RHO_SI = 515.378818                  # kg/m^3 per slug/ft^3
#: FlightGear's telnet property server: only to see the start and the progress
PROPERTIES = {"time_s": "/sim/time/elapsed-sec", "fdm_initialized": "/sim/fdm-initialized"}
#: the view of the screenshot: FlightGear 2020.3's helicopter view (it looks at the model from the
#: package's chase distance behind and the height its -set.xml gives above, level whatever the
#: aircraft's pitch and bank). Selected over telnet once the flight runs: ``--prop:`` sets the
#: property before the views exist, and 2020.3 then logs "Invalid /sim/current-view/view-number=1.
#: views.size()=0" and stays in the cockpit view (inside the fuselage, whose faces point outwards)
VIEW = {"/sim/current-view/view-number": 1}
#: the start's date and local time: midsummer noon. ``--timeofday=noon`` keeps today's date, and
#: FlightGear's default airport here is BIKF (64 N), where the December noon sun stands 2.6 deg high:
#: the screenshot showed the model as a black silhouette lit by the ambient light alone
START_DATE = "2020:06:21:12:00:00"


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


def _telnet(port: int, commands, deadline_s: float = 20.0) -> list:
    """One telnet connection in ``data`` mode: each command sent, one line read back for each
    ``get``; then ``quit``."""
    replies = []
    with socket.create_connection(("127.0.0.1", port), timeout=deadline_s) as s:
        s.settimeout(deadline_s)
        stream = s.makefile("rwb", buffering=0)
        stream.write(b"data\r\n")
        for command in commands:
            stream.write(f"{command}\r\n".encode())
            if command.startswith("get "):
                replies.append(stream.readline().decode(errors="replace").strip())
        stream.write(b"quit\r\n")
    return replies


def read_properties(port: int, paths, deadline_s: float = 20.0) -> dict:
    """One ``get`` per path (one line each)."""
    return dict(zip(paths, _telnet(port, [f"get {path}" for path in paths.values()], deadline_s)))


def set_properties(port: int, values: dict, deadline_s: float = 20.0) -> None:
    """One ``set`` per path."""
    _telnet(port, [f"set {path} {value!r}" for path, value in values.items()], deadline_s)


def select_view(port: int):
    """Select :data:`VIEW` over telnet and read it back; the view number FlightGear reports, or None
    (not answered yet: tried again at the next look)."""
    try:
        set_properties(port, VIEW)
        number = read_properties(port, {"view": next(iter(VIEW))})["view"]
        return int(float(number)) if number.strip() else None
    except (OSError, ValueError):
        return None


def thrust_property(aircraft: str):
    """The JSBSim property of the aircraft's thrust input, if FlightGear's log has it."""
    from uavtools.describe import load_builtin
    from uavtools.generate.interface_file import input_properties
    d = load_builtin(aircraft)
    name = d.inputs.by_role("thrust")
    prop = input_properties(d)[name][0] if name else None
    return prop if prop in LOGGED else None


def engage_autopilot(port: int, row: dict, turn_deg: float, climb_m: float, thrust=None) -> dict:
    """Engage the generated autopilot from the log row ``row`` (the trim it holds about: that row's
    pitch, sideslip and thrust input): heading the row's plus ``turn_deg``, height plus ``climb_m``,
    the row's airspeed held where the thrust input's property ``thrust`` is known."""
    settings = {"heading_bug_deg": math.degrees(row["attitude/psi-rad"]) + turn_deg,
                "target_altitude_ft": row["position/h-sl-ft"] + climb_m / FT,
                "trim_theta_rad": row["attitude/theta-rad"], "trim_beta_rad": row["aero/beta-rad"],
                "trim_phi_rad": row["attitude/phi-rad"],
                "heading_hold": 1.0, "altitude_hold": 1.0}
    if thrust is not None:
        settings.update(trim_thrust=row[thrust], target_speed_kt=row["velocities/vt-fps"] * FT / KT,
                        speed_hold=1.0)
    set_properties(port, {AUTOPILOT[k]: float(v) for k, v in settings.items()})
    return settings


def autopilot_report(flown: list[dict], settings: dict, seconds: float) -> dict:
    """How the hold went: the largest heading and height errors over the last 10 s, the largest bank."""
    t_end = flown[-1]["Time"]
    last = [r for r in flown if r["Time"] >= t_end - 10.0]
    heading = max(abs(math.remainder(math.degrees(r["attitude/psi-rad"]) - settings["heading_bug_deg"], 360.0))
                  for r in last)
    height = max(abs(r["position/h-sl-ft"] - settings["target_altitude_ft"]) * FT for r in last)
    bank = max(abs(math.degrees(r["attitude/phi-rad"])) for r in flown)
    out = {"settings": settings, "heading_error_deg": heading, "altitude_error_m": height, "max_bank_deg": bank,
           "ok": heading <= HOLD_BOUNDS["heading_deg"] and height <= HOLD_BOUNDS["altitude_m"]}
    if "target_speed_kt" in settings:
        out["airspeed_error_mps"] = max(abs(r["velocities/vt-fps"] * FT - settings["target_speed_kt"] * KT)
                                        for r in last)
        out["ok"] = out["ok"] and out["airspeed_error_mps"] <= HOLD_BOUNDS["airspeed_mps"]
    return out


# --- the package FlightGear flies, with a log by simulated time -------------------------------------------

def _element(tag: str, text=None, **attributes):
    from lxml import etree
    e = etree.Element(tag, **attributes)
    if text is not None:
        e.text = text
    return e


def logged_package(aircraft: str, folder: Path, log: Path) -> str:
    """Copy the aircraft's package into ``folder/aircraft`` and add the simulated-time log to the aero
    file its ``-set.xml`` names; returns that file's stem."""
    from lxml import etree
    target = folder / "aircraft" / aircraft
    shutil.copytree(ROOT / "aircraft" / aircraft, target)
    parser = etree.XMLParser(resolve_entities=False, no_network=True)
    aero = etree.parse(str(target / f"{aircraft}-set.xml"), parser).getroot().find("sim").findtext("aero")
    path = target / f"{aero}.xml"
    tree = etree.parse(str(path), parser)
    output = _element("output", name=str(log), type="CSV", rate=str(LOG_RATE_HZ))
    for name in LOGGED:
        output.append(_element("property", name))
    tree.getroot().append(output)
    tree.write(str(path), xml_declaration=True, encoding="utf-8")
    return aero


def read_log(path: Path) -> list[dict]:
    """The rows of a JSBSim CSV log, keyed by property (FlightGear prefixes ``/fdm/jsbsim/``)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return []
    header = [h.strip().removeprefix("/fdm/jsbsim/") for h in rows[0]]
    out = []
    for row in rows[1:]:
        if len(row) != len(header):
            continue                    # the row JSBSim was writing when it was stopped
        try:
            out.append({h: float(v) for h, v in zip(header, row)})
        except ValueError:
            continue
    return out


def _last_time(path: Path) -> float:
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 4096))
            lines = f.read().decode(errors="replace").splitlines()
        for line in reversed(lines[:-1] if len(lines) > 1 else lines):
            try:
                return float(line.split(",", 1)[0])
            except ValueError:
                continue
    except OSError:
        pass
    return -1.0


# --- the prediction ---------------------------------------------------------------------------------------

def start_row(rows: list[dict]) -> dict:
    """FlightGear's first trimmed row: the first after t = 0 with JSBSim stepping (at t = 0 the log
    holds the state before FlightGear's trim)."""
    for row in rows:
        if row["Time"] > 0.0 and row["simulation/dt"] > 0.0 and row["propulsion/engine/propeller-rpm"] >= 0.0:
            return row
    raise ValueError("no trimmed row in FlightGear's log")


def prediction_script(aircraft: str, aero: str, start: dict, seconds: float, root: Path,
                      air_changes: list[tuple[float, dict]]) -> Path:
    """A JSBSim root holding the aero file as ``aircraft/<aero>/<aero>.xml`` (the package's files
    beside it), an initial condition of FlightGear's start, and a script that holds FlightGear's
    pilot inputs, freezes the airframe for SPIN_UP_S and flies ``seconds`` with FlightGear's
    integrators in FlightGear's air (``air_changes``: :func:`air_changes`); returns the script. The same script runs in the wheel's
    JSBSim and in 2020.3's."""
    from lxml import etree
    folder = root / "aircraft" / aero
    folder.mkdir(parents=True)
    for f in (ROOT / "aircraft" / aircraft).iterdir():
        if f.name != f"{aero}.xml":
            (folder / f.name).symlink_to(f, target_is_directory=f.is_dir())
    (folder / f"{aero}.xml").symlink_to(ROOT / "aircraft" / aircraft / f"{aero}.xml")
    ic = etree.Element("initialize", name="flightgear_start")
    ic.append(etree.Comment(f"FlightGear's first trimmed state, t = {start['Time']!r} s of its log"))
    for tag, unit, prop in (("ubody", "FT/SEC", "velocities/u-fps"), ("vbody", "FT/SEC", "velocities/v-fps"),
                            ("wbody", "FT/SEC", "velocities/w-fps"), ("phi", "RAD", "attitude/phi-rad"),
                            ("theta", "RAD", "attitude/theta-rad"), ("psi", "RAD", "attitude/psi-rad"),
                            ("p", "RAD/SEC", "velocities/p-rad_sec"), ("q", "RAD/SEC", "velocities/q-rad_sec"),
                            ("r", "RAD/SEC", "velocities/r-rad_sec"),
                            ("longitude", "DEG", "position/long-gc-deg"),
                            ("altitudeMSL", "FT", "position/h-sl-ft")):
        ic.append(_element(tag, repr(start[prop]), unit=unit))
    ic.append(_element("latitude", repr(start["position/lat-geod-deg"]), unit="DEG", type="geodetic"))
    etree.ElementTree(ic).write(str(folder / "flightgear_start.xml"), xml_declaration=True, encoding="utf-8")
    script = etree.Element("runscript", name="flightgear prediction")
    script.append(_element("use", aircraft=aero, initialize="flightgear_start"))
    run = _element("run", start="0", end=repr(SPIN_UP_S + seconds), dt=repr(start["simulation/dt"]))
    hold = _element("event", name="FlightGear's pilot inputs, airframe frozen")
    hold.append(_element("condition", "simulation/sim-time-sec ge 0"))
    for prop in PILOT:
        hold.append(_element("set", name=prop, value=repr(start[prop])))
    for prop in INTEGRATORS:
        hold.append(_element("set", name=prop, value="0"))
    for prop in AIR:
        hold.append(_element("set", name=prop, value=repr(start[prop])))
    release = _element("event", name="release")
    release.append(_element("condition", f"simulation/sim-time-sec ge {SPIN_UP_S!r}"))
    for prop in INTEGRATORS:
        release.append(_element("set", name=prop, value=repr(int(start[prop]))))
    run.extend([hold, release])
    for k, (t, row) in enumerate(air_changes):
        # at the log row that first shows the change (FlightGear made it within the row's interval)
        air = _element("event", name=f"FlightGear's air, change {k + 1} (t = {t:.2f} s)")
        air.append(_element("condition", f"simulation/sim-time-sec ge {SPIN_UP_S + t - 0.5 * start['simulation/dt']!r}"))
        for prop in AIR:
            air.append(_element("set", name=prop, value=repr(row[prop])))
        run.append(air)
    script.append(run)
    output = _element("output", name="prediction.csv", type="CSV", rate=str(LOG_RATE_HZ))
    for prop in LOGGED:
        output.append(_element("property", prop))
    script.append(output)
    path = root / "prediction.xml"
    etree.ElementTree(script).write(str(path), xml_declaration=True, encoding="utf-8")
    return path


def _program(name: str, version_text: str = "") -> str:
    path = shutil.which(name, path=str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", "")
                        + os.pathsep + "/usr/games")
    if path and version_text:
        run = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=60)
        if version_text not in run.stdout:
            return ""
    return path or ""


def fly_prediction(program: str, script: Path, root: Path, out: Path, wheel: bool) -> list[dict]:
    """The prediction's log, flown by the wheel's ``jsbsim`` (1.3.3: ``--outputpath``) or 2020.3's
    ``JSBSim`` (which writes its output into the root)."""
    out.mkdir(parents=True, exist_ok=True)
    command = ([program, "--root", str(root), "--script", str(script), "--outputpath", str(out), "--nohighlight"]
               if wheel else [program, f"--root={root}", f"--script={script}", "--nohighlight"])
    subprocess.run(command, capture_output=True, text=True, timeout=600, cwd=out)
    log = out / "prediction.csv" if wheel else root / "prediction.csv"
    rows = read_log(log) if log.is_file() else []
    for row in rows:
        row["Time"] -= SPIN_UP_S
    return [r for r in rows if r["Time"] >= -1e-9]


def _at(rows: list[dict], t: float, quantity: str) -> float:
    """``quantity`` of ``rows`` at time ``t`` (linear between rows)."""
    f = COMPARED[quantity][0]
    lo, hi = 0, len(rows) - 1
    if t <= rows[0]["Time"]:
        return f(rows[0])
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if rows[mid]["Time"] <= t:
            lo = mid
        else:
            hi = mid
    a, b = rows[lo], rows[hi]
    s = 0.0 if b["Time"] == a["Time"] else min(1.0, (t - a["Time"]) / (b["Time"] - a["Time"]))
    return f(a) + s * (f(b) - f(a))


def differences(flown: list[dict], predicted: list[dict], t0: float) -> dict:
    """Largest |flown - predicted| of each compared quantity (``flown`` timed from ``t0``)."""
    worst = {q: 0.0 for q in COMPARED}
    for row in flown:
        t = row["Time"] - t0
        for q, (f, _) in COMPARED.items():
            worst[q] = max(worst[q], abs(f(row) - _at(predicted, t, q)))
    return worst


def air_differences(flown: list[dict], predicted: list[dict], t0: float) -> dict:
    """Largest relative |flown - predicted| of the air's temperature, pressure and density (both logs
    at LOG_RATE_HZ, the prediction's from the release)."""
    worst = {"T": 0.0, "P": 0.0, "rho": 0.0}
    for row in flown:
        k = min(len(predicted) - 1, max(0, int(round((row["Time"] - t0) * LOG_RATE_HZ))))
        for key, prop in (("T", "atmosphere/T-R"), ("P", "atmosphere/P-psf"), ("rho", "atmosphere/rho-slugs_ft3")):
            worst[key] = max(worst[key], abs(row[prop] - predicted[k][prop]) / abs(row[prop]))
    return worst


# --- the run ----------------------------------------------------------------------------------------------

def run_flightgear(args, log: Path, out: Path) -> tuple[str, list]:
    """Start FlightGear on the logged package, wait until its log passes the flight's end in
    simulated time, take a screenshot, stop it; (status, progress rows)."""
    from uavtools.describe import load_builtin
    path = os.environ.get("PATH", "") + os.pathsep + "/usr/games"
    d = load_builtin(args.aircraft)
    ic = d.initial_condition.values
    speed_kt = ic["u"].value / KT
    altitude_ft = max(ic["altitude"].value, 30.0) / FT
    heading_deg = math.degrees(ic["psi"].value) % 360 if "psi" in ic else 0.0
    fg_home = Path(tempfile.mkdtemp(prefix="uavtools-fghome-"))
    xvfb, display = start_xvfb(args.display)
    env = dict(os.environ, DISPLAY=display, FG_HOME=str(fg_home), GALLIUM_DRIVER="softpipe")
    command = ["dbus-run-session", "--", shutil.which("fgfs", path=path), f"--fg-aircraft={out / 'aircraft'}",
               f"--aircraft={args.aircraft}", "--in-air", f"--altitude={altitude_ft:.0f}",
               f"--vc={speed_kt:.1f}", f"--heading={heading_deg:.1f}", "--disable-sound",
               "--disable-splash-screen", "--disable-terrasync", "--disable-real-weather-fetch",
               "--wind=0@0", "--turbulence=0", f"--start-date-lat={START_DATE}", "--geometry=800x600",
               "--prop:/environment/params/control-fdm-atmosphere=false",
               f"--telnet=socket,bi,10,127.0.0.1,{args.port},tcp"]
    (out / "fgfs_command.txt").write_text(" ".join(command) + "\n")
    progress, status = [], "did not start"
    engage = ((args.autopilot_turn or 0.0, args.autopilot_climb or 0.0)
              if args.autopilot_turn is not None or args.autopilot_climb is not None else None)
    engaged, view = None, None
    with open(out / "fgfs.log", "w") as fgfs_log:
        fgfs = subprocess.Popen(command, env=env, stdout=fgfs_log, stderr=subprocess.STDOUT,
                                start_new_session=True, cwd=out)
        try:
            started = time.time()
            while time.time() - started < args.load_timeout:
                time.sleep(2.0)
                if fgfs.poll() is not None:
                    status = f"fgfs exited with {fgfs.returncode}"
                    break
                t = _last_time(log)
                if t >= 0.0 and (not progress or t > progress[-1]["sim_s"]):
                    progress.append({"wall_s": round(time.time() - started, 1), "sim_s": t})
                if view is None and t >= 0.0:
                    view = select_view(args.port)
                if engage is not None and engaged is None and t >= ENGAGE_AFTER_S:
                    row = read_log(log)[-1]
                    engaged = engage_autopilot(args.port, row, *engage, thrust_property(args.aircraft)) \
                        | {"at_s": row["Time"]}
                if t >= args.seconds + 1.0:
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
            shutil.rmtree(fg_home, ignore_errors=True)
    args.engaged, args.view = engaged, view
    return status, progress


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("aircraft", nargs="?", default="UltraStick25e")
    parser.add_argument("--seconds", type=float, default=60.0, help="hands-off flight, simulated s")
    parser.add_argument("--out", type=Path, default=None, help="folder for the logs, the screenshot, fgfs output")
    parser.add_argument("--port", type=int, default=int(os.environ.get("UAVTOOLS_FG_TELNET_PORT", "5501")),
                        help="telnet port on the loopback (default: $UAVTOOLS_FG_TELNET_PORT or 5501)")
    parser.add_argument("--display", default=None,
                        help="X display to start Xvfb on (default: a free one, chosen by Xvfb)")
    parser.add_argument("--load-timeout", type=float, default=2400.0,
                        help="wall-clock s for loading and the flight (FlightGear under Xvfb with a "
                             "software renderer flies at about a fifth of real time, slower under load)")
    parser.add_argument("--autopilot-turn", type=float, default=None, metavar="DEG",
                        help="engage the generated autopilot after the start: a heading change (deg); the "
                             "check is then the hold, not the hands-off prediction")
    parser.add_argument("--autopilot-climb", type=float, default=None, metavar="M",
                        help="with the autopilot: a height change (m)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    path = os.environ.get("PATH", "") + os.pathsep + "/usr/games"      # Debian installs fgfs there
    missing = [p for p in ("fgfs", "Xvfb", "dbus-run-session") if shutil.which(p, path=path) is None]
    if missing:
        print(f"flightgear check: skipped, not installed: {', '.join(missing)} "
              "(apt-get install flightgear xvfb dbus-x11)", file=sys.stderr)
        return SKIP
    sys.path.insert(0, str(PROJECT))
    out = (args.out or Path(tempfile.mkdtemp(prefix="uavtools-fg-"))).resolve()
    out.mkdir(parents=True, exist_ok=True)
    log = out / "flightgear.csv"
    aero = logged_package(args.aircraft, out, log)
    status, progress = run_flightgear(args, log, out)
    report = {"aircraft": args.aircraft, "aero": aero, "status": status, "ok": False, "bounds": BOUNDS,
              "progress": progress, "view": getattr(args, "view", None), "screenshot": str(out / "screenshot.png"),
              "log": str(out / "fgfs.log"),
              "flightgear_log": str(log)}
    if status == "flew" and getattr(args, "engaged", None) is not None:
        rows = read_log(log)
        flown = [r for r in rows if r["Time"] >= args.engaged["at_s"]]
        report["autopilot"] = autopilot_report(flown, args.engaged, args.seconds)
        report["ok"] = report["autopilot"]["ok"]
        report["flown_s"] = flown[-1]["Time"] - args.engaged["at_s"]
    elif status == "flew" and (args.autopilot_turn is not None or args.autopilot_climb is not None):
        report["status"] = "the autopilot was not engaged"
    elif status == "flew":
        rows = read_log(log)
        start = start_row(rows)
        t0 = start["Time"]
        flown = [r for r in rows if t0 <= r["Time"] <= t0 + args.seconds + 1e-9]
        script = prediction_script(args.aircraft, aero, start, args.seconds, out / "predict",
                                   air_changes(flown, t0))
        wheel = fly_prediction(_program("jsbsim"), script, out / "predict", out / "wheel", wheel=True)
        jsbsim_2020 = _program("JSBSim", "FlightGear 2020.3")
        older = fly_prediction(jsbsim_2020, script, out / "predict", out / "jsbsim2020", wheel=False) \
            if jsbsim_2020 else []
        constant = {p: max(abs(r[p] - start[p]) for r in flown) for p in PILOT}
        wind = max(math.sqrt(r["atmosphere/wind-north-fps"] ** 2 + r["atmosphere/wind-east-fps"] ** 2
                             + r["atmosphere/wind-down-fps"] ** 2) for r in flown) * FT
        report.update({
            "start_time_s": t0, "flown_s": flown[-1]["Time"] - t0,
            "start": {q: f(start) for q, (f, _) in COMPARED.items()} | {
                "propeller_rpm": start["propulsion/engine/propeller-rpm"]},
            "pilot_inputs": {p: start[p] for p in PILOT}, "pilot_inputs_moved": max(constant.values()),
            "wind_max_mps": wind,
            "air": {"T_K": [min(r["atmosphere/T-R"] for r in flown) / 1.8, max(r["atmosphere/T-R"] for r in flown) / 1.8],
                    "rho_kgm3": [min(r["atmosphere/rho-slugs_ft3"] for r in flown) * RHO_SI,
                                 max(r["atmosphere/rho-slugs_ft3"] for r in flown) * RHO_SI]},
            "sim_per_wall": ((progress[-1]["sim_s"] - progress[0]["sim_s"])
                             / max(1e-9, progress[-1]["wall_s"] - progress[0]["wall_s"])) if len(progress) > 1 else None})
        if wheel and len(wheel) * 1.0 / LOG_RATE_HZ >= args.seconds:
            report["flightgear_vs_wheel"] = differences(flown, wheel, t0)
            report["air_vs_wheel"] = air_differences(flown, wheel, t0)
            if older:
                report["flightgear_vs_jsbsim2020"] = differences(flown, older, t0)
                report["jsbsim2020_vs_wheel"] = differences([dict(r, Time=r["Time"] + t0) for r in older], wheel, t0)
            report["samples"] = [
                {"t_s": round(r["Time"] - t0, 3)} | {q: f(r) for q, (f, _) in COMPARED.items()}
                | {f"wheel_{q}": _at(wheel, r["Time"] - t0, q) for q in COMPARED}
                for r in flown[::5 * LOG_RATE_HZ]]
            report["ok"] = (report["flown_s"] >= args.seconds - 1.0 / LOG_RATE_HZ
                            and max(constant.values()) == 0.0 and max(report["air_vs_wheel"].values()) < AIR_TOLERANCE
                            and all(report["flightgear_vs_wheel"][q] <= BOUNDS[q] for q in BOUNDS))
        else:
            report["status"] = "the wheel's jsbsim did not fly the prediction"
    (out / "flightgear_check.json").write_text(json.dumps(report, indent=1))
    if args.json:
        print(json.dumps(report))
    else:
        print(f"{args.aircraft} in FlightGear: {report['status']}; {'OK' if report['ok'] else 'NOT OK'}")
        if "autopilot" in report:
            a = report["autopilot"]
            print(f"  autopilot: heading bug {a['settings']['heading_bug_deg']:.2f} deg, target "
                  f"{a['settings']['target_altitude_ft'] * FT:.1f} m; over the last 10 s within "
                  f"{a['heading_error_deg']:.3f} deg and {a['altitude_error_m']:.3f} m"
                  + (f", airspeed {a['airspeed_error_mps']:.3f} m/s" if "airspeed_error_mps" in a else "")
                  + f"; largest bank {a['max_bank_deg']:.2f} deg")
        for key in ("flightgear_vs_wheel", "flightgear_vs_jsbsim2020", "jsbsim2020_vs_wheel"):
            if key in report:
                print(f"  largest |{key.replace('_vs_', ' - ')}|: " + ", ".join(
                    f"{q} {v:.3g}" + (f" (bound {BOUNDS[q]:g})" if key == "flightgear_vs_wheel" else "")
                    for q, v in report[key].items()))
        for s in report.get("samples", []):
            print(f"  t {s['t_s']:6.1f} s  bank {s['bank_deg']:+7.3f} (wheel {s['wheel_bank_deg']:+7.3f}) deg  "
                  f"pitch {s['pitch_deg']:+6.3f} ({s['wheel_pitch_deg']:+6.3f}) deg  airspeed "
                  f"{s['airspeed_mps']:6.3f} ({s['wheel_airspeed_mps']:6.3f}) m/s  height {s['height_m']:7.2f} "
                  f"({s['wheel_height_m']:7.2f}) m")
        print(f"  screenshot: {out / 'screenshot.png'}; fgfs output: {out / 'fgfs.log'}")
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
