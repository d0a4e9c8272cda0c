"""The generator parts of the propulsion kinds: one module per kind (``electric``, ``table_engine``,
``coefficient_terms``, ``none``), the propeller they share and the part's interface
(:class:`~.base.PropulsionPart`). Each kind's entry in the registry of
:mod:`uavtools.describe.propulsion` names its part here; :func:`propulsion_part` finds it."""

from __future__ import annotations

from ...describe.model import AircraftDescription
from ...describe.propulsion import propulsion_kind
from .base import PropulsionPart

__all__ = ["PropulsionPart", "propulsion_part"]


def propulsion_part(d: AircraftDescription) -> PropulsionPart:
    """The generator part of ``d``'s propulsion kind (from the kind's registry entry)."""
    return propulsion_kind(d.propulsion.kind).generator_part()
