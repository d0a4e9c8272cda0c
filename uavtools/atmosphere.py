"""The U.S. Standard Atmosphere 1976 temperature and speed of sound, as far as the limits of a trim
need them (the aircraft's own air comes from JSBSim, whose standard atmosphere is the same model).

Temperature is piecewise linear in geopotential height ``H = r0 h / (r0 + h)`` (``r0`` = 6,356,766 m)
over the seven layers of U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, table 4) up to
84,852 m geopotential (86 km geometric), where the model's first part ends. The speed of sound is
``a = sqrt(gamma R T)`` with ``gamma = 1.4`` and ``R = 287.05287 J/(kg K)`` (ibid., equation 50
and the constants of table 2; 340.294 m/s at sea level).

>>> round(speed_of_sound_mps(0.0), 3)
340.294
>>> round(temperature_K(11000.0 * 6356766.0 / (6356766.0 - 11000.0)), 2)
216.65
"""

from __future__ import annotations

import math

from .errors import InputError

__all__ = ["temperature_K", "speed_of_sound_mps", "TOP_HEIGHT_M", "EARTH_RADIUS_US76_M"]

#: the effective Earth radius of the geopotential height, m (US76)
EARTH_RADIUS_US76_M = 6356766.0
#: geometric height of the top of the model's first part (84,852 m geopotential), m
TOP_HEIGHT_M = 86000.0
_GAMMA = 1.4
_R_AIR = 287.05287                 # J/(kg K)
#: (base geopotential height m, base temperature K, lapse rate K/m) of each layer
_LAYERS = ((0.0, 288.15, -0.0065), (11000.0, 216.65, 0.0), (20000.0, 216.65, 0.001),
           (32000.0, 228.65, 0.0028), (47000.0, 270.65, 0.0), (51000.0, 270.65, -0.0028),
           (71000.0, 214.65, -0.002))
_TOP_GEOPOTENTIAL_M = 84852.0


def temperature_K(height_m: float) -> float:
    """US76 temperature at geometric height ``height_m`` above mean sea level, K.

    Parameters
    ----------
    height_m : float
        -5,000 m .. :data:`TOP_HEIGHT_M` (below sea level the first layer's lapse continues).

    Returns
    -------
    float
    """
    if not (isinstance(height_m, (int, float)) and -5000.0 <= height_m <= TOP_HEIGHT_M):
        raise InputError(f"must be a height in -5000..{TOP_HEIGHT_M:g} m, not {height_m!r}", field="height_m")
    H = EARTH_RADIUS_US76_M * height_m / (EARTH_RADIUS_US76_M + height_m)
    H = min(H, _TOP_GEOPOTENTIAL_M)
    base, T0, lapse = next(layer for layer in reversed(_LAYERS) if H >= layer[0] or layer[0] == 0.0)
    return T0 + lapse * (H - base)


def speed_of_sound_mps(height_m: float) -> float:
    """US76 speed of sound at geometric height ``height_m``, m/s.

    Parameters
    ----------
    height_m : float
        As for :func:`temperature_K`.

    Returns
    -------
    float
    """
    return math.sqrt(_GAMMA * _R_AIR * temperature_K(height_m))
