"""The errors of the JSBSim adapter: an aircraft that does not load, a state or input that cannot
be imposed. Both derive from :class:`uavtools.errors.UavtoolsError`."""

from __future__ import annotations

import re

from ..errors import UavtoolsError

__all__ = ["LoadError", "PlantError", "MissingPropertyError", "missing_property"]


class LoadError(UavtoolsError, RuntimeError):
    """JSBSim could not load an aircraft; the message carries JSBSim's own explanation."""


class PlantError(UavtoolsError, RuntimeError):
    """The state or inputs cannot be imposed on the JSBSim model."""


class MissingPropertyError(LoadError):
    """The aircraft reads a property that neither it nor JSBSim defines: one that FlightGear sets
    (``/sim/...``, ``/controls/...``) or a system the file leaves out. ``property`` names the first
    one met, ``properties`` every one found (each found by trying again with the ones before
    defined); the message says how to give them values (``define=`` of
    :func:`uavtools.fdm.open_plant`, ``--define`` on the command line)."""

    def __init__(self, aircraft: str, prop: str, more: tuple = ()):
        self.property = prop
        self.properties = (prop, *more)
        if not more:
            super().__init__(f"aircraft: {aircraft} reads the property {prop}, which neither it nor JSBSim "
                             f"defines (FlightGear or another program sets it); give it a value: "
                             f"--define {prop}=VALUE (Python: open_plant(..., define={{{prop!r}: VALUE}}))")
            return
        options = " ".join(f"--define {p}=VALUE" for p in self.properties)
        super().__init__(f"aircraft: {aircraft} reads {len(self.properties)} properties that neither it nor "
                         f"JSBSim defines (FlightGear or another program sets them): "
                         f"{', '.join(self.properties)}; give them values: {options} (Python: "
                         f"open_plant(..., define={{...}}))")


_MISSING = re.compile(r"The property (\S+) does not exist")


def missing_property(exc: BaseException) -> "str | None":
    """The property a JSBSim exception says does not exist, or None for any other exception."""
    match = _MISSING.search(str(exc))
    return match.group(1) if match else None
