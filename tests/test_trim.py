"""Trim: residuals, kinematic constraints from hand formulas, equilibrium in free flight, JSBSim's own
trim on the c172x, exports, and the bad-input catalogue."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time

import numpy as np
import pytest
from scipy.io import loadmat

import uavtools as ut
from uavtools import cli
from uavtools.fdm import open_plant
from uavtools.fdm.jsbsim_trim import JSBSIM_TRIM_TOLERANCE, jsbsim_trim
from uavtools.fdm.session import DEFAULT_DT_S, open_fdm
from uavtools.trimming import (
    TrimError,
    TrimTargetError,
    climb,
    climbing_turn,
    level_turn,
    pull_up,
    sideslip,
    skidding_turn,
    steady_roll,
    straight_and_level,
    trim,
)
from uavtools.trimming.solver import _System
from uavtools.trimming.target import resolve_target

from conftest import ROOT

DEG = math.pi / 180.0
RESIDUAL_LIMIT = 1e-8       # SI, the bound on every steady-state equation
KINEMATIC_LIMIT = 1e-9


@pytest.fixture(scope="module")
def plant():
    """One Ultra Stick plant reused across trims (as the benchmark does)."""
    return open_plant("UltraStick25e", ROOT, "flat")


def euler_rates(s):
    """Stevens & Lewis eq. 1.4-4, written here independently of the package."""
    phi, theta, p, q, r = s["phi"], s["theta"], s["p"], s["q"], s["r"]
    return (p + math.tan(theta) * (q * math.sin(phi) + r * math.cos(phi)),
            q * math.cos(phi) - r * math.sin(phi),
            (q * math.sin(phi) + r * math.cos(phi)) / math.cos(theta))


def velocity_ned(s):
    """Body velocity rotated to north-east-down with the 3-2-1 Euler angles."""
    phi, theta, psi = s["phi"], s["theta"], s["psi"]
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    body_to_ned = np.array([
        [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [-st, sf * ct, cf * ct]])
    return body_to_ned @ np.array([s["u"], s["v"], s["w"]])


MANOEUVRES = {
    "straight_and_level": straight_and_level(17.0),
    "climb": climb(17.0, 5 * DEG),
    "descent": climb(17.0, -4 * DEG),
    "level_turn": level_turn(17.0, 20 * DEG),
    "climbing_turn": climbing_turn(17.0, 5 * DEG, 20 * DEG),
    "sideslip": sideslip(17.0, 5 * DEG),
    "pull_up_thetadot": pull_up(17.0, thetadot=10 * DEG),
    "push_over_q": pull_up(17.0, q=-10 * DEG),
    "steady_roll_phidot": steady_roll(17.0, phidot=30 * DEG),
    "steady_roll_p": steady_roll(17.0, p=-30 * DEG),
    "skidding_turn": skidding_turn(17.0, 10 * DEG, 3 * DEG),
    "fast_turn_left": level_turn(20.0, -30 * DEG),
}


@pytest.mark.parametrize("name", sorted(MANOEUVRES))
def test_manoeuvre_residuals_and_kinematics(plant, name):
    target = dict(MANOEUVRES[name], h=100.0, psi=2.7053)
    result = trim(plant, target)
    assert result.converged
    assert set(result.residuals) >= {"pdot", "qdot", "rdot", "udot", "vdot", "wdot",
                                     "engine_speed_dot"}
    assert max(abs(v) for v in result.residuals.values()) < RESIDUAL_LIMIT
    s = result.state
    # airspeed and sideslip from the body velocity (still air)
    speed = math.sqrt(s["u"] ** 2 + s["v"] ** 2 + s["w"] ** 2)
    assert speed == pytest.approx(target["V_s"], abs=KINEMATIC_LIMIT)
    assert math.asin(s["v"] / speed) == pytest.approx(target.get("beta", 0.0), abs=KINEMATIC_LIMIT)
    # flight-path angle from the velocity vector
    north, east, down = velocity_ned(s)
    gamma = math.atan2(-down, math.hypot(north, east))
    assert gamma == pytest.approx(target["gamma"], abs=KINEMATIC_LIMIT)
    # the Euler-angle rates the body rates imply
    phidot, thetadot, psidot = euler_rates(s)
    if "p" in target:
        assert s["p"] == pytest.approx(target["p"], abs=KINEMATIC_LIMIT)
    else:
        assert phidot == pytest.approx(target.get("phidot", 0.0), abs=KINEMATIC_LIMIT)
    if "q" in target:
        assert s["q"] == pytest.approx(target["q"], abs=KINEMATIC_LIMIT)
    else:
        assert thetadot == pytest.approx(target.get("thetadot", 0.0), abs=KINEMATIC_LIMIT)
    assert psidot == pytest.approx(target.get("psidot", 0.0), abs=KINEMATIC_LIMIT)
    # held height: JSBSim keeps the position in ECEF metres-of-6.4e6, resolution ~1e-9 m
    assert s["h"] == pytest.approx(100.0, abs=1e-8)
    assert s["psi"] == 2.7053
    # the engine is in torque balance at a real speed, and the inputs are inside their limits
    assert 100.0 < s["engine_speed"] < 1256.0
    assert 0.0 <= result.inputs["throttle"] <= 1.0
    assert all(abs(v) <= 0.4363323129985824 for k, v in result.inputs.items() if k != "throttle")


def test_level_turn_banks_as_the_coordinated_turn_formula(plant):
    """Coordinated level turn: tan(phi) = V psidot / g to first order (small alpha and theta)."""
    result = trim(plant, level_turn(17.0, 20 * DEG))
    s = result.state
    assert abs(s["beta"]) < 1e-9
    expected = math.atan(17.0 * 20 * DEG / 9.80665)
    assert s["phi"] == pytest.approx(expected, rel=0.01)


def test_trimmed_point_is_an_equilibrium_in_free_flight():
    """20 s of free flight from a straight-and-level trim, at the project's JSBSim rate."""
    plant = open_plant("UltraStick25e", ROOT, "flat")
    result = trim(plant, straight_and_level(17.0))
    plant.apply(result.x, result.u)
    fdm = plant.fdm
    assert fdm.get_delta_t() == DEFAULT_DT_S
    V0, h0 = fdm["velocities/vt-fps"] * 0.3048, fdm["position/h-agl-ft"] * 0.3048
    for _ in range(round(20.0 / DEFAULT_DT_S)):
        fdm.run()
    V1, h1 = fdm["velocities/vt-fps"] * 0.3048, fdm["position/h-agl-ft"] * 0.3048
    assert abs(V1 - V0) < 0.05
    assert abs(h1 - h0) < 0.5
    assert fdm["propulsion/engine/propeller-rpm"] * math.pi / 30 == pytest.approx(
        result.state["engine_speed"], rel=1e-4)


def test_trim_is_deterministic(plant):
    """Same inputs, same numbers: two fresh plants agree bit for bit, and so does a plant reused
    after other trims (every trim starts from Plant.reset)."""
    target = level_turn(17.0, 15 * DEG)
    first = trim(open_plant("UltraStick25e", ROOT, "flat"), target)
    again = trim(open_plant("UltraStick25e", ROOT, "flat"), target)
    assert np.array_equal(first.x, again.x) and np.array_equal(first.u, again.u)
    reused = trim(plant, target)
    assert np.array_equal(reused.x, first.x) and np.array_equal(reused.u, first.u)
    assert reused == first


def test_rotating_earth_trims():
    """A trim on the rotating WGS84 Earth, checked in JSBSim rather than by the solver's residual:
    with the trimmed state and inputs applied to a plant of its own, JSBSim's own body accelerations
    vanish, its airspeed and flight-path angle are the target's, the airspeed and flight path worked
    out by hand from the trimmed state are too, and 10 s of free flight hold the speed and the height."""
    result = trim("UltraStick25e", straight_and_level(17.0), root=ROOT, planet="wgs84")
    assert result.planet == "wgs84" and result.max_residual < RESIDUAL_LIMIT
    plant = open_plant("UltraStick25e", ROOT, "wgs84")
    plant.apply(result.x, result.u)
    fdm = plant.fdm
    linear = [fdm[f"accelerations/{axis}dot-ft_sec2"] * 0.3048 for axis in "uvw"]      # m/s^2
    angular = [fdm[f"accelerations/{axis}dot-rad_sec2"] for axis in "pqr"]             # rad/s^2
    assert max(abs(a) for a in linear + angular) < RESIDUAL_LIMIT, (linear, angular)
    assert fdm["velocities/vt-fps"] * 0.3048 == pytest.approx(17.0, abs=KINEMATIC_LIMIT)
    assert fdm["flight-path/gamma-rad"] == pytest.approx(0.0, abs=KINEMATIC_LIMIT)
    s = result.state
    assert math.sqrt(s["u"] ** 2 + s["v"] ** 2 + s["w"] ** 2) == pytest.approx(17.0, abs=KINEMATIC_LIMIT)
    north, east, down = velocity_ned(s)
    assert math.atan2(-down, math.hypot(north, east)) == pytest.approx(0.0, abs=KINEMATIC_LIMIT)
    assert fdm["propulsion/engine/propeller-rpm"] * math.pi / 30 == pytest.approx(s["engine_speed"], rel=1e-9)
    V0, h0 = fdm["velocities/vt-fps"] * 0.3048, fdm["position/h-sl-ft"] * 0.3048
    for _ in range(round(10.0 / fdm.get_delta_t())):
        fdm.run()
    assert abs(fdm["velocities/vt-fps"] * 0.3048 - V0) < 0.01          # measured: 5e-5 m/s
    assert abs(fdm["position/h-sl-ft"] * 0.3048 - h0) < 0.1            # measured: 4e-4 m


def test_c172x_agrees_with_jsbsim_full_trim():
    """uavtools' trim of the stock c172x and JSBSim's do_trim (full mode) agree on alpha, elevator
    and throttle within what JSBSim's tolerances allow: |dz| <= |J^-1| tol, J the Jacobian of the
    steady-state equations at the uavtools trim."""
    target = {"V_s": 45.0, "gamma": 0.0, "h": 1000.0, "psi": 0.0}
    ours = trim("c172x", target, root="jsbsim")
    reference = jsbsim_trim(open_fdm("c172x", root="jsbsim"), target)
    assert ours.converged and reference.success
    ref = reference.values
    assert all(abs(ref[k]) <= tol for k, tol in JSBSIM_TRIM_TOLERANCE.items())

    plant = open_plant("c172x", "jsbsim", "flat")
    problem = resolve_target(target, plant.registry, psi=0.0, h=1000.0, engine=False)
    system = _System(plant, problem)
    z = np.array([{**ours.state, **ours.inputs}[n] for n in system.unknowns])
    steps = 1e-6 * np.maximum(1.0, np.abs(z))
    J = np.column_stack([(system.residual(z + dz) - system.residual(z - dz)) / (2 * dz[i])
                         for i, dz in enumerate(np.diag(steps))])
    tolerance = np.array([JSBSIM_TRIM_TOLERANCE.get(eq, 0.0) for eq in system.equations])
    bound = np.abs(np.linalg.inv(J)) @ tolerance
    allowed = dict(zip(system.unknowns, bound))
    assert abs(ours.state["alpha"] - ref["alpha"]) <= allowed["alpha"]
    assert abs(ours.inputs["throttle"] - ref["throttle"]) <= allowed["throttle"]
    assert abs(ours.inputs["elevator"] - ref["elevator_norm"]) <= allowed["elevator"]
    # and the surface itself, through the c172x's own FCS gearing (rad of surface per command)
    gearing = abs(ours.surfaces["elevator"] / ours.inputs["elevator"])
    assert ours.surfaces["elevator"] == pytest.approx(ref["elevator_position"],
                                                      abs=allowed["elevator"] * gearing)


def test_jsbsim_trim_fails_on_the_ultrastick():
    """The reason uavtools has its own trim (JSBSim notes, section 4)."""
    outcome = jsbsim_trim(open_fdm("UltraStick25e", root=ROOT), {"V_s": 17.0, "h": 100.0})
    assert not outcome.success


# --- exports -----------------------------------------------------------------------------------------

def test_json_mat_and_initial_condition(tmp_path, plant):
    result = trim(plant, sideslip(17.0, 4 * DEG))
    data = json.loads(result.to_json())
    assert set(data["state"]) >= {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "alpha",
                                  "beta", "V_s", "gamma", "h", "engine_speed"}
    assert set(data["inputs"]) == {"throttle", "elevator", "aileron", "l_aileron", "r_aileron",
                                   "rudder", "flap", "l_flap", "r_flap"}
    assert data["converged"] is True and data["iterations"] > 0 and data["wall_time_s"] > 0

    result.save_mat(tmp_path / "trim.mat")
    tc = loadmat(tmp_path / "trim.mat", squeeze_me=True, struct_as_record=False)["TrimCondition"]
    s = result.state
    assert np.allclose(tc.WindAxesIni, [s["V_s"], s["alpha"], s["beta"]], rtol=0, atol=0)
    assert np.allclose(tc.VelocitiesIni, [s["u"], s["v"], s["w"]], rtol=0, atol=0)
    assert tc.EngineSpeedIni == s["engine_speed"]
    assert np.allclose(tc.LLIni, np.degrees([s["latitude"], s["longitude"]]))
    a = result.inputs["aileron"]
    assert tc.Inputs.l_aileron == -a and tc.Inputs.r_aileron == a and tc.Inputs.aileron == 0.0

    path = tmp_path / "trim_ic.xml"
    result.write_initial_condition(path)
    session = open_fdm("UltraStick25e", root=ROOT)
    fdm = session.fdm
    assert fdm.load_ic(str(path), False)
    fdm.run_ic()
    assert fdm["velocities/u-fps"] * 0.3048 == pytest.approx(s["u"], abs=1e-9)
    assert fdm["velocities/v-fps"] * 0.3048 == pytest.approx(s["v"], abs=1e-9)
    assert fdm["attitude/phi-rad"] == pytest.approx(s["phi"], abs=1e-12)
    assert fdm["position/h-agl-ft"] * 0.3048 == pytest.approx(s["h"], abs=1e-6)


def test_the_initial_condition_file_is_schema_valid(tmp_path, plant, schema_dir):
    from uavtools.xmlio import SchemaSet
    path = tmp_path / "trim_ic.xml"
    trim(plant, sideslip(17.0, 4 * DEG)).write_initial_condition(path)
    assert SchemaSet(schema_dir).errors(path) == []


def test_cli_json_shape():
    out = subprocess.run([sys.executable, "-m", "uavtools", "trim", "UltraStick25e", "--V_s", "17",
                          "--gamma", "0", "--psi", "2.7053", "--h", "100", "--json"],
                         capture_output=True, text=True, check=True).stdout
    data = json.loads(out)
    assert data["aircraft"] == "UltraStick25e" and data["converged"] is True
    assert data["target"]["V_s"] == 17.0 and data["state"]["psi"] == 2.7053
    assert max(abs(v) for v in data["residuals"].values()) < RESIDUAL_LIMIT


# --- bad input ---------------------------------------------------------------------------------------

BAD_TARGETS = {
    "unknown field": ({"Vs": 17.0}, ["Vs"], "unknown trim target field"),
    "alpha+theta+gamma": ({"alpha": 0.05, "theta": 0.05, "gamma": 0.0}, ["alpha", "theta", "gamma"],
                          "over-determines"),
    "alpha+V_s+gamma (gamma by default)": ({"alpha": 0.05, "V_s": 17.0}, ["alpha", "V_s", "gamma"],
                                           "set it to None"),
    "combined and individual aileron": ({"V_s": 17.0, "aileron": 0.0, "l_aileron": 0.01},
                                        ["aileron", "l_aileron"], "combined aileron"),
    "NaN": ({"V_s": float("nan")}, ["V_s"], "finite"),
    "infinite": ({"V_s": 17.0, "gamma": float("inf")}, ["gamma"], "finite"),
    "zero airspeed": ({"V_s": 0.0}, ["V_s"], "> 0"),
    "negative airspeed": ({"V_s": -5.0}, ["V_s"], "> 0"),
    "bank beyond 90 deg": ({"V_s": 17.0, "phi": 95 * DEG}, ["phi"], "beyond 90 deg"),
    "not a number": ({"V_s": "fast"}, ["V_s"], "must be a number"),
    "over-determined": ({"V_s": 17.0, "throttle": 0.5, "gamma": 0.0}, ["V_s", "throttle"], "over-determined"),
    "under-determined": ({"V_s": 17.0, "gamma": None}, ["phi"], "under-determined"),
    "below ground": ({"V_s": 17.0, "h": -1.0}, ["h"], "in (0, 86000] m"),
}


@pytest.mark.parametrize("case", sorted(BAD_TARGETS))
def test_bad_target_is_rejected_before_solving(plant, case):
    target, fields, words = BAD_TARGETS[case]
    evaluations = plant.evaluations
    with pytest.raises(TrimTargetError) as error:
        trim(plant, target)
    assert set(fields) <= set(error.value.fields)
    assert words in str(error.value)
    assert plant.evaluations == evaluations


def test_individual_aileron_input_does_not_exist_on_c172x():
    with pytest.raises(TrimTargetError, match="not an input of c172x"):
        trim("c172x", {"V_s": 45.0, "l_aileron": 0.0}, root="jsbsim")


INFEASIBLE = {
    "below the speed the elevator can trim": ({"V_s": 6.0}, "elevator"),
    "above the available power": ({"V_s": 17.0, "gamma": 25 * DEG}, "throttle at 1"),
    "turn beyond the elevator's authority": ({"V_s": 17.0, "psidot": 120 * DEG}, "elevator"),
}


@pytest.mark.parametrize("case", sorted(INFEASIBLE))
def test_infeasible_target_raises_trim_error_with_the_active_bound(plant, case):
    target, words = INFEASIBLE[case]
    with pytest.raises(TrimError) as error:
        trim(plant, target)
    assert words in str(error.value)
    assert error.value.active_bounds
    assert not error.value.best.converged
    assert max(abs(v) for v in error.value.residuals.values()) > 1e-6


CLI_BAD = {
    "unknown option": (["--Vs", "17"], 2),
    "NaN": (["--V_s", "nan"], 2),
    "zero airspeed": (["--V_s", "0"], 2),
    "forbidden combination": (["--alpha", "0.05", "--theta", "0.05"], 2),
    "combined and individual aileron": (["--aileron", "0", "--r_aileron", "0.1"], 2),
    "bank beyond 90 deg": (["--phi", "100deg"], 2),
    "not a number": (["--V_s", "fast"], 2),
    "above available power": (["--V_s", "17", "--gamma", "25deg"], 3),
    "below trim speed": (["--V_s", "6"], 3),
    "unknown aircraft": (["NoSuchPlane"], 1),
}


@pytest.mark.parametrize("case", sorted(CLI_BAD))
def test_cli_bad_input_exits_non_zero_with_one_line(case):
    args, status = CLI_BAD[case]
    argv = [sys.executable, "-m", "uavtools", "trim"] + (args if args[0][0] != "-" else
                                                         ["UltraStick25e"] + args)
    run = subprocess.run(argv, capture_output=True, text=True)
    assert run.returncode == status
    lines = [line for line in run.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("uavtools")
    assert "Traceback" not in run.stderr


# --- the Newton-Broyden solver and continuation ------------------------------------------------------

def test_the_plain_float_solve_equals_lapack():
    """The solver's own Gaussian elimination (plain floats, the same bits on any processor)
    against LAPACK on random well-conditioned systems of the trim's size."""
    from uavtools.trimming.dense import solve
    rng = np.random.default_rng(3)
    for _ in range(20):
        A = rng.normal(size=(11, 11)) + 5 * np.eye(11)
        b = rng.normal(size=11)
        assert solve(A, b) == pytest.approx(np.linalg.solve(A, b), rel=1e-12, abs=1e-13)
    assert solve(np.zeros((3, 3)), np.ones(3)) is None
    B = rng.normal(size=(11, 4))
    assert solve(A, B) == pytest.approx(np.linalg.solve(A, B), rel=1e-12, abs=1e-13)


def test_the_inverse_broyden_update_meets_the_secant_condition():
    """H+ y = s (the inverse maps the residual change along the step back to the step), and H+ is
    the inverse of Broyden's update J + (y - J s) s^T / (s^T s) of J = H^-1."""
    from uavtools.trimming.dense import broyden_rows, inverse
    rng = np.random.default_rng(4)
    J = rng.normal(size=(5, 5)) + 3 * np.eye(5)
    s, y = rng.normal(size=5), rng.normal(size=5)
    H = inverse(J)
    assert H @ J == pytest.approx(np.eye(5), abs=1e-12)
    updated = np.array(broyden_rows(H.tolist(), s.tolist(), y.tolist()))
    assert updated @ y == pytest.approx(s, rel=1e-10, abs=1e-12)
    broyden = J + np.outer(y - J @ s, s) / (s @ s)
    assert updated == pytest.approx(np.linalg.inv(broyden), rel=1e-9, abs=1e-11)


def test_a_trim_from_its_neighbour_takes_fewer_evaluations_and_lands_on_the_cold_trim(plant):
    """Continuation: the trim at 17.2 m/s started from the 17.1 m/s one (its Jacobian borrowed)
    equals the cold trim at 17.2 m/s within the trim tolerance's reach, with fewer evaluations."""
    neighbour = ut.trim(plant, {"V_s": 17.1})
    assert neighbour.solver_jacobian is not None
    warm = ut.trim(plant, {"V_s": 17.2}, initial=neighbour)
    cold = ut.trim(plant, {"V_s": 17.2})
    assert warm.converged and cold.converged and warm.max_residual <= 1e-9
    assert warm.evaluations < cold.evaluations / 2, (warm.evaluations, cold.evaluations)
    for name in ("alpha", "theta", "engine_speed"):
        assert warm.state[name] == pytest.approx(cold.state[name], rel=1e-8, abs=1e-10), name
    for name, value in cold.inputs.items():
        assert warm.inputs[name] == pytest.approx(value, rel=1e-8, abs=1e-10), name


def test_a_neighbour_of_another_target_shape_lends_no_jacobian(plant):
    """A level trim's Jacobian has other unknowns and equations than a trim at a held throttle with
    gamma free: that one starts from differences, and lands where a cold start does."""
    level = ut.trim(plant, {"V_s": 17.0})
    held = {"V_s": 17.0, "throttle": 0.6, "gamma": None}
    climb_ = ut.trim(plant, held, initial=level)
    assert climb_.solver_jacobian[:2] != level.solver_jacobian[:2]
    cold = ut.trim(plant, held)
    assert climb_.state["gamma"] == pytest.approx(cold.state["gamma"], abs=1e-9)


def test_the_sweep_reports_points_per_second_and_continues_from_neighbours():
    """The sweep's wall time and evaluation count against a clock and the plant's counter read
    around the call, and its rows against each speed trimmed and linearized alone on a fresh
    plant: the same trim and modes, and continuation from the neighbours spends fewer trim
    evaluations than the cold starts do."""
    from uavtools.linearization import linearize
    from uavtools.simulation.workflows import airspeed_sweep
    speeds = [16.0, 16.5, 17.0, 17.5, 18.0]
    plant = open_plant("UltraStick25e", ROOT, "flat")
    evaluations_before = plant.evaluations
    started = time.perf_counter()
    sweep = airspeed_sweep(plant, speeds, progress=False)
    outside_s = time.perf_counter() - started
    assert all(r["ok"] for r in sweep.rows)
    # the sweep's clock runs inside the call: no longer than the call, and most of it
    assert 0.5 * outside_s <= sweep.wall_time_s <= outside_s
    assert 5 / outside_s <= sweep.points_per_second <= 5 / (0.5 * outside_s)
    assert sweep.to_dict()["points_per_second"] == sweep.points_per_second
    assert sweep.evaluations == plant.evaluations - evaluations_before
    cold_trim_evaluations = linearization_evaluations = 0
    for row, V in zip(sweep.rows, speeds):
        alone = open_plant("UltraStick25e", ROOT, "flat")
        cold = trim(alone, {"V_s": V})
        cold_trim_evaluations += alone.evaluations
        before = alone.evaluations
        modes = {m.name: m for m in linearize(cold).modes()
                 if m.model in ("longitudinal", "lateral") and m.name not in ("altitude", "heading")}
        linearization_evaluations += alone.evaluations - before
        assert row["V_s"] == V
        for name in ("alpha", "theta"):
            assert row[name] == pytest.approx(cold.state[name], abs=1e-10), (V, name)
        assert row["engine_speed"] == pytest.approx(cold.state["engine_speed"], rel=1e-9), V
        for name, value in cold.inputs.items():
            assert row[name] == pytest.approx(value, abs=1e-10), (V, name)
        assert set(row["modes"]) == set(modes) >= {"short period", "phugoid", "Dutch roll"}, V
        for name, mode in modes.items():
            assert row["modes"][name]["wn"] == pytest.approx(mode.wn, rel=1e-6), (V, name)
            assert row["modes"][name]["zeta"] == pytest.approx(mode.zeta, abs=1e-6), (V, name)
    # a linearization does not depend on where its trim started: what is left is the trims', and
    # the continued trims take fewer (measured: 76 against 150)
    sweep_trim_evaluations = sweep.evaluations - linearization_evaluations
    assert 0 < sweep_trim_evaluations < 0.75 * cold_trim_evaluations, (sweep_trim_evaluations,
                                                                       cold_trim_evaluations)


def test_a_trim_reports_the_last_evaluation_the_solver_made(plant):
    """The result is the evaluation the Newton iteration converged on when JSBSim still holds it
    (no second evaluation at the same point; one when the last step tried was rejected), and it
    equals a fresh evaluation there to a tenth of the trim tolerance (the propeller lands within
    a few units in the last place of its speed: 1e-11 rad/s^2 in its acceleration)."""
    extra = []
    for target in (level_turn(18.0, 20 * DEG), climb(15.0, 0.05), straight_and_level(20.0),
                   straight_and_level(17.0)):
        before = plant.evaluations
        result = trim(plant, target)
        extra.append(plant.evaluations - before - result.evaluations)
        xdot, _ = plant.evaluate(result.x, result.u)
        assert np.max(np.abs(xdot - np.array(list(result.derivatives.values())))) <= 1e-10
    assert set(extra) <= {0, 1} and 0 in extra, extra


def test_the_balanced_engine_speed_is_the_root_of_the_engine_acceleration(plant):
    """The start's engine speed (secant method, 1e-3 of the speed) against the root that brentq
    finds to 1e-9 rad/s on the same JSBSim engine-speed derivative."""
    from scipy.optimize import brentq
    problem = resolve_target({"V_s": 20.0, "gamma": 3 * DEG}, plant.registry, psi=0.0, h=100.0,
                             engine=True, aircraft=plant.aircraft)
    system = _System(plant, problem)
    z = system.initial_vector({}, {"V_s": 20.0})
    k = system.unknowns.index("engine_speed")

    def omega_dot(omega):
        zz = z.copy()
        zz[k] = omega
        return plant.evaluate(*system.state_and_inputs(zz))[0][12]
    exact = brentq(omega_dot, 0.5 * z[k], 2.0 * z[k], xtol=1e-9)
    assert abs(z[k] - exact) <= 1e-3 * exact
    assert omega_dot(0.5 * z[k]) > 0 > omega_dot(2.0 * z[k])


# --- terrain ---------------------------------------------------------------------------------------

def test_a_trim_over_terrain_flies_at_the_terrain_s_height_plus_h(capsys, tmp_path):
    """``--terrain-elevation 1500m``: h stays the height above ground and the air is the US76 air of
    1500 m + h (the static pressure from the standard atmosphere's formula), the gear touches at
    the terrain, and a height that would leave the atmosphere's top over it is refused."""
    from test_simulation import us76_pressure_pa

    from uavtools.fdm import properties as P
    plant = ut.open_plant("UltraStick25e", terrain_elevation_m=1500.0)
    result = ut.trim(plant, ut.straight_and_level(17.0, h=100.0))
    assert result.converged and result.state["h"] == pytest.approx(100.0, abs=1e-6)
    plant.apply(result.x, result.u)
    assert plant.fdm[P.STATIC_PRESSURE_PSF] * 4.4482216152605 / 0.3048 ** 2 == pytest.approx(
        us76_pressure_pa(1600.0), rel=2e-6)
    assert plant.fdm[P.H_SL_FT] * 0.3048 == pytest.approx(1600.0, abs=1e-6)
    assert plant.spec.terrain_elevation_m == 1500.0 and plant.spec.open().session.terrain_elevation_m == 1500.0
    with pytest.raises(ut.TrimTargetError, match="over terrain at 1500 m"):
        ut.trim(plant, ut.straight_and_level(17.0, h=85000.0))
    assert cli.main(["trim", "UltraStick25e", "--terrain-elevation", "1500m", "--h", "100", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["state"]["h"] == pytest.approx(100.0, abs=1e-6)
    # its JSBSim initial condition carries the terrain: the jsbsim program starts over the same ground
    path = tmp_path / "over_terrain.xml"
    result.write_initial_condition(path)
    fresh = open_fdm("UltraStick25e").fdm
    assert fresh.load_ic(str(path), False) and fresh.run_ic()
    assert fresh[P.H_SL_FT] * 0.3048 == pytest.approx(1600.0, abs=1e-6)
    assert fresh[P.H_AGL_FT] * 0.3048 == pytest.approx(100.0, abs=1e-6)


@pytest.mark.parametrize("argv, words", [
    (["trim", "Beaver", "--planet", "fdc", "--terrain-elevation", "100"], ["--terrain-elevation", "no ground"]),
    (["trim", "UltraStick25e", "--terrain-elevation", "12km"], ["--terrain-elevation", "9000"]),
    (["trim", "Beaver", "--planet", "fdc", "--h", "-5"], ["--h", "above sea level", "[0, "]),
])
def test_bad_terrain_and_heights_get_one_line(argv, words, capsys):
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    for word in words:
        assert word in err, (word, err)
