"""Benchmarks: the ordering search on tests/data/groups.json against libsemigroups' shortlex
Knuth-Bendix in the same run, and normal forms of long words.

Run by hand with::

    .venv/bin/python -m pytest tests/benchmarks/test_bench_rewriting.py --benchmark-enable -q -s

``-s`` shows the per-group table (ordering found, rules, our time, libsemigroups' time and
the ratio). libsemigroups comes from the ``bench`` extra (``pip install -e .[bench]``); its
columns are skipped when it is absent.
"""

from __future__ import annotations

import json
import math
import random
import statistics
import time
from datetime import timedelta

import pytest

import fpgroups as fg
from fpgroups.rewriting.ordering_search import search_orderings
from fpgroups.rewriting.orderings import ShortLex
from fpgroups.rewriting.system import knuth_bendix

from _support.data import DATA
from _support.libsemigroups import monoid_presentation


def _known_complete():
    path = DATA / "groups.json"
    return [g for g in json.loads(path.read_text())["groups"]
            if g["finite_complete_rewriting_system_known"] == "yes"]


GROUPS = _known_complete()
IDS = [g["id"] for g in GROUPS]


def _libsemigroups_shortlex(P, seconds):
    """libsemigroups' Knuth-Bendix (shortlex, letters a A b B ... as 0 1 2 3 ...)."""
    ls = pytest.importorskip("libsemigroups_pybind11", reason="needs the bench extra")
    ls.ReportGuard(False)
    p = monoid_presentation(ls, P)
    start = time.perf_counter()
    kb = ls.KnuthBendix(ls.congruence_kind.twosided, p)
    kb.run_for(timedelta(seconds=seconds))
    elapsed = time.perf_counter() - start
    done = kb.finished() and kb.confluent()
    return done, kb.number_of_active_rules(), elapsed, (kb.number_of_classes() if done else None)


def _best_of(fn, repeat):
    best, out = math.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def _check(g, found):
    assert found.confluent, g["id"]
    size = found.system.size()
    assert size == (g["order"] if isinstance(g["order"], int) else math.inf), g["id"]


@pytest.mark.parametrize("g", GROUPS, ids=IDS)
def test_bench_ordering_search(benchmark, g):
    P = fg.Presentation.from_dict(g)
    found = benchmark(search_orderings, P, budget=2.0)
    _check(g, found)


@pytest.mark.parametrize("g", [g for g in GROUPS if g["relators"]],
                         ids=[g["id"] for g in GROUPS if g["relators"]])
def test_bench_libsemigroups_shortlex(benchmark, g):
    P = fg.Presentation.from_dict(g)
    done, rules, _, classes = benchmark(_libsemigroups_shortlex, P, 0.05)
    if done:  # where both finish under shortlex, they agree on rules and on the order
        ours = knuth_bendix(P, max_seconds=1.0)
        assert ours.confluent and len(ours) == rules
        expected = g["order"] if isinstance(g["order"], int) else math.inf
        assert ours.size() == expected
        assert classes == expected or (expected == math.inf and classes > 10 ** 9)


def test_table_against_libsemigroups():
    """Every 'yes' group within 2 s, median < 20 ms; prints the table (run with -s)."""
    try:
        import libsemigroups_pybind11  # noqa: F401
        have_ls = True
    except ImportError:
        have_ls = False
    rows, ours, ratios = [], [], []
    for g in GROUPS:
        P = fg.Presentation.from_dict(g)
        t, found = _best_of(lambda P=P: search_orderings(P, budget=2.0), 3)
        _check(g, found)
        assert t < 2.0, g["id"]
        ours.append(t)
        st, sl = _best_of(lambda P=P: knuth_bendix(P, max_seconds=0.5, progress=False), 3)
        sl_cell = f"{st * 1000:.2f} ms" if sl.confluent else "not done in 0.5 s"
        ls_cell, ratio = "n/a", ""
        if have_ls and P.relators:
            lt, (done, lrules, _, _) = _best_of(lambda P=P: _libsemigroups_shortlex(P, 0.5), 3)
            ls_cell = f"{lt * 1000:.2f} ms ({lrules} rules)" if done else \
                f"not done in 0.5 s ({lrules} rules)"
            if done:
                ratios.append(t / lt)
                ratio = f"{t / lt:.1f}"
        rows.append(f"| {g['id']} | {found.ordering.describe(P.generators)} | "
                    f"{len(found.system)} | {t * 1000:.2f} ms | {sl_cell} | {ls_cell} | {ratio} |")
    median = statistics.median(ours)
    print("\n| group | ordering found | rules | fpgroups search | fpgroups shortlex only | "
          "libsemigroups shortlex | ratio search/libsemigroups |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    print("\n".join(rows))
    print(f"median {median * 1000:.2f} ms, max {max(ours) * 1000:.2f} ms over {len(ours)} groups"
          + (f"; ratio to libsemigroups where both complete: median "
             f"{statistics.median(ratios):.1f}x over {len(ratios)} groups" if ratios else ""))
    assert median < 0.020


# -- normal forms of long words -------------------------------------------------------------
def _random_word(n_gens, length, seed):
    rng = random.Random(seed)
    return fg.Word([rng.choice([x for i in range(1, n_gens + 1) for x in (i, -i)])
                    for _ in range(length)])


def _z_x_f2(v, central=1):
    return v.exponent_sum(central), fg.Word([x for x in v if abs(x) != central])


def test_bench_normal_form_10k_letters_z_x_f2(benchmark):
    """Z x F2 = <a, p, q | [a, p], [a, q]>, shortlex with the central a largest."""
    P = fg.examples.get("ZxF2").presentation
    rws = knuth_bendix(P, ShortLex.from_order(P.generators, ["p", "q", "a"]))
    assert rws.confluent
    w = _random_word(3, 10_000, 1)
    nf = benchmark(rws.normal_form, w)
    assert _z_x_f2(nf) == _z_x_f2(w)
    k = abs(nf.exponent_sum(1))
    assert nf.count([1]) + nf.count([-1]) == k           # the central a^k is collected ...
    assert k == 0 or nf[len(nf) - k:].generators_used() == {1}   # ... at the end


def test_bench_normal_form_robots3_front_door(benchmark):
    """The front door on the robots' presentation: 2,000-letter words (rewriting is
    quadratic here, see the report); checked against Z x F2 through recognize."""
    P = fg.examples.get("robots3").presentation
    s = fg.word_problem(P)
    w = _random_word(4, 2_000, 2)
    nf = benchmark(s.normal_form, w)
    assert s.normal_form(nf) == nf and s.is_identity(nf * w.inverse()) is True
    recognition = fg.recognize(P)
    if recognition is not None and recognition.name == "Z x F2":
        std, iso = recognition.standard, recognition.iso
        a = std.index("a")
        assert _z_x_f2(iso(nf), a) == _z_x_f2(iso(w), a)
