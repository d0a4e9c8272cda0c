"""JSBSim's aerodynamic forces and moments equal the UMN Ultra Stick 25e equations.

The expectation is written here from the published r765 numbers and the UMN formulas
(UltraStick25e_Aero_Lib.mdl), independently of the description file and the generator.
"""

import math

import numpy as np
import pytest

from conftest import write_flight_state

FT, LBF = 0.3048, 4.4482216152605
S, B, C = 0.3097, 1.27, 0.25
ARM_BODY = np.array([0.2175 - 0.222, 0.0, 0.046 - 0.046])   # AeroCenter - rCG, body axes (x fwd)
CL_ = dict(zero=0.1086, alpha=4.58, dflap=0.74, dail=0.4751, delev=0.0983, q=6.1639, minD=0.23)
CD_ = dict(min=0.0434, dflap=0.1467, delev=0.0135, dail=0.0302, drud=0.0303, osw=0.75)
CY_ = dict(beta=-0.4889, dail=0.0, drud=0.1913, p=-0.0375, r=0.15)
Cl_ = dict(beta=-0.0545, dail=-0.1646, dflap=-0.0692, drud=0.0115, p=-0.4496, r=0.1086)
Cm_ = dict(zero=-0.0278, alpha=-0.723, dflap=0.0467, dail=0.0467, delev=-0.8488, q=-13.5664)
Cn_ = dict(beta=0.0723, dflap=0.0214, dail=0.0574, drud=-0.1811, p=0.118, r=-0.1833)


def umn_forces_moments(uvw, pqr, surf, rho):
    """UMN model: body-axis aero force (N) and moment about the CG (N m)."""
    u, v, w = uvw
    V = math.sqrt(u * u + v * v + w * w)
    alpha, beta = math.atan2(w, u), math.asin(v / V)
    p, q, r = pqr
    ph, qh, rh = p * B / (2 * V), q * C / (2 * V), r * B / (2 * V)
    de, dr, daL, daR, dfL, dfR = (surf[k] for k in ("de", "dr", "daL", "daR", "dfL", "dfR"))
    CL = (CL_["zero"] + CL_["alpha"] * alpha + CL_["q"] * qh + CL_["delev"] * de
          + CL_["dail"] / 2 * (daL + daR) + CL_["dflap"] / 2 * (dfL + dfR))
    AR = B * B / S
    CD = (CD_["min"] + (CL - CL_["minD"]) ** 2 / (math.pi * AR * CD_["osw"])
          + abs(CD_["delev"] * de) + abs(CD_["drud"] * dr) + abs(CD_["dail"] / 2 * daL)
          + abs(CD_["dail"] / 2 * daR) + abs(CD_["dflap"] / 2 * dfL) + abs(CD_["dflap"] / 2 * dfR))
    CY = (CY_["beta"] * beta + CY_["dail"] / 2 * (daL - daR) + CY_["drud"] * dr
          + CY_["p"] * ph + CY_["r"] * rh)
    Cl = (Cl_["beta"] * beta + Cl_["drud"] * dr + Cl_["dail"] / 2 * (daR - daL)
          + Cl_["dflap"] / 2 * (dfR - dfL) + Cl_["p"] * ph + Cl_["r"] * rh)
    Cm = (Cm_["zero"] + Cm_["alpha"] * alpha + Cm_["delev"] * de + Cm_["dflap"] / 2 * (dfL + dfR)
          + Cm_["dail"] / 2 * (daL + daR) + Cm_["q"] * qh)
    Cn = (Cn_["beta"] * beta + Cn_["drud"] * dr + Cn_["dail"] / 2 * (daR - daL)
          + Cn_["dflap"] / 2 * (dfR - dfL) + Cn_["p"] * ph + Cn_["r"] * rh)
    qbar = 0.5 * rho * V * V
    F_wind = qbar * S * np.array([-CD, CY, -CL])
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    C_bw = np.array([[ca * cb, -ca * sb, -sa], [sb, cb, 0.0], [sa * cb, -sa * sb, ca]])
    F_body = C_bw @ F_wind
    M_body = qbar * S * np.array([B * Cl, C * Cm, B * Cn]) + np.cross(ARM_BODY, F_body)
    return F_body, M_body


def random_points(n, seed=20261214):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        V = rng.uniform(10.0, 35.0)
        alpha, beta = rng.uniform(-0.15, 0.3), rng.uniform(-0.3, 0.3)
        uvw = V * np.array([math.cos(alpha) * math.cos(beta), math.sin(beta),
                            math.sin(alpha) * math.cos(beta)])
        pqr = rng.uniform(-2.0, 2.0, 3)
        turb = rng.uniform(-0.5, 0.5, 3)
        surf = dict(zip(("de", "dr", "daL", "daR", "dfL", "dfR"), rng.uniform(-0.4363, 0.4363, 6)))
        euler = rng.uniform([-1.0, -0.5, 0.0], [1.0, 0.5, 6.28])
        h = rng.uniform(10.0, 2000.0)
        yield uvw, pqr, turb, surf, euler, h


def jsbsim_forces_moments(fdm, uvw, pqr, turb, surf, euler, h):
    write_flight_state(fdm, uvw, pqr, surf, h, euler, turb)
    F = np.array([fdm[f"forces/fb{a}-aero-lbs"] for a in "xyz"]) * LBF
    M = np.array([fdm[f"moments/{a}-aero-lbsft"] for a in "lmn"]) * LBF * FT
    rho = fdm["atmosphere/rho-slugs_ft3"] * 32.174049 * 0.45359237 / FT ** 3  # slug/ft^3 -> kg/m^3
    return F, M, rho


def test_aero_forces_and_moments_match_umn_equations_at_300_random_points(ultrastick):
    fdm = ultrastick.fdm
    worst_F = worst_M = 0.0
    count = 0
    for uvw, pqr, turb, surf, euler, h in random_points(320):
        F, M, rho = jsbsim_forces_moments(fdm, uvw, pqr, turb, surf, euler, h)
        F_umn, M_umn = umn_forces_moments(uvw, pqr + turb, surf, rho)
        worst_F = max(worst_F, np.linalg.norm(F - F_umn) / np.linalg.norm(F_umn))
        worst_M = max(worst_M, np.linalg.norm(M - M_umn) / np.linalg.norm(M_umn))
        count += 1
    assert count >= 300
    assert worst_F < 1e-6, f"force relative error {worst_F:.2e}"
    assert worst_M < 1e-6, f"moment relative error {worst_M:.2e}"


def test_side_force_is_positive_toward_the_right_wing_for_positive_rudder(ultrastick):
    # UMN: CY.drud > 0 and the physical side force is +qbar S CY (the block outputs -CY)
    fdm = ultrastick.fdm
    base = dict(de=0.0, dr=0.0, daL=0.0, daR=0.0, dfL=0.0, dfR=0.0)
    args = (np.array([17.0, 0.0, 0.0]), np.zeros(3), np.zeros(3))
    F0, _, _ = jsbsim_forces_moments(fdm, *args, base, np.zeros(3), 100.0)
    F1, M1, _ = jsbsim_forces_moments(fdm, *args, dict(base, dr=0.1), np.zeros(3), 100.0)
    assert F1[1] - F0[1] > 0.0
    assert M1[2] < 0.0  # Cn.drud < 0: positive rudder (trailing edge left) yaws the nose left


@pytest.mark.parametrize("command, left_sign, right_sign", [(1.0, 1, -1), (-1.0, -1, 1)])
def test_normalised_aileron_command_follows_jsbsim_convention(ultrastick, command, left_sign,
                                                               right_sign):
    # JSBSim/FlightGear: aileron-cmd-norm +1 rolls right; UMN: left TED = +, da = (r - l)/2
    fdm = ultrastick.fdm
    fdm["ic/h-sl-ft"] = 300.0
    fdm["ic/u-fps"] = 17.0 / FT
    fdm["fcs/aileron-cmd-norm"] = command
    fdm.set_trim_status(True)
    fdm.run_ic()
    fdm.set_trim_status(False)
    left, right = fdm["fcs/left-aileron-pos-rad"], fdm["fcs/right-aileron-pos-rad"]
    assert left == pytest.approx(left_sign * 0.4363323129985824, rel=1e-12)
    assert right == pytest.approx(right_sign * 0.4363323129985824, rel=1e-12)
    assert np.sign(fdm["moments/l-aero-lbsft"]) == np.sign(command)


def test_combined_aileron_input_maps_to_minus_left_plus_right(ultrastick):
    fdm = ultrastick.fdm
    fdm["ic/h-sl-ft"] = 300.0
    fdm["ic/u-fps"] = 17.0 / FT
    fdm["fcs/direct/aileron-rad"] = 0.1
    fdm.run_ic()
    assert fdm["fcs/left-aileron-pos-rad"] == pytest.approx(-0.1, abs=1e-15)
    assert fdm["fcs/right-aileron-pos-rad"] == pytest.approx(0.1, abs=1e-15)
    assert fdm["moments/l-aero-lbsft"] < 0.0  # Cl.dail < 0: positive da rolls left
