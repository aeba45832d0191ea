"""Presentation: parsing, printing, symmetrization, immutability, bad input."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import (InvalidPresentationError, InvalidWordError, ParseError, Presentation,
                      UnknownGeneratorError, Word)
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


# -- inputs that expand (issue 13.11-12): bounded before they are built ----------------------
@pytest.mark.parametrize("text", [
    "<a | a^100000000>", "<a, b | (((a b^2)^1000)^1000)^1000>", "<a | a^99999999999>",
    "<a, b | [a" + ", b" * 31 + "]>", "<a, b | (a b)^6000000>",
])
def test_texts_that_expand_past_the_limit_are_refused_before_they_are_built(text):
    with pytest.raises(fg.WordTooLongError) as info:
        fg.Presentation.parse(text)
    assert info.value.length > 10**7 and isinstance(info.value, fg.ParseError)


def test_exponents_cancel_without_being_expanded():
    P = fg.Presentation.parse("<a, b | a^1000000000 a^-1000000000 b, "
                              "(b a b^-1)^1000000000 b a^-1000000000 b^-1 a>")
    assert P.relators == (P.word("b"), P.word("a"))
    assert len(fg.Presentation.parse("<a | a^9999999>").relators[0]) == 9_999_999


def test_the_length_limit_is_a_parameter():
    with pytest.raises(fg.WordTooLongError, match="limit of 10"):
        fg.Presentation.parse("<a | a^11>", max_word_length=10)
    assert len(fg.Presentation.parse("<a | a^10>", max_word_length=10).relators[0]) == 10


def test_word_powers_are_bounded():
    with pytest.raises(fg.WordTooLongError):
        fg.Word([1, 2]) ** 10**12
    assert len(fg.Word([1, 2]) ** 1000) == 2000


def test_deep_nesting_is_a_typed_error_not_a_recursion_error():
    for opener, closer in (("(", ")"), ("[a, ", "]")):
        deep = "<a | " + opener * 1000 + "a" + closer * 1000 + ">"
        with pytest.raises(fg.NestingTooDeepError):
            fg.Presentation.parse(deep)
    assert fg.Presentation.parse("<a | " + "(" * 150 + "a" + ")" * 150 + ">").relators[0] \
        == fg.Word([1])


def test_many_generators_parse_in_linear_time():
    import time
    names = ", ".join(f"x{i}" for i in range(20_000))
    t = time.perf_counter()
    assert fg.Presentation.parse(f"<{names}>").n_generators == 20_000
    assert time.perf_counter() - t < 5.0       # was 8 s: a list membership test per name
    with pytest.raises(fg.ParseError, match="listed twice"):
        fg.Presentation.parse("<a, b, a>")


@pytest.mark.parametrize("n", [-1, 10**9, 2.5, True, "3"])
def test_free_group_rank_is_checked(n):
    with pytest.raises(fg.InvalidPresentationError):
        fg.Presentation.free(n)
