"""Propulsion kind ``coefficient_terms``: an engine that acts through terms of the aerodynamic
coefficients only (Delft's FDC Beaver). Generator part:
:mod:`uavtools.generate.propulsion.coefficient_terms`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

from ..sections import AERO_VARIABLES, GEOMETRY_CONSTANTS, Section, python_name
from ..values import Parameter
from .quantities import PropulsionInput, PropulsionQuantity, load_parameters, load_quantity
from .registry import PropulsionKind, PropulsionModel, register

__all__ = ["CoefficientTermsPropulsion", "load", "KIND"]


@dataclass(frozen=True)
class CoefficientTermsPropulsion(PropulsionModel):
    """``kind = "coefficient_terms"``: an engine that acts through terms of the aerodynamic
    coefficients only (no thrust force, no engine state), as Delft's FDC Beaver model: the
    ``quantities`` (e.g. the shaft power ``P`` and the total-pressure increase ``dpt``) are names
    the aerodynamic terms may use; ``inputs`` are its commands."""

    inputs: Mapping[str, PropulsionInput]
    quantities: Mapping[str, PropulsionQuantity]
    parameters: Mapping[str, Parameter] = field(default_factory=dict)
    note: str = ""
    kind = "coefficient_terms"

    def commands(self) -> Mapping[str, PropulsionInput]:
        """The propulsion commands (``n``, ``pz``): each input drives one directly."""
        return self.inputs

    def aerodynamic_quantities(self) -> Mapping[str, PropulsionQuantity]:
        """The quantities (``P``, ``dpt``) the aerodynamic terms use."""
        return self.quantities


def load(s: Section) -> CoefficientTermsPropulsion:
    """``kind = "coefficient_terms"``: propulsion through aerodynamic-coefficient terms (FDC)."""
    note = s.string("note", "")
    inputs = {}
    i_section = s.section("inputs")
    for name in list(i_section.raw):
        python_name(i_section, name)
        c = i_section.section(name)
        command = PropulsionInput(name, c.string("unit"), c.number("minimum"), c.number("maximum"),
                                  c.source())
        c.finish()
        if not command.minimum < command.maximum:
            c.fail("maximum", f"must exceed minimum ({command.minimum})")
        inputs[name] = command
    i_section.finish()
    if not inputs:
        s.fail("inputs", "needs at least one propulsion command, e.g. n = { unit = \"rpm\", ... }")
    parameters = load_parameters(s.section("parameters", {}))
    known = set(AERO_VARIABLES) | set(GEOMETRY_CONSTANTS) | {"rho"} | set(inputs) | set(parameters)
    quantities = {}
    q_section = s.section("quantities")
    for name in list(q_section.raw):
        if name in known:
            q_section.fail(name, "a propulsion quantity needs a name that is not a flight variable, "
                                 "constant, propulsion command or parameter")
        quantities[name] = load_quantity(
            q_section.section(python_name(q_section, name)), name, known,
            f"flight variables {', '.join(AERO_VARIABLES)}, rho (air density, kg/m^3), constants "
            f"{', '.join(GEOMETRY_CONSTANTS)}, the propulsion commands {', '.join(inputs)}, the "
            "parameters and the quantities before this one", "in propulsion quantities")
        known.add(name)
    q_section.finish()
    if not quantities:
        s.fail("quantities", "needs at least one quantity the aerodynamic terms use (e.g. dpt)")
    s.finish()
    return CoefficientTermsPropulsion(inputs, quantities, parameters, note)


KIND = register(PropulsionKind(CoefficientTermsPropulsion, load,
                               "uavtools.generate.propulsion.coefficient_terms:CoefficientTermsPart",
                               throttle=False))
