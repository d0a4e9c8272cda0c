"""Linearization: stability derivatives by hand, step-size independence, the engine-speed row against a
frozen-airframe step, a doublet against the nonlinear JSBSim response, and JSBSim's FGLinearization on
the c172x."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import warnings

import control
import jsbsim
import numpy as np
import pytest
from scipy.io import loadmat
from scipy.optimize import curve_fit

import uavtools as ut
from uavtools.describe import load_builtin
from uavtools.linearization import REDUCED_MODELS, eigpara, linearize

SLUG_FT3 = 515.3788183931961      # kg/m^3 per slug/ft^3
INTEGRATORS = ("simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
               "simulation/integrator/position/rotational",
               "simulation/integrator/position/translational")


@pytest.fixture(scope="module")
def level():
    """Straight and level at the UMN default, 17 m/s, and its linear models."""
    result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    return result, linearize(result)


def entry(model, row, column):
    states = list(model.state_labels)
    return float(np.asarray(model.A)[states.index(row), states.index(column)])


def coefficient_terms(d, name):
    return {term.regressor_text: term.value for term in d.aerodynamics.coefficients[name]}


class Flight:
    """The trim condition and the published r765 numbers, for the hand formulas."""

    def __init__(self, result):
        d = load_builtin("UltraStick25e")
        self.d = d
        s, i = result.state, result.inputs
        self.V, self.alpha, self.theta = s["V_s"], s["alpha"], s["theta"]
        self.u0, self.w0 = s["u"], s["w"]
        self.elevator, self.rudder, self.aileron = i["elevator"], i["rudder"], i["aileron"]
        plant = result.plant
        plant.apply(result.x, result.u)
        self.rho = plant.fdm["atmosphere/rho-slugs_ft3"] * SLUG_FT3
        self.qbar = 0.5 * self.rho * self.V ** 2
        g, m = d.geometry, d.mass_properties
        self.S, self.b, self.c = g.area.value, g.span.value, g.chord.value
        self.AR = self.b ** 2 / self.S
        self.m = m.mass.value
        self.Ixx, self.Iyy, self.Izz, self.Ixz = (m.Ixx.value, m.Iyy.value, m.Izz.value, m.Ixz.value)
        # aero reference point relative to the CG, body axes (x forward): 4.5 mm aft
        self.arm = np.array(d.aerodynamics.reference_point.body_m) - np.array(m.cg.body_m)
        self.CL = {k: v for k, v in coefficient_terms(d, "CL").items()}
        self.CD = coefficient_terms(d, "CD")
        self.CY = coefficient_terms(d, "CY")
        self.Cl = coefficient_terms(d, "Cl")
        self.Cm = coefficient_terms(d, "Cm")
        self.Cn = coefficient_terms(d, "Cn")
        p = d.aerodynamics.parameters
        self.CL_minD, self.e = p["CL_minD"].value, p["e_oswald"].value
        # trim coefficients (q = 0, l_aileron = -a, r_aileron = +a: no symmetric aileron term)
        self.CL_trim = self.CL["1"] + self.CL["alpha"] * self.alpha + self.CL["elevator"] * self.elevator
        self.k_induced = 1.0 / (math.pi * self.AR * self.e)
        self.CD_trim = (self.CD["1"] + self.k_induced * (self.CL_trim - self.CL_minD) ** 2
                        + self.CD["abs(elevator)"] * abs(self.elevator)
                        + self.CD["abs(rudder)"] * abs(self.rudder)
                        + self.CD["abs(l_aileron)/2 + abs(r_aileron)/2"] * abs(self.aileron))
        self.Cm_trim = self.Cm["1"] + self.Cm["alpha"] * self.alpha + self.Cm["elevator"] * self.elevator
        gamma = np.array([[self.Ixx, -self.Ixz], [-self.Ixz, self.Izz]])
        self.Gamma = np.linalg.inv(gamma)          # [pdot, rdot] = Gamma [L, N]

    def body_forces_w(self):
        """d(X, Z)/dw of the aerodynamic forces, body axes, from lift and drag in wind axes."""
        a, V = self.alpha, self.V
        return self.body_forces(math.sin(a), math.cos(a) / V)

    def body_forces_u(self):
        """d(X, Z)/du of the aerodynamic forces."""
        a, V = self.alpha, self.V
        return self.body_forces(math.cos(a), -math.sin(a) / V)

    def body_forces(self, dV, dalpha):
        """d(X, Z) of the aerodynamic forces for a change of airspeed dV and angle of attack dalpha
        (beta = 0), and d(qbar)."""
        a, V = self.alpha, self.V
        dqbar = self.rho * V * dV
        dCL = self.CL["alpha"] * dalpha
        dCD = 2 * self.k_induced * (self.CL_trim - self.CL_minD) * dCL
        L, D = self.qbar * self.S * self.CL_trim, self.qbar * self.S * self.CD_trim
        dL = dqbar * self.S * self.CL_trim + self.qbar * self.S * dCL
        dD = dqbar * self.S * self.CD_trim + self.qbar * self.S * dCD
        dX = -dD * math.cos(a) + D * math.sin(a) * dalpha + dL * math.sin(a) + L * math.cos(a) * dalpha
        dZ = -dD * math.sin(a) - D * math.cos(a) * dalpha - dL * math.cos(a) + L * math.sin(a) * dalpha
        return dX, dZ, dqbar

    def body_force_z_q(self):
        a = self.alpha
        dCL = self.CL["qhat"] * self.c / (2 * self.V)
        dCD = 2 * self.k_induced * (self.CL_trim - self.CL_minD) * dCL
        return -self.qbar * self.S * (dCL * math.cos(a) + dCD * math.sin(a))


def test_longitudinal_entries_equal_the_stability_derivatives(level):
    result, models = level
    f = Flight(result)
    lon = models.longitudinal
    dX, dZ, dqbar = f.body_forces_w()
    Z_w = dZ / f.m
    X_w = dX / f.m
    # pitching moment about the CG: coefficient moment + the aero force at the 4.5 mm arm
    dM_w = (dqbar * f.S * f.c * f.Cm_trim + f.qbar * f.S * f.c * f.Cm["alpha"] * math.cos(f.alpha) / f.V
            - f.arm[0] * dZ)
    M_w = dM_w / f.Iyy
    dZ_q = f.body_force_z_q()
    M_q = (f.qbar * f.S * f.c * f.Cm["qhat"] * f.c / (2 * f.V) - f.arm[0] * dZ_q) / f.Iyy
    expected = {("w", "w"): Z_w, ("u", "w"): X_w, ("q", "w"): M_w, ("q", "q"): M_q,
                ("w", "q"): dZ_q / f.m + f.u0}
    for (row, column), value in expected.items():
        assert entry(lon, row, column) == pytest.approx(value, rel=0.005), (row, column)


def test_speed_derivatives_include_the_propeller(level):
    """X_u, Z_u, M_u: the aerodynamic forces' change with u (dV/du = cos alpha, dalpha/du =
    -sin alpha / V) plus the propeller's at frozen rpm, dT/du = CT'(J) rho n D^3 with J = u / (n D)
    (the r765 APC 12x6E polynomial, D = 0.3048 m), whose line lies 46 mm above the CG."""
    result, models = level
    f = Flight(result)
    dX, dZ, dqbar = f.body_forces_u()
    dalpha = -math.sin(f.alpha) / f.V
    n, diameter = result.state["engine_speed"] / (2 * math.pi), 0.3048
    J = result.state["u"] / (n * diameter)
    dT = np.polyval(np.polyder([-0.4314, 1.08, -0.896, 0.1089, 0.0604]), J) * f.rho * n * diameter ** 3
    dM = (dqbar * f.S * f.c * f.Cm_trim + f.qbar * f.S * f.c * f.Cm["alpha"] * dalpha
          - f.arm[0] * dZ - 0.046 * dT)
    lon = models.longitudinal
    assert entry(lon, "u", "u") == pytest.approx((dX + dT) / f.m, rel=0.005)
    assert entry(lon, "w", "u") == pytest.approx(dZ / f.m, rel=0.005)
    assert entry(lon, "q", "u") == pytest.approx(dM / f.Iyy, rel=0.005)
    assert abs(dT) > 0.1 * abs(dX)        # the propeller term matters here


def test_lateral_entries_equal_the_stability_derivatives(level):
    result, models = level
    f = Flight(result)
    lat = models.lateral
    qS, V, b = f.qbar * f.S, f.V, f.b
    Y_v = qS * (f.CY["beta"] - f.CD_trim) / V          # side force per m/s of v, body axes
    Y_p, Y_r = qS * f.CY["phat"] * b / (2 * V), qS * f.CY["rhat"] * b / (2 * V)
    # moments about the CG: body-axis coefficients + the side force at the arm (N = x_arm Y)
    L_v, N_v = qS * b * f.Cl["beta"] / V, qS * b * f.Cn["beta"] / V + f.arm[0] * Y_v
    L_p, N_p = (qS * b * f.Cl["phat"] * b / (2 * V),
                qS * b * f.Cn["phat"] * b / (2 * V) + f.arm[0] * Y_p)
    L_r, N_r = (qS * b * f.Cl["rhat"] * b / (2 * V),
                qS * b * f.Cn["rhat"] * b / (2 * V) + f.arm[0] * Y_r)
    pdot_v, rdot_v = f.Gamma @ [L_v, N_v]
    pdot_p, rdot_p = f.Gamma @ [L_p, N_p]
    pdot_r, rdot_r = f.Gamma @ [L_r, N_r]
    expected = {("v", "v"): Y_v / f.m, ("p", "v"): pdot_v, ("r", "v"): rdot_v,
                ("p", "p"): pdot_p, ("r", "p"): rdot_p, ("p", "r"): pdot_r, ("r", "r"): rdot_r,
                ("v", "p"): Y_p / f.m + f.w0, ("v", "r"): Y_r / f.m - f.u0}
    for (row, column), value in expected.items():
        assert entry(lat, row, column) == pytest.approx(value, rel=0.005), (row, column)


def frequency_response(A, B, C, D, s):
    """C (sI - A)^-1 B + D by a linear solve (numpy, not python-control)."""
    A = np.asarray(A, dtype=complex)
    return np.asarray(C) @ np.linalg.solve(s * np.eye(len(A)) - A, np.asarray(B)) + np.asarray(D)


REDUCED_INPUTS = {"longitudinal": ["elevator", "throttle"], "short_period": ["elevator"],
                  "lateral": ["aileron", "rudder"]}


def test_reduced_models_equal_python_controls_truncation(level):
    """UMN linearize_UAV cuts the models with modred(..., 'Truncate'). python-control's
    ``modred(method="truncate")`` is an independent implementation: it eliminates the other states
    of the full model; the inputs and outputs are then picked by name. The two must have the same
    frequency response (whatever the order of the states) and the same eigenvalues."""
    _, models = level
    full = models.full
    states_of_full = list(full.state_labels)
    for name, (states, _roles, outputs) in REDUCED_MODELS.items():
        model = models.models[name]
        assert list(model.state_labels) == list(states)
        assert list(model.input_labels) == REDUCED_INPUTS[name]
        assert list(model.output_labels) == list(outputs)
        eliminate = [i for i, s in enumerate(states_of_full) if s not in states]
        with warnings.catch_warnings():   # "System is unstable": the full model's slow spiral
            warnings.simplefilter("ignore", UserWarning)
            cut = control.modred(full, eliminate, method="truncate")
        ii = [list(full.input_labels).index(i) for i in REDUCED_INPUTS[name]]
        oi = [list(full.output_labels).index(o) for o in outputs]
        B, C, D = (np.asarray(cut.B)[:, ii], np.asarray(cut.C)[oi, :], np.asarray(cut.D)[np.ix_(oi, ii)])
        for s in (0.05j, 0.5 + 1j, 3j, -0.2 + 10j):
            expected = frequency_response(cut.A, B, C, D, s)
            got = frequency_response(model.A, model.B, model.C, model.D, s)
            np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-12 * np.abs(expected).max())
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(model.A)),
                                   np.sort_complex(np.linalg.eigvals(cut.A)), rtol=1e-10, atol=1e-12)
    assert list(full.state_labels) == ["phi", "theta", "psi", "p", "q", "r", "u", "v", "w", "Xe", "Ye",
                                       "Ze", "engine_speed"]
    assert list(full.input_labels) == ["throttle", "elevator", "rudder", "l_aileron", "r_aileron",
                                       "l_flap", "r_flap", "aileron"]
    assert list(full.output_labels) == ["V_s", "beta", "alpha", "h", "phi", "theta", "psi", "p", "q",
                                        "r", "gamma", "ax", "ay", "az"]


@pytest.mark.parametrize("factor", [10.0, 0.1])
def test_eigenvalues_do_not_depend_on_the_step_size(level, factor):
    """Every eigenvalue moves by less than 1e-4 of itself (the zero eigenvalues of heading and
    position, |lambda| < 1e-6, have no relative size and are left out)."""
    result, models = level
    other = linearize(result, relative_step=models.relative_step * factor)
    for name in models.models:
        reference = np.linalg.eigvals(models.models[name].A)
        changed = np.linalg.eigvals(other.models[name].A)
        for lam in reference:
            if abs(lam) < 1e-6:
                continue
            nearest = changed[np.argmin(np.abs(changed - lam))]
            assert abs(nearest - lam) <= 1e-4 * abs(lam), (name, lam, nearest)


def test_engine_speed_row_matches_a_frozen_airframe_throttle_step(level):
    """With the airframe held, Omega(t) after a small throttle step is first order: its time constant
    and gain must equal -1/A[Omega, Omega] and -B[Omega, throttle]/A[Omega, Omega]."""
    result, models = level
    full = models.full
    k = list(full.state_labels).index("engine_speed")
    a = float(np.asarray(full.A)[k, k])
    b = float(np.asarray(full.B)[k, list(full.input_labels).index("throttle")])
    plant = result.plant
    plant.apply(result.x, result.u)
    fdm = plant.fdm
    saved = [fdm[n] for n in INTEGRATORS]
    dt, step = 1e-4, 2e-3
    try:
        for n in INTEGRATORS:
            fdm[n] = 0
        fdm.set_dt(dt)
        omega0 = fdm["propulsion/engine/propeller-rpm"] * math.pi / 30
        fdm["fcs/throttle-cmd-norm"] = result.inputs["throttle"] + step
        times, omegas = [], []
        for i in range(12000):
            fdm.run()
            times.append((i + 1) * dt)
            omegas.append(fdm["propulsion/engine/propeller-rpm"] * math.pi / 30 - omega0)
    finally:
        for n, value in zip(INTEGRATORS, saved):
            fdm[n] = value
        fdm.set_dt(1 / 200)
    (gain, tau), _ = curve_fit(lambda t, K, T: K * step * (1 - np.exp(-t / T)),
                               np.array(times), np.array(omegas), p0=(-b / a, -1 / a))
    assert tau == pytest.approx(-1 / a, rel=0.02)
    assert gain == pytest.approx(-b / a, rel=0.02)


def doublet(t, start, duration, amplitude):
    """UMN flight-code doublet: +A for the first half, -A for the second."""
    if start <= t < start + duration / 2:
        return amplitude
    if start + duration / 2 <= t < start + duration:
        return -amplitude
    return 0.0


def test_linear_doublet_matches_the_nonlinear_response(level):
    """0.5 deg elevator doublet from trim: full linear model (forced_response) against JSBSim,
    first 2 s, within 2 % of each signal's peak. JSBSim runs at 10 kHz: its rate integrator is explicit Euler, which lags an input step by one step (3.6 % of the q peak at 1 kHz, 0.4 % at 10 kHz)."""
    result, models = level
    dt, amplitude = 1e-4, math.radians(0.5)
    times = np.arange(0.0, 2.0 + dt / 2, dt)
    de = np.array([doublet(t, 0.2, 1.0, amplitude) for t in times])
    plant = result.plant
    plant.apply(result.x, result.u)
    fdm = plant.fdm
    fdm.set_dt(dt)
    signals = {"q": [], "alpha": [], "theta": [], "V_s": []}
    read = {"q": lambda: fdm["velocities/q-rad_sec"], "alpha": lambda: fdm["aero/alpha-rad"],
            "theta": lambda: fdm["attitude/theta-rad"],
            "V_s": lambda: fdm["velocities/vt-fps"] * 0.3048}
    trim_values = {"q": 0.0, "alpha": result.state["alpha"], "theta": result.state["theta"],
                   "V_s": result.state["V_s"]}
    try:
        for i, t in enumerate(times):
            for name in signals:
                signals[name].append(read[name]() - trim_values[name])
            fdm["fcs/direct/elevator-rad"] = result.inputs["elevator"] + de[i]
            fdm.run()
    finally:
        fdm.set_dt(1 / 200)
    full = models.full
    inputs = np.zeros((full.ninputs, len(times)))
    inputs[list(full.input_labels).index("elevator")] = de
    # JSBSim holds each input sample for one step: the exact zero-order-hold discretisation
    linear = control.forced_response(control.c2d(full, dt, "zoh"), T=times, U=inputs)
    outputs = list(full.output_labels)
    for name, values in signals.items():
        y_lin = np.asarray(linear.outputs)[outputs.index(name)]
        y_nl = np.array(values)
        peak = np.max(np.abs(y_nl))
        assert peak > 0
        assert np.max(np.abs(y_lin - y_nl)) <= 0.02 * peak, name


def test_c172x_eigenvalues_match_fglinearization():
    """uavtools and JSBSim's FGLinearization at the same c172x trim: every mode to 1 % except the
    RPM one (FGLinearization re-converges the propeller after each perturbation, so its RPM row is
    wrong; uavtools has no RPM state for the piston engine) and the zero modes of position."""
    result = ut.trim("c172x", {"V_s": 45.0, "h": 1000.0}, root="jsbsim")
    ours = [complex(m.real, m.imag) for m in linearize(result).modes()
            if m.model == "full" and m.wn > 1e-4]
    # FGLinearization's altitude column comes from 1e-4 ft steps with the piston engine
    # re-converged by GetSteadyState (0.5 s steps, 1e-4 lbf) each time, and depends on the engine
    # state it starts from: measured at this trim, -5.19e-4 on a fresh plant (and the spiral,
    # coupled to it, -0.01314), no altitude root at all on the next call, -5.433e-4 on the third
    # (spiral -0.01243). So: three calls on one plant, and in one of them every mode agrees
    plant = ut.open_plant("c172x", "jsbsim")
    plant.apply(result.x, result.u)
    dt = plant.fdm.get_delta_t()
    calls = []
    try:
        for _ in range(3):
            calls.append(np.linalg.eigvals(np.array(jsbsim.FGLinearization(plant.fdm).system_matrix)))
            plant.fdm.set_dt(dt)
    finally:
        plant.fdm.set_dt(dt)
    assert len(ours) == 6        # altitude, spiral, phugoid, Dutch roll, roll, short period

    def worst(theirs):
        return max(np.min(np.abs(theirs - lam)) / abs(lam) for lam in ours)
    assert min(worst(theirs) for theirs in calls) <= 0.01, [worst(t) for t in calls]
    # the fast modes (short period, roll, Dutch roll) agree in every call
    for theirs in calls:
        for lam in ours:
            if abs(lam) > 1.0:
                assert np.min(np.abs(theirs - lam)) <= 0.01 * abs(lam), lam


def test_modes_are_named_from_their_eigenvectors(level):
    _, models = level
    names = {}
    for mode in models.modes():
        names.setdefault(mode.model, []).append(mode.name)
    for expected in ("short period", "phugoid", "Dutch roll", "roll subsidence", "spiral", "motor"):
        assert expected in names["full"]
    assert sorted(names["longitudinal"]) == ["altitude", "motor", "phugoid", "short period"]
    assert sorted(names["lateral"]) == ["Dutch roll", "heading", "roll subsidence", "spiral"]
    assert names["short_period"] == ["short period"]
    # the same mode in the full and the reduced models is close (the couplings are weak)
    by = {(m.model, m.name): m for m in models.modes()}
    for name, model in (("short period", "short_period"), ("Dutch roll", "lateral"),
                        ("roll subsidence", "lateral"), ("phugoid", "longitudinal")):
        assert by[(model, name)].wn == pytest.approx(by[("full", name)].wn, rel=0.03)


def test_eigpara_definitions():
    wd, period, wn, zeta = eigpara(complex(-3.0, 4.0))
    assert (wd, wn, zeta) == (4.0, 5.0, 0.6) and period == pytest.approx(2 * math.pi / 4)
    wd, period, wn, zeta = eigpara(complex(-2.0, 0.0))
    assert (wd, period, wn, zeta) == (0.0, None, 2.0, 1.0)


def test_transfer_functions_come_from_the_reduced_models(level):
    _, models = level
    tfs = models.transfer_functions()
    assert set(tfs) == {"theta/elevator", "q/elevator", "alpha/elevator", "h/elevator", "az/elevator",
                        "V_s/throttle", "phi/aileron", "p/aileron", "beta/aileron", "beta/rudder",
                        "r/rudder", "psi/rudder"}
    # each transfer function is C (sI - A)^-1 B + D of its reduced model, evaluated here with numpy
    for key, tf in tfs.items():
        output, input_ = key.split("/")
        model = models.lateral if input_ in ("aileron", "rudder") else models.longitudinal
        o, i = list(model.output_labels).index(output), list(model.input_labels).index(input_)
        for s in (0.3j, 2.0 + 1.0j, 20j):
            expected = frequency_response(model.A, model.B, model.C, model.D, s)[o, i]
            assert complex(tf(s)) == pytest.approx(complex(expected), rel=1e-7, abs=1e-12), (key, s)


def test_exports(tmp_path, level):
    _, models = level
    data = json.loads(models.to_json())
    assert set(data["models"]) == {"full", "longitudinal", "short_period", "lateral"}
    full = data["models"]["full"]
    assert np.array(full["A"]).shape == (13, 13) and np.array(full["B"]).shape == (13, 8)
    assert {"model", "name", "real", "imag", "wn", "zeta", "wd", "period", "time_constant"} <= set(
        data["modes"][0])
    models.save_mat(tmp_path / "lin.mat")
    mat = loadmat(tmp_path / "lin.mat", squeeze_me=True, struct_as_record=False)
    assert np.array_equal(mat["longmod"].A, np.asarray(models.longitudinal.A))
    assert list(mat["latmod"].StateName) == ["v", "p", "r", "phi", "psi"]
    assert list(mat["linmodel"].InputName)[-1] == "aileron"
    assert list(mat["spmod"].OutputName) == ["alpha", "q", "az"]
    assert mat["TrimCondition"].WindAxesIni[0] == pytest.approx(17.0)


def test_cli_linearize_json_and_plots(tmp_path):
    run = subprocess.run([sys.executable, "-m", "uavtools", "linearize", "UltraStick25e", "--V_s", "17",
                          "--json", "--plot", str(tmp_path)], capture_output=True, text=True, check=True)
    data = json.loads(run.stdout)
    assert data["trim"]["converged"] and "models" in data and data["modes"]
    assert (tmp_path / "poles.png").stat().st_size > 1000
    assert (tmp_path / "bode_theta_over_elevator.png").is_file()
    bad = subprocess.run([sys.executable, "-m", "uavtools", "linearize", "--V_s", "40"],
                         capture_output=True, text=True)
    assert bad.returncode == 3 and len(bad.stderr.strip().splitlines()) == 1
