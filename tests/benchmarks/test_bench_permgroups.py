"""Schreier–Sims orders against sympy's ``PermutationGroup.order()``, and naming finite groups.

Ours and sympy's are timed in the same run on the standard groups recognition matches
against (S7, A7, PSL(2,13), a direct product) and on random 2-generator subgroups of S_10;
the table prints both times and the ratio. Run by hand for numbers::

    .venv/bin/python -m pytest tests/benchmarks/test_bench_permgroups.py --benchmark-enable -q -s

In CI each runs once, as a test (the orders are asserted equal; times only printed).
"""

from __future__ import annotations

import random
import time

import pytest
from sympy.combinatorics import Permutation as SympyPermutation
from sympy.combinatorics import PermutationGroup as SympyGroup

import fpgroups as fg
from fpgroups.permgroups import (PermutationGroup, alternating_group, direct_product, psl2,
                                 symmetric_group)


def _random_group(n: int, seed: int) -> list[tuple[int, ...]]:
    rng = random.Random(seed)
    gens = []
    for _ in range(2):
        p = list(range(n))
        rng.shuffle(p)
        gens.append(tuple(p))
    return gens


CASES = {
    "S7": list(symmetric_group(7).group.generators),
    "A7": list(alternating_group(7).group.generators),
    "PSL(2,13)": list(psl2(13).group.generators),
    "S4 x A5": list(direct_product(symmetric_group(4), alternating_group(5)).group.generators),
    "random S10 #1": _random_group(10, 1),
    "random S10 #2": _random_group(10, 2),
}


def _best_of(f, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def test_schreier_sims_against_sympy():
    lines = [f"{'group':<16}{'order':>10}{'ours ms':>10}{'sympy ms':>10}{'ratio':>8}"]
    for name, gens in CASES.items():
        ours = PermutationGroup(gens).order()
        theirs = SympyGroup([SympyPermutation(list(g)) for g in gens]).order()
        assert ours == theirs, name
        t_ours = _best_of(lambda gens=gens: PermutationGroup(gens).order())
        t_sympy = _best_of(lambda gens=gens: SympyGroup(
            [SympyPermutation(list(g)) for g in gens]).order())
        lines.append(f"{name:<16}{ours:>10}{t_ours * 1e3:>10.1f}{t_sympy * 1e3:>10.1f}"
                     f"{t_ours / t_sympy:>8.2f}")
    print("\n" + "\n".join(lines))


@pytest.mark.parametrize("name", ["S4", "A5", "Q8", "D10"])
def test_bench_recognize_finite(benchmark, name):
    P = fg.examples.get(name).presentation
    r = benchmark(fg.recognize_finite, P)
    assert r is not None and r.name == name
