"""The input registry of an aircraft: its named commands, what each drives, and the trim rules.

Every command the trim, the linearization and the simulation speak of (``throttle``, ``elevator``,
the combined ``aileron``, the Beaver's ``n`` ...) is an :class:`InputSpec` of the aircraft's
:class:`ControlRegistry`, data of the aircraft, not code. An input *drives* one or more actuators
with gains: an individual surface input drives its surface with gain 1 (its *own* input); a combined
input spreads onto several (UMN: ``aileron`` drives ``l_aileron`` with -1 and ``r_aileron`` with
+1); the throttle drives the throttle actuator, which feeds the propulsion. The actuator command of
a surface is the sum of gain x input over the inputs driving it (:meth:`ControlRegistry.surface_commands`).

Roles name what an input is for, independently of its name: ``thrust``, ``pitch``, ``roll``, ``yaw``
and ``flap``. The linear models pick their inputs by role (longitudinal: pitch and thrust; lateral:
roll and yaw), and the generator connects JSBSim's standard pilot commands (what FlightGear and
JSBSim scripts drive) by role, with ``pilot_sense`` the sign between that command and the input.

Trim defaults: an input with ``trim = None`` is an unknown of the trim unless targeted; one with a
number is held there unless targeted. A combined input that is free by default gives way when one
of its components is targeted (it is held at 0 and the other components become free), and it may
not be targeted together with a component: the UMN ``trim_UAV`` aileron rule, for any combined input.
Nothing here knows JSBSim.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Optional, Sequence

__all__ = ["InputSpec", "ControlRegistry", "ROLES"]

#: what an input is for; the linear models and the pilot-command mapping use these
ROLES = ("thrust", "pitch", "roll", "yaw", "flap")


@dataclass(frozen=True)
class InputSpec:
    """One input: its unit and range, the actuators it drives, its role and trim default.

    Attributes
    ----------
    name : str
    unit : str
        SI unit (``rad`` for surfaces, ``1`` for a throttle).
    minimum, maximum : float
        The range in which every actuator it drives stays within its limits.
    drives : mapping of str to float
        Actuator -> gain.
    role : str or None
        One of :data:`ROLES`.
    pilot_sense : float
        +1 or -1: the sign of this input for a positive JSBSim pilot command of its role.
    trim : float or None
        Held value in a trim unless targeted; ``None``: free.
    linear_model : bool
        Whether the full linear model has this input.
    source : str
    """

    name: str
    unit: str
    minimum: float
    maximum: float
    drives: Mapping[str, float]
    role: Optional[str] = None
    pilot_sense: float = 1.0
    trim: Optional[float] = None
    linear_model: bool = True
    source: str = ""

    def describe(self) -> str:
        return f"{self.name} ({self.minimum:g}..{self.maximum:g} {self.unit})"

    def to_dict(self) -> dict:
        return {"name": self.name, "unit": self.unit, "minimum": self.minimum,
                "maximum": self.maximum, "drives": dict(self.drives), "role": self.role,
                "pilot_sense": self.pilot_sense, "trim": self.trim,
                "linear_model": self.linear_model, "source": self.source}

    @classmethod
    def from_dict(cls, d: Mapping) -> "InputSpec":
        return cls(d["name"], d["unit"], float(d["minimum"]), float(d["maximum"]),
                   {k: float(v) for k, v in d["drives"].items()}, d.get("role"),
                   float(d.get("pilot_sense", 1.0)),
                   None if d.get("trim") is None else float(d["trim"]),
                   bool(d.get("linear_model", True)), d.get("source", ""))


@dataclass(frozen=True)
class ControlRegistry:
    """The inputs of an aircraft in their order, and its servo-driven surfaces.

    Parameters
    ----------
    inputs : sequence of InputSpec
        In the aircraft's order (the order of trim results and linear models).
    surfaces : sequence of str
        The actuators with servo dynamics (the others, e.g. the throttle, only saturate).
    commands : sequence of str
        Commands without servo dynamics that several inputs add into, as inputs add into a
        surface: the throttle command of each engine of a multi-engine aircraft, which the
        ganged ``throttle`` and the engine's own ``throttle[i]`` drive together (so the UMN rule
        for combined inputs applies to them: a targeted engine throttle holds the ganged one at
        0 and frees the other engines').
    """

    inputs: Sequence[InputSpec]
    surfaces: Sequence[str] = ()
    commands: Sequence[str] = ()
    _by_name: dict = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "inputs", tuple(self.inputs))
        object.__setattr__(self, "surfaces", tuple(self.surfaces))
        object.__setattr__(self, "commands", tuple(self.commands))
        object.__setattr__(self, "_by_name", {spec.name: spec for spec in self.inputs})

    # --- lookup -------------------------------------------------------------------------------------
    @property
    def names(self) -> tuple[str, ...]:
        return tuple(spec.name for spec in self.inputs)

    def __contains__(self, name) -> bool:
        return name in self._by_name

    def __getitem__(self, name: str) -> InputSpec:
        return self._by_name[name]

    def __iter__(self):
        return iter(self.inputs)

    def __len__(self) -> int:
        return len(self.inputs)

    def by_role(self, role: str) -> Optional[str]:
        """The input of a role, or None."""
        return next((spec.name for spec in self.inputs if spec.role == role), None)

    def own_input(self, surface: str) -> Optional[str]:
        """The input that drives ``surface`` alone with gain 1 (its position command), or None."""
        return next((spec.name for spec in self.inputs if dict(spec.drives) == {surface: 1.0}), None)

    def combined(self) -> dict[str, tuple[str, ...]]:
        """Inputs that drive several surfaces (or :attr:`commands`), with the own inputs of those
        surfaces (components)."""
        out = {}
        for spec in self.inputs:
            surfaces = [s for s in spec.drives if s in self.surfaces or s in self.commands]
            if len(surfaces) > 1:
                out[spec.name] = tuple(c for c in (self.own_input(s) for s in surfaces) if c)
        return out

    def linear_model_inputs(self) -> tuple[str, ...]:
        return tuple(spec.name for spec in self.inputs if spec.linear_model)

    # --- what the inputs do -------------------------------------------------------------------------
    def surface_commands(self, values: Mapping[str, object]) -> dict:
        """The command of every surface: sum of gain x input over the inputs driving it.

        Works on numbers and on numpy arrays alike (``values`` may hold either); inputs missing from
        ``values`` count as 0.
        """
        out: dict = {}
        for spec in self.inputs:
            if spec.name not in values:
                continue
            value = values[spec.name]
            for surface, gain in spec.drives.items():
                if surface not in self.surfaces:
                    continue
                term = value if gain == 1.0 else gain * value
                out[surface] = out[surface] + term if surface in out else term
        for surface in self.surfaces:
            out.setdefault(surface, 0.0)
        return {s: out[s] for s in self.surfaces}

    def surface_plan(self, input_names) -> list:
        """For every surface, its terms as ``(index into input_names, gain)`` in registry order:
        ``surface_commands`` of a plain list of numbers, without dictionaries (the per-frame form;
        same arithmetic, same order)."""
        index = {n: i for i, n in enumerate(input_names)}
        plan = []
        for surface in self.surfaces:
            plan.append([(index[spec.name], spec.drives[surface]) for spec in self.inputs
                         if surface in spec.drives and spec.name in index])
        return plan

    def spread_combined(self, values: Mapping[str, float]) -> dict:
        """Inputs with every combined input spread onto its components and then 0 (UMN 2011
        ``trim_UAV``'s ``TrimCondition.Inputs``): the same surface commands, in individual inputs."""
        out = dict(values)
        for name, components in self.combined().items():
            if name not in out or not components:
                continue
            spec = self[name]
            for component in components:
                surface = next(iter(self[component].drives))
                if component in out:
                    out[component] = out[component] + spec.drives[surface] * out[name]
            out[name] = 0.0
        return out

    # --- the interface file ---------------------------------------------------------------------------
    def to_dict(self) -> dict:
        out = {"inputs": [spec.to_dict() for spec in self.inputs], "surfaces": list(self.surfaces)}
        if self.commands:
            out["commands"] = list(self.commands)
        return out

    @classmethod
    def from_dict(cls, d: Mapping) -> "ControlRegistry":
        return cls([InputSpec.from_dict(x) for x in d["inputs"]], d.get("surfaces", ()),
                   d.get("commands", ()))
