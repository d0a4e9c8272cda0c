"""Pole maps and Bode plots of the linear models (matplotlib, PNG, written atomically)."""

from __future__ import annotations

from pathlib import Path
from typing import Union

import numpy as np

from ..plotting import pyplot, save_png

__all__ = ["write_plots"]

_MARKERS = {"full": "o", "longitudinal": "s", "short_period": "^", "lateral": "D", "symmetric": "s",
            "asymmetric": "D"}


def write_plots(models, folder: Union[str, Path]) -> list[Path]:
    """Write ``poles.png`` (every model's eigenvalues, named) and one Bode plot per transfer function.

    Parameters
    ----------
    models : LinearModels
        The models to plot.
    folder : str or pathlib.Path
        Output folder (created).

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    import control
    plt = pyplot()

    folder = Path(folder)
    written = []
    fig, ax = plt.subplots(figsize=(8, 6))
    for mode in models.modes():
        marker = _MARKERS.get(mode.model, "x")
        for imag in ({mode.imag, -mode.imag} if mode.imag else {0.0}):
            ax.plot(mode.real, imag, marker, mfc="none", color=f"C{list(_MARKERS).index(mode.model)}")
        if mode.model == "full" and mode.wn > 1e-3:
            ax.annotate(mode.name, (mode.real, abs(mode.imag)), textcoords="offset points",
                        xytext=(4, 4), fontsize=8)
    for i, name in enumerate(_MARKERS):
        ax.plot([], [], _MARKERS[name], mfc="none", color=f"C{i}", label=name)
    ax.axvline(0.0, color="0.6", lw=0.8)
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("real part [1/s]")
    ax.set_ylabel("imaginary part [rad/s]")
    trim = models.trim
    ax.set_title(f"{trim.aircraft}: poles at V_s {trim.state['V_s']:.4g} m/s")
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, lw=0.3)
    written.append(save_png(fig, folder / "poles.png"))

    omega = np.logspace(-2, 2.5, 400)
    for key, tf in models.transfer_functions().items():
        fig = plt.figure(figsize=(7, 6))
        control.bode_plot(tf, omega, dB=True, deg=True, title=f"{trim.aircraft}: {key}")
        written.append(save_png(plt.gcf(), folder / f"bode_{key.replace('/', '_over_')}.png"))
        plt.close("all")
    return written
