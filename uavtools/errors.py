"""The error root: every error uavtools raises on purpose is a :class:`UavtoolsError`.

Each class carries the exit status the command line gives it (``exit_code``): 2 for bad input (a
description field, a trim target, a setting), 3 for a target with no trim within the limits, 1 for
anything else uavtools detects (an aircraft JSBSim cannot load, a state it cannot impose). A run
that diverged exits with 4 (:data:`EXIT_DIVERGED`; it is a result, not an exception). An exception
that is not a ``UavtoolsError`` (or an ``OSError``) is a bug and shows its traceback.

An :class:`InputError` raised with ``field=`` carries the field it names, so that a caller (the
command line) can name its own option for the field instead of reading the message.

The classes also derive from the built-in exception they used to be (``ValueError`` for bad input,
``RuntimeError`` for failures), so ``except ValueError`` keeps working.
"""

from __future__ import annotations

from typing import Optional

__all__ = ["UavtoolsError", "InputError", "EXIT_BAD_INPUT", "EXIT_NO_TRIM", "EXIT_DIVERGED",
           "EXIT_FAILURE", "EXIT_INTERRUPTED"]

#: a failure uavtools detects (an aircraft JSBSim cannot load, a file that cannot be written)
EXIT_FAILURE = 1
#: bad input: an option, a trim target, a description field, a setting
EXIT_BAD_INPUT = 2
#: a target with no trim within the limits
EXIT_NO_TRIM = 3
#: a simulation (plain, SIL or PIL) that diverged
EXIT_DIVERGED = 4
#: Ctrl-C
EXIT_INTERRUPTED = 130


class UavtoolsError(Exception):
    """Root of the errors uavtools raises on purpose; the message is one line for the user."""

    exit_code = EXIT_FAILURE


class InputError(UavtoolsError, ValueError):
    """Bad input: the message names the field (or option) and what is allowed.

    Parameters
    ----------
    message : str
        What is wrong and what is allowed. With ``field`` the text that follows the field: the
        error reads ``"<field>: <message>"``.
    field : str, optional
        The API field (or option) at fault, e.g. ``"tolerance"`` or ``"env.gust"``.

    Attributes
    ----------
    field : str or None
        The field the raising site named (None where it names none).
    problem : str
        What is wrong, without the field: ``str(err) == f"{err.field}: {err.problem}"`` where
        ``field`` is set (a :class:`~uavtools.describe.sections.DescriptionError` also names its file).
    """

    exit_code = EXIT_BAD_INPUT
    field: Optional[str] = None

    def __init__(self, message: str, *, field: Optional[str] = None):
        super().__init__(message if field is None else f"{field}: {message}")
        if field is not None:       # a subclass may have set its own field before (DescriptionError)
            self.field = field
        if "problem" not in self.__dict__:
            self.problem = message

    def __reduce__(self):
        # pickled (a campaign worker, a SIL child process) with its attributes, whatever the
        # subclass's constructor takes
        return _rebuild, (type(self), self.args, self.__dict__)


def _rebuild(cls: type, args: tuple, attributes: dict) -> InputError:
    """An :class:`InputError` of class ``cls`` from its pickled ``args`` and attributes."""
    error = cls.__new__(cls, *args)
    error.args = args
    error.__dict__.update(attributes)
    return error
