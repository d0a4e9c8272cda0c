"""The inputs of a loaded aircraft: the registry and the JSBSim property each input writes.

* **uavtools aircraft**: the registry of the aircraft's interface file (:mod:`uavtools.fdm.aircraft_link`):
  surface-driving inputs write their direct inputs ``fcs/direct/<name>-rad`` (rad, the description's
  signs), which bypass JSBSim's servo; the throttle writes ``fcs/throttle-cmd-norm``.
* **any other JSBSim aircraft** (e.g. the stock ``c172x``): JSBSim's normalised pilot commands,
  ``elevator -> fcs/elevator-cmd-norm``, ``aileron -> fcs/aileron-cmd-norm``,
  ``rudder -> fcs/rudder-cmd-norm``, ``flap -> fcs/flap-cmd-norm`` (each -1..1, flap 0..1) and
  ``throttle -> fcs/throttle-cmd-norm`` of every engine (0..1). The aircraft's own FCS turns them
  into surface positions with its signs (for JSBSim's stock aircraft a positive elevator command is
  nose down). With several engines each also has its own ``throttle[i]`` (0..1, held at 0 by
  default), and engine i's command is the sum ``throttle + throttle[i]``: the UMN rule for
  combined inputs (:meth:`ControlRegistry.combined`) makes a trim target of ``throttle[1] = 0``
  hold the ganged throttle at 0 and free the other engines' own throttles, an engine-out trim.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..describe.input_registry import ControlRegistry, InputSpec
from . import properties as P

__all__ = ["ControlInput", "PropertyWriter", "control_inputs", "standard_registry", "engine_throttle",
           "engine_command"]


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
    commands = ()
    if n_engines == 1:
        specs.append(InputSpec("throttle", "1 (JSBSim throttle command)", 0.0, 1.0, {}, "thrust",
                               source="JSBSim fcs/throttle-cmd-norm"))
        properties["throttle"] = (P.throttle_cmd(0),)
    elif n_engines:
        commands = tuple(engine_command(i) for i in range(n_engines))
        specs.append(InputSpec("throttle", "1 (JSBSim throttle command)", 0.0, 1.0,
                               {c: 1.0 for c in commands}, "thrust",
                               source="JSBSim fcs/throttle-cmd-norm of every engine (ganged), "
                                      "added to each engine's own throttle[i]"))
        properties["throttle"] = tuple(P.throttle_cmd(i) for i in range(n_engines))
        for i, command in enumerate(commands):
            name = engine_throttle(i)
            specs.append(InputSpec(name, "1 (JSBSim throttle command)", 0.0, 1.0, {command: 1.0},
                                   None, trim=0.0,
                                   source=f"JSBSim {P.throttle_cmd(i)}, added to the ganged throttle"))
            properties[name] = (P.throttle_cmd(i),)
    for name, role, (low, high), trim in _STANDARD:
        prop = P.PILOT_COMMAND[role][1]
        if pm.hasNode(prop):
            specs.append(InputSpec(name, "1 (JSBSim normalised command)", low, high, {}, role,
                                   trim=trim, linear_model=trim is None, source=f"JSBSim {prop}"))
            properties[name] = (prop,)
    return ControlRegistry(specs, commands=commands), properties


class PropertyWriter:
    """Writes input values to their JSBSim properties, adding where several inputs share one.

    Each property is written once per call with the sum of the inputs that write it (the ganged
    ``throttle`` and an engine's own ``throttle[i]`` share ``fcs/throttle-cmd-norm[i]``); a
    property only one input writes gets that input's value as it is.

    Parameters
    ----------
    property_manager : jsbsim property manager
    controls : sequence of ControlInput
        The inputs, in the order of the values written.
    """

    def __init__(self, property_manager, controls):
        columns: dict[str, list[int]] = {}
        for k, control in enumerate(controls):
            for prop in control.properties:
                columns.setdefault(prop, []).append(k)
        node = property_manager.get_node
        self._single = [(node(p, True).set_double_value, c[0]) for p, c in columns.items() if len(c) == 1]
        self._summed = [(node(p, True).set_double_value, tuple(c)) for p, c in columns.items() if len(c) > 1]
        #: per input, the (setter, columns) of every property it writes
        self._by_input = [[(node(p, True).set_double_value, tuple(c)) for p, c in columns.items() if k in c]
                          for k in range(len(controls))]
        self._values = [0.0] * len(controls)

    def write(self, values) -> None:
        """Write every input (``values`` in the inputs' order)."""
        values = [float(v) for v in values]
        self._values = values
        for setter, k in self._single:
            setter(values[k])
        for setter, ks in self._summed:
            setter(math.fsum(values[k] for k in ks))

    def rewrite(self) -> None:
        """Write the last written values again (after JSBSim changed the properties itself)."""
        self.write(self._values)

    def write_one(self, k: int, value: float) -> None:
        """Write input ``k`` alone (the others keep their last written values)."""
        self._values[k] = float(value)
        for setter, ks in self._by_input[k]:
            setter(math.fsum(self._values[j] for j in ks) if len(ks) > 1 else self._values[k])


def engine_throttle(index: int) -> str:
    """The name of engine ``index``'s own throttle input (``throttle[1]``)."""
    return f"throttle[{index}]"


def engine_command(index: int) -> str:
    """The name of engine ``index``'s throttle command in the registry (``engine[1]``)."""
    return f"engine[{index}]"


def control_inputs(session) -> tuple[ControlRegistry, dict[str, ControlInput]]:
    """The registry of the loaded aircraft and its inputs, keyed by name, in registry order."""
    if session.link is not None:
        registry = session.link.interface.inputs
        properties = session.link.input_properties
    else:
        registry, properties = standard_registry(session.fdm)
    return registry, {spec.name: ControlInput(spec, tuple(properties[spec.name])) for spec in registry}
