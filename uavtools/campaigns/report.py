"""A campaign's summary (counts by status, statistics of every metric) and its plots."""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Mapping, Sequence, Union

import numpy as np

__all__ = ["summarize", "write_plots", "numeric_columns"]

_RESULT_PREFIXES = ("trim.", "mode.", "metric.")


def numeric_columns(rows: Sequence[Mapping], prefixes=_RESULT_PREFIXES) -> dict[str, np.ndarray]:
    """The numeric columns of the flat rows whose name starts with one of ``prefixes`` (NaN where
    a row has no value)."""
    names: dict[str, None] = {}
    for row in rows:
        names.update((k, None) for k, v in row.items() if k.startswith(prefixes)
                     and isinstance(v, (int, float)) and not isinstance(v, bool))
    return {n: np.array([float(r[n]) if isinstance(r.get(n), (int, float)) and r.get(n) is not None
                         else math.nan for r in rows]) for n in names}


def summarize(rows: Sequence[Mapping]) -> dict:
    """Counts by status, and mean, standard deviation, min and max of every result column over the
    cases that finished (status ``ok``).

    Parameters
    ----------
    rows : sequence of dict
        Flat rows (:func:`uavtools.campaigns.store.flat_row`).

    Returns
    -------
    dict
        ``cases``, ``status`` (status -> count), ``metrics`` (column -> mean std min max count).
    """
    statuses: dict[str, int] = {}
    for r in rows:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    ok = [r for r in rows if r["status"] == "ok"]
    stats = {}
    for name, x in numeric_columns(ok).items():
        x = x[np.isfinite(x)]
        if len(x):
            stats[name] = {"mean": float(np.mean(x)), "std": float(np.std(x, ddof=1)) if len(x) > 1 else 0.0,
                           "min": float(np.min(x)), "max": float(np.max(x)), "count": int(len(x))}
    return {"cases": len(rows), "status": statuses, "metrics": stats}


def safe_file_name(name: str) -> str:
    """``name`` as one file name: every character but letters, digits and ``. _ -`` becomes ``_``
    (a dispersion named ``aero_scale.Cl/p`` must not write into a sub-folder ``Cl``), no leading
    dot, at most 200 characters."""
    stem = re.sub(r"[^A-Za-z0-9._-]", "_", name).lstrip(".") or "_"
    return stem[:200]


def write_plots(folder: Union[str, Path], rows: Sequence[Mapping], dispersed: Sequence[str],
                grid: Sequence[str], title: str, max_metrics: int = 24) -> list[Path]:
    """PNG plots: a histogram of every metric, every metric against every dispersed parameter, and
    for a grid over two or more parameters the envelope map (status over the first two).

    Parameters
    ----------
    folder : str or pathlib.Path
    rows : sequence of dict
        Flat rows (:func:`uavtools.campaigns.store.flat_row`).
    dispersed : sequence of str
        The dispersed parameters.
    grid : sequence of str
        The grid parameters (the envelope map's axes are the first two numeric ones).
    title : str
    max_metrics : int
        At most this many metrics in each figure.

    Returns
    -------
    list of pathlib.Path
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..files import write_atomic
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written = []

    def save(fig, name):
        import io
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=90)
        plt.close(fig)
        path = folder / safe_file_name(name)
        write_atomic(path, buffer.getvalue())
        written.append(path)

    ok = [r for r in rows if r["status"] == "ok"]
    metrics = {k: v for k, v in numeric_columns(ok).items() if np.isfinite(v).any()}
    names = list(metrics)[:max_metrics]
    if names:
        n = len(names)
        cols = min(4, n)
        fig, axes = plt.subplots(math.ceil(n / cols), cols, figsize=(3.2 * cols, 2.4 * math.ceil(n / cols)),
                                 squeeze=False)
        for ax, name in zip(axes.flat, names):
            x = metrics[name]
            ax.hist(x[np.isfinite(x)], bins=min(30, max(5, len(x) // 5)))
            ax.set_title(name, fontsize=8)
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        fig.suptitle(f"{title}: {len(ok)} cases")
        fig.tight_layout()
        save(fig, "histograms.png")
    params = numeric_columns(ok, prefixes=tuple(f"param.{p}" for p in dispersed if p != "seed"))
    for pname, px in params.items():
        n = len(names)
        if not n:
            break
        cols = min(4, n)
        fig, axes = plt.subplots(math.ceil(n / cols), cols, figsize=(3.2 * cols, 2.4 * math.ceil(n / cols)),
                                 squeeze=False)
        for ax, name in zip(axes.flat, names):
            ax.plot(px, metrics[name], ".", markersize=3)
            ax.set_title(name, fontsize=8)
            ax.set_xlabel(pname[len("param."):], fontsize=8)
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        fig.tight_layout()
        save(fig, f"against_{pname[len('param.'):]}.png")
    numeric_grid = [g for g in grid if g != "aircraft"]
    if len(numeric_grid) >= 2:
        a, b = (f"param.{g}" for g in numeric_grid[:2])
        fig, ax = plt.subplots(figsize=(5, 4))
        for status, marker in (("ok", "o"), ("no_trim", "x"), ("diverged", "s"), ("failed", "^"), ("error", "v")):
            pts = [(r[a], r[b]) for r in rows if r["status"] == status and a in r and b in r]
            if pts:
                ax.plot(*zip(*pts), marker, linestyle="none", label=status)
        ax.set_xlabel(numeric_grid[0])
        ax.set_ylabel(numeric_grid[1])
        ax.legend(fontsize=8)
        ax.set_title(f"{title}: envelope")
        fig.tight_layout()
        save(fig, "envelope.png")
    return written
