"""Longest pieces, fewest-piece covers and T(q) cycles of R* in near-linear time.

The elements of R* are the rotations of a few cyclic words (the *cores* of
:class:`~fpgroups.symmetrized.SymmetrizedRelators`). The longest piece prefix of an element
``a`` is ``max |lcp(a, b)|`` over the other elements ``b``. Sorting the elements as the
infinite periodic words ``a a a ...`` (prefix doubling on cyclic positions, numpy, ``O(L log L)``
for L letters in all) puts them in an order where the infinite common prefix of two elements
is the least one between neighbours; the finite one is that capped by both lengths, so the
neighbours decide unless a neighbour is a whole prefix of ``a`` (then the scan goes on past
it: at most one step per distinct shorter element that is a prefix of ``a``).

Pieces are closed under taking subwords (rotate both words of a common prefix together), so
``i + reach(i)`` never decreases along a word, the greedy cover is optimal, and the fewest
pieces over every rotation of a core comes from binary lifting of that jump. T(q) depends on
first and last letters only, plus the inverse pairing; pairs of the same letter type are
interchangeable (an automorphism of the cycle graph), so a cycle of length h <= limit exists
iff it exists among ``limit`` pairs of each type.

References
----------
U. Manber & G. Myers, "Suffix arrays: a new method for on-line string searches", SIAM J.
Comput. 22 (1993) (prefix doubling); T. Kasai et al., CPM 2001 (LCP from ranks);
Lyndon & Schupp, *Combinatorial Group Theory*, chapter V (pieces, C(p), T(q)).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..symmetrized import SymmetrizedRelators
from ..words import Word, _least_rotation

__all__ = ["max_piece_lengths", "piece_ratio", "least_piece_count", "least_cycle"]

#: Positions and ranks fit in 32 bits (R* of more than 2^31 elements is refused by memory
#: long before); keys of two ranks are built in 64 bits.
_INT = np.int32


def _layout(sym: SymmetrizedRelators):
    """Per element: first letter, start of its core's block, period, offset, length."""
    starts = np.asarray(sym._starts[:-1], dtype=_INT)
    periods = np.asarray(sym.periods, dtype=_INT)
    lengths = np.asarray([len(t) for t in sym.cores], dtype=_INT)
    letters = np.fromiter((x for t, p in zip(sym.cores, sym.periods, strict=True) for x in t[:p]),
                          dtype=_INT, count=len(sym))
    base = np.repeat(starts, periods)
    per = np.repeat(periods, periods)
    off = np.arange(len(sym), dtype=_INT) - base
    return letters, base, per, off, np.repeat(lengths, periods)


def max_piece_lengths(sym: SymmetrizedRelators) -> np.ndarray:
    """Return, for each element of R* (in its order), the length of its longest piece prefix.

    Examples
    --------
    >>> import fpgroups as fg
    >>> sym = fg.Presentation.parse("<a, b | a b a^-1 b^-1>").symmetrized_relators()
    >>> max_piece_lengths(sym).tolist()
    [1, 1, 1, 1, 1, 1, 1, 1]
    """
    N = len(sym)
    if N < 2:
        return np.zeros(N, dtype=_INT)
    letters, base, per, off, length = _layout(sym)
    rank = np.unique(letters, return_inverse=True)[1]
    del letters
    classes = int(rank.max()) + 1
    rank = rank.astype(_INT)
    ranks = [rank]
    h = 1
    while classes < N:
        key = rank.astype(np.int64) * N + rank[base + (off + h) % per]
        uniq, new = np.unique(key, return_inverse=True)
        del key
        if len(uniq) == classes:   # the partition is stable: equal ranks mean equal words
            break
        rank, classes = new.astype(_INT), len(uniq)
        ranks.append(rank)
        h *= 2
    order = np.argsort(rank, kind="stable").astype(_INT)
    bx, ox, px = base[order[:-1]], off[order[:-1]], per[order[:-1]]
    by, oy, py = base[order[1:]], off[order[1:]], per[order[1:]]
    del base, off, per
    lcp = np.zeros(N - 1, dtype=_INT)
    for k in range(len(ranks) - 1, -1, -1):
        rk = ranks[k]
        m = rk[bx + (ox + lcp) % px] == rk[by + (oy + lcp) % py]
        lcp += m.astype(_INT) << k
    infinite = int(length.max()) + 1
    lcp[rank[order[:-1]] == rank[order[1:]]] = infinite
    del ranks, rank, bx, ox, px, by, oy, py
    n_sorted = length[order]
    best = np.zeros(N, dtype=_INT)
    best[1:] = np.minimum(lcp, n_sorted[:-1])
    best[:-1] = np.maximum(best[:-1], np.minimum(lcp, n_sorted[1:]))
    best = np.minimum(best, n_sorted)
    # go on past a neighbour that is a whole (shorter) prefix of the element
    further = np.zeros(N, dtype=bool)
    further[1:] |= (n_sorted[:-1] < lcp) & (best[1:] < np.minimum(lcp, n_sorted[1:]))
    further[:-1] |= (n_sorted[1:] < lcp) & (best[:-1] < np.minimum(lcp, n_sorted[:-1]))
    for r in np.nonzero(further)[0].tolist():
        na, b = int(n_sorted[r]), int(best[r])
        run, j = infinite, r - 1
        while j >= 0:
            run = min(run, int(lcp[j]))
            if min(run, na) <= b:
                break
            b = max(b, min(run, int(n_sorted[j]), na))
            j -= 1
        run, j = infinite, r + 1
        while j < N:
            run = min(run, int(lcp[j - 1]))
            if min(run, na) <= b:
                break
            b = max(b, min(run, int(n_sorted[j]), na))
            j += 1
        best[r] = b
    out = np.empty(N, dtype=_INT)
    out[order] = best
    return out


def piece_ratio(sym: SymmetrizedRelators, pieces: np.ndarray | None = None) -> Fraction:
    """Return the largest |piece| / |r| over R* (0 without pieces)."""
    if pieces is None:
        pieces = max_piece_lengths(sym)
    ratio = Fraction(0)
    for c, t in enumerate(sym.cores):
        s = sym._starts[c]
        ratio = max(ratio, Fraction(int(pieces[s:s + sym.periods[c]].max()), len(t)))
    return ratio


def least_piece_count(sym: SymmetrizedRelators, pieces: np.ndarray) -> int | None:
    """Min over r in R* of the fewest pieces whose product is r (None: no r is one).

    With ``g(x) = x + reach(x)`` non-decreasing, greedy jumps are optimal from any start,
    and some optimal factorization breaks in ``(j, j + reach(j)]`` for the position j of
    least reach (the piece over letter j ends there); so only those ``reach(j)`` starts are
    tried, each in at most ``n / reach(j) + 1`` jumps: linear time, constant extra memory.
    """
    best: int | None = None
    for c, t in enumerate(sym.cores):
        p, n, s = sym.periods[c], len(t), sym._starts[c]
        reach = pieces[s:s + p].tolist()
        least = min(reach)
        if not least:
            continue   # a letter no piece starts at: nothing covers it
        j = reach.index(least)
        for start in range(j + 1, j + least + 1):
            pos, count, goal = start, 0, start + n
            while pos < goal:
                pos += reach[pos % p]
                count += 1
            best = count if best is None else min(best, count)
    return best


def _inverse_index(sym: SymmetrizedRelators, off: np.ndarray) -> np.ndarray:
    """Index in R* of the inverse of each element."""
    shift = []   # core c inverted is core c2 rotated by d
    for t in sym.cores:
        inv = tuple(-x for x in reversed(t))
        k = sym._keys[_least_rotation(inv)]
        shift.append((k, _rotation_of(sym.cores[k], inv)))
    c2 = np.asarray([s[0] for s in shift], dtype=np.int64)
    d = np.asarray([s[1] for s in shift], dtype=np.int64)
    lengths = np.asarray([len(t) for t in sym.cores], dtype=np.int64)
    periods = np.asarray(sym.periods, dtype=np.int64)
    core_of = np.repeat(np.arange(len(sym.cores)), periods)
    target = c2[core_of]
    n = lengths[core_of]
    starts = np.asarray(sym._starts[:-1], dtype=np.int64)
    # inverse of rot_off(t) is rot_{n - off}(t^-1) = rot_{d + n - off}(core c2)
    return starts[target] + (d[core_of] + n - off) % periods[target]


def _rotation_of(core: tuple, w: tuple) -> int:
    """Return the offset j with ``core`` rotated left by j equal to ``w`` (a rotation of it)."""
    return Word._from_reduced(core + core).find(Word._from_reduced(w))


def least_cycle(sym: SymmetrizedRelators, limit: int) -> int | None:
    """Least h in 3..limit with a T-violating cycle r_1..r_h of elements of R*, or None."""
    N = len(sym)
    if not N:
        return None
    letters, base, per, off, _ = _layout(sym)
    first = letters
    last = letters[base + (off - 1) % per]
    inv = _inverse_index(sym, off)
    primary = first < -last   # of r and r^-1 exactly one: a cyclic word never has first == -last
    M = int(np.abs(letters).max())
    code = (first + M) * (2 * M + 1) + (last + M)
    prim = np.nonzero(primary)[0]
    srt = prim[np.argsort(code[prim], kind="stable")]
    sc = code[srt]
    group_start = np.searchsorted(sc, sc, side="left")
    keep = srt[np.arange(len(srt)) - group_start < limit]
    chosen = np.concatenate([keep, inv[keep]])
    where = {int(k): i for i, k in enumerate(chosen.tolist())}
    f = first[chosen].tolist()
    la = last[chosen].tolist()
    iv = [where[int(k)] for k in inv[chosen].tolist()]
    return _least_cycle_graph(f, la, iv, limit)


def _least_cycle_graph(first: list, last: list, inv: list, limit: int) -> int | None:
    """Return the least h >= 3 (up to ``limit``) with a closed walk of h steps, or None.

    A step r -> s needs s to start with the inverse of r's last letter and s != r^-1;
    bitset breadth-first search from every element.
    """
    n = len(first)
    by_first: dict[int, int] = {}
    for i, x in enumerate(first):
        by_first[x] = by_first.get(x, 0) | (1 << i)
    succ = [by_first.get(-last[i], 0) & ~(1 << inv[i]) for i in range(n)]
    best = None
    for start in range(n):
        frontier = 1 << start
        for h in range(1, limit + 1):
            if best is not None and h >= best:
                break
            nxt = 0
            f = frontier
            while f:
                low = f & -f
                nxt |= succ[low.bit_length() - 1]
                f ^= low
            frontier = nxt
            if not frontier:
                break
            if h >= 3 and frontier >> start & 1:
                best = h
                break
    return best
