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
from typing import Optional

__all__ = ["default_root", "default_build_root", "default_checkcases", "project_scripts", "source_tree",
           "aircraft_folder", "INTERFACE_FILE", "MAX_INTERFACE_BYTES", "SCRIPT_START_IC", "INSTALLED_ROOT",
           "INSTALLED_CHECKCASES"]

#: the Python-layer interface written beside each generated aircraft
INTERFACE_FILE = "uavtools.json"
#: largest interface file read, bytes (the generated ones have about 10 kB)
MAX_INTERFACE_BYTES = 4 * 1024 * 1024
#: the initial condition every generated aircraft carries (JSBSim ``load_ic`` name)
SCRIPT_START_IC = "script_start"
#: where a wheel carries the committed ``aircraft_xml/`` and ``checkcases/`` inside the package
#: (``pyproject.toml`` maps the packages ``uavtools.aircraft_xml`` and ``uavtools.stored_checkcases``
#: onto those folders)
INSTALLED_ROOT = "aircraft_xml"
INSTALLED_CHECKCASES = "stored_checkcases"


def source_tree() -> Optional[Path]:
    """The project folder when uavtools runs from its source tree (a checkout or an editable
    install: ``pyproject.toml`` beside the package), else None (an installed wheel)."""
    checkout = Path(__file__).resolve().parents[1]
    return checkout if (checkout / "pyproject.toml").is_file() else None


def _package_data(name: str) -> Path:
    """A data folder that an installed wheel carries inside the package (``uavtools/<name>``)."""
    return Path(__file__).resolve().parent / name


def default_root() -> Path:
    """The JSBSim root uavtools reads by default.

    ``$UAVTOOLS_ROOT`` if set; otherwise the project's committed ``aircraft_xml/`` when uavtools runs
    from its source tree (a checkout or an editable install); otherwise the generated aircraft an
    installed wheel carries as package data (``uavtools/aircraft_xml``, the same files byte for byte).
    """
    env = os.environ.get("UAVTOOLS_ROOT")
    if env:
        return Path(env)
    tree = source_tree()
    if tree is not None and (tree / "aircraft_xml").is_dir():
        return tree / "aircraft_xml"
    return _package_data(INSTALLED_ROOT)


def default_build_root() -> Path:
    """The JSBSim root ``uavtools build`` writes by default: ``$UAVTOOLS_ROOT``, else the project's
    ``aircraft_xml/`` in a source tree, else ``./aircraft_xml`` (an installed package's own data is
    never rewritten)."""
    env = os.environ.get("UAVTOOLS_ROOT")
    if env:
        return Path(env)
    tree = source_tree()
    if tree is not None:
        return tree / "aircraft_xml"
    return Path.cwd() / "aircraft_xml"


def default_checkcases() -> Path:
    """The stored check cases: the project's ``checkcases/`` in a source tree, else the copy an
    installed wheel carries (``uavtools/stored_checkcases``)."""
    tree = source_tree()
    if tree is not None and (tree / "checkcases").is_dir():
        return tree / "checkcases"
    return _package_data(INSTALLED_CHECKCASES)


def project_scripts() -> Optional[Path]:
    """The project's committed JSBSim scripts (``scripts/``) in a source tree, else None."""
    tree = source_tree()
    return tree / "scripts" if tree is not None else None


def aircraft_folder(root, aircraft: str) -> Path:
    """``<root>/aircraft/<aircraft>``."""
    return Path(root) / "aircraft" / aircraft
