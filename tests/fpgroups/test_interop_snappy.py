"""SnapPy's fundamental_group() text: parsing, writing, invariants against the knot tables."""

from __future__ import annotations

import json
import warnings

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.errors import ParseError, UnknownGeneratorError
from fpgroups.interop.snappy import from_snappy, snappy_word, to_snappy
from _support.strategies import words

# SnapPy 3.x, Manifold('m004').fundamental_group() (the figure-eight knot complement),
# with its meridian() and longitude()
M004 = "Generators:\n   a,b\nRelators:\n   aaabABBAb\n"
M004_MERIDIAN, M004_LONGITUDE = "ab", "aBAbABab"


class FakeGroup:
    """Duck-typed stand-in for snappy's FundamentalGroup (the same methods)."""

    def generators(self):
        return ["a", "b"]

    def relators(self):
        return ["aaabABBAb"]


def test_m004_reads_as_the_figure_eight_group(shared_data):
    P = from_snappy(M004)
    assert P.generators == ("a", "b")
    assert P.format(P.relators[0]) == "a^3 b a^-1 b^-2 a^-1 b"
    expected = json.loads((shared_data / "knots" / "invariants.json").read_text())["curves"]
    ref = expected["4_1"]
    assert fg.abelian_invariants(P) == (0,)
    assert str(fg.alexander_polynomial(P)) == ref["alexander_polynomial"]
    for G, counts in ref["homomorphisms"].items():
        c = fg.count_homomorphisms(P, G)
        assert (c.homs, c.epis) == (counts["homs"], counts["epis"]), G


def test_m004_peripheral_curves_commute():
    # meridian and longitude span the peripheral Z^2 (Dehn's True answers are proofs)
    P = from_snappy(M004)
    m, lon = snappy_word(P, M004_MERIDIAN), snappy_word(P, M004_LONGITUDE)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = fg.word_problem(P, budget=1.0)
    assert s.is_identity(m.commutator(lon)) is True
    assert m.exponent_sums(2) == (1, 1) and lon.exponent_sums(2) == (0, 0)


def test_object_with_methods_equals_text():
    assert from_snappy(FakeGroup()) == from_snappy(M004)


def test_free_group_and_several_relators():
    assert from_snappy("Generators:\n   a,b,c\nRelators:\n") == \
        fg.Presentation.parse("<a, b, c | >")
    P = from_snappy("Generators:\n   a,b\nRelators:\n   aaabABBAb\n   ababababababaBAbAB\n")
    assert len(P.relators) == 2


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 5).flatmap(lambda n: st.tuples(
    st.just(n), st.lists(words(n, 12).filter(bool), max_size=4))))
def test_round_trip(data):
    n, rels = data
    P = fg.Presentation(list("abcde"[:n]), rels)
    assert from_snappy(to_snappy(P)) == P


def test_bad_input_is_typed():
    with pytest.raises(UnknownGeneratorError) as e:
        from_snappy("Generators:\n   a,b\nRelators:\n   abcB\n")
    assert e.value.token == "c" and e.value.position == 2
    with pytest.raises(ParseError, match="Relators"):
        from_snappy("Generators:\n   a,b\n")
    with pytest.raises(ParseError, match="Generators"):
        from_snappy("Relators:\n   ab\n")
    with pytest.raises(ParseError, match="one lower-case letter") as e:
        from_snappy("Generators:\n   a,xy\nRelators:\n   a\n")
    assert e.value.token == "xy"
    with pytest.raises(ParseError, match="twice"):
        from_snappy("Generators:\n   a,a\nRelators:\n")
    with pytest.raises(ParseError, match="one-letter"):
        to_snappy(fg.Presentation.parse("<u12, u13 | u12 u13>"))
    with pytest.raises(ParseError, match="FundamentalGroup"):
        from_snappy(42)
