"""FlightGear: the live view from the Python runner (FGNetFDM over UDP, paced to real time) and the
fgfs command that shows it."""

from __future__ import annotations

import math
import socket
import struct
import threading
import time

import numpy as np
import pytest

import uavtools as ut
from uavtools import cli
from uavtools.simulation import Doublet, simulate

FGNETFDM_VERSION = 24


def _decode(packet: bytes) -> dict:
    """The FGNetFDM v24 fields the test checks (network byte order)."""
    version, = struct.unpack(">I", packet[0:4])
    lon, lat, alt = struct.unpack(">ddd", packet[8:32])
    agl, phi, theta, psi = struct.unpack(">ffff", packet[32:48])
    return {"version": version, "lon": lon, "lat": lat, "alt": alt, "phi": phi, "theta": theta, "psi": psi}


def test_the_flightgear_stream_carries_the_run_in_real_time():
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    listener.bind(("127.0.0.1", 0))
    listener.settimeout(0.5)
    port = listener.getsockname()[1]
    packets, stop = [], threading.Event()

    def receive():
        while not stop.is_set():
            try:
                packets.append(listener.recvfrom(2048)[0])
            except socket.timeout:
                continue
    thread = threading.Thread(target=receive, daemon=True)
    thread.start()
    plant = ut.open_plant("UltraStick25e")
    result = ut.trim(plant)
    plant.stream_flightgear("127.0.0.1", port, 50.0)
    started = time.perf_counter()
    # frames at the JSBSim rate, so that the log holds every state JSBSim can send
    log = simulate(trim=result, plant=plant, inputs=Doublet("aileron", 0.2, 0.5, math.radians(5)),
                   duration=2.0, sensors=None, pace=1.0, frame_rate=100.0)
    elapsed = time.perf_counter() - started
    plant.stop_output()
    time.sleep(0.3)
    stop.set()
    thread.join(2)
    listener.close()
    assert 1.9 < elapsed < 3.0                                    # paced to the wall clock
    assert 90 <= len(packets) <= 110                              # 50 packets per simulated second
    decoded = [_decode(p) for p in packets]
    assert all(d["version"] == FGNETFDM_VERSION for d in decoded)
    phi = np.array([d["phi"] for d in decoded])
    assert np.ptp(phi) > math.radians(0.5)                        # the doublet rolled it
    # every packet is a state of the run (JSBSim sends one after every other step): the log row of
    # its latitude, to the float precision of the packet's angles
    for d in decoded:
        k = int(np.argmin(np.abs(log["lat"] - d["lat"])))
        assert d["lat"] == pytest.approx(log["lat"][k], abs=1e-12)
        assert d["lon"] == pytest.approx(log["lon"][k], abs=1e-12)
        assert d["alt"] == pytest.approx(log["h"][k], abs=1e-6)
        assert d["phi"] == pytest.approx(log["phi"][k], abs=1e-6)
        assert d["theta"] == pytest.approx(log["theta"][k], abs=1e-6)
        assert math.remainder(d["psi"] - log["psi"][k], 2 * math.pi) == pytest.approx(0.0, abs=1e-6)


def test_the_fgfs_command_matches_the_stream(capsys):
    assert cli.main(["fgfs", "UltraStick25e", "--port", "5601"]) == 0
    command = capsys.readouterr().out.split()
    assert command[0] == "fgfs" and "--fdm=null" in command and "--aircraft=UltraStick25e" in command
    assert "--native-fdm=socket,in,50,127.0.0.1,5601,udp" in command


def test_a_bad_flightgear_address_is_refused(capsys):
    assert cli.main(["simulate", "--flightgear", "localhost:99999"]) == 2
    assert "--flightgear" in capsys.readouterr().err


# --- the FlightGear package ---------------------------------------------------------------------------

from uavtools.xmlio import parse_xml  # noqa: E402

from conftest import ROOT  # noqa: E402

AIRCRAFT = ("UltraStick25e", "FASER", "Beaver", "Aerosonde")


@pytest.mark.parametrize("aircraft", AIRCRAFT)
def test_the_aircraft_folder_is_a_flightgear_package(aircraft):
    folder = ROOT / "aircraft" / aircraft
    sim = parse_xml(folder / f"{aircraft}-set.xml").getroot().find("sim")
    # FlightGear 2020.3 flies the propeller aircraft (inertia below its 1e-3 slug ft^2 floor) from
    # the compensated variant; the Beaver has no propeller model, the Aerosonde's is above the floor
    aero = aircraft if aircraft in ("Beaver", "Aerosonde") else f"{aircraft}-jsb2020"
    assert sim.findtext("flight-model") == "jsb" and sim.findtext("aero") == aero
    assert (folder / f"{aero}.xml").is_file()
    assert sim.findtext("description") and sim.findtext("status") and sim.find("authors") is not None
    model_path = sim.find("model").findtext("path")
    assert model_path == f"Aircraft/{aircraft}/Models/{aircraft}.xml"
    model = parse_xml(folder / "Models" / f"{aircraft}.xml").getroot()
    ac = (folder / "Models" / model.findtext("path")).read_text()
    assert ac.startswith("AC3Db")
    objects = set(line.split('"')[1] for line in ac.splitlines() if line.startswith("name "))
    assert {"fuselage", "wing", "horizontal_tail", "vertical_tail", "elevator", "rudder"} <= objects
    animated = {a.findtext("object-name"): a for a in model.findall("animation")}
    assert set(animated) <= objects and {"elevator", "rudder", "l_aileron", "r_aileron"} <= set(animated)
    for name, animation in animated.items():
        if animation.findtext("type") == "rotate":
            assert animation.findtext("property").startswith("/surface-positions/")
            assert float(animation.findtext("factor")) != 0.0
    if aircraft != "Beaver":
        assert animated["propeller"].findtext("type") == "spin"
        assert animated["propeller"].findtext("property") == "/engines/engine/rpm"
    from PIL import Image
    with Image.open(folder / "thumbnail.jpg") as image:
        assert image.format == "JPEG" and image.size == (171, 128)


def test_the_elevator_animation_turns_the_trailing_edge_down_for_a_positive_position():
    """x aft, z up: a positive rotation about +y takes a point aft of the hinge downwards."""
    model = parse_xml(ROOT / "aircraft/UltraStick25e/Models/UltraStick25e.xml").getroot()
    elevator = next(a for a in model.findall("animation") if a.findtext("object-name") == "elevator")
    assert [float(elevator.find("axis").findtext(k)) for k in "xyz"] == [0.0, 1.0, 0.0]
    assert float(elevator.findtext("factor")) == pytest.approx(25.0, abs=1e-4)      # +-25 deg
    rudder = next(a for a in model.findall("animation") if a.findtext("object-name") == "rudder")
    assert float(rudder.findtext("factor")) < 0                                       # +TEL


@pytest.mark.parametrize("aircraft", AIRCRAFT)
def test_the_model_is_drawn_in_ac3d_axes_and_the_chase_views_look_from_behind_and_above(aircraft):
    """FlightGear reads an .ac file as x aft, y up, z left (the stock c172p's span runs along z):
    the wing spans the file's z, the fin rises along its y. The views' offsets are x right, y up,
    z aft: the chase distance behind (negative), the helicopter and chase views' eye above."""
    from uavtools.describe import load_builtin
    folder = ROOT / "aircraft" / aircraft
    objects, name = {}, None
    lines = (folder / "Models" / f"{aircraft}.ac").read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("name "):
            name = line.split('"')[1]
        elif line.startswith("numvert "):
            objects[name] = [[float(v) for v in row.split()] for row in lines[i + 1:i + 1 + int(line.split()[1])]]

    def extent(part, axis):
        return max(v[axis] for v in objects[part]) - min(v[axis] for v in objects[part])
    span = load_builtin(aircraft).geometry.span.value
    assert extent("wing", 2) == pytest.approx(span, abs=1e-4) and extent("wing", 1) < 0.2 * span
    assert extent("vertical_tail", 1) > extent("vertical_tail", 2)
    if "l_aileron" in objects:                                   # left is +z in the file
        assert min(v[2] for v in objects["l_aileron"]) > 0
    sim = parse_xml(folder / f"{aircraft}-set.xml").getroot().find("sim")
    chase = float(sim.findtext("chase-distance-m"))
    assert chase < 0
    views = {int(v.get("n")): v.find("config") for v in sim.findall("view")}
    for n in (1, 2, 5):
        assert 0 < float(views[n].findtext("y-offset-m")) < -chase


@pytest.mark.parametrize("aircraft", AIRCRAFT)
def test_the_folder_loads_as_flightgear_loads_it(aircraft, tmp_path):
    """FlightGear hands JSBSim the aircraft folder alone: its Engines/ and Systems/ must do."""
    import shutil

    import jsbsim
    shutil.copytree(ROOT / "aircraft" / aircraft, tmp_path / "aircraft" / aircraft)
    fdm = jsbsim.FGFDMExec(str(tmp_path))
    fdm.set_debug_level(0)
    fdm.set_engine_path(str(tmp_path / "no-engines"))
    fdm.set_systems_path(str(tmp_path / "no-systems"))
    assert fdm.load_model(aircraft)
    assert fdm.get_propulsion().get_num_engines() == (0 if aircraft == "Beaver" else 1)


@pytest.mark.parametrize("surface, command", [("elevator", "fcs/elevator-cmd-norm"),
                                              ("rudder", "fcs/rudder-cmd-norm")])
def test_jsbsim_actuators_follow_the_python_servo_model(surface, command):
    """The pilot path (what FlightGear drives): JSBSim's actuator (lag 2 pi BW, rate limit, clip)
    from the same servo parameters as the Python servo; their step responses have the same time
    constant and rate limit within 2 % (JSBSim at 2 kHz, so that its Tustin lag is the continuous
    one; the 63 % crossing interpolated between samples)."""
    from uavtools.actuators import ServoBank
    dt = 5e-4
    plant = ut.open_plant("UltraStick25e", dt_s=dt)
    fdm = plant.fdm
    spec = ServoBank.from_description(plant.interface).servos[surface]
    full = max(spec.position_max_rad, -spec.position_min_rad)

    def jsbsim_step(norm, seconds):
        fdm[command] = 0.0
        fdm.run_ic()
        for _ in range(20):
            fdm.run()
        start = fdm[f"fcs/{surface}-pos-rad"]
        fdm[command] = norm
        values = []
        for _ in range(int(seconds / dt)):
            fdm.run()
            values.append(fdm[f"fcs/{surface}-pos-rad"] - start)
        return np.array(values)

    def python_step(amplitude, seconds):
        from uavtools.actuators import servo_step
        y, out = 0.0, []
        for _ in range(int(seconds / dt)):
            y = servo_step(y, amplitude, spec.omega_rad_s, spec.rate_limit_rad_s, -10.0, 10.0, dt)
            out.append(y)
        return np.array(out)

    def tau(values, final):
        k = int(np.argmax(np.abs(values) >= 0.632 * abs(final)))
        a, b = abs(values[k - 1]), abs(values[k])
        return (k - 1 + (0.632 * abs(final) - a) / (b - a) + 1) * dt

    small = 0.02 / full                        # 0.02 rad: no rate limiting (0.02 w < rate)
    j, p = jsbsim_step(small, 0.3), python_step(0.02 * np.sign(fdm[command] or 1.0), 0.3)
    sign = np.sign(j[-1])
    assert tau(j, j[-1]) == pytest.approx(tau(p * sign, 0.02 * sign), rel=0.02)
    assert tau(p, 0.02) == pytest.approx(1 / spec.omega_rad_s, rel=0.02)
    big = 0.4 / full                           # 0.4 rad: rate limited for most of the way
    j, p = jsbsim_step(big, 0.3), python_step(0.4, 0.3)
    slope_j = np.max(np.abs(np.diff(j))) / dt
    slope_p = np.max(np.abs(np.diff(p))) / dt
    assert slope_j == pytest.approx(spec.rate_limit_rad_s, rel=0.02)
    assert slope_p == pytest.approx(spec.rate_limit_rad_s, rel=0.02)


# --- the real client -------------------------------------------------------------------------------------

def _flightgear_here() -> bool:
    import os
    import shutil
    path = os.environ.get("PATH", "") + os.pathsep + "/usr/games"
    return all(shutil.which(p, path=path) for p in ("fgfs", "Xvfb", "dbus-run-session"))


@pytest.mark.flightgear
@pytest.mark.skipif(not _flightgear_here(), reason="FlightGear, Xvfb or dbus-run-session not installed "
                    "(apt-get install flightgear xvfb dbus-x11): the real-client check cannot run here")
@pytest.mark.parametrize("aircraft", ["UltraStick25e", "FASER"])
def test_flightgear_flies_the_package_hands_off_as_the_wheel_predicts(aircraft, tmp_path):
    """60 s of FlightGear's simulated time, hands off from FlightGear's own trimmed start, sampled by
    JSBSim inside FlightGear; the wheel's JSBSim flies the same start (scripts/flightgear_check.py):
    bank, pitch, airspeed and height agree within the bounds derived from JSBSim 2020.3 against the
    wheel, the pilot inputs stay where FlightGear's trim put them, the air is the standard one."""
    import json
    import subprocess
    import sys

    from conftest import PROJECT
    run = subprocess.run([sys.executable, str(PROJECT / "scripts" / "flightgear_check.py"), aircraft,
                          "--seconds", "60", "--out", str(tmp_path), "--json"],
                         capture_output=True, text=True, timeout=3000)
    report = json.loads(run.stdout)
    assert report["status"] == "flew", report["status"]
    assert report["flown_s"] >= 60.0 - 0.05 and report["pilot_inputs_moved"] == 0.0
    assert max(report["air_vs_wheel"].values()) < 1e-3 and report["wind_max_mps"] < 0.01
    assert report["ok"], (report["flightgear_vs_wheel"], report["bounds"])
    assert all(report["flightgear_vs_wheel"][q] <= bound for q, bound in report["bounds"].items())
    assert run.returncode == 0


@pytest.mark.flightgear
@pytest.mark.skipif(not _flightgear_here(), reason="FlightGear, Xvfb or dbus-run-session not installed "
                    "(apt-get install flightgear xvfb dbus-x11): the real-client check cannot run here")
def test_flightgear_holds_heading_and_altitude_with_the_generated_autopilot(tmp_path):
    """The aircraft's own autopilot system in FlightGear 2020.3: engaged over telnet two seconds after
    FlightGear's trimmed start with a 30 deg turn and a 20 m climb at the start's airspeed, it holds the
    new heading within 2 deg, the new height within 3 m and the airspeed within 0.5 m/s over the last
    10 s of 60 s."""
    import json
    import subprocess
    import sys

    from conftest import PROJECT
    run = subprocess.run([sys.executable, str(PROJECT / "scripts" / "flightgear_check.py"), "UltraStick25e",
                          "--seconds", "60", "--autopilot-turn", "30", "--autopilot-climb", "20", "--port", "5511",
                          "--out", str(tmp_path), "--json"], capture_output=True, text=True, timeout=3000)
    report = json.loads(run.stdout)
    assert report["status"] == "flew", report["status"]
    autopilot = report["autopilot"]
    assert report["flown_s"] >= 50.0
    assert autopilot["heading_error_deg"] <= 2.0 and autopilot["altitude_error_m"] <= 3.0, autopilot
    assert autopilot["airspeed_error_mps"] <= 0.5, autopilot
    assert autopilot["max_bank_deg"] <= 30.0 * 1.15          # the Ultra Stick's bank limit, its roll overshoot
    assert run.returncode == 0


# --- FlightGear 2020.3's JSBSim: the NAME-jsb2020 variant -------------------------------------------------

from uavtools.generate.jsbsim2020 import JSBSIM_2020_PROPELLER_IXX_FLOOR  # noqa: E402


def _copy_aircraft(aircraft: str, root, *, as_name: str = None, aero: str = None, propeller_ixx=None,
                   without_sense_property: bool = False):
    """A JSBSim root holding a copy of the aircraft folder (``aircraft/<as_name>/``) whose
    ``<as_name>.xml`` is the generated ``<aero>.xml``; optionally with the propeller inertia of
    FlightGear 2020.3's floor, and with the version-flag property renamed so that the compensation is
    active as it is in JSBSim 2020.3 (which has no ``propulsion/engine/propeller-sense``)."""
    import re
    import shutil
    as_name = as_name or aircraft
    folder = root / "aircraft" / as_name
    shutil.copytree(ROOT / "aircraft" / aircraft, folder)
    if as_name != aircraft:
        (folder / f"{aircraft}.xml").rename(folder / f"{as_name}.xml")
        (folder / f"{aircraft}-jsb2020.xml").rename(folder / f"{as_name}-jsb2020.xml")
    if aero:
        (folder / f"{as_name}.xml").write_bytes((ROOT / "aircraft" / aircraft / f"{aero}.xml").read_bytes())
    if propeller_ixx is not None:
        for engine in (folder / "Engines").glob("*.xml"):
            text = engine.read_text()
            if "<propeller" in text:
                engine.write_text(re.sub(r"<ixx unit=\"SLUG\*FT2\">[^<]*</ixx>",
                                         f"<ixx unit=\"SLUG*FT2\">{propeller_ixx!r}</ixx>", text))
    if without_sense_property:
        system = folder / "Systems" / "jsbsim2020-propeller.xml"
        system.write_text(system.read_text().replace("propulsion/engine/propeller-sense",
                                                     "uavtools/test/no-propeller-sense"))
    return root


@pytest.mark.parametrize("aircraft", ["UltraStick25e", "FASER"])
def test_the_compensation_cancels_the_floored_propeller_inertia(aircraft, tmp_path):
    """JSBSim 2020.3 emulated in the wheel: the propeller inertia at its 1e-3 slug ft^2 floor and
    the compensation active. Its extra gyroscopic moment is dM = +dH r, dN = -dH q with
    dH = (1e-3 - Ixx) omega (H = Ixx omega along +x for sense -1, multiplier -1); without the
    compensation the angular accelerations differ from the generated aircraft's by exactly
    J^-1 (0, dM, dN), with it they are the generated aircraft's."""
    plant = ut.open_plant(aircraft)
    result = ut.trim(plant)
    x = {n: result.state[n] for n in plant.state_names}
    x.update(p=0.1, q=0.2, r=0.3)
    u = dict(result.inputs)
    floor = JSBSIM_2020_PROPELLER_IXX_FLOOR
    nominal = ut.derivatives(plant, x, u)["derivatives"]
    floored = ut.derivatives(aircraft, x, u, root=_copy_aircraft(aircraft, tmp_path / "floored",
                                                                 propeller_ixx=floor))["derivatives"]
    fixed = ut.derivatives(aircraft, x, u, root=_copy_aircraft(
        aircraft, tmp_path / "fixed", aero=f"{aircraft}-jsb2020", propeller_ixx=floor,
        without_sense_property=True))["derivatives"]
    # the hand calculation of the extra moment
    engines = list((ROOT / "aircraft" / aircraft / "Engines").glob("*.xml"))
    prop = next(parse_xml(e).getroot() for e in engines if parse_xml(e).getroot().tag == "propeller")
    ixx = float(prop.findtext("ixx"))
    dH = (floor - ixx) * x["engine_speed"]                                   # slug ft^2 / s
    dM, dN = dH * x["r"], -dH * x["q"]                                        # ft lbf
    from uavtools.describe import builtin_descriptions
    from uavtools.fdm.units import KGM2_PER_SLUGFT2
    m = next(d for d in builtin_descriptions() if d.name == aircraft).mass_properties
    J = np.array([[m.Ixx.value, 0.0, -m.Ixz.value],            # Ixz = int(xz dm), the tensor's -J13
                  [0.0, m.Iyy.value, 0.0],
                  [-m.Ixz.value, 0.0, m.Izz.value]]) / KGM2_PER_SLUGFT2
    expected = np.linalg.solve(J, [0.0, dM, dN])
    rates = ("pdot", "qdot", "rdot")
    got = np.array([floored[k] - nominal[k] for k in rates])
    assert got == pytest.approx(expected, rel=1e-6, abs=1e-9)
    assert abs(got[1]) > 0.1                                                  # not a small effect
    for k in nominal:
        if k != "engine_speeddot":                                            # the rotor's own inertia
            assert fixed[k] == pytest.approx(nominal[k], rel=1e-9, abs=1e-9), k


def _flight_scripts(aircraft: str, root, release_s: float):
    """A script that trims, releases at ``release_s``, banks the aircraft with a 0.5 s aileron pulse
    and flies hands off for 60 s, for the
    aircraft and (a copy naming ``<aircraft>-jsb2020`` as the aircraft) for its variant."""
    from lxml import etree

    from uavtools.generate.script import ScriptSignal
    from uavtools.simulation.jsbsim_script import make_script
    (root / "aircraft" / f"{aircraft}-jsb2020").mkdir(parents=True)
    for f in (root / "aircraft" / aircraft).iterdir():          # JSBSim finds NAME in aircraft/NAME/
        target = root / "aircraft" / f"{aircraft}-jsb2020" / f.name
        target.symlink_to(f, target_is_directory=f.is_dir())
    files = make_script(aircraft, None, root / "scripts" / "plain.xml", root=root, release_s=release_s,
                        end_s=60.0, signals=[ScriptSignal("step", "aileron", math.radians(3), 1.0),
                                             ScriptSignal("step", "aileron", 0.0, 1.5)])
    tree = etree.parse(str(files.script))
    tree.getroot().find("use").set("aircraft", f"{aircraft}-jsb2020")
    tree.getroot().find("output").set("name", "variant.csv")
    extra = etree.SubElement(tree.getroot().find("output"), "property", caption="active")
    extra.text = "fcs/jsbsim2020/active"
    variant = root / "scripts" / "variant.xml"
    tree.write(str(variant))
    return files.script, variant


def _wheel_jsbsim(script, root, out):
    """The log of the wheel's ``jsbsim`` program (JSBSim 1.3.3) flying ``script``."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path
    program = shutil.which("jsbsim", path=str(Path(sys.executable).parent)) or shutil.which("jsbsim")
    run = subprocess.run([program, "--root", str(root), "--script", str(script), "--outputpath", str(out),
                          "--simulation-rate", "100", "--nohighlight"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    return np.genfromtxt(out / f"{script.stem}.csv", delimiter=",", names=True)


@pytest.mark.parametrize("aircraft", ["UltraStick25e", "FASER"])
def test_the_variant_flies_bit_for_bit_as_the_aircraft_in_newer_jsbsim(aircraft, tmp_path):
    """In the wheel's JSBSim the sense property exists, the compensation is 0, and the variant's
    log equals the aircraft's bit for bit."""
    root = tmp_path / "root"
    _copy_aircraft(aircraft, root)
    plain, variant = _flight_scripts(aircraft, root, release_s=4.0)
    a, b = _wheel_jsbsim(plain, root, tmp_path), _wheel_jsbsim(variant, root, tmp_path)
    assert len(a) > 50 * 60 and np.all(b["active"] == 0.0)                   # 60 s logged at 50 Hz
    assert np.ptp(a["phi_rad"]) > math.radians(5)                            # the pulse banked it
    for name in a.dtype.names:
        assert np.array_equal(a[name], b[name]), name


def _jsbsim_2020() -> str:
    """FlightGear 2020.3's JSBSim program (Debian's flightgear package installs it as JSBSim)."""
    import os
    import shutil
    import subprocess
    path = shutil.which("JSBSim", path=os.environ.get("PATH", "") + os.pathsep + "/usr/games")
    if path is None:
        return ""
    version = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=30).stdout
    return path if "FlightGear 2020.3" in version else ""


@pytest.mark.flightgear
@pytest.mark.skipif(not _jsbsim_2020(), reason="FlightGear 2020.3's JSBSim program is not installed "
                    "(apt-get install flightgear): the 2020.3 flight check cannot run here")
@pytest.mark.parametrize("aircraft", ["UltraStick25e", "FASER"])
def test_jsbsim_2020_flies_the_variant_as_newer_jsbsim_flies_the_aircraft(aircraft, tmp_path):
    """FlightGear's own JSBSim (2020.3) against the wheel's (1.3.3), the reference: after a 12 deg
    bank from an aileron pulse, hands off for 30 s, the variant's bank follows the wheel's within 10 %
    of its peak, while the plain aircraft departs at least five times as far (the Ultra Stick's
    spiral, made unstable by the floored propeller inertia, dives it into the ground). Released after
    20 s of spin-up (2020.3's rotor, at the floored inertia, spins up about ten times slower)."""
    import subprocess
    release_s, window_s = 20.0, 30.0
    root = tmp_path / "root"
    _copy_aircraft(aircraft, root)
    plain, variant = _flight_scripts(aircraft, root, release_s=release_s)
    (tmp_path / "wheel").mkdir()
    reference = _wheel_jsbsim(plain, root, tmp_path / "wheel")
    departure = {}
    for script in (plain, variant):
        run = subprocess.run([_jsbsim_2020(), f"--root={root}", f"--script={script}", "--nohighlight"],
                             capture_output=True, text=True, timeout=300, cwd=tmp_path)
        if script is variant:                             # the plain Ultra Stick crashes: JSBSim stops
            assert run.returncode == 0, run.stdout[-2000:]
        log = np.genfromtxt(root / f"{script.stem}.csv", delimiter=",", names=True)
        if script is variant:
            assert np.all(log["active"] == 1.0)                               # 2020.3: compensating
        window = (log["Time"] >= release_s + 1.0) & (log["Time"] <= release_s + 1.0 + window_s)
        wheel_phi = np.interp(log["Time"][window], reference["Time"], reference["phi_rad"])
        departure[script.stem] = np.max(np.abs(log["phi_rad"][window] - wheel_phi))
        peak = np.max(np.abs(wheel_phi))
    assert peak > math.radians(10)                                            # it was banked
    assert departure["variant"] < 0.1 * peak, np.degrees([departure["variant"], peak])
    assert departure["plain"] > 5 * departure["variant"], np.degrees([departure["plain"], departure["variant"]])
