"""Checks of the numbers, paths and choices a user hands the API: one
:class:`~uavtools.errors.InputError` that names the field and what is allowed, instead of a coercion
(``"17"`` or ``True`` read as a number), a ``TypeError`` from deep inside, or a result computed from
a meaningless value. The error carries the field (:attr:`InputError.field`), its message starts
with it.
"""

from __future__ import annotations

import math
import numbers
import os
from pathlib import Path
from typing import Any, Optional, Sequence

from .errors import InputError

__all__ = ["real_number", "whole_number", "file_path", "choice"]


def file_path(field: str, value: Any, *, optional: bool = False) -> Optional[Path]:
    """``value`` as a :class:`pathlib.Path` if it is a non-empty ``str`` or path-like (``None``
    too when ``optional``).

    Raises
    ------
    InputError
        Naming ``field`` and what it takes.
    """
    if value is None and optional:
        return None
    if isinstance(value, (str, os.PathLike)) and not isinstance(value, bytes) and str(value) != "":
        return Path(value)
    raise InputError(f"a file or folder path (str or pathlib.Path{', or None' if optional else ''}), "
                     f"not {value!r}", field=field)


def choice(field: str, value: Any, allowed: Sequence[str]) -> str:
    """``value`` if it is one of the strings ``allowed``.

    Raises
    ------
    InputError
        Naming ``field`` and the allowed strings.
    """
    if isinstance(value, str) and value in allowed:
        return value
    raise InputError(f"one of {', '.join(map(repr, allowed))}, not {value!r}", field=field)


def _interval(low: float, high: float, low_open: bool, high_open: bool, unit: str) -> str:
    u = f" {unit}" if unit and unit != "1" else ""
    if math.isinf(low) and math.isinf(high):
        return "any finite number"
    if math.isinf(high):
        return f"a number {'>' if low_open else '>='} {low:g}{u}"
    if math.isinf(low):
        return f"a number {'<' if high_open else '<='} {high:g}{u}"
    return (f"a number in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}{u}")


def real_number(field: str, value: Any, *, low: float = -math.inf, high: float = math.inf,
                low_open: bool = False, high_open: bool = False, unit: str = "") -> float:
    """``value`` as a float if it is a finite real number (not a bool or a string) in the interval.

    Parameters
    ----------
    field : str
        Name of the argument or option, for the message.
    value : object
        What was given.
    low, high : float
        The interval's ends (default: unbounded).
    low_open, high_open : bool
        Exclude the end.
    unit : str
        The SI unit, for the message.

    Returns
    -------
    float

    Raises
    ------
    InputError
        Naming ``field`` and the allowed interval.
    """
    allowed = _interval(low, high, low_open, high_open, unit)
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(f"must be {allowed}, not {type(value).__name__} {value!r:.40}", field=field)
    number = float(value)
    if not math.isfinite(number) or number < low or number > high or (low_open and number == low) \
            or (high_open and number == high):
        raise InputError(f"must be {allowed}, not {number:g}", field=field)
    return number


def whole_number(field: str, value: Any, *, low: int = 0, high: int = 2 ** 63 - 1) -> int:
    """``value`` as an int if it is an integer (not a bool, not a float) in ``[low, high]``.

    Parameters
    ----------
    field : str
        Name of the argument or option, for the message.
    value : object
        What was given.
    low, high : int
        The allowed range.

    Returns
    -------
    int

    Raises
    ------
    InputError
        Naming ``field`` and the allowed range.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or not low <= value <= high:
        raise InputError(f"must be a whole number in {low}..{high}, not {value!r:.40}", field=field)
    return int(value)
