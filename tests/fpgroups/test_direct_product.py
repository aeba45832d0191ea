"""DirectProductSolver: the normal form of Z^m x F_k against an independent computation."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.solvers.direct_product import DirectProductSolver, direct_product_presentation
from fpgroups.proofs import Consequence, Factor
from _support.strategies import words


@pytest.mark.parametrize("m, k", [(1, 2), (2, 0), (3, 0), (2, 3), (1, 0)])
def test_standard_presentation_accepted(m, k):
    P = direct_product_presentation(m, k)
    s = DirectProductSolver(P, m)
    assert s.canonical and s.complete is True and s.method == "standard-form"


@given(words(3, 30), st.lists(st.tuples(st.integers(0, 1), st.sampled_from([1, -1]),
                                        words(3, 6)), max_size=4))
def test_relators_are_invisible(w, factors):
    P = direct_product_presentation(1, 2, ["a", "p", "q"])
    s = DirectProductSolver(P, 1)
    trivial = Consequence(tuple(Factor(i, e, g) for i, e, g in factors)).word(P)
    assert s.is_identity(trivial) is True
    assert s.normal_form(w * trivial) == s.normal_form(w)


@given(words(3, 30), words(3, 30))
def test_normal_form_is_the_pair(u, v):
    """Equal iff same a-exponent and same free part: the direct-product structure."""
    P = direct_product_presentation(1, 2, ["a", "p", "q"])
    s = DirectProductSolver(P, 1)

    def pair(w):
        return w.exponent_sum(1), fg.Word([x for x in w if abs(x) != 1])

    assert s.equal(u, v) is (pair(u) == pair(v))
    nf = s.normal_form(u)
    assert pair(nf) == pair(u)
    assert s.normal_form(nf) == nf


def test_wrong_presentation_refused():
    with pytest.raises(fg.SolverError, match="standard presentation"):
        DirectProductSolver(fg.Presentation.parse("<a, b | [a, b]^2>"), 1)
    with pytest.raises(fg.SolverError):
        DirectProductSolver(fg.Presentation.parse("<a, p, q | [a, p]>"), 1)
    with pytest.raises(fg.SolverError):
        DirectProductSolver(direct_product_presentation(1, 2), 4)
