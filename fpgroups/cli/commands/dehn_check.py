"""``fpgroups dehn-check``: is Dehn's algorithm complete? Certificate or counterexample."""

from __future__ import annotations

from ..._progress import budget_bar
from ...dehn.check import check_dehn
from .. import PRESENTATION_HELP, emit, load_presentation

NAME = "dehn-check"
HELP = ("check whether Dehn's algorithm is complete for a presentation: prints the theorem, "
        "a proven counterexample, or how far the search went")
EPILOG = ('example: fpgroups dehn-check "<a, b | [a, b]>"\n'
          '         fpgroups dehn-check robots3 --max-length 10 --json\n'
          '         fpgroups dehn-check "<x, y | x y x = y x y>" --hypothesis "Weinbaum"\n'
          '         (refuted: a proven counterexample; knot groups contain Z^2)')


def add_arguments(parser) -> None:
    """Add the ``dehn-check`` arguments (presentation, bounds, ``--hypothesis``) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--max-length", type=int, default=12,
                        help="longest trivial word built by the diagram search (default 12)")
    parser.add_argument("--max-seconds", type=float, default=5.0,
                        help="time budget of the counterexample search (default 5)")
    parser.add_argument("--hypothesis", default=None,
                        help="a named hypothesis to record (it is assumed, never proven: the "
                             "verdict stays complete=None unless a counterexample is found)")


def run(args) -> int:
    """Check Dehn completeness of the presentation, print the result; return the exit status 0."""
    P = load_presentation(args.presentation)
    with budget_bar(args.max_seconds, "dehn counterexample search"):  # terminals only
        result = check_dehn(P, max_length=args.max_length, max_seconds=args.max_seconds,
                            hypothesis=args.hypothesis)
    emit(args, result.to_dict(), result.summary())
    return 0
