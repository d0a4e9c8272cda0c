"""The generator part of each propulsion kind of the description format (a tagged union on
``kind``): what goes into the ``<propulsion>`` element, which engine and system files it writes, and
which JSBSim properties its inputs drive. A new kind is a new part registered in :data:`PARTS`."""

from __future__ import annotations

from typing import Optional

from lxml import etree

from ..describe.controls import InputSpec
from ..describe.model import AircraftDescription
from .coefficient_terms import CoefficientTermsPart
from .electric import ElectricPart
from .table_engine import TableEnginePart
from .xmltree import comment

__all__ = ["PARTS", "propulsion_part", "NoPropulsionPart"]


class NoPropulsionPart:
    """``kind = "none"``: an empty ``<propulsion>`` (a glider); no engine files, no inputs."""

    kind = "none"

    def element(self, d: AircraftDescription) -> etree._Element:
        propulsion = etree.Element("propulsion")
        comment(propulsion, "no engine (propulsion kind 'none')" + (f": {d.propulsion.note}"
                                                                     if d.propulsion.note else ""))
        return propulsion

    def files(self, d: AircraftDescription) -> dict:
        return {}

    def systems(self, d: AircraftDescription) -> list:
        return []

    def input_properties(self, spec: InputSpec) -> list:
        raise TypeError(f"input {spec.name}: an aircraft without propulsion has no propulsion inputs")

    def throttle_position_property(self) -> Optional[str]:
        return None


#: propulsion kind -> its generator part
PARTS = {"electric_propeller": ElectricPart(), "none": NoPropulsionPart(),
         "coefficient_terms": CoefficientTermsPart(), "table_engine_propeller": TableEnginePart()}


def propulsion_part(d: AircraftDescription):
    """The generator part of ``d``'s propulsion kind."""
    return PARTS[d.propulsion.kind]
