"""uavtools: a JSBSim-backed flight-dynamics toolchain for small UAVs.

describe aircraft (:mod:`uavtools.describe`) -> generate JSBSim XML (:mod:`uavtools.generate`)
-> run JSBSim (:mod:`uavtools.fdm`) -> trim (:mod:`uavtools.trimming`), linearize
(:mod:`uavtools.linearization`), simulate (:mod:`uavtools.simulation`) -> analyse and plot.

The heavier parts (python-control, matplotlib) load on first use, so the command line starts fast.
"""

from __future__ import annotations

import importlib

from .describe import AircraftDescription, DescriptionError, builtin_descriptions, load_builtin, load_description
from .errors import InputError, UavtoolsError
from .fdm import Plant, PlantSpec, open_plant
from .generate import build
from .trimming import (
    TrimError,
    TrimResult,
    TrimTargetError,
    climb,
    climbing_turn,
    level_turn,
    pull_up,
    sideslip,
    skidding_turn,
    steady_roll,
    straight_and_level,
    trim,
)

__version__ = "0.1.0"
_LAZY = {"linearize": "linearization", "LinearModels": "linearization", "simulate": "simulation",
         "SimulationLog": "simulation", "Environment": "environment", "derivatives": "state_derivatives"}
__all__ = ["AircraftDescription", "DescriptionError", "UavtoolsError", "InputError", "Plant",
           "PlantSpec", "open_plant", "build", "builtin_descriptions",
           "load_builtin", "load_description", "trim", "TrimResult", "TrimError", "TrimTargetError",
           "straight_and_level", "climb", "level_turn", "climbing_turn", "sideslip", "pull_up",
           "steady_roll", "skidding_turn", *_LAZY, "__version__"]


def __getattr__(name):
    if name in _LAZY:
        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'uavtools' has no attribute {name!r}")
