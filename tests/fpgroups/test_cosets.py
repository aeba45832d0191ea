"""Coset enumeration: tables re-checked by separate code, orders, budgets, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import fpgroups as fg
from fpgroups.cosets import CosetEnumeration, CosetTable, enumerate_cosets, verify_table

DATA = Path(__file__).resolve().parents[1] / "data"
A5 = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^5>")


def _finite_groups():
    return json.loads((DATA / "finite_groups.json").read_text())["groups"]


@pytest.mark.parametrize("strategy", ["hlt", "felsch", "auto"])
def test_a5_order_and_subgroup_indices(strategy):
    assert enumerate_cosets(A5, strategy=strategy).index == 60
    assert enumerate_cosets(A5, ["a"], strategy=strategy).index == 30
    assert enumerate_cosets(A5, ["b"], strategy=strategy).index == 20
    assert enumerate_cosets(A5, ["a", "b"], strategy=strategy).index == 1


def test_permutations_are_the_action():
    T = enumerate_cosets(A5, ["b"])
    perms = T.permutations()
    assert len(perms) == 2 and all(sorted(p) == list(range(20)) for p in perms)
    # b fixes coset 0 (it is in the subgroup); a moves it
    assert perms[1][0] == 0 and perms[0][0] != 0
    for w in ["a b a", "b^-1 a b a", "(a b)^5", "a^2"]:
        c = 0
        for x in A5.word(w):
            p = perms[abs(x) - 1]
            c = p[c] if x > 0 else p.index(c)
        assert c == T.coset_of(w)


def test_transversal_is_shortlex_least_and_reaches_its_coset():
    T = enumerate_cosets(A5)
    words = T.transversal()
    assert words[0] == fg.Word()
    assert [T.coset_of(w) for w in words] == list(range(T.index))
    keys = [(len(w), [2 * (x - 1) if x > 0 else -2 * x - 1 for x in w]) for w in words]
    assert keys == sorted(keys)


@pytest.mark.parametrize("group", [g for g in _finite_groups() if g["order"] <= 20_000],
                         ids=lambda g: g["name"])   # the larger ones: tests/benchmarks
def test_orders_of_the_catalogue(group):
    P = fg.Presentation.parse(group["presentation"])
    T = enumerate_cosets(P, max_seconds=60)
    assert T.index == group["order"]
    T.verify()


def test_verifier_refuses_broken_tables():
    T = enumerate_cosets(A5)
    good = np.array(T.table)
    verify_table(good, 2, A5.relators, ())
    for edit in ("swap", "hole", "relator"):
        bad = good.copy()
        if edit == "swap":
            bad[0, 0], bad[1, 0] = bad[1, 0], bad[0, 0]
        elif edit == "hole":
            bad[5, 2] = -1
        else:
            bad = np.concatenate([bad, bad + 60])   # two copies: not transitive
        with pytest.raises(fg.VerificationError):
            CosetTable(A5, (), bad)
    with pytest.raises(fg.VerificationError) as err:
        verify_table(good, 2, A5.relators, (A5.word("a"),))
    assert err.value.check == "subgroup"


def test_budget_stopped_enumeration_reports_no_index():
    P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")     # Z^2: infinite
    with pytest.raises(fg.EnumerationBudgetError) as err:
        enumerate_cosets(P, max_cosets=500)
    assert "max_cosets=500" in str(err.value) and isinstance(err.value, fg.BudgetExceededError)
    with pytest.raises(fg.EnumerationBudgetError):
        enumerate_cosets(P, max_seconds=0.05)
    E = CosetEnumeration(P, max_cosets=500)
    E.run(max_seconds=5)
    assert E.stopped_by == "max_cosets" and not E.finished
    with pytest.raises(fg.EnumerationBudgetError):
        E.result()


def test_bad_input_names_the_argument():
    with pytest.raises(fg.UnknownGeneratorError) as err:
        enumerate_cosets(A5, ["c"])
    assert err.value.name == "c"
    for kwargs, name in [({"max_cosets": 0}, "max_cosets"), ({"max_cosets": True}, "max_cosets"),
                         ({"strategy": "fast"}, "strategy"), ({"max_seconds": -1}, "max_seconds")]:
        with pytest.raises(fg.InvalidArgumentError, match=name):
            enumerate_cosets(A5, **kwargs)
    with pytest.raises(fg.InvalidArgumentError, match="presentation"):
        enumerate_cosets("<a | a^2>")


# -- orders ------------------------------------------------------------------------------
import math  # noqa: E402

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from fpgroups import testing as fg_testing  # noqa: E402
from fpgroups.cosets import FiniteSolver, order, permutation_order, power_relator  # noqa: E402

SMALL = {"S3": 6, "Q8": 8, "D10": 10, "S4": 24, "A5": 60, "Fib25": 11}


@pytest.mark.parametrize("name", sorted(SMALL))
@pytest.mark.parametrize("knuth_bendix", [False, True])
def test_orders_of_small_finite_groups(name, knuth_bendix):
    P = fg.examples.get(name).presentation
    assert order(P, knuth_bendix=knuth_bendix) == SMALL[name] == P.order()


def test_infinite_and_trivial_orders():
    assert order(fg.Presentation.parse("<a, b | a b a^-1 b^-1>")) == math.inf
    assert order(fg.Presentation.parse("<a>")) == math.inf
    assert order(fg.Presentation.parse("<>")) == 1
    assert order(fg.Presentation.parse("<a, b | a, b>")) == 1


def test_order_undecided_within_budget_raises():
    # the (3,3,3) triangle group: infinite, with finite abelianization, and no finite
    # confluent shortlex system found in the budget
    P = fg.Presentation.parse("<a, b | a^3, b^3, (a b)^3>")
    with pytest.raises(fg.EnumerationBudgetError, match="max_seconds"):
        order(P, max_seconds=0.3)
    with pytest.raises(fg.EnumerationBudgetError, match="max_cosets"):
        order(P, max_seconds=None, knuth_bendix=False, max_cosets=2000)


def test_cyclic_subgroup_route_needs_the_full_power():
    # the Klein four group: u = a with a^6, but |a| = 2, and a's permutation of the two
    # cosets of <a> is trivial, so the route must fall back to the trivial subgroup
    P = fg.Presentation.parse("<a, b | a^6, b^2, (a b)^2, a^2>")
    assert power_relator(P) == (fg.Word([1]), 6)
    T = enumerate_cosets(P, ["a"])
    assert permutation_order(T, fg.Word([1])) == 1
    assert order(P, knuth_bendix=False) == 4


def test_sympy_agrees_on_orders():
    from sympy.combinatorics.fp_groups import FpGroup  # noqa: F401 (sympy: a base dependency)
    for text in ["<a, b | a^2, b^3, (a b)^4>", "<a, b | a^3, b^3, (a b)^2>",
                 "<a, b | a^4, b^2, (a b)^2>", "<a, b, c | a^2, b^2, c^2, (a b)^3, (b c)^3, "
                 "(a c)^2>", "<a, b | a^5, b^5, a b a^-1 b^-1>"]:
        P = fg.Presentation.parse(text)
        assert order(P, knuth_bendix=False) == P.to_sympy().order(), text


@settings(max_examples=12, deadline=None, database=None)
@given(data=st.data())
def test_orders_are_invariant_under_tietze_chains(data):
    name = data.draw(st.sampled_from(["S3", "Q8", "D10", "A5"]))
    P = fg.examples.get(name).presentation
    Q, iso = data.draw(fg_testing.tietze_chains(P, max_moves=4))
    assert order(Q, knuth_bendix=False, max_seconds=60) == SMALL[name]


# -- the finite solver -------------------------------------------------------------------
@settings(max_examples=40, deadline=None, database=None)
@given(data=st.data())
def test_finite_solver_agrees_with_knuth_bendix(data):
    name = data.draw(st.sampled_from(sorted(SMALL)))
    P = fg.examples.get(name).presentation
    s, rws = _finite_and_kb(name)
    u = data.draw(fg_testing.words(P, max_length=30))
    v = data.draw(fg_testing.words(P, max_length=30))
    same = rws.normal_form(u) == rws.normal_form(v)
    assert s.equal(u, v) is same
    assert (s.normal_form(u) == s.normal_form(v)) is same
    assert s.table.coset_of(s.normal_form(u)) == s.element(u)


_SOLVERS: dict = {}


def _finite_and_kb(name):
    if name not in _SOLVERS:
        P = fg.examples.get(name).presentation
        rws = fg.knuth_bendix(P, max_seconds=20)
        assert rws.confluent
        _SOLVERS[name] = (FiniteSolver.build(P), rws)
    return _SOLVERS[name]


def test_finite_solver_normal_forms_are_shortlex_least():
    s, _ = _finite_and_kb("S4")
    assert s.size() == 24 and s.method == "coset-enumeration" and s.certificate["order"] == 24
    forms = s.table.transversal()
    assert len(set(forms)) == 24 and s.normal_form("") == fg.Word()
    for w in forms:
        assert s.normal_form(w) == w


def test_finite_solver_refuses_what_it_cannot_prove():
    P = fg.Presentation.parse("<a | a^4>")
    # a hand-made action on 2 points: valid (a^4 fixes both) but not the regular one
    hand = CosetTable(P, (), np.array([[1, 1], [0, 0]]))
    assert not hand.enumerated
    with pytest.raises(fg.SolverError, match="at least its size"):
        FiniteSolver(hand)
    with pytest.raises(fg.SolverError, match="trivial subgroup"):
        FiniteSolver(enumerate_cosets(P, ["a^2"]))
    with pytest.raises(fg.SolverError):
        FiniteSolver("not a table")
    assert FiniteSolver(enumerate_cosets(P)).size() == 4


def test_runner_contract_resumes_to_the_same_index():
    P = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^7, [a, b]^4>")
    for strategy in ("hlt", "felsch", "auto"):
        E = CosetEnumeration(P, strategy=strategy)
        E.run(max_steps=3)
        assert E.stopped_by == "steps" and not E.finished
        with pytest.raises(fg.EnumerationBudgetError):
            E.result()
        E.run_until(lambda r: r.defined > 50)
        E.run_for(30)
        assert E.finished and E.stopped_by == "finished" and E.result().index == 168


def test_m12_over_a_cyclic_subgroup():
    """M12's order from 8,640 cosets of <a b> (|a b| = 11 shown by its permutation)."""
    P = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^11, [a, b]^6, (a b a b a b^-1)^6>")
    T = enumerate_cosets(P, ["a b"], max_seconds=120)
    assert T.index == 8640 and permutation_order(T, P.word("a b")) == 11


# -- the command line --------------------------------------------------------------------
def test_cli_order_and_cosets(capsys):
    from fpgroups.cli import main
    assert main(["order", "A5", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["order"] == 60
    assert main(["order", "Z2"]) == 0
    assert "infinite" in capsys.readouterr().out
    assert main(["cosets", "<a, b | a^2, b^3, (a b)^5>", "--subgroup", "b", "--table",
                 "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["index"] == 20 and len(data["table"]) == 20
    assert main(["cosets", "<a, b | a^2, b^3, (a b)^5>", "--subgroup", "a, b"]) == 0
    assert "index         1" in capsys.readouterr().out
    assert main(["cosets", "A5", "--subgroup", "c"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "unknown generator 'c'" in err
    assert main(["cosets", "Z2", "--max-cosets", "100"]) == 2
    assert "max_cosets=100" in capsys.readouterr().err
    assert main(["order", "<a, b | a^3, b^3, (a b)^3>", "--budget", "0.2"]) == 2
    assert "not found" in capsys.readouterr().err


# -- the front door keeps its budget ---------------------------------------------------------
@pytest.mark.parametrize("which", ["order480", "M12"])
def test_front_door_keeps_its_budget_on_finite_groups(which):
    """Issue 16: relators of length 120 made the front door overrun its 2 s budget."""
    import time
    import warnings
    from _support.long_relators import order_480_with_long_relators
    P = (order_480_with_long_relators() if which == "order480" else
         fg.Presentation.parse("<a, b | a^2, b^3, (a b)^11, [a, b]^6, (a b a b a b^-1)^6>"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
        start = time.perf_counter()
        s = fg.word_problem(P, budget=2.0, cache=False)
        elapsed = time.perf_counter() - start
    assert elapsed <= 1.1 * 2.0 + 0.2, f"{which}: {elapsed:.2f} s for a budget of 2 s"
    for r in P.relators:
        assert s.is_identity(r) is True
    assert s.complete in (True, None) and s.is_identity("a") is not True


@pytest.mark.parametrize("text", ["<a | a>", "<a, b | a, b a^2>", "<|>"])
def test_trivial_groups_that_simplify_to_no_generators_get_a_solver(text):
    # the front door enumerates on the simplified presentation, which has no generators
    # here: the table is (1, 0) and the solver complete (it raised VerificationError)
    P = fg.Presentation.parse(text)
    assert fg.enumerate_cosets(P).index == 1
    s = fg.word_problem(P, cache=False)
    assert s.complete is True
    for g in P.generators:
        assert s.is_identity(g) is True


# -- the upper bound re-proven from the table alone (fpgroups.cosets.upper_bound) ---------
@pytest.mark.parametrize("text, index", [
    ("<a, b | a^2, b^3, (a b)^7, [a, b]^4>", 168),              # PSL(2,7)
    ("<a, b | a^4, a^2 b^-2, b a b^-1 a>", 8),                  # Q8
    ("<a, b | a^2, b^3, (a b)^3>", 12),                         # A4
    ("<a, b | a^2, b^2, (a b)^3>", 6),                          # S3
])
def test_the_deduction_closure_proves_the_index_upper_bound(text, index):
    T = fg.enumerate_cosets(fg.Presentation.parse(text))
    assert T.index == index and T.prove_upper_bound() is True


def test_the_deduction_closure_refuses_a_false_upper_bound():
    # the action of Z/6 = <a | a^6> on the cosets of <a^3>... given as a table of the
    # trivial subgroup: a valid action (index >= 3) but index 6, so no proof of <= 3
    P = fg.Presentation.parse("<a | a^6>")
    T = CosetTable(P, (), np.array([[1, 2], [2, 0], [0, 1]]))
    assert T.prove_upper_bound() is False
    # the same table for the subgroup <a^3>: the bound holds and is proven
    assert CosetTable(P, ("a^3",), np.array([[1, 2], [2, 0], [0, 1]])).prove_upper_bound()


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 12), st.integers(1, 12))
def test_the_closure_never_proves_more_than_the_truth(m, k):
    # Z/m acting on Z/gcd-many cosets: the table of <a | a^m> on d | m points proves the
    # bound exactly when d == m (trivial subgroup) or when H = <a^d> is given
    d = math.gcd(m, k)
    table = np.array([[(c + 1) % d, (c - 1) % d] for c in range(d)])
    P = fg.Presentation.parse(f"<a | a^{m}>")
    assert CosetTable(P, (), table).prove_upper_bound() is (d == m)
    assert CosetTable(P, (f"a^{d}",), table).prove_upper_bound() is True


def test_a_hand_made_quotient_table_cannot_pose_as_the_regular_representation():
    # review: Z/2's table for Z/4 = <a | a^4> once passed as 'enumerated' through a
    # constructor field, and FiniteSolver then said a^2 = 1 with complete=True
    from fpgroups.cosets import FiniteSolver
    from fpgroups.errors import SolverError
    P = fg.Presentation.parse("<a | a^4>")
    with pytest.raises(TypeError):
        CosetTable(P, (), np.array([[1, 1], [0, 0]]), provenance=object())
    T = CosetTable(P, (), np.array([[1, 1], [0, 0]]))
    assert not T.enumerated and T.prove_upper_bound() is False
    with pytest.raises(SolverError, match="at least its size"):
        FiniteSolver(T)
    # a hand-made table whose upper bound the closure proves is accepted
    S = FiniteSolver(CosetTable(P, (), np.array([[1, 3], [2, 0], [3, 1], [0, 2]])))
    assert S.size() == 4 and S.is_identity("a^2") is False and S.is_identity("a^4")
