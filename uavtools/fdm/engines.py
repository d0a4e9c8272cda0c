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
  to a negative step, so every evaluation brings all engines together, airframe frozen, to their
  equilibrium at the evaluated state and inputs (JSBSim's own ``GetSteadyState`` where it settles,
  else frozen steps of the whole aircraft), and the state vector has no engine speed: the
  frozen-airframe spin-up of the JSBSim notes, run to convergence. An engine that does not settle
  is named in the error with its kind. Turbines and turboprops are evaluated in the phase they fly
  in (``RUN_PHASE_KINDS``).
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
_QUASI_STEADY_STEPS = 20000
#: calm (the march): a relative change per step of at most this, three steps in a row
_MARCH_TOLERANCE = 1e-14
#: an overshooting step (see ``_march``): this many sign flips in a row of the largest change,
#: each above ``_OVERSHOOT_CHANGE`` (not rounding), end the long steps early
_OVERSHOOT_FLIPS = 6
_OVERSHOOT_CHANGE = 1e-9
#: settled by JSBSim's march: what it leaves moves by at most this (relative) when it runs again. A
#: turbine's thrust at its fixed point still moves by rounding (the T37: +-1.1e-13 relative)
_QUASI_STEADY_TOLERANCE = 1e-12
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
#: kinds whose JSBSim class runs another model when the step is 0 (``run_ic``): FGTurbine and
#: FGTurboProp choose their trim phase by ``in.TotalDeltaT == 0``, not by the trim status. The trim
#: phase gives a turboprop's propeller no power (so no reaction torque: the pc7 rolls at -0.6
#: rad/s^2 in flight from a trim that balanced without it) and takes a jet's bleed off before its
#: afterburner share (the T38 has 24.6 lbf less thrust per engine than in flight). For these the
#: evaluation's last pass is a frozen step of ``RUN_PHASE_STEP_S``, which runs them as they fly
RUN_PHASE_KINDS = frozenset({"turbine_engine", "turboprop_engine"})
RUN_PHASE_STEP_S = 1e-6
#: JSBSim's own engine march (``FGPropulsion::GetSteadyState``) is asked at most this many times per
#: evaluation before the frozen-airframe march takes over
_JSBSIM_MARCHES = 2
#: the probe for systems in the engines' loop: frozen steps, and the relative change that counts
_CONTROL_PROBE_STEPS = 4
_CONTROL_PROBE_CHANGE = 1e-9
#: engine starts in one march before an engine that keeps stopping is reported
_RESTARTS = 3
#: a propeller at its steady state absorbs its engine's power to this (relative)
_POWER_BALANCE = 1e-9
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
        #: the engines with a running flag, and its getters
        self._running_engines = [i for i, kind in enumerate(self.kinds)
                                 if kind in RUNNING_KINDS or kind == "unknown"]
        self._running = [pm.get_node(engine_property(i, "set-running"), True).get_double_value
                         for i in self._running_engines]
        #: the march's step: the shortest any of the engines needs
        self.step_s = min([QUASI_STEADY_STEP_S] + [QUASI_STEADY_STEP_BY_KIND_S[k] for k in self.kinds
                                                   if k in QUASI_STEADY_STEP_BY_KIND_S])
        #: JSBSim's own engine march (FGPropulsion::GetSteadyState: each engine alone, 0.5 s steps,
        #: no other model run), used where the march's step is that one and no engine is a
        #: turboprop (whose governor it does not settle)
        self._steady_state = (plant.fdm.get_propulsion().get_steady_state
                              if self.step_s == QUASI_STEADY_STEP_S
                              and "turboprop_engine" not in self.kinds else None)
        #: whether the evaluation's last pass must be a step (dt > 0): see RUN_PHASE_KINDS
        self.needs_run_phase = any(k in RUN_PHASE_KINDS for k in self.kinds)
        #: whether the aircraft's systems are part of its engines' equilibrium
        #: (:meth:`probe`; None until probed)
        self.controls_in_engine_loop = None
        #: evaluations settled by JSBSim's engine march alone, and those that needed frozen steps
        #: (diagnostics)
        self.settled_by_jsbsim = self.settled_by_steps = 0
        #: per propeller engine that reports its power in the trim status (not FGTurboProp, whose
        #: trim phase reports none): the engine's power and the propeller's, ft lbf/s
        self._power_balance = [
            (pm.get_node(engine_property(i, "power-hp")).get_double_value,
             pm.get_node(engine_property(i, "propeller-power-ftlbps")).get_double_value)
            for i, kind in enumerate(self.kinds) if kind != "turboprop_engine"
            and all(pm.hasNode(engine_property(i, name))
                    for name in ("power-hp", "propeller-power-ftlbps"))]
        self.start()

    def restart(self, u) -> None:
        self.start()

    def impose(self, x, u) -> None:
        """Frozen-airframe steps until every engine's speeds, power and thrust stop changing.

        The steady state is the fixed point of the step whatever its length. The length is
        ``QUASI_STEADY_STEP_S`` (or shorter where an engine's kind needs it:
        ``QUASI_STEADY_STEP_BY_KIND_S``), the 0.5 s of JSBSim's own ``GetSteadyState``, which is stable for
        propellers of the stock aircraft's size (the c172x: about 20 steps from a neighbouring
        evaluation, against 114 at 0.1 s), and shortened where it overshoots (:meth:`_march`).

        Where that step is JSBSim's own, ``FGPropulsion::GetSteadyState`` goes first: it runs each
        engine's ``Calculate`` alone (0.2 us a step against 11 us for a whole frozen JSBSim step),
        so nothing else moves, while a frozen JSBSim step also runs the flight controls with its
        length, and their integrators (the f16's PIDs) integrate it. It stops at a thrust change
        of 1e-4 lbf held for 120 steps, so it is asked again until it moves nothing (the
        settling test's tolerance); where it still moves after ``_JSBSIM_MARCHES`` (an engine
        that overshoots at 0.5 s, as the c172x near full throttle), the frozen-airframe march
        finishes it.
        """
        plant = self.plant
        plant.run_ic()
        if self._steady_state is not None and self.controls_in_engine_loop is not True:
            getters = self._getters
            with plant.jsbsim_errors():
                for _ in range(_JSBSIM_MARCHES):
                    before = [g() for g in getters]
                    self._steady_state()
                    if (_largest_change([g() for g in getters], before) <= _QUASI_STEADY_TOLERANCE
                            and self._propellers_balanced()):
                        self.settled_by_jsbsim += 1
                        return
        self.settled_by_steps += 1
        self._march(trim_status=True, shortened=self._steady_state is not None)

    def probe(self) -> None:
        """Whether the aircraft's systems move its engines away from JSBSim's own steady state
        (:attr:`controls_in_engine_loop`).

        JSBSim's march runs the engines alone. An aircraft whose systems close a loop around an
        engine (the Short_S23's boost control integrates the manifold-pressure error into the
        throttle position) has its engine equilibrium only with those systems running: probed
        once (:meth:`Plant._probe`), at the plant's state with half throttle, by frozen steps of
        the whole aircraft after JSBSim's march; where they move the engines, every evaluation
        marches the whole aircraft."""
        if self._steady_state is None:
            self.controls_in_engine_loop = True
            return
        plant = self.plant
        plant.write_inputs(plant.input_vector({plant.registry.by_role("thrust"): 0.5}))
        plant.run_ic()
        getters = self._getters
        with plant.jsbsim_errors():
            for _ in range(_JSBSIM_MARCHES):
                self._steady_state()
        before = [g() for g in getters]
        with plant.frozen() as step:
            for _ in range(_CONTROL_PROBE_STEPS):
                step(self.step_s)
        self.controls_in_engine_loop = _largest_change([g() for g in getters], before) > _CONTROL_PROBE_CHANGE

    def _propellers_balanced(self) -> bool:
        """Whether every propeller absorbs the power its engine gives (``_POWER_BALANCE`` relative).

        JSBSim's march runs an even number of steps when it does not settle, so an engine caught
        in a two-step cycle (a step too long for it) shows the same values after each march; its
        propeller then speeds up and slows down in turn, out of balance by percent."""
        for engine_hp, propeller_ftlbps in self._power_balance:
            given = engine_hp() * _FTLBF_PER_HP_S
            if abs(given - propeller_ftlbps()) > _POWER_BALANCE * max(abs(given), 1.0):
                return False
        return True

    def settle_for_flight(self) -> None:
        """The same march with the trim status off, from the evaluated state, before free flight.

        The evaluation left the engines at their equilibrium in the phase they fly in (see
        ``RUN_PHASE_KINDS``: FGTurbine and FGTurboProp choose their trim model by a step of 0, not
        by the trim status); this march, with the systems as they run in flight (actuators no
        longer passed through), checks that they stay there and finishes what moves: at a
        converged trim nothing does. The fuel is frozen meanwhile (:meth:`Plant.frozen`).
        """
        self._march(trim_status=False)

    def _march(self, trim_status: bool, shortened: bool = False) -> None:
        """Frozen steps until the watched quantities are calm (see :meth:`impose`).

        A step too long for an engine at this state makes the march overshoot: the largest change
        flips sign from step to step without dying out (the c172x near full throttle swings 5 lbf
        of thrust between two values for ever at 0.5 s). At the end of its budget the march goes
        on at a fifth of the step. ``shortened`` (where JSBSim's own march serves the aircraft: after
        it overshot at 0.5 s, or for an aircraft whose systems take part in the engines' loop,
        :meth:`probe`) starts at 0.6 of the step, then 0.36, and moves on after ``_OVERSHOOT_FLIPS``
        such flips in a row (the c172x's swing settles in 89 steps at 0.3 s, 280 at 0.1 s); a
        turboprop's governor swings on its way to settling, so its march keeps the long step.
        """
        plant = self.plant
        getters, running = self._getters, self._running
        previous = [g() for g in getters]
        last = previous
        calm, steps, restarts = 0, 0, 0
        deadline = plant.deadline
        with plant.frozen(trim_status) as step:
            first = self.step_s
            levels = ((first, _QUASI_STEADY_FAST_STEPS), (first / 5, _QUASI_STEADY_STEPS))
            if shortened:
                levels = ((0.6 * first, _QUASI_STEADY_FAST_STEPS),
                          (0.36 * first, _QUASI_STEADY_FAST_STEPS)) + levels[1:]
            for dt, budget in levels:
                flips, dominant = 0, (0, 0.0)
                for _ in range(budget):
                    step(dt)
                    steps += 1
                    if not all(r() for r in running):
                        restarts += 1
                        if restarts > _RESTARTS:
                            raise PlantError(self._stopped_message())
                        self.start()
                        plant.rewrite_inputs()       # the start set every throttle to 1
                    now = [g() for g in getters]
                    change, k = max(((abs(a - b) / max(abs(a), 1.0), j)
                                     for j, (a, b) in enumerate(zip(now, previous))),
                                    default=(0.0, 0))
                    signed = now[k] - previous[k] if now else 0.0
                    last = previous
                    previous = now
                    calm = calm + 1 if change <= _MARCH_TOLERANCE else 0
                    if calm >= 3:
                        return
                    flipped = (change > _OVERSHOOT_CHANGE and dominant[0] == k
                               and signed * dominant[1] < 0.0)
                    flips = flips + 1 if flipped else 0
                    dominant = (k, signed)
                    if time.process_time() > deadline:
                        raise PlantError(self._unsettled_message(steps, last, previous)
                                         + " (stopped at the trim's time limit)")
                    if shortened and flips >= _OVERSHOOT_FLIPS and budget != _QUASI_STEADY_STEPS:
                        break
                calm = 0
        raise PlantError(self._unsettled_message(steps, last, previous))

    def _stopped_message(self) -> str:
        """Which engines stop again after JSBSim started them, and what to do."""
        stopped = [i for i, running in zip(self._running_engines, self._running) if not running()]
        names = ", ".join(f"engine {i} ({self.kinds[i]})" for i in stopped) or "an engine"
        return (f"{names}: stops at this state and these inputs each time JSBSim starts it "
                f"({_RESTARTS} starts); trim at another airspeed, height or throttle")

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


def _largest_change(now: list, before: list) -> float:
    """The largest relative change from ``before`` to ``now`` (relative to 1 for values below 1)."""
    return max((abs(a - b) / max(abs(a), 1.0) for a, b in zip(now, before)), default=0.0)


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
