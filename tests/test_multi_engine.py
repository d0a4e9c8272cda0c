"""Aircraft with several engines, of any JSBSim kind, found wherever JSBSim finds them (issue 28):
the engines are asked of JSBSim, the ganged throttle drives every one, and the plant marches them
together to their equilibrium. Every trim called converged here is checked against JSBSim itself:
its own trim's alpha where that trim succeeds, and 10 s of free JSBSim flight from the trim."""

from __future__ import annotations

import time

import numpy as np
import pytest

import uavtools as ut
from uavtools.fdm import engines
from uavtools.fdm.engines import NoEngine, PlacedPropeller, QuasiSteadyEngine, jsbsim_engine_kinds
from uavtools.fdm.errors import PlantError
from uavtools.fdm.jsbsim_trim import jsbsim_trim
from uavtools.trimming.result import TrimError

#: JSBSim's gear command: the twins fly their cruise with the gear up (the stock c310 and 737 load
#: with it down, where JSBSim's own trim fails at these points)
GEAR_UP = {"gear/gear-cmd-norm": 0.0}


def _plant(aircraft: str, properties=None):
    plant = ut.open_plant(aircraft, "jsbsim")
    for name, value in (properties or {}).items():
        plant.fdm[name] = value
    return plant


def _jsbsim_reference(aircraft: str, target, properties=None):
    """JSBSim's own trim on a plant's session configured the same way."""
    return jsbsim_trim(_plant(aircraft, properties).session, target)


def _assert_holds_in_free_flight(result, plant):
    """10 s of free JSBSim flight from the trim, open loop: the airspeed within 0.3 m/s and the
    pitch within 0.005 rad all along (the hold of JSBSim's own successful trims)."""
    log = ut.simulate(trim=result, plant=plant, duration=10.0, sensors=None, actuators=None)
    assert log.status != "diverged"
    dV = np.max(np.abs(log["V_s"] - log["V_s"][0]))
    dtheta = np.max(np.abs(log["theta"] - log["theta"][0]))
    assert dV < 0.3 and dtheta < 0.005, (dV, dtheta)
    return dV, dtheta


# --- the engines, asked of JSBSim ----------------------------------------------------------------

@pytest.mark.parametrize("aircraft, kinds, treatment", [
    ("F450", ["brushless_dc_motor"] * 4, QuasiSteadyEngine),      # in Propulsion.xml
    ("c310", ["piston_engine"] * 2, QuasiSteadyEngine),
    ("737", ["turbine_engine"] * 2, QuasiSteadyEngine),
    ("pc7", ["turboprop_engine"], QuasiSteadyEngine),
    ("c172x", ["piston_engine"], QuasiSteadyEngine),
    ("Pterosaur", ["electric_engine"], None),                        # no propeller: not a plant
    ("SGS", [], NoEngine),
])
def test_engines_are_the_ones_jsbsim_loaded(aircraft, kinds, treatment):
    if treatment is None:
        from uavtools.fdm.session import open_fdm
        session = open_fdm(aircraft, root="jsbsim")
        assert jsbsim_engine_kinds(session) == kinds
        return
    plant = ut.open_plant(aircraft, "jsbsim")
    assert jsbsim_engine_kinds(plant.session) == kinds
    assert len(kinds) == plant.fdm.get_propulsion().get_num_engines()
    assert type(plant.engine) is treatment
    if treatment is QuasiSteadyEngine:
        assert plant.engine.kinds == tuple(kinds)
    assert "engine_speed" not in plant.state_names


def test_rocket_engines_are_recognised():
    from uavtools.fdm.session import open_fdm
    assert jsbsim_engine_kinds(open_fdm("X15", root="jsbsim")) == ["rocket_engine"]


def test_one_electric_engine_keeps_its_placed_propeller():
    plant = ut.open_plant("UltraStick25e")
    assert type(plant.engine) is PlacedPropeller and plant.state_names[-1] == "engine_speed"


@pytest.mark.parametrize("aircraft", ["F450", "c310", "737"])
def test_the_ganged_throttle_drives_every_engine(aircraft):
    """Every engine's throttle command and position follow the one throttle input, and every
    engine (the same engine on each side) settles at the same speed."""
    plant = _plant(aircraft, GEAR_UP)
    n = plant.fdm.get_propulsion().get_num_engines()
    x = np.zeros(len(plant.state_names))
    x[6], x[11] = 60.0, -1000.0
    for throttle in (0.3, 0.8):
        plant.evaluate(x, plant.input_vector({"throttle": throttle}))
        for i in range(n):
            suffix = f"[{i}]" if i else ""
            assert plant.fdm[f"fcs/throttle-cmd-norm{suffix}"] == throttle
            assert plant.fdm[f"fcs/throttle-pos-norm{suffix}"] == pytest.approx(throttle, abs=1e-12)
        speed = "propeller-rpm" if aircraft != "737" else "n2"
        speeds = [plant.fdm[engines.engine_property(i, speed)] for i in range(n)]
        assert min(speeds) > 0.0 and max(speeds) == pytest.approx(min(speeds), rel=1e-9)


def test_an_engine_that_does_not_settle_is_named(monkeypatch):
    plant = _plant("c310", GEAR_UP)
    monkeypatch.setattr(engines, "_QUASI_STEADY_TOLERANCE", -1.0)     # nothing is ever calm
    monkeypatch.setattr(engines, "_MARCH_TOLERANCE", -1.0)
    monkeypatch.setattr(engines, "_QUASI_STEADY_FAST_STEPS", 2)
    monkeypatch.setattr(engines, "_QUASI_STEADY_STEPS", 2)
    x = np.zeros(len(plant.state_names))
    x[6], x[11] = 60.0, -1000.0
    with pytest.raises(PlantError, match=r"engine [01] \(piston_engine\): no steady state within \d+ "
                                         r"frozen-airframe steps .*trim at another"):
        plant.evaluate(x, plant.input_vector({"throttle": 0.5}))


# --- trims of the multi-engine stock aircraft, checked against JSBSim -----------------------------

def test_c310_twin_piston_trims_as_jsbsim_and_holds():
    """Twin piston, gear up, 70 m/s at 1500 m. Alpha agrees with JSBSim's own trim (measured
    5.3e-7 rad). The throttle does not (JSBSim's 0.586 against 0.758): JSBSim's trim does not
    leave the pistons at their equilibrium (free flight from it loses 3.2 m/s in 10 s, measured),
    while from uavtools' trim the airspeed moves 5e-3 m/s."""
    target = {"V_s": 70.0, "h": 1500.0}
    reference = _jsbsim_reference("c310", target, GEAR_UP)
    assert reference.success
    plant = _plant("c310", GEAR_UP)
    result = ut.trim(plant, target)
    assert result.converged
    assert abs(result.state["alpha"] - reference.values["alpha"]) < 1e-5
    _assert_holds_in_free_flight(result, plant)


def test_737_twin_turbofan_trims_as_jsbsim_and_holds():
    """Twin turbofan, gear up, 200 m/s at 10 km (Mach 0.67): alpha to JSBSim's within 1e-5 rad
    (measured 7.2e-7), throttle within 1e-3 (measured 1.9e-5)."""
    target = {"V_s": 200.0, "h": 10000.0}
    reference = _jsbsim_reference("737", target, GEAR_UP)
    assert reference.success
    plant = _plant("737", GEAR_UP)
    result = ut.trim(plant, target)
    assert result.converged
    assert abs(result.state["alpha"] - reference.values["alpha"]) < 1e-5
    assert abs(result.inputs["throttle"] - reference.values["throttle"]) < 1e-3
    _assert_holds_in_free_flight(result, plant)


def test_f450_quadrotor_trims_in_slow_forward_flight_and_holds():
    """The F450's four brushless motors (found through its Propulsion.xml) carry it at 5 m/s,
    nose 1 deg down, where JSBSim's own trim fails; free flight from the trim holds."""
    target = {"V_s": 5.0, "h": 100.0}
    assert not _jsbsim_reference("F450", target).success
    plant = _plant("F450")
    result = ut.trim(plant, target)
    assert result.converged
    assert -0.05 < result.state["theta"] < 0.0 and 0.3 < result.inputs["throttle"] < 0.5
    _assert_holds_in_free_flight(result, plant)


def test_f450_cannot_trim_on_too_little_throttle():
    """Throttle fixed at 0.2: the four motors cannot carry the F450 (hover needs about 0.41), and
    the trim says so, quickly."""
    plant = _plant("F450")
    started = time.perf_counter()
    with pytest.raises(TrimError, match="no trim of F450 for 5 m/s"):
        ut.trim(plant, {"V_s": 5.0, "h": 100.0, "throttle": 0.2})
    assert time.perf_counter() - started < 10.0


# --- engines evaluated as they fly -----------------------------------------------------------------

@pytest.mark.parametrize("aircraft, target", [("pc7", {"V_s": 80.0, "h": 2000.0}),
                                              ("DHC6", {"V_s": 75.0, "h": 3000.0})])
def test_a_turboprop_trim_balances_the_propeller_torque_and_holds(aircraft, target):
    """JSBSim runs FGTurboProp in its trim phase when the step is 0 (run_ic), where the propeller
    gets no power and so no reaction torque; the evaluation runs it as it flies. The roll moment
    of the torque is then in the balance: the aileron trims it (measured: pc7 0.0506, against
    0.00137 when the torque was missing and the pc7 rolled to -0.7 rad in 10 s), and free flight
    from the trim holds."""
    plant = ut.open_plant(aircraft, "jsbsim", "wgs84")     # the stock benchmark's planet
    result = ut.trim(plant, target)
    assert result.converged
    engine_power_hp = plant.fdm[engines.engine_property(0, "power-hp")]
    assert engine_power_hp > 100.0             # the run phase's power, not the trim phase's 0
    assert abs(result.inputs["aileron"]) > 0.01
    _assert_holds_in_free_flight(result, plant)


def test_a_jet_in_afterburner_is_evaluated_with_its_flight_thrust():
    """The T38's throttle channel has a gain of 2, so its cruise at 220 m/s and 8 km is in
    afterburner, where FGTurbine's trim phase takes 3 % bleed off that its run phase does not
    (24.6 lbf an engine); the evaluation's thrust is the one JSBSim flies with: one real step from
    the trim leaves every engine's thrust where the evaluation had it, and free flight holds
    (JSBSim's own trim, which evaluates in the trim phase, loses 0.43 m/s in 10 s)."""
    plant = _plant("T38")
    result = ut.trim(plant, {"V_s": 220.0, "h": 8000.0})
    assert result.converged
    plant.evaluate(result.x, result.u)
    evaluated = [plant.fdm[engines.engine_property(i, "thrust-lbs")] for i in range(2)]
    assert plant.fdm["fcs/throttle-pos-norm"] > 1.0          # afterburner
    _assert_holds_in_free_flight(result, plant)
    plant.evaluate(result.x, result.u)
    with plant.free_flight():
        plant.fdm.run()
        flown = [plant.fdm[engines.engine_property(i, "thrust-lbs")] for i in range(2)]
    assert flown == pytest.approx(evaluated, rel=1e-6)


def test_an_evaluation_does_not_depend_on_the_one_before():
    """The c172x's aerodynamics read JSBSim's alphadot, which JSBSim takes from the accelerations of
    its previous pass: the plant passes until they repeat, so the same state and inputs give the
    same derivatives after any other evaluation (they were 2.2e-5 m/s^2 apart)."""
    plant = _plant("c172x")
    assert plant.rates_from_last_run
    x = np.zeros(len(plant.state_names))
    x[1], x[6], x[8], x[11] = 0.05, 50.0, 2.5, -1000.0
    u = plant.input_vector({"throttle": 0.5})
    other_x = x.copy()
    other_x[8], other_x[4] = -3.0, 0.2
    plant.reset()
    first, _ = plant.evaluate(x, u)
    plant.evaluate(other_x, plant.input_vector({"throttle": 0.9}))
    again, _ = plant.evaluate(x, u)
    assert np.max(np.abs(again - first)) <= 1e-12 * np.max(np.abs(first))


def test_no_fuel_burns_while_the_engines_settle_for_flight():
    """Settling the engines in their run phase before free flight marches them, airframe frozen,
    for minutes of engine time; JSBSim's fuel is frozen meanwhile (it burned 13.9 lb of the pc7's
    fuel, and the trimmed state was no longer the one flown)."""
    plant = ut.open_plant("pc7", "jsbsim", "wgs84")
    result = ut.trim(plant, {"V_s": 80.0, "h": 2000.0})
    plant.evaluate(result.x, result.u)
    fuel_before_lbs = plant.fdm["propulsion/total-fuel-lbs"]
    with plant.free_flight():
        assert plant.fdm["propulsion/total-fuel-lbs"] == fuel_before_lbs
        assert plant.fdm["propulsion/fuel_freeze"] == 0.0      # and it burns in flight


# --- per-engine throttles: engine-out trims ----------------------------------------------------------

def test_a_multi_engine_aircraft_has_a_ganged_and_a_per_engine_throttle():
    """Engine i's command is the ganged throttle plus its own throttle[i] (held at 0 by default,
    so a default trim is the ganged one of before); the UMN TrimCondition spreads the ganged
    throttle onto the engines, under MATLAB field names."""
    plant = _plant("c310", GEAR_UP)
    assert plant.input_names[:3] == ("throttle", "throttle[0]", "throttle[1]")
    x = np.zeros(len(plant.state_names))
    x[6], x[11] = 60.0, -1000.0
    plant.evaluate(x, plant.input_vector({"throttle": 0.25, "throttle[1]": 0.5}))
    assert plant.fdm["fcs/throttle-cmd-norm"] == 0.25 and plant.fdm["fcs/throttle-cmd-norm[1]"] == 0.75
    result = ut.trim(plant, {"V_s": 70.0, "h": 1500.0})
    assert result.inputs["throttle[0]"] == result.inputs["throttle[1]"] == 0.0
    inputs = result.to_trim_condition()["Inputs"]
    assert inputs["throttle"] == 0.0
    assert inputs["throttle_0"] == inputs["throttle_1"] == result.inputs["throttle"]


def test_c310_engine_out_trim_balances_the_live_engine_with_the_rudder_and_holds():
    """Engine 1 (right) at idle, engine 0 at full throttle, the flight path free (a drift-down at
    60 m/s, 1500 m). The UMN rule holds the ganged throttle at 0. The yaw moment of the two
    thrusts about the CG is the engines' lateral arm (70 in, the c310's thruster locations) times
    their thrust difference, and the aerodynamics (rudder, bank) cancel it; free flight holds."""
    plant = _plant("c310", GEAR_UP)
    result = ut.trim(plant, {"V_s": 60.0, "h": 1500.0, "throttle[0]": 1.0, "throttle[1]": 0.0,
                             "gamma": None})
    assert result.converged
    assert result.inputs["throttle"] == 0.0
    assert result.state["gamma"] < 0.0                     # one engine cannot hold the height
    plant.evaluate(result.x, result.u)
    f = plant.fdm
    assert f["fcs/throttle-cmd-norm"] == 1.0 and f["fcs/throttle-cmd-norm[1]"] == 0.0
    left_lbf, right_lbf = f["propulsion/engine/thrust-lbs"], f["propulsion/engine[1]/thrust-lbs"]
    arm_ft = 70.0 / 12.0
    assert f["moments/n-prop-lbsft"] == pytest.approx(arm_ft * (left_lbf - right_lbf), rel=1e-3)
    assert f["moments/n-aero-lbsft"] == pytest.approx(-f["moments/n-prop-lbsft"], rel=1e-9)
    assert abs(result.inputs["rudder"]) > 0.1 and result.state["phi"] != 0.0
    _assert_holds_in_free_flight(result, plant)
    models = ut.linearize(result)
    assert {"throttle", "throttle[0]", "throttle[1]"} <= set(models.full.input_labels)


@pytest.mark.parametrize("option, message", [
    ("5=0", "--engine-throttle: no engine 5: I is an engine of c310: 0..1"),
    ("one=0", "--engine-throttle: must be I=X"),
    ("1=2", "throttle[1]: input throttle[1] held at 2"),
])
def test_the_cli_engine_throttle_is_checked_in_one_line(option, message):
    import subprocess
    import sys
    run = subprocess.run([sys.executable, "-m", "uavtools", "trim", "c310", "--root", "jsbsim",
                          "--V_s", "60", "--engine-throttle", option], capture_output=True, text=True)
    assert run.returncode != 0
    assert run.stderr.strip().splitlines() == [f"uavtools: error: {run.stderr.split('error: ', 1)[1].strip()}"]
    assert message in run.stderr and "Traceback" not in run.stderr
