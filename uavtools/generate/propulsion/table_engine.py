"""The generator part of propulsion kind ``table_engine_propeller``: an engine whose shaft power and
fuel flow are tables of speed and manifold pressure (AeroSim's piston engine), driving a fixed-pitch
propeller (the model: :mod:`uavtools.describe.propulsion.table_engine`).

Files, relative to the aircraft folder::

    Engines/<engine>.xml       <electric_engine>: JSBSim's plain shaft-power source
    Engines/<propeller>.xml    <propeller version="1.1"> with the CT and CP tables; its inertia is
                               the propeller's plus the engine's (one shaft)
    Systems/engine.xml         throttle -> manifold pressure, density correction, the power and
                               fuel-flow tables, the power JSBSim's engine delivers

Why JSBSim's electric engine and not its ``<piston_engine>``: FGPiston is a physical engine model of
its own (volumetric efficiency, a lagged manifold pressure that cannot be set, its own fuel flow
from the mixture); it cannot be made to deliver a power table. The electric engine delivers
``P_rated * fcs/throttle-pos-norm`` and nothing else, so ``Systems/engine.xml`` writes the table
power into it, as the electric motor system does (:mod:`uavtools.generate.propulsion.electric`):
the propeller speed stays a state that the plant places exactly (:class:`uavtools.fdm.engines.PlacedPropeller`).
"""

from __future__ import annotations

import math
from typing import Optional

from lxml import etree

from ...describe.expressions import substitute
from ...describe.input_registry import InputSpec
from ...describe.model import AircraftDescription, Table2D
from ...describe.propulsion.table_engine import TableEnginePropulsion
from ...fdm import properties as P
from ...fdm.units import JSBSIM_W_PER_HP, PA_PER_PSF, W_PER_HP
from ..functions import expression_element, number_text
from ..xmltree import comment, sub
from .base import PropulsionPart
from .propeller import JSBSIM_PROP_OMEGA_FLOOR_RAD_S, propeller_file, thruster_element

__all__ = ["TableEnginePart", "RATED_POWER_MARGIN"]

#: JSBSim's electric engine is rated at this multiple of the largest table power, so that a density
#: correction above 1 (cold, dense air) is delivered, not clipped
RATED_POWER_MARGIN = 2.0


class TableEnginePart(PropulsionPart):
    """The generator part of ``table_engine_propeller``."""

    kind = TableEnginePropulsion.kind

    def element(self, d: AircraftDescription) -> etree._Element:
        propulsion = etree.Element("propulsion")
        if d.propulsion.note:
            comment(propulsion, d.propulsion.note)
        thruster_element(propulsion, d.propulsion.engine.name, d.propulsion.propeller)
        return propulsion

    def files(self, d: AircraftDescription) -> dict[str, etree._Element]:
        prop = d.propulsion
        return {f"Engines/{prop.engine.name}.xml": _engine_file(d),
                f"Engines/{prop.propeller.name}.xml": propeller_file(d, prop.engine.inertia),
                "Systems/engine.xml": engine_system(d)}

    def systems(self, d: AircraftDescription) -> list[str]:
        return ["engine"]

    def input_properties(self, spec: InputSpec) -> list[str]:
        """The throttle input drives JSBSim's standard throttle command."""
        return [P.THROTTLE_CMD]

    def throttle_position_property(self) -> Optional[str]:
        """The throttle after its saturation."""
        return P.ENGINE_THROTTLE

    def fuel_flow_property(self) -> Optional[str]:
        """The table engine's fuel flow, g/h."""
        return P.ENGINE_FUEL_FLOW_GPH


def rated_power_W(d: AircraftDescription) -> float:
    """The rating of JSBSim's electric engine that carries the table engine's power."""
    return RATED_POWER_MARGIN * d.propulsion.engine.power.maximum


def _engine_file(d: AircraftDescription) -> etree._Element:
    engine = d.propulsion.engine
    root = etree.Element("electric_engine", name=engine.name)
    comment(root, f"a shaft-power source for the table engine {engine.name} (Systems/engine.xml writes "
                  f"the power fraction); rated at {number_text(RATED_POWER_MARGIN)} x the largest "
                  f"table power ({number_text(engine.power.maximum)} W: {engine.power.source})")
    sub(root, "power", rated_power_W(d), unit="WATTS")
    return root


def _table(parent: etree._Element, table: Table2D) -> None:
    t = sub(parent, "table")
    sub(t, "independentVar", P.ENGINE_TABLE_RPM, lookup="row")
    sub(t, "independentVar", P.ENGINE_MANIFOLD_KPA, lookup="column")
    data = sub(t, "tableData")
    width = 12
    lines = [" " * width + "".join(f"{number_text(c):>{width}}" for c in table.columns)]
    for r, row in zip(table.rows, table.values):
        lines.append(f"{number_text(r):>{width}}" + "".join(f"{number_text(v):>{width}}" for v in row))
    data.text = "\n" + "\n".join(lines) + "\n"


def _product(parent: etree._Element, *items) -> etree._Element:
    """``<product>`` of properties (str) and values (float)."""
    product = sub(parent, "product")
    for item in items:
        sub(product, "property" if isinstance(item, str) else "value", item)
    return product


def engine_system(d: AircraftDescription) -> etree._Element:
    """``Systems/engine.xml``: the table engine as JSBSim functions (see :class:`TableEngine`)."""
    engine, throttle = d.propulsion.engine, d.throttle
    has_fuel = d.mass_properties.fuel is not None
    lowest_rpm = engine.power.rows[0]
    root = etree.Element("system", name=f"{d.name} table engine")
    sub(root, "documentation",
        f"Engine {engine.name}: manifold pressure MAP = {engine.manifold_pressure.text} kPa "
        f"({engine.manifold_pressure.source}); density correction k = {engine.correction.text} "
        f"({engine.correction.source}); shaft power P = k * P_table(rpm, MAP) and fuel flow "
        "k * F_table(rpm, MAP), both tables held at their ends. Below the tables' lowest speed "
        f"({number_text(lowest_rpm)} rpm) the torque is the torque there, P_table(lowest)/omega_lowest, "
        "so that the engine starts from rest without JSBSim's P/omega blowing up. "
        + ("No fuel on board: no power and no flow. " if has_fuel else "")
        + "JSBSim's electric engine delivers the power: throttle-pos-norm = P_cmd/P_rated with "
        "P_cmd = torque * max(omega, 0.01 rad/s), the speed JSBSim's propeller divides by.")
    channel = sub(root, "channel", name="engine")
    f = sub(channel, "fcs_function", name=P.ENGINE_THROTTLE)
    comment(f, throttle.source)
    sub(sub(f, "function"), "property", P.THROTTLE_CMD)
    clip = sub(f, "clipto")
    sub(clip, "min", throttle.position_min)
    sub(clip, "max", throttle.position_max)

    f = sub(channel, "fcs_function", name=P.ENGINE_PRESSURE_PA)
    _product(sub(f, "function"), P.STATIC_PRESSURE_PSF, PA_PER_PSF)
    f = sub(channel, "fcs_function", name=P.ENGINE_TEMPERATURE_K)
    _product(sub(f, "function"), P.STATIC_TEMPERATURE_R, 5.0 / 9.0)

    constants = {k: v.value for k, v in engine.parameters.items()}
    constants["pi"] = math.pi
    names = {"throttle": P.ENGINE_THROTTLE, "p": P.ENGINE_PRESSURE_PA, "T": P.ENGINE_TEMPERATURE_K}
    for prop, quantity in ((P.ENGINE_MANIFOLD_KPA, engine.manifold_pressure),
                           (P.ENGINE_CORRECTION, engine.correction)):
        f = sub(channel, "fcs_function", name=prop)
        comment(f, f"{quantity.text} [{quantity.unit}]: {quantity.source}")
        for name, parameter in engine.parameters.items():
            comment(f, f"{name} = {number_text(parameter.value)} {parameter.unit}: {parameter.source}")
        sub(f, "function").append(expression_element(substitute(quantity.expr, constants),
                                                     names.__getitem__))

    f = sub(channel, "fcs_function", name=P.ENGINE_TABLE_RPM)
    fn = sub(f, "function")
    top = sub(fn, "max")
    sub(top, "property", P.PROPELLER_RPM)
    sub(top, "value", lowest_rpm)

    if has_fuel:
        comment(channel, "no fuel, no power and no flow")
    for prop, table, what in ((P.ENGINE_TORQUE_NM, engine.power, "torque"),
                              (P.ENGINE_FUEL_FLOW_GPH, engine.fuel_flow, "fuel flow")):
        f = sub(channel, "fcs_function", name=prop)
        comment(f, f"{what}: {table.source} (rows {table.row_unit}, columns {table.column_unit}, "
                   f"{table.unit})")
        product = _product(sub(f, "function"), P.ENGINE_CORRECTION)
        _table(product, table)
        if prop == P.ENGINE_TORQUE_NM:
            comment(product, "/ omega, omega held at the tables' lowest speed")
            quotient = sub(product, "quotient")
            sub(quotient, "value", 30.0 / math.pi)
            sub(quotient, "property", P.ENGINE_TABLE_RPM)
        else:
            comment(product, "x rpm / the tables' lowest speed below it: the fuel per revolution of "
                             "the lowest speed (as the torque)")
            share = sub(product, "min")
            quotient = sub(share, "quotient")
            sub(quotient, "property", P.PROPELLER_RPM)
            sub(quotient, "value", lowest_rpm)
            sub(share, "value", 1.0)
        if has_fuel:
            positive = sub(product, "gt")
            sub(positive, "property", P.FUEL_MASS_KG)
            sub(positive, "value", 0.0)

    f = sub(channel, "fcs_function", name=P.ENGINE_SHAFT_POWER_W)
    _product(sub(f, "function"), P.ENGINE_TORQUE_NM, P.PROPELLER_RPM, math.pi / 30.0)

    f = sub(channel, "fcs_function", name="propulsion/engine/power-fraction")
    fn = sub(f, "function")
    product = _product(fn, P.ENGINE_TORQUE_NM)
    floor = sub(product, "max")
    _product(floor, P.PROPELLER_RPM, math.pi / 30.0)
    sub(floor, "value", JSBSIM_PROP_OMEGA_FLOOR_RAD_S)
    comment(product, "x 745.7/745.69987: JSBSim turns watts into hp with 745.7, the propeller hp into "
                     "ft lbf/s with 550; this makes the delivered power exact")
    sub(product, "value", JSBSIM_W_PER_HP / W_PER_HP / rated_power_W(d))
    clip = sub(f, "clipto")
    sub(clip, "min", 0)
    sub(clip, "max", 1)
    sub(f, "output", P.THROTTLE_POS)
    return root
