"""Sensors, servos, the runner (divergence, logs, determinism), the workflows and the ICD."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import curve_fit

import uavtools as ut
from uavtools.actuators import Servo, ServoBank
from uavtools.describe import load_builtin
from uavtools.sensors import CHANNELS, SensorChannel, SensorSuite
from uavtools.simulation import Doublet, SimulationError, Step, ThreeTwoOneOne, simulate
from uavtools.simulation.icd import icd_rows
from uavtools.simulation.workflows import airspeed_sweep, doublet_response

DEG = math.pi / 180


@pytest.fixture(scope="module")
def level():
    return ut.trim("UltraStick25e", ut.straight_and_level(17.0))


# --- sensors -------------------------------------------------------------------------------------

def test_umn_noise_power_convention():
    """UMN noise values are powers at 0.02 s: sigma = sqrt(value / 0.02)."""
    d = load_builtin("UltraStick25e")
    suite = SensorSuite.from_description(d)
    assert suite.channels["p"].sigma(0.02) == pytest.approx(0.0070710678, rel=1e-8)
    assert suite.channels["hz"].sigma(0.02) == pytest.approx(2000.0)
    assert suite.noise_on


@pytest.fixture(scope="module")
def sensor_run(level):
    """120 s with 3-2-1-1 inputs on elevator, aileron and rudder (so the truth varies), every
    channel with its own bias and scale factor and the UMN noise powers."""
    d = load_builtin("UltraStick25e")
    base = SensorSuite.from_description(d)
    channels = {}
    for i, name in enumerate(CHANNELS):
        c = base.channels[name]
        psd = c.noise_psd if c.noise_psd else 1e-8
        channels[name] = SensorChannel(name, psd, bias=0.01 * (i + 1) * (psd / 0.02) ** 0.5,
                                       scale_factor=1.0 + 0.005 * (i + 1), unit=c.unit)
    suite = SensorSuite(channels, noise_on=True)
    inputs = (ThreeTwoOneOne("elevator", 2.0, 1.0, 2 * DEG) + ThreeTwoOneOne("aileron", 20.0, 1.0, 3 * DEG)
              + ThreeTwoOneOne("rudder", 40.0, 1.0, 3 * DEG))
    log = simulate(trim=level, inputs=inputs, sensors=suite, duration=120.0, seed=11)
    return suite, log


def truth(log, name):
    m = {"p": log["p"] + log["turb_p"], "q": log["q"] + log["turb_q"], "r": log["r"] + log["turb_r"],
         "ias": log["V_s"], "alt": log["h"], "Pd": log["qbar"] / 1000, "Ps": log["p_static"] / 1000}
    if name in m:
        return m[name]
    if name in ("hx", "hy", "hz"):
        return None
    return log[name]


def test_sensor_outputs_recover_sigma_bias_and_scale_factor(sensor_run):
    suite, log = sensor_run
    assert log.status == "completed"
    n = len(log)
    for name in CHANNELS:
        x = truth(log, name)
        if x is None:
            continue
        c = suite.channels[name]
        y = log[f"sensor_{name}"]
        sigma = c.sigma(0.02)
        residual = y - (c.scale_factor * x + c.bias)
        assert abs(np.mean(residual)) < 5 * sigma / math.sqrt(n), name
        assert np.std(residual) == pytest.approx(sigma, rel=0.05), name
        if np.std(x) > 20 * sigma:       # enough excitation to separate scale factor and bias
            A = np.column_stack([x, np.ones(n)])
            (scf, bias), *_ = np.linalg.lstsq(A, y, rcond=None)
            standard_error = sigma / (np.std(x) * math.sqrt(n))        # of the fitted slope
            assert abs(scf - c.scale_factor) < 5 * standard_error, name


def test_magnetometer_is_the_field_in_body_axes(level):
    suite = SensorSuite.from_description(load_builtin("UltraStick25e"), noise_on=False)
    log = simulate(trim=level, inputs=Doublet("aileron", 0.5, 1.0, 5 * DEG), sensors=suite, duration=3.0)
    field = np.array([log["mag_n"][0], log["mag_e"][0], log["mag_d"][0]])
    for k in range(0, len(log), 17):
        phi, theta, psi = log["phi"][k], log["theta"][k], log["psi"][k]
        cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                                  math.cos(psi), math.sin(psi))
        ned_to_body = np.array([[ct * cp, ct * sp, -st],
                                [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
                                [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct]])
        expected = ned_to_body @ field
        measured = [log["sensor_hx"][k], log["sensor_hy"][k], log["sensor_hz"][k]]
        assert np.allclose(measured, expected, rtol=0, atol=1e-6)
    assert np.linalg.norm(field) == pytest.approx(51764, rel=0.01)      # the IGRF-2005 dipole there


def test_noise_off_returns_the_true_values(level):
    suite = SensorSuite.from_description(load_builtin("UltraStick25e"), noise_on=False)
    log = simulate(trim=level, inputs=Doublet("elevator", 0.5, 1.0, 1 * DEG), sensors=suite, duration=2.0)
    assert np.array_equal(log["sensor_q"], log["q"] + log["turb_q"])
    assert np.array_equal(log["sensor_alpha"], log["alpha"])
    assert np.array_equal(log["sensor_ias"], log["V_s"])


def test_same_seed_same_numbers_different_seed_different(level):
    """One Generator per run: the same seed draws the same numbers. (The trajectory itself repeats
    to ~1e-14: JSBSim's integrators carry the derivative history of whatever ran before.)"""
    env = ut.Environment.umn(turbulence=True)
    a = simulate(trim=level, env=env, duration=2.0, seed=5)
    b = simulate(trim=level, env=env, duration=2.0, seed=5)
    c = simulate(trim=level, env=env, duration=2.0, seed=6)
    noise = lambda log: log["sensor_q"] - (log["q"] + log["turb_q"])
    assert np.allclose(noise(a), noise(b), rtol=0, atol=1e-13)
    assert np.allclose(a["gust_w"], b["gust_w"], rtol=0, atol=1e-13)
    assert np.max(np.abs(noise(a) - noise(c))) > 1e-3
    assert np.max(np.abs(a["gust_w"] - c["gust_w"])) > 1e-2


# --- servos --------------------------------------------------------------------------------------

UMN_SERVO = Servo("elevator", 8.0, 150 * DEG, -25 * DEG, 25 * DEG)


def servo_response(command, seconds=0.5, h=1e-4):
    bank = ServoBank({"elevator": UMN_SERVO})
    bank.start({"elevator": 0.0})
    times = np.arange(1, int(seconds / h) + 1) * h
    return times, np.array([bank.advance({"elevator": command}, h)["elevator"] for _ in times])


def test_servo_time_constant_from_a_small_step():
    step = 0.01                                  # below the rate-limit knee R/omega = 0.052 rad
    times, y = servo_response(step)
    (tau,), _ = curve_fit(lambda t, T: step * (1 - np.exp(-t / T)), times, y, p0=(0.02,))
    assert tau == pytest.approx(1 / (2 * math.pi * 8.0), rel=0.02)


def test_servo_rate_limit_from_a_large_step_and_position_limit():
    times, y = servo_response(0.3)
    early = times < 0.05
    slope = np.polyfit(times[early], y[early], 1)[0]
    assert slope == pytest.approx(150 * DEG, rel=0.02)
    times, y = servo_response(0.6, seconds=1.0)
    assert y[-1] == pytest.approx(25 * DEG, abs=1e-12) and y.max() <= 25 * DEG


def test_servo_follows_a_slow_ramp_with_the_lag():
    bank = ServoBank({"elevator": UMN_SERVO})
    bank.start({"elevator": 0.0})
    h, rate = 1e-4, 0.5                          # 0.5 rad/s ramp, well under the rate limit
    for k in range(1, 5001):
        y = bank.advance({"elevator": rate * k * h}, h)["elevator"]
    # a first-order lag follows a ramp a time constant behind
    assert rate * 5000 * h - y == pytest.approx(rate / (2 * math.pi * 8.0), rel=0.02)


def test_jsbsim_sees_the_servo_positions(level):
    log = simulate(trim=level, inputs=Step("elevator", 0.2, 5 * DEG), duration=1.0, sensors=None)
    change = log["elevator_pos"] - log["elevator_pos"][0]
    assert change[-1] == pytest.approx(5 * DEG, rel=1e-3)
    k = np.flatnonzero(log.time > 0.2)[0]
    assert 0 < change[k + 1] < 5 * DEG                              # lagged, not instantaneous
    aileron = simulate(trim=level, inputs=Step("aileron", 0.2, 2 * DEG), duration=1.0, sensors=None)
    dl = aileron["l_aileron_pos"] - aileron["l_aileron_pos"][0]
    dr = aileron["r_aileron_pos"] - aileron["r_aileron_pos"][0]
    assert dr[-1] == pytest.approx(2 * DEG, rel=1e-3) and dl[-1] == pytest.approx(-2 * DEG, rel=1e-3)


# --- runner --------------------------------------------------------------------------------------

def test_divergence_stops_the_run_and_keeps_the_log(level):
    log = simulate(trim=level, inputs=Step("elevator", 0.5, 5 * DEG), duration=30.0, sensors=None)
    assert log.status == "diverged"
    assert "ground" in log.message
    assert 0 < len(log) < 30 * 50
    assert np.all(np.isfinite(log["V_s"]))


def test_log_saves_csv_and_npz(tmp_path, level):
    log = simulate(trim=level, inputs=Doublet("rudder", 0.2, 0.4, 2 * DEG), duration=1.0)
    log.save_csv(tmp_path / "run.csv")
    log.save_npz(tmp_path / "run.npz")
    header = (tmp_path / "run.csv").read_text().splitlines()[0].split(",")
    assert header[0] == "time [s]" and "V_s [m/s]" in header and "sensor_hz [nT]" in header
    data = np.loadtxt(tmp_path / "run.csv", delimiter=",", skiprows=1)
    assert data.shape == (len(log), len(log.names))
    assert np.allclose(data[:, header.index("q [rad/s]")], log["q"], rtol=1e-9, atol=1e-12)
    npz = np.load(tmp_path / "run.npz")
    assert np.array_equal(npz["r"], log["r"])
    assert json.loads(str(npz["_units"]))["r"] == "rad/s"
    assert log.to_structured()["V_s"][0] == log["V_s"][0]


@pytest.mark.parametrize("kwargs, field", [({"duration": -1.0}, "duration"),
                                           ({"frame_rate": 0.0}, "frame_rate"),
                                           ({"jsbsim_rate": 130.0}, "jsbsim_rate"),
                                           ({"seed": -3}, "seed"),
                                           ({"sensors": "yes"}, "sensors")])
def test_bad_settings_name_the_field(level, kwargs, field):
    with pytest.raises(SimulationError, match=field):
        simulate(trim=level, **kwargs)


def test_signal_on_an_unknown_input_is_refused(level):
    with pytest.raises(ValueError, match="not an input"):
        simulate(trim=level, inputs=Step("spoiler", 0.0, 0.1), duration=0.1)


def test_input_signals():
    t = np.arange(0, 10, 0.01)
    d = Doublet("elevator", 1.0, 2.0, 0.1).values(t)["elevator"]
    assert d[t < 1].max() == 0 and np.all(d[(t >= 1) & (t < 2)] == 0.1)
    assert np.all(d[(t >= 2) & (t < 3)] == -0.1) and d[t >= 3].max() == 0
    m = ThreeTwoOneOne("rudder", 1.0, 0.5, 1.0).values(t)["rudder"]
    assert [m[np.searchsorted(t, x)] for x in (1.2, 2.7, 3.7, 4.2, 4.7)] == [1.0, -1.0, 1.0, -1.0, 0.0]
    total = (Step("throttle", 0.0, 0.1) + Step("throttle", 5.0, 0.1)).values(t)["throttle"]
    assert total[0] == pytest.approx(0.1) and total[-1] == pytest.approx(0.2)


# --- workflows and the ICD -----------------------------------------------------------------------

def test_doublet_workflow_linear_matches_nonlinear():
    """Small doublet (0.5 deg) through the servos, 3 s: full and decoupled linear responses within
    3 % of the nonlinear peak of every output."""
    for surface in ("elevator", "aileron", "rudder"):
        response = doublet_response("UltraStick25e", {"V_s": 17.0}, surface=surface,
                                    amplitude=0.5 * DEG, start=0.5, duration=1.0, run_time=3.0)
        for model, errors in response.errors.items():
            for output, error in errors.items():
                assert error < 0.03, (surface, model, output, error)


def test_sweep_over_airspeed(tmp_path):
    result = airspeed_sweep("UltraStick25e", [14.0, 18.0, 40.0], progress=False)
    ok = [r for r in result.rows if r["ok"]]
    assert [r["V_s"] for r in ok] == [14.0, 18.0]
    assert "throttle" in result.rows[2]["error"]
    assert {"short period", "phugoid", "Dutch roll", "roll subsidence", "spiral", "motor"} <= set(ok[0]["modes"])
    assert ok[1]["modes"]["short period"]["wn"] > ok[0]["modes"]["short period"]["wn"]
    paths = result.write_plots(tmp_path)
    assert all(p.stat().st_size > 1000 for p in paths)


def test_icd_lists_every_logged_signal(tmp_path, level):
    from openpyxl import load_workbook
    log = simulate(trim=level, duration=0.1)
    names = {row["name"] for row in icd_rows()}
    assert set(log.names) <= names
    run = subprocess.run([sys.executable, "-m", "uavtools", "icd", "--out", str(tmp_path), "--json"],
                         capture_output=True, text=True, check=True)
    assert json.loads(run.stdout)["signals"][0]["name"] == "time"
    sheet = load_workbook(tmp_path / "icd.xlsx").active
    assert [c.value for c in sheet[1]] == ["index", "name", "group", "unit", "description"]
    assert sheet.max_row == len(icd_rows()) + 1
    assert (tmp_path / "icd.csv").read_text().startswith("index,name,group,unit,description")


def test_cli_doublet_and_sweep(tmp_path):
    run = subprocess.run([sys.executable, "-m", "uavtools", "doublet", "--V_s", "17", "--surface",
                          "elevator", "--amplitude", "1deg", "--time", "3", "--json", "--plot",
                          str(tmp_path)], capture_output=True, text=True, check=True)
    data = json.loads(run.stdout)
    assert data["errors"]["full"]["q"] < 0.05
    assert (tmp_path / "doublet_elevator.png").is_file()
    run = subprocess.run([sys.executable, "-m", "uavtools", "sweep", "--V_s", "14:18:4", "--json"],
                         capture_output=True, text=True, check=True)
    assert [r["V_s"] for r in json.loads(run.stdout)["rows"]] == [14.0, 18.0]


def test_a_windy_run_leaves_the_plant_in_still_air(level):
    """Trims and linearizations reuse the plant: after a run in wind, gust and turbulence the same
    trim gives the same answer."""
    before = ut.trim(level.plant, ut.straight_and_level(17.0))
    from uavtools.environment import DiscreteGust, Environment, SteadyWind, Turbulence
    env = Environment(wind=SteadyWind(4.0, 1.0), turbulence=Turbulence(), gust=DiscreteGust(0.5))
    simulate(trim=level, env=env, duration=2.0)
    after = ut.trim(level.plant, ut.straight_and_level(17.0))
    assert np.allclose(after.x, before.x, rtol=1e-10, atol=1e-12)
    assert np.allclose(after.u, before.u, rtol=1e-10, atol=1e-12)
