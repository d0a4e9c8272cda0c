"""Trim: find the state and inputs at which JSBSim's state derivatives meet the target.

The unknowns and equations come from :func:`uavtools.trimming.target.resolve_target`. The residuals are
the derivatives JSBSim computes for the imposed state and inputs (:class:`uavtools.fdm.plant.Plant`),
so there is no second model of the aircraft here. They are driven to zero by
``scipy.optimize.least_squares`` (trust-region reflective, bounds from the actuator limits, throttle
0..1, attitude and flow angles within +/-90 deg, engine speed >= 0). The system is square, so a
zero residual is the answer; a non-zero residual at the optimum means the target is infeasible, and
the bounds that are active say why.
"""

from __future__ import annotations

import itertools
import math
import time
from pathlib import Path
from typing import Mapping, Optional, Union

import numpy as np
from scipy.optimize import brentq, least_squares, minimize_scalar, root

from ..errors import InputError
from ..fdm.initial import initial_condition_of
from ..fdm.plant import Plant, PlantError, plant_for
from ..fdm.session import Session
from ..state import DERIVATIVE_NAMES, ENGINE_SPEED, OUTPUT_INDEX, velocity_body
from ..validate import real_number, whole_number
from .newton import NEWTON_ITERATIONS, Solution, forward_jacobian, newton
from .result import LimitFinding, TrimError, TrimResult, TrimTimeError
from .target import DYNAMIC_EQUATIONS, Heights, TrimProblem, TrimTargetError, resolve_target

__all__ = ["trim", "DEFAULT_TOLERANCE", "DEFAULT_TIME_LIMIT_S", "trim_plant"]

#: largest residual (SI: m/s^2, rad/s^2, rad/s, rad) accepted as converged
DEFAULT_TOLERANCE = 1e-9
#: loosest tolerance accepted (SI residuals: m/s^2, rad/s^2, rad/s)
MAX_TOLERANCE = 1e-2
_G = 9.80665
_ENGINE_SPEED_SEARCH_START = 500.0     # rad/s
_SECANT_STEPS = 8
_ANGLE_LIMIT = 0.5 * math.pi - 1e-6
#: the weighted residual given to least squares at a point whose evaluation fails
_UNEVALUABLE_RESIDUAL = 1e6
_BOUNDS = {"phi": (-_ANGLE_LIMIT, _ANGLE_LIMIT), "theta": (-_ANGLE_LIMIT, _ANGLE_LIMIT),
           "alpha": (-_ANGLE_LIMIT, _ANGLE_LIMIT), "beta": (-_ANGLE_LIMIT, _ANGLE_LIMIT),
           "V_s": (0.1, math.inf), "p": (-math.inf, math.inf), "q": (-math.inf, math.inf),
           "r": (-math.inf, math.inf), "engine_speed": (0.0, math.inf)}
#: the CPU time a trim may take, diagnosis included, s (CPU time of the process, so that other
#: programs' load does not move the limit): a target that converges takes a few ms to
#: some 100 ms (the stock aircraft with quasi-steady engines); one that cannot be trimmed gives up
#: there, and ends within 2 s with the evaluation under way and its report (JSBSim's own trim gives
#: up in 5-540 ms)
DEFAULT_TIME_LIMIT_S = 1.5
#: position of each derivative in a derivative vector
_INDEX = {name: i for i, name in enumerate(DERIVATIVE_NAMES)}


def trim(aircraft: Union[str, Session, Plant], target: Optional[Mapping[str, Optional[float]]] = None,
         initial: Union[TrimResult, Mapping[str, float], None] = None, *,
         root: Union[str, Path, None] = None, planet: str = "flat",
         tolerance: float = DEFAULT_TOLERANCE, max_evaluations: int = 3000,
         time_limit_s: Optional[float] = DEFAULT_TIME_LIMIT_S) -> TrimResult:
    """Trim an aircraft to a target.

    Parameters
    ----------
    aircraft : str, Session or Plant
        Aircraft name in ``root`` (loaded afresh), or an already open session/plant to reuse.
    target : mapping, optional
        UMN ``trim_UAV`` fields (SI units, radians) -> value or ``None`` (see
        :mod:`uavtools.trimming.target`); default ``{}``: straight and level at the initial speed.
    initial : TrimResult or mapping, optional
        Initial guess: a previous result, or any of ``phi theta p q r V_s alpha beta engine_speed``
        and input values. Heading, height and position default to the aircraft's ``script_start``
        initial condition where it has one (UMN: psi and Ze held at their initial values).
    root : str or pathlib.Path, optional
        JSBSim root when ``aircraft`` is a name (``"jsbsim"``: the data in the jsbsim wheel).
    planet : {"flat", "wgs84", "fdc"}
        Non-rotating (UMN) or rotating Earth, when ``aircraft`` is a name.
    tolerance : float
        Largest residual accepted, SI; finite, in (0, 0.01].
    max_evaluations : int
        Budget of derivative evaluations, 10..10**6.
    time_limit_s : float, optional
        CPU time after which a trim gives up, diagnosis included (default 1.5 s,
        :data:`DEFAULT_TIME_LIMIT_S`; None: no limit).

    Returns
    -------
    TrimResult

    Raises
    ------
    TrimTargetError
        The target is malformed, out of range or not square (before any solving).
    TrimError
        No trim within the bounds: carries the best point, its residuals and the active bounds.

    Examples
    --------
    >>> import uavtools as ut
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    >>> result.converged, result.max_residual < 1e-8
    (True, True)
    >>> print(f"alpha {result.state['alpha']:.4f} rad, throttle {result.inputs['throttle']:.3f}, "
    ...       f"elevator {result.inputs['elevator']:.4f} rad")
    alpha 0.0551 rad, throttle 0.569, elevator -0.0972 rad

    A target that over-determines the trim raises before any solving:

    >>> ut.trim("UltraStick25e", {"V_s": 17.0, "alpha": 0.05})
    Traceback (most recent call last):
        ...
    uavtools.trimming.target.TrimTargetError: alpha, V_s, gamma: this combination over-determines the trim ...
    """
    started = time.perf_counter()
    plant = plant_for(aircraft, root, planet)
    return trim_plant(plant, target or {}, initial, tolerance=tolerance,
                      max_evaluations=max_evaluations, started=started, time_limit_s=time_limit_s)


def trim_plant(plant: Plant, target: Mapping[str, Optional[float]],
               initial: Union[TrimResult, Mapping[str, float], None] = None, *,
               tolerance: float = DEFAULT_TOLERANCE, max_evaluations: int = 3000,
               started: Optional[float] = None, diagnose: bool = True,
               time_limit_s: Optional[float] = DEFAULT_TIME_LIMIT_S,
               deadline: Optional[float] = None) -> TrimResult:
    """:func:`trim` on an open :class:`~uavtools.fdm.plant.Plant` (reused across trims).

    Parameters
    ----------
    plant : Plant
        The aircraft to trim.
    target : mapping
        Trim target (see :func:`trim`).
    initial : TrimResult or mapping, optional
        Initial guess (see :func:`trim`).
    tolerance : float
        Largest residual accepted, SI.
    max_evaluations : int
        Budget of derivative evaluations per solver run.
    started : float, optional
        ``time.perf_counter()`` the wall time counts from (default: now).
    diagnose : bool
        On failure, find the limit that makes the target infeasible (a few more trims).
    time_limit_s : float, optional
        Give up after this much CPU time of the process, diagnosis included (default
        :data:`DEFAULT_TIME_LIMIT_S`; None: no limit). CPU time, not wall time, so that another
        program's load does not change which targets give up. A target that converges takes a
        fraction of it; one that cannot be trimmed ends with a :class:`TrimError` saying so.
    deadline : float, optional
        Instead, the ``time.process_time()`` to give up at (the diagnosis's trims share their
        parent's).

    Returns
    -------
    TrimResult

    Examples
    --------
    >>> from uavtools.fdm import open_plant
    >>> from uavtools.trimming import trim_plant
    >>> plant = open_plant("UltraStick25e")
    >>> for speed in (15.0, 20.0):
    ...     result = trim_plant(plant, {"V_s": speed, "gamma": 0.0})
    ...     print(f"{speed:.0f} m/s: alpha {result.state['alpha']:.4f} rad")
    15 m/s: alpha 0.0772 rad
    20 m/s: alpha 0.0334 rad
    """
    started = time.perf_counter() if started is None else started
    if time_limit_s is not None:
        time_limit_s = real_number("time_limit_s", time_limit_s, low=0.0, low_open=True, high=86400.0,
                                   unit="s")
    tolerance = real_number("tolerance", tolerance, low=0.0, low_open=True, high=MAX_TOLERANCE)
    max_evaluations = whole_number("max_evaluations", max_evaluations, low=10, high=10 ** 6)
    if initial is not None and not isinstance(initial, (TrimResult, Mapping)):
        raise InputError(f"must be a TrimResult or a mapping of field to value, not "
                         f"{type(initial).__name__}", field="initial")
    evaluations_before = plant.evaluations
    plant.reset()                      # the result does not depend on what ran on the plant before
    ic = initial_condition_of(plant.session)
    guess = dict(initial.initial_guess() if isinstance(initial, TrimResult) else (initial or {}))
    if isinstance(target, Mapping) and "V_s" not in target and "alpha" not in target:
        # V_s defaults to the initial condition's speed (UMN setup: 17 m/s for the Ultra Stick);
        # V_s=None frees it
        target = {**target, "V_s": guess.get("V_s", ic["V_s"])}
    interface = plant.interface
    problem = resolve_target(target, plant.registry, psi=guess.pop("psi", ic["psi"]),
                             h=guess.pop("h", ic["h"]), engine=plant.engine.has_speed_state,
                             aircraft=plant.aircraft,
                             defaults=interface.trim_defaults if interface is not None else None,
                             heights=Heights(plant.session.terrain_elevation_m))
    system = _System(plant, problem)
    cpu_started = time.process_time()
    system.deadline = deadline if deadline is not None else (
        math.inf if time_limit_s is None else cpu_started + time_limit_s)
    outer_deadline, plant.deadline = plant.deadline, system.deadline
    best, iterations, beyond, newton, jacobian = None, 0, [], None, None
    try:
        first = system.initial_vector(guess, ic)
        # the other starts only when they are needed (each balances the engine: several evaluations)
        starts = itertools.chain([first], system.alternative_starts(guess, ic))
        # Newton with Broyden updates from the first start (with the neighbour's Jacobian when
        # ``initial`` is a result of the same problem shape); Powell's hybrid method where it fails
        stored = getattr(initial, "solver_jacobian", None)
        if stored is not None and stored[0] == system.unknowns and stored[1] == system.equations:
            jacobian = stored[2]
        newton = system.newton(first, jacobian, tolerance)
        if newton is not None:
            best, jacobian = newton
            iterations += best.iterations
        for z0 in (starts if newton is None else ()):
            solution = system.hybrid(z0, max_evaluations)
            iterations += solution.iterations
            if system.inside(solution.x) and system.converged(solution, tolerance):
                best = solution
                break
            candidate = system.clipped(solution)
            if best is None or system.worst(candidate) < system.worst(best):
                best = candidate
        if best is None or not (system.inside(best.x) and system.converged(best, tolerance)):
            # no trim inside the limits: would one exist with the surfaces unlimited?
            free = system.hybrid(first, max_evaluations, surfaces_limited=False)
            iterations += free.iterations
            if system.converged(free, tolerance):
                beyond = system.beyond_limits(free.x)
            bounded = system.bounded_least_squares(best.x, budget=30 * (len(system.unknowns) + 1))
            iterations += bounded.iterations
            if system.worst(bounded) < system.worst(best):
                best = bounded
        out_of_time = None
    except _OutOfTime:
        out_of_time = time.process_time() - cpu_started
        newton = None
    finally:
        plant.deadline = outer_deadline       # an engine march after this trim has its own time
    deadline, system.deadline = system.deadline, math.inf       # the result's own evaluations
    if out_of_time is not None:
        if system.best_seen[1] is None:
            raise TrimTimeError(plant.aircraft, out_of_time) from None
        best = system.clipped(Solution(system.best_seen[1], [system.best_seen[0]], iterations))
    result = system.result(best.x, converged=out_of_time is None and system.converged(best, tolerance)
                           and system.inside(best.x), iterations=iterations,
                           evaluations=plant.evaluations - evaluations_before,
                           wall_time_s=time.perf_counter() - started)
    if not result.converged:
        limits = (_limit_analysis(plant, target, problem, tolerance, deadline)
                  if diagnose and out_of_time is None else [])
        raise TrimError(result, system.active_bounds(best.x), tolerance, beyond=beyond,
                        limits=limits, out_of_time=out_of_time)
    if newton is not None:
        result.solver_jacobian = (system.unknowns, system.equations, jacobian)
    return result


def _limit_analysis(plant: Plant, target, problem: TrimProblem, tolerance: float,
                    deadline: float = math.inf) -> list[LimitFinding]:
    """Why a target has no trim: re-trim with the throttle at each end and the flight-path angle
    freed (the steepest climb / descent there is), and with the elevator at each stop and the
    airspeed freed (the speed range it can trim). Each finding is a trim that converged and shows
    the target beyond what the aircraft can do."""
    checks = []
    thrust, pitch = plant.registry.by_role("thrust"), plant.registry.by_role("pitch")
    if thrust in problem.free_inputs and problem.gamma is not None:
        control = plant.inputs[thrust]
        checks += [(thrust, control.maximum, "gamma", +1), (thrust, control.minimum, "gamma", -1)]
    if pitch in problem.free_inputs and "V_s" in problem.fixed_flight:
        control = plant.inputs[pitch]
        checks += [(pitch, control.minimum, "V_s", -1), (pitch, control.maximum, "V_s", +1)]
    found = []
    for name, value, freed, sign in checks:
        edge = _edge_trim(plant, {**target, name: value, freed: None}, freed, tolerance, deadline)
        wanted = problem.gamma if freed == "gamma" else problem.fixed_flight["V_s"]
        if name == pitch and sign < 0 and edge is not None:
            # the slowest trim need not be at the elevator stop: past the maximum lift (stall) the
            # trim speed rises again, so the elevator range is searched for a slower one
            slowest = _slowest_trim(plant, target, pitch, value, edge, tolerance, deadline)
            if slowest is not None and any(
                    _edge_trim(plant, {**target, "V_s": speed}, "V_s", tolerance, deadline) is None
                    for speed in (slowest[1], 1.05 * slowest[1])):
                slowest = None             # said only where the target trims there and a little faster
            if slowest is not None and slowest[1] < edge - 1e-3 and wanted < slowest[1]:
                found.append(LimitFinding(pitch, slowest[0], "V_s", slowest[1], wanted, -1,
                                          at_stop=False))
                continue
        if edge is not None and sign * (wanted - edge) > 0:
            found.append(LimitFinding(name, value, freed, edge, wanted, sign))
    return found


def _edge_trim(plant: Plant, target, freed: str, tolerance: float,
               deadline: float = math.inf) -> Optional[float]:
    """``freed`` of the trim of ``target``, or None if it has none (or no time is left)."""
    try:
        return trim_plant(plant, target, tolerance=tolerance, diagnose=False,
                          deadline=deadline).state[freed]
    except (TrimError, TrimTimeError, TrimTargetError, PlantError):
        return None


def _slowest_trim(plant: Plant, target, pitch: str, stop: float, stop_speed: float,
                  tolerance: float, deadline: float = math.inf, grid: int = 10):
    """(elevator, V_s) of the slowest trim when it lies inside the elevator range, else None.

    ``pitch`` is the aircraft's pitch input (the elevator). Trims at up to ``grid`` settings of it
    from the ``stop`` towards zero (until a trim fails
    or the speed has risen 30 % above the slowest so far, i.e. well past the minimum), then a
    bounded Brent search on V_s(elevator) around the slowest of them. Table aerodynamics make
    V_s(elevator) kinked and non-monotonic near the stall, so a local probe at the stop is not
    enough.
    """
    speeds = {stop: stop_speed}

    def speed(de: float) -> float:
        if de not in speeds:
            speeds[de] = _edge_trim(plant, {**target, pitch: float(de), "V_s": None}, "V_s",
                                    tolerance, deadline)
        V = speeds[de]
        return V if V is not None else 10.0 * stop_speed

    settings = [float(de) for de in np.linspace(stop, 0.0, grid + 1)]
    for de in settings[1:]:
        V = speed(de)
        if speeds[de] is None or V > 1.3 * min(v for v in speeds.values() if v is not None):
            break
    best = min((k for k, de in enumerate(settings) if speeds.get(de) is not None),
               key=lambda k: speeds[settings[k]])
    if best == 0:
        return None
    low, high = sorted((settings[best - 1], settings[min(best + 1, grid)]))
    minimize_scalar(speed, bounds=(low, high), method="bounded",
                    options={"xatol": 1e-3, "maxiter": 12})
    trimmed = [(de, V) for de, V in speeds.items() if V is not None]
    return min(trimmed, key=lambda item: item[1])


class _System:
    """The square system residual(z) = 0 of one trim problem."""

    def __init__(self, plant: Plant, problem: TrimProblem):
        self.plant = plant
        self.problem = problem
        self.unknowns = problem.unknowns
        self.equations = problem.equations
        low, high = [], []
        for name in self.unknowns:
            lo, hi = (_BOUNDS[name] if name in _BOUNDS else
                      (plant.inputs[name].minimum, plant.inputs[name].maximum))
            low.append(lo)
            high.append(hi)
        self.low, self.high = np.array(low), np.array(high)
        self._bounds = list(zip(low, high))
        self._last = None
        #: ``time.process_time()`` after which an evaluation raises :class:`_OutOfTime`
        self.deadline = math.inf
        #: (largest residual, unknowns) of the best point evaluated so far
        self.best_seen = (math.inf, None)
        self._fixed = {**problem.fixed_flight, **problem.fixed_inputs}
        self._layout = self._plan()
        self._rates = [(_INDEX[k], v) for k, v in problem.rate_targets.items()]
        self._dynamic = [_INDEX[k] for k in DYNAMIC_EQUATIONS] + ([ENGINE_SPEED] if problem.engine else [])

    # --- z <-> (x, u) -----------------------------------------------------------------------------
    def state_and_inputs(self, z) -> tuple[np.ndarray, np.ndarray]:
        x, u = self._state_and_input_lists(z)
        return np.array(x), np.array(u)

    def _plan(self):
        """Where each state and input comes from: ``(base, scatter)`` per vector, ``base`` the fixed
        values (a list) and ``scatter`` the (position, unknown index) pairs; made once."""
        names = ("phi", "theta", "p", "q", "r", "V_s", "alpha", "beta", "engine_speed")
        index = {n: i for i, n in enumerate(self.unknowns)}
        flight = [self._fixed.get(n, 0.0) for n in names]
        flight_scatter = [(j, index[n]) for j, n in enumerate(names) if n in index]
        inputs = [float(self._fixed.get(n, 0.0)) for n in self.plant.input_names]
        input_scatter = [(j, index[n]) for j, n in enumerate(self.plant.input_names) if n in index]
        return flight, flight_scatter, inputs, input_scatter

    def _state_and_input_lists(self, z) -> tuple[list, list]:
        zl = z.tolist() if isinstance(z, np.ndarray) else [float(a) for a in z]
        flight, flight_scatter, inputs, input_scatter = self._layout
        f = flight.copy()
        for j, i in flight_scatter:
            f[j] = zl[i]
        u = inputs.copy()
        for j, i in input_scatter:
            u[j] = zl[i]
        phi, theta, p, q, r, V, alpha, beta, omega = f
        ub, vb, wb = velocity_body(V, alpha, beta)
        x = [phi, theta, self.problem.psi, p, q, r, ub, vb, wb, 0.0, 0.0, -self.problem.h]
        if self.problem.engine:
            x.append(omega)
        return x, u

    def residual(self, z) -> np.ndarray:
        if time.process_time() > self.deadline:
            raise _OutOfTime
        x, u = self._state_and_input_lists(z)
        xdot, y = self.plant.evaluate_lists(x, u)
        r = self._residual_of(xdot, y)
        worst = max(map(abs, r), default=0.0)
        if worst < self.best_seen[0]:          # what a trim that runs out of time reports
            self.best_seen = (worst, np.array(z, dtype=float))
        # the last evaluation, which result() reuses when the trim ends on it (as JSBSim holds it)
        self._last = (list(z.tolist() if isinstance(z, np.ndarray) else z), self.plant.evaluations,
                      xdot, y, r)
        return r

    def _residual_of(self, xdot, y) -> np.ndarray:
        r = [xdot[i] for i in self._dynamic]
        r += [xdot[i] - value for i, value in self._rates]
        if self.problem.gamma is not None:
            r.append(y[OUTPUT_INDEX["gamma"]] - self.problem.gamma)
        return np.array(r)

    # --- starting points ---------------------------------------------------------------------------
    def initial_vector(self, guess: Mapping[str, float], ic: Mapping[str, float],
                       alpha: float = 0.05, throttle: float = 0.5) -> np.ndarray:
        p = self.problem
        v = dict(p.fixed_flight)
        V = v.get("V_s", guess.get("V_s", ic["V_s"]))
        a = v.get("alpha", guess.get("alpha", alpha))
        gamma = p.gamma if p.gamma is not None else 0.0
        psidot = p.rate_targets.get("psidot", 0.0)
        phi = v.get("phi", guess.get("phi", max(-1.2, min(1.2, math.atan(V * psidot / _G)))))
        theta = v.get("theta", guess.get("theta", a * math.cos(phi) + gamma))
        rates = _body_rates(phi, theta, p.rate_targets)
        start = {"V_s": V, "alpha": a, "beta": v.get("beta", guess.get("beta", 0.0)), "phi": phi,
                 "theta": theta, "p": rates[0], "q": rates[1], "r": rates[2]}
        start.update({k: guess[k] for k in ("p", "q", "r") if k in guess})
        registry = self.plant.registry
        # the thrust input and each engine's own throttle start at the throttle guess
        throttles = {registry.by_role("thrust")} | {
            spec.name for spec in registry
            if spec.drives and set(spec.drives) <= set(registry.commands)}
        for name in p.free_inputs:
            start[name] = guess.get(name, throttle if name in throttles else 0.0)
        start.update(p.fixed_inputs)
        if p.engine:
            start["engine_speed"] = 0.0
            z = np.array([start[n] for n in self.unknowns])
            start["engine_speed"] = guess.get("engine_speed") or self._balanced_engine_speed(z)
        z = np.array([start[n] for n in self.unknowns])
        margin = 1e-9 * np.maximum(1.0, np.abs(z))
        return np.clip(z, self.low + margin, self.high - margin)

    def alternative_starts(self, guess, ic):
        """Three more starting points (made one at a time, as the caller asks for them)."""
        for a, t in ((0.12, 0.8), (0.0, 0.25), (0.2, 1.0)):
            yield self.initial_vector(guess, ic, alpha=a, throttle=t)

    def _balanced_engine_speed(self, z) -> float:
        """Speed at which the engine torque balances the propeller at the starting point.

        The secant method on JSBSim's engine-speed derivative from ``_ENGINE_SPEED_SEARCH_START``
        and 1.3 times it, to 1e-3 of the speed (the Newton iteration refines it); where a secant
        step leaves a factor of 4 of the last speed or does not settle in ``_SECANT_STEPS``, a
        search outwards by factors of 1.3 until the derivative changes sign, then ``brentq`` in
        that bracket. Independent of the plant's history, so that a trim is deterministic.
        """
        k = self.unknowns.index("engine_speed")
        start = _ENGINE_SPEED_SEARCH_START
        seen = {}

        def omega_dot(omega):
            if omega not in seen:
                zz = z.copy()
                zz[k] = omega
                x, u = self.state_and_inputs(zz)
                seen[omega] = self.plant.evaluate(x, u)[0][ENGINE_SPEED]
            return seen[omega]
        try:
            a = start
            b = 1.3 * a
            f_a, f_b = omega_dot(a), omega_dot(b)
            for _ in range(_SECANT_STEPS):
                if f_b == f_a:
                    break
                c = b - f_b * (b - a) / (f_b - f_a)
                if not (0.25 * b <= c <= 4.0 * b):
                    break
                if abs(c - b) <= max(0.5, 1e-3 * c):
                    return c
                a, f_a, b, f_b = b, f_b, c, omega_dot(c)
            low = start
            f_low = omega_dot(low)
            factor = 1.3 if f_low > 0 else 1 / 1.3
            for _ in range(30):
                high = low * factor
                f_high = omega_dot(high)
                if f_high * f_low <= 0:
                    a, b = sorted((low, high))
                    return brentq(omega_dot, a, b, xtol=0.5, rtol=1e-3, maxiter=40)
                low, f_low = high, f_high
        except (ValueError, RuntimeError, PlantError):
            pass
        return start

    # --- solving -----------------------------------------------------------------------------------
    def newton(self, z0, jacobian: Optional[np.ndarray], tolerance: float,
               max_iterations: int = NEWTON_ITERATIONS):
        """:func:`uavtools.trimming.newton.newton` on this system."""
        return newton(self, z0, jacobian, tolerance, max_iterations)

    def forward_jacobian(self, z, F) -> np.ndarray:
        """:func:`uavtools.trimming.newton.forward_jacobian` on this system."""
        return forward_jacobian(self, z, F)

    def hybrid(self, z0, max_evaluations, surfaces_limited: bool = True) -> "Solution":
        """Powell's hybrid method (MINPACK ``hybrd``) on the residual continued outside the bounds.

        With ``surfaces_limited=False`` the control surfaces may go past their stops (JSBSim's
        aerodynamics continues linearly there), which tells how far a surface would have to go.
        """
        low, high = self.low, self.high
        if not surfaces_limited:
            low, high = low.copy(), high.copy()
            thrust = self.plant.registry.by_role("thrust")
            for i, name in enumerate(self.unknowns):
                if name in self.plant.inputs and name != thrust:
                    low[i], high[i] = -math.inf, math.inf
        found = root(self._extended_residual, np.asarray(z0, dtype=float), args=(low, high),
                     method="hybr", options={"xtol": 1e-14, "maxfev": max_evaluations})
        return Solution(found.x, found.fun, found.nfev)

    def clipped(self, solution) -> "Solution":
        """The solution moved inside the bounds, with its residual there."""
        if not np.all(np.isfinite(solution.x)):
            return Solution(solution.x, np.full(len(self.equations), np.inf), solution.iterations)
        z = self.clip(solution.x)
        try:
            return Solution(z, self.residual(z), solution.iterations)
        except PlantError:
            return Solution(z, np.full(len(self.equations), np.inf), solution.iterations)

    def bounded_least_squares(self, z0, budget: int) -> "Solution":
        """Least squares inside the bounds (``dogbox``), residuals weighted to comparable sizes:
        the best point of an infeasible target and the limits it runs into."""
        weights = self._weights()
        z0 = self.clip(z0)
        try:
            start = self.residual(z0) * weights
        except PlantError:
            return Solution(z0, np.full(len(self.equations), np.inf), 0)
        if not np.all(np.isfinite(start)):      # e.g. the gear in the ground: nothing to descend
            return Solution(z0, np.full(len(self.equations), np.inf), 0)

        def weighted(z):
            if np.array_equal(z, z0):
                return start
            try:
                residual = self.residual(z) * weights
            except PlantError:          # a point JSBSim cannot evaluate: as far as can be
                return np.full(len(weights), _UNEVALUABLE_RESIDUAL)
            return residual if np.all(np.isfinite(residual)) else np.full(len(weights), _UNEVALUABLE_RESIDUAL)
        found = least_squares(weighted, z0, bounds=(self.low, self.high), method="dogbox",
                              x_scale="jac", ftol=1e-15, xtol=1e-15, gtol=1e-15, max_nfev=budget)
        return Solution(found.x, found.fun / weights, found.njev or 0)

    def _weights(self) -> np.ndarray:
        scale = {"udot": 1 / _G, "vdot": 1 / _G, "wdot": 1 / _G, "engine_speed_dot": 1e-3}
        return np.array([scale.get(eq, 1.0) for eq in self.equations])

    def beyond_limits(self, z) -> list[tuple[str, float, float]]:
        """Surface inputs outside their limits at ``z``: (name, value needed, limit passed). (The
        thrust input keeps its bounds in the surface-unlimited solve; the residual continued
        beyond them may leave it a hair outside.)"""
        out = []
        thrust = self.plant.registry.by_role("thrust")
        for name, value, lo, hi in zip(self.unknowns, z, self.low, self.high):
            if name in self.plant.inputs and name != thrust and (value < lo or value > hi):
                out.append((name, float(value), float(lo if value < lo else hi)))
        return out

    def clip(self, z) -> np.ndarray:
        """``z`` moved strictly inside the bounds."""
        margin = 1e-9 * np.maximum(1.0, np.abs(z))
        return np.minimum(np.maximum(z, self.low + margin), self.high - margin)

    def inside(self, z) -> bool:
        """Every unknown finite and within its bounds."""
        values = z.tolist() if isinstance(z, np.ndarray) else z
        return all(low <= a <= high and math.isfinite(a) for a, (low, high) in zip(values, self._bounds))

    def _extended_residual(self, z, low, high) -> np.ndarray:
        """The residual continued linearly outside the bounds, so the unbounded solver can probe
        there without JSBSim ever seeing a negative engine speed or a bank past 90 deg."""
        z = np.asarray(z, dtype=float)
        if not np.all(np.isfinite(z)):
            return np.full(len(self.equations), 1e10)
        inner = np.minimum(np.maximum(z, low), high)
        try:
            r = self.residual(inner)
        except PlantError:          # JSBSim cannot be put there (an engine speed it cannot reach)
            return np.full(len(self.equations), 1e10)
        outside = z - inner
        if np.any(outside):
            r = r + np.resize(np.abs(outside).sum() * 1e3, r.shape)
        return r

    def worst_at(self, z) -> float:
        try:
            return float(np.max(np.abs(self.residual(z))))
        except PlantError:
            return math.inf

    @staticmethod
    def worst(solution) -> float:
        return float(np.max(np.abs(solution.fun))) if solution.fun.size else 0.0

    def converged(self, solution, tolerance) -> bool:
        return bool(np.all(np.isfinite(solution.fun))) and self.worst(solution) <= tolerance

    def active_bounds(self, z) -> list[tuple[str, str, float]]:
        active = []
        for name, value, lo, hi in zip(self.unknowns, z, self.low, self.high):
            span = (hi - lo) if math.isfinite(hi - lo) else max(1.0, abs(value))
            if value - lo <= 1e-6 * span:
                active.append((name, "lower", float(lo)))
            elif hi - value <= 1e-6 * span:
                active.append((name, "upper", float(hi)))
        return active

    def result(self, z, *, converged, iterations, evaluations, wall_time_s) -> TrimResult:
        x, u = self.state_and_inputs(z)
        last = self._last
        if (last is not None and last[1] == self.plant.evaluations
                and last[0] == np.asarray(z, dtype=float).tolist()):
            xdot, y, r = last[2:]             # JSBSim still holds the evaluation at z
        else:
            xdot, y = self.plant.evaluate(x, u)
            r = self._residual_of(xdot, y)
        residuals = dict(zip(self.equations, (float(a) for a in r)))
        return TrimResult.from_evaluation(self.plant, self.problem, x, u, xdot, y, residuals,
                                          converged=converged, iterations=iterations,
                                          evaluations=evaluations, wall_time_s=wall_time_s)


class _OutOfTime(Exception):
    """A trim's time limit has passed (raised by the next evaluation, caught by :func:`trim_plant`)."""


def _body_rates(phi: float, theta: float, rates: Mapping[str, float]) -> tuple[float, float, float]:
    """Body rates that give the Euler-angle rates ``rates`` (inverse of Stevens & Lewis 1.4-4)."""
    phidot, thetadot, psidot = (rates.get(k, 0.0) for k in ("phidot", "thetadot", "psidot"))
    s, c = math.sin(phi), math.cos(phi)
    return (phidot - psidot * math.sin(theta),
            thetadot * c + psidot * s * math.cos(theta),
            -thetadot * s + psidot * c * math.cos(theta))
