"""Invariants that tell groups apart.

They are abelian invariants, Alexander polynomials, and counts of homomorphisms to small
permutation groups; and, for single words, certificates of inequality (quotients that
separate two words, :mod:`fpgroups.invariants.separation`).

All three are invariants of the group, not of the presentation: every Tietze move leaves
them unchanged (the tests check this on random chains of moves).

Examples
--------
>>> import fpgroups as fg
>>> fg.abelian_invariants(fg.examples.get("klein_bottle").presentation)
(2, 0)
>>> fg.alexander_polynomial(fg.examples.get("trefoil").presentation)
t**2 - t + 1
>>> fg.count_homomorphisms(fg.examples.get("trefoil").presentation, "S3").epis
6
"""

from .abelian import abelian_invariants, abelianization_map, relation_matrix, smith_normal_form
from .alexander import alexander_polynomial
from .quotients import (
    MAX_NAMED_DEGREE,
    HomomorphismCount,
    count_homomorphisms,
    homomorphism_search,
    permutation_group,
)
from .separation import QuotientFamily, SeparatingQuotient, Separator, quotient_family, separate

__all__ = ["abelian_invariants", "smith_normal_form", "relation_matrix", "alexander_polynomial",
           "count_homomorphisms", "HomomorphismCount", "permutation_group", "MAX_NAMED_DEGREE",
           "homomorphism_search", "abelianization_map", "SeparatingQuotient", "QuotientFamily",
           "Separator", "separate", "quotient_family"]
