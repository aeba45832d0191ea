"""Benchmark: low-index subgroups of index <= 5 of the figure-eight knot group and the
Borromean rings' group, ours (``fg.low_index_subgroups``) beside Culler-Dunfield's
``low_index`` package (C++, one thread) in the same run, with the same counts.

Goal (issue 16): within 20 times ``low_index``. Each case prints ours, theirs and the
ratio (best of 3 runs each). Run with
``.venv/bin/python -m pytest tests/benchmarks/test_bench_subgroups.py --benchmark-enable -s -q``.
"""

from __future__ import annotations

import time
from collections import Counter

import pytest

import fpgroups as fg

# the same presentations as tests/fpgroups/test_subgroups.py, which checks them against
# topo's LinkComplement groups of the figure-eight knot and the Borromean rings
FIGURE_EIGHT = fg.Presentation.parse("<a, b | a b a^-1 b^-1 a b^-1 a^-1 b a b^-1>")
BORROMEAN = fg.Presentation.parse(
    "<a, b, c, d | d^-1 c a^-1 d c^-1 a, a d c^-1 b d^-1 b^-1, "
    "a^-1 b c^-1 d c b^-1 d^-1 c>")

CASES = {"figure-eight": FIGURE_EIGHT, "borromean": BORROMEAN}
INDEX = 5
GOAL = 20


def theirs(P: fg.Presentation, n: int) -> dict[int, int]:
    low_index = pytest.importorskip("low_index", reason="low_index is in the test extra "
                                    "(pip install -e .[test])")
    reps = low_index.permutation_reps(P.n_generators, [list(r.letters) for r in P.relators],
                                      [], n, num_threads=1)
    c = Counter(len(r[0]) for r in reps)
    return {i: c.get(i, 0) for i in range(1, n + 1)}


def ours(P: fg.Presentation, n: int) -> dict[int, int]:
    c = Counter(H.index for H in fg.low_index_subgroups(P, n))
    return {i: c.get(i, 0) for i in range(1, n + 1)}


def best_of(fn, *args, repeat: int = 3) -> tuple[float, object]:
    """The least time of ``repeat`` runs (one run when the first takes over 0.5 s)."""
    times: list[float] = []
    while len(times) < repeat:
        t = time.perf_counter()
        out = fn(*args)
        times.append(time.perf_counter() - t)
        if times[0] > 0.5:
            break
    return min(times), out


@pytest.mark.parametrize("name", list(CASES))
def test_low_index_against_the_low_index_package(name, benchmark):
    P = CASES[name]
    t_theirs, counts_theirs = best_of(theirs, P, INDEX)
    t_ours, counts_ours = benchmark.pedantic(best_of, args=(ours, P, INDEX), rounds=1,
                                             iterations=1)
    assert counts_ours == counts_theirs
    ratio = t_ours / t_theirs
    print(f"\n{name} index <= {INDEX}: {counts_ours}; ours {t_ours * 1e3:.1f} ms, "
          f"low_index {t_theirs * 1e3:.2f} ms, ratio {ratio:.1f} (goal {GOAL})")
