"""How the plant treats an aircraft's engines, chosen by the kinds of JSBSim engine it has.

The engines are the ones JSBSim loaded (``get_propulsion().get_num_engines()``, wherever they are
defined: the aircraft file, a ``<propulsion file=...>`` include such as the F450's
``Propulsion.xml``), each engine's kind asked of JSBSim itself (:func:`engine_kind`: a property node
its FGEngine class ties, :data:`ENGINE_KINDS`).

* **no engine** (a glider; an aircraft whose propulsion acts through its aerodynamics):
  :class:`NoEngine`, nothing to do, no engine-speed state.
* **one JSBSim electric engine** (``<electric_engine>``, whatever generated it): :class:`PlacedPropeller`.
  The propeller speed is a state. JSBSim cannot set it and keeps it across ``run_ic()``, so it is
  *placed* exactly: with the airframe integrators switched off (the airframe is frozen) one JSBSim
  step of a chosen length ``dt`` is taken, during which FGPropeller advances its speed by the
  explicit Euler step ``dOmega = Q_excess / I_prop * dt``. ``Q_excess`` (engine power minus the power
  the propeller absorbs, over Omega) is read from JSBSim before the step, so ``dt`` follows from the
  wanted ``dOmega`` (negative ``dt`` lowers the speed). Repeating once or twice lands on the wanted
  speed to within a few units in the last place. When JSBSim still holds the plant's last
  ``run_ic`` (nothing stepped since), the step is taken at the end of the thrust input where the
  engine gives no power: ``Q_excess`` is then minus the propeller's torque, which JSBSim reports at
  that state and speed, so the placement needs no ``run_ic`` of its own (it is checked, and done
  the general way where it does not land). The propeller's polar inertia ``I_prop`` is
  measured the same way, once, from one such step. The engine-speed derivative is JSBSim's own
  ``Q_excess / I_prop``: the quantity FGPropeller integrates.
* **any other set of engines** (the piston engine of the stock ``c172x``, the c310's two pistons,
  the 737's turbofans, the F450's four brushless motors, several electric engines, a mix):
  :class:`QuasiSteadyEngine`. Such engines hold further lagged states that cannot be set (FGPiston's
  manifold pressure, 1 s lag; FGTurbine's spools) and do not respond
  to a negative step, so every evaluation marches all engines together, airframe frozen, to their
  equilibrium at the evaluated state and inputs, and the state vector has no engine speed: the
  frozen-airframe spin-up of the JSBSim notes, run to convergence. An engine that does not settle
  is named in the error with its kind.
"""

from __future__ import annotations

import math
import time

from . import properties as P
from .errors import PlantError

__all__ = ["engine_model", "engine_kind", "engine_property", "jsbsim_engine_kinds", "ENGINE_KINDS",
           "NoEngine", "PlacedPropeller", "QuasiSteadyEngine", "QUASI_STEADY_STEP_S",
           "QUASI_STEADY_STEP_BY_KIND_S", "PISTON_MIXTURE", "start_engines"]

_RPM_PER_RAD_S = 30.0 / math.pi
_FTLBF_PER_HP_S = 550.0            # FGEngine hands the thruster HP * 550 ft lbf/s
_OMEGA_FLOOR_RAD_S = 0.01          # FGPropeller divides by 1.0 below this speed
#: placing the propeller speed: relative tolerance (about 2 units in the last place) and step budget.
#: One step lands exactly for an electric engine.
_PLACEMENT_TOLERANCE = 4.5e-16
_PLACEMENT_STEPS = 12
#: quasi-steady engines: frozen-airframe step, and the settling test (relative change of speed and
#: power per step, held for a few steps in a row), within a step budget
QUASI_STEADY_STEP_S = 0.5
_QUASI_STEADY_FAST_STEPS = 400
_QUASI_STEADY_TOLERANCE = 1e-14
_QUASI_STEADY_STEPS = 20000
#: mixture command held for piston engines (full rich, as the stock c172x scripts and JSBSim's
#: ``set-running`` leave it)
PISTON_MIXTURE = 1.0

#: JSBSim's engine kinds, named by the element of their engine files, each with the property node(s)
#: its FGEngine class ties under ``propulsion/engine[i]/`` that no kind before it here ties (JSBSim
#: 1.3.3 sources, checked on every stock engine of the wheel): FGRocket ties ``isp``, FGTurbine
#: ``n2`` (FGTurboProp has ``n1`` only), FGTurboProp ``itt-c``, FGPiston ``map-pa``,
#: FGBrushLessDCMotor ``current-amperes`` (``current-a`` in later sources); FGElectric ties only
#: ``power-hp``, which the piston, turboprop and brushless engines tie too, so it comes last.
ENGINE_KINDS = (("rocket_engine", ("isp",)), ("turbine_engine", ("n2",)),
                ("turboprop_engine", ("itt-c",)), ("piston_engine", ("map-pa",)),
                ("brushless_dc_motor", ("current-amperes", "current-a")),
                ("electric_engine", ("power-hp",)))
#: what the settling test of a quasi-steady engine watches, by kind (each where the engine has it):
#: its speeds, the power it gives and, for jets and rockets, its thrust; an unknown kind: all of them
SETTLING_QUANTITIES = {
    "piston_engine": ("propeller-rpm", "power-hp"),
    "turbine_engine": ("n1", "n2", "thrust-lbs"),
    "turboprop_engine": ("propeller-rpm", "n1", "power-hp", "blade-angle", "thrust-lbs"),
    "rocket_engine": ("thrust-lbs",),
    "brushless_dc_motor": ("propeller-rpm", "power-hp"),
    "electric_engine": ("propeller-rpm", "power-hp"),
}
#: frozen-airframe step of the march by kind, where ``QUASI_STEADY_STEP_S`` does not suit it:
#: FGBrushLessDCMotor's torque is the one that reaches its target speed within the step (its
#: inertia torque is dRPM / dt), so a 0.5 s step collapses or oscillates the F450's motors, while
#: at 0.05 s and below they settle on one equilibrium whatever the step (measured: 5887.12 rpm at
#: throttle 0.5 with steps of 1 ms, 1/120 s and 0.05 s, in 12 steps of 0.05 s)
QUASI_STEADY_STEP_BY_KIND_S = {"brushless_dc_motor": 0.05}
#: kinds whose JSBSim class keeps a running flag (``propulsion/engine[i]/set-running``), which the
#: march restarts when it drops; FGBrushLessDCMotor never sets it (it reads 0 while the motor turns)
RUNNING_KINDS = frozenset({"piston_engine", "turbine_engine", "turboprop_engine", "rocket_engine"})
_ALL_SETTLING_QUANTITIES = ("propeller-rpm", "n1", "n2", "power-hp", "blade-angle", "thrust-lbs")


def engine_property(index: int, name: str) -> str:
    """A property of JSBSim's engine ``index`` (``propulsion/engine[1]/n2``; engine 0 unindexed,
    as JSBSim lists it)."""
    return f"propulsion/engine[{index}]/{name}" if index else f"propulsion/engine/{name}"


def engine_kind(fdm, index: int) -> str:
    """The kind of JSBSim engine number ``index`` of the loaded aircraft, asked of JSBSim itself.

    The kind is named by the element of its engine file (``piston_engine``, ``turbine_engine``,
    ...) and recognised by a property that its FGEngine class, and none before it in
    :data:`ENGINE_KINDS`, ties under ``propulsion/engine[i]/`` (:func:`engine_property`): JSBSim
    reads the propulsion and every ``file=`` include, so this finds the engines wherever they are
    defined. ``unknown`` for an engine whose class ties none of them.
    """
    pm = fdm.get_property_manager()
    for kind, markers in ENGINE_KINDS:
        if any(pm.hasNode(engine_property(index, marker)) for marker in markers):
            return kind
    return "unknown"


def jsbsim_engine_kinds(session) -> list[str]:
    """The kind of every engine JSBSim has loaded for ``session``'s aircraft (:func:`engine_kind`),
    in engine order: as many as ``get_propulsion().get_num_engines()``."""
    fdm = session.fdm
    return [engine_kind(fdm, i) for i in range(fdm.get_propulsion().get_num_engines())]


class NoEngine:
    """No engine speed to handle."""

    has_speed_state = False

    def __init__(self, plant):
        self.plant = plant

    def impose(self, x, u) -> None:
        pass

    def speed_derivative(self) -> float:
        raise AttributeError("no engine-speed state")

    def reset(self, u) -> None:
        pass

    def restart(self, u) -> None:
        """After JSBSim's models were reset to their load-time state (:meth:`Plant.reset`)."""
        self.reset(u)

    def settle_for_flight(self) -> None:
        """Before free flight starts from an evaluated state (:meth:`Plant.free_flight`)."""


class PlacedPropeller(NoEngine):
    """An electric engine's propeller speed as a state, placed exactly (see the module notes)."""

    has_speed_state = True

    def __init__(self, plant):
        super().__init__(plant)
        self.thrust_input = plant.registry.by_role("thrust")
        if self.thrust_input is None:
            raise PlantError(f"aircraft: {plant.aircraft} has an electric engine but no input with "
                             "the role 'thrust' to drive it")
        pm = plant.fdm.get_property_manager()
        self._rpm, self._engine_hp, self._propeller_ftlbps = (
            pm.get_node(prop, True).get_double_value
            for prop in (P.PROPELLER_RPM, P.ENGINE_POWER_HP, P.PROPELLER_POWER_FTLBPS))
        self.inertia_slugft2 = None
        #: evaluations that had to move the propeller (a diagnostic: each costs a step, and a
        #: ``run_ic`` where JSBSim does not hold the last evaluation)
        self.placements = 0
        self._thrust_column = plant.input_names.index(self.thrust_input)
        self._measure_inertia()
        #: the end of the thrust input where the engine gives no power, if one does (the engine's
        #: power measured there from the loaded state)
        self._idle = self._idle_end()

    # --- JSBSim's propeller ---------------------------------------------------------------------------
    def speed_rad_s(self) -> float:
        return self._rpm() / _RPM_PER_RAD_S

    def excess_torque_ftlbf(self) -> float:
        """FGPropeller's ExcessTorque at the state last evaluated, ft lbf."""
        omega = self._rpm() / _RPM_PER_RAD_S
        available = self._engine_hp() * _FTLBF_PER_HP_S - self._propeller_ftlbps()
        return available / (omega if omega > _OMEGA_FLOOR_RAD_S else 1.0)

    def speed_derivative(self) -> float:
        return self.excess_torque_ftlbf() / self.inertia_slugft2

    def _setter_value(self, u, far_end: bool = True) -> float:
        """The thrust input for placing the speed: the end of its range far from its value in
        ``u`` (``far_end``) or the near end, where the excess torque is large."""
        control = self.plant.inputs[self.thrust_input]
        low_half = u[self._thrust_column] < 0.5 * (control.minimum + control.maximum)
        return control.maximum if low_half == far_end else control.minimum

    def _setter_inputs(self, u, far_end: bool = True) -> list:
        """``u`` with the thrust input at :meth:`_setter_value`."""
        u = list(u)
        u[self._thrust_column] = self._setter_value(u, far_end)
        return u

    def _landed(self, omega_rad_s: float) -> bool:
        """Whether the propeller is at ``omega_rad_s`` within the placement tolerance."""
        return abs(omega_rad_s - self.speed_rad_s()) <= _PLACEMENT_TOLERANCE * max(omega_rad_s, 1.0)

    def _measure_inertia(self) -> None:
        """I_prop = Q_excess dt / dOmega from one frozen step (exact: the step is explicit Euler).

        Done once, when the plant is made, at full throttle from the loaded state (so the same
        aircraft always gives the same value)."""
        plant = self.plant
        plant.write_inputs(self._setter_inputs(plant.input_vector({}), far_end=True))
        plant.run_ic()
        dt = 1e-3
        for _ in range(8):
            q = self.excess_torque_ftlbf()
            omega0 = self.speed_rad_s()
            plant.frozen_step(dt)
            d_omega = self.speed_rad_s() - omega0
            if q != 0.0 and abs(d_omega) > 1e-6 * max(1.0, abs(omega0)):
                self.inertia_slugft2 = q * dt / d_omega
                break
            dt *= 10.0
            plant.run_ic()
        else:
            raise PlantError("could not measure the propeller inertia: no excess torque at this state")

    def _idle_end(self):
        """The end of the thrust input at which the engine gives exactly no power, or None."""
        plant = self.plant
        control = plant.inputs[self.thrust_input]
        u = plant.input_vector({})
        for end in (control.minimum, control.maximum):
            u[self._thrust_column] = end
            plant.write_inputs(u)
            plant.run_ic()
            if self._engine_hp() == 0.0:
                return float(end)
        return None

    # --- placing the speed ------------------------------------------------------------------------------
    def impose(self, x, u) -> None:
        omega_rad_s = float(x[-1])
        if not math.isfinite(omega_rad_s) or omega_rad_s < 0.0:
            raise PlantError(f"engine_speed: {omega_rad_s} rad/s is not a speed >= 0")
        plant = self.plant
        if self._landed(omega_rad_s):       # already there (placed before): nothing to move
            return
        self.placements += 1
        k = self._thrust_column
        inertia = self.inertia_slugft2
        try:
            if self._idle is not None and plant.holds_run_ic():
                # JSBSim still holds the last run_ic (its airframe state and speed, nothing stepped
                # since), so one step at the idle end of the thrust input, where the engine gives
                # no power, applies the propeller's torque there, which JSBSim reports: the step
                # that lands is known without another run_ic (checked: else the general way)
                plant.write_input(k, self._idle)
                omega0 = self.speed_rad_s()
                q = -self._propeller_ftlbps() / (omega0 if omega0 > _OMEGA_FLOOR_RAD_S else 1.0)
                if q != 0.0:
                    plant.frozen_step((omega_rad_s - omega0) * inertia / q)
                    if self._landed(omega_rad_s):
                        return
            plant.write_input(k, self._setter_value(u))
            plant.run_ic()
            for step in range(_PLACEMENT_STEPS):
                if self._landed(omega_rad_s):
                    break
                error_rad_s = omega_rad_s - self.speed_rad_s()
                if step:
                    plant.run_ic()             # Q_excess at the speed reached
                q = self.excess_torque_ftlbf()
                if q == 0.0:
                    plant.write_input(k, self._setter_value(u, far_end=False))
                    plant.run_ic()
                    q = self.excess_torque_ftlbf()
                if q == 0.0:
                    raise PlantError("engine_speed: no excess torque to move the propeller with")
                plant.frozen_step(error_rad_s * inertia / q)
            else:
                raise PlantError(f"engine_speed: could not place the propeller at {omega_rad_s} rad/s "
                                 f"(reached {self.speed_rad_s()} rad/s)")
        finally:
            plant.write_input(k, u[k])

    def reset(self, u) -> None:
        """Take the propeller to exactly 0 rpm (FGPropeller clamps there), so that the same (x, u)
        always gives the same bits, whatever ran on this plant before."""
        plant = self.plant
        f = plant.fdm
        plant.write_inputs(self._setter_inputs(u))
        try:
            for _ in range(_PLACEMENT_STEPS):
                if f[P.PROPELLER_RPM] == 0.0:
                    return
                plant.run_ic()
                q = self.excess_torque_ftlbf()
                if q == 0.0:
                    plant.write_inputs(self._setter_inputs(u, far_end=False))
                    plant.run_ic()
                    q = self.excess_torque_ftlbf()
                # twice the step that would reach 0: FGPropeller clamps negative speeds to 0
                plant.frozen_step(2.0 * -self.speed_rad_s() * self.inertia_slugft2 / q)
            raise PlantError("engine_speed: could not stop the propeller")
        finally:
            plant.write_inputs(u)


class QuasiSteadyEngine(NoEngine):
    """Every engine of the aircraft marched together to its equilibrium, airframe frozen, at every
    evaluation.

    Parameters
    ----------
    plant : Plant
    kinds : sequence of str, optional
        The kind of each engine (:func:`jsbsim_engine_kinds`; default asked of JSBSim).

    Attributes
    ----------
    kinds : tuple of str
        The kind of each engine, in JSBSim's engine order.
    """

    def __init__(self, plant, kinds=None):
        super().__init__(plant)
        self.kinds = tuple(jsbsim_engine_kinds(plant.session) if kinds is None else kinds)
        pm = plant.fdm.get_property_manager()
        #: per engine: the names and getters of what the settling test watches, and its running flag
        self._watched = []
        for i, kind in enumerate(self.kinds):
            names = [name for name in SETTLING_QUANTITIES.get(kind, _ALL_SETTLING_QUANTITIES)
                     if pm.hasNode(engine_property(i, name))]
            self._watched.append((names, [pm.get_node(engine_property(i, name)).get_double_value
                                          for name in names]))
        self._getters = [g for _, getters in self._watched for g in getters]
        self._running = [pm.get_node(engine_property(i, "set-running"), True).get_double_value
                         for i, kind in enumerate(self.kinds) if kind in RUNNING_KINDS or kind == "unknown"]
        #: the march's step: the shortest any of the engines needs
        self.step_s = min([QUASI_STEADY_STEP_S] + [QUASI_STEADY_STEP_BY_KIND_S[k] for k in self.kinds
                                                   if k in QUASI_STEADY_STEP_BY_KIND_S])
        self.start()

    def restart(self, u) -> None:
        self.start()

    def impose(self, x, u) -> None:
        """Frozen-airframe steps until every engine's speeds, power and thrust stop changing.

        The steady state is the fixed point of the step whatever its length. The length is
        ``QUASI_STEADY_STEP_S`` (or shorter where an engine's kind needs it:
        ``QUASI_STEADY_STEP_BY_KIND_S``), the 0.5 s of JSBSim's own ``GetSteadyState``, which is stable for
        propellers of the stock aircraft's size (the c172x: about 20 steps from a neighbouring
        evaluation, against 114 at 0.1 s); where it does not settle within
        ``_QUASI_STEADY_FAST_STEPS`` the march goes on at a fifth of it.
        """
        self.plant.run_ic()
        self._march(trim_status=True)

    def settle_for_flight(self) -> None:
        """The same march with the trim status off, from the evaluated state, before free flight.

        JSBSim runs some engines as another model while its trim status is set: FGTurboProp is in
        its trim phase, which balances the spool and the propeller governor but reports no power
        and leaves the run phase's own states behind, so free flight from the trim would start
        with a transient (the stock pc7 at 80 m/s: the blade angle from 18 to -2.8 deg, 2.7 m/s of
        airspeed lost in 10 s). Marching the engines in their run phase, airframe still frozen,
        lands them on the run phase's equilibrium at the trimmed state (the pc7's thrust moves by
        0.1 %); for a piston engine, which has one model, nothing moves.
        """
        self._march(trim_status=False)

    def _march(self, trim_status: bool) -> None:
        plant = self.plant
        getters, running = self._getters, self._running
        previous = [g() for g in getters]
        last = previous
        calm, steps = 0, 0
        deadline = plant.deadline
        with plant.frozen(trim_status) as step:
            for dt, budget in ((self.step_s, _QUASI_STEADY_FAST_STEPS),
                               (self.step_s / 5, _QUASI_STEADY_STEPS)):
                for _ in range(budget):
                    step(dt)
                    steps += 1
                    if not all(r() for r in running):
                        self.start()
                    now = [g() for g in getters]
                    change = max((abs(a - b) / max(abs(a), 1.0) for a, b in zip(now, previous)),
                                 default=0.0)
                    last = previous
                    previous = now
                    calm = calm + 1 if change <= _QUASI_STEADY_TOLERANCE else 0
                    if calm >= 3:
                        return
                    if steps % 50 == 0 and time.process_time() > deadline:
                        raise PlantError(self._unsettled_message(steps, last, previous)
                                         + " (stopped at the trim's time limit)")
                calm = 0
        raise PlantError(self._unsettled_message(steps, last, previous))

    def _unsettled_message(self, steps: int, before: list, after: list) -> str:
        """Which engine did not settle, what still moved, and what to do."""
        k, worst = 0, (-1.0, 0, "")
        for i, (names, _) in enumerate(self._watched):
            for name in names:
                change = abs(after[k] - before[k]) / max(abs(after[k]), 1.0)
                worst = max(worst, (change, i, name))
                k += 1
        change, i, name = worst
        what = f" ({name} still changes by {change:.1e} per step)" if name else ""
        return (f"engine {i} ({self.kinds[i] if self.kinds else 'none'}): no steady state within "
                f"{steps} frozen-airframe steps{what}; JSBSim's engine does not settle at this state "
                "and these inputs: trim at another airspeed, height or throttle, or fix the throttle "
                "in the target")

    def start(self) -> None:
        """Mixture rich and every engine running."""
        start_engines(self.plant.fdm)


def start_engines(fdm) -> None:
    """Every piston's mixture rich (:data:`PISTON_MIXTURE`) and every engine running."""
    pm = fdm.get_property_manager()
    for i in range(fdm.get_propulsion().get_num_engines()):
        if pm.hasNode(P.mixture_cmd(i)):
            fdm[P.mixture_cmd(i)] = PISTON_MIXTURE
    fdm[P.SET_RUNNING] = -1


def engine_model(plant):
    """The engine treatment of ``plant``'s aircraft (see the module notes): none; one electric
    engine, its propeller speed a state; any other set of engines, marched to their equilibrium."""
    kinds = jsbsim_engine_kinds(plant.session)
    if not kinds:
        return NoEngine(plant)
    if kinds == ["electric_engine"]:
        if not plant.fdm.get_property_manager().hasNode(engine_property(0, "propeller-rpm")):
            raise PlantError(f"unsupported: {plant.aircraft}'s electric engine drives a thruster that is "
                             "not a propeller (no propeller-rpm); uavtools places an electric engine's "
                             "propeller speed, and cannot trim this one")
        return PlacedPropeller(plant)
    return QuasiSteadyEngine(plant, kinds)
