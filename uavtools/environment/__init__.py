"""The UMN environment: steady wind, discrete gust, Dryden turbulence, magnetic field.

Gusts and turbulence are body-axis quantities added to what the aerodynamics and the propeller see
(the UMN "winds split"); the runner (:mod:`uavtools.simulation.runner`) feeds them to JSBSim.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

from ..validate import real_number
from .dryden import DrydenTurbulence, dryden_low_altitude
from .winds import DiscreteGust, MagneticField, SteadyWind, dipole_field_ned

#: strongest turbulence accepted: wind speed at 20 ft, m/s (twice MIL-F-8785C "severe", 45 kt)
MAX_TURBULENCE_WIND20_MPS = 46.3

__all__ = ["Environment", "Turbulence", "SteadyWind", "DiscreteGust", "MagneticField",
           "DrydenTurbulence", "dryden_low_altitude", "dipole_field_ned"]


@dataclass(frozen=True)
class Turbulence:
    """Dryden turbulence settings (UMN ``Env.Winds``: TurbWindSpeed 2 m/s, TurbWindDir 0).

    ``direction_rad`` is the direction the mean wind blows from; the low-altitude u, v, w components
    are along it, across it and vertical, and are rotated into body axes every frame. The angular
    rates are body-axis rates.

    Parameters
    ----------
    wind20_mps : float
        Mean wind speed at 20 ft, m/s (UMN ``TurbWindSpeed``), which sets the intensities.
    direction_rad : float
        The direction the mean wind blows from, rad (UMN ``TurbWindDir``).

    Examples
    --------
    >>> from uavtools.environment import Turbulence
    >>> Turbulence()
    Turbulence(wind20_mps=2.0, direction_rad=0.0)
    >>> Turbulence(wind20_mps=-1.0)
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: turbulence wind20_mps: must be a number in [0, 46.3] m/s, not -1
    """

    wind20_mps: float = 2.0
    direction_rad: float = 0.0

    def __post_init__(self):
        real_number("turbulence wind20_mps", self.wind20_mps, low=0.0, high=MAX_TURBULENCE_WIND20_MPS,
                    unit="m/s")
        real_number("turbulence direction_rad", self.direction_rad, low=-2 * math.pi, high=2 * math.pi,
                    unit="rad")


@dataclass(frozen=True)
class Environment:
    """What the air does: each part ``None`` is off (the UMN defaults: every switch 0).

    Parameters
    ----------
    wind : SteadyWind, optional
        Steady wind (None: calm).
    gust : DiscreteGust, optional
        A 1-cosine gust (None: none).
    turbulence : Turbulence, optional
        Dryden turbulence (None: none).
    magnetic_field : MagneticField
        The field the magnetometers see (default the UMN field's).

    Examples
    --------
    >>> import uavtools as ut
    >>> from uavtools.environment import SteadyWind, Turbulence
    >>> env = ut.Environment(wind=SteadyWind(5.0, 0.0), turbulence=Turbulence(wind20_mps=2.0))
    >>> env.gust is None, env.turbulence.wind20_mps
    (True, 2.0)
    >>> result = ut.trim("UltraStick25e", ut.straight_and_level(17.0))
    >>> log = ut.simulate(trim=result, env=env, duration=2.0, seed=1)
    >>> log.status, round(float(log["wind_n"][0]), 3)
    ('completed', -5.0)
    >>> ut.Environment(wind=5.0)
    Traceback (most recent call last):
        ...
    uavtools.errors.InputError: wind: a SteadyWind or None, not 5.0
    """

    wind: Optional[SteadyWind] = None
    gust: Optional[DiscreteGust] = None
    turbulence: Optional[Turbulence] = None
    magnetic_field: MagneticField = field(default_factory=MagneticField)

    def __post_init__(self):
        from ..errors import InputError
        for name, kind in (("wind", SteadyWind), ("gust", DiscreteGust), ("turbulence", Turbulence)):
            value = getattr(self, name)
            if value is not None and not isinstance(value, kind):
                raise InputError(f"a {kind.__name__} or None, not {value!r}", field=name)
        if not isinstance(self.magnetic_field, MagneticField):
            raise InputError(f"a MagneticField, not {self.magnetic_field!r}", field="magnetic_field")

    @classmethod
    def umn(cls, turbulence: bool = False, gust: bool = False, wind: bool = False) -> "Environment":
        """The UMN ``Env.Winds`` values (turbulence W20 2 m/s from 0 deg; gust at 0 s, 1 m, 1 m/s on
        every axis; steady wind 0 m/s), each switched on as asked.

        Examples
        --------
        >>> from uavtools import Environment
        >>> umn = Environment.umn(turbulence=True)
        >>> umn.turbulence, umn.wind, umn.gust
        (Turbulence(wind20_mps=2.0, direction_rad=0.0), None, None)
        """
        return cls(wind=SteadyWind() if wind else None, gust=DiscreteGust() if gust else None,
                   turbulence=Turbulence() if turbulence else None)
