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
                        (["Beaver", "--autopilot", "altitude=-40"], "--autopilot altitude")):
        run = subprocess.run([sys.executable, "-m", "uavtools", "script", *args, "-o", str(tmp_path / "x.xml")],
                             capture_output=True, text=True)
        assert run.returncode == 2, run.stderr
        assert field in run.stderr and "Traceback" not in run.stderr
        assert len(run.stderr.strip().splitlines()) == 1
