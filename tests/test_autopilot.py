"""The autopilot: its design on the linear models, its modes against their linear closed loops, the
mode logic, and ILS approaches in still air and in moderate turbulence."""

import json
import math
import subprocess
import sys

import control
import numpy as np
import pytest

from uavtools.control import autopilot_design as design
from uavtools.control.approach import FT, fly_approach
from uavtools.control.autopilot import Autopilot, AutopilotModes
from uavtools.control.sil import controller_from, run_sil
from uavtools.environment import Environment, Turbulence
from uavtools.errors import InputError
from uavtools.navigation import Runway, Vor, offset_position
from uavtools.sensors import SensorSuite

AIRCRAFT = ("Beaver", "UltraStick25e")


@pytest.fixture(scope="module", params=AIRCRAFT)
def designed(request):
    return design.design_autopilot(request.param)


def test_the_design_reproduces_the_stored_gains(designed):
    stored = design.stored_gains(designed.spec.aircraft)
    assert set(stored) == set(designed.loops)
    for loop, gains in designed.gains().items():
        for key, value in gains.items():
            assert stored[loop][key] == pytest.approx(value, rel=1e-9, abs=1e-15), (loop, key)


def test_every_loop_crosses_over_where_specified_with_a_phase_margin(designed):
    """|C G| = 1 at the specified crossover (checked on the open loop rebuilt here), and each loop
    keeps at least 40 deg of phase there."""
    gains = designed.gains()
    for name, loop in designed.loops.items():
        inside = design.INSIDE[name]
        open_system = design.closed_loop(designed.plant_model, gains, (*inside, name), open_loop=name)
        G = open_system[[open_system.output_labels.index(design.LOOP_BY_NAME[name].measures)],
                        [open_system.input_labels.index(f"{name}_u")]]
        w = loop.crossover_rad_s
        shape = design._shape(design.LOOP_BY_NAME[name], loop.w_i, loop.a)
        L = complex(np.squeeze(loop.k * shape(1j * w) * G(1j * w)))
        assert abs(L) == pytest.approx(1.0, rel=1e-9), name
        assert loop.phase_margin_deg >= 40.0, name
        assert math.remainder(math.degrees(np.angle(L)) + 180.0, 360.0) == pytest.approx(loop.phase_margin_deg,
                                                                                         abs=1e-6)


def test_every_mode_closed_loop_is_stable_and_the_outer_loops_are_slower(designed):
    gains = designed.gains()
    for mode, loops in design.MODE_LOOPS.items():
        A = np.asarray(design.closed_loop(designed.plant_model, gains, loops).A)
        assert np.max(np.linalg.eigvals(A).real) < design.NEUTRAL_RAD_S, mode
    w = designed.spec.crossover_rad_s
    # the rate dampers and their attitude loops are one PD pair; the loops around them separate
    for inner, outer in (("pitch", "vertical_speed"), ("vertical_speed", "altitude"),
                         ("vertical_speed", "glide_slope"), ("roll", "heading"), ("heading", "track")):
        assert w[outer] * 3.0 <= w[inner] + 1e-12, (inner, outer)


#: mode -> (lateral, vertical, airspeed hold, reference, design loop reference input, output)
STEPS = {
    "pitch": ("roll", "pitch", False, "theta_cmd", "pitch_ref_cmd", "theta"),
    "roll": ("roll", "pitch", False, "phi_cmd", "roll_ref_cmd", "phi"),
    "altitude": ("heading", "altitude", True, "h_cmd", "altitude_ref_cmd", "h"),
    "heading": ("heading", "altitude", True, "psi_cmd", "heading_ref_cmd", "psi"),
    "airspeed": ("heading", "altitude", True, "ias_cmd", "airspeed_ref_cmd", "V_s"),
}


def _step_size(mode, spec, gains):
    """Steps inside the linear range: no limit reached (the first command at most half its limit)."""
    limits = spec.limits
    if mode == "pitch":
        return math.radians(2.0)
    if mode == "roll":
        return min(math.radians(4.0), 0.5 * limits["surface_rad"] / abs(gains["roll"]["k"]))
    if mode == "altitude":
        # the filtered vertical-speed command's first rate, k_h a dh, at half its limit
        return 0.5 * limits["vertical_acceleration_mps2"] / (gains["altitude"]["k"] * gains["altitude"]["a"])
    if mode == "heading":
        return math.radians(2.0)
    return 1.0


@pytest.mark.parametrize("mode", list(STEPS))
def test_each_mode_step_response_matches_its_linear_closed_loop(designed, mode):
    """The nonlinear run (JSBSim, the autopilot at 50 Hz, two samples of sensor delay, true sensor
    values) against the linear closed loop of the design's loops around the aircraft's linear
    model sampled the same way: within 10 % of the step everywhere over 60 s."""
    spec = designed.spec
    gains = designed.gains()
    lateral, vertical, hold, reference, command, output = STEPS[mode]
    step = _step_size(mode, spec, gains)
    plant = designed.plant
    sensors = SensorSuite.from_description(plant.interface, noise_on=False)
    result = run_sil(plant, Autopilot(AutopilotModes(lateral, vertical, hold), gains=gains),
                     target={"V_s": spec.airspeed_mps, "h": spec.height_m}, references={reference: step},
                     duration=60.0, sensors=sensors)
    assert result.log.status == "completed"
    y = np.asarray(result.log[output], dtype=float)
    if output == "psi":
        y = np.unwrap(y)
    y = y - result.trim.state[output]
    loops = tuple(dict.fromkeys(design.MODE_LOOPS[vertical] + design.MODE_LOOPS[lateral]
                                + (("airspeed",) if hold else ())))
    closed = design.closed_loop(designed.sampled(0.02, 2), gains, loops)
    n = len(y)
    response = control.forced_response(
        closed[[closed.output_labels.index(f"{output}_now")], [closed.input_labels.index(command)]],
        T=np.arange(n) * 0.02, U=np.full(n, step))
    predicted = np.asarray(np.squeeze(response.outputs), dtype=float)
    assert np.max(np.abs(predicted)) > 0.5 * abs(step)          # the prediction does respond
    assert np.max(np.abs(y - predicted)) <= 0.10 * abs(step)


def test_heading_and_altitude_select_turn_and_climb_within_the_limits():
    spec = design.design_spec("Beaver")
    result = run_sil("Beaver", Autopilot(AutopilotModes("heading", "altitude", True, heading_rad=math.radians(90.0),
                                                        altitude_m=550.0)),
                     target={"V_s": 45.0, "h": 450.0}, references={}, duration=150.0)
    log = result.log
    assert abs(math.remainder(log["psi"][-1] - math.radians(90.0), 2 * math.pi)) < math.radians(1.0)
    assert abs(log["h"][-1] - 550.0) < 2.0
    # the bank command is limited; the roll loop overshoots a command by 9 % (its linear step)
    assert np.max(np.abs(log["phi"])) <= spec.limits["bank_rad"] * 1.15
    assert np.max(-np.asarray(log["vd"])) <= spec.limits["vertical_speed_mps"] * 1.1
    assert abs(log["V_s"][-1] - 45.0) < 0.5
    # the select is a filtered, rate-limited climb command: the elevator never reaches its stop
    elevator = np.asarray(log["elevator_pos"]) - result.trim.surfaces["elevator"]
    assert np.max(np.abs(elevator)) < 0.5 * spec.limits["surface_rad"]


def test_the_autopilot_is_a_controller_name():
    assert isinstance(controller_from("autopilot"), Autopilot)


def test_a_vor_radial_is_captured_and_tracked():
    """Heading north 2 km left of the 000 course to a VOR 20 km ahead: the autopilot turns onto the
    course line and holds it."""
    from uavtools.control.approach import default_runway
    runway = default_runway("Beaver")                     # a fixed point north of the start
    start = offset_position(runway.threshold, -10000.0, 0.0, 0.0)
    vor_position = offset_position(start, 20000.0, 2000.0, 0.0)
    vor = Vor(vor_position[0], vor_position[1], 0.0)
    ap = Autopilot(AutopilotModes("vor", "altitude", True, heading_rad=math.radians(30.0), vor_course_rad=0.0),
                   vor=vor)
    result = run_sil("Beaver", ap, target={"V_s": 45.0, "h": 450.0}, references={}, duration=300.0,
                     planet="wgs84")
    events = [e for _, e in ap.events]
    assert events == ["vor captured"]
    from uavtools.navigation import vor_signal
    lat, lon, h = (float(result.log[n][-1]) for n in ("lat", "lon", "h"))
    last = vor_signal(vor, (lat, lon, h), 0.0)
    assert last.to_from == "TO" and last.valid
    assert abs(math.degrees(last.deviation_rad)) < 0.5


def test_mode_and_station_errors_are_one_line():
    with pytest.raises(InputError, match="lateral mode"):
        AutopilotModes("wings")
    with pytest.raises(InputError, match="runway"):
        Autopilot(AutopilotModes("localizer", "glide_slope"))
    with pytest.raises(InputError, match="VOR"):
        Autopilot(AutopilotModes("vor"))
    with pytest.raises(InputError, match="no autopilot design specification for Aerosonde"):
        design.design_spec("Aerosonde")


# ------------------------------------------------------------------------------------------------
def _worst_below(result, height_ft):
    """The largest |dots| on each beam between ``height_ft`` and 200 ft after the glide slope capture."""
    h = result.height_above_threshold_m
    t = result.signals["time"]
    captured = dict((e, tt) for tt, e in result.events)["glide slope captured"]
    window = (t >= captured) & (h <= height_ft * FT) & (h >= 200.0 * FT)
    assert window.sum() > 100
    return (np.max(np.abs(result.signals["localizer_dots"][window])),
            np.max(np.abs(result.signals["glide_slope_dots"][window])))


@pytest.mark.parametrize("aircraft", AIRCRAFT)
def test_a_still_air_approach_stays_within_a_tenth_of_full_scale_below_1000_ft(aircraft):
    result = fly_approach(aircraft, start_distance_m=10000.0)
    assert [e for _, e in result.events] == ["localizer captured", "glide slope captured"]
    assert result.reached_decision_height and result.in_window
    localizer, glide = _worst_below(result, 1000.0)
    # full scale is 150 uA, two dots: a tenth of it is 0.2 dots
    assert localizer <= 0.2 and glide <= 0.2


@pytest.mark.parametrize("aircraft, distance, offset", [("Beaver", 12000.0, -1500.0), ("UltraStick25e", 6000.0, 300.0)])
def test_an_intercept_settles_on_the_localizer_without_overshoot(aircraft, distance, offset):
    """From a start off the centreline with a 30 deg intercept: the localizer captured after the
    intercept heading, then the glide slope; below 1000 ft within a tenth of full scale on both
    beams (the track's integral starts only on the course, so the turn-in does not overshoot)."""
    result = fly_approach(aircraft, start_distance_m=distance, start_offset_m=offset)
    assert [e for _, e in result.events] == ["localizer captured", "glide slope captured"]
    captured = dict((e, t) for t, e in result.events)
    assert captured["localizer captured"] > 10.0          # it flew the intercept heading first
    localizer, glide = _worst_below(result, 1000.0)
    assert localizer <= 0.2 and glide <= 0.2


def test_moderate_turbulence_approaches_end_in_the_window_for_twenty_seeds():
    """MIL-F-8785C moderate turbulence (W20 = 15.4 m/s), the ICAO CAT I beam bends, 20 seeds:
    every approach within one dot of both beams at 200 ft. The start is below 1000 ft, where
    the Dryden low-altitude model holds."""
    outside = []
    for seed in range(20):
        result = fly_approach("Beaver", start_distance_m=6000.0, env=Environment(turbulence=Turbulence(15.4)),
                              seed=seed, beam_noise=True)
        gate = result.gates.get("200ft")
        if not (result.reached_decision_height and result.in_window):
            outside.append((seed, gate))
    assert outside == []


def test_approach_runs_are_reproducible_by_seed():
    one, two = (fly_approach("Beaver", start_distance_m=4000.0, env=Environment(turbulence=Turbulence(7.7)),
                             seed=3, beam_noise=True) for _ in range(2))
    assert one.gates == two.gates


def test_the_approach_command_prints_json_and_refuses_bad_input(tmp_path):
    run = subprocess.run([sys.executable, "-m", "uavtools", "approach", "Beaver", "--start-distance", "4km",
                          "--json", "--plot", str(tmp_path)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert out["reached_decision_height"] and set(out["gates"]) == {"500ft", "200ft"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["approach_deviations.png", "approach_horizontal.png",
                                                          "approach_vertical.png"]
    for args, text in ((["--start-distance", "50km"], "--start-distance"), (["--glide-path", "0"], "--glide-path"),
                       (["Aerosonde"], "aircraft"), (["Nonexistent"], "aircraft"),
                       (["--turbulence", "15.4"], "--start-height"), (["--start-height", "700"], "--start-height"),
                       (["--intercept", "20deg"], "--intercept"), (["--runway", "52deg,4deg,0,10000"], "--runway ELEV")):
        bad = subprocess.run([sys.executable, "-m", "uavtools", "approach", *args], capture_output=True, text=True)
        assert bad.returncode == 2
        assert text in bad.stderr and "Traceback" not in bad.stderr and len(bad.stderr.strip().splitlines()) == 1


def test_runway_on_the_wgs84_planet_far_from_the_aircraft_origin():
    """A runway given anywhere: the start is placed before it on the plant's own planet."""
    runway = Runway(math.radians(-33.9), math.radians(151.2), math.radians(160.0), 6.0)
    result = fly_approach("Beaver", runway, start_distance_m=4000.0, planet="wgs84")
    assert result.reached_decision_height and result.in_window
    assert abs(result.signals["threshold_distance_m"][0] - 4000.0) < 1.0


def test_an_approach_campaign_disperses_the_start_and_records_the_gates():
    """Two cases with dispersed start offsets and airframe mass, in light turbulence: each flies the
    case's own plant from its own start and records the gates, the captures and the window."""
    from uavtools.campaigns import campaign, load_spec
    spec = load_spec({"campaign": {"aircraft": "Beaver", "samples": 1, "seed": 5},
                      "case": {"kind": "approach", "target": {"V_s": 45.0, "h": 200.0},
                               "start": {"start_distance_m": 4000.0},
                               "environment": {"turbulence_wind20_mps": 7.7}},
                      "dispersions": {"approach.start_offset_m": {"grid": [-200.0, 200.0]},
                                      "mass_scale": {"distribution": "uniform", "low": 0.95, "high": 1.05}}})
    result = campaign(spec, workers=1, plots=False)
    assert [r["status"] for r in result.records] == ["ok", "ok"]
    for record, offset in zip(result.records, (-200.0, 200.0)):
        metrics = record["metrics"]
        assert metrics["reached_decision_height"] == 1.0 and metrics["in_window"] == 1.0
        assert abs(metrics["gate_200ft.localizer_dots"]) <= 1.0
        assert record["parameters"]["approach.start_offset_m"] == offset
    with pytest.raises(InputError, match="approach"):
        load_spec({"case": {"kind": "sil"}, "dispersions": {"approach.start_offset_m": {"grid": [0.0]}}})
    with pytest.raises(InputError, match="case.start.start_speed"):
        load_spec({"case": {"kind": "approach", "start": {"start_speed": 3.0}}})
    # each start field with the range the approach takes, checked when the spec loads
    for name, value in (("intercept_rad", 3.0), ("start_height_m", -5000.0), ("start_distance_m", 100.0)):
        with pytest.raises(InputError, match=name):
            load_spec({"case": {"kind": "approach"}, "dispersions": {f"approach.{name}": {"grid": [value]}}})
