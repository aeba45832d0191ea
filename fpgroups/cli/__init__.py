"""Command line: ``python -m fpgroups <command> ...`` (console script ``fpgroups``).

Each subcommand lives in its own module in :mod:`fpgroups.cli.commands` and defines
``NAME``, ``HELP``, ``EPILOG`` (an example), ``add_arguments(parser)`` and
``run(args) -> int``; modules there are discovered automatically. Bad input ends with
one line on stderr and exit code 2 (:func:`run_command`, shared with ``hplan``). Wherever
a command takes a presentation it accepts the same forms (:func:`load_presentation`):
``'<a, b | a^2, b^3>'``, a catalogue name (``robots3``), GAP code, SnapPy's printed
group, or ``@file`` holding any of these (UTF-8 text, at most :data:`MAX_FILE_BYTES`).
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import pkgutil
import stat
import sys
from collections.abc import Callable
from typing import Any

from .. import examples
from ..errors import FPGroupsError, InvalidArgumentError, UnreadableInputError
from ..interop.snappy import from_snappy
from ..presentation import Presentation
from . import commands

__all__ = ["main", "build_parser", "emit", "load_presentation", "run_command",
           "PRESENTATION_HELP", "MAX_FILE_BYTES"]

#: the most bytes an ``@FILE`` argument reads (16 MiB); a longer file (or a device such as
#: ``/dev/zero`` that never ends) is refused with :class:`~fpgroups.UnreadableInputError`
MAX_FILE_BYTES = 16 * 2 ** 20

#: the help text of every presentation argument
PRESENTATION_HELP = ("'<gens | relators>', a catalogue name (fpgroups.examples), GAP code, "
                     "SnapPy's printed fundamental group, or @FILE with any of these")


def _command_modules():
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if not info.name.startswith("_"):
            yield importlib.import_module(f"{commands.__name__}.{info.name}")


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser with every discovered subcommand."""
    parser = argparse.ArgumentParser(
        prog="fpgroups",
        description="Finitely presented groups: parse, simplify, identify, solve word problems.",
        epilog='examples:\n  fpgroups demo\n  fpgroups invariants "<a, b | a^2, b^3>"\n'
               '  fpgroups identify robots3 --json\n'
               '  fpgroups dehn-sweep robots3 surface2 Z2 --processes 2\n'
               'every COMMAND has --help with an example and --json for scripts',
        formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in _command_modules():
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP,
                           epilog=getattr(module, "EPILOG", None),
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        p.add_argument("--json", action="store_true", help="print JSON for scripts")
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def emit(args, data: dict, text: str) -> None:
    """Print ``data`` as JSON when ``--json`` was given, else ``text``."""
    if getattr(args, "json", False):
        print(json.dumps(data, indent=2, default=str))
    else:
        print(text)


def load_presentation(text: str):
    r"""Read a presentation from any of the command line's forms (see :data:`PRESENTATION_HELP`).

    Examples
    --------
    >>> load_presentation("Z2").generators
    ('a', 'b')
    >>> str(load_presentation("Generators:\n   a,b\nRelators:\n   abAB"))
    '<a, b | a b a^-1 b^-1>'

    Raises
    ------
    ParseError
        Text that is none of these (the parser names the position).
    UnreadableInputError
        An ``@file`` that cannot be read, is not UTF-8 text (binary bytes, NUL) or is
        longer than :data:`MAX_FILE_BYTES` (read no further than that).
    UnknownExampleError
        An unknown catalogue name.
    """
    if not isinstance(text, str):
        raise InvalidArgumentError(f"a presentation argument must be text, got "
                                   f"{type(text).__name__}")
    text = text.strip()
    if text.startswith("@"):
        text = _read_text_file(text[1:]).strip()
    if text.startswith("<"):
        return Presentation.parse(text)
    if "generators:" in text.lower():
        return from_snappy(text)
    if "FreeGroup" in text:
        return Presentation.from_gap(text)
    return examples.get(text).presentation


def _read_text_file(path: str) -> str:
    """Read at most :data:`MAX_FILE_BYTES` of UTF-8 text from ``path`` (typed errors).

    FIFOs and sockets are refused (a read may wait forever for a writer); regular files
    and devices are read up to the limit.
    """
    try:
        # O_NONBLOCK: opening a FIFO for reading blocks until a writer opens it (issue 13,
        # item 14); nothing is read before the file's kind is known
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except ValueError:   # an embedded NUL byte in the path
        raise UnreadableInputError(f"cannot read {path!r}: not a valid file name") from None
    except OSError as e:
        raise UnreadableInputError(f"cannot read {path!r}: {e.strerror or e}") from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISFIFO(mode) or stat.S_ISSOCK(mode):
            kind = "a FIFO" if stat.S_ISFIFO(mode) else "a socket"
            raise UnreadableInputError(f"cannot read {path!r}: not a regular file ({kind}, "
                                       "whose reader can wait forever); copy it to a file")
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        with os.fdopen(fd, "rb") as fh:
            fd = -1
            data = fh.read(MAX_FILE_BYTES + 1)
    except OSError as e:
        raise UnreadableInputError(f"cannot read {path!r}: {e.strerror or e}") from None
    finally:
        if fd >= 0:
            os.close(fd)
    if len(data) > MAX_FILE_BYTES:
        raise UnreadableInputError(f"cannot read {path!r}: longer than the limit of "
                                   f"{MAX_FILE_BYTES} bytes (fpgroups.cli.MAX_FILE_BYTES)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise UnreadableInputError(f"cannot read {path!r}: not UTF-8 text (byte "
                                   f"{data[e.start]:#04x} at offset {e.start})") from None
    if "\x00" in text:
        raise UnreadableInputError(f"cannot read {path!r}: not text (NUL byte at offset "
                                   f"{text.index(chr(0))})")
    return text


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "_run", None) is None:
        parser.print_help()
        return 2
    return run_command(args._run, args, prog="fpgroups")


def run_command(run: Callable[[Any], int | None], args: argparse.Namespace, *,
                prog: str) -> int:
    r"""Run one subcommand as both command lines do (``fpgroups`` and ``hplan``).

    Parameters
    ----------
    run : callable(args) -> int or None
        The subcommand; None counts as exit code 0.
    args : argparse.Namespace
        The parsed arguments; ``args.command`` names the subcommand in messages.
    prog : str
        The program name in messages.

    Returns
    -------
    int
        ``run``'s exit code; 2 after an :class:`~fpgroups.FPGroupsError` (the error's
        first line on stderr, no traceback); 130 on Ctrl-C; 0 when the output pipe is
        closed early (``| head``).

    Examples
    --------
    >>> import contextlib
    >>> def bad(args):
    ...     raise FPGroupsError("no such thing\nsecond line")
    >>> with contextlib.redirect_stderr(sys.stdout):
    ...     run_command(bad, argparse.Namespace(command="show"), prog="demo")
    demo show: error: no such thing
    2
    """
    command = getattr(args, "command", None) or ""
    where = f"{prog} {command}".rstrip()
    try:
        return int(run(args) or 0)
    except FPGroupsError as e:
        lines = str(e).splitlines()
        print(f"{where}: error: {lines[0] if lines else type(e).__name__}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{where}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into head & co.: stop quietly
        sys.stderr.close()
        return 0
