"""The word-problem front door: which method it picks, and that its answers are right."""

from __future__ import annotations

import warnings

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import examples
from fpgroups.errors import SolverError
from fpgroups.proofs import Consequence, Factor
from fpgroups.rewriting.system import knuth_bendix
from fpgroups.solvers.base import FreeSolver, IncompleteSolverWarning, IsomorphicSolver
from fpgroups.rewriting.system import RewritingSolver
from fpgroups.front_door import word_problem
from _support.long_relators import order_480_with_long_relators as _order_480_with_long_relators

#: Finite groups of the catalogue: the front door enumerates their elements (Todd-Coxeter).
FINITE_GROUPS = {"S3": 6, "Q8": 8, "D10": 10, "S4": 24, "A5": 60, "Fib25": 11}

#: Groups where the front door must find a confluent rewriting system.
KB_GROUPS = [n for n in examples.names()
             if n not in ("F1", "F2", "F3", "B4", "figure_eight", *FINITE_GROUPS)]


def words(n_gens, max_size=25):
    letters = st.sampled_from([x for i in range(1, n_gens + 1) for x in (i, -i)])
    return st.lists(letters, max_size=max_size).map(fg.Word)


@pytest.fixture(scope="module")
def solvers():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IncompleteSolverWarning)
        # recognize=False: these tests are about Knuth-Bendix and Dehn; the standard-form
        # route for recognized Z^m x F_k groups is tested below against them
        return {name: word_problem(examples.get(name).presentation, budget=5.0,
                                   recognize=False)
                for name in examples.names()}


def test_free_groups_get_free_reduction(solvers):
    for name in ("F1", "F2", "F3"):
        assert isinstance(solvers[name], FreeSolver)


@pytest.mark.parametrize("name", KB_GROUPS)
def test_front_door_finds_a_confluent_system(solvers, name):
    s = solvers[name]
    assert (s.method, s.canonical, s.complete) == ("knuth-bendix", True, True)
    cert = s.certificate
    assert cert["ordering"] and cert["rules"] and "critical pairs resolve" in cert["confluence"]
    if isinstance(s, IsomorphicSolver):
        assert cert["isomorphism"].source == s.presentation
        assert cert["isomorphism"].verify().proven


@pytest.mark.parametrize("name", KB_GROUPS)
@settings(max_examples=10, deadline=None)
@given(data=st.data())
def test_answers_in_own_generators_and_relators_trivial(solvers, name, data):
    s = solvers[name]
    P = s.presentation
    w = data.draw(words(P.n_generators))
    nf = s.normal_form(w)
    assert nf.max_generator() <= P.n_generators
    assert s.normal_form(nf) == nf
    assert s.equal(w, nf) is True
    factors = data.draw(st.lists(st.tuples(st.integers(0, len(P.relators) - 1),
                                           st.sampled_from([1, -1]), words(P.n_generators, 6)),
                                 max_size=3))
    trivial = Consequence(tuple(Factor(i, e, g) for i, e, g in factors)).word(P)
    assert s.is_identity(trivial) is True
    assert s.normal_form(w * trivial) == nf


def test_finite_groups_orders_through_the_front_door(solvers):
    for name in ("S3", "Q8", "D10", "S4", "A5", "Fib25"):
        s = solvers[name]
        order = examples.get(name).facts["order"]
        inner = s.inner if isinstance(s, IsomorphicSolver) else s
        assert inner.size() == order == FINITE_GROUPS[name], name   # the regular table


# -- the robots -------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(FINITE_GROUPS))
def test_front_door_enumerates_finite_groups(solvers, name):
    """The regular representation answers, and agrees with a confluent rewriting system."""
    import random
    s = solvers[name]
    assert (s.method, s.canonical, s.complete) == ("coset-enumeration", True, True)
    inner = s.inner if isinstance(s, IsomorphicSolver) else s
    assert inner.size() == FINITE_GROUPS[name]
    P = examples.get(name).presentation
    rws = knuth_bendix(P, max_seconds=20)
    assert rws.confluent and rws.size() == FINITE_GROUPS[name]
    rng = random.Random(name)
    n = P.n_generators
    for _ in range(200):
        u, v = (fg.Word([rng.choice([i for i in range(-n, n + 1) if i])
                         for _ in range(rng.randint(0, 12))]) for _ in range(2))
        assert s.equal(u, v) is (rws.normal_form(u) == rws.normal_form(v))
        assert s.normal_form(u) == s.normal_form(s.normal_form(u))
    for r in P.relators:
        assert s.is_identity(r) is True


def _z_x_f2_normal_form(standard, v):
    """Independent normal form in <a, p, q | [a, p], [a, q]>: (a-exponent, free part)."""
    a = standard.index("a")
    return v.exponent_sum(a), fg.Word([x for x in v if abs(x) != a])


def test_robots3_is_canonical_and_known_relations_hold(solvers):
    s = solvers["robots3"]
    assert s.canonical and s.complete is True and s.method == "knuth-bendix"
    # docs/ARCHITECTURE.md: d commutes with a c, so `d a c d^-1` and `a c` are one class
    assert s.equal("d a c d^-1", "a c") is True
    assert s.equal("a c", "c a") is False
    assert s.normal_form("d a c d^-1") == s.normal_form("a c")


@pytest.fixture(scope="module")
def robots_recognition():
    recognition = fg.recognize(examples.get("robots3").presentation)
    # a headline claim (README): a regression must fail, not skip
    assert recognition.name == "Z x F2", "robots3 is no longer recognized as Z x F2"
    return recognition


@settings(max_examples=60, deadline=None)
@given(u=words(4, 30), v=words(4, 30))
def test_robots3_agrees_with_the_isomorphism_to_z_x_f2(solvers, robots_recognition, u, v):
    recognition = robots_recognition
    s = solvers["robots3"]
    iso, standard = recognition.iso, recognition.standard
    same = _z_x_f2_normal_form(standard, iso(u)) == _z_x_f2_normal_form(standard, iso(v))
    assert s.equal(u, v) is same
    assert (s.normal_form(u) == s.normal_form(v)) is same
    # an element written two ways: u times the pull-back of a conjugated Z x F2 relator
    g = iso(v)
    other = u * iso.inverse(standard.relators[0].conjugate(g))
    assert s.equal(u, other) is True
    assert _z_x_f2_normal_form(standard, iso(u)) == _z_x_f2_normal_form(standard, iso(other))


# -- fallbacks and bad input ---------------------------------------------------------------
def test_incomplete_fallback_warns_and_never_says_false():
    P = examples.get("B4").presentation
    with pytest.warns(IncompleteSolverWarning):
        s = word_problem(P, budget=0.05, cache=False)
    assert s.method == "dehn" and s.complete is None and not s.canonical
    assert s.is_identity("s1") is None
    assert s.is_identity("s1 s3 s1^-1 s3^-1") is True


def test_hyperbolic_surface_without_rewriting_gets_complete_dehn(monkeypatch):
    from fpgroups import front_door
    monkeypatch.setattr(front_door, "METHODS",
                        [(name, m) for name, m in front_door.METHODS if name != "knuth-bendix"])
    s = word_problem(examples.get("surface2").presentation, cache=False)
    assert s.method == "dehn" and s.complete is True and s.canonical is False


def test_cache_returns_the_same_solver():
    P = examples.get("Z2").presentation
    assert word_problem(P) is word_problem(P)
    assert word_problem(P, cache=False) is not word_problem(P)


def test_a_cached_solver_cannot_be_changed_by_one_caller_for_the_next():
    P = examples.get("trefoil").presentation
    s = word_problem(P)
    for name, value in (("complete", None), ("canonical", False), ("method", "x"),
                        ("presentation", examples.get("Z2").presentation)):
        with pytest.raises(AttributeError, match="frozen"):
            setattr(s, name, value)
    assert isinstance(s, IsomorphicSolver)     # the wrapped solver is frozen too
    with pytest.raises(AttributeError, match="frozen"):
        s.inner.complete = None
    assert word_problem(P) is s and s.complete is True


def test_without_simplification():
    P = examples.get("robots3").presentation
    s = word_problem(P, simplify=False, cache=False)
    assert s.complete is True
    # no simplification: the ordering search runs P and P with a generator added side by
    # side, and its schedule is measured in work, so the winner is always P itself
    assert not isinstance(s, IsomorphicSolver)
    assert s.certificate["ordering"] == "wreath a A << b B << c C << d D"
    assert s.equal("d a c d^-1", "a c")


def test_bad_input():
    with pytest.raises(SolverError):
        word_problem("<a | a^2>")
    B3 = examples.get("B3").presentation
    with pytest.raises(SolverError):
        RewritingSolver(knuth_bendix(B3, max_rules=20))
    Z2 = examples.get("Z2").presentation
    Q, iso = fg.simplify(examples.get("robots3").presentation)
    with pytest.raises(SolverError):
        IsomorphicSolver(Z2, iso, RewritingSolver(knuth_bendix(Z2)))
    with pytest.raises(fg.UnknownGeneratorError):
        word_problem(Z2).normal_form("a x")


# -- the standard-form route (recognized Z^m x F_k) -------------------------------------------
STANDARD_FORM_GROUPS = ["Z2", "Z3", "ZxF2", "robots3", "robots3_abbreviated", "P3"]


@pytest.mark.parametrize("name", STANDARD_FORM_GROUPS)
def test_front_door_uses_standard_form_for_z_times_free(name):
    s = word_problem(examples.get(name).presentation)
    assert (s.method, s.canonical, s.complete) == ("standard-form", True, True)
    assert isinstance(s, IsomorphicSolver)
    assert s.certificate["isomorphism"].verify().proven


@pytest.mark.parametrize("name", STANDARD_FORM_GROUPS)
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_standard_form_agrees_with_knuth_bendix(solvers, name, data):
    """Two independent complete methods decide equality the same way."""
    fast = word_problem(examples.get(name).presentation)
    kb = solvers[name]
    P = fast.presentation
    u, v = data.draw(words(P.n_generators, 12)), data.draw(words(P.n_generators, 12))
    trivial = Consequence(tuple(Factor(i, e, g) for i, e, g in data.draw(st.lists(
        st.tuples(st.integers(0, len(P.relators) - 1), st.sampled_from([1, -1]),
                  words(P.n_generators, 5)), max_size=3)))).word(P)
    assert fast.equal(u, v) is kb.equal(u, v)
    assert fast.equal(u, u * trivial) is True
    assert fast.normal_form(u * trivial) == fast.normal_form(u)
    assert fast.normal_form(fast.normal_form(u)) == fast.normal_form(u)


def test_standard_form_is_fast_on_long_robot_words():
    import random
    s = word_problem(examples.get("robots3").presentation)
    rng = random.Random(7)
    w = fg.Word([rng.choice([1, 2, 3, 4, -1, -2, -3, -4]) for _ in range(20000)])
    nf = s.normal_form(w)
    assert s.normal_form(nf) == nf
    assert s.equal(w, nf) is True


# -- the front door's cache ------------------------------------------------------------------
def test_cached_hypothesis_solver_does_not_answer_calls_without_the_hypothesis(monkeypatch):
    import warnings

    from fpgroups import front_door
    # leave Knuth-Bendix out so that the hypothesis route is the one taken, every run
    monkeypatch.setattr(front_door, "METHODS",
                        [(n, m) for n, m in front_door.METHODS if n != "knuth-bendix"])
    front_door.clear_cache()
    P = fg.Presentation.parse("<a, b | a^2 b^2 a^-1 b a b^-3>")   # not C'(1/6)
    s = fg.word_problem(P, budget=0.1, dehn_hypothesis="a claim nobody proved")
    assert s.method == "dehn"
    # issue 13.7a: the caller's hypothesis is recorded, never reported as completeness
    assert s.complete is None and s.certificate is None
    assert "a claim nobody proved" in s.hypothesis
    assert s.is_identity("a") is None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plain = fg.word_problem(P, budget=0.1)
    assert plain is not s
    assert plain.complete is not True or "a claim nobody proved" not in str(plain.certificate)


# -- objects that accept evidence check it (issue 13.7a) -------------------------------------
def test_isomorphic_solver_refuses_an_isomorphism_it_cannot_prove():
    P, Q = fg.Presentation.parse("<a | a^4>"), fg.Presentation.parse("<b | b^2>")
    onto = fg.Isomorphism(fg.Homomorphism(P, Q, ["b"]), fg.Homomorphism(Q, P, ["a"]))
    with pytest.raises(fg.SolverError, match="not proven"):
        fg.IsomorphicSolver(P, onto, word_problem(Q))   # before: is_identity("a^2") was True
    with pytest.raises(fg.SolverError, match="Isomorphism and a Solver"):
        fg.IsomorphicSolver(P, "iso", word_problem(Q))
    R, iso = fg.simplify(fg.Presentation.parse("<a, b, c | a b c^-1, [a, b]>"))
    assert fg.IsomorphicSolver(iso.source, iso, word_problem(R)).equal("c", "b a") is True


# -- one budget, deterministic answers (issue 13.9, 13.16) -------------------------------------


def test_same_input_same_solver_on_every_run():
    """A group of order 480 with relators of length 120 completed in 15 of 20 identical calls
    of word_problem(P, budget=2.0) and fell back to Dehn in the other 5."""
    import time
    P = _order_480_with_long_relators()
    assert min(len(r) for r in P.relators) >= 120
    seen = set()
    for _ in range(4):
        start = time.perf_counter()
        s = fg.word_problem(P, budget=2.0, cache=False)
        assert time.perf_counter() - start <= 1.1 * 2.0 + 0.2
        cert = s.certificate
        seen.add((s.method, s.complete, str(cert.get("ordering")), tuple(cert.get("rules", ()))))
    assert len(seen) == 1
    method, complete, _, _ = seen.pop()
    assert (method, complete) == ("knuth-bendix", True)
    inner = s.inner if isinstance(s, IsomorphicSolver) else s
    assert inner.system.size() == 480


@pytest.mark.parametrize("n,k", [(1_000, 3), (10_000, 2), (100_000, 1)])
def test_word_problem_keeps_one_budget_on_long_relators(n, k):
    """word_problem(P, budget=1.0) spent 10x its budget on long relators (simplification,
    recognition and the Dehn automaton were outside it; the automaton was cubic)."""
    import random
    import time
    import tracemalloc
    import warnings
    rng = random.Random(n)
    P = fg.Presentation(["a", "b", "c"], [fg.Word([rng.choice([1, 2, 3, -1, -2, -3])
                                                   for _ in range(n)]) for _ in range(k)])
    start = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
        s = fg.word_problem(P, budget=1.0, cache=False)
    assert time.perf_counter() - start <= 1.1 * 1.0 + 0.2
    assert s.is_identity(P.relators[0].conjugate(P.word("a b"))) is True
    if n == 10_000:           # memory linear in the input (tracemalloc slows it: no timing)
        tracemalloc.start()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
            fg.word_problem(P, budget=1.0, cache=False)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert peak < 3_000 * n * k
