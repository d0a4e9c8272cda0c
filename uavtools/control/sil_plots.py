"""The series a SIL run's surface plot draws (``sil_surfaces.png``): every surface's position and
the command its servo was given, in one convention.

The log's ``cmd_<input>`` are the aircraft's *inputs* (trim + open-loop signal + the controller's
perturbation); a surface is driven by the sum of gain x input over the inputs that drive it (an
``l_aileron`` by the ``l_aileron`` input and, with gain -1, the combined ``aileron`` input, where
the trim's aileron lives). The command a surface's position follows is that sum, the servo's
target (:meth:`~uavtools.describe.input_registry.ControlRegistry.surface_commands`), trim included, as
the position is: plotting the input ``cmd_l_aileron`` against ``l_aileron_pos`` showed them apart
by the trim's aileron (0.57 deg on the Ultra Stick 25e) in steady flight.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

__all__ = ["SurfaceSeries", "surface_series"]


@dataclass(frozen=True)
class SurfaceSeries:
    """One panel of the surface plot.

    Attributes
    ----------
    name : str
        The surface (or ``throttle``).
    position : numpy.ndarray
        Its logged position at every frame, SI (rad; throttle 0..1).
    command : numpy.ndarray or None
        The command it followed at every frame, same unit and convention (None if the log has none).
    unit : str
        SI unit of both (``rad`` or ``1``).
    display_scale : float
        Factor to the plotted unit (rad -> deg).
    display_unit : str
    """

    name: str
    position: np.ndarray
    command: Optional[np.ndarray]
    unit: str
    display_scale: float
    display_unit: str


def surface_series(log, registry=None) -> dict[str, SurfaceSeries]:
    """The position and the command of every surface (``<name>_pos`` in ``log``) and the throttle.

    Parameters
    ----------
    log : SimulationLog
        A run's log (``<surface>_pos`` and ``cmd_<input>`` signals).
    registry : ControlRegistry, optional
        The aircraft's inputs and what they drive (a trim's ``registry``): the command of a surface
        is its servo's target, the gain-weighted sum of its inputs. Without it, the input of the
        surface's own name (``cmd_<surface>``) is taken as its command.

    Returns
    -------
    dict
        Surface name -> :class:`SurfaceSeries`, in the log's order.
    """
    inputs = {n[len("cmd_"):]: np.asarray(log[n]) for n in log.signals if n.startswith("cmd_")}
    surfaces = set(registry.surfaces) if registry is not None else set()
    targets = registry.surface_commands(inputs) if registry is not None and surfaces else {}
    out = {}
    for signal in log.signals:
        if not signal.endswith("_pos"):
            continue
        name = signal[:-len("_pos")]
        if name in surfaces:
            command = np.broadcast_to(np.asarray(targets[name], dtype=float), (len(log),))
        else:
            command = inputs.get(name)
        throttle = name == "throttle"
        out[name] = SurfaceSeries(name, np.asarray(log[signal]), command, "1" if throttle else "rad",
                                  1.0 if throttle else 180.0 / math.pi, "1" if throttle else "deg")
    return out
