"""``fpgroups equal``: decide ``u == v`` and say what proves the answer."""

from __future__ import annotations

import warnings

from ...front_door import word_problem
from ...invariants.separation import SeparatingQuotient
from ...solvers import IncompleteSolverWarning
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "equal"
HELP = ("decide whether two words are equal: True (a proof), False (a complete solver or a "
        "separating quotient), None (neither found)")
EPILOG = 'example: fpgroups equal figure_eight "a b" "b a" --json'


def add_arguments(parser) -> None:
    """Add the ``equal`` arguments (presentation, two words, budget) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("u", help="a word in the generators, e.g. 'a b^-1'")
    parser.add_argument("v", nargs="?", default="",
                        help="a second word (default: the empty word, i.e. is u trivial?)")
    parser.add_argument("--budget", type=float, default=2.0,
                        help="seconds for finding a word-problem solver (default 2)")


def run(args) -> int:
    """Print True/False/None with the kind of certificate; return the exit status 0."""
    P = load_presentation(args.presentation)
    u, v = P.word(args.u), P.word(args.v)    # bad letters: a typed error, exit 2
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IncompleteSolverWarning)
        solver = word_problem(P, budget=args.budget)
    decision = solver.decide(u, v)
    cert = decision.certificate
    if isinstance(cert, SeparatingQuotient):
        cert.verify()      # never print a certificate that does not check
        certificate = cert.to_dict()
    elif decision.value is None:
        certificate = None
    elif decision.value and not isinstance(cert, str):
        cert.check()       # the explicit proof: a product of conjugates of relators
        certificate = {"kind": "proof of equality", "method": decision.by,
                       "factors": [{"conjugator": P.format(f.conjugator),
                                    "relator": f.relator, "exponent": f.exponent}
                                   for f in cert.proof.factors]}
    elif decision.value:
        certificate = {"kind": "proof of equality", "description": cert}
    else:
        certificate = {"kind": "complete solver", "method": decision.by}
    data = {"presentation": str(P), "u": P.format(u), "v": P.format(v),
            "value": decision.value, "decided_by": decision.by or None,
            "solver": {"method": solver.method, "complete": solver.complete,
                       "canonical": solver.canonical},
            "certificate": certificate}
    emit(args, data, decision.describe())
    return 0
