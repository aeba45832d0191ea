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
