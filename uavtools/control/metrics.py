"""Tracking metrics of a closed-loop run: how a response follows its reference.

For every loop whose reference moves, :func:`tracking_metrics` gives the RMS tracking error over the
run and, for its first step (a jump of the reference that then holds), the classical step metrics:

* ``rise_time_s``: from the first 10 % to the first 90 % crossing of the step;
* ``overshoot_pct``: the largest excursion beyond the new value, in % of the step;
* ``settling_time_s``: from the step to the last time the response is outside +-2 % of the step
  around the new value (before the reference moves again); None if it never settles there.

The responses are perturbations of the trim (heading wrapped to +-pi), as the references are.
"""

from __future__ import annotations

import math
from typing import Mapping, Optional

import numpy as np

__all__ = ["step_metrics", "tracking_metrics", "LOOPS"]

#: loop -> (reference name, logged signal)
LOOPS = {"phi": ("phi_cmd", "phi"), "theta": ("theta_cmd", "theta"), "psi": ("psi_cmd", "psi"),
         "h": ("h_cmd", "h"), "ias": ("ias_cmd", "V_s")}


def step_metrics(time: np.ndarray, reference: np.ndarray, response: np.ndarray,
                 settle_band: float = 0.02) -> Optional[dict]:
    """Metrics of the first step of ``reference`` (None if it has no jump).

    Parameters
    ----------
    time, reference, response : numpy.ndarray
        Frame times, the reference and the response (same units).
    settle_band : float
        Half-width of the settling band, as a fraction of the step.

    Returns
    -------
    dict or None
        ``start_s``, ``step``, ``rise_time_s``, ``overshoot_pct``, ``settling_time_s``.
    """
    jumps = np.flatnonzero(np.diff(reference) != 0.0) + 1
    if len(jumps) == 0:
        return None
    k0 = int(jumps[0])
    k1 = int(jumps[1]) if len(jumps) > 1 else len(reference)
    before, after = float(reference[k0 - 1]), float(reference[k0])
    step = after - before
    t, y = time[k0:k1], (response[k0:k1] - before) / step       # 0 -> 1
    rise = None
    above10, above90 = np.flatnonzero(y >= 0.1), np.flatnonzero(y >= 0.9)
    if len(above10) and len(above90):
        rise = float(t[above90[0]] - t[above10[0]])
    overshoot = max(0.0, float(np.max(y)) - 1.0) * 100.0
    outside = np.flatnonzero(np.abs(y - 1.0) > settle_band)
    if len(outside) == 0:
        settling = 0.0
    elif outside[-1] == len(y) - 1:
        settling = None
    else:
        settling = float(t[outside[-1] + 1] - time[k0])
    return {"start_s": float(time[k0]), "step": step, "rise_time_s": rise, "overshoot_pct": overshoot,
            "settling_time_s": settling}


def tracking_metrics(log, references: Mapping[str, np.ndarray], trim_state: Mapping[str, float]) -> dict:
    """The metrics of every loop whose reference is not zero throughout.

    Parameters
    ----------
    log : SimulationLog
    references : mapping
        Reference name -> its value at every frame.
    trim_state : mapping
        The trim (``phi theta psi h V_s``).

    Returns
    -------
    dict
        Loop -> ``{"rms_error", "max_error", "step": step_metrics or None}``.
    """
    out = {}
    for loop, (ref_name, signal) in LOOPS.items():
        reference = np.asarray(references.get(ref_name, np.zeros(len(log))))[:len(log)]
        if not np.any(reference != 0.0):
            continue
        response = log[signal] - trim_state[signal]
        if loop == "psi":
            response = np.remainder(response + math.pi, 2 * math.pi) - math.pi
        error = reference - response
        out[loop] = {"rms_error": float(np.sqrt(np.mean(error ** 2))),
                     "max_error": float(np.max(np.abs(error))),
                     "step": step_metrics(log.time, reference, response)}
    return out
