"""The command table: what a sub-command of ``uavtools`` is.

Each command group module (``aircraft``, ``trim``, ``simulate``, ...) has a function
``commands()`` that returns its :class:`Command` entries; :mod:`uavtools.cli.parser` builds the
parser from them and :func:`uavtools.cli.main` runs the one the command line names. Adding a command is one entry in one
group module (and its name in :data:`uavtools.cli.parser.ORDER`, where it appears in ``--help``).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
from typing import Callable, Mapping, Optional, Sequence

__all__ = ["Command"]


@dataclass(frozen=True)
class Command:
    """One sub-command.

    Attributes
    ----------
    name : str
        What the user types (``trim``).
    help : str
        One line in ``uavtools --help``.
    add_arguments : callable
        ``add_arguments(parser, input_names)`` adds the command's arguments; ``input_names`` are
        the inputs of the aircraft in the root the command line names (each can be a trim target
        option).
    run : callable
        ``run(args) -> int``: the exit status.
    description : str, optional
        The paragraph of ``uavtools NAME --help``.
    field_options : mapping of str to str
        API field (:attr:`uavtools.errors.InputError.field`) -> the option of this command that
        sets it, so that an error names the option.
    """

    name: str
    help: str
    add_arguments: Callable[[argparse.ArgumentParser, Sequence[str]], None]
    run: Callable[[argparse.Namespace], int]
    description: Optional[str] = None
    field_options: Mapping[str, str] = field(default_factory=dict)
