"""The registry of propulsion kinds: one entry per ``[propulsion] kind = "..."`` of the description
format, holding the kind's model, its loader and (by reference) its generator part.

An entry is a :class:`PropulsionKind`:

* ``model``: the frozen dataclass of the description (a :class:`PropulsionModel`); its class
  attribute ``kind`` is the kind's name, the one string the file, the loader, the generator and the
  interface file know it by;
* ``load``: reads the ``[propulsion]`` section (a :class:`~uavtools.describe.sections.Section`) into
  the model, failing with one :class:`~uavtools.describe.sections.DescriptionError` per problem;
* ``generator``: the part that writes its JSBSim XML, an object with the methods of
  :class:`uavtools.generate.propulsion.base.PropulsionPart`, or a reference ``"module:attribute"``
  to one (a class is instantiated) that is imported when a build first needs it, so that the
  description layer does not import the generator;
* ``throttle``: whether the kind is commanded through the throttle actuator (``actuators.throttle``).

Where kinds come from:

* every module of :mod:`uavtools.describe.propulsion` (the built-in kinds): each registers its kind
  when imported (``register(PropulsionKind(...))`` at module level) and the package imports them all,
  so a built-in kind is a new module there (and its generator part beside the other generator parts)
  and nothing else;
* an installed package's entry point under :data:`PROPULSION_KIND_ENTRY_POINTS`, naming the
  :class:`PropulsionKind` object under the kind's name (``fixed_thrust = "my_package.thrust:KIND"``):
  loaded the first time that name is looked up (:func:`propulsion_kind`, a description naming it)
  or the kinds are listed (:func:`propulsion_kinds`), in every process (the command line, campaign
  workers), and registered once however often it is looked up (its module may also call
  :func:`register` on the same object itself). One that cannot be loaded or is not a kind of its
  name is an :class:`~uavtools.errors.InputError`, one line naming the entry point and its
  distribution;
* :func:`register`, from any module (this process, and workers forked after the call).
"""

from __future__ import annotations

import dataclasses
import importlib
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Callable, ClassVar, Mapping, Union

from ...errors import InputError
from ..sections import Section

if TYPE_CHECKING:
    from .quantities import PropulsionInput, PropulsionQuantity

__all__ = ["PropulsionModel", "PropulsionKind", "register", "unregister", "propulsion_kinds",
           "propulsion_kind", "propulsion_kind_names", "loaded_propulsion_kinds", "throttle_kinds",
           "load_propulsion", "GENERATOR_METHODS", "PROPULSION_KIND_ENTRY_POINTS"]

#: the entry-point group under which a package registers propulsion kinds:
#: ``kind_name = "package.module:KIND"``, ``KIND`` a :class:`PropulsionKind` whose ``name`` is ``kind_name``
PROPULSION_KIND_ENTRY_POINTS = "uavtools.propulsion_kinds"

#: what a generator part must offer (see :class:`uavtools.generate.propulsion.base.PropulsionPart`)
GENERATOR_METHODS = ("element", "aircraft_elements", "files", "systems", "input_properties",
                     "throttle_position_property", "aerodynamic_functions", "fuel_flow_property")


class PropulsionModel:
    """Base of the model of every propulsion kind (a frozen dataclass deriving from it).

    Subclasses set the class attribute ``kind``. The defaults say: no propulsion commands besides
    the throttle and no quantities the aerodynamic terms may use.
    """

    #: the kind's name in the description file (``[propulsion] kind = "..."``)
    kind: ClassVar[str] = ""

    def commands(self) -> Mapping[str, "PropulsionInput"]:
        """The propulsion's commands other than the throttle (inputs drive them directly)."""
        return {}

    def aerodynamic_quantities(self) -> Mapping[str, "PropulsionQuantity"]:
        """Quantities computed with the aerodynamics that its terms may use, in order."""
        return {}


@dataclass(frozen=True)
class PropulsionKind:
    """One propulsion kind: its model, loader and generator part (see the module notes).

    Parameters
    ----------
    model : type
        The kind's frozen dataclass, deriving from :class:`PropulsionModel`; ``model.kind`` names it.
    load : callable
        ``load(section) -> model``: reads the ``[propulsion]`` section (its ``kind`` already read).
    generator : object or str
        The generator part, or ``"module:attribute"`` naming it (a class there is instantiated).
    throttle : bool
        Whether the kind is commanded through the throttle actuator.
    """

    model: type
    load: Callable[[Section], PropulsionModel]
    generator: Union[str, Any]
    throttle: bool

    @property
    def name(self) -> str:
        """The kind's name (``model.kind``)."""
        return self.model.kind

    def generator_part(self) -> Any:
        """The generator part (imported and instantiated on first use when given by reference).

        Raises
        ------
        InputError
            If the reference names nothing that can be imported (the message names the kind).
        """
        try:
            return _resolve(self.generator)
        except (ImportError, AttributeError) as exc:
            raise InputError(f"its generator part {self.generator!r} cannot be loaded: "
                             f"{type(exc).__name__}: {_one_line(exc)}", field=f"propulsion kind {self.name}") from None


_KINDS: dict[str, PropulsionKind] = {}
_PARTS: dict[str, Any] = {}
#: the kinds loaded from entry points, by name (so that a listing loads each once)
_FROM_ENTRY_POINT: dict[str, PropulsionKind] = {}


def _resolve(generator: Union[str, Any]) -> Any:
    if not isinstance(generator, str):
        return generator
    if generator not in _PARTS:
        module, _, attribute = generator.partition(":")
        part = getattr(importlib.import_module(module), attribute)
        _PARTS[generator] = part() if isinstance(part, type) else part
    return _PARTS[generator]


def register(kind: PropulsionKind) -> PropulsionKind:
    """Add a propulsion kind to the registry.

    Parameters
    ----------
    kind : PropulsionKind

    Returns
    -------
    PropulsionKind
        ``kind`` (so that a module can keep it: ``KIND = register(PropulsionKind(...))``).

    Raises
    ------
    TypeError
        If the entry is malformed (a programming error of the kind's module).
    KeyError
        If another entry already has the name.
    """
    if not isinstance(kind, PropulsionKind):
        raise TypeError(f"register() takes a PropulsionKind, not {kind!r}")
    model = kind.model
    if not (isinstance(model, type) and issubclass(model, PropulsionModel)
            and dataclasses.is_dataclass(model)):
        raise TypeError(f"propulsion kind model {model!r}: must be a dataclass deriving from "
                        "PropulsionModel")
    if not (isinstance(model.kind, str) and model.kind.isidentifier()):
        raise TypeError(f"propulsion kind model {model.__name__}: its class attribute 'kind' must be "
                        f"a name (letters, digits, '_'), got {model.kind!r}")
    if not callable(kind.load):
        raise TypeError(f"propulsion kind {model.kind}: load must be callable, got {kind.load!r}")
    if isinstance(kind.generator, str) and kind.generator.count(":") != 1:
        raise TypeError(f"propulsion kind {model.kind}: a generator reference is 'module:attribute', "
                        f"got {kind.generator!r}")
    if not isinstance(kind.throttle, bool):
        raise TypeError(f"propulsion kind {model.kind}: throttle must be True or False")
    if model.kind in _KINDS and _KINDS[model.kind] != kind:
        raise KeyError(f"propulsion kind {model.kind!r} is already registered (by "
                       f"{_KINDS[model.kind].model.__module__})")
    _KINDS[model.kind] = kind
    return kind


def unregister(name: str) -> None:
    """Remove the propulsion kind ``name`` (a kind a test or a session added); no error if absent."""
    kind = _KINDS.pop(name, None)
    _FROM_ENTRY_POINT.pop(name, None)
    if kind is not None and isinstance(kind.generator, str):
        _PARTS.pop(kind.generator, None)


def _entry_points() -> dict[str, Any]:
    """The entry points of :data:`PROPULSION_KIND_ENTRY_POINTS` visible now, by name (not loaded); of
    two distributions naming the same kind, the first on the path (as for an import)."""
    from importlib.metadata import entry_points
    found: dict[str, Any] = {}
    for ep in entry_points(group=PROPULSION_KIND_ENTRY_POINTS):
        found.setdefault(ep.name, ep)
    return found


def _entry_point_name(ep: Any) -> str:
    """``name = value`` of the entry point and its distribution, for messages."""
    dist = getattr(ep, "dist", None)
    where = f"{dist.metadata['Name']} {dist.version}" if dist is not None else "an unknown distribution"
    return f"propulsion kind entry point {ep.name} = {ep.value} ({PROPULSION_KIND_ENTRY_POINTS}, {where})"


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _load_entry_point(ep: Any) -> PropulsionKind:
    """The kind the entry point ``ep`` names, registered (once: an object already registered under
    its name is the same entry).

    Raises
    ------
    InputError
        One line naming the entry point and its distribution: it cannot be loaded, it is not a
        :class:`PropulsionKind`, its kind has another name, or the kind is malformed or takes a
        name another kind has.
    """
    where = _entry_point_name(ep)
    try:
        kind = ep.load()
    except Exception as exc:          # the registering package's own error (import, attribute, ...)
        raise InputError(f"cannot be loaded: {type(exc).__name__}: {_one_line(exc)}", field=where) from None
    if not isinstance(kind, PropulsionKind):
        raise InputError(f"must name a PropulsionKind, not {type(kind).__name__}", field=where)
    name = getattr(kind.model, "kind", None)
    if name != ep.name:
        raise InputError(f"the entry point's name must be its kind's name, {name!r}", field=where)
    try:
        register(kind)
    except (TypeError, KeyError) as exc:
        message = exc.args[0] if exc.args else exc
        raise InputError(_one_line(message), field=where) from None
    _FROM_ENTRY_POINT[ep.name] = kind
    return kind


def _lookup(name: str) -> PropulsionKind:
    """The kind ``name``: registered, or loaded from its entry point (KeyError if neither)."""
    if name in _KINDS:
        return _KINDS[name]
    ep = _entry_points().get(name) if isinstance(name, str) else None
    if ep is None:
        raise KeyError(name)
    return _load_entry_point(ep)


def propulsion_kind_names() -> tuple[str, ...]:
    """Every kind's name, sorted: the registered ones and those of entry points (not loaded)."""
    return tuple(sorted(set(_KINDS) | set(_entry_points())))


def loaded_propulsion_kinds() -> dict[str, PropulsionKind]:
    """The kinds registered in this process, by name (sorted), without loading entry points."""
    return {name: _KINDS[name] for name in sorted(_KINDS)}


def propulsion_kinds() -> dict[str, PropulsionKind]:
    """Every kind, by name (sorted): the registered ones and those of every entry point, loaded.

    Raises
    ------
    InputError
        If an entry point cannot be loaded or is malformed (the message names it).
    """
    for ep in _entry_points().values():
        loaded = _FROM_ENTRY_POINT.get(ep.name)
        if loaded is None or _KINDS.get(ep.name) is not loaded:     # not loaded, or unregistered since
            _load_entry_point(ep)
    return loaded_propulsion_kinds()


def propulsion_kind(name: str) -> PropulsionKind:
    """The kind ``name`` (loaded from its entry point the first time, if a package provides it).

    Raises
    ------
    KeyError
        If there is none (the message lists the kinds).
    InputError
        If its entry point cannot be loaded or is malformed (the message names it).
    """
    try:
        return _lookup(name)
    except KeyError:
        raise KeyError(f"no propulsion kind {name!r}; kinds: {', '.join(propulsion_kind_names())}") from None


def throttle_kinds() -> tuple[str, ...]:
    """The names of the loaded kinds (:func:`loaded_propulsion_kinds`) commanded through the throttle
    actuator, sorted (a package's kind counts once a description has named it)."""
    return tuple(name for name, kind in loaded_propulsion_kinds().items() if kind.throttle)


def load_propulsion(s: Section) -> PropulsionModel:
    """The ``[propulsion]`` section: a tagged union on ``kind`` (one of :func:`propulsion_kind_names`).

    Raises
    ------
    DescriptionError
        If the kind is unknown, its entry point cannot be loaded (``propulsion.kind``, naming the
        entry point) or its section is not valid.
    """
    name = s.string("kind")
    try:
        kind = _lookup(name)
    except KeyError:
        s.fail("kind", f"must be one of {', '.join(propulsion_kind_names())}, got {name!r}")
    except InputError as exc:           # a package's entry point that cannot be loaded
        s.fail("kind", str(exc))
    model = kind.load(s)
    if type(model) is not kind.model:      # a programming error of the kind's module
        raise TypeError(f"the loader of propulsion kind {name!r} returned {type(model).__name__}, "
                        f"not {kind.model.__name__}")
    return model
