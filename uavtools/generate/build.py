"""Write the generated JSBSim tree (``aircraft_xml/``) for the built-in or given descriptions.

A build holds an exclusive lock on the root folder while it writes (``flock``; a second build into
the same folder waits for the first), so two builds never mix their files. Every file is written
atomically; an aircraft folder keeps no file that an earlier build wrote and this one does not (the
interface file lists what each build wrote), and temporary files of killed builds are removed.
"""

from __future__ import annotations

import contextlib
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Iterator, Optional, Union

from ..describe import AircraftDescription, builtin_descriptions
from ..errors import InputError
from ..files import remove_stale_temporaries, write_atomic
from ..layout import INTERFACE_FILE, default_build_root
from .aircraft import aircraft_files

try:
    import fcntl
except ImportError:          # not POSIX: builds are not serialised
    fcntl = None

__all__ = ["build", "generate_tree", "BuildReport", "root_lock"]


@dataclass(frozen=True)
class BuildReport:
    """What :func:`build` wrote: the root and each file with its size."""

    root: Path
    aircraft: tuple[str, ...]
    files: tuple[tuple[str, int], ...]
    changed: tuple[str, ...]
    removed: tuple[str, ...] = ()


def generate_tree(descriptions: Optional[Iterable[AircraftDescription]] = None) -> dict[str, bytes]:
    """Every generated file, keyed by its path relative to the JSBSim root."""
    if descriptions is None:
        descriptions = builtin_descriptions()
    tree = {}
    for d in descriptions:
        tree.update(aircraft_files(d))
    return dict(sorted(tree.items()))


@contextlib.contextmanager
def root_lock(root: Path) -> Iterator[None]:
    """Hold the exclusive build lock of the folder ``root`` (created if missing)."""
    root.mkdir(parents=True, exist_ok=True)
    if fcntl is None:
        yield
        return
    fd = os.open(root, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)         # releases the lock


def _previous_files(folder: Path) -> list[str]:
    """The files an earlier build wrote into an aircraft folder (from its interface file)."""
    try:
        listed = json.loads((folder / INTERFACE_FILE).read_text(encoding="utf-8")).get("files", [])
    except (OSError, ValueError, AttributeError):
        return []
    if not isinstance(listed, list):
        return []
    return [f for f in listed if isinstance(f, str) and not f.startswith("/")
            and ".." not in Path(f).parts]


def build(out: Union[str, Path, None] = None,
          descriptions: Optional[Iterable[AircraftDescription]] = None) -> BuildReport:
    """Generate the JSBSim XML of the aircraft into ``out``.

    Parameters
    ----------
    out : str or pathlib.Path, optional
        The JSBSim root to write (``aircraft/<name>/...``). Default: the project's
        ``aircraft_xml/`` in a source tree, ``./aircraft_xml`` for an installed package
        (:func:`uavtools.layout.default_build_root`).
    descriptions : iterable of AircraftDescription, optional
        Default: every built-in aircraft and variant.

    Returns
    -------
    BuildReport
        The files written (unchanged files are not rewritten) and the files of earlier builds of
        these aircraft that this build no longer writes (removed).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from uavtools import build, load_builtin, open_plant
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     report = build(folder, [load_builtin("UltraStick25e")])
    ...     print(report.aircraft, (pathlib.Path(folder) / "aircraft/UltraStick25e/UltraStick25e.xml").is_file())
    ...     plant = open_plant("UltraStick25e", root=folder)
    ('UltraStick25e',) True
    >>> plant.input_names[:2]
    ('throttle', 'elevator')
    """
    from ..validate import file_path
    root = file_path("out", out) if out is not None else default_build_root()
    if isinstance(descriptions, (str, bytes, AircraftDescription)) or (
            descriptions is not None and not hasattr(descriptions, "__iter__")):
        raise InputError(f"an iterable of AircraftDescription (load_description(...), "
                         f"load_builtin(...)), not {descriptions!r}", field="descriptions")
    descriptions = list(builtin_descriptions() if descriptions is None else descriptions)
    wrong = [d for d in descriptions if not isinstance(d, AircraftDescription)]
    if wrong:
        raise InputError(f"every item must be an AircraftDescription, not {wrong[0]!r}", field="descriptions")
    tree = generate_tree(descriptions)
    changed, removed = [], []
    with root_lock(root):
        for d in descriptions:
            folder = root / "aircraft" / d.name
            for rel in _previous_files(folder):
                key = f"aircraft/{d.name}/{rel}"
                path = folder / rel
                if key not in tree and path.is_file() and not path.is_symlink():
                    path.unlink()
                    removed.append(key)
        for folder in sorted({(root / rel).parent for rel in tree}):
            remove_stale_temporaries(folder)
        for rel, content in tree.items():
            path = root / rel
            if path.is_file() and path.read_bytes() == content:
                continue
            write_atomic(path, content)
            changed.append(rel)
    return BuildReport(root, tuple(d.name for d in descriptions),
                       tuple((rel, len(content)) for rel, content in tree.items()), tuple(changed),
                       tuple(removed))
