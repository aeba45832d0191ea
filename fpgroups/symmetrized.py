"""The symmetrized relator set R* as a compact, lazy sequence of words.

R* holds every cyclic permutation of every relator and of its inverse. Materialized, a
relator of n letters gives 2n words of n letters each (quadratic); :class:`SymmetrizedRelators`
keeps each distinct cyclic word once (its *core*, with its least period) and hands out the
rotations on demand, so building it, ``len``, ``in`` and :meth:`~SymmetrizedRelators.locate`
are linear in the total relator length. It is a :class:`collections.abc.Sequence` that
iterates, indexes and compares equal to the tuple it replaces.

Examples
--------
>>> import fpgroups as fg
>>> sym = fg.Presentation.parse("<a, b | a b a^-1 b^-1>").symmetrized_relators()
>>> len(sym), sym[0], fg.Word([-1, -2, 1, 2]) in sym
(8, Word([1, 2, -1, -2]), True)
>>> sym == tuple(sym)
True

References
----------
Lyndon & Schupp, *Combinatorial Group Theory*, chapter V, section 2 (the symmetrized set R*);
K. S. Booth, "Lexicographically least circular substrings", Inform. Process. Lett. 10 (1980)
(the least rotation that keys each cyclic word).
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Iterable, Iterator, Sequence
from typing import overload

from .words import Word, _least_rotation, prefix_function

__all__ = ["SymmetrizedRelators"]

#: ``repr`` prints the words themselves (like a tuple) up to this many letters in all.
REPR_MAX_LETTERS = 4000


def least_period(t: Sequence[int]) -> int:
    """Return the least p > 0 with ``t`` equal to its rotation by p (``len(t)`` if primitive).

    Examples
    --------
    >>> least_period((1, 2, 1, 2)), least_period((1, 2, 1)), least_period(())
    (2, 3, 0)
    """
    n = len(t)
    if not n:
        return 0
    p = n - prefix_function(t)[-1]
    return p if n % p == 0 else n


class SymmetrizedRelators(Sequence[Word]):
    """R*: the distinct cyclic permutations of the relators and their inverses, lazily.

    Freely and cyclically reduced, trivial relators dropped, deduplicated, in the order of
    :meth:`Presentation.symmetrized_relators` (relator by relator, its rotations, then its
    inverse's). Element ``k`` is rotation ``offset`` of core ``c`` (see :meth:`rotation`);
    distinct cores are distinct cyclic words, and core ``c`` contributes its first
    ``periods[c]`` rotations (the others repeat them).

    Parameters
    ----------
    relators : iterable of Word

    Attributes
    ----------
    cores : tuple of tuple of int
        The distinct cyclic words, each as first met (a cyclically reduced relator or inverse).
    periods : tuple of int
        The least period of each core: how many distinct rotations it has.

    Notes
    -----
    ``==`` compares with another :class:`SymmetrizedRelators` in linear time and with a tuple
    element by element; ``hash`` equals the hash of the tuple (so it materializes it).

    Examples
    --------
    >>> sym = SymmetrizedRelators([Word([1, 1, 1])])
    >>> sym
    (Word([1, 1, 1]), Word([-1, -1, -1]))
    >>> sym.cores, sym.periods, sym.rotation(1)
    (((1, 1, 1), (-1, -1, -1)), (1, 1), (1, 0))
    """

    __slots__ = ("cores", "periods", "_starts", "_keys", "_len")

    def __init__(self, relators: Iterable[Word]):
        cores: list[tuple[int, ...]] = []
        periods: list[int] = []
        keys: dict[tuple[int, ...], int] = {}
        for r in relators:
            core = r.cyclically_reduce()
            if not core:
                continue
            for w in (core, core.inverse()):
                t = w.letters
                key = _least_rotation(t)
                if key not in keys:
                    keys[key] = len(cores)
                    cores.append(t)
                    periods.append(least_period(t))
        starts = [0]
        for p in periods:
            starts.append(starts[-1] + p)
        self.cores = tuple(cores)
        self.periods = tuple(periods)
        self._starts = starts
        self._keys = keys
        self._len = starts[-1]

    # -- the sequence -----------------------------------------------------------------
    def __len__(self) -> int:
        return self._len

    def rotation(self, index: int) -> tuple[int, int]:
        """Return ``(core, offset)`` of element ``index``: it is ``cores[core]`` rotated left."""
        if index < 0:
            index += self._len
        if not 0 <= index < self._len:
            raise IndexError(f"symmetrized relator index {index} out of range")
        c = bisect_right(self._starts, index) - 1
        return c, index - self._starts[c]

    def word(self, core: int, offset: int) -> Word:
        """Return ``cores[core]`` rotated left by ``offset``."""
        t = self.cores[core]
        return Word._from_reduced(t[offset:] + t[:offset])

    @overload
    def __getitem__(self, index: int) -> Word: ...

    @overload
    def __getitem__(self, index: slice) -> tuple[Word, ...]: ...

    def __getitem__(self, index):
        if isinstance(index, slice):
            return tuple(self[i] for i in range(*index.indices(self._len)))
        return self.word(*self.rotation(index))

    def __iter__(self) -> Iterator[Word]:
        for c, t in enumerate(self.cores):
            for j in range(self.periods[c]):
                yield Word._from_reduced(t[j:] + t[:j])

    def locate(self, w: Word) -> int | None:
        """Return the index of ``w`` in R*, or None (linear in ``len(w)``)."""
        if not isinstance(w, Word) or not w:
            return None
        t = w.letters
        c = self._keys.get(_least_rotation(t))
        if c is None:
            return None
        core = self.cores[c]
        if len(core) != len(t):
            return None
        j = Word._from_reduced(core + core).find(w)
        return self._starts[c] + j % self.periods[c]

    def __contains__(self, w) -> bool:
        return self.locate(w) is not None

    def index(self, w, start: int = 0, stop: int | None = None) -> int:
        """Return the index of ``w`` (ValueError when absent), as ``tuple.index``."""
        k = self.locate(w)
        hi = self._len if stop is None else stop
        if k is None or not start <= k < hi:
            raise ValueError(f"{w!r} is not in the symmetrized relators")
        return k

    def count(self, w) -> int:
        """Return 1 when ``w`` is in R*, else 0 (its elements are distinct)."""
        return int(w in self)

    # -- comparison -------------------------------------------------------------------
    def __eq__(self, other) -> bool:
        if isinstance(other, SymmetrizedRelators):
            return self.cores == other.cores
        if isinstance(other, tuple):
            return len(other) == self._len and all(a == b for a, b in zip(self, other, strict=True))
        return NotImplemented

    def __hash__(self) -> int:
        return hash(tuple(self))

    def __repr__(self) -> str:
        letters = sum(len(t) * p for t, p in zip(self.cores, self.periods, strict=True))
        if letters <= REPR_MAX_LETTERS:
            return repr(tuple(self))
        return (f"<SymmetrizedRelators: {self._len} words from {len(self.cores)} cyclic "
                f"words, {letters} letters>")
