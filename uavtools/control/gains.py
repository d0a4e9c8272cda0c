"""The gains of the UMN control laws per aircraft (``control/data/gains.toml``, each with its source)."""

from __future__ import annotations

import tomllib
from importlib import resources
from typing import Mapping, Union

from ..errors import InputError

__all__ = ["gains_for", "default_gains", "flatten_gains", "GAINS_FILE"]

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

    Examples
    --------
    >>> from uavtools.control import gains_for
    >>> sorted(gains_for("baseline", "UltraStick25e"))
    ['a_YD', 'k_YD', 'ki_PT', 'ki_RT', 'kp_PD', 'kp_PT', 'kp_RD', 'kp_RT', 'surface_limit']
    >>> gains_for("baseline", "NoSuchPlane")
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: controller baseline: no baseline gains for NoSuchPlane in ...
    """
    table = _table()
    name = aircraft
    while name not in table or law not in table[name]:
        if "_" not in name:
            known = sorted(a for a, laws in table.items() if law in laws)
            raise InputError(f"no {law} gains for {aircraft} in uavtools/control/data/"
                             f"{GAINS_FILE}; aircraft with {law} gains: {', '.join(known) or '(none)'} "
                             "(pass gains= to the controller)", field=f"controller {law}")
        name = name.rsplit("_", 1)[0]
    out = {}
    for key, entry in table[name][law].items():
        value = entry["value"] if isinstance(entry, Mapping) else entry
        out[key] = tuple(float(v) for v in value) if isinstance(value, list) else float(value)
    return out


def default_gains(law: str, aircraft: str) -> dict[str, Union[float, tuple]]:
    """The gains law ``law`` flies with by default on ``aircraft``.

    Its own gains; the heading law's on top of the baseline's, whose inner loops it uses. The
    Python laws (:mod:`.laws`) and the C laws (:mod:`.clib`) both take their defaults here.
    """
    gains = gains_for(law, aircraft)
    if law == "heading":
        gains = {**gains_for("baseline", aircraft), **gains}
    return gains


def flatten_gains(gains: Mapping[str, object]) -> dict[str, float]:
    """Gains as the C ABI's parameters: a vector ``K`` becomes ``K[0]``, ``K[1]``, ..."""
    out = {}
    for name, value in gains.items():
        if isinstance(value, (tuple, list)):
            out.update({f"{name}[{i}]": float(v) for i, v in enumerate(value)})
        else:
            out[name] = float(value)
    return out
