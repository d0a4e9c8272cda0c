"""Finite-difference linearization, decoupled models, transfer functions and mode tables."""

from .jacobian import DEFAULT_RELATIVE_STEP, jacobians, step_sizes
from .linearize import linearize
from .models import MAT_NAMES, REDUCED_MODELS, TRANSFER_FUNCTIONS, LinearModels
from .modes import Mode, eigpara, format_modes, identify_modes

__all__ = ["linearize", "LinearModels", "Mode", "eigpara", "identify_modes", "format_modes",
           "jacobians", "step_sizes", "DEFAULT_RELATIVE_STEP", "REDUCED_MODELS",
           "TRANSFER_FUNCTIONS", "MAT_NAMES"]
