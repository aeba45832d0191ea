"""A stabilizer chain by the Schreier–Sims algorithm, with words for every element.

Level ``i`` of the chain holds a base point ``b_i`` and strong generators fixing
``b_0..b_{i-1}``; its orbit is kept as a Schreier tree (each point with its parent and the
generator leading to it), so memory is linear in the orbit, not quadratic, and the regular
representation of a group of order 10^4 costs 10^4 entries per level, not 10^8. Each strong
generator carries a word in the group's given generators, so sifting an element writes it
as a word in them (:meth:`StabilizerChain.word`).

The algorithm is the deterministic Schreier–Sims (every Schreier generator of every level is
sifted); trees are extended, never rebuilt, so a Schreier generator checked once stays
checked. Given a *proven* order (``known_order``) it stops as soon as the product of the
orbit lengths reaches it: that product is a lower bound of the order of the group the
generators generate, so equality means the chain is complete.

References
----------
C. C. Sims, *Computational methods in the study of permutation groups*, in Computational
Problems in Abstract Algebra, Pergamon 1970. D. F. Holt, B. Eick, E. A. O'Brien, *Handbook of
Computational Group Theory*, CRC 2005, section 4.4 (SCHREIERSIMS, Schreier vectors).

Examples
--------
>>> c = StabilizerChain([(1, 2, 3, 0), (1, 0, 2, 3)])
>>> c.order(), c.base
(24, (0, 1, 2))
>>> c.word((1, 0, 3, 2)) is not None
True
"""

from __future__ import annotations

from collections.abc import Sequence
from math import prod

from ..words import Word
from .permutation import Permutation, compose, invert

__all__ = ["StabilizerChain", "CACHE_ENTRIES"]

#: Transversal elements are kept while a level's orbit times the degree is at most this
#: (beyond, as for a regular representation of a large group, they are rebuilt from the tree).
CACHE_ENTRIES = 2_000_000


class _Level:
    __slots__ = ("base", "gens", "words", "parent", "orbit", "checked", "cache")

    def __init__(self, base: int):
        self.base = base
        self.gens: list[Permutation] = []
        self.words: list[Word] = []
        self.parent: dict[int, tuple[int, int]] = {base: (-1, -1)}
        self.orbit: list[int] = [base]
        # point -> (u, u^-1, word of u): transversal elements already built, while the
        # level's orbit times the degree stays under CACHE_ENTRIES
        self.cache: dict[int, tuple[Permutation, Permutation, Word]] = {}
        self.checked: list[int] = []   # per generator: orbit positions whose Schreier
        # generator was sifted (orbits only grow at their end, tree entries never change)

    def add(self, g: Permutation, w: Word) -> None:
        self.gens.append(g)
        self.words.append(w)
        self.checked.append(0)
        parent, orbit = self.parent, self.orbit
        k_new = len(self.gens) - 1
        for pos in range(len(orbit)):          # the new generator on the old orbit
            y = g[orbit[pos]]
            if y not in parent:
                parent[y] = (orbit[pos], k_new)
                orbit.append(y)
        pos = 0
        while pos < len(orbit):                # every generator on the new points
            x = orbit[pos]
            for k, h in enumerate(self.gens):
                y = h[x]
                if y not in parent:
                    parent[y] = (x, k)
                    orbit.append(y)
            pos += 1


class StabilizerChain:
    """The stabilizer chain (base and strong generating set) of a permutation group.

    Parameters
    ----------
    generators : sequence of permutations
        All of one degree (checked by :class:`~fpgroups.permgroups.group.PermutationGroup`).
    degree : int, optional
        Needed when there are no generators.
    known_order : int, optional
        The group's order, when it is *proven* otherwise (a coset enumeration, a complete
        rewriting system): the construction stops when the chain reaches it.
    """

    def __init__(self, generators: Sequence[Permutation], degree: int | None = None, *,
                 known_order: int | None = None):
        self.degree = len(generators[0]) if generators else (degree or 0)
        self.identity: Permutation = tuple(range(self.degree))
        self.levels: list[_Level] = []
        gens = [(g, Word([k + 1])) for k, g in enumerate(generators) if g != self.identity]
        for g, w in gens:
            self._insert(g, w)
        self._complete(known_order)

    # -- queries ---------------------------------------------------------------------------
    @property
    def base(self) -> tuple[int, ...]:
        """The base points, level by level."""
        return tuple(lv.base for lv in self.levels)

    def orbit_lengths(self) -> tuple[int, ...]:
        """Return the lengths of the fundamental orbits (their product is the order)."""
        return tuple(len(lv.orbit) for lv in self.levels)

    def order(self) -> int:
        """Return the order of the group."""
        return prod(self.orbit_lengths())

    def strong_generators(self, level: int = 0) -> list[Permutation]:
        """Return the strong generators of ``level`` (the stabilizer of the earlier base)."""
        return list(self.levels[level].gens) if level < len(self.levels) else []

    def transversal(self, level: int, point: int) -> tuple[Permutation, Word]:
        """Return ``(u, w)``: ``u`` sends the base point of ``level`` to ``point``; w its word."""
        u, _, w = self._transversal(level, point)
        return u, w

    def _transversal(self, level: int, point: int
                     ) -> tuple[Permutation, Permutation, Word]:
        lv = self.levels[level]
        hit = lv.cache.get(point)
        if hit is not None:
            return hit
        labels = []
        x = point
        while x != lv.base and x not in lv.cache:
            x, k = lv.parent[x]
            labels.append(k)
        if x == lv.base:
            u, w = self.identity, Word()
        else:
            u, _, w = lv.cache[x]
        path = []
        for k in reversed(labels):
            u = compose(u, lv.gens[k])
            w = w * lv.words[k]
            x = lv.gens[k][x]
            path.append((x, u, w))
        out = (u, invert(u), w)
        if len(lv.orbit) * self.degree <= CACHE_ENTRIES:
            for y, uy, wy in path[:-1]:
                lv.cache[y] = (uy, invert(uy), wy)
            lv.cache[point] = out
        return out

    def sift(self, g: Permutation, start: int = 0) -> tuple[Permutation, int]:
        """Return ``(residue, level)``: where ``g`` leaves the chain (the depth if never)."""
        for i in range(start, len(self.levels)):
            lv = self.levels[i]
            b = g[lv.base]
            if b not in lv.parent:
                return g, i
            _, u_inv, _ = self._transversal(i, b)
            g = compose(g, u_inv)
        return g, len(self.levels)

    def contains(self, g: Permutation) -> bool:
        """Return True when ``g`` is in the group."""
        residue, _ = self.sift(g)
        return residue == self.identity

    def word(self, g: Permutation) -> Word | None:
        """Return a word in the given generators for ``g``, or None if ``g`` is not in the group.

        ``g = u_k ... u_1 u_0`` with ``u_i`` the transversal element of level ``i`` the sift
        divides by, so the word is the product of their words in that order.
        """
        parts = []
        for i, lv in enumerate(self.levels):
            b = g[lv.base]
            if b not in lv.parent:
                return None
            _, u_inv, w = self._transversal(i, b)
            parts.append(w)
            g = compose(g, u_inv)
        if g != self.identity:
            return None
        return Word.product(reversed(parts))

    # -- construction -------------------------------------------------------------------------
    def _insert(self, g: Permutation, w: Word) -> None:
        """Add a given generator to every level whose earlier base points it fixes."""
        depth = 0
        while depth < len(self.levels) and g[self.levels[depth].base] == self.levels[depth].base:
            depth += 1
        if depth == len(self.levels):
            moved = next(i for i, x in enumerate(g) if i != x)
            self.levels.append(_Level(moved))
        for level in range(depth + 1):
            self.levels[level].add(g, w)

    def _complete(self, known_order: int | None) -> None:
        i = len(self.levels) - 1
        while i >= 0:
            if known_order is not None and self.order() >= known_order:
                return
            found = self._check_level(i)
            if found is None:
                i -= 1
                continue
            h, hw, j = found
            if j == len(self.levels):
                moved = next(x for x, y in enumerate(h) if x != y)
                self.levels.append(_Level(moved))
            for level in range(i + 1, j + 1):
                self.levels[level].add(h, hw)
            i = j

    def _check_level(self, i: int):
        """Sift the unchecked Schreier generators of level ``i``; the first that fails, if any.

        Returns ``(residue, residue word, level it fell out at)`` or None.
        """
        lv = self.levels[i]
        for k in range(len(lv.gens)):
            while lv.checked[k] < len(lv.orbit):
                b = lv.orbit[lv.checked[k]]
                lv.checked[k] += 1
                found = self._schreier_residue(i, b, k)
                if found is not None:
                    return found
        return None

    def _schreier_residue(self, i: int, b: int, k: int):
        """Sift the Schreier generator of (point b, generator k) of level ``i`` below it."""
        lv = self.levels[i]
        s = lv.gens[k]
        bs = s[b]
        if lv.parent[bs] == (b, k):     # a tree edge: the Schreier generator is 1
            return None
        ub, _, wb = self._transversal(i, b)
        _, ubs_inv, wbs = self._transversal(i, bs)
        residue = compose(ub, s, ubs_inv)
        if residue == self.identity:
            return None
        hw = wb * lv.words[k] * wbs.inverse()
        j = i + 1
        while j < len(self.levels):     # sift below level i, keeping the residue's word
            lj = self.levels[j]
            c = residue[lj.base]
            if c not in lj.parent:
                break
            _, u_inv, uw = self._transversal(j, c)
            residue = compose(residue, u_inv)
            hw = hw * uw.inverse()
            j += 1
        if residue == self.identity:
            return None
        return residue, hw, j
