"""An aircraft's autopilot as data: its design specification (``describe/data/autopilot/design.toml``: the
design point, the loop crossovers and the limits) and the gains its design gives
(``describe/data/autopilot/gains.toml``, written by :mod:`uavtools.control.autopilot_design`), read
without python-control or JSBSim: the Python autopilot (:mod:`uavtools.control.autopilot`) and the
JSBSim one (:mod:`uavtools.generate.autopilot`) take them from here."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from importlib import resources
from typing import Mapping

from ..errors import InputError

__all__ = ["DesignSpec", "design_spec", "stored_gains", "has_autopilot", "SPEC_FILE", "GAINS_FILE"]

SPEC_FILE, GAINS_FILE = "autopilot/design.toml", "autopilot/gains.toml"


@dataclass(frozen=True)
class DesignSpec:
    """An aircraft's design point, crossovers (rad/s) and limits (``describe/data/autopilot/design.toml``)."""

    aircraft: str
    airspeed_mps: float
    height_m: float
    crossover_rad_s: Mapping[str, float]
    limits: Mapping[str, float]
    washout_rad_s: float = 1.0
    integral_ratio: float = 0.2
    source: str = ""
    command_lag_s: float = 1.0


def _data(name: str) -> dict:
    return tomllib.loads(resources.files("uavtools.describe.data").joinpath(name).read_text(encoding="utf-8"))


def _section(table: Mapping, aircraft: str, what: str) -> dict:
    name = aircraft
    while name not in table:
        if "_" not in name:
            raise InputError(f"no autopilot {what} for {aircraft}; aircraft with one: "
                             f"{', '.join(sorted(table))}", field="aircraft")
        name = name.rsplit("_", 1)[0]
    return table[name]


def design_spec(aircraft: str) -> DesignSpec:
    """The design specification of ``aircraft`` (a variant ``NAME_X`` takes ``NAME``'s)."""
    entry = _section(_data(SPEC_FILE), aircraft, "design specification")
    return DesignSpec(aircraft, float(entry["airspeed_mps"]), float(entry["height_m"]),
                      {k: float(v) for k, v in entry["crossover_rad_s"].items()},
                      {k: float(v) for k, v in entry["limits"].items()},
                      float(entry.get("washout_rad_s", 1.0)), float(entry.get("integral_ratio", 0.2)),
                      entry.get("source", ""), float(entry.get("command_lag_s", 1.0)))


def stored_gains(aircraft: str) -> dict:
    """The stored autopilot gains of ``aircraft`` (``describe/data/autopilot/gains.toml``): loop -> ``{k, w_i, a}``."""
    entry = _section(_data(GAINS_FILE), aircraft, "gains")
    return {loop: {k: float(v) for k, v in values.items()} for loop, values in entry.items()
            if isinstance(values, Mapping)}


def has_autopilot(aircraft: str) -> bool:
    """Whether ``aircraft`` (or the aircraft it is a variant of) has autopilot gains."""
    try:
        stored_gains(aircraft)
    except InputError:
        return False
    return True
