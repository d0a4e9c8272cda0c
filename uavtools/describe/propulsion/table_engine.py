"""Propulsion kind ``table_engine_propeller``: an engine whose shaft power and fuel flow are tables
of speed and manifold pressure (AeroSim's piston engine, the Aerosonde's) driving a fixed-pitch
propeller. Generator part: :mod:`uavtools.generate.propulsion.table_engine`."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from ..expressions import evaluate
from ..sections import PLAUSIBLE, Section, identifier, number, type_name, within
from ..values import Parameter, Scalar
from .propeller import Propeller, load_propeller
from .quantities import PropulsionQuantity, load_parameters, load_quantity
from .registry import PropulsionKind, PropulsionModel, register

__all__ = ["Table2D", "TableEngine", "TableEnginePropulsion", "load", "KIND"]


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
    manifold_pressure: PropulsionQuantity
    correction: PropulsionQuantity
    parameters: Mapping[str, Parameter]
    inertia: Scalar

    def _names(self, throttle: float, p_Pa: float, T_K: float) -> dict:
        names = {k: v.value for k, v in self.parameters.items()}
        names.update(throttle=min(max(float(throttle), 0.0), 1.0), p=float(p_Pa), T=float(T_K))
        return names

    def manifold_pressure_kPa(self, throttle: float, p_Pa: float, T_K: float) -> float:
        """Manifold pressure at a throttle setting and ambient air, kPa."""
        return float(evaluate(self.manifold_pressure.expr, self._names(throttle, p_Pa, T_K)))

    def correction_factor(self, p_Pa: float, T_K: float) -> float:
        """The density correction of power and fuel flow."""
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

    def _per_revolution_below(self, table: Table2D, speed_rpm: float, throttle: float, p_Pa: float,
                              T_K: float) -> float:
        """``table`` (power or fuel flow) at the speed and the throttle's manifold pressure, times
        the correction; below the table's lowest speed its value there per revolution (x rpm/lowest)."""
        lowest = table.rows[0]
        value = (table(max(float(speed_rpm), lowest), self.manifold_pressure_kPa(throttle, p_Pa, T_K))
                 * self.correction_factor(p_Pa, T_K))
        return value * min(max(float(speed_rpm), 0.0) / lowest, 1.0)


@dataclass(frozen=True)
class TableEnginePropulsion(PropulsionModel):
    """``kind = "table_engine_propeller"``: a :class:`TableEngine` driving a fixed-pitch propeller
    (on the same shaft: ``engine.inertia`` adds to the propeller's); the throttle actuator commands
    the manifold pressure, and the fuel flow burns the aircraft's fuel (``mass_properties.fuel``)."""

    engine: TableEngine
    propeller: Propeller
    note: str = ""
    kind = "table_engine_propeller"


def _table2d(s: Section, key: str, unit: str, rows: tuple, columns: tuple) -> Table2D:
    """``{value = [[...], ...], unit, source}``: one row per speed, one column per manifold
    pressure."""
    q = s.section(key)
    raw = q.get("value")
    if not isinstance(raw, list) or len(raw) != len(rows):
        q.fail("value", f"must be a list of {len(rows)} rows (one per speed_rpm breakpoint), got "
                        f"{len(raw) if isinstance(raw, list) else type_name(raw)}")
    values = []
    for i, row in enumerate(raw):
        if not isinstance(row, list) or len(row) != len(columns):
            q.fail(f"value[{i}]", f"must be a row of {len(columns)} numbers (one per "
                                  "manifold_pressure_kPa breakpoint)")
        values.append(tuple(number(v, q, f"value[{i}][{j}]", minimum=0.0) for j, v in enumerate(row)))
    q.expect_unit(unit)
    source = q.source()
    q.finish()
    return Table2D("speed", "rpm", rows, "manifold_pressure", "kPa", columns, tuple(values), unit, source)


def _axis(s: Section, key: str) -> tuple:
    values = s.numbers(key)
    if len(values) < 2 or any(not b > a for a, b in zip(values, values[1:])):
        s.fail(key, f"must be at least 2 strictly increasing breakpoints, got {values}")
    if values[0] < 0.0:
        s.fail(key, f"must be >= 0, got {values[0]}")
    return tuple(values)


def load(s: Section) -> TableEnginePropulsion:
    """``kind = "table_engine_propeller"``: AeroSim's piston engine (power and fuel-flow tables of
    speed and manifold pressure) and a fixed-pitch propeller."""
    note = s.string("note", "")
    e = s.section("engine")
    name = identifier(e, "name")
    rows = _axis(e, "speed_rpm")
    columns = _axis(e, "manifold_pressure_kPa")
    parameters = load_parameters(
        e.section("parameters", {}), ("throttle", "p", "T", "pi"),
        "this name is the throttle, the static pressure, the temperature or pi of the engine's "
        "expressions; a parameter needs another")

    def expression(key: str, unit: str, names: set):
        known = names | set(parameters) | {"pi"}
        return load_quantity(e.section(key), key, known, ", ".join(sorted(known)), "here", unit)
    manifold = expression("manifold_pressure", "kPa", {"throttle", "p", "T"})
    correction = expression("correction", "1", {"p", "T"})
    engine = TableEngine(name=name,
                         power=_table2d(e, "power", "W", rows, columns),
                         fuel_flow=_table2d(e, "fuel_flow", "g/h", rows, columns),
                         manifold_pressure=manifold, correction=correction, parameters=parameters,
                         inertia=e.quantity("inertia", "kg*m^2", minimum=0.0))
    e.finish()
    within(e, "power", engine.power.maximum, 0.0, PLAUSIBLE["power"], "W", "engine power")
    if not engine.power.maximum > 0.0:
        e.fail("power", "the table holds no power (all entries 0)")
    within(e, "speed_rpm", rows[-1] * math.pi / 30.0, 0.0, PLAUSIBLE["omega"], "rad/s", "engine speed")
    propeller = load_propeller(s.section("propeller"))
    s.finish()
    return TableEnginePropulsion(engine, propeller, note)


KIND = register(PropulsionKind(TableEnginePropulsion, load,
                               "uavtools.generate.propulsion.table_engine:TableEnginePart", throttle=True))
