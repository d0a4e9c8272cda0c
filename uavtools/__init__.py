"""uavtools: a JSBSim-backed flight-dynamics toolchain for small UAVs.

describe aircraft (:mod:`uavtools.describe`) -> generate JSBSim XML (:mod:`uavtools.generate`)
-> run JSBSim (:mod:`uavtools.fdm`) -> trim (:mod:`uavtools.trimming`), linearize
(:mod:`uavtools.linearization`), simulate (:mod:`uavtools.simulation`) -> analyse and plot.

Every name loads its sub-module on first use, so the command line starts fast and a part that
does not need JSBSim (describing, generating XML) does not load it.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

__version__ = "0.1.0"

#: every public name and the sub-module it lives in; each loads on first use, so that
#: ``import uavtools.generate`` does not load JSBSim nor ``import uavtools`` python-control
_LAZY = {
    **dict.fromkeys(["AircraftDescription", "DescriptionError", "builtin_descriptions", "load_builtin",
                     "load_description"], "describe"),
    **dict.fromkeys(["InputError", "UavtoolsError"], "errors"),
    **dict.fromkeys(["Plant", "PlantSpec", "open_plant"], "fdm"),
    "build": "generate",
    **dict.fromkeys(["TrimError", "TrimResult", "TrimTargetError", "climb", "climbing_turn", "level_turn",
                     "pull_up", "sideslip", "skidding_turn", "steady_roll", "straight_and_level", "trim"],
                    "trimming"),
    **dict.fromkeys(["linearize", "LinearModels"], "linearization"),
    **dict.fromkeys(["simulate", "SimulationLog", "RunSettings"], "simulation"),
    "Environment": "environment", "derivatives": "state_derivatives",
}
__all__ = ["AircraftDescription", "DescriptionError", "UavtoolsError", "InputError", "Plant",
           "PlantSpec", "open_plant", "build", "builtin_descriptions",
           "load_builtin", "load_description", "trim", "TrimResult", "TrimError", "TrimTargetError",
           "straight_and_level", "climb", "level_turn", "climbing_turn", "sideslip", "pull_up",
           "steady_roll", "skidding_turn", "linearize", "LinearModels", "simulate", "SimulationLog", "RunSettings",
           "Environment", "derivatives", "__version__"]

if TYPE_CHECKING:
    from .describe import AircraftDescription, DescriptionError, builtin_descriptions, load_builtin, load_description
    from .environment import Environment
    from .errors import InputError, UavtoolsError
    from .fdm import Plant, PlantSpec, open_plant
    from .generate import build
    from .linearization import LinearModels, linearize
    from .simulation import RunSettings, SimulationLog, simulate
    from .state_derivatives import derivatives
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


def __getattr__(name):
    if name in _LAZY:
        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'uavtools' has no attribute {name!r}")
