"""JSBSim as a function: (state, inputs) -> (state derivatives, outputs), in SI units.

This is the one evaluation the trim, the linearization and every check share. JSBSim computes
everything; this adapter only converts units and property names.

How a state is imposed (see ``../shared/notes/jsbsim-1.3.3-facts.md``): the airframe state goes in
through ``ic/*`` and ``run_ic()`` with the trim status set, which makes actuators pass-through and
integrates nothing. The propeller speed is not settable in JSBSim and persists across ``run_ic()``, so
it is *placed* exactly: with the airframe integrators switched off (the airframe is frozen) one JSBSim
step of a chosen length ``dt`` is taken, during which FGPropeller advances its speed by the explicit
Euler step ``dOmega = Q_excess / I_prop * dt``. ``Q_excess`` (engine power minus the power the
propeller absorbs, over Omega) is read from JSBSim before the step, so ``dt`` follows from the wanted
``dOmega`` (negative ``dt`` lowers the speed). Repeating once or twice lands on the wanted speed to
within a few units in the last place. The propeller's polar inertia ``I_prop`` is measured the same
way, once, from one such step.

The engine-speed derivative is JSBSim's own ``Q_excess / I_prop``: the quantity FGPropeller
integrates.

Engines uavtools did not build (the piston engine of the stock ``c172x``) hold further lagged states
that cannot be set either (FGPiston's manifold pressure, 1 s lag) and do not respond to a negative
step. For those the plant treats the engine as **quasi-steady**: every evaluation marches the engine
alone, airframe frozen, to its equilibrium at the evaluated state and inputs, and the state vector
has no engine speed. This is the frozen-airframe spin-up of the JSBSim notes, run to convergence.
"""

from __future__ import annotations

import math
from typing import Mapping, Optional, Sequence

import numpy as np

from ..state import OUTPUT_NAMES, STATE_NAMES
from . import properties as P
from .controls import PISTON_MIXTURE, ControlInput, control_inputs, is_uavtools_aircraft
from ..generate.planet import SPHERE_RADIUS_M
from .session import Session
from .units import KG_PER_SLUG, KGM2_PER_SLUGFT2, M_PER_FT, N_PER_LBF

__all__ = ["Plant", "PlantError", "WGS84_A_M", "WGS84_F"]

WGS84_A_M = 6378137.0
WGS84_F = 1.0 / 298.257223563
_E2 = WGS84_F * (2.0 - WGS84_F)
_RPM_PER_RAD_S = 30.0 / math.pi
_FTLBF_PER_HP_S = 550.0            # FGEngine hands the thruster HP * 550 ft lbf/s
_OMEGA_FLOOR_RAD_S = 0.01          # FGPropeller divides by 1.0 below this speed
#: placing the propeller speed: relative tolerance (about 2 units in the last place) and step budget.
#: One step lands exactly for an electric engine; a piston engine's power moves a little within the
#: step (its manifold-pressure lag), so it needs a few more (error x ~1e-3 per step).
_PLACEMENT_TOLERANCE = 4.5e-16
_PLACEMENT_STEPS = 12
#: quasi-steady engines: frozen-airframe step, and the settling test (relative change of speed and
#: power per step, held for a few steps in a row), within a step budget
QUASI_STEADY_STEP_S = 0.1
_QUASI_STEADY_TOLERANCE = 1e-14
_QUASI_STEADY_STEPS = 20000


class PlantError(RuntimeError):
    """The state or inputs cannot be imposed on the JSBSim model."""


class Plant:
    """The aircraft loaded in ``session`` seen as ``xdot, y = f(x, u)``.

    Parameters
    ----------
    session : Session
        An open FDM (:func:`uavtools.fdm.session.open_fdm`).
    origin_latitude_rad, origin_longitude_rad : float
        Geodetic position of ``Xe = Ye = 0``.

    Attributes
    ----------
    state_names : tuple of str
        ``STATE_NAMES``, without ``engine_speed`` for an aircraft with no propeller.
    input_names : tuple of str
        The aircraft's control inputs (see :mod:`uavtools.fdm.controls`).
    output_names : tuple of str
        ``OUTPUT_NAMES``.
    inputs : dict of str to ControlInput
        Property, unit and range of every input.
    evaluations : int
        Number of :meth:`evaluate` calls so far.
    """

    def __init__(self, session: Session, origin_latitude_rad: float = 0.0,
                 origin_longitude_rad: float = 0.0):
        self.session = session
        self.fdm = session.fdm
        self.origin_latitude_rad = float(origin_latitude_rad)
        self.origin_longitude_rad = float(origin_longitude_rad)
        self.inputs: dict[str, ControlInput] = control_inputs(self.fdm)
        self.input_names = tuple(self.inputs)
        self.n_engines = self.fdm.get_propulsion().get_num_engines()
        if self.n_engines > 1:
            raise PlantError(f"aircraft: {session.aircraft} has {self.n_engines} engines; the plant "
                             "supports one propeller engine (or none)")
        self.uavtools_aircraft = is_uavtools_aircraft(self.fdm)
        #: the engine speed is a state the plant sets (uavtools' electric motor)
        self.engine_state = bool(self.n_engines) and self.uavtools_aircraft
        #: the engine is marched to its equilibrium at every evaluation (other engines)
        self.quasi_steady_engine = bool(self.n_engines) and not self.uavtools_aircraft
        self.state_names = STATE_NAMES if self.engine_state else STATE_NAMES[:-1]
        self.output_names = OUTPUT_NAMES
        self.evaluations = 0
        self._prop_inertia_slugft2: Optional[float] = None
        self._mass_slug = self.fdm[P.MASS_SLUGS]
        if self.quasi_steady_engine:
            self._start_engines()
        if self.engine_state:
            self._measure_prop_inertia()

    # ---------------------------------------------------------------------------------------------
    @property
    def mass_kg(self) -> float:
        return self._mass_slug * KG_PER_SLUG

    @property
    def engine_inertia_kgm2(self) -> float:
        """Polar moment of inertia of the propeller and rotor, measured from JSBSim, kg m^2."""
        if not self.n_engines:
            raise PlantError("aircraft has no engine")
        if self._prop_inertia_slugft2 is None:
            self._measure_prop_inertia()
        return self._prop_inertia_slugft2 * KGM2_PER_SLUGFT2

    def aero_parameters(self) -> dict[str, float]:
        """The runtime parameters of the aircraft's aerodynamic model and their values.

        Returns
        -------
        dict
            ``{name: value}``, e.g. FASER's ``AsymmetryOn``, ``J_input``, ``J_from_propeller``
            (empty for aircraft without any).
        """
        prefix = P.parameter("")
        names = [entry.split(" ")[0][len(prefix):] for entry in self.fdm.get_property_catalog()
                 if entry.startswith(prefix)]
        return {name: self.fdm[P.parameter(name)] for name in names}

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
        ValueError
            If the aircraft has no such parameter or the value is not finite.
        """
        known = self.aero_parameters()
        if name not in known:
            raise ValueError(f"aero parameter {name!r}: {self.session.aircraft} has no such runtime "
                             f"parameter; it has: {', '.join(known) or '(none)'}")
        if not math.isfinite(value):
            raise ValueError(f"aero parameter {name!r}: value must be a finite number, got {value}")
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
        self.evaluations += 1
        self._write_airframe(x)
        self._write_inputs(u)
        if self.engine_state:
            self._place_engine_speed(x[12], u)
        elif self.quasi_steady_engine:
            self._settle_engine()
        self._run_ic()
        return self._derivatives(), self._outputs()

    def apply(self, x: Sequence[float], u: Sequence[float]) -> None:
        """Leave the FDM at a state with its inputs (also in ``ic/*``), ready to run from.

        Parameters
        ----------
        x : sequence of float
            State in ``state_names`` order, SI.
        u : sequence of float
            Inputs in ``input_names`` order.

        The propeller is first taken to exactly 0 rpm (FGPropeller clamps there), so that the same
        (x, u) always gives the same bits, whatever ran on this plant before.
        """
        if self.engine_state:
            self._stop_propeller(u)
        self.evaluate(x, u)

    def _stop_propeller(self, u) -> None:
        f = self.fdm
        self._write_inputs(self._setter_inputs(u))
        try:
            for _ in range(_PLACEMENT_STEPS):
                if f[P.PROPELLER_RPM] == 0.0:
                    return
                self._run_ic()
                q = self._excess_torque_ftlbf()
                if q == 0.0:
                    self._write_inputs(self._setter_inputs(u, far_end=False))
                    self._run_ic()
                    q = self._excess_torque_ftlbf()
                # twice the step that would reach 0: FGPropeller clamps negative speeds to 0
                self._frozen_step(2.0 * -self.engine_speed_rad_s() * self._prop_inertia() / q)
            raise PlantError("engine_speed: could not stop the propeller")
        finally:
            self._write_inputs(u)

    # ---------------------------------------------------------------------------------------------
    def _write_airframe(self, x) -> None:
        f = self.fdm
        phi, theta, psi, p, q, r, u, v, w, north, east, down = (float(a) for a in x[:12])
        h = -down
        lat, lon = self.geodetic(north, east, h)
        f[P.IC["latitude_rad"]] = lat
        f[P.IC["longitude_rad"]] = lon
        f[P.IC["height_agl_ft"]] = h / M_PER_FT
        f[P.IC["phi_rad"]] = phi
        f[P.IC["theta_rad"]] = theta
        f[P.IC["psi_rad"]] = psi
        f[P.IC["u_fps"]] = u / M_PER_FT
        f[P.IC["v_fps"]] = v / M_PER_FT
        f[P.IC["w_fps"]] = w / M_PER_FT
        f[P.IC["p_rad_s"]] = p
        f[P.IC["q_rad_s"]] = q
        f[P.IC["r_rad_s"]] = r

    def _write_inputs(self, u) -> None:
        f = self.fdm
        for control, value in zip(self.inputs.values(), u):
            for prop in control.properties:
                f[prop] = float(value)

    def _run_ic(self) -> None:
        f = self.fdm
        f.set_trim_status(True)
        try:
            if not f.run_ic():
                raise PlantError("JSBSim's run_ic() failed")
        finally:
            f.set_trim_status(False)

    def _radii_of_curvature(self, h_m):
        """Meridian and normal radii at the origin latitude plus the height (the planet's shape:
        the sphere for ``flat``, WGS84 for ``wgs84``)."""
        e2 = _E2 if self.session.planet == "wgs84" else 0.0
        radius = WGS84_A_M if self.session.planet == "wgs84" else SPHERE_RADIUS_M
        s2 = math.sin(self.origin_latitude_rad) ** 2
        return (radius * (1 - e2) / (1 - e2 * s2) ** 1.5 + h_m,
                radius / math.sqrt(1 - e2 * s2) + h_m)

    def geodetic(self, north_m: float, east_m: float, h_m: float) -> tuple[float, float]:
        """Latitude and longitude of a point ``north_m``, ``east_m`` from the origin."""
        lat0 = self.origin_latitude_rad
        if north_m == 0.0 and east_m == 0.0:
            return lat0, self.origin_longitude_rad
        meridian, normal = self._radii_of_curvature(h_m)
        return lat0 + north_m / meridian, self.origin_longitude_rad + east_m / (normal * math.cos(lat0))

    def local_position(self, latitude_rad, longitude_rad, h_m):
        """North and east of the origin, m: the inverse of :meth:`geodetic` (arrays work too)."""
        meridian, normal = self._radii_of_curvature(h_m)
        return ((latitude_rad - self.origin_latitude_rad) * meridian,
                (longitude_rad - self.origin_longitude_rad) * normal * math.cos(self.origin_latitude_rad))

    def _derivatives(self) -> np.ndarray:
        f = self.fdm
        values = [f[n] for n in P.EULER_RATES_RAD_S]
        values += [f[n] for n in P.ANGULAR_ACCEL_RAD_S2]
        values += [f[n] * M_PER_FT for n in P.BODY_ACCEL_FPS2]
        values += [f[n] * M_PER_FT for n in P.VELOCITY_NED_FPS]
        if self.engine_state:
            values.append(self._excess_torque_ftlbf() / self._prop_inertia())
        return np.array(values)

    def _outputs(self) -> np.ndarray:
        f = self.fdm
        scale = N_PER_LBF / (self._mass_slug * KG_PER_SLUG)
        return np.array([
            f[P.AIRSPEED_FPS] * M_PER_FT, f[P.BETA_RAD], f[P.ALPHA_RAD], f[P.H_AGL_FT] * M_PER_FT,
            *(f[n] for n in P.ATTITUDE_RAD), *(f[n] for n in P.BODY_RATES_RAD_S), f[P.GAMMA_RAD],
            *(f[n] * scale for n in P.TOTAL_FORCE_LBS)])

    # --- the propeller speed --------------------------------------------------------------------------
    def engine_speed_rad_s(self) -> float:
        """Current propeller speed in JSBSim, rad/s."""
        return self.fdm[P.PROPELLER_RPM] / _RPM_PER_RAD_S

    def _excess_torque_ftlbf(self) -> float:
        """FGPropeller's ExcessTorque at the state last evaluated, ft lbf."""
        f = self.fdm
        omega = f[P.PROPELLER_RPM] / _RPM_PER_RAD_S
        available = f[P.ENGINE_POWER_HP] * _FTLBF_PER_HP_S - f[P.PROPELLER_POWER_FTLBPS]
        return available / (omega if omega > _OMEGA_FLOOR_RAD_S else 1.0)

    def _prop_inertia(self) -> float:
        if self._prop_inertia_slugft2 is None:
            self._measure_prop_inertia()
        return self._prop_inertia_slugft2

    def _frozen_step(self, dt_s: float) -> None:
        """One JSBSim step of ``dt_s`` with the airframe frozen: only the propeller speed moves."""
        f = self.fdm
        saved = [f[n] for n in P.INTEGRATORS]
        dt_saved = f.get_delta_t()
        for n in P.INTEGRATORS:
            f[n] = 0
        f.set_dt(dt_s)
        f.set_trim_status(True)
        try:
            f.run()
        finally:
            f.set_trim_status(False)
            f.set_dt(dt_saved)
            for n, value in zip(P.INTEGRATORS, saved):
                f[n] = value

    def _setter_inputs(self, u, far_end: bool = True) -> list:
        """Inputs for placing the speed: the throttle at the end far from the present throttle
        (``far_end``) or at the near end, where the excess torque is large."""
        u = list(u)
        k = self.input_names.index("throttle")
        control = self.inputs["throttle"]
        low_half = u[k] < 0.5 * (control.minimum + control.maximum)
        u[k] = control.maximum if low_half == far_end else control.minimum
        return u

    def _measure_prop_inertia(self) -> None:
        """I_prop = Q_excess dt / dOmega from one frozen step (exact: the step is explicit Euler).

        Done once, when the plant is made, at full throttle from the loaded state (so the same
        aircraft always gives the same value)."""
        self._write_inputs(self._setter_inputs(self.input_vector({}), far_end=True))
        self._run_ic()
        dt = 1e-3
        for _ in range(8):
            q = self._excess_torque_ftlbf()
            omega0 = self.engine_speed_rad_s()
            self._frozen_step(dt)
            d_omega = self.engine_speed_rad_s() - omega0
            if q != 0.0 and abs(d_omega) > 1e-6 * max(1.0, abs(omega0)):
                self._prop_inertia_slugft2 = q * dt / d_omega
                break
            dt *= 10.0
            self._run_ic()
        else:
            raise PlantError("could not measure the propeller inertia: no excess torque at this state")

    def _place_engine_speed(self, omega_rad_s: float, u) -> None:
        omega_rad_s = float(omega_rad_s)
        if not math.isfinite(omega_rad_s) or omega_rad_s < 0.0:
            raise PlantError(f"engine_speed: {omega_rad_s} rad/s is not a speed >= 0")
        f = self.fdm
        target_rpm = omega_rad_s * _RPM_PER_RAD_S
        if f[P.PROPELLER_RPM] == target_rpm:
            return
        setter = self._setter_inputs(u)
        self._write_inputs(setter)
        try:
            self._run_ic()
            inertia = self._prop_inertia_slugft2
            for step in range(_PLACEMENT_STEPS):
                error_rad_s = omega_rad_s - self.engine_speed_rad_s()
                if abs(error_rad_s) <= _PLACEMENT_TOLERANCE * max(omega_rad_s, 1.0):
                    break
                if step:
                    self._run_ic()             # Q_excess at the speed reached
                q = self._excess_torque_ftlbf()
                if q == 0.0:
                    setter = self._setter_inputs(u, far_end=False)
                    self._write_inputs(setter)
                    self._run_ic()
                    q = self._excess_torque_ftlbf()
                if q == 0.0:
                    raise PlantError("engine_speed: no excess torque to move the propeller with")
                self._frozen_step(error_rad_s * inertia / q)
            else:
                raise PlantError(f"engine_speed: could not place the propeller at {omega_rad_s} rad/s "
                                 f"(reached {self.engine_speed_rad_s()} rad/s)")
        finally:
            self._write_inputs(u)

    def _settle_engine(self) -> None:
        """Quasi-steady engine: frozen-airframe steps until speed and power stop changing.

        The steady state is the fixed point of the step whatever its length; the length,
        ``QUASI_STEADY_STEP_S``, is a fifth of the 0.5 s JSBSim's own ``GetSteadyState`` uses, which
        is stable for propellers of the stock aircraft's size.
        """
        f = self.fdm
        self._run_ic()
        previous = (f[P.PROPELLER_RPM], f[P.ENGINE_POWER_HP])
        calm = 0
        for _ in range(_QUASI_STEADY_STEPS):
            self._frozen_step(QUASI_STEADY_STEP_S)
            if not f[P.ENGINE_RUNNING]:
                self._start_engines()
            now = (f[P.PROPELLER_RPM], f[P.ENGINE_POWER_HP])
            change = max(abs(a - b) / max(abs(a), 1.0) for a, b in zip(now, previous))
            previous = now
            calm = calm + 1 if change <= _QUASI_STEADY_TOLERANCE else 0
            if calm >= 3:
                return
        raise PlantError("engine: no steady state within "
                         f"{_QUASI_STEADY_STEPS} frozen-airframe steps")

    def _start_engines(self) -> None:
        """Non-uavtools aircraft (piston, turbine): mixture rich and every engine running."""
        f = self.fdm
        for i in range(self.n_engines):
            mixture = f"{P.MIXTURE_CMD}[{i}]" if i else P.MIXTURE_CMD
            if f.get_property_manager().hasNode(mixture):
                f[mixture] = PISTON_MIXTURE
        f[P.SET_RUNNING] = -1
