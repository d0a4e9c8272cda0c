"""Variants of a description: ``[variants.NAME]`` tables whose dotted keys replace fields of the base
description; variant ``NAME`` of aircraft ``A`` is called ``A_NAME``."""

from __future__ import annotations

import copy

from .sections import DescriptionError, type_name

__all__ = ["apply_variant", "check_variants"]


def apply_variant(raw: dict, variant: str, file: str) -> tuple[dict, str]:
    """The raw description with variant ``variant`` applied, and the variant's note."""
    variants = raw.get("variants", {})
    if variant not in variants:
        raise DescriptionError(file, f"variants.{variant}",
                               f"no such variant; defined: {', '.join(sorted(variants)) or '(none)'}")
    merged = copy.deepcopy({k: v for k, v in raw.items() if k != "variants"})
    overrides = dict(variants[variant])
    for key in ("title", "data_version", "data_date"):
        if key in overrides:
            merged["aircraft"][key] = overrides.pop(key)
    note = overrides.pop("note", "")
    for dotted, value in overrides.items():
        parts = dotted.split(".")
        target = merged
        for i, part in enumerate(parts[:-1]):
            if not isinstance(target.get(part), dict):
                raise DescriptionError(file, f"variants.{variant}.{dotted}",
                                       f"replaces nothing: {'.'.join(parts[:i + 1])} is not a "
                                       "table of the base description")
            target = target[part]
        if parts[-1] not in target:
            raise DescriptionError(file, f"variants.{variant}.{dotted}",
                                   "replaces nothing: the base description has no such field")
        target[parts[-1]] = value
    return merged, note


def check_variants(raw: dict, file: str) -> None:
    """Fail unless ``[variants]`` is a table of well-named tables of replaced fields."""
    variants = raw.get("variants", {})
    if not isinstance(variants, dict):
        raise DescriptionError(file, "variants", f"must be a table of [variants.NAME] tables, got {type_name(variants)}")
    for name, value in variants.items():
        if not isinstance(value, dict):
            raise DescriptionError(file, f"variants.{name}", "must be a table of replaced fields "
                                   f"(dotted keys), got {type_name(value)} {str(value)[:40]!r}")
        if not name.replace("_", "").isalnum():
            raise DescriptionError(file, f"variants.{name}", "a variant name is letters, digits and '_' "
                                   "(it becomes part of the aircraft name)")
