""":class:`RunSettings`: how a run flies (its length, rates, seed, environment, sensors, servos,
controller timing, pace), shared by :func:`~uavtools.simulation.simulate`,
:func:`~uavtools.control.sil.run_sil` and :func:`~uavtools.pil.run_pil`, and checked here, once.

What a run flies (the aircraft, the trim, the input signals, the controller and its references)
stays an argument of each runner; every runner also takes each setting as a keyword of its own,
which replaces that field of the ``settings`` it is given (:func:`merged_settings`)::

    quick = RunSettings(duration=5.0, seed=3)
    simulate(trim=level, settings=quick)                # the same run as ...
    simulate(trim=level, duration=5.0, seed=3)          # ... this one
    run_sil("UltraStick25e", "baseline", settings=quick, env=Environment.umn(turbulence=True))
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from ..actuators import ServoBank
from ..environment import Environment
from ..errors import InputError
from ..fdm.session import DEFAULT_DT_S
from ..sensors import SensorSuite
from ..validate import real_number
from .controller import DEFAULT_SENSOR_DELAY_FRAMES

__all__ = ["RunSettings", "SimulationError", "merged_settings", "default_jsbsim_rate",
           "DEFAULT_FRAME_RATE_HZ", "DEFAULT_JSBSIM_RATE_HZ", "RUN_SETTING_NAMES"]

#: JSBSim's step rate at the default frame rate, Hz (the 0.01 s step of ``uavtools.fdm.session``)
DEFAULT_JSBSIM_RATE_HZ = 1.0 / DEFAULT_DT_S
#: frames per second of a run, Hz (the UMN 0.02 s)
DEFAULT_FRAME_RATE_HZ = 50.0
#: longest run, s (a year; the memory check usually refuses far shorter ones)
MAX_DURATION_S = 3.2e7
#: highest frame or JSBSim rate, Hz
MAX_RATE_HZ = 1e5
#: fastest pace, simulated seconds per wall second
MAX_PACE = 1e3
#: the slowest pace (simulated seconds per wall second) and the longest wall time of a paced run
MIN_PACE = 1e-3
MAX_PACED_WALL_S = 86400.0


class SimulationError(InputError):
    """Bad simulation settings (the field and what is allowed are in the message)."""


def default_jsbsim_rate(frame_rate: float) -> float:
    """The JSBSim rate of a run at ``frame_rate`` Hz that gives none: the smallest whole multiple of
    ``frame_rate`` of at least :data:`DEFAULT_JSBSIM_RATE_HZ` (100 Hz at every frame rate that
    divides 100 Hz, such as the default 50 Hz; 200 Hz at 200 Hz frames)."""
    return frame_rate * max(1, math.ceil(DEFAULT_JSBSIM_RATE_HZ / frame_rate - 1e-9))


def _positive(name: str, value, high: float, unit: str) -> float:
    try:
        return real_number(name, value, low=0.0, low_open=True, high=high, unit=unit)
    except InputError as exc:
        raise SimulationError(exc.problem, field=exc.field) from None


def _count(name: str, value) -> int:
    """``value`` as an int if it is a whole number >= 0 (a Python or numpy integer, not a bool)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise SimulationError(f"must be an integer >= 0, not {value!r}", field=name)
    return int(value)


@dataclass(frozen=True)
class RunSettings:
    """How a run flies; every field is checked when the settings are made (a bad one raises
    :class:`SimulationError` naming it and what is allowed).

    Parameters
    ----------
    duration : float
        Simulated time of the whole run, s (at least one frame, at most :data:`MAX_DURATION_S`).
    frame_rate : float
        Frames per second (inputs, environment, controller, sensors, log), Hz.
    jsbsim_rate : float, optional
        JSBSim steps per second, a whole multiple of ``frame_rate``, Hz (default
        :func:`default_jsbsim_rate`: 100 Hz at the default frame rate).
    seed : int
        Seed of the run's one numpy Generator (turbulence, then sensor noise), >= 0.
    env : Environment, optional
        Wind, gust, turbulence, magnetic field (default: all off).
    sensors : SensorSuite, "default" or None
        ``"default"``: the aircraft's sensors (its interface); None: no sensor outputs (a run with
        a controller then uses the default ones, which the controller reads).
    actuators : ServoBank, "default" or None
        ``"default"``: the aircraft's servos; None: surfaces follow the commands at once.
    sensor_delay_frames : int
        Controller samples between a sensor output and the controller seeing it (UMN: 2).
    controller_rate : float, optional
        The controller's rate, Hz (default the frame rate; the frame rate must be a whole multiple
        of it: its commands are held between its samples).
    pace : float, optional
        Run paced to the wall clock, ``pace`` simulated seconds per second (1: real time), at
        least :data:`MIN_PACE` and at most :data:`MAX_PACED_WALL_S` of wall time for the run;
        default as fast as possible.
    allow_unconverged_trim : bool
        Fly from a trim that did not converge (``TrimError.best``); refused otherwise.

    Examples
    --------
    >>> from uavtools import RunSettings
    >>> settings = RunSettings(duration=5.0, frame_rate=50.0)
    >>> settings.frames, settings.jsbsim_rate_hz, settings.jsbsim_steps_per_frame
    (250, 100.0, 2)
    >>> settings.replace(duration=2.0).frames
    100
    >>> RunSettings(frame_rate=-1.0)
    Traceback (most recent call last):
        ...
    uavtools.simulation.settings.SimulationError: frame_rate: must be a number in (0, 100000] Hz, not -1
    """

    duration: float = 10.0
    frame_rate: float = DEFAULT_FRAME_RATE_HZ
    jsbsim_rate: Optional[float] = None
    seed: int = 0
    env: Optional[Environment] = None
    sensors: Union[SensorSuite, str, None] = "default"
    actuators: Union[ServoBank, str, None] = "default"
    sensor_delay_frames: int = DEFAULT_SENSOR_DELAY_FRAMES
    controller_rate: Optional[float] = None
    pace: Optional[float] = None
    allow_unconverged_trim: bool = False

    def __post_init__(self) -> None:
        def store(name: str, value) -> None:
            object.__setattr__(self, name, value)

        store("duration", _positive("duration", self.duration, MAX_DURATION_S, "s"))
        store("frame_rate", _positive("frame_rate", self.frame_rate, MAX_RATE_HZ, "Hz"))
        duration, frame_rate = self.duration, self.frame_rate
        if self.jsbsim_rate is not None:
            store("jsbsim_rate", _positive("jsbsim_rate", self.jsbsim_rate, MAX_RATE_HZ, "Hz"))
        if round(duration * frame_rate) < 1:
            raise SimulationError(f"{duration:g} s is shorter than one frame "
                                  f"({1 / frame_rate:g} s at {frame_rate:g} Hz)", field="duration")
        jsbsim_rate = self.jsbsim_rate_hz
        steps = round(jsbsim_rate / frame_rate)
        if steps < 1 or abs(steps * frame_rate - jsbsim_rate) > 1e-9 * jsbsim_rate:
            raise SimulationError(f"must be a whole multiple of frame_rate ({frame_rate:g} Hz), "
                                  f"not {jsbsim_rate:g} Hz", field="jsbsim_rate")
        store("seed", _count("seed", self.seed))
        env = self.env
        if env is not None and not isinstance(env, Environment):
            raise SimulationError("must be a uavtools.environment.Environment", field="env")
        if env is not None and env.gust is not None and env.gust.start_time_s >= duration:
            raise SimulationError(f"starts at {env.gust.start_time_s:g} s, after the run ends "
                                  f"(duration {duration:g} s)", field="env.gust")
        for name, kind in (("sensors", SensorSuite), ("actuators", ServoBank)):
            value = getattr(self, name)
            if not (value is None or isinstance(value, kind) or (isinstance(value, str) and value == "default")):
                raise SimulationError(f"'default', None or a {kind.__name__}, not {value!r:.60}", field=name)
        store("sensor_delay_frames", _count("sensor_delay_frames", self.sensor_delay_frames))
        if self.controller_rate is not None:
            rate = _positive("controller_rate", self.controller_rate, frame_rate, "Hz")
            every = round(frame_rate / rate)
            if abs(every * rate - frame_rate) > 1e-9 * frame_rate:
                raise SimulationError(f"the frame rate {frame_rate:g} Hz must be a whole "
                                      f"multiple of it, not {rate:g} Hz", field="controller_rate")
            store("controller_rate", rate)
        if self.pace is not None:
            pace = _positive("pace", self.pace, MAX_PACE, "")
            if pace < MIN_PACE or duration / pace > MAX_PACED_WALL_S:
                raise SimulationError(f"{pace:g} simulated s per wall s would take {duration / pace:.3g} s "
                                      f"of wall time for this {duration:g} s run; pace must be at least "
                                      f"{MIN_PACE:g} and the paced run at most {MAX_PACED_WALL_S:g} s of wall time",
                                      field="pace")
            store("pace", pace)
        if not isinstance(self.allow_unconverged_trim, (bool, np.bool_)):
            raise SimulationError(f"True or False, not {self.allow_unconverged_trim!r:.40}",
                                  field="allow_unconverged_trim")
        store("allow_unconverged_trim", bool(self.allow_unconverged_trim))

    # --- what the run derives from them ------------------------------------------------------------
    @property
    def jsbsim_rate_hz(self) -> float:
        """JSBSim steps per second: ``jsbsim_rate``, or :func:`default_jsbsim_rate` of the frame rate."""
        return self.jsbsim_rate if self.jsbsim_rate is not None else default_jsbsim_rate(self.frame_rate)

    @property
    def frames(self) -> int:
        """Frames of the whole run."""
        return int(round(self.duration * self.frame_rate))

    @property
    def jsbsim_steps_per_frame(self) -> int:
        """JSBSim steps in one frame."""
        return round(self.jsbsim_rate_hz / self.frame_rate)

    @property
    def frames_per_controller_sample(self) -> int:
        """Frames between two controller samples (1: every frame)."""
        return 1 if self.controller_rate is None else round(self.frame_rate / self.controller_rate)

    @property
    def environment(self) -> Environment:
        """``env``, or the still air of ``Environment()`` when it is None."""
        return self.env if self.env is not None else Environment()

    def replace(self, **fields: Any) -> "RunSettings":
        """These settings with ``fields`` changed (checked again).

        Parameters
        ----------
        **fields : RunSettings fields
            Field names and their new values.

        Returns
        -------
        RunSettings
        """
        return merged_settings(self, fields, caller="RunSettings.replace")


#: the fields of RunSettings, in their order: the keywords every runner takes for its settings
RUN_SETTING_NAMES = tuple(f.name for f in dataclasses.fields(RunSettings))


def merged_settings(settings: Optional[RunSettings], options: Mapping[str, Any], *,
                    default: Optional[RunSettings] = None, caller: str = "simulate",
                    parameters: Sequence[str] = ()) -> RunSettings:
    """``settings`` (or ``default`` when None) with the fields named in ``options`` replaced.

    Parameters
    ----------
    settings : RunSettings, optional
        The settings given to the runner.
    options : mapping
        Keywords given to the runner besides its own parameters: each must be a field of
        :class:`RunSettings` (:data:`RUN_SETTING_NAMES`).
    default : RunSettings, optional
        The runner's own defaults (default ``RunSettings()``).
    caller : str
        The runner's name, for the message.
    parameters : sequence of str
        The runner's own parameters, listed in the message about an unknown keyword.

    Returns
    -------
    RunSettings

    Raises
    ------
    SimulationError
        For ``settings`` that are not a RunSettings, a keyword that is neither a setting nor a
        parameter of ``caller`` (naming it and every allowed one), or a bad value (naming its field).
    """
    if settings is None:
        settings = default if default is not None else RunSettings()
    elif not isinstance(settings, RunSettings):
        raise SimulationError(f"must be a uavtools.simulation.RunSettings, not "
                              f"{type(settings).__name__}", field="settings")
    unknown = [str(name) for name in options if name not in RUN_SETTING_NAMES]
    if unknown:
        own = f"its parameters {', '.join(parameters)} and " if parameters else ""
        raise SimulationError(f"not {'an option' if len(unknown) == 1 else 'options'} "
                              f"of {caller}(); it takes {own}the run settings {', '.join(RUN_SETTING_NAMES)}",
                              field=', '.join(unknown))
    return dataclasses.replace(settings, **options) if options else settings
