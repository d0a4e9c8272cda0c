"""Propeller thrust/torque, motor map and the standing start, against the UMN formulas.

T = CT(J) rho n^2 D^4, Q = CP(J) rho n^2 D^5 / (2 pi), J = V/(n D) held in [0, 0.7], CT and CP the
r765 APC 12x6E polynomials (FASER reuses them); Ultra Stick P = 174.46 t^2 + 70.135 t - 4.39 W clipped
to 0..400 W, FASER six times that, clipped to 0..1900 W. Every test runs on both aircraft.
"""

import math

import numpy as np
import pytest

from uavtools.fdm.session import open_fdm

from conftest import ROOT

FT, LBF = 0.3048, 4.4482216152605
W_PER_FTLBF_S = LBF * FT
CT_POLY = [-0.4314, 1.08, -0.896, 0.1089, 0.0604]
CP_POLY = [0.5054, -0.5304, 0.0412, 0.01664, 0.0223]
JSBSIM_TABLE_STEP = 0.0005
#: r765 propulsion numbers (and the project's speed-controller torque limits) of each aircraft
CASES = {
    "UltraStick25e": dict(D=2 * 0.1524, power_poly=[174.46, 70.135, -4.39], power_max=400.0,
                          torque_max=0.5488, omega=(1.0, 1256.0), Jmp=0.00012991, thrust_z=0.046,
                          cruise=17.0, elevator=-0.0966),
    "FASER": dict(D=2 * 0.1778, power_poly=[6 * 174.46, 6 * 70.135, -6 * 4.39], power_max=1900.0,
                  torque_max=1.5, omega=(1.0, 15000 * math.pi / 30), Jmp=0.00041935, thrust_z=0.072,
                  cruise=23.0, elevator=-0.0735),
}


@pytest.fixture(params=sorted(CASES))
def case(request):
    """(FGFDMExec, constants) of each aircraft on the non-rotating planet."""
    return open_fdm(request.param, root=ROOT, planet="flat").fdm, CASES[request.param]
INTEGRATORS = ("simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
               "simulation/integrator/position/rotational",
               "simulation/integrator/position/translational")


def set_airframe(fdm, airspeed_mps, h_m=100.0):
    fdm["ic/h-sl-ft"] = h_m / FT
    fdm["ic/u-fps"] = airspeed_mps / FT
    fdm["ic/v-fps"] = 0.0
    fdm["ic/w-fps"] = 0.0
    fdm.run_ic()


def settle_propeller(fdm, throttle, frames=4000):
    """Spin the propeller to its torque balance with the airframe frozen, then freeze the rpm too."""
    fdm["fcs/throttle-cmd-norm"] = throttle
    saved = {name: fdm[name] for name in INTEGRATORS}
    for name in INTEGRATORS:
        fdm[name] = 0
    for _ in range(frames):
        fdm.run()
    for name, value in saved.items():
        fdm[name] = value
    fdm.suspend_integration()  # rpm frozen: thrust and power below belong to the rpm read
    fdm.run()


def measured(fdm):
    rpm = fdm["propulsion/engine/propeller-rpm"]
    omega = rpm * math.pi / 30.0
    thrust_N = fdm["propulsion/engine/thrust-lbs"] * LBF
    torque_Nm = fdm["propulsion/engine/propeller-power-ftlbps"] * W_PER_FTLBF_S / omega
    return rpm / 60.0, thrust_N, torque_Nm


def expected(n, V, rho, D):
    J = min(max(V / (n * D), 0.0), 0.7)
    thrust = np.polyval(CT_POLY, J) * rho * n * n * D ** 4
    torque = np.polyval(CP_POLY, J) * rho * n * n * D ** 5 / (2 * math.pi)
    return J, thrust, torque


def rho_of(fdm):
    return fdm["atmosphere/rho-slugs_ft3"] * 32.174049 * 0.45359237 / FT ** 3


@pytest.mark.parametrize("airspeed, throttle", [(0.0, 1.0), (5.0, 0.8), (12.0, 0.7), (17.0, 0.6),
                                                (25.0, 0.9), (30.0, 1.0)])
def test_thrust_and_torque_equal_polynomial_formulas(case, airspeed, throttle):
    fdm, K = case
    D = K["D"]
    set_airframe(fdm, airspeed)
    settle_propeller(fdm, throttle)
    n, thrust, torque = measured(fdm)
    J, thrust_expected, torque_expected = expected(n, airspeed, rho_of(fdm), D)
    # linear interpolation of the sampled quartic: |error| <= step^2/8 * max|CT''| on [0, 0.7]
    j = np.linspace(0.0, 0.7, 7001)
    scale = rho_of(fdm) * n * n * D ** 4
    bound_T = JSBSIM_TABLE_STEP ** 2 / 8 * np.max(np.abs(np.polyval(np.polyder(CT_POLY, 2), j))) * scale
    bound_Q = (JSBSIM_TABLE_STEP ** 2 / 8 * np.max(np.abs(np.polyval(np.polyder(CP_POLY, 2), j)))
               * scale * D / (2 * math.pi))
    assert abs(thrust - thrust_expected) <= bound_T + 1e-12 * abs(thrust_expected)
    assert abs(torque - torque_expected) <= bound_Q + 1e-12 * abs(torque_expected)
    # the settled point is the motor's torque balance: P(throttle)/clip(omega, 1, omega_max) = Q
    power = min(max(np.polyval(K["power_poly"], throttle), 0.0), K["power_max"])
    omega = min(max(2 * math.pi * n, K["omega"][0]), K["omega"][1])
    assert torque == pytest.approx(min(power / omega, K["torque_max"]), rel=1e-6)


def test_thrust_at_table_breakpoints_is_exact_to_1e_6(case):
    """At a J on the sampled grid the table holds the polynomial itself."""
    fdm, K = case
    D = K["D"]
    set_airframe(fdm, 12.0)
    settle_propeller(fdm, 0.7)
    n, _, _ = measured(fdm)
    J_grid = round(12.0 / (n * D) / JSBSIM_TABLE_STEP) * JSBSIM_TABLE_STEP
    V = J_grid * n * D   # same rpm (frozen), airspeed moved onto the breakpoint
    set_airframe(fdm, V)
    fdm.run()
    n2, thrust, torque = measured(fdm)
    assert n2 == n
    J, thrust_expected, torque_expected = expected(n, V, rho_of(fdm), D)
    assert J == pytest.approx(J_grid, abs=1e-12)
    assert thrust == pytest.approx(thrust_expected, rel=1e-6)
    assert torque == pytest.approx(torque_expected, rel=1e-6)


def test_advance_ratio_is_held_at_0p7(case):
    fdm, K = case
    D = K["D"]
    set_airframe(fdm, 12.0)
    settle_propeller(fdm, 0.4)
    n, _, _ = measured(fdm)
    V = 0.95 * n * D  # J = 0.95 at the frozen rpm (the propeller never settles above J = 0.7)
    set_airframe(fdm, V)
    fdm.run()
    n2, thrust, torque = measured(fdm)
    assert n2 == n
    rho = rho_of(fdm)
    assert thrust == pytest.approx(np.polyval(CT_POLY, 0.7) * rho * n * n * D ** 4, rel=1e-6)
    assert torque == pytest.approx(np.polyval(CP_POLY, 0.7) * rho * n * n * D ** 5 / (2 * math.pi),
                                   rel=1e-6)


@pytest.mark.parametrize("throttle", [0.0, 0.03, 0.2, 0.559, 0.9, 1.0])
def test_motor_power_follows_the_umn_polynomial(case, throttle):
    fdm, K = case
    set_airframe(fdm, K["cruise"])
    settle_propeller(fdm, 0.6)
    fdm["fcs/throttle-cmd-norm"] = throttle
    fdm.run()  # suspended: rpm stays, the FCS and engine recompute
    omega = fdm["propulsion/engine/propeller-rpm"] * math.pi / 30.0
    power = min(max(np.polyval(K["power_poly"], throttle), 0.0), K["power_max"])
    delivered_W = fdm["propulsion/engine/power-hp"] * 550.0 * W_PER_FTLBF_S
    assert delivered_W == pytest.approx(min(power, K["torque_max"] * omega), rel=1e-9, abs=1e-12)


def test_torque_limit_is_inactive_in_every_steady_state(case):
    """Full throttle, static, sea level: the largest steady torque stays below the ESC limit."""
    fdm, K = case
    set_airframe(fdm, 0.0, h_m=1.0 + 200.0)
    settle_propeller(fdm, 1.0)
    n, _, torque = measured(fdm)
    assert torque < K["torque_max"]
    assert fdm["fcs/motor-torque-nm"] == pytest.approx(torque, rel=1e-6)


def test_reaction_torque_is_plus_motor_torque_about_x_and_gyroscopic_sign(case):
    fdm, K = case
    set_airframe(fdm, K["cruise"])
    settle_propeller(fdm, 0.6)
    omega = fdm["propulsion/engine/propeller-rpm"] * math.pi / 30.0
    L = fdm["moments/l-prop-lbsft"] * LBF * FT
    assert L == pytest.approx(fdm["fcs/motor-torque-nm"], rel=1e-9)
    # UMN gyroscopic term omega_body x (Jmp*Omega, 0, 0): pitching at q gives yaw -(-q*Jmp*Omega)
    fdm["ic/q-rad_sec"] = 0.5
    fdm.run_ic()
    N = fdm["moments/n-prop-lbsft"] * LBF * FT
    M = fdm["moments/m-prop-lbsft"] * LBF * FT
    thrust = fdm["propulsion/engine/thrust-lbs"] * LBF
    H = K["Jmp"] * omega
    assert N == pytest.approx(-0.5 * H, rel=1e-6)   # (p, q, r) x (H, 0, 0) = (0, r H, -q H)
    assert M == pytest.approx(-K["thrust_z"] * thrust, rel=1e-6)  # thrust line above the CG: nose down


@pytest.mark.parametrize("dt", [1.0 / 200.0, 1.0 / 50.0])
def test_standing_start_throttle_step_has_no_nan_and_no_torque_impulse(case, dt):
    fdm, K = case
    fdm.set_dt(dt)
    fdm["ic/h-sl-ft"] = 300.0 / FT
    fdm["ic/u-fps"] = K["cruise"] / FT
    fdm["fcs/direct/elevator-rad"] = K["elevator"]
    fdm.run_ic()
    assert fdm["propulsion/engine/propeller-rpm"] == 0.0
    fdm["fcs/throttle-cmd-norm"] = 0.6
    roll_torque, p = [], []
    for _ in range(int(round(10.0 / dt))):
        fdm.run()
        roll_torque.append(fdm["moments/l-prop-lbsft"] * LBF * FT)
        p.append(fdm["velocities/p-rad_sec"])
    values = np.array([roll_torque, p])
    assert np.all(np.isfinite(values))
    assert np.all(np.isfinite([fdm["velocities/vt-fps"], fdm["position/h-sl-ft"]]))
    assert max(abs(t) for t in roll_torque) <= K["torque_max"] * (1 + 1e-9)
    assert max(abs(x) for x in p) < 1.0
    assert fdm["propulsion/engine/propeller-rpm"] > 5000.0
