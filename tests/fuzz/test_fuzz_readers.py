"""Fuzzers over every reader: only ``FPGroupsError`` subclasses escape, within caps.

Targets: ``Presentation.parse``, ``Presentation.word``, the ``Presentation`` constructor,
``Presentation.from_dict``, ``Word``, ``from_gap``, ``from_snappy``, ``from_sympy`` and the
command line's text loader ``fpgroups.cli.load_presentation`` (text forms; ``@file`` is the
CLI suite's). Inputs are generated from grammars (names, powers with huge exponents,
nesting, commutators, GAP statements, SnapPy text), mutated, and raw (text, bytes, odd
Python objects). Every call goes through :func:`_fuzzkit.guarded` (typed errors only, at
most 1 s CPU and 200 MB per example). The ``ci`` profile is derandomized (a fixed seed);
``HYPOTHESIS_PROFILE=thorough`` explores more (:data:`SCALE` multiplies the examples).
"""

from __future__ import annotations

import pytest
from hypothesis import Phase, given, settings
from hypothesis import strategies as st

import fpgroups as fg
from _fuzzkit import guarded
from fpgroups import Presentation, Word
from fpgroups._parsing import parse_word_text
from fpgroups.cli import load_presentation
from fpgroups.interop import from_gap, from_snappy, from_sympy, to_snappy

#: examples per target relative to the profile's max_examples (60 in ci, 1000 thorough)
SCALE = 2


def _examples(k: float = 1.0):
    # no explain phase: it traces every line, which would make the time cap meaningless
    return settings(max_examples=int(settings.default.max_examples * SCALE * k),
                    phases=[p for p in Phase if p is not Phase.explain])


# -- grammar: names, exponents, words ------------------------------------------------------
GENS = ("a", "b", "x1", "u13+")
names = st.one_of(
    st.sampled_from(GENS + ("ab", "abAB", "A", "B", "c", "Comm", "x", "u13", "u13-", "_")),
    st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,6}[+-]?", fullmatch=True),
    st.text("aAbB", min_size=1, max_size=40),
)
exponents = st.one_of(
    st.integers(-12, 12).map(str),
    st.integers(10**7, 10**40).map(str),                 # huge: refused unless they cancel
    st.integers(-(10**40), -(10**7)).map(lambda n: str(n)),
    st.sampled_from([499, 501, 4300, 4301, 6000]).map(lambda n: "9" * n),  # int-digit limits
    st.sampled_from(["", "+", "-", "+-3", "0", "00", "\u0663", "\u00b2", "1.5", "1e9"]),
)


def _join(parts, seps):
    out = parts[0]
    for p, s in zip(parts[1:], seps, strict=False):
        out += s + p
    return out


@st.composite
def products(draw, inner):
    parts = draw(st.lists(inner, min_size=1, max_size=4))
    seps = draw(st.lists(st.sampled_from([" ", "*", " * ", "", "  "]), min_size=len(parts),
                         max_size=len(parts)))
    return _join(parts, seps)


def _extend(inner):
    return st.one_of(
        products(inner),
        st.tuples(inner, exponents).map(lambda t: f"({t[0]})^{t[1]}"),
        st.tuples(inner, exponents).map(lambda t: f"{t[0]}^{t[1]}"),
        st.tuples(inner, inner).map(lambda t: f"{t[0]}^({t[1]})"),      # conjugate
        st.lists(inner, min_size=1, max_size=5).map(lambda xs: "[" + ", ".join(xs) + "]"),
        st.tuples(inner, inner).map(lambda t: f"Comm({t[0]}, {t[1]})"),
        st.tuples(inner, exponents).map(lambda t: f"{t[0]}^{t[1]} {t[0]}^-{t[1]}"),
    )


words_text = st.recursive(st.one_of(names, st.just("1")), _extend, max_leaves=12)


@st.composite
def deep(draw):
    """Nesting around the parser's limit (200) and far past it."""
    depth = draw(st.one_of(st.integers(1, 210), st.sampled_from([300, 1000, 3000])))
    kind = draw(st.sampled_from(["paren", "comm", "conj", "power"]))
    core = draw(st.sampled_from(["a", "a b", "b^-1"]))
    if kind == "paren":
        return "(" * depth + core + ")" * depth
    if kind == "comm":
        # a left-normed commutator doubles per level: depths 12..23 are legal words of
        # 10^4..10^7 letters that cost seconds to build (linear in the letters, under the
        # max_word_length bound); depth 24 and more is refused before it is built
        depth = depth if depth < 12 or depth > 23 else 11
        return "[" * depth + core + ", b]" * depth
    if kind == "conj":
        return core + "^a" * depth
    if depth > 11 and depth < 24:               # 2^depth letters: as for commutators
        depth = 11
    return "(" * depth + core + ")^2" * depth


@st.composite
def mutated(draw, base):
    """Insert, delete or replace characters of a grammatical input."""
    text = draw(base)
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["insert", "delete", "replace"]))
        i = draw(st.integers(0, len(text)))
        ch = draw(st.one_of(st.sampled_from(list("<>|,=*^()[]+-1 0\\#;:.\"'\n\t{}")),
                            st.characters()))
        if op == "insert":
            text = text[:i] + ch + text[i:]
        elif op == "delete":
            text = text[:i] + text[i + 1:]
        else:
            text = text[:i] + ch + text[i + 1:]
    return text


@st.composite
def presentation_text(draw):
    gens = draw(st.lists(st.one_of(st.sampled_from(GENS), names), max_size=5))
    rels = draw(st.lists(st.one_of(words_text, deep(),
                                   st.tuples(words_text, words_text).map(" = ".join)),
                         max_size=4))
    sep = draw(st.sampled_from([", ", ",", " ,  "]))
    bar = draw(st.sampled_from([" | ", "|", " | ", ""])) if rels else draw(
        st.sampled_from(["", " | ", "|"]))
    return "<" + sep.join(gens) + bar + sep.join(rels) + ">"


raw_text = st.one_of(st.text(max_size=200),
                     st.binary(max_size=200).map(lambda b: b.decode("utf-8", "replace")),
                     st.binary(max_size=200).map(lambda b: b.decode("latin-1")))
odd_objects = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(), st.floats(), st.binary(max_size=20),
              st.text(max_size=20), st.complex_numbers()),
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.tuples(inner, inner),
                            st.dictionaries(st.text(max_size=5), inner, max_size=3),
                            st.frozensets(st.integers(), max_size=3)),
    max_leaves=8)


# -- parse -----------------------------------------------------------------------------
@_examples(2)
@given(st.one_of(presentation_text(), mutated(presentation_text()), raw_text,
                 raw_text.map(lambda t: "<" + t + ">"), odd_objects))
def test_fuzz_parse(text):
    P = guarded("Presentation.parse", Presentation.parse, text)
    if P is not None and P.total_length() < 10**4:
        assert Presentation.parse(str(P)) == P       # what is read prints and reads back


# -- word ------------------------------------------------------------------------------
_P = Presentation(list(GENS), ["a^2", "[a, b]"])
odd_letters = st.lists(st.one_of(st.integers(-6, 6), st.integers(), st.booleans(), st.none(),
                                 st.floats(), st.text(max_size=3), st.lists(st.integers(),
                                                                            max_size=2)),
                       max_size=30)


@_examples(2)
@given(st.one_of(words_text, deep(), mutated(words_text), raw_text, odd_letters, odd_objects,
                 st.binary(max_size=20)))
def test_fuzz_word(w):
    if isinstance(w, str):
        # the same text under a 10^6-letter limit first (what expands past it may cost
        # hundreds of MB under the default 10^7 limit when it is built)
        small = guarded("parse_word_text(max_word_length=10^6)", parse_word_text, w,
                        _P.generators, max_word_length=10**6, )
        if small is None:
            return
    word = guarded("Presentation.word", _P.word, w)
    if word is not None:
        assert word.max_generator() <= _P.n_generators
        if len(word) < 10**4:
            assert _P.word(_P.format(word)) == word


@_examples()
@given(st.one_of(odd_letters, odd_objects, st.binary(max_size=20), st.text(max_size=10),
                 st.lists(st.integers(-(2**70), 2**70), max_size=20)))
def test_fuzz_word_constructor(letters):
    w = guarded("Word", Word, letters)
    if w is not None:
        assert all(type(x) is int and x != 0 for x in w)
        assert Word(list(w)) == w


# -- the constructor and from_dict ---------------------------------------------------------
generator_lists = st.one_of(st.lists(st.sampled_from(GENS + ("c", "A", "1a", "")), max_size=5),
                            odd_objects, st.lists(names, max_size=5))
relator_lists = st.one_of(st.lists(st.one_of(words_text, odd_letters, odd_objects), max_size=4),
                          odd_objects, words_text)


@_examples(2)
@given(generator_lists, relator_lists,
       st.one_of(st.none(), st.text(max_size=5), odd_objects))
def test_fuzz_presentation_constructor(gens, rels, name):
    P = guarded("Presentation()", Presentation, gens, rels, name)
    if P is not None:
        assert all(r.max_generator() <= P.n_generators for r in P.relators)


@_examples()
@given(st.one_of(
    st.fixed_dictionaries({"generators": generator_lists},
                          optional={"relators": relator_lists, "name": odd_objects,
                                    "id": odd_objects}),
    odd_objects))
def test_fuzz_from_dict(data):
    P = guarded("Presentation.from_dict", Presentation.from_dict, data)
    if P is not None and P.total_length() < 10**4:
        assert Presentation.from_dict(P.to_dict()) == P


# -- GAP -----------------------------------------------------------------------------------
def _gap_words(var):
    ref = st.one_of(st.integers(0, 4).map(lambda i: f"{var}.{i}"),
                    st.integers(1, 3).map(lambda i: f"gens[{i}]"),
                    st.sampled_from(["a", "b", "x", f"One({var})", f"Identity({var})"]),
                    st.sampled_from([8, 9, 4301, 5000]).map(lambda n: f"{var}." + "9" * n))

    def grow(inner):
        return st.one_of(
            st.lists(inner, min_size=1, max_size=4).map("*".join),
            st.tuples(inner, exponents).map(lambda t: f"({t[0]})^{t[1]}"),
            st.tuples(inner, inner).map(lambda t: f"Comm({t[0]}, {t[1]})"),
            st.lists(inner, min_size=1, max_size=4).map(
                lambda xs: "LeftNormedComm([" + ", ".join(xs) + "])"),
            st.tuples(inner, inner).map(lambda t: f"{t[0]}^{t[1]}"),
        )
    return st.recursive(ref, grow, max_leaves=8)


@st.composite
def gap_text(draw):
    var = draw(st.sampled_from(["F", "G", "f"]))
    free = draw(st.one_of(
        st.lists(st.sampled_from(['"a"', '"b"', '"x"', '"1"', '""', '"a"']), max_size=4).map(
            ", ".join),
        st.sampled_from(["2", "0", "3, \"x\"", "[\"a\", \"b\"]", "1000001", "9" * 5000,
                         "\u00b2", "-1", "infinity"])))
    stmts = [f"{var} := FreeGroup({free})"]
    extras = draw(st.lists(st.sampled_from([
        f"gens := GeneratorsOfGroup({var})", "a := gens[1]", f"b := {var}.2",
        f"AssignGeneratorVariables({var})", "Size(G)", "Print(G)", "x := 3",
        "H := Q / [ ]", f"SetName({var}, \"F\")"]), max_size=3))
    stmts += extras
    rels = draw(st.lists(_gap_words(var), max_size=3))
    form = draw(st.sampled_from(["list", "parse", "var"]))
    if form == "list":
        stmts.append(f"G := {var} / [ " + ", ".join(rels) + " ]")
    elif form == "parse":
        inner = draw(st.lists(words_text, max_size=3))
        stmts.append(f'G := {var} / ParseRelators({var}, "' + ", ".join(inner) + '")')
    else:
        stmts += ["rels := [ " + ", ".join(rels) + " ]", f"G := {var} / rels"]
    text = ";;\n".join(stmts) + ";;"
    if draw(st.booleans()):
        text = "# a comment; with F := FreeGroup(9)\n" + text
    if draw(st.booleans()):
        k = draw(st.integers(0, len(text)))
        text = text[:k] + "\\\n" + text[k:]                    # a line continuation
    return text


@_examples(2)
@given(st.one_of(gap_text(), mutated(gap_text()), raw_text,
                 raw_text.map(lambda t: 'F := FreeGroup("a");; ' + t), odd_objects))
def test_fuzz_from_gap(text):
    P = guarded("from_gap", from_gap, text)
    if P is not None and P.total_length() < 10**4:
        assert from_gap(P.to_gap()) == P


# -- SnapPy ------------------------------------------------------------------------------
@st.composite
def snappy_text(draw):
    gens = draw(st.lists(st.sampled_from(list("abcdA1") + ["ab", ""]), max_size=4))
    rels = draw(st.lists(st.text("abcdABCD1 ", max_size=30), max_size=4))
    head = draw(st.sampled_from(["Generators:", "generators:", "Generators: ", "Gens:", ""]))
    rhead = draw(st.sampled_from(["Relators:", "relators:", "Relators: ", ""]))
    sep = draw(st.sampled_from([",", ", ", " ", "\n   "]))
    parts = [head + "\n   " + sep.join(gens), rhead] + ["   " + r for r in rels]
    if draw(st.booleans()):
        parts.reverse()
    return "\n".join(parts) + "\n"


class _Group:
    """A FundamentalGroup look-alike returning what the fuzzer chose."""

    def __init__(self, generators, relators):
        self._g, self._r = generators, relators

    def generators(self):
        return self._g

    def relators(self):
        return self._r

    def __repr__(self):
        return f"_Group({self._g!r:.100}, {self._r!r:.100})"


snappy_objects = st.builds(_Group, st.one_of(st.lists(st.sampled_from(list("abcA")), max_size=3),
                                             odd_objects),
                           st.one_of(st.lists(st.text("abcABC1", max_size=10), max_size=3),
                                     odd_objects))


@_examples(2)
@given(st.one_of(snappy_text(), mutated(snappy_text()), raw_text, snappy_objects, odd_objects))
def test_fuzz_from_snappy(group):
    P = guarded("from_snappy", from_snappy, group)
    if P is not None:
        assert from_snappy(to_snappy(P)) == P


# -- sympy ---------------------------------------------------------------------------------
class _LooksLikeSympy:
    """Has the attributes the old reader looked for, holding odd values."""

    def __init__(self, free_group, relators, symbols):
        if free_group is not None:
            self.free_group = free_group
        self.relators = relators
        if symbols is not None:
            self.symbols = symbols

    def __repr__(self):
        return f"_LooksLikeSympy({vars(self)!r:.200})"


class _Relators:
    """Letter lists from which the test builds a real sympy group."""

    def __init__(self, relators):
        self.relators = relators

    def __repr__(self):
        return f"_Relators({self.relators!r})"


@_examples()
@given(st.one_of(odd_objects,
                 st.builds(_LooksLikeSympy, st.one_of(st.none(), odd_objects), odd_objects,
                           st.one_of(st.none(), odd_objects)),
                 st.lists(st.lists(st.integers(-2, 2).filter(bool), max_size=8),
                          max_size=3).map(_Relators)))
def test_fuzz_from_sympy(thing):
    if isinstance(thing, _Relators):         # a real sympy group built from letter lists
        P = Presentation(["a", "b"], thing.relators)
        thing = P.to_sympy()
        assert guarded("from_sympy", from_sympy, thing) == P
        return
    guarded("from_sympy", from_sympy, thing)


# -- the command line's text loader ------------------------------------------------------
@_examples(2)
@given(st.one_of(presentation_text(), gap_text(), snappy_text(), mutated(presentation_text()),
                 st.sampled_from(["robots3", "Z2", "B3", "nope", "", "  ", "robots3 ",
                                  "FreeGroup", "generators:"]),
                 raw_text))
def test_fuzz_cli_load_presentation(text):
    if text.strip().startswith("@"):         # @FILE belongs to the CLI suite
        text = text.replace("@", "", 1)
    guarded("cli.load_presentation", load_presentation, text)


@pytest.mark.parametrize("thing", [None, 5, b"<a>", "@a\x00b"])
def test_cli_load_presentation_non_text_is_typed(thing):
    # before: AttributeError (None, 5), TypeError (bytes), ValueError (a NUL in the path)
    with pytest.raises(fg.FPGroupsError):
        load_presentation(thing)


# issue 13 item 11 (found by the fuzzer): a 100-character word whose intermediate value has
# 8.4 million letters took 416 MB and 1.8 s though the result is empty (the parser's powers
# are symbolic now)
_EXPANDING = ("(" * 23 + "A B" + ")^2" * 22 + ")^0",
              # the same class: powers cancelling, nested powers of a conjugate, inverses
              "(" * 22 + "A B" + ")^2" * 22 + " (b a)^4194304",
              "(" * 22 + "b (A B a b) B" + ")^2" * 21 + ")^-1 (b (A B a b) B)^2097152",
              "((a b a)^500000)^4 ((A B A)^-500000)^-4")


@pytest.mark.parametrize("text", _EXPANDING, ids=["nested^0", "cancel", "conjugate", "inverse"])
def test_expansion_memory_is_bounded(text):
    @settings(max_examples=1, deadline=None, database=None)
    @given(st.just(text))     # guarded() records hypothesis events: inside a test only
    def check(t):
        assert guarded("Presentation.word", _P.word, t) == Word()
    check()
    assert _P.word("((a b a)^500000)^4 ((A B A)^-500000)^-4 b") == Word([2])
