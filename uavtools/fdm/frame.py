"""What a simulation reads from JSBSim every frame, and what it writes.

:class:`FrameReader` reads one row of JSBSim values per frame through cached property nodes and
converts the rows to SI at the end (:meth:`FrameReader.to_si`); :class:`AirWriter` writes the steady
wind (through JSBSim's IC), the gust velocity (NED) and the turbulence rates (body axes) the Python
environment computes; :class:`InputWriter` writes the surface positions and the other inputs and
steps JSBSim. Names, units and descriptions of the signals are here, with their JSBSim properties;
the numeric core never sees a property string.
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ..errors import InputError
from . import properties as P
from .input_properties import PropertyWriter
from .units import KGM3_PER_SLUGFT3, M_PER_FT, PA_PER_PSF

__all__ = ["FrameReader", "FrameSignal", "written_surface_signals", "AirWriter", "InputWriter", "STATE_SIGNALS", "SPECIFIC_FORCE"]


@dataclass(frozen=True)
class FrameSignal:
    """One signal read every frame: log name, property, scale to SI, SI unit, description."""

    name: str
    prop: str
    scale: float
    unit: str
    description: str


_AIRFRAME = (
    FrameSignal("phi", P.ATTITUDE_RAD[0], 1.0, "rad", "bank angle"),
    FrameSignal("theta", P.ATTITUDE_RAD[1], 1.0, "rad", "pitch angle"),
    FrameSignal("psi", P.ATTITUDE_RAD[2], 1.0, "rad", "heading"),
    FrameSignal("p", P.BODY_RATES_RAD_S[0], 1.0, "rad/s", "body roll rate"),
    FrameSignal("q", P.BODY_RATES_RAD_S[1], 1.0, "rad/s", "body pitch rate"),
    FrameSignal("r", P.BODY_RATES_RAD_S[2], 1.0, "rad/s", "body yaw rate"),
    FrameSignal("u", P.BODY_VELOCITY_FPS[0], M_PER_FT, "m/s", "body x velocity over ground"),
    FrameSignal("v", P.BODY_VELOCITY_FPS[1], M_PER_FT, "m/s", "body y velocity over ground"),
    FrameSignal("w", P.BODY_VELOCITY_FPS[2], M_PER_FT, "m/s", "body z velocity over ground"),
    FrameSignal("lat", P.LATITUDE_RAD, 1.0, "rad", "geodetic latitude"),
    FrameSignal("lon", P.LONGITUDE_RAD, 1.0, "rad", "longitude"),
    FrameSignal("h", P.H_AGL_FT, M_PER_FT, "m", "height above ground"),
)
_HEIGHT = _AIRFRAME[-1]
_ENGINE_SPEED = FrameSignal("engine_speed", P.PROPELLER_RPM, math.pi / 30, "rad/s", "propeller speed")
_AIR_DATA = (
    FrameSignal("V_s", P.AIRSPEED_FPS, M_PER_FT, "m/s", "true airspeed"),
    FrameSignal("alpha", P.ALPHA_RAD, 1.0, "rad", "angle of attack (air-relative)"),
    FrameSignal("beta", P.BETA_RAD, 1.0, "rad", "sideslip angle (air-relative)"),
    FrameSignal("gamma", P.GAMMA_RAD, 1.0, "rad", "flight-path angle over ground"),
    FrameSignal("vn", P.VELOCITY_NED_FPS[0], M_PER_FT, "m/s", "north velocity over ground"),
    FrameSignal("ve", P.VELOCITY_NED_FPS[1], M_PER_FT, "m/s", "east velocity over ground"),
    FrameSignal("vd", P.VELOCITY_NED_FPS[2], M_PER_FT, "m/s", "down velocity over ground"),
    FrameSignal("fx_total", P.TOTAL_FORCE_LBS[0], 1.0, "lbf", "x force but gravity"),
    FrameSignal("fy_total", P.TOTAL_FORCE_LBS[1], 1.0, "lbf", "y force but gravity"),
    FrameSignal("fz_total", P.TOTAL_FORCE_LBS[2], 1.0, "lbf", "z force but gravity"),
    FrameSignal("mass", P.MASS_SLUGS, 1.0, "slug", "mass"),
    FrameSignal("qbar", P.QBAR_PSF, PA_PER_PSF, "Pa", "dynamic pressure"),
    FrameSignal("p_static", P.STATIC_PRESSURE_PSF, PA_PER_PSF, "Pa", "static pressure"),
    FrameSignal("rho", P.DENSITY_SLUGFT3, KGM3_PER_SLUGFT3, "kg/m^3", "air density"),
)
#: the signals whose NaN ends a run (the airframe state and the engine speed)
STATE_SIGNALS = tuple(s.name for s in _AIRFRAME) + ("engine_speed",)
#: read to form the specific force, not logged themselves
_INTERNAL = ("fx_total", "fy_total", "fz_total", "mass")
#: the specific force (every force but gravity / mass: aerodynamic, propulsive and, on the ground,
#: the ground reactions; what an accelerometer at the CG reads), formed in JSBSim's own units and
#: converted once: ft/s^2 -> m/s^2. JSBSim's total adds the aerodynamic force first and the
#: propulsive force second, so in flight it is the same number as their sum
SPECIFIC_FORCE = (("ax", "m/s^2", "specific force x (every force but gravity) / mass"),
                  ("ay", "m/s^2", "specific force y"), ("az", "m/s^2", "specific force z"))


def _signals(plant) -> list[FrameSignal]:
    """The signals of ``plant``'s aircraft: airframe, engine speed (if it has a propeller), air data,
    forces, the position of every surface and the throttle after its saturation."""
    pm = plant.fdm.get_property_manager()
    signals = list(_AIRFRAME)
    if not plant.session.has_ground:             # the fdc planet: h above sea level (FDC's H)
        signals[signals.index(_HEIGHT)] = FrameSignal("h", plant.session.height_property, M_PER_FT, "m",
                                                      "height above sea level (a planet without ground)")
    if pm.hasNode(P.PROPELLER_RPM):
        signals.append(_ENGINE_SPEED)
    signals += [s for s in _AIR_DATA if pm.hasNode(s.prop)]   # no propulsion forces without engines
    surfaces = plant.surface_positions()
    link = plant.session.link
    for name in surfaces:
        prop = link.surface_positions[name] if link is not None else P.surface_position_rad(name)
        signals.append(FrameSignal(f"{name}_pos", prop, 1.0, "rad", f"{name} position"))
    if link is not None:
        throttle = link.throttle_position
    else:
        throttle = P.THROTTLE_POS if plant.fdm.get_propulsion().get_num_engines() else None
    if throttle is not None and pm.hasNode(throttle):
        signals.append(FrameSignal("throttle_pos", throttle, 1.0, "1", "throttle after saturation"))
    return signals


def written_surface_signals(plant) -> tuple[str, ...]:
    """The frame signals (``<surface>_pos``) that a run knows without reading them: on a uavtools
    aircraft the generated FCS makes each servo-driven surface's position the sum of the servo on
    the normalised command path (idle in a uavtools run: its command is 0), the surface's own
    direct input and the combined inputs' direct inputs (held at 0 in a run), so after JSBSim's
    first step the position is the value the run wrote, plus 0.0. Empty for other aircraft, whose
    own FCS moves their surfaces."""
    if plant.session.link is None:
        return ()
    return tuple(f"{name}_pos" for name in plant.registry.surfaces)


class FrameReader:
    """Reads the frame signals of a plant, one row (JSBSim units) per call.

    Parameters
    ----------
    plant : Plant
        The aircraft.
    unread : sequence of str, optional
        Logged signals the caller knows without reading them (:func:`written_surface_signals`);
        :meth:`to_si` leaves them out, and the caller adds them.

    Attributes
    ----------
    signals : list of FrameSignal
        Every signal read (forces and mass among them: they form the specific force).
    logged : list of FrameSignal
        The signals of the log, in its order (without the forces and the mass; ``ax ay az``
        instead), the unread ones among them.
    unread : list of FrameSignal
        The logged signals not read.
    index : dict of str to int
        Column of each signal in a row.
    """

    def __init__(self, plant, unread: Sequence[str] = ()):
        every = _signals(plant)
        known = {s.name for s in every}
        for name in unread:
            if name not in known or name in _INTERNAL or name in STATE_SIGNALS:
                raise InputError(f"{name!r} is not a logged signal that can go unread", field="unread")
        #: the height below which a run has met the ground (``h`` is above it), m: -inf on a
        #: planet without ground
        self.ground_height_m = 0.0 if plant.session.has_ground else -math.inf
        self.signals = [s for s in every if s.name not in unread]
        self.unread = [s for s in every if s.name in unread]
        self.index = {s.name: i for i, s in enumerate(self.signals)}
        pm = plant.fdm.get_property_manager()
        self._getters = [pm.get_node(s.prop, False).get_double_value for s in self.signals]
        self._unread_getters = [pm.get_node(s.prop, False).get_double_value for s in self.unread]
        columns = [self.index[n] for n in STATE_SIGNALS if n in self.index]
        if columns != list(range(columns[0], columns[-1] + 1)):
            raise AssertionError("the state signals must be read first, in one block")
        #: the columns of the state signals, ``row[first:last]`` (NaN there ends a run)
        self.state_slice = (columns[0], columns[-1] + 1)
        self.logged = [s for s in every if s.name not in _INTERNAL]
        self._force_columns = [self.index[f"f{axis}_total"] for axis in "xyz"]
        self._logged_columns = [(s.name, self.index[s.name], s.scale) for s in self.logged
                                if s.name in self.index]
        self._mass_column = self.index["mass"]

    def read(self) -> list[float]:
        """One row of raw JSBSim values, in :attr:`signals` order."""
        return list(map(operator.call, self._getters))

    def read_unread(self) -> list[float]:
        """The raw values of the :attr:`unread` signals now (read once, where the caller cannot
        know them: before JSBSim's first step)."""
        return [get() for get in self._unread_getters]

    def si_row(self, row) -> dict:
        """One raw row as SI numbers by name, with ``ax ay az`` (the per-frame form of
        :meth:`to_si`, without numpy: a closed-loop run calls it every frame)."""
        out = {name: row[i] * scale for name, i, scale in self._logged_columns}
        mass = row[self._mass_column]
        for (name, _, _), column in zip(SPECIFIC_FORCE, self._force_columns):
            out[name] = row[column] / mass * M_PER_FT
        return out

    def si_vector(self, names: Sequence[str]):
        """``f(row)`` -> the SI values of ``names`` (read signals and ``ax ay az``) from one raw
        row, as a list, with :meth:`si_row`'s arithmetic (a closed-loop run calls it every
        frame)."""
        columns, scaled, forces = [], [], []
        for j, name in enumerate(names):
            if name in ("ax", "ay", "az"):
                forces.append((j, self._force_columns["xyz".index(name[1])]))
                columns.append(self._mass_column)
            else:
                columns.append(self.index[name])
                scale = self.signals[self.index[name]].scale
                if scale != 1.0:                 # x * 1.0 is x: si_row's numbers either way
                    scaled.append((j, scale))
        pick, mass_column = operator.itemgetter(*columns), self._mass_column

        def values(row):
            out = list(pick(row))
            for j, scale in scaled:
                out[j] = out[j] * scale
            if forces:
                mass = row[mass_column]
                for j, column in forces:
                    out[j] = row[column] / mass * M_PER_FT
            return out
        return values

    def scale(self, name: str) -> float:
        """Factor from the raw value of signal ``name`` to SI."""
        return self.signals[self.index[name]].scale

    def to_si(self, rows: np.ndarray, in_place: bool = False) -> dict:
        """Rows (frames x signals, raw) as SI arrays by name, with the specific force ``ax ay az``.

        Works on one row too (numbers instead of arrays). ``in_place``: scale the columns of
        ``rows`` (a writable float array) where they are and return views of them, so that a long
        log is not held twice."""
        rows = np.asarray(rows, dtype=float)
        one = rows.ndim == 1
        rows = rows.reshape(-1, len(self.signals))
        if in_place and not one:
            out = {}
            for name, i, scale in self._logged_columns:
                column = rows[:, i]
                if scale != 1.0:
                    column *= scale
                out[name] = column
        else:
            out = {name: rows[:, i] * scale for name, i, scale in self._logged_columns}
        mass = rows[:, self.index["mass"]]
        for (name, _, _), column in zip(SPECIFIC_FORCE, self._force_columns):
            out[name] = rows[:, column] / mass * M_PER_FT
        return {k: float(v[0]) for k, v in out.items()} if one else out


class AirWriter:
    """Writes the Python environment's winds into JSBSim (SI in, JSBSim units out).

    Parameters
    ----------
    plant : Plant
        The aircraft.
    """

    def __init__(self, plant):
        self.fdm = plant.fdm
        pm = self.fdm.get_property_manager()
        self._north, self._east, self._down = (pm.get_node(p, True).set_double_value
                                               for p in P.GUST_NED_FPS)
        self.has_turbulence_rates = all(pm.hasNode(p) for p in P.TURBULENCE_RATE_RAD_S.values())
        if self.has_turbulence_rates:
            self._p, self._q, self._r = (pm.get_node(p).set_double_value
                                         for p in P.TURBULENCE_RATE_RAD_S.values())

    def set_steady_wind(self, ned_mps: Sequence[float]) -> None:
        """A horizontal steady wind (NED, m/s) through JSBSim's IC, which ``run_ic`` applies."""
        north, east = float(ned_mps[0]), float(ned_mps[1])
        speed = math.hypot(north, east)
        self.fdm[P.IC["wind_speed_fps"]] = speed / M_PER_FT
        self.fdm[P.IC["wind_to_deg"]] = math.degrees(math.atan2(east, north)) if speed else 0.0

    def set_gust_ned(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        """Air-mass velocity on top of the steady wind, NED, m/s."""
        self._north(north_mps / M_PER_FT)
        self._east(east_mps / M_PER_FT)
        self._down(down_mps / M_PER_FT)

    def set_turbulence_rates(self, p: float, q: float, r: float) -> None:
        """Body-axis turbulence rates added to what the aerodynamics sees (uavtools aircraft), rad/s."""
        self._p(p)
        self._q(q)
        self._r(r)

    def setters(self) -> tuple:
        """The property setters a per-frame loop calls: gust north, east and down, the
        turbulence rates p, q, r (rad/s; None without them), and the factor from m/s to what the
        gust setters take (JSBSim's ft/s: ``set_gust_ned`` is ``north(north_mps * factor)``, up to
        the rounding of the division)."""
        rates = (self._p, self._q, self._r) if self.has_turbulence_rates else (None, None, None)
        return (self._north, self._east, self._down) + rates + (1.0 / M_PER_FT,)

    def calm(self) -> None:
        """No gust and no turbulence rates (the steady wind is left as it is)."""
        self.set_gust_ned(0.0, 0.0, 0.0)
        if self.has_turbulence_rates:
            self.set_turbulence_rates(0.0, 0.0, 0.0)

    def still_air(self) -> None:
        """No wind, gust or turbulence (the trim and the linearization evaluate still air)."""
        f = self.fdm
        f[P.IC["wind_speed_fps"]] = 0.0
        for prop in P.GUST_NED_FPS + P.WIND_NED_FPS:
            f[prop] = 0.0
        if self.has_turbulence_rates:
            self.set_turbulence_rates(0.0, 0.0, 0.0)


class InputWriter:
    """Writes a run's inputs into JSBSim and steps it.

    Each servo-driven surface is written through its own input (the input that drives it alone);
    inputs that drive surfaces but are no surface's own input (a combined aileron) are held at 0,
    their share being in the surface commands; the other inputs (the throttle) are written as they
    are, saturated to their range.

    Parameters
    ----------
    plant : Plant
    surfaces : sequence of str
        The servo-driven surfaces, in the order of the positions written.

    Attributes
    ----------
    surface_setters : list of callable
        ``setter(position_rad)`` per surface.
    step : callable
        One JSBSim step (``FGFDMExec.run``).
    """

    def __init__(self, plant, surfaces: Sequence[str]):
        fdm = plant.fdm
        pm = fdm.get_property_manager()
        registry = plant.registry
        own = {s: registry.own_input(s) for s in surfaces}
        self.surface_setters = [pm.get_node(plant.inputs[own[s]].properties[0]).set_double_value
                                for s in surfaces]
        surface_set = set(surfaces)
        for name, control in plant.inputs.items():
            if control.spec.drives and set(control.spec.drives) <= surface_set and name not in own.values():
                for prop in control.properties:
                    fdm[prop] = 0.0
        direct = [(i, c) for i, c in enumerate(plant.inputs.values())
                  if not c.spec.drives or not set(c.spec.drives) <= surface_set]
        #: the inputs that drive no surface (the throttle): their column in the input order and range
        self.direct_columns = [(i, c.minimum, c.maximum) for i, c in direct]
        #: writes the direct inputs, in direct_columns order (summed where they share a property)
        self.direct_writer = PropertyWriter(pm, [c for _, c in direct])
        self.step = fdm.run

    def write_direct(self, values) -> None:
        """Write the inputs that drive no surface, one value each in :attr:`direct_columns` order
        (already saturated to their range)."""
        self.direct_writer.write(values)
