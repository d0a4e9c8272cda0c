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


def test_sensor_model_recovers_sigma_bias_and_scale_factor():
    """y = scale_factor x + bias + noise on a known truth (a 3-2-1-1 pattern plus a sine, one
    per channel): the residual has the UMN sigma, the fit recovers bias and scale factor."""
    d = load_builtin("UltraStick25e")
    base = SensorSuite.from_description(d)
    frames, period = 6000, 0.02
    t = np.arange(frames) * period
    pattern = ThreeTwoOneOne("x", 10.0, 5.0, 1.0).values(t)["x"] + 0.3 * np.sin(0.7 * t)
    channels, truth = {}, {}
    for i, name in enumerate(CHANNELS):
        c = base.channels[name]
        psd = c.noise_psd if c.noise_psd else 1e-8
        sigma = (psd / period) ** 0.5
        channels[name] = SensorChannel(name, psd, bias=0.01 * (i + 1) * sigma,
                                       scale_factor=1.0 + 0.005 * (i + 1), unit=c.unit)
        truth[name] = 1.0 + i + 50 * sigma * pattern
    suite = SensorSuite(channels, noise_on=True)
    measured = suite.measure(truth, suite.draw_noise(frames, period, np.random.default_rng(11)))
    for name in CHANNELS:
        c, x, y = suite.channels[name], truth[name], measured[name]
        sigma = c.sigma(period)
        residual = y - (c.scale_factor * x + c.bias)
        assert abs(np.mean(residual)) < 5 * sigma / math.sqrt(frames), name
        assert np.std(residual) == pytest.approx(sigma, rel=0.05), name
        A = np.column_stack([x, np.ones(frames)])
        (scf, bias), *_ = np.linalg.lstsq(A, y, rcond=None)
        standard_error = sigma / (np.std(x) * math.sqrt(frames))        # of the fitted slope
        assert abs(scf - c.scale_factor) < 5 * standard_error, name


def us76_pressure_pa(h_m):
    """US Standard Atmosphere 1976 troposphere at a geometric height (geopotential h r0/(r0 + h)),
    from JSBSim's sea-level pressure 2116.228 psf (101325.5 Pa, not 101325)."""
    r0 = 6356766.0
    hp = h_m * r0 / (r0 + h_m)
    p0 = 2116.228 * 4.4482216152605 / 0.3048 ** 2
    return p0 * (1.0 - 0.0065 * hp / 288.15) ** (9.80665 * 0.0289644 / (8.31432 * 0.0065))


def test_sensors_see_the_physical_truth(level):
    """Noise off, turbulence on: the gyros read body rate + the Dryden rate of two frames before
    (the series drawn first from the run's seed, applied one frame late, seen in the next frame's
    air data), Pd = rho V^2 / 2, Ps the US76 pressure at the height, and at the trimmed start the
    accelerometers read -g in body axes (g of the flat planet at the height)."""
    from uavtools.earth import WGS84_A_M, normal_gravity
    from uavtools.environment import DrydenTurbulence
    plant = level.plant
    suite = SensorSuite.from_description(load_builtin("UltraStick25e"), noise_on=False)
    env = ut.Environment.umn(turbulence=True)
    log = simulate(trim=level, env=env, sensors=suite, duration=4.0, seed=21)
    # the span as the run takes it, from JSBSim's metrics (1.27 m through ft, an ulp off): the
    # Dryden series moves by 1e-9 of its size for an ulp of the span (see the closing note)
    assert plant.span_m == pytest.approx(1.27, rel=1e-15)
    series = DrydenTurbulence(2.0, level.state["V_s"], level.state["h"], plant.span_m, 0.02).series(
        len(log), np.random.default_rng(21))
    for axis in "pqr":
        delayed = np.concatenate([[0.0, 0.0], series[axis][:-2]])
        assert np.allclose(log[f"sensor_{axis}"] - log[axis], delayed, rtol=0,
                           atol=1e-9 * np.max(np.abs(delayed))), axis
    assert np.std(series["p"]) > 0.01
    # 3e-8: JSBSim's slug is 32.174049 lbm, 1.4e-8 heavier than lbf / (ft/s^2): the density in
    # kg/m^3 and the pressure in Pa are each converted exactly from JSBSim's units
    assert np.allclose(log["sensor_Pd"], 0.5 * log["rho"] * log["V_s"] ** 2 / 1000, rtol=3e-8, atol=0)
    assert np.allclose(log["sensor_Ps"], us76_pressure_pa(log["h"]) / 1000, rtol=2e-6, atol=0)
    lat = plant.origin_latitude_rad
    g = normal_gravity(lat, 0.0) * (WGS84_A_M / (WGS84_A_M + level.state["h"])) ** 2
    phi, theta = level.state["phi"], level.state["theta"]
    expected = g * np.array([math.sin(theta), -math.sin(phi) * math.cos(theta),
                             -math.cos(phi) * math.cos(theta)])
    measured = np.array([log[f"sensor_a{axis}"][0] for axis in "xyz"])
    assert np.allclose(measured, expected, rtol=0, atol=1e-8)
    for name, signal in (("ias", "V_s"), ("alpha", "alpha"), ("beta", "beta"), ("h", "h"),
                         ("alt", "h"), ("lat", "lat"), ("lon", "lon"), ("vn", "vn")):
        assert np.array_equal(log[f"sensor_{name}"], log[signal]), name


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


def test_same_seed_same_numbers_different_seed_different(level):
    """One Generator per run: the same seed draws the same numbers. (The trajectory itself repeats
    to ~1e-14: JSBSim's integrators carry the derivative history of whatever ran before.)"""
    env = ut.Environment.umn(turbulence=True)
    a = simulate(trim=level, env=env, duration=2.0, seed=5)
    b = simulate(trim=level, env=env, duration=2.0, seed=5)
    c = simulate(trim=level, env=env, duration=2.0, seed=6)
    assert np.allclose(a["sensor_q"], b["sensor_q"], rtol=0, atol=1e-12)
    assert np.allclose(a["gust_w"], b["gust_w"], rtol=0, atol=1e-13)
    assert np.max(np.abs(a["sensor_q"] - c["sensor_q"])) > 1e-3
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
    3 % of the nonlinear peak of every output.

    The elevator doublet's nonlinear run is also checked against an expectation worked out here: the
    aircraft holds its trim until the doublet starts; from then JSBSim's elevator follows the UMN
    servo (a first-order lag at the description's bandwidth, below its rate limit at this amplitude:
    A (1 - exp(-2 pi f t))), and for the first 0.2 s the pitch rate is the one python-control's
    forced response of a linearization of our own trim gives to that deflection (measured: 1.5 %)."""
    import control
    amplitude, start = 0.5 * DEG, 0.5
    for surface in ("elevator", "aileron", "rudder"):
        response = doublet_response("UltraStick25e", {"V_s": 17.0}, surface=surface,
                                    amplitude=amplitude, start=start, doublet_duration=1.0, run_time=3.0)
        for model, errors in response.errors.items():
            for output, error in errors.items():
                assert error < 0.03, (surface, model, output, error)
        if surface == "elevator":
            log = response.log
    trim = ut.trim("UltraStick25e", {"V_s": 17.0})
    servo = load_builtin("UltraStick25e").actuators["elevator"]
    omega = 2 * math.pi * servo.bandwidth_hz
    assert amplitude * omega < servo.rate_limit_rad_s           # the lag alone, no rate limit
    t = log.time
    before, first = t < start, (t >= start) & (t <= start + 0.2 + 1e-9)
    assert np.max(np.abs(log["q"][before] - trim.state["q"])) < 1e-5          # rad/s
    assert np.max(np.abs(log["theta"][before] - trim.state["theta"])) < 1e-5  # rad
    deflection = amplitude * (1 - np.exp(-omega * (t[first] - start)))
    assert log["elevator_pos"][first] - trim.surfaces["elevator"] == pytest.approx(deflection, abs=1e-6)
    model = ut.linearize(trim).models["full"]
    fine = np.arange(0.0, 0.2 + 1e-9, 1e-4)
    u = np.zeros((model.ninputs, len(fine)))
    u[list(model.input_labels).index("elevator")] = amplitude * (1 - np.exp(-omega * fine))
    predicted = np.asarray(control.forced_response(model, T=fine, U=u).outputs)[
        list(model.output_labels).index("q")]
    expected = np.interp(t[first] - start, fine, predicted)
    peak = np.max(np.abs(expected))
    assert 0.02 < peak < 0.2 and expected[-1] < 0                 # rad/s: a real, nose-down response
    assert np.max(np.abs(log["q"][first] - trim.state["q"] - expected)) < 0.05 * peak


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


def test_without_servos_the_surfaces_follow_the_commands(level):
    log = simulate(trim=level, inputs=Step("elevator", 0.5, 2 * DEG) + Step("aileron", 0.5, 1 * DEG),
                   duration=1.0, actuators=None, sensors=None)
    k = np.flatnonzero(log.time >= 0.5)[0]
    assert np.array_equal(log["elevator_pos"][k + 1:], log["cmd_elevator"][k:-1])
    assert np.allclose(log["r_aileron_pos"][k + 1:] - log["r_aileron_pos"][0], 1 * DEG, rtol=1e-12)
    assert np.allclose(log["l_aileron_pos"][k + 1:] - log["l_aileron_pos"][0], -1 * DEG, rtol=1e-12)


def test_a_stock_jsbsim_aircraft_flies_through_its_own_fcs():
    trim = ut.trim("c172x", {"V_s": 45.0, "h": 1000.0}, root="jsbsim")
    log = simulate(trim=trim, inputs=Step("elevator", 0.5, 0.3), duration=3.0, sensors=None,
                   actuators=None)
    assert log.status == "completed" and len(log) == 150
    assert np.all(log["cmd_elevator"][25:] == trim.inputs["elevator"] + 0.3)
    # the c172x's own FCS moves its surface (its actuator has a 0.05 rad hysteresis band: smaller
    # command changes do not move it), and a positive elevator command is nose down
    assert log["elevator_pos"][-1] - log["elevator_pos"][0] > 0.05
    assert np.min(log["q"]) < -0.05 and np.all(np.isfinite(log["engine_speed"]))
    with pytest.raises(ut.InputError, match="servo-driven surfaces"):
        simulate(trim=trim, duration=1.0, actuators=ServoBank({}), sensors=None)


def test_doublet_in_a_turn_compares_with_the_trim_s_steady_motion():
    """In a 20 deg/s level turn the trim has q = psidot sin(phi) cos(theta) and psi grows at psidot;
    against that steady motion the full linear model follows the nonlinear doublet within 3 % on
    every output (the old reference, q = 0 and a fixed heading, reported 74 % on q)."""
    response = doublet_response("UltraStick25e", ut.level_turn(17.0, 20 * DEG), surface="elevator",
                                amplitude=0.5 * DEG, start=0.5, doublet_duration=1.0, run_time=3.0)
    for output, error in response.errors["full"].items():
        assert error < 0.03, (output, error)
    assert response.trim.state["q"] > 0.1


# --- the open-loop path ------------------------------------------------------------------------------

def _both_paths(monkeypatch, **run):
    """The same run by the open-loop path and by the per-frame loop."""
    from uavtools.simulation import runner
    fast = simulate(**run)
    monkeypatch.setattr(runner, "OPEN_LOOP_FAST_PATH", False)
    per_frame = simulate(**run)
    return fast, per_frame


def _assert_same_log(fast, per_frame):
    assert fast.metadata["path"] == "open loop" and per_frame.metadata["path"] == "per frame"
    assert (fast.status, fast.message, len(fast)) == (per_frame.status, per_frame.message, len(per_frame))
    assert fast.names == per_frame.names
    for name in per_frame.names:
        assert np.array_equal(fast[name], per_frame[name], equal_nan=True), name


def test_the_open_loop_path_gives_the_per_frame_log_bit_for_bit(monkeypatch, level):
    """Everything on (turbulence, a gust, steady wind, sensors, servos, a doublet): every logged
    signal of the open-loop path equals the per-frame loop's, bit for bit."""
    from uavtools.environment import DiscreteGust, Environment, SteadyWind, Turbulence
    env = Environment(wind=SteadyWind(3.0, math.radians(30)), turbulence=Turbulence(2.0),
                      gust=DiscreteGust(1.0, (10.0, 10.0, 10.0), (0.5, 0.5, 1.0)))
    fast, per_frame = _both_paths(monkeypatch, trim=level, inputs=Doublet("elevator", 0.5, 0.5, 2 * DEG),
                                  env=env, duration=4.0, seed=7)
    assert fast.status == "completed"
    _assert_same_log(fast, per_frame)


def test_the_open_loop_path_stops_at_the_same_frame_with_the_same_reason(monkeypatch, level):
    """A run into the ground: the open-loop path checks at the ends of its blocks of frames, and
    cuts its log at the frame the per-frame loop stops at, with the same message."""
    fast, per_frame = _both_paths(monkeypatch, trim=level, inputs=Step("elevator", 0.5, 5 * DEG),
                                  duration=30.0, sensors=None)
    assert fast.status == "diverged" and "ground" in fast.message
    from uavtools.simulation import runner
    assert len(fast) % runner.OPEN_LOOP_BLOCK_FRAMES != 0          # inside a block, not at its end
    _assert_same_log(fast, per_frame)


def test_the_open_loop_path_of_other_aircraft_knows_their_surface_positions(monkeypatch):
    """The Beaver (its own surface names, one aileron) and the Aerosonde, with servos and a doublet
    on each surface: the positions the open loop derives from what it writes equal the ones the
    per-frame loop reads from JSBSim's FCS, bit for bit, as does every other signal."""
    for aircraft, inputs in (("Beaver", Doublet("deltae", 0.2, 0.4, 1 * DEG) + Doublet("deltaa", 0.3, 0.4, 1 * DEG)),
                             ("Aerosonde", Doublet("aileron", 0.2, 0.4, 1 * DEG) + Step("rudder", 0.5, 1 * DEG))):
        trim = ut.trim(aircraft)
        fast, per_frame = _both_paths(monkeypatch, trim=trim, inputs=inputs, duration=1.0, seed=3)
        monkeypatch.undo()
        assert any(name.endswith("_pos") for name in fast.names)
        _assert_same_log(fast, per_frame)


def test_a_frame_s_sensor_vector_is_the_dictionary_pipeline_s_numbers(level):
    """The closed loop's per-frame sensors (FrameReader.si_vector, sensors.frame_truth,
    SensorSuite.frame_measurer) give the numbers of si_row, sensor_truth and measure, bit for bit,
    with noise, bias and scale factor on and with a gust in the air data."""
    from uavtools.fdm.frame import FrameReader
    from uavtools.sensors import FRAME_SIGNALS, sensor_truth
    plant = level.plant
    plant.apply(level.x, level.u)
    reader = FrameReader(plant)
    row = reader.read()
    suite = SensorSuite.from_description(load_builtin("UltraStick25e"))
    suite = SensorSuite({n: SensorChannel(n, c.noise_psd, 0.01, 1.02, c.unit) for n, c in suite.channels.items()})
    noise = suite.draw_noise(5, 0.02, np.random.default_rng(3))
    field = ut.Environment().magnetic_field.ned_nT
    gust = (0.3, -0.2, 0.1, 0.01, -0.02, 0.03)
    signals = reader.si_vector(FRAME_SIGNALS)(row)
    by_name = reader.si_row(row)
    assert signals == [by_name[n] for n in FRAME_SIGNALS]
    by_name.update(zip(("gust_u", "gust_v", "gust_w", "turb_p", "turb_q", "turb_r"), gust))
    truth = sensor_truth(by_name, field)
    for k in range(5):
        expected = suite.measure(truth, {n: (v[k] if isinstance(v, np.ndarray) else v) for n, v in noise.items()})
        assert suite.frame_measurer(noise, field)(signals, gust, k) == [expected[n] for n in CHANNELS]


def test_the_specific_force_is_every_force_but_gravity(level):
    """The accelerometers' force is JSBSim's total (aerodynamic + propulsive + ground + external):
    in flight it is the aerodynamic plus the propulsive force, to the last bit."""
    from uavtools.fdm import properties as P
    plant = level.plant
    plant.apply(level.x, level.u)
    fdm = plant.fdm
    for total, aero, prop in zip(P.TOTAL_FORCE_LBS, P.AERO_FORCE_LBS, P.PROP_FORCE_LBS):
        assert fdm[total] == fdm[aero] + fdm[prop]
    assert fdm[P.TOTAL_FORCE_LBS[2]] != 0.0
