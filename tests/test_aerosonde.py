"""The Aerosonde (AeroSim sample model) and the derivative-table / DATCOM import path.

The expectations are written here independently of the package: the AeroSim equations and numbers
(aerosondecfg.m, as ../shared/reference/aerosonde.json gives them), the bilinear table look-up of
scipy, the linear interpolation of the mass properties, the Rauf et al. (2011) Table I numbers.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from uavtools.describe.datcom import DatcomError, parse_datcom
from uavtools.describe.derivatives import (
    DERIVATIVES,
    DerivativeTableError,
    parse_derivative_table,
    read_derivative_table,
)
from uavtools.describe.importer import DescriptionImportError, import_datcom, import_derivatives
from uavtools.describe.loader import DescriptionError, load_builtin, loads_description
from uavtools.errors import InputError
from uavtools.fdm import open_plant
from uavtools.fdm import properties as P
from uavtools.fdm.units import (
    KG_PER_SLUG,
    KGM2_PER_SLUGFT2,
    M_PER_FT,
    M_PER_IN,
    N_PER_LBF,
    NM_PER_LBFFT,
    PA_PER_PSF,
    W_PER_HP,
)
from uavtools.generate import build
from uavtools.linearization import linearize
from uavtools.trimming import trim

from conftest import PROJECT, ROOT

EXAMPLES = PROJECT / "examples"

# --- AeroSim aerosondecfg.m (Revision 1.0, 05/13/2002) -------------------------------------------------
S, B, C = 0.55, 2.8956, 0.189941
R_AC = np.array([0.1425, 0.0, 0.0])
LIFT = dict(CL0=0.23, CLa=5.6106, CLdf=0.74, CLde=0.13, CLalphadot=1.9724, CLq=7.9543)
DRAG = dict(CLmind=0.23, CDmin=0.0434, CDdf=0.1467, CDde=0.0135, CDda=0.0302, CDdr=0.0303, osw=0.75)
SIDE = dict(CYbeta=-0.83, CYda=-0.075, CYdr=0.1914, CYp=0.0, CYr=0.0)
PITCH = dict(Cm0=0.135, Cma=-2.7397, Cmdf=0.0467, Cmde=-0.9918, Cmalphadot=-10.3796, Cmq=-38.2067)
ROLL = dict(Clbeta=-0.13, Clda=-0.1695, Cldr=0.0024, Clp=-0.5051, Clr=0.2519)
YAW = dict(Cnbeta=0.0726, Cnda=0.0108, Cndr=-0.0693, Cnp=-0.069, Cnr=-0.0946)
M_EMPTY, M_GROSS = 8.5, 13.5
CG_EMPTY, CG_GROSS = np.array([0.156, 0.0, 0.079]), np.array([0.159, 0.0, 0.09])
J_EMPTY, J_GROSS = np.array([0.7795, 1.122, 1.752, 0.1211]), np.array([0.8244, 1.135, 1.759, 0.1204])
RPM = [1500, 2100, 2800, 3500, 4500, 5100, 5500, 6000, 7000]
MAP_KPA = [60, 70, 80, 90, 92, 94, 96, 98, 100]
POWER_W = [[18.85, 47.12, 65.97, 67.54, 69.12, 67.54, 67.54, 69.12, 86.39],
           [59.38, 98.96, 127.55, 149.54, 151.74, 160.54, 178.13, 200.12, 224.31],
           [93.83, 149.54, 187.66, 237.5, 249.23, 255.1, 307.88, 366.52, 398.77],
           [109.96, 161.27, 245.57, 307.88, 326.2, 351.86, 421.5, 491.14, 531.45],
           [164.93, 245.04, 339.29, 438.25, 447.68, 494.8, 565.49, 673.87, 772.83],
           [181.58, 245.67, 389.87, 496.69, 528.73, 571.46, 662.25, 822.47, 993.37],
           [184.31, 293.74, 403.17, 535.64, 570.2, 622.04, 748.75, 956.09, 1059.76],
           [163.36, 276.46, 420.97, 565.49, 609.47, 691.15, 860.8, 1130.97, 1193.81],
           [124.62, 249.23, 417.83, 586.43, 645.07, 762.36, 996.93, 1246.17, 1429.42]]
FUEL_G_H = [[31, 32, 46, 53, 55, 57, 65, 73, 82], [40, 44, 54, 69, 74, 80, 92, 103, 111],
            [50, 63, 69, 92, 95, 98, 126, 145, 153], [66, 75, 87, 110, 117, 127, 150, 175, 190],
            [83, 98, 115, 143, 148, 162, 191, 232, 246], [93, 102, 130, 159, 167, 182, 208, 260, 310],
            [100, 118, 137, 169, 178, 190, 232, 287, 313], [104, 126, 151, 184, 191, 206, 253, 326, 337],
            [123, 144, 174, 210, 217, 244, 321, 400, 408]]
P_SL, T_SL = 102300.0, 291.15
J_TABLE = [-1, 0, 0.1, 0.2, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.2, 2]
CT_TABLE = [0.0492, 0.0286, 0.0266, 0.0232, 0.0343, 0.034, 0.0372, 0.0314, 0.0254, 0.0117, -0.005,
            -0.0156, -0.0203, -0.0295, -0.04, -0.1115]
R_PROP = 0.254
#: Rauf et al. (2011), Table I, per rad as printed
RAUF = dict(CL0=0.293, CLa=4.2781, CLde=0.2554, CLalphadot=1.059, CLq=7.6, CDmin=0.03267, CDde=0.0049,
            CDda=0.01, CYbeta=-0.0571, CYda=0.0, CYp=-0.04321, CYr=0.08954673, Cm0=0.00464,
            Cma=-2.3465987, Cmde=-0.6535653, Cmalphadot=-2.71, Cmq=-11.3297, Clbeta=-0.05324,
            Clda=-0.21567, Clp=-0.45199, Clr=0.042, Cnbeta=0.034845, Cnda=-0.01, Cndr=-0.0519,
            Cnp=-0.0395, Cnr=-0.0447773)


def aerosim_coefficients(alpha, beta, V, p, q, r, alphadot, de, da, dr, df):
    """AeroSim's aerodynamic coefficients (all per rad; c/(2V) on alphadot and q, b/(2V) on p, r)."""
    qh, ah, ph, rh = q * C / (2 * V), alphadot * C / (2 * V), p * B / (2 * V), r * B / (2 * V)
    L, D, Y, R, M, N = LIFT, DRAG, SIDE, ROLL, PITCH, YAW
    CL = L["CL0"] + L["CLa"] * alpha + L["CLdf"] * df + L["CLde"] * de + L["CLalphadot"] * ah + L["CLq"] * qh
    AR = B * B / S
    CD = (D["CDmin"] + (CL - D["CLmind"]) ** 2 / (math.pi * D["osw"] * AR) + D["CDdf"] * abs(df)
          + D["CDde"] * abs(de) + D["CDda"] * abs(da) + D["CDdr"] * abs(dr))
    CY = Y["CYbeta"] * beta + Y["CYda"] * da + Y["CYdr"] * dr + Y["CYp"] * ph + Y["CYr"] * rh
    Cl = R["Clbeta"] * beta + R["Clda"] * da + R["Cldr"] * dr + R["Clp"] * ph + R["Clr"] * rh
    Cm = M["Cm0"] + M["Cma"] * alpha + M["Cmdf"] * df + M["Cmde"] * de + M["Cmalphadot"] * ah + M["Cmq"] * qh
    Cn = N["Cnbeta"] * beta + N["Cnda"] * da + N["Cndr"] * dr + N["Cnp"] * ph + N["Cnr"] * rh
    return CL, CD, CY, Cl, Cm, Cn


def wind_to_body(alpha, beta):
    """Stevens & Lewis: body = T wind (x along the air velocity)."""
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    return np.array([[ca * cb, -ca * sb, -sa], [sb, cb, 0.0], [sa * cb, -sa * sb, ca]])


def mass_properties(fuel_kg):
    """AeroSim: linear in the fuel between empty (0 kg) and gross (5 kg)."""
    k = fuel_kg / (M_GROSS - M_EMPTY)
    return (M_EMPTY + fuel_kg, CG_EMPTY + k * (CG_GROSS - CG_EMPTY), J_EMPTY + k * (J_GROSS - J_EMPTY))


@pytest.fixture(scope="module")
def plant():
    return open_plant("Aerosonde", ROOT, fuel_kg=2.0)


def _state(u, v, w, p, q, r, h, omega, phi=0.0, theta=0.0):
    return [phi, theta, 0.0, p, q, r, u, v, w, 0.0, 0.0, -h, omega]


def _inputs(plant, **values):
    return plant.input_vector(values)


# --- the aircraft: aerodynamics ---------------------------------------------------------------------------
def test_jsbsim_forces_and_moments_equal_the_aerosim_equations_at_random_states(plant):
    rng = np.random.default_rng(19)
    f = plant.fdm
    worst_force = worst_moment = 0.0
    for _ in range(320):
        V = rng.uniform(15.0, 50.0)
        alpha, beta = rng.uniform(-0.1, 0.3), rng.uniform(-0.5, 0.5)
        u, v, w = V * math.cos(alpha) * math.cos(beta), V * math.sin(beta), V * math.sin(alpha) * math.cos(beta)
        p, q, r = rng.uniform(-1.0, 1.0, 3)
        de, da, dr = rng.uniform(-0.6, 0.6, 3)
        df = rng.uniform(0.0, 0.6)
        fuel = rng.uniform(0.0, 5.0)
        alphadot = rng.uniform(-1.0, 1.0)
        plant.set_fuel_mass_kg(fuel)
        x = _state(u, v, w, p, q, r, rng.uniform(50.0, 2000.0), 400.0,
                   rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3))
        plant.evaluate(x, _inputs(plant, elevator=de, aileron=da, rudder=dr, flap=df, throttle=0.7))
        f[P.ALPHADOT_SET_RAD_S] = alphadot
        plant.run_ic()
        assert f["aero/alpha-rad"] == pytest.approx(alpha, abs=1e-12)
        qbar = 0.5 * f["atmosphere/rho-slugs_ft3"] * KG_PER_SLUG / M_PER_FT ** 3 * V * V
        CL, CD, CY, Cl, Cm, Cn = aerosim_coefficients(alpha, beta, V, p, q, r, alphadot, de, da, dr, df)
        force_body = wind_to_body(alpha, beta) @ (qbar * S * np.array([-CD, CY, -CL]))
        _, cg, _ = mass_properties(fuel)
        moment_cg = qbar * S * np.array([B * Cl, C * Cm, B * Cn]) + np.cross(R_AC - cg, force_body)
        jsb_force = np.array([f[n] for n in P.AERO_FORCE_LBS]) * N_PER_LBF
        jsb_moment = np.array([f[n] for n in ("moments/l-aero-lbsft", "moments/m-aero-lbsft",
                                               "moments/n-aero-lbsft")]) * NM_PER_LBFFT
        worst_force = max(worst_force, np.linalg.norm(jsb_force - force_body) / np.linalg.norm(force_body))
        worst_moment = max(worst_moment, np.linalg.norm(jsb_moment - moment_cg) / np.linalg.norm(moment_cg))
    plant.set_fuel_mass_kg(2.0)
    assert worst_force < 1e-6 and worst_moment < 1e-6, (worst_force, worst_moment)


def test_the_plant_solves_the_implicit_alphadot_equation(plant):
    """The alphadot the terms use is the one the state derivatives it gives imply."""
    rng = np.random.default_rng(7)
    f = plant.fdm
    for _ in range(40):
        V, alpha = rng.uniform(18.0, 40.0), rng.uniform(-0.05, 0.25)
        x = _state(V * math.cos(alpha), 0.0, V * math.sin(alpha), 0.0, rng.uniform(-1, 1), 0.0, 300.0, 450.0)
        xdot, _ = plant.evaluate(x, _inputs(plant, elevator=rng.uniform(-0.4, 0.4), throttle=0.7))
        u, w, udot, wdot = x[6], x[8], xdot[6], xdot[8]
        implied = (u * wdot - w * udot) / (u * u + w * w)
        assert f[P.ALPHADOT_USED_RAD_S] == pytest.approx(implied, rel=1e-12, abs=1e-14)
        assert abs(implied) > 1e-3                     # the terms are exercised


# --- the aircraft: engine, propeller, fuel ------------------------------------------------------------------
def test_engine_power_fuel_flow_and_thrust_equal_the_tables(plant):
    power = RegularGridInterpolator((RPM, MAP_KPA), np.array(POWER_W))
    flow = RegularGridInterpolator((RPM, MAP_KPA), np.array(FUEL_G_H, dtype=float))
    thrust = RegularGridInterpolator((J_TABLE,), np.array(CT_TABLE))
    rng = np.random.default_rng(3)
    f = plant.fdm
    engine = load_builtin("Aerosonde").propulsion.engine
    for _ in range(60):
        rpm, throttle, V, h = rng.uniform(1600, 6900), rng.uniform(0.0, 1.0), rng.uniform(15, 40), rng.uniform(0, 3000)
        plant.evaluate(_state(V, 0.0, 0.0, 0.0, 0.0, 0.0, h, rpm * math.pi / 30), _inputs(plant, throttle=throttle))
        p_pa, t_k = f["atmosphere/P-psf"] * PA_PER_PSF, f["atmosphere/T-R"] * 5 / 9
        map_kpa = 60.0 + 40.0 * throttle                     # the project's AeroSim intake
        correction = (p_pa / P_SL) * math.sqrt(T_SL / t_k)  # density correction to the reference
        assert f[P.ENGINE_POWER_HP] * W_PER_HP == pytest.approx(power([rpm, map_kpa])[0] * correction, rel=1e-9)
        assert f[P.ENGINE_FUEL_FLOW_GPH] == pytest.approx(flow([rpm, map_kpa])[0] * correction, rel=1e-9)
        # the description's own engine model (Python) agrees with the generated one (JSBSim)
        assert engine.shaft_power_W(rpm, throttle, p_pa, t_k) == pytest.approx(
            f[P.ENGINE_POWER_HP] * W_PER_HP, rel=1e-9)
        assert engine.fuel_flow_kg_s(rpm, throttle, p_pa, t_k) == pytest.approx(
            f[P.ENGINE_FUEL_FLOW_GPH] / 3.6e6, rel=1e-9)
        n = rpm / 60.0
        J = min(V / (n * 2 * R_PROP), J_TABLE[-1])       # the table's ends are held
        # T = CT rho n^2 D^4 in JSBSim's units (slug, ft, s: lbf), whose slug is 1.4e-8 off lbf s^2/ft
        expected_lbf = thrust([J])[0] * f["atmosphere/rho-slugs_ft3"] * n * n * (2 * R_PROP / M_PER_FT) ** 4
        assert f["propulsion/engine/thrust-lbs"] == pytest.approx(expected_lbf, rel=1e-12)


def test_below_the_tables_the_engine_keeps_the_torque_and_fuel_per_revolution_of_the_lowest_speed(plant):
    f = plant.fdm
    torque, flow = [], []
    speeds = (0.5, 300.0, 900.0, 1499.0)
    for rpm in speeds:
        plant.evaluate(_state(20.0, 0, 0, 0, 0, 0, 200.0, rpm * math.pi / 30), _inputs(plant, throttle=0.8))
        torque.append(f[P.ENGINE_TORQUE_NM])
        flow.append(f[P.ENGINE_FUEL_FLOW_GPH])
    map_kpa = 60.0 + 40.0 * 0.8
    table = RegularGridInterpolator((RPM, MAP_KPA), np.array(POWER_W))([1500, map_kpa])[0]
    fuel = RegularGridInterpolator((RPM, MAP_KPA), np.array(FUEL_G_H, dtype=float))([1500, map_kpa])[0]
    correction = f["atmosphere/P-psf"] * PA_PER_PSF / P_SL * math.sqrt(T_SL / (f["atmosphere/T-R"] * 5 / 9))
    assert torque == pytest.approx([table * correction / (1500 * math.pi / 30)] * 4, rel=1e-12)
    assert flow == pytest.approx([fuel * correction * rpm / 1500 for rpm in speeds], rel=1e-12)


@pytest.mark.parametrize("fuel_kg", [0.0, 1.3, 2.0, 3.7, 5.0])
def test_mass_cg_and_inertia_follow_the_fuel(plant, fuel_kg):
    plant.set_fuel_mass_kg(fuel_kg)
    f = plant.fdm
    mass, cg, J = mass_properties(fuel_kg)
    assert f["inertia/mass-slugs"] * KG_PER_SLUG == pytest.approx(mass, rel=1e-12)
    jsb_cg = np.array([-f["inertia/cg-x-in"], f["inertia/cg-y-in"], -f["inertia/cg-z-in"]]) * M_PER_IN
    assert jsb_cg == pytest.approx(cg, rel=1e-8, abs=1e-9)
    jsb_J = np.array([f["inertia/ixx-slugs_ft2"], f["inertia/iyy-slugs_ft2"], f["inertia/izz-slugs_ft2"],
                      -f["inertia/ixz-slugs_ft2"]]) * KGM2_PER_SLUGFT2
    assert jsb_J == pytest.approx(J, rel=1e-9)
    plant.set_fuel_mass_kg(2.0)


def test_the_fuel_burns_in_flight_and_is_held_for_evaluations(plant):
    result = trim(plant, {"V_s": 20.0, "h": 210.0})
    plant.apply(result.x, result.u)
    plant.set_integration(1 / 120)
    f = plant.fdm
    flow = RegularGridInterpolator((RPM, MAP_KPA), np.array(FUEL_G_H, dtype=float))
    map_kpa = 60.0 + 40.0 * result.inputs["throttle"]
    burned = 0.0
    with plant.free_flight():
        for _ in range(600):
            f.run()
            correction = (f["atmosphere/P-psf"] * PA_PER_PSF / P_SL
                          * math.sqrt(T_SL / (f["atmosphere/T-R"] * 5 / 9)))
            burned += flow([f[P.PROPELLER_RPM], map_kpa])[0] * correction / 3.6e6 / 120
        in_flight = plant.fuel_mass_kg
    # each step burns the flow at the rpm of the step before: 1e-6 of the total over 5 s
    assert 2.0 - in_flight == pytest.approx(burned, rel=1e-6)
    plant.evaluate(result.x, result.u)
    assert plant.fuel_mass_kg == 2.0                     # held again


def test_no_fuel_no_power(plant):
    plant.set_fuel_mass_kg(0.0)
    plant.evaluate(_state(20.0, 0, 0, 0, 0, 0, 200.0, 400.0), _inputs(plant, throttle=0.9))
    assert plant.fdm[P.ENGINE_POWER_HP] == 0.0 and plant.fdm[P.ENGINE_FUEL_FLOW_GPH] == 0.0
    plant.set_fuel_mass_kg(2.0)


def test_fuel_outside_the_tank_is_refused(plant):
    for bad in (5.5, -0.1, float("nan"), True, "2"):
        with pytest.raises(InputError, match=r"fuel: must be a mass in 0\.\.5 kg"):
            plant.set_fuel_mass_kg(bad)
    ultrastick = open_plant("UltraStick25e", ROOT)
    with pytest.raises(InputError, match="carries no fuel"):
        ultrastick.set_fuel_mass_kg(1.0)


# --- trim and the papers' linear models ----------------------------------------------------------------------
def test_linear_models_in_the_aerosim_state_sets(plant):
    result = trim(plant, {"V_s": 20.0, "h": 210.0})
    models = linearize(result)
    lon, lat = models.longitudinal, models.lateral
    assert list(lon.state_labels) == ["u", "w", "q", "theta", "h", "Omega"]
    assert list(lon.input_labels) == ["elevator", "throttle"]
    assert list(lat.state_labels) == ["v", "p", "r", "phi", "psi"]
    assert list(lat.input_labels) == ["aileron", "rudder"]
    # the height row is kinematics (still air, wings level): hdot = u sin(theta) - w cos(theta)
    u, w, theta = result.state["u"], result.state["w"], result.state["theta"]
    h_row = np.asarray(lon.A)[4]
    assert h_row[0] == pytest.approx(math.sin(theta), rel=1e-6)
    assert h_row[1] == pytest.approx(-math.cos(theta), rel=1e-6)
    assert h_row[3] == pytest.approx(u * math.cos(theta) + w * math.sin(theta), rel=1e-6)
    # Omega's row: the engine's own mode, d(Omegadot)/d(Omega) < 0, and throttle speeds it up
    assert np.asarray(lon.A)[5, 5] < 0 and np.asarray(lon.B)[5, 1] > 0
    names = {(m.model, m.name) for m in models.modes()}
    for mode in ("phugoid", "short period", "motor"):
        assert ("longitudinal", mode) in names
    for mode in ("roll subsidence", "Dutch roll", "spiral"):
        assert ("lateral", mode) in names


def _table_csv(values: dict, source: str) -> str:
    rows = ["name,value,unit,source"]
    for name, value in values.items():
        rows.append(f"{name},{value!r},{'per-rad' if DERIVATIVES[name].per_angle else '1'},{source}")
    return "\n".join(rows) + "\n"


AEROSIM_TABLE = {**LIFT, **DRAG, **SIDE, **PITCH, **ROLL, **YAW}


@pytest.fixture(scope="module")
def imported_root(tmp_path_factory):
    folder = tmp_path_factory.mktemp("import")
    (folder / "aerosim.csv").write_text(_table_csv(AEROSIM_TABLE, "aerosondecfg.m"))
    (folder / "rauf.csv").write_text(_table_csv(RAUF, "Rauf et al. 2011 Table I"))
    no_alphadot = {k: v for k, v in AEROSIM_TABLE.items() if "alphadot" not in k}
    (folder / "noad.csv").write_text(_table_csv(no_alphadot, "aerosondecfg.m without alphadot"))
    descriptions = [import_derivatives(folder / f"{stem}.csv", "Aerosonde", folder / f"{name}.toml")[0]
                    for stem, name in (("aerosim", "AerosondeAS"), ("rauf", "AerosondeRauf"),
                                       ("noad", "AerosondeNoAD"))]
    build(folder / "root", descriptions)
    return folder


def test_importing_the_aerosondes_own_derivatives_gives_the_same_trim_and_modes(plant, imported_root):
    built_in = trim(plant, {"V_s": 20.0, "h": 210.0})
    again = trim(open_plant("AerosondeAS", imported_root / "root", fuel_kg=2.0), {"V_s": 20.0, "h": 210.0})
    # equal but for JSBSim's initial-condition roundoff (~1e-12) on a plant that flew before
    assert np.asarray(again.x) == pytest.approx(np.asarray(built_in.x), rel=1e-10, abs=1e-12)
    assert np.asarray(again.u) == pytest.approx(np.asarray(built_in.u), rel=1e-10, abs=1e-12)
    # the zero modes of heading and position are degenerate: which is named first is roundoff
    degenerate = {"heading", "north position", "east position"}
    modes = [(m.model, m.name, m.real, m.imag) for m in linearize(built_in).modes() if m.name not in degenerate]
    modes_again = [(m.model, m.name, m.real, m.imag) for m in linearize(again).modes()
                   if m.name not in degenerate]
    assert [m[:2] for m in modes] == [m[:2] for m in modes_again]
    # equal to the finite differences' noise
    assert np.array([m[2:] for m in modes_again]) == pytest.approx(np.array([m[2:] for m in modes]),
                                                                   rel=1e-7, abs=1e-9)


def test_the_alphadot_terms_enter_the_linear_model_as_the_implicit_equation_says(plant, imported_root):
    """A = (I - g e)^-1 A0: A0 without the alphadot terms, g = d xdot / d alphadot at the trim,
    e = d alphadot / d xdot (alphadot = (u wdot - w udot)/(u^2 + w^2))."""
    with_ad = trim(plant, {"V_s": 20.0, "h": 210.0})
    plant0 = open_plant("AerosondeNoAD", imported_root / "root", fuel_kg=2.0)
    without = trim(plant0, {"V_s": 20.0, "h": 210.0})
    assert np.asarray(without.x) == pytest.approx(np.asarray(with_ad.x), rel=1e-10, abs=1e-12)
    A = np.asarray(linearize(with_ad, state_set="umn").full.A)
    A0 = np.asarray(linearize(without, state_set="umn").full.A)
    f = plant.fdm
    x, u = with_ad.x, with_ad.u
    plant.evaluate(x, u)
    step = 1e-4
    sides = []
    for a in (step, -step):
        f[P.ALPHADOT_SET_RAD_S] = a
        plant.run_ic()
        sides.append(np.array(plant._derivatives()))
    g = (sides[0] - sides[1]) / (2 * step)               # central differences: CD(CL^2) cancels
    names = list(plant.state_names)
    e = np.zeros(len(names))
    uu, ww = x[names.index("u")], x[names.index("w")]
    e[names.index("w")], e[names.index("u")] = uu / (uu * uu + ww * ww), -ww / (uu * uu + ww * ww)
    expected = np.linalg.solve(np.eye(len(names)) - np.outer(g, e), A0)
    # the two linearizations' finite-difference noise: ~1e-12 roundoff over the 1e-5 steps
    assert A == pytest.approx(expected, rel=1e-6, abs=1e-6 * np.max(np.abs(A)))
    assert not np.allclose(A, A0, rtol=1e-3)             # the terms matter


def test_rauf_table_one_on_the_aerosonde_airframe_trims_and_names_its_modes(imported_root, capsys):
    rauf = open_plant("AerosondeRauf", imported_root / "root", fuel_kg=2.0)
    result = trim(rauf, {"V_s": 20.0, "h": 210.0})
    assert result.converged and rauf.mass_kg == pytest.approx(10.5, rel=1e-12)
    models = linearize(result)
    names = {(m.model, m.name) for m in models.modes()}
    assert {("longitudinal", "phugoid"), ("longitudinal", "short period"), ("lateral", "Dutch roll"),
            ("lateral", "roll subsidence"), ("lateral", "spiral")} <= names
    with capsys.disabled():    # the report the issue asks for (compared in the README)
        print(f"\nRauf Table I on the Aerosonde airframe, 20 m/s, 210 m, 2 kg fuel: alpha "
              f"{result.state['alpha']:.4f} rad, elevator {result.inputs['elevator']:.4f} rad, throttle "
              f"{result.inputs['throttle']:.4f}, engine {result.state['engine_speed'] * 30 / math.pi:.0f} rpm")
        for m in models.modes():
            if m.model in ("longitudinal", "lateral"):
                print(f"  {m.model:<13} {m.name:<16} {m.real:+.4f} {m.imag:+.4f}j")


# --- the derivative table: formats and mistakes --------------------------------------------------------------
def test_toml_and_csv_tables_read_alike_and_per_degree_converts():
    csv = "name,value,unit\nCLa,0.0979,per-deg\nCmq,-38.2067,per-rad\nCL0,0.23,1\n"
    toml = ('unit = "per-rad"\n[derivatives]\nC_L_alpha = { value = 0.0979, unit = "per-deg" }\n'
            'CMQ = -38.2067\nCL0 = { value = 0.23, unit = "1" }\n')
    a = parse_derivative_table(csv, "t.csv")
    b = parse_derivative_table(toml, "t.toml")
    assert {k: v.value for k, v in a.items()} == {k: v.value for k, v in b.items()}
    assert a["CLa"].value == pytest.approx(0.0979 * 180 / math.pi, rel=1e-15)


@pytest.mark.parametrize("text, message", [
    ("name,value,unit\nCLa,5.6,per-rad\nCLzz,1,per-rad\n", r"t\.csv:3: unknown derivative 'CLzz'"),
    ("CLa,0.0979,per-rad\n", r"t\.csv:1: CLa = 0\.0979 per rad is outside the physical range 1\.\.8 per rad "
                             r"of lift-curve slope; read as per-deg it would be 5\.609"),
    ("CLa,5.61,per-deg\n", r"t\.csv:1: CLa = 321\.\d+ per rad is outside .*a per-radian value labelled per-deg"),
    ("CLa,five,per-rad\n", r"t\.csv:1: CLa: value 'five' is not a number"),
    ("CLa,5.6,per-rad\n\nCLa,5.6,per-rad\n", r"t\.csv:3: CLa given twice \(first on line 1\)"),
    ("CL0,0.23,per-rad\n", r"t\.csv:1: CL0: unit 'per-rad': CL0 .* is dimensionless"),
    ("Cmq,-38,furlongs\n", r"t\.csv:1: Cmq: unit 'furlongs': Cmq .* is per angle"),
])
def test_table_mistakes_get_one_message_naming_the_line(text, message):
    with pytest.raises(DerivativeTableError, match=message):
        parse_derivative_table(text, "t.csv")


def test_a_toml_table_mistake_names_its_line():
    with pytest.raises(DerivativeTableError, match=r"t\.toml:4: unknown derivative 'Cxyz'"):
        parse_derivative_table('[derivatives]\nCLa = 5.6\nCmq = -38\nCxyz = 1\n', "t.toml")


def test_missing_required_derivatives_are_named(tmp_path):
    table = tmp_path / "short.csv"
    table.write_text("CLa,5.6,per-rad\nCL0,0.2,1\n")
    with pytest.raises(DescriptionImportError, match=r"missing required derivatives: CDmin, Cm0, Cma, Cmde, Cmq"):
        import_derivatives(table, "Aerosonde", tmp_path / "x.toml")
    assert not (tmp_path / "x.toml").exists()


def test_the_cli_imports_and_reports_a_bad_table_in_one_line(tmp_path):
    good = tmp_path / "rauf.csv"
    good.write_text(_table_csv(RAUF, "Rauf et al. 2011 Table I"))
    run = subprocess.run([sys.executable, "-m", "uavtools", "import", "derivatives", str(good), "--base",
                          "Aerosonde", "-o", str(tmp_path / "R.toml"), "--build", str(tmp_path / "root"),
                          "--json"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout)
    assert report["aircraft"] == "R" and report["derivatives_per_rad"]["Cmq"] == -11.3297
    trim_run = subprocess.run([sys.executable, "-m", "uavtools", "trim", "R", "--root", str(tmp_path / "root"),
                               "--V_s", "20", "--h", "210", "--fuel", "2kg", "--json"],
                              capture_output=True, text=True)
    assert trim_run.returncode == 0, trim_run.stderr
    bad = tmp_path / "bad.csv"
    bad.write_text("CLa,5.6,per-rad\nCLa_zz,1,per-rad\n")
    run = subprocess.run([sys.executable, "-m", "uavtools", "import", "derivatives", str(bad), "--base",
                          "Aerosonde", "-o", str(tmp_path / "B.toml")], capture_output=True, text=True)
    assert run.returncode == 2
    assert run.stderr.count("\n") == 1 and "bad.csv:2: unknown derivative 'CLa_zz'" in run.stderr


def test_every_imported_number_keeps_its_source(imported_root):
    text = (imported_root / "AerosondeRauf.toml").read_text()
    d = loads_description(text, "AerosondeRauf.toml")
    sources = [t.source for terms in d.aerodynamics.coefficients.values() for t in terms]
    assert sum("Rauf et al. 2011 Table I" in s for s in sources) == len(RAUF)
    assert d.mass_properties.mass.source == "AS mempty (no fuel)"
    assert "absent (0): CLdf, CDdr, CDdf, CYdr, Cldr, Cmdf" in d.aerodynamics.note


# --- DATCOM ---------------------------------------------------------------------------------------------------
DATCOM_ALPHA = [-4.0, 0.0, 4.0, 8.0, 12.0]
DATCOM_STATIC = {  # per alpha: CD CL CM, and per degree CLA CMA CYB CNB CLB (CYB, CNB at the first alpha)
    "CD": [0.031, 0.036, 0.055, 0.089, 0.141], "CL": [-0.162, 0.231, 0.624, 1.006, 1.321],
    "CM": [0.1814, 0.1350, 0.0874, 0.0391, -0.0132],
    "CLA": [0.09821, 0.09815, 0.09722, 0.09301, 0.06022], "CMA": [-0.004781, -0.004790, -0.004812,
                                                                  -0.004899, -0.005321],
    "CYB": [-0.01449], "CNB": [0.001267], "CLB": [-0.002271, -0.002265, -0.002301, -0.002402, -0.002518]}
DATCOM_DYNAMIC = {"CLQ": [0.1388, 0.1388, 0.1388, 0.1388, 0.1388], "CMQ": [-0.6668] * 5,
                  "CLAD": [0.03442] * 5, "CMAD": [-0.1811] * 5, "CLP": [-0.008814] * 5,
                  "CYP": [0.0, -0.0001, -0.0003, -0.0005, -0.0008], "CNP": [-0.001204] * 5,
                  "CNR": [-0.001651] * 5, "CLR": [0.004396] * 5}


def _fixed(columns, values_by_row, widths):
    """A DATCOM-style fixed-column table of unequal column widths: each value right-aligned in its
    field, each header label centred over it (as DATCOM prints them)."""
    header = "0 " + "".join(f"{c:^{w}}" for c, w in zip(columns, widths))
    rows = []
    for row in values_by_row:
        rows.append("  " + "".join(f"{'' if v is None else v:>{w}}" for v, w in zip(row, widths)))
    return [header, "0"] + rows


STATIC_WIDTHS = (7, 9, 9, 10, 9, 9, 9, 13, 13, 13, 13, 13)     # DATCOM's F7.1, F9.3, ..., E13.4
DYNAMIC_WIDTHS = (7, 13, 13, 13, 13, 13, 13, 13, 13, 13)


def datcom_text() -> str:
    """A for006 file in DATCOM's layout: carriage control, flight-condition line, per-degree lines,
    blank entries where DATCOM prints a derivative only once."""
    conditions = [
        "1         AUTOMATED STABILITY AND CONTROL METHODS PER APRIL 1976 VERSION OF DATCOM",
        "                  CHARACTERISTICS AT ANGLE OF ATTACK AND IN SIDESLIP",
        "              WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL CONFIGURATION",
        " ----------------------- FLIGHT CONDITIONS ------------------------  ---------- REFERENCE DIMENSIONS ----------",
        "  MACH    ALTITUDE   VELOCITY    PRESSURE    TEMPERATURE     REYNOLDS     REF.   REFERENCE LENGTH   MOMENT REF. CENTER",
        " NUMBER                                                       NUMBER      AREA     LONG.     LAT.     HORIZ      VERT",
        "              M        M/SEC     N/ M**2        DEG K         1/M        M**2       M         M         M         M",
        "0 0.060    210.00     20.00   9.8836E+04     286.785    1.2875E+06     0.550    0.190    2.896    0.157    0.083",
    ]
    static_rows = []
    for i, a in enumerate(DATCOM_ALPHA):
        static_rows.append([f"{a:.1f}", f"{DATCOM_STATIC['CD'][i]:.3f}", f"{DATCOM_STATIC['CL'][i]:.3f}",
                            f"{DATCOM_STATIC['CM'][i]:.4f}", "0.000", "0.000", "0.000",
                            f"{DATCOM_STATIC['CLA'][i]:.4E}", f"{DATCOM_STATIC['CMA'][i]:.4E}",
                            f"{DATCOM_STATIC['CYB'][0]:.4E}" if i == 0 else None,
                            f"{DATCOM_STATIC['CNB'][0]:.4E}" if i == 0 else None,
                            f"{DATCOM_STATIC['CLB'][i]:.4E}"])
    static = ["0" + " " * 60 + "-----DERIVATIVE (PER DEGREE)-----"] + _fixed(
        ("ALPHA", "CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB"), static_rows,
        STATIC_WIDTHS)
    dynamic_rows = [[f"{a:.1f}"] + [f"{DATCOM_DYNAMIC[c][i]:.4E}" for c in
                                    ("CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR")]
                    for i, a in enumerate(DATCOM_ALPHA)]
    dynamic = ["1         AUTOMATED STABILITY AND CONTROL METHODS PER APRIL 1976 VERSION OF DATCOM",
               "                                   DYNAMIC DERIVATIVES"] + conditions[3:] + [
        "                                DYNAMIC DERIVATIVES (PER DEGREE)"] + _fixed(
        ("ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR"), dynamic_rows,
        DYNAMIC_WIDTHS)
    flap = ["1         AUTOMATED STABILITY AND CONTROL METHODS PER APRIL 1976 VERSION OF DATCOM",
            "                  CHARACTERISTICS OF HIGH LIFT AND CONTROL DEVICES",
            "                        TAIL PLAIN TRAILING-EDGE FLAP CONFIGURATION"] + conditions[3:] + [
        "0                 ---------INCREMENTS DUE TO DEFLECTION---------",
        "0  DELTA    D(CL)     D(CM)    D(CL MAX)   D(CD MIN)",
        "0",
        "   -10.0   -0.0227    0.1731    -0.020      0.0021",
        "    -5.0   -0.0113    0.0865    -0.010      0.0006",
        "     5.0    0.0113   -0.0865     0.010      0.0006",
        "    10.0    0.0227   -0.1731     0.020      0.0021"]
    return "\n".join(conditions + static + [""] + dynamic + [""] + flap) + "\n"


def test_a_datcom_for006_file_parses_to_the_right_numbers():
    (case,) = parse_datcom(datcom_text(), "for006.dat")
    per_deg = 180 / math.pi
    assert case.mach == 0.06 and case.alpha_deg == DATCOM_ALPHA
    assert case.static["CL"] == DATCOM_STATIC["CL"] and case.static["CM"] == DATCOM_STATIC["CM"]
    assert case.static["CLA"] == pytest.approx([v * per_deg for v in DATCOM_STATIC["CLA"]], rel=1e-15)
    assert case.static["CYB"] == pytest.approx([DATCOM_STATIC["CYB"][0] * per_deg] * 5, rel=1e-15)
    assert case.static["CLB"] == pytest.approx([v * per_deg for v in DATCOM_STATIC["CLB"]], rel=1e-15)
    assert case.dynamic["CMQ"] == pytest.approx([-0.6668 * per_deg] * 5, rel=1e-15)
    assert case.dynamic["CYP"] == pytest.approx([v * per_deg for v in DATCOM_DYNAMIC["CYP"]], rel=1e-15)
    assert "CYB at alpha 4 deg (from alpha -4)" in case.filled
    deltas = np.radians([-10.0, -5.0, 5.0, 10.0])
    assert case.control["Cmde"] == pytest.approx(float(np.dot(deltas, [0.1731, 0.0865, -0.0865, -0.1731])
                                                       / np.dot(deltas, deltas)), rel=1e-14)


def test_a_datcom_import_builds_trims_and_uses_its_alpha_tables(tmp_path):
    """From the committed examples (examples/for006.dat is datcom_text(): tests/test_examples.py)."""
    description, case = import_datcom(EXAMPLES / "for006.dat", "Aerosonde", tmp_path / "D.toml",
                                      derivatives=EXAMPLES / "lateral.csv")
    table = description.aerodynamics.tables["datcom_static"]
    assert table("CL", math.radians(6.0)) == pytest.approx(0.5 * (0.624 + 1.006), rel=1e-12)
    build(tmp_path / "root", [description])
    plant = open_plant("D", tmp_path / "root", fuel_kg=2.0)
    result = trim(plant, {"V_s": 22.0, "h": 210.0})
    assert result.converged
    # level flight: lift (DATCOM's CL at the trim alpha, plus the elevator's) and the thrust's
    # vertical part carry the weight
    alpha, de = result.state["alpha"], result.inputs["elevator"]
    CL = np.interp(alpha, np.radians(DATCOM_ALPHA), DATCOM_STATIC["CL"]) + case.control["CLde"] * de
    f = plant.fdm
    qbar_S = 0.5 * f["atmosphere/rho-slugs_ft3"] * KG_PER_SLUG / M_PER_FT ** 3 * 22.0 ** 2 * S
    thrust = f["propulsion/engine/thrust-lbs"] * N_PER_LBF
    weight = plant.mass_kg * f["accelerations/gravity-ft_sec2"] * M_PER_FT
    assert CL * qbar_S + thrust * math.sin(alpha) == pytest.approx(weight, rel=1e-4)


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("0.036", "0.03x"), r"for006\.dat:\d+: '0\.03x' under column CD is not a number"),
    (lambda t: t.replace("DERIVATIVE (PER DEGREE)", "DERIVATIVES"), r"for006\.dat:\d+: no 'PER DEGREE' or 'PER RADIAN' line"),
    (lambda t: "just some text\n", r"no static table"),
])
def test_malformed_datcom_files_name_the_line(edit, message):
    with pytest.raises(DatcomError, match=message):
        parse_datcom(edit(datcom_text()), "for006.dat")


def test_a_datcom_import_without_lateral_controls_names_what_is_missing(tmp_path):
    (tmp_path / "for006.dat").write_text(datcom_text())
    with pytest.raises(DescriptionImportError, match=r"missing required derivatives: Clda, Cndr; DATCOM gives no aileron"):
        import_datcom(tmp_path / "for006.dat", "Aerosonde", tmp_path / "D.toml")


# --- the description format -------------------------------------------------------------------------------------
def test_the_built_in_description_carries_aerosims_numbers():
    d = load_builtin("Aerosonde")
    assert d.mass_properties.mass.value == M_EMPTY and d.mass_properties.fuel.capacity.value == M_GROSS - M_EMPTY
    assert d.propulsion.engine.power(4000.0, 75.0) == pytest.approx(
        RegularGridInterpolator((RPM, MAP_KPA), np.array(POWER_W))([4000.0, 75.0])[0], rel=1e-12)
    source = (ROOT.parent / "uavtools/describe/data/Aerosonde.toml").read_text()
    assert "beard" not in source.lower().replace("beard & mclain", "")   # not mixed with those sets


@pytest.mark.parametrize("edit, field", [
    (lambda t: t.replace('initial = { value = 2.0', 'initial = { value = 6.0'), "mass_properties.fuel.initial"),
    (lambda t: t.replace('cg_full = { value = [0.159, 0.0, 0.09]', 'cg_full = { value = [0.159, 0.1, 0.09]'),
     "mass_properties.fuel.cg_full"),
    (lambda t: t.replace("[124.62, 249.23,", "[249.23,"), "propulsion.engine.power.value[8]"),
    (lambda t: t.replace('expression = "MAP_idle + throttle*(MAP_full - MAP_idle)"',
                         'expression = "MAP_idle + throttle*q_ref"'),
     "propulsion.engine.manifold_pressure.expression"),
])
def test_description_mistakes_in_the_new_fields_name_the_field(edit, field):
    text = (ROOT.parent / "uavtools/describe/data/Aerosonde.toml").read_text()
    with pytest.raises(DescriptionError) as info:
        loads_description(edit(text), "A.toml")
    assert info.value.field == field


def test_airframe_dispersions_move_the_full_aircraft_with_the_empty_one():
    from uavtools.campaigns.cases import dispersed_description
    d = load_builtin("Aerosonde")
    moved = dispersed_description(d, {"cg_shift_x_m": 0.01, "inertia_scale.Ixx": 1.1})
    assert moved.mass_properties.cg.body_m[0] == pytest.approx(CG_EMPTY[0] + 0.01, rel=1e-15)
    assert moved.mass_properties.fuel.cg_full.body_m[0] == pytest.approx(CG_GROSS[0] + 0.01, rel=1e-15)
    assert moved.mass_properties.fuel.Ixx_full.value == pytest.approx(1.1 * J_GROSS[0], rel=1e-15)
    assert moved.mass_properties.fuel.Iyy_full.value == J_GROSS[1]


def test_the_plant_evaluates_a_state_without_air_velocity_in_the_plane_of_symmetry(plant):
    """alpha is undefined there; JSBSim's alphadot is 0, and so is the plant's."""
    for u, v, w in ((0.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        xdot, _ = plant.evaluate(_state(u, v, w, 0, 0, 0, 200.0, 100.0), _inputs(plant, throttle=0.5))
        assert np.all(np.isfinite(xdot)) and plant.fdm[P.ALPHADOT_USED_RAD_S] == 0.0


@pytest.mark.parametrize("name, content, message", [
    ("big.csv", "CLa," + "1" * 200000 + ",per-rad\n", r"big\.csv:1: not a CSV row|big\.csv:1: CLa"),
    ("big.toml", "[derivatives]\nCLa = " + "9" * 400 + "\n", r"big\.toml(:2: CLa: 9+\.\.\. is too large|: not valid TOML)"),
    ("bom.csv", "\ufeffCLa,5.6,per-rad\n", r"bom\.csv: missing|^$|missing"),
    ("header.csv", "CLa,value,per-rad\n", r"header\.csv:1: CLa: value 'value' is not a number"),
    ("list.toml", "[derivatives]\nCLa = [1, 2]\n", r"list\.toml:2: CLa: value must be a number, got list"),
    ("sub.toml", "[derivatives.CLa]\nvalue = 5.6\nunit = 'per-rad'\nsource = 3\n",
     r"sub\.toml:1: CLa: unit and source must be strings"),
])
def test_hostile_tables_get_one_message(tmp_path, name, content, message):
    path = tmp_path / name
    path.write_text(content, encoding="utf-8")
    if name == "bom.csv":       # the byte-order mark is not part of the first name
        assert list(read_derivative_table(path)) == ["CLa"]
        return
    with pytest.raises(DerivativeTableError, match=message):
        read_derivative_table(path)


def test_a_broken_base_description_is_reported_not_a_traceback(tmp_path):
    base = tmp_path / "base.toml"
    base.write_text("[aircraft\nname = 1\n")
    table = tmp_path / "t.csv"
    table.write_text(_table_csv(AEROSIM_TABLE, "test"))
    with pytest.raises(DescriptionError, match="not valid TOML"):
        import_derivatives(table, str(base), tmp_path / "new.toml")


def test_datcom_flight_conditions_are_told_apart_by_altitude_and_pages_replace_in_order():
    text = datcom_text()
    second = text.replace("0 0.060    210.00", "0 0.060   1000.00")
    cases = parse_datcom(text + second, "for006.dat")
    assert [(c.mach, c.altitude) for c in cases] == [(0.06, 210.0), (0.06, 1000.0)]
    assert cases[0].moment_reference == (0.157, 0.083)
    rebuilt = parse_datcom(text + text, "for006.dat")       # a build-up prints pages again
    assert len(rebuilt) == 1 and any("replaces" in n for n in rebuilt[0].notes)


@pytest.mark.parametrize("surface", ["elevator", "aileron", "rudder"])
def test_a_doublet_on_the_aerosonde_compares_with_its_decoupled_models(surface):
    """The aerosim state set has the UMN decoupled models (it used to stop with a KeyError)."""
    from uavtools.simulation.workflows import doublet_response
    response = doublet_response("Aerosonde", {"V_s": 20.0}, surface=surface, amplitude=math.radians(1.0))
    decoupled = "longitudinal" if surface == "elevator" else "lateral"
    assert set(response.errors) == {"full", decoupled}
    assert 0.0 < max(response.errors[decoupled].values()) < 0.1       # within 10 % of each peak
