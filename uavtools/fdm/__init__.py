"""The JSBSim adapter: the one place that knows JSBSim's property names and units.

Open an aircraft with :func:`open_plant` (a :class:`Plant`: JSBSim as ``xdot, y = f(x, u)`` in SI);
:class:`PlantSpec` reopens the same plant in another process. The modules: ``properties`` (names),
``units`` (ft, lbf, slug), ``session`` (loading, planets, messages), ``controls`` and ``interface``
(the aircraft's inputs), ``engines`` (how its engine is treated), ``initial`` (its initial
condition), ``frame`` (what a run reads and the winds it writes), ``jsbsim_trim`` (JSBSim's own
trim as a reference), ``mass``.
"""

from .plant import Plant, PlantError, PlantSpec, open_plant
from .session import LoadError, Session, open_fdm

__all__ = ["Plant", "PlantError", "PlantSpec", "open_plant", "LoadError", "Session", "open_fdm"]
