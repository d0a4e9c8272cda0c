"""Compile the C flight code into shared libraries, once, with the system C compiler.

The sources live in ``uavtools/control/flightcode/``. A library is built on first use into the user's
cache (``$UAVTOOLS_CACHE``, else ``$XDG_CACHE_HOME/uavtools``, else ``~/.cache/uavtools``), in a
folder named by a hash of the sources, the flags and the compiler, so an upgrade or another compiler
rebuilds it and nothing stale is loaded; the SHA-256 of each library is stored beside it, and a
cached file that does not match (truncated, replaced) is built again. The build writes into a temporary folder and renames the
result into place (two processes building at once both succeed). Flags: C99, ``-O2``, and
``-ffp-contract=off`` so that no multiply-add is fused: the C laws then compute exactly what their
Python twins compute.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from importlib import resources
from pathlib import Path
from typing import Optional

from ..errors import UavtoolsError
from ..files import write_text_atomic
from .gains import default_gains, flatten_gains

__all__ = ["FlightCodeBuildError", "flightcode_library", "board_program", "find_compiler", "SOURCES_DIR", "HEADER", "LAWS_C"]

SOURCES_DIR = Path(str(resources.files("uavtools.control").joinpath("flightcode")))
#: the ABI header a controller library implements
HEADER = SOURCES_DIR / "uavtools_controller.h"
#: law -> its C sources
LAWS_C = {"baseline": ("baseline.c", "uavtools_attitude.c", "uavtools_blocks.c"),
          "heading": ("heading.c", "uavtools_attitude.c", "uavtools_blocks.c"),
          "lqr": ("lqr.c", "uavtools_attitude.c", "uavtools_blocks.c")}
_C_FLAGS = ("-std=c99", "-D_DEFAULT_SOURCE", "-O2", "-ffp-contract=off")
_FLAGS = _C_FLAGS + ("-fPIC", "-shared")


class FlightCodeBuildError(UavtoolsError):
    """The C flight code cannot be built (no compiler, or the compiler failed)."""


def find_compiler() -> Optional[str]:
    """``$CC``, else the first of ``cc gcc clang`` on the PATH, or None."""
    for name in ([os.environ["CC"]] if os.environ.get("CC") else []) + ["cc", "gcc", "clang"]:
        path = shutil.which(name)
        if path:
            return path
    return None


def _cache_dir() -> Path:
    if os.environ.get("UAVTOOLS_CACHE"):
        return Path(os.environ["UAVTOOLS_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "uavtools"


def flightcode_library(law: str) -> Path:
    """The shared library of the C law ``law`` (built on first use).

    Parameters
    ----------
    law : str
        One of :data:`LAWS_C`.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    FlightCodeBuildError
        Without a C compiler, or if it fails (its message is quoted).
    """
    if law not in LAWS_C:
        raise FlightCodeBuildError(f"flight code: no C law {law!r}; C laws: {', '.join(LAWS_C)}")
    compiler = find_compiler()
    if compiler is None:
        raise FlightCodeBuildError(
            f"flight code: no C compiler found ($CC, cc, gcc or clang) to build the C {law} law; "
            "install one (Debian/Ubuntu: apt-get install gcc) or use the Python law "
            f"--controller {law}")
    sources = [SOURCES_DIR / name for name in LAWS_C[law]]
    digest = hashlib.sha256()
    for item in [compiler, *_FLAGS] + [p.read_bytes() for p in sorted(SOURCES_DIR.glob("*.[ch]"))]:
        digest.update(item if isinstance(item, bytes) else item.encode())
    folder = _cache_dir() / "flightcode" / digest.hexdigest()[:16]
    library = folder / f"libuavtools_{law}.so"
    stamp = folder / f"libuavtools_{law}.sha256"
    if library.is_file() and _intact(library, stamp):
        return library
    folder.mkdir(parents=True, exist_ok=True)
    _compile(compiler, _FLAGS, sources, library, f"the C {law} law")
    write_text_atomic(stamp, hashlib.sha256(library.read_bytes()).hexdigest() + "\n")
    return library


def _intact(library: Path, stamp: Path) -> bool:
    """Whether the cached ``library`` is the one the build wrote: its SHA-256 is the stamp written
    beside it (a truncated or replaced file, or one without a stamp, is built again)."""
    try:
        return stamp.read_text(encoding="ascii").strip() == hashlib.sha256(library.read_bytes()).hexdigest()
    except (OSError, UnicodeDecodeError):
        return False


def _compile(compiler: str, flags, sources, target: Path, what: str) -> None:
    """Compile ``sources`` into ``target`` in a temporary folder beside it, then rename it into
    place (two processes building at once both succeed); FlightCodeBuildError quoting the
    compiler's first line on failure."""
    with tempfile.TemporaryDirectory(dir=target.parent) as tmp:
        built = Path(tmp) / target.name
        command = [compiler, *flags, f"-I{SOURCES_DIR}", "-o", str(built), *map(str, sources), "-lm"]
        try:
            run = subprocess.run(command, capture_output=True, text=True, timeout=120)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise FlightCodeBuildError(f"flight code: {compiler} could not run: {exc}") from None
        if run.returncode != 0:
            first = (run.stderr.strip().splitlines() or ["no message"])[0]
            raise FlightCodeBuildError(f"flight code: building {what} failed: {first}")
        os.replace(built, target)


def board_program(law: str, out_dir, aircraft: str = "UltraStick25e") -> tuple[Path, Path]:
    """The C law ``law`` as a standalone flight program (``pil_board.c``: the UMN-style PIL packet
    over UDP) and its parameters file, written into ``out_dir``.

    Parameters
    ----------
    law : str
        One of :data:`LAWS_C`.
    out_dir : str or pathlib.Path
        Where the program ``uavtools_board_<law>`` and ``<aircraft>_<law>.parameters`` go.
    aircraft : str
        The aircraft whose gains the parameters file holds.

    Returns
    -------
    (pathlib.Path, pathlib.Path)
        The program and the parameters file. Run: ``PROGRAM HOST PORT PARAMETERS``.

    Raises
    ------
    FlightCodeBuildError
        Without a C compiler, or if it fails.
    """
    if law not in LAWS_C:
        raise FlightCodeBuildError(f"flight code: no C law {law!r}; C laws: {', '.join(LAWS_C)}")
    compiler = find_compiler()
    if compiler is None:
        raise FlightCodeBuildError("flight code: no C compiler found ($CC, cc, gcc or clang) to build the "
                                   "board program; install one (Debian/Ubuntu: apt-get install gcc)")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    program = out / f"uavtools_board_{law}"
    sources = [SOURCES_DIR / "pil_board.c"] + [SOURCES_DIR / name for name in LAWS_C[law]]
    _compile(compiler, _C_FLAGS, sources, program, "the board program")
    gains = default_gains(law, aircraft)
    parameters = out / f"{aircraft}_{law}.parameters"
    write_text_atomic(parameters, "".join(f"{name} {value!r}\n" for name, value in flatten_gains(gains).items()))
    return program, parameters
