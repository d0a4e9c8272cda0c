"""Generate JSBSim XML from aircraft descriptions."""

from .build import BuildReport, build, default_root, generate_tree
from .planet import PLANETS, planet_path

__all__ = ["BuildReport", "build", "default_root", "generate_tree", "PLANETS", "planet_path"]
