"""The stages of the per-frame simulation loop (:mod:`uavtools.simulation.runner`), each small.

In every frame, in this order:

1. :class:`AirStage` (environment): the body-axis gust + turbulence velocity and the turbulence
   rates of the *previous* frame (the UMN one-step Memory) go to JSBSim, the velocity as the NED
   air-mass velocity ``-R_b->n g`` (UMN adds the body gust to the air-relative velocity; an air
   mass moving at -g does that), the rates as the aircraft's turbulence-rate inputs; then this
   frame's are computed;
2. :class:`CommandStage` (controller): trim + open-loop signal + the controller's perturbation,
   spread onto the surfaces through the aircraft's input registry;
3. :class:`ActuatorStage` (servos and JSBSim steps): the UMN servo, solved exactly at every JSBSim
   step, drives each surface's own input; propulsion inputs are saturated to their range;
4. the frame read (:class:`uavtools.fdm.frame.FrameReader`), the sensors and the log, in the
   runner.
"""

from __future__ import annotations

import math
import operator
from typing import Optional

import numpy as np

from ..actuators import servo_step
from ..environment import DrydenTurbulence
from ..errors import UavtoolsError
from .controller import ControllerConfig, ControllerError, checked_commands, checked_vector

__all__ = ["AirStage", "CommandStage", "ActuatorStage", "SensorDelay"]


class AirStage:
    """Gust and turbulence: computed each frame from the frame's state, applied one frame late.

    Parameters
    ----------
    env : Environment
    writer : AirWriter
        Writes the winds into JSBSim.
    trim : TrimResult
        The turbulence field is frozen at its airspeed and height.
    span_m : float
        Wingspan (the Dryden rotational terms).
    frames : int
    frame_period_s : float
    rng : numpy.random.Generator
        Draws the turbulence series (first, before anything else of the run).
    """

    def __init__(self, env, writer, trim, span_m: float, frames: int, frame_period_s: float,
                 rng: np.random.Generator):
        self.writer = writer
        self.gust = env.gust
        self.dt_frame = frame_period_s
        #: frames x 6: turbulence velocity NED (m/s) and body rates p q r (rad/s), or None
        self.turbulence = None
        if env.turbulence is not None:
            dryden = DrydenTurbulence(env.turbulence.wind20_mps, trim.state["V_s"], trim.state["h"],
                                      span_m, frame_period_s)
            series = dryden.series(frames, rng)
            c, s = math.cos(env.turbulence.direction_rad), math.sin(env.turbulence.direction_rad)
            self.turbulence = np.column_stack([c * series["u"] - s * series["v"],
                                               s * series["u"] + c * series["v"], series["w"],
                                               series["p"], series["q"], series["r"]])
        #: the turbulence rows as lists (no numpy call per frame)
        self._turbulence_rows = self.turbulence.tolist() if self.turbulence is not None else None
        self.windy = self.gust is not None or self.turbulence is not None
        self.rates = writer.has_turbulence_rates
        self.offset = (0.0,) * 6        # computed in the previous frame (the UMN Memory)
        self.in_effect = self.offset    # what JSBSim's air data currently include
        self.distance = -1.0

    def step(self, k: int, t: float, phi: float, theta: float, psi: float, airspeed: float):
        """Apply the previous frame's gust and turbulence, compute this frame's."""
        self.in_effect = offset = self.offset
        cos, sin = math.cos, math.sin
        cf, sf, ct, st, cp, sp = cos(phi), sin(phi), cos(theta), sin(theta), cos(psi), sin(psi)
        # body -> NED, 3-2-1 Euler angles (sensors.body_to_ned, inline: this runs every frame)
        r11, r12, r13 = ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp
        r21, r22, r23 = ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp
        r31, r32, r33 = -st, sf * ct, cf * ct
        gu, gv, gw = offset[0], offset[1], offset[2]
        self.writer.set_gust_ned(-(r11 * gu + r12 * gv + r13 * gw), -(r21 * gu + r22 * gv + r23 * gw),
                                 -(r31 * gu + r32 * gv + r33 * gw))
        if self.rates:
            self.writer.set_turbulence_rates(offset[3], offset[4], offset[5])
        bu = bv = bw = 0.0
        if self.gust is not None and t >= self.gust.start_time_s:
            self.distance = max(self.distance, 0.0) + airspeed * self.dt_frame
            bu, bv, bw = self.gust.body_mps(self.distance)
        tp = tq = tr = 0.0
        if self._turbulence_rows is not None:
            n_, e_, d_, tp, tq, tr = self._turbulence_rows[k]
            bu += r11 * n_ + r21 * e_ + r31 * d_
            bv += r12 * n_ + r22 * e_ + r32 * d_
            bw += r13 * n_ + r23 * e_ + r33 * d_
        self.offset = (bu, bv, bw, tp, tq, tr)


class SensorDelay:
    """The sensor delay line a controller reads through (``frames`` samples, starting full)."""

    def __init__(self, frames: int, initial: dict):
        self.frames = frames
        self.line = [dict(initial) for _ in range(frames)]

    def push(self, sensors: dict) -> dict:
        """Put this frame's outputs in; the outputs of ``frames`` frames ago come out."""
        if not self.frames:
            return sensors
        self.line.append(sensors)
        return self.line.pop(0)


class CommandStage:
    """Input commands per frame: trim + open-loop signal (+ the controller's perturbation).

    Parameters
    ----------
    plant : Plant
    commands : numpy.ndarray
        Frames x inputs: trim + open-loop signal.
    writer : InputWriter
        Says which inputs are written directly (saturated to their range).
    controller : Controller, optional
    config : ControllerConfig, optional
    references : mapping, optional
    """

    def __init__(self, plant, commands: np.ndarray, writer, controller=None,
                 config: Optional[ControllerConfig] = None, references: Optional[np.ndarray] = None,
                 every: int = 1):
        self.registry = plant.registry
        self.input_names = list(plant.input_names)
        self.commands = commands
        self.controller = controller
        #: frames x reference names, and the names
        self.references = references
        self.reference_names = config.reference_names if config is not None else ()
        self.every = every
        self.perturbation: list = []
        self.input_index = {n: i for i, n in enumerate(self.input_names)}
        self.surface_plan = self.registry.surface_plan(self.input_names)
        #: the vector form of the protocol (``step_vector``), if the controller has it
        self.vector = getattr(controller, "step_vector", None) if controller is not None else None
        if self.vector is not None:
            self.sensor_vector = operator.itemgetter(*config.sensor_names)
            self.command_names = tuple(config.command_names)
            self.command_columns = [self.input_index[n] for n in self.command_names]
        self.name = (getattr(controller, "name", None) or type(controller).__name__) if controller is not None else ""
        if controller is not None:
            try:
                controller.reset(config)
            except UavtoolsError:      # a controller that refuses the configuration, on purpose
                raise
            except Exception as exc:   # the user's code: report it with the controller's name
                raise ControllerError(f"controller {self.name}: reset failed: "
                                      f"{type(exc).__name__}: {exc}") from exc
        columns = {n: commands[:, i] for i, n in enumerate(self.input_names)}
        self.surfaces = list(self.registry.surfaces)
        surface = self.registry.surface_commands(columns) if self.surfaces else {}
        #: frames x surfaces, frames x direct inputs (arrays: no per-frame Python objects)
        self.surface_targets = (np.column_stack([surface[s] for s in self.surfaces])
                                if self.surfaces else np.zeros((len(commands), 0)))
        self.direct_columns = writer.direct_columns
        self.direct_values = (np.column_stack([np.clip(commands[:, i], low, high)
                                               for i, low, high in self.direct_columns])
                              if self.direct_columns else np.zeros((len(commands), 0)))
        #: open loop: both as lists of rows, made once (a frame hands out its rows)
        self._open_loop_rows = ((self.surface_targets.tolist(), self.direct_values.tolist())
                                if controller is None else None)

    @property
    def open_loop_rows(self) -> tuple[list, list]:
        """Without a controller: (surface targets, direct input values) of every frame, as lists."""
        if self._open_loop_rows is None:
            raise AttributeError("a run with a controller has no open-loop rows")
        return self._open_loop_rows

    def frame(self, k: int, t: float, sensors: Optional[dict]):
        """(surface targets, direct input values) of frame ``k``, as lists; at a controller
        sample (every ``every`` frames) the controller is called with ``sensors``, and its
        perturbation holds until the next one."""
        if self._open_loop_rows is not None:
            return self._open_loop_rows[0][k], self._open_loop_rows[1][k]
        if k % self.every == 0:
            if self.vector is not None:     # the vector form: no dictionaries on the way
                try:
                    raw = self.vector(t, self.sensor_vector(sensors), self.references[k].tolist())
                except ControllerError:
                    raise
                except Exception as exc:
                    raise ControllerError(f"controller {self.name} at t = {t:.3f} s: "
                                          f"{type(exc).__name__}: {exc}") from exc
                self.perturbation = checked_vector(self.name, t, raw, self.command_columns,
                                                   self.command_names)
            else:
                references = dict(zip(self.reference_names, self.references[k].tolist()))
                try:
                    raw = self.controller.step(t, sensors, references)
                except ControllerError:
                    raise
                except Exception as exc:        # the user's code: report it, keep the log
                    raise ControllerError(f"controller {self.name} at t = {t:.3f} s: "
                                          f"{type(exc).__name__}: {exc}") from exc
                self.perturbation = [(self.input_index[n], v) for n, v in
                                     checked_commands(self.name, t, raw, self.input_names).items()]
        row = self.commands[k].tolist()
        for i, value in self.perturbation:
            row[i] += value
        self.commands[k] = row
        surfaces = []
        for terms in self.surface_plan:                 # registry.surface_commands, per frame
            command = None
            for i, gain in terms:
                term = row[i] if gain == 1.0 else gain * row[i]
                command = term if command is None else command + term
            surfaces.append(0.0 if command is None else command)
        return surfaces, [min(max(row[i], low), high) for i, low, high in self.direct_columns]


class ActuatorStage:
    """Servos and JSBSim steps of one frame.

    Parameters
    ----------
    writer : InputWriter
        Writes the surfaces (in ``surfaces`` order) and the other inputs, and steps JSBSim.
    surfaces : list of str
        The servo-driven surfaces, in registry order.
    actuators : ServoBank or None
        None: the surfaces follow their commands at once.
    steps : int
        JSBSim steps per frame.
    dt_s : float
        JSBSim step, s.
    first_targets : list of float
        The surface commands of the first frame (the servos start there).
    """

    def __init__(self, writer, surfaces, actuators, steps: int, dt_s: float, first_targets):
        self.writer = writer
        self.write_direct = writer.write_direct
        self.steps, self.dt = steps, dt_s
        self.actuators = actuators
        self.servo_args = ([(actuators.servos[s].omega_rad_s, actuators.servos[s].rate_limit_rad_s,
                             actuators.servos[s].position_min_rad, actuators.servos[s].position_max_rad)
                            for s in surfaces] if actuators is not None else None)
        self.surfaces = surfaces
        if actuators is not None:
            actuators.start(dict(zip(surfaces, first_targets)))
            self.y = [actuators.positions[s] for s in surfaces]
        else:
            self.y = list(first_targets)
        for setter, value in zip(self.writer.surface_setters, self.y):
            setter(value)
        self._direct_written = None

    def frame(self, targets, direct_values) -> None:
        """Write the propulsion (and other direct) inputs, move the servos and step JSBSim."""
        if direct_values != self._direct_written:        # written when they change
            self.write_direct(direct_values)
            self._direct_written = direct_values
        y, setters, step, dt = self.y, self.writer.surface_setters, self.writer.step, self.dt
        if y == targets:                                  # every surface at its command: steps only
            for _ in range(self.steps):
                step()
            return
        if self.servo_args is not None:
            # JSBSim's run() first integrates with the forces of the previous run, then evaluates
            # the forces at the new state: the position written before a run is the one at the end
            # of that step, where those forces apply
            moving = [i for i in range(len(y)) if y[i] != targets[i]]
            args = self.servo_args
            for _ in range(self.steps):
                for i in moving:
                    omega, rate, low, high = args[i]
                    y[i] = servo_step(y[i], targets[i], omega, rate, low, high, dt)
                    setters[i](y[i])
                step()
        else:
            for i in range(len(y)):
                if y[i] != targets[i]:
                    y[i] = targets[i]
                    setters[i](y[i])
            for _ in range(self.steps):
                step()

    def finish(self) -> None:
        """Leave the servo bank at the final positions."""
        if self.actuators is not None:
            self.actuators.positions.update(zip(self.surfaces, self.y))
