"""The controller stage of the per-frame loop: what a controller sees, when its commands act, and
a closed loop against the linear closed-loop prediction."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

import uavtools as ut
from uavtools.describe import load_builtin
from uavtools.sensors import CHANNELS, SIL_SENSORS, SensorSuite
from uavtools.simulation import Doublet, Step, simulate

DEG = math.pi / 180


@pytest.fixture(scope="module")
def level():
    return ut.trim("UltraStick25e", ut.straight_and_level(17.0))


class Recorder:
    """Returns a fixed schedule of commands and records what it is given."""

    def __init__(self, commands=None):
        self.commands = commands or (lambda t: {})
        self.seen, self.times, self.config = [], [], None

    def reset(self, config):
        self.config = config

    def step(self, t, sensors, references):
        self.times.append(t)
        self.seen.append(dict(sensors))
        return self.commands(t)


def test_a_controller_command_acts_like_the_same_open_loop_signal(level):
    """A controller that adds 2 deg of elevator from t = 0.5 s gives the run of the open-loop step
    of 2 deg at 0.5 s, bit for bit: its command acts in the JSBSim steps of its own frame."""
    step = Recorder(lambda t: {"elevator": 2 * DEG} if t >= 0.5 else {})
    # each run on a plant of its own with the same history (JSBSim's IC keeps a wind of round-off
    # size, about 1e-12 ft/s, from the values written before, so a second run on one plant can
    # start a few units in the last place away)
    closed = simulate(trim=level, plant=level.plant_spec.open(), controller=step, duration=2.0, seed=4)
    opened = simulate(trim=level, plant=level.plant_spec.open(), inputs=Step("elevator", 0.5, 2 * DEG),
                      duration=2.0, seed=4)
    for name in ("q", "theta", "alpha", "V_s", "elevator_pos", "cmd_elevator"):
        assert np.array_equal(closed[name], opened[name]), name
    assert closed.metadata["controller"] == "Recorder"


def test_the_controller_sees_the_sensors_of_the_frame_two_frames_before(level):
    """UMN's 2-sample Integer Delay: at frame k the controller gets the sensor outputs of frame
    k - 2; the delay line starts full of the trim's true values."""
    recorder = Recorder(lambda t: {"aileron": 1 * DEG} if 0.2 <= t < 0.6 else {})
    log = simulate(trim=level, controller=recorder, duration=1.0, seed=9)
    assert recorder.config.sensor_delay_frames == 2 and recorder.config.frame_period_s == 0.02
    assert recorder.config.sensor_names[:19] == SIL_SENSORS
    assert set(recorder.config.sensor_names) == set(CHANNELS)
    assert recorder.times == pytest.approx(list(log.time), abs=1e-12)
    for k in range(2, len(log)):
        for name in CHANNELS:
            assert recorder.seen[k][name] == log[f"sensor_{name}"][k - 2], (k, name)
    truth = SensorSuite.from_description(load_builtin("UltraStick25e"), noise_on=False)
    quiet = simulate(trim=level, sensors=truth, duration=0.1)
    for k in (0, 1):
        for name in CHANNELS:
            assert recorder.seen[k][name] == pytest.approx(quiet[f"sensor_{name}"][0], rel=1e-12,
                                                           abs=1e-12), name
    none = Recorder()
    simulate(trim=level, controller=none, duration=0.2, sensor_delay_frames=0)
    assert none.config.sensor_delay_frames == 0


def test_a_pitch_damper_closes_the_loop_as_the_linear_model_predicts(level):
    """elevator = trim + doublet + K q (no delay, no servos, noise off) at 50 Hz: the nonlinear run
    against the linear closed loop, the full model discretised at the frame period (zero-order
    hold) with the same feedback in the loop: q and theta within 3 % of their peaks; and the damper
    does damp (the open-loop q peak is larger). JSBSim runs at 2 kHz: a surface written before a
    step acts from the end of it, a lag of one step that the sharp steps of an unservoed doublet
    show (measured on q: 13, 5.4, 2.2 and 1.0 % at 100, 400, 1000 and 2000 Hz)."""
    K = 0.15

    class Damper:
        def reset(self, config):
            pass

        def step(self, t, sensors, references):
            return {"elevator": K * sensors["q"]}

    quiet = SensorSuite.from_description(load_builtin("UltraStick25e"), noise_on=False)
    doublet = Doublet("elevator", 0.2, 0.6, 1 * DEG)
    closed = simulate(trim=level, inputs=doublet, controller=Damper(), sensors=quiet,
                      actuators=None, sensor_delay_frames=0, duration=3.0, jsbsim_rate=2000.0)
    opened = simulate(trim=level, inputs=doublet, sensors=quiet, actuators=None, duration=3.0,
                      jsbsim_rate=2000.0)
    models = ut.linearize(level)
    full = models.full
    dt = 0.02
    discrete = control.c2d(full, dt, "zoh")
    Ad, Bd, Cd = (np.asarray(m) for m in (discrete.A, discrete.B, discrete.C))
    ie, iq = list(full.input_labels).index("elevator"), list(full.output_labels).index("q")
    x = np.zeros(full.nstates)
    predicted = {"q": [], "theta": []}
    for t in closed.time:
        y = Cd @ x
        predicted["q"].append(y[iq])
        predicted["theta"].append(y[list(full.output_labels).index("theta")])
        u = np.zeros(full.ninputs)
        u[ie] = doublet.values(np.array([t]))["elevator"][0] + K * y[iq]
        x = Ad @ x + Bd @ u
    for name in ("q", "theta"):
        nonlinear = closed[name] - (level.state[name] if name == "theta" else 0.0)
        peak = np.max(np.abs(nonlinear))
        assert np.max(np.abs(np.array(predicted[name]) - nonlinear)) < 0.03 * peak, name
    assert np.max(np.abs(opened["q"])) > 1.2 * np.max(np.abs(closed["q"]))


def test_a_failing_controller_stops_the_run_with_its_name_and_the_time(level):
    class Broken:
        def reset(self, config):
            pass

        def step(self, t, sensors, references):
            if t >= 0.3:
                return {"elevator": float("nan")}
            return {}

    log = simulate(trim=level, controller=Broken(), duration=1.0)
    assert log.status == "controller error"
    assert "controller Broken at t = 0.300 s" in log.message and "nan" in log.message
    assert len(log) == 16 and np.all(np.isfinite(log["q"]))

    class Raising(Broken):
        def step(self, t, sensors, references):
            raise ZeroDivisionError("gain schedule")

    log = simulate(trim=level, controller=Raising(), duration=1.0)
    assert log.status == "controller error" and "ZeroDivisionError: gain schedule" in log.message

    class Unknown(Broken):
        def step(self, t, sensors, references):
            return {"spoiler": 0.1}

    log = simulate(trim=level, controller=Unknown(), duration=1.0)
    assert "'spoiler' is not an input" in log.message
    with pytest.raises(ut.InputError, match="controller: needs reset"):
        simulate(trim=level, controller=object(), duration=1.0)
