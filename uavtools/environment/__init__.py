"""The UMN environment: steady wind, discrete gust, Dryden turbulence, magnetic field.

Gusts and turbulence are body-axis quantities added to what the aerodynamics and the propeller see
(the UMN "winds split"); the runner (:mod:`uavtools.simulation.runner`) feeds them to JSBSim.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

from .dryden import DrydenTurbulence, dryden_low_altitude
from .winds import DiscreteGust, MagneticField, SteadyWind, dipole_field_ned
from ..errors import InputError

__all__ = ["Environment", "Turbulence", "SteadyWind", "DiscreteGust", "MagneticField",
           "DrydenTurbulence", "dryden_low_altitude", "dipole_field_ned"]


@dataclass(frozen=True)
class Turbulence:
    """Dryden turbulence settings (UMN ``Env.Winds``: TurbWindSpeed 2 m/s, TurbWindDir 0).

    ``direction_rad`` is the direction the mean wind blows from; the low-altitude u, v, w components
    are along it, across it and vertical, and are rotated into body axes every frame. The angular
    rates are body-axis rates.
    """

    wind20_mps: float = 2.0
    direction_rad: float = 0.0

    def __post_init__(self):
        for name in ("wind20_mps", "direction_rad"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value)):
                raise InputError(f"turbulence {name}: must be a finite number, not {value!r}")
        if self.wind20_mps < 0:
            raise InputError(f"turbulence wind20_mps: must be >= 0, not {self.wind20_mps}")


@dataclass(frozen=True)
class Environment:
    """What the air does: each part ``None`` is off (the UMN defaults: every switch 0).

    Parameters
    ----------
    wind : SteadyWind, optional
    gust : DiscreteGust, optional
    turbulence : Turbulence, optional
    magnetic_field : MagneticField
    """

    wind: Optional[SteadyWind] = None
    gust: Optional[DiscreteGust] = None
    turbulence: Optional[Turbulence] = None
    magnetic_field: MagneticField = field(default_factory=MagneticField)

    @classmethod
    def umn(cls, turbulence: bool = False, gust: bool = False, wind: bool = False) -> "Environment":
        """The UMN ``Env.Winds`` values (turbulence W20 2 m/s from 0 deg; gust at 0 s, 1 m, 1 m/s on
        every axis; steady wind 0 m/s), each switched on as asked."""
        return cls(wind=SteadyWind() if wind else None, gust=DiscreteGust() if gust else None,
                   turbulence=Turbulence() if turbulence else None)
