"""The part of a description the Python layer needs at run time, as one JSON-ready object.

:class:`AircraftInterface` holds the input registry, the actuators (servo and saturation data), the
sensors, the propulsion kind and the flat-Earth origin of an aircraft. The generator writes it beside
the aircraft's JSBSim files (``aircraft/<name>/uavtools.json``, with the JSBSim property each input
drives), so that a JSBSim root built by uavtools is self-contained: the plant, the trim, the servos
and the sensors of any aircraft in it come from there, not from a lookup by name. SI units, radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Mapping, Optional

from .input_registry import ControlRegistry
from .model import Actuator, Sensor, Sensors, ThrottleLimits

if TYPE_CHECKING:
    from .model import AircraftDescription

__all__ = ["AircraftInterface", "INTERFACE_FORMAT"]

#: version of the interface file layout
INTERFACE_FORMAT = 1


@dataclass(frozen=True)
class AircraftInterface:
    """Inputs, actuators, sensors and propulsion kind of one aircraft.

    Attributes
    ----------
    name, title : str
    inputs : ControlRegistry
    actuators : mapping of str to Actuator
        The servo-driven surfaces.
    throttle : ThrottleLimits or None
        The throttle's saturation (None without a throttle).
    sensors : Sensors
    propulsion_kind : str
        The description's propulsion kind (``electric_propeller``, ``none``, ...).
    origin_latitude_rad : float
        Latitude of the aircraft's start (the flat-Earth origin), rad.
    state_set : str
        The state set of its linear models and derivatives (``umn`` or ``fdc``).
    trim_defaults : mapping of str to float or None
        Its own defaults of trim flight fields (None: free), over the UMN ones.
    fuel_capacity_kg : float
        Fuel it can carry, kg (0: none).
    """

    name: str
    title: str
    inputs: ControlRegistry
    actuators: Mapping[str, Actuator]
    throttle: Optional[ThrottleLimits]
    sensors: Sensors
    propulsion_kind: str
    origin_latitude_rad: float = 0.0
    extra: Mapping[str, object] = field(default_factory=dict)
    state_set: str = "umn"
    trim_defaults: Mapping[str, Optional[float]] = field(default_factory=dict)
    fuel_capacity_kg: float = 0.0

    def to_dict(self) -> dict:
        fuel = {"fuel_capacity_kg": self.fuel_capacity_kg} if self.fuel_capacity_kg else {}
        return {
            "name": self.name, "title": self.title, "inputs": self.inputs.to_dict(),
            "actuators": {name: {"bandwidth_hz": _finite_or_none(a.bandwidth_hz),
                                 "rate_limit_rad_s": _finite_or_none(a.rate_limit_rad_s),
                                 "position_min_rad": a.position_min_rad,
                                 "position_max_rad": a.position_max_rad, "source": a.source}
                          for name, a in self.actuators.items()},
            "throttle": None if self.throttle is None else {
                "position_min": self.throttle.position_min, "position_max": self.throttle.position_max,
                "source": self.throttle.source},
            "sensors": {"noise_on": self.sensors.noise_on, "sample_time_s": self.sensors.sample_time_s,
                        "note": self.sensors.note,
                        "channels": {name: {"noise_psd": c.noise_psd, "bias": c.bias,
                                            "scale_factor": c.scale_factor, "seed": c.seed,
                                            "unit": c.unit, "source": c.source}
                                     for name, c in self.sensors.channels.items()}},
            "propulsion_kind": self.propulsion_kind,
            "origin_latitude_rad": self.origin_latitude_rad,
            "state_set": self.state_set,
            "trim_defaults": dict(self.trim_defaults),
            **fuel,
        }

    @classmethod
    def from_description(cls, d: "AircraftDescription") -> "AircraftInterface":
        """The run-time part of an aircraft description."""
        latitude = d.initial_condition.values.get("latitude")
        return cls(d.name, d.title, d.inputs, dict(d.actuators), d.throttle, d.sensors,
                   d.propulsion.kind, latitude.value if latitude is not None else 0.0,
                   state_set=d.analysis.state_set, trim_defaults=dict(d.analysis.trim_defaults),
                   fuel_capacity_kg=(d.mass_properties.fuel.capacity.value
                                     if d.mass_properties.fuel else 0.0))

    @classmethod
    def from_dict(cls, d: Mapping) -> "AircraftInterface":
        actuators = {name: Actuator(name, _none_as_infinite(a["bandwidth_hz"]),
                                    _none_as_infinite(a["rate_limit_rad_s"]),
                                    a["position_min_rad"], a["position_max_rad"], a.get("source", ""))
                     for name, a in d["actuators"].items()}
        t = d.get("throttle")
        throttle = None if t is None else ThrottleLimits(t["position_min"], t["position_max"],
                                                         t.get("source", ""))
        s = d["sensors"]
        channels = {name: Sensor(name, c["noise_psd"], c["bias"], c["scale_factor"], int(c["seed"]),
                                 c["unit"], c.get("source", ""))
                    for name, c in s["channels"].items()}
        sensors = Sensors(bool(s["noise_on"]), float(s["sample_time_s"]), channels, s.get("note", ""))
        return cls(d["name"], d.get("title", d["name"]), ControlRegistry.from_dict(d["inputs"]),
                   actuators, throttle, sensors, d["propulsion_kind"],
                   float(d.get("origin_latitude_rad", 0.0)), state_set=d.get("state_set", "umn"),
                   trim_defaults={k: (None if v is None else float(v))
                                  for k, v in d.get("trim_defaults", {}).items()},
                   fuel_capacity_kg=float(d.get("fuel_capacity_kg", 0.0)))


def _finite_or_none(value: float):
    """JSON has no infinity: an unlimited servo (no dynamics) is written as null."""
    return value if math.isfinite(value) else None


def _none_as_infinite(value) -> float:
    return math.inf if value is None else float(value)
