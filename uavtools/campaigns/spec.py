"""A campaign's declarative specification (TOML), and its expansion into independent cases.

::

    [campaign]
    name = "ultrastick-sil-turbulence"
    aircraft = "UltraStick25e"     # the default aircraft (a grid over "aircraft" flies several)
    samples = 200                  # random draws at every grid point (1 for a pure grid)
    seed = 2026                    # the seed of every draw and of every case's own seed
    chunk_size = 8                 # cases that share the plants one worker opens

    [case]
    kind = "sil"                   # trim | linearize | simulate | sil (uavtools.campaigns.kinds)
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
from .fields import integer as _integer
from .fields import no_unknown_keys as _unknown
from .fields import table as _table
from .kinds import CaseKind, case_kind, loaded_case_kinds
from .parameters import parameter

__all__ = ["CampaignSpec", "Case", "Dispersion", "load_spec", "spec_from_dict",
           "MAX_CASES"]

MAX_CASES = 1_000_000
MAX_SPEC_BYTES = 1 << 20
_DISTRIBUTIONS = {"normal": ("mean", "sigma"), "uniform": ("low", "high")}
_CAMPAIGN_KEYS = {"name", "aircraft", "samples", "seed", "chunk_size", "root", "planet", "terrain_elevation_m"}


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

    Examples
    --------
    >>> from uavtools.campaigns import load_spec
    >>> spec = load_spec({"campaign": {"name": "demo", "samples": 2}, "case": {"kind": "trim"},
    ...                   "dispersions": {"mass_scale": {"distribution": "normal", "mean": 1.0, "sigma": 0.03}}})
    >>> spec.dispersions[0]
    Dispersion(name='mass_scale', grid=None, distribution='normal', arguments=(('mean', 1.0), ('sigma', 0.03)))
    >>> [round(float(v), 4) for v in spec.dispersions[0].draw(2, spec.seed)]
    [0.9965, 0.9409]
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

    Examples
    --------
    >>> from uavtools.campaigns import load_spec
    >>> case = load_spec({"campaign": {"name": "demo", "seed": 3}, "case": {"kind": "trim"}}).cases()[0]
    >>> case.case_id, case.index, sorted(case.parameters)
    ('c000000', 0, ['seed'])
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
        A case kind's name (:mod:`uavtools.campaigns.kinds`: ``trim linearize simulate sil`` and
        any registered).
    samples : int
    seed : int
    chunk_size : int
    case : dict
        The base case: ``kind``, ``target`` and the kind's own fields (``duration_s controller
        environment keep_logs doublet sensors actuators frame_rate_hz`` for the built-in ones).
    dispersions : tuple of Dispersion
    root : str or None
        JSBSim root (default: the built-in aircraft, :func:`uavtools.layout.default_root`).
    planet : str
    terrain_elevation_m : float
        The ground's height above sea level, m (0 on the ``fdc`` planet, which has none).
    text : str
        The specification as JSON (what the results folder keeps, and what ``--resume`` compares).

    Examples
    --------
    >>> from uavtools.campaigns import CampaignSpec, load_spec
    >>> spec = load_spec({"campaign": {"name": "demo"}, "case": {"kind": "linearize"}})
    >>> isinstance(spec, CampaignSpec), spec.aircraft, spec.planet, spec.samples
    (True, 'UltraStick25e', 'flat', 1)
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
    terrain_elevation_m: float = 0.0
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
                raise InputError("missing (a grid is a list of "
                                 "values or start, stop, num)", field=f"{field}.grid.{sorted(missing)[0]}")
            num = _integer(grid["num"], f"{field}.grid.num", 1, MAX_CASES)
            ends = [p.check(grid[k], f"{field}.grid.{k}") for k in ("start", "stop")]
            grid = np.linspace(ends[0], ends[1], num).tolist()
        if not isinstance(grid, list) or not grid:
            raise InputError("a non-empty list of values, or {start, stop, num}", field=f"{field}.grid")
        values = tuple(p.check(v, f"{field}.grid[{i}]") for i, v in enumerate(grid))
        if len(set(values)) != len(values):
            raise InputError("repeats a value; a grid lists each value once", field=f"{field}.grid")
        return Dispersion(name, grid=values)
    kind = value.get("distribution")
    if kind not in _DISTRIBUTIONS:
        raise InputError(f"needs grid = [...] or distribution = "
                         f"{' | '.join(map(repr, _DISTRIBUTIONS))}, not {kind!r}", field=field)
    if p.stage in ("aircraft", "seed"):
        raise InputError(f"{name} takes a grid, not a distribution", field=field)
    keys = _DISTRIBUTIONS[kind]
    _unknown(value, {"distribution", *keys}, field)
    arguments = []
    for key in keys:
        if key not in value:
            raise InputError(f"missing (a {kind} distribution has {' and '.join(keys)})", field=f"{field}.{key}")
        v = value[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise InputError(f"must be a finite number ({p.unit}), not {v!r}", field=f"{field}.{key}")
        arguments.append((key, float(v)))
    a = dict(arguments)
    if kind == "normal":
        if a["sigma"] < 0:
            raise InputError(f"must be >= 0, not {a['sigma']!r}", field=f"{field}.sigma")
        p.check(a["mean"], f"{field}.mean")
        for k in (-4, 4):   # 4 sigma either side stays allowed: a draw outside would fail the case
            edge = a["mean"] + k * a["sigma"]
            if not p.low <= edge <= p.high:
                raise InputError(f"mean {a['mean']:g} {k:+d} sigma = {edge:g} leaves the "
                                 f"allowed [{p.low:g}, {p.high:g}] {p.unit}", field=field)
    else:
        if not a["low"] < a["high"]:
            raise InputError(f"low must be below high, got {a['low']!r} and {a['high']!r}", field=field)
        p.check(a["low"], f"{field}.low")
        p.check(a["high"], f"{field}.high")
    return Dispersion(name, distribution=kind, arguments=tuple(arguments))


def _base_case(raw: Mapping, kind: CaseKind) -> dict:
    """The base case: ``kind``, the kind's own fields (:attr:`CaseKind.load`) and ``target``."""
    kinds = {**loaded_case_kinds(), kind.name: kind}
    known = {"kind", "target"}.union(kind.fields, *(k.fields for k in kinds.values()))
    _unknown(raw, known, "case")
    for key in raw:
        if key in ("kind", "target") or key in kind.fields:
            continue
        takers = [k for k in kinds.values() if key in k.fields]
        names = " and ".join(k.name for k in takers)
        if not kind.flies and all(k.flies for k in takers):
            raise InputError(f"a {kind.name} case does not fly; only {names} cases take it", field=f"case.{key}")
        raise InputError(f"only {names} cases take {takers[0].fields[key]}", field=f"case.{key}")
    case: dict[str, Any] = {"kind": kind.name, **kind.load(raw)}
    target = _table(raw.get("target", {}), "case.target")
    case["target"] = {k: parameter(f"target.{k}", f"case.target.{k}").check(v, f"case.target.{k}")
                      for k, v in target.items()}
    return case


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
        raise InputError(f"a non-empty string, not {name!r}", field="campaign.name")
    aircraft = top.get("aircraft", "UltraStick25e")
    if not isinstance(aircraft, str) or not aircraft:
        raise InputError(f"an aircraft name, not {aircraft!r}", field="campaign.aircraft")
    samples = _integer(top.get("samples", 1), "campaign.samples", 1, MAX_CASES)
    seed = _integer(top.get("seed", 0), "campaign.seed", 0, 2 ** 32 - 1)
    chunk_size = _integer(top.get("chunk_size", 8), "campaign.chunk_size", 1, 10_000)
    root = top.get("root")
    if root is not None and (not isinstance(root, str) or not root):
        raise InputError(f"a JSBSim root folder (a string), not {root!r}", field="campaign.root")
    planet = top.get("planet", "flat")
    if planet not in ("flat", "wgs84", "fdc"):
        raise InputError(f"one of flat, wgs84, fdc, not {planet!r}", field="campaign.planet")
    from ..fdm.session import ground_elevation
    # the ground's elevation, 0 on the fdc planet (which has none and takes no other value)
    terrain = ground_elevation(planet, top.get("terrain_elevation_m", 0.0), "campaign.terrain_elevation_m") or 0.0
    case_raw = _table(raw.get("case", {}), "case")
    kind_entry = case_kind(case_raw.get("kind", "trim"))
    kind = kind_entry.name
    case = _base_case(case_raw, kind_entry)
    dispersions = []
    for key, value in _table(raw.get("dispersions", {}), "dispersions").items():
        d = _dispersion(key, value, f"dispersions.{key}")
        stage = parameter(key).stage
        if stage not in kind_entry.stages:
            users = " or ".join(k.name for k in loaded_case_kinds().values() if stage in k.stages)
            why = "does not fly, so" if not kind_entry.flies else "does not use them:"
            raise InputError(f"a {kind} case {why} {stage} "
                             f"parameters change nothing; disperse them in {users} cases", field=f"dispersions.{key}")
        dispersions.append(d)
    spec = CampaignSpec(name, aircraft, kind, samples, seed, chunk_size, case, tuple(dispersions),
                        root, planet, terrain_elevation_m=terrain)
    if spec.case_count > MAX_CASES:
        raise InputError(f"the campaign expands into {spec.case_count} cases; at most "
                         f"{MAX_CASES}", field="dispersions")
    text = json.dumps({"campaign": {"name": name, "aircraft": aircraft, "samples": samples, "seed": seed,
                                    "chunk_size": chunk_size, "root": root, "planet": planet,
                                    **({"terrain_elevation_m": terrain} if terrain else {})},
                       "case": case,
                       # a list: the order of the grids decides which case is which point
                       "dispersions": [{"name": d.name, **({"grid": list(d.grid)} if d.grid is not None else
                                                           {"distribution": d.distribution, **dict(d.arguments)})}
                                       for d in dispersions]}, sort_keys=True)
    return CampaignSpec(name, aircraft, kind, samples, seed, chunk_size, case, tuple(dispersions), root,
                        planet, text, terrain)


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

    Examples
    --------
    >>> from uavtools.campaigns import load_spec
    >>> spec = load_spec({"campaign": {"name": "demo", "aircraft": "UltraStick25e", "seed": 1},
    ...                   "case": {"kind": "trim", "target": {"gamma": 0.0}},
    ...                   "dispersions": {"target.V_s": {"grid": [15.0, 17.0, 19.0]}}})
    >>> spec.name, spec.kind, spec.samples
    ('demo', 'trim', 1)
    >>> [(case.case_id, case.parameters["target.V_s"]) for case in spec.cases()]
    [('c000000', 15.0), ('c000001', 17.0), ('c000002', 19.0)]
    >>> load_spec({"campaign": {"name": "demo"}, "case": {"kind": "fly"}})
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: case.kind: one of trim, linearize, simulate, sil, approach, not 'fly'
    """
    if isinstance(path_or_spec, CampaignSpec):
        return path_or_spec
    if isinstance(path_or_spec, Mapping):
        return spec_from_dict(path_or_spec)
    if not isinstance(path_or_spec, (str, Path)):
        raise InputError(f"a TOML file, a mapping of its tables or a CampaignSpec, not "
                         f"{type(path_or_spec).__name__}", field="spec")
    path = Path(path_or_spec)

    def fail(problem: str):
        raise InputError(problem)
    # the project's one capped reader: a FIFO or a device is refused before it is opened
    text = read_capped_text(path, MAX_SPEC_BYTES, "campaign specification", fail)
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"not valid TOML: {exc}", field=path) from None
    return spec_from_dict(raw, str(path))
