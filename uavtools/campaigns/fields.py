"""Checks of the fields of a campaign specification: one message naming the field and what it allows.

Shared by the specification loader (:mod:`~uavtools.campaigns.spec`) and the case kinds
(:mod:`~uavtools.campaigns.kinds`), which read the fields of ``[case]`` that are theirs.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

from ..errors import InputError

__all__ = ["table", "no_unknown_keys", "integer", "positive", "finite_number", "boolean"]


def table(value: Any, field: str) -> dict:
    """``value`` as a dict, or an InputError naming ``field`` if it is not a table."""
    if not isinstance(value, Mapping):
        raise InputError(f"must be a table, not {type(value).__name__}", field=field)
    return dict(value)


def no_unknown_keys(table_: Mapping, allowed: set, field: str) -> None:
    """Refuse the first key of ``table_`` that is not in ``allowed``, listing the allowed ones."""
    extra = sorted(set(table_) - set(allowed))
    if extra:
        raise InputError(f"unknown key; allowed: {', '.join(sorted(allowed))}", field=f"{field}.{extra[0]}")


def integer(value: Any, field: str, low: int, high: int) -> int:
    """``value`` as an integer in ``[low, high]`` (a bool is not one)."""
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InputError(f"must be an integer in [{low}, {high}], not {value!r}", field=field)
    return value


def positive(value: Any, field: str, high: float, unit: str) -> float:
    """``value`` as a number in ``(0, high]`` of ``unit``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value <= high:
        raise InputError(f"must be a number in (0, {high:g}] {unit}, not {value!r}", field=field)
    return float(value)


def finite_number(value: Any, field: str) -> float:
    """``value`` as a finite number."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"must be a finite number, not {value!r}", field=field)
    return float(value)


def boolean(value: Any, field: str) -> bool:
    """``value`` if it is true or false."""
    if not isinstance(value, bool):
        raise InputError(f"true or false, not {value!r}", field=field)
    return value
