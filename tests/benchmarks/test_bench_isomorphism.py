"""Benchmark: ``fg.isomorphism`` against sympy's ``is_isomorphic``, in the same run.

Pairs of finite presentations whose answer is known (sympy's ``is_isomorphic`` handles
finite groups only; on Z^2 and F2 it answers too). For each pair the table gives the true
answer, ours (an isomorphism, a certificate naming the invariant, or None) with its time,
sympy's with its time, and the ratio. The test asserts that we are never wrong (None is
allowed, and counted), and prints where sympy is.

Print the table with
``.venv/bin/python -m pytest tests/benchmarks/test_bench_isomorphism.py --benchmark-enable -s -q``.
"""

from __future__ import annotations

import time

import pytest

import fpgroups as fg

PAIRS = [
    # (P, Q, isomorphic?)
    ("S3", "<r, s | r^3, s^2, s r s^-1 r>", True),
    ("Q8", "<i, j | i^4, i^2 = j^2, j^-1 i j i>", True),
    ("D10", "<x, y | x^5, y^2, y x y x>", True),
    ("S4", "<a, b | a^4, b^2, (a b)^3>", True),
    ("A5", "<x, y | x^3, y^5, (x y)^2>", True),
    ("Fib25", "<a | a^11>", True),
    ("Q8", "<r, s | r^4, s^2, (r s)^2>", False),
    ("S3", "<a | a^6>", False),
    ("A5", "<a, b | a^2, b^3, (a b)^5, (a b a b^-1)^3>", False),
    ("Z2", "F2", False),
]


#: pairs sympy is not run on: F(2,5) (five generators) took sympy over 60 s, then failed
#: with a RecursionError, here
SYMPY_SKIP = {("Fib25", "<a | a^11>")}


def pres(text: str) -> fg.Presentation:
    return fg.Presentation.parse(text) if text.startswith("<") else \
        fg.examples.get(text).presentation


def ours(P, Q):
    result = fg.isomorphism(P, Q, max_seconds=20)
    if isinstance(result, fg.Isomorphism):
        record = result.verify(strict=False)
        if not record.proven:
            record = result.verify(solver=fg.FiniteSolver.build)
        assert record.proven
        return True, "isomorphism"
    if result is None:
        return None, "unknown"
    assert result.verify().proven
    return False, str(result)


def sympy_answer(P, Q):
    from sympy.combinatorics.homomorphisms import is_isomorphic
    return is_isomorphic(P.to_sympy(), Q.to_sympy())


def test_isomorphism_table_against_sympy(capsys):
    lines = ["| P | Q | truth | ours | ours ms | sympy | sympy ms | sympy/ours |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    sympy_wrong = unknown = 0
    total_ours = total_sympy = 0.0
    for p, q, truth in PAIRS:
        P, Q = pres(p), pres(q)
        t0 = time.perf_counter()
        answer, how = ours(P, Q)
        t1 = time.perf_counter()
        assert answer in (truth, None), (p, q, answer)      # never wrong
        unknown += answer is None
        if (p, q) in SYMPY_SKIP:
            lines.append(f"| {p} | {q} | {truth} | {how} | {1000 * (t1 - t0):.0f} | not run "
                         f"(over 60 s) | | |")
            continue
        theirs = sympy_answer(P, Q)
        t2 = time.perf_counter()
        sympy_wrong += theirs != truth
        total_ours += t1 - t0
        total_sympy += t2 - t1
        lines.append(f"| {p} | {q} | {truth} | {how} | {1000 * (t1 - t0):.0f} | {theirs}"
                     f"{'' if theirs == truth else ' (wrong)'} | {1000 * (t2 - t1):.0f} | "
                     f"{(t2 - t1) / max(t1 - t0, 1e-9):.2f} |")
    ran = len(PAIRS) - len(SYMPY_SKIP)
    lines.append(f"total over the pairs both ran: ours {total_ours:.2f} s, sympy "
                 f"{total_sympy:.2f} s (ratio {total_sympy / total_ours:.2f}); ours unknown "
                 f"on {unknown}, sympy wrong on {sympy_wrong} of {ran}")
    with capsys.disabled():
        print("\n" + "\n".join(lines))
    assert unknown == 0


@pytest.mark.parametrize("p, q", [("S4", "<a, b | a^4, b^2, (a b)^3>"), ("Z2", "F2"),
                                  ("trefoil", "trefoil_torus")])
def test_bench_isomorphism_ours(benchmark, p, q):
    P, Q = pres(p), pres(q)
    result = benchmark(fg.isomorphism, P, Q)
    assert result is not None
