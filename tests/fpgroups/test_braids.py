"""fpgroups.braids: Artin's faithful action decides the braid groups' word problem."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, strategies as st

import fpgroups as fg
from fpgroups import Word
from fpgroups.braids import (artin_action, artin_generator_braid, braid_is_trivial,
                             braid_permutation)


def braid_words(n: int, max_size: int = 12):
    return st.lists(st.integers(1, n - 1).flatmap(lambda k: st.sampled_from([k, -k])),
                    max_size=max_size)


def substitute(images: dict[str, list[int]], names, w: Word) -> list[int]:
    """The braid word of a group word under generator images (inverse: reverse, negate)."""
    out: list[int] = []
    for x in w:
        b = images[names[abs(x) - 1]]
        out.extend(b if x > 0 else [-y for y in reversed(b)])
    return out


def inverse(b: list[int]) -> list[int]:
    return [-x for x in reversed(b)]


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_artins_braid_relations_are_trivial(n):
    B = fg.examples.braid_group(n)
    images = {g: [k] for k, g in enumerate(B.generators, start=1)}
    for r in B.relators:
        assert braid_is_trivial(substitute(images, B.generators, r), n)


@pytest.mark.parametrize("n", [3, 4])
def test_artin_pure_braid_presentation_maps_to_the_braids(n):
    P = fg.examples.pure_braid_group(n)
    images = {g: artin_generator_braid(int(g[1]), int(g[2])) for g in P.generators}
    for g, b in images.items():
        assert braid_permutation(b, n) == tuple(range(n)), g
        assert not braid_is_trivial(b, n), g
    for r in P.relators:
        assert braid_is_trivial(substitute(images, P.generators, r), n)


@given(braid_words(4))
def test_a_braid_times_its_inverse_is_trivial(b):
    assert braid_is_trivial(b + inverse(b), 4)
    assert braid_is_trivial(inverse(b) + b, 4)


@given(braid_words(4), braid_words(4))
def test_the_action_is_a_homomorphism(a, b):
    """The images of ``a b`` are ``b``'s images with ``a``'s substituted for the ``x_i``."""
    ia, ib = artin_action(a, 4), artin_action(b, 4)
    composed = tuple(Word.product(ia[abs(x) - 1] if x > 0 else ia[abs(x) - 1].inverse()
                                  for x in w) for w in ib)
    assert artin_action(a + b, 4) == composed


@given(braid_words(4))
def test_trivial_braids_are_pure(b):
    if braid_is_trivial(b, 4):
        assert braid_permutation(b, 4) == (0, 1, 2, 3)


@pytest.mark.parametrize("k", [1, 2, 3, -1, 6])
def test_powers_of_a_generator_are_nontrivial(k):
    assert not braid_is_trivial([1] * k if k > 0 else [-1] * -k, 3)


def test_examples():
    assert artin_action([1], 2) == (Word([1, 2, -1]), Word([1]))
    assert artin_action([-1], 2) == (Word([2]), Word([-2, 1, 2]))
    assert braid_is_trivial([], 1)
    assert braid_permutation([1, 2], 3) == (1, 2, 0)
    assert artin_generator_braid(1, 2) == [1, 1]
    assert artin_generator_braid(2, 4) == [3, 2, 2, -3]


def test_numpy_letters_are_accepted():
    assert braid_is_trivial(np.array([1, -1, 2, -2]), 3)


@pytest.mark.parametrize("braid, n", [([3], 3), ([0], 3), ([-3], 3), ([1.5], 3), ([True], 3),
                                      (["1"], 3)])
def test_bad_letters_raise_invalid_word_error_naming_them(braid, n):
    for f in (artin_action, braid_is_trivial, braid_permutation):
        with pytest.raises(fg.InvalidWordError, match="index 0") as e:
            f(braid, n)
        assert e.value.letter == braid[0] and e.value.index == 0
        assert isinstance(e.value, ValueError)


@pytest.mark.parametrize("n", [0, -2, 2.0, "3"])
def test_bad_strand_counts_raise(n):
    with pytest.raises(fg.InvalidWordError, match="strands"):
        braid_is_trivial([], n)


@pytest.mark.parametrize("i, j", [(2, 2), (3, 1), (0, 2), (1.0, 2)])
def test_bad_pure_braid_generators_raise(i, j):
    with pytest.raises(fg.InvalidWordError, match="1 <= i < j"):
        artin_generator_braid(i, j)
