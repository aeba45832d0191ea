"""Speed of the Smith normal form on dense matrices (issue 13, item 10).

Ours (elimination modulo twice a maximal minor, unit pivots on numpy object arrays) beside
two baselines in the same run: the plain integer reduction it replaces past 400 entries
(``_smith_reduce``, whose entries grow to hundreds of digits) and sympy's
``smith_normal_form``. Each prints ours, theirs and the ratio. Run by hand for numbers::

    .venv/bin/python -m pytest tests/benchmarks/test_bench_smith.py --benchmark-enable -q -s

In CI each runs once, as a test (and checks the answers agree).
"""

from __future__ import annotations

import random
import time

import sympy
from sympy.matrices.normalforms import smith_normal_form as sympy_snf

from fpgroups.invariants import abelian, smith_normal_form


def _dense(m, n, seed=1):
    rnd = random.Random(seed)
    return [[rnd.randint(-3, 3) for _ in range(n)] for _ in range(m)]


def _timed(f, *a):
    t = time.perf_counter()
    out = f(*a)
    return out, time.perf_counter() - t


def test_dense_80_against_the_plain_reduction(benchmark):
    M = _dense(80, 80)
    ours = benchmark(smith_normal_form, M)
    _, t_ours = _timed(smith_normal_form, M)
    theirs, t_plain = _timed(abelian._smith_reduce, [list(r) for r in M], None)
    print(f"\nSmith 80x80 dense: ours {t_ours:.2f} s, plain reduction {t_plain:.2f} s, "
          f"ratio {t_plain / t_ours:.1f}")
    assert sorted(ours) == sorted(theirs)


def test_dense_30_against_sympy(benchmark):
    M = _dense(30, 30, seed=2)
    ours = benchmark(smith_normal_form, M)
    _, t_ours = _timed(smith_normal_form, M)
    S, t_sympy = _timed(lambda: sympy_snf(sympy.Matrix(M), domain=sympy.ZZ))
    theirs = sorted(abs(int(S[i, i])) for i in range(30) if S[i, i] != 0)
    print(f"\nSmith 30x30 dense: ours {t_ours:.3f} s, sympy {t_sympy:.3f} s, "
          f"ratio {t_sympy / t_ours:.1f}")
    assert sorted(ours) == theirs
