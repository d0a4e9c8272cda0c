"""The registry of campaign case kinds: one :class:`CaseKind` per kind, holding all that is particular
to it.

A kind says which ``[case]`` fields it takes and checks them (the specification loader,
:mod:`~uavtools.campaigns.spec`, calls its :attr:`~CaseKind.load`), which dispersion stages it uses,
what a case of it does once its trim is found (:attr:`~CaseKind.run`, called by
:func:`uavtools.campaigns.cases.run_case`), what it checks before the first case
(:attr:`~CaseKind.preflight`), and what it records with which units (:attr:`~CaseKind.units`, the
report's axes). Every case trims first: the trim and its record are common to all kinds.

Where kinds come from:

* every module of this package that defines ``KIND`` (the built-in ``trim``, ``linearize``,
  ``simulate``, ``sil``): adding a module here adds a kind, nothing else changes;
* an installed package's entry point under :data:`CASE_KIND_ENTRY_POINTS`
  (``toy = "my_package.kinds:KIND"``): loaded when a specification names it, in every worker process;
* :func:`register_case_kind` (this process, and workers forked after the call).
"""

from __future__ import annotations

import importlib
import pkgutil
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Mapping, Optional

from ...errors import InputError

if TYPE_CHECKING:
    from ..spec import CampaignSpec, Case

__all__ = ["CaseKind", "CaseRun", "CaseOutcome", "case_kind", "case_kinds", "case_kind_names",
           "loaded_case_kinds", "register_case_kind", "CASE_KIND_ENTRY_POINTS", "ALL_STAGES", "GROUND_STAGES",
           "KNOWN_STAGES"]

#: the entry-point group under which a package registers case kinds: ``name = "pkg.module:KIND"``
CASE_KIND_ENTRY_POINTS = "uavtools.case_kinds"
#: every dispersion stage of a flight (:mod:`~uavtools.campaigns.parameters`)
ALL_STAGES = frozenset({"aircraft", "airframe", "target", "environment", "sensors", "servos", "seed"})
#: the stages a kind may use: a flight's and the start of an approach (``approach.<field>``)
KNOWN_STAGES = ALL_STAGES | {"approach"}
#: the stages a kind that does not fly uses: what changes its aircraft and its trim
GROUND_STAGES = frozenset({"aircraft", "airframe", "target"})
#: the statuses a kind's run may give (``no_trim``, ``failed`` and ``error`` come from run_case)
RUN_STATUSES = ("ok", "diverged")

_NAME = re.compile(r"[a-z][a-z0-9_-]{0,39}")


@dataclass(frozen=True)
class CaseRun:
    """What a kind's :attr:`~CaseKind.run` is given: one case, trimmed.

    Attributes
    ----------
    spec : CampaignSpec
        The campaign (its ``case`` holds the base case's fields, as the kind's ``load`` made them).
    case : Case
        The case (its dispersed parameters, SI).
    plant : Plant
        The plant the trim ran on (reused across the cases of a chunk).
    trim : TrimResult
        The case's trim.
    folder : pathlib.Path or None
        The results folder, where this process can write to it (for files the case keeps).
    """

    spec: "CampaignSpec"
    case: "Case"
    plant: Any
    trim: Any
    folder: Optional[Path] = None


@dataclass(frozen=True)
class CaseOutcome:
    """What a kind's :attr:`~CaseKind.run` returns: the record's parts it fills.

    Attributes
    ----------
    status : str
        ``ok`` or ``diverged``.
    reason : str
        Why, for a status other than ``ok``.
    modes : dict
        ``<model>.<mode>.<wn|zeta|real|imag>`` -> value (the record's ``modes``).
    metrics : dict
        Name -> number (the record's ``metrics``), SI.
    log_path : str or None
        A file the case kept, relative to the results folder.
    """

    status: str = "ok"
    reason: str = ""
    modes: Mapping[str, float] = field(default_factory=dict)
    metrics: Mapping[str, float] = field(default_factory=dict)
    log_path: Optional[str] = None


@dataclass(frozen=True)
class CaseKind:
    """One kind of campaign case.

    Attributes
    ----------
    name : str
        What ``case.kind`` says (lower case letters, digits, ``_`` and ``-``).
    description : str
        One line: what a case of this kind does.
    fields : mapping of str to str
        The ``[case]`` fields it takes besides ``kind`` and ``target`` -> what each is (a noun
        phrase: "a controller"; messages refusing the field in another kind name it).
    load : callable
        ``load(raw) -> dict``: its fields of the ``[case]`` table ``raw``, checked, SI (absent ones
        at their defaults); raises :class:`~uavtools.errors.InputError` naming ``case.<field>``.
    run : callable
        ``run(CaseRun) -> CaseOutcome``: the case once trimmed. An
        :class:`~uavtools.errors.UavtoolsError` it raises records the case as ``failed``, anything
        else as ``error``.
    units : tuple of (str, str)
        ``(column pattern, SI unit)`` of the columns it records (``mode.*.wn``, ``metric.phi.*``;
        :mod:`fnmatch` patterns, first match wins): the report's axes.
    metrics_title : str
        What the report calls its ``metric.*`` group.
    stages : frozenset of str
        The dispersion stages it uses (others are refused); one that uses ``environment`` flies.
    preflight : callable, optional
        ``preflight(spec)``: checks before the first case (raises InputError).
    order : int
        Where it comes in lists of kinds (then by name).
    """

    name: str
    description: str
    load: Callable[[Mapping[str, Any]], dict]
    run: Callable[[CaseRun], CaseOutcome]
    fields: Mapping[str, str] = field(default_factory=dict)
    units: tuple = ()
    metrics_title: str = "metrics"
    stages: frozenset = GROUND_STAGES
    preflight: Optional[Callable[["CampaignSpec"], None]] = None
    order: int = 100

    @property
    def flies(self) -> bool:
        """Whether its cases fly (it uses environment dispersions)."""
        return "environment" in self.stages

    def check(self) -> "CaseKind":
        """This kind, if it is well formed, else an InputError naming what is wrong."""
        where = f"case kind {self.name!r}"
        if not isinstance(self.name, str) or not _NAME.fullmatch(self.name):
            raise InputError("a name of lower case letters, digits, _ and - (starting with a "
                             "letter, at most 40)", field=where)
        for part in ("load", "run"):
            if not callable(getattr(self, part)):
                raise InputError(f"{part} must be callable", field=where)
        if self.preflight is not None and not callable(self.preflight):
            raise InputError("preflight must be callable or None", field=where)
        if not all(isinstance(k, str) and isinstance(v, str) for k, v in dict(self.fields).items()):
            raise InputError("fields: field name -> what it is, both strings", field=where)
        taken = {"kind", "target"} & set(self.fields)
        if taken:
            raise InputError(f"fields: {sorted(taken)[0]!r} is common to every kind", field=where)
        unknown = set(self.stages) - KNOWN_STAGES
        if unknown or not GROUND_STAGES <= set(self.stages):
            raise InputError(f"stages: {', '.join(sorted(KNOWN_STAGES))} (at least "
                             f"{', '.join(sorted(GROUND_STAGES))}), not {sorted(self.stages)}", field=where)
        if any(not (isinstance(u, tuple) and len(u) == 2 and all(isinstance(s, str) for s in u))
               for u in self.units):
            raise InputError("units: (column pattern, unit) pairs of strings", field=where)
        return self


_BUILTIN: dict[str, CaseKind] = {}
_REGISTERED: dict[str, CaseKind] = {}


def _builtin() -> dict[str, CaseKind]:
    """The kinds of this package's modules (each module's ``KIND``), loaded once."""
    if not _BUILTIN:
        found = {}
        for module in pkgutil.iter_modules(__path__):
            kind = getattr(importlib.import_module(f"{__name__}.{module.name}"), "KIND", None)
            if isinstance(kind, CaseKind):
                found[kind.check().name] = kind
        _BUILTIN.update(sorted(found.items(), key=lambda item: (item[1].order, item[0])))
    return _BUILTIN


def _entry_points() -> dict:
    from importlib.metadata import entry_points
    return {ep.name: ep for ep in entry_points(group=CASE_KIND_ENTRY_POINTS)}


def register_case_kind(kind: CaseKind) -> CaseKind:
    """Add ``kind`` to the registry of this process (and of the workers forked after this call;
    a package's entry point reaches every worker).

    Parameters
    ----------
    kind : CaseKind

    Returns
    -------
    CaseKind
        ``kind`` (so that a module can write ``KIND = register_case_kind(CaseKind(...))``).

    Raises
    ------
    InputError
        For a kind that is not well formed, or a name another kind has.
    """
    if not isinstance(kind, CaseKind):
        raise InputError(f"a CaseKind, not {type(kind).__name__}", field="case kind")
    kind.check()
    other = _builtin().get(kind.name) or _REGISTERED.get(kind.name)
    if other is not None and other is not kind:
        raise InputError("there is a case kind of that name already", field=f"case kind {kind.name!r}")
    _REGISTERED[kind.name] = kind
    return kind


def case_kind_names() -> tuple[str, ...]:
    """Every kind's name: the built-in ones in their order, then the registered ones, then those of
    entry points (not loaded)."""
    names = list(_builtin()) + [n for n in _REGISTERED if n not in _BUILTIN]
    return tuple(names + [n for n in _entry_points() if n not in names])


def case_kind(name: str) -> CaseKind:
    """The kind called ``name``.

    Raises
    ------
    InputError
        ``case.kind: one of ...`` for a name no kind has, or a registered one that cannot be loaded.
    """
    if isinstance(name, str):
        if name in _builtin():
            return _BUILTIN[name]
        if name in _REGISTERED:
            return _REGISTERED[name]
        entry = _entry_points().get(name)
        if entry is not None:
            try:
                kind = entry.load()
            except Exception as exc:       # the registering package's own import error
                raise InputError(f"the registered case kind {name!r} cannot be loaded: "
                                 f"{exc}", field="case.kind") from None
            if not isinstance(kind, CaseKind) or kind.name != name:
                raise InputError(f"the entry point {name!r} ({entry.value}) is not a "
                                 f"CaseKind called {name!r}", field="case.kind")
            return register_case_kind(kind)
    raise InputError(f"one of {', '.join(case_kind_names())}, not {name!r}", field="case.kind")


def loaded_case_kinds() -> dict[str, CaseKind]:
    """The kinds loaded in this process (built-in and registered), without loading entry points: what
    messages about a field or a stage list (a broken package's kind fails only where it is named)."""
    return {**_builtin(), **_REGISTERED}


def case_kinds() -> dict[str, CaseKind]:
    """Every kind, loaded (entry points too), by name, in :func:`case_kind_names` order."""
    return {name: case_kind(name) for name in case_kind_names()}
