"""Permutation groups: Schreier–Sims stabilizer chains and standard finite groups.

Permutations are tuples of ints acting on the right (:mod:`.permutation`); a
:class:`PermutationGroup` answers order, membership, words in its generators, orbits,
centre, derived series, element orders and conjugacy classes (:mod:`.group`, over the
stabilizer chain of :mod:`.chain`); :mod:`.standard` builds the named groups recognition
matches against (cyclic, dihedral, generalized quaternion, S_n, A_n, PSL(2, p), direct
products), each with its standard presentation.

Examples
--------
>>> from fpgroups.permgroups import PermutationGroup, alternating_group
>>> A5 = alternating_group(5)
>>> A5.order, A5.group.derived_subgroup().order()
(60, 60)
"""

from .chain import StabilizerChain
from .group import MAX_ELEMENTS, PermutationGroup
from .permutation import (Permutation, apply_word, check_permutation, compose, cycles,
                          from_cycles, identity, invert, is_identity, order, power)
from .standard import (MAX_SYMMETRIC_DEGREE, PSL2_PRIMES, StandardGroup, abelian_group,
                       alternating_group, cyclic_group, dihedral_group, direct_product, psl2,
                       quaternion_group, symmetric_group, trivial_group)

__all__ = [
    "Permutation", "check_permutation", "identity", "compose", "invert", "power", "order",
    "cycles", "from_cycles", "is_identity", "apply_word",
    "StabilizerChain", "PermutationGroup", "MAX_ELEMENTS",
    "StandardGroup", "cyclic_group", "dihedral_group", "quaternion_group", "symmetric_group",
    "alternating_group", "psl2", "direct_product", "abelian_group", "trivial_group",
    "MAX_SYMMETRIC_DEGREE", "PSL2_PRIMES",
]
