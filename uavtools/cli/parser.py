"""The parser of ``uavtools``, built from the command table of the group modules, and the error
message that names a command's option for the API field an error names."""

from __future__ import annotations

from typing import Mapping, Optional, Sequence

from .. import __version__
from ..errors import UavtoolsError
from . import aircraft, campaign, external, importing, in_the_loop, linearize, navigation, simulate, trim
from .options import STANDARD_INPUTS, Parser
from .table import Command

__all__ = ["command_table", "build_parser", "error_message", "ORDER", "GROUPS"]

DESCRIPTION = "The ``uavtools`` command line: sub-commands over the describe -> generate -> run pipeline."
#: the command group modules, each with a ``commands()`` function
GROUPS = (aircraft, importing, trim, linearize, simulate, in_the_loop, external, campaign, navigation)
#: the commands in the order ``uavtools --help`` lists them (a command not named here comes last)
ORDER = ("build", "import", "check", "inputs", "trim", "linearize", "doublet", "sweep", "simulate", "sil",
         "checkcases", "xdot", "script", "fgfs", "campaign", "pil", "flightcode", "icd", "navaids", "approach")


def command_table() -> dict[str, Command]:
    """Every command by name, in the order of ``--help``."""
    table = {c.name: c for group in GROUPS for c in group.commands()}
    rank = {name: i for i, name in enumerate(ORDER)}
    return dict(sorted(table.items(), key=lambda item: rank.get(item[0], len(ORDER))))


def build_parser(table: Mapping[str, Command],
                 input_names: Sequence[str] = STANDARD_INPUTS) -> Parser:
    """The parser of the commands in ``table``; each sets ``args.run`` to its handler.

    Parameters
    ----------
    table : mapping of str to Command
    input_names : sequence of str
        The aircraft inputs that become trim target options (:func:`~uavtools.cli.options.root_input_names`).
    """
    parser = Parser(prog="uavtools", description=DESCRIPTION)
    parser.add_argument("--version", action="version", version=f"uavtools {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for command in table.values():
        p = commands.add_parser(command.name, help=command.help, description=command.description)
        command.add_arguments(p, input_names)
        p.set_defaults(run=command.run)
    return parser


def error_message(command: Optional[Command], exc: UavtoolsError) -> str:
    """The message of ``exc`` with the command's option for the API field it names.

    The field is the error's ``field`` (:class:`~uavtools.errors.InputError`); an error that
    names none keeps its message.
    """
    message = str(exc)
    field = getattr(exc, "field", None)
    from .options import PLANT_FIELD_OPTIONS, target_field_options
    options = ({**PLANT_FIELD_OPTIONS, **target_field_options(), **command.field_options}
               if command is not None else {})
    option = options.get(field) if field is not None else None
    prefix = f"{field}: "
    return f"{option}: {message[len(prefix):]}" if option and message.startswith(prefix) else message
