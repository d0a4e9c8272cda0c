"""Numbers with units as users type them (``17``, ``5deg``, ``20deg/s``, ``33kt``), checked against the
dimension of the field they are for.

Every field has an SI unit; a plain number is in that unit, a number with a suffix is converted if
the suffix is a unit of the same dimension, and refused otherwise (``--V_s 17deg`` names the field
and the units it accepts instead of trimming at 0.297 m/s).
"""

from __future__ import annotations

import math
import re
from typing import Optional

from .errors import InputError

__all__ = ["parse_quantity", "UNITS_BY_SI", "FREE_WORDS"]

#: SI unit -> the suffixes accepted for it and their factor to SI
UNITS_BY_SI = {
    "m": {"m": 1.0, "km": 1000.0, "ft": 0.3048},
    "m/s": {"m/s": 1.0, "km/h": 1.0 / 3.6, "kt": 1852.0 / 3600.0, "ft/s": 0.3048},
    "rad": {"rad": 1.0, "deg": math.pi / 180.0},
    "rad/s": {"rad/s": 1.0, "deg/s": math.pi / 180.0, "rpm": math.pi / 30.0},
    "s": {"s": 1.0, "ms": 1e-3, "min": 60.0},
    "kg": {"kg": 1.0, "g": 1e-3, "lb": 0.45359237},
    "1": {},
}
#: words that free a defaulted trim field
FREE_WORDS = ("none", "free", "[]")
_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([a-zA-Z/]*)\s*$")


def parse_quantity(text: str, unit: str, field: str, allow_free: bool = False) -> Optional[float]:
    """The value of ``text`` in the SI ``unit`` of ``field``.

    Parameters
    ----------
    text : str
        A number, optionally followed by a unit of the field's dimension (``5deg``, ``33kt``).
    unit : str
        The field's SI unit (a key of :data:`UNITS_BY_SI`; other units accept plain numbers only).
    field : str
        The field's name, for the message.
    allow_free : bool
        Accept ``none`` (returns None: the field is freed).

    Returns
    -------
    float or None

    Raises
    ------
    InputError
        For text that is not a finite number, or a unit of another dimension.

    Examples
    --------
    >>> from uavtools.quantities import parse_quantity
    >>> round(parse_quantity("5deg", "rad", "gamma"), 6)
    0.087266
    >>> round(parse_quantity("33kt", "m/s", "V_s"), 4)
    16.9767
    >>> parse_quantity("17", "m/s", "V_s")
    17.0
    >>> parse_quantity("none", "rad", "beta", allow_free=True) is None
    True
    >>> parse_quantity("3kg", "m/s", "V_s")
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: V_s: '3kg' has the unit 'kg', which is not a unit of V_s [m/s]; ...
    """
    t = str(text).strip()
    accepted = UNITS_BY_SI.get(unit, {})
    hint = (("a plain number (no unit)" if unit == "1" else f"a number in {unit}")
            + (f" or with a unit ({', '.join(accepted)})" if accepted else "")
            + (" or 'none'" if allow_free else ""))
    if allow_free and t.lower() in FREE_WORDS:
        return None
    match = _NUMBER.match(t)
    if not match:
        raise InputError(f"{text!r} is not {hint}", field=field)
    value, suffix = float(match.group(1)), match.group(2)
    if suffix:
        factor = accepted.get(suffix) or accepted.get(suffix.lower())
        if factor is None:
            raise InputError(f"{text!r} has the unit {suffix!r}, which is not a unit of "
                             f"{field} [{unit}]; give {hint}", field=field)
        value *= factor
    if not math.isfinite(value):
        raise InputError(f"{text!r} is not a finite number", field=field)
    return value
