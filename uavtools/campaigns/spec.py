"""A campaign's declarative specification (TOML), and its expansion into independent cases.

::

    [campaign]
    name = "ultrastick-sil-turbulence"
    aircraft = "UltraStick25e"     # the default aircraft (a grid over "aircraft" flies several)
    samples = 200                  # random draws at every grid point (1 for a pure grid)
    seed = 2026                    # the seed of every draw and of every case's own seed
    chunk_size = 8                 # cases run in order on one freshly opened plant

    [case]
    kind = "sil"                   # trim | linearize | simulate | sil
    duration_s = 20.0
    controller = "baseline"        # sil
    target = { V_s = 17.0 }        # the trim target
    environment = { turbulence_wind20_mps = 2.0 }
    keep_logs = false              # write every case's log to logs/<case id>.npz

    [dispersions]
    mass_scale = { distribution = "normal", mean = 1.0, sigma = 0.03 }
    "sensor_bias.p" = { distribution = "uniform", low = -0.01, high = 0.01 }
    "target.V_s" = { grid = [15.0, 17.0, 19.0] }
    "target.h" = { grid = { start = 50.0, stop = 500.0, num = 4 } }

Expansion: the grid dispersions' Cartesian product (in the order written), each point repeated
``samples`` times; the random dispersions drawn for every case from their own generator (seeded by
the campaign seed and the dispersion's name, so adding one dispersion does not move the others'
draws). Case ids are ``c`` and the case's index (stable for a given spec). Every case has its own
seed (``seed`` dispersed, or one drawn from the campaign seed and the case index).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import tomllib
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Optional, Union

import numpy as np

from ..errors import InputError
from ..files import read_capped_text
from .parameters import parameter

__all__ = ["CampaignSpec", "Case", "Dispersion", "load_spec", "spec_from_dict", "CASE_KINDS",
           "MAX_CASES"]

CASE_KINDS = ("trim", "linearize", "simulate", "sil")
MAX_CASES = 1_000_000
MAX_SPEC_BYTES = 1 << 20
_DISTRIBUTIONS = {"normal": ("mean", "sigma"), "uniform": ("low", "high")}
_CAMPAIGN_KEYS = {"name", "aircraft", "samples", "seed", "chunk_size", "root", "planet"}
_CASE_KEYS = {"kind", "duration_s", "controller", "target", "environment", "keep_logs", "doublet",
              "sensors", "actuators", "frame_rate_hz"}
_DOUBLET_KEYS = {"input", "start_s", "duration_s", "amplitude"}


@dataclass(frozen=True)
class Dispersion:
    """One dispersed parameter: a grid of values, or a distribution.

    Attributes
    ----------
    name : str
    grid : tuple or None
        The values of a grid dispersion.
    distribution : str or None
        ``normal`` (``mean``, ``sigma``) or ``uniform`` (``low``, ``high``).
    arguments : tuple of (str, float)
    """

    name: str
    grid: Optional[tuple] = None
    distribution: Optional[str] = None
    arguments: tuple = ()

    def draw(self, count: int, seed: int) -> np.ndarray:
        """``count`` draws from the distribution, from a generator of its own (``seed`` and the
        dispersion's name)."""
        rng = np.random.default_rng([seed, zlib.crc32(self.name.encode())])
        a = dict(self.arguments)
        if self.distribution == "normal":
            return rng.normal(a["mean"], a["sigma"], count)
        return rng.uniform(a["low"], a["high"], count)


@dataclass(frozen=True)
class Case:
    """One case of a campaign: its id, its place, the values of its dispersed parameters.

    Attributes
    ----------
    case_id : str
    index : int
    chunk : int
        The chunk it runs in (cases of one chunk run in order on one plant).
    parameters : dict
        Dispersed parameter -> value (SI), including ``seed``.
    """

    case_id: str
    index: int
    chunk: int
    parameters: Mapping[str, Any]


@dataclass(frozen=True)
class CampaignSpec:
    """A validated campaign specification (see the module notes).

    Attributes
    ----------
    name : str
    aircraft : str
    kind : str
        ``trim linearize simulate sil``.
    samples : int
    seed : int
    chunk_size : int
    case : dict
        The base case: ``duration_s controller target environment keep_logs doublet sensors
        actuators frame_rate_hz``.
    dispersions : tuple of Dispersion
    root : str or None
        JSBSim root (default: the built-in aircraft, :func:`uavtools.layout.default_root`).
    planet : str
    text : str
        The specification as JSON (what the results folder keeps, and what ``--resume`` compares).
    """

    name: str
    aircraft: str
    kind: str
    samples: int
    seed: int
    chunk_size: int
    case: Mapping[str, Any]
    dispersions: tuple
    root: Optional[str] = None
    planet: str = "flat"
    text: str = field(default="", compare=False)
    #: whether the case's controller may load code (a library or a module): the consent of the
    #: command line (``--allow-code``) or the API (``allow_code=True``), never of the file; not part
    #: of the specification's text or digest
    allow_code: bool = field(default=False, compare=False)

    @property
    def digest(self) -> str:
        """SHA-256 of :attr:`text`: two specs with the same digest expand into the same cases."""
        return hashlib.sha256(self.text.encode()).hexdigest()

    @property
    def grid_size(self) -> int:
        return math.prod(len(d.grid) for d in self.dispersions if d.grid is not None)

    @property
    def case_count(self) -> int:
        return self.grid_size * self.samples

    def cases(self) -> list[Case]:
        """Every case, in index order."""
        grids = [d for d in self.dispersions if d.grid is not None]
        randoms = [d for d in self.dispersions if d.grid is None]
        n = self.case_count
        draws = {d.name: d.draw(n, self.seed) for d in randoms}
        seeds = np.random.SeedSequence(self.seed).generate_state(n) if n else []
        cases = []
        points = itertools.product(*(d.grid for d in grids)) if grids else [()]
        for g, point in enumerate(points):
            for k in range(self.samples):
                i = g * self.samples + k
                values = {d.name: v for d, v in zip(grids, point)}
                values.update({name: float(series[i]) for name, series in draws.items()})
                values.setdefault("seed", int(seeds[i]))
                cases.append(Case(f"c{i:06d}", i, i // self.chunk_size, values))
        return cases

    def to_dict(self) -> dict:
        return json.loads(self.text)


def _table(value, field: str) -> dict:
    if not isinstance(value, Mapping):
        raise InputError(f"{field}: must be a table, not {type(value).__name__}")
    return dict(value)


def _unknown(table: Mapping, allowed: set, field: str) -> None:
    extra = sorted(set(table) - allowed)
    if extra:
        raise InputError(f"{field}.{extra[0]}: unknown key; allowed: {', '.join(sorted(allowed))}")


def _integer(value, field: str, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InputError(f"{field}: must be an integer in [{low}, {high}], not {value!r}")
    return value


def _positive(value, field: str, high: float, unit: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value <= high:
        raise InputError(f"{field}: must be a number in (0, {high:g}] {unit}, not {value!r}")
    return float(value)


def _dispersion(name: str, value, field: str) -> Dispersion:
    p = parameter(name, field)
    value = _table(value, field)
    if "grid" in value:
        _unknown(value, {"grid"}, field)
        grid = value["grid"]
        if isinstance(grid, Mapping):
            _unknown(grid, {"start", "stop", "num"}, f"{field}.grid")
            missing = {"start", "stop", "num"} - set(grid)
            if missing:
                raise InputError(f"{field}.grid.{sorted(missing)[0]}: missing (a grid is a list of "
                                 "values or start, stop, num)")
            num = _integer(grid["num"], f"{field}.grid.num", 1, MAX_CASES)
            ends = [p.check(grid[k], f"{field}.grid.{k}") for k in ("start", "stop")]
            grid = np.linspace(ends[0], ends[1], num).tolist()
        if not isinstance(grid, list) or not grid:
            raise InputError(f"{field}.grid: a non-empty list of values, or {{start, stop, num}}")
        values = tuple(p.check(v, f"{field}.grid[{i}]") for i, v in enumerate(grid))
        if len(set(values)) != len(values):
            raise InputError(f"{field}.grid: repeats a value; a grid lists each value once")
        return Dispersion(name, grid=values)
    kind = value.get("distribution")
    if kind not in _DISTRIBUTIONS:
        raise InputError(f"{field}: needs grid = [...] or distribution = "
                         f"{' | '.join(map(repr, _DISTRIBUTIONS))}, not {kind!r}")
    if p.stage in ("aircraft", "seed"):
        raise InputError(f"{field}: {name} takes a grid, not a distribution")
    keys = _DISTRIBUTIONS[kind]
    _unknown(value, {"distribution", *keys}, field)
    arguments = []
    for key in keys:
        if key not in value:
            raise InputError(f"{field}.{key}: missing (a {kind} distribution has {' and '.join(keys)})")
        v = value[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise InputError(f"{field}.{key}: must be a finite number ({p.unit}), not {v!r}")
        arguments.append((key, float(v)))
    a = dict(arguments)
    if kind == "normal":
        if a["sigma"] < 0:
            raise InputError(f"{field}.sigma: must be >= 0, not {a['sigma']!r}")
        p.check(a["mean"], f"{field}.mean")
        for k in (-4, 4):   # 4 sigma either side stays allowed: a draw outside would fail the case
            edge = a["mean"] + k * a["sigma"]
            if not p.low <= edge <= p.high:
                raise InputError(f"{field}: mean {a['mean']:g} {k:+d} sigma = {edge:g} leaves the "
                                 f"allowed [{p.low:g}, {p.high:g}] {p.unit}")
    else:
        if not a["low"] < a["high"]:
            raise InputError(f"{field}: low must be below high, got {a['low']!r} and {a['high']!r}")
        p.check(a["low"], f"{field}.low")
        p.check(a["high"], f"{field}.high")
    return Dispersion(name, distribution=kind, arguments=tuple(arguments))


def _base_case(raw: Mapping, kind: str) -> dict:
    _unknown(raw, _CASE_KEYS, "case")
    case: dict[str, Any] = {"kind": kind}
    if kind in ("simulate", "sil"):
        case["duration_s"] = _positive(raw.get("duration_s", 20.0), "case.duration_s", 3600.0, "s")
        case["frame_rate_hz"] = _positive(raw.get("frame_rate_hz", 50.0), "case.frame_rate_hz", 1000.0, "Hz")
        from ..simulation.runner import DEFAULT_JSBSIM_RATE_HZ
        if case["frame_rate_hz"] * case["duration_s"] < 1.0:
            raise InputError(f"case.frame_rate_hz: {case['frame_rate_hz']:g} Hz gives no frame in the "
                             f"{case['duration_s']:g} s of case.duration_s")
        steps = DEFAULT_JSBSIM_RATE_HZ / case["frame_rate_hz"]
        if not math.isfinite(steps) or abs(steps - round(steps)) > 1e-9 * steps or round(steps) < 1:
            raise InputError(f"case.frame_rate_hz: JSBSim steps at {DEFAULT_JSBSIM_RATE_HZ:g} Hz, a whole "
                             f"number of steps a frame: give {DEFAULT_JSBSIM_RATE_HZ:g} Hz divided by a whole "
                             f"number (100, 50, 25, 20, 10, ...), not {case['frame_rate_hz']:g}")
        keep = raw.get("keep_logs", False)
        if not isinstance(keep, bool):
            raise InputError(f"case.keep_logs: true or false, not {keep!r}")
        case["keep_logs"] = keep
        for switch in ("sensors", "actuators"):
            on = raw.get(switch, True)
            if not isinstance(on, bool):
                raise InputError(f"case.{switch}: true or false, not {on!r}")
            case[switch] = on
    else:
        for key in ("duration_s", "keep_logs", "controller", "doublet", "environment"):
            if key in raw:
                raise InputError(f"case.{key}: a {kind} case does not fly; only simulate and sil "
                                 "cases take it")
    if kind == "sil":
        controller = raw.get("controller", "baseline")
        if not isinstance(controller, str) or not controller:
            raise InputError(f"case.controller: a controller name, not {controller!r}")
        from ..control.sil import CONTROLLER_NAMES, controller_form, registered_controllers
        if controller_form(controller) == "unknown":
            raise InputError(f"case.controller: {controller!r} is not a controller; give one of "
                             f"{', '.join(CONTROLLER_NAMES + tuple(registered_controllers()))} (or, with "
                             "--allow-code, a library path or package.module:Class)")
        case["controller"] = controller
    elif "controller" in raw:
        raise InputError("case.controller: only sil cases take a controller")
    if "doublet" in raw:
        if kind != "simulate":
            raise InputError("case.doublet: only simulate cases take an open-loop doublet")
        d = _table(raw["doublet"], "case.doublet")
        _unknown(d, _DOUBLET_KEYS, "case.doublet")
        if not isinstance(d.get("input"), str):
            raise InputError("case.doublet.input: the name of an input of the aircraft")
        case["doublet"] = {"input": d["input"],
                           "start_s": _positive(d.get("start_s", 1.0), "case.doublet.start_s", 1e6, "s"),
                           "duration_s": _positive(d.get("duration_s", 1.0), "case.doublet.duration_s", 1e6, "s"),
                           "amplitude": _number(d.get("amplitude"), "case.doublet.amplitude")}
    target = _table(raw.get("target", {}), "case.target")
    case["target"] = {k: parameter(f"target.{k}", f"case.target.{k}").check(v, f"case.target.{k}")
                      for k, v in target.items()}
    environment = _table(raw.get("environment", {}), "case.environment")
    for k, v in environment.items():
        p = parameter(k, f"case.environment.{k}")
        if p.stage != "environment":
            raise InputError(f"case.environment.{k}: not an environment parameter; those are "
                             "wind_speed_mps wind_from_rad turbulence_wind20_mps turbulence_direction_rad "
                             "gust_u_mps gust_v_mps gust_w_mps gust_start_s gust_length_m")
        environment[k] = p.check(v, f"case.environment.{k}")
    case["environment"] = environment
    return case


def _number(value, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{field}: must be a finite number, not {value!r}")
    return float(value)


def spec_from_dict(raw: Mapping, source: str = "<spec>") -> CampaignSpec:
    """A :class:`CampaignSpec` from the tables of a TOML specification.

    Parameters
    ----------
    raw : mapping
        ``campaign``, ``case`` and ``dispersions`` tables.
    source : str
        What messages call the specification.

    Returns
    -------
    CampaignSpec

    Raises
    ------
    InputError
        Naming the first field that is wrong and what it allows.
    """
    raw = _table(raw, source)
    _unknown(raw, {"campaign", "case", "dispersions"}, source)
    top = _table(raw.get("campaign", {}), "campaign")
    _unknown(top, _CAMPAIGN_KEYS, "campaign")
    name = top.get("name", Path(source).stem)
    if not isinstance(name, str) or not name:
        raise InputError(f"campaign.name: a non-empty string, not {name!r}")
    aircraft = top.get("aircraft", "UltraStick25e")
    if not isinstance(aircraft, str) or not aircraft:
        raise InputError(f"campaign.aircraft: an aircraft name, not {aircraft!r}")
    samples = _integer(top.get("samples", 1), "campaign.samples", 1, MAX_CASES)
    seed = _integer(top.get("seed", 0), "campaign.seed", 0, 2 ** 32 - 1)
    chunk_size = _integer(top.get("chunk_size", 8), "campaign.chunk_size", 1, 10_000)
    root = top.get("root")
    if root is not None and (not isinstance(root, str) or not root):
        raise InputError(f"campaign.root: a JSBSim root folder (a string), not {root!r}")
    planet = top.get("planet", "flat")
    if planet not in ("flat", "wgs84", "fdc"):
        raise InputError(f"campaign.planet: one of flat, wgs84, fdc, not {planet!r}")
    case_raw = _table(raw.get("case", {}), "case")
    kind = case_raw.get("kind", "trim")
    if kind not in CASE_KINDS:
        raise InputError(f"case.kind: one of {', '.join(CASE_KINDS)}, not {kind!r}")
    case = _base_case(case_raw, kind)
    dispersions = []
    for key, value in _table(raw.get("dispersions", {}), "dispersions").items():
        d = _dispersion(key, value, f"dispersions.{key}")
        stage = parameter(key).stage
        if kind in ("trim", "linearize") and stage in ("environment", "sensors", "servos", "seed"):
            raise InputError(f"dispersions.{key}: a {kind} case does not fly, so {stage} "
                             "parameters change nothing; disperse them in simulate or sil cases")
        dispersions.append(d)
    spec = CampaignSpec(name, aircraft, kind, samples, seed, chunk_size, case, tuple(dispersions),
                        root, planet)
    if spec.case_count > MAX_CASES:
        raise InputError(f"dispersions: the campaign expands into {spec.case_count} cases; at most "
                         f"{MAX_CASES}")
    text = json.dumps({"campaign": {"name": name, "aircraft": aircraft, "samples": samples, "seed": seed,
                                    "chunk_size": chunk_size, "root": root, "planet": planet},
                       "case": case,
                       # a list: the order of the grids decides which case is which point
                       "dispersions": [{"name": d.name, **({"grid": list(d.grid)} if d.grid is not None else
                                                           {"distribution": d.distribution, **dict(d.arguments)})}
                                       for d in dispersions]}, sort_keys=True)
    return CampaignSpec(name, aircraft, kind, samples, seed, chunk_size, case, tuple(dispersions), root,
                        planet, text)


def load_spec(path_or_spec: Union[str, Path, Mapping, CampaignSpec]) -> CampaignSpec:
    """A campaign specification from a TOML file, a mapping of its tables, or a spec.

    Parameters
    ----------
    path_or_spec : str, pathlib.Path, mapping or CampaignSpec

    Returns
    -------
    CampaignSpec

    Raises
    ------
    InputError
        For a file that cannot be read or parsed (with its line), and any field that is wrong.
    """
    if isinstance(path_or_spec, CampaignSpec):
        return path_or_spec
    if isinstance(path_or_spec, Mapping):
        return spec_from_dict(path_or_spec)
    if not isinstance(path_or_spec, (str, Path)):
        raise InputError(f"spec: a TOML file, a mapping of its tables or a CampaignSpec, not "
                         f"{type(path_or_spec).__name__}")
    path = Path(path_or_spec)

    def fail(problem: str):
        raise InputError(problem)
    # the project's one capped reader: a FIFO or a device is refused before it is opened
    text = read_capped_text(path, MAX_SPEC_BYTES, "campaign specification", fail)
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: not valid TOML: {exc}") from None
    return spec_from_dict(raw, str(path))
