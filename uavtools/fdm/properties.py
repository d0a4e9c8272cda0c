"""JSBSim property names: the one place where the numeric core's quantities meet JSBSim strings.

Standard JSBSim properties keep JSBSim's names and units (ft, lbf, slug). The properties uavtools adds
to its aircraft carry SI units and radians in their names. The generator (:mod:`uavtools.generate`)
and the adapter (:mod:`uavtools.fdm`) both take their names from here.
"""

from __future__ import annotations

# --- flight variables the aerodynamic regressors use ------------------------------------------------
ALPHA_RAD = "aero/alpha-rad"
BETA_RAD = "aero/beta-rad"
AIRSPEED_FPS = "velocities/vt-fps"
QBAR_PSF = "aero/qbar-psf"
B_OVER_2V = "aero/bi2vel"            # b / (2 V), s
C_OVER_2V = "aero/ci2vel"            # c / (2 V), s
P_AERO = "velocities/p-aero-rad_sec"
Q_AERO = "velocities/q-aero-rad_sec"
R_AERO = "velocities/r-aero-rad_sec"
WING_AREA_SQFT = "metrics/Sw-sqft"
SPAN_FT = "metrics/bw-ft"
CHORD_FT = "metrics/cbarw-ft"

# --- added by uavtools: body-axis turbulence rates supplied from Python, rad/s (UMN sign: added) ---
TURBULENCE_RATE_RAD_S = {"p": "atmosphere/external/p-turb-rad_sec",
                         "q": "atmosphere/external/q-turb-rad_sec",
                         "r": "atmosphere/external/r-turb-rad_sec"}
#: non-dimensional rates p b/(2V), q c/(2V), r b/(2V) of the air-relative body rates incl. turbulence
RATE_HAT = {"phat": "aero/phat", "qhat": "aero/qhat", "rhat": "aero/rhat"}
AIRSPEED_MPS = "aero/airspeed-mps"


def coefficient(name: str) -> str:
    """Property holding an aerodynamic coefficient, e.g. ``aero/coefficient/CL``."""
    return f"aero/coefficient/{name}"


def parameter(name: str) -> str:
    """Property holding a runtime parameter of the aerodynamic model, e.g. ``aero/parameter/AsymmetryOn``."""
    return f"aero/parameter/{name}"


def auxiliary(name: str) -> str:
    """Property holding an auxiliary aerodynamic quantity, e.g. ``aero/auxiliary/CD``."""
    return f"aero/auxiliary/{name}"


def table_argument(index: int) -> str:
    """Property holding the ``index``-th table argument expression of the aerodynamics."""
    return f"aero/table-argument/a{index}"


# --- control surfaces and inputs -----------------------------------------------------------------
#: surfaces whose JSBSim/FlightGear names differ from the description's (left-aileron etc.: the
#: names FlightGear's native FDM protocol reads)
_SURFACE_STEMS = {"l_aileron": "left-aileron", "r_aileron": "right-aileron", "l_flap": "left-flap",
                  "r_flap": "right-flap"}


def surface_stem(surface: str) -> str:
    """The JSBSim name of a surface (``l_aileron`` -> ``left-aileron``, ``elevator`` -> itself)."""
    return _SURFACE_STEMS.get(surface, surface.replace("_", "-"))


def surface_position_rad(surface: str) -> str:
    """Final position of a surface, rad, with the description's sign, e.g. ``fcs/elevator-pos-rad``."""
    return f"fcs/{surface_stem(surface)}-pos-rad"


def surface_position_norm(surface: str) -> str:
    """Normalised position (position / deflection limit) for FlightGear and JSBSim's own output."""
    return f"fcs/{surface_stem(surface)}-pos-norm"


def direct_input_rad(name: str) -> str:
    """The direct input of a surface-driving input, rad (``fcs/direct/l-aileron-rad``): written by the
    Python layer, it adds gain x value to the surfaces it drives, bypassing JSBSim's servo."""
    return f"fcs/direct/{name.replace('_', '-')}-rad"


def propulsion_input(name: str) -> str:
    """The property an input of a ``coefficient_terms`` propulsion writes (in its own unit, e.g. rpm)."""
    return f"uavtools/propulsion/input/{name}"


def propulsion_command(name: str) -> str:
    """A propulsion command after its saturation (``uavtools/propulsion/command/n``)."""
    return f"uavtools/propulsion/command/{name}"


def propulsion_quantity(name: str) -> str:
    """A quantity of a ``coefficient_terms`` propulsion model (``uavtools/propulsion/dpt``)."""
    return f"uavtools/propulsion/{name}"


#: air density in kg/m^3 (a ``coefficient_terms`` propulsion's ``rho``)
DENSITY_KGM3 = "uavtools/propulsion/rho-kgm3"

#: JSBSim's standard pilot commands by input role (what JSBSim's trim, scripts and FlightGear
#: drive): command stem, command, trim command, range of their sum
PILOT_COMMAND = {
    "pitch": ("elevator", "fcs/elevator-cmd-norm", "fcs/pitch-trim-cmd-norm", (-1, 1)),
    "roll": ("aileron", "fcs/aileron-cmd-norm", "fcs/roll-trim-cmd-norm", (-1, 1)),
    "yaw": ("rudder", "fcs/rudder-cmd-norm", "fcs/yaw-trim-cmd-norm", (-1, 1)),
    "flap": ("flap", "fcs/flap-cmd-norm", None, (0, 1)),
}
THROTTLE_CMD = "fcs/throttle-cmd-norm"
THROTTLE_POS = "fcs/throttle-pos-norm"
#: the mean flap position FlightGear shows (aircraft with two or more flap surfaces)
FLAP_POS_RAD = "fcs/flap-pos-rad"
FLAP_POS_NORM = "fcs/flap-pos-norm"


def throttle_cmd(index: int) -> str:
    """The throttle command of engine ``index``."""
    return f"{THROTTLE_CMD}[{index}]" if index else THROTTLE_CMD


# --- motor and propeller -------------------------------------------------------------------------
PROPELLER_RPM = "propulsion/engine/propeller-rpm"
ENGINE_POWER_HP = "propulsion/engine/power-hp"
PROPELLER_POWER_FTLBPS = "propulsion/engine/propeller-power-ftlbps"
ADVANCE_RATIO = "propulsion/engine/advance-ratio"
MOTOR_THROTTLE = "fcs/motor-throttle-norm"            # throttle after its 0..1 saturation
MOTOR_POWER_CMD_W = "fcs/motor-power-cmd-watts"       # P(throttle), clipped to its limits, W
MOTOR_OMEGA_RAD_S = "fcs/motor-omega-rad_sec"         # shaft speed, rad/s
MOTOR_TORQUE_NM = "fcs/motor-torque-nm"               # motor torque, N m
SET_RUNNING = "propulsion/set-running"                # write -1: start every engine
ENGINE_RUNNING = "propulsion/engine/set-running"      # 1 while engine 0 runs
MIXTURE_CMD = "fcs/mixture-cmd-norm"


def mixture_cmd(index: int) -> str:
    """The mixture command of engine ``index``."""
    return f"{MIXTURE_CMD}[{index}]" if index else MIXTURE_CMD


# --- forces and moments (JSBSim units) -------------------------------------------------------------
AERO_FORCE_LBS = ("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs")
PROP_FORCE_LBS = ("forces/fbx-prop-lbs", "forces/fby-prop-lbs", "forces/fbz-prop-lbs")
TOTAL_FORCE_LBS = ("forces/fbx-total-lbs", "forces/fby-total-lbs", "forces/fbz-total-lbs")

# --- initial conditions (the only writable state) ------------------------------------------------
IC = {
    "latitude_rad": "ic/lat-geod-rad",
    "longitude_rad": "ic/long-gc-rad",
    "height_agl_ft": "ic/h-agl-ft",
    "height_sl_ft": "ic/h-sl-ft",
    "terrain_elevation_ft": "ic/terrain-elevation-ft",
    "phi_rad": "ic/phi-rad",
    "theta_rad": "ic/theta-rad",
    "psi_rad": "ic/psi-true-rad",
    "u_fps": "ic/u-fps",
    "v_fps": "ic/v-fps",
    "w_fps": "ic/w-fps",
    "p_rad_s": "ic/p-rad_sec",
    "q_rad_s": "ic/q-rad_sec",
    "r_rad_s": "ic/r-rad_sec",
    "airspeed_fps": "ic/vt-fps",
    "beta_rad": "ic/beta-rad",
    "gamma_rad": "ic/gamma-rad",
    "wind_speed_fps": "ic/vw-mag-fps",
    "wind_to_deg": "ic/vw-dir-deg",          # the direction the IC wind blows *to*
}

# --- atmosphere: winds the Python layer writes -------------------------------------------------------
#: air-mass velocity added to the steady wind (JSBSim subtracts it from the ground velocity), NED, ft/s
GUST_NED_FPS = ("atmosphere/gust-north-fps", "atmosphere/gust-east-fps", "atmosphere/gust-down-fps")
WIND_NED_FPS = ("atmosphere/wind-north-fps", "atmosphere/wind-east-fps", "atmosphere/wind-down-fps")
#: JSBSim's own turbulence: the model selector (3 = Milspec Dryden), the wind at 20 ft and the
#: probability-of-exceedance severity (0 switches it off)
TURBULENCE_TYPE = "atmosphere/turb-type"
TURBULENCE_MILSPEC = 3
TURBULENCE_W20_FPS = "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps"
TURBULENCE_SEVERITY = "atmosphere/turbulence/milspec/severity"
STATIC_PRESSURE_PSF = "atmosphere/P-psf"
DENSITY_SLUGFT3 = "atmosphere/rho-slugs_ft3"

# --- state, rates and outputs the adapter reads ---------------------------------------------------
ATTITUDE_RAD = ("attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad")
EULER_RATES_RAD_S = ("velocities/phidot-rad_sec", "velocities/thetadot-rad_sec",
                     "velocities/psidot-rad_sec")
BODY_RATES_RAD_S = ("velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec")
BODY_VELOCITY_FPS = ("velocities/u-fps", "velocities/v-fps", "velocities/w-fps")
ANGULAR_ACCEL_RAD_S2 = ("accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2",
                        "accelerations/rdot-rad_sec2")
BODY_ACCEL_FPS2 = ("accelerations/udot-ft_sec2", "accelerations/vdot-ft_sec2",
                   "accelerations/wdot-ft_sec2")
VELOCITY_NED_FPS = ("velocities/v-north-fps", "velocities/v-east-fps", "velocities/v-down-fps")
GAMMA_RAD = "flight-path/gamma-rad"
H_AGL_FT = "position/h-agl-ft"
H_SL_FT = "position/h-sl-ft"
LATITUDE_RAD = "position/lat-geod-rad"
LONGITUDE_RAD = "position/long-gc-rad"
MASS_SLUGS = "inertia/mass-slugs"
#: the four integrator selectors; 0 freezes the airframe while the propeller still integrates
INTEGRATORS = ("simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
               "simulation/integrator/position/rotational",
               "simulation/integrator/position/translational")
#: writing a mode number runs JSBSim's own trim (FGTrim)
DO_SIMPLE_TRIM = "simulation/do_simple_trim"

# table engine (propulsion kind table_engine_propeller: Systems/engine.xml)
ENGINE_THROTTLE = "fcs/engine-throttle-norm"               # throttle after its saturation
ENGINE_PRESSURE_PA = "propulsion/engine/ambient-pressure-pa"
ENGINE_TEMPERATURE_K = "propulsion/engine/ambient-temperature-k"
ENGINE_MANIFOLD_KPA = "propulsion/engine/manifold-pressure-kpa"
ENGINE_CORRECTION = "propulsion/engine/density-correction"
ENGINE_TABLE_RPM = "propulsion/engine/table-speed-rpm"     # speed, held at the tables' lowest
ENGINE_SHAFT_POWER_W = "propulsion/engine/shaft-power-watts"
ENGINE_TORQUE_NM = "propulsion/engine/torque-nm"
ENGINE_FUEL_FLOW_GPH = "propulsion/engine/fuel-flow-g_hr"
STATIC_TEMPERATURE_R = "atmosphere/T-R"

# fuel (mass_properties.fuel: Systems/fuel.xml)
FUEL_INITIAL_KG = "propulsion/fuel/initial-kg"             # fuel on board at the start
FUEL_FREEZE = "propulsion/fuel_freeze"                    # JSBSim's own: 1 burns no fuel
FUEL_HOLD = "propulsion/fuel/hold"                         # 1: the fuel mass stays at initial-kg
FUEL_FLOW_KG_S = "propulsion/fuel/flow-kg_sec"
FUEL_BURNED_KG = "propulsion/fuel/burned-kg"
FUEL_MASS_KG = "propulsion/fuel/mass-kg"
SIMULATION_DT_S = "simulation/dt"

# alphadot terms (regressor alphadot_hat)
ALPHADOT_RAD_S = "aero/alphadot-rad_sec"                   # JSBSim's own (one step behind)
ALPHADOT_EXTERNAL = "aero/alphadot-external"               # 1: the terms use alphadot-set-rad_sec
ALPHADOT_SET_RAD_S = "aero/alphadot-set-rad_sec"           # written by the plant's evaluation
ALPHADOT_USED_RAD_S = "aero/alphadot-used-rad_sec"
ALPHADOT_HAT = "aero/alphadot-hat"
AERO_VELOCITY_FPS = ("velocities/u-aero-fps", "velocities/v-aero-fps", "velocities/w-aero-fps")


def pointmass_weight(index: int) -> str:
    """JSBSim's weight of point mass ``index``, lbs."""
    return f"inertia/pointmass-weight-lbs[{index}]"


def pointmass_location(index: int, axis: str) -> str:
    """JSBSim's structural location of point mass ``index`` along ``axis`` (X, Y, Z), inches."""
    return f"inertia/pointmass-location-{axis}-inches[{index}]"

# --- the generated autopilot (uavtools.generate.autopilot) -------------------------------------------
#: what a user (a JSBSim script, FlightGear) sets: FlightGear's usual settings, and uavtools' own
#: numeric switches (FlightGear's /autopilot/locks/* are strings) and the trim the loops hold about
AUTOPILOT_HEADING_BUG_DEG = "/autopilot/settings/heading-bug-deg"
AUTOPILOT_TARGET_ALTITUDE_FT = "/autopilot/settings/target-altitude-ft"
AUTOPILOT_HEADING_HOLD = "/autopilot/uavtools/heading-hold"
AUTOPILOT_ALTITUDE_HOLD = "/autopilot/uavtools/altitude-hold"
AUTOPILOT_TRIM_THETA_RAD = "/autopilot/uavtools/trim-theta-rad"
AUTOPILOT_TRIM_BETA_RAD = "/autopilot/uavtools/trim-beta-rad"
AUTOPILOT_TRIM_PHI_RAD = "/autopilot/uavtools/trim-phi-rad"
AUTOPILOT_TARGET_SPEED_KT = "/autopilot/settings/target-speed-kt"
AUTOPILOT_SPEED_HOLD = "/autopilot/uavtools/speed-hold"
AUTOPILOT_TRIM_THRUST = "/autopilot/uavtools/trim-thrust"
H_DOT_FPS = "velocities/h-dot-fps"


def autopilot_command_norm(command: str) -> str:
    """The autopilot's normalised command of a pilot command (``ap/elevator-cmd-norm``), summed with
    the pilot's in the flight controls."""
    return f"ap/{command}-cmd-norm"


def autopilot_signal(name: str) -> str:
    """An intermediate signal of the generated autopilot (``ap/bank-cmd-rad``)."""
    return f"ap/{name}"
