"""The DHC-2 Beaver of Delft's FDC toolbox through the toolchain: JSBSim's forces and moments against
the published polynomials and engine formulas (written here from ../shared/reference/beaver.json,
independently of the description), the state derivatives against the textbook equations of
motion, the FDC trims and the FDC linear models."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import uavtools as ut
from uavtools import cli

DEG = math.pi / 180
FT, LBF = 0.3048, 4.4482216152605
KGM3_PER_SLUGFT3 = 32.174049 * 0.45359237 / FT ** 3
S, B, C, MASS = 23.23, 14.63, 1.5875, 2288.231
IX, IY, IZ, JXZ = 5368.39, 6928.93, 11158.75, 117.64

# FDC Aeromod (body axes) and Engmod coefficients, LR-556 / FDC 1.2 tables C.3, C.4
CX = dict(c0=-0.03554, a=0.00292, a2=5.459, a3=-5.162, q=-0.6748, dr=0.03412, df=-0.09447, adf=1.106,
          dpt=0.1161, adpt2=0.1453)
CY = dict(c0=-0.002226, b=-0.7678, p=-0.124, r=0.3666, da=-0.02956, dr=0.1158, dra=0.5238)
CZ = dict(c0=-0.05504, a=-5.578, a3=3.442, q=-2.988, de=-0.398, deb2=-15.93, df=-1.377, adf=-1.261,
          dpt=-0.1563)
CL = dict(c0=0.000591, b=-0.0618, p=-0.5045, r=0.1695, da=-0.09917, dr=0.006934, daa=-0.08269,
          a2dpt=-0.01406)
CM = dict(c0=0.09448, a=-0.6028, a2=-2.14, q=-15.56, de=-1.921, b2=0.6921, r=-0.3118, df=0.4072,
          dpt=-0.07895)
CN = dict(c0=-0.003117, b=0.006719, p=-0.1585, r=-0.1112, da=-0.003872, dr=-0.08265, q=0.1595,
          b3=0.1373, dpt3=-0.003026)


def fdc_forces_moments(V, alpha, beta, p, q, r, de, da, dr, df, n, pz, rho):
    """FDC: body forces (N) and moments about the c.g. (N m) of Aeromod + Engmod, FMdims."""
    P = 0.7355 * (-326.5 + (0.00412 * (pz + 7.4) * (n + 2010) + (408 - 0.0965 * n) * (1 - rho / 1.225)))
    dpt = 0.08696 + 191.18 * P / (0.5 * rho * V ** 3)
    ph, qh, rh = p * B / (2 * V), q * C / V, r * B / (2 * V)
    a, b = alpha, beta
    cx = (CX["c0"] + CX["a"] * a + CX["a2"] * a ** 2 + CX["a3"] * a ** 3 + CX["q"] * qh + CX["dr"] * dr
          + CX["df"] * df + CX["adf"] * a * df + CX["dpt"] * dpt + CX["adpt2"] * a * dpt ** 2)
    cy = (CY["c0"] + CY["b"] * b + CY["p"] * ph + CY["r"] * rh + CY["da"] * da + CY["dr"] * dr
          + CY["dra"] * dr * a)
    cz = (CZ["c0"] + CZ["a"] * a + CZ["a3"] * a ** 3 + CZ["q"] * qh + CZ["de"] * de
          + CZ["deb2"] * de * b ** 2 + CZ["df"] * df + CZ["adf"] * a * df + CZ["dpt"] * dpt)
    cl = (CL["c0"] + CL["b"] * b + CL["p"] * ph + CL["r"] * rh + CL["da"] * da + CL["dr"] * dr
          + CL["daa"] * da * a + CL["a2dpt"] * a ** 2 * dpt)
    cm = (CM["c0"] + CM["a"] * a + CM["a2"] * a ** 2 + CM["q"] * qh + CM["de"] * de + CM["b2"] * b ** 2
          + CM["r"] * rh + CM["df"] * df + CM["dpt"] * dpt)
    cn = (CN["c0"] + CN["b"] * b + CN["p"] * ph + CN["r"] * rh + CN["da"] * da + CN["dr"] * dr
          + CN["q"] * qh + CN["b3"] * b ** 3 + CN["dpt3"] * dpt ** 3)
    qbar = 0.5 * rho * V * V
    return (qbar * S * np.array([cx, cy, cz]), qbar * S * np.array([B * cl, C * cm, B * cn]), P, dpt)


def random_states(count, seed=20261215):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield dict(V=rng.uniform(35.0, 55.0), alpha=rng.uniform(-0.05, 0.25), beta=rng.uniform(-0.2, 0.2),
                   p=rng.uniform(-0.5, 0.5), q=rng.uniform(-0.5, 0.5), r=rng.uniform(-0.5, 0.5),
                   psi=rng.uniform(0, 6.28), theta=rng.uniform(-0.3, 0.3), phi=rng.uniform(-0.8, 0.8),
                   xe=0.0, ye=0.0, H=rng.uniform(10.0, 4000.0)), \
            dict(deltae=rng.uniform(-0.3, 0.3), deltaa=rng.uniform(-0.3, 0.3), deltar=rng.uniform(-0.3, 0.3),
                 deltaf=rng.uniform(0.0, 0.6), n=rng.uniform(1500, 2300), pz=rng.uniform(10, 30))


@pytest.fixture(scope="module")
def beaver():
    return ut.open_plant("Beaver", planet="fdc")


def test_forces_and_moments_equal_the_published_fdc_model_at_320_random_points(beaver):
    fdm = beaver.fdm
    worst_F = worst_M = worst_P = 0.0
    for count, (state, inputs) in enumerate(random_states(320), start=1):
        ut.derivatives(beaver, state, inputs)
        F = np.array([fdm[f"forces/fb{a}-aero-lbs"] for a in "xyz"]) * LBF
        M = np.array([fdm[f"moments/{a}-aero-lbsft"] for a in "lmn"]) * LBF * FT
        rho = fdm["atmosphere/rho-slugs_ft3"] * KGM3_PER_SLUGFT3
        F_fdc, M_fdc, P, dpt = fdc_forces_moments(
            state["V"], state["alpha"], state["beta"], state["p"], state["q"], state["r"],
            inputs["deltae"], inputs["deltaa"], inputs["deltar"], inputs["deltaf"], inputs["n"],
            inputs["pz"], rho)
        worst_F = max(worst_F, np.linalg.norm(F - F_fdc) / np.linalg.norm(F_fdc))
        worst_M = max(worst_M, np.linalg.norm(M - M_fdc) / np.linalg.norm(M_fdc))
        worst_P = max(worst_P, abs(fdm["uavtools/propulsion/dpt"] / dpt - 1.0))
    assert count >= 300
    assert worst_F < 1e-6 and worst_M < 1e-6 and worst_P < 1e-12, (worst_F, worst_M, worst_P)


def test_the_engine_formula_reproduces_the_fdc_check_case():
    """MD_VAL: n 1800 rpm, pz 20 inHg, 35 m/s at sea level: P = 76.2 kW, dpt = 0.642."""
    _, _, P, dpt = fdc_forces_moments(35.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1800.0, 20.0, 1.225)
    assert P == pytest.approx(76.2, abs=0.05) and dpt == pytest.approx(0.642, abs=5e-4)


def test_state_derivatives_equal_the_textbook_equations_of_motion(beaver):
    """Stevens & Lewis wind-axis force equations and the FDC moment equations with Jxz, on FDC's
    flat non-rotating Earth with g = 9.80665 (Re/(Re+H))^2 (``--planet fdc``). JSBSim integrates on
    a sphere: its local frame turns at V/Re, which adds terms of order V^2/Re to the accelerations
    (4.7e-4 m/s^2 at 55 m/s): the tolerances are five times that, in each unit."""
    fdm = beaver.fdm
    for state, inputs in random_states(60, seed=7):
        out = ut.derivatives(beaver, state, inputs)["derivatives"]
        V, a, b, p, q, r = (state[k] for k in ("V", "alpha", "beta", "p", "q", "r"))
        theta, phi = state["theta"], state["phi"]
        rho = fdm["atmosphere/rho-slugs_ft3"] * KGM3_PER_SLUGFT3
        F, M, _, _ = fdc_forces_moments(V, a, b, p, q, r, inputs["deltae"], inputs["deltaa"],
                                        inputs["deltar"], inputs["deltaf"], inputs["n"], inputs["pz"], rho)
        g = 9.80665 * (6371020.0 / (6371020.0 + state["H"])) ** 2
        Fx = F[0] - MASS * g * math.sin(theta)
        Fy = F[1] + MASS * g * math.cos(theta) * math.sin(phi)
        Fz = F[2] + MASS * g * math.cos(theta) * math.cos(phi)
        ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
        Vdot = (Fx * ca * cb + Fy * sb + Fz * sa * cb) / MASS
        alphadot = (-Fx * sa + Fz * ca) / (MASS * V * cb) + q - (p * ca + r * sa) * math.tan(b)
        betadot = (-Fx * ca * sb + Fy * cb - Fz * sa * sb) / (MASS * V) + p * sa - r * ca
        # L = Ix pdot - Jxz (rdot + p q) + (Iz - Iy) q r, etc., solved for pdot, qdot, rdot
        L, Mm, N = M
        A = np.array([[IX, 0.0, -JXZ], [0.0, IY, 0.0], [-JXZ, 0.0, IZ]])
        rhs = np.array([L + JXZ * p * q - (IZ - IY) * q * r, Mm - (IX - IZ) * p * r - JXZ * (p * p - r * r),
                        N - JXZ * q * r - (IY - IX) * p * q])
        pdot, qdot, rdot = np.linalg.solve(A, rhs)
        transport = V * V / 6371020.0
        assert out["Vdot"] == pytest.approx(Vdot, abs=5 * transport)
        assert out["alphadot"] == pytest.approx(alphadot, abs=5 * transport / V)
        assert out["betadot"] == pytest.approx(betadot, abs=5 * transport / V)
        for name, value in (("pdot", pdot), ("qdot", qdot), ("rdot", rdot)):
            assert out[name] == pytest.approx(value, abs=5 * transport / V + 1e-9 * abs(value)), name
        assert out["Hdot"] == pytest.approx(
            V * (ca * cb * math.sin(theta) - sb * math.sin(phi) * math.cos(theta)
                 - sa * cb * math.cos(phi) * math.cos(theta)), abs=1e-9)


# --- trims the FDC way ----------------------------------------------------------------------------------

_MANOEUVRES = {
    "wings level": (ut.straight_and_level(45.0, h=2000.0), {"gamma": 0.0, "phi": 0.0}),
    "climb 3 deg": (ut.climb(45.0, 3 * DEG, h=2000.0), {"gamma": 3 * DEG, "phi": 0.0}),
    "given manifold pressure": ({"V_s": 45.0, "h": 2000.0, "pz": 25.0}, {"phi": 0.0}),
    "coordinated turn": (ut.level_turn(45.0, 3 * DEG, h=2000.0), {"gamma": 0.0, "beta": 0.0}),
    "skidding turn": (ut.skidding_turn(45.0, 3 * DEG, 2 * DEG, h=2000.0), {"gamma": 0.0, "beta": 2 * DEG}),
    "pull-up": (ut.pull_up(45.0, thetadot=2 * DEG, h=2000.0), {"gamma": 0.0, "phi": 0.0}),
    "steady roll": (ut.steady_roll(45.0, phidot=10 * DEG, h=2000.0), {"gamma": 0.0, "phi": 0.0}),
}


@pytest.mark.parametrize("name", list(_MANOEUVRES))
def test_fdc_manoeuvres_trim_and_keep_their_constraints(beaver, name):
    target, constraints = _MANOEUVRES[name]
    result = ut.trim(beaver, target)
    assert result.converged and result.max_residual < 1e-8
    assert result.inputs["n"] == 1800.0                        # prescribed as FDC does
    assert result.state["V_s"] == pytest.approx(45.0, abs=1e-9)
    for field, value in constraints.items():
        assert result.state[field] == pytest.approx(value, abs=1e-9), field
    x = dict(zip(result.state_names, result.x))
    rates = ut.derivatives(beaver, _fdc_state(result), result.inputs)["derivatives"]
    for key in ("Vdot", "alphadot", "betadot", "pdot", "qdot", "rdot"):
        assert abs(rates[key]) < 1e-7, (key, rates[key])
    for rate, field in (("psidot", "psidot"), ("thetadot", "thetadot"), ("phidot", "phidot")):
        if field in target:
            assert rates[rate] == pytest.approx(target[field], abs=1e-9)
    assert x["u"] > 0


def _fdc_state(result) -> dict:
    s = result.state
    return {"V": s["V_s"], "alpha": s["alpha"], "beta": s["beta"], "p": s["p"], "q": s["q"], "r": s["r"],
            "psi": s["psi"], "theta": s["theta"], "phi": s["phi"], "xe": s["Xe"], "ye": s["Ye"], "H": -s["Ze"]}


def test_wings_level_needs_sideslip_aileron_and_rudder(beaver):
    """The slipstream terms (CY0, Cl0, Cn0, dpt^3) make a wings-level trim asymmetric."""
    result = ut.trim(beaver, ut.straight_and_level(45.0, h=2000.0))
    assert abs(result.state["beta"]) > 0.1 * DEG
    assert abs(result.inputs["deltaa"]) > 0.1 * DEG and abs(result.inputs["deltar"]) > 0.1 * DEG


def test_trimmed_elevator_against_airspeed_is_smooth_and_monotonic(beaver):
    speeds = np.arange(35.0, 55.01, 1.0)
    elevator, previous = [], None
    for V in speeds:
        previous = ut.trim(beaver, {"V_s": V, "h": 2000.0, "pz": 22.0}, initial=previous)
        elevator.append(previous.inputs["deltae"])
    de = np.array(elevator)
    assert np.all(np.diff(de) > 0)                 # less nose-up elevator as the speed rises
    second = np.diff(de, 2)
    assert np.max(np.abs(second)) < 0.2 * np.max(np.abs(np.diff(de)))   # no kinks


def test_fdc_linear_models_have_every_mode_named(beaver):
    models = ut.linearize(ut.trim(beaver, ut.straight_and_level(45.0, h=2000.0)))
    assert models.state_set == "fdc"
    assert list(models.full.state_labels) == ["V", "alpha", "beta", "p", "q", "r", "psi", "theta", "phi",
                                              "xe", "ye", "H"]
    assert list(models.symmetric.state_labels) == ["V", "alpha", "q", "theta"]
    assert list(models.asymmetric.state_labels) == ["beta", "p", "r", "phi"]
    assert list(models.symmetric.input_labels) == ["deltae", "pz"]
    assert list(models.asymmetric.input_labels) == ["deltaa", "deltar"]
    names = {(m.model, m.name) for m in models.modes()}
    assert {("symmetric", "short period"), ("symmetric", "phugoid")} <= names
    assert {("asymmetric", "Dutch roll"), ("asymmetric", "roll subsidence"), ("asymmetric", "spiral")} <= names
    assert {n for _, n in names} <= {"short period", "phugoid", "Dutch roll", "roll subsidence", "spiral",
                                     "altitude", "heading", "north position", "east position"}


def test_the_fdc_model_is_the_umn_model_in_other_coordinates(beaver):
    """The full FDC model has the eigenvalues of the full UMN-state model (a change of variables)."""
    result = ut.trim(beaver, ut.straight_and_level(45.0, h=2000.0))
    fdc = np.sort_complex(np.linalg.eigvals(ut.linearize(result).full.A))
    umn = np.sort_complex(np.linalg.eigvals(ut.linearize(result, state_set="umn").full.A))
    # the modes agree to rounding; the repeated zero eigenvalues of heading and position are
    # defective, so rounding moves them by about sqrt(machine epsilon) in either set
    moving = np.abs(umn) > 1e-5
    assert np.allclose(fdc[moving], umn[moving], rtol=1e-9, atol=1e-10)
    assert np.all(np.abs(fdc[~moving]) < 1e-7) and np.sum(~moving) == 3


# --- the command line --------------------------------------------------------------------------------------

def test_cli_trim_with_fdc_input_names(capsys):
    assert cli.main(["trim", "Beaver", "--V_s", "45", "--h", "2000", "--n", "1800", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert list(out["inputs"]) == ["deltae", "deltaa", "deltar", "deltaf", "n", "pz"]
    assert out["inputs"]["n"] == 1800.0 and 10 < out["inputs"]["pz"] < 30
    assert out["state"]["gamma"] == pytest.approx(0.0, abs=1e-12)
    assert cli.main(["trim", "Beaver", "--V_s", "45", "--h", "2000", "--pz", "20", "--json"]) == 0
    held = json.loads(capsys.readouterr().out)
    assert held["inputs"]["pz"] == 20.0 and held["state"]["gamma"] < 0   # less power: it descends


def test_cli_xdot_json_at_a_trim(capsys):
    result = ut.trim("Beaver", ut.straight_and_level(45.0, h=2000.0))
    argv = ["xdot", "Beaver"] + [a for k, v in _fdc_state(result).items() for a in ("--state", f"{k}={v!r}")]
    argv += [a for k, v in result.inputs.items() for a in ("--inputs", f"{k}={v!r}")] + ["--json"]
    assert cli.main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert list(out["derivatives"]) == ["Vdot", "alphadot", "betadot", "pdot", "qdot", "rdot", "psidot",
                                        "thetadot", "phidot", "xedot", "yedot", "Hdot"]
    assert max(abs(out["derivatives"][k]) for k in ("Vdot", "alphadot", "betadot", "pdot", "qdot", "rdot")) < 1e-8
    assert out["derivatives"]["xedot"] == pytest.approx(45.0 * math.cos(result.state["beta"]), rel=1e-6)


def test_xdot_names_what_is_missing(capsys):
    assert cli.main(["xdot", "Beaver", "--state", "V=45"]) == 2
    err = capsys.readouterr().err
    assert "missing: alpha" in err and len(err.strip().splitlines()) == 1


def test_fdc_gravity_planet():
    from uavtools.earth import fdc_planet
    planet = fdc_planet()
    assert planet.surface_gravity_m_s2() == pytest.approx(9.80665, rel=1e-15)
    assert planet.gm_m3_s2 / (planet.equatorial_radius_m + 2000.0) ** 2 == pytest.approx(
        9.80665 * (6371020.0 / 6373020.0) ** 2, rel=1e-15)


# --- FDC's own check case, at sea level (no ground on the fdc planet) ---------------------------------
#: FDC 1.2 manual figs. 10.18-10.19, the ACTRIM check case as printed (5 significant digits; state,
#: inputs and state derivative), transcribed in bantno/moby-dock test/test_beaver_dynamics.cpp
#: (commit 45bd8659); n and pz held, gamma found. It is at H = 0 with the sea-level atmosphere.
FDC_CHECK_STATE = dict(V=35.0, alpha=2.1131e-1, beta=-2.0667e-2, p=0.0, q=0.0, r=0.0, psi=0.0,
                       theta=1.9190e-1, phi=0.0, xe=0.0, ye=0.0, H=0.0)
FDC_CHECK_INPUTS = dict(deltae=-9.3083e-2, deltaa=9.6242e-3, deltar=-4.9506e-2, deltaf=0.0, n=1800.0, pz=20.0)
FDC_CHECK_XDOT = dict(Vdot=-1.8871e-4, alphadot=-1.2348e-5, betadot=4.6356e-4, pdot=-2.5027e-5,
                      qdot=-2.0660e-5, rdot=-5.2604e-5, yedot=-7.2330e-1, Hdot=-6.7909e-1)


def _half_digit(value: float, digits: int = 5) -> float:
    """Half a unit in the last of ``digits`` significant digits of a printed number (0 is exact)."""
    return 0.0 if value == 0.0 else 0.5 * 10.0 ** (math.floor(math.log10(abs(value))) - digits + 1)


def _fdc_xdot(beaver, state, inputs):
    return ut.derivatives(beaver, state, inputs, state_set="fdc")["derivatives"]


#: the sideslip rate an independent implementation of the same published model gets at the printed
#: point (bantno/moby-dock documentation/beaver_validation.md, 4 digits): 3.3e-6 rad/s off FDC's,
#: 16 times the printout's precision, as ours; the reference lists an unexplained "check-case
#: rudder" discrepancy (../shared/reference/beaver.json)
INDEPENDENT_CHECK_BETADOT = 4.669e-4


def test_xdot_reproduces_fdc_s_sea_level_check_case_to_its_print_precision(beaver):
    """At FDC's printed state and inputs (H = 0: the fdc planet has no ground, so the gear does not
    touch the sea) every printed derivative but the sideslip rate is reproduced within what the
    printout's 5 digits leave open: half a unit of each printed input's last digit carried through
    the derivatives' sensitivities (finite differences), plus half a unit of the printed
    derivative's own. The sideslip rate is 3.3e-6 rad/s off FDC's (16 times that precision) and
    equals an independent implementation's to its 4 digits."""
    ours = _fdc_xdot(beaver, FDC_CHECK_STATE, FDC_CHECK_INPUTS)
    slack = _print_slack(beaver, FDC_CHECK_STATE, FDC_CHECK_INPUTS, ours)
    for name, printed in FDC_CHECK_XDOT.items():
        if name == "betadot":
            assert abs(ours[name] - INDEPENDENT_CHECK_BETADOT) <= _half_digit(INDEPENDENT_CHECK_BETADOT, 4)
            assert 10 * slack[name] < abs(ours[name] - printed) < 20 * slack[name]
            continue
        assert abs(ours[name] - printed) <= slack[name], (name, ours[name], printed, slack[name])
    assert ours["qdot"] == pytest.approx(FDC_CHECK_XDOT["qdot"], abs=5e-6)     # not trivially loose
    assert ours["xedot"] == pytest.approx(35.0 * math.cos(FDC_CHECK_STATE["beta"]) * math.cos(
        FDC_CHECK_STATE["theta"] - FDC_CHECK_STATE["alpha"]), rel=1e-3)


def test_cli_xdot_at_fdc_s_check_case_at_h_0(capsys):
    """``uavtools xdot Beaver --planet fdc --state H=0 ...``: no ground, so pitch acceleration is
    FDC's (before, the gear stood on JSBSim's runway: qdot -21 rad/s^2)."""
    argv = ["xdot", "Beaver", "--planet", "fdc", "--json"]
    argv += [a for k, v in FDC_CHECK_STATE.items() for a in ("--state", f"{k}={v!r}")]
    argv += [a for k, v in FDC_CHECK_INPUTS.items() for a in ("--inputs", f"{k}={v!r}")]
    assert cli.main(argv) == 0
    out = json.loads(capsys.readouterr().out)["derivatives"]
    assert abs(out["qdot"] - FDC_CHECK_XDOT["qdot"]) < 5e-6 and abs(out["Vdot"] - FDC_CHECK_XDOT["Vdot"]) < 5e-6


def _print_slack(beaver, state, inputs, ours):
    """Per printed derivative: half a unit of each printed state's and input's last digit carried
    through the derivatives (finite differences), plus half a unit of its own last digit."""
    slack = {name: _half_digit(value) for name, value in FDC_CHECK_XDOT.items()}
    for values, given in ((state, "state"), (inputs, "inputs")):
        for key, value in values.items():
            half = _half_digit(value)
            if half == 0.0:
                continue
            moved = dict(values, **{key: value + half})
            shifted = _fdc_xdot(beaver, moved if given == "state" else state,
                                moved if given == "inputs" else inputs)
            for name in slack:
                slack[name] += abs(shifted[name] - ours[name])
    return slack


def test_trim_at_h_0_recovers_fdc_s_check_case(beaver, capsys):
    """``uavtools trim Beaver --planet fdc --V_s 35 --h 0 --n 1800 --pz 20`` (FDC's ACTRIM: n and pz
    held, gamma found) lands where FDC's own model has its equilibrium near the printed point.
    FDC's trim stopped at derivatives up to 4.6e-4 rad/s (its printout): solving, with this model,
    for the point where its derivatives have moved by minus FDC's printed ones gives that
    equilibrium (FDC's model being this one plus what the check case leaves between them); the trim
    is within the printout's precision, and the measured sideslip-rate difference, carried through
    the inverse Jacobian. The issue's command (gamma given, pz free) finds pz = 20."""
    argv = ["trim", "Beaver", "--planet", "fdc", "--V_s", "35", "--h", "0", "--n", "1800", "--pz", "20", "--json"]
    assert cli.main(argv) == 0
    trim = json.loads(capsys.readouterr().out)
    unknowns = ("alpha", "beta", "theta", "deltae", "deltaa", "deltar")
    rows = ("Vdot", "alphadot", "betadot", "pdot", "qdot", "rdot")

    def residual(x):
        values = dict(zip(unknowns, x))
        state = dict(FDC_CHECK_STATE, **{k: values[k] for k in ("alpha", "beta", "theta")})
        inputs = dict(FDC_CHECK_INPUTS, **{k: values[k] for k in ("deltae", "deltaa", "deltar")})
        xdot = _fdc_xdot(beaver, state, inputs)
        return np.array([xdot[r] for r in rows])

    def jacobian(x):
        base = residual(x)
        return np.column_stack([(residual(x + 1e-7 * np.eye(6)[i]) - base) / 1e-7 for i in range(6)])

    printed = np.array([{**FDC_CHECK_STATE, **FDC_CHECK_INPUTS}[k] for k in unknowns])
    ours_at_printed = residual(printed)
    goal = ours_at_printed - np.array([FDC_CHECK_XDOT[r] for r in rows])   # FDC's equilibrium, here
    x = printed.copy()
    for _ in range(8):                                                     # Newton, to convergence
        x = x - np.linalg.solve(jacobian(x), residual(x) - goal)
    assert np.max(np.abs(residual(x) - goal)) < 1e-10
    slack = _print_slack(beaver, FDC_CHECK_STATE, FDC_CHECK_INPUTS,
                         _fdc_xdot(beaver, FDC_CHECK_STATE, FDC_CHECK_INPUTS))
    slack["betadot"] = abs(ours_at_printed[2] - FDC_CHECK_XDOT["betadot"])   # measured, not print
    bound = np.abs(np.linalg.inv(jacobian(x))) @ np.array([slack[r] for r in rows])
    found = np.array([trim["state"][k] if k in trim["state"] else trim["inputs"][k] for k in unknowns])
    assert np.all(np.abs(found - x) <= bound), (found - x, bound)
    # FDC's printed point itself is not converged: it lies outside the bound in alpha, beta and the
    # lateral surfaces (the trim's agreement is with FDC's equilibrium, not with its printout)
    assert np.all((np.abs(found - printed) > bound)[[0, 1, 4, 5]])
    assert trim["state"]["h"] == pytest.approx(0.0, abs=1e-6)
    gamma = trim["state"]["gamma"]
    assert cli.main(["trim", "Beaver", "--planet", "fdc", "--V_s", "35", "--h", "0", "--n", "1800",
                     "--gamma", repr(gamma), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["inputs"]["pz"] == pytest.approx(20.0, abs=1e-6)


def test_the_fdc_planet_has_no_ground_to_stop_a_run():
    """From the check case's trim at H = 0 (descending at 1.1 deg) the Beaver flies on below sea
    level as in FDC: no gear reaction, no ground stop; h is the height above sea level. On the
    flat planet the check case's state a metre up has the gear in the ground (JSBSim's derivatives
    there are not numbers: one clear error), and a trim there finds none, in one clear error."""
    trim = ut.trim("Beaver", {"V_s": 35.0, "h": 0.0, "n": 1800.0, "pz": 20.0}, planet="fdc")
    log = ut.simulate(trim=trim, duration=3.0, sensors=None, actuators=None)
    assert log.status == "completed" and log["h"][-1] < -1.5
    assert log["h"][-1] == pytest.approx(3.0 * 35.0 * math.sin(trim.state["gamma"]), rel=0.05)
    assert "sea level" in log.descriptions["h"]
    with pytest.raises(ut.InputError, match="at h = 1 m the gear is in the ground"):
        ut.derivatives("Beaver", dict(FDC_CHECK_STATE, H=1.0), FDC_CHECK_INPUTS, state_set="fdc")
    with pytest.raises(ut.TrimError, match="no trim of Beaver"):
        ut.trim("Beaver", {"V_s": 35.0, "h": 1.0, "n": 1800.0, "pz": 20.0})
