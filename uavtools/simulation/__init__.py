"""Nonlinear simulation: input signals, the runner, the log, the UMN example workflows."""

from .log import SimulationLog
from .runner import (DEFAULT_FRAME_RATE_HZ, DEFAULT_JSBSIM_RATE_HZ, SimulationError, signal_catalog,
                     simulate)
from .signals import Doublet, Signal, Step, Sum, ThreeTwoOneOne

__all__ = ["simulate", "SimulationLog", "SimulationError", "signal_catalog", "Signal", "Doublet",
           "Step", "ThreeTwoOneOne", "Sum", "DEFAULT_FRAME_RATE_HZ", "DEFAULT_JSBSIM_RATE_HZ"]
