"""Trim to arbitrary targets (UMN ``trim_UAV`` fields and rules) on JSBSim's own derivatives."""

from .manoeuvres import (
    climb,
    climbing_turn,
    level_turn,
    pull_up,
    sideslip,
    skidding_turn,
    steady_roll,
    straight_and_level,
)
from .result import TrimError, TrimResult, TrimTimeError
from .solver import DEFAULT_TOLERANCE, trim, trim_plant
from .target import FLIGHT_FIELDS, TrimTargetError, resolve_target, target_fields

__all__ = ["trim", "trim_plant", "TrimResult", "TrimError", "TrimTimeError", "TrimTargetError", "resolve_target",
           "DEFAULT_TOLERANCE", "FLIGHT_FIELDS", "target_fields",
           "straight_and_level", "climb", "level_turn", "climbing_turn", "sideslip", "pull_up",
           "steady_roll", "skidding_turn"]
