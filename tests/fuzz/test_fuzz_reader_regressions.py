"""Regression tests for the reader defects the fuzzers found (issue 13, items 11-13).

Each case failed before its fix with a builtin exception (``TypeError``, ``AttributeError``,
``ValueError``) or was silently accepted; now it raises the typed error named here.
"""

from __future__ import annotations

import pytest

import fpgroups as fg
from fpgroups import Presentation, Word
from fpgroups.interop import from_gap, from_snappy, from_sympy


class _Group:
    """A FundamentalGroup look-alike whose methods return the given values."""

    def __init__(self, generators, relators):
        self._g, self._r = generators, relators

    def generators(self):
        return self._g

    def relators(self):
        return self._r


class _FakeFp:
    """Has a ``free_group`` attribute but is no sympy FpGroup."""

    free_group = 5
    relators = ()


class _FakeFree:
    """Has ``symbols`` but is no sympy FreeGroup."""

    symbols = 5


@pytest.mark.parametrize("call, error, says", [
    # Presentation(...) with odd arguments: TypeError before (issue 13 item 13)
    (lambda: Presentation(None), fg.InvalidPresentationError, "generators"),
    (lambda: Presentation(5), fg.InvalidPresentationError, "generators"),
    (lambda: Presentation(["a"], None), fg.InvalidPresentationError, "relators"),
    (lambda: Presentation(["a"], 5), fg.InvalidPresentationError, "relators"),
    # silently accepted before: a dict's keys or a set's (run-dependent) order as generators
    (lambda: Presentation({"a": 1}), fg.InvalidPresentationError, "dict"),
    (lambda: Presentation({"a", "b"}), fg.InvalidPresentationError, "set"),
    (lambda: Presentation(b"ab"), fg.InvalidPresentationError, "bytes"),
    # a string of relators was read character by character ('^' then failed to parse)
    (lambda: Presentation(["a"], "a^2"), fg.InvalidPresentationError, "relators"),
    (lambda: Presentation(["a"], name=5), fg.InvalidPresentationError, "name"),
    # from_dict: TypeError before
    (lambda: Presentation.from_dict({"generators": None}), fg.InvalidPresentationError,
     "generators"),
    (lambda: Presentation.from_dict({"generators": ["a"], "relators": None}),
     fg.InvalidPresentationError, "relators"),
    (lambda: Presentation.from_dict({"generators": ["a"], "relators": 5}),
     fg.InvalidPresentationError, "relators"),
    # Word(bytes) was silently Word([97, 98])
    (lambda: Word(b"ab"), fg.InvalidWordError, "bytes"),
    (lambda: Presentation.free(2).word(bytearray(b"a")), fg.InvalidWordError, "bytearray"),
    # exponents past Python's 4300-digit int conversion limit: ValueError before
    (lambda: Presentation.parse("<a | a^" + "9" * 5000 + ">"), fg.ParseError, "digits"),
    (lambda: Presentation.parse("<a | a^-" + "9" * 5000 + ">"), fg.ParseError, "digits"),
    (lambda: Presentation.free(1).word("a^" + "1" * 4400), fg.ParseError, "digits"),
    # non-ASCII decimal digits were read as numbers (a^٣ was a^3)
    (lambda: Presentation.parse("<a | a^\u0663>"), fg.ParseError, "unexpected character"),
    # GAP: huge indices and counts (ValueError), a superscript count (ValueError)
    (lambda: from_gap('F := FreeGroup("a");; G := F / [ F.' + "9" * 5000 + " ];;"),
     fg.ParseError, "generators"),
    (lambda: from_gap('F := FreeGroup("a");; x := F.' + "9" * 5000 + ";;"), fg.ParseError,
     "not a generator"),
    (lambda: from_gap("F := FreeGroup(" + "9" * 5000 + ");;"), fg.ParseError, "MAX_GENERATORS"),
    (lambda: from_gap("F := FreeGroup(" + "9" * 5000 + ', "x");;'), fg.ParseError,
     "MAX_GENERATORS"),
    (lambda: from_gap("F := FreeGroup(\u00b2);;"), fg.ParseError, "FreeGroup arguments"),
    # from_snappy on objects whose methods give odd values: TypeError before
    (lambda: from_snappy(_Group(5, [])), fg.ParseError, "generators()"),
    (lambda: from_snappy(_Group(["a"], None)), fg.ParseError, "relators()"),
    (lambda: from_snappy(_Group([1], [])), fg.ParseError, "strings"),
    (lambda: from_snappy(_Group("a", [])), fg.ParseError, "generators()"),
    # from_sympy on odd objects: AttributeError / TypeError before (issue 13 item 13)
    (lambda: from_sympy(_FakeFp()), fg.InvalidPresentationError, "_FakeFp"),
    (lambda: from_sympy(_FakeFree()), fg.InvalidPresentationError, "_FakeFree"),
    (lambda: from_sympy(None), fg.InvalidPresentationError, "NoneType"),
])
def test_odd_reader_input_raises_typed_error(call, error, says):
    with pytest.raises(error) as info:
        call()
    assert says in str(info.value)


def test_from_gap_none_is_typed():
    """Issue 13 item 13 names ``from_gap(None)``: a ParseError naming the type."""
    with pytest.raises(fg.ParseError, match="NoneType"):
        from_gap(None)


def test_sympy_round_trip_still_reads_real_groups():
    """The stricter type check keeps reading sympy's own groups (sympy is a base dependency)."""
    P = Presentation.parse("<a, b | a^2, b^3, (a b)^2>")
    assert from_sympy(P.to_sympy()) == P
    F = Presentation.free(2).to_sympy()
    assert from_sympy(F) == Presentation(["a", "b"])


def test_valid_inputs_still_read():
    """Tuples, lists, generators and Mappings keep working."""
    assert Presentation(("a", "b"), ["a b"]) == Presentation(["a", "b"], ("a b",))
    assert Presentation(iter(["a"]), (r for r in [[1, 1]])).relators == (Word([1, 1]),)
    assert Presentation.from_dict({"generators": ["a"]}) == Presentation(["a"])
    assert Presentation.parse("<a | a^" + "9" * 500 + " a^-" + "9" * 500 + ">").relators \
        == (Word(),)
    assert from_gap('F := FreeGroup(3, "x");; G := F / [ F.3^2 ];;') == \
        Presentation.parse("<x1, x2, x3 | x3^2>")


def test_snappy_round_trip_keeps_a_trivial_relator():
    """to_snappy wrote a blank line for a trivial relator, which from_snappy then dropped."""
    P = Presentation([], [[]])
    assert from_snappy(fg.interop.to_snappy(P)) == P
    Q = Presentation(["a"], [[1, 1], []])
    assert from_snappy(fg.interop.to_snappy(Q)) == Q


@pytest.mark.parametrize("tail, error", [(" ]", fg.ParseError), (" c", fg.UnknownGeneratorError)])
def test_syntax_error_is_found_before_any_expansion(monkeypatch, tail, error):
    """A syntax error or unknown name after a subterm of 4 million letters is reported
    without building it (found by the fuzzer: 2-3 s of CPU before the ParseError)."""
    from fpgroups import _parsing

    longest = [0]
    real_extend = _parsing._Runs.extend

    def spy(self, other):
        out = real_extend(self, other)
        longest[0] = max(longest[0], out.length)
        return out

    monkeypatch.setattr(_parsing._Runs, "extend", spy)
    text = "[" * 21 + "a b, b]" + ", b]" * 20 + tail
    with pytest.raises(error):
        Presentation.free(2).word(text)
    with pytest.raises(error):
        Presentation.parse("<a, b | a^2, " + text + ">")
    assert longest[0] <= 2
