"""Trim targets with the UMN ``trim_UAV`` field names, defaults and rules, resolved into a problem.

A target is a mapping of field name to value (SI units, radians) or ``None``. ``None`` frees a field
that would otherwise take a default (the UMN ``[]``). The fields are the flight variables
(:data:`FLIGHT_FIELDS`) and the aircraft's inputs (its registry, :mod:`uavtools.describe.input_registry`).
The rules (``../shared/notes/umn-sim-model.md`` section 9):

* defaults ``beta = 0``, ``gamma = 0``, ``phidot = thetadot = psidot = 0``, and every input held at
  its registry ``trim`` value (UMN: the flaps and the individual ailerons at 0) unless targeted
  (:func:`uavtools.trim` also defaults ``V_s`` to the initial condition's airspeed unless ``alpha``
  is targeted, as the UMN setup defaults it to 17 m/s); an aircraft may replace flight-field
  defaults with its own for wings-level targets (its description's ``[analysis] trim_defaults``;
  the Beaver, as FDC trims: ``beta`` free and ``phi = 0``); a turn (``psidot`` or ``r`` not 0), or a
  target for a field they free (a sideslip ``beta``), keeps the UMN defaults (bank free; in a turn
  ``beta = 0``: coordinated);
* a held thrust input (the input with role ``thrust``, e.g. ``--throttle 0.5`` or the Beaver's
  ``--pz 20``) frees the ``gamma`` default: the flight path then follows from the power;
* combined inputs (UMN: the aileron, l = -a, r = +a): if one of its components is targeted, a
  combined input that is free by default is held at 0 and its other components become free;
* forbidden: ``alpha + theta + gamma``, ``alpha + V_s + gamma`` (counting defaults) and a combined
  input together with one of its components;
* a ``p`` target replaces the ``phidot`` requirement, ``q`` replaces ``thetadot``, ``r`` and ``phi``
  replace ``psidot`` (each unless that rate is targeted explicitly);
* ``psi`` and ``h`` are held where the target or the initial condition puts them (UMN: psi and Ze
  known).

The unknowns are ``phi theta p q r V_s alpha beta`` (minus the targeted ones), the engine speed and
every input not held; the equations are the six body accelerations, the engine-speed derivative,
the Euler-rate requirements and the ``gamma`` target. A target that leaves more unknowns than
equations, or fewer, is rejected before solving, naming the fields.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from typing import Mapping, Optional, Sequence

from ..atmosphere import TOP_HEIGHT_M, speed_of_sound_mps
from ..describe.input_registry import ControlRegistry
from ..errors import InputError
from ..state import TRIM_FLIGHT_FIELDS

__all__ = ["TrimTargetError", "TrimProblem", "Heights", "resolve_target", "target_fields", "FLIGHT_FIELDS",
           "DEFAULTS", "FLIGHT_VARIABLES", "DYNAMIC_EQUATIONS", "RATE_EQUATIONS"]

FLIGHT_FIELDS = TRIM_FLIGHT_FIELDS
#: defaults of the flight fields (the inputs' come from the registry)
DEFAULTS = {"beta": 0.0, "gamma": 0.0, "phidot": 0.0, "thetadot": 0.0, "psidot": 0.0}
#: flight variables the solver may move (u, v, w enter through V_s, alpha, beta)
FLIGHT_VARIABLES = ("phi", "theta", "p", "q", "r", "V_s", "alpha", "beta")
DYNAMIC_EQUATIONS = ("pdot", "qdot", "rdot", "udot", "vdot", "wdot")
RATE_EQUATIONS = ("phidot", "thetadot", "psidot")
#: the body rate and the attitude target that each replace an Euler-rate requirement
_RATE_REPLACED_BY = {"phidot": ("p",), "thetadot": ("q",), "psidot": ("r", "phi")}
_HALF_PI = 0.5 * math.pi
#: the fastest trim target as a Mach number at the target's height: uavtools' documented ceiling, the
#: hypersonic boundary (JSBSim's aerodynamics there are the aircraft's own tables; beyond it the
#: standard atmosphere and a rigid airframe stop being the model an aircraft file assumes)
MAX_MACH = 5.0
#: the fastest airspeed target at any height, m/s: Mach 5 in the warmest air of the standard
#: atmosphere (sea level, 340.294 m/s); at the target's height the Mach limit applies
MAX_AIRSPEED_MPS = MAX_MACH * speed_of_sound_mps(0.0)
#: largest height target, m: the top of the U.S. Standard Atmosphere 1976 that JSBSim flies in
MAX_HEIGHT_M = TOP_HEIGHT_M
#: largest steady body or Euler rate, rad/s
MAX_RATE_RAD_S = 2 * math.pi


def target_fields(registry: ControlRegistry) -> tuple[str, ...]:
    """Every field a target may name for an aircraft: the flight fields, then its inputs.

    Parameters
    ----------
    registry : ControlRegistry
        The aircraft's inputs (``Plant.registry``).

    Returns
    -------
    tuple of str
        :data:`FLIGHT_FIELDS`, then the input names in registry order.

    Examples
    --------
    >>> from uavtools.fdm import open_plant
    >>> from uavtools.trimming import target_fields
    >>> fields = target_fields(open_plant("UltraStick25e").registry)
    >>> fields[:6], fields[-3:]
    (('V_s', 'alpha', 'beta', 'gamma', 'phi', 'theta'), ('r_flap', 'aileron', 'flap'))
    """
    return FLIGHT_FIELDS + tuple(registry.names)


class TrimTargetError(InputError):
    """A trim target that cannot be solved as given; ``fields`` names the fields at fault.

    ``field`` is the fields joined by ``", "`` (the message's lead, None where there are none).
    """

    def __init__(self, fields: Sequence[str], problem: str):
        self.fields = tuple(fields)
        super().__init__(problem, field=", ".join(self.fields) if self.fields else None)


@dataclass(frozen=True)
class TrimProblem:
    """A resolved target: what is held, what is free, which equations must vanish.

    Attributes
    ----------
    target : dict
        The target as used: explicit values and the defaults that apply (field -> value).
    freed : tuple of str
        Defaulted fields the caller freed with ``None``.
    fixed_flight : dict
        Flight variables (``FLIGHT_VARIABLES``) held at a target value.
    fixed_inputs : dict
        Inputs held at a value.
    free_flight : tuple of str
        Flight variables the solver moves.
    free_inputs : tuple of str
        Inputs the solver moves.
    rate_targets : dict
        Euler-rate requirements (``phidot`` etc. -> value).
    gamma : float or None
        Flight-path angle target.
    psi, h : float
        Heading and height held, rad and m.
    """

    target: dict
    freed: tuple
    fixed_flight: dict
    fixed_inputs: dict
    free_flight: tuple
    free_inputs: tuple
    rate_targets: dict
    gamma: Optional[float]
    psi: float
    h: float
    engine: bool = True
    equations: tuple = field(default=())
    unknowns: tuple = field(default=())


@dataclass(frozen=True)
class Heights:
    """The heights a trim may hold, m: above the ground (over 0, up to the standard atmosphere's
    top less the terrain's elevation) or, on a planet without ground, above sea level (from 0).

    Attributes
    ----------
    terrain_elevation_m : float or None
        The ground's height above sea level; None on a planet without ground (``fdc``).
    """

    terrain_elevation_m: Optional[float] = 0.0

    @property
    def highest_m(self) -> float:
        return MAX_HEIGHT_M - (self.terrain_elevation_m or 0.0)

    @property
    def sea_level_m(self) -> float:
        """The height of sea level in this planet's ``h`` (minus the terrain's elevation)."""
        return -(self.terrain_elevation_m or 0.0)

    def check(self, height_m: float) -> None:
        """TrimTargetError if ``height_m`` is not a height this planet can trim at."""
        if self.terrain_elevation_m is None:
            if not 0.0 <= height_m <= MAX_HEIGHT_M:
                raise TrimTargetError(["h"], f"height above sea level must be in [0, {MAX_HEIGHT_M:g}] m "
                                             f"(the fdc planet has no ground), not {height_m:g}")
            return
        if not 0.0 < height_m <= self.highest_m:
            over = f" over terrain at {self.terrain_elevation_m:g} m" if self.terrain_elevation_m else ""
            raise TrimTargetError(["h"], f"height above ground must be in (0, {self.highest_m:g}] m{over}, "
                                         f"not {height_m:g}")


def resolve_target(target: Mapping[str, Optional[float]], registry: ControlRegistry, *, psi: float,
                   h: float, engine: bool = True, aircraft: str = "aircraft",
                   defaults: Optional[Mapping[str, Optional[float]]] = None,
                   heights: Heights = Heights()) -> TrimProblem:
    """Apply the UMN rules to ``target`` and check that it determines a trim.

    Parameters
    ----------
    target : mapping
        Field -> value (SI, rad) or ``None``.
    registry : ControlRegistry
        The aircraft's inputs (``Plant.registry``).
    psi, h : float
        Heading (rad) and height (m) to hold when the target gives none.
    engine : bool
        Whether the aircraft has an engine-speed state.
    aircraft : str
        Name used in messages.
    defaults : mapping, optional
        The aircraft's own flight-field defaults (None: free), over :data:`DEFAULTS`.
    heights : Heights
        The heights the plant's planet and terrain allow.

    Returns
    -------
    TrimProblem

    Raises
    ------
    TrimTargetError
        Unknown field, non-finite value, value out of range, forbidden combination, an input the
        aircraft lacks, or a target with more or fewer equations than unknowns.

    Examples
    --------
    >>> from uavtools.fdm import open_plant
    >>> from uavtools.trimming import resolve_target
    >>> plant = open_plant("UltraStick25e")
    >>> problem = resolve_target({"V_s": 17.0, "psidot": 0.2}, plant.registry, psi=0.0, h=100.0)
    >>> problem.free_flight
    ('phi', 'theta', 'p', 'q', 'r', 'alpha')
    >>> problem.free_inputs
    ('throttle', 'elevator', 'rudder', 'aileron')
    >>> problem.rate_targets
    {'phidot': 0.0, 'thetadot': 0.0, 'psidot': 0.2}
    """
    if not isinstance(target, Mapping):
        raise TrimTargetError([], f"target must be a mapping of field to value, not {type(target).__name__}")
    inputs = registry.names
    unknown = [k for k in target if k not in FLIGHT_FIELDS and k not in inputs]
    if unknown:
        raise TrimTargetError([str(k) for k in unknown],
                              f"unknown trim target field (not a flight field, and not an input of "
                              f"{aircraft}); flight fields: {', '.join(FLIGHT_FIELDS)}; inputs of "
                              f"{aircraft}: {', '.join(inputs) or '(none)'}")
    explicit: dict[str, float] = {}
    freed = []
    for name, value in target.items():
        if value is None:
            freed.append(name)
            continue
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TrimTargetError([name], f"must be a number (SI units, radians) or None, not "
                                          f"{type(value).__name__} {value!r:.40}")
        number = float(value)
        if not math.isfinite(number):
            raise TrimTargetError([name], f"must be a finite number, not {number}")
        explicit[name] = number
    check_target_ranges(explicit, heights)
    for name, number in explicit.items():
        if name in inputs:
            spec = registry[name]
            if not spec.minimum <= number <= spec.maximum:
                unit = "" if spec.unit == "1" else f" {spec.unit}"
                raise TrimTargetError([name], f"input {name} held at {number:g}{unit}, outside its "
                                              f"range {spec.minimum:g}..{spec.maximum:g}{unit} (the "
                                              "limits of the actuators it drives)")

    combined = registry.combined()
    for name, components in combined.items():
        targeted = [c for c in components if c in explicit]
        if name in explicit and targeted:
            drives = ", ".join(f"{s} {g:+g}" for s, g in registry[name].drives.items())
            raise TrimTargetError([name] + targeted,
                                  f"the combined {name} ({drives}) cannot be targeted together with "
                                  f"{' and '.join(targeted)} (UMN trim_UAV rule); give either {name} "
                                  f"or {'/'.join(components)}")
    defaults = dict(defaults or {})
    turning = any(explicit.get(k, 0.0) != 0.0 for k in ("psidot", "r"))
    # the aircraft's own defaults are for wings-level targets; a turn, or a target for a field
    # they free (the Beaver's beta: a sideslip), takes the UMN ones (bank free)
    own = not turning and not any(k in explicit for k, v in defaults.items() if v is None)
    flight_defaults = {**DEFAULTS, **(defaults if own else {})}
    thrust = registry.by_role("thrust")
    if thrust is not None and thrust in explicit and "gamma" not in explicit:
        flight_defaults.pop("gamma", None)          # a held thrust: the flight path follows
    resolved = {k: v for k, v in flight_defaults.items() if k not in freed and v is not None}
    # a targeted component releases its combined input's other components and holds the combined
    # input (if it is free by default) at 0
    released, held = set(), {}
    for name, components in combined.items():
        if any(c in explicit for c in components) and registry[name].trim is None:
            released.update(components)
            if name not in freed:
                held[name] = 0.0
    for spec in registry:
        if spec.trim is not None and spec.name not in freed and spec.name not in released:
            resolved[spec.name] = spec.trim
    resolved.update(held)
    # a body-rate or bank target replaces the default Euler-rate requirement
    for rate, replacers in _RATE_REPLACED_BY.items():
        if rate not in explicit and any(r in explicit for r in replacers):
            resolved.pop(rate, None)
    resolved.update(explicit)

    for combo in (("alpha", "theta", "gamma"), ("alpha", "V_s", "gamma")):
        if all(k in resolved for k in combo):
            defaulted = [k for k in combo if k not in explicit]
            hint = f" ({' and '.join(defaulted)} by default: set it to None to free it)" if defaulted else ""
            raise TrimTargetError(list(combo), "this combination over-determines the trim (UMN "
                                               f"trim_UAV rule){hint}")

    fixed_flight = {k: resolved[k] for k in FLIGHT_VARIABLES if k in resolved}
    fixed_inputs = {k: resolved[k] for k in inputs if k in resolved}
    free_flight = tuple(k for k in FLIGHT_VARIABLES if k not in fixed_flight)
    free_inputs = tuple(k for k in inputs if k not in fixed_inputs)
    rate_targets = {k: resolved[k] for k in RATE_EQUATIONS if k in resolved}
    gamma = resolved.get("gamma")
    equations = DYNAMIC_EQUATIONS + (("engine_speed_dot",) if engine else ()) + tuple(rate_targets) \
        + (("gamma",) if gamma is not None else ())
    unknowns = free_flight + (("engine_speed",) if engine else ()) + free_inputs
    problem = TrimProblem(target=resolved, freed=tuple(freed), fixed_flight=fixed_flight,
                          fixed_inputs=fixed_inputs, free_flight=free_flight, free_inputs=free_inputs,
                          rate_targets=rate_targets, gamma=gamma,
                          psi=explicit.get("psi", psi), h=explicit.get("h", h), engine=engine,
                          equations=equations, unknowns=unknowns)
    _check_count(problem, explicit, glider=registry.by_role("thrust") is None)
    _check_mach(resolved.get("V_s"), problem.h - heights.sea_level_m)
    return problem


def _check_mach(airspeed_mps: Optional[float], altitude_m: float) -> None:
    """The airspeed target within :data:`MAX_MACH` at the target's altitude above sea level (the
    standard atmosphere's)."""
    if airspeed_mps is None or not 0.0 <= altitude_m <= MAX_HEIGHT_M:
        return
    sound_mps = speed_of_sound_mps(altitude_m)
    if airspeed_mps > MAX_MACH * sound_mps:
        raise TrimTargetError(["V_s"], f"{airspeed_mps:g} m/s is Mach {airspeed_mps / sound_mps:.3g} at "
                                       f"{altitude_m:g} m; uavtools trims up to Mach {MAX_MACH:g}, "
                                       f"{MAX_MACH * sound_mps:.5g} m/s there")


def check_target_ranges(explicit: Mapping[str, float], heights: Heights = Heights()) -> None:
    """The physical ranges of the target fields given (airspeed, height for ``heights``, rates,
    angles); TrimTargetError naming the field outside its range."""
    if "V_s" in explicit and explicit["V_s"] <= 0.0:
        raise TrimTargetError(["V_s"], f"airspeed must be > 0 m/s, not {explicit['V_s']}")
    if "V_s" in explicit and explicit["V_s"] > MAX_AIRSPEED_MPS:
        raise TrimTargetError(["V_s"], f"airspeed must be at most {MAX_AIRSPEED_MPS:.5g} m/s (Mach "
                                       f"{MAX_MACH:g} at sea level), not {explicit['V_s']:g}")
    if "h" in explicit:
        heights.check(explicit["h"])
    for name in ("p", "q", "r", "phidot", "thetadot", "psidot"):
        if name in explicit and abs(explicit[name]) > MAX_RATE_RAD_S:
            raise TrimTargetError([name], f"a steady rate must be within +-{MAX_RATE_RAD_S:g} rad/s "
                                          f"(one turn a second), not {explicit[name]:g}")
    for name, what in (("phi", "bank"), ("theta", "pitch"), ("alpha", "angle of attack"),
                       ("beta", "sideslip"), ("gamma", "flight-path angle")):
        if name in explicit and abs(explicit[name]) >= _HALF_PI:
            raise TrimTargetError([name], f"{what} beyond 90 deg: |{name}| must be < pi/2 rad "
                                          f"(1.5708), not {explicit[name]}")
    if "psi" in explicit and not -2 * math.pi <= explicit["psi"] <= 2 * math.pi:
        raise TrimTargetError(["psi"], f"heading must be within -2 pi..2 pi rad, not {explicit['psi']}")


def _check_count(problem: TrimProblem, explicit: Mapping[str, float], glider: bool = False) -> None:
    n_eq, n_unknown = len(problem.equations), len(problem.unknowns)
    if n_eq == n_unknown:
        return
    targeted = [k for k in problem.target if k not in ("psi", "h")]
    if n_eq > n_unknown:
        hint = ("Remove a target or free a defaulted field with None")
        if glider and problem.gamma is not None and "gamma" not in explicit and n_eq == n_unknown + 1:
            hint = ("The aircraft has no thrust input (it glides): free the flight-path angle, "
                    "gamma=None (--gamma none), and it glides at the angle its airspeed gives")
        raise TrimTargetError(
            [k for k in targeted if k in explicit] or targeted,
            f"over-determined: {n_eq} equations ({', '.join(problem.equations)}) for {n_unknown} "
            f"unknowns ({', '.join(problem.unknowns)}); held: {_listing(problem.target)}. {hint}")
    raise TrimTargetError(
        list(problem.free_flight + problem.free_inputs),
        f"under-determined: {n_unknown} unknowns ({', '.join(problem.unknowns)}) for {n_eq} equations "
        f"({', '.join(problem.equations)}); hold {n_unknown - n_eq} more of the free fields")


def _listing(values: Mapping[str, float]) -> str:
    return ", ".join(f"{k}={v:g}" for k, v in values.items())
