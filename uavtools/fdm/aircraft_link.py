"""Read an aircraft's interface file (``aircraft/<name>/uavtools.json``, written by the generator).

The file holds the aircraft's :class:`~uavtools.describe.aircraft_interface.AircraftInterface` (inputs,
actuators, sensors, propulsion kind, origin; SI units) and the JSBSim properties its inputs write.
An aircraft without one (e.g. JSBSim's stock aircraft) is driven through JSBSim's standard pilot
commands instead (:mod:`uavtools.fdm.input_properties`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Optional

from ..describe.aircraft_interface import INTERFACE_FORMAT, AircraftInterface
from ..errors import UavtoolsError
from ..layout import INTERFACE_FILE, MAX_INTERFACE_BYTES, aircraft_folder
from .errors import LoadError

__all__ = ["AircraftLink", "read_link", "MAX_INTERFACE_BYTES"]


@dataclass(frozen=True)
class AircraftLink:
    """An aircraft's interface and the JSBSim properties behind it.

    Attributes
    ----------
    interface : AircraftInterface
    input_properties : mapping of str to tuple of str
        The properties each input writes.
    surface_positions : mapping of str to str
        The position property (rad) of each surface.
    throttle_position : str or None
        The throttle after its saturation.
    """

    interface: AircraftInterface
    input_properties: Mapping[str, tuple]
    surface_positions: Mapping[str, str]
    throttle_position: Optional[str]


def read_link(root: Path, aircraft: str) -> Optional[AircraftLink]:
    """The interface of ``aircraft`` in ``root``, or None if it has no interface file."""
    path = aircraft_folder(root, aircraft) / INTERFACE_FILE
    if not path.exists():
        return None
    try:
        if not path.is_file() or path.stat().st_size > MAX_INTERFACE_BYTES:
            raise LoadError(f"{path}: not a regular file of at most {MAX_INTERFACE_BYTES} bytes")
        content = json.loads(path.read_text(encoding="utf-8"))
        if content.get("format") != INTERFACE_FORMAT:
            raise LoadError(f"{path}: interface format {content.get('format')!r}, this uavtools "
                            f"reads {INTERFACE_FORMAT}; rebuild the aircraft with 'uavtools build'")
        jsbsim = content["jsbsim"]
        return AircraftLink(AircraftInterface.from_dict(content["interface"]),
                            {k: tuple(v) for k, v in jsbsim["inputs"].items()},
                            dict(jsbsim["surface_positions"]), jsbsim.get("throttle_position"))
    except UavtoolsError:
        raise
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise LoadError(f"{path}: not a valid uavtools interface file ({type(exc).__name__}: {exc}); "
                        "rebuild the aircraft with 'uavtools build'") from None
