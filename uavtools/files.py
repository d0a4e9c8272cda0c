"""Atomic file writes: nothing is left half-written if a run is interrupted.

The content goes to a temporary file in the target's folder, is flushed to the disk (``fsync``), and
the temporary file is renamed over the target (atomic on POSIX); the folder is then synced so that
the rename itself survives a crash. A file that is replaced keeps its permission bits; a new file
gets 0644. A symbolic link is written through (its target is replaced, the link stays); anything
else that is not a regular file (a folder, a device such as ``/dev/full``, a FIFO) is refused.

Temporary files are named ``.<target>.<pid>.<random>.uavtools.tmp``. A process killed between the
write and the rename (SIGKILL, power loss) leaves one behind; the next write into that folder
removes every such file whose process no longer runs (:func:`remove_stale_temporaries`), so they
do not pile up.
"""

from __future__ import annotations

import os
import re
import secrets
import stat
from pathlib import Path
from typing import Union

from .errors import UavtoolsError

__all__ = ["write_atomic", "write_text_atomic", "temporary_name", "remove_stale_temporaries",
           "OutputFileError", "TEMPORARY_SUFFIX", "read_capped_text"]

_NEW_FILE_MODE = 0o644
#: every temporary file uavtools creates ends so
TEMPORARY_SUFFIX = ".uavtools.tmp"
_TEMPORARY = re.compile(r"^\.?(?P<stem>.*)\.(?P<pid>\d+)\.[0-9a-f]{12}" + re.escape(TEMPORARY_SUFFIX)
                        + r"(?:\.[A-Za-z0-9]+)?$")


class OutputFileError(UavtoolsError, OSError):
    """An output path uavtools will not write (not a regular file); exit status 1."""


def temporary_name(target_name: str, hidden: bool = True, extension: str = "") -> str:
    """The name of a temporary file for ``target_name``: it carries this process's id, so that a
    later run can tell a file left by a killed process from one still being written
    (``extension``, e.g. ``".xml"``, goes last for programs that insist on one)."""
    return (f"{'.' if hidden else ''}{target_name}.{os.getpid()}.{secrets.token_hex(6)}"
            f"{TEMPORARY_SUFFIX}{extension}")


def _process_runs(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:       # another user's live process
        return True
    except OSError:
        return True
    return True


def remove_stale_temporaries(folder: Union[str, Path]) -> list[Path]:
    """Remove the uavtools temporary files in ``folder`` whose writing process is gone.

    Parameters
    ----------
    folder : str or pathlib.Path

    Returns
    -------
    list of pathlib.Path
        The files removed.
    """
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        match = _TEMPORARY.match(entry.name) if TEMPORARY_SUFFIX in entry.name else None
        if match is None or _process_runs(int(match.group("pid"))):
            continue
        try:
            if entry.is_file(follow_symlinks=False):
                os.unlink(entry.path)
                removed.append(Path(entry.path))
        except OSError:
            pass
    return removed


def _writable_target(path: Path) -> Path:
    """The regular file to replace for ``path`` (a link's target), or an error for anything else."""
    if path.is_symlink():
        path = Path(os.path.realpath(path))
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return path
    if not stat.S_ISREG(st.st_mode):
        kind = "a folder" if stat.S_ISDIR(st.st_mode) else "not a regular file (a device, FIFO or socket)"
        raise OutputFileError(f"{path}: is {kind}; uavtools writes regular files only, give a file path")
    return path


def write_atomic(path: Union[str, Path], content: bytes) -> None:
    """Write ``content`` to ``path`` through a synced temporary file in the same folder and a rename.

    Parameters
    ----------
    path : str or pathlib.Path
        The file to write (its folder is created).
    content : bytes
        The whole new content.

    Raises
    ------
    OutputFileError
        If ``path`` exists and is not a regular file (or a link to one).
    """
    from .validate import file_path
    path = _writable_target(file_path("path", path))
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(path.parent)
    try:
        mode = stat.S_IMODE(path.stat().st_mode)
    except FileNotFoundError:
        mode = _NEW_FILE_MODE
    tmp = path.parent / temporary_name(path.name)
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(content)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        if os.path.lexists(tmp):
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


def read_capped_text(path: Union[str, Path], cap: int, what: str, fail, encoding: str = "utf-8") -> str:
    """The text of the regular file ``path`` of at most ``cap`` bytes; ``fail(problem)`` otherwise
    (a FIFO, a device or a folder is refused before it is opened, so a read cannot hang).

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    cap : int
        Largest size read, bytes.
    what : str
        What the file is, for the messages (``"description file"``).
    fail : callable
        ``fail(problem)`` raises the caller's error with the one-line problem.
    encoding : str
        ``utf-8`` (default), ``utf-8-sig`` (a byte-order mark is dropped) or ``ascii``.

    Returns
    -------
    str
    """
    try:
        st = os.stat(path)
        if not stat.S_ISREG(st.st_mode):
            fail(f"{path}: the {what} is not a regular file (a folder, device or FIFO)")
        if st.st_size > cap:
            fail(f"{path}: the {what} has {st.st_size} bytes; at most {cap} are read")
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as f:
            if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
                fail(f"{path}: the {what} is not a regular file")
            content = f.read(cap + 1)
    except OSError as exc:
        fail(f"cannot read the {what} {path}: {exc.strerror or exc}")
    if len(content) > cap:
        fail(f"{path}: the {what} has more than {cap} bytes")
    try:
        return content.decode(encoding)
    except UnicodeDecodeError as exc:
        fail(f"{path}: the {what} is not {encoding.removesuffix('-sig').upper()} text "
             f"({exc.reason} at byte {exc.start})")
