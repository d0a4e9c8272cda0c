"""Atomic file writes: nothing is left half-written if a run is interrupted.

The content goes to a temporary file in the target's folder, is flushed to the disk (``fsync``), and
the temporary file is renamed over the target (atomic on POSIX); the folder is then synced so that
the rename itself survives a crash. A file that is replaced keeps its permission bits; a new file
gets 0644.
"""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path
from typing import Union

__all__ = ["write_atomic", "write_text_atomic"]

_NEW_FILE_MODE = 0o644


def write_atomic(path: Union[str, Path], content: bytes) -> None:
    """Write ``content`` to ``path`` through a synced temporary file in the same folder and a rename.

    Parameters
    ----------
    path : str or pathlib.Path
        The file to write (its folder is created).
    content : bytes
        The whole new content.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        mode = stat.S_IMODE(path.stat().st_mode)
    except FileNotFoundError:
        mode = _NEW_FILE_MODE
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(content)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    _sync_folder(path.parent)


def _sync_folder(folder: Path) -> None:
    """fsync a folder (the rename's entry); not possible on every platform or file system."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def write_text_atomic(path: Union[str, Path], text: str) -> None:
    """:func:`write_atomic` for UTF-8 text.

    Parameters
    ----------
    path : str or pathlib.Path
        The file to write.
    text : str
        Its content.
    """
    write_atomic(path, text.encode("utf-8"))
