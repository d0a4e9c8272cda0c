"""The controller stage of the per-frame loop: what a flight-control law sees and returns.

A controller is any object with two methods (the protocol :class:`Controller`):

* ``reset(config)`` once before the run, with a :class:`ControllerConfig` (its sample time, the
  aircraft's inputs, the sensor, reference and command vectors in their order, the trim);
* ``step(t, sensors, references) -> commands`` once per controller sample: ``sensors`` maps each
  sensor channel (:data:`uavtools.sensors.CHANNELS`, the UMN 19 of :data:`~uavtools.sensors.SIL_SENSORS`
  first; SI units, rad) to its output ``sensor_delay_frames`` controller samples ago (the delay line
  starts full of the trim's true values, as UMN's Integer Delay starts at the trim point),
  ``references`` maps each of :data:`SIL_REFERENCES` (the UMN 12 reference commands, perturbations
  from the trim) to its value, and ``commands`` maps input names to perturbations that are added
  to the trim inputs (and to any open-loop signal) before the servos.

A controller may also have ``step_vector(t, sensors, references) -> commands`` with sequences in
the order of ``config.sensor_names``, ``config.reference_names`` and ``config.command_names``; the
runner then calls that instead of ``step`` (no dictionaries per sample; the C controllers of
:mod:`uavtools.control.clib` do).

The controller runs at ``controller_rate`` (default the frame rate, UMN 50 Hz; the frame rate must
be a whole multiple of it). At each of its samples it reads the sensors of that frame through the
delay line, and its commands act from that frame on, held (zero-order hold) until its next sample:
a 25 Hz controller in a 50 Hz plant holds each command for two frames.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Protocol, Sequence, runtime_checkable

from ..errors import UavtoolsError

__all__ = ["Controller", "ControllerConfig", "ControllerError", "DEFAULT_SENSOR_DELAY_FRAMES",
           "SIL_REFERENCES", "command_names"]

#: UMN SIL: the sensor bus passes a 2-sample Integer Delay (0.04 s at 50 Hz)
DEFAULT_SENSOR_DELAY_FRAMES = 2
#: the UMN SIL reference commands (``control_SIL`` input 2), perturbations from the trim (rad,
#: rad/s, m/s, m), in order
SIL_REFERENCES = ("phi_cmd", "theta_cmd", "psi_cmd", "p_cmd", "q_cmd", "r_cmd", "ias_cmd", "h_cmd",
                  "gndtrk_cmd", "aoa_cmd", "aos_cmd", "gamma_cmd")


def command_names(registry) -> tuple:
    """The flight-software command vector of an aircraft: in registry order, every input that
    drives a single actuator with gain 1 (its own command; UMN: throttle, elevator, rudder,
    l_aileron, r_aileron, l_flap, r_flap). Combined inputs are left out: the flight code commands
    the surfaces."""
    return tuple(spec.name for spec in registry
                 if len(spec.drives) == 1 and next(iter(spec.drives.values())) == 1.0)


@dataclass(frozen=True)
class ControllerConfig:
    """What a controller is told before a run.

    Attributes
    ----------
    aircraft : str
    frame_period_s : float
        Time between calls (the controller's sample time), s.
    input_names : tuple of str
        The inputs its commands may name.
    sensor_names : tuple of str
        The channels of the ``sensors`` mapping (the UMN 19 first, in their order).
    trim_inputs : mapping of str to float
        The trim inputs the commands are added to.
    trim_state : mapping of str to float
        The trim state (SI, rad).
    sensor_delay_frames : int
        Delay of the sensors, in controller samples.
    command_names : tuple of str
        The command vector (:func:`command_names`; UMN: the 7 surface and throttle commands).
    reference_names : tuple of str
        The reference vector (:data:`SIL_REFERENCES`).
    trim_sensors : mapping of str to float
        The true sensor values at the trim (what the delay line starts with).
    input_ranges : mapping of str to (float, float)
        Each input's range (absolute; a command is a perturbation of the trim within it).
    plant_frame_period_s : float
        The plant's frame period, s.
    planet : str
        The plant's planet (``flat``, ``wgs84``, ``fdc``): what the GPS latitudes and longitudes are
        on (:func:`uavtools.earth.planet_named`).
    terrain_elevation_m : float
        The ground's height above sea level, m: the ``alt`` and ``h`` channels are above it.
    roles : mapping of str to str
        Role (``pitch``, ``roll``, ``yaw``, ``thrust``, ``flap``) -> the aircraft's input that has it.
    """

    aircraft: str
    frame_period_s: float
    input_names: tuple
    sensor_names: tuple
    trim_inputs: Mapping[str, float] = field(default_factory=dict)
    trim_state: Mapping[str, float] = field(default_factory=dict)
    sensor_delay_frames: int = DEFAULT_SENSOR_DELAY_FRAMES
    command_names: tuple = ()
    reference_names: tuple = SIL_REFERENCES
    trim_sensors: Mapping[str, float] = field(default_factory=dict)
    input_ranges: Mapping[str, tuple] = field(default_factory=dict)
    plant_frame_period_s: float = 0.0
    planet: str = "flat"
    terrain_elevation_m: float = 0.0
    roles: Mapping[str, str] = field(default_factory=dict)


@runtime_checkable
class Controller(Protocol):
    """The controller protocol (see the module notes).

    Examples
    --------
    >>> import uavtools as ut
    >>> from uavtools.simulation import Controller
    >>> class PitchDamper:
    ...     def reset(self, config):
    ...         self.q_trim = config.trim_state["q"]
    ...     def step(self, t, sensors, references):
    ...         return {"elevator": 0.05 * (sensors["q"] - self.q_trim)}
    >>> isinstance(PitchDamper(), Controller)
    True
    >>> ut.simulate("UltraStick25e", controller=PitchDamper(), duration=1.0).status
    'completed'
    """

    def reset(self, config: ControllerConfig) -> None:
        ...

    def step(self, t: float, sensors: Mapping[str, float],
             references: Mapping[str, float]) -> Mapping[str, float]:
        ...


class ControllerError(UavtoolsError):
    """A controller failed or returned something that is not a command (caught by the runner)."""


def checked_vector(name: str, t: float, commands, columns: Sequence[int],
                   command_names: Sequence[str]) -> list:
    """A command vector as ``[(input column, value)]``, or ControllerError naming the controller,
    the time and what is wrong (its length, a value that is not a finite number)."""
    try:
        values = [float(v) for v in commands]
    except (TypeError, ValueError):
        raise ControllerError(f"controller {name} at t = {t:.3f} s: step_vector returned "
                              f"{type(commands).__name__}, not {len(columns)} numbers") from None
    if len(values) != len(columns):
        raise ControllerError(f"controller {name} at t = {t:.3f} s: {len(values)} commands, expected "
                              f"{len(columns)} ({', '.join(command_names)})")
    for value, command in zip(values, command_names):
        if not math.isfinite(value):
            raise ControllerError(f"controller {name} at t = {t:.3f} s: command {command} = {value}")
    return list(zip(columns, values))


def checked_commands(name: str, t: float, commands, input_names: Sequence[str]) -> dict:
    """``commands`` as {input: float}, or ControllerError naming the controller and the time."""
    if not isinstance(commands, (dict, Mapping)):
        raise ControllerError(f"controller {name} at t = {t:.3f} s: returned {type(commands).__name__}, "
                              "not a mapping of input name to command")
    out = {}
    for key, value in commands.items():
        if key not in input_names:
            raise ControllerError(f"controller {name} at t = {t:.3f} s: {key!r} is not an input; "
                                  f"inputs: {', '.join(input_names)}")
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise ControllerError(f"controller {name} at t = {t:.3f} s: command {key} = {value!r} "
                                  "is not a number") from None
        if not math.isfinite(number):
            raise ControllerError(f"controller {name} at t = {t:.3f} s: command {key} = {number}")
        out[key] = number
    return out
