"""JSBSim's log messages, kept apart per session.

JSBSim has one logger per thread (``jsbsim.set_logger``), shared by every FGFDMExec of that thread.
uavtools installs one :class:`_Router` per thread, once, and every session has its own
:class:`MessageLog`; the router hands each record to the log of the session whose uavtools call is
running (:func:`collecting`, which the plant and the runner wrap around their JSBSim calls), so two
plants in one process, or many in a pool, keep their messages apart. A record emitted outside any
such call (e.g. ``session.fdm.run()`` called directly) goes to the log that collected last in that
thread.
"""

from __future__ import annotations

import threading
from contextlib import contextmanager
from typing import Optional

import jsbsim

__all__ = ["MessageLog", "collecting", "activate", "LEVEL_NAMES"]

LEVEL_NAMES = {0: "BULK", 1: "DEBUG", 2: "INFO", 3: "WARN", 4: "ERROR", 5: "FATAL", 6: "STDOUT"}
_PROBLEM_WORDS = ("ignored", "failed", "unknown", "not found", "error", "warning")


class MessageLog:
    """JSBSim's log records of one session as (level name, text) pairs."""

    def __init__(self):
        self.records: list[tuple[str, str]] = []

    def add(self, level: int, text: str) -> None:
        text = text.strip()
        if text:
            self.records.append((LEVEL_NAMES.get(level, str(level)), text))

    def problems(self) -> list[str]:
        """Warnings and errors, plus any message that says something was ignored or failed."""
        return [f"{level}: {text}" for level, text in self.records
                if level in ("WARN", "ERROR", "FATAL") or any(b in text.lower() for b in _PROBLEM_WORDS)]

    def __getstate__(self):
        return {"records": list(self.records)}


class _Router(jsbsim.FGLogger):
    """The thread's JSBSim logger: assembles each record and hands it to the active log."""

    def __init__(self):
        super().__init__()
        self.active: Optional[MessageLog] = None
        self._level = 0
        self._parts: list[str] = []

    def set_level(self, level) -> None:
        self._level = int(level)
        self._parts = []

    def file_location(self, filename: str, line: int) -> None:
        self._parts.append(f"{filename}:{line}: ")

    def message(self, message: str) -> None:
        self._parts.append(message)

    def format(self, format) -> None:
        pass

    def flush(self) -> None:
        if self.active is not None:
            self.active.add(self._level, "".join(self._parts))
        self._parts = []


_THREAD = threading.local()


def _router() -> _Router:
    router = getattr(_THREAD, "router", None)
    if router is None:
        router = _THREAD.router = _Router()
        jsbsim.set_logger(router)
    return router


def activate(log: MessageLog) -> None:
    """Send this thread's JSBSim messages to ``log`` from now on (until another log is activated)."""
    router = getattr(_THREAD, "router", None) or _router()
    router.active = log


@contextmanager
def collecting(log: MessageLog):
    """:func:`activate` ``log`` for a block (it stays active after it, until another log is)."""
    activate(log)
    yield log
