"""Input signals added to the trim inputs: doublet, step, 3-2-1-1, and sums of them.

Each signal acts on one control input (UMN names, rad; throttle 0..1) and is sampled at the frame
times. The doublet is the UMN flight-code one (``systemid_functions.c``): +A for the first half of
``duration``, -A for the second half.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ..errors import InputError
from ..validate import real_number

#: longest time in a signal, s (a year)
MAX_TIME_S = 3.2e7
#: largest |amplitude| (rad or throttle fraction; the run checks it against the input's range)
MAX_AMPLITUDE = 1e3

__all__ = ["Signal", "Doublet", "Step", "ThreeTwoOneOne", "Sum", "sample"]


class Signal:
    """Base class: ``values(times) -> {input: array}``; ``a + b`` sums signals; ``start_s`` is the
    time it first acts.

    Examples
    --------
    >>> import numpy as np
    >>> from uavtools.simulation import Signal
    >>> class Ramp(Signal):
    ...     start = 0.0
    ...     def values(self, times):
    ...         return {"throttle": 0.01 * np.asarray(times)}
    >>> (Ramp() + Ramp()).values([0.0, 1.0])
    {'throttle': array([0.  , 0.02])}
    """

    def values(self, times: np.ndarray) -> dict:
        raise NotImplementedError

    @property
    def start_s(self) -> float:
        return float(self.start)

    def __add__(self, other: "Signal") -> "Sum":
        return Sum((self, other))


def _check(name, input_, **numbers):
    if not isinstance(input_, str) or not input_:
        raise InputError(f"must be a control input name, not {input_!r}", field=f"{name} input")
    for key, value in numbers.items():
        if key in ("duration", "unit_duration"):
            real_number(f"{name} {key}", value, low=0.0, low_open=True, high=MAX_TIME_S, unit="s")
        elif key == "start":
            real_number(f"{name} {key}", value, low=0.0, high=MAX_TIME_S, unit="s")
        else:
            real_number(f"{name} {key}", value, low=-MAX_AMPLITUDE, high=MAX_AMPLITUDE)


@dataclass(frozen=True)
class Doublet(Signal):
    """+amplitude for ``duration/2`` from ``start``, then -amplitude for ``duration/2``.

    Parameters
    ----------
    input : str
        The control input it acts on.
    start : float
        When it starts, s.
    duration : float
        Its whole length, s (> 0).
    amplitude : float
        Added to the trim input (rad; throttle fraction).

    Examples
    --------
    >>> from uavtools.simulation import Doublet
    >>> Doublet("elevator", start=1.0, duration=1.0, amplitude=0.1).values([0.5, 1.0, 1.5, 2.0])
    {'elevator': array([ 0. ,  0.1, -0.1,  0. ])}
    """

    input: str
    start: float
    duration: float
    amplitude: float

    def __post_init__(self):
        _check("doublet", self.input, start=self.start, duration=self.duration, amplitude=self.amplitude)

    def values(self, times):
        t = np.asarray(times) - self.start
        half = self.duration / 2
        out = np.where((t >= 0) & (t < half), self.amplitude, 0.0)
        out = np.where((t >= half) & (t < self.duration), -self.amplitude, out)
        return {self.input: out}


@dataclass(frozen=True)
class Step(Signal):
    """``amplitude`` from ``start`` on.

    Parameters
    ----------
    input : str
        The control input it acts on.
    start : float
        When it starts, s.
    amplitude : float
        Added to the trim input (rad; throttle fraction).

    Examples
    --------
    >>> from uavtools.simulation import Step
    >>> Step("throttle", start=1.0, amplitude=0.1).values([0.0, 1.0, 2.0])
    {'throttle': array([0. , 0.1, 0.1])}
    """

    input: str
    start: float
    amplitude: float

    def __post_init__(self):
        _check("step", self.input, start=self.start, amplitude=self.amplitude)

    def values(self, times):
        return {self.input: np.where(np.asarray(times) >= self.start, self.amplitude, 0.0)}


@dataclass(frozen=True)
class ThreeTwoOneOne(Signal):
    """The 3-2-1-1 multistep: +A for 3 units, -A for 2, +A for 1, -A for 1 (unit ``unit_duration``).

    Parameters
    ----------
    input : str
        The control input it acts on.
    start : float
        When it starts, s.
    unit_duration : float
        The length of one unit, s (> 0).
    amplitude : float
        ``A``, added to the trim input (rad; throttle fraction).

    Examples
    --------
    >>> from uavtools.simulation import ThreeTwoOneOne
    >>> signal = ThreeTwoOneOne("aileron", start=0.0, unit_duration=0.5, amplitude=0.1)
    >>> signal.values([0.0, 1.5, 2.5, 3.0, 3.5])
    {'aileron': array([ 0.1, -0.1,  0.1, -0.1,  0. ])}
    """

    input: str
    start: float
    unit_duration: float
    amplitude: float

    def __post_init__(self):
        _check("3-2-1-1", self.input, start=self.start, unit_duration=self.unit_duration,
               amplitude=self.amplitude)

    def values(self, times):
        units = (np.asarray(times) - self.start) / self.unit_duration
        out = np.zeros_like(units, dtype=float)
        for lo, hi, sign in ((0, 3, 1), (3, 5, -1), (5, 6, 1), (6, 7, -1)):
            out = np.where((units >= lo) & (units < hi), sign * self.amplitude, out)
        return {self.input: out}


@dataclass(frozen=True)
class Sum(Signal):
    """The sum of several signals (on the same or different inputs).

    Parameters
    ----------
    parts : sequence of Signal
        One or more signals (``a + b`` makes the sum of two).

    Examples
    --------
    >>> from uavtools.simulation import Doublet, Step
    >>> both = Doublet("elevator", 0.0, 1.0, 0.1) + Step("elevator", 0.5, 0.02)
    >>> type(both).__name__, both.start_s
    ('Sum', 0.0)
    >>> both.values([0.0, 0.5])
    {'elevator': array([ 0.1 , -0.08])}
    """

    parts: Sequence[Signal]

    def __post_init__(self):
        if not self.parts or not all(isinstance(p, Signal) for p in self.parts):
            raise InputError("parts must be one or more Signals", field="signal sum")

    @property
    def start_s(self) -> float:
        return min(p.start_s for p in self.parts)

    def values(self, times):
        out: dict = {}
        for part in self.parts:
            for name, v in part.values(times).items():
                out[name] = out.get(name, 0.0) + v
        return out


def sample(signal, times: np.ndarray, input_names: Sequence[str]) -> np.ndarray:
    """The signal as an array (frames x inputs) in ``input_names`` order; unknown inputs raise."""
    out = np.zeros((len(times), len(input_names)))
    if signal is None:
        return out
    for name, values in signal.values(times).items():
        if name not in input_names:
            raise InputError(f"{name!r} is not an input here; inputs: "
                             f"{', '.join(input_names)}", field="signal input")
        out[:, list(input_names).index(name)] += values
    return out
