"""A bounded search for explicit proofs of triviality by relator substitutions.

:func:`search_proof` rewrites a word toward the empty word: a step replaces a subword
``s`` of ``w = p s q`` by ``t`` whenever ``s t^-1`` is a cyclic permutation of a relator
or of its inverse (a symmetrized relator ``z = h^-1 r^e h``). Then
``w = (p z p^-1) (p t q)``, and ``p z p^-1`` is the conjugate of ``r^e`` by ``h p^-1``,
so a chain of steps ending at the empty word is a product of conjugates of relators:
a :class:`~fpgroups.proofs.Consequence`, checked by free reduction before it is returned.
Unlike Dehn's algorithm the steps may lengthen the word (up to ``max_length``); the
search is best first (shortest word first, ties in discovery order, so deterministic)
and bounded by ``max_nodes`` and ``max_seconds``. It decides nothing when it fails:
None means "no proof found within the budget".

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
>>> w = P.word("a^2 b a^-2 b^-1")
>>> proof = search_proof(P, w)
>>> proof.proves(P, w), len(proof)
(True, 2)

References
----------
R. Lyndon and P. Schupp, *Combinatorial Group Theory* (1977), ch. V (van Kampen
diagrams: every trivial word is such a product).
"""

from __future__ import annotations

import heapq
import time
from collections import defaultdict

from ..errors import InvalidArgumentError
from ..presentation import Presentation, WordInput
from ..proofs import Consequence, Factor
from ..words import Word
from .algorithm import symmetrized_with_provenance

__all__ = ["search_proof"]


def _reduce(letters: list[int]) -> tuple[int, ...]:
    out: list[int] = []
    for x in letters:
        if out and out[-1] == -x:
            out.pop()
        else:
            out.append(x)
    return tuple(out)


def search_proof(P: Presentation, w: WordInput, *, max_length: int | None = None,
                 max_nodes: int = 20_000, max_seconds: float = 2.0) -> Consequence | None:
    """Return a proof that ``w`` is trivial in ``P`` found by relator substitutions, or None.

    Parameters
    ----------
    P : Presentation
    w : word
    max_length : int, optional
        Longest intermediate word (default: ``len(w)`` plus the longest relator).
    max_nodes : int
        Most words visited.
    max_seconds : float
        Wall-clock budget (a positive number).

    Returns
    -------
    Consequence or None
        A checked proof (``proof.proves(P, w)``), or None when none was found within the
        budget (which proves nothing either way).

    Raises
    ------
    InvalidArgumentError
        For a budget that is not a positive number.
    """
    for name, value in (("max_nodes", max_nodes), ("max_seconds", max_seconds)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
            raise InvalidArgumentError(f"{name} must be a positive number, got {value!r}")
    word = P.word(w)
    if not word:
        return Consequence(())
    longest = max((len(r) for r in P.relators), default=0)
    limit = len(word) + longest if max_length is None else int(max_length)
    by_first: dict[int, list[tuple[tuple[int, ...], int, int, Word]]] = defaultdict(list)
    for sym, i, e, h in symmetrized_with_provenance(P):
        by_first[sym.letters[0]].append((sym.letters, i, e, h))
    deadline = time.perf_counter() + max_seconds
    start = word.letters
    parent: dict[tuple[int, ...], tuple[tuple[int, ...], Factor] | None] = {start: None}
    heap = [(len(start), 0, start)]
    count = 0
    while heap:
        _, _, x = heapq.heappop(heap)
        if len(parent) > max_nodes or time.perf_counter() > deadline:
            return None
        for pos in range(len(x)):
            for z, i, e, h in by_first.get(x[pos], ()):
                n = min(len(z), len(x) - pos)
                for length in range(1, n + 1):
                    if x[pos + length - 1] != z[length - 1]:
                        break
                    t = [-y for y in reversed(z[length:])]
                    new = _reduce(list(x[:pos]) + t + list(x[pos + length:]))
                    if len(new) > limit or new in parent:
                        continue
                    factor = Factor(i, e, h * Word._from_reduced(x[:pos]).inverse())
                    parent[new] = (x, factor)
                    if not new:
                        return _unwind(P, word, parent, new)
                    count += 1
                    heapq.heappush(heap, (len(new), count, new))
    return None


def _unwind(P: Presentation, word: Word, parent, last) -> Consequence | None:
    factors = []
    node = parent[last]
    while node is not None:
        prev, factor = node
        factors.append(factor)
        node = parent[prev]
    proof = Consequence(tuple(reversed(factors)))
    return proof if proof.proves(P, word) else None
