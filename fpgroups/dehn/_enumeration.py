"""Enumeration of cyclic words with trivial abelianization image, proven trivial by rewriting.

This is the third strategy of :func:`~fpgroups.dehn.check_dehn`.
"""

from __future__ import annotations

from ..presentation import Presentation
from ..words import Word


class _TrivialWords:
    """Cyclically reduced words that a rewriting system rewrites to 1.

    One word per class under cyclic permutation and inversion, with exponent sums in the
    relators' lattice (trivial abelianization image); the rules of the rewriting system
    hold in P.
    """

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

    def of_length(self, length: int):
        """Yield the words of one length, with None every 1024 nodes of the tree.

        The Nones let the caller check its budget and resume later; then come the words
        found.

        The tree is walked depth first with an explicit stack, so the walk is a plain
        generator that a budget can suspend and the next run resume; lengths are short
        (<= max_length), so one pass is collected, then yielded (the caller stops after
        the first counterexample).
        """
        rank = _rank
        letters = self.letters
        n_letters = len(letters)
        sums = [0] * self.n
        free = self.free_columns
        word: list[int] = []
        out: list[Word] = []
        nodes = 1                      # the root (the empty word) is visited
        if length < 1:
            return
        next_letter = [0]              # per depth: the next letter to try
        while next_letter:
            k = len(word)
            i = next_letter[-1]
            low = rank(word[0]) if k else -1
            while i < n_letters:
                x = letters[i]
                i += 1
                if k and (x == -word[-1] or rank(x) < low or rank(-x) < low):
                    continue
                break
            else:                      # every letter tried at this depth: back up
                next_letter.pop()
                if word:
                    x = word.pop()
                    sums[abs(x) - 1] -= 1 if x > 0 else -1
                continue
            next_letter[-1] = i
            word.append(x)
            sums[abs(x) - 1] += 1 if x > 0 else -1
            nodes += 1
            if not nodes & 1023:
                yield None
            left = length - k - 1
            descend = False
            if free and sum(abs(sums[j]) for j in free) > left:
                pass
            elif not left:
                if word[-1] != -word[0] and self._canonical(word):
                    self.leaves += 1
                    if self._in_lattice(sums):
                        self.abelian_zero += 1
                        w = Word._from_reduced(tuple(word))
                        if not self.system.normal_form(w):
                            out.append(w)
            else:
                descend = True
            if descend:
                next_letter.append(0)
            else:
                word.pop()
                sums[abs(x) - 1] -= 1 if x > 0 else -1
        yield from out

    @staticmethod
    def _canonical(word: list[int]) -> bool:
        """Return True when ``word`` is the least rotation of itself and of its inverse."""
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
                v = [a - q * b for a, b in zip(v, row, strict=True)]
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
                r = [a - q * b for a, b in zip(r, pivot, strict=True)]
                if r[j]:
                    nxt.append(r)
                elif any(r):
                    rows.append(r)
            with_j = nxt
        if with_j:
            pivot = with_j[0]
            basis.append(pivot if pivot[j] > 0 else [-a for a in pivot])
    return basis
