"""State derivatives of an aircraft at a given state and inputs, as FDC users get them with
``xdot = sfun(t, x, u, 1)``: JSBSim evaluates the forces and moments there, nothing is integrated.

The state and the derivatives are in a state set of :mod:`uavtools.state_sets` (``fdc``: ``V alpha
beta p q r psi theta phi xe ye H`` and ``Vdot ... Hdot``; ``umn``: ``phi theta psi p q r u v w Xe Ye
Ze`` (+ ``engine_speed``) and ``phidot ... Zedot``), default the aircraft's own (the Beaver's
``fdc``); SI units and radians; the inputs in the aircraft's units (the Beaver's ``n`` in rpm, ``pz``
in inHg).
"""

from __future__ import annotations

import math
from typing import Mapping, Optional

from .errors import InputError
from .state_sets import (
    FDC_STATES,
    STATE_SETS,
    aerosim_from_umn,
    fdc_derivatives,
    state_names,
    umn_from_aerosim,
    umn_from_fdc,
)
from .validate import real_number

__all__ = ["derivatives"]


def derivatives(aircraft, state: Mapping[str, float], inputs: Optional[Mapping[str, float]] = None, *,
                state_set: Optional[str] = None, root=None, planet: str = "flat") -> dict:
    """The state derivatives at ``state`` with ``inputs``.

    Parameters
    ----------
    aircraft : str or Plant
        The aircraft.
    state : mapping
        Every state of the state set, SI units and radians.
    inputs : mapping, optional
        Input values by name; an input left out takes its trim default (an input without one must
        be given).
    state_set : {"umn", "fdc"}, optional
        Default: the aircraft's.
    root : str or pathlib.Path, optional
        JSBSim root when ``aircraft`` is a name.
    planet : {"flat", "wgs84", "fdc"}
        The planet, when ``aircraft`` is a name (``fdc`` for the FDC gravity).

    Returns
    -------
    dict
        ``{"state": {...}, "inputs": {...}, "derivatives": {...}}`` in the state set's names
        (derivatives named ``<state>dot``).

    Raises
    ------
    InputError
        A state or input that is missing, unknown or not a finite number.

    Examples
    --------
    >>> import uavtools as ut
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    >>> state = {name: result.state[name] for name in result.plant.state_names}
    >>> out = ut.derivatives("UltraStick25e", state, result.inputs)
    >>> sorted(out)
    ['aircraft', 'derivatives', 'inputs', 'state', 'state_set']
    >>> out["state_set"], max(abs(out["derivatives"][n]) for n in ("udot", "wdot", "qdot")) < 1e-9
    ('umn', True)
    >>> nose_up = {**result.inputs, "elevator": result.inputs["elevator"] - 0.05}
    >>> print(f"qdot {ut.derivatives('UltraStick25e', state, nose_up)['derivatives']['qdot']:.2f} rad/s^2")
    qdot 6.68 rad/s^2
    """
    from .fdm.plant import plant_for
    plant = plant_for(aircraft, root, planet)
    if state_set is None:
        state_set = plant.interface.state_set if plant.interface is not None else "umn"
    if state_set not in STATE_SETS:
        raise InputError(f"must be one of {', '.join(STATE_SETS)}, not {state_set!r}", field="state_set")
    names = state_names(state_set, plant.state_names)
    if not isinstance(state, Mapping):
        raise InputError(f"must be a mapping of state name to value, not {type(state).__name__}", field="state")
    unknown = [k for k in state if k not in names]
    missing = [n for n in names if n not in state]
    if unknown or missing:
        raise InputError(f"the {state_set} state is {' '.join(names)}"
                         + (f"; unknown: {', '.join(map(str, unknown))}" if unknown else "")
                         + (f"; missing: {', '.join(missing)}" if missing else ""), field="state")
    x_given = {n: real_number(f"state {n}", state[n]) for n in names}
    if state_set == "fdc":
        if not x_given["V"] > 0:
            raise InputError(f"the airspeed must be > 0 m/s, not {x_given['V']:g}", field="state V")
        x_umn = umn_from_fdc(x_given)
        x_umn.update({n: x_given[n] for n in names if n in plant.state_names and n not in x_umn})
    elif state_set == "aerosim":
        x_umn = umn_from_aerosim(x_given)
    else:
        x_umn = dict(x_given)
    inputs = dict(inputs or {})
    unknown = [k for k in inputs if k not in plant.input_names]
    if unknown:
        raise InputError(f"{', '.join(map(str, unknown))} not inputs of {plant.aircraft}; its "
                         f"inputs: {', '.join(plant.input_names)}", field="inputs")
    u = {}
    for name in plant.input_names:
        spec = plant.inputs[name].spec
        if name in inputs:
            value = real_number(f"input {name}", inputs[name], low=spec.minimum, high=spec.maximum,
                                unit=spec.unit)
        elif spec.trim is not None:
            value = spec.trim
        else:
            raise InputError(f"{name} has no default; give it ({spec.minimum:g}..{spec.maximum:g} "
                             f"{spec.unit})", field="inputs")
        u[name] = value
    x_vector = [x_umn[n] for n in plant.state_names]
    plant.reset()                      # the derivatives do not depend on what ran on the plant before
    xdot, _ = plant.evaluate(x_vector, [u[n] for n in plant.input_names])
    xdot_umn = {f"{n}dot": float(v) for n, v in zip(plant.state_names, xdot)}
    if not all(math.isfinite(v) for v in xdot_umn.values()):
        height_m = -x_umn["Ze"]
        why = (f"at h = {height_m:g} m the gear is in the ground; give a state clear of it"
               if plant.session.has_ground and height_m < 10.0 else "JSBSim cannot evaluate this state")
        raise InputError(f"the state derivatives there are not numbers: {why}", field="state")
    if state_set == "fdc":
        result = fdc_derivatives(x_umn, xdot_umn)
        result.update({f"{n}dot": xdot_umn[f"{n}dot"] for n in names if n not in FDC_STATES})
    elif state_set == "aerosim":
        result = aerosim_from_umn(xdot_umn)
    else:
        result = xdot_umn
    return {"aircraft": plant.aircraft, "state_set": state_set, "state": x_given, "inputs": u,
            "derivatives": result}
