"""``fpgroups isomorphic``: two presentations, isomorphic or not, with proof."""

from __future__ import annotations

from ...cosets import FiniteSolver
from ...errors import InvalidArgumentError
from ...homomorphism import Isomorphism
from ...isomorphism_search import isomorphism
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "isomorphic"
HELP = "isomorphic or not, with proof: a verified isomorphism or an invariant that differs"
EPILOG = 'example: fpgroups isomorphic "<x, y | x y x = y x y>" "<u, v | u^2 = v^3>"'


def add_arguments(parser) -> None:
    """Add the ``isomorphic`` arguments (two presentations, ``--max-seconds``) to ``parser``."""
    parser.add_argument("P", help=PRESENTATION_HELP)
    parser.add_argument("Q", help="the second presentation, in any of the same forms")
    parser.add_argument("--max-seconds", type=float, default=10.0,
                        help="wall-clock budget in seconds (default 10)")


def run(args) -> int:
    """Print the isomorphism, the certificate, or 'unknown'; return the exit status 0."""
    seconds = args.max_seconds
    if not seconds >= 0 or seconds == float("inf"):   # nan and inf are floats argparse accepts
        raise InvalidArgumentError(f"--max-seconds must be a non-negative number of seconds, "
                                   f"got {seconds!r}")
    P, Q = load_presentation(args.P), load_presentation(args.Q)
    result = isomorphism(P, Q, max_seconds=seconds)
    head = {"P": str(P), "Q": str(Q)}
    if isinstance(result, Isomorphism):
        record = result.verify(strict=False)
        if not record.proven:       # found in the regular representations of finite groups
            record = result.verify(solver=FiniteSolver.build)
        data = {**head, "isomorphic": True,
                "forward": dict(zip(P.generators, map(Q.format, result.forward.images),
                                    strict=True)),
                "backward": dict(zip(Q.generators, map(P.format, result.backward.images),
                                     strict=True)),
                "verified": str(record)}
        emit(args, data, f"isomorphic\n{result.format()}\nverified  {record}")
    elif result is not None:
        record = result.verify()
        data = {**head, **result.to_dict(), "verified": str(record)}
        del data["source"], data["target"]
        emit(args, data, f"not isomorphic ({result})\nverified  {record}")
    else:
        emit(args, {**head, "isomorphic": None, "max_seconds": seconds},
             f"unknown within {seconds:g} s")
    return 0
