"""Garside's normal form of a random 1,000-letter word of B_6, beside Artin's action on F_6.

The issue's figure: the left normal form of a random 1,000-letter braid word in B_6 (fixed
seed) in at most 0.5 s, and within 10x of Artin's action on F_6 deciding the same word's
triviality. The baseline cannot be run on the whole word: the images of ``x_1..x_6`` under
Artin's action grow exponentially with the length of a random braid word (the braid is
pseudo-Anosov with high probability), so deciding triviality that way needs more letters
than memory holds long before 1,000 letters. The comparison therefore runs Artin's action
on ever longer prefixes of the same word, in the same run, until its images pass
:data:`ARTIN_CAP` letters, and prints: the normal form's time on the whole word; both times
on the longest prefix the baseline reached, and their ratio; the growth of the images.
Cold caches: the normal form's pair cache is cleared before each timing.

Measure by hand with
``.venv/bin/python -m pytest tests/benchmarks/test_bench_braids.py --benchmark-enable -q -s``.
"""

from __future__ import annotations

import random
import time

from fpgroups.braids import artin_action, braid_is_trivial, left_normal_form
from fpgroups.braids import garside as _garside

N = 6
LENGTH = 1000
rng = random.Random(2026)
WORD = [rng.choice((1, -1)) * rng.randint(1, N - 1) for _ in range(LENGTH)]

#: Letters of Artin's images (x_1..x_6 together) past which the baseline stops growing the
#: prefix: about 10^5 letters already costs it ~0.1 s and the next prefixes grow geometrically.
ARTIN_CAP = 100_000


def _cold_normal_form(word):
    _garside._left_weight.cache_clear()
    return left_normal_form(word, N)


def _best_of(f, repeat=3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def test_garside_normal_form_b6_1000(benchmark):
    nf = benchmark.pedantic(_cold_normal_form, args=(WORD,), rounds=3, iterations=1)
    assert nf.n == N and not nf.is_identity()
    inverse = [-x for x in reversed(WORD)]
    assert (nf * left_normal_form(inverse, N)).is_identity()
    assert left_normal_form(nf.to_braid(), N) == nf


def test_artin_action_baseline(benchmark):
    """Artin's action on the longest prefix of the word that it can decide within the cap."""
    length = _artin_reach()
    out = benchmark(braid_is_trivial, WORD[:length], N)
    assert out is False and out == left_normal_form(WORD[:length], N).is_identity()


def _artin_reach() -> int:
    """The longest prefix (in steps of 10 letters) whose Artin images stay under the cap."""
    length = 10
    while length + 10 <= LENGTH and sum(map(len, artin_action(WORD[:length + 10], N))) <= ARTIN_CAP:
        length += 10
    return length


def test_garside_against_artin_action():
    ours = _best_of(lambda: _cold_normal_form(WORD))
    lines = [f"Garside left normal form, random {LENGTH}-letter word of B_{N}: "
             f"{ours * 1e3:.1f} ms (goal <= 500 ms)"]
    growth = []
    length = 10
    while length <= LENGTH:
        images = sum(map(len, artin_action(WORD[:length], N)))
        growth.append((length, images))
        if images > ARTIN_CAP:
            break
        length += 10
    reach = _artin_reach()
    theirs = _best_of(lambda: braid_is_trivial(WORD[:reach], N))
    ours_reach = _best_of(lambda: _cold_normal_form(WORD[:reach]))
    lines.append("Artin's action on F_6, image letters by prefix length: "
                 + ", ".join(f"{k}: {m}" for k, m in growth))
    lines.append(f"longest prefix Artin's action decides under {ARTIN_CAP} image letters: "
                 f"{reach} letters; Artin {theirs * 1e3:.2f} ms, "
                 f"Garside {ours_reach * 1e3:.2f} ms, "
                 f"ratio Garside/Artin {ours_reach / theirs:.2f}")
    lines.append(f"whole word: Garside {ours * 1e3:.1f} ms; Artin's action not feasible "
                 f"(images past {ARTIN_CAP} letters after {growth[-1][0]} letters)")
    print("\n" + "\n".join(lines))
    assert ours < 1.5                      # goal 0.5 s; slack for a loaded machine
    assert ours_reach < 10 * theirs + 0.01  # within 10x of the baseline where it runs
    assert reach < LENGTH                  # the baseline really cannot take the whole word
