"""Tests for fpgroups.dehn.cancellation: pieces, C'(λ), C(p), T(q) and the theorems."""

from __future__ import annotations

import itertools
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.dehn.cancellation import T_SEARCH_LIMIT, small_cancellation
from fpgroups.words import Word


def brute_pieces(sym):
    """Every common prefix of two distinct elements, straight from the definition."""
    pieces = set()
    for a, b in itertools.permutations(sym, 2):
        k = 0
        while k < min(len(a), len(b)) and a[k] == b[k]:
            k += 1
            pieces.add((a[:k], a))
    return pieces


def brute_ratio(sym):
    return max((Fraction(len(p), len(r)) for p, r in brute_pieces(sym)), default=Fraction(0))


def brute_c_p(sym):
    """Fewest pieces whose product is an element, by dynamic programming on subwords."""
    piece_words = {p for p, _ in brute_pieces(sym)}
    best = None
    for z in sym:
        n = len(z)
        cost = [0] + [None] * n
        for j in range(1, n + 1):
            for i in range(j):
                if cost[i] is not None and z[i:j] in piece_words:
                    c = cost[i] + 1
                    cost[j] = c if cost[j] is None else min(cost[j], c)
        if cost[n] is not None:
            best = cost[n] if best is None else min(best, cost[n])
    return best


def brute_t4_fails(sym):
    """A 3-cycle r1 r2 r3 with cancellation in every product and no inverse neighbours."""
    def link(x, y):
        return x[-1] == -y[0] and x.inverse() != y
    return any(link(a, b) and link(b, c) and link(c, a)
               for a, b, c in itertools.product(sym, repeat=3))


relator = st.lists(st.sampled_from([1, -1, 2, -2, 3, -3]), min_size=1, max_size=9)
presentations = st.lists(relator, min_size=1, max_size=3).map(
    lambda rels: fg.Presentation(["a", "b", "c"], rels))


@settings(max_examples=150, deadline=None)
@given(presentations)
def test_conditions_match_the_definitions(P):
    sc = small_cancellation(P)
    sym = P.symmetrized_relators()
    assert sc.piece_ratio == brute_ratio(sym)
    assert sc.c_p == brute_c_p(sym)
    assert sc.satisfies_t(4) == (not brute_t4_fails(sym))
    assert set(sc.pieces()) == {p for p, _ in brute_pieces(sym)}
    assert sc.c_prime(Fraction(1, 6)) == (sc.piece_ratio < Fraction(1, 6)) == sc.dehn_complete


@settings(max_examples=150, deadline=None)
@given(presentations)
def test_says_nothing_stronger_than_the_theorems(P):
    sc = small_cancellation(P)
    text = " ".join(sc.theorems())
    if not sc.dehn_complete:
        assert sc.dehn_certificate is None
        assert "Dehn's algorithm solves" not in text
    else:
        assert "Greendlinger" in sc.dehn_certificate or not sc.symmetrized


@pytest.mark.parametrize("genus", [2, 3, 4, 5])
def test_surface_groups(genus):
    sc = small_cancellation(fg.examples.surface_group(genus))
    assert sc.piece_ratio == Fraction(1, 4 * genus)
    assert sc.dehn_complete and sc.c_p == 4 * genus
    assert sc.t_q == min(4 * genus, T_SEARCH_LIMIT) or sc.t_q is None
    assert sc.pieces() == tuple(sorted((Word([x]) for g in range(1, 2 * genus + 1)
                                        for x in (g, -g)), key=Word.shortlex_key))


def test_free_abelian_is_c4_t4_but_not_c_prime_one_sixth():
    sc = small_cancellation(fg.examples.get("Z2").presentation)
    assert (sc.piece_ratio, sc.c_p, sc.t_q) == (Fraction(1, 4), 4, 4)
    assert not sc.dehn_complete and not sc.c_prime(Fraction(1, 4))
    assert sc.c_prime(Fraction(1, 3))
    assert any(t.startswith("C(4)-T(4)") for t in sc.theorems())
    assert "C'(1/6) fails" in sc.summary()
    assert sc.to_dict()["c_p"] == 4


def test_free_groups_and_proper_powers():
    assert small_cancellation(fg.Presentation.free(2)).dehn_complete
    assert "no relators" in small_cancellation(fg.Presentation.free(2)).dehn_certificate
    sc = small_cancellation(fg.Presentation.parse("<a | a^5>"))
    assert sc.piece_ratio == 0 and sc.dehn_complete and sc.c_p is None
    s = fg.DehnSolver(fg.Presentation.parse("<a | a^5>"))   # cross-check: Z/5
    for k in range(-12, 13):
        assert s.is_identity(Word([1] * k if k > 0 else [-1] * -k)) == (k % 5 == 0)


def test_bad_input():
    with pytest.raises(fg.InvalidPresentationError):
        small_cancellation("<a | a^2>")
