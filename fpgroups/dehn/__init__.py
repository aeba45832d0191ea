"""Dehn's algorithm, small cancellation conditions, and the completeness check.

- :mod:`~fpgroups.dehn.algorithm`: :class:`DehnSolver` (Dehn's algorithm on the
  symmetrized relators, with a proof of every shortening);
- :mod:`~fpgroups.dehn.cancellation`: :func:`small_cancellation` (pieces, C'(λ), C(p), T(q)
  and the theorems that make Dehn's algorithm complete);
- :mod:`~fpgroups.dehn.check`: :func:`check_dehn`, a proof of completeness, a proven
  counterexample, or "unknown".

References
----------
.. [1] R. C. Lyndon and P. E. Schupp, *Combinatorial Group Theory*, Springer 1977, ch. V.
"""

from ._diagram_search import DehnSearch
from .algorithm import (
                        TREFOIL_DEHN,
                        DehnReduction,
                        DehnSolver,
                        Replacement,
                        dehn_method,
                        symmetrized_with_provenance,
)
from .cancellation import SmallCancellation, small_cancellation
from .check import DehnCheck, check_dehn
from .proof_search import search_proof

__all__ = ["search_proof", "DehnSolver", "DehnReduction", "Replacement", "dehn_method",
           "TREFOIL_DEHN", "symmetrized_with_provenance", "small_cancellation", "SmallCancellation",
           "check_dehn", "DehnCheck", "DehnSearch"]
