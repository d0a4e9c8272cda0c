"""uavtools: a JSBSim-backed flight-dynamics toolchain for small UAVs.

describe aircraft (:mod:`uavtools.describe`) -> generate JSBSim XML (:mod:`uavtools.generate`)
-> run JSBSim (:mod:`uavtools.fdm`).
"""

from .describe import (AircraftDescription, DescriptionError, builtin_descriptions, load_builtin,
                       load_description)
from .generate import build

__version__ = "0.1.0"
__all__ = ["AircraftDescription", "DescriptionError", "build", "builtin_descriptions",
           "load_builtin", "load_description", "__version__"]
