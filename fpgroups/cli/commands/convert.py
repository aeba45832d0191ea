"""``fpgroups convert``: a presentation in another tool's format (GAP, KBMAG, SnapPy...)."""

from __future__ import annotations

from collections.abc import Callable

from ...interop.snappy import to_snappy
from ...presentation import Presentation
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "convert"
HELP = "print a presentation as text, GAP code, KBMAG input, SnapPy's format or JSON"
EPILOG = ('example: fpgroups convert robots3 --to gap\n'
          "         fpgroups convert @m004.txt --to text     (SnapPy's printed group in a file)\n"
          '         fpgroups convert @group.g --to snappy        (a file of GAP code)')

FORMATS = ("text", "gap", "kbmag", "snappy")


def add_arguments(parser) -> None:
    """Add the ``convert`` arguments (the presentation, ``--to``) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--to", choices=FORMATS, default="text",
                        help="output format (default: text '<gens | relators>')")


def run(args) -> int:
    """Print the presentation in the format ``args.to``; return the exit status 0."""
    P = load_presentation(args.presentation)
    writers: dict[str, Callable[[Presentation], str]] = {
        "text": str, "gap": lambda p: p.to_gap(), "kbmag": lambda p: p.to_kbmag(),
        "snappy": to_snappy}
    out = writers[args.to](P)
    emit(args, {"format": args.to, "output": out, "generators": list(P.generators),
                "relators": [P.format(r) for r in P.relators]}, out.rstrip("\n"))
    return 0
