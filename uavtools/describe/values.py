"""The value types of a description: numbers with their unit and source, points, curves, constants.

Plain data shared by every part of the description model (:mod:`uavtools.describe.model`, the
propulsion kinds in :mod:`uavtools.describe.propulsion`) and read by
:mod:`uavtools.describe.sections`. Nothing here knows about JSBSim.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

import numpy as np

__all__ = ["Scalar", "Location", "Polynomial", "Table1D", "Curve", "Parameter"]


@dataclass(frozen=True)
class Scalar:
    """A number with its SI unit and source note."""

    value: float
    unit: str
    source: str


@dataclass(frozen=True)
class Location:
    """A point of the airframe, stored in body axes (x forward, y right, z down) in metres."""

    body_m: tuple[float, float, float]
    source: str

    def structural_m(self) -> tuple[float, float, float]:
        """The same point in JSBSim's structural frame (x aft, y right, z up), metres."""
        x, y, z = self.body_m
        return (-x, y, -z)

    def relative_to(self, origin: "Location") -> np.ndarray:
        """Body-axis vector from ``origin`` to this point, metres."""
        return np.subtract(self.body_m, origin.body_m)


@dataclass(frozen=True)
class Polynomial:
    """Polynomial, coefficients highest power first (MATLAB ``polyval`` order)."""

    coefficients: tuple[float, ...]
    unit: str
    source: str

    def __call__(self, x: Union[float, np.ndarray]) -> Union[float, np.ndarray]:
        return np.polyval(self.coefficients, x)


@dataclass(frozen=True)
class Table1D:
    """Piecewise-linear table, held constant beyond its end breakpoints."""

    breakpoints: tuple[float, ...]
    values: tuple[float, ...]
    unit: str
    source: str

    def __call__(self, x: Union[float, np.ndarray]) -> Union[float, np.ndarray]:
        return np.interp(x, self.breakpoints, self.values)


Curve = Union[Polynomial, Table1D]


@dataclass(frozen=True)
class Parameter:
    """A named constant of the aerodynamic (or a propulsion) model.

    A ``runtime`` parameter becomes a JSBSim property holding ``value`` at load time, so that it can be
    switched in a running simulation (e.g. an asymmetry switch); the others are folded into the
    generated functions.
    """

    value: float
    unit: str
    source: str
    runtime: bool = False

