"""Robots keyed by their braids, beside the keys they replace (issue 14, figures).

- robots3 (Figure 6's 7x7 grid), braid keys (Garside's normal form of the words' braids)
  against the present standard-form keys (the front door's confluent rewriting system
  through its verified isomorphism): no slower than 1.5x. k = 20 in full, 8 in CI.
- robots4 and robots5 with braid keys against the same search keyed by free reduction
  (the cheapest key possible; it keys words, not classes, so its 5 "classes" are other
  paths): no slower than 2x, with all k classes pairwise distinct (by the keys, and by the
  motions' braids). On robots5 the free-reduction search runs out of the scene's state
  cap (its word classes multiply) before it finds 5: the time it ran is then printed as
  a lower bound on its time.

CI runs robots3 with k = 8 and robots4; full runs add k = 20 and robots5. Each pair runs
in the same process, one after the other, the better of two runs each in
full (one in CI); the numbers printed are ours, the baseline's and the ratio:

    PLANNING_BENCH_FULL=1 .venv/bin/python -m pytest tests/benchmarks/test_bench_robots.py -s
"""

from __future__ import annotations

import os
import time

import pytest

import fpgroups as fg
from planning import scenarios
from planning.braid_check import braid_distinct_pairs
from planning.errors import SearchBudgetError
from planning.labels import LabelledGraph

FULL = bool(os.environ.get("PLANNING_BENCH_FULL"))
ROUNDS = 2 if FULL else 1


def _best(run, rounds=ROUNDS):
    best, out = float("inf"), None
    for _ in range(rounds):
        t = time.perf_counter()
        out = run()
        best = min(best, time.perf_counter() - t)
    return best, out


def _report(name, ours, theirs, baseline):
    ratio = ours / theirs
    print(f"\n{name}: braid keys {ours:.3f} s, {baseline} {theirs:.3f} s, ratio {ratio:.2f}")
    return ratio


def test_robots3_braid_keys_vs_standard_forms(benchmark):
    k = 20 if FULL else 8
    std, braid = scenarios.robots3(), scenarios.robots3(keys="braid")
    solver = fg.word_problem(std.space.presentation)       # built once, outside the timing
    assert solver.canonical and solver.complete is True

    def run(sc, s):
        # a fresh arc cache each run: both searches label the same arcs
        return sc.run(k=k, solver=s, lgraph=LabelledGraph(sc.graph, sc.space))
    theirs, a = _best(lambda: run(std, solver))
    ours, b = benchmark.pedantic(lambda: _best(lambda: run(braid, braid.solver)),
                                 rounds=1, iterations=1)
    assert [p.cost for p in a] == [p.cost for p in b]
    assert all(p.distinct is True for p in b)
    assert len({braid.solver.class_key(p.word) for p in b}) == k
    assert braid_distinct_pairs([p.points for p in b]) == []
    assert _report(f"robots3 k={k}", ours, theirs, "standard-form keys") <= 1.5


# robots5's pair takes about a minute (its free-reduction baseline runs out of states
# twice): full runs only; CI measures robots4 (tests/planning runs robots5 itself)
@pytest.mark.parametrize("name", ["robots4", "robots5"] if FULL else ["robots4"])
def test_robots_braid_keys_vs_free_reduction(benchmark, name):
    sc = scenarios.get(name)
    free = fg.FreeSolver(fg.Presentation(sc.space.presentation.generators, ()))
    lgraph = LabelledGraph(sc.graph, sc.space)
    # warm-ups label the arcs both searches need (the keys are what is compared)
    sc.run(lgraph=lgraph)
    baseline = "free-reduction keys"
    try:
        sc.run(solver=free, lgraph=lgraph)
        theirs, a = _best(lambda: sc.run(solver=free, lgraph=lgraph))
        assert len(a) == 5
    except SearchBudgetError:
        # free reduction keys words, not classes: on five robots its classes multiply
        # past the scene's state cap (2^27) before 5 reach the goal; the time it ran
        # for is a lower bound on its time
        t = time.perf_counter()
        with pytest.raises(SearchBudgetError):
            sc.run(solver=free, lgraph=lgraph)
        theirs = time.perf_counter() - t
        baseline = "free-reduction keys (out of max_states after; a lower bound)"
    ours, b = benchmark.pedantic(lambda: _best(lambda: sc.run(lgraph=lgraph)), rounds=1,
                                 iterations=1)
    assert len(b) == sc.k == 5
    assert all(p.distinct is True for p in b)
    assert len({sc.solver.class_key(p.word) for p in b}) == 5
    assert braid_distinct_pairs([p.points for p in b]) == []
    assert _report(name, ours, theirs, baseline) <= 2.0
