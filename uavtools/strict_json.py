"""Strict JSON out: NaN and infinities become ``null`` (standard JSON has no such numbers)."""

from __future__ import annotations

import json
import math
from typing import Any

__all__ = ["strict", "dumps"]


def strict(obj: Any) -> Any:
    """``obj`` with every non-finite float (NaN, inf) replaced by None, numpy scalars by numbers."""
    if isinstance(obj, dict):
        return {k: strict(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [strict(v) for v in obj]
    if isinstance(obj, float):
        return float(obj) if math.isfinite(obj) else None
    if hasattr(obj, "item") and callable(obj.item) and getattr(obj, "shape", None) == ():
        return strict(obj.item())          # a numpy scalar
    return obj


def dumps(obj: Any, **kwargs) -> str:
    """:func:`json.dumps` of :func:`strict` ``(obj)``; never writes NaN or Infinity."""
    return json.dumps(strict(obj), allow_nan=False, **kwargs)
