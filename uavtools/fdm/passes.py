"""The passes through JSBSim's models that end an evaluation of the plant (:class:`Plant`).

An evaluation writes a state and inputs, lets the engines settle and then passes once through
JSBSim's models for the derivatives: ``run_ic`` (a step of 0), or for turbines and turboprops a
frozen step of ``RUN_PHASE_STEP_S`` (:data:`uavtools.fdm.engines.RUN_PHASE_KINDS`). Some aircraft
need more than one pass, so that the result does not depend on what was evaluated before:

* an aircraft with uavtools' own alphadot input (``aero/alphadot-set``): :func:`solve_alphadot`
  solves the implicit alphadot equation by secant steps;
* an aircraft whose models read the previous pass (JSBSim's own alphadot, a flight control's
  derivative or acceleration feedback), found once by :func:`history_matters`:
  :func:`settle_passes` repeats the pass until the derivatives repeat.
"""

from __future__ import annotations

from .errors import PlantError

__all__ = ["history_matters", "settle_passes", "solve_alphadot"]

#: the previous pass settled (:func:`settle_passes`): passes and relative tolerance
#: (the f16's flight controls feed back its accelerations too: about 0.3 a pass, 25 passes)
_RATE_PASSES = 60
_RATE_TOLERANCE = 1e-14
#: the implicit alphadot equation: secant steps and relative tolerance (a few units in the last place)
_ALPHADOT_STEPS = 8
_ALPHADOT_TOLERANCE = 1e-15
_ALPHADOT_ROUNDING = 1e-12
_ALPHADOT_MIN_UW2_FPS2 = 1e-6            # (ft/s)^2: below, alpha is undefined


def history_matters(plant) -> bool:
    """Whether this aircraft's forces depend on the accelerations of JSBSim's previous pass.

    JSBSim's own ``aero/alphadot-rad_sec`` and ``aero/betadot-rad_sec`` (FGAuxiliary) come
    from the body accelerations of the pass before, so an aircraft whose aerodynamics use
    them (the stock c172x's CLadot and Cmadot) evaluates the same state to different
    derivatives after different evaluations (2.2e-5 m/s^2 on the c172x), and so does one whose
    flight controls take a derivative over the last step (a PID's derivative term after an
    evaluation's frozen step, see ``RUN_PHASE_KINDS``). Probed once: after a pass at another
    state, two passes of a state that does not fly steadily give the same derivatives only if
    nothing reads the previous pass."""
    if plant._set_alphadot is not None:
        return False
    one_pass = plant._final_pass
    neutral = plant.input_vector({})
    for u_fps, w_fps, q_rad_s in ((40.0, -2.0, 0.1), (30.0, 3.0, 0.0)):
        x = [0.0] * len(plant.state_names)
        x[4], x[6], x[8], x[11] = q_rad_s, u_fps, w_fps, -1000.0     # alpha 0.1 rad at 1 km
        plant._write_airframe(x)
        plant.write_inputs(neutral)
        plant.run_ic()
        one_pass()
    first = plant._derivatives()
    one_pass()
    return plant._derivatives() != first


def settle_passes(plant, one_pass) -> None:
    """Passes through JSBSim's models (``one_pass``) until the derivatives repeat.

    JSBSim's alphadot of each pass (:func:`history_matters`) is then the one the pass's
    own accelerations give: the iteration contracts by the alphadot terms' share of the
    accelerations (about 1e-5 a pass on the c172x), so it ends in two or three passes. After
    a step, a flight-control PID's derivative term (input change over the step) is then 0."""
    one_pass()
    previous = plant._derivatives()
    for _ in range(_RATE_PASSES):
        one_pass()
        now = plant._derivatives()
        if all(abs(a - b) <= _RATE_TOLERANCE * max(abs(a), 1.0) for a, b in zip(now, previous)):
            return
        previous = now
    raise PlantError("the accelerations JSBSim's models read from their previous pass "
                     "(alphadot, betadot, a flight control's load-factor feedback) do not settle "
                     f"at this state within {_RATE_PASSES} passes")


def solve_alphadot(plant) -> None:
    """run_ic with the alphadot the state derivatives give: the root of
    ``g(a) = alphadot(xdot(a)) - a`` (the alphadot terms make the equations implicit), by
    secant steps from a = 0, so that the result does not depend on what ran before.

    ``alphadot(xdot) = (u_a wdot - w_a udot) / (u_a^2 + w_a^2)`` with the air-relative body
    velocities and the body accelerations: JSBSim's own definition of aero/alphadot-rad_sec.
    """
    set_alphadot, (u_air, w_air), (udot, wdot) = (plant._set_alphadot, plant._aero_uw,
                                                  plant._accel_uw)

    def alphadot_from_run(a: float) -> float:
        set_alphadot(a)
        plant.run_ic()
        ua, wa = u_air(), w_air()
        uw2 = ua * ua + wa * wa
        # no air velocity in the plane of symmetry: alpha and its rate are undefined; JSBSim's
        # own alphadot is 0 there, and so is this one
        return (ua * wdot() - wa * udot()) / uw2 if uw2 > _ALPHADOT_MIN_UW2_FPS2 else 0.0

    a0, g0 = 0.0, alphadot_from_run(0.0)
    if g0 == 0.0:
        return
    a1 = g0
    g1 = alphadot_from_run(a1) - a1
    for _ in range(_ALPHADOT_STEPS):
        if abs(g1) <= _ALPHADOT_TOLERANCE * max(1.0, abs(a1)):
            return
        if g1 == g0:                  # no change left: a root to rounding, or none at all
            if abs(g1) <= _ALPHADOT_ROUNDING * max(1.0, abs(a1)):
                return
            break
        a0, a1, g0 = a1, a1 - g1 * (a1 - a0) / (g1 - g0), g1
        g1 = alphadot_from_run(a1) - a1
    raise PlantError(f"alphadot: no solution of the implicit alphadot equation (residual {g1!r} rad/s)")
