"""RunSettings: one checked object holding how a run flies, shared by simulate, run_sil and run_pil."""

import dataclasses
import math
import socket
import threading
import time

import numpy as np
import pytest

import uavtools as ut
from uavtools.control.references import umn_phi_steps
from uavtools.control.sil import SIL_SETTINGS, controller_from, run_sil
from uavtools.environment import DiscreteGust, Environment, Turbulence
from uavtools.errors import InputError
from uavtools.pil import parse_link, run_pil
from uavtools.sensors import SensorSuite
from uavtools.simulation import Doublet, RunSettings, SimulationError, simulate
from uavtools.simulation.settings import RUN_SETTING_NAMES, default_jsbsim_rate
from uavtools.simulation.workflows import doublet_response

DEG = math.pi / 180


@pytest.fixture(scope="module")
def level():
    return ut.trim("UltraStick25e", ut.straight_and_level(17.0))


def _same_logs(a, b) -> None:
    assert a.status == b.status and a.message == b.message
    assert list(a.signals) == list(b.signals)
    assert np.array_equal(a.time, b.time)
    for name in a.signals:
        assert np.array_equal(a[name], b[name], equal_nan=True), name


# --- each field checked once, in one place ------------------------------------------------------------
BAD = [
    ("duration", -1.0, "(0, 3.2e+07] s"), ("duration", math.inf, "duration"), ("duration", "10", "str"),
    ("duration", 0.001, "shorter than one frame"),
    ("frame_rate", 0.0, "(0, 100000] Hz"), ("frame_rate", 1e9, "frame_rate"), ("frame_rate", True, "bool"),
    ("jsbsim_rate", 130.0, "whole multiple of frame_rate (50 Hz)"), ("jsbsim_rate", -100.0, "jsbsim_rate"),
    ("seed", -3, "integer >= 0"), ("seed", 1.5, "integer >= 0"), ("seed", True, "integer >= 0"),
    ("env", "calm", "uavtools.environment.Environment"),
    ("env", Environment(gust=DiscreteGust(start_time_s=50.0)), "env.gust: starts at 50 s, after the run ends"),
    ("sensors", "yes", "'default', None or a SensorSuite"), ("sensors", 3, "SensorSuite"),
    ("actuators", "none", "'default', None or a ServoBank"),
    ("sensor_delay_frames", -1, "integer >= 0"), ("sensor_delay_frames", 2.0, "integer >= 0"),
    ("controller_rate", 30.0, "must be a whole multiple of it"), ("controller_rate", 100.0, "(0, 50] Hz"),
    ("pace", 1e-9, "at least 0.001"), ("pace", -1.0, "pace"), ("pace", 1e-4, "wall time"),
    ("allow_unconverged_trim", "yes", "True or False"),
]


@pytest.mark.parametrize("field, value, words", BAD, ids=[f"{f}={v!r:.20}" for f, v, _ in BAD])
def test_a_bad_setting_is_one_message_naming_its_field(field, value, words):
    with pytest.raises(SimulationError) as raised:
        RunSettings(**{field: value})
    message = str(raised.value)
    assert isinstance(raised.value, InputError)
    assert message.startswith(f"{field}")                   # the field (env: env.gust, its part)
    assert message[len(field)] in ":." and words in message and "\n" not in message


@pytest.mark.parametrize("field, value, words", BAD[:8], ids=[f"{f}={v!r:.20}" for f, v, _ in BAD[:8]])
def test_the_runners_refuse_a_bad_keyword_with_the_same_message(level, field, value, words):
    with pytest.raises(SimulationError) as direct:
        RunSettings(**{field: value})
    with pytest.raises(SimulationError) as through_simulate:
        simulate(trim=level, **{field: value})
    with pytest.raises(SimulationError) as through_sil:
        run_sil("UltraStick25e", "nosuch-controller", **{field: value})     # before the controller is made
    assert str(through_simulate.value) == str(direct.value) == str(through_sil.value)


def test_values_are_stored_as_plain_numbers_and_derived_quantities_follow():
    s = RunSettings(duration=np.float64(2.0), frame_rate=np.int64(100), seed=np.int64(7), controller_rate=25)
    assert type(s.duration) is float and type(s.frame_rate) is float and type(s.seed) is int
    assert type(s.controller_rate) is float
    assert (s.frames, s.jsbsim_rate_hz, s.jsbsim_steps_per_frame, s.frames_per_controller_sample) == (200, 100.0, 1, 4)
    assert RunSettings().jsbsim_rate_hz == 100.0 and RunSettings().jsbsim_steps_per_frame == 2
    # the default JSBSim rate: the smallest whole multiple of the frame rate of at least 100 Hz
    assert [default_jsbsim_rate(f) for f in (50.0, 25.0, 100.0, 30.0, 200.0)] == [100.0, 100.0, 100.0, 120.0, 200.0]
    assert RunSettings(frame_rate=200.0).jsbsim_rate_hz == 200.0
    assert RunSettings().environment == Environment() and RunSettings().env is None


def test_settings_are_frozen_and_replace_checks_again():
    s = RunSettings(duration=5.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.duration = 1.0
    assert s.replace(seed=3) == RunSettings(duration=5.0, seed=3)
    with pytest.raises(SimulationError, match="^duration:"):
        s.replace(duration=-1.0)
    with pytest.raises(SimulationError, match="^seeds: not an option"):
        s.replace(seeds=3)


# --- the runners' keywords: the settings' fields, and nothing else ---------------------------------------
@pytest.mark.parametrize("call, caller", [
    (lambda t: simulate(trim=t, durration=1.0), "simulate"),
    (lambda t: run_sil("UltraStick25e", durration=1.0), "run_sil"),
    (lambda t: run_pil("UltraStick25e", "udp:127.0.0.1:9", durration=1.0), "run_pil"),
])
def test_an_unknown_keyword_is_refused_naming_it_and_every_allowed_one(level, call, caller):
    with pytest.raises(SimulationError) as raised:
        call(level)
    message = str(raised.value)
    assert message.startswith(f"durration: not an option of {caller}(); it takes its parameters ")
    assert all(name in message for name in RUN_SETTING_NAMES)
    assert "\n" not in message


def test_two_unknown_keywords_are_one_message(level):
    with pytest.raises(SimulationError, match="^durration, sed: not options of simulate"):
        simulate(trim=level, durration=1.0, sed=2)


def test_settings_must_be_run_settings(level):
    with pytest.raises(SimulationError, match="^settings: must be a uavtools.simulation.RunSettings, not dict"):
        simulate(trim=level, settings={"duration": 1.0})


def test_the_same_run_from_settings_and_from_keywords_gives_the_same_bits(level):
    env = Environment.umn(turbulence=True)
    doublet = Doublet("elevator", 0.2, 0.4, 1 * DEG)
    settings = RunSettings(duration=1.5, seed=5, env=env, jsbsim_rate=200.0)
    from_settings = simulate(trim=level, inputs=doublet, settings=settings)
    from_keywords = simulate(trim=level, inputs=doublet, duration=1.5, seed=5, env=env, jsbsim_rate=200.0)
    _same_logs(from_settings, from_keywords)
    assert len(from_settings) == 75 and from_settings.metadata["jsbsim_rate_hz"] == 200.0
    assert np.std(from_settings["sensor_p"] - from_settings["p"]) > 0      # the turbulence and noise flew
    # a keyword replaces that field of the settings, the others stay
    shorter = simulate(trim=level, inputs=doublet, settings=settings, duration=1.0)
    assert len(shorter) == 50 and shorter.metadata["seed"] == 5
    _same_logs(shorter, simulate(trim=level, inputs=doublet, duration=1.0, seed=5, env=env, jsbsim_rate=200.0))


def test_a_paced_run_takes_its_pace_from_the_settings(level):
    started = time.perf_counter()
    log = simulate(trim=level, settings=RunSettings(duration=1.0, pace=10.0, sensors=None))
    assert time.perf_counter() - started >= 0.098
    _same_logs(log, simulate(trim=level, duration=1.0, sensors=None))      # pacing changes no bit


def test_sil_defaults_to_a_60_s_run_and_takes_shared_settings(level):
    assert SIL_SETTINGS.duration == 60.0 and len(run_sil("UltraStick25e", "baseline").log) == 3000
    shared = RunSettings(duration=2.0, seed=4, env=Environment(turbulence=Turbulence(2.0)),
                         sensors=SensorSuite.from_description(ut.load_builtin("UltraStick25e"), noise_on=False))
    sil = run_sil("UltraStick25e", "baseline", settings=shared)
    assert len(sil.log) == 100 and sil.log.metadata["seed"] == 4
    # run_sil is simulate with the controller and the references: the same settings, the same bits
    direct = simulate(trim=sil.trim, controller=controller_from("baseline"), references=umn_phi_steps(),
                      settings=shared)
    _same_logs(sil.log, direct)
    # a keyword replaces one field of the shared settings
    assert len(run_sil("UltraStick25e", "baseline", settings=shared, duration=1.0).log) == 50


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_pil_in_lock_step_with_the_shared_settings_is_the_sil_run():
    from uavtools.pil.flightcode import serve_flightcode
    shared = RunSettings(duration=1.0, seed=4, env=Environment(turbulence=Turbulence(2.0)))
    sil = run_sil("UltraStick25e", "baseline", settings=shared)
    port = _free_port()
    thread = threading.Thread(target=serve_flightcode, args=(parse_link(f"udp:127.0.0.1:{port}"),
                                                             controller_from("baseline")),
                              kwargs={"idle_timeout_s": 20.0}, daemon=True)
    thread.start()
    pil = run_pil("UltraStick25e", f"udp:127.0.0.1:{port}", settings=shared, paced=False)
    thread.join(timeout=30)
    assert len(pil.log) == len(sil.log) == 50 and pil.link["commands_answered"] == 50
    for name in ("phi", "theta", "q", "p", "elevator_pos", "sensor_p"):
        assert np.max(np.abs(pil.log[name] - sil.log[name])) <= 1e-9 * max(1.0, np.max(np.abs(sil.log[name]))), name


def test_pil_sets_the_pace_itself():
    with pytest.raises(SimulationError, match="^pace: run_pil sets the pace from paced"):
        run_pil("UltraStick25e", "udp:127.0.0.1:9", settings=RunSettings(pace=1.0))


# --- duration: the whole run; the doublet's own length is doublet_duration ---------------------------------
def test_doublet_duration_is_the_doublet_and_run_time_the_run():
    with pytest.raises(InputError, match="^doublet_duration: must be"):
        doublet_response("UltraStick25e", doublet_duration=20.0, run_time=3.0)
    with pytest.raises(TypeError, match="duration"):       # one meaning each: no old alias
        doublet_response("UltraStick25e", duration=0.5)
    new = doublet_response("UltraStick25e", {"V_s": 17.0}, amplitude=0.5 * DEG, start=0.5,
                           doublet_duration=0.4, run_time=1.5)
    assert len(new.log) == 75                        # run_time is the run, the doublet 0.4 s of it
    command = new.log["cmd_elevator"] - new.trim.inputs["elevator"]
    t = new.log.time
    assert np.all(np.abs(command[(t < 0.5) | (t >= 0.9)]) < 1e-12)
    assert np.all(command[(t >= 0.5) & (t < 0.7)] > 0.4 * DEG)
    assert np.all(command[(t > 0.71) & (t < 0.9)] < -0.4 * DEG)        # the second half, reversed


def test_every_setting_is_documented():
    doc = RunSettings.__doc__
    section = doc.split("Parameters\n    ----------", 1)[1]
    documented = {line.split(" :")[0].strip() for line in section.splitlines() if " : " in line}
    assert documented == set(RUN_SETTING_NAMES)
