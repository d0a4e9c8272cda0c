"""Where uavtools keeps its JSBSim data: the default JSBSim root and the file names in it.

A leaf module: the generator (:mod:`uavtools.generate`), which writes the tree, and the JSBSim adapter
(:mod:`uavtools.fdm`), which reads it, both import it, and it imports nothing of uavtools.

Layout of a JSBSim root written by ``uavtools build``::

    aircraft/<name>/<name>.xml                 the aircraft
    aircraft/<name>/Engines/*.xml              engine and propeller
    aircraft/<name>/Systems/*.xml              flight controls, propulsion systems, external inputs
    aircraft/<name>/script_start.xml           initial condition of the CLI scripts
    aircraft/<name>/uavtools.json              the aircraft's interface for the Python layer: its
                                               inputs and the properties they drive, actuators,
                                               sensors, propulsion kind (INTERFACE_FILE)
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["default_root", "default_checkcases", "aircraft_folder", "INTERFACE_FILE", "MAX_INTERFACE_BYTES", "SCRIPT_START_IC"]

#: the Python-layer interface written beside each generated aircraft
INTERFACE_FILE = "uavtools.json"
#: largest interface file read, bytes (the generated ones have about 10 kB)
MAX_INTERFACE_BYTES = 4 * 1024 * 1024
#: the initial condition every generated aircraft carries (JSBSim ``load_ic`` name)
SCRIPT_START_IC = "script_start"


def default_root() -> Path:
    """The JSBSim root uavtools reads and writes by default.

    ``$UAVTOOLS_ROOT`` if set; otherwise the project's committed ``aircraft_xml/`` when uavtools runs
    from its source tree (a checkout or an editable install); otherwise ``./aircraft_xml``.
    """
    env = os.environ.get("UAVTOOLS_ROOT")
    if env:
        return Path(env)
    checkout = Path(__file__).resolve().parents[1]
    if (checkout / "pyproject.toml").is_file() and (checkout / "aircraft_xml").is_dir():
        return checkout / "aircraft_xml"
    return Path.cwd() / "aircraft_xml"


def default_checkcases() -> Path:
    """The stored check cases (``checkcases/`` of the project, as ``aircraft_xml/``)."""
    checkout = Path(__file__).resolve().parents[1]
    if (checkout / "pyproject.toml").is_file() and (checkout / "checkcases").is_dir():
        return checkout / "checkcases"
    return Path.cwd() / "checkcases"


def aircraft_folder(root, aircraft: str) -> Path:
    """``<root>/aircraft/<aircraft>``."""
    return Path(root) / "aircraft" / aircraft
