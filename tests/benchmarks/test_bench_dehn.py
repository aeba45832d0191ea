"""Benchmarks for Dehn's algorithm: linear-time reduction of long trivial words.

Random trivial words (products of conjugates of relators, freely reduced) of 10^3, 10^4,
10^5 letters in the genus-2 surface group (C'(1/8): Dehn is complete, the words vanish)
and in the Dehn presentation of the trefoil diagram (not complete: the output is a
shorter Dehn-reduced word equal to the input, checked here in the Burau representation
mod p). The baseline is free reduction of a 10^5-letter word in the same run; the issue
asks the 10^5 Dehn case to cost at most about 10 times that.

Small cancellation (issue 13.10): ``fg.small_cancellation`` of one random cyclically
reduced relator of 10^3, 10^4, 10^5 letters (pieces, C'(λ), C(p), T(q)), beside the old
quadratic code (kept in ``tests/fpgroups/test_pieces_fast.py``) on 300 letters, where it
still finishes in seconds; the goal is 10^5 letters in about 1 s.

Measure by hand with
``.venv/bin/python -m pytest tests/benchmarks/test_bench_dehn.py --benchmark-enable -q``.
"""

from __future__ import annotations

import random
import sys
import time
from fractions import Fraction
from pathlib import Path

import pytest

import fpgroups as fg
from fpgroups.dehn.algorithm import TREFOIL_DEHN, DehnSolver
from fpgroups.words import Word, free_reduce

SIZES = [10**3, 10**4, 10**5]
PRESENTATIONS = {"surface2": fg.examples.get("surface2").presentation,
                 "trefoil_dehn": fg.Presentation.parse(TREFOIL_DEHN)}
SOLVERS = {name: DehnSolver(P) for name, P in PRESENTATIONS.items()}


def trivial_letters(P: fg.Presentation, n: int, seed: int) -> list[int]:
    """At least ``n`` letters: a product of conjugates g^-1 r^+-1 g, |g| <= 6, unreduced."""
    rng = random.Random(seed)
    g = P.n_generators
    out: list[int] = []
    while len(out) < n:
        c = [rng.choice((1, -1)) * rng.randint(1, g) for _ in range(rng.randint(0, 6))]
        r = rng.choice(P.relators).letters
        if rng.random() < 0.5:
            r = tuple(-x for x in reversed(r))
        out.extend([-x for x in reversed(c)] + list(r) + c)
    return out


def trivial_word(P: fg.Presentation, n: int, seed: int) -> Word:
    """A freely reduced trivial word of at least ``n`` letters."""
    target = n
    while True:
        w = Word(trivial_letters(P, target, seed))
        if len(w) >= n:
            return w
        target = target * n // len(w) + 50


WORDS = {(name, n): trivial_word(P, n, seed=n) for name, P in PRESENTATIONS.items()
         for n in SIZES}
RAW_BASELINE = trivial_letters(PRESENTATIONS["surface2"], 10**5, seed=7)[:10**5]

# -- the trefoil group in the reduced Burau representation of B3 over Z/p (t = 2) ------------
PRIME = 1_000_003


def _mul(x, y):
    return ((x[0] * y[0] + x[1] * y[2]) % PRIME, (x[0] * y[1] + x[1] * y[3]) % PRIME,
            (x[2] * y[0] + x[3] * y[2]) % PRIME, (x[2] * y[1] + x[3] * y[3]) % PRIME)


def _inv(x):
    det = pow((x[0] * x[3] - x[1] * x[2]) % PRIME, PRIME - 2, PRIME)
    return (x[3] * det % PRIME, -x[1] * det % PRIME, -x[2] * det % PRIME, x[0] * det % PRIME)


T = 2
S1, S2 = (-T % PRIME, 1, 0, 1), (1, 0, T, -T % PRIME)
IDENTITY = (1, 0, 0, 1)
_C = _mul(S2, S1)                                      # C = L2 L1
BURAU = {1: _C, 2: S1, 3: S2, 4: _mul(_C, _inv(S2))}   # L3 = C L2^-1
BURAU.update({-k: _inv(m) for k, m in list(BURAU.items())})


def burau(w) -> tuple:
    m = IDENTITY
    for x in w:
        m = _mul(m, BURAU[x])
    return m


def test_burau_is_a_representation():
    assert _mul(_mul(S1, S2), S1) == _mul(_mul(S2, S1), S2)
    assert all(burau(r) == IDENTITY for r in PRESENTATIONS["trefoil_dehn"].relators)


# -- benchmarks ------------------------------------------------------------------------------
def test_free_reduction_baseline(benchmark):
    out = benchmark(free_reduce, RAW_BASELINE)
    assert Word(out) == Word(RAW_BASELINE) and len(RAW_BASELINE) == 10**5


@pytest.mark.parametrize("n", SIZES)
def test_dehn_surface2(benchmark, n):
    s = SOLVERS["surface2"]
    out = benchmark(s.normal_form, WORDS[("surface2", n)])
    assert out == Word() and s.complete is True


@pytest.mark.parametrize("n", SIZES)
def test_dehn_trefoil(benchmark, n):
    s = SOLVERS["trefoil_dehn"]
    w = WORDS[("trefoil_dehn", n)]
    out = benchmark(s.normal_form, w)
    assert len(out) < len(w) and s.long_subword(out) is None
    assert burau(out) == IDENTITY == burau(w)          # same element in a quotient


@pytest.mark.parametrize("name", sorted(PRESENTATIONS))
def test_traced_reduction_is_proven(name):
    s = SOLVERS[name]
    w = Word(trivial_letters(PRESENTATIONS[name], 2000, seed=3))
    r = s.reduce(w, trace=True)
    r.check()


def best_of(f, arg, repeat=3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        f(arg)
        best = min(best, time.perf_counter() - t)
    return best


def test_scaling_against_free_reduction():
    """The 10^5 case within ~10x free reduction (asserted with slack for noisy machines)."""
    base = best_of(free_reduce, RAW_BASELINE)
    lines = [f"free_reduce 10^5: {base * 1e3:.1f} ms"]
    for name in sorted(PRESENTATIONS):
        s = SOLVERS[name]
        times = [best_of(s.normal_form, WORDS[(name, n)]) for n in SIZES]
        lines.append(f"{name}: " + ", ".join(f"{len(WORDS[(name, n)])} letters: {t * 1e3:.2f} ms"
                                             for n, t in zip(SIZES, times, strict=True))
                     + f"; 10^5 / free = {times[-1] / base:.1f}x")
        assert times[-1] / base < 25
    print("\n".join(lines))


# -- small cancellation of one long random relator (issue 13.10) ---------------------------
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fpgroups"))
from test_pieces_fast import old_report  # noqa: E402  (the old quadratic code, the oracle)

SC_SIZES = [10**3, 10**4, 10**5]
#: The old code only where it finishes in seconds (10^3 letters took 36 s on a loaded machine).
SC_OLD_SIZES = [300]


def random_relator(n: int, seed: int) -> list[int]:
    """A cyclically reduced random word of exactly ``n`` letters in a, b."""
    rng = random.Random(seed)
    w = [1]
    while len(w) < n:
        x = rng.choice([1, -1, 2, -2])
        if x != -w[-1] and (len(w) < n - 1 or x != -w[0]):
            w.append(x)
    return w


SC_RELATORS = {n: random_relator(n, n) for n in SC_SIZES + SC_OLD_SIZES}


def small_cancellation_report(letters: list[int]) -> tuple:
    """The whole report from a fresh presentation: R*, pieces, C'(λ), C(p), T(q)."""
    sc = fg.small_cancellation(fg.Presentation(["a", "b"], [letters]))
    return sc.piece_ratio, sc.c_p, sc.t_q


@pytest.mark.parametrize("n", SC_SIZES)
def test_small_cancellation_long_relator(benchmark, n):
    ratio, c_p, t_q = benchmark(small_cancellation_report, SC_RELATORS[n])
    assert ratio < Fraction(1, 6) and c_p > 6 and t_q == 3


def test_small_cancellation_against_the_old_code():
    """Old and new agree where the old one finishes; 10^5 letters within ~1 s (slack x5)."""
    lines = []
    for n in SC_OLD_SIZES:
        P = fg.Presentation(["a", "b"], [SC_RELATORS[n]])
        t = time.perf_counter()
        old = old_report(P)[2:]
        t_old = time.perf_counter() - t
        t_new = best_of(small_cancellation_report, SC_RELATORS[n])
        assert small_cancellation_report(SC_RELATORS[n]) == old
        lines.append(f"{n} letters: old {t_old * 1e3:.0f} ms, new {t_new * 1e3:.1f} ms, "
                     f"old/new = {t_old / t_new:.0f}x")
    for n in SC_SIZES:
        t_new = best_of(small_cancellation_report, SC_RELATORS[n], repeat=2)
        lines.append(f"{n} letters: new {t_new * 1e3:.1f} ms (old: not run, quadratic)")
        if n == 10**5:
            assert t_new < 5.0
    print("\n".join(lines))
