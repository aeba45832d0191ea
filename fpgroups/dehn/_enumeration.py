"""Enumeration of cyclic words with trivial abelianization image, proven trivial by rewriting
(the third strategy of :func:`~fpgroups.dehn.check_dehn`).
"""

from __future__ import annotations

import time

from ..presentation import Presentation
from ..words import Word


class _TrivialWords:
    """Cyclically reduced words, one per class under cyclic permutation and inversion,
    with exponent sums in the relators' lattice (trivial abelianization image), that a
    rewriting system (whose rules hold in P) rewrites to 1."""

    def __init__(self, P: Presentation, system):
        n = P.n_generators
        self.P = P
        self.system = system
        self.n = n
        self.letters = [x for g in range(1, n + 1) for x in (g, -g)]   # by rank
        self.basis = _echelon([list(r.exponent_sums(n)) for r in P.relators])
        self.free_columns = [j for j in range(n)
                             if not any(row[j] for row in self.basis)]
        self.leaves = 0
        self.abelian_zero = 0

    def of_length(self, length: int, search):
        rank = _rank
        letters = self.letters
        sums = [0] * self.n
        free = self.free_columns
        word: list[int] = []
        out: list[Word] = []
        nodes = 0

        def grow():
            nonlocal nodes
            nodes += 1
            if not nodes & 1023 and time.monotonic() > search.deadline:
                raise _Stop
            k = len(word)
            left = length - k
            if free and sum(abs(sums[j]) for j in free) > left:
                return
            if not left:
                if word[-1] == -word[0] or not self._canonical(word):
                    return
                self.leaves += 1
                if self._in_lattice(sums):
                    self.abelian_zero += 1
                    w = Word._from_reduced(tuple(word))
                    if not self.system.normal_form(w):
                        out.append(w)
                return
            low = rank(word[0]) if word else -1
            for x in letters:
                if k and (x == -word[-1] or rank(x) < low or rank(-x) < low):
                    continue
                word.append(x)
                sums[abs(x) - 1] += 1 if x > 0 else -1
                grow()
                sums[abs(x) - 1] -= 1 if x > 0 else -1
                word.pop()

        # lengths are short (<= max_length), so one pass per length is collected, then
        # yielded: the caller stops after the first counterexample
        grow()
        yield from out

    @staticmethod
    def _canonical(word: list[int]) -> bool:
        """True when ``word`` is the least rotation of itself and of its inverse."""
        r = bytes(_rank(x) for x in word)
        inv = bytes(_rank(-x) for x in reversed(word))
        n = len(r)
        rr, ii = r + r, inv + inv
        return all(r <= rr[i:i + n] for i in range(1, n)) and \
            all(r <= ii[i:i + n] for i in range(n))

    def _in_lattice(self, v: list[int]) -> bool:
        v = list(v)
        for row in self.basis:
            p = next(j for j, x in enumerate(row) if x)
            q, rem = divmod(v[p], row[p])
            if rem:
                return False
            if q:
                v = [a - q * b for a, b in zip(v, row)]
        return not any(v)


def _rank(x: int) -> int:
    return 2 * x - 2 if x > 0 else -2 * x - 1


def _echelon(rows: list[list[int]]) -> list[list[int]]:
    """Integer row echelon form (a basis of the same lattice; pivots positive)."""
    rows = [r for r in rows if any(r)]
    basis = []
    width = len(rows[0]) if rows else 0
    for j in range(width):
        with_j = [r for r in rows if r[j]]
        rows = [r for r in rows if not r[j]]
        while len(with_j) > 1:  # Euclid on column j
            with_j.sort(key=lambda r: abs(r[j]))
            pivot = with_j[0]
            nxt = [pivot]
            for r in with_j[1:]:
                q = r[j] // pivot[j]
                r = [a - q * b for a, b in zip(r, pivot)]
                if r[j]:
                    nxt.append(r)
                elif any(r):
                    rows.append(r)
            with_j = nxt
        if with_j:
            pivot = with_j[0]
            basis.append(pivot if pivot[j] > 0 else [-a for a in pivot])
    return basis


class _Stop(Exception):
    """Raised inside the searches when the deadline has passed."""
