"""Typed aircraft description: what an aircraft is, in SI units, with the source of every number.

These classes are plain data. :mod:`uavtools.describe.loader` builds them from a description file and
validates them; :mod:`uavtools.generate` turns them into JSBSim XML. Nothing here knows about JSBSim.
The value types (:class:`Scalar`, :class:`Location`, ...) are in :mod:`uavtools.describe.values`, the
propulsion kinds each in its module of :mod:`uavtools.describe.propulsion`; both are importable
from here too.

Frames: locations are stored in **body axes** (x forward, y right, z down, metres from the description's
reference origin), whatever frame the file used; :meth:`Location.structural_m` gives JSBSim's structural
frame (x aft, y right, z up).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Optional

import numpy as np

from .expressions import Expr
from .input_registry import ControlRegistry
from .propulsion.coefficient_terms import CoefficientTermsPropulsion
from .propulsion.electric import ElectricPropulsion, Motor
from .propulsion.none import NoPropulsion
from .propulsion.propeller import Propeller
from .propulsion.quantities import PropulsionInput, PropulsionQuantity
from .propulsion.registry import PropulsionModel
from .propulsion.table_engine import Table2D, TableEngine, TableEnginePropulsion
from .values import Curve, Location, Parameter, Polynomial, Scalar, Table1D

__all__ = [
    "Scalar", "Location", "Polynomial", "Table1D", "Curve", "MassProperties", "Geometry", "AeroTerm",
    "Parameter", "TableAxis", "AeroTable", "TermsAerodynamics", "Motor", "Propeller", "ElectricPropulsion",
    "Table2D", "TableEngine", "TableEnginePropulsion", "Fuel", "propeller_of", "shaft_inertia_kgm2",
    "NoPropulsion", "PropulsionInput", "PropulsionQuantity", "CoefficientTermsPropulsion",
    "PropulsionModel", "Analysis", "Actuator", "ThrottleLimits", "Sensor", "Sensors", "GroundContact",
    "InitialCondition", "AircraftDescription",
]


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
    """Everything uavtools knows about one aircraft (one variant of one description file).

    Examples
    --------
    >>> from uavtools import load_builtin
    >>> aircraft = load_builtin("UltraStick25e")
    >>> aircraft.name, aircraft.propulsion.kind
    ('UltraStick25e', 'electric_propeller')
    >>> span = aircraft.geometry.span
    >>> print(f"span {span.value} {span.unit} ({span.source})")
    span 1.27 m (r765 AC.Geometry.b)
    >>> aircraft.inputs.names[:3]
    ('throttle', 'elevator', 'rudder')
    """

    name: str
    title: str
    data_version: str
    data_date: str
    description: str
    mass_properties: MassProperties
    geometry: Geometry
    aerodynamics: TermsAerodynamics
    propulsion: PropulsionModel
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
