"""The property-testing kit ``fpgroups.testing``.

Every strategy keeps its contract, and each assertion passes only on a proof and fails
with a message that says why.
"""

from __future__ import annotations

import importlib
import sys

import pytest
from hypothesis import find, given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import examples, tietze
from fpgroups import testing as fg_testing
from fpgroups.homomorphism import Homomorphism, Isomorphism
from fpgroups.proofs import lift_generator_proofs

SMALL = fg_testing.presentations(max_generators=4)


# -- strategies ------------------------------------------------------------------------------
@settings(max_examples=30, deadline=None)
@given(st.data())
def test_words_are_reduced_words_of_the_presentation(data):
    P = data.draw(SMALL)
    w = data.draw(fg_testing.words(P, max_length=10))
    assert isinstance(w, fg.Word) and len(w) <= 10
    assert all(1 <= abs(x) <= P.n_generators for x in w)
    assert w == fg.Word(list(w))  # freely reduced


def test_words_of_a_rank_zero_group_are_empty():
    assert find(fg_testing.words(0), lambda w: True) == fg.Word()


def test_presentations_come_from_the_catalogue_and_the_families():
    known = set(e.presentation for e in examples.catalogue().values())
    families = {examples.braid_group(4), examples.torus_knot_group(2, 5),
                examples.cyclic_group(7), examples.dihedral_group(3)}
    for P in families:
        assert find(fg_testing.presentations(), lambda Q, P=P: Q == P) == P
    assert find(fg_testing.presentations(families=False),
                lambda Q: Q.n_generators == 3) in known


@settings(max_examples=30, deadline=None)
@given(fg_testing.presentations(finite=True))
def test_finite_option_draws_finite_catalogue_groups(P):
    assert examples.get(P.name).facts["order"] != "infinite"


def test_presentations_refuse_options_that_leave_nothing():
    with pytest.raises(fg.FPGroupsError, match="no presentation"):
        fg_testing.presentations(catalogue=False, families=False)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_tietze_chains_verify_by_explicit_proofs(data):
    P = data.draw(SMALL)
    Q, iso = data.draw(fg_testing.tietze_chains(P, max_moves=6))
    assert iso.source == P and iso.target == Q
    record = iso.verify()
    assert record.proven and record.methods() == ["explicit proof"]
    assert all(r.proven for r in iso.replay())
    assert fg.abelian_invariants(Q) == fg.abelian_invariants(P)
    w = data.draw(fg_testing.words(P, 8))
    # round trip through Q is the identity in P, with a proof from the isomorphism
    back = iso.inverse(iso(w))
    proof = lift_generator_proofs(w, lambda v: iso.inverse(iso(v)), iso.proofs[2])
    assert proof.proves(P, w.inverse() * back)


def test_tietze_chains_change_the_presentation():
    P = examples.get("robots3").presentation
    chains = fg_testing.tietze_chains(P, max_moves=4)
    fewer = find(chains, lambda c: c[0].n_generators < P.n_generators)
    more = find(chains, lambda c: c[0].n_generators > P.n_generators)
    longer = find(chains, lambda c: len(c[0].relators) > len(P.relators))
    for Q, iso in (fewer, more, longer):
        assert iso.target == Q != P and iso.verify().proven


@settings(max_examples=10, deadline=None)
@given(fg_testing.tietze_chains(fg_testing.presentations(max_generators=3), min_moves=3,
                                max_moves=3))
def test_tietze_chains_accept_a_strategy_of_presentations(chain):
    Q, iso = chain
    assert len(iso.steps) >= 3 and iso.verify().proven


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_trivial_words_are_proven_trivial(data):
    P = data.draw(SMALL)
    w, proof = data.draw(fg_testing.trivial_words(P, max_factors=4))
    assert isinstance(proof, fg.Consequence) and len(proof) <= 4
    assert proof.proves(P, w)
    if not P.relators:
        assert not w


@settings(max_examples=15, deadline=None)
@given(fg_testing.trivial_words(examples.get("Z2").presentation))
def test_trivial_words_are_trivial_for_a_complete_solver(wp):
    w, _ = wp
    assert fg.word_problem(examples.get("Z2").presentation).is_identity(w) is True


@settings(max_examples=30, deadline=None)
@given(fg_testing.random_presentations(max_generators=3, max_relators=3, max_length=6))
def test_random_presentations_round_trip_through_text(P):
    assert 1 <= P.n_generators <= 3 and len(P.relators) <= 3
    assert fg.Presentation.parse(str(P)) == P


# -- assert_isomorphic -------------------------------------------------------------------------
@settings(max_examples=20, deadline=None)
@given(fg_testing.tietze_chains(SMALL, max_moves=4))
def test_assert_isomorphic_accepts_a_chain_with_its_isomorphism(chain):
    Q, iso = chain
    assert fg_testing.assert_isomorphic(iso.source, Q, iso) is iso


def test_assert_isomorphic_finds_an_isomorphism():
    P, Q = examples.get("trefoil").presentation, examples.get("trefoil_torus").presentation
    iso = fg_testing.assert_isomorphic(P, Q)
    assert iso.source == P and iso.target == Q and iso.verify().proven
    R, _ = tietze.add_generator(P, "z", "x y")
    assert fg_testing.assert_isomorphic(P, R).target == R


def test_assert_isomorphic_rejects_an_isomorphism_between_other_presentations():
    P = examples.get("Z2").presentation
    Q, iso = tietze.add_generator(P, "c", "a b")
    with pytest.raises(AssertionError, match="ends at .* not at Q"):
        fg_testing.assert_isomorphic(P, P, iso)
    with pytest.raises(AssertionError, match="starts at .* not at P"):
        fg_testing.assert_isomorphic(Q, Q, iso)
    with pytest.raises(AssertionError, match="must be an fpgroups.Isomorphism"):
        fg_testing.assert_isomorphic(P, Q, "not an isomorphism")


def test_assert_isomorphic_rejects_a_wrong_isomorphism():
    P = examples.get("F2").presentation
    square = Homomorphism(P, P, ["a^2", "b"])
    with pytest.raises(AssertionError, match="does not verify: .*round trip"):
        fg_testing.assert_isomorphic(P, P, Isomorphism(square, square))


def test_assert_isomorphic_says_when_an_invariant_separates():
    Z2, F2 = examples.get("Z2").presentation, examples.get("F2").presentation
    with pytest.raises(AssertionError, match="shown by an invariant: homomorphisms to S3"):
        fg_testing.assert_isomorphic(Z2, F2)
    with pytest.raises(AssertionError, match="shown by an invariant: abelian invariants"):
        fg_testing.assert_isomorphic(Z2, examples.get("F3").presentation)


def test_assert_isomorphic_says_undecided_distinctly():
    # B4 and a copy in the generators s1 s2, s2, s3: found after seconds, not in no time
    H = examples.get("B4").presentation
    K = fg.Presentation.parse("<x, y, z | x x y^-1 = y x, y z y = z y z, x y^-1 z = z x y^-1>")
    with pytest.raises(AssertionError) as info:
        fg_testing.assert_isomorphic(H, K, max_seconds=0)
    message = str(info.value)
    assert message.startswith("not shown isomorphic (undecided, not shown different)")
    assert "max_seconds=0" in message


# -- assert_same_element -----------------------------------------------------------------------
def test_assert_same_element_passes_on_proof():
    P = examples.get("robots3").presentation
    assert fg_testing.assert_same_element(P, "d a c d^-1", "a c") == "standard-form"
    assert fg_testing.assert_same_element(P, "a a^-1 b", "b") == "free reduction"


@settings(max_examples=15, deadline=None)
@given(st.data())
def test_assert_same_element_on_trivial_words(data):
    P = examples.get("ZxF2").presentation
    u = data.draw(fg_testing.words(P, 8))
    w, _ = data.draw(fg_testing.trivial_words(P))
    fg_testing.assert_same_element(P, u * w, u)


def test_assert_same_element_says_different_with_normal_forms():
    P = examples.get("Z2").presentation
    with pytest.raises(AssertionError) as info:
        fg_testing.assert_same_element(P, "b a b", "a")
    message = str(info.value)
    assert message.startswith("different: b a b (normal form ")
    assert "and a (normal form a)" in message and "standard-form" in message


def test_assert_same_element_says_undecided_for_an_incomplete_solver():
    P = examples.get("Z2").presentation
    with pytest.raises(AssertionError, match=r"^undecided: a\^2 b\^2 \(normal form a\^2 b\^2\)"
                                             r" and b\^2 a\^2 .*complete=None"):
        fg_testing.assert_same_element(P, "a^2 b^2", "b^2 a^2", solver=fg.DehnSolver(P))


def test_assert_same_element_refuses_a_solver_for_another_presentation():
    P, Q = examples.get("Z2").presentation, examples.get("F2").presentation
    with pytest.raises(AssertionError, match="undecided: no word-problem solver"):
        fg_testing.assert_same_element(P, "a b", "b a", solver=fg.FreeSolver(Q))


# -- the extra ---------------------------------------------------------------------------------
def test_missing_hypothesis_names_the_test_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "hypothesis", None)
    monkeypatch.delitem(sys.modules, "fpgroups.testing")
    try:
        with pytest.raises(fg.MissingExtraError) as info:
            importlib.import_module("fpgroups.testing")
        assert info.value.extra == "test" and info.value.package == "hypothesis"
    finally:
        monkeypatch.undo()
        sys.modules["fpgroups.testing"] = fg_testing
