"""``simulate``: a nonlinear JSBSim run from a trim with inputs, environment, actuators and sensors.

Frame loop (``frame_rate``, default 50 Hz = the UMN 0.02 s; JSBSim integrates ``jsbsim_rate`` /
``frame_rate`` steps per frame):

1. log the state at the frame start;
2. the body-axis gust + turbulence velocity and the turbulence rates of the *previous* frame (the UMN
   one-step Memory) go to JSBSim: the velocity as an NED gust ``-R_b->n g`` (JSBSim subtracts wind,
   UMN adds the body gust), the rates through the aircraft's ``atmosphere/external/*-turb-rad_sec``;
3. the inputs (trim + signals) pass the servos (exact solution of the UMN servo at every JSBSim step)
   to the direct surface inputs; the combined aileron and flap are spread onto the individual
   surfaces first (l = -a, r = +a);
4. JSBSim steps; NaN, airspeed <= 0 or height above ground < 0 stop the run (the log is kept).

The steady wind is JSBSim's own NED wind; the run starts with the ground velocity of the trimmed air
velocity plus the wind, so the air-relative motion is the trim's.

Default JSBSim rate 100 Hz with Adams-Bashforth 2 integrators (``uavtools.fdm.session``: two steps
per UMN frame; within 2.2 % of a 4 kHz solution on a doublet, stable for the fastest mode, roll
subsidence at |lambda| dt = 0.16). The run sets the integrators to ``DEFAULT_INTEGRATORS``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Optional, Union

import numpy as np

from ..actuators import ServoBank, servo_step
from ..describe import load_builtin
from ..describe.loader import builtin_descriptions_names
from ..environment import DrydenTurbulence, Environment
from ..fdm import properties as P
from ..fdm.session import DEFAULT_DT_S, DEFAULT_INTEGRATORS
from ..fdm.units import KGM3_PER_SLUGFT3, M_PER_FT, N_PER_LBF, PA_PER_PSF
from ..sensors import CHANNEL_UNITS, SensorSuite
from ..trimming.result import TrimResult
from ..trimming.solver import _plant, trim_plant
from .log import SimulationLog
from .signals import Signal, sample

__all__ = ["simulate", "SimulationError", "signal_catalog", "DEFAULT_JSBSIM_RATE_HZ",
           "DEFAULT_FRAME_RATE_HZ"]

DEFAULT_JSBSIM_RATE_HZ = 1.0 / DEFAULT_DT_S
DEFAULT_FRAME_RATE_HZ = 50.0
_SURFACES = ("elevator", "rudder", "l_aileron", "r_aileron", "l_flap", "r_flap")
_GUST_NED = ("atmosphere/gust-north-fps", "atmosphere/gust-east-fps", "atmosphere/gust-down-fps")
_IC_WIND_SPEED, _IC_WIND_TO = "ic/vw-mag-fps", "ic/vw-dir-deg"

#: what the runner reads from JSBSim each frame: log name, property, scale to SI, unit, description
_READ = (
    ("phi", "attitude/phi-rad", 1.0, "rad", "bank angle"),
    ("theta", "attitude/theta-rad", 1.0, "rad", "pitch angle"),
    ("psi", "attitude/psi-rad", 1.0, "rad", "heading"),
    ("p", "velocities/p-rad_sec", 1.0, "rad/s", "body roll rate"),
    ("q", "velocities/q-rad_sec", 1.0, "rad/s", "body pitch rate"),
    ("r", "velocities/r-rad_sec", 1.0, "rad/s", "body yaw rate"),
    ("u", "velocities/u-fps", M_PER_FT, "m/s", "body x velocity over ground"),
    ("v", "velocities/v-fps", M_PER_FT, "m/s", "body y velocity over ground"),
    ("w", "velocities/w-fps", M_PER_FT, "m/s", "body z velocity over ground"),
    ("lat", "position/lat-geod-rad", 1.0, "rad", "geodetic latitude"),
    ("lon", "position/long-gc-rad", 1.0, "rad", "longitude"),
    ("h", "position/h-agl-ft", M_PER_FT, "m", "height above ground"),
    ("engine_speed", "propulsion/engine/propeller-rpm", math.pi / 30, "rad/s", "propeller speed"),
    ("V_s", "velocities/vt-fps", M_PER_FT, "m/s", "true airspeed"),
    ("alpha", "aero/alpha-rad", 1.0, "rad", "angle of attack (air-relative)"),
    ("beta", "aero/beta-rad", 1.0, "rad", "sideslip angle (air-relative)"),
    ("gamma", "flight-path/gamma-rad", 1.0, "rad", "flight-path angle over ground"),
    ("vn", "velocities/v-north-fps", M_PER_FT, "m/s", "north velocity over ground"),
    ("ve", "velocities/v-east-fps", M_PER_FT, "m/s", "east velocity over ground"),
    ("vd", "velocities/v-down-fps", M_PER_FT, "m/s", "down velocity over ground"),
    ("fx_aero", "forces/fbx-aero-lbs", N_PER_LBF, "N", "aerodynamic x force"),
    ("fy_aero", "forces/fby-aero-lbs", N_PER_LBF, "N", "aerodynamic y force"),
    ("fz_aero", "forces/fbz-aero-lbs", N_PER_LBF, "N", "aerodynamic z force"),
    ("fx_prop", "forces/fbx-prop-lbs", N_PER_LBF, "N", "propeller x force"),
    ("fy_prop", "forces/fby-prop-lbs", N_PER_LBF, "N", "propeller y force"),
    ("fz_prop", "forces/fbz-prop-lbs", N_PER_LBF, "N", "propeller z force"),
    ("qbar", "aero/qbar-psf", PA_PER_PSF, "Pa", "dynamic pressure"),
    ("p_static", "atmosphere/P-psf", PA_PER_PSF, "Pa", "static pressure"),
    ("rho", "atmosphere/rho-slugs_ft3", KGM3_PER_SLUGFT3, "kg/m^3", "air density"),
    ("elevator_pos", "fcs/elevator-pos-rad", 1.0, "rad", "elevator position (+TED)"),
    ("rudder_pos", "fcs/rudder-pos-rad", 1.0, "rad", "rudder position (+TEL)"),
    ("l_aileron_pos", "fcs/left-aileron-pos-rad", 1.0, "rad", "left aileron position (+TED)"),
    ("r_aileron_pos", "fcs/right-aileron-pos-rad", 1.0, "rad", "right aileron position (+TED)"),
    ("l_flap_pos", "fcs/left-flap-pos-rad", 1.0, "rad", "left flap position (+TED)"),
    ("r_flap_pos", "fcs/right-flap-pos-rad", 1.0, "rad", "right flap position (+TED)"),
    ("throttle_pos", "fcs/motor-throttle-norm", 1.0, "1", "throttle after saturation"),
)
_DERIVED = (
    ("Xe", "m", "north position from the trim origin (the planet's radii there)"),
    ("Ye", "m", "east position from the start"),
    ("Ze", "m", "down position (-height)"),
    ("ax", "m/s^2", "specific force x (aero + propulsion) / mass"),
    ("ay", "m/s^2", "specific force y"),
    ("az", "m/s^2", "specific force z"),
    ("wind_n", "m/s", "steady wind north"), ("wind_e", "m/s", "steady wind east"),
    ("wind_d", "m/s", "steady wind down"),
    ("gust_u", "m/s", "body gust + turbulence velocity x in the row's air data"),
    ("gust_v", "m/s", "body gust + turbulence velocity y in the row's air data"),
    ("gust_w", "m/s", "body gust + turbulence velocity z in the row's air data"),
    ("turb_p", "rad/s", "turbulence roll rate in the row's air data"),
    ("turb_q", "rad/s", "turbulence pitch rate in the row's air data"),
    ("turb_r", "rad/s", "turbulence yaw rate in the row's air data"),
    ("mag_n", "nT", "magnetic field north"), ("mag_e", "nT", "magnetic field east"),
    ("mag_d", "nT", "magnetic field down"),
)


class SimulationError(ValueError):
    """Bad simulation settings (the field and what is allowed are in the message)."""


@dataclass(frozen=True)
class _Channel:
    name: str
    unit: str
    description: str


def signal_catalog(input_names=("throttle", "elevator", "rudder", "l_aileron", "r_aileron", "l_flap",
                                "r_flap", "aileron", "flap"), sensors: bool = True) -> list[_Channel]:
    """Every signal a run logs, with unit and description (the ICD)."""
    out = [_Channel("time", "s", "frame time")]
    out += [_Channel(n, u, d) for n, _, _, u, d in _READ]
    out += [_Channel(n, u, d) for n, u, d in _DERIVED]
    out += [_Channel(f"cmd_{n}", "1" if n == "throttle" else "rad", f"{n} command (trim + signal)")
            for n in input_names]
    if sensors:
        out += [_Channel(f"sensor_{n}", u, f"{n} sensor output") for n, u in CHANNEL_UNITS.items()]
    return out


def _number(name, value, positive=True):
    if not (isinstance(value, (int, float)) and math.isfinite(value)) or (positive and value <= 0):
        raise SimulationError(f"{name}: must be a finite number{' > 0' if positive else ''}, not {value!r}")
    return float(value)


@functools.lru_cache(maxsize=16)
def _description_of(aircraft: str):
    """The built-in description of ``aircraft`` (its sensors and servos), or None."""
    return load_builtin(aircraft) if aircraft in builtin_descriptions_names() else None


def simulate(aircraft: Union[str, None] = None, trim: Optional[TrimResult] = None,
             inputs: Optional[Signal] = None, env: Optional[Environment] = None,
             sensors: Union[SensorSuite, str, None] = "default",
             actuators: Union[ServoBank, str, None] = "default", duration: float = 10.0,
             frame_rate: float = DEFAULT_FRAME_RATE_HZ, seed: int = 0,
             jsbsim_rate: float = DEFAULT_JSBSIM_RATE_HZ, root=None, planet: str = "flat") -> SimulationLog:
    """Fly the aircraft from a trim.

    Parameters
    ----------
    aircraft : str, optional
        Aircraft name (default: the trim's, else ``UltraStick25e``).
    trim : TrimResult, optional
        Starting point (default: straight and level at the aircraft's initial speed).
    inputs : Signal, optional
        Added to the trim inputs (:mod:`uavtools.simulation.signals`).
    env : Environment, optional
        Wind, gust, turbulence, magnetic field (default: all off).
    sensors : SensorSuite, "default" or None
        ``"default"``: the aircraft description's sensors; None: no sensor outputs.
    actuators : ServoBank, "default" or None
        ``"default"``: the description's servos; None: surfaces follow the commands at once.
    duration : float
        Simulated time, s.
    frame_rate : float
        Frames per second (inputs, environment, sensors, log).
    seed : int
        Seed of the run's one numpy Generator (turbulence, then sensor noise).
    jsbsim_rate : float
        JSBSim steps per second (a whole multiple of ``frame_rate``).
    root : str or pathlib.Path, optional
        JSBSim root when no trim is given.
    planet : {"flat", "wgs84"}
        When no trim is given.

    Returns
    -------
    SimulationLog
        ``status`` "diverged" with a ``message`` if the run stopped early.
    """
    duration = _number("duration", duration)
    frame_rate = _number("frame_rate", frame_rate)
    jsbsim_rate = _number("jsbsim_rate", jsbsim_rate)
    steps = round(jsbsim_rate / frame_rate)
    if steps < 1 or abs(steps * frame_rate - jsbsim_rate) > 1e-9 * jsbsim_rate:
        raise SimulationError(f"jsbsim_rate: must be a whole multiple of frame_rate ({frame_rate:g} Hz), "
                              f"not {jsbsim_rate:g} Hz")
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise SimulationError(f"seed: must be an integer >= 0, not {seed!r}")
    env = env or Environment()
    if not isinstance(env, Environment):
        raise SimulationError("env: must be a uavtools.environment.Environment")
    if trim is None:
        name = aircraft or "UltraStick25e"
        trim = trim_plant(_plant(name, root, planet), {})
    elif aircraft is not None and aircraft != trim.aircraft:
        raise SimulationError(f"aircraft: {aircraft!r} differs from the trim's {trim.aircraft!r}")
    plant = trim.plant or _plant(trim.aircraft, root, planet)
    description = _description_of(trim.aircraft) if plant.uavtools_aircraft else None
    if isinstance(sensors, str):
        if sensors != "default":
            raise SimulationError(f"sensors: 'default', None or a SensorSuite, not {sensors!r}")
        sensors = SensorSuite.from_description(description) if description else None
    if isinstance(actuators, str):
        if actuators != "default":
            raise SimulationError(f"actuators: 'default', None or a ServoBank, not {actuators!r}")
        actuators = ServoBank.from_description(description) if description else None
    if actuators is not None and not plant.uavtools_aircraft:
        raise SimulationError("actuators: servos need a uavtools aircraft (other aircraft have their "
                              "own FCS); pass actuators=None")
    return _Run(plant, trim, inputs, env, sensors, actuators, duration, frame_rate, steps,
                int(seed)).fly()


class _Run:
    def __init__(self, plant, trim, inputs, env, sensors, actuators, duration, frame_rate, steps, seed):
        self.plant, self.trim, self.env = plant, trim, env
        self.sensors, self.actuators = sensors, actuators
        self.frame_rate, self.steps = frame_rate, steps
        self.frames = int(round(duration * frame_rate))
        self.times = np.arange(self.frames) / frame_rate
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.input_names = list(plant.input_names)
        self.commands = trim.u[None, :] + sample(inputs, self.times, self.input_names)

    def _nodes(self, names):
        pm = self.plant.fdm.get_property_manager()
        return [pm.get_node(n, True) for n in names]

    def fly(self) -> SimulationLog:
        try:
            return self._fly()
        finally:
            self._quiet_air()

    def _fly(self) -> SimulationLog:
        plant, fdm, trim = self.plant, self.plant.fdm, self.trim
        dt_frame = 1.0 / self.frame_rate
        dt = dt_frame / self.steps
        # --- initial state: the trimmed air velocity plus the steady wind -----------------------
        wind_ned = self.env.wind.ned_mps() if self.env.wind else np.zeros(3)
        x0 = trim.x.copy()
        R = _body_to_ned(*x0[:3])
        x0[6:9] = x0[6:9] + R.T @ wind_ned
        uavtools = plant.uavtools_aircraft
        for prop in _GUST_NED:
            fdm[prop] = 0.0
        if uavtools:
            for prop in P.TURBULENCE_RATE_RAD_S.values():
                fdm[prop] = 0.0
        # the steady wind through JSBSim's IC (run_ic sets the atmosphere's wind from it; its
        # direction is where the wind blows to). run_ic twice: the integrators' derivative history
        # then holds this state's derivatives, not the last ones evaluated elsewhere
        speed = float(np.hypot(wind_ned[0], wind_ned[1]))
        fdm[_IC_WIND_SPEED] = speed / M_PER_FT
        fdm[_IC_WIND_TO] = math.degrees(math.atan2(wind_ned[1], wind_ned[0])) if speed else 0.0
        plant.apply(x0, trim.u)
        plant.apply(x0, trim.u)
        fdm.set_dt(dt)
        for name, value in DEFAULT_INTEGRATORS.items():
            fdm[name] = value
        # --- turbulence series (frozen at the trim condition), one Generator -------------------
        turbulence = None
        if self.env.turbulence is not None:
            if not uavtools:
                raise SimulationError("env.turbulence: needs a uavtools aircraft (turbulence-rate inputs)")
            span = fdm[P.SPAN_FT] * M_PER_FT
            dryden = DrydenTurbulence(self.env.turbulence.wind20_mps, trim.state["V_s"],
                                      trim.state["h"], span, dt_frame)
            turbulence = dryden.series(self.frames, self.rng)
            c, s = math.cos(self.env.turbulence.direction_rad), math.sin(self.env.turbulence.direction_rad)
            self.turb_ned = np.column_stack([c * turbulence["u"] - s * turbulence["v"],
                                             s * turbulence["u"] + c * turbulence["v"],
                                             turbulence["w"]]).tolist()
            turb_rates = np.column_stack([turbulence["p"], turbulence["q"], turbulence["r"]]).tolist()
        gust = self.env.gust
        # --- property handles ----------------------------------------------------------------
        read_names = [prop for _, prop, _, _, _ in _READ]
        pm = fdm.get_property_manager()
        present = [pm.hasNode(prop) for prop in read_names]
        getters = [node.get_double_value if ok else (lambda: math.nan)
                   for node, ok in zip(self._nodes([n if ok else "uavtools/none" for n, ok in
                                                    zip(read_names, present)]), present)]
        gust_setters = [n.set_double_value for n in self._nodes(
            ("atmosphere/gust-north-fps", "atmosphere/gust-east-fps", "atmosphere/gust-down-fps"))]
        turb_setters = [n.set_double_value for n in self._nodes(P.TURBULENCE_RATE_RAD_S.values())] \
            if uavtools else []
        if uavtools:
            direct = {name: pm.get_node(P.DIRECT_INPUT_RAD[name]).set_double_value for name in _SURFACES
                      if pm.hasNode(P.DIRECT_INPUT_RAD[name])}
            for name in ("aileron", "flap"):
                if pm.hasNode(P.DIRECT_INPUT_RAD[name]):
                    fdm[P.DIRECT_INPUT_RAD[name]] = 0.0
            throttle_set = [pm.get_node(p).set_double_value for p in plant.inputs["throttle"].properties] \
                if "throttle" in plant.inputs else []
        else:
            normal = [(i, [pm.get_node(p).set_double_value for p in plant.inputs[n].properties])
                      for i, n in enumerate(self.input_names)]
        index = {n: i for i, n in enumerate(self.input_names)}
        if uavtools:
            surfaces = [n for n in _SURFACES if n in direct]
            setters = [direct[n] for n in surfaces]
            targets = self._surface_commands(index, surfaces)          # frames x surfaces
            throttle = np.clip(self.commands[:, index["throttle"]], 0.0, 1.0) if "throttle" in index \
                else None
            servos = ([self.actuators.servos[n] for n in surfaces] if self.actuators is not None else None)
            servo_args = ([(sv.omega_rad_s, sv.rate_limit_rad_s, sv.position_min_rad, sv.position_max_rad)
                           for sv in servos] if servos else None)
            if servos:
                self.actuators.start(dict(zip(surfaces, targets[0])))
                y = [self.actuators.positions[n] for n in surfaces]
            else:
                y = list(targets[0])
            for setter, value in zip(setters, y):
                setter(value)
        rows = []                                      # one list of _READ values per frame
        applied_rows = []
        applied = np.zeros((self.frames, 6))           # gust u v w, turbulence p q r
        status, message = "completed", ""
        offset = (0.0,) * 6                            # the previous frame's values (UMN Memory)
        in_effect = offset                             # what JSBSim's air data currently include
        distance, frames_done = -1.0, 0
        i_V, i_h = 13, 11
        windy = gust is not None or turbulence is not None
        cos, sin = math.cos, math.sin
        for k in range(self.frames):
            row = [g() for g in getters]
            rows.append(row)
            frames_done = k + 1
            V = row[i_V] * M_PER_FT
            h = row[i_h] * M_PER_FT
            if not (V > 0.0) or not (h >= 0.0) or math.isnan(sum(row[:13])):
                status = "diverged"
                message = (f"stopped at t = {self.times[k]:.3f} s: " +
                           ("NaN in the state" if math.isnan(sum(row[:13])) else
                            f"airspeed {V:.3g} m/s <= 0" if not V > 0 else
                            f"height above ground {h:.3g} m < 0 (ground contact)"))
                break
            if windy:
                # log the gust the row's air data saw (written one frame ago), apply the previous
                # frame's gust + turbulence (UMN Memory), then compute this frame's
                applied_rows.append(in_effect)
                in_effect = offset
                cf, sf, ct, st, cp, sp = (cos(row[0]), sin(row[0]), cos(row[1]), sin(row[1]),
                                          cos(row[2]), sin(row[2]))
                r11, r12, r13 = ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp
                r21, r22, r23 = ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp
                r31, r32, r33 = -st, sf * ct, cf * ct
                gu, gv, gw = offset[0], offset[1], offset[2]
                gust_setters[0](-(r11 * gu + r12 * gv + r13 * gw) / M_PER_FT)
                gust_setters[1](-(r21 * gu + r22 * gv + r23 * gw) / M_PER_FT)
                gust_setters[2](-(r31 * gu + r32 * gv + r33 * gw) / M_PER_FT)
                for setter, value in zip(turb_setters, offset[3:]):
                    setter(value)
                bu = bv = bw = 0.0
                if gust is not None and self.times[k] >= gust.start_time_s:
                    distance = max(distance, 0.0) + V * dt_frame
                    bu, bv, bw = gust.body_mps(distance)
                tp = tq = tr = 0.0
                if turbulence is not None:
                    n_, e_, d_ = self.turb_ned[k]
                    bu += r11 * n_ + r21 * e_ + r31 * d_
                    bv += r12 * n_ + r22 * e_ + r32 * d_
                    bw += r13 * n_ + r23 * e_ + r33 * d_
                    tp, tq, tr = turb_rates[k]
                offset = (bu, bv, bw, tp, tq, tr)
            if uavtools:
                if throttle is not None:
                    for setter in throttle_set:
                        setter(throttle[k])
                target = targets[k]
                if servos:
                    # JSBSim's run() first integrates with the forces of the previous run, then
                    # evaluates the forces at the new state: the position written before a run
                    # is the one at the end of that step, where those forces apply
                    moving = [i for i in range(len(y)) if y[i] != target[i]]
                    for _ in range(self.steps):
                        for i in moving:
                            omega, rate, low, high = servo_args[i]
                            y[i] = servo_step(y[i], target[i], omega, rate, low, high, dt)
                            setters[i](y[i])
                        fdm.run()
                else:
                    for i in range(len(y)):
                        if y[i] != target[i]:
                            y[i] = target[i]
                            setters[i](y[i])
                    for _ in range(self.steps):
                        fdm.run()
            else:
                for i, setters_i in normal:
                    for setter in setters_i:
                        setter(self.commands[k, i])
                for _ in range(self.steps):
                    fdm.run()
        if servos if uavtools else False:
            self.actuators.positions.update(zip(surfaces, y))
        raw = np.array(rows, dtype=float).reshape(len(rows), len(_READ))
        if applied_rows:
            applied[:len(applied_rows)] = applied_rows
        return self._log(raw, applied[:frames_done], wind_ned, status, message)

    def _quiet_air(self) -> None:
        """Leave the plant in still air (the trim and the linearization evaluate it)."""
        fdm = self.plant.fdm
        fdm[_IC_WIND_SPEED] = 0.0
        for prop in _GUST_NED + ("atmosphere/wind-north-fps", "atmosphere/wind-east-fps",
                                 "atmosphere/wind-down-fps"):
            fdm[prop] = 0.0
        if self.plant.uavtools_aircraft:
            for prop in P.TURBULENCE_RATE_RAD_S.values():
                fdm[prop] = 0.0

    def _surface_commands(self, index, surfaces) -> list:
        """Per frame, the command of each individual surface (combined aileron and flap spread)."""
        c = self.commands
        zero = np.zeros(len(c))

        def col(n):
            return c[:, index[n]] if n in index else zero
        a, f = col("aileron"), col("flap")
        arrays = {"elevator": col("elevator"), "rudder": col("rudder"),
                  "l_aileron": col("l_aileron") - a, "r_aileron": col("r_aileron") + a,
                  "l_flap": col("l_flap") + f, "r_flap": col("r_flap") + f}
        return np.column_stack([arrays[n] for n in surfaces]).tolist()

    def _log(self, raw, applied, wind_ned, status, message) -> SimulationLog:
        signals, units, descriptions = {}, {"time": "s"}, {"time": "frame time"}
        for j, (name, _, scale, unit, description) in enumerate(_READ):
            signals[name] = raw[:, j] * scale
            units[name], descriptions[name] = unit, description
        plant = self.plant
        north, east = plant.local_position(signals["lat"], signals["lon"], signals["h"])
        extra = {"Xe": north, "Ye": east, "Ze": -signals["h"]}
        mass = plant.mass_kg
        for axis in "xyz":
            extra[f"a{axis}"] = signals.pop(f"f{axis}_aero") / mass + signals.pop(f"f{axis}_prop") / mass
        n = len(raw)
        for i, axis in enumerate("ned"):
            extra[f"wind_{axis}"] = np.full(n, wind_ned[i])
        for i, name in enumerate(("gust_u", "gust_v", "gust_w", "turb_p", "turb_q", "turb_r")):
            extra[name] = applied[:, i]
        field_ned = np.array(self.env.magnetic_field.ned_nT)
        for i, axis in enumerate("ned"):
            extra[f"mag_{axis}"] = np.full(n, field_ned[i])
        for name, unit, description in _DERIVED:
            signals[name] = extra[name]
            units[name], descriptions[name] = unit, description
        for name in ("fx_aero", "fy_aero", "fz_aero", "fx_prop", "fy_prop", "fz_prop"):
            units.pop(name, None)
            descriptions.pop(name, None)
        for i, name in enumerate(self.input_names):
            signals[f"cmd_{name}"] = self.commands[:n, i]
            units[f"cmd_{name}"] = plant.inputs[name].unit
            descriptions[f"cmd_{name}"] = f"{name} command (trim + signal)"
        if self.sensors is not None:
            truth = self._sensor_truth(signals, field_ned)
            for name, values in self.sensors.measure(truth, 1.0 / self.frame_rate, self.rng).items():
                signals[f"sensor_{name}"] = values
                units[f"sensor_{name}"] = CHANNEL_UNITS[name]
                descriptions[f"sensor_{name}"] = f"{name} sensor output"
        meta = {"aircraft": self.trim.aircraft, "seed": self.seed, "frame_rate_hz": self.frame_rate,
                "jsbsim_rate_hz": self.frame_rate * self.steps, "environment": repr(self.env),
                "actuators": self.actuators is not None, "sensors": self.sensors is not None}
        return SimulationLog(self.times[:n], signals, units, descriptions, status, message, meta)

    @staticmethod
    def _sensor_truth(s, field_ned) -> dict:
        """True values of every sensor channel (see :mod:`uavtools.sensors`)."""
        phi, theta, psi = s["phi"], s["theta"], s["psi"]
        mag = np.einsum("kji,j->ki", _body_to_ned_many(phi, theta, psi), field_ned)
        return {"p": s["p"] + s["turb_p"], "q": s["q"] + s["turb_q"], "r": s["r"] + s["turb_r"],
                "ax": s["ax"], "ay": s["ay"], "az": s["az"],
                "hx": mag[:, 0], "hy": mag[:, 1], "hz": mag[:, 2], "ias": s["V_s"], "h": s["h"],
                "alpha": s["alpha"], "beta": s["beta"], "Pd": s["qbar"] / 1000.0,
                "Ps": s["p_static"] / 1000.0, "lat": s["lat"], "lon": s["lon"], "alt": s["h"],
                "vn": s["vn"], "ve": s["ve"], "vd": s["vd"]}


def _body_to_ned(phi: float, theta: float, psi: float) -> np.ndarray:
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    return np.array([[ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
                     [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
                     [-st, sf * ct, cf * ct]])


def _body_to_ned_many(phi, theta, psi) -> np.ndarray:
    cf, sf, ct, st, cp, sp = (np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi),
                              np.sin(psi))
    R = np.empty((len(phi), 3, 3))
    R[:, 0] = np.stack([ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp], axis=1)
    R[:, 1] = np.stack([ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp], axis=1)
    R[:, 2] = np.stack([-st, sf * ct, cf * ct], axis=1)
    return R
