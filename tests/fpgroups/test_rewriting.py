"""Knuth-Bendix completion, orderings, rewriting systems and the ordering search."""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import examples
from fpgroups.rewriting.completion import KnuthBendix
from fpgroups.errors import FPGroupsError, NotProvenError, UnknownGeneratorError
from fpgroups.rewriting.ordering_search import (candidate_orderings, search_orderings,
                                                search_with_new_generator)
from fpgroups.rewriting.orderings import CustomOrdering, ShortLex, Wreath, as_ordering
from fpgroups.proofs import Consequence, Factor
from fpgroups.rewriting.system import RewritingSystem, knuth_bendix

from _support.data import DATA
FINITE = [n for n in examples.names() if isinstance(examples.get(n).facts["order"], int)]
SMALL_FINITE = [n for n in FINITE if n != "Fib25"]  # sympy's coset enumeration stalls on F(2,5)


def _groups_json():
    path = DATA / "groups.json"
    return json.loads(path.read_text())["groups"]


@pytest.fixture(scope="module")
def systems():
    """A confluent system for every catalogue group where the ordering search finds one."""
    out = {}
    for name in examples.names():
        found = search_orderings(examples.get(name).presentation, budget=0.3)
        if found.confluent:
            out[name] = found.system
    return out


def words(n_gens, max_size=30):
    letters = st.sampled_from([x for i in range(1, n_gens + 1) for x in (i, -i)])
    return st.lists(letters, max_size=max_size).map(fg.Word)


# -- finite groups: number of normal forms = order ------------------------------------------
@pytest.mark.parametrize("name", FINITE)
def test_normal_forms_count_the_order(systems, name):
    ex = examples.get(name)
    rws = systems[name]
    assert rws.confluent and rws.check_confluence()
    assert rws.size() == ex.facts["order"]
    assert len(list(rws.normal_forms(ex.facts["order"]))) == ex.facts["order"]


@pytest.mark.parametrize("name", SMALL_FINITE)
def test_order_agrees_with_sympy_coset_enumeration(systems, name):
    P = examples.get(name).presentation
    assert systems[name].size() == P.to_sympy().order()


def test_infinite_groups_have_infinitely_many_normal_forms(systems):
    for name, rws in systems.items():
        if examples.get(name).facts["order"] == "infinite":
            assert rws.size() == math.inf, name


# -- Q8: the presentation sympy gets wrong ----------------------------------------------------
def test_q8_is_handled_correctly():
    P = examples.get("Q8").presentation
    rws = knuth_bendix(P)
    assert rws.confluent and rws.check_confluence()
    assert rws.size() == 8
    assert rws.normal_form("a^4") == rws.normal_form("a^-4") == fg.Word()
    a = P.word("a")
    for i in range(-8, 9):
        for j in range(-8, 9):
            assert rws.equal(a ** i, a ** j) is ((i - j) % 4 == 0)
    assert rws.equal("a^2", "b^2") and rws.equal("b^-1 a b", "a^-1")


# -- the catalogue in tests/data: every 'yes' group completes ---------------------------------
def test_every_known_complete_group_completes_within_2s():
    for g in _groups_json():
        if g["finite_complete_rewriting_system_known"] != "yes":
            continue
        P = fg.Presentation.from_dict(g)
        found = search_orderings(P, budget=2.0)
        assert found.confluent, g["id"]
        assert found.seconds < 2.0, (g["id"], found.seconds)
        assert found.system.check_confluence(), g["id"]
        if isinstance(g["order"], int):
            assert found.system.size() == g["order"], g["id"]
        else:
            assert found.system.size() == math.inf, g["id"]


# -- laws (hypothesis) ---------------------------------------------------------------------------
LAW_GROUPS = ["robots3", "Q8", "surface2", "BS12", "A5", "heisenberg", "triangle_245"]


@pytest.mark.parametrize("name", LAW_GROUPS)
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_normal_form_laws(systems, name, data):
    rws = systems[name]
    P = rws.presentation
    n = P.n_generators
    w = data.draw(words(n))
    nf = rws.normal_form(w)
    assert rws.normal_form(nf) == nf                           # idempotent
    assert rws.normal_form(nf * w.inverse()) == fg.Word()      # equal to w in the group
    # products of conjugates of relators are trivial, and inserting one changes nothing
    factors = data.draw(st.lists(st.tuples(st.integers(0, len(P.relators) - 1),
                                           st.sampled_from([1, -1]), words(n, 8)),
                                 max_size=4))
    proof = Consequence(tuple(Factor(i, e, g) for i, e, g in factors))
    trivial = proof.word(P)
    assert rws.is_identity(trivial) is True
    k = data.draw(st.integers(0, len(w)))
    assert rws.normal_form(w[:k] * trivial * w[k:]) == nf      # equal words, equal forms


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["B3", "B4", "figure_eight", "triangle_237", "heisenberg"]),
       st.integers(1, 60), st.floats(0.0, 0.01))
def test_a_stopped_run_never_claims_confluence(name, max_rules, seconds):
    rws = knuth_bendix(examples.get(name).presentation, max_rules=max_rules,
                       max_seconds=seconds)
    if rws.stopped_by is not None:
        assert rws.confluent is False
    if rws.confluent:
        assert rws.check_confluence()


def test_stop_reasons():
    B3 = examples.get("B3").presentation
    assert knuth_bendix(B3, max_rules=40).stopped_by == "max_rules"
    assert knuth_bendix(B3, max_seconds=0.001).stopped_by == "max_seconds"
    assert knuth_bendix(B3, stop=lambda kb: len(kb.rules) > 20).stopped_by == "stop"
    short = knuth_bendix(examples.get("A5").presentation, max_length=3, max_seconds=1)
    assert not short.confluent and short.stopped_by == "max_length"
    with pytest.raises(NotProvenError):
        short.size()
    assert short.count_irreducible() >= 60  # irreducible words bound the order from above


def test_runner_is_resumable():
    P = examples.get("surface2").presentation
    kb = KnuthBendix(P, "recursive")
    while not kb.finished:
        kb.run_for(0.0001)
    whole = knuth_bendix(P, "recursive")
    assert kb.confluent and set(kb.rules) == set(whole._table)


def test_check_confluence_finds_a_counterexample():
    P = fg.Presentation.parse("<a | a^3>")
    half = RewritingSystem(P, [((1, 1), (-1,))])
    check = half.check_confluence()
    assert not half.confluent and not check and check.counterexample is not None
    word, left, right = check.counterexample
    assert left != right
    assert RewritingSystem(P, [((1, 1), (-1,)), ((-1, -1), (1,))]).confluent


def test_check_confluence_rejects_a_missing_relation():
    P = fg.Presentation.parse("<a | a^2>")
    assert not RewritingSystem(P, []).check_confluence()   # a^2 does not rewrite to 1


def test_rules_and_certificate():
    rws = knuth_bendix(examples.get("ZxF2").presentation)
    assert len(rws) == 14 and rws.confluent  # 14 rules under a A p P q Q (docs/ARCHITECTURE.md)
    assert rws.rules[0] == ((1, -1), ())
    d = rws.to_dict()
    assert d["confluent"] and d["ordering"] == "shortlex a < A < p < P < q < Q"
    assert "p a -> a p" in d["rules"]


def test_non_confluent_answers_are_not_negative():
    rws = knuth_bendix(examples.get("B3").presentation, max_rules=30)
    assert not rws.confluent
    assert rws.is_identity("s1") is None and rws.equal("s1", "s2") is None
    assert rws.is_identity("s1 s1^-1") is True


# -- orderings ------------------------------------------------------------------------------
ORDERINGS = [ShortLex.default(3), ShortLex.from_order("abc", ["c", "a", "B"]),
             Wreath.recursive("abc"), Wreath.recursive("abc", ["c", "b", "a"]),
             Wreath.from_levels("abc", {"a": 2, "b": 1, "c": 2})]


@pytest.mark.parametrize("order", ORDERINGS, ids=lambda o: o.describe("abc"))
@settings(max_examples=60, deadline=None)
@given(u=words(3, 8), v=words(3, 8), x=words(3, 4), y=words(3, 4))
def test_orderings_are_total_and_compatible(order, u, v, x, y):
    if u == v:
        assert not order.less(u, v)
        return
    assert order.less(u, v) != order.less(v, u)
    assert not order.less(u, fg.Word())
    if order.less(u, v):  # compatibility with concatenation (on letter sequences)
        assert order.less(x.letters + u.letters + y.letters, x.letters + v.letters + y.letters)


def test_ordering_inputs():
    gens = ("a", "b")
    assert as_ordering(None, gens) == ShortLex.default(2)
    assert as_ordering(["b", "a"], gens).describe(gens) == "shortlex b < B < a < A"
    assert as_ordering(["b", -1], gens).describe(gens) == "shortlex b < B < A < a"
    assert as_ordering("wreath", gens) == Wreath.recursive(gens)
    with pytest.raises(UnknownGeneratorError):
        ShortLex.from_order(gens, ["c"])
    with pytest.raises(FPGroupsError):
        as_ordering("lexicographic", gens)
    with pytest.raises(FPGroupsError):
        as_ordering(ShortLex.default(3), gens)
    with pytest.raises(FPGroupsError):
        ShortLex.from_order(gens, ["a", "a"])
    with pytest.raises(FPGroupsError):
        knuth_bendix("<a | a^2>")


def test_custom_ordering():
    P = fg.Presentation.parse("<a, b | a^2, b^2, (a b)^3>")
    custom = CustomOrdering(2, lambda w: (len(w), [-x for x in w]), "shortlex reversed")
    rws = knuth_bendix(P, custom)
    assert rws.confluent and rws.size() == 6


# -- the ordering search ----------------------------------------------------------------------
def test_candidates_start_with_the_promising_ones():
    P = examples.get("surface2").presentation
    first = [o.describe(P.generators) for o in list(candidate_orderings(P))[:2]]
    assert first == ["shortlex a < A < b < B < c < C < d < D",
                     "wreath a A << b B << c C << d D"]


def test_search_reports_the_winner_and_attempts():
    found = search_orderings(examples.get("BS12").presentation, budget=1.0)
    assert found.confluent and isinstance(found.ordering, Wreath)
    assert any(a.outcome == "confluent" for a in found.attempts)
    assert "wreath" in found.describe()
    nothing = search_orderings(examples.get("B4").presentation, budget=0.05)
    assert not nothing.confluent and nothing.system is None
    assert "no confluent system" in nothing.describe()


def test_parallel_search():
    found = search_orderings(examples.get("surface3").presentation, budget=2.0, processes=2)
    assert found.confluent and found.system.check_confluence()
    assert found.system.size() == math.inf


def test_stretch_b3_and_trefoil_with_a_new_generator():
    for name in ("B3", "trefoil"):
        P = examples.get(name).presentation
        found, iso = search_with_new_generator(P, budget=1.5)
        assert found.confluent and found.system.check_confluence()
        assert iso.source == P and iso.target == found.presentation
        assert iso.verify().proven
        rws = found.system
        # the braid relation holds, and a generator has infinite order (as in B3)
        x, y = P.word([1]), P.word([2])
        assert rws.is_identity(iso(x * y * x * (y * x * y).inverse())) is True
        assert rws.is_identity(iso(x ** 6)) is False


# -- command line ----------------------------------------------------------------------------
def test_cli_kb(capsys):
    from fpgroups.cli import main
    assert main(["kb", "<a, b | a^4, a^2 = b^2, b^-1 a b a>", "--word", "a^-4", "--rules"]) == 0
    out = capsys.readouterr().out
    assert "confluent     True" in out and "order         8" in out and "a^-4  ->  1" in out
    assert main(["kb", "--example", "surface2", "--ordering", "recursive", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["confluent"] and data["order"] == "inf"
    assert main(["kb", "--example", "B4", "--budget", "0.05"]) == 0
    assert "confluent     False" in capsys.readouterr().out
    assert main(["kb"]) == 2


# -- time budgets inside long steps (review: <a | a^300> took 5.8 s on a 0.5 s budget) ----
@pytest.mark.parametrize("n", [300, 1000])
def test_budget_is_honoured_inside_long_steps(n):
    import time
    P = fg.Presentation.parse(f"<a | a^{n}>")
    t = time.perf_counter()
    rws = knuth_bendix(P, max_seconds=0.3)
    elapsed = time.perf_counter() - t
    assert elapsed < 0.3 * 3 + 0.5, f"knuth_bendix(max_seconds=0.3) took {elapsed:.2f} s"
    assert rws.stopped_by == "max_seconds" and rws.confluent is False
    t = time.perf_counter()
    fg.word_problem(P, budget=0.5)
    assert time.perf_counter() - t < 0.5 * 3 + 0.5


def test_runs_cut_inside_long_steps_resume_to_the_same_system():
    P = fg.Presentation.parse("<a, b | a^40, b^2, (a b)^2>")     # D40: long relator
    kb = KnuthBendix(P)
    runs = 0
    while not kb.finished:
        kb.run_for(0.0003)
        runs += 1
        assert kb.confluent is False or kb.finished
    whole = knuth_bendix(P)
    assert runs > 1 and kb.confluent and whole.confluent
    assert set(kb.rules) == set(whole._table)
    assert RewritingSystem.from_runner(kb).size() == 80


def test_interrupted_rewriting_keeps_an_equal_partial_word():
    from fpgroups.rewriting.completion import _OutOfTime, reduce_with_trie
    root: dict = {}
    node = root
    for c in "b" + "a" * 5:          # reversed left side: rule a^5 b -> b
        node = node.setdefault(c, {})
    node[""] = "b"
    node = root.setdefault("a", {}).setdefault("b", {})   # rule b a -> a b
    node[""] = "ab"
    s = ("ba" * 300) + "b"
    with pytest.raises(_OutOfTime) as info:
        reduce_with_trie(root, s, deadline=0.0)           # already past: stops at 256
    out = info.value
    assert out.word[:out.irreducible] == reduce_with_trie(root, out.word[:out.irreducible])
    assert reduce_with_trie(root, out.word, None, out.irreducible) == reduce_with_trie(root, s)


# -- hand-made rewriting systems ---------------------------------------------------------
def test_hand_made_rules_that_do_not_hold_are_never_certified():
    # a -> 1 is confluent and makes a^3 rewrite to 1, but it presents the trivial group,
    # not Z/3: the system must not claim that a is trivial in <a | a^3>
    P = fg.Presentation.parse("<a | a^3>")
    rws = RewritingSystem(P, [((1,), ()), ((-1,), ())])
    assert rws.confluent and not rws.rules_hold
    assert rws.is_identity("a") is None and rws.equal("a", "a^2") is None
    with pytest.raises(fg.SolverError, match="not shown to hold"):
        fg.RewritingSolver(rws)


def test_hand_made_rules_that_are_relators_hold():
    P = fg.Presentation.parse("<a | a^3>")
    rws = RewritingSystem(P, [((1, 1), (-1,)), ((-1, -1), (1,))])
    assert rws.confluent and rws.rules_hold
    assert fg.RewritingSolver(rws).is_identity("a^3") is True
    assert fg.knuth_bendix(P).rules_hold


def test_confluent_true_from_the_caller_is_rechecked():
    P = fg.Presentation.parse("<a | a^2>")
    assert not RewritingSystem(P, [], confluent=True).confluent   # a^2 is not rewritten


def test_hand_made_system_without_ordering_does_not_loop():
    # a -> b, b -> a never terminates; the check must say so instead of looping
    P = fg.Presentation.parse("<a, b | a b^-1>")
    rws = RewritingSystem(P, [((1,), (2,)), ((2,), (1,))])
    assert not rws.confluent
    assert "termination" in rws.check_confluence().reason


def test_bad_rules_and_systems_raise_typed_errors():
    P = fg.Presentation.parse("<a | a^2>")
    with pytest.raises(fg.FPGroupsError, match="pair"):
        RewritingSystem(P, [((1,),)])
    with pytest.raises(fg.SolverError, match="RewritingSystem"):
        fg.RewritingSolver(5)


def test_size_of_a_system_whose_rules_do_not_hold_is_refused():
    # <a | a^6> with a^2 -> 1, a^-1 -> a: confluent, but the quotient Z/2 is not the group
    P = fg.Presentation.parse("<a | a^6>")
    rws = RewritingSystem(P, [((1, 1), ()), ((-1,), (1,))])
    assert rws.confluent and not rws.rules_hold
    with pytest.raises(NotProvenError, match="quotient"):
        rws.size()
    assert fg.knuth_bendix(P).size() == 6
