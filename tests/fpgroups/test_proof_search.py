"""search_proof: explicit proofs of triviality by relator substitutions (checked)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

import fpgroups as fg
from fpgroups import Word
from fpgroups.dehn.proof_search import search_proof
from fpgroups.errors import InvalidArgumentError
from fpgroups.proofs import Consequence, Factor

Z2 = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
BS = fg.Presentation.parse("<a, b | a b^2 a^-1 b^-3>")      # not small cancellation


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 0), st.sampled_from([1, -1]),
                          st.lists(st.sampled_from([1, -1, 2, -2]), max_size=3)),
                min_size=1, max_size=2))
def test_products_of_conjugates_are_proven(factors):
    for P in (Z2, BS):
        w = Consequence(tuple(Factor(i, e, Word(g)) for i, e, g in factors)).word(P)
        proof = search_proof(P, w, max_seconds=2.0)
        assert proof is None or proof.proves(P, w)
        if P is Z2:       # Z^2: the search always succeeds on these short words
            assert proof is not None


def test_nontrivial_words_get_no_proof_and_budgets_are_checked():
    assert search_proof(Z2, Z2.word("a"), max_nodes=500) is None
    assert search_proof(Z2, Word()) == Consequence(())
    for bad in (0, -1.0, float("nan"), True):
        with pytest.raises(InvalidArgumentError):
            search_proof(Z2, "a b", max_seconds=bad)
        with pytest.raises(InvalidArgumentError):
            search_proof(Z2, "a b", max_nodes=bad)
    with pytest.raises(fg.errors.UnknownGeneratorError):
        search_proof(Z2, "a c")
