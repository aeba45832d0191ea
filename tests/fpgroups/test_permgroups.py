"""Permutation groups: Schreier–Sims against sympy, words, structure, standard groups."""

from __future__ import annotations

import pickle

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy.combinatorics import Permutation as SympyPermutation
from sympy.combinatorics import PermutationGroup as SympyGroup

import fpgroups as fg
from fpgroups.errors import GroupTooLargeError, InvalidPermutationError, UnknownGroupError
from fpgroups.permgroups import (PermutationGroup, StandardGroup, abelian_group,
                                 alternating_group, apply_word, check_permutation, compose,
                                 cycles, cyclic_group, dihedral_group, direct_product,
                                 from_cycles, identity, invert, order, power, psl2,
                                 quaternion_group, symmetric_group)

perms7 = st.permutations(list(range(7))).map(tuple)


@settings(max_examples=40, deadline=None)
@given(st.lists(perms7, min_size=1, max_size=3))
def test_order_agrees_with_sympy(gens):
    G = PermutationGroup(gens)
    assert G.order() == SympyGroup([SympyPermutation(list(g)) for g in gens]).order()


@settings(max_examples=30, deadline=None)
@given(st.lists(perms7, min_size=1, max_size=3), perms7)
def test_membership_and_words(gens, g):
    G = PermutationGroup(gens)
    member = SympyGroup([SympyPermutation(list(h)) for h in gens]).contains(
        SympyPermutation(list(g)))
    assert G.contains(g) == member
    if member:
        assert apply_word(gens, G.word(g), 7) == g
    else:
        with pytest.raises(InvalidPermutationError, match="not in the group"):
            G.word(g)


@settings(max_examples=40, deadline=None)
@given(perms7, perms7, perms7)
def test_permutation_laws(p, q, r):
    assert compose(compose(p, q), r) == compose(p, compose(q, r))
    assert compose(p, invert(p)) == identity(7)
    assert power(p, order(p)) == identity(7)
    assert all(power(p, k) != identity(7) for k in range(1, order(p)))
    assert from_cycles(cycles(p), 7) == p
    # right action: the image of i under p then q
    assert all(compose(p, q)[i] == q[p[i]] for i in range(7))


def test_words_in_the_regular_representation_with_a_known_order():
    # the regular representation of S4 (degree 24): base length 1, one orbit
    S4 = symmetric_group(4).group
    elements = list(S4.elements())
    index = {g: k for k, g in enumerate(elements)}
    gens = [tuple(index[compose(x, s)] for x in elements) for s in S4.generators]
    R = PermutationGroup(gens, known_order=24)
    assert R.order() == 24 and R.chain.base == (0,)
    g = R.evaluate([1, 2, 3, -1, 2])
    assert R.evaluate(R.word(g)) == g
    with pytest.raises(InvalidPermutationError, match="known_order=25 is wrong"):
        PermutationGroup(gens, known_order=25).order()


@pytest.mark.parametrize("group, stats, centre, derived, classes", [
    (symmetric_group(3), {1: 1, 2: 3, 3: 2}, 1, [6, 3, 1], 3),
    (symmetric_group(4), {1: 1, 2: 9, 3: 8, 4: 6}, 1, [24, 12, 4, 1], 5),
    (alternating_group(4), {1: 1, 2: 3, 3: 8}, 1, [12, 4, 1], 4),
    (dihedral_group(12), {1: 1, 2: 7, 3: 2, 6: 2}, 2, [12, 3, 1], 6),
    (quaternion_group(8), {1: 1, 2: 1, 4: 6}, 2, [8, 2, 1], 5),
    (alternating_group(5), {1: 1, 2: 15, 3: 20, 5: 24}, 1, [60], 5),
    (psl2(7), {1: 1, 2: 21, 3: 56, 4: 42, 7: 48}, 1, [168], 6),
])
def test_structure_of_standard_groups(group, stats, centre, derived, classes):
    G = group.group
    assert G.element_order_statistics() == stats
    assert sum(stats.values()) == group.order
    assert G.centre().order() == centre
    assert [H.order() for H in G.derived_series()] == derived
    assert G.conjugacy_class_count() == classes


@pytest.mark.parametrize("build, orders", [
    (cyclic_group, [1, 2, 7, 12]), (dihedral_group, [6, 10, 12]),
    (quaternion_group, [8, 12, 16]), (symmetric_group, [1, 2, 3, 5, 7]),
    (alternating_group, [3, 4, 6, 7]), (psl2, [5, 7, 11, 13]),
])
def test_standard_groups_have_their_orders(build, orders):
    import math
    for n in orders:
        G = build(n)
        expected = {cyclic_group: n, dihedral_group: n, quaternion_group: n,
                    symmetric_group: math.factorial(n),
                    alternating_group: math.factorial(n) // 2,
                    psl2: n * (n * n - 1) // 2}[build]
        assert G.order == expected == G.group.order()
        assert isinstance(G, StandardGroup)


@pytest.mark.parametrize("G", [symmetric_group(4), alternating_group(5), psl2(7),
                               dihedral_group(10), quaternion_group(8), cyclic_group(6),
                               direct_product(cyclic_group(2), symmetric_group(3)),
                               abelian_group((2, 2))],
                         ids=lambda G: G.name)
def test_standard_presentations_present_their_groups(G):
    """An independent proof: a complete rewriting system counts exactly |G| elements."""
    rws = fg.knuth_bendix(G.presentation, max_seconds=10)
    assert rws.confluent and rws.size() == G.order


def test_direct_products_and_names():
    G = direct_product(cyclic_group(2), cyclic_group(3), symmetric_group(3))
    assert G.name == "Z/2 x Z/3 x S3" and G.order == 36 and len(G.factors) == 3
    assert abelian_group((2, 6)).name == "Z/2 x Z/6"
    assert abelian_group(()).name == "1"
    assert symmetric_group(2).name == "Z/2" and alternating_group(3).name == "Z/3"


def test_bad_input_is_refused_by_name():
    with pytest.raises(InvalidPermutationError, match="entry 1 is 3"):
        check_permutation((0, 3, 1))
    with pytest.raises(InvalidPermutationError, match="degree 2, expected 3"):
        PermutationGroup([(1, 2, 0), (1, 0)])
    with pytest.raises(InvalidPermutationError, match="needs its degree"):
        PermutationGroup([])
    with pytest.raises(InvalidPermutationError, match="not an int"):
        check_permutation((0, 1.0))
    with pytest.raises(InvalidPermutationError, match="sequence of ints"):
        check_permutation("012")
    with pytest.raises(UnknownGroupError, match="n <= 7"):
        symmetric_group(8)
    with pytest.raises(UnknownGroupError, match="primes"):
        psl2(9)
    with pytest.raises(fg.InvalidArgumentError, match="even order"):
        dihedral_group(7)
    with pytest.raises(GroupTooLargeError, match="max_elements=100"):
        list(symmetric_group(5).group.elements(max_elements=100))
    with pytest.raises(InvalidPermutationError, match="point 9"):
        PermutationGroup([(1, 0)]).orbit(9)


def test_groups_are_immutable_values():
    G = PermutationGroup([(1, 2, 0)])
    with pytest.raises(AttributeError):
        G.degree = 4
    H = pickle.loads(pickle.dumps(G))
    assert H.generators == G.generators and H.order() == 3
    assert PermutationGroup([(1, 0, 3, 2), (2, 3, 0, 1)]).orbits() == [(0, 1, 2, 3)]
    assert PermutationGroup([(1, 0, 2, 4, 3)]).orbits() == [(0, 1), (2,), (3, 4)]
