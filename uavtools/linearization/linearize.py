"""``linearize``: the full and reduced linear models about a trim, from JSBSim's own derivatives."""

from __future__ import annotations

import time
from typing import Optional, Sequence

import numpy as np

from ..errors import InputError
from ..fdm.plant import Plant
from ..state_sets import aerosim_jacobian, fdc_jacobian, state_names
from ..trimming.result import TrimResult
from .jacobian import DEFAULT_RELATIVE_STEP, jacobians
from .models import LinearModels

__all__ = ["linearize"]


def linearize(trim: TrimResult, *, relative_step: float = DEFAULT_RELATIVE_STEP,
              plant: Optional[Plant] = None, inputs: Optional[Sequence[str]] = None,
              state_set: Optional[str] = None) -> LinearModels:
    """Linearize about a trimmed point by central differences on JSBSim's derivatives.

    Parameters
    ----------
    trim : TrimResult
        The operating point (from :func:`uavtools.trim`).
    relative_step : float
        Finite-difference step relative to each variable's scale (see
        :mod:`uavtools.linearization.jacobian`).
    plant : Plant, optional
        The plant to differentiate; default the one the trim ran on (or one opened from the trim's
        ``plant_spec``, for a result from another process).
    inputs : sequence of str, optional
        Inputs of the full model, in order; default the aircraft's inputs with ``linear_model``
        set in its registry (UMN: ``throttle elevator rudder l_aileron r_aileron l_flap r_flap
        aileron``).
    state_set : {"umn", "fdc", "aerosim"}, optional
        The states of the models (:mod:`uavtools.state_sets`); default the aircraft's (the
        Beaver's: ``fdc``; the Aerosonde's: ``aerosim``).

    Returns
    -------
    LinearModels
        ``full`` (UMN: states ``phi theta psi p q r u v w Xe Ye Ze engine_speed``; FDC: ``V alpha
        beta p q r psi theta phi xe ye H``; outputs ``V_s beta alpha h phi theta psi p q r gamma ax
        ay az``) and the truncated models (UMN: ``longitudinal``, ``short_period``, ``lateral``;
        FDC: ``symmetric``, ``asymmetric``; aerosim: ``longitudinal`` ``u w q theta h Omega``
        and ``lateral`` ``v p r phi psi``), with transfer functions and mode tables.

    Examples
    --------
    >>> import uavtools as ut
    >>> models = ut.linearize(ut.trim("UltraStick25e", ut.straight_and_level(17.0)))
    >>> list(models.models)
    ['full', 'longitudinal', 'short_period', 'lateral']
    >>> models.full.nstates, models.full.ninputs, models.full.noutputs
    (13, 8, 14)
    >>> list(models.short_period.state_labels), list(models.short_period.input_labels)
    (['q', 'w'], ['elevator'])
    """
    if not isinstance(trim, TrimResult):
        raise InputError(f"must be a TrimResult (from uavtools.trim), not {type(trim).__name__}", field="trim")
    if not (isinstance(relative_step, float) and 0.0 < relative_step < 0.1):
        raise InputError(f"must be a float in (0, 0.1), not {relative_step!r}", field="relative_step")
    if not trim.converged:
        raise InputError("the operating point did not converge; linearize a converged trim", field="trim")
    plant = plant or trim.open_plant()
    if tuple(plant.state_names) != tuple(trim.state_names):
        raise InputError("its states differ from the trim's; use the plant the trim ran on", field="plant")
    if inputs is not None and (isinstance(inputs, str) or not hasattr(inputs, "__iter__")
                               or not all(isinstance(n, str) for n in inputs)):
        raise InputError(f"a sequence of input names, not {inputs!r}", field="inputs")
    chosen = list(inputs) if inputs is not None else list(plant.registry.linear_model_inputs())
    unknown = [n for n in chosen if n not in plant.input_names]
    if unknown:
        raise InputError(f"{', '.join(unknown)} not inputs of {trim.aircraft} "
                         f"({', '.join(plant.input_names)})", field="inputs")
    if state_set is None:
        state_set = plant.interface.state_set if plant.interface is not None else "umn"
    names = state_names(state_set, plant.state_names)       # checks the name
    started = time.perf_counter()
    A, B, C, D = jacobians(plant, trim.x, trim.u, relative_step, input_names=chosen)
    if state_set in ("fdc", "aerosim"):
        G = (fdc_jacobian(dict(zip(plant.state_names, trim.x)), plant.state_names)
             if state_set == "fdc" else aerosim_jacobian(plant.state_names))
        G_inv = np.linalg.inv(G)
        A, B, C = G @ A @ G_inv, G @ B, C @ G_inv
    elapsed = time.perf_counter() - started
    return LinearModels.from_full(trim, A, B, C, D, names, chosen, plant.output_names,
                                  relative_step=relative_step, wall_time_s=elapsed,
                                  input_units={k: c.unit for k, c in plant.inputs.items()},
                                  registry=plant.registry, state_set=state_set)
