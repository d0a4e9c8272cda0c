"""Dryden turbulence against MIL-F-8785C, the 1-cosine gust and the steady wind in flight."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import curve_fit
from scipy.signal import welch

import uavtools as ut
from uavtools.environment import DiscreteGust, DrydenTurbulence, Environment, SteadyWind, dryden_low_altitude
from uavtools.simulation import simulate

FT = 0.3048
V, H, B, T = 17.0, 100.0, 1.27, 0.02          # Ultra Stick trim speed, UMN height, span, frame


def mil_low_altitude(h_m, w20):
    """MIL-F-8785C low-altitude model, written out here (h and L in ft)."""
    h = h_m / FT
    sigma_w = 0.1 * w20
    sigma_u = sigma_w / (0.177 + 0.000823 * h) ** 0.4
    L_u = h / (0.177 + 0.000823 * h) ** 1.2 * FT
    L_w = h * FT
    sigma_p = sigma_w * math.sqrt(0.8 * math.pi ** 2 / (8 * B * L_w) * (math.pi * L_w / (4 * B)) ** (1 / 3))
    return sigma_u, sigma_w, L_u, L_w, sigma_p


def test_intensities_and_scale_lengths_follow_mil_f_8785c():
    sigma_u, sigma_w, L_u, L_w, _ = mil_low_altitude(H, 2.0)
    values = dryden_low_altitude(H, 2.0)
    assert values["sigma_w"] == pytest.approx(sigma_w, rel=1e-12)
    assert values["sigma_u"] == values["sigma_v"] == pytest.approx(sigma_u, rel=1e-12)
    assert values["L_u"] == values["L_v"] == pytest.approx(L_u, rel=1e-12)
    assert values["L_w"] == pytest.approx(L_w, rel=1e-12)


def test_discretised_filters_have_the_mil_variances_exactly():
    """The exact discretisation keeps the stationary variances (solved, not sampled)."""
    sigma_u, sigma_w, _, _, sigma_p = mil_low_altitude(H, 2.0)
    sd = DrydenTurbulence(2.0, V, H, B, T).standard_deviations()
    assert sd["u"] == pytest.approx(sigma_u, rel=1e-9)
    assert sd["v"] == pytest.approx(sigma_u, rel=1e-9)
    assert sd["w"] == pytest.approx(sigma_w, rel=1e-9)
    assert sd["p"] == pytest.approx(sigma_p, rel=1e-9)


@pytest.fixture(scope="module")
def pooled():
    """600 s series at 100 seeds. One 600 s record of u holds only ~20 correlation times
    (L_u / V = 15 s), so its sigma scatters by ~16 %; the pooled estimate scatters by 1.6 %."""
    dryden = DrydenTurbulence(2.0, V, H, B, T)
    frames = int(600 / T)
    return dryden, [dryden.series(frames, np.random.default_rng(seed)) for seed in range(100)]


def test_measured_sigmas_within_5_percent_of_mil(pooled):
    _, runs = pooled
    sigma_u, sigma_w, _, _, sigma_p = mil_low_altitude(H, 2.0)
    for name, expected in (("u", sigma_u), ("v", sigma_u), ("w", sigma_w), ("p", sigma_p)):
        measured = math.sqrt(np.mean([np.mean(run[name] ** 2) for run in runs]))
        assert measured == pytest.approx(expected, rel=0.05), name


def test_spectra_follow_the_dryden_form(pooled):
    """Welch spectra of u and w, fitted with the Dryden shapes: break frequency V/L within 10 %."""
    _, runs = pooled
    _, _, L_u, L_w, _ = mil_low_altitude(H, 2.0)
    for name, L, shape in (
            ("u", L_u, lambda w, a, wb: a / (1 + (w / wb) ** 2)),
            ("w", L_w, lambda w, a, wb: a * (1 + 3 * (w / wb) ** 2) / (1 + (w / wb) ** 2) ** 2)):
        spectra = [welch(run[name], fs=1 / T, nperseg=8192)[1] for run in runs]
        f = welch(runs[0][name], fs=1 / T, nperseg=8192)[0]
        psd = np.mean(spectra, axis=0)
        omega = 2 * math.pi * f
        band = (omega > 0.02) & (omega < 10.0)
        (a, wb), _ = curve_fit(lambda w, a, wb: np.log(shape(w, a, wb)), omega[band], np.log(psd[band]),
                               p0=(psd[band][0], V / L))
        assert wb == pytest.approx(V / L, rel=0.10), name


def test_same_seed_same_series_different_seed_different():
    dryden = DrydenTurbulence(2.0, V, H, B, T)
    a = dryden.series(2000, np.random.default_rng(7))
    b = dryden.series(2000, np.random.default_rng(7))
    c = dryden.series(2000, np.random.default_rng(8))
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert not any(np.array_equal(a[k], c[k]) for k in a)


def test_turbulence_above_1000_ft_is_refused():
    with pytest.raises(ValueError, match="1000 ft"):
        DrydenTurbulence(2.0, V, 400.0, B, T)


@pytest.fixture(scope="module")
def level():
    return ut.trim("UltraStick25e", ut.straight_and_level(17.0))


def test_w_gust_changes_alpha_by_gust_over_airspeed(level):
    gust = DiscreteGust(start_time_s=0.5, length_m=(1.0, 1.0, 1.0), amplitude_mps=(0.0, 0.0, 1.0))
    log = simulate(trim=level, env=Environment(gust=gust), duration=1.5, sensors=None)
    on = np.flatnonzero(log["gust_w"] == 1.0)
    assert on.size
    k = on[0]                          # the gust at its peak, before the aircraft has responded much
    inertial_alpha = math.atan2(log["w"][k], log["u"][k])
    change = log["alpha"][k] - inertial_alpha
    assert change == pytest.approx(1.0 / log["V_s"][k], rel=0.02)
    assert np.all(log["gust_w"][: k] <= 1.0) and np.all(log["gust_u"] == 0.0)


def test_gust_ramps_as_one_minus_cosine():
    gust = DiscreteGust(0.0, (10.0, 10.0, 10.0), (2.0, 2.0, 2.0))
    assert gust.body_mps(-1.0) == (0.0, 0.0, 0.0)
    assert gust.body_mps(5.0)[2] == pytest.approx(1.0)
    assert gust.body_mps(2.5)[0] == pytest.approx(1.0 - math.cos(math.pi / 4))
    assert gust.body_mps(50.0) == (2.0, 2.0, 2.0)


def test_steady_wind_leaves_the_air_relative_motion_and_drifts_the_track(level):
    """Wind 5 m/s from the east. Air-relative airspeed and alpha as in calm air to 1e-6 over the
    first 0.5 s, and the track drifts by wind x time. JSBSim's sphere is not flat: the local NED
    frame, in which the wind is fixed, turns at V/R as the aircraft moves, so the wind turns in
    the body frame at that rate and adds up to (V/R) W ~ 1.3e-5 m/s^2 to the air-relative
    acceleration (measured 1.5e-6 m/s^2 along the airspeed: 1.4e-5 m/s after 10 s). A flat
    Earth has no such term."""
    calm = simulate(trim=level, duration=10.0, sensors=None)
    wind = SteadyWind(speed_mps=5.0, from_direction_rad=math.pi / 2)
    windy = simulate(trim=level, env=Environment(wind=wind), duration=10.0, sensors=None)
    early = windy.time <= 0.5
    assert np.max(np.abs(windy["V_s"] - calm["V_s"])[early]) < 1e-6
    assert np.max(np.abs(windy["alpha"] - calm["alpha"])[early]) < 1e-6
    assert np.max(np.abs(windy["V_s"] - calm["V_s"])) < 5e-5
    drift_east = windy["Ye"] - calm["Ye"]
    drift_north = windy["Xe"] - calm["Xe"]
    expected = -5.0 * windy.time                       # blowing towards the west
    assert np.max(np.abs(drift_east - expected)) < 0.01 * 5.0 * 10.0
    assert np.max(np.abs(drift_north)) < 0.01
    assert np.all(windy["wind_e"] == -5.0)


def test_turbulence_reaches_the_air_relative_velocity(level):
    log = simulate(trim=level, env=Environment.umn(turbulence=True), duration=5.0, sensors=None, seed=3)
    assert np.std(log["gust_w"]) > 0.05 and np.std(log["turb_p"]) > 0.005
    # air-relative alpha minus the inertial one is the gust's, frame by frame
    inertial = np.arctan2(log["w"], log["u"])
    expected = np.arctan2(log["w"] + log["gust_w"], log["u"] + log["gust_u"]) - inertial
    assert np.max(np.abs((log["alpha"] - inertial) - expected)) < 2e-3 * np.max(np.abs(expected)) + 1e-6


def test_the_turbulence_design_made_once_per_condition_is_not_shared_mutably():
    """The filters of a flight condition are designed once (cached); each DrydenTurbulence still
    owns its intensities, and a series from the cache equals one from a fresh design bit for bit."""
    from uavtools.environment import dryden
    first = DrydenTurbulence(2.0, V, H, B, T)
    cached = first.series(400, np.random.default_rng(7))
    first.intensities["sigma_u"] = -1.0
    dryden._design.cache_clear()
    dryden._series_filters.cache_clear()
    fresh = DrydenTurbulence(2.0, V, H, B, T)
    assert fresh.intensities["sigma_u"] > 0
    again = fresh.series(400, np.random.default_rng(7))
    assert all(np.array_equal(cached[k], again[k]) for k in "uvwpqr")


def test_a_gust_compares_and_pickles_by_its_fields():
    import pickle
    gust = DiscreteGust(1.0, (10.0, 20.0, 5.0), (1.0, -2.0, 3.0))
    assert gust == DiscreteGust(1.0, (10.0, 20.0, 5.0), (1.0, -2.0, 3.0))
    assert pickle.loads(pickle.dumps(gust)) == gust
    assert gust.body_mps(20.0) == (1.0, -2.0, 3.0) and gust.body_mps(19.0)[1] != -2.0
