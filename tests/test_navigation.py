"""ILS, VOR and DME signals against hand geometry: positions are placed at chosen offsets in the
station's own frame (straight lines, as radio beams), and the signals must be the angles of those
offsets and the ICAO sensitivities applied to them."""

from __future__ import annotations

import json
import math

import pytest

from uavtools import cli
from uavtools.errors import InputError
from uavtools.navigation import Dme, Runway, Vor, dme_range_m, glide_slope, localizer, offset_position, vor_signal

DEG = math.pi / 180
RUNWAY = Runway(52.0 * DEG, 4.4 * DEG, 60.0 * DEG, 10.0)
THETA = RUNWAY.glide_path_rad


def at(along_m, right_m, up_m, runway=RUNWAY):
    """The position ``along_m`` past the threshold in the landing direction, ``right_m`` right of
    the centreline and ``up_m`` above the threshold, on straight lines from it."""
    c, s = math.cos(runway.heading_rad), math.sin(runway.heading_rad)
    return offset_position(runway.threshold, along_m * c - right_m * s, along_m * s + right_m * c, -up_m)


def test_on_the_centreline_and_the_path_every_deviation_is_zero():
    position = at(-5000.0, 0.0, (5000.0 + RUNWAY.glide_path_distance_m) * math.tan(THETA))
    loc, gs = localizer(RUNWAY, position), glide_slope(RUNWAY, position)
    assert abs(loc.angle_rad) < 1e-9 and abs(loc.ddm) < 1e-8 and loc.valid
    assert abs(gs.deviation_rad) < 1e-9 and abs(gs.vertical_m) < 1e-6 and gs.valid
    assert gs.angle_rad == pytest.approx(THETA, abs=1e-9)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_at_the_course_width_edge_the_localizer_reads_ddm_0155_full_scale(side):
    """At the threshold, 106.9 m (0.155 / 0.00145) off the centreline: the angle seen from the
    antenna 3300 m beyond, DDM 0.155, 150 uA, 2 dots; positive right of the centreline."""
    half_width = 0.155 / 0.00145
    loc = localizer(RUNWAY, at(0.0, side * half_width, 20.0))
    assert loc.angle_rad == pytest.approx(side * math.atan2(half_width, 3300.0), abs=1e-9)
    assert loc.ddm == pytest.approx(side * 0.155, abs=1e-9)
    assert loc.current_uA == pytest.approx(side * 150.0, abs=1e-6) and loc.dots == pytest.approx(side * 2.0, abs=1e-8)
    assert loc.lateral_m == pytest.approx(side * half_width, abs=1e-6) and loc.valid


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_above_and_below_the_path_the_glide_slope_reads_its_sensitivity(sign):
    """0.12 theta above (below) the path: DDM +0.0875 (-0.0875), one dot; the angle is the
    elevation seen from the reference point 300 m past the threshold."""
    distance = 3000.0 + 300.0
    angle = THETA + sign * 0.12 * THETA
    gs = glide_slope(RUNWAY, at(-3000.0, 0.0, distance * math.tan(angle)))
    assert gs.angle_rad == pytest.approx(angle, abs=1e-9)
    assert gs.deviation_rad == pytest.approx(sign * 0.12 * THETA, abs=1e-9)
    assert gs.ddm == pytest.approx(sign * 0.0875, abs=1e-8) and gs.dots == pytest.approx(sign * 1.0, abs=1e-7)
    assert gs.vertical_m == pytest.approx(distance * (math.tan(angle) - math.tan(THETA)), abs=1e-6)


def test_no_localizer_behind_its_antenna_and_no_glide_slope_outside_its_sector():
    behind = at(RUNWAY.localizer_distance_m + 500.0, 0.0, 100.0)
    assert not localizer(RUNWAY, behind).valid and not glide_slope(RUNWAY, behind).valid
    wide = at(-8000.0, 8000.0 * math.tan(20 * DEG), 600.0)       # 20 deg off: localizer yes, glide slope no
    assert localizer(RUNWAY, wide).valid and not glide_slope(RUNWAY, wide).valid
    low = at(-4000.0, 0.0, 4300.0 * math.tan(0.4 * THETA))       # below 0.45 theta
    assert not glide_slope(RUNWAY, low).valid and localizer(RUNWAY, low).valid
    far = at(-40000.0, 0.0, 2000.0)                              # beyond 18.5 km: localizer only
    assert localizer(RUNWAY, far).valid and not glide_slope(RUNWAY, far).valid
    beyond = at(-50000.0, 0.0, 2500.0)
    assert not localizer(RUNWAY, beyond).valid
    # past the linear sector the localizer's DDM is held at 0.180, not folded back
    assert localizer(RUNWAY, at(-5000.0, 3000.0, 300.0)).ddm == pytest.approx(0.180)


def test_vor_radials_senses_deviation_and_its_cone_of_silence():
    station = Vor(52.2 * DEG, 4.6 * DEG, 5.0)
    east = offset_position(station.position, 0.0, 10000.0, -1000.0)
    signal = vor_signal(station, east, course_rad=90 * DEG)
    assert signal.radial_rad == pytest.approx(90 * DEG, abs=1e-9) and signal.to_from == "FROM"
    assert signal.bearing_to_rad == pytest.approx(270 * DEG, abs=1e-9) and abs(signal.deviation_rad) < 1e-9
    inbound = vor_signal(station, east, course_rad=270 * DEG)
    assert inbound.to_from == "TO" and abs(inbound.deviation_rad) < 1e-9
    north_east = offset_position(station.position, 7000.0, 7000.0, -1000.0)
    off = vor_signal(station, north_east, course_rad=0.0)
    assert off.deviation_rad == pytest.approx(45 * DEG, abs=1e-9) and off.dots == pytest.approx(22.5, abs=1e-7)
    assert signal.elevation_rad == pytest.approx(math.atan2(1000.0, 10000.0), abs=1e-9) and signal.valid
    overhead = offset_position(station.position, 500.0, 500.0, -3000.0)
    assert not vor_signal(station, overhead).valid


def test_dme_reads_the_slant_range():
    station = Dme(52.2 * DEG, 4.6 * DEG, 5.0)
    position = offset_position(station.position, -3000.0, 4000.0, -1200.0)
    assert dme_range_m(station, position) == pytest.approx(math.sqrt(3000 ** 2 + 4000 ** 2 + 1200 ** 2), rel=1e-12)


@pytest.mark.parametrize("make, field", [
    (lambda: Runway(52 * DEG, 4.4 * DEG, 0.0, glide_path_rad=0.0), "runway glide path"),
    (lambda: Runway(52 * DEG, 4.4 * DEG, 0.0, glide_path_rad=12 * DEG), "runway glide path"),
    (lambda: localizer(RUNWAY, (-52 * DEG, (4.4 - 180) * DEG, 300.0)), "position"),
    (lambda: glide_slope(RUNWAY, (52 * DEG, 4.4 * DEG, -3000.0)), "position height"),
    (lambda: Vor(95 * DEG, 0.0), "vor latitude"),
])
def test_bad_station_geometry_is_refused_naming_the_field(make, field):
    with pytest.raises(InputError) as error:
        make()
    assert error.value.field == field and "\n" not in str(error.value)


def test_cli_navaids_json_and_one_line_errors(capsys):
    lat, lon, h = at(-5000.0, 0.0, 5300.0 * math.tan(THETA))
    argv = ["navaids", "--runway", "52deg,4.4deg,60deg,10", "--position", f"{lat!r},{lon!r},{h!r}",
            "--vor", "52.2deg,4.6deg,5", "--json"]
    assert cli.main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert abs(out["localizer"]["angle_rad"]) < 1e-9 and abs(out["glide_slope"]["deviation_rad"]) < 1e-9
    assert out["localizer"]["valid"] and out["glide_slope"]["valid"] and "radial_rad" in out["vor"]
    assert out["threshold_distance_m"] == pytest.approx(5000.0, abs=1e-4)
    for bad, word in ((["--glide-path", "0"], "--glide-path"), (["--glide-path", "11deg"], "--glide-path")):
        assert cli.main(["navaids", "--runway", "52deg,4.4deg,60deg,10", "--position", "0.9,0.07,300", *bad]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and word in err, err
    assert cli.main(["navaids", "--runway", "52deg,4.4deg", "--position", "0.9,0.07,300"]) == 2
    assert "--runway" in capsys.readouterr().err


def test_signals_along_a_log_use_its_planet_and_its_terrain():
    """A log's latitudes are its planet's (the flat planet is a sphere): points placed at chosen
    offsets from a threshold on that sphere, over terrain at 500 m, read their hand angles along
    the log, and read them wrongly if taken as WGS84 positions."""
    import numpy as np

    from uavtools.earth import planet_named
    from uavtools.navigation import signals_along
    from uavtools.simulation.log import SimulationLog
    planet = planet_named("flat", 45 * DEG)
    runway = Runway(45 * DEG, 7 * DEG, 30 * DEG, 500.0)
    c, s = math.cos(runway.heading_rad), math.sin(runway.heading_rad)
    offsets = [(-4000.0, 0.0), (-2500.0, 60.0), (-1000.0, -20.0)]
    ups = [(-along + 300.0) * math.tan(THETA + 0.1 * THETA * k) for k, (along, _) in enumerate(offsets)]
    points = [offset_position(runway.threshold, a * c - r * s, a * s + r * c, -u, planet)
              for (a, r), u in zip(offsets, ups)]
    lat, lon, height = (np.array(column) for column in zip(*points))
    log = SimulationLog(np.arange(3) * 0.02, {"lat": lat, "lon": lon, "h": height - 500.0},
                        {"lat": "rad", "lon": "rad", "h": "m"}, {}, "completed", "",
                        {"planet": "flat", "terrain_elevation_m": 500.0})
    along = signals_along(log, runway)
    for k, ((a, r), u) in enumerate(zip(offsets, ups)):
        assert along["localizer_angle_rad"][k] == pytest.approx(math.atan2(r, 3300.0 - a), abs=1e-9)
        assert along["glide_slope_angle_rad"][k] == pytest.approx(math.atan2(u, math.hypot(300.0 - a, r)), abs=1e-9)
        assert along["glide_slope_deviation_rad"][k] == pytest.approx(along["glide_slope_angle_rad"][k] - THETA, abs=1e-15)
    assert along["glide_slope_valid"].all() and along["ils_dme_m"].shape == (3,)
    # the same numbers read as WGS84 positions land 4e-5 rad off (0.18 m at 4 km), 1e4 times the
    # precision above: the planet matters
    wgs84 = glide_slope(runway, points[0])
    assert abs(wgs84.angle_rad - along["glide_slope_angle_rad"][0]) > 1e-5


# ------------------------------------------------------------------------------------------------
# beam noise: the ICAO CAT I bends
def test_bend_amplitudes_are_icao_cat_one_along_the_approach():
    from uavtools.navigation.noise import POINT_A_M, POINT_B_M, glide_path_bend_ddm_95, localizer_bend_ddm_95
    assert localizer_bend_ddm_95(20000.0) == 0.031 and localizer_bend_ddm_95(POINT_A_M) == 0.031
    assert localizer_bend_ddm_95(POINT_B_M) == 0.015 and localizer_bend_ddm_95(500.0) == 0.015
    assert localizer_bend_ddm_95(0.5 * (POINT_A_M + POINT_B_M)) == pytest.approx(0.023, abs=1e-15)
    # point C: the path 30 m above the threshold, 300 m from the glide path antenna
    at_c = 30.0 / math.tan(THETA) - 300.0
    assert glide_path_bend_ddm_95(at_c + 1.0, THETA, 300.0) == 0.035
    assert glide_path_bend_ddm_95(at_c - 1.0, THETA, 300.0) == 0.0


def test_bends_reach_their_amplitude_with_95_percent_probability_over_seeds():
    """4000 seeds: the bend at a point is within its ICAO amplitude in 95 % of them (binomial
    standard deviation 0.34 %, the bound three of them), beyond point A and between A and B."""
    import numpy as np

    from uavtools.navigation import BeamNoise
    from uavtools.navigation.noise import localizer_bend_ddm_95
    noises = [BeamNoise(seed) for seed in range(4000)]
    for distance in (10000.0, 3000.0):
        bends = np.array([n.localizer_ddm(distance) for n in noises])
        assert np.mean(np.abs(bends) <= localizer_bend_ddm_95(distance)) == pytest.approx(0.95, abs=0.0104)
        assert abs(np.mean(bends)) < 3 * localizer_bend_ddm_95(distance) / 1.96 / math.sqrt(4000)
    gs = np.array([n.glide_path_ddm(8000.0, THETA, 300.0) for n in noises])
    assert np.mean(np.abs(gs) <= 0.035) == pytest.approx(0.95, abs=0.0104)
    # one correlation length apart, the bends correlate by e^-1 (standard error 1/sqrt(4000))
    near, far = (np.array([n.localizer_ddm(d) for n in noises]) for d in (12000.0, 12500.0))
    assert np.corrcoef(near, far)[0, 1] == pytest.approx(math.exp(-1.0), abs=0.05)


def test_bends_are_the_seeds_and_scale_zero_has_none():
    from uavtools.navigation import BeamNoise
    assert BeamNoise(7).localizer_ddm(5432.1) == BeamNoise(7).localizer_ddm(5432.1)
    assert BeamNoise(7).localizer_ddm(5432.1) != BeamNoise(8).localizer_ddm(5432.1)
    assert BeamNoise(7, scale=0.0).glide_path_ddm(6000.0, THETA, 300.0) == 0.0
    for kwargs, field in (({"seed": -1}, "seed"), ({"correlation_length_m": 0.0}, "correlation length"),
                          ({"scale": math.nan}, "scale")):
        with pytest.raises(InputError, match=field):
            BeamNoise(**kwargs)


def test_a_receiver_with_bends_shifts_the_beams_consistently():
    """The receiver adds the bend to the DDM and moves the angle, the dots and the metres with it:
    the localizer's metres stay the antenna distance times the tangent of its angle."""
    from uavtools.navigation import BeamNoise, NavigationReceiver, runway_coordinates
    from uavtools.simulation.controller import ControllerConfig
    runway = Runway(45 * DEG, 7 * DEG, 30 * DEG, 0.0)
    config = ControllerConfig("X", 0.02, (), (), trim_sensors={"lat": 45 * DEG}, planet="wgs84")
    c, s = math.cos(runway.heading_rad), math.sin(runway.heading_rad)
    lat, lon, h = offset_position(runway.threshold, -5000.0 * c - 40.0 * s, -5000.0 * s + 40.0 * c, -300.0)
    sensors = {"lat": lat, "lon": lon, "alt": h}
    clean = NavigationReceiver(config, runway)
    noise = BeamNoise(11)
    bent = NavigationReceiver(config, runway, beam_noise=noise)
    along, _, _ = runway_coordinates(runway, (lat, lon, h))
    loc0, loc = clean.localizer(0.0, sensors), bent.localizer(0.0, sensors)
    assert loc.ddm - loc0.ddm == pytest.approx(noise.localizer_ddm(-along), abs=1e-15)
    assert loc.lateral_m == pytest.approx((3300.0 - along) * math.tan(loc.angle_rad), rel=1e-12)
    assert loc.dots == pytest.approx(loc.ddm / 0.155 * 2.0, rel=1e-12)
    gs0, gs = clean.glide_slope(0.0, sensors), bent.glide_slope(0.0, sensors)
    assert gs.ddm - gs0.ddm == pytest.approx(noise.glide_path_ddm(-along, THETA, 300.0), abs=1e-15)
    assert gs.deviation_rad - gs0.deviation_rad == pytest.approx((gs.ddm - gs0.ddm) * 0.12 * THETA / 0.0875, rel=1e-9)
    horizontal = math.hypot(300.0 - along, 40.0)
    assert gs.vertical_m - gs0.vertical_m == pytest.approx(horizontal * math.tan(gs.deviation_rad - gs0.deviation_rad),
                                                           rel=1e-6)
    assert gs.dots == pytest.approx(gs.ddm / 0.175 * 2.0, rel=1e-12)
    # far off the beam the bent DDM is held where the beam's is
    far = offset_position(runway.threshold, -5000.0 * c - 2000.0 * s, -5000.0 * s + 2000.0 * c, -300.0)
    assert abs(bent.localizer(0.0, {"lat": far[0], "lon": far[1], "alt": far[2]}).ddm) <= 0.180
