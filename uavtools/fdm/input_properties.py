"""The inputs of a loaded aircraft: the registry and the JSBSim property each input writes.

* **uavtools aircraft**: the registry of the aircraft's interface file (:mod:`uavtools.fdm.aircraft_link`):
  surface-driving inputs write their direct inputs ``fcs/direct/<name>-rad`` (rad, the description's
  signs), which bypass JSBSim's servo; the throttle writes ``fcs/throttle-cmd-norm``.
* **any other JSBSim aircraft** (e.g. the stock ``c172x``): JSBSim's normalised pilot commands,
  ``elevator -> fcs/elevator-cmd-norm``, ``aileron -> fcs/aileron-cmd-norm``,
  ``rudder -> fcs/rudder-cmd-norm``, ``flap -> fcs/flap-cmd-norm`` (each -1..1, flap 0..1) and
  ``throttle -> fcs/throttle-cmd-norm`` of every engine (0..1). The aircraft's own FCS turns them
  into surface positions with its signs (for JSBSim's stock aircraft a positive elevator command is
  nose down).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..describe.input_registry import ControlRegistry, InputSpec
from . import properties as P

__all__ = ["ControlInput", "control_inputs", "standard_registry"]


@dataclass(frozen=True)
class ControlInput:
    """One input of a loaded aircraft: its registry entry and the properties it writes."""

    spec: InputSpec
    properties: tuple[str, ...]

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def unit(self) -> str:
        return self.spec.unit

    @property
    def minimum(self) -> float:
        return self.spec.minimum

    @property
    def maximum(self) -> float:
        return self.spec.maximum

    def describe(self) -> str:
        return self.spec.describe()


#: JSBSim's standard pilot commands as inputs: name, role, range, trim default (the flaps are held
#: and, as in the UMN models, not an input of the linear models)
_STANDARD = (("elevator", "pitch", (-1.0, 1.0), None), ("rudder", "yaw", (-1.0, 1.0), None),
             ("aileron", "roll", (-1.0, 1.0), None), ("flap", "flap", (0.0, 1.0), 0.0))


def standard_registry(fdm) -> tuple[ControlRegistry, dict]:
    """The registry of an aircraft without an interface file: JSBSim's standard pilot commands."""
    pm = fdm.get_property_manager()
    n_engines = fdm.get_propulsion().get_num_engines()
    specs, properties = [], {}
    if n_engines:
        specs.append(InputSpec("throttle", "1 (JSBSim throttle command)", 0.0, 1.0, {}, "thrust",
                               source="JSBSim fcs/throttle-cmd-norm of every engine"))
        properties["throttle"] = tuple(P.throttle_cmd(i) for i in range(n_engines))
    for name, role, (low, high), trim in _STANDARD:
        prop = P.PILOT_COMMAND[role][1]
        if pm.hasNode(prop):
            specs.append(InputSpec(name, "1 (JSBSim normalised command)", low, high, {}, role,
                                   trim=trim, linear_model=trim is None, source=f"JSBSim {prop}"))
            properties[name] = (prop,)
    return ControlRegistry(specs), properties


def control_inputs(session) -> tuple[ControlRegistry, dict[str, ControlInput]]:
    """The registry of the loaded aircraft and its inputs, keyed by name, in registry order."""
    if session.link is not None:
        registry = session.link.interface.inputs
        properties = session.link.input_properties
    else:
        registry, properties = standard_registry(session.fdm)
    return registry, {spec.name: ControlInput(spec, tuple(properties[spec.name])) for spec in registry}
