"""Coset enumeration (Todd–Coxeter), verified coset tables, orders and finite-group solvers.

- :func:`enumerate_cosets` / :class:`CosetEnumeration`: HLT with lookahead and Felsch
  (Sims, *Computation with Finitely Presented Groups*, ch. 5), a resumable runner;
- :class:`CosetTable`: a complete table re-checked by separate code, the permutation
  action, coset representatives, and the certificate of the index;
- :func:`order`: the order of a group, proven (enumeration and Knuth–Bendix side by side);
- :class:`FiniteSolver`: the canonical, complete word problem of a finite group from its
  regular representation.
"""

from .enumeration import MAX_COSETS, STRATEGIES, CosetEnumeration, enumerate_cosets
from .order import order, permutation_order, power_relator
from .solver import FiniteSolver
from .table import CosetCertificate, CosetTable, verify_table

__all__ = ["CosetEnumeration", "enumerate_cosets", "CosetTable", "CosetCertificate",
           "verify_table", "MAX_COSETS", "STRATEGIES", "order", "permutation_order",
           "power_relator", "FiniteSolver"]
