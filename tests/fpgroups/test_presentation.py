"""Presentation: parsing, printing, symmetrization, immutability, bad input."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import InvalidPresentationError, InvalidWordError, ParseError, Presentation, UnknownGeneratorError, Word
from _support.strategies import presentations, words

ROBOTS = fg.examples.ROBOTS3


def test_design_api():
    P = Presentation.parse(ROBOTS)
    assert P.generators == ("a", "b", "c", "d")
    assert all(isinstance(r, Word) for r in P.relators)
    w = P.word("a c^-1 d")
    assert w == P.word([1, -3, 4])
    assert P.format(w) == "a c^-1 d"
    assert str(P) == ROBOTS


@pytest.mark.parametrize("text, generators, relators", [
    ("<a, b | a^2, b^3, (a b)^5>", ("a", "b"), [[1, 1], [2, 2, 2], [1, 2] * 5]),
    ("<x, y | x y x = y x y>", ("x", "y"), [[1, 2, 1, -2, -1, -2]]),
    ("<x,y|xyx=yxy>", ("x", "y"), [[1, 2, 1, -2, -1, -2]]),
    ("<a, b | [a, b]>", ("a", "b"), [[-1, -2, 1, 2]]),
    ("<a, b, c | [a, b, c]>", ("a", "b", "c"),
     [Word([-1, -2, 1, 2]).commutator(Word([3])).letters]),
    ("<a, b | a*b*a^-1*b^-1>", ("a", "b"), [[1, 2, -1, -2]]),
    ("<a, b | abAB>", ("a", "b"), [[1, 2, -1, -2]]),
    ("<a, b | [a,b][a,b]^-1 a>", ("a", "b"), [[1]]),
    ("<u12, u13p, x_1 | u12 u13p^-1 x_1^2>", ("u12", "u13p", "x_1"), [[1, -2, 3, 3]]),
    ("<u13+, u13-, u23 | u13+ u13-^-1 u23>", ("u13+", "u13-", "u23"), [[1, -2, 3]]),
    ("<a, b | a^b = a^-1>", ("a", "b"), [[-2, 1, 2, 1]]),
    ("<a | a^+3>", ("a",), [[1, 1, 1]]),
    ("<a, b | (a b^-1)^-2>", ("a", "b"), [[2, -1, 2, -1]]),
    ("<a | a^2 = 1>", ("a",), [[1, 1]]),
    ("<a, b>", ("a", "b"), []),
    ("< | >", (), []),
    ("<a, b | Comm(a, b)>", ("a", "b"), [[-1, -2, 1, 2]]),
])
def test_parse_forms(text, generators, relators):
    P = Presentation.parse(text)
    assert P.generators == generators
    assert P.relators == tuple(Word(r) for r in relators)


def test_relations_and_relators_agree():
    assert Presentation.parse("<a, b | a b = b a>").relators == \
        Presentation.parse("<a, b | a b a^-1 b^-1>").relators


def test_declared_name_wins_over_splitting():
    P = Presentation.parse("<a, b, ab | ab>")
    assert P.relators == (Word([3]),)
    Q = Presentation.parse("<a, A | A>")  # an upper-case generator is itself, not a^-1
    assert Q.relators == (Word([2]),)


@given(presentations())
def test_parse_format_round_trip(P):
    Q = Presentation.parse(str(P))
    assert Q == P
    for r in P.relators:
        assert P.word(P.format(r)) == r


@given(presentations(), st.data())
def test_word_format_round_trip(P, data):
    w = data.draw(words(P.n_generators, 30))
    assert P.word(P.format(w)) == w


def test_format_styles():
    P = Presentation.parse("<a, b>")
    assert P.format([]) == "1"
    assert P.format([1, 1, 1, -2, -2]) == "a^3 b^-2"
    assert P.format([1, -2], style="gap") == "a*b^-1"
    assert P.format([], style="kbmag") == "IdWord"


def test_symmetrized_relators():
    P = Presentation.parse("<a, b | a b a^-1 b^-1, b a b^-1 a^-1, a^2 a^-2, (a b)^2>")
    sym = P.symmetrized_relators()
    assert len(sym) == len(set(sym))
    # [a,b] and its inverse-like twin give the same 8 words; (ab)^2 gives ab ab, ba ba and inverses
    assert len(sym) == 8 + 4
    for r in sym:
        assert r and r.is_cyclically_reduced()
    closed = set(sym)
    for r in sym:
        assert r.inverse() in closed
        assert r[1:] * r[:1] in closed
    assert P.symmetrized_relators() is sym  # computed once


def test_symmetrized_cyclically_reduces():
    P = Presentation.parse("<a, b | b a^3 b^-1>")
    assert set(P.symmetrized_relators()) == {Word([1, 1, 1]), Word([-1, -1, -1])}


def test_immutable():
    P = Presentation.parse("<a | a^2>")
    with pytest.raises(AttributeError):
        P.generators = ("b",)
    with pytest.raises(AttributeError):
        P._relators = ()
    with pytest.raises(AttributeError):
        del P._name
    assert hash(P) == hash(Presentation.parse("<a | a^2>"))


def test_dict_round_trip_and_groups_json(groups_json):
    for entry in groups_json:
        P = Presentation.from_dict(entry)
        assert P.generators == tuple(entry["generators"])
        assert len(P.relators) == len(entry["relators"])
        assert Presentation.from_dict(P.to_dict()) == P


def test_groups_json_uppercase_inverse():
    P = Presentation.from_dict({"generators": ["a", "b"], "relators": ["aBAb"]})
    assert P.relators == (Word([1, -2, -1, 2]),)


# -- bad input ------------------------------------------------------------------------------
@pytest.mark.parametrize("text, token, position", [
    ("<a, b | a c>", "c", 10),
    ("<a, b | a b", "", 11),
    ("a, b | a", "a", 0),
    ("<a, b | a^>", ">", 10),
    ("<a, b | (a b>", ">", 12),
    ("<a, b | a, , b>", ",", 11),
    ("<a, a | a>", "a", 4),
    ("<a, b | a # b>", "#", 10),
    ("<a, b | a^x>", "x", 10),
    ("<a, b | [a]>", "]", 10),
    ("<a, b | a = b = a>", "=", 14),
    ("<a, b | 2>", "2", 8),
    ("<a, b | a> b", "b", 11),
    ("<a, b | a b^-c>", "c", 13),
    ("<a b | a>", "b", 3),
])
def test_parse_errors_name_position_and_token(text, token, position):
    with pytest.raises(ParseError) as info:
        Presentation.parse(text)
    err = info.value
    assert err.token == token
    assert err.position == position
    assert "position" in str(err)


def test_unknown_generator_is_named():
    with pytest.raises(UnknownGeneratorError) as info:
        Presentation.parse("<u12, u13 | u12 u14>")
    assert info.value.name == "u14"
    assert "u12, u13" in str(info.value)
    with pytest.raises(UnknownGeneratorError):
        Presentation.parse("<a, b | a2>")


def test_bad_words():
    P = Presentation.parse("<a, b>")
    with pytest.raises(InvalidWordError):
        P.word([1, 3])
    with pytest.raises(InvalidWordError):
        P.word([0])
    with pytest.raises(UnknownGeneratorError):
        P.word("a z")
    with pytest.raises(ParseError):
        P.word("a = b")


@pytest.mark.parametrize("generators, relators", [
    (["a", "a"], []),
    (["a", "1b"], []),
    (["a b"], []),
    ("ab", []),
    (["a"], [[1, 2]]),
    (["a"], [[0]]),
])
def test_invalid_presentations(generators, relators):
    with pytest.raises(InvalidPresentationError):
        Presentation(generators, relators)


def test_nothing_half_parsed():
    with pytest.raises(ParseError):
        Presentation.parse("<a, b | a^2, b^3, (a b>")
    with pytest.raises(ParseError):
        Presentation.parse(123)


def test_errors_share_one_root():
    for exc in (ParseError, UnknownGeneratorError, InvalidWordError, InvalidPresentationError,
                fg.VerificationError, fg.TietzeError, fg.HomomorphismError, fg.SolverError):
        assert issubclass(exc, fg.FPGroupsError)
