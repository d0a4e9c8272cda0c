"""The errors of the JSBSim adapter: an aircraft that does not load, a state or input that cannot
be imposed. Both derive from :class:`uavtools.errors.UavtoolsError`."""

from __future__ import annotations

from ..errors import UavtoolsError

__all__ = ["LoadError", "PlantError"]


class LoadError(UavtoolsError, RuntimeError):
    """JSBSim could not load an aircraft; the message carries JSBSim's own explanation."""


class PlantError(UavtoolsError, RuntimeError):
    """The state or inputs cannot be imposed on the JSBSim model."""
