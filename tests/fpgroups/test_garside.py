"""Garside's left normal form, the braid solver, braid-group recognition and the front door.

Cross-checks: Artin's faithful action on F_n (``braid_is_trivial``, an independent decision
procedure) on random words of B_3..B_6; the strand permutation; for P_n the embedding into
B_n by ``artin_generator_braid``.
"""

from __future__ import annotations

import random
import warnings

import pytest
from hypothesis import given
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.braids import (LeftNormalForm, artin_generator_braid, braid_is_trivial,
                             braid_permutation, left_normal_form)
from fpgroups.errors import (InvalidArgumentError, InvalidWordError, SolverError,
                             UnknownGeneratorError)
from fpgroups.examples import braid_group, pure_braid_group
from fpgroups.recognition import match_braid_group, recognize_braid_group
from fpgroups.solvers import BraidSolver


def _inv(w):
    return [-x for x in reversed(w)]


@st.composite
def braid_words(draw, low=3, high=6, max_size=24):
    n = draw(st.integers(low, high))
    letters = st.integers(1, n - 1).flatmap(lambda k: st.sampled_from([k, -k]))
    return n, draw(st.lists(letters, max_size=max_size))


def _relations(n: int) -> list[list[int]]:
    """Artin's relators of B_n and the free cancellations ``s s^-1``, as braid words."""
    out = []
    for i in range(1, n):
        out += [[i, -i], [-i, i]]
        for j in range(i + 1, n):
            out.append([i, j, i, -j, -i, -j] if j == i + 1 else [i, j, -i, -j])
    return out


@st.composite
def equal_pairs(draw):
    """A braid word and the same braid with relators inserted at random places."""
    n, w = draw(braid_words())
    v = list(w)
    relations = _relations(n)
    for _ in range(draw(st.integers(1, 4))):
        r = draw(st.sampled_from(relations))
        if draw(st.booleans()):
            r = _inv(r)
        k = draw(st.integers(0, len(r) - 1))
        r = r[k:] + r[:k]              # a cyclic permutation of a relator is one too
        at = draw(st.integers(0, len(v)))
        v[at:at] = r
    return n, w, v


# -- the normal form -----------------------------------------------------------------------
@given(braid_words())
def test_idempotent_and_matches_artin_action(nw):
    n, w = nw
    nf = left_normal_form(w, n)
    assert left_normal_form(nf.to_braid(), n) == nf
    assert nf.is_identity() == braid_is_trivial(w, n)
    assert nf.permutation() == braid_permutation(w, n)


@given(equal_pairs())
def test_invariant_under_inserting_relators(nwv):
    n, w, v = nwv
    assert left_normal_form(v, n) == left_normal_form(w, n)
    assert hash(left_normal_form(v, n)) == hash(left_normal_form(w, n))
    assert left_normal_form(v, n).to_braid() == left_normal_form(w, n).to_braid()


@given(braid_words(max_size=14), st.data())
def test_equality_agrees_with_artin_action(nw, data):
    """nf(u) == nf(v) exactly when Artin's action says u v^-1 is trivial."""
    n, u = nw
    if data.draw(st.booleans()):        # often equal: u with a relation inserted
        v = list(u)
        at = data.draw(st.integers(0, len(v)))
        v[at:at] = data.draw(st.sampled_from(_relations(n)))
    else:
        v = data.draw(st.lists(st.sampled_from([*range(1, n), *range(-n + 1, 0)]), max_size=14))
    assert (left_normal_form(u, n) == left_normal_form(v, n)) == braid_is_trivial(u + _inv(v), n)


@given(braid_words(max_size=16), st.data())
def test_multiplicative(nw, data):
    n, u = nw
    v = data.draw(st.lists(st.sampled_from([k for k in range(1, n)] + [-k for k in range(1, n)]),
                           max_size=16))
    nu, nv = left_normal_form(u, n), left_normal_form(v, n)
    nuv = left_normal_form(u + v, n)
    assert nuv == nu * nv == left_normal_form(nu.to_braid() + nv.to_braid(), n)
    assert nu.inverse() == left_normal_form(_inv(u), n)
    assert (nu * nu.inverse()).is_identity()


def test_known_forms():
    assert left_normal_form([1, 2, 1], 3) == LeftNormalForm(3, 1, ())
    assert left_normal_form([2, 1, 2], 3) == left_normal_form([1, 2, 1], 3)
    assert left_normal_form([1, 1], 2) == LeftNormalForm(2, 2, ())
    assert left_normal_form([], 5).is_identity() and left_normal_form([], 1).is_identity()
    x = left_normal_form([-1], 3)   # s1^-1 = Δ^-1 (s1 s2)
    assert (x.inf, x.factors, x.to_braid()) == (-1, ((1, 2, 0),), [-1, -2, -1, 1, 2])
    # Δ² is central and Δ s_i Δ^-1 = s_(n-i)
    d = [1, 2, 3, 1, 2, 1]
    assert left_normal_form(d + [1] + _inv(d), 4) == left_normal_form([3], 4)
    assert left_normal_form(d + d + [2] + _inv(d + d), 4) == left_normal_form([2], 4)
    # the form has sup - inf simple factors, left-weighted, and is a set key
    y = left_normal_form([1, 2, 2, 1, -3, 2, 2], 4)
    assert y.sup - y.inf == y.canonical_length == len(y.factors)
    assert len({y, left_normal_form(y.to_braid(), 4), x}) == 2


def test_random_words_of_b6_decided_as_artin_action_decides():
    rng = random.Random(14)
    for n in (3, 4, 5, 6):
        for _ in range(30):
            u = [rng.choice((1, -1)) * rng.randint(1, n - 1) for _ in range(rng.randint(0, 12))]
            w = u + [rng.choice((1, -1)) * rng.randint(1, n - 1)] + _inv(u)
            assert left_normal_form(w, n).is_identity() is braid_is_trivial(w, n) is False
            assert left_normal_form(u + _inv(u), n).is_identity()


def test_bad_input_gives_typed_errors():
    for bad in ([0], [3], [-3], [1.5], ["1"], [True]):
        with pytest.raises(InvalidWordError, match="index 0"):
            left_normal_form(bad, 3)
    for n in (0, -1, 2.0, True, None):
        with pytest.raises(InvalidWordError, match="strands"):
            left_normal_form([], n)
    with pytest.raises(InvalidArgumentError, match="left-weighted"):
        LeftNormalForm(3, 0, ((1, 0, 2), (0, 2, 1)))    # s1 . s2: s1 s2 is simple
    with pytest.raises(InvalidArgumentError, match="identity or Δ"):
        LeftNormalForm(3, 0, ((2, 1, 0),))
    with pytest.raises(InvalidArgumentError, match="permutation"):
        LeftNormalForm(3, 0, ((0, 0, 1),))
    with pytest.raises(InvalidArgumentError, match="strands"):
        left_normal_form([1], 3) * left_normal_form([1], 4)


# -- the solver ----------------------------------------------------------------------------
@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
def test_solver_for_b_n(n):
    P = braid_group(n)
    s = BraidSolver(P)
    assert (s.kind, s.n, s.canonical, s.complete, s.method) == ("B", n, True, True, "garside")
    assert "Garside" in s.certificate["theorem"]
    assert all(s.is_identity(r) for r in P.relators)
    rng = random.Random(n)
    for _ in range(40):
        w = fg.Word([rng.choice((1, -1)) * rng.randint(1, n - 1) for _ in range(12)])
        c = s.normal_form(w)
        assert s.normal_form(c) == c and s.equal(c, w)
        assert s.is_identity(w) == braid_is_trivial(list(w), n)
        r = rng.choice(P.relators) if P.relators else fg.Word()
        k = rng.randint(0, len(w))
        assert s.normal_form(w[:k] * r * w[k:]) == c          # canonical words


@pytest.mark.parametrize("n", [3, 4, 5])
def test_solver_for_p_n_agrees_with_the_embedding(n):
    P = pure_braid_group(n)
    s = BraidSolver(P)
    assert (s.kind, s.n) == ("P", n) and "embedding" in s.certificate
    pairs = [(i, j) for i in range(1, n + 1) for j in range(i + 1, n + 1)]
    assert s.braid(fg.Word([1])) == artin_generator_braid(1, 2)
    assert all(s.is_identity(r) for r in P.relators)
    rng = random.Random(10 + n)
    g = P.n_generators
    for _ in range(40):
        w = fg.Word([rng.choice((1, -1)) * rng.randint(1, g) for _ in range(10)])
        beta = [x for y in w for x in (artin_generator_braid(*pairs[abs(y) - 1]) if y > 0
                                       else _inv(artin_generator_braid(*pairs[abs(y) - 1])))]
        assert s.braid_normal_form(w) == left_normal_form(beta, n)
        assert braid_permutation(beta, n) == tuple(range(n))     # a pure braid
        c = s.normal_form(w)
        assert s.braid_normal_form(c) == s.braid_normal_form(w)  # the combed word is w
        assert s.normal_form(c) == c
        # combed: the letters of U_2, then U_3, ...: nondecreasing column j
        columns = [pairs[abs(y) - 1][1] for y in c]
        assert columns == sorted(columns)
        r = rng.choice(P.relators)
        k = rng.randint(0, len(w))
        assert s.normal_form(w[:k] * r.inverse() * w[k:]) == c
        # Garside in B_n and Artin's combing (free groups and the relators only) agree
        v = w * fg.Word([rng.choice((1, -1)) * rng.randint(1, g)]) if rng.random() < 0.5 \
            else w[:k] * rng.choice(P.relators) * w[k:]
        assert s.equal(w, v) == (s.normal_form(v) == c)
    for _ in range(10):      # short words: Artin's action (exponential in the length) as well
        w = fg.Word([rng.choice((1, -1)) * rng.randint(1, g) for _ in range(2)])
        v = fg.Word([rng.choice((1, -1)) * rng.randint(1, g) for _ in range(2)])
        assert s.equal(w, v) == braid_is_trivial(s.braid(w) + _inv(s.braid(v)), n)


def test_solver_refuses_other_presentations():
    for text in ["<a, b | a b a = b a b a>", "<a, b, c | a b a = b a b, b c b = c b c>",
                 "<a, b | a^2>"]:
        with pytest.raises(SolverError, match="Artin"):
            BraidSolver(fg.Presentation.parse(text))
    with pytest.raises(SolverError, match="kind"):
        BraidSolver(braid_group(3), kind="Q")
    with pytest.raises(SolverError):
        BraidSolver(braid_group(4), kind="P")
    s = BraidSolver(braid_group(4))
    with pytest.raises(UnknownGeneratorError):
        s.normal_form("s4")
    with pytest.raises(InvalidWordError):
        s.is_identity(fg.Word([4]))


# -- recognition ---------------------------------------------------------------------------
def _disguise(P: fg.Presentation, seed: int) -> fg.Presentation:
    """Rename, permute and invert generators; permute, rotate and invert relators."""
    rng = random.Random(seed)
    g = P.n_generators
    perm = list(range(1, g + 1))
    rng.shuffle(perm)
    signs = [rng.choice((1, -1)) for _ in range(g)]
    rels = []
    for r in P.relators:
        w = [signs[abs(x) - 1] * perm[abs(x) - 1] * (1 if x > 0 else -1) for x in r]
        k = rng.randrange(len(w))
        w = w[k:] + w[:k]
        rels.append(fg.Word(_inv(w) if rng.random() < 0.5 else w))
    rng.shuffle(rels)
    return fg.Presentation([f"x{i}" for i in range(1, g + 1)], rels)


@pytest.mark.parametrize("kind,n", [("B", 3), ("B", 4), ("B", 5), ("P", 3), ("P", 4), ("P", 5)])
def test_recognizes_disguised_artin_presentations(kind, n):
    P = (braid_group if kind == "B" else pure_braid_group)(n)
    for seed in range(3):
        Q = _disguise(P, seed)
        r = recognize_braid_group(Q)
        assert r.name == f"{kind}{n}" and r.standard == P
        assert r.iso.source == Q and r.iso.verify().proven
        if (kind, n) == ("P", 3) and seed:
            continue                        # P3's standard form Z x F2 is slower to find
        s = fg.word_problem(Q)
        # P3 is Z x F2: standard form when its recognition ends within the budget
        expected = {"standard-form", "garside"} if (kind, n) == ("P", 3) else {"garside"}
        assert s.method in expected and s.complete is True and s.canonical is True
        assert all(s.is_identity(rel) for rel in Q.relators)


def test_recognize_names_n_at_least_4_and_keeps_old_names():
    assert fg.recognize(braid_group(4)).name == "B4"
    assert fg.recognize(pure_braid_group(5)).name == "P5"
    assert fg.recognize(_disguise(pure_braid_group(4), 7)).name == "P4"
    assert fg.recognize(braid_group(3)).name == "T(2,3)"
    assert match_braid_group(braid_group(3)) is None
    assert match_braid_group(braid_group(3), small=True)[0] == "B3"


def test_recognition_refuses_what_is_not_a_presentation():
    with pytest.raises(fg.InvalidPresentationError, match="Presentation"):
        recognize_braid_group("<a, b | a b a = b a b>")


def test_recognition_is_exact():
    """Same counts and lengths, other relators: not named."""
    P = braid_group(4)
    s1, s3 = fg.Word([1]), fg.Word([3])
    wrong = P.with_relators([P.relators[0], s1 * s3 * s1 * (s3 * s1 * s3).inverse(),
                             P.relators[2]])
    assert recognize_braid_group(wrong).name is None
    twisted = P.with_relators([P.relators[0], s1 * s3 * s1.inverse() * s3, P.relators[2]])
    assert recognize_braid_group(twisted).name is None
    Q = pure_braid_group(4)
    letters = list(Q.relators[-1])
    letters[0] = -letters[0]
    broken = Q.with_relators(list(Q.relators[:-1]) + [fg.Word(letters)])
    assert recognize_braid_group(broken).name is None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
        assert fg.word_problem(broken, budget=0.5).method != "garside"


# -- the front door ------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["B4", "P4"])
def test_front_door_makes_braid_groups_complete(name):
    s = fg.word_problem(fg.examples.get(name).presentation)
    assert s.complete is True and s.canonical is True and s.method == "garside"
    assert fg.word_problem(pure_braid_group(5), budget=1.0).complete is True


def test_front_door_through_an_isomorphism():
    P = fg.Presentation.parse("<x, y, z | y x y = x y x, x^-1 z^-1 x^-1 z x z, y z = z y>")
    s = fg.word_problem(P)
    assert isinstance(s, fg.IsomorphicSolver) and s.complete is True
    assert s.equal("x y x", "y x y") and s.equal("y z", "z y")
    assert s.equal("x y", "y x") is False and s.is_identity("x z x^-1 z^-1") is False
    assert s.normal_form("x y x y^-1") == s.normal_form("y x")


def test_catalogue_braid_groups_named_as_their_facts():
    for name in ("B4", "P4"):
        ex = fg.examples.get(name)
        assert fg.recognize(ex.presentation).name == ex.facts["isomorphism_type"] == name
    assert recognize_braid_group(fg.examples.get("B3").presentation).name == "B3"
