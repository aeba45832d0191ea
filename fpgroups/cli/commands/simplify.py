"""``fpgroups simplify``: Tietze simplification with the isomorphism both ways."""

from __future__ import annotations

from ...tietze import simplify
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "simplify"
HELP = "simplify a presentation by Tietze moves and print the verified isomorphism"
EPILOG = ('example: fpgroups simplify '
          '"<a, b, c, d | a c d a^-1 b^-1 d^-1, a c a^-1 b^-1, c d b^-1 d^-1>"')


def add_arguments(parser) -> None:
    """Add the ``simplify`` arguments (the presentation, ``--moves``) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--moves", action="store_true", help="list the Tietze moves")


def run(args) -> int:
    """Simplify the presentation, print the verified isomorphism; return the exit status 0."""
    P = load_presentation(args.presentation)
    Q, iso = simplify(P)
    record = iso.verify()
    moves = [s.description for s in iso.steps[1:]]  # the first step is the identity
    lines = [f"input       {P}   ({P.n_generators} generators, length {P.total_length()})",
             f"simplified  {Q}   ({Q.n_generators} generators, length {Q.total_length()})",
             iso.format(), f"verified    {record}"]
    if args.moves:
        lines += ["moves:", *(f"  {m}" for m in moves)]
    data = {"input": str(P), "simplified": str(Q),
            "forward": dict(zip(P.generators, map(Q.format, iso.forward.images), strict=True)),
            "backward": dict(zip(Q.generators, map(P.format, iso.backward.images), strict=True)),
            "verified": str(record), "moves": moves}
    emit(args, data, "\n".join(lines))
    return 0
