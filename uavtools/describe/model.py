"""Typed aircraft description: what an aircraft is, in SI units, with the source of every number.

These classes are plain data. :mod:`uavtools.describe.loader` builds them from a description file and
validates them; :mod:`uavtools.generate` turns them into JSBSim XML. Nothing here knows about JSBSim.

Frames: locations are stored in **body axes** (x forward, y right, z down, metres from the description's
reference origin), whatever frame the file used; :meth:`Location.structural_m` gives JSBSim's structural
frame (x aft, y right, z up).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Optional, Union

import numpy as np

from .controls import ControlRegistry
from .expressions import Expr

__all__ = [
    "Scalar", "Location", "Polynomial", "Table1D", "Curve", "MassProperties", "Geometry", "AeroTerm",
    "Parameter", "TableAxis", "AeroTable", "TermsAerodynamics", "Motor", "Propeller", "ElectricPropulsion",
    "Table2D", "TableEngine", "TableEnginePropulsion", "Fuel", "propeller_of", "shaft_inertia_kgm2",
    "NoPropulsion", "PropulsionInput", "PropulsionQuantity", "CoefficientTermsPropulsion", "Propulsion",
    "Analysis", "Actuator", "ThrottleLimits", "Sensor", "Sensors", "GroundContact",
    "InitialCondition", "AircraftDescription",
]


@dataclass(frozen=True)
class Scalar:
    """A number with its SI unit and source note."""

    value: float
    unit: str
    source: str


@dataclass(frozen=True)
class Location:
    """A point of the airframe, stored in body axes (x forward, y right, z down) in metres."""

    body_m: tuple[float, float, float]
    source: str

    def structural_m(self) -> tuple[float, float, float]:
        """The same point in JSBSim's structural frame (x aft, y right, z up), metres."""
        x, y, z = self.body_m
        return (-x, y, -z)

    def relative_to(self, origin: "Location") -> np.ndarray:
        """Body-axis vector from ``origin`` to this point, metres."""
        return np.subtract(self.body_m, origin.body_m)


@dataclass(frozen=True)
class Polynomial:
    """Polynomial, coefficients highest power first (MATLAB ``polyval`` order)."""

    coefficients: tuple[float, ...]
    unit: str
    source: str

    def __call__(self, x: Union[float, np.ndarray]) -> Union[float, np.ndarray]:
        return np.polyval(self.coefficients, x)


@dataclass(frozen=True)
class Table1D:
    """Piecewise-linear table, held constant beyond its end breakpoints."""

    breakpoints: tuple[float, ...]
    values: tuple[float, ...]
    unit: str
    source: str

    def __call__(self, x: Union[float, np.ndarray]) -> Union[float, np.ndarray]:
        return np.interp(x, self.breakpoints, self.values)


Curve = Union[Polynomial, Table1D]


def _tensor(Ixx: float, Iyy: float, Izz: float, Ixz: float) -> np.ndarray:
    return np.array([[Ixx, 0.0, -Ixz], [0.0, Iyy, 0.0], [-Ixz, 0.0, Izz]])


@dataclass(frozen=True)
class Fuel:
    """Fuel carried on board: a mass from 0 to ``capacity`` that the engine burns.

    As AeroSim does, the mass, CG and inertia (about the CG) of the aircraft are interpolated
    linearly in the fuel mass between the empty aircraft (the description's ``mass_properties``) and
    the full one (``cg_full``, ``Ixx_full`` ... at empty mass + capacity). ``initial`` is the fuel on
    board when the aircraft is loaded.
    """

    capacity: Scalar
    initial: Scalar
    cg_full: Location
    Ixx_full: Scalar
    Iyy_full: Scalar
    Izz_full: Scalar
    Ixz_full: Scalar

    def inertia_full_kgm2(self) -> np.ndarray:
        """Body-axis inertia tensor of the full aircraft about its CG, kg m^2."""
        return _tensor(self.Ixx_full.value, self.Iyy_full.value, self.Izz_full.value,
                       self.Ixz_full.value)


@dataclass(frozen=True)
class MassProperties:
    """Rigid-body mass properties. ``Ixz`` is the product of inertia ∫xz dm in body axes, so the
    inertia tensor is [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]] (Stevens & Lewis convention).
    With ``fuel``, these are the empty aircraft's."""

    mass: Scalar
    cg: Location
    Ixx: Scalar
    Iyy: Scalar
    Izz: Scalar
    Ixz: Scalar
    fuel: Optional[Fuel] = None

    def inertia_tensor_kgm2(self) -> np.ndarray:
        """Body-axis inertia tensor about the CG, kg m^2 (the empty aircraft's, with fuel)."""
        return _tensor(self.Ixx.value, self.Iyy.value, self.Izz.value, self.Ixz.value)

    def with_fuel(self, fuel_kg: float) -> tuple[float, np.ndarray, np.ndarray]:
        """Mass, CG and inertia with fuel on board: linear between empty and full (:class:`Fuel`).

        Parameters
        ----------
        fuel_kg : float
            Fuel on board, kg (held within 0..capacity; ignored without fuel).

        Returns
        -------
        mass_kg : float
        cg_m : numpy.ndarray
            Body axes, from the reference origin.
        inertia_kgm2 : numpy.ndarray
            The tensor about the CG.
        """
        cg, inertia = np.array(self.cg.body_m), self.inertia_tensor_kgm2()
        if self.fuel is None:
            return self.mass.value, cg, inertia
        share = min(max(float(fuel_kg), 0.0), self.fuel.capacity.value) / self.fuel.capacity.value
        return (self.mass.value + share * self.fuel.capacity.value,
                cg + share * (np.array(self.fuel.cg_full.body_m) - cg),
                inertia + share * (self.fuel.inertia_full_kgm2() - inertia))


@dataclass(frozen=True)
class Geometry:
    """Reference geometry: mean aerodynamic chord c, span b, wing area S."""

    chord: Scalar
    span: Scalar
    area: Scalar

    @property
    def aspect_ratio(self) -> float:
        """b^2 / S."""
        return self.span.value ** 2 / self.area.value


@dataclass(frozen=True)
class AeroTerm:
    """One term ``value * regressor`` of an aerodynamic coefficient."""

    regressor_text: str
    regressor: Expr
    value: float
    source: str


@dataclass(frozen=True)
class Parameter:
    """A named constant of the aerodynamic model.

    A ``runtime`` parameter becomes a JSBSim property holding ``value`` at load time, so that it can be
    switched in a running simulation (e.g. an asymmetry switch); the others are folded into the
    generated functions.
    """

    value: float
    unit: str
    source: str
    runtime: bool = False


@dataclass(frozen=True)
class TableAxis:
    """One breakpoint axis of an :class:`AeroTable`.

    Between ``extend_to[0]`` and the first breakpoint, and between the last breakpoint and
    ``extend_to[1]``, the table is extrapolated linearly from its end intervals (the UMN Simulink
    behaviour); beyond ``extend_to`` it is held.
    """

    name: str
    unit: str
    breakpoints: tuple[float, ...]
    extend_to: tuple[float, float]

    def weights(self, x: float) -> np.ndarray:
        """Interpolation weight of every breakpoint at ``x``.

        Parameters
        ----------
        x : float
            The argument, in the axis unit; held at ``extend_to`` beyond it.

        Returns
        -------
        numpy.ndarray
            One weight per breakpoint: the two of the enclosing interval (the end interval outside
            the breakpoints, which continues the interpolation linearly) are non-zero and sum to 1.
        """
        bp = np.asarray(self.breakpoints)
        x = min(max(float(x), self.extend_to[0]), self.extend_to[1])
        i = int(np.clip(np.searchsorted(bp, x, side="right") - 1, 0, len(bp) - 2))
        t = (x - bp[i]) / (bp[i + 1] - bp[i])
        w = np.zeros(len(bp))
        w[i], w[i + 1] = 1.0 - t, t
        return w


@dataclass(frozen=True)
class AeroTable:
    """Gridded data ``data[i1, ..., in, k]`` of outputs ``outputs[k]`` over the ``axes``.

    Looked up by multilinear interpolation with linear extrapolation out to each axis'
    ``extend_to`` (see :class:`TableAxis`).
    """

    name: str
    axes: tuple[TableAxis, ...]
    outputs: tuple[str, ...]
    data: np.ndarray = field(repr=False, compare=False)
    source: str = ""
    note: str = ""

    def __call__(self, output: str, *arguments: float) -> float:
        """Look the table up.

        Parameters
        ----------
        output : str
            One of :attr:`outputs`.
        *arguments : float
            One value per axis, in the axis units.

        Returns
        -------
        float
        """
        if len(arguments) != len(self.axes):
            raise TypeError(f"table {self.name} takes {len(self.axes)} arguments, "
                            f"got {len(arguments)}")
        values = self.data[..., self.outputs.index(output)]
        for axis, x in zip(self.axes, arguments):
            values = np.tensordot(axis.weights(x), values, axes=(0, 0))
        return float(values)


@dataclass(frozen=True)
class TermsAerodynamics:
    """Aerodynamic coefficients as sums of terms.

    ``force_axes`` says where CL/CD/CY (``"wind"``: lift, drag, side force in wind axes) or CX/CY/CZ
    (``"body"``) act; ``moment_axes`` where Cl/Cm/Cn act. The moments are taken about
    ``reference_point`` and transferred to the CG by the simulation. ``auxiliary`` quantities (also
    sums of terms) are computed first, in order, and may be used by the later ones and by the
    coefficients; ``tables`` are the gridded data the regressors look up.
    """

    force_axes: str
    moment_axes: str
    reference_point: Location
    parameters: Mapping[str, Parameter]
    coefficients: Mapping[str, tuple[AeroTerm, ...]]
    note: str = ""
    auxiliary: Mapping[str, tuple[AeroTerm, ...]] = field(default_factory=dict)
    tables: Mapping[str, AeroTable] = field(default_factory=dict)

    def uses(self, name: str) -> bool:
        """Whether a term of the auxiliary quantities or the coefficients uses ``name``."""
        from .expressions import names_in
        return any(name in names_in(t.regressor) for group in (self.auxiliary, self.coefficients)
                   for terms in group.values() for t in terms)


@dataclass(frozen=True)
class Motor:
    """Electric motor with its speed controller.

    Shaft power P = clip(power(throttle), power_min, power_max); torque
    tau = min(P / clip(omega, omega_min, omega_max), torque_max).
    """

    name: str
    power: Curve
    power_min: Scalar
    power_max: Scalar
    omega_min: Scalar
    omega_max: Scalar
    torque_max: Scalar

    def shaft_power_W(self, throttle: float) -> float:
        """Commanded shaft power for a throttle setting (clipped to 0..1), W."""
        t = min(max(throttle, 0.0), 1.0)
        return float(np.clip(self.power(t), self.power_min.value, self.power_max.value))

    def torque_Nm(self, throttle: float, omega_rad_s: float) -> float:
        """Motor torque at a throttle setting and shaft speed, N m."""
        omega = min(max(omega_rad_s, self.omega_min.value), self.omega_max.value)
        return min(self.shaft_power_W(throttle) / omega, self.torque_max.value)


@dataclass(frozen=True)
class Propeller:
    """Fixed-pitch propeller: CT(J), CP(J) with J held inside ``advance_ratio_range``."""

    name: str
    radius: Scalar
    inertia: Scalar
    thrust_coefficient: Curve
    power_coefficient: Curve
    advance_ratio_range: tuple[float, float]
    location: Location
    reaction_torque_sign: int

    @property
    def diameter_m(self) -> float:
        return 2.0 * self.radius.value


@dataclass(frozen=True)
class ElectricPropulsion:
    """``kind = "electric_propeller"``: an electric motor with its speed controller driving a
    fixed-pitch propeller; the throttle actuator commands the motor."""

    motor: Motor
    propeller: Propeller
    note: str = ""
    kind = "electric_propeller"


@dataclass(frozen=True)
class Table2D:
    """Bilinear table ``values[i][j]`` at ``rows[i]`` (``row_name``) and ``columns[j]``
    (``column_name``), each axis in its unit; held at the end values beyond the breakpoints."""

    row_name: str
    row_unit: str
    rows: tuple[float, ...]
    column_name: str
    column_unit: str
    columns: tuple[float, ...]
    values: tuple[tuple[float, ...], ...]
    unit: str
    source: str

    def __call__(self, row: float, column: float) -> float:
        """The table, interpolated bilinearly (ends held).

        Parameters
        ----------
        row : float
            The row variable (speed, rpm).
        column : float
            The column variable (manifold pressure, kPa).

        Returns
        -------
        float
        """
        def weights(breakpoints, x):
            bp = np.asarray(breakpoints)
            x = min(max(float(x), bp[0]), bp[-1])
            i = int(np.clip(np.searchsorted(bp, x, side="right") - 1, 0, len(bp) - 2))
            t = (x - bp[i]) / (bp[i + 1] - bp[i])
            return i, t
        i, s = weights(self.rows, row)
        j, t = weights(self.columns, column)
        v = self.values
        return float((1 - s) * ((1 - t) * v[i][j] + t * v[i][j + 1])
                     + s * ((1 - t) * v[i + 1][j] + t * v[i + 1][j + 1]))

    @property
    def maximum(self) -> float:
        return max(max(row) for row in self.values)


@dataclass(frozen=True)
class TableEngine:
    """An engine (AeroSim's piston engine) whose shaft power and fuel flow are tables of the shaft
    speed (rpm) and the manifold pressure (kPa).

    ``manifold_pressure`` (kPa) is an expression of the throttle (0..1), the static pressure ``p``
    (Pa) and temperature ``T`` (K) and the ``parameters``; ``correction`` (1) is an expression of
    ``p``, ``T`` and the parameters that scales the power and the fuel flow (the density
    correction). Below the tables' lowest speed the engine gives the torque, and burns the fuel per
    revolution, it has there (power and flow fall with the speed), so that it starts from rest
    without JSBSim's P/omega blowing up.
    """

    name: str
    power: Table2D
    fuel_flow: Table2D
    manifold_pressure: "PropulsionQuantity"
    correction: "PropulsionQuantity"
    parameters: Mapping[str, Parameter]
    inertia: Scalar

    def _names(self, throttle: float, p_Pa: float, T_K: float) -> dict:
        names = {k: v.value for k, v in self.parameters.items()}
        names.update(throttle=min(max(float(throttle), 0.0), 1.0), p=float(p_Pa), T=float(T_K))
        return names

    def manifold_pressure_kPa(self, throttle: float, p_Pa: float, T_K: float) -> float:
        """Manifold pressure at a throttle setting and ambient air, kPa."""
        from .expressions import evaluate
        return float(evaluate(self.manifold_pressure.expr, self._names(throttle, p_Pa, T_K)))

    def correction_factor(self, p_Pa: float, T_K: float) -> float:
        """The density correction of power and fuel flow."""
        from .expressions import evaluate
        return float(evaluate(self.correction.expr, self._names(0.0, p_Pa, T_K)))

    def shaft_power_W(self, speed_rpm: float, throttle: float, p_Pa: float, T_K: float) -> float:
        """Shaft power, W (the table above its lowest speed, constant torque below).

        Parameters
        ----------
        speed_rpm : float
            Shaft speed.
        throttle : float
            0..1 (held there).
        p_Pa, T_K : float
            Static pressure and temperature of the air.

        Returns
        -------
        float
        """
        return self._per_revolution_below(self.power, speed_rpm, throttle, p_Pa, T_K)

    def fuel_flow_kg_s(self, speed_rpm: float, throttle: float, p_Pa: float, T_K: float) -> float:
        """Fuel flow, kg/s (the table is in g/h; below its lowest speed, the fuel per revolution
        there).

        Parameters
        ----------
        speed_rpm : float
            Shaft speed.
        throttle : float
            0..1 (held there).
        p_Pa, T_K : float
            Static pressure and temperature of the air.

        Returns
        -------
        float
        """
        return self._per_revolution_below(self.fuel_flow, speed_rpm, throttle, p_Pa, T_K) / 3.6e6

    def _per_revolution_below(self, table: "Table2D", speed_rpm: float, throttle: float, p_Pa: float,
                              T_K: float) -> float:
        """``table`` (power or fuel flow) at the speed and the throttle's manifold pressure, times
        the correction; below the table's lowest speed its value there per revolution (x rpm/lowest)."""
        lowest = table.rows[0]
        value = (table(max(float(speed_rpm), lowest), self.manifold_pressure_kPa(throttle, p_Pa, T_K))
                 * self.correction_factor(p_Pa, T_K))
        return value * min(max(float(speed_rpm), 0.0) / lowest, 1.0)


@dataclass(frozen=True)
class TableEnginePropulsion:
    """``kind = "table_engine_propeller"``: a :class:`TableEngine` driving a fixed-pitch propeller
    (on the same shaft: ``engine.inertia`` adds to the propeller's); the throttle actuator commands
    the manifold pressure, and the fuel flow burns the aircraft's fuel (``mass_properties.fuel``)."""

    engine: TableEngine
    propeller: "Propeller"
    note: str = ""
    kind = "table_engine_propeller"


@dataclass(frozen=True)
class NoPropulsion:
    """``kind = "none"``: no engine (a glider)."""

    note: str = ""
    kind = "none"


@dataclass(frozen=True)
class PropulsionInput:
    """A command of the propulsion other than a throttle (the Beaver's engine speed ``n`` in rpm,
    manifold pressure ``pz`` in inHg): saturated to its range, in its own unit."""

    name: str
    unit: str
    minimum: float
    maximum: float
    source: str


@dataclass(frozen=True)
class PropulsionQuantity:
    """A named quantity of the propulsion model, an expression of the propulsion inputs, the flight
    variables, the air density ``rho`` (kg/m^3), the parameters and the quantities before it."""

    name: str
    text: str
    expr: Expr
    unit: str
    source: str


@dataclass(frozen=True)
class CoefficientTermsPropulsion:
    """``kind = "coefficient_terms"``: an engine that acts through terms of the aerodynamic
    coefficients only (no thrust force, no engine state), as Delft's FDC Beaver model: the
    ``quantities`` (e.g. the shaft power ``P`` and the total-pressure increase ``dpt``) are names
    the aerodynamic terms may use; ``inputs`` are its commands."""

    inputs: Mapping[str, PropulsionInput]
    quantities: Mapping[str, PropulsionQuantity]
    parameters: Mapping[str, Parameter] = field(default_factory=dict)
    note: str = ""
    kind = "coefficient_terms"


#: the propulsion kinds of the description format (a tagged union on ``kind``)
Propulsion = Union[ElectricPropulsion, TableEnginePropulsion, NoPropulsion, CoefficientTermsPropulsion]


def propeller_of(propulsion) -> Optional[Propeller]:
    """The propeller of a propulsion kind that has one (None otherwise)."""
    return getattr(propulsion, "propeller", None)


def shaft_inertia_kgm2(propulsion) -> float:
    """Polar inertia of what turns with the propeller (the propeller, and a table engine's shaft),
    kg m^2 (0 without a propeller)."""
    propeller = propeller_of(propulsion)
    if propeller is None:
        return 0.0
    engine = getattr(propulsion, "engine", None)
    return propeller.inertia.value + (engine.inertia.value if engine is not None else 0.0)


@dataclass(frozen=True)
class Analysis:
    """How the aircraft is analysed: the state set of its linear models and the derivatives
    (``"umn"``: phi theta psi p q r u v w Xe Ye Ze; ``"fdc"``: V alpha beta p q r psi theta phi xe ye
    H), and its own trim defaults of flight fields (e.g. the Beaver's ``beta`` free and ``phi = 0``
    for wings-level trims)."""

    state_set: str = "umn"
    trim_defaults: Mapping[str, Optional[float]] = field(default_factory=dict)
    note: str = ""


@dataclass(frozen=True)
class Actuator:
    """Servo: first-order lag of bandwidth ``bandwidth_hz``, rate and position limits (rad); an
    infinite bandwidth and rate limit: no servo dynamics (the surface follows its command within its
    limits)."""

    name: str
    bandwidth_hz: float
    rate_limit_rad_s: float
    position_min_rad: float
    position_max_rad: float
    source: str


@dataclass(frozen=True)
class ThrottleLimits:
    position_min: float
    position_max: float
    source: str


@dataclass(frozen=True)
class Sensor:
    """One sensor channel: y = scale_factor * x + bias + noise, noise of power ``noise_psd``."""

    name: str
    noise_psd: float
    bias: float
    scale_factor: float
    seed: int
    unit: str
    source: str


@dataclass(frozen=True)
class Sensors:
    noise_on: bool
    sample_time_s: float
    channels: Mapping[str, Sensor]
    note: str = ""


@dataclass(frozen=True)
class GroundContact:
    """A JSBSim contact point (``BOGEY`` wheel or ``STRUCTURE``), spring N/m, damping N/(m/s)."""

    name: str
    kind: str
    location: Location
    spring_N_m: float
    damping_N_s_m: float
    static_friction: float
    dynamic_friction: float
    rolling_friction: float


@dataclass(frozen=True)
class InitialCondition:
    """A flight condition to start CLI scripts from (not a trim)."""

    values: Mapping[str, Scalar]
    note: str = ""


@dataclass(frozen=True)
class AircraftDescription:
    """Everything uavtools knows about one aircraft (one variant of one description file)."""

    name: str
    title: str
    data_version: str
    data_date: str
    description: str
    mass_properties: MassProperties
    geometry: Geometry
    aerodynamics: TermsAerodynamics
    propulsion: Propulsion
    actuators: Mapping[str, Actuator]
    throttle: Optional[ThrottleLimits]
    sensors: Sensors
    initial_condition: InitialCondition
    inputs: ControlRegistry
    ground_contacts: tuple[GroundContact, ...] = ()
    ground_contacts_note: str = ""
    source_file: Optional[Path] = None
    variant: Optional[str] = None
    variant_note: str = ""
    extra: Mapping[str, object] = field(default_factory=dict)
    analysis: Analysis = field(default_factory=Analysis)

    def interface(self):
        """The run-time part of the description (:class:`~uavtools.describe.interface.AircraftInterface`)."""
        from .interface import AircraftInterface
        latitude = self.initial_condition.values.get("latitude")
        return AircraftInterface(self.name, self.title, self.inputs, dict(self.actuators),
                                 self.throttle, self.sensors, self.propulsion.kind,
                                 latitude.value if latitude is not None else 0.0,
                                 state_set=self.analysis.state_set,
                                 trim_defaults=dict(self.analysis.trim_defaults),
                                 fuel_capacity_kg=(self.mass_properties.fuel.capacity.value
                                                   if self.mass_properties.fuel else 0.0))
