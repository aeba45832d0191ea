"""``fpgroups order``: the order of a group, proven (coset enumeration beside Knuth-Bendix)."""

from __future__ import annotations

import math

from ...cosets.order import order
from .. import PRESENTATION_HELP, emit, load_presentation
from .cosets import enumeration_bar

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "order"
HELP = "the order of a group, proven by coset enumeration or Knuth-Bendix (inf if infinite)"
EPILOG = ('example: fpgroups order "<a, b | a^2, b^3, (a b)^11, [a, b]^6, (a b a b a b^-1)^6>"\n'
          '         fpgroups order A5 --budget 5 --json')


def add_arguments(parser) -> None:
    """Add the ``order`` arguments (presentation, budget, strategy) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--budget", type=float, default=10.0, help="seconds (default 10)")
    parser.add_argument("--strategy", default="auto", choices=("auto", "hlt", "felsch"),
                        help="coset enumeration strategy (default auto)")
    parser.add_argument("--max-cosets", type=int, default=None,
                        help="most rows of a coset table (default 4,000,000, fewer with "
                             "more than 2 generators: 16 million entries)")


def run(args) -> int:
    """Print the order (exit 2 with one line when undecided within the budget)."""
    P = load_presentation(args.presentation)
    with enumeration_bar("order") as bar:
        n = order(P, max_seconds=args.budget, strategy=args.strategy,
                  max_cosets=args.max_cosets, progress=bar)
    text = "infinite" if n == math.inf else str(n)
    emit(args, {"presentation": str(P), "order": text if n == math.inf else n},
         f"presentation  {P}\norder         {text}")
    return 0
