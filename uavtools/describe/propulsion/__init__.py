"""Propulsion kinds of the description format: the registry (:mod:`.registry`) and the built-in kinds,
one module each (``electric``, ``table_engine``, ``coefficient_terms``, ``none``), with the parts
several kinds share (``propeller``, ``quantities``).

Importing this package imports every module in it, and each kind module registers its kind; so a new
built-in kind is a new module here (with its generator part in :mod:`uavtools.generate.propulsion`)
and no other file changes. A kind of another package is an entry point under
:data:`PROPULSION_KIND_ENTRY_POINTS` (``uavtools.propulsion_kinds``) naming its :class:`PropulsionKind`,
loaded when first looked up in any process (see :mod:`.registry`). The registry is walkable:
:func:`propulsion_kinds`.
"""

from __future__ import annotations

import importlib
import pkgutil

from .registry import (
    GENERATOR_METHODS,
    PROPULSION_KIND_ENTRY_POINTS,
    PropulsionKind,
    PropulsionModel,
    load_propulsion,
    loaded_propulsion_kinds,
    propulsion_kind,
    propulsion_kind_names,
    propulsion_kinds,
    register,
    throttle_kinds,
    unregister,
)

__all__ = ["GENERATOR_METHODS", "PROPULSION_KIND_ENTRY_POINTS", "PropulsionKind", "PropulsionModel",
           "load_propulsion", "loaded_propulsion_kinds", "propulsion_kind", "propulsion_kind_names",
           "propulsion_kinds", "register", "throttle_kinds", "unregister"]

for _module in sorted(m.name for m in pkgutil.iter_modules(__path__)):
    importlib.import_module(f"{__name__}.{_module}")
