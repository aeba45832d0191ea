"""``fpgroups invariants``: abelian invariants, Alexander polynomial, homomorphism counts."""

from __future__ import annotations

from ...errors import FPGroupsError, InvalidArgumentError
from ...invariants.abelian import abelian_invariants
from ...invariants.alexander import alexander_polynomial
from ...invariants.quotients import count_homomorphisms
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "invariants"
HELP = "abelian invariants, Alexander polynomial (H1 = Z) and counts of maps to S3, S4, A5"
EPILOG = 'example: fpgroups invariants "<x, y | x y x = y x y>" --groups S3,A5'


def add_arguments(parser) -> None:
    """Add the ``invariants`` arguments (presentation, groups, meridians) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--groups", default="S3,S4,A5",
                        help="comma-separated permutation groups to count maps to ('' for none)")
    parser.add_argument("--meridians", default=None,
                        help="component of each generator, e.g. 0,0,1 "
                             "(links: Alexander polynomial)")


def run(args) -> int:
    """Print the abelian invariants, Alexander polynomial, map counts; return the exit status 0."""
    from dataclasses import asdict

    P = load_presentation(args.presentation)
    ab = abelian_invariants(P)
    meridians = _meridians(args.meridians) if args.meridians else None
    try:
        alex = str(alexander_polynomial(P, meridians=meridians))
    except FPGroupsError as e:
        alex = f"n/a ({str(e).split(':')[0]})"
    counts = {g: count_homomorphisms(P, g) for g in args.groups.split(",") if g}
    lines = [f"presentation        {P}",
             f"abelian invariants  {ab}   (torsion as prime powers, then 0 per Z)",
             f"alexander           {alex}"]
    for g, c in counts.items():
        lines.append(f"maps to {g:<4}        {c.homs} (onto {c.epis}); up to conjugacy "
                     f"{c.homs_up_to_conjugacy} (onto {c.epis_up_to_conjugacy})")
    data = {"presentation": str(P), "abelian_invariants": list(ab), "alexander": alex,
            "homomorphisms": {g: asdict(c) for g, c in counts.items()}}
    emit(args, data, "\n".join(lines))
    return 0


def _meridians(text: str) -> list[int]:
    """Read ``--meridians 0,1,0``: a component number >= 0 for each generator."""
    labels = [x.strip() for x in text.split(",")]
    if not all(x.isdigit() and x.isascii() for x in labels):
        raise InvalidArgumentError(f"--meridians must list component numbers >= 0 (one per "
                                   f"generator, e.g. 0,1,0), got {text!r}")
    return [int(x) for x in labels]
