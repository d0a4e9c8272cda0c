"""The parameters a campaign can disperse: their names, SI units, allowed values and what they set.

A parameter name is a plain name (``mass_scale``) or a family and a member (``target.V_s``,
``sensor_bias.p``, ``aero_scale.Cm.alpha``). Each belongs to one *stage* of a case, which says what
it changes:

``aircraft``
    The aircraft to fly (a name in the JSBSim root).
``airframe``
    The aircraft description (mass, CG, inertia, aerodynamic terms): a case with any of these flies
    an aircraft generated from the dispersed description.
``target``
    The trim target (the fields of :func:`uavtools.trim`).
``environment``
    Steady wind, discrete gust, Dryden turbulence.
``sensors`` / ``servos``
    The sensor models (bias added, scale factor multiplied) and the servo bandwidths.
``seed``
    The run's random seed (turbulence and sensor noise).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

from ..environment import MAX_TURBULENCE_WIND20_MPS
from ..environment.winds import MAX_GUST_LENGTH_M, MAX_WIND_MPS
from ..errors import InputError
from ..sensors import CHANNEL_UNITS
from ..state import TRIM_FLIGHT_FIELDS, UNITS

__all__ = ["Parameter", "parameter", "PARAMETERS", "FAMILIES", "describe_parameters"]

_TWO_PI = 2 * math.pi


@dataclass(frozen=True)
class Parameter:
    """One dispersible parameter.

    Attributes
    ----------
    name : str
    stage : str
        ``aircraft airframe target environment sensors servos seed``.
    unit : str
        SI unit (``"1"`` for a scale factor).
    low, high : float
        Allowed values (inclusive).
    description : str
    """

    name: str
    stage: str
    unit: str
    low: float
    high: float
    description: str

    def check(self, value, field: str):
        """``value`` if it is allowed, else an :class:`InputError` naming ``field``."""
        if self.stage == "aircraft":
            if not isinstance(value, str) or not value:
                raise InputError(f"an aircraft name (a string), not {value!r}", field=field)
            return value
        if self.stage == "seed":
            if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < 2 ** 32:
                raise InputError(f"a seed is an integer in [0, 2^32), not {value!r}", field=field)
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise InputError(f"must be a finite number ({self.unit}), not {value!r}", field=field)
        if not self.low <= value <= self.high:
            raise InputError(f"{value!r} is outside [{self.low:g}, {self.high:g}] {self.unit} "
                             f"({self.description})", field=field)
        return float(value)


#: the plain parameters
PARAMETERS: dict[str, Parameter] = {p.name: p for p in (
    Parameter("aircraft", "aircraft", "", 0, 0, "the aircraft flown (a grid of names)"),
    Parameter("seed", "seed", "", 0, 2 ** 32 - 1, "the random seed of the run (default: one per case)"),
    Parameter("mass_scale", "airframe", "1", 0.2, 5.0, "mass multiplied by this (inertia unchanged)"),
    Parameter("cg_shift_x_m", "airframe", "m", -2.0, 2.0, "CG moved forward along body x"),
    Parameter("cg_shift_y_m", "airframe", "m", -2.0, 2.0, "CG moved right along body y"),
    Parameter("cg_shift_z_m", "airframe", "m", -2.0, 2.0, "CG moved down along body z"),
    Parameter("inertia_scale", "airframe", "1", 0.2, 5.0, "Ixx, Iyy, Izz and Ixz multiplied by this"),
    Parameter("wind_speed_mps", "environment", "m/s", 0.0, MAX_WIND_MPS, "steady wind speed"),
    Parameter("wind_from_rad", "environment", "rad", -_TWO_PI, _TWO_PI,
              "direction the steady wind blows from (0 north)"),
    Parameter("turbulence_wind20_mps", "environment", "m/s", 0.0, MAX_TURBULENCE_WIND20_MPS,
              "Dryden turbulence: wind speed at 20 ft (0: off)"),
    Parameter("turbulence_direction_rad", "environment", "rad", -_TWO_PI, _TWO_PI,
              "Dryden turbulence: direction the mean wind blows from"),
    Parameter("gust_u_mps", "environment", "m/s", -MAX_WIND_MPS, MAX_WIND_MPS,
              "discrete gust amplitude along body x (all three 0: no gust)"),
    Parameter("gust_v_mps", "environment", "m/s", -MAX_WIND_MPS, MAX_WIND_MPS, "discrete gust amplitude along body y"),
    Parameter("gust_w_mps", "environment", "m/s", -MAX_WIND_MPS, MAX_WIND_MPS, "discrete gust amplitude along body z"),
    Parameter("gust_start_s", "environment", "s", 0.0, 1e6, "discrete gust start time"),
    Parameter("gust_length_m", "environment", "m", 0.0, MAX_GUST_LENGTH_M, "discrete gust length on every axis"),
    Parameter("servo_bandwidth_scale", "servos", "1", 0.05, 20.0, "every servo's bandwidth multiplied by this"),
)}

_INERTIA = ("Ixx", "Iyy", "Izz", "Ixz")
#: the start fields of an approach case that can be dispersed, with their units
APPROACH_START_UNITS = {"start_distance_m": "m", "start_height_m": "m", "start_offset_m": "m", "intercept_rad": "rad"}
#: their ranges (uavtools.control.approach.fly_approach's)
APPROACH_START_RANGES = {"start_distance_m": (1000.0, 30000.0), "start_height_m": (121.92, 3000.0),
                         "start_offset_m": (-5000.0, 5000.0), "intercept_rad": (0.0, math.pi / 2)}
#: the families: prefix -> (stage, unit, low, high, description, the members allowed or None)
FAMILIES: dict[str, tuple] = {
    "target": ("target", None, -math.inf, math.inf, "trim target field", TRIM_FLIGHT_FIELDS),
    "inertia_scale": ("airframe", "1", 0.2, 5.0, "this inertia element multiplied by the value", _INERTIA),
    "aero_scale": ("airframe", "1", -10.0, 10.0,
                   "an aerodynamic coefficient (aero_scale.Cm) or one of its terms "
                   "(aero_scale.Cm.alpha: the term with regressor 'alpha') multiplied by the value", None),
    "sensor_bias": ("sensors", None, -1e6, 1e6, "added to the channel's bias", tuple(CHANNEL_UNITS)),
    "sensor_scale": ("sensors", "1", 0.0, 10.0, "the channel's scale factor multiplied by the value",
                     tuple(CHANNEL_UNITS)),
    "servo_bandwidth_scale": ("servos", "1", 0.05, 20.0, "this surface's servo bandwidth multiplied by the value",
                              None),
    "approach": ("approach", None, -30000.0, 30000.0,
                 "the start of an approach case (approach.start_offset_m: m right of the centreline; "
                 "start_distance_m, start_height_m m; intercept_rad)", APPROACH_START_UNITS),
}


def parameter(name: str, field: Optional[str] = None) -> Parameter:
    """The :class:`Parameter` called ``name``.

    Parameters
    ----------
    name : str
        A plain name or ``family.member``.
    field : str, optional
        What error messages call it (default ``name``).

    Raises
    ------
    InputError
        For an unknown name, with the names allowed.
    """
    field = field or name
    if name in PARAMETERS:
        return PARAMETERS[name]
    family, _, member = name.partition(".")
    if family not in FAMILIES or not member:
        raise InputError(f"unknown parameter {name!r}; allowed: {', '.join(PARAMETERS)}, "
                         + ", ".join(f"{f}.<member>" for f in FAMILIES), field=field)
    stage, unit, low, high, description, members = FAMILIES[family]
    if members is not None and member not in members:
        raise InputError(f"{family} has no member {member!r}; allowed: {', '.join(members)}", field=field)
    if family == "target":
        unit = UNITS.get(member, "m/s" if member == "V_s" else "m")
    elif family == "sensor_bias":
        unit = CHANNEL_UNITS[member]
    elif family == "approach":
        unit = APPROACH_START_UNITS[member]
        low, high = APPROACH_START_RANGES[member]
    return Parameter(name, stage, unit, low, high, description)


def describe_parameters() -> list[dict]:
    """Every parameter and family, for documentation and ``--json`` output.

    Returns
    -------
    list of dict
        One per parameter (``name stage unit low high description``), then one per family
        (``<family>.<member>``, with its ``members`` or None).

    Examples
    --------
    >>> from uavtools.campaigns import describe_parameters
    >>> rows = describe_parameters()
    >>> sorted(rows[0])
    ['description', 'high', 'low', 'name', 'stage', 'unit']
    >>> "mass_scale" in [row["name"] for row in rows]
    True
    """
    rows = [{"name": p.name, "stage": p.stage, "unit": p.unit, "low": p.low, "high": p.high,
             "description": p.description} for p in PARAMETERS.values()]
    for family, (stage, unit, low, high, description, members) in FAMILIES.items():
        rows.append({"name": f"{family}.<member>", "stage": stage, "unit": unit, "low": low, "high": high,
                     "description": description, "members": list(members) if members else None})
    return rows
