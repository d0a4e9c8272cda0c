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
    monkeypatch.setattr(engines, "_QUASI_STEADY_FAST_STEPS", 2)
    monkeypatch.setattr(engines, "_QUASI_STEADY_STEPS", 2)
    x = np.zeros(len(plant.state_names))
    x[6], x[11] = 60.0, -1000.0
    with pytest.raises(PlantError, match=r"engine [01] \(piston_engine\): no steady state within 4 "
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
