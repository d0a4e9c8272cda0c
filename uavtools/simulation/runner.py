"""``simulate``: a nonlinear JSBSim run from a trim with inputs, environment, actuators, sensors and,
optionally, a controller in the loop.

How the run flies (length, rates, seed, environment, sensors, servos, controller timing, pace) is a
:class:`~uavtools.simulation.settings.RunSettings`, checked once where it is made; ``simulate``
checks only what needs the aircraft (the trim, the input signals against its travel, the memory).

The per-frame loop (``frame_rate``, default 50 Hz = the UMN 0.02 s; JSBSim integrates ``jsbsim_rate``
/ ``frame_rate`` steps per frame) runs these stages, in order (:mod:`uavtools.simulation.stages`):

1. environment: the gust and turbulence of the previous frame go to JSBSim (the UMN Memory block);
2. controller: trim + open-loop signal + the controller's perturbation (:mod:`.controller`), which
   sees the sensors of this frame and the frames before it through the sensor delay;
3. servos and JSBSim steps: the UMN servo solved exactly at every JSBSim step drives each surface;
4. frame read, with a stop on NaN in the state, airspeed <= 0 or height below ground (the log is
   kept);
5. sensors (every frame when a controller reads them; otherwise once for the whole run, with the
   same numbers);
6. log.

A run without a controller or a pace takes the open-loop path (:meth:`_Run._fly_open_loop`), with
the same log bit for bit: the servo writes of every frame are worked out before it flies
(:meth:`~uavtools.simulation.stages.ActuatorStage.open_loop_plan`), the surface positions it
writes are not read back (:func:`~uavtools.fdm.frame.written_surface_signals`), the divergence
checks run over blocks of frames, and Python's garbage collector pauses. A run with a controller
makes its sensors of a frame as lists (:meth:`~uavtools.fdm.frame.FrameReader.si_vector`,
:meth:`~uavtools.sensors.SensorSuite.frame_measurer`), with the numbers of the whole-run form.

The steady wind is JSBSim's own NED wind; the run starts with the ground velocity of the trimmed air
velocity plus the wind, so the air-relative motion is the trim's. Default JSBSim rate 100 Hz with
Adams-Bashforth 2 integrators (``uavtools.fdm.session``; within 2.2 % of a 4 kHz solution on a
doublet, stable for the fastest mode, roll subsidence at |lambda| dt = 0.16).
"""

from __future__ import annotations

import contextlib
import gc
import math
import os
import time
from array import array
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Union

import numpy as np

from ..actuators import ServoBank
from ..fdm.frame import SPECIFIC_FORCE, AirWriter, FrameReader, InputWriter, written_surface_signals
from ..fdm.plant import plant_for
from ..sensors import (
    CHANNEL_UNITS,
    CHANNELS,
    FRAME_SIGNALS,
    SIL_SENSORS,
    SensorSuite,
    frame_truth,
    ned_to_body,
    sensor_truth,
)
from ..state import BODY_VELOCITY, EULER_ANGLES
from ..trimming.result import TrimResult
from ..trimming.solver import trim_plant
from ..validate import choice, real_number
from .controller import SIL_REFERENCES, ControllerConfig, ControllerError, command_names
from .log import SimulationLog
from .settings import (
    DEFAULT_FRAME_RATE_HZ,
    DEFAULT_JSBSIM_RATE_HZ,
    RunSettings,
    SimulationError,
    merged_settings,
)
from .signals import Signal, sample
from .stages import ActuatorStage, AirStage, CommandStage, SensorDelay

__all__ = ["simulate", "SimulationError", "signal_catalog", "DEFAULT_JSBSIM_RATE_HZ",
           "DEFAULT_FRAME_RATE_HZ", "log_memory_bytes", "available_memory_bytes", "RunSettings"]

#: doubles per logged channel and frame at a run's peak memory (see log_memory_bytes)
PEAK_DOUBLES_PER_CHANNEL = 3
#: signals derived from the frame reads (not read from JSBSim)
_DERIVED = (
    ("Xe", "m", "north position from the trim origin (the planet's radii there)"),
    ("Ye", "m", "east position from the start"),
    ("Ze", "m", "down position (-height)"),
    *SPECIFIC_FORCE,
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
_APPLIED = ("gust_u", "gust_v", "gust_w", "turb_p", "turb_q", "turb_r")
#: runs without a controller or a pace take the open-loop path (:meth:`_Run._fly_open_loop`),
#: which gives the per-frame loop's log bit for bit; it checks for a divergence at the end of each
#: block of this many frames
OPEN_LOOP_FAST_PATH = True
OPEN_LOOP_BLOCK_FRAMES = 250
#: the sensor channels a controller sees: the UMN SIL vector first, then the others
CONTROLLER_SENSORS = SIL_SENSORS + tuple(n for n in CHANNELS if n not in SIL_SENSORS)
#: what simulate() takes besides the run settings (RunSettings fields)
SIMULATE_PARAMETERS = ("aircraft", "trim", "inputs", "settings", "root", "planet", "plant", "controller",
                       "references")


@dataclass(frozen=True)
class _Channel:
    name: str
    unit: str
    description: str


def signal_catalog(plant, sensors: bool = True) -> list[_Channel]:
    """Every signal a run of ``plant``'s aircraft logs, with unit and description (the ICD).

    Parameters
    ----------
    plant : Plant
        The aircraft.
    sensors : bool
        Include the sensor outputs.

    Returns
    -------
    list
        Channels with ``name``, ``unit`` and ``description``.

    Examples
    --------
    >>> from uavtools.fdm import open_plant
    >>> from uavtools.simulation import signal_catalog
    >>> channels = signal_catalog(open_plant("UltraStick25e"))
    >>> [(c.name, c.unit) for c in channels[:3]]
    [('time', 's'), ('phi', 'rad'), ('theta', 'rad')]
    """
    out = [_Channel("time", "s", "frame time")]
    out += [_Channel(s.name, s.unit, s.description) for s in FrameReader(plant).logged]
    out += [_Channel(n, u, d) for n, u, d in _DERIVED]
    out += [_Channel(f"cmd_{n}", c.unit, f"{n} command (trim + signal)") for n, c in plant.inputs.items()]
    if sensors:
        out += [_Channel(f"sensor_{n}", u, f"{n} sensor output") for n, u in CHANNEL_UNITS.items()]
    return out


def available_memory_bytes() -> Optional[int]:
    """Memory the system can give this process without swapping (Linux ``MemAvailable``), or None."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def log_memory_bytes(frames: int, channels: int) -> int:
    """The memory a run of ``frames`` frames needs at its peak, bytes: the frame reads (one double
    per JSBSim signal) and the log made from them (one double per channel) exist together for a
    moment, plus the per-frame commands, noise and turbulence series drawn beforehand; taken as
    ``PEAK_DOUBLES_PER_CHANNEL`` doubles per channel and frame."""
    return int(frames) * int(channels) * 8 * PEAK_DOUBLES_PER_CHANNEL


def _check_memory(duration: float, frame_rate: float, frames: int, channels: int) -> None:
    need = log_memory_bytes(frames, channels)
    available = available_memory_bytes()
    if available is None or need <= available:
        return
    longest = duration * available / need
    raise SimulationError(
        f"{duration:g} s at {frame_rate:g} Hz is {frames} frames of {channels} logged "
        f"signals; the run would need about {need / 1e9:.3g} GB at its peak and this machine has "
        f"{available / 1e9:.3g} GB available. The longest run it holds is about {longest:.4g} s; "
        "split a longer one into runs that start where the last one ended", field="duration")


def simulate(aircraft: Union[str, None] = None, trim: Optional[TrimResult] = None,
             inputs: Optional[Signal] = None, *, settings: Optional[RunSettings] = None, root=None,
             planet: str = "flat", plant=None, controller=None,
             references: Union[Mapping[str, float], Signal, None] = None, **options: Any) -> SimulationLog:
    """Fly the aircraft from a trim.

    Parameters
    ----------
    aircraft : str, optional
        Aircraft name (default: the trim's, else ``UltraStick25e``).
    trim : TrimResult, optional
        Starting point (default: straight and level at the aircraft's initial speed).
    inputs : Signal, optional
        Added to the trim inputs (:mod:`uavtools.simulation.signals`).
    settings : RunSettings, optional
        How the run flies: duration, frame and JSBSim rates, seed, environment, sensors,
        actuators, sensor delay, controller rate, pace (default ``RunSettings()``: 10 s at 50 Hz).
    root : str or pathlib.Path, optional
        JSBSim root when no trim is given.
    planet : {"flat", "wgs84", "fdc"}
        When no trim is given.
    plant : Plant, optional
        The plant to fly (default: the trim's, or one opened from its ``plant_spec``).
    controller : Controller, optional
        A flight-control law in the loop (:mod:`uavtools.simulation.controller`); its commands are
        perturbations added to the trim and the open-loop ``inputs``.
    references : mapping or Signal, optional
        Reference commands handed to the controller (names of
        :data:`~uavtools.simulation.controller.SIL_REFERENCES`, perturbations from the trim):
        constants, or a signal of time (:mod:`uavtools.control.references`); the others are 0.
    **options : RunSettings fields
        Fields of :class:`~uavtools.simulation.settings.RunSettings` (``duration``, ``frame_rate``,
        ``jsbsim_rate``, ``seed``, ``env``, ``sensors``, ``actuators``, ``sensor_delay_frames``,
        ``controller_rate``, ``pace``, ``allow_unconverged_trim``), each replacing that field of
        ``settings``.

    Returns
    -------
    SimulationLog
        ``status`` "diverged" (or "controller error") with a ``message`` if the run stopped early.

    Raises
    ------
    SimulationError
        A setting out of its range or a keyword that is no setting (named in the message), a
        signal or gust that starts after the run ends, a signal beyond an input's travel, a trim
        that did not converge, or a run whose log would not fit in the memory available
        (:func:`log_memory_bytes`).

    Examples
    --------
    >>> import uavtools as ut
    >>> from uavtools.simulation import Doublet
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    >>> log = ut.simulate(trim=result, inputs=Doublet("elevator", 0.5, 1.0, -0.05), duration=3.0)
    >>> log.status, len(log), log.metadata["frame_rate_hz"]
    ('completed', 150, 50.0)
    >>> print(f"largest pitch rate {abs(log['q']).max():.3f} rad/s")
    largest pitch rate 0.360 rad/s
    """
    settings = merged_settings(settings, options, caller="simulate", parameters=SIMULATE_PARAMETERS)
    _check_inputs(inputs, settings.duration)
    plant, trim = _plant_and_trim(aircraft, trim, plant, root, planet, settings.allow_unconverged_trim)
    _check_memory(settings.duration, settings.frame_rate, settings.frames,
                  len(signal_catalog(plant, settings.sensors is not None)))
    sensors, actuators = _sensors_and_servos(plant, settings, controller)
    _check_references(references)
    return _Run(plant, trim, inputs, settings, sensors, actuators, controller, references).fly()


def _check_inputs(inputs, duration: float) -> None:
    if inputs is not None and not isinstance(inputs, Signal):
        raise SimulationError(f"must be a Signal (Doublet, Step, ...), not {type(inputs).__name__}", field="inputs")
    if inputs is not None and inputs.start_s >= duration:
        raise SimulationError(f"the signal starts at {inputs.start_s:g} s, after the run ends "
                              f"(duration {duration:g} s); start it within the run", field="inputs")


def _plant_and_trim(aircraft, trim, plant, root, planet: str, allow_unconverged_trim: bool):
    """The plant to fly and the trim to start from (trimmed here when none is given)."""
    choice("planet", planet, ("flat", "wgs84", "fdc"))
    if trim is not None and plant is None and isinstance(trim, TrimResult) and planet != "flat" \
            and trim.plant_spec is not None and trim.plant_spec.planet != planet:
        raise SimulationError(f"the trim was made on the {trim.plant_spec.planet!r} planet; a run "
                              f"from it flies there, not on {planet!r} (trim on that planet instead)", field="planet")
    if trim is None:
        plant = plant or plant_for(aircraft or "UltraStick25e", root, planet)
        trim = trim_plant(plant, {})
    elif not isinstance(trim, TrimResult):
        raise SimulationError(f"must be a TrimResult, not {type(trim).__name__}", field="trim")
    elif aircraft is not None and aircraft != trim.aircraft:
        raise SimulationError(f"{aircraft!r} differs from the trim's {trim.aircraft!r}", field="aircraft")
    if not trim.converged and not allow_unconverged_trim:
        raise SimulationError(f"not converged (largest residual {trim.max_residual:.3g}); the run "
                              "would start from a state that is not steady. Pass "
                              "allow_unconverged_trim=True to fly it anyway", field="trim")
    return plant or trim.open_plant(), trim


def _sensors_and_servos(plant, settings: RunSettings, controller):
    """The SensorSuite (or None) and the ServoBank (or None) of the run: ``"default"`` the
    aircraft's; a controller always gets sensors to read."""
    interface = plant.interface
    sensors, actuators = settings.sensors, settings.actuators
    if isinstance(sensors, str):                   # "default" (RunSettings allows no other string)
        sensors = SensorSuite.from_description(interface) if interface else None
    if isinstance(actuators, str):
        actuators = ServoBank.from_description(interface) if interface else None
    if actuators is not None and not plant.registry.surfaces:
        raise SimulationError("servos need an aircraft with servo-driven surfaces (other "
                              "aircraft have their own FCS); pass actuators=None", field="actuators")
    if controller is not None:
        if not (callable(getattr(controller, "reset", None)) and callable(getattr(controller, "step", None))):
            raise SimulationError("needs reset(config) and step(t, sensors, references) "
                                  "methods (uavtools.simulation.controller)", field="controller")
        if sensors is None:
            sensors = SensorSuite.from_description(interface) if interface else SensorSuite()
    return sensors, actuators


def _check_references(references) -> None:
    if references is None:
        return
    names = (references.values(np.zeros(1)).keys() if isinstance(references, Signal)
             else references.keys() if isinstance(references, Mapping) else None)
    if names is None:
        raise SimulationError("must be a mapping of reference name to value or a "
                              f"Signal, not {type(references).__name__}", field="references")
    unknown = [n for n in names if n not in SIL_REFERENCES]
    if unknown:
        raise SimulationError(f"{', '.join(map(str, unknown))} not reference commands; "
                              f"they are {', '.join(SIL_REFERENCES)}", field="references")


def _divergence(reader, row, t: float) -> str:
    """Why the frame read ``row`` stops the run ("" if it does not): NaN in the state, airspeed
    <= 0 or height below the ground."""
    first, last = reader.state_slice
    if math.isnan(sum(row[first:last])):
        return f"stopped at t = {t:.3f} s: NaN in the state"
    V = row[reader.index["V_s"]] * reader.scale("V_s")
    if not V > 0.0:
        return f"stopped at t = {t:.3f} s: airspeed {V:.3g} m/s <= 0"
    h = row[reader.index["h"]] * reader.scale("h")
    if not h >= reader.ground_height_m:
        return f"stopped at t = {t:.3f} s: height above ground {h:.3g} m < 0 (ground contact)"
    return ""


@contextlib.contextmanager
def _collector_paused():
    """Python's cyclic garbage collector off while an open-loop run sets up and flies: its stages
    and frames make thousands of lists and no reference cycle, and the collections of the whole
    heap that those lists trigger cost milliseconds (no user code runs there: a controller's run
    keeps the collector)."""
    was_on = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_on:
            gc.enable()


def _block_is_sound(reader, rows, start: int, width: int) -> bool:
    """Whether no row of the log from frame ``start`` on can stop the run (:func:`_divergence`:
    a state that is not finite, airspeed <= 0, height below ground), vectorised over the block."""
    block = np.frombuffer(rows, dtype=float)[start * width:].reshape(-1, width)
    first, last = reader.state_slice
    airspeed = block[:, reader.index["V_s"]] * reader.scale("V_s")
    height = block[:, reader.index["h"]] * reader.scale("h")
    return bool(np.all(airspeed > 0.0) and np.all(height >= reader.ground_height_m)
                and np.all(np.isfinite(block[:, first:last])))


class _Run:
    """One run: sets up the stages, flies the frames, assembles the log."""

    def __init__(self, plant, trim, inputs, settings: RunSettings, sensors, actuators, controller,
                 references):
        self.plant, self.trim, self.env = plant, trim, settings.environment
        self.sensors, self.actuators = sensors, actuators
        self.frame_rate, self.steps = settings.frame_rate, settings.jsbsim_steps_per_frame
        #: simulated seconds per wall second (None: as fast as possible)
        self.pace = settings.pace
        self.frames = settings.frames
        self.times = np.arange(self.frames) / self.frame_rate
        self.rng = np.random.default_rng(settings.seed)
        self.seed = settings.seed
        self.input_names = list(plant.input_names)
        signal = sample(inputs, self.times, self.input_names)
        for i, name in enumerate(self.input_names):
            spec = plant.inputs[name].spec
            peak = float(np.max(np.abs(signal[:, i]))) if len(signal) else 0.0
            if peak > spec.maximum - spec.minimum:
                unit = "" if spec.unit == "1" else f" {spec.unit}"
                raise SimulationError(f"the signal on {name} reaches {peak:g}{unit}, more than "
                                      f"its whole travel ({spec.minimum:g}..{spec.maximum:g}{unit})", field="inputs")
        self.commands = trim.u[None, :] + signal
        self.controller, self.delay = controller, settings.sensor_delay_frames
        self.every = settings.frames_per_controller_sample
        #: frames x SIL_REFERENCES: the reference commands of every frame
        self.references = np.zeros((self.frames, len(SIL_REFERENCES)))
        if isinstance(references, Signal):
            self.references = sample(references, self.times, SIL_REFERENCES)
        elif references:
            for name, value in references.items():
                self.references[:, SIL_REFERENCES.index(name)] = real_number(
                    f"references {name}", value)
        self.field_ned = tuple(self.env.magnetic_field.ned_nT)
        self.air_writer = AirWriter(plant)
        self._free_flight = contextlib.ExitStack()
        #: how the frames were flown: "per frame", or "open loop" (no controller, no pace)
        self.path = "per frame"
        self.open_loop = OPEN_LOOP_FAST_PATH and controller is None and self.pace is None

    def fly(self) -> SimulationLog:
        plant = self.plant
        plant.session.activate()
        try:
            with plant.jsbsim_errors(), (_collector_paused() if self.open_loop else contextlib.nullcontext()):
                return self._fly()
        finally:
            self.air_writer.still_air()
            self._free_flight.close()

    # --- set-up --------------------------------------------------------------------------------------
    def _start(self) -> None:
        """The trimmed air velocity plus the steady wind, in still gusts; run_ic twice, so that the
        integrators' derivative history holds this state's derivatives."""
        plant, trim = self.plant, self.trim
        self.wind_ned = self.env.wind.ned_mps() if self.env.wind else np.zeros(3)
        x0 = trim.x.copy()
        x0[BODY_VELOCITY] = x0[BODY_VELOCITY] + np.array(ned_to_body(*x0[EULER_ANGLES], self.wind_ned))
        plant.reset()                  # the run does not depend on what ran on the plant before
        self.air_writer.calm()
        self.air_writer.set_steady_wind(self.wind_ned)
        plant.apply(x0, trim.u)
        plant.apply(x0, trim.u)
        plant.set_integration(1.0 / (self.frame_rate * self.steps))
        # from here JSBSim flies: the fuel burns, the alphadot terms take JSBSim's own alphadot
        self._free_flight.enter_context(plant.free_flight())

    def _fly(self) -> SimulationLog:
        plant = self.plant
        if self.env.turbulence is not None and not self.air_writer.has_turbulence_rates:
            raise SimulationError("needs a uavtools aircraft (turbulence-rate inputs)", field="env.turbulence")
        self._start()
        dt_frame = 1.0 / self.frame_rate
        air = AirStage(self.env, self.air_writer, self.trim, plant.span_m, self.frames, dt_frame,
                       self.rng)
        noise = self.sensors.draw_noise(self.frames, dt_frame, self.rng) if self.sensors else {}
        # the open loop knows the surface positions it writes; the per-frame loop reads them
        reader = FrameReader(plant, written_surface_signals(plant) if self.open_loop else ())
        config = measure = None
        if self.controller is not None:
            truth = frame_truth(self.field_ned)
            frame_signals = reader.si_vector(FRAME_SIGNALS)
            trim_sensors = dict(zip(CHANNELS, truth(frame_signals(reader.read()), (0.0,) * len(_APPLIED))))
            config = ControllerConfig(
                plant.aircraft, dt_frame * self.every, tuple(self.input_names), CONTROLLER_SENSORS,
                dict(self.trim.inputs), dict(self.trim.state), self.delay,
                command_names(plant.registry), SIL_REFERENCES,
                {n: trim_sensors[n] for n in CONTROLLER_SENSORS},
                {n: (c.spec.minimum, c.spec.maximum) for n, c in plant.inputs.items()}, dt_frame,
                plant.planet, plant.session.terrain_elevation_m or 0.0,
                {spec.role: spec.name for spec in plant.registry if spec.role})
            measure = self.sensors.frame_measurer(noise, self.field_ned)
        writer = InputWriter(plant, plant.registry.surfaces)
        commands = CommandStage(plant, self.commands, writer, self.controller, config, self.references,
                                self.every)
        actuator = ActuatorStage(writer, commands.surfaces, self.actuators, self.steps,
                                 1.0 / (self.frame_rate * self.steps),
                                 commands.surface_targets[0].tolist())
        # the log grows as flat arrays of doubles (8 bytes a value, no per-frame Python objects)
        rows, applied, seen_values = array("d"), array("d"), array("d")
        zero = (0.0,) * len(_APPLIED)
        i_phi, i_theta, i_psi = (reader.index[n] for n in ("phi", "theta", "psi"))
        i_V, s_V = reader.index["V_s"], reader.scale("V_s")
        i_h, s_h = reader.index["h"], reader.scale("h")
        ground = reader.ground_height_m
        first, last = reader.state_slice
        delay, seen_names = None, None
        status, message = "completed", ""
        times, windy, controlled = self.times.tolist(), air.windy, self.controller is not None
        pace = self.pace
        # the stages' per-frame methods bound once (the loop below runs every frame)
        read, air_step, command_frame, actuate = reader.read, air.step, commands.frame, actuator.frame
        log_row, log_applied, isnan = rows.fromlist, applied.extend, math.isnan
        flown = None                   # the per-frame loop's servos hold their own positions
        wall_start = time.perf_counter()
        row = read()
        first_unread = reader.read_unread()
        if self.open_loop:                                     # open loop: the fast path
            status, message, flown = self._fly_open_loop(reader, air, commands, actuator, rows, applied, row)
            self.path = "open loop"
        else:
            for k in range(self.frames):
                if pace is not None:                           # paced to the wall clock
                    lag = times[k] / pace - (time.perf_counter() - wall_start)
                    if lag > 0:
                        time.sleep(lag)
                log_row(row)                                   # log
                in_effect = air.in_effect if windy else zero   # the gust this row's air data saw
                log_applied(in_effect)
                seen = None
                if controlled:                                 # sensors, through the delay line
                    signals = frame_signals(row)
                    measured = measure(signals, in_effect, k)
                    seen_values.fromlist(measured)
                    if delay is None:
                        seen_names = CHANNELS
                        delay = SensorDelay(self.delay, truth(signals, in_effect))
                    if k % self.every == 0:                    # a controller sample
                        seen = delay.push(measured)
                V = row[i_V] * s_V
                if not (V > 0.0 and row[i_h] * s_h >= ground) or isnan(sum(row[first:last])):
                    status, message = "diverged", _divergence(reader, row, times[k])
                    break
                t = times[k]
                if windy:                                      # environment
                    air_step(k, t, row[i_phi], row[i_theta], row[i_psi], V)
                try:                                           # controller
                    targets, direct = command_frame(k, t, seen)
                except ControllerError as exc:
                    status, message = "controller error", str(exc)
                    break
                actuate(targets, direct)                       # servos and JSBSim steps
                row = read()                                   # frame read
        actuator.finish(flown)
        commands.finish()
        done = len(rows) // len(reader.signals)
        if len(applied) < done * len(_APPLIED):          # the open loop in still air logs none
            applied.extend([0.0] * (done * len(_APPLIED) - len(applied)))
        measured = None
        if seen_names:
            table = np.frombuffer(seen_values, dtype=float).reshape(done, len(seen_names))
            measured = {n: table[:, i].copy() for i, n in enumerate(seen_names)}
        unread = {}
        if reader.unread:
            positions = actuator.planned_rows(done, first_unread)
            index = {f"{name}_pos": i for i, name in enumerate(commands.surfaces)}
            unread = {s.name: positions[:, index[s.name]] for s in reader.unread}
        return self._log(reader, np.frombuffer(rows, dtype=float).reshape(done, len(reader.signals)),
                         np.frombuffer(applied, dtype=float).reshape(done, len(_APPLIED)), noise,
                         status, message, measured, unread)

    def _fly_open_loop(self, reader, air, commands, actuator, rows, applied, row):
        """The frames of a run without a controller or a pace: the same stages in the same order
        as the per-frame loop, with the servo writes of every frame made before the run
        (:meth:`ActuatorStage.open_loop_plan`, the same numbers), so that most frames are the
        frame read, the environment and JSBSim's steps; the divergence checks run over each block
        of ``OPEN_LOOP_BLOCK_FRAMES`` frames at its end, and a divergence cuts the log at the
        same frame with the same message. (status, message, frames flown); the log rows are in
        ``rows`` and ``applied`` (none in still air)."""
        plan = actuator.open_loop_plan(commands.surface_targets, commands.direct_values)
        read, air_step, step = reader.read, air.step, actuator.writer.step
        log_row, log_applied = rows.fromlist, applied.extend
        times, windy = self.times.tolist(), air.windy
        i_phi, i_theta, i_psi = (reader.index[n] for n in ("phi", "theta", "psi"))
        i_V, s_V = reader.index["V_s"], reader.scale("V_s")
        width = len(reader.signals)
        two = self.steps == 2                   # the default: 50 Hz frames, 100 Hz JSBSim
        steps = range(self.steps)
        in_effect = air.in_effect
        for start in range(0, self.frames, OPEN_LOOP_BLOCK_FRAMES):
            end = min(start + OPEN_LOOP_BLOCK_FRAMES, self.frames)
            failure = None
            try:
                for k in range(start, end):
                    log_row(row)
                    if windy:                  # the gust in this row's air data, then this frame's
                        log_applied(in_effect)
                        in_effect = air_step(k, times[k], row[i_phi], row[i_theta], row[i_psi],
                                             row[i_V] * s_V)
                    writes = plan[k]
                    if writes is None:
                        if two:
                            step()
                            step()
                        else:
                            for _ in steps:
                                step()
                    else:
                        for step_writes in writes:
                            for setter, value in step_writes:
                                setter(value)
                            step()
                    row = read()
            except Exception as exc:      # JSBSim after a divergence in this block: see below
                failure = exc
            if failure is not None or not _block_is_sound(reader, rows, start, width):
                # the exact per-frame test, row by row, finds the frame and says why
                block_rows = np.frombuffer(rows, dtype=float)[start * width:].reshape(-1, width).tolist()
                for j, frame_row in enumerate(block_rows):
                    message = _divergence(reader, frame_row, times[start + j])
                    if message:
                        done = start + j + 1           # the diverged row is logged, as per frame
                        del rows[done * width:]
                        if windy:
                            del applied[done * len(_APPLIED):]
                        return "diverged", message, done - 1
                if failure is not None:
                    raise failure
        return "completed", "", self.frames

    # --- the log ---------------------------------------------------------------------------------------
    def _log(self, reader, raw, applied, noise, status, message, measured=None,
             unread=None) -> SimulationLog:
        """The log; ``measured``: the sensor outputs the controller saw, frame by frame (else the
        sensors are evaluated here for the whole run, with the same noise); ``unread``: the
        values of the reader's unread signals (raw, by name)."""
        plant = self.plant
        read = reader.to_si(raw, in_place=True)
        unread = unread or {}
        specific_force = {name: read.pop(name) for name, _, _ in SPECIFIC_FORCE}
        signals = {s.name: (read[s.name] if s.name in read else unread[s.name] * s.scale)
                   for s in reader.logged}
        signals.update(specific_force)
        units = {"time": "s", **{s.name: s.unit for s in reader.logged}}
        descriptions = {"time": "frame time", **{s.name: s.description for s in reader.logged}}
        north, east = plant.local_position(signals["lat"], signals["lon"], signals["h"])
        extra = {"Xe": north, "Ye": east, "Ze": -signals["h"]}
        for name, _, _ in SPECIFIC_FORCE:
            extra[name] = signals.pop(name)
        n = len(raw)
        for i, axis in enumerate("ned"):
            extra[f"wind_{axis}"] = np.full(n, self.wind_ned[i])
        for i, name in enumerate(_APPLIED):
            extra[name] = applied[:, i]
        for i, axis in enumerate("ned"):
            extra[f"mag_{axis}"] = np.full(n, self.field_ned[i])
        for name, unit, description in _DERIVED:
            signals[name] = extra[name]
            units[name], descriptions[name] = unit, description
        for i, name in enumerate(self.input_names):
            signals[f"cmd_{name}"] = self.commands[:n, i]
            units[f"cmd_{name}"] = plant.inputs[name].unit
            descriptions[f"cmd_{name}"] = f"{name} command (trim + signal)"
        if self.sensors is not None:
            if measured is not None:
                outputs = measured
            else:
                truth = sensor_truth(signals, self.field_ned, np.cos, np.sin)
                outputs = self.sensors.measure(truth, {k: (v[:n] if isinstance(v, np.ndarray) else v)
                                                       for k, v in noise.items()})
            for name, values in outputs.items():
                signals[f"sensor_{name}"] = values
                units[f"sensor_{name}"] = CHANNEL_UNITS[name]
                descriptions[f"sensor_{name}"] = f"{name} sensor output"
        meta = {"aircraft": self.trim.aircraft, "seed": self.seed, "frame_rate_hz": self.frame_rate,
                "jsbsim_rate_hz": self.frame_rate * self.steps, "environment": repr(self.env),
                "actuators": self.actuators is not None, "sensors": self.sensors is not None,
                "path": self.path, "planet": plant.planet,
                "terrain_elevation_m": plant.session.terrain_elevation_m,
                "controller": (getattr(self.controller, "name", None) or type(self.controller).__name__)
                if self.controller is not None else None}
        return SimulationLog(self.times[:n], signals, units, descriptions, status, message, meta)

