"""Tests for fpgroups.dehn.check (check_dehn) and the ``dehn-check`` command."""

from __future__ import annotations

import json
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.cli import main
from fpgroups.dehn.algorithm import TREFOIL_DEHN, DehnSolver
from fpgroups.dehn.check import check_dehn

NOT_HYPERBOLIC = "not hyperbolic, so no presentation of it is Dehn-complete"
FINITE = "finite (so hyperbolic), but on this presentation Dehn misses a trivial word"

#: name -> (expected verdict, the reason it must be so)
EXPECTED = {
    "F1": (True, "no relators: Dehn's algorithm is free reduction"),
    "F2": (True, "no relators"),
    "F3": (True, "no relators"),
    "Z2": (False, f"Z^2 is {NOT_HYPERBOLIC}; [a^2, b^2] is trivial and Dehn-reduced"),
    "Z3": (False, f"contains Z^2: {NOT_HYPERBOLIC}"),
    "ZxF2": (False, f"Z x F2 contains Z^2: {NOT_HYPERBOLIC}"),
    "robots3": (False, f"P3 = Z x F2 (DESIGN.md: d commutes with a c): {NOT_HYPERBOLIC}"),
    "robots3_abbreviated": (False, f"Z x F2 per the catalogue: {NOT_HYPERBOLIC}"),
    "B3": (False, f"infinite with infinite centre, contains Z^2: {NOT_HYPERBOLIC}"),
    "B4": (False, f"s1 and s3 commute: {NOT_HYPERBOLIC}"),
    "P3": (False, f"Z x F2: {NOT_HYPERBOLIC}"),
    "P4": (False, f"contains Z^2: {NOT_HYPERBOLIC}"),
    "surface2": (True, "C'(1/8): Greendlinger's lemma (C'(1/6))"),
    "surface3": (True, "C'(1/12): Greendlinger's lemma (C'(1/6))"),
    "trefoil": (False, f"knot groups contain Z^2 (peripheral): {NOT_HYPERBOLIC}"),
    "trefoil_torus": (False, f"u^2 = v^3 is central: {NOT_HYPERBOLIC}"),
    "figure_eight": (False, f"peripheral Z^2: {NOT_HYPERBOLIC}"),
    "klein_bottle": (False, f"a^2 is central, <a^2, b> = Z^2: {NOT_HYPERBOLIC}"),
    "heisenberg": (False, f"nilpotent, not virtually cyclic: {NOT_HYPERBOLIC}"),
    "BS12": (False, f"exponential Dehn function: {NOT_HYPERBOLIC}"),
    "ZxZ2": (None, "virtually Z (hyperbolic): no theorem applies and no counterexample exists "
                   "among the words tried"),
    "modular": (True, "no pieces at all: C'(1/6) holds (Z/2 * Z/3)"),
    "triangle_237": (False, "hyperbolic, but Dehn cannot use a = a^-1: (a^-1 b^-1)^7-like words"),
    "triangle_245": (False, "hyperbolic, but Dehn cannot use a = a^-1"),
    "S3": (False, FINITE), "Q8": (False, FINITE), "D10": (False, FINITE),
    "S4": (False, FINITE), "A5": (False, FINITE), "Fib25": (False, FINITE),
}
FINITE_NAMES = ["S3", "Q8", "D10", "S4", "A5", "Fib25"]
RESULTS: dict = {}


def result(name: str):
    if name not in RESULTS:
        P = fg.examples.get(name).presentation
        RESULTS[name] = check_dehn(P, max_length=12, max_seconds=30, max_candidates=3000)
    return RESULTS[name]


def test_every_catalogue_entry_has_an_expected_verdict():
    assert set(EXPECTED) == set(fg.examples.names())


@pytest.mark.parametrize("name", fg.examples.names())
def test_catalogue_verdicts(name):
    expected, why = EXPECTED[name]
    r = result(name)
    P = r.presentation
    assert r.complete is expected, f"{name}: expected {expected} because {why}; got {r.reason}"
    if expected is True:
        assert r.certificate and r.counterexample is None
    elif expected is False:
        if r.proof_kind == "rewriting":                       # proof by a rewriting system
            assert r.system.is_identity(r.counterexample) is True
        else:
            r.proof.check(P, r.counterexample)               # proof by free reduction
        assert DehnSolver(P).reduce(r.counterexample) == r.dehn_output
        assert r.dehn_output                                  # Dehn leaves it nonempty
        if r.cyclic:
            assert DehnSolver(P).cyclic_reduce(r.counterexample)
    else:
        assert r.counterexample is None and r.certificate is None
        assert "nothing proven" in r.reason and r.searched["candidates"] > 0


@pytest.mark.parametrize("name", FINITE_NAMES)
def test_finite_counterexamples_are_trivial_by_coset_enumeration(name):
    """Independent check: the word fixes every coset of the regular representation
    that sympy's Todd-Coxeter enumeration builds."""
    r = result(name)
    G = r.presentation.to_sympy()
    table = G.coset_enumeration([])
    F = G.free_group
    columns = [(table.A_dict[g], table.A_dict[g ** -1]) for g in F.generators]
    for start in range(len(table.table)):
        coset = start
        for x in r.counterexample:
            coset = table.table[coset][columns[abs(x) - 1][0 if x > 0 else 1]]
        assert coset == start


def test_required_verdicts():
    r = result("robots3")
    assert r.complete is False and r.cyclic                   # even cyclic Dehn misses it
    assert result("Z2").complete is False
    for name in ("surface2", "surface3"):
        assert result(name).complete is True and "C'(1/6)" in result(name).certificate


def test_robots_counterexample_is_a_commutator_of_commuting_elements():
    r = result("robots3")
    P = r.presentation
    assert r.counterexample == P.word("c^-1 a^-1").commutator(P.word("d^2"))  # [(ac)^-1, d^2]
    assert P.format(r.counterexample) == "a c d^-2 c^-1 a^-1 d^2"


def test_hypothesis_certificate_and_its_refutation():
    P = fg.examples.get("ZxZ2").presentation
    r = check_dehn(P, max_candidates=300, hypothesis="my theorem")
    assert r.complete is None and r.certificate is None and "not proven" in r.reason
    assert r.hypothesis == "my theorem" and r.to_dict()["hypothesis"] == "my theorem"
    trefoil = fg.Presentation.parse(TREFOIL_DEHN)   # prime alternating, but not hyperbolic
    r = check_dehn(trefoil, hypothesis="Weinbaum: prime alternating diagram")
    assert r.complete is False and "refutes" in r.reason and r.cyclic
    r.proof.check(trefoil, r.counterexample)


def test_a_callers_hypothesis_never_reports_complete():
    """Issue 13.7a: check_dehn(BS(2,3), hypothesis="hyperbolic") returned complete=True."""
    bs23 = fg.Presentation.parse("<a, b | b a^2 b^-1 a^-3>")     # Baumslag-Solitar, not hyperbolic
    r = check_dehn(bs23, hypothesis="hyperbolic", max_seconds=1.0, max_candidates=2000)
    assert r.complete is not True and r.certificate is None
    assert r.hypothesis == "hyperbolic"
    if r.complete is None:
        assert "assumed" in r.reason and "not proven" in r.reason


def test_time_budget_is_respected():
    P = fg.examples.get("ZxZ2").presentation
    t = time.monotonic()
    r = check_dehn(P, max_length=20, max_seconds=0.3, max_candidates=10**9)
    assert time.monotonic() - t < 2.0
    assert r.complete is None and r.searched["stopped"] == "time budget"
    assert "stopped" in r.reason


relator = st.lists(st.sampled_from([1, -1, 2, -2]), min_size=1, max_size=7)


@settings(max_examples=30, deadline=None)
@given(st.lists(relator, min_size=1, max_size=2))
def test_random_presentations_only_proven_answers(rels):
    P = fg.Presentation(["a", "b"], rels)
    r = check_dehn(P, max_length=8, max_seconds=0.3, max_candidates=200)
    if r.complete is False:
        if r.proof_kind == "rewriting":  # proven by a rewriting system whose rules hold
            assert r.proof is None and r.system.rules_hold
            assert r.system.is_identity(r.counterexample) is True
        else:
            r.proof.check(P, r.counterexample)
        assert DehnSolver(P).reduce(r.counterexample)
    elif r.complete is True:
        assert fg.small_cancellation(P).dehn_complete
    else:
        assert r.counterexample is None and r.searched["candidates"] <= 200


def test_report_forms():
    r = result("robots3")
    data = json.loads(json.dumps(r.to_dict()))
    assert data["complete"] is False and data["counterexample"] == \
        r.presentation.format(r.counterexample)
    assert len(data["proof"]) == len(r.proof)
    assert "counterexample" in r.summary() and "NOT complete" in r.summary()
    with pytest.raises(AttributeError):
        r.complete = True


def test_bad_input():
    with pytest.raises(fg.SolverError):
        check_dehn("<a | a^2>")
    with pytest.raises(fg.SolverError):
        check_dehn(fg.examples.get("Z2").presentation, max_length=0)
    with pytest.raises(fg.SolverError):
        check_dehn(fg.examples.get("Z2").presentation, max_seconds=-1)


def test_command_line(capsys):
    assert main(["dehn-check", "<a, b | [a, b]>"]) == 0
    out = capsys.readouterr().out
    assert "NOT complete" in out and "counterexample" in out
    assert main(["dehn-check", "surface2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["complete"] is True and "C'(1/6)" in data["certificate"]
    assert main(["dehn-check", "<a | b>"]) == 2
    assert "unknown generator 'b'" in capsys.readouterr().err
    assert main(["dehn-check", "no_such_group"]) == 2


# -- strategy 3: enumeration of trivial words with a rewriting system as the oracle ----------
def _affine(P, word):
    """Image of ``word`` under a = (x, y) -> (-x, y), b = (x, y) -> (1 - x, y),
    c = (x, y) -> (x, y + 1): a homomorphism from D_inf x Z, an independent check."""
    import numpy as np
    gens = {1: np.array([[-1, 0, 0], [0, 1, 0], [0, 0, 1]]),
            2: np.array([[-1, 0, 1], [0, 1, 0], [0, 0, 1]]),
            3: np.array([[1, 0, 0], [0, 1, 1], [0, 0, 1]])}
    m = np.eye(3, dtype=int)
    for x in word:
        g = gens[abs(x)]
        m = m @ (g if x > 0 else np.round(np.linalg.inv(g)).astype(int))
    return m


DINF_Z = "<a, b, c | a^2, b^2, a c a c^-1, b c b c^-1>"   # D_inf x Z, not hyperbolic


def test_enumeration_finds_a_counterexample_the_diagram_search_misses():
    import numpy as np
    from fpgroups.dehn._diagram_search import DehnSearch
    P = fg.Presentation.parse(DINF_Z)
    for rel in P.relators:                                      # the check is a homomorphism
        assert (_affine(P, rel) == np.eye(3)).all()
    diagrams = DehnSearch(P, 12, 200, first_phase_candidates=200)   # strategies 1-2 alone
    diagrams.run_until(lambda s: s.phase != "diagrams", 5)
    assert diagrams.best() is None and diagrams.stopped == "candidate cap 200"
    r = check_dehn(P, max_candidates=200)                      # same cap, all strategies
    assert r.complete is False and r.proof_kind == "rewriting" and r.cyclic
    assert r.proof is None and r.system.confluent and r.system.check_confluence()
    assert r.system.is_identity(r.counterexample) is True
    assert (_affine(P, r.counterexample) == np.eye(3)).all()   # trivial, independently
    assert DehnSolver(P).cyclic_reduce(r.counterexample) == r.counterexample.cyclically_reduce()
    assert len(r.counterexample) == 6 and "confluent rewriting system" in r.reason
    assert r.searched["candidates"] <= 200
    data = json.loads(json.dumps(r.to_dict()))
    assert data["proof_kind"] == "rewriting" and data["proof"]["confluent"]
    assert "c a -> a c" in data["proof"]["rules"] and data["proof"]["ordering"]
    assert "rewrites to 1 under" in r.summary()


def test_enumeration_is_shortest_first():
    # the Heisenberg group: the diagram search's counterexample has length 8; enumeration
    # finds [x^-1, y^-1] z^-1 of length 5 (z is central), trivial by unipotent matrices
    import numpy as np
    from fpgroups.dehn._diagram_search import DehnSearch
    P = fg.examples.get("heisenberg").presentation
    s = DehnSearch(P, 12, 10_000)
    s.next_phase()                                              # strategy 3 alone
    s.run_until(lambda s: s.phase != "enumeration", 5)
    word = s.best()[0]
    assert len(word) == 5 and s.best()[4] == "rewriting"
    x = np.array([[1, 1, 0], [0, 1, 0], [0, 0, 1]])
    y = np.array([[1, 0, 0], [0, 1, 1], [0, 0, 1]])
    inv = lambda m: np.round(np.linalg.inv(m)).astype(int)   # noqa: E731
    z = inv(x) @ inv(y) @ x @ y                                # relator x^-1 y^-1 x y z^-1
    mats = {1: x, 2: y, 3: z}
    m = np.eye(3, dtype=int)
    for g in word:
        m = m @ (mats[abs(g)] if g > 0 else inv(mats[abs(g)]))
    assert (m == np.eye(3)).all()


def test_reviewer_example_reports_what_was_tried():
    # review: "<a, b | a^2 b^2 a^-1 b a b^-3>: zero candidates tried, 'exhausted'". No
    # ordering completes it quickly, so the oracle is a stopped run's rules (sound: they
    # follow from the relators); the report says how far the enumeration went
    P = fg.Presentation.parse("<a, b | a^2 b^2 a^-1 b a b^-3>")
    r = check_dehn(P, max_seconds=3)
    info = r.searched["enumeration"]
    assert info["words"] > 1000 and info["abelian_zero"] > 0 and info["trivial"] >= 1
    assert "enumeration:" in r.reason and "trivial abelianization" in r.reason
    if r.complete is False:
        assert r.system.is_identity(r.counterexample) is True or \
            r.proof.proves(P, r.counterexample)
    else:
        assert r.complete is None and not info["rewriting_confluent"]


@settings(max_examples=10, deadline=None)
@given(st.lists(relator, min_size=1, max_size=2))
def test_enumeration_counterexamples_are_trivial_and_bounds_hold(rels):
    P = fg.Presentation(["a", "b"], rels)
    t = time.monotonic()
    r = check_dehn(P, max_length=8, max_seconds=0.4, max_candidates=100)
    assert time.monotonic() - t < 0.4 * 3 + 0.5
    assert r.searched["candidates"] <= 100
    if r.proof_kind == "rewriting":
        assert r.system.is_identity(r.counterexample) is True
        assert DehnSolver(P).reduce(r.counterexample)


def test_long_relators_keep_the_budget_and_memory():
    """Issue 13.9: check_dehn(max_seconds=2) overran 2.3x and raised MemoryError at 10^4."""
    import random
    import tracemalloc
    rng = random.Random(5)
    for n in (10_000, 100_000):
        r = fg.Word([rng.choice([1, 2, -1, -2]) for _ in range(n)])
        P = fg.Presentation(["a", "b"], [r])
        tracemalloc.start()
        t = time.perf_counter()
        result = check_dehn(P, max_seconds=2.0)
        elapsed = time.perf_counter() - t
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert elapsed <= 1.1 * 2.0 + 0.2
        assert peak < 200 * n          # linear in the input (R* would be 2 n^2 letters)
        # since issue 13.10 the pieces are near-linear: C'(1/6) is proven, not skipped
        assert result.complete is True and "Greendlinger" in result.reason
    bs23 = fg.Presentation.parse("<a, b | b a^2 b^-1 a^-3>")
    t = time.perf_counter()
    check_dehn(bs23, max_seconds=1.0, max_candidates=10**7)
    assert time.perf_counter() - t <= 1.1 * 1.0 + 0.2
