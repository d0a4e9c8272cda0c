"""Shared matplotlib plumbing: a headless pyplot and atomic PNG output."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Union

from .files import write_atomic

__all__ = ["pyplot", "save_png"]


def pyplot():
    """``matplotlib.pyplot`` on the non-interactive Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_png(fig, path: Union[str, Path], dpi: int = 110) -> Path:
    """Write ``fig`` as a PNG atomically, close it, and return the path."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi)
    path = Path(path)
    write_atomic(path, buffer.getvalue())
    pyplot().close(fig)
    return path
