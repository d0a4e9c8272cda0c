"""A campaign's summary (counts by status, statistics of every metric, the constant columns) and its
plots (one figure per group of results, units on every axis)."""

from __future__ import annotations

import math
import re
import textwrap
from pathlib import Path
from typing import Mapping, Optional, Sequence, Union

import numpy as np

from ..errors import InputError
from .units import UNKNOWN_UNIT, column_units, record_units

__all__ = ["summarize", "write_plots", "numeric_columns", "constant_value", "metric_groups",
           "envelope_points", "record_units", "GROUPS"]

_RESULT_PREFIXES = ("trim.", "mode.", "metric.")
#: column prefix -> (group, title): the parts of a record, one figure each
GROUPS = {"trim.": ("trim", "trim"), "mode.": ("modes", "linear modes"), "metric.": ("metrics", "metrics")}
#: how the envelope map marks each status
STATUS_MARKERS = (("ok", "o"), ("no_trim", "x"), ("diverged", "s"), ("failed", "^"), ("error", "v"))
#: a column is constant where its spread is at most this fraction of its magnitude plus
#: CONSTANT_ABSOLUTE (roundoff of a value the target fixes)
CONSTANT_RELATIVE = 1e-9
CONSTANT_ABSOLUTE = 1e-12


def numeric_columns(rows: Sequence[Mapping], prefixes=_RESULT_PREFIXES) -> dict[str, np.ndarray]:
    """The numeric columns of the flat rows whose name starts with one of ``prefixes`` (NaN where
    a row has no value)."""
    names: dict[str, None] = {}
    for row in rows:
        names.update((k, None) for k, v in row.items() if k.startswith(prefixes)
                     and isinstance(v, (int, float)) and not isinstance(v, bool))
    return {n: np.array([float(r[n]) if isinstance(r.get(n), (int, float)) and r.get(n) is not None
                         else math.nan for r in rows]) for n in names}


def constant_value(x: np.ndarray) -> Optional[float]:
    """The value of a column whose finite values are all the same (to 1e-9 of their magnitude, or
    1e-12 absolute: roundoff), else None."""
    x = x[np.isfinite(x)]
    if not len(x):
        return None
    spread = float(np.max(x) - np.min(x))
    if spread <= CONSTANT_RELATIVE * float(np.max(np.abs(x))) + CONSTANT_ABSOLUTE:
        return float(np.mean(x))
    return None


def summarize(rows: Sequence[Mapping]) -> dict:
    """Counts by status, and mean, standard deviation, min and max of every result column over the
    cases that finished (status ``ok``); the columns that are constant over them.

    Parameters
    ----------
    rows : sequence of dict
        Flat rows (:func:`uavtools.campaigns.store.flat_row`).

    Returns
    -------
    dict
        ``cases``, ``status`` (status -> count), ``metrics`` (column -> mean std min max count),
        ``constant`` (column -> its value, for the columns :func:`constant_value` finds constant:
        the plots leave them out).
    """
    statuses: dict[str, int] = {}
    for r in rows:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    ok = [r for r in rows if r["status"] == "ok"]
    stats, constant = {}, {}
    for name, x in numeric_columns(ok).items():
        value = constant_value(x)
        if value is not None:
            constant[name] = value
        x = x[np.isfinite(x)]
        if len(x):
            stats[name] = {"mean": float(np.mean(x)), "std": float(np.std(x, ddof=1)) if len(x) > 1 else 0.0,
                           "min": float(np.min(x)), "max": float(np.max(x)), "count": int(len(x))}
    return {"cases": len(rows), "status": statuses, "metrics": stats, "constant": constant}


def safe_file_name(name: str) -> str:
    """``name`` as one file name: every character but letters, digits and ``. _ -`` becomes ``_``
    (a dispersion named ``aero_scale.Cl/p`` must not write into a sub-folder ``Cl``), no leading
    dot, at most 200 characters."""
    stem = re.sub(r"[^A-Za-z0-9._-]", "_", name).lstrip(".") or "_"
    return stem[:200]


def metric_groups(columns: Sequence[str], kind: Optional[str] = None) -> dict[str, tuple[str, list[str]]]:
    """The result columns by the part of the record they come from: ``trim`` (the trim every case
    records), ``modes`` (the linear modes), ``metrics`` (what the kind's run measured).

    Returns
    -------
    dict
        Group -> (its title, its columns in order); only groups with columns.
    """
    title = "metrics"
    if kind is not None:
        from .kinds import case_kind
        try:
            title = case_kind(kind).metrics_title
        except InputError:
            pass
    out: dict[str, tuple[str, list[str]]] = {}
    for prefix, (group, name) in GROUPS.items():
        members = [c for c in columns if c.startswith(prefix)]
        if members:
            out[group] = (title if group == "metrics" else name, members)
    return out


def axis_label(column: str, unit: str) -> str:
    """``name [unit]`` of a column (its group prefix dropped)."""
    for prefix in (*GROUPS, "param."):
        if column.startswith(prefix):
            column = column[len(prefix):]
            break
    return f"{column} [{unit}]"


def _constant_note(constant: Mapping[str, float], units: Mapping[str, str]) -> str:
    items = [f"{axis_label(c, units.get(c, UNKNOWN_UNIT)).rsplit(' [', 1)[0]} = {v:.6g}"
             + ("" if units.get(c) in ("1", None, UNKNOWN_UNIT) else f" {units[c]}")
             for c, v in constant.items()]
    return "constant over the ok cases, not shown: " + ", ".join(items)


def write_plots(folder: Union[str, Path], rows: Sequence[Mapping], dispersed: Sequence[str],
                grid: Sequence[str], title: str, max_metrics: int = 24, *,
                units: Optional[Mapping[str, str]] = None, kind: Optional[str] = None) -> list[Path]:
    """PNG plots, every axis with its unit: for each group of results (:func:`metric_groups`) the
    histograms of its columns (``histograms_<group>.png``) and each column against every
    dispersed parameter (``against_<parameter>_<group>.png``), and for a grid over two or more
    parameters the envelope map (status over the first two, one panel per aircraft:
    ``envelope.png``). Columns constant over the ok cases (:func:`constant_value`) are left out
    and listed in a note on their group's figures.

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
        At most this many columns in one figure: a group with more continues in
        ``histograms_<group>_2.png`` and so on.
    units : mapping, optional
        Column -> unit known from the records (:func:`uavtools.campaigns.units.record_units`).
    kind : str, optional
        The campaign's case kind (the units and the title of its metrics).

    Returns
    -------
    list of pathlib.Path
    """
    from ..validate import whole_number
    max_metrics = whole_number("max_metrics", max_metrics, low=1, high=10_000)
    pyplot = _pyplot()
    from matplotlib.ticker import MaxNLocator

    from ..files import write_atomic
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    def save(fig, name):
        import io
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=90)
        pyplot.close(fig)
        path = folder / safe_file_name(name)
        write_atomic(path, buffer.getvalue())
        written.append(path)

    def grid_of(n):
        cols = min(4, n)
        fig, axes = pyplot.subplots(math.ceil(n / cols), cols, figsize=(3.4 * cols, 2.7 * math.ceil(n / cols) + 0.6),
                                    squeeze=False)
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        return fig, axes

    def finish(fig, heading, note):
        fig.suptitle(heading)
        width_in, height_in = fig.get_size_inches()
        lines = textwrap.wrap(note, max(40, int(16 * width_in))) if note else []
        if lines:      # room at the bottom for the note, 0.11 in a line of 6 pt text
            fig.set_size_inches(width_in, height_in + 0.11 * len(lines))
            height_in += 0.11 * len(lines)
            fig.text(0.01, 0.01, "\n".join(lines), fontsize=6, va="bottom", ha="left")
        fig.tight_layout(rect=(0, (0.11 * len(lines) + 0.05) / height_in if lines else 0, 1, 0.97))

    ok = [r for r in rows if r["status"] == "ok"]
    columns = {k: v for k, v in numeric_columns(ok).items() if np.isfinite(v).any()}
    params = numeric_columns(ok, prefixes=tuple(f"param.{p}" for p in dispersed if p != "seed"))
    unit = column_units([*columns, *params, *(f"param.{g}" for g in grid)], kind, units)
    for group, (name, members) in metric_groups(list(columns), kind).items():
        constant = {c: v for c in members if (v := constant_value(columns[c])) is not None}
        shown = [c for c in members if c not in constant]
        note = _constant_note(constant, unit) if constant else ""
        pages = [shown[i:i + max_metrics] for i in range(0, len(shown), max_metrics)] or [[]]
        for page, names in enumerate(pages, start=1):
            suffix = "" if page == 1 else f"_{page}"
            heading = f"{title}: {name}, {len(ok)} ok cases" + (f" ({page}/{len(pages)})" if len(pages) > 1 else "")
            if not names:      # every column of the group constant: the figure says so
                fig, ax = pyplot.subplots(figsize=(10, 1.4))
                ax.axis("off")
                ax.text(0.5, 0.5, "every column constant over the ok cases", ha="center", va="center")
                finish(fig, heading, note)
                save(fig, f"histograms_{group}{suffix}.png")
                continue
            fig, axes = grid_of(len(names))
            for ax, c in zip(axes.flat, names):
                x = columns[c][np.isfinite(columns[c])]
                ax.hist(x, bins=min(30, max(5, len(x) // 5)))
                ax.set_xlabel(axis_label(c, unit[c]), fontsize=8)
                ax.set_ylabel("cases [count]", fontsize=8)
                ax.tick_params(labelsize=7)
                ax.xaxis.set_major_locator(MaxNLocator(4))
                ax.yaxis.set_major_locator(MaxNLocator(integer=True))
            finish(fig, heading, note)
            save(fig, f"histograms_{group}{suffix}.png")
            for pname, px in params.items():
                fig, axes = grid_of(len(names))
                for ax, c in zip(axes.flat, names):
                    ax.plot(px, columns[c], ".", markersize=3)
                    ax.set_xlabel(axis_label(pname, unit[pname]), fontsize=8)
                    ax.set_ylabel(axis_label(c, unit[c]), fontsize=8)
                    ax.tick_params(labelsize=7)
                    ax.xaxis.set_major_locator(MaxNLocator(4))
                finish(fig, f"{heading}, against {pname[len('param.'):]}", note)
                save(fig, f"against_{pname[len('param.'):]}_{group}{suffix}.png")
    numeric_grid = [g for g in grid if g != "aircraft"]
    if len(numeric_grid) >= 2:
        save(_envelope(pyplot, rows, numeric_grid[:2], unit, title), "envelope.png")
    return written


def _envelope(pyplot, rows: Sequence[Mapping], axes_names: Sequence[str], unit: Mapping[str, str], title: str):
    """The envelope map: the status of every case over two grid parameters, one panel per
    aircraft (:func:`envelope_points`: the cases of two aircraft would fall on the same points)."""
    a, b = (f"param.{g}" for g in axes_names)
    panels = envelope_points(rows, axes_names) or {None: {}}
    fig, axes = pyplot.subplots(1, len(panels), figsize=(4.6 * len(panels), 4), squeeze=False,
                                sharex=True, sharey=True)
    for ax, (aircraft, statuses) in zip(axes[0], panels.items()):
        for status, marker in STATUS_MARKERS:
            if statuses.get(status):
                ax.plot(*zip(*statuses[status]), marker, linestyle="none", label=status)
        ax.set_xlabel(axis_label(a, unit.get(a, UNKNOWN_UNIT)))
        ax.set_ylabel(axis_label(b, unit.get(b, UNKNOWN_UNIT)))
        ax.legend(fontsize=8)
        if aircraft is not None:
            ax.set_title(aircraft, fontsize=9)
    fig.suptitle(f"{title}: envelope")
    fig.tight_layout()
    return fig


def envelope_points(rows: Sequence[Mapping], axes_names: Sequence[str]) -> dict:
    """What the envelope map draws: aircraft (None where the campaign has one) -> status ->
    [(first, second)] grid values, the data of :func:`write_plots`' ``envelope.png``."""
    a, b = (f"param.{g}" for g in axes_names)
    out: dict = {}
    for r in rows:
        if a in r and b in r:
            out.setdefault(r.get("param.aircraft"), {}).setdefault(r["status"], []).append((r[a], r[b]))
    return out


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
