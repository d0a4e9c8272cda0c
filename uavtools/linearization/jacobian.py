"""Central-difference Jacobians of JSBSim's state derivatives and outputs about a trim.

``A = d xdot / d x``, ``B = d xdot / d u``, ``C = d y / d x``, ``D = d y / d u``, each column from
``(f(z + h e_j) - f(z - h e_j)) / (2 h)`` on :meth:`uavtools.fdm.plant.Plant.evaluate`, the same
evaluation the trim solves. The engine speed is perturbed like any state (the plant places the
propeller exactly). Where a central step would cross an input limit (the throttle saturates at 1
inside the motor system) the difference is one-sided, away from the limit.

Step sizes: ``relative_step`` times a scale per variable - 1 rad for phi and theta, 1 rad/s for
rates, the airspeed for velocities, the height for Ze, the trim speed for the engine, 1 for inputs.
With ``relative_step = 1e-5`` the truncation error (h^2) and the round-off (eps / h) of a central
difference are both near 1e-10 relative. Heading and horizontal position change nothing in the
dynamics over a non-rotating sphere: their columns are pure round-off, ``eps |f| / h``, and they
take large steps (scales 1000 rad and 1e6 m, so 0.01 rad and 10 m) to keep that round-off near
1e-13. Round-off there is not harmless: those columns belong to zero eigenvalues, and a
perturbation eps of a zero-eigenvalue cluster moves the slow modes coupled to it by sqrt(eps).
"""

from __future__ import annotations

import math
from typing import Optional, Sequence

import numpy as np

__all__ = ["jacobians", "step_sizes", "DEFAULT_RELATIVE_STEP"]

DEFAULT_RELATIVE_STEP = 1e-5
_ANGLES = {"phi", "theta", "psi"}
#: outputs whose difference is taken modulo 2 pi (a heading of 0 perturbed by -h reads 2 pi - h)
_WRAPPED_OUTPUTS = ("psi", "phi")
_RATES = {"p", "q", "r"}
_VELOCITIES = {"u", "v", "w"}
_POSITIONS = {"Xe", "Ye", "Ze"}
#: states the dynamics do not depend on (flat-Earth symmetry), with their large step scales
_NEUTRAL = {"psi": 1e3, "Xe": 1e6, "Ye": 1e6}


def step_sizes(state_names: Sequence[str], x0: np.ndarray, input_names: Sequence[str],
               relative_step: float = DEFAULT_RELATIVE_STEP) -> tuple[np.ndarray, np.ndarray]:
    """Perturbation of every state and input (see the module notes).

    Parameters
    ----------
    state_names : sequence of str
        The states, UMN names.
    x0 : numpy.ndarray
        The operating point (for the airspeed, height and engine-speed scales).
    input_names : sequence of str
        The inputs.
    relative_step : float
        Step relative to each scale.

    Returns
    -------
    state_steps, input_steps : numpy.ndarray

    Examples
    --------
    >>> import uavtools as ut
    >>> from uavtools.linearization import step_sizes
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    >>> state_steps, input_steps = step_sizes(result.plant.state_names, result.x, result.input_names)
    >>> print(f"u step {state_steps[result.plant.state_names.index('u')]:.2e} m/s")
    u step 1.70e-04 m/s
    """
    speed = float(np.linalg.norm([x0[list(state_names).index(n)] for n in ("u", "v", "w")]))
    height = max(10.0, abs(float(x0[list(state_names).index("Ze")])))
    scale = []
    for name, value in zip(state_names, x0):
        if name in _NEUTRAL:
            scale.append(_NEUTRAL[name])
        elif name in _ANGLES or name in _RATES:
            scale.append(1.0)
        elif name in _VELOCITIES:
            scale.append(max(speed, 1.0))
        elif name in _POSITIONS:
            scale.append(height)
        else:  # engine speed
            scale.append(max(abs(float(value)), 1.0))
    return relative_step * np.array(scale), relative_step * np.ones(len(input_names))


def jacobians(plant, x0: Sequence[float], u0: Sequence[float],
              relative_step: float = DEFAULT_RELATIVE_STEP,
              input_names: Optional[Sequence[str]] = None):
    """A, B, C, D of ``plant`` about (x0, u0).

    Parameters
    ----------
    plant : Plant
        The aircraft (:class:`uavtools.fdm.plant.Plant`).
    x0, u0 : sequence of float
        Operating point, in ``plant.state_names`` / ``plant.input_names`` order.
    relative_step : float
        Step size relative to each variable's scale.
    input_names : sequence of str, optional
        Inputs to differentiate with respect to (default all of the plant's), in this order.

    Returns
    -------
    A, B, C, D : numpy.ndarray
        ``B`` and ``D`` have one column per name in ``input_names``.

    Examples
    --------
    >>> import uavtools as ut
    >>> from uavtools.linearization import jacobians
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    >>> A, B, C, D = jacobians(result.plant, result.x, result.u)
    >>> A.shape, B.shape, C.shape, D.shape
    ((13, 13), (13, 9), (14, 13), (14, 9))
    >>> q = result.plant.state_names.index("q")
    >>> print(f"dqdot/dq {A[q, q]:.2f} 1/s")
    dqdot/dq -15.83 1/s
    """
    x0 = np.asarray(x0, dtype=float)
    u0 = np.asarray(u0, dtype=float)
    plant.reset()                      # the Jacobians do not depend on what ran on the plant before
    names = list(plant.input_names)
    chosen = list(input_names) if input_names is not None else names
    hx, hu_all = step_sizes(plant.state_names, x0, names, relative_step)
    hu = {n: h for n, h in zip(names, hu_all)}

    wrapped = [i for i, n in enumerate(plant.output_names) if n in _WRAPPED_OUTPUTS]

    def column(perturb):
        (fp, yp), (fm, ym), span = perturb
        dy = yp - ym
        for i in wrapped:       # an angle JSBSim reports in [0, 2 pi) (psi) or (-pi, pi] (phi)
            dy[i] = math.remainder(dy[i], 2 * math.pi)
        return (fp - fm) / span, dy / span

    A_cols, C_cols = [], []
    for j, h in enumerate(hx):
        xp, xm = x0.copy(), x0.copy()
        xp[j] += h
        xm[j] -= h
        a, c = column((plant.evaluate(xp, u0), plant.evaluate(xm, u0), 2 * h))
        A_cols.append(a)
        C_cols.append(c)
    B_cols, D_cols = [], []
    for name in chosen:
        k = names.index(name)
        h = hu[name]
        control = plant.inputs[name]
        up, um = u0.copy(), u0.copy()
        high, low = u0[k] + h, u0[k] - h
        if high > control.maximum:          # one-sided, away from the limit
            up[k], um[k] = u0[k], u0[k] - h
        elif low < control.minimum:
            up[k], um[k] = u0[k] + h, u0[k]
        else:
            up[k], um[k] = high, low
        b, d = column((plant.evaluate(x0, up), plant.evaluate(x0, um), up[k] - um[k]))
        B_cols.append(b)
        D_cols.append(d)
    plant.evaluate(x0, u0)                  # leave the FDM at the operating point
    return (np.column_stack(A_cols), np.column_stack(B_cols), np.column_stack(C_cols),
            np.column_stack(D_cols))
