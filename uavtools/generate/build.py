"""Write the generated JSBSim tree (``aircraft_xml/``) for the built-in or given descriptions."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Optional, Union

from ..describe import AircraftDescription, builtin_descriptions
from ..files import write_atomic
from ..layout import default_root
from .aircraft import aircraft_files

__all__ = ["build", "generate_tree", "BuildReport"]


@dataclass(frozen=True)
class BuildReport:
    """What :func:`build` wrote: the root and each file with its size."""

    root: Path
    aircraft: tuple[str, ...]
    files: tuple[tuple[str, int], ...]
    changed: tuple[str, ...]


def generate_tree(descriptions: Optional[Iterable[AircraftDescription]] = None) -> dict[str, bytes]:
    """Every generated file, keyed by its path relative to the JSBSim root."""
    if descriptions is None:
        descriptions = builtin_descriptions()
    tree = {}
    for d in descriptions:
        tree.update(aircraft_files(d))
    return dict(sorted(tree.items()))


def build(out: Union[str, Path, None] = None,
          descriptions: Optional[Iterable[AircraftDescription]] = None) -> BuildReport:
    """Generate the JSBSim XML of the aircraft into ``out``.

    Parameters
    ----------
    out : str or pathlib.Path, optional
        The JSBSim root to write (``aircraft/<name>/...``). Default: the project's
        ``aircraft_xml/``.
    descriptions : iterable of AircraftDescription, optional
        Default: every built-in aircraft and variant.

    Returns
    -------
    BuildReport
        The files written; unchanged files are not rewritten.
    """
    root = Path(out) if out is not None else default_root()
    descriptions = list(builtin_descriptions() if descriptions is None else descriptions)
    tree = generate_tree(descriptions)
    changed = []
    for rel, content in tree.items():
        path = root / rel
        if path.is_file() and path.read_bytes() == content:
            continue
        write_atomic(path, content)
        changed.append(rel)
    return BuildReport(root, tuple(d.name for d in descriptions),
                       tuple((rel, len(content)) for rel, content in tree.items()), tuple(changed))
