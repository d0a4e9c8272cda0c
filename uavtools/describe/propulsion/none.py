"""Propulsion kind ``none``: no engine (a glider). Generator part:
:mod:`uavtools.generate.propulsion.none`."""

from __future__ import annotations

from dataclasses import dataclass

from ..sections import Section
from .registry import PropulsionKind, PropulsionModel, register

__all__ = ["NoPropulsion", "load", "KIND"]


@dataclass(frozen=True)
class NoPropulsion(PropulsionModel):
    """``kind = "none"``: no engine (a glider)."""

    note: str = ""
    kind = "none"


def load(s: Section) -> NoPropulsion:
    """The ``[propulsion]`` section of kind ``none``: a note at most."""
    note = s.string("note", "")
    s.finish(["kind", "note"])
    return NoPropulsion(note)


KIND = register(PropulsionKind(NoPropulsion, load, "uavtools.generate.propulsion.none:NoPropulsionPart",
                               throttle=False))
