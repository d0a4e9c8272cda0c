"""The generator part of propulsion kind ``coefficient_terms``: an engine that acts only through terms
of the aerodynamic coefficients, with no thrust force and no engine state (Delft's FDC Beaver: the
shaft power from the engine speed, the manifold pressure and the density, the total-pressure increase
``dpt`` of the propeller, and dpt terms in all six coefficients; the model:
:mod:`uavtools.describe.propulsion.coefficient_terms`).

Files, relative to the aircraft folder::

    Systems/propulsion.xml     the propulsion commands: one input property per input the Python
                               layer writes (in the input's own unit), saturated to its range

The quantities (``P``, ``dpt``, ...) are functions at the top of the ``<aerodynamics>`` element
(:func:`quantity_functions`, the part's ``aerodynamic_functions``), evaluated after JSBSim's air data of the same step and before the
coefficients that use them; ``rho`` is the density in kg/m^3.
"""

from __future__ import annotations

from lxml import etree

from ...describe.expressions import substitute
from ...describe.input_registry import InputSpec
from ...describe.model import AircraftDescription
from ...describe.propulsion.coefficient_terms import CoefficientTermsPropulsion
from ...fdm import properties as P
from ...fdm.units import KGM3_PER_SLUGFT3
from ..functions import expression_element
from ..xmltree import comment, sub
from .base import PropulsionPart

__all__ = ["CoefficientTermsPart", "quantity_functions"]


class CoefficientTermsPart(PropulsionPart):
    """The generator part of ``coefficient_terms``."""

    kind = CoefficientTermsPropulsion.kind

    def element(self, d: AircraftDescription) -> etree._Element:
        propulsion = etree.Element("propulsion")
        comment(propulsion, "no JSBSim engine: the propulsion acts through terms of the aerodynamic "
                            "coefficients (kind 'coefficient_terms', Systems/propulsion.xml and the "
                            "aerodynamics)" + (f"; {d.propulsion.note}" if d.propulsion.note else ""))
        return propulsion

    def files(self, d: AircraftDescription) -> dict[str, etree._Element]:
        return {"Systems/propulsion.xml": _propulsion_system(d)}

    def systems(self, d: AircraftDescription) -> list[str]:
        return ["propulsion"]

    def input_properties(self, spec: InputSpec) -> list[str]:
        """An input of a propulsion command writes its own property, in its unit."""
        return [P.propulsion_input(spec.name)]

    def aerodynamic_functions(self, d: AircraftDescription, aerodynamics: etree._Element,
                              variables: dict[str, str]) -> None:
        """The propulsion's quantities (``P``, ``dpt``, ...) before the coefficients that use them."""
        quantity_functions(d, aerodynamics, variables)


def _propulsion_system(d: AircraftDescription) -> etree._Element:
    root = etree.Element("system", name=f"{d.name} propulsion commands")
    sub(root, "documentation",
        "The propulsion commands (no JSBSim engine): each input the Python layer writes (its own "
        "unit), times its gain, saturated to the command's range. Start values: the trim defaults.")
    prop = d.propulsion
    for spec in d.inputs:
        target = next(iter(spec.drives))
        if target in prop.inputs:
            start = spec.trim if spec.trim is not None else 0.5 * (spec.minimum + spec.maximum)
            comment(root, f"{spec.name} [{spec.unit}]: {spec.source}")
            sub(root, "property", P.propulsion_input(spec.name), value=repr(float(start)))
    channel = sub(root, "channel", name="propulsion commands")
    for name, command in prop.inputs.items():
        comment(channel, f"{name} [{command.unit}], {command.minimum:g}..{command.maximum:g}: {command.source}")
        f = sub(channel, "fcs_function", name=P.propulsion_command(name))
        fn = sub(f, "function")
        total = sub(fn, "sum")
        for spec in d.inputs:
            if name in spec.drives:
                product = sub(total, "product")
                sub(product, "value", spec.drives[name])
                sub(product, "property", P.propulsion_input(spec.name))
        sub(total, "value", 0.0)
        clip = sub(f, "clipto")
        sub(clip, "min", command.minimum)
        sub(clip, "max", command.maximum)
    return root


def quantity_functions(d: AircraftDescription, parent: etree._Element, variables: dict) -> None:
    """Append the propulsion quantities to ``parent`` (the ``<aerodynamics>`` element) and name
    them in ``variables`` (name -> property) for the terms after them."""
    prop = d.propulsion
    f = sub(parent, "function", name=P.DENSITY_KGM3)
    sub(f, "description", "air density, kg/m^3 (the propulsion quantities' rho)")
    product = sub(f, "product")
    sub(product, "property", P.DENSITY_SLUGFT3)
    sub(product, "value", KGM3_PER_SLUGFT3)
    names = dict(variables)
    names["rho"] = P.DENSITY_KGM3
    names.update({n: P.propulsion_command(n) for n in prop.inputs})
    g = d.geometry
    constants = {"b": g.span.value, "c": g.chord.value, "S": g.area.value, "AR": g.aspect_ratio,
                 "pi": 3.141592653589793}
    constants.update({k: v.value for k, v in prop.parameters.items()})
    for name, quantity in prop.quantities.items():
        f = sub(parent, "function", name=P.propulsion_quantity(name))
        sub(f, "description", f"{name} [{quantity.unit}] = {quantity.text}: {quantity.source}")
        f.append(expression_element(substitute(quantity.expr, constants), names.__getitem__))
        names[name] = P.propulsion_quantity(name)
        variables[name] = P.propulsion_quantity(name)
