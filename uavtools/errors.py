"""The error root: every error uavtools raises on purpose is a :class:`UavtoolsError`.

Each class carries the exit status the command line gives it (``exit_code``): 2 for bad input (a
description field, a trim target, a setting), 3 for a target with no trim within the limits, 1 for
anything else uavtools detects (an aircraft JSBSim cannot load, a state it cannot impose). An
exception that is not a ``UavtoolsError`` (or an ``OSError``) is a bug and shows its traceback.

The classes also derive from the built-in exception they used to be (``ValueError`` for bad input,
``RuntimeError`` for failures), so ``except ValueError`` keeps working.
"""

from __future__ import annotations

__all__ = ["UavtoolsError", "InputError", "EXIT_BAD_INPUT", "EXIT_NO_TRIM", "EXIT_FAILURE",
           "EXIT_INTERRUPTED"]

EXIT_FAILURE = 1
EXIT_BAD_INPUT = 2
EXIT_NO_TRIM = 3
EXIT_INTERRUPTED = 130


class UavtoolsError(Exception):
    """Root of the errors uavtools raises on purpose; the message is one line for the user."""

    exit_code = EXIT_FAILURE


class InputError(UavtoolsError, ValueError):
    """Bad input: the message names the field (or option) and what is allowed."""

    exit_code = EXIT_BAD_INPUT
