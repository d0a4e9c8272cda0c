"""uavtools: a JSBSim-backed flight-dynamics toolchain for small UAVs.

describe aircraft (:mod:`uavtools.describe`) -> generate JSBSim XML (:mod:`uavtools.generate`)
-> run JSBSim (:mod:`uavtools.fdm`) -> trim (:mod:`uavtools.trimming`) -> linearize
(:mod:`uavtools.linearization`).
"""

from .describe import (AircraftDescription, DescriptionError, builtin_descriptions, load_builtin,
                       load_description)
from .generate import build
from .linearization import LinearModels, linearize
from .trimming import (TrimError, TrimResult, TrimTargetError, climb, climbing_turn, level_turn,
                       pull_up, sideslip, skidding_turn, steady_roll, straight_and_level, trim)

__version__ = "0.1.0"
__all__ = ["AircraftDescription", "DescriptionError", "build", "builtin_descriptions",
           "load_builtin", "load_description", "trim", "TrimResult", "TrimError", "TrimTargetError",
           "straight_and_level", "climb", "level_turn", "climbing_turn", "sideslip", "pull_up",
           "steady_roll", "skidding_turn", "linearize", "LinearModels", "__version__"]
