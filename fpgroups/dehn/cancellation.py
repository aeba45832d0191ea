"""Small cancellation conditions C'(λ), C(p), T(q) of a presentation, and what they prove.

A *piece* is a nonempty common prefix of two distinct elements of the symmetrized relator
set R* (all cyclic permutations of the relators and their inverses). The conditions:

- C'(λ): every piece that is a prefix of r in R* is shorter than λ|r|;
- C(p): no element of R* is a product of fewer than p pieces;
- T(q): for 3 <= h < q, no cycle r_1, ..., r_h in R* (r_{i+1} != r_i^-1, cyclically)
  has cancellation in every product r_1 r_2, ..., r_h r_1.

The report lists only what the theorems say: C'(1/6) makes Dehn's algorithm complete
(Greendlinger's lemma); C'(1/4)-T(4), C(6), C(4)-T(4) and C(3)-T(6) give a solvable word
problem, which this module does not turn into a claim about Dehn's algorithm.

Examples
--------
>>> import fpgroups as fg
>>> sc = fg.small_cancellation(fg.examples.get("surface2").presentation)
>>> sc.piece_ratio, sc.c_prime(Fraction(1, 6)), sc.dehn_complete
(Fraction(1, 8), True, True)
>>> sc = fg.small_cancellation(fg.examples.get("Z2").presentation)
>>> sc.piece_ratio, sc.c_p, sc.t_q, sc.dehn_complete
(Fraction(1, 4), 4, 4, False)

References
----------
Lyndon & Schupp, *Combinatorial Group Theory*, chapter V: Theorem 4.4 (Greendlinger's lemma
for C'(1/6)), section 4 (C'(1/4)-T(4)), Lyndon's theorems for C(6), C(4)-T(4), C(3)-T(6).
"""

from __future__ import annotations

from fractions import Fraction

from collections.abc import Iterator, Mapping

import numpy as np

from ..errors import InvalidPresentationError
from ..presentation import Presentation
from ..symmetrized import SymmetrizedRelators
from ..words import Word
from ._pieces import least_cycle, least_piece_count, max_piece_lengths, piece_ratio

__all__ = ["small_cancellation", "SmallCancellation", "PieceLengths"]

#: Cycles r_1..r_h are looked for up to this h when computing T(q).
T_SEARCH_LIMIT = 12


def small_cancellation(P: Presentation) -> SmallCancellation:
    """Return the small cancellation report of ``P``.

    Parameters
    ----------
    P : Presentation

    Returns
    -------
    SmallCancellation

    Examples
    --------
    >>> import fpgroups as fg
    >>> print(small_cancellation(fg.examples.get("surface3").presentation).summary())
    C'(1/6) holds (largest piece/relator ratio 1/12; C(12), T(12))
      - C'(1/6): by Greendlinger's lemma (Lyndon-Schupp V.4.4) every nonempty freely reduced
      trivial word contains more than half of a relator, so Dehn's algorithm solves the word
      problem
    """
    if not isinstance(P, Presentation):
        raise InvalidPresentationError(
            f"small_cancellation needs an fpgroups.Presentation, got {type(P).__name__}")
    return SmallCancellation(P)


class SmallCancellation:
    """Pieces and small cancellation conditions of a presentation (read-only).

    Attributes
    ----------
    presentation : Presentation
    symmetrized : SymmetrizedRelators
        R*, as :meth:`Presentation.symmetrized_relators` gives it (a lazy sequence of words).
    max_piece : PieceLengths
        For each element of R*, the length of its longest piece prefix: a read-only mapping
        from Word to int (lookups in linear time, no word materialized until asked).
    piece_ratio : Fraction
        The largest |piece| / |r| over pieces that are prefixes of r (0 without pieces):
        C'(λ) holds exactly for λ > piece_ratio.
    c_p : int or None
        The largest p with C(p) (None: C(p) for every p, no element is a product of pieces).
    t_q : int or None
        The largest q with T(q) (computed on first use; None: no cycle of length 3 up to
        :data:`T_SEARCH_LIMIT` was found, so T(q) holds at least for q <= that limit + 1).
    """

    def __init__(self, P: Presentation):
        self.presentation = P
        self.symmetrized = P.symmetrized_relators()
        lengths = max_piece_lengths(self.symmetrized)
        self.max_piece = PieceLengths(self.symmetrized, lengths)
        self.piece_ratio = piece_ratio(self.symmetrized, lengths)
        self.c_p = least_piece_count(self.symmetrized, lengths)
        self._t_q: list = []
        self._pieces: list = []

    def __repr__(self) -> str:
        return f"<SmallCancellation {self.summary().splitlines()[0]} for {self.presentation}>"

    # -- the conditions ---------------------------------------------------------------
    def c_prime(self, lam: Fraction | float) -> bool:
        """Return True when C'(λ) holds: every piece is shorter than λ times its relator."""
        return self.piece_ratio < Fraction(lam)

    def satisfies_c(self, p: int) -> bool:
        """Return True when C(p) holds."""
        return self.c_p is None or p <= self.c_p

    @property
    def t_q(self) -> int | None:
        """The largest q with T(q), computed on first use (None: no short cycle, see above)."""
        if not self._t_q:
            self._t_q.append(least_cycle(self.symmetrized, T_SEARCH_LIMIT))
        return self._t_q[0]

    def satisfies_t(self, q: int) -> bool:
        """Return True when T(q) holds (q <= :data:`T_SEARCH_LIMIT` + 1 when no cycle was found)."""
        t = self.t_q
        return q <= (T_SEARCH_LIMIT + 1 if t is None else t)

    def pieces(self) -> tuple[Word, ...]:
        """All pieces of R* (every prefix of a longest piece), shortlex ordered.

        Examples
        --------
        >>> import fpgroups as fg
        >>> len(small_cancellation(fg.examples.get("Z2").presentation).pieces())
        4
        """
        every = (Word._from_reduced(t) for t in self._piece_letters())
        return tuple(sorted(every, key=Word.shortlex_key))

    def _piece_letters(self) -> set[tuple[int, ...]]:
        """Return the pieces as letter tuples (built once, no Word until asked)."""
        if not self._pieces:
            found = {self.max_piece.piece(i).letters
                     for i, k in enumerate(self.max_piece.lengths) if k}
            self._pieces.append({p[:j] for p in found for j in range(1, len(p) + 1)})
        return self._pieces[0]

    # -- what follows from them -------------------------------------------------------
    @property
    def dehn_complete(self) -> bool:
        """True when C'(1/6) holds, so Dehn's algorithm solves the word problem."""
        return self.c_prime(Fraction(1, 6))

    @property
    def dehn_certificate(self) -> str | None:
        """The theorem that makes Dehn's algorithm complete, or None."""
        if not self.dehn_complete:
            return None
        if not self.symmetrized:
            return "no relators: Dehn's algorithm is free reduction in a free group"
        return (f"C'(1/6) small cancellation (largest piece ratio {self.piece_ratio}): "
                "Greendlinger's lemma, Lyndon-Schupp V.4.4")

    def theorems(self) -> tuple[str, ...]:
        """Return the theorems whose hypotheses hold, each with what it proves (nothing more)."""
        out = []
        if not self.symmetrized:
            out.append("no relators: the group is free and free reduction solves the word "
                       "problem")
            return tuple(out)
        if self.dehn_complete:
            out.append("C'(1/6): by Greendlinger's lemma (Lyndon-Schupp V.4.4) every nonempty "
                       "freely reduced trivial word contains more than half of a relator, so "
                       "Dehn's algorithm solves the word problem")
            return tuple(out)
        if self.c_prime(Fraction(1, 4)) and self.satisfies_t(4):
            out.append("C'(1/4)-T(4): the word problem is solvable (Lyndon-Schupp V.4); no "
                       "claim about Dehn's algorithm alone is made here")
        if self.satisfies_c(6):
            out.append("C(6): the word problem is solvable (Lyndon 1966, Lyndon-Schupp V.5), "
                       "not by Dehn's algorithm in general")
        if self.satisfies_c(4) and self.satisfies_t(4):
            out.append("C(4)-T(4): the word problem is solvable (Lyndon 1966, Lyndon-Schupp "
                       "V.5), not by Dehn's algorithm in general (Z^2 is C(4)-T(4))")
        if self.satisfies_c(3) and self.satisfies_t(6):
            out.append("C(3)-T(6): the word problem is solvable (Lyndon 1966, Lyndon-Schupp "
                       "V.5), not by Dehn's algorithm in general")
        return tuple(out)

    def summary(self) -> str:
        """Return a short report: the conditions, then the theorems that apply."""
        head = "C'(1/6) holds" if self.dehn_complete else "C'(1/6) fails"
        c = "C(p) for all p" if self.c_p is None else f"C({self.c_p})"
        t = (f"T(q) for q <= {T_SEARCH_LIMIT + 1}" if self.t_q is None else f"T({self.t_q})")
        lines = [f"{head} (largest piece/relator ratio {self.piece_ratio}; {c}, {t})"]
        theorems = self.theorems()
        lines += [f"  - {s}" for s in theorems] or ["  - no small cancellation theorem applies"]
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """JSON-friendly summary."""
        return {"piece_ratio": str(self.piece_ratio), "c_prime_1_6": self.dehn_complete,
                "c_p": self.c_p, "t_q": self.t_q, "theorems": list(self.theorems()),
                "n_pieces": len(self._piece_letters()), "n_symmetrized": len(self.symmetrized)}


class PieceLengths(Mapping[Word, int]):
    """Read-only mapping: element of R* to the length of its longest piece prefix.

    Iterates R* in its order; ``lengths[i]`` is the value of ``symmetrized[i]``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> mp = small_cancellation(fg.examples.get("Z2").presentation).max_piece
    >>> len(mp), mp[fg.Word([1, 2, -1, -2])], len(mp.piece(0))
    (8, 1, 1)
    """

    __slots__ = ("symmetrized", "lengths")

    def __init__(self, symmetrized: SymmetrizedRelators, lengths: np.ndarray):
        self.symmetrized = symmetrized
        self.lengths = tuple(lengths.tolist())

    def __getitem__(self, w: Word) -> int:
        i = self.symmetrized.locate(w)
        if i is None:
            raise KeyError(w)
        return self.lengths[i]

    def __contains__(self, w) -> bool:
        return self.symmetrized.locate(w) is not None

    def __iter__(self) -> Iterator[Word]:
        return iter(self.symmetrized)

    def __len__(self) -> int:
        return len(self.lengths)

    def items(self):  # type: ignore[override]
        """Pairs (element, longest piece length) in the order of R*, without lookups."""
        return zip(self.symmetrized, self.lengths, strict=True)

    def values(self):  # type: ignore[override]
        """Return the lengths, in the order of R*."""
        return iter(self.lengths)

    def piece(self, i: int) -> Word:
        """Return the longest piece prefix of element ``i`` of R* (only its letters are built)."""
        c, off = self.symmetrized.rotation(i)
        t, k = self.symmetrized.cores[c], self.lengths[i]
        n = len(t)
        letters = t[off:off + k] if off + k <= n else t[off:] + t[:off + k - n]
        return Word._from_reduced(letters)
