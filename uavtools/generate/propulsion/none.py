"""Propulsion kind ``none`` (model: :mod:`uavtools.describe.propulsion.none`): an empty
``<propulsion>`` (a glider); no engine files, no inputs."""

from __future__ import annotations

from lxml import etree

from ...describe.input_registry import InputSpec
from ...describe.model import AircraftDescription
from ...describe.propulsion.none import NoPropulsion
from ..xmltree import comment
from .base import PropulsionPart

__all__ = ["NoPropulsionPart"]


class NoPropulsionPart(PropulsionPart):
    """``kind = "none"``: an empty ``<propulsion>`` (a glider); no engine files, no inputs."""

    kind = NoPropulsion.kind

    def element(self, d: AircraftDescription) -> etree._Element:
        """An empty ``<propulsion>`` with a comment saying so."""
        propulsion = etree.Element("propulsion")
        comment(propulsion, "no engine (propulsion kind 'none')" + (f": {d.propulsion.note}"
                                                                     if d.propulsion.note else ""))
        return propulsion

    def input_properties(self, spec: InputSpec) -> list:
        """None: an aircraft without propulsion has no propulsion inputs."""
        raise TypeError(f"input {spec.name}: an aircraft without propulsion has no propulsion inputs")
