"""Processor in the loop: the simulation and external flight software over a real-time link.

wire formats (:mod:`~uavtools.pil.packets`: the UMN-style packet; :mod:`~uavtools.pil.mavlink`:
MAVLink 2 HIL) over links (:mod:`~uavtools.pil.links`: UDP, serial); the simulation's end
(:mod:`~uavtools.pil.bridge`, :func:`run_pil`) and the flight computer's end
(:mod:`~uavtools.pil.flightcode`).
"""

from .links import parse_link
from .runner import PilResult, run_pil

__all__ = ["run_pil", "PilResult", "parse_link"]
