"""Word: group laws, reduction, cyclic operations, search, immutability, cross-checks."""

from __future__ import annotations

import pickle

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fpgroups import InvalidWordError, Word, free_reduce
from _support.strategies import letters, words


def naive_reduce(seq):
    """Reference free reduction: cancel adjacent inverse pairs until none is left."""
    seq = list(seq)
    changed = True
    while changed:
        changed = False
        for i in range(len(seq) - 1):
            if seq[i] == -seq[i + 1]:
                del seq[i:i + 2]
                changed = True
                break
    return tuple(seq)


@given(letters())
def test_reduction_matches_naive(seq):
    assert free_reduce(seq) == naive_reduce(seq)
    assert Word(seq).letters == naive_reduce(seq)


@given(letters())
def test_reduced_has_no_cancelling_pair(seq):
    t = Word(seq).letters
    assert all(t[i] != -t[i + 1] for i in range(len(t) - 1))


@given(words())
def test_reduction_idempotent(w):
    assert Word(w.letters) == w
    assert free_reduce(w.letters) == w.letters


@given(words(), words(), words())
def test_associativity(u, v, w):
    assert (u * v) * w == u * (v * w)


@given(words())
def test_identity_and_inverses(w):
    e = Word.identity()
    assert e * w == w == w * e
    assert w * w.inverse() == e == w.inverse() * w
    assert w.inverse().inverse() == w
    assert ~w == w.inverse()


@given(words(), words())
def test_inverse_of_product(u, v):
    assert (u * v).inverse() == v.inverse() * u.inverse()


@given(letters(), letters())
def test_product_is_reduced_concatenation(a, b):
    assert (Word(a) * Word(b)).letters == naive_reduce(list(a) + list(b))


@given(words(), st.integers(-6, 6), st.integers(-6, 6))
def test_powers(w, m, n):
    assert w ** m * w ** n == w ** (m + n)
    expected = Word()
    for _ in range(abs(n)):
        expected = expected * (w if n > 0 else w.inverse())
    assert w ** n == expected


@given(words())
def test_cyclic_reduction_is_conjugate(w):
    u, c = w.cyclic_decomposition()
    assert u * c * u.inverse() == w
    assert c.is_cyclically_reduced()
    assert w.cyclically_reduce() == c
    assert c.cyclically_reduce() == c


@given(words())
def test_cyclic_permutations_are_conjugates(w):
    c = w.cyclically_reduce()
    perms = list(c.cyclic_permutations())
    assert len(set(perms)) == len(perms)
    for k, p in enumerate(perms):
        assert len(p) == len(c)
        g = c[:k]
        assert c.conjugate(g) == p  # rotation by k letters is conjugation by the prefix


@given(words())
def test_cyclic_normal_form_invariant(w):
    c = w.cyclically_reduce()
    nf = w.cyclic_normal_form()
    for p in c.cyclic_permutations():
        assert p.cyclic_normal_form() == nf
        assert p.inverse().cyclic_normal_form() == nf
    assert nf.cyclic_normal_form() == nf


@given(words(), words())
def test_conjugate_and_commutator(w, g):
    assert w.conjugate(g) == g.inverse() * w * g
    assert w.commutator(g) == w.inverse() * g.inverse() * w * g
    assert w.commutator(g).inverse() == g.commutator(w)


@given(words(4), words(4))
def test_exponent_sums_are_additive(u, v):
    s = tuple(a + b for a, b in zip(u.exponent_sums(4), v.exponent_sums(4), strict=True))
    assert (u * v).exponent_sums(4) == s
    assert u.exponent_sum(2) == u.exponent_sums(4)[1]
    assert u.exponent_sum(-2) == u.exponent_sum(2)


@given(words(2, 30), st.integers(0, 30), st.integers(0, 30))
def test_find_subword(w, i, j):
    i, j = sorted((min(i, len(w)), min(j, len(w))))
    sub = w[i:j]
    pos = w.find(sub)
    assert 0 <= pos <= i
    assert w[pos:pos + len(sub)] == sub
    assert sub in w
    t, s = w.letters, sub.letters
    occurrences = sum(1 for k in range(len(t) - len(s) + 1) if t[k:k + len(s)] == s)
    if s:
        assert w.count(sub) == occurrences


def test_find_absent_and_unaligned():
    # -1 is 0xff..ff: bytes search can match at unaligned offsets; find must skip them
    w = Word([1, -2, 3, 1, -2, 3])
    assert w.find(Word([3, 1])) == 2
    assert w.find(Word([2, 3])) == -1
    assert Word([256, 1]).find(Word([1, 256])) == -1
    assert Word([-1, -1, 5]).find([-1, 5]) == 1


@given(words())
def test_sequence_protocol(w):
    assert len(w) == len(w.letters)
    assert list(w) == list(w.letters)
    assert tuple(reversed(w)) == tuple(reversed(w.letters))
    assert bool(w) == (len(w) > 0)
    if w:
        assert w[0] == w.letters[0] and w[-1] == w.letters[-1]
    assert w[::-1] == Word(w.letters[::-1])


def test_hash_and_equality():
    a, b = Word([1, 2, -2]), Word([1])
    assert a == b and hash(a) == hash(b)
    assert len({a, b, Word([2])}) == 2
    assert Word([1]) != (1,)
    assert sorted([Word([2]), Word([1, 1])], key=Word.shortlex_key) == [Word([2]), Word([1, 1])]


def test_immutable():
    w = Word([1, 2])
    with pytest.raises(AttributeError):
        w._letters = (3,)
    with pytest.raises(AttributeError):
        w.foo = 1
    with pytest.raises(AttributeError):
        del w._letters
    assert w == Word([1, 2])


def test_pickle_round_trip():
    w = Word([1, -2, 3])
    assert pickle.loads(pickle.dumps(w)) == w


@pytest.mark.parametrize("bad, letter", [([1, 0, 2], 0), ([1, "a"], "a"), ([1.0], 1.0),
                                          ([True], True), ([None], None)])
def test_bad_letters(bad, letter):
    with pytest.raises(InvalidWordError) as info:
        Word(bad)
    assert info.value.letter == letter or info.value.letter is letter


def test_string_rejected_with_hint():
    with pytest.raises(InvalidWordError, match="Presentation.word"):
        Word("ab")


def test_numpy_input():
    import numpy as np
    assert Word(np.array([1, 2, -2, 3])) == Word([1, 3])


def test_repr_long_word():
    assert "1000 letters" in repr(Word([1] * 1000))


def test_long_words_no_recursion():
    n = 200_000
    w = Word([1, 2] * n)
    assert len(w * w.inverse()) == 0
    assert len(w ** 3) == 6 * n
    assert Word([1, -1] * n) == Word()


@given(letters(2))
def test_agrees_with_sympy(seq):
    import sympy.combinatorics.free_groups as sympy_fg
    F, a, b = sympy_fg.free_group("a b")
    gens = {1: a, 2: b}
    e = F.identity
    for x in seq:
        e = e * (gens[abs(x)] if x > 0 else gens[abs(x)] ** -1)
    ours = Word(seq)
    assert len(ours) == len(e)
    flat = []
    for sym, exp in e.array_form:
        flat += [(1 if str(sym) == "a" else 2) * (1 if exp > 0 else -1)] * abs(exp)
    assert tuple(flat) == ours.letters


# -- cyclic normal form in linear time (issue 13.9) ------------------------------------------
@given(words())
def test_cyclic_normal_form_is_the_least_rotation_of_the_word_or_its_inverse(w):
    core = w.cyclically_reduce()
    rotations = [r for base in (core, core.inverse()) for r in base.cyclic_permutations()]
    assert w.cyclic_normal_form() == min(rotations, key=Word.shortlex_key)


def test_cyclic_normal_form_memory_is_linear():
    """It materialized every rotation: quadratic memory (10^5 letters: 10^10 integers)."""
    import random
    import tracemalloc
    rng = random.Random(1)
    w = Word([rng.choice([1, 2, -1, -2]) for _ in range(100_000)])
    tracemalloc.start()
    nf = w.cyclic_normal_form()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 100 * len(w)
    assert len(nf) == len(w.cyclically_reduce())
