"""The controller stage of the per-frame loop: what a flight-control law sees and returns.

A controller is any object with two methods (the protocol :class:`Controller`):

* ``reset(config)`` once before the run, with a :class:`ControllerConfig` (frame period, the
  aircraft's inputs and sensor channels, the trim);
* ``step(t, sensors, references) -> commands`` once per frame: ``sensors`` maps each sensor channel
  (:data:`uavtools.sensors.CHANNELS`, SI units, rad) to its output ``sensor_delay_frames`` frames
  ago (the delay line starts full of the trim's true values, as UMN's Integer Delay starts at the
  trim point), ``references`` maps command names to values (empty unless the run gives some), and
  ``commands`` maps input names to perturbations that are added to the trim inputs (and to any
  open-loop signal) before the servos, in this same frame.

The controller runs in the loop after the environment stage and before the servos; its commands act
in the JSBSim steps of its frame, and it sees the sensors of that frame and the ones before it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Protocol, Sequence, runtime_checkable

from ..errors import UavtoolsError

__all__ = ["Controller", "ControllerConfig", "ControllerError", "DEFAULT_SENSOR_DELAY_FRAMES"]

#: UMN SIL: the sensor bus passes a 2-sample Integer Delay (0.04 s at 50 Hz)
DEFAULT_SENSOR_DELAY_FRAMES = 2


@dataclass(frozen=True)
class ControllerConfig:
    """What a controller is told before a run.

    Attributes
    ----------
    aircraft : str
    frame_period_s : float
        Time between calls, s.
    input_names : tuple of str
        The inputs its commands may name.
    sensor_names : tuple of str
        The channels of the ``sensors`` mapping.
    trim_inputs : mapping of str to float
        The trim inputs the commands are added to.
    trim_state : mapping of str to float
        The trim state (SI, rad).
    sensor_delay_frames : int
    """

    aircraft: str
    frame_period_s: float
    input_names: tuple
    sensor_names: tuple
    trim_inputs: Mapping[str, float] = field(default_factory=dict)
    trim_state: Mapping[str, float] = field(default_factory=dict)
    sensor_delay_frames: int = DEFAULT_SENSOR_DELAY_FRAMES


@runtime_checkable
class Controller(Protocol):
    """The controller protocol (see the module notes)."""

    def reset(self, config: ControllerConfig) -> None:
        ...

    def step(self, t: float, sensors: Mapping[str, float],
             references: Mapping[str, float]) -> Mapping[str, float]:
        ...


class ControllerError(UavtoolsError):
    """A controller failed or returned something that is not a command (caught by the runner)."""


def checked_commands(name: str, t: float, commands, input_names: Sequence[str]) -> dict:
    """``commands`` as {input: float}, or ControllerError naming the controller and the time."""
    if not isinstance(commands, Mapping):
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
