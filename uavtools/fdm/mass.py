"""Mass properties of a loaded aircraft as JSBSim computes them, in SI."""

from __future__ import annotations

import numpy as np

from . import properties as P
from .units import KG_PER_SLUG, KGM2_PER_SLUGFT2, M_PER_IN

__all__ = ["mass_properties"]


def mass_properties(session) -> dict:
    """Mass (kg), CG in the structural frame (x aft, y right, z up; m) and inertia tensor (kg m^2)
    of the aircraft in ``session``, as JSBSim sets them at ``run_ic`` (run here, 1000 ft up)."""
    f = session.fdm
    session.activate()
    f[P.IC["height_agl_ft"]] = 1000.0   # clear of the ground
    f.run_ic()
    mb = f.get_mass_balance()
    return {"mass_kg": f[P.MASS_SLUGS] * KG_PER_SLUG,
            "cg_structural_m": (np.array(mb.get_xyz_cg()).ravel() * M_PER_IN).tolist(),
            "inertia_kgm2": (np.array(mb.get_J()) * KGM2_PER_SLUGFT2).tolist()}
