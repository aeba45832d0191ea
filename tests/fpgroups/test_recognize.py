"""recognize: the robots' group is Z x F2 (proven), standard families, and no guesses."""

from __future__ import annotations

import functools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import examples
from fpgroups.invariants.abelian import abelian_invariants

from test_tietze import random_chain
from _support.strategies import words

ZXF2 = fg.Presentation.parse("<a, p, q | [a, p], [a, q]>")


@pytest.mark.parametrize("name", ["robots3", "robots3_abbreviated", "P3", "ZxF2"])
def test_robots_group_is_z_times_f2(name):
    P = examples.get(name).presentation
    r = fg.recognize(P)
    assert r.recognized and r.name == "Z x F2"
    assert r.standard == ZXF2 and r.iso.target == ZXF2 and r.iso.source == P
    record = r.iso.verify()
    assert record.proven and record.methods() == ["explicit proof"]
    # every move of the chain verifies on its own too
    assert all(rec.proven for rec in r.iso.replay())


@functools.cache
def _robots():
    P = examples.get("robots3").presentation
    try:
        solvers = fg.word_problem(ZXF2), fg.word_problem(P)
    except fg.SolverError:
        solvers = None
    return P, fg.recognize(P), solvers


@settings(max_examples=20, deadline=None)
@given(words(4, 12))
def test_robots_isomorphism_against_knuth_bendix(w):
    """Independent check: complete rewriting systems agree with the isomorphism."""
    P, r, solvers = _robots()
    # headline claims (README): the front door is complete on Z x F2 and robots3
    assert solvers is not None, "no word-problem solver for robots3 / Z x F2"
    solver, solver_p = solvers
    assert solver.complete is True and solver_p.complete is True
    a = ZXF2.word("a")
    # the round trip is the identity of P, decided by P's own rewriting system
    if solver_p.complete is True:
        assert solver_p.equal(r.iso.inverse(r.iso(w)), w) is True
    # the centre of Z x F2 is <a>; its preimage a c d commutes with every generator of P
    z = r.iso.inverse(a)
    for g in range(1, 5):
        x = P.word([g])
        assert solver.equal(r.iso(z * x), r.iso(x * z)) is True


CASES = [
    ("<>", "1"), ("<a | a>", "1"), ("<a>", "Z"), ("<a, b>", "F2"), ("<a, b, c>", "F3"),
    (str(examples.free_abelian_group(3)), "Z^3"), (str(examples.free_abelian_group(4)), "Z^4"),
    ("<a, b, c, d | [a, b], [a, c], [a, d], [b, c], [b, d]>", "Z^2 x F2"),
    ("<x, y, z | [z, x], [z, y]>", "Z x F2"),
    ("<a, b | a^2, b^3>", "Z/2 * Z/3"), ("<a, b, c | a^2, b^3>", "Z/2 * Z/3 * Z"),
    ("<a | a^5>", "Z/5"), ("<x, y | x^-3>", "Z/3 * Z"),
    (str(examples.surface_group(2)), "surface genus 2"),
    (str(examples.surface_group(3)), "surface genus 3"),
    ("<u, v | u^2 = v^3>", "T(2,3)"), ("<x, y | x y x = y x y>", "T(2,3)"),
    (str(examples.torus_knot_group(3, 4)), "T(3,4)"), ("<u, v | v^5 u^-2>", "T(2,5)"),
]


@pytest.mark.parametrize("text, name", CASES)
def test_standard_families(text, name):
    P = fg.Presentation.parse(text)
    r = fg.recognize(P)
    assert r.name == name, r.reason
    assert r.iso.verify().proven and r.iso.target == r.standard
    assert abelian_invariants(r.standard) == abelian_invariants(P)


@settings(max_examples=12, deadline=None)
@given(st.data())
def test_recognition_survives_random_tietze_moves(data):
    name = data.draw(st.sampled_from(["ZxF2", "Z2", "Z3", "surface2", "trefoil_torus",
                                      "modular", "F2"]))
    expected = fg.recognize(examples.get(name).presentation).name
    Q, _ = random_chain(data, examples.get(name).presentation, data.draw(st.integers(1, 3)))
    r = fg.recognize(Q)
    # the search may miss a disguised presentation, but it never names another group
    assert r.name in (expected, None)
    if r.recognized:
        assert r.iso.verify().proven


# groups that are not in a recognized family, or that the search does not reach (the
# finite groups S3, Q8, A5, S4, D10 are named now: tests/fpgroups/test_recognize_finite.py)
NOT_RECOGNIZED = ["heisenberg", "klein_bottle", "BS12", "triangle_237", "figure_eight"]


@pytest.mark.parametrize("name", NOT_RECOGNIZED)
def test_never_a_guess(name):
    r = fg.recognize(examples.get(name).presentation, depth=2)
    assert not r.recognized and r.iso is None and r.standard is None
    assert r.reason.startswith("not recognized")
    assert r.abelian_invariants == abelian_invariants(examples.get(name).presentation)


def test_catalogue_names_agree_with_facts():
    aliases = {"B3": "T(2,3)", "trefoil": "T(2,3)", "trefoil_torus": "T(2,3)",
               "F1": "Z", "modular": "Z/2 * Z/3"}
    for name in ["F1", "F2", "F3", "Z2", "Z3", "ZxF2", "B3", "surface2", "surface3", "trefoil",
                 "trefoil_torus", "modular"]:
        ex = examples.get(name)
        r = fg.recognize(ex.presentation)
        assert r.name == aliases.get(name, ex.facts["isomorphism_type"]), name


def test_invariants_rule_out_names():
    r = fg.recognize(examples.get("triangle_245").presentation, depth=1, max_seconds=4.0)
    assert "rules out nontrivial free groups" in r.reason
    assert "torus-knot groups" in r.reason


def test_robots3_isomorphism_images():
    P = examples.get("robots3").presentation
    r = fg.recognize(P)
    back = {g: P.format(w) for g, w in zip(ZXF2.generators, r.iso.backward.images, strict=True)}
    assert back == {"a": "a c d", "p": "c", "q": "d"}  # the centre is generated by a c d
    forth = {g: ZXF2.format(w) for g, w in zip(P.generators, r.iso.forward.images, strict=True)}
    assert forth["c"] == "p" and forth["d"] == "q"


def test_papers_substitution_gives_commuting_elements():
    """With p = cd, q = dac (the paper's substitution) p and q commute in this reading,
    so {a, p, q} cannot be a Z x F2 basis; the proven centre is a c d instead."""
    P = examples.get("robots3").presentation
    solver = fg.word_problem(P)
    assert solver.complete is True   # a headline claim: a regression must fail
    assert solver.is_identity("(c d)^-1 (d a c)^-1 (c d) (d a c)") is True
    assert solver.is_identity("c^-1 d^-1 c d") is False  # but c, d generate a free group


def test_identify_command(capsys):
    from fpgroups.cli import main
    assert main(["identify", examples.ROBOTS3]) == 0
    out = capsys.readouterr().out
    assert "Z x F2" in out and "backward: a -> a c d, p -> c, q -> d" in out
    assert main(["identify", "--json", "<a, b | a^2, b^3, (a b)^7>"]) == 0
    assert '"recognized": false' in capsys.readouterr().out
    assert main(["identify", "--json", "<a, b | a^2, b^3, (a b)^5>"]) == 0
    assert '"name": "A5"' in capsys.readouterr().out
    assert main(["identify", "<a, b | a c>"]) == 2


def test_recognize_keeps_its_budget():
    """Issue 13.10: recognize had no time budget (depth and node bounds only)."""
    import random
    import time
    rng = random.Random(0)
    g = 16
    letters = [s * i for i in range(1, g + 1) for s in (1, -1)]
    P = fg.Presentation([f"x{i}" for i in range(g)],
                        [fg.Word([rng.choice(letters) for _ in range(rng.randint(4, 12))])
                         for _ in range(20)])
    start = time.perf_counter()
    r = fg.recognize(P, max_seconds=0.5)
    assert time.perf_counter() - start <= 1.1 * 0.5 + 0.2
    assert r.name is None and "max_seconds=0.5" in r.reason
    assert fg.recognize(fg.examples.get("robots3").presentation, max_seconds=5.0).name == "Z x F2"
    with pytest.raises(fg.InvalidArgumentError, match="max_seconds"):
        fg.recognize(P, max_seconds=float("nan"))
