"""The gains of the UMN control laws per aircraft (``control/data/gains.toml``, each with its source)."""

from __future__ import annotations

import tomllib
from importlib import resources
from typing import Mapping, Union

from ..errors import InputError

__all__ = ["gains_for", "GAINS_FILE"]

GAINS_FILE = "gains.toml"
_CACHE: dict = {}


def _table() -> dict:
    if not _CACHE:
        text = resources.files("uavtools.control.data").joinpath(GAINS_FILE).read_text(encoding="utf-8")
        _CACHE.update(tomllib.loads(text))
    return _CACHE


def gains_for(law: str, aircraft: str) -> dict[str, Union[float, tuple]]:
    """The gains of control law ``law`` for ``aircraft``: numbers, or tuples for gain vectors.

    A variant ``NAME_VARIANT`` without its own section uses ``NAME``'s gains.

    Parameters
    ----------
    law : str
        ``baseline``, ``heading`` or ``lqr``.
    aircraft : str
        The aircraft name.

    Returns
    -------
    dict

    Raises
    ------
    InputError
        If there are no such gains for the aircraft.
    """
    table = _table()
    name = aircraft
    while name not in table or law not in table[name]:
        if "_" not in name:
            known = sorted(a for a, laws in table.items() if law in laws)
            raise InputError(f"controller {law}: no {law} gains for {aircraft} in uavtools/control/data/"
                             f"{GAINS_FILE}; aircraft with {law} gains: {', '.join(known) or '(none)'} "
                             "(pass gains= to the controller)")
        name = name.rsplit("_", 1)[0]
    out = {}
    for key, entry in table[name][law].items():
        value = entry["value"] if isinstance(entry, Mapping) else entry
        out[key] = tuple(float(v) for v in value) if isinstance(value, list) else float(value)
    return out
