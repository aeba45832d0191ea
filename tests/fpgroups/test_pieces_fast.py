"""The near-linear pieces of R* (fpgroups.dehn._pieces) against the old quadratic code.

The reference functions below are the library's previous implementation, kept here (and
only here) as the oracle: R* materialized as a tuple, longest pieces from sorted neighbours,
the jump game on every element, and the bitset cycle search on every element.
"""

from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.dehn._pieces import least_cycle, least_piece_count, max_piece_lengths, piece_ratio
from fpgroups.dehn.cancellation import T_SEARCH_LIMIT, small_cancellation
from fpgroups.symmetrized import SymmetrizedRelators, least_period
from fpgroups.words import Word


# -- the old implementation (slow reference) -------------------------------------------------
def old_symmetrized(P):
    seen = {}
    for r in P.relators:
        core = r.cyclically_reduce()
        if not core:
            continue
        for w in core.cyclic_permutations():
            seen.setdefault(w)
        for w in core.inverse().cyclic_permutations():
            seen.setdefault(w)
    return tuple(seen)


def _lcp(a, b):
    n = min(len(a), len(b))
    k = 0
    while k < n and a[k] == b[k]:
        k += 1
    return k


def old_max_pieces(sym):
    order = sorted(sym, key=lambda w: w.letters)
    best = {w: 0 for w in sym}
    for a, b in zip(order, order[1:], strict=False):
        k = _lcp(a.letters, b.letters)
        best[a] = max(best[a], k)
        best[b] = max(best[b], k)
    return best


def old_least_piece_count(sym, max_piece):
    best = None
    for z in sym:
        t = z.letters
        n = len(t)
        reach = [0] * n
        for i in range(n):
            rot = Word._from_reduced(t[i:] + t[:i])
            reach[i] = min(max_piece.get(rot, 0), n - i)
        count, end, far, i = 0, 0, 0, 0
        while end < n:
            while i <= end and i < n:
                far = max(far, i + reach[i])
                i += 1
            if far <= end:
                count = -1
                break
            count += 1
            end = far
        if count > 0 and (best is None or count < best):
            best = count
    return best


def old_least_cycle(sym):
    n = len(sym)
    index = {w: i for i, w in enumerate(sym)}
    by_first = {}
    for i, w in enumerate(sym):
        by_first[w[0]] = by_first.get(w[0], 0) | (1 << i)
    succ = []
    for w in sym:
        mask = by_first.get(-w[-1], 0)
        inv = index.get(w.inverse())
        if inv is not None:
            mask &= ~(1 << inv)
        succ.append(mask)
    best = None
    for start in range(n):
        frontier = 1 << start
        for h in range(1, T_SEARCH_LIMIT + 1):
            if best is not None and h >= best:
                break
            nxt = 0
            f = frontier
            while f:
                low = f & -f
                nxt |= succ[low.bit_length() - 1]
                f ^= low
            frontier = nxt
            if not frontier:
                break
            if h >= 3 and frontier >> start & 1:
                best = h
                break
    return best


def old_report(P):
    sym = old_symmetrized(P)
    mp = old_max_pieces(sym)
    ratio = max((Fraction(k, len(z)) for z, k in mp.items()), default=Fraction(0))
    return sym, mp, ratio, old_least_piece_count(sym, mp), old_least_cycle(sym)


def assert_same_as_old(P):
    sym, mp, ratio, c_p, t_q = old_report(P)
    sc = small_cancellation(P)
    assert sc.symmetrized == sym and tuple(sc.symmetrized) == sym
    assert len(sc.symmetrized) == len(sym)
    assert dict(sc.max_piece.items()) == mp
    assert all(sc.max_piece[w] == k for w, k in mp.items())
    assert (sc.piece_ratio, sc.c_p, sc.t_q) == (ratio, c_p, t_q)
    found = {w[:k] for w, k in mp.items() if k}
    assert set(sc.pieces()) == {p[:j] for p in found for j in range(1, len(p) + 1)}


# -- random small presentations: long and short relators, proper powers, shared letters -----
letter = st.sampled_from([1, -1, 2, -2])
relator = st.one_of(
    st.lists(letter, min_size=1, max_size=10),
    st.tuples(st.lists(letter, min_size=1, max_size=3), st.integers(1, 4)).map(
        lambda t: t[0] * t[1]),                                     # proper powers
    st.integers(1, 6).map(lambda k: [1] * k))                     # a^k: prefixes of each other
presentations = st.lists(relator, min_size=1, max_size=4).map(
    lambda rels: fg.Presentation(["a", "b"], rels))


@settings(max_examples=300, deadline=None)
@given(presentations)
def test_same_as_the_old_code(P):
    assert_same_as_old(P)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.lists(st.sampled_from([1, -1, 2, -2, 3, -3]), min_size=1, max_size=14),
                min_size=1, max_size=3))
def test_same_as_the_old_code_three_generators(rels):
    assert_same_as_old(fg.Presentation(["a", "b", "c"], rels))


def test_same_as_the_old_code_on_the_catalogue():
    for name, ex in fg.examples.catalogue().items():
        P = ex.presentation
        if sum(len(r) for r in P.relators) > 300:
            continue
        assert_same_as_old(P), name


def test_exact_values():
    cases = {"<a, b | a b a^-1 b^-1>": (Fraction(1, 4), 4, 4),
             "<a | a^5>": (Fraction(0), None, None),
             # a^2 is a whole prefix of a^3: a piece of ratio 1, C(1); a/A alternate: T(4)
             "<a, b | a^2, a^3>": (Fraction(1), 1, 4),
             # (ab)^3: no two elements share a first letter unless equal
             "<a, b | (a b)^3>": (Fraction(0), None, None),
             "<a, b | a^2 b^3, a b a b^2>": (Fraction(3, 5), 2, 4)}
    for text, want in cases.items():
        sc = small_cancellation(fg.Presentation.parse(text))
        assert (sc.piece_ratio, sc.c_p, sc.t_q) == want, text
        assert want == old_report(fg.Presentation.parse(text))[2:], text
    for g in (2, 3, 6):
        sc = small_cancellation(fg.examples.surface_group(g))
        assert (sc.piece_ratio, sc.c_p) == (Fraction(1, 4 * g), 4 * g)


def test_medium_random_relator_against_the_old_code():
    rng = random.Random(13)
    letters = [rng.choice([1, -1, 2, -2]) for _ in range(400)]
    P = fg.Presentation(["a", "b"], [letters, letters[:150]])
    assert_same_as_old(P)


# -- the lazy R* --------------------------------------------------------------------------
@settings(max_examples=100, deadline=None)
@given(presentations)
def test_symmetrized_view_behaves_as_the_tuple(P):
    sym, old = P.symmetrized_relators(), old_symmetrized(P)
    assert isinstance(sym, SymmetrizedRelators)
    assert sym == old and list(sym) == list(old) and hash(sym) == hash(old)
    assert [sym[i] for i in range(-len(old), len(old))] == list(old + old)
    assert sym[1:3] == old[1:3]
    for i, w in enumerate(old):
        assert w in sym and sym.index(w) == i and sym.count(w) == 1
        assert w.inverse() in sym
    for w in (Word([1, 2, 1, 2, 1]), Word([2] * 11), Word([])):
        assert (w in sym) == (w in old)
    assert "x" not in sym
    assert bool(sym) == bool(old)


def test_least_period():
    for t in [(1,), (1, 1), (1, 2) * 3, (1, 2, 1), (1, 2, 1, 2, 1, 2, 1)]:
        p = least_period(t)
        assert t[p:] + t[:p] == t and all(t[q:] + t[:q] != t for q in range(1, p))


def test_functions_on_the_empty_set():
    sym = fg.Presentation.free(2).symmetrized_relators()
    assert len(sym) == 0 and sym == () and repr(sym) == "()"
    lengths = max_piece_lengths(sym)
    assert len(lengths) == 0 and piece_ratio(sym, lengths) == 0
    assert least_piece_count(sym, lengths) is None and least_cycle(sym, 12) is None


def test_long_relator_is_fast_and_compact():
    rng = random.Random(5)
    letters = [rng.choice([1, -1, 2, -2]) for _ in range(20000)]
    P = fg.Presentation(["a", "b"], [letters])
    sym = P.symmetrized_relators()
    n = len(Word(letters).cyclically_reduce())
    assert len(sym) == 2 * n and len(sym.cores) == 2
    assert "SymmetrizedRelators" in repr(sym)
    sc = small_cancellation(P)
    assert sc.dehn_complete and sc.piece_ratio < Fraction(1, 100)
    # spot-check the longest pieces with direct comparisons on a sample of elements
    lengths = np.asarray(sc.max_piece.lengths)
    k = int(lengths.argmax())
    piece = sc.max_piece.piece(k)
    hits = [i for i in range(len(sym)) if sc.max_piece.piece(i)[:len(piece)] == piece
            and lengths[i] >= len(piece)]
    assert len(hits) >= 2   # the longest piece is a prefix of two distinct elements


def test_dehn_solver_is_proven_complete_on_a_long_relator():
    """Near-linear pieces let DehnSolver certify C'(1/6) on relators it used to skip."""
    rng = random.Random(11)
    w = [1]
    while len(w) < 20000:
        x = rng.choice([1, -1, 2, -2])
        if x != -w[-1] and (len(w) < 19999 or x != -w[0]):
            w.append(x)
    P = fg.Presentation(["a", "b"], [w])
    s = fg.DehnSolver(P)
    assert s.complete and "Greendlinger" in s.certificate
    r = Word(w)
    assert s.is_identity(r[:7000] * r * r[:7000].inverse()) is True
    assert s.is_identity(r[:12000]) is False      # complete: a nonempty Dehn form is not 1
