"""Generate JSBSim XML (and each aircraft's interface file) from aircraft descriptions."""

from .build import BuildReport, build, generate_tree

__all__ = ["BuildReport", "build", "generate_tree"]
