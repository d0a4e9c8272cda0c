"""The autopilot generated into the aircraft (Systems/autopilot.xml): idle until engaged, engaged by a
JSBSim script from a trim (uavtools script --autopilot), and flying as the Python autopilot does."""

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from uavtools.control.autopilot import Autopilot, AutopilotModes
from uavtools.control.sil import run_sil
from uavtools.fdm import open_plant
from uavtools.layout import default_root
from uavtools.simulation.jsbsim_script import make_script


def _fly_script(path, steps_per_s=100):
    """Run a script in the jsbsim module from its folder: (time, psi, h, ap elevator command, V)."""
    import jsbsim
    fdm = jsbsim.FGFDMExec(str(default_root()))
    fdm.set_debug_level(0)
    fdm.set_output_path(str(path.parent))          # the script's CSV goes beside it, not into the root
    cwd = os.getcwd()
    os.chdir(path.parent)
    try:
        assert fdm.load_script(str(path))
        fdm.run_ic()
        rows = []
        while fdm.run():
            rows.append((fdm.get_sim_time(), fdm["attitude/psi-rad"], fdm["position/h-sl-ft"] * 0.3048,
                         fdm["ap/elevator-cmd-norm"], fdm["velocities/vt-fps"] * 0.3048))
    finally:
        os.chdir(cwd)
    return np.array(rows)


@pytest.mark.parametrize("aircraft, speed, height, turn_deg, climb_m", [
    ("Beaver", 45.0, 450.0, 10.0, 20.0), ("UltraStick25e", 17.0, 100.0, 30.0, 30.0)])
def test_the_generated_autopilot_flies_as_the_python_one(aircraft, speed, height, turn_deg, climb_m, tmp_path):
    """Heading and altitude select with the airspeed held, from a trim on the rotating Earth: the
    JSBSim system (JSBSim's rate, no sensor delay, its PI integration) against the Python autopilot
    in the SIL runner (50 Hz, two samples of sensor delay, the uavtools servos): heading and height
    within 5 % of the change, airspeed within 0.1 m/s of each other over 100 s."""
    from uavtools import trim
    plant = open_plant(aircraft, planet="wgs84")
    heading = trim(plant, {"V_s": speed, "h": height}).state["psi"] + math.radians(turn_deg)
    script = tmp_path / "ap.xml"
    files = make_script(aircraft, {"V_s": speed, "h": height}, script, end_s=100.0,
                        autopilot={"heading": heading, "altitude": height + climb_m})
    flown = _fly_script(script)
    t = flown[:, 0] - files.case.release_s
    psi_jsbsim, h_jsbsim = np.unwrap(flown[:, 1]), flown[:, 2]
    modes = AutopilotModes("heading", "altitude", True, heading_rad=heading, altitude_m=height + climb_m)
    python = run_sil(plant, Autopilot(modes), target={"V_s": speed, "h": height}, references={}, duration=96.0)
    tp = python.log.time
    psi = np.unwrap(python.log["psi"])
    psi_jsbsim = np.interp(tp, t, psi_jsbsim) + (psi[0] - psi_jsbsim[0])
    h = np.asarray(python.log["h"])
    assert abs(psi[-1] - psi[0] - math.radians(turn_deg)) < math.radians(0.5 * turn_deg)    # it turned
    assert np.max(np.abs(psi_jsbsim - psi)) <= 0.05 * math.radians(turn_deg)
    assert np.max(np.abs(np.interp(tp, t, h_jsbsim) - h)) <= 0.05 * climb_m
    assert np.max(np.abs(np.interp(tp, t, flown[:, 4]) - np.asarray(python.log["V_s"]))) <= 0.1


def test_the_generated_autopilot_is_idle_until_engaged(tmp_path):
    script = tmp_path / "plain.xml"
    make_script("UltraStick25e", {}, script, end_s=5.0)
    flown = _fly_script(script)
    assert np.all(flown[:, 3] == 0.0)
    assert (default_root() / "aircraft" / "UltraStick25e" / "Systems" / "autopilot.xml").is_file()
    assert not (default_root() / "aircraft" / "Aerosonde" / "Systems" / "autopilot.xml").exists()


def test_script_autopilot_errors_are_one_line(tmp_path):
    for args, field in ((["Aerosonde", "--autopilot", "heading=1"], "--autopilot"),
                        (["Beaver", "--autopilot", "speed=40"], "--autopilot"),
                        (["Beaver", "--autopilot", "altitude=-40"], "--autopilot altitude"),
                        (["Beaver", "--autopilot", "heading=1,heading=2"], "--autopilot"),
                        (["Beaver", "--planet", "fdc", "--autopilot", "heading=1"], "--planet")):
        run = subprocess.run([sys.executable, "-m", "uavtools", "script", *args, "-o", str(tmp_path / "x.xml")],
                             capture_output=True, text=True)
        assert run.returncode == 2, run.stderr
        assert field in run.stderr and "Traceback" not in run.stderr
        assert len(run.stderr.strip().splitlines()) == 1


def test_switched_off_the_autopilot_commands_nothing(tmp_path):
    """Engaged at the release, switched off 4 s later: its surface commands go to 0 at once (a
    channel that stops running would hold its last ones)."""
    import jsbsim
    script = tmp_path / "off.xml"
    files = make_script("Beaver", {"V_s": 45.0, "h": 450.0}, script, end_s=20.0,
                        autopilot={"heading": math.radians(30.0)})
    fdm = jsbsim.FGFDMExec(str(default_root()))
    fdm.set_debug_level(0)
    fdm.set_output_path(str(tmp_path))
    assert fdm.load_script(str(script))
    fdm.run_ic()
    engaged, after = [], []
    while fdm.run():
        t = fdm.get_sim_time() - files.case.release_s
        if 3.0 < t < 4.0:
            engaged.append(fdm["ap/aileron-cmd-norm"])
        if t >= 4.0:
            for hold in ("heading-hold", "altitude-hold", "speed-hold"):
                fdm[f"/autopilot/uavtools/{hold}"] = 0.0
        if t >= 4.1:
            after.append([fdm[f"ap/{c}-cmd-norm"] for c in ("aileron", "elevator", "rudder")])
    assert max(abs(v) for v in engaged) > 1e-3          # it was turning the aircraft
    assert np.all(np.array(after) == 0.0)


def test_the_generated_autopilot_holds_its_selections_over_terrain_and_in_a_banked_trim(tmp_path):
    """Over 500 m terrain the altitude is above the ground (the script sets the target above sea
    level); the Ultra Stick's trim bank (-0.11 deg) is part of the bank command, so the heading
    settles on the bug, not beside it."""
    script = tmp_path / "terrain.xml"
    run = subprocess.run([sys.executable, "-m", "uavtools", "script", "Beaver", "--V_s", "45", "--h", "450",
                          "--terrain-elevation", "500", "--autopilot", "altitude=470", "--end", "80", "-o",
                          str(script)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    flown = _fly_script(script)
    assert abs(flown[-1, 2] - 500.0 - 470.0) < 1.0
    from uavtools import trim
    plant = open_plant("UltraStick25e", planet="wgs84")
    start = trim(plant, {})
    heading = start.state["psi"] + math.radians(10.0)
    assert abs(start.state["phi"]) > 1e-4
    banked = tmp_path / "banked.xml"
    make_script(plant, {}, banked, end_s=100.0, autopilot={"heading": heading})
    flown = _fly_script(banked)
    assert abs(math.remainder(flown[-1, 1] - heading, 2 * math.pi)) < math.radians(0.05)
