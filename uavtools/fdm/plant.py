"""JSBSim as a function: (state, inputs) -> (state derivatives, outputs), in SI units.

The one evaluation the trim, the linearization and every check share: JSBSim computes everything;
this adapter only converts units and property names (how it imposes a state: :mod:`uavtools.fdm`).
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Optional, Sequence, Union

import jsbsim
import numpy as np

from ..errors import InputError
from ..state import OUTPUT_NAMES, STATE_NAMES
from . import properties as P
from .engines import RUN_PHASE_STEP_S, engine_model
from .errors import MissingPropertyError, PlantError, missing_property
from .initial import canonical_ic_file, initial_condition_of
from .input_properties import PropertyWriter, control_inputs
from .passes import history_matters, settle_passes, solve_alphadot
from .session import DEFAULT_DT_S, DEFAULT_INTEGRATORS, Session, missing_after, open_fdm
from .units import KG_PER_SLUG, KGM2_PER_SLUGFT2, M_PER_FT

#: the longest integration step a plant takes, s (the fastest modes of a small UAV need far less)
MAX_DT_S = 0.1

__all__ = ["Plant", "PlantError", "PlantSpec", "open_plant", "plant_for"]


@dataclass(frozen=True)
class PlantSpec:
    """How to open a plant: picklable, so a worker process can open the same plant once.

    Attributes
    ----------
    aircraft, root, planet, dt_s, fuel_kg, terrain_elevation_m
        The arguments of :func:`open_plant` (``root`` a path as a string, or ``"jsbsim"``).
    aero_parameters, define : tuple of (str, float)
        Its ``aero_parameters`` and ``define`` mappings as pairs.

    Examples
    --------
    >>> spec = open_plant("UltraStick25e").spec
    >>> spec.aircraft, spec.planet, spec.open().input_names[:2]
    ('UltraStick25e', 'flat', ('throttle', 'elevator'))
    """

    aircraft: str
    root: str
    planet: str = "flat"
    aero_parameters: tuple = ()
    dt_s: float = DEFAULT_DT_S
    fuel_kg: Optional[float] = None
    define: tuple = ()
    terrain_elevation_m: float = 0.0

    def open(self) -> "Plant":
        """Open a new plant."""
        return open_plant(self.aircraft, self.root, self.planet, dt_s=self.dt_s,
                          aero_parameters=dict(self.aero_parameters), fuel_kg=self.fuel_kg,
                          define=dict(self.define) or None, terrain_elevation_m=self.terrain_elevation_m)


def open_plant(aircraft: str, root: Union[str, Path, None] = None, planet: str = "flat", *,
               dt_s: float = DEFAULT_DT_S,
               aero_parameters: Optional[Mapping[str, float]] = None,
               fuel_kg: Optional[float] = None,
               define: Optional[Mapping[str, float]] = None,
               terrain_elevation_m: float = 0.0) -> "Plant":
    """Load an aircraft into JSBSim and wrap it as a :class:`Plant`.

    Parameters
    ----------
    aircraft : str
        Aircraft name in ``root``.
    root : str or pathlib.Path, optional
        JSBSim root; default the built-in aircraft (:func:`uavtools.layout.default_root`); ``"jsbsim"`` for the wheel's data.
    planet : {"flat", "wgs84", "fdc"}
        Non-rotating sphere standing in for the UMN flat Earth, or JSBSim's rotating Earth.
    dt_s : float
        JSBSim step, s.
    aero_parameters : mapping, optional
        Runtime parameters of the aerodynamic model to set (see :meth:`Plant.set_aero_parameter`).
    fuel_kg : float, optional
        Fuel on board (see :meth:`Plant.set_fuel_mass_kg`); default the aircraft's load-time fuel.
    define : mapping of str to float, optional
        Values of properties the aircraft reads and neither it nor JSBSim defines (FlightGear's,
        e.g. ``{"/controls/flight/wing-fold": 0.0}``): see :func:`uavtools.fdm.session.open_fdm`.
    terrain_elevation_m : float
        The ground's height above sea level, m; the state ``h`` is the height above it. The
        ``fdc`` planet has no ground (its ``h`` is FDC's H, above sea level) and takes none.

    Returns
    -------
    Plant
        With the flat-Earth origin at the aircraft's ``script_start`` initial condition.

    Examples
    --------
    >>> open_plant("UltraStick25e").state_names[-4:]
    ('Xe', 'Ye', 'Ze', 'engine_speed')
    """
    from ..validate import real_number
    dt_s = real_number("dt_s", dt_s, low=0.0, low_open=True, high=MAX_DT_S, unit="s")
    plant = Plant(open_fdm(aircraft, root=root, planet=planet, dt_s=dt_s, define=define,
                           terrain_elevation_m=terrain_elevation_m))
    for name, value in (aero_parameters or {}).items():
        plant.set_aero_parameter(name, value)
    if fuel_kg is not None:
        plant.set_fuel_mass_kg(fuel_kg)
    return plant


class Plant:
    """The aircraft loaded in ``session`` seen as ``xdot, y = f(x, u)``.

    Parameters
    ----------
    session : Session
        An open FDM (:func:`uavtools.fdm.session.open_fdm`).
    origin_latitude_rad, origin_longitude_rad : float, optional
        Geodetic position of ``Xe = Ye = 0``; default the aircraft's initial condition.

    Attributes
    ----------
    state_names, output_names : tuple of str
        ``STATE_NAMES`` (without ``engine_speed`` for an aircraft with no engine-speed state), ``OUTPUT_NAMES``.
    input_names : tuple of str
        The aircraft's inputs (its registry, :mod:`uavtools.describe.input_registry`).
    registry : ControlRegistry
        The aircraft's inputs, what they drive, their roles and trim defaults.
    inputs : dict of str to ControlInput
        Registry entry and JSBSim properties of every input.
    engine : NoEngine, PlacedPropeller or QuasiSteadyEngine
        How the engines are treated (:mod:`uavtools.fdm.engines`).
    evaluations : int
        Number of :meth:`evaluate` calls so far.

    Examples
    --------
    >>> plant = open_plant("UltraStick25e")
    >>> xdot, y = plant.evaluate([0, 0, 0, 0, 0, 0, 17, 0, 0, 0, 0, -100, 800], plant.input_vector({"throttle": 0.5}))
    >>> plant.output_names[0], round(float(y[0]), 6), xdot.shape
    ('V_s', 17.0, (13,))
    """

    def __init__(self, session: Session, origin_latitude_rad: Optional[float] = None,
                 origin_longitude_rad: Optional[float] = None):
        self.session = session
        self.fdm = session.fdm
        session.activate()
        ic = initial_condition_of(session)
        self.origin_latitude_rad = float(ic["latitude"] if origin_latitude_rad is None
                                         else origin_latitude_rad)
        self.origin_longitude_rad = float(ic["longitude"] if origin_longitude_rad is None
                                          else origin_longitude_rad)
        self._aero_parameter_names = None
        self.registry, self.inputs = control_inputs(session)
        self.input_names = tuple(self.inputs)
        self.output_names = OUTPUT_NAMES
        self.evaluations = 0
        #: ``time.process_time()`` after which an engine march gives up (a trim's time limit)
        self.deadline = math.inf
        self._run_ic_time = None
        self._bind_nodes()
        self._bind_evaluation_switches()
        self.engine = engine_model(self)
        self._has_propeller_speed = self.fdm.get_property_manager().hasNode(P.PROPELLER_RPM)
        self.state_names = STATE_NAMES if self.engine.has_speed_state else STATE_NAMES[:-1]
        self._history_matters = None         # passes.history_matters, probed once (_probe)
        #: the pass through JSBSim's models that ends an evaluation (:mod:`uavtools.fdm.passes`):
        #: a frozen step for engines that run another model at a step of 0, else run_ic
        self._final_pass = (self._run_phase_pass if getattr(self.engine, "needs_run_phase", False)
                            else self.run_ic)

    def __getstate__(self):
        raise TypeError("a Plant holds a live JSBSim FDM and cannot be pickled: send plant.spec and "
                        "open it in the other process with spec.open()")

    # ---------------------------------------------------------------------------------------------
    @property
    def aircraft(self) -> str:
        return self.session.aircraft

    @property
    def planet(self) -> str:
        return self.session.planet

    @property
    def interface(self):
        """The aircraft's :class:`~uavtools.describe.aircraft_interface.AircraftInterface` (None: a stock aircraft)."""
        return self.session.link.interface if self.session.link is not None else None

    @property
    def spec(self) -> PlantSpec:
        """The recipe to open this plant again (with its current runtime aero parameters)."""
        return PlantSpec(self.aircraft, str(self.session.root), self.planet,
                         tuple(self.aero_parameters().items()), self.fdm.get_delta_t(),
                         self.fuel_mass_kg if self.has_fuel else None, self.session.defined,
                         self.session.terrain_elevation_m or 0.0)

    @property
    def mass_kg(self) -> float:
        """The aircraft's mass now, kg."""
        return self.fdm[P.MASS_SLUGS] * KG_PER_SLUG

    @property
    def span_m(self) -> float:
        """Reference wingspan b, m."""
        return self.fdm[P.SPAN_FT] * M_PER_FT

    @property
    def engine_inertia_kgm2(self) -> float:
        """Polar moment of inertia of the propeller and rotor, measured from JSBSim, kg m^2."""
        inertia = getattr(self.engine, "inertia_slugft2", None)
        if inertia is None:
            raise PlantError(f"aircraft: {self.aircraft} has no engine-speed state")
        return inertia * KGM2_PER_SLUGFT2

    def engine_speed_rad_s(self) -> float:
        """Current propeller speed of engine 0 in JSBSim, rad/s (0 without an engine or a propeller)."""
        if not self.fdm.get_propulsion().get_num_engines() or not self._has_propeller_speed:
            return 0.0
        return self.fdm[P.PROPELLER_RPM] * math.pi / 30.0

    def surface_positions(self) -> dict[str, float]:
        """Surface positions JSBSim reports for the inputs last applied, rad (uavtools aircraft)."""
        link = self.session.link
        if link is None:
            return _standard_surface_positions(self.fdm)
        return {name: self.fdm[prop] for name, prop in link.surface_positions.items()}

    def log_columns(self) -> list[tuple[str, str, float]]:
        """``(column, JSBSim property, factor to SI)`` of what a JSBSim script of this aircraft
        logs besides the flight state: each surface position (rad), the throttle after its
        saturation, the propeller speed (rpm)."""
        link = self.session.link
        columns = [(f"{name}_pos_rad", prop, 1.0) for name, prop in
                   (link.surface_positions.items() if link is not None else ())]
        if link is not None and link.throttle_position:
            columns.append(("throttle_pos", link.throttle_position, 1.0))
        if self.engine.has_speed_state:
            columns.append(("engine_speed_rpm", P.PROPELLER_RPM, 1.0))
        return columns

    def aero_parameters(self) -> dict[str, float]:
        """The runtime parameters of the aircraft's aerodynamic model and their values.

        Returns
        -------
        dict
            ``{name: value}``, e.g. FASER's ``AsymmetryOn``, ``J_input``, ``J_from_propeller``
            (empty for aircraft without any).
        """
        if self._aero_parameter_names is None:   # fixed by the aircraft: looked up once
            prefix = P.parameter("")
            self._aero_parameter_names = [entry.split(" ")[0][len(prefix):]
                                          for entry in self.fdm.get_property_catalog()
                                          if entry.startswith(prefix)]
        return {name: self.fdm[P.parameter(name)] for name in self._aero_parameter_names}

    def set_aero_parameter(self, name: str, value: float) -> None:
        """Set a runtime parameter of the aerodynamic model (it stays set for later evaluations).

        Parameters
        ----------
        name : str
            One of :meth:`aero_parameters`.
        value : float
            The new value.

        Raises
        ------
        InputError
            If the aircraft has no such parameter or the value is not a finite number.
        """
        known = self.aero_parameters()
        if name not in known:
            raise InputError(f"{self.aircraft} has no such runtime "
                             f"parameter; it has: {', '.join(known) or '(none)'}", field=f"aero parameter {name!r}")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise InputError(f"value must be a finite number, got {value!r}", field=f"aero parameter {name!r}")
        self.fdm[P.parameter(name)] = float(value)

    def input_vector(self, values: Mapping[str, float]) -> np.ndarray:
        """Inputs in ``input_names`` order (missing ones 0)."""
        return np.array([float(values.get(n, 0.0)) for n in self.input_names])

    # ---------------------------------------------------------------------------------------------
    def evaluate(self, x: Sequence[float], u: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        """State derivatives and outputs at state ``x`` with inputs ``u`` (nothing is integrated).

        Parameters
        ----------
        x : sequence of float
            State in ``state_names`` order, SI.
        u : sequence of float
            Inputs in ``input_names`` order.

        Returns
        -------
        xdot : numpy.ndarray
            Derivatives of ``x`` (``Xedot..Zedot`` are the NED velocity), SI.
        y : numpy.ndarray
            Outputs in ``output_names`` order, SI.
        """
        xdot, y = self.evaluate_lists(x, u)
        return np.array(xdot), np.array(y)

    def evaluate_lists(self, x: Sequence[float], u: Sequence[float]) -> tuple[list, list]:
        """:meth:`evaluate` returning lists of floats (for a solver on plain lists: no numpy call per evaluation)."""
        self.session.activate()
        if self._history_matters is None:
            self._probe()
        self.evaluations += 1
        self._write_airframe(x)
        self.write_inputs(u)
        self.engine.impose(x, u)
        if self._set_alphadot is not None:
            solve_alphadot(self)
        elif self._history_matters:
            settle_passes(self, self._final_pass)
        else:
            self._final_pass()
        return self._derivatives(), self._outputs()

    def _run_phase_pass(self) -> None:
        """A frozen step of ``RUN_PHASE_STEP_S`` (trim status set): the engines in the phase they
        fly in (:data:`~uavtools.fdm.engines.RUN_PHASE_KINDS`), nothing else moved."""
        with self.frozen() as step:
            step(RUN_PHASE_STEP_S)

    @property
    def rates_from_last_run(self) -> bool:
        """Whether the aircraft's forces depend on the accelerations of JSBSim's previous pass
        (:func:`~uavtools.fdm.passes.history_matters`; probed once)."""
        if self._history_matters is None:
            self.session.activate()
            self._probe()
        return self._history_matters

    def _probe(self) -> None:
        """What this aircraft's evaluations need, found once (:func:`~uavtools.fdm.passes.history_matters`, the
        engines' own probe): at the first :meth:`reset` (which then clears what the probes ran)
        or, without one, at the first evaluation."""
        self._history_matters = history_matters(self)
        probe = getattr(self.engine, "probe", None)
        if probe is not None:
            probe()

    # --- aircraft configuration: fuel, alphadot ----------------------------------------------------
    def _bind_evaluation_switches(self) -> None:
        """An aircraft with fuel holds it (no burn while evaluating), one with alphadot terms has
        them take the evaluation's alphadot: both switched to free flight by :meth:`free_flight`."""
        pm = self.fdm.get_property_manager()
        self.has_fuel = pm.hasNode(P.FUEL_HOLD)
        self._set_alphadot = None
        if self.has_fuel:
            self.fdm[P.FUEL_HOLD] = 1.0
        if pm.hasNode(P.ALPHADOT_EXTERNAL):
            self.fdm[P.ALPHADOT_EXTERNAL] = 1.0
            self._set_alphadot = pm.get_node(P.ALPHADOT_SET_RAD_S, True).set_double_value
            self._aero_uw = tuple(pm.get_node(P.AERO_VELOCITY_FPS[i], True).get_double_value
                                  for i in (0, 2))
            self._accel_uw = tuple(pm.get_node(P.BODY_ACCEL_FPS2[i], True).get_double_value
                                   for i in (0, 2))

    @property
    def fuel_mass_kg(self) -> float:
        """Fuel on board, kg (0 for an aircraft without fuel)."""
        return self.fdm[P.FUEL_MASS_KG] if self.has_fuel else 0.0

    @property
    def fuel_capacity_kg(self) -> float:
        """Fuel capacity, kg (0 for an aircraft without fuel)."""
        interface = self.interface
        return float(getattr(interface, "fuel_capacity_kg", 0.0) or 0.0) if interface else 0.0

    def set_fuel_mass_kg(self, fuel_kg: float) -> None:
        """Set the fuel on board: the mass, CG and inertia follow it (the description's
        interpolation between empty and full), and it stays there for every evaluation.

        Parameters
        ----------
        fuel_kg : float
            0 .. the aircraft's fuel capacity.

        Raises
        ------
        InputError
            For an aircraft without fuel, or a value outside 0..capacity.
        """
        if not self.has_fuel:
            raise InputError(f"{self.aircraft} carries no fuel (no mass_properties.fuel in "
                             "its description)", field="fuel")
        capacity = self.fuel_capacity_kg
        if (isinstance(fuel_kg, bool) or not isinstance(fuel_kg, (int, float))
                or not math.isfinite(fuel_kg) or not 0.0 <= fuel_kg <= capacity):
            raise InputError(f"must be a mass in 0..{capacity:g} kg (the capacity of "
                             f"{self.aircraft}), got {fuel_kg!r}", field="fuel")
        self.fdm[P.FUEL_INITIAL_KG] = float(fuel_kg)
        self.run_ic()

    @contextlib.contextmanager
    def free_flight(self):
        """While JSBSim flies freely (a simulation): the fuel burns and the alphadot terms use
        JSBSim's own alphadot. Restored to the evaluation's hold at the end."""
        f = self.fdm
        try:
            if self.has_fuel:
                f[P.FUEL_HOLD] = 0.0
            if self._set_alphadot is not None:
                f[P.ALPHADOT_EXTERNAL] = 0.0
            self.engine.settle_for_flight()
            yield self
        finally:
            if self.has_fuel:
                f[P.FUEL_HOLD] = 1.0
            if self._set_alphadot is not None:
                f[P.ALPHADOT_EXTERNAL] = 1.0

    def apply(self, x: Sequence[float], u: Sequence[float]) -> None:
        """Leave the FDM at a state with its inputs (also in ``ic/*``), ready to run from.

        An electric engine's propeller is first taken to exactly 0 rpm (FGPropeller clamps there),
        so that the same (x, u) always gives the same bits, whatever ran on this plant before.

        Parameters
        ----------
        x : sequence of float
            State in ``state_names`` order, SI.
        u : sequence of float
            Inputs in ``input_names`` order.
        """
        self.session.activate()
        self.engine.reset(u)
        self.evaluate(x, u)

    def reset(self) -> None:
        """Forget everything that ran on this plant: what is evaluated or flown next gives the same bits as on a freshly
        opened plant.

        JSBSim keeps history between calls. Its initial-condition object converts each new ``ic/`` value from the
        position, attitude and velocity it holds (a latitude over the previous height, an Euler angle through the
        previous quaternion, a body velocity through the previous attitude), so the same values land some ulps apart
        after different predecessors; its models keep filter, actuator, engine and fuel states; a run leaves its wind.
        This restores JSBSim's models to their load-time state (``ResetToInitialConditions`` without its ``RunIC``),
        starts the initial condition from one fixed point (a ``load`` of :data:`uavtools.fdm.initial.CANONICAL_IC_XML`:
        position, attitude, velocity and rates), zeroes wind, gust and turbulence rates, keeps the fuel as set, the
        runtime aero parameters and this plant's evaluation switches, starts the engine and stops its propeller.
        :func:`uavtools.trim`, :func:`uavtools.linearize` and :func:`uavtools.simulate` call it before they start (about
        0.1 ms).
        """
        f = self.fdm
        self.session.activate()
        if self._history_matters is None:
            self._probe()
        fuel_kg = f[P.FUEL_INITIAL_KG] if self.has_fuel else None     # as set, not as burned
        parameters = self.aero_parameters()
        f.reset_to_initial_conditions(_RESET_WITHOUT_RUN_IC)
        for name, value in parameters.items():
            f[P.parameter(name)] = value
        if not f.get_ic().load(canonical_ic_file(), False):
            raise PlantError("JSBSim could not load the canonical initial condition")
        pm = f.get_property_manager()
        for prop in P.WIND_NED_FPS + P.GUST_NED_FPS + tuple(P.TURBULENCE_RATE_RAD_S.values()):
            if pm.hasNode(prop):
                f[prop] = 0.0
        f[P.IC["wind_speed_fps"]] = 0.0
        if self.has_fuel:
            f[P.FUEL_HOLD] = 1.0
            f[P.FUEL_INITIAL_KG] = fuel_kg
        if self._set_alphadot is not None:
            f[P.ALPHADOT_EXTERNAL] = 1.0
            self._set_alphadot(0.0)
        self._run_ic_time = None
        rest = self.input_vector({})
        self.write_inputs(rest)
        self.run_ic()
        self.engine.restart(rest)

    def set_integration(self, dt_s: float) -> None:
        """Integrate at step ``dt_s`` with :data:`~uavtools.fdm.session.DEFAULT_INTEGRATORS` (Adams-Bashforth 2)."""
        f = self.fdm
        f.set_dt(dt_s)
        for name, value in DEFAULT_INTEGRATORS.items():
            f[name] = value

    def stream_flightgear(self, host: str = "127.0.0.1", port: int = 5550, rate_hz: float = 50.0) -> None:
        """Send JSBSim's FlightGear native-FDM (FGNetFDM, UDP) output to ``host:port`` at
        ``rate_hz`` of simulated time from now on (:meth:`stop_output` stops it).

        Parameters
        ----------
        host : str
            Where FlightGear listens (``--native-fdm=socket,in,RATE,,PORT,udp``).
        port : int
            Its UDP port.
        rate_hz : float
            Packets per second of simulated time.
        """
        from .outputs import stream_flightgear
        stream_flightgear(self.fdm, host, port, rate_hz)

    def stop_output(self) -> None:
        """Stop JSBSim's outputs (the FlightGear stream)."""
        self.fdm.disable_output()

    # --- JSBSim calls the engine treatments share ---------------------------------------------------
    def _bind_nodes(self) -> None:
        """The property nodes an evaluation reads and writes, looked up once: a node's own setter
        or getter costs a fifth of ``fdm[name]``, which finds the node by its path every time."""
        pm = self.fdm.get_property_manager()

        def node(prop):
            return pm.get_node(prop, True)

        height = self.session.height_ic_key                 # above the ground, or sea level
        self._ic_setters = [node(P.IC[height if k == "height_agl_ft" else k]).set_double_value
                            for k in _IC_AIRFRAME_KEYS]
        self._input_writer = PropertyWriter(pm, list(self.inputs.values()))
        self._integrator_nodes = [node(n) for n in P.INTEGRATORS]
        self._fuel_freeze_node = pm.get_node(P.FUEL_FREEZE) if pm.hasNode(P.FUEL_FREEZE) else None
        self._derivative_getters = ([node(n).get_double_value for n in P.EULER_RATES_RAD_S + P.ANGULAR_ACCEL_RAD_S2],
                                    [node(n).get_double_value for n in P.BODY_ACCEL_FPS2 + P.VELOCITY_NED_FPS])
        self._output_getters = [node(n).get_double_value for n in
                                (P.AIRSPEED_FPS, P.BETA_RAD, P.ALPHA_RAD, self.session.height_property, *P.ATTITUDE_RAD,
                                 *P.BODY_RATES_RAD_S, P.GAMMA_RAD, *P.TOTAL_FORCE_LBS, P.MASS_SLUGS)]

    def write_inputs(self, u) -> None:
        """Write inputs (``input_names`` order) to their properties (summed where several write
        one: :class:`~uavtools.fdm.input_properties.PropertyWriter`)."""
        self._input_writer.write(u.tolist() if isinstance(u, np.ndarray) else u)

    def rewrite_inputs(self) -> None:
        """Write the last inputs again: JSBSim's engine start (``set-running``) sets every throttle command to 1."""
        self._input_writer.rewrite()

    def write_input(self, k: int, value: float) -> None:
        """Write input number ``k`` (``input_names`` order) to its properties."""
        self._input_writer.write_one(k, value)

    def run_ic(self) -> None:
        """``run_ic()`` with the trim status set (actuators pass-through, nothing integrated)."""
        f = self.fdm
        self._run_ic_time = None
        f.set_trim_status(True)
        try:
            with self.jsbsim_errors():
                if not f.run_ic():
                    raise PlantError("JSBSim's run_ic() failed")
        finally:
            f.set_trim_status(False)
        self._run_ic_time = f.get_sim_time()

    @contextlib.contextmanager
    def jsbsim_errors(self):
        """JSBSim's own exceptions as uavtools errors: a property the aircraft reads and nobody
        defines (a FlightGear property) is a :class:`~uavtools.fdm.errors.MissingPropertyError`
        naming it; any other is a :class:`PlantError` with JSBSim's message on one line."""
        try:
            yield
        except jsbsim.BaseError as exc:
            prop = missing_property(exc)
            if prop is not None:
                raise MissingPropertyError(self.aircraft, prop, missing_after(self.session, prop)) from None
            raise PlantError(f"JSBSim: {' '.join(str(exc).split())}") from None

    def holds_run_ic(self) -> bool:
        """Whether JSBSim's last pass through its models was this plant's last :meth:`run_ic`
        (no step since: neither a frozen step, which clears it, nor a run, which moves the time)."""
        return self._run_ic_time is not None and self.fdm.get_sim_time() == self._run_ic_time

    @contextlib.contextmanager
    def frozen(self, trim_status: bool = True):
        """Airframe integrators off and the trim status set (``trim_status``) for a series of frozen
        steps; yields ``step(dt_s)`` (one JSBSim step of that length: only the engine moves). The
        integrators, the status and the step are restored at the end."""
        f = self.fdm
        self._run_ic_time = None
        nodes = self._integrator_nodes
        saved = [n.get_double_value() for n in nodes]
        dt_saved = f.get_delta_t()
        for n in nodes:
            n.set_double_value(0.0)
        # no fuel burns while only the engines move (a stock aircraft's march before free flight,
        # with the trim status off, burned 14 lb of the pc7's fuel)
        freeze = self._fuel_freeze_node
        frozen_fuel = freeze.get_double_value() if freeze is not None else None
        if freeze is not None:
            freeze.set_double_value(1.0)
        f.set_trim_status(trim_status)
        set_dt, run = f.set_dt, f.run

        def step(dt_s: float) -> None:
            set_dt(dt_s)
            run()
        try:
            with self.jsbsim_errors():
                yield step
        finally:
            f.set_trim_status(False)
            f.set_dt(dt_saved)
            for n, value in zip(nodes, saved):
                n.set_double_value(value)
            if freeze is not None:
                freeze.set_double_value(frozen_fuel)

    def frozen_step(self, dt_s: float) -> None:
        """One JSBSim step of ``dt_s`` with the airframe frozen: only the engine moves."""
        with self.frozen() as step:
            step(dt_s)

    # ---------------------------------------------------------------------------------------------
    def _write_airframe(self, x) -> None:
        phi, theta, psi, p, q, r, u, v, w, north, east, down = (x.tolist() if isinstance(x, np.ndarray)
                                                                 else list(map(float, x)))[:12]
        h = -down
        lat, lon = self.geodetic(north, east, h)
        # in _IC_AIRFRAME_KEYS order
        for setter, value in zip(self._ic_setters, (lat, lon, h / M_PER_FT, phi, theta, psi, u / M_PER_FT,
                                                    v / M_PER_FT, w / M_PER_FT, p, q, r)):
            setter(value)

    def geodetic(self, north_m: float, east_m: float, h_m: float) -> tuple[float, float]:
        """Latitude and longitude of a point ``north_m``, ``east_m`` from the origin (the planet's
        radii of curvature at the origin latitude, plus the height)."""
        lat0 = self.origin_latitude_rad
        if north_m == 0.0 and east_m == 0.0:
            return lat0, self.origin_longitude_rad
        meridian, normal = self.session.planet_model.radii_of_curvature(lat0, h_m)
        return lat0 + north_m / meridian, self.origin_longitude_rad + east_m / (normal * math.cos(lat0))

    def local_position(self, latitude_rad, longitude_rad, h_m):
        """North and east of the origin, m: the inverse of :meth:`geodetic` (arrays work too)."""
        meridian, normal = self.session.planet_model.radii_of_curvature(self.origin_latitude_rad, h_m)
        return ((latitude_rad - self.origin_latitude_rad) * meridian,
                (longitude_rad - self.origin_longitude_rad) * normal * math.cos(self.origin_latitude_rad))

    def _derivatives(self) -> list:
        angular, linear = self._derivative_getters
        values = [g() for g in angular]
        values += [g() * M_PER_FT for g in linear]
        if self.engine.has_speed_state:
            values.append(self.engine.speed_derivative())
        return values

    def _outputs(self) -> list:
        V, beta, alpha, h, phi, theta, psi, p, q, r, gamma, fx, fy, fz, mass = (g() for g in self._output_getters)
        # specific force in JSBSim's own units (lbf / slug = ft/s^2), converted once: JSBSim's slug
        # (32.174049 lbm) is 1.4e-8 off lbf s^2/ft, so N / kg would be 1.4e-8 off its dynamics
        scale = M_PER_FT / mass
        return [V * M_PER_FT, beta, alpha, h * M_PER_FT, phi, theta, psi, p, q, r, gamma,
                fx * scale, fy * scale, fz * scale]


#: ``reset_to_initial_conditions`` mode: bit 2, leave the ``RunIC`` to the caller
_RESET_WITHOUT_RUN_IC = 2
#: the initial-condition properties an evaluation writes, in :meth:`Plant._write_airframe` order
_IC_AIRFRAME_KEYS = ("latitude_rad", "longitude_rad", "height_agl_ft", "phi_rad", "theta_rad", "psi_rad",
                     "u_fps", "v_fps", "w_fps", "p_rad_s", "q_rad_s", "r_rad_s")


def _standard_surface_positions(fdm) -> dict[str, float]:
    """The standard surface positions a stock JSBSim aircraft has, rad."""
    pm = fdm.get_property_manager()
    out = {}
    for surface in ("elevator", "rudder", "l_aileron", "r_aileron", "l_flap", "r_flap"):
        prop = P.surface_position_rad(surface)
        if pm.hasNode(prop):
            out[surface] = fdm[prop]
    return out


def plant_for(aircraft: Union[str, Session, Plant], root=None, planet: str = "flat") -> Plant:
    """``aircraft`` itself if it is a plant; a plant on an open session; else a newly opened one.

    Parameters
    ----------
    aircraft : str, Session or Plant
    root, planet
        As for :func:`open_plant`, when ``aircraft`` is a name.

    Returns
    -------
    Plant
    """
    if isinstance(aircraft, Plant):
        return aircraft
    if isinstance(aircraft, Session):
        return Plant(aircraft)
    if not isinstance(aircraft, str):
        raise InputError(f"must be an aircraft name (str), a Plant or a Session, not "
                         f"{type(aircraft).__name__} {aircraft!r:.40}", field="aircraft")
    return open_plant(aircraft, root, planet)
