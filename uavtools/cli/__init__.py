"""The ``uavtools`` command line: sub-commands over the describe -> generate -> run pipeline.

Every command that produces numbers takes ``--json`` (one JSON object on stdout, SI units, radians).
Errors go to stderr as one line; the exit status is 2 for bad input (a description field, an option,
a trim target), 3 for a target with no trim within the limits, 4 for a run that diverged, 1 for any
other failure uavtools detects (an aircraft JSBSim cannot load, a file that cannot be written), 130
on Ctrl-C. Anything else is a bug and shows its traceback.

The modules: ``parser`` (the parser built from the command table, the error message naming an
option), ``table`` (what a command is), ``options`` (the options and argparse types the commands
share) and one module per command group, each with its ``commands()``: ``aircraft`` (build, check,
checkcases, inputs, icd), ``importing`` (import), ``trim`` (trim, sweep), ``linearize``
(linearize, xdot), ``simulate`` (simulate, doublet), ``in_the_loop`` (sil, pil, flightcode),
``external`` (script, fgfs), ``campaign``.
"""

from __future__ import annotations

import os
import sys
from typing import Optional, Sequence

from ..errors import EXIT_BAD_INPUT, EXIT_FAILURE, EXIT_INTERRUPTED, EXIT_NO_TRIM, UavtoolsError
from .options import NoTrim, root_input_names
from .parser import build_parser, command_table, error_message

__all__ = ["main"]


def _output_reader_gone() -> bool:
    """Whether standard output is a pipe whose reader has closed it (poll reports an error there)."""
    import select
    try:
        poller = select.poll()
        poller.register(sys.stdout.fileno(), select.POLLOUT)
        return any(events & (select.POLLERR | select.POLLHUP) for _, events in poller.poll(0))
    except (AttributeError, OSError, ValueError):     # no fileno (captured), no poll (Windows)
        return False


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the command line; returns the exit status.

    A usage error is one line and exit status 2. What uavtools raises on purpose
    (:class:`~uavtools.errors.UavtoolsError`) is one ``uavtools: error: ...`` line naming the
    command's option for the field at fault, with the error's exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        0 done, 1 a failure uavtools detects, 2 bad input, 3 no trim, 4 a run that diverged, 130
        Ctrl-C (:mod:`uavtools.errors`).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    table = command_table()
    args = None
    try:
        try:
            args = build_parser(table, root_input_names(argv)).parse_args(argv)
        except SystemExit as exc:         # a usage error (one line printed), --help, --version
            return exc.code if isinstance(exc.code, int) else EXIT_BAD_INPUT
        return args.run(args)
    except NoTrim:
        return EXIT_NO_TRIM
    except BrokenPipeError as exc:
        if _output_reader_gone():
            # the reader of the output went away (uavtools ... | head): no message, and none at
            # exit when Python flushes stdout again
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return EXIT_FAILURE
        print(f"uavtools: error: {exc}", file=sys.stderr)      # another pipe than the output
        return EXIT_FAILURE
    except UavtoolsError as exc:
        command = table.get(getattr(args, "command", None) or "")
        print(f"uavtools: error: {error_message(command, exc)}", file=sys.stderr)
        return exc.exit_code
    except OSError as exc:
        print(f"uavtools: error: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    except KeyboardInterrupt:
        print("uavtools: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
