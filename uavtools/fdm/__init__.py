"""The JSBSim adapter: the one place that knows JSBSim's property names and units.

Open an aircraft with :func:`open_plant` (a :class:`Plant`: JSBSim as ``xdot, y = f(x, u)`` in SI);
:class:`PlantSpec` reopens the same plant in another process. The modules: ``properties`` (names),
``units`` (ft, lbf, slug), ``session`` (loading, planets, messages), ``input_properties`` and ``aircraft_link``
(the aircraft's inputs), ``engines`` (how its engine is treated), ``initial`` (its initial
condition), ``frame`` (what a run reads and the winds it writes), ``jsbsim_trim`` (JSBSim's own
trim as a reference), ``mass``, ``errors``.

How the plant imposes a state (see ``../shared/notes/jsbsim-1.3.3-facts.md``): the airframe state goes
in through ``ic/*`` and ``run_ic()`` with the trim status set, which makes actuators pass-through and
integrates nothing. What happens to the engine depends on its kind (:mod:`uavtools.fdm.engines`): an
electric engine's propeller speed is a state the plant places exactly; other engines are marched to
their equilibrium; an aircraft without an engine has no engine state.

The names below are imported on first use, so that importing a sub-module that does not need
JSBSim (``units``, ``properties``, ``errors``) does not load the jsbsim module.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

_HOMES = {"Plant": "plant", "PlantSpec": "plant", "open_plant": "plant", "plant_for": "plant",
          "LoadError": "errors", "PlantError": "errors", "Session": "session", "open_fdm": "session"}

__all__ = ["LoadError", "Plant", "PlantError", "PlantSpec", "Session", "open_fdm", "open_plant",
           "plant_for"]

if TYPE_CHECKING:
    from .errors import LoadError, PlantError
    from .plant import Plant, PlantSpec, open_plant, plant_for
    from .session import Session, open_fdm


def __getattr__(name: str):
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{_HOMES[name]}", __name__), name)
    globals()[name] = value
    return value
