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

from ..actuators import SETTLED_RAD, servo_constants, servo_step
from ..environment import DrydenTurbulence
from ..errors import UavtoolsError
from ..sensors import CHANNELS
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
        self.windy = self.gust is not None or self.turbulence is not None
        self.rates = writer.has_turbulence_rates
        #: ``step(k, t, phi, theta, psi, airspeed)``: apply the previous frame's gust and
        #: turbulence, compute this frame's; returns what JSBSim's air data now include
        #: (body gust u v w, turbulence rates p q r), the same numbers :attr:`in_effect` gives
        self.step, self._in_effect = self._stepper()

    @property
    def in_effect(self) -> tuple:
        """The body gust and turbulence rates JSBSim's air data currently include (the offset of
        the frame before the last step)."""
        return self._in_effect()

    def _stepper(self):
        """The per-frame step as a closure over its state (the offset computed in the previous
        frame, the UMN Memory, and the distance flown into the gust): no attribute look-ups in
        the frame loop."""
        cos, sin = math.cos, math.sin
        north, east, down, p_turb, q_turb, r_turb, per_mps = self.writer.setters()
        rates, dt_frame = self.rates, self.dt_frame
        gust = self.gust
        gust_start = gust.start_time_s if gust is not None else math.inf
        gust_full = gust.body_mps(math.inf) if gust is not None else (0.0, 0.0, 0.0)
        gust_developed = gust.body_mps if gust is not None else None
        longest = max(gust.length_m) if gust is not None else 0.0
        # the turbulence columns as flat lists (no numpy call per frame, no list per frame)
        turbulence = self.turbulence is not None
        if turbulence:
            tn, te, td, tp_, tq_, tr_ = (self.turbulence[:, i].tolist() for i in range(6))
        offset = in_effect = (0.0,) * 6
        distance = -1.0
        minus_per_mps = -per_mps

        def step(k: int, t: float, phi: float, theta: float, psi: float, airspeed: float) -> tuple:
            nonlocal offset, in_effect, distance
            in_effect = offset
            cf, sf, ct, st, cp, sp = cos(phi), sin(phi), cos(theta), sin(theta), cos(psi), sin(psi)
            # body -> NED, 3-2-1 Euler angles (sensors.body_to_ned, inline: this runs every frame)
            r11, r12, r13 = ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp
            r21, r22, r23 = ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp
            r31, r32, r33 = -st, sf * ct, cf * ct
            gu, gv, gw, tp, tq, tr = in_effect
            # the air mass moves at -R g (AirWriter.set_gust_ned, inline), in the setters' units
            north((r11 * gu + r12 * gv + r13 * gw) * minus_per_mps)
            east((r21 * gu + r22 * gv + r23 * gw) * minus_per_mps)
            down((r31 * gu + r32 * gv + r33 * gw) * minus_per_mps)
            if rates:
                p_turb(tp)
                q_turb(tq)
                r_turb(tr)
            if t >= gust_start:
                if distance >= longest:            # fully developed (most frames)
                    bu, bv, bw = gust_full
                else:
                    distance = max(distance, 0.0) + airspeed * dt_frame
                    bu, bv, bw = gust_developed(distance)
            else:
                bu = bv = bw = 0.0
            if turbulence:
                n_, e_, d_, tp, tq, tr = tn[k], te[k], td[k], tp_[k], tq_[k], tr_[k]
                offset = (bu + (r11 * n_ + r21 * e_ + r31 * d_), bv + (r12 * n_ + r22 * e_ + r32 * d_),
                          bw + (r13 * n_ + r23 * e_ + r33 * d_), tp, tq, tr)
            else:
                offset = (bu, bv, bw, 0.0, 0.0, 0.0)
            return in_effect

        def current() -> tuple:
            return in_effect
        return step, current


class SensorDelay:
    """The sensor delay line a controller reads through (``frames`` samples, starting full)."""

    def __init__(self, frames: int, initial):
        self.frames = frames
        self.line = [initial for _ in range(frames)]      # read, never changed in place

    def push(self, sensors):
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
            # the sensors come as a list in CHANNELS order; the controller's order from it
            self.sensor_vector = operator.itemgetter(*[CHANNELS.index(n) for n in config.sensor_names])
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
        #: open loop: each frame's rows, as lists, made when first asked for (per frame)
        self._open_loop_rows = None
        #: with a controller: the reference rows and the command rows as lists, made when first
        #: asked for; the command rows take the controller's perturbations (:meth:`finish`
        #: writes them back into ``commands``)
        self._reference_rows = self._command_rows = None

    def frame(self, k: int, t: float, sensors: Optional[list]):
        """(surface targets, direct input values) of frame ``k``, as lists; at a controller
        sample (every ``every`` frames) the controller is called with ``sensors`` (the outputs in
        :data:`~uavtools.sensors.CHANNELS` order), and its perturbation holds until the next one."""
        if self.controller is None:
            if self._open_loop_rows is None:
                self._open_loop_rows = (self.surface_targets.tolist(), self.direct_values.tolist())
            return self._open_loop_rows[0][k], self._open_loop_rows[1][k]
        if k % self.every == 0:
            if self.vector is not None:     # the vector form: no dictionaries on the way
                if self._reference_rows is None:
                    self._reference_rows = self.references.tolist()
                try:
                    raw = self.vector(t, self.sensor_vector(sensors), self._reference_rows[k])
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
                    raw = self.controller.step(t, dict(zip(CHANNELS, sensors)), references)
                except ControllerError:
                    raise
                except Exception as exc:        # the user's code: report it, keep the log
                    raise ControllerError(f"controller {self.name} at t = {t:.3f} s: "
                                          f"{type(exc).__name__}: {exc}") from exc
                self.perturbation = [(self.input_index[n], v) for n, v in
                                     checked_commands(self.name, t, raw, self.input_names).items()]
        if self._command_rows is None:
            self._command_rows = self.commands.tolist()
        row = self._command_rows[k]
        for i, value in self.perturbation:
            row[i] += value
        surfaces = []
        for terms in self.surface_plan:                 # registry.surface_commands, per frame
            command = None
            for i, gain in terms:
                term = row[i] if gain == 1.0 else gain * row[i]
                command = term if command is None else command + term
            surfaces.append(0.0 if command is None else command)
        return surfaces, [min(max(row[i], low), high) for i, low, high in self.direct_columns]

    def finish(self) -> None:
        """Write the commands of a controller's run, with its perturbations, back into the
        ``commands`` array (the log's ``cmd_`` signals)."""
        if self._command_rows is not None:
            self.commands[:] = self._command_rows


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
        #: per servo: the error below which its lag is not rate limited and the lag's decay over
        #: one step (servo_step's own numbers)
        self._servo_fast = ([servo_constants(omega, rate, low, high, dt_s)
                             for omega, rate, low, high in self.servo_args]
                            if self.servo_args is not None else None)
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
            args, fast = self.servo_args, self._servo_fast
            for _ in range(self.steps):
                for i in moving:
                    # servo_step inline where the lag is not rate limited (most steps of a
                    # closed loop), the same arithmetic; servo_step itself otherwise
                    yi, u = y[i], targets[i]
                    e = u - yi
                    knee, decay, low, high = fast[i]
                    if e == 0.0:
                        yi = low if yi < low else (high if yi > high else yi)
                    elif -knee <= e <= knee:
                        remaining = e * decay
                        if -SETTLED_RAD < remaining < SETTLED_RAD:
                            remaining = 0.0
                        yi = u - remaining
                        yi = low if yi < low else (high if yi > high else yi)
                    else:
                        omega, rate, low, high = args[i]
                        yi = servo_step(yi, u, omega, rate, low, high, dt)
                    y[i] = yi
                    setters[i](yi)
                step()
        else:
            for i in range(len(y)):
                if y[i] != targets[i]:
                    y[i] = targets[i]
                    setters[i](y[i])
            for _ in range(self.steps):
                step()

    def open_loop_plan(self, surface_targets: np.ndarray, direct_values: np.ndarray) -> list:
        """The writes of every frame of an open-loop run, made before it flies: what
        :meth:`frame` would write, with the same servo arithmetic in the same order, so that a
        frame with nothing to write is only JSBSim's steps.

        Parameters
        ----------
        surface_targets, direct_values : numpy.ndarray
            The surface targets and the direct input values of every frame (frames x surfaces,
            frames x direct inputs).

        Returns
        -------
        list
            Per frame: None (JSBSim's steps only), or one list per JSBSim step of the
            ``(setter, value)`` calls made before that step. Only the frames where a command
            changes, and the frames after them while a servo moves, are worked out one by one.
            :meth:`finish` then takes the number of frames flown.
        """
        frames = len(surface_targets)
        y, setters, args, dt = list(self.y), self.writer.surface_setters, self.servo_args, self.dt
        written = self._direct_written
        plan, positions = [None] * frames, [(0, tuple(y))]
        changed = np.ones(frames, dtype=bool)
        if frames > 1:
            changed[1:] = (np.any(surface_targets[1:] != surface_targets[:-1], axis=1)
                           | np.any(direct_values[1:] != direct_values[:-1], axis=1))
        changes = np.flatnonzero(changed).tolist()[::-1]   # popped from the end, in frame order
        k, settled = 0, True
        while k < frames:
            if settled:                                     # nothing moves until the next change
                while changes and changes[-1] < k:
                    changes.pop()
                if not changes:
                    break
                k = changes.pop()
            targets, direct = surface_targets[k].tolist(), direct_values[k].tolist()
            first = []
            if direct != written:
                first.append((self.write_direct, direct))
                written = direct
            if y == targets:
                if first:
                    plan[k] = [first] + [[] for _ in range(self.steps - 1)]
                settled = True
                k += 1
                continue
            steps = [first] + [[] for _ in range(self.steps - 1)]
            if args is not None:
                moving = [i for i in range(len(y)) if y[i] != targets[i]]
                for writes in steps:
                    for i in moving:
                        omega, rate, low, high = args[i]
                        y[i] = servo_step(y[i], targets[i], omega, rate, low, high, dt)
                        writes.append((setters[i], y[i]))
            else:
                for i in range(len(y)):
                    if y[i] != targets[i]:
                        y[i] = targets[i]
                        first.append((setters[i], y[i]))
            plan[k] = steps
            positions.append((k + 1, tuple(y)))
            settled = y == targets
            k += 1
        self._planned_positions = positions
        return plan

    def planned_rows(self, rows: int, first_row) -> np.ndarray:
        """The surface positions the frame reads of an :meth:`open_loop_plan` run see: ``rows`` x
        surfaces; row 0 is ``first_row`` (what JSBSim held before its first step), row k the
        positions after k frames, plus 0.0 (the FCS's sum turns -0.0 into 0.0)."""
        counts = np.array([k for k, _ in self._planned_positions])
        values = np.array([y for _, y in self._planned_positions], dtype=float).reshape(len(counts), -1)
        after = np.searchsorted(counts, np.arange(1, rows), side="right") - 1
        return np.vstack([np.asarray(first_row, dtype=float).reshape(1, -1), values[after] + 0.0])

    def finish(self, frames_flown: Optional[int] = None) -> None:
        """Leave the servo bank at the final positions (after ``frames_flown`` frames of an
        :meth:`open_loop_plan`)."""
        if frames_flown is not None:
            self.y = list(next(y for k, y in reversed(self._planned_positions) if k <= frames_flown))
        if self.actuators is not None:
            self.actuators.positions.update(zip(self.surfaces, self.y))
