"""Braid keys of the coordination space: laws, the word/motion agreement, and bad input.

The word of a closed motion, mapped to P_N by the verified homomorphism of
:func:`~topo.coordination.braids.pure_braid_isomorphism` and read in B_N, must be the
braid of the motion itself (:func:`~topo.coordination.braids.motion_braid`: x-order
swaps, no surfaces): compared as elements by Garside's normal form, for N = 3, 4, 5.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fpgroups as fg
from fpgroups import Word
from fpgroups.braids import artin_action, braid_is_trivial, left_normal_form
from fpgroups.errors import InvalidWordError, SolverError, UnknownGeneratorError
from fpgroups.solvers.braid import BraidSolver
from topo import CoordinationSpace
from topo.coordination.braids import base_point, motion_braid, pure_braid_isomorphism
from topo.coordination.keys import (BraidKeySolver, artin_key, braid_key, extend_braid_key,
                                    key_order)
from topo.errors import GeometryError, InvalidObstacleError

SPACES = {n: CoordinationSpace(n) for n in (3, 4, 5)}
SOLVERS = {n: BraidKeySolver(s) for n, s in SPACES.items()}


def _words(n, max_size=14):
    g = len(SPACES[n].generator_names)
    letter = st.integers(1, g).flatmap(lambda x: st.sampled_from([x, -x]))
    return st.lists(letter, max_size=max_size).map(Word)


@pytest.mark.parametrize("n", [3, 4, 5])
def test_random_closed_motions_word_image_is_the_motion_braid(n):
    space = SPACES[n]
    iso = pure_braid_isomorphism(space)
    P = iso.target
    inner = BraidSolver(P)
    record = iso.forward.check_well_defined(solver=inner)     # the map to P_N is proven
    assert record.proven
    rng = np.random.default_rng(100 + n)
    base = base_point(n)
    checked = nontrivial = 0
    for _ in range(60):
        steps = int(rng.integers(2, 6))
        loop = np.array([base] + [base + rng.normal(0, 1.5, base.shape)
                                  for _ in range(steps)] + [base])
        if not space.free_segments(loop[:-1], loop[1:]).all():
            continue
        try:
            braid = motion_braid(loop)
        except GeometryError:               # not in general position (never with normals)
            continue
        w = space.word(loop)
        image = inner.braid_normal_form(iso.forward(w))
        assert image == left_normal_form(braid, n)
        # and the braid keys of the search say the same
        assert SOLVERS[n].class_key(w) == left_normal_form(braid, n)
        checked += 1
        nontrivial += not image.is_identity()
    assert checked >= 20 and nontrivial > 0


@pytest.mark.parametrize("n", [3, 4, 5])
@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_keys_extend_like_products_and_agree_with_artins_action(n, data):
    s = SOLVERS[n]
    u, v = data.draw(_words(n)), data.draw(_words(n))
    ku = s.class_key(u)
    assert s.extend_key(ku, v) == s.class_key(u * v)
    assert extend_braid_key(ku, s.braid(v), n) == s.class_key(u * v)
    # Artin's action (a second canonical key) agrees; its images grow exponentially with
    # the braid's length, so on short words (and on one word and its rewriting by a
    # relator, which are always equal)
    a, b = data.draw(_words(n, 3)), data.draw(_words(n, 3))
    same = s.class_key(a) == s.class_key(b)
    assert same == (artin_key(s.braid(a), n) == artin_key(s.braid(b), n))
    assert same == braid_is_trivial(s.braid(a * b.inverse()), n)
    # inserting a relator anywhere does not change the key
    r = SPACES[n].presentation.relators[data.draw(st.integers(
        0, len(SPACES[n].presentation.relators) - 1))]
    cut = data.draw(st.integers(0, len(u)))
    assert s.class_key(Word(u.letters[:cut]) * r * Word(u.letters[cut:])) == ku
    assert key_order(ku) == key_order(s.class_key(u))


def test_solver_answers_and_completeness():
    s = SOLVERS[3]
    assert s.method == "braid" and s.canonical is False and s.complete is None
    assert s.is_identity("u12") is False and s.equal("u12", "u23") is False
    # trivial braid, not a free cancellation: proven only with a verified isomorphism
    w = "u12 u13- u23 u12^-1 u13+^-1 u23^-1"
    assert s.is_identity(w) is None
    proven = BraidKeySolver(SPACES[3], isomorphism=pure_braid_isomorphism(SPACES[3]))
    assert proven.complete is True and proven.is_identity(w) is True
    assert proven.certificate["isomorphism"] is not None
    assert artin_key([1, 2, 1], 3) == tuple(x.letters for x in artin_action([2, 1, 2], 3))
    assert braid_key([], 1) == left_normal_form([], 1)


def test_bad_input_gives_typed_errors():
    s = SOLVERS[3]
    with pytest.raises(UnknownGeneratorError):
        s.class_key("u12 u45")                      # a generator of another space
    with pytest.raises(InvalidWordError):
        s.class_key([1, 9])                         # a letter out of range
    with pytest.raises(InvalidWordError):
        s.extend_key(s.class_key("u12"), [5])
    with pytest.raises(SolverError):
        s.extend_key(SOLVERS[4].class_key("u12"), "u12")   # a key of another n
    with pytest.raises(SolverError):
        BraidKeySolver(fg.Presentation.parse("<a>"))
    with pytest.raises(InvalidWordError):
        braid_key([1], 0)                           # n < 1
    with pytest.raises(InvalidWordError):
        braid_key([3], 3)                           # a letter past n - 1
    with pytest.raises(InvalidObstacleError):
        CoordinationSpace(0)
    with pytest.raises(InvalidObstacleError):
        CoordinationSpace(1)
    with pytest.raises(fg.errors.VerificationError):
        BraidKeySolver(SPACES[4], isomorphism=pure_braid_isomorphism(SPACES[3]))
