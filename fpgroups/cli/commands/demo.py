"""``fpgroups demo``: a tour of the core on the paper's N=3 robots presentation."""

from __future__ import annotations

from ...examples import ROBOTS3
from ...presentation import Presentation
from .. import emit

NAME = "demo"
HELP = "parse the paper's N=3 presentation and show words, relators and the GAP export"
EPILOG = 'example: fpgroups demo --presentation "<x, y | x y x = y x y>" --word "x y^-1"'


def add_arguments(parser) -> None:
    """Add the ``demo`` arguments (``--presentation``, ``--word``) to ``parser``."""
    parser.add_argument("--presentation", default=ROBOTS3,
                        help="presentation text (default: the paper's N=3 robots presentation)")
    parser.add_argument("--word", default="a c^-1 d", help="a word to multiply and invert")


def run(args) -> int:
    """Print the tour of the presentation and the word; return the exit status 0."""
    P = Presentation.parse(args.presentation)
    w = P.word(args.word)
    sym = P.symmetrized_relators()
    product = w * P.word(P.relators[0] if P.relators else ()) * w
    lines = [
        f"presentation     {P}",
        f"generators       {', '.join(P.generators)}",
        f"symmetrized      {len(sym)} relators:",
        *(f"                 {P.format(r)}" for r in sym),
        f"word w           {P.format(w)}   letters {list(w)}",
        f"w^-1             {P.format(w.inverse())}",
        f"w r1 w           {P.format(product)}",
        f"w w^-1           {P.format(w * w.inverse())}",
        "GAP:",
        P.to_gap(),
    ]
    data = {"presentation": str(P), "generators": list(P.generators),
            "symmetrized_relators": [P.format(r) for r in sym], "word": P.format(w),
            "inverse": P.format(w.inverse()), "product": P.format(product), "gap": P.to_gap()}
    emit(args, data, "\n".join(lines))
    return 0
