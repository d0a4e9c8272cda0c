"""What the generator part of a propulsion kind provides, with the defaults of a kind that needs
nothing (no engine files, no systems, no inputs of its own).

A kind's entry in :mod:`uavtools.describe.propulsion` names its part; the generator asks the part,
never the kind's name, for what goes into the aircraft:

* :meth:`~PropulsionPart.element`: the ``<propulsion>`` element of the aircraft file;
* :meth:`~PropulsionPart.aircraft_elements`: further top-level elements (``<external_reactions>``);
* :meth:`~PropulsionPart.files`: engine (``Engines/``) and system (``Systems/``) files;
* :meth:`~PropulsionPart.systems`: the system files the aircraft loads, in order;
* :meth:`~PropulsionPart.input_properties`: the JSBSim properties a propulsion input writes;
* :meth:`~PropulsionPart.throttle_position_property`: the throttle after its saturation;
* :meth:`~PropulsionPart.aerodynamic_functions`: functions at the top of ``<aerodynamics>`` (the
  quantities the terms use, :meth:`~uavtools.describe.propulsion.PropulsionModel.aerodynamic_quantities`);
* :meth:`~PropulsionPart.fuel_flow_property`: the engine's fuel flow that ``Systems/fuel.xml`` burns.
"""

from __future__ import annotations

from typing import Optional

from lxml import etree

from ...describe.input_registry import InputSpec
from ...describe.model import AircraftDescription

__all__ = ["PropulsionPart"]


class PropulsionPart:
    """The generator part of a propulsion kind; subclasses override what their kind needs."""

    def element(self, d: AircraftDescription) -> etree._Element:
        """The ``<propulsion>`` element of the aircraft file (empty by default)."""
        return etree.Element("propulsion")

    def aircraft_elements(self, d: AircraftDescription) -> list[etree._Element]:
        """Further top-level elements of the aircraft file, after ``<propulsion>`` (none by default)."""
        return []

    def files(self, d: AircraftDescription) -> dict[str, etree._Element]:
        """Engine and system files, keyed by their path relative to the aircraft folder."""
        return {}

    def systems(self, d: AircraftDescription) -> list[str]:
        """The names of the system files (``Systems/<name>.xml``) the aircraft loads."""
        return []

    def input_properties(self, spec: InputSpec) -> list[str]:
        """The JSBSim properties the propulsion input ``spec`` writes.

        Raises
        ------
        TypeError
            If the kind has no propulsion inputs.
        """
        raise TypeError(f"input {spec.name}: this propulsion kind has no propulsion inputs")

    def throttle_position_property(self) -> Optional[str]:
        """The property holding the throttle after its saturation (None: no throttle)."""
        return None

    def aerodynamic_functions(self, d: AircraftDescription, aerodynamics: etree._Element,
                              variables: dict[str, str]) -> None:
        """Append functions to the ``<aerodynamics>`` element before the coefficients and name them
        in ``variables`` (name -> property) for the terms (nothing by default)."""

    def fuel_flow_property(self) -> Optional[str]:
        """The property of the engine's fuel flow in g/h (None: the kind burns no fuel)."""
        return None
