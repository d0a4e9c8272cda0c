"""JSBSim property names: the one place where the numeric core's quantities meet JSBSim strings.

Standard JSBSim properties keep JSBSim's names and units (ft, lbf, slug). The properties uavtools adds
to its aircraft carry SI units and radians in their names.
"""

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


# --- control surfaces ----------------------------------------------------------------------------
#: final surface positions, rad (UMN signs: elevator +TED, rudder +TEL, ailerons and flaps +TED)
SURFACE_POSITION_RAD = {
    "elevator": "fcs/elevator-pos-rad",
    "rudder": "fcs/rudder-pos-rad",
    "l_aileron": "fcs/left-aileron-pos-rad",
    "r_aileron": "fcs/right-aileron-pos-rad",
    "l_flap": "fcs/left-flap-pos-rad",
    "r_flap": "fcs/right-flap-pos-rad",
}
#: normalised positions for FlightGear and JSBSim's own output (position / deflection limit)
SURFACE_POSITION_NORM = {
    "elevator": "fcs/elevator-pos-norm",
    "rudder": "fcs/rudder-pos-norm",
    "l_aileron": "fcs/left-aileron-pos-norm",
    "r_aileron": "fcs/right-aileron-pos-norm",
    "l_flap": "fcs/left-flap-pos-norm",
    "r_flap": "fcs/right-flap-pos-norm",
}
#: positions written directly by the Python layer, rad, UMN inputs (default 0). They add to whatever
#: the normalised commands produce; "aileron" is the combined aileron (l -= a, r += a) and "flap"
#: moves both flaps.
DIRECT_INPUT_RAD = {
    "elevator": "fcs/direct/elevator-rad",
    "rudder": "fcs/direct/rudder-rad",
    "aileron": "fcs/direct/aileron-rad",
    "l_aileron": "fcs/direct/l-aileron-rad",
    "r_aileron": "fcs/direct/r-aileron-rad",
    "flap": "fcs/direct/flap-rad",
    "l_flap": "fcs/direct/l-flap-rad",
    "r_flap": "fcs/direct/r-flap-rad",
}
#: JSBSim's standard normalised pilot commands (what JSBSim's trim, scripts and FlightGear drive)
NORM_COMMAND = {
    "elevator": "fcs/elevator-cmd-norm",
    "pitch_trim": "fcs/pitch-trim-cmd-norm",
    "aileron": "fcs/aileron-cmd-norm",
    "roll_trim": "fcs/roll-trim-cmd-norm",
    "rudder": "fcs/rudder-cmd-norm",
    "yaw_trim": "fcs/yaw-trim-cmd-norm",
    "flap": "fcs/flap-cmd-norm",
}
THROTTLE_CMD = "fcs/throttle-cmd-norm"
THROTTLE_POS = "fcs/throttle-pos-norm"

# --- motor and propeller -------------------------------------------------------------------------
PROPELLER_RPM = "propulsion/engine/propeller-rpm"
ENGINE_POWER_HP = "propulsion/engine/power-hp"
PROPELLER_POWER_FTLBPS = "propulsion/engine/propeller-power-ftlbps"
PROPELLER_TORQUE_FTLB = "propulsion/engine/propeller-torque-ftlb"
THRUST_LBS = "propulsion/engine/thrust-lbs"
ADVANCE_RATIO = "propulsion/engine/advance-ratio"
MOTOR_THROTTLE = "fcs/motor-throttle-norm"            # throttle after its 0..1 saturation
MOTOR_POWER_CMD_W = "fcs/motor-power-cmd-watts"       # P(throttle), clipped to its limits, W
MOTOR_OMEGA_RAD_S = "fcs/motor-omega-rad_sec"         # shaft speed, rad/s
MOTOR_TORQUE_NM = "fcs/motor-torque-nm"               # motor torque, N m

# --- forces and moments (JSBSim units) -------------------------------------------------------------
AERO_FORCE_LBS = ("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs")
AERO_MOMENT_LBSFT = ("moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft")
PROP_FORCE_LBS = ("forces/fbx-prop-lbs", "forces/fby-prop-lbs", "forces/fbz-prop-lbs")
PROP_MOMENT_LBSFT = ("moments/l-prop-lbsft", "moments/m-prop-lbsft", "moments/n-prop-lbsft")

# --- initial conditions (the only writable state) ------------------------------------------------
IC = {
    "latitude_rad": "ic/lat-geod-rad",
    "longitude_rad": "ic/long-gc-rad",
    "altitude_ft": "ic/h-sl-ft",
    "height_agl_ft": "ic/h-agl-ft",
    "phi_rad": "ic/phi-rad",
    "theta_rad": "ic/theta-rad",
    "psi_rad": "ic/psi-true-rad",
    "u_fps": "ic/u-fps",
    "v_fps": "ic/v-fps",
    "w_fps": "ic/w-fps",
    "p_rad_s": "ic/p-rad_sec",
    "q_rad_s": "ic/q-rad_sec",
    "r_rad_s": "ic/r-rad_sec",
}


def input_limit(name: str) -> tuple[str, str]:
    """Properties a uavtools aircraft declares with the (min, max) of direct input ``name``.

    Angles in rad, throttle 0..1: the trim reads its bounds from here, so any generated aircraft
    (whatever its description) carries its own actuator limits.
    """
    return f"uavtools/limits/{name}-min", f"uavtools/limits/{name}-max"


# --- state, rates and outputs the plant adapter reads ----------------------------------------------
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
TOTAL_FORCE_LBS = ("forces/fbx-total-lbs", "forces/fby-total-lbs", "forces/fbz-total-lbs")
GAMMA_RAD = "flight-path/gamma-rad"
H_AGL_FT = "position/h-agl-ft"
H_SL_FT = "position/h-sl-ft"
LATITUDE_RAD = "position/lat-geod-rad"
LONGITUDE_RAD = "position/long-gc-rad"
MASS_SLUGS = "inertia/mass-slugs"
SIM_TIME_S = "simulation/sim-time-sec"
#: the four integrator selectors; 0 freezes the airframe while the propeller still integrates
INTEGRATORS = ("simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
               "simulation/integrator/position/rotational",
               "simulation/integrator/position/translational")
SET_RUNNING = "propulsion/set-running"          # write -1: start every engine
ENGINE_RUNNING = "propulsion/engine/set-running"  # 1 while engine 0 runs
MIXTURE_CMD = "fcs/mixture-cmd-norm"


def engine(prop: str, index: int) -> str:
    """The property ``prop`` (e.g. ``PROPELLER_RPM``) of engine ``index``."""
    return prop.replace("propulsion/engine/", f"propulsion/engine[{index}]/", 1) if index else prop


def throttle_cmd(index: int) -> str:
    return f"{THROTTLE_CMD}[{index}]" if index else THROTTLE_CMD
