"""GAP, KBMAG and sympy conversions: round trips and agreement with sympy."""

from __future__ import annotations

import pytest
from hypothesis import given, settings

import fpgroups as fg
from fpgroups import ParseError, Presentation, Word
from _support.strategies import presentations


@given(presentations())
def test_gap_round_trip(P):
    assert Presentation.from_gap(P.to_gap()) == P


@settings(max_examples=25)
@given(presentations(max_generators=3, max_relators=3, max_length=8))
def test_sympy_round_trip(P):
    assert Presentation.from_sympy(P.to_sympy()) == P


@pytest.mark.parametrize("name", fg.examples.names())
def test_catalogue_round_trips(name):
    P = fg.examples.get(name).presentation
    assert Presentation.from_gap(P.to_gap()) == P
    if P.generators:
        assert Presentation.from_sympy(P.to_sympy()) == P


def test_gap_forms_written_by_hand():
    text = """
    F := FreeGroup("x", "y");;
    x := F.1;; y := F.2;;
    G := F / [ x^2, y^3, (x*y)^5, Comm(x, y)^2, x^y*x, One(F) ];
    """
    P = Presentation.from_gap(text)
    assert P.generators == ("x", "y")
    expected = Presentation.parse("<x, y | x^2, y^3, (x y)^5, [x, y]^2, y^-1 x y x, 1>")
    assert P == expected
    Q = Presentation.from_gap("f := FreeGroup(2);; g := f / [ f.1*f.2*f.1^-1*f.2^-1 ];;")
    assert Q.generators == ("f1", "f2") and Q.relators == (Word([1, 2, -1, -2]),)
    assert Presentation.from_gap('F := FreeGroup("a");;').relators == ()


def test_gap_errors():
    with pytest.raises(ParseError):
        Presentation.from_gap("G := F / [ F.1 ];")
    with pytest.raises(ParseError):
        Presentation.from_gap('F := FreeGroup("a");; G := F / [ F.1^2 ;')


def test_kbmag_export_shape():
    P = Presentation.parse("<u13+, u13-, x | u13+ u13-^-1 x^2>")
    text = P.to_kbmag()
    assert text.startswith("_RWS := rec(")
    assert "generatorOrder := [u13p,U13P,u13m,U13M,x,X]" in text
    assert "[u13p*U13M*x*x,IdWord]" in text
    assert 'ordering := "shortlex"' in text
    Q = Presentation.parse("<a, A | a A>")  # upper-case names taken: inverses get _inv
    assert "generatorOrder := [a,a_inv,A,A_inv]" in Q.to_kbmag()


@pytest.mark.parametrize("name", ["S3", "Q8", "D10", "A5", "S4"])  # sympy recurses on Fib25
def test_sympy_agrees_on_order(name):
    ex = fg.examples.get(name)
    assert ex.presentation.to_sympy().order() == ex.facts["order"]


def test_sympy_free_group_input():
    from sympy.combinatorics.free_groups import free_group
    F, a, b = free_group("a b")
    assert Presentation.from_sympy(F) == Presentation.parse("<a, b>")
    with pytest.raises(fg.InvalidPresentationError):
        Presentation.from_sympy(42)


# -- GAP code as people write it (issue 13): read it, or refuse; never drop a relator --------
def test_gap_parse_relators():
    P = Presentation.from_gap('F := FreeGroup("a", "b");; G := F / ParseRelators(F, "a^2, b^3");;')
    assert P == Presentation.parse("<a, b | a^2, b^3>")
    Q = Presentation.from_gap('F := FreeGroup("a", "b");; '
                              'G := F / ParseRelators(GeneratorsOfGroup(F), "aab = ba, B^3");')
    assert Q == Presentation.parse("<a, b | a a b = b a, b^-3>")


def test_gap_left_normed_commutators_and_generator_lists():
    text = """
    F := FreeGroup("x", "y", "z");;
    gens := GeneratorsOfGroup(F);; x := gens[1];; y := gens[2];; z := F.3;;
    G := F / [ LeftNormedComm([x, y, z]), Comm(x, y)^2 ];;
    """
    P = Presentation.from_gap(text)
    assert P == Presentation.parse("<x, y, z | [x, y, z], [x, y]^2>")
    names = Presentation.from_gap('F := FreeGroup(2, "t");; rels := [ F.1^2 ];; G := F / rels;')
    assert names == Presentation.parse("<t1, t2 | t1^2>")
    auto = Presentation.from_gap('F := FreeGroup(["p", "q"]);; AssignGeneratorVariables(F);; '
                                 'G := F / [ p*q*p^-1*q^-1 ];;')
    assert auto == Presentation.parse("<p, q | p q p^-1 q^-1>")


def test_gap_print_output_comments_and_continuations():
    text = ('# a comment, with ; and [ inside\nF := FreeGroup("a", "b");;  # trailing comment\n'
            'G := F / [ F.1^2, F.2\\\n^3, (F.1*F.\\\n2)^5 ];;\nSize(G);\n')
    P = Presentation.from_gap(text)
    assert P == Presentation.parse("<a, b | a^2, b^3, (a b)^5>")


@pytest.mark.parametrize("text, match", [
    ('F := FreeGroup("a");; G := F / Frobnicate(F);;', "expected a list of relators"),
    ('F := FreeGroup("a");; G := F / [ F.1^2 ];; H := SomethingElse(G);;', "cannot read"),
    ('F := FreeGroup("a");; rels := [ F.1^2 ];;', "no quotient"),
    ('F := FreeGroup("a");; G := F / [ F.2 ];;', "has 1 generators"),
    ('F := FreeGroup("a");; G := F / [ b^2 ];;', "b"),
    ('F := FreeGroup("a");; G := F / ParseRelators(F, a^2);;', "quoted"),
    ('F := FreeGroup(x);;', "FreeGroup arguments"),
])
def test_gap_refuses_what_it_does_not_understand(text, match):
    with pytest.raises(ParseError, match=match):
        Presentation.from_gap(text)


def test_gap_reader_is_linear():
    import time
    rel = "*".join(["F.1", "F.2"] * 10_000)
    t = time.perf_counter()
    P = Presentation.from_gap(f'F := FreeGroup("a", "b");; G := F / [ {rel} ];;')
    assert len(P.relators[0]) == 20_000 and time.perf_counter() - t < 2.0
