"""Coset enumeration (Todd–Coxeter), verified coset tables, orders and finite-group solvers.

- :func:`enumerate_cosets` / :class:`CosetEnumeration`: HLT with lookahead and Felsch
  (Sims, *Computation with Finitely Presented Groups*, ch. 5), a resumable runner;
- :class:`CosetTable`: a complete table re-checked by separate code, the permutation
  action, coset representatives, and the certificate of the index.
"""

from .enumeration import MAX_COSETS, STRATEGIES, CosetEnumeration, enumerate_cosets
from .table import CosetCertificate, CosetTable, verify_table

__all__ = ["CosetEnumeration", "enumerate_cosets", "CosetTable", "CosetCertificate",
           "verify_table", "MAX_COSETS", "STRATEGIES"]
