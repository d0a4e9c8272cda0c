"""Write a description (nested dicts and lists of strings, numbers and booleans) as TOML text.

Every top-level table, and a table whose values include tables, is written as a ``[section]``; a
table of plain values below the top as an inline table; a list of tables one inline table per line. Strings are TOML basic strings (JSON
escapes are TOML escapes). The output reads back with :mod:`tomllib` to the same data.
"""

from __future__ import annotations

import json
import math
import re

__all__ = ["dumps"]

_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(key: str) -> str:
    return key if _BARE.match(key) else json.dumps(key, ensure_ascii=False)


def _value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + " }"
    if isinstance(value, (list, tuple)):
        if value and all(isinstance(v, dict) for v in value):
            return "[\n" + "".join(f"  {_value(v)},\n" for v in value) + "]"
        if value and all(isinstance(v, (list, tuple)) for v in value):
            return "[\n" + "".join(f"  {_value(v)},\n" for v in value) + "]"
        return "[" + ", ".join(_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {type(value).__name__} as TOML")


def _is_section(value, top: bool) -> bool:
    """A table written as a ``[section]``: every table at the top level, below it a table that
    holds tables."""
    return isinstance(value, dict) and (top or any(isinstance(v, dict) for v in value.values()))


def _section(lines: list, path: list, table: dict) -> None:
    top = not path
    plain = {k: v for k, v in table.items() if not _is_section(v, top)}
    if path and (plain or not table):
        lines.append(f"[{'.'.join(_key(p) for p in path)}]")
    for k, v in plain.items():
        lines.append(f"{_key(k)} = {_value(v)}")
    if path and plain:
        lines.append("")
    for k, v in table.items():
        if _is_section(v, top):
            _section(lines, path + [k], v)


def dumps(data: dict, header: str = "") -> str:
    """The TOML text of ``data``, after the comment lines of ``header``."""
    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    if lines:
        lines.append("")
    _section(lines, [], data)
    return "\n".join(lines).rstrip() + "\n"
