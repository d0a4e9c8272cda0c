"""Software in the loop: the UMN laws in Python and C, against each other and against the linear
closed loop; anti-windup, rate transitions, the C ABI for one's own controller, check cases."""

from __future__ import annotations

import math
import textwrap

import control
import numpy as np
import pytest

import uavtools as ut
from uavtools import cli
from uavtools.control import Baseline, FlightCode, Heading, Lqr, gains_for
from uavtools.control.cbuild import find_compiler
from uavtools.control.metrics import step_metrics
from uavtools.control.references import doublet_phi_theta, parse_reference, umn_phi_steps
from uavtools.control.sil import controller_from, run_sil
from uavtools.describe import load_builtin
from uavtools.environment import Environment, Turbulence
from uavtools.sensors import SIL_SENSORS, SensorSuite
from uavtools.simulation import Step, simulate
from uavtools.simulation.controller import SIL_REFERENCES

DEG = math.pi / 180
DT = 0.02
needs_cc = pytest.mark.skipif(find_compiler() is None, reason="no C compiler (cc, gcc or clang) on this machine")


@pytest.fixture(scope="module")
def level():
    return ut.trim("UltraStick25e", ut.straight_and_level(17.0))


@pytest.fixture(scope="module")
def quiet():
    return SensorSuite.from_description(load_builtin("UltraStick25e"), noise_on=False)


# --- Python and C -----------------------------------------------------------------------------------

_REFERENCES = {"baseline": Step("phi_cmd", 1.0, 10 * DEG) + Step("theta_cmd", 20.0, 5 * DEG),
               "lqr": doublet_phi_theta(),
               "heading": {"psi_cmd": 30 * DEG, "h_cmd": 10.0, "ias_cmd": 1.0}}


@needs_cc
@pytest.mark.parametrize("law", ["baseline", "heading", "lqr"])
@pytest.mark.parametrize("air", ["still", "turbulence"])
def test_python_and_c_laws_give_the_same_commands_over_60_s(level, law, air):
    env = Environment(turbulence=Turbulence(3.0)) if air == "turbulence" else None
    py = {"baseline": Baseline, "heading": Heading, "lqr": Lqr}[law]()
    runs = [simulate(trim=level, controller=c, references=_REFERENCES[law], env=env, duration=60.0, seed=5)
            for c in (py, FlightCode(law))]
    assert runs[0].status == runs[1].status == "completed"
    for name in runs[0].signals:
        if name.startswith("cmd_"):
            assert np.max(np.abs(runs[0][name] - runs[1][name])) <= 1e-12, name
    assert np.max(np.abs(runs[0]["cmd_elevator"] - level.inputs["elevator"])) > 1e-3   # the law acted


# --- against the linear closed loop -------------------------------------------------------------------

def _linear_closed_loop(trim):
    """The discrete closed loop of the baseline law (its gains) with the linearized plant, first-order
    8 Hz servos, the ZOH at the 0.02 s frame and the two-sample sensor delay, by python-control."""
    full = ut.linearize(trim).models["full"]
    wn = 2 * math.pi * load_builtin("UltraStick25e").actuators["elevator"].bandwidth_hz
    names, outputs = ["elevator", "aileron", "rudder"], ["theta", "q", "phi", "p", "r"]
    iu = [list(full.input_labels).index(n) for n in names]
    io = [list(full.output_labels).index(n) for n in outputs]
    plant = control.ss(full.A, np.asarray(full.B)[:, iu], np.asarray(full.C)[io, :],
                       np.asarray(full.D)[np.ix_(io, iu)])
    servos = control.ss(-wn * np.eye(3), wn * np.eye(3), np.eye(3), np.zeros((3, 3)))
    G = control.series(servos, plant)
    Gd = control.c2d(control.ss(G.A, G.B, G.C, G.D, inputs=[f"{n}_cmd" for n in names], outputs=outputs),
                     DT, "zoh")
    n = len(outputs)
    A = np.zeros((2 * n, 2 * n))
    A[n:, :n] = np.eye(n)
    B = np.vstack([np.eye(n), np.zeros((n, n))])
    C = np.hstack([np.zeros((n, n)), np.eye(n)])
    delay = control.ss(A, B, C, np.zeros((n, n)), DT, inputs=outputs, outputs=[f"{o}_m" for o in outputs])
    g = gains_for("baseline", "UltraStick25e")
    p = math.exp(-g["a_YD"] * DT)
    # controller states: pitch and roll integrators, washout output and input of the last sample;
    # inputs theta q phi p r (measured), phi_cmd, theta_cmd
    Ac = np.diag([1.0, 1.0, p, 0.0])
    Ac[2, 3] = -g["k_YD"]
    Bc = np.zeros((4, 7))
    Bc[0, 0], Bc[0, 6], Bc[1, 2], Bc[1, 5], Bc[2, 4], Bc[3, 4] = -DT, DT, -DT, DT, g["k_YD"], 1.0
    Cc, Dc = np.zeros((3, 4)), np.zeros((3, 7))
    Cc[0, 0], Dc[0, 0], Dc[0, 6], Dc[0, 1] = g["ki_PT"], -g["kp_PT"], g["kp_PT"], -g["kp_PD"]
    Cc[1, 1], Dc[1, 2], Dc[1, 5], Dc[1, 3] = g["ki_RT"], -g["kp_RT"], g["kp_RT"], -g["kp_RD"]
    Cc[2, 2], Cc[2, 3], Dc[2, 4] = p, -g["k_YD"], g["k_YD"]
    law = control.ss(Ac, Bc, Cc, Dc, DT, inputs=[f"{o}_m" for o in outputs] + ["phi_cmd", "theta_cmd"],
                     outputs=[f"{n}_cmd" for n in names])
    return control.interconnect([Gd, delay, law], inplist=["phi_cmd", "theta_cmd"], outlist=outputs), outputs


@pytest.mark.parametrize("loop, amplitude, metrics", [
    ("phi", 10 * DEG, ("rise_time_s", "overshoot_pct", "settling_time_s")),
    ("theta", 5 * DEG, ("rise_time_s", "overshoot_pct")),
    ("theta", 1 * DEG, ("rise_time_s", "overshoot_pct", "settling_time_s"))])
def test_step_tracking_matches_the_linear_closed_loop(level, quiet, loop, amplitude, metrics):
    """Rise time, overshoot and 2 % settling time of the nonlinear SIL run (noise off) within 10 % of
    the linear closed loop's. The settling of a 5 deg pitch step is amplitude dependent (the
    phugoid tail at the new climb equilibrium: 14.5 s nonlinear against 12.6 s linear at 5 deg,
    13.0 s at 1 deg, 12.7 s at 0.2 deg), so it is compared at 1 deg, where the linear model holds."""
    closed, outputs = _linear_closed_loop(level)
    T = np.arange(0.0, 30.0, DT)
    U = np.zeros((2, len(T)))
    U[0 if loop == "phi" else 1, T >= 1.0] = amplitude
    linear = np.asarray(control.forced_response(closed, T, U).outputs)[outputs.index(loop)]
    expected = step_metrics(T, U[0 if loop == "phi" else 1], linear)
    log = simulate(trim=level, controller=Baseline(), references=Step(f"{loop}_cmd", 1.0, amplitude),
                   sensors=quiet, duration=30.0)
    measured = step_metrics(log.time, U[0 if loop == "phi" else 1], log[loop] - level.state[loop])
    for name in metrics:
        assert measured[name] == pytest.approx(expected[name], rel=0.10), (name, measured, expected)


def test_anti_windup_stops_the_integrator_while_the_aileron_is_saturated(level, quiet):
    class Recorded(Baseline):
        def reset(self, config):
            super().reset(config)
            self.history = []

        def step(self, t, sensors, references):
            commands = super().step(t, sensors, references)
            self.history.append((self.roll.integral, commands["r_aileron"]))
            return commands

    law = Recorded()
    log = simulate(trim=level, controller=law, references=Step("phi_cmd", 1.0, 60 * DEG), sensors=quiet,
                   duration=8.0)
    integral, aileron = np.array(law.history).T
    limit = gains_for("baseline", "UltraStick25e")["surface_limit"]
    saturated = np.flatnonzero(np.abs(aileron) >= limit)
    assert len(saturated) >= 5
    assert np.array_equal(saturated, np.arange(saturated[0], saturated[-1] + 1))
    assert np.all(np.diff(integral[saturated[0] - 1:saturated[-1] + 1]) == 0.0)   # frozen
    # the command sits at the limit; the servo (150 deg/s, 8 Hz) runs towards it meanwhile
    command = log["cmd_r_aileron"] - level.inputs["r_aileron"]
    assert np.abs(command[saturated]) == pytest.approx(limit, abs=1e-12)
    assert np.max(np.abs(log["r_aileron_pos"] - level.inputs["r_aileron"])) > 0.95 * limit
    closed, outputs = _linear_closed_loop(level)
    T = np.arange(0.0, 8.0, DT)
    U = np.zeros((2, len(T)))
    U[0, T >= 1.0] = 60 * DEG
    linear = step_metrics(T, U[0], np.asarray(control.forced_response(closed, T, U).outputs)[outputs.index("phi")])
    nonlinear = step_metrics(log.time, U[0], log["phi"] - level.state["phi"])
    assert nonlinear["overshoot_pct"] <= linear["overshoot_pct"]


# --- rates and delays ------------------------------------------------------------------------------

class Recorder:
    def __init__(self, commands=None):
        self.commands = commands or (lambda t: {})
        self.seen, self.times = [], []

    def reset(self, config):
        self.config = config

    def step(self, t, sensors, references):
        self.times.append(t)
        self.seen.append(dict(sensors))
        return self.commands(t)


@pytest.mark.parametrize("delay", [0, 1, 2, 3])
def test_a_25_hz_controller_holds_its_commands_two_frames_and_sees_its_delay(level, delay):
    law = Recorder(lambda t: {"elevator": 0.01 * math.sin(t)})
    log = simulate(trim=level, controller=law, controller_rate=25.0, sensor_delay_frames=delay, duration=2.0)
    assert law.config.frame_period_s == pytest.approx(0.04)
    assert law.times == pytest.approx(list(log.time[::2]), abs=1e-12)
    command = log["cmd_elevator"]
    assert np.array_equal(command[0::2], command[1::2])
    expected = [level.inputs["elevator"] + 0.01 * math.sin(t) for t in log.time[0::2]]
    assert np.array_equal(command[0::2], expected)
    for j in range(delay, len(law.seen)):
        assert law.seen[j]["q"] == log["sensor_q"][2 * (j - delay)], j


def test_a_controller_rate_that_does_not_divide_the_frame_rate_is_refused(level):
    with pytest.raises(ut.InputError, match="controller_rate"):
        simulate(trim=level, controller=Recorder(), controller_rate=30.0, duration=1.0)


def test_the_sil_vectors_are_the_umn_ones_in_their_order(level):
    law = Recorder()
    simulate(trim=level, controller=law, duration=0.1)
    assert law.config.sensor_names[:19] == SIL_SENSORS == (
        "phi", "theta", "psi", "p", "q", "r", "ax", "ay", "az", "h", "ias", "alpha", "beta", "lat", "lon",
        "alt", "vn", "ve", "vd")
    assert law.config.reference_names == SIL_REFERENCES and len(SIL_REFERENCES) == 12
    assert law.config.command_names == ("throttle", "elevator", "rudder", "l_aileron", "r_aileron",
                                        "l_flap", "r_flap")


# --- references ------------------------------------------------------------------------------------

def test_reference_presets_are_the_umn_ones():
    t = np.arange(0, 25, DT)
    phi = umn_phi_steps().values(t)["phi_cmd"]
    assert phi[t < 1].max() == 0 and np.all(phi[(t >= 1) & (t < 5)] == pytest.approx(5 * DEG))
    assert np.all(phi[(t >= 5) & (t < 9)] == pytest.approx(-5 * DEG)) and np.all(phi[t >= 9] == pytest.approx(0))
    both = doublet_phi_theta().values(t)
    assert both["phi_cmd"][(t >= 3) & (t < 6)] == pytest.approx(25 * DEG)
    assert both["phi_cmd"][(t >= 6) & (t < 9)] == pytest.approx(-25 * DEG)
    assert both["theta_cmd"][(t >= 14) & (t < 17)] == pytest.approx(8 * DEG)
    step = parse_reference("h=step:10m@2").values(t)["h_cmd"]
    assert step[t < 2].max() == 0 and step[t >= 2].min() == 10.0


@pytest.mark.parametrize("text, words", [("phi", "NAME=step"), ("yaw=step:1@1", "no reference"),
                                         ("phi=step:10m@1", "not a unit"), ("phi=ramp:1@1", "NAME=step")])
def test_a_bad_reference_is_named(text, words):
    with pytest.raises(ut.InputError, match=words):
        parse_reference(text)


# --- one's own controller -----------------------------------------------------------------------------

_CONSTANT_C = r"""
#include <stdlib.h>
#include <string.h>
#include "uavtools_controller.h"
typedef struct { int elevator, n; double value; char error[64]; } constant;
int uavtools_controller_abi(void) { return UAVTOOLS_CONTROLLER_ABI; }
void *uavtools_controller_create(const uavtools_controller_config *c, char *error, int size) {
    constant *k = calloc(1, sizeof *k);
    k->elevator = -1; k->n = c->n_commands;
    for (int i = 0; i < c->n_commands; i++) if (!strcmp(c->command_names[i], "elevator")) k->elevator = i;
    for (int i = 0; i < c->n_parameters; i++) if (!strcmp(c->parameter_names[i], "value")) k->value = c->parameters[i];
    if (k->elevator < 0) { strncpy(error, "no elevator", size - 1); free(k); return NULL; }
    return k;
}
int uavtools_controller_step(void *self, double t, const double *s, const double *r, double *u) {
    constant *k = self;
    for (int i = 0; i < k->n; i++) u[i] = 0.0;
    if (t > 1.0) { strcpy(k->error, "stops at 1 s"); return 1; }
    u[k->elevator] = k->value;
    return 0;
}
const char *uavtools_controller_error(void *self) { return ((constant *)self)->error; }
void uavtools_controller_destroy(void *self) { free(self); }
"""


@needs_cc
def test_a_shared_library_implementing_the_abi_flies_and_its_error_stops_the_run(level, tmp_path):
    import subprocess

    from uavtools.control import HEADER
    (tmp_path / "constant.c").write_text(_CONSTANT_C)
    subprocess.run([find_compiler(), "-shared", "-fPIC", f"-I{HEADER.parent}", "-o",
                    str(tmp_path / "libconstant.so"), str(tmp_path / "constant.c")], check=True)
    law = controller_from(str(tmp_path / "libconstant.so"), gains={"value": 0.02}, allow_code=True)
    log = simulate(trim=level, controller=law, duration=2.0)
    assert log.status == "controller error" and "stops at 1 s" in log.message and "t = 1.020 s" in log.message
    assert np.all(log["cmd_elevator"][:51] == level.inputs["elevator"] + 0.02)


def test_a_python_class_by_module_path(level, tmp_path, monkeypatch):
    (tmp_path / "my_autopilot.py").write_text(textwrap.dedent("""
        class Hold:
            def reset(self, config):
                self.rate = config.frame_period_s
            def step(self, t, sensors, references):
                return {"rudder": 0.001}
    """))
    monkeypatch.syspath_prepend(str(tmp_path))
    result = run_sil(level.open_plant(), "my_autopilot:Hold", duration=1.0, allow_code=True)
    assert np.all(result.log["cmd_rudder"] == pytest.approx(result.trim.inputs["rudder"] + 0.001))


def test_without_a_compiler_the_c_law_says_so(monkeypatch, capsys):
    import uavtools.control.cbuild as cbuild
    monkeypatch.setattr(cbuild, "find_compiler", lambda: None)
    monkeypatch.setenv("UAVTOOLS_CACHE", "/nonexistent-uavtools-cache")
    code = cli.main(["sil", "--controller", "baseline-c", "--time", "1"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1 and len(err) == 1 and "no C compiler found" in err[0] and "apt-get install gcc" in err[0]


def test_a_law_without_gains_for_the_aircraft_is_refused_naming_them(capsys):
    code = cli.main(["sil", "FASER", "--controller", "lqr", "--time", "1"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "no lqr gains for FASER" in err[0]


# --- the command and check cases ------------------------------------------------------------------------

def test_sil_command_json_plots_and_log(tmp_path, capsys):
    import json
    code = cli.main(["sil", "--controller", "baseline", "--time", "10", "--reference", "phi=step:10deg@1",
                     "--json", "--plot", str(tmp_path / "plots"), "--npz", str(tmp_path / "run.npz")])
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "completed" and out["frames"] == 500
    step = out["metrics"]["phi"]["step"]
    assert step["step"] == pytest.approx(10 * DEG) and 0.2 < step["rise_time_s"] < 0.6
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == ["sil_surfaces.png", "sil_tracking.png"]
    assert np.load(tmp_path / "run.npz")["phi"].shape == (500,)


def test_the_stored_check_cases_hold(capsys):
    assert cli.main(["checkcases"]) == 0
    assert "all within tolerance" in capsys.readouterr().out


def test_check_cases_fail_when_a_derivative_is_perturbed(tmp_path, capsys):
    from importlib import resources
    text = (resources.files("uavtools.describe.data") / "UltraStick25e.toml").read_text()
    old = '{ regressor = "alpha", value = -0.723,'
    assert old in text
    (tmp_path / "UltraStick25e.toml").write_text(text.replace(old, '{ regressor = "alpha", value = -0.76,'))
    ut.build(tmp_path / "root", [ut.load_description(tmp_path / "UltraStick25e.toml")])
    code = cli.main(["checkcases", "--root", str(tmp_path / "root"), "UltraStick25e"])
    out = capsys.readouterr().out
    assert code == 1 and "FAILED" in out
    assert "modes" in out and "longitudinal.short period" in out and "<- beyond" in out


@needs_cc
def test_a_truncated_library_in_the_build_cache_is_built_again(tmp_path, monkeypatch):
    """The cache verifies each library against the SHA-256 stored at its build."""
    from uavtools.control.cbuild import flightcode_library
    monkeypatch.setenv("UAVTOOLS_CACHE", str(tmp_path))
    library = flightcode_library("baseline")
    whole = library.read_bytes()
    library.write_bytes(whole[:1000])                       # a truncated file, e.g. a full disk
    again = flightcode_library("baseline")
    assert again == library and again.read_bytes() == whole
    library.with_suffix(".sha256").unlink()                 # no stamp: not trusted either
    library.write_bytes(b"\x7fELF junk")
    assert flightcode_library("baseline").read_bytes() == whole


# --- the surface plot ------------------------------------------------------------------------------------

def test_the_surface_plot_draws_command_and_position_in_one_convention():
    """Steady trimmed flight, no reference change: every surface's plotted command (its servo's
    target, trim included) and its position agree to within what a first-order servo lags a
    command moving by at most dc a frame (one frame's step plus the lag tau * rate). The trim's
    aileron (0.01 rad, through the combined aileron input) is larger than that bound: the command
    plotted without it (the l_aileron input alone) would fail."""
    from uavtools.actuators import ServoBank
    from uavtools.control.sil_plots import surface_series
    result = run_sil("UltraStick25e", "baseline", references={}, duration=10.0)
    assert result.log.status == "completed"
    servos = ServoBank.from_description(load_builtin("UltraStick25e")).servos
    frame_rate = result.log.metadata["frame_rate_hz"]
    series = surface_series(result.log, result.trim.registry)
    assert {"elevator", "rudder", "l_aileron", "r_aileron", "throttle"} <= set(series)
    for name, s in series.items():
        assert s.command is not None and s.command.shape == s.position.shape, name
        if name not in servos:           # the throttle: no servo, the position is the command
            np.testing.assert_allclose(s.position, s.command, rtol=0, atol=1e-12, err_msg=name)
            continue
        tau_s = 1.0 / (2 * math.pi * servos[name].bandwidth_hz)
        step = float(np.max(np.abs(np.diff(s.command))))
        bound = step * (1.0 + tau_s * frame_rate) + 1e-12
        assert np.max(np.abs(s.command - s.position)) <= bound, name
    # the l_aileron input alone (the old plot's "command") sits the trim's aileron away: outside
    a = series["l_aileron"]
    bound = float(np.max(np.abs(np.diff(a.command)))) * (
        1.0 + frame_rate / (2 * math.pi * servos["l_aileron"].bandwidth_hz))
    assert abs(result.trim.inputs["aileron"]) > bound
    assert abs(np.mean(result.log["cmd_l_aileron"] - a.position)) > bound
