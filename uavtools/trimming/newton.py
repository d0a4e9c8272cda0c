"""Newton's method with Broyden's updates for the trim (:mod:`uavtools.trimming.solver`).

One evaluation and a matrix-vector product per step: the forward-difference Jacobian is inverted
once and Broyden's "good" update is applied to the inverse (Sherman-Morrison), in plain lists of
floats (:mod:`uavtools.trimming.dense`), so that the same inputs give the same bits on any machine.
The system is the solver's ``_System``: ``residual``, ``inside``, ``high`` and ``_weights``.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..fdm.errors import PlantError
from .dense import broyden_rows, inverse, matvec_rows, weighted_norm

__all__ = ["newton", "forward_jacobian", "Solution", "NEWTON_ITERATIONS"]

#: Newton-Broyden: iterations, step halvings, the residual it aims at (a fraction of the
#: tolerance, so that a trim is as tight as Powell's method leaves it), forward-difference step
NEWTON_ITERATIONS = 30
NEWTON_HALVINGS = 8
NEWTON_MARGIN = 1e-2
JACOBIAN_STEP = 1e-7


class Solution:
    """Solver outcome: the unknowns, the residuals there, and the iterations it took."""

    def __init__(self, x, fun, iterations):
        self.x, self.fun, self.iterations = np.asarray(x, dtype=float), np.asarray(fun), int(iterations)


def newton(system, z0, jacobian: Optional[np.ndarray], tolerance: float,
           max_iterations: int = NEWTON_ITERATIONS):
    """Newton's method with Broyden's updates, inside the bounds.

    The Jacobian is ``jacobian`` (a neighbouring trim's) or forward differences at ``z0``; it
    is inverted once, and Broyden's ("good") update is applied to the inverse
    (Sherman-Morrison), so a step costs one evaluation and a matrix-vector product. Each step
    is halved until the weighted residual norm falls (at most ``NEWTON_HALVINGS`` times; a
    Jacobian that is not this point's forward differences gets two, then is replaced by
    them). Iterates until the largest residual is below ``NEWTON_MARGIN * tolerance`` or
    stops falling; (solution, the last forward-difference Jacobian) when the largest residual
    is then at most ``tolerance``, else None (the caller falls back to Powell's hybrid method).
    """
    # plain lists of floats in the loop: a numpy call on ten numbers costs more than the
    # arithmetic (the same operations in the same order: the same bits)
    z = np.asarray(z0, dtype=float).tolist()
    if not system.inside(z):
        return None
    weights = system._weights().tolist()
    try:
        F = system.residual(z).tolist()
        differences = (np.array(jacobian, dtype=float) if jacobian is not None
                       else forward_jacobian(system, np.array(z), np.array(F)))
    except PlantError:
        return None
    H = inverse(differences)
    if H is None:
        return None
    H = H.tolist()
    norm = weighted_norm(F, weights)
    fresh = jacobian is None              # H inverts the forward differences at z
    isfinite = math.isfinite
    iteration = 0
    for iteration in range(max_iterations):
        worst = max(map(abs, F))
        if worst <= NEWTON_MARGIN * tolerance:
            break
        dz = [-a for a in matvec_rows(H, F)]
        if not all(map(isfinite, dz)):
            return None
        step, accepted = 1.0, None
        for _ in range(NEWTON_HALVINGS if fresh else 2):
            z_new = [a + step * d for a, d in zip(z, dz)]
            if system.inside(z_new):
                try:
                    F_new = system.residual(z_new).tolist()
                except PlantError:
                    F_new = None
                if F_new is not None and all(map(isfinite, F_new)):
                    norm_new = weighted_norm(F_new, weights)
                    if norm_new < norm:
                        accepted = z_new, F_new, norm_new
                        break
            step *= 0.5
        if accepted is None:
            if fresh or worst <= tolerance:
                break                 # no descent: done if already within the tolerance
            try:                      # an updated or borrowed Jacobian misled: differences here
                differences = forward_jacobian(system, np.array(z), np.array(F))
            except PlantError:
                return None
            H, fresh = inverse(differences), True
            if H is None:
                return None
            H = H.tolist()
            continue
        fresh = False
        z_new, F_new, norm = accepted
        H = broyden_rows(H, [a - b for a, b in zip(z_new, z)], [a - b for a, b in zip(F_new, F)])
        if H is None:
            return None
        z, F = z_new, F_new
    if not max(map(abs, F)) <= tolerance:
        return None
    z, F = np.array(z), np.array(F)
    # the differences, not the Broyden-updated inverse: updates correct it only along the
    # steps taken, and a neighbour's first step goes elsewhere
    return Solution(z, F, iteration + 1), differences

def forward_jacobian(system, z, F) -> np.ndarray:
    """Forward differences of the residual at ``z`` (steps 1e-7 of each unknown's size, into
    the bounds)."""
    J = np.empty((len(F), len(z)))
    for i in range(len(z)):
        h = JACOBIAN_STEP * max(1.0, abs(float(z[i])))
        zz = z.copy()
        zz[i] = z[i] + h if z[i] + h <= system.high[i] else z[i] - h
        J[:, i] = (system.residual(zz) - F) / (zz[i] - z[i])
    return J
