"""Value equality for results that hold numpy arrays and python-control models.

A dataclass's generated ``__eq__`` compares arrays with ``==``, whose truth value is ambiguous, and
compares bookkeeping such as wall times. The results (:class:`~uavtools.trimming.TrimResult`,
:class:`~uavtools.linearization.LinearModels`, :class:`~uavtools.simulation.SimulationLog`) instead
compare what they mean: the same numbers in the same structure, each equal as a float (0.0 equals
-0.0) or both NaN.

>>> import numpy as np
>>> same_values({"x": np.array([1.0, 2.0]), "n": (1, "a")}, {"x": np.array([1.0, 2.0]), "n": (1, "a")})
True
>>> same_values(np.array([1.0, np.nan]), np.array([1.0, np.nan]))
True
>>> same_values([0.0], [-0.0])
True
"""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np

__all__ = ["same_values", "fields_equal"]


def same_values(a: Any, b: Any) -> bool:
    """Whether ``a`` and ``b`` hold the same values.

    Parameters
    ----------
    a, b : object
        Mappings compare by keys and values, lists and tuples element by element (a list never
        equals a tuple), arrays by shape and elements (NaN equal to NaN), python-control
        state-space models by their matrices and signal names, anything else by ``==``.

    Returns
    -------
    bool
    """
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a_arr, b_arr = np.asarray(a), np.asarray(b)
        if a_arr.shape != b_arr.shape:
            return False
        if a_arr.dtype.kind in "fc" or b_arr.dtype.kind in "fc":
            return bool(np.array_equal(a_arr, b_arr, equal_nan=True))
        return bool(np.array_equal(a_arr, b_arr))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same_values(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(map(same_values, a, b))
    if hasattr(a, "A") and hasattr(a, "input_labels") and hasattr(b, "A"):      # control.StateSpace
        return all(same_values(np.asarray(getattr(a, m)), np.asarray(getattr(b, m))) for m in "ABCD") and \
            all(list(getattr(a, n)) == list(getattr(b, n))
                for n in ("state_labels", "input_labels", "output_labels"))
    if isinstance(a, float) and isinstance(b, float) and a != a and b != b:
        return True
    return bool(a == b)


def fields_equal(a: Any, b: Any, names: Iterable[str]) -> bool:
    """Whether two objects of the same type agree on the attributes ``names``.

    Parameters
    ----------
    a, b : object
        The objects (of different types: unequal).
    names : iterable of str
        The attributes compared with :func:`same_values`.

    Returns
    -------
    bool
    """
    if type(a) is not type(b):
        return False
    return all(same_values(getattr(a, n), getattr(b, n)) for n in names)
