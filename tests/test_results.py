"""Results without hidden state: what a trim, a linearization or a run returns depends on its
arguments only, never on what ran on the plant before, and results compare by their values."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import uavtools as ut
from uavtools.environment import DiscreteGust, Environment, SteadyWind, Turbulence
from uavtools.fdm import open_plant
from uavtools.simulation import Doublet, simulate

DEG = math.pi / 180

#: (aircraft, root, three targets): a UMN, a FASER, the Beaver with FDC's inputs, the Aerosonde
#: with fuel and alphadot terms, a stock piston aircraft (quasi-steady engine)
AIRCRAFT = [
    ("UltraStick25e", None, [{"V_s": 15.0}, {"V_s": 17.0, "gamma": 0.05}, {"V_s": 19.0, "psidot": 0.2}]),
    ("FASER", None, [{"V_s": 20.0}, {"V_s": 22.0, "gamma": 0.03}, {"V_s": 18.0}]),
    ("Beaver", None, [{"V_s": 45.0}, {"V_s": 50.0}, {"V_s": 40.0, "gamma": 0.05}]),
    ("Aerosonde", None, [{"V_s": 23.0}, {"V_s": 25.0}, {"V_s": 20.0}]),
    ("c172x", "jsbsim", [{"V_s": 50.0}, {"V_s": 55.0}, {"V_s": 45.0}]),
]


def _used_plant(aircraft, root, targets):
    """A plant that has trimmed, linearized and flown (in wind and turbulence) other points."""
    plant = open_plant(aircraft, root)
    for target in targets:
        result = ut.trim(plant, target)
        ut.linearize(result)
        simulate(trim=result, duration=0.5, sensors=None,
                 env=Environment(wind=SteadyWind(4.0, 1.0), gust=DiscreteGust(0.2),
                                 turbulence=Turbulence() if root is None and result.state["h"] < 300.0 else None),
                 inputs=Doublet(result.input_names[1], 0.1, 0.2, 1 * DEG))
    return plant


@pytest.mark.parametrize("aircraft, root, targets", AIRCRAFT, ids=[a[0] for a in AIRCRAFT])
def test_trim_linearize_and_run_give_the_same_bits_on_fresh_and_used_plants(aircraft, root, targets):
    used = _used_plant(aircraft, root, targets[1:])
    target = targets[0]
    fresh_trim = ut.trim(open_plant(aircraft, root), target)
    used_trim = ut.trim(used, target)
    assert fresh_trim.converged
    assert np.array_equal(fresh_trim.x, used_trim.x) and np.array_equal(fresh_trim.u, used_trim.u)
    assert fresh_trim.evaluations == used_trim.evaluations
    assert fresh_trim == used_trim
    fresh_models, used_models = ut.linearize(fresh_trim), ut.linearize(used_trim)
    assert np.array_equal(fresh_models.full.A, used_models.full.A)
    assert np.array_equal(fresh_models.full.B, used_models.full.B)
    assert fresh_models == used_models
    doublet = Doublet(fresh_trim.input_names[1], 0.1, 0.2, 1 * DEG)
    fresh_log = simulate(trim=fresh_trim, duration=1.0, inputs=doublet)
    used_log = simulate(trim=used_trim, duration=1.0, inputs=doublet)
    assert np.array_equal(fresh_log["q"], used_log["q"]) and fresh_log == used_log


def test_the_order_of_trims_on_one_plant_does_not_matter():
    targets = AIRCRAFT[0][2]
    forward, backward = open_plant("UltraStick25e"), open_plant("UltraStick25e")
    ahead = [ut.trim(forward, t) for t in targets]
    behind = [ut.trim(backward, t) for t in reversed(targets)][::-1]
    assert ahead == behind


def test_a_run_leaves_no_fuel_burned_for_the_next_trim():
    """The Aerosonde burns fuel in free flight; the next trim starts from the fuel as set."""
    plant = open_plant("Aerosonde")
    before = ut.trim(plant, {"V_s": 23.0})
    simulate(trim=before, duration=2.0, sensors=None)
    burned = plant.fdm["propulsion/fuel/burned-kg"]
    assert burned > 0.0                          # the run did burn fuel
    assert ut.trim(plant, {"V_s": 23.0}) == before


# --- results compare by value -------------------------------------------------------------------

@pytest.fixture(scope="module")
def cruise():
    return ut.trim("UltraStick25e", ut.straight_and_level(17.0))


def test_two_trims_of_the_same_target_are_equal_whatever_their_wall_time(cruise):
    again = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    assert again.wall_time_s != cruise.wall_time_s or again.plant is not cruise.plant
    assert again == cruise and not (again != cruise)


def test_trims_that_differ_only_in_their_state_compare_unequal_without_raising(cruise):
    """The generated dataclass equality raised 'truth value of an array is ambiguous' here."""
    other = pickle.loads(pickle.dumps(cruise))
    assert other == cruise                       # the plant does not take part
    other.x = other.x.copy()
    other.x[6] = np.nextafter(other.x[6], np.inf)
    assert other != cruise
    assert cruise != "a trim" and cruise != None          # noqa: E711 - not a result: unequal


def test_trims_of_other_targets_differ(cruise):
    assert ut.trim("UltraStick25e", ut.straight_and_level(18.0)) != cruise


def test_results_are_not_hashable(cruise):
    """Equal by value but mutable: no hash, like a list."""
    with pytest.raises(TypeError):
        hash(cruise)


def test_linear_models_and_logs_compare_by_value(cruise):
    a, b = ut.linearize(cruise), ut.linearize(cruise)
    assert a.wall_time_s != b.wall_time_s or a is not b
    assert a == b and a == pickle.loads(pickle.dumps(a))
    assert a != ut.linearize(cruise, relative_step=2 * a.relative_step)
    log = simulate(trim=cruise, duration=0.5)
    same = simulate(trim=cruise, duration=0.5)
    assert log == same and log == pickle.loads(pickle.dumps(log))
    assert log != simulate(trim=cruise, duration=0.5, seed=log.metadata.get("seed", 0) + 1)
