"""Any JSBSim aircraft: the limits follow physics (the standard atmosphere's speed of sound, Mach 5),
supersonic trims agree with JSBSim's own trim and hold in free flight."""

from __future__ import annotations

import numpy as np
import pytest

import uavtools as ut
from uavtools.atmosphere import speed_of_sound_mps, temperature_K
from uavtools.fdm import open_plant
from uavtools.fdm.jsbsim_trim import jsbsim_trim
from uavtools.simulation import simulate
from uavtools.trimming import TrimTargetError

#: U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), table I: geometric height m -> (T K, a m/s)
US76_TABLE = {0.0: (288.150, 340.294), 5000.0: (255.676, 320.545), 10000.0: (223.252, 299.532),
              11000.0: (216.774, 295.154), 15000.0: (216.650, 295.069), 30000.0: (226.509, 301.709),
              50000.0: (270.650, 329.799)}

#: the free-flight hold of a trim: 10 s of free JSBSim flight from it (as JSBSim's own trims hold)
HOLD_AIRSPEED_MPS = 0.3
HOLD_PITCH_RAD = 0.005


def _holds(result):
    log = simulate(trim=result, duration=10.0, sensors=None, actuators=None)
    assert log.status == "completed", log.message
    return (float(np.max(np.abs(log["V_s"] - log["V_s"][0]))),
            float(np.max(np.abs(log["theta"] - log["theta"][0]))))


@pytest.mark.parametrize("height_m", sorted(US76_TABLE))
def test_the_atmosphere_is_the_published_us76(height_m):
    T, a = US76_TABLE[height_m]
    assert temperature_K(height_m) == pytest.approx(T, abs=6e-4)
    assert speed_of_sound_mps(height_m) == pytest.approx(a, abs=6e-4)


def test_a_supersonic_trim_agrees_with_jsbsim_and_holds():
    """The F-16 at 400 m/s at 10 km, Mach 1.34 (the old 340 m/s cap refused it)."""
    plant = open_plant("f16", "jsbsim", "wgs84")
    target = {"V_s": 400.0, "h": 10000.0}
    ours = ut.trim(plant, target)
    theirs = jsbsim_trim(plant.session, target)
    assert ours.converged and theirs.success
    assert ours.state["V_s"] / speed_of_sound_mps(10000.0) == pytest.approx(1.335, abs=1e-3)
    assert ours.state["alpha"] == pytest.approx(theirs.values["alpha"], abs=1e-5)
    airspeed_change, pitch_change = _holds(ours)
    assert airspeed_change < HOLD_AIRSPEED_MPS and pitch_change < HOLD_PITCH_RAD


def test_the_airspeed_limit_is_mach_5_at_the_target_height():
    plant = open_plant("f16", "jsbsim", "wgs84")
    limit = 5.0 * speed_of_sound_mps(11000.0)
    with pytest.raises(TrimTargetError, match=r"^V_s: 1600 m/s is Mach 5\.42 at 11000 m; uavtools trims "
                                              r"up to Mach 5, 1475\.8 m/s there$") as error:
        ut.trim(plant, {"V_s": 1600.0, "h": 11000.0})
    assert error.value.field == "V_s" and limit == pytest.approx(1475.77, abs=0.01)


# --- properties FlightGear sets -------------------------------------------------------------------

def test_a_property_only_flightgear_sets_is_named_in_one_line_with_the_way_to_define_it():
    """The L17 reads fcs/flaps-pos-deg, which FlightGear's L17 sets; JSBSim raised
    'LogExceptionError ... does not exist' through every trim."""

    from uavtools.fdm.errors import MissingPropertyError
    plant = open_plant("L17", "jsbsim")
    with pytest.raises(MissingPropertyError) as error:
        ut.trim(plant, {"V_s": 40.0})
    assert error.value.property == "fcs/flaps-pos-deg" and error.value.properties == ("fcs/flaps-pos-deg",)
    assert "--define fcs/flaps-pos-deg=VALUE" in str(error.value)


#: what the stock dr1 (and fokker100) read of FlightGear's, in the order JSBSim meets them
DR1_FLIGHTGEAR_PROPERTIES = ("/sim/model/pushback/position-norm", "/gear/gear/wow", "/sim/model/pushback/ki",
                             "/sim/model/pushback/kp", "/sim/model/pushback/kd")


def test_every_missing_property_is_named_at_once_and_defining_them_all_lets_it_trim():
    """JSBSim stops at the first missing property; uavtools tries again with each found one
    defined, so the user learns all five of the dr1's in one run, not one a run."""
    import subprocess
    import sys
    run = subprocess.run([sys.executable, "-m", "uavtools", "trim", "dr1", "--root", "jsbsim"],
                         capture_output=True, text=True)
    assert run.returncode == 1 and run.stdout == ""
    assert run.stderr.strip().splitlines() == [run.stderr.strip()]
    assert "reads 5 properties that neither it nor JSBSim defines" in run.stderr
    assert " ".join(f"--define {p}=VALUE" for p in DR1_FLIGHTGEAR_PROPERTIES) in run.stderr
    defines = [arg for p in DR1_FLIGHTGEAR_PROPERTIES for arg in ("--define", f"{p}=0")]
    trimmed = subprocess.run([sys.executable, "-m", "uavtools", "trim", "dr1", "--root", "jsbsim", "--V_s", "40",
                              *defines, "--json"], capture_output=True, text=True)
    assert trimmed.returncode == 0, trimmed.stderr


def test_a_defined_property_lets_the_aircraft_trim_and_travels_with_its_plant():
    import pickle
    plant = open_plant("L17", "jsbsim", define={"fcs/flaps-pos-deg": 0.0})
    result = ut.trim(plant, {"V_s": 40.0})
    assert result.converged and plant.spec.define == (("fcs/flaps-pos-deg", 0.0),)
    again = ut.trim(pickle.loads(pickle.dumps(plant.spec)).open(), {"V_s": 40.0})
    assert again == result
    # the same trim through the command line
    import json
    import subprocess
    import sys
    run = subprocess.run([sys.executable, "-m", "uavtools", "trim", "L17", "--root", "jsbsim", "--V_s", "40",
                          "--define", "fcs/flaps-pos-deg=0", "--json"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["state"]["alpha"] == result.state["alpha"]


@pytest.mark.parametrize("define, message", [
    ({"fcs/aileron-cmd-norm": 0.0}, "is a property L17 defines itself"),
    ({"fcs/flaps pos": 0.0}, "is not a property name"),
    ({"fcs/flaps-pos-deg": float("nan")}, "define fcs/flaps-pos-deg: must be any finite number"),
    ([("fcs/flaps-pos-deg", 0.0)], "must be a mapping"),
])
def test_a_bad_definition_is_refused_naming_it(define, message):
    from uavtools.errors import InputError
    with pytest.raises(InputError, match=message) as error:
        open_plant("L17", "jsbsim", define=define)
    assert error.value.field.startswith("define")


# --- failing fast and saying why -------------------------------------------------------------------

@pytest.mark.parametrize("aircraft, target", [("pc7", {"V_s": 110.0}), ("wrightFlyer1903", {"V_s": 15.0}),
                                               ("pogo-jsbsim", {"V_s": 20.0})])
def test_a_target_that_cannot_be_trimmed_ends_within_2_s(aircraft, target):
    """They took 123 s, 244 s and minutes before (JSBSim's own trim gives up in 5-540 ms); now the
    trim, its diagnosis included, gives up at its time limit and says so."""
    import time

    from uavtools.trimming import TrimError
    from uavtools.trimming.solver import DEFAULT_TIME_LIMIT_S
    plant = open_plant(aircraft, "jsbsim", "wgs84")
    started = time.process_time()          # the limit is CPU time: another program's load aside
    with pytest.raises(TrimError) as error:
        ut.trim(plant, target)
    assert time.process_time() - started < 2.0
    assert DEFAULT_TIME_LIMIT_S < 2.0 and "\n" not in str(error.value)
    assert str(error.value).startswith(f"no trim of {aircraft} for ")
    if error.value.out_of_time is not None:
        assert "within the time limit" in str(error.value) and "--time-limit" in str(error.value)


def test_a_glider_at_the_default_target_is_told_to_free_gamma():
    with pytest.raises(TrimTargetError, match=r"no thrust input \(it glides\): free the flight-path "
                                              r"angle, gamma=None \(--gamma none\)"):
        ut.trim(open_plant("SGS", "jsbsim"), {"V_s": 25.0})
    glide = ut.trim(open_plant("SGS", "jsbsim"), {"V_s": 25.0, "gamma": None})
    assert glide.converged and glide.state["gamma"] < 0.0


def test_the_time_limit_is_checked_and_can_be_lifted():
    from uavtools.errors import InputError
    with pytest.raises(InputError, match="time_limit_s"):
        ut.trim("UltraStick25e", {}, time_limit_s=0.0)
    assert ut.trim("UltraStick25e", {}, time_limit_s=None) == ut.trim("UltraStick25e", {})


def test_an_electric_engine_without_a_propeller_is_unsupported_in_one_line():
    """The Pterosaur's electric engine drives a direct thruster: it was 'could not measure the
    propeller inertia'."""
    from uavtools.fdm import PlantError
    with pytest.raises(PlantError, match=r"^unsupported: Pterosaur's electric engine drives a thruster "
                                         r"that is not a propeller"):
        open_plant("Pterosaur", "jsbsim", define={"/controls/flight/wing-fold": 0.0})
