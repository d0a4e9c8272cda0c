"""JSBSim as a function: (state, inputs) -> (state derivatives, outputs), in SI units.

This is the one evaluation the trim, the linearization and every check share. JSBSim computes
everything; this adapter only converts units and property names.

How a state is imposed (see ``../shared/notes/jsbsim-1.3.3-facts.md``): the airframe state goes in
through ``ic/*`` and ``run_ic()`` with the trim status set, which makes actuators pass-through and
integrates nothing. What happens to the engine depends on its kind (:mod:`uavtools.fdm.engines`): an
electric engine's propeller speed is a state the plant places exactly; other engines are marched to
their equilibrium; an aircraft without an engine has no engine state.

Open a plant with :func:`open_plant`; :class:`PlantSpec` (what :attr:`Plant.spec` returns) is the
picklable recipe to open the same plant in another process.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Optional, Sequence, Union

import numpy as np

from ..errors import InputError
from ..state import OUTPUT_NAMES, STATE_NAMES
from . import properties as P
from .controls import control_inputs
from .engines import engine_model
from .initial import initial_condition_of
from .session import DEFAULT_DT_S, DEFAULT_INTEGRATORS, PlantError, Session, open_fdm
from .units import KG_PER_SLUG, KGM2_PER_SLUGFT2, M_PER_FT

__all__ = ["Plant", "PlantError", "PlantSpec", "open_plant"]


@dataclass(frozen=True)
class PlantSpec:
    """How to open a plant: picklable, so a worker process can open the same plant once.

    Attributes
    ----------
    aircraft : str
    root : str
        The JSBSim root (a path, or ``"jsbsim"``).
    planet : str
    aero_parameters : tuple of (str, float)
        Runtime parameters of the aerodynamic model set after opening.
    dt_s : float
        JSBSim step.
    """

    aircraft: str
    root: str
    planet: str = "flat"
    aero_parameters: tuple = ()
    dt_s: float = DEFAULT_DT_S

    def open(self) -> "Plant":
        """Open a new plant."""
        return open_plant(self.aircraft, self.root, self.planet, dt_s=self.dt_s,
                          aero_parameters=dict(self.aero_parameters))


def open_plant(aircraft: str, root: Union[str, Path, None] = None, planet: str = "flat", *,
               dt_s: float = DEFAULT_DT_S,
               aero_parameters: Optional[Mapping[str, float]] = None) -> "Plant":
    """Load an aircraft into JSBSim and wrap it as a :class:`Plant`.

    Parameters
    ----------
    aircraft : str
        Aircraft name in ``root``.
    root : str or pathlib.Path, optional
        JSBSim root; default the project's ``aircraft_xml/``; ``"jsbsim"`` for the wheel's data.
    planet : {"flat", "wgs84", "fdc"}
        Non-rotating sphere standing in for the UMN flat Earth, or JSBSim's rotating Earth.
    dt_s : float
        JSBSim step, s.
    aero_parameters : mapping, optional
        Runtime parameters of the aerodynamic model to set (see :meth:`Plant.set_aero_parameter`).

    Returns
    -------
    Plant
        With the flat-Earth origin at the aircraft's ``script_start`` initial condition.
    """
    plant = Plant(open_fdm(aircraft, root=root, planet=planet, dt_s=dt_s))
    for name, value in (aero_parameters or {}).items():
        plant.set_aero_parameter(name, value)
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
    state_names : tuple of str
        ``STATE_NAMES``, without ``engine_speed`` for an aircraft with no engine-speed state.
    input_names : tuple of str
        The aircraft's inputs (its registry, :mod:`uavtools.describe.controls`).
    output_names : tuple of str
        ``OUTPUT_NAMES``.
    registry : ControlRegistry
        The aircraft's inputs, what they drive, their roles and trim defaults.
    inputs : dict of str to ControlInput
        Registry entry and JSBSim properties of every input.
    engine : NoEngine, PlacedPropeller or QuasiSteadyEngine
        How the engine is treated (:mod:`uavtools.fdm.engines`).
    evaluations : int
        Number of :meth:`evaluate` calls so far.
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
        self.engine = engine_model(self)
        self.state_names = STATE_NAMES if self.engine.has_speed_state else STATE_NAMES[:-1]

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
        """The aircraft's :class:`~uavtools.describe.interface.AircraftInterface`, or None for an
        aircraft without an interface file (JSBSim's stock aircraft)."""
        return self.session.link.interface if self.session.link is not None else None

    @property
    def spec(self) -> PlantSpec:
        """The recipe to open this plant again (with its current runtime aero parameters)."""
        return PlantSpec(self.aircraft, str(self.session.root), self.planet,
                         tuple(self.aero_parameters().items()), self.fdm.get_delta_t())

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
        """Current propeller speed in JSBSim, rad/s (0 without an engine)."""
        if not self.fdm.get_propulsion().get_num_engines():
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
            raise InputError(f"aero parameter {name!r}: {self.aircraft} has no such runtime "
                             f"parameter; it has: {', '.join(known) or '(none)'}")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise InputError(f"aero parameter {name!r}: value must be a finite number, got {value!r}")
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
        self.session.activate()
        self.evaluations += 1
        self._write_airframe(x)
        self.write_inputs(u)
        self.engine.impose(x, u)
        self.run_ic()
        return self._derivatives(), self._outputs()

    def apply(self, x: Sequence[float], u: Sequence[float]) -> None:
        """Leave the FDM at a state with its inputs (also in ``ic/*``), ready to run from.

        Parameters
        ----------
        x : sequence of float
            State in ``state_names`` order, SI.
        u : sequence of float
            Inputs in ``input_names`` order.

        An electric engine's propeller is first taken to exactly 0 rpm (FGPropeller clamps there),
        so that the same (x, u) always gives the same bits, whatever ran on this plant before.
        """
        self.session.activate()
        self.engine.reset(u)
        self.evaluate(x, u)

    def set_integration(self, dt_s: float) -> None:
        """Integrate with step ``dt_s`` and the project's integrators (Adams-Bashforth 2 on all four:
        :data:`uavtools.fdm.session.DEFAULT_INTEGRATORS`)."""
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
        import os
        import tempfile
        from lxml import etree
        from ..files import temporary_name
        root = etree.Element("output", name=host, type="FLIGHTGEAR", protocol="UDP", port=str(int(port)),
                             rate=repr(float(rate_hz)))
        etree.SubElement(root, "time", type="simulation", resolution="1e-6")
        path = os.path.join(tempfile.gettempdir(), temporary_name("uavtools-fgnetfdm", False, ".xml"))
        with open(path, "wb") as f:
            f.write(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
        try:
            if not self.fdm.set_output_directive(path):
                raise PlantError(f"flightgear: JSBSim refused the FlightGear output to {host}:{port}")
        finally:
            os.unlink(path)
        self.fdm.enable_output()

    def stop_output(self) -> None:
        """Stop JSBSim's outputs (the FlightGear stream)."""
        self.fdm.disable_output()

    # --- JSBSim calls the engine treatments share ---------------------------------------------------
    def write_inputs(self, u) -> None:
        """Write inputs (``input_names`` order) to their properties."""
        f = self.fdm
        for control, value in zip(self.inputs.values(), u):
            for prop in control.properties:
                f[prop] = float(value)

    def run_ic(self) -> None:
        """``run_ic()`` with the trim status set (actuators pass-through, nothing integrated)."""
        f = self.fdm
        f.set_trim_status(True)
        try:
            if not f.run_ic():
                raise PlantError("JSBSim's run_ic() failed")
        finally:
            f.set_trim_status(False)

    def frozen_step(self, dt_s: float) -> None:
        """One JSBSim step of ``dt_s`` with the airframe frozen: only the engine moves."""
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

    def _derivatives(self) -> np.ndarray:
        f = self.fdm
        values = [f[n] for n in P.EULER_RATES_RAD_S]
        values += [f[n] for n in P.ANGULAR_ACCEL_RAD_S2]
        values += [f[n] * M_PER_FT for n in P.BODY_ACCEL_FPS2]
        values += [f[n] * M_PER_FT for n in P.VELOCITY_NED_FPS]
        if self.engine.has_speed_state:
            values.append(self.engine.speed_derivative())
        return np.array(values)

    def _outputs(self) -> np.ndarray:
        f = self.fdm
        # specific force in JSBSim's own units (lbf / slug = ft/s^2), converted once: JSBSim's slug
        # (32.174049 lbm) is 1.4e-8 off lbf s^2/ft, so N / kg would be 1.4e-8 off its dynamics
        scale = M_PER_FT / f[P.MASS_SLUGS]
        return np.array([
            f[P.AIRSPEED_FPS] * M_PER_FT, f[P.BETA_RAD], f[P.ALPHA_RAD], f[P.H_AGL_FT] * M_PER_FT,
            *(f[n] for n in P.ATTITUDE_RAD), *(f[n] for n in P.BODY_RATES_RAD_S), f[P.GAMMA_RAD],
            *(f[n] * scale for n in P.TOTAL_FORCE_LBS)])


def _standard_surface_positions(fdm) -> dict[str, float]:
    """The standard surface positions a stock JSBSim aircraft has, rad."""
    pm = fdm.get_property_manager()
    out = {}
    for surface in ("elevator", "rudder", "l_aileron", "r_aileron", "l_flap", "r_flap"):
        prop = P.surface_position_rad(surface)
        if pm.hasNode(prop):
            out[surface] = fdm[prop]
    return out
