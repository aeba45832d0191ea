"""``fpgroups identify``: recognize a standard group, with a verified isomorphism."""

from __future__ import annotations

from ...recognition import recognize
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "identify"
HELP = "recognize the group (Z^m x F_n, free products of cyclics, surfaces, torus knots...)"
EPILOG = ('example: fpgroups identify '
          '"<a, b, c, d | a c d a^-1 b^-1 d^-1, a c a^-1 b^-1, c d b^-1 d^-1>"')


def add_arguments(parser) -> None:
    """Add the ``identify`` arguments (the presentation, ``--depth``) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--depth", type=int, default=3, help="Nielsen search depth (default 3)")


def run(args) -> int:
    """Recognize the group and print the verified isomorphism; return the exit status 0."""
    P = load_presentation(args.presentation)
    r = recognize(P, depth=args.depth)
    if not r.recognized:
        emit(args, {"input": str(P), "recognized": False, "reason": r.reason,
                    "abelian_invariants": list(r.abelian_invariants)},
             f"input       {P}\nnot recognized\n{r.reason}")
        return 0
    lines = [f"input       {P}", f"group       {r.name}", f"standard    {r.standard}",
             r.iso.format(), f"verified    {r.verification}"]
    data = {"input": str(P), "recognized": True, "name": r.name, "standard": str(r.standard),
            "forward": dict(zip(P.generators, map(r.standard.format, r.iso.forward.images),
                                 strict=True)),
            "backward": dict(zip(r.standard.generators, map(P.format, r.iso.backward.images),
                                  strict=True)),
            "verified": str(r.verification), "reason": r.reason}
    emit(args, data, "\n".join(lines))
    return 0
