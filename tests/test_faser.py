"""FASER: JSBSim's table aerodynamics equal the UMN build-up of the published tables.

The expectation is assembled here, independently of the description loader and the generator: the
published arrays (the project's data file, itself checked against the reference dump when that is
present), the breakpoints written out below, scipy ``RegularGridInterpolator`` (linear, linear
extrapolation) and the UMN equations of UltraStick120_Aero_Lib.mdl.
"""

import json
import math

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from uavtools.fdm.session import open_fdm

from conftest import PROJECT, ROOT, SURFACE_INPUTS, write_flight_state

FT = 0.3048
DATA_FILE = PROJECT / "uavtools" / "describe" / "data" / "FASER_aero_tables.json"
B, C = 1.917192, 0.433578
CMQ = -7.854245005231916

ALPHA = [-3.0, 2.0, 7.0, 12.0, 13.75, 14.5, 15.25, 15.5, 17.0, 18.0, 19.5, 22.0, 27.0, 32.0, 37.0, 42.0]
BETA = [-30.0, -25.0, -20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0]
ALPHA_RATES = [-5.0, 0.0, 5.0, 10.0, 11.75, 12.5, 13.25, 13.5, 15.0, 16.0, 17.5, 20.0, 25.0, 30.0,
               35.0, 40.0]
BREAKPOINTS = {
    "C6_bas": (ALPHA, BETA),
    "dC6_asym": (ALPHA, BETA),
    "dC1_ail": (ALPHA, BETA, [0.0, 5.0, 25.0]),
    "dC3_ele": (ALPHA, [-10.0, 0.0, 20.0], [0.23359015625000001, 0.38870406250000006, 0.7]),
    "dC3_flap": (ALPHA, [0.0, 30.0], [0.22846075000000002, 0.3844342500000001, 0.7]),
    "dC2_rud": (ALPHA, BETA, [-20.0, -5.0, 0.0], [0.2344304893617021, 0.39016597872340414, 0.7]),
    "dC6_pow": (ALPHA, BETA, [0.2302185178571429, 0.37863723809523786, 0.7]),
    "dC3_p": (ALPHA_RATES, [0.0, 0.01, 0.021, 0.042, 0.063, 0.088, 0.0976]),
    "dC3_r": (ALPHA_RATES[:14], [0.0, 0.021, 0.044, 0.068, 0.1368]),
}
COEFFICIENTS = ("CD", "CY", "CL", "Cl", "Cm", "Cn")


@pytest.fixture(scope="module")
def published():
    return {k: np.array(v, dtype=float) for k, v in json.loads(DATA_FILE.read_text()).items()
            if k in BREAKPOINTS}


@pytest.fixture(scope="module")
def umn(published):
    return UmnFaserAero(published)


class UmnFaserAero:
    """The UMN FASER aerodynamic build-up (mdl2014), order [CD, CY, CL, Cl, Cm, Cn]."""

    def __init__(self, tables):
        self.interp = {name: RegularGridInterpolator(BREAKPOINTS[name], data, method="linear",
                                                     bounds_error=False, fill_value=None)
                       for name, data in tables.items()}
        self.j_range = {name: (bp[-1][0], bp[-1][-1]) for name, bp in BREAKPOINTS.items()
                        if name in ("dC3_ele", "dC3_flap", "dC2_rud", "dC6_pow")}

    def T(self, name, *x):
        return self.interp[name](np.array([x]))[0]

    def J(self, name, J):
        return float(np.clip(J, *self.j_range[name]))

    def coefficients(self, alpha, beta, phat, qhat, rhat, surf, J, asymmetry=0.0):
        a, b = math.degrees(alpha), math.degrees(beta)
        d = {k: math.degrees(v) for k, v in surf.items()}
        c = np.array(self.T("C6_bas", a, b), dtype=float)
        c += asymmetry * self.T("dC6_asym", a, b)
        ele = self.T("dC3_ele", a, d["de"], self.J("dC3_ele", J))
        c[[0, 2, 4]] += ele
        flap = self.T("dC3_flap", a, (d["dfL"] + d["dfR"]) / 2, self.J("dC3_flap", J))
        c[[0, 2, 4]] += flap
        s = -np.sign(d["dr"])
        c[[1, 5]] += s * self.T("dC2_rud", a, s * b, -abs(d["dr"]), self.J("dC2_rud", J))
        dR, dL = d["daR"], -d["daL"]
        c[3] += (0.5 * np.sign(dR) * self.T("dC1_ail", a, np.sign(dR) * b, abs(dR))[0]
                 + 0.5 * np.sign(dL) * self.T("dC1_ail", a, np.sign(dL) * b, abs(dL))[0])
        c += self.T("dC6_pow", a, b, self.J("dC6_pow", J))
        c[[1, 3, 5]] += np.sign(phat) * self.T("dC3_p", a, abs(phat))
        c[[1, 3, 5]] += np.sign(rhat) * self.T("dC3_r", a, abs(rhat))
        c[4] += CMQ * qhat
        return c


def set_state(fdm, V, alpha, beta, phat, qhat, rhat, surf, h=100.0):
    uvw = V * np.array([math.cos(alpha) * math.cos(beta), math.sin(beta),
                        math.sin(alpha) * math.cos(beta)])
    pqr = (phat * 2 * V / B, qhat * 2 * V / C, rhat * 2 * V / B)
    write_flight_state(fdm, uvw, pqr, surf, h)


def jsbsim_coefficients(fdm):
    return np.array([fdm["aero/auxiliary/CD"], fdm["aero/coefficient/CY"], fdm["aero/auxiliary/CL"],
                     fdm["aero/coefficient/Cl"], fdm["aero/coefficient/Cm"],
                     fdm["aero/coefficient/Cn"]])


def random_points(n, seed):
    """alpha, beta, surfaces and rates inside and just outside the breakpoint ranges."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        alpha = math.radians(rng.uniform(-8.0, 47.0))
        beta = math.radians(rng.uniform(-35.0, 35.0))
        surf = dict(zip(SURFACE_INPUTS, np.radians(rng.uniform(-25.0, 25.0, 6))))
        phat, qhat, rhat = rng.uniform(-0.12, 0.12), rng.uniform(-0.05, 0.05), rng.uniform(-0.16, 0.16)
        V = rng.uniform(12.0, 35.0)
        yield V, alpha, beta, phat, qhat, rhat, surf


@pytest.fixture
def faser():
    return open_fdm("FASER", root=ROOT, planet="flat").fdm


def assert_coefficients_equal(got, expected, where):
    err = np.abs(got - expected)
    assert np.all(err <= 1e-9 * (1.0 + np.abs(expected))), \
        f"{where}: max error {err.max():.3e} in {COEFFICIENTS[int(err.argmax())]}"


def test_project_table_data_is_the_published_dump(published, reference_dir):
    reference = json.loads((reference_dir / "faser.json").read_text())["aerodynamics"]["tables"]
    for name, data in published.items():
        assert np.array_equal(data, np.array(reference[name]["data"], dtype=float)), name
        for axis, bp in zip(reference[name]["array_order"], BREAKPOINTS[name]):
            assert reference[name]["breakpoints"][axis]["values"] == list(bp), (name, axis)


def test_six_coefficients_equal_the_umn_build_up_at_1200_random_points(faser, umn):
    """J held by the UMN constant input (saturated to 0.7)."""
    for k, point in enumerate(random_points(1200, seed=61)):
        V, alpha, beta, phat, qhat, rhat, surf = point
        set_state(faser, V, alpha, beta, phat, qhat, rhat, surf)
        expected = umn.coefficients(alpha, beta, phat, qhat, rhat, surf, J=1.0)
        assert_coefficients_equal(jsbsim_coefficients(faser), expected, f"point {k}")


def test_coefficients_follow_the_j_input_and_the_asymmetry_switch(faser, umn):
    """Runtime parameters: any J_input (saturated per table, as UMN) and AsymmetryOn = 1."""
    faser["aero/parameter/AsymmetryOn"] = 1.0
    rng = np.random.default_rng(62)
    for k, point in enumerate(random_points(300, seed=63)):
        J = rng.uniform(0.1, 0.9)
        faser["aero/parameter/J_input"] = J
        V, alpha, beta, phat, qhat, rhat, surf = point
        set_state(faser, V, alpha, beta, phat, qhat, rhat, surf)
        expected = umn.coefficients(alpha, beta, phat, qhat, rhat, surf, J=J, asymmetry=1.0)
        assert_coefficients_equal(jsbsim_coefficients(faser), expected, f"point {k}, J {J}")


def test_tables_are_exact_at_their_breakpoints(faser, published):
    """Surfaces and rates at zero: every coefficient is the C6_bas entry itself."""
    zero = dict.fromkeys(SURFACE_INPUTS, 0.0)
    for i, a in enumerate(ALPHA):
        for j, b in enumerate(BETA):
            set_state(faser, 20.0, math.radians(a), math.radians(b), 0.0, 0.0, 0.0, zero)
            got = jsbsim_coefficients(faser)
            np.testing.assert_allclose(got, published["C6_bas"][i, j], rtol=1e-12, atol=1e-14,
                                       err_msg=f"alpha {a}, beta {b}")


def test_surface_increments_are_exact_at_their_breakpoints(faser, umn, published):
    base = dict.fromkeys(SURFACE_INPUTS, 0.0)
    alpha, beta = math.radians(7.0), math.radians(-10.0)
    set_state(faser, 20.0, alpha, beta, 0.0, 0.0, 0.0, base)
    c0 = jsbsim_coefficients(faser)
    for k, de in enumerate([-10.0, 0.0, 20.0]):
        set_state(faser, 20.0, alpha, beta, 0.0, 0.0, 0.0, {**base, "de": math.radians(de)})
        dC = jsbsim_coefficients(faser) - c0
        np.testing.assert_allclose(dC[[0, 2, 4]], published["dC3_ele"][2, k, 2], atol=1e-12)
    for k, dr in enumerate([20.0, 5.0]):   # table rudder -20, -5 deg mirrored: s = -1, -T(a, -b, ...)
        set_state(faser, 20.0, alpha, beta, 0.0, 0.0, 0.0, {**base, "dr": math.radians(dr)})
        dC = jsbsim_coefficients(faser) - c0
        np.testing.assert_allclose(dC[[1, 5]], -published["dC2_rud"][2, 8, k, 2], atol=1e-12)


def test_elevator_outlier_is_kept_and_reached_only_with_j_0p3887(faser, published):
    """dC3_ele at alpha -3 deg, elevator -10 deg, J 0.3887: dCL 4.352, dCm -3.083 (published)."""
    outlier = published["dC3_ele"][0, 0, 1]
    assert outlier[1] == pytest.approx(4.352486833430195, abs=1e-12)
    assert outlier[2] == pytest.approx(-3.08321486, abs=1e-8)
    base = dict.fromkeys(SURFACE_INPUTS, 0.0)
    increments = {}
    for J in (1.0, 0.38870406250000006):
        faser["aero/parameter/J_input"] = J
        set_state(faser, 20.0, math.radians(-3.0), 0.0, 0.0, 0.0, 0.0, base)
        c0 = jsbsim_coefficients(faser)
        set_state(faser, 20.0, math.radians(-3.0), 0.0, 0.0, 0.0, 0.0,
                  {**base, "de": math.radians(-10.0)})
        increments[J] = (jsbsim_coefficients(faser) - c0)[[0, 2, 4]]
    np.testing.assert_allclose(increments[0.38870406250000006], outlier, atol=1e-12)
    # the UMN default (J held at 0.7) reads the J = 0.7 slice, an ordinary elevator increment
    np.testing.assert_allclose(increments[1.0], published["dC3_ele"][0, 0, 2], atol=1e-12)
    assert abs(increments[1.0][1]) < 0.5


def test_real_advance_ratio_option_feeds_the_propeller_j(faser):
    faser["aero/parameter/J_from_propeller"] = 1.0
    faser["ic/u-fps"] = 23.0 / FT
    faser["ic/h-sl-ft"] = 100.0 / FT
    faser.run_ic()
    faser["fcs/throttle-cmd-norm"] = 0.5
    for _ in range(300):
        faser.run()
    J = faser["propulsion/engine/advance-ratio"]
    assert 0.3 < J < 0.7
    assert faser["aero/auxiliary/J"] == pytest.approx(J, rel=1e-12)
    faser["aero/parameter/J_from_propeller"] = 0.0
    faser.run()
    assert faser["aero/auxiliary/J"] == 1.0


def test_forces_are_stability_axis_rotated_by_alpha_and_moments_unrotated(faser, umn):
    """F_body = qbar S R_y(alpha) [-CD, CY, -CL]; M = qbar S [b Cl, c Cm, b Cn] + arm x F."""
    S = 0.769237171
    arm = np.array([0.32 - 0.315, 0.0, 0.0])   # AeroCenter - rCG, body axes
    LBF = 4.4482216152605
    for point in random_points(50, seed=64):
        V, alpha, beta, phat, qhat, rhat, surf = point
        set_state(faser, V, alpha, beta, phat, qhat, rhat, surf)
        CD, CY, CL, Cl, Cm, Cn = umn.coefficients(alpha, beta, phat, qhat, rhat, surf, J=1.0)
        qbar = faser["aero/qbar-psf"] * LBF / FT ** 2
        ca, sa = math.cos(alpha), math.sin(alpha)
        F_expected = qbar * S * np.array([-CD * ca + CL * sa, CY, -CD * sa - CL * ca])
        M_expected = qbar * S * np.array([B * Cl, C * Cm, B * Cn]) + np.cross(arm, F_expected)
        F = np.array([faser[f"forces/fb{a}-aero-lbs"] for a in "xyz"]) * LBF
        M = np.array([faser[f"moments/{a}-aero-lbsft"] for a in "lmn"]) * LBF * FT
        scale_F, scale_M = np.max(np.abs(F_expected)), np.max(np.abs(M_expected))
        np.testing.assert_allclose(F, F_expected, atol=1e-9 * scale_F)
        # the aero-point arm holds to JSBSim's 9-digit m -> in factor (1e-8 m)
        np.testing.assert_allclose(M, M_expected, atol=1e-9 * scale_M + 1e-8 * np.max(np.abs(F)))


# --------------------------------------------------------------------------------------------------
# trim and linearization through the public API and the CLI

SLUG_FT3 = 515.3788183931961      # kg/m^3 per slug/ft^3


@pytest.fixture(scope="module")
def cruise():
    import uavtools as ut
    result = ut.trim("FASER")      # the UMN default target: V_s 23 m/s (the IC), gamma 0, h 100 m
    return result, ut.linearize(result)


def test_trims_at_the_umn_default_target(cruise, umn):
    result, _ = cruise
    assert result.converged
    assert result.state["V_s"] == pytest.approx(23.0, abs=1e-9)
    assert result.state["gamma"] == pytest.approx(0.0, abs=1e-9)
    assert result.state["h"] == pytest.approx(100.0, abs=1e-6)
    assert max(abs(v) for v in result.residuals.values()) < 1e-9
    # aerodynamic + propeller force along the local vertical balance the weight (gamma 0, wings
    # level), in JSBSim's units: lbf = slug ft/s^2 with JSBSim's slug of 32.174049 lbm
    plant = result.plant
    plant.apply(result.x, result.u)
    fdm = plant.fdm
    F_aero = np.array([fdm[f"forces/fb{a}-aero-lbs"] for a in "xyz"])
    F_prop = np.array([fdm[f"forces/fb{a}-prop-lbs"] for a in "xyz"])
    theta = result.state["theta"]
    down = np.array([-math.sin(theta), 0.0, math.cos(theta)])   # body components of "down"
    mass_slug = 7.411 / (0.45359237 * 32.174049)
    weight_lbf = mass_slug * fdm["accelerations/gravity-ft_sec2"]
    assert (F_aero + F_prop) @ down == pytest.approx(-weight_lbf, rel=1e-10)
    # both take part, each as the published models say: the thrust of the APC 12x6E polynomial at
    # the trimmed speed (T = CT(J) rho n^2 D^4, J = u / (n D)) balances the drag of the UMN table
    # build-up along the flight path, and lift + the thrust's share carry the weight across it
    # (wings level, gamma = 0): T cos(alpha) = D, L + T sin(alpha) = W
    V, alpha = result.state["V_s"], result.state["alpha"]
    rho = fdm["atmosphere/rho-slugs_ft3"] * SLUG_FT3
    n, D = result.state["engine_speed"] / (2 * math.pi), 2 * 0.1778
    J = result.state["u"] / (n * D)
    thrust = np.polyval([-0.4314, 1.08, -0.896, 0.1089, 0.0604], J) * rho * n * n * D ** 4
    i = result.inputs
    surfaces = {"de": i["elevator"], "dr": i["rudder"], "daL": i["l_aileron"] - i["aileron"],
                "daR": i["r_aileron"] + i["aileron"], "dfL": 0.0, "dfR": 0.0}
    CD, _, CL, *_ = umn.coefficients(alpha, result.state["beta"], 0.0, 0.0, 0.0, surfaces, J=1.0)
    qS = 0.5 * rho * V * V * 0.769237171
    weight = 7.411 * fdm["accelerations/gravity-ft_sec2"] * FT
    assert thrust * math.cos(alpha) == pytest.approx(qS * CD, rel=1e-5)
    assert qS * CL + thrust * math.sin(alpha) == pytest.approx(weight, rel=1e-6)
    assert thrust > 0.05 * weight      # the propeller carries its share, not a rounding error


def test_trims_over_the_speed_range_with_a_stable_elevator_gradient():
    import uavtools as ut
    speeds = [14.0, 17.0, 20.0, 23.0, 26.0, 29.0, 32.0, 34.0]   # 34 m/s needs throttle 0.97
    results = [ut.trim("FASER", ut.straight_and_level(V)) for V in speeds]
    assert all(r.converged and max(abs(v) for v in r.residuals.values()) < 1e-9 for r in results)
    elevator = [r.inputs["elevator"] for r in results]
    alpha = [r.state["alpha"] for r in results]
    throttle = [r.inputs["throttle"] for r in results]
    assert all(np.diff(elevator) > 0)    # static stability: less trailing-edge-up at higher speed
    assert all(np.diff(alpha) < 0)
    assert throttle[-1] > throttle[3] > throttle[1]    # the drag grows above cruise


def test_pitch_and_roll_damping_entries_equal_the_published_derivatives(cruise, umn):
    """A[q,q] = qbar S c^2 Cmq / (2 V Iyy); A[p,p] from the dC3_p first-segment slopes with Ixz."""
    result, models = cruise
    plant = result.plant
    plant.apply(result.x, result.u)
    rho = plant.fdm["atmosphere/rho-slugs_ft3"] * SLUG_FT3
    V, alpha = result.state["V_s"], result.state["alpha"]
    qbar, S = 0.5 * rho * V * V, 0.769237171
    Ixx, Iyy, Izz, Ixz = 0.8568, 1.0095, 1.7005, -0.18981451275
    A = np.asarray(models.full.A)
    states = list(models.full.state_labels)
    at = lambda row, col: A[states.index(row), states.index(col)]   # noqa: E731
    # JSBSim's propeller sees the axial speed at the hub, u + q * z_hub with the hub 72 mm above the
    # CG, so q also changes the thrust, whose line is 72 mm above the CG: M = -0.072 T. UMN feeds
    # V_s to J instead, and has no such term. At frozen rpm dT/du = CT'(J) rho n D^3.
    n = result.state["engine_speed"] / (2 * math.pi)
    D = 2 * 0.1778
    J = V * math.cos(alpha) / (n * D)
    CT_prime = np.polyval(np.polyder([-0.4314, 1.08, -0.896, 0.1089, 0.0604]), J)
    dT_du = CT_prime * rho * n * D ** 3
    M_q = qbar * S * C * C * CMQ / (2 * V) + 0.072 ** 2 * dT_du
    assert at("q", "q") == pytest.approx(M_q / Iyy, rel=1e-4)
    a_deg = math.degrees(alpha)
    slope = (umn.T("dC3_p", a_deg, 0.01) - umn.T("dC3_p", a_deg, 0.0)) / 0.01   # dCY, dCl, dCn
    per_p = qbar * S * B / (2 * V)
    L_p, N_p = per_p * B * slope[1], per_p * B * slope[2] + 0.005 * per_p * slope[0]
    gamma = Ixx * Izz - Ixz ** 2
    assert at("p", "p") == pytest.approx((Izz * L_p + Ixz * N_p) / gamma, rel=1e-4)
    assert at("r", "p") == pytest.approx((Ixz * L_p + Ixx * N_p) / gamma, rel=1e-4)


def test_cli_linearize_names_every_mode(tmp_path):
    import subprocess
    import sys
    run = subprocess.run([sys.executable, "-m", "uavtools", "linearize", "FASER", "--json",
                          "--mat", str(tmp_path / "faser.mat")],
                         capture_output=True, text=True, check=True)
    data = json.loads(run.stdout)
    assert data["trim"]["converged"]
    names = {}
    for mode in data["modes"]:
        names.setdefault(mode["model"], []).append(mode["name"])
    known = {"short period", "phugoid", "Dutch roll", "roll subsidence", "spiral", "motor",
             "altitude", "heading", "north position", "east position"}
    assert sorted(names["full"]) == sorted(known)
    assert sorted(names["longitudinal"]) == ["altitude", "motor", "phugoid", "short period"]
    assert sorted(names["lateral"]) == ["Dutch roll", "heading", "roll subsidence", "spiral"]
    assert names["short_period"] == ["short period"]
    assert (tmp_path / "faser.mat").stat().st_size > 1000


def test_too_slow_target_reports_the_stall_speed_not_the_elevator_stop():
    """Past the maximum lift the trim speed rises again: the slowest trim lies inside the elevator
    range. The reported speed is the edge: just above it trims, just below it does not."""
    import uavtools as ut
    from uavtools.trimming.result import TrimError
    from uavtools.trimming.solver import trim_plant
    with pytest.raises(TrimError) as info:       # the whole search: 2.3 s, past the default limit
        ut.trim("FASER", ut.straight_and_level(10.0), time_limit_s=None)
    finding, = [f for f in info.value.limits if f.freed == "V_s"]
    assert not finding.at_stop and "maximum lift" in str(finding)
    assert -0.4363 < finding.limit < -0.05
    plant = info.value.best.plant
    above = trim_plant(plant, ut.straight_and_level(finding.reached + 0.02), diagnose=False)
    assert above.converged
    with pytest.raises(TrimError):
        trim_plant(plant, ut.straight_and_level(finding.reached - 0.02), diagnose=False)


@pytest.mark.parametrize("surface", ["elevator", "aileron", "rudder"])
def test_linear_models_match_the_odd_part_of_the_nonlinear_doublet_response(surface):
    """0.5 deg doublets of both signs through the servos, 3 s. The tables are piecewise linear and
    not symmetric about the trim (e.g. the C6_bas slopes on either side of beta = 0 differ), so the
    nonlinear response has a part even in the input that no linear model can have (phi on the
    rudder: 3 % of the peak, whatever the amplitude or the JSBSim rate). The linear models must
    match the odd part, (r(+a) - r(-a))/2, within 3 % of its peak, as for the Ultra Stick."""
    from uavtools.simulation.workflows import doublet_response
    amplitude = math.radians(0.5)
    runs = [doublet_response("FASER", {"V_s": 23.0}, surface=surface, amplitude=sign * amplitude,
                             start=0.5, doublet_duration=1.0, run_time=3.0) for sign in (1, -1)]
    plus, minus = runs
    for model in plus.responses:
        if model == "nonlinear":
            continue
        for output in plus.outputs:
            odd = (plus.responses["nonlinear"][output] - minus.responses["nonlinear"][output]) / 2
            error = np.max(np.abs(plus.responses[model][output] - odd)) / np.max(np.abs(odd))
            assert error < 0.03, (model, output, error)


@pytest.mark.parametrize("alpha_deg, beta_deg", [(60.0, 0.0), (85.0, 20.0), (-60.0, -45.0),
                                                 (10.0, 60.0), (-20.0, -85.0)])
def test_linear_extrapolation_holds_over_the_documented_range(faser, umn, alpha_deg, beta_deg):
    """alpha and beta out to +-90 deg (far beyond the -3..42 and +-30 deg breakpoints)."""
    surf = dict(zip(SURFACE_INPUTS, np.radians([10.0, -15.0, 5.0, -20.0, 15.0, 25.0])))
    point = (25.0, math.radians(alpha_deg), math.radians(beta_deg), 0.05, 0.02, -0.08, surf)
    set_state(faser, *point)
    expected = umn.coefficients(*point[1:], J=1.0)
    assert_coefficients_equal(jsbsim_coefficients(faser), expected, f"alpha {alpha_deg}")


def test_rate_tables_are_held_beyond_the_documented_range(faser, umn):
    """|phat|, |rhat| are extrapolated up to 10 and held beyond (the UMN model has no bound)."""
    zero = dict.fromkeys(SURFACE_INPUTS, 0.0)
    alpha = math.radians(5.0)
    set_state(faser, 20.0, alpha, 0.0, 12.0, 0.0, -14.0, zero)
    held = umn.coefficients(alpha, 0.0, 10.0, 0.0, -10.0, zero, J=1.0)
    assert_coefficients_equal(jsbsim_coefficients(faser), held, "phat 12, rhat -14")
    set_state(faser, 20.0, alpha, 0.0, 8.0, 0.0, -9.0, zero)
    inside = umn.coefficients(alpha, 0.0, 8.0, 0.0, -9.0, zero, J=1.0)
    assert_coefficients_equal(jsbsim_coefficients(faser), inside, "phat 8, rhat -9")


def test_trim_with_the_propeller_advance_ratio_feeds_it_to_the_tables():
    """J_from_propeller = 1: the aero tables read the J of the placed engine speed, u/(n D)."""
    import uavtools as ut
    plant = ut.open_plant("FASER")
    assert plant.aero_parameters() == {"AsymmetryOn": 0.0, "J_input": 1.0, "J_from_propeller": 0.0}
    plant.set_aero_parameter("J_from_propeller", 1.0)
    result = ut.trim(plant, {})
    assert result.converged
    plant.apply(result.x, result.u)
    n = result.state["engine_speed"] / (2 * math.pi)
    J = result.state["u"] / (n * 2 * 0.1778)
    assert plant.fdm["aero/auxiliary/J"] == pytest.approx(J, rel=1e-8)
    assert 0.23 < J < 0.7   # inside the tables' J range: the thrust effects are on
    with pytest.raises(ValueError, match="no such runtime parameter; it has: AsymmetryOn"):
        plant.set_aero_parameter("Asymmetry", 1.0)


def test_cli_sets_aero_parameters_and_refuses_unknown_ones():
    import subprocess
    import sys
    run = subprocess.run([sys.executable, "-m", "uavtools", "trim", "FASER", "--aero-parameter",
                          "AsymmetryOn=1", "--json"], capture_output=True, text=True, check=True)
    asymmetric = json.loads(run.stdout)
    assert asymmetric["converged"] and abs(asymmetric["inputs"]["rudder"]) > 0.01
    bad = subprocess.run([sys.executable, "-m", "uavtools", "trim", "FASER", "--aero-parameter",
                          "Foo=1"], capture_output=True, text=True)
    assert bad.returncode == 2
    assert bad.stderr.strip().splitlines() == [
        "uavtools: error: --aero-parameter: aero parameter 'Foo': FASER has no such runtime "
        "parameter; it has: AsymmetryOn, J_input, J_from_propeller"]
