"""Nonlinear simulation: input signals, the per-frame runner with its stages, a controller in the loop,
the run settings, the log, the UMN example workflows."""

from .controller import DEFAULT_SENSOR_DELAY_FRAMES, Controller, ControllerConfig
from .log import SimulationLog
from .runner import signal_catalog, simulate
from .settings import DEFAULT_FRAME_RATE_HZ, DEFAULT_JSBSIM_RATE_HZ, RunSettings, SimulationError
from .signals import Doublet, Signal, Step, Sum, ThreeTwoOneOne

__all__ = ["simulate", "RunSettings", "SimulationLog", "SimulationError", "signal_catalog", "Signal",
           "Doublet", "Step", "ThreeTwoOneOne", "Sum", "Controller", "ControllerConfig",
           "DEFAULT_SENSOR_DELAY_FRAMES", "DEFAULT_FRAME_RATE_HZ", "DEFAULT_JSBSIM_RATE_HZ"]
