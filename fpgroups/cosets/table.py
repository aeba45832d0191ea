"""Complete coset tables: the result of a coset enumeration, and the check that makes it proof.

A :class:`CosetTable` is the finished table of a Todd–Coxeter enumeration of the cosets of a
subgroup H = <subgroup words> in G = <X | R>: row ``c`` is coset ``c`` (coset 0 is H itself),
column ``2 i`` the action of generator ``i + 1`` and column ``2 i + 1`` that of its inverse
(the letter order ``a A b B ...`` of the project's shortlex). Cosets are numbered in the
order a breadth-first search from coset 0 meets them, letters in that order, so coset ``c``'s
shortlex-least representative is the ``c``-th word of the transversal.

Why a complete, consistent table proves the index (Sims, *Computation with Finitely
Presented Groups*, ch. 5, Prop. 5.1.3 and §5.2):

- **index >= n.** :meth:`CosetTable.verify` (separate, plain code) checks that the table is
  complete, that each generator's column is a permutation with its inverse's column as the
  inverse permutation, that every relator fixes every coset, that every subgroup generator
  fixes coset 0, and that the action is transitive. Then the columns define an action of G
  on the n rows (relators act trivially: von Dyck's theorem), transitive, and the
  stabilizer K of row 0 contains H; so ``[G : H] >= [G : K] = n``.
- **index <= n.** Every entry ``c . x = d`` the enumeration writes is a true statement
  ``H w_c x = H w_d`` about the cosets of H (a definition names a new coset; a deduction or
  a coincidence follows from a relator holding at a coset, or from a subgroup generator at
  coset 0). A complete table is closed under right multiplication by every generator and
  its inverse, so the n cosets ``H w_c`` cover G: ``[G : H] <= n``.

Together: ``[G : H] = n`` exactly, and the rows are the cosets of H with G's action on them
(for H = 1, the regular representation). The lower bound is re-checked independently of the
enumeration each time a table is built; the upper bound is the soundness of the
enumeration's rules, whose record (cosets defined, coincidences) the certificate carries,
and :meth:`CosetTable.prove_upper_bound` re-proves it from the finished table alone where
its deduction closure reaches every edge (:mod:`fpgroups.cosets.upper_bound`).

Examples
--------
>>> import fpgroups as fg
>>> T = fg.enumerate_cosets(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^3>"))
>>> T.index
12
>>> T.verify()
>>> T.coset_of("a b a"), T.transversal()[T.coset_of("a b a")]
(8, Word([1, 2, 1]))
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InvalidArgumentError, VerificationError
from ..presentation import Presentation, WordInput
from ..words import Word
from .upper_bound import prove_upper_bound

__all__ = ["CosetTable", "CosetCertificate", "verify_table", "column_of"]


#: The provenance the enumeration stamps on the tables it finishes (see ``enumerated``).
ENUMERATED = object()


def column_of(letter: int) -> int:
    """Return the table column of a letter: ``2 (i - 1)`` for ``+i``, ``2 (i - 1) + 1`` for ``-i``.

    Examples
    --------
    >>> column_of(1), column_of(-1), column_of(2), column_of(-2)
    (0, 1, 2, 3)
    """
    return 2 * (letter - 1) if letter > 0 else 2 * (-letter - 1) + 1


@dataclass(frozen=True)
class CosetCertificate:
    """The evidence for a coset table's index (see the module's notes).

    Attributes
    ----------
    index : int
        The index [G : H] proven: the number of rows of the verified table.
    checks : tuple of str
        What :func:`verify_table` re-checked on the finished table (the lower bound).
    strategy : str
        The enumeration's strategy ('hlt' or 'felsch'): the upper bound is the soundness of
        its definitions, deductions and coincidences (Sims, ch. 5).
    cosets_defined : int
        Cosets the enumeration defined in all (the record's total work).
    max_active : int
        The most cosets alive at one time (the table's peak size).
    coincidences : int
        Cosets found equal to others and removed.
    """

    index: int
    checks: tuple[str, ...]
    strategy: str = ""
    cosets_defined: int = 0
    max_active: int = 0
    coincidences: int = 0


CHECKS = ("complete", "columns are permutations, inverse columns inverse",
           "every relator fixes every coset", "every subgroup generator fixes coset 0",
           "transitive")


def verify_table(table: np.ndarray, n_generators: int, relators, subgroup) -> None:
    """Re-check a coset table by code independent of the enumeration; raise if it fails.

    Parameters
    ----------
    table : numpy.ndarray
        Shape ``(n, 2 * n_generators)``, integer entries.
    n_generators : int
    relators, subgroup : sequences of Word
        The presentation's relators and the subgroup's generators.

    Raises
    ------
    VerificationError
        Naming the first check that fails (``check`` attribute: 'shape', 'complete',
        'permutation', 'inverse', 'relator', 'subgroup', 'transitive').

    Examples
    --------
    >>> import numpy as np
    >>> verify_table(np.array([[1, 1], [0, 0]]), 1, [Word([1, 1])], [])
    >>> verify_table(np.array([[1, 1], [0, 0]]), 1, [Word([1, 1, 1])], [])
    Traceback (most recent call last):
    ...
    fpgroups.errors.VerificationError: relator 0 (Word([1, 1, 1])) moves coset 0 to 1
    """
    t = np.asarray(table)
    if t.ndim != 2 or t.shape[1] != 2 * n_generators or t.shape[0] < 1:
        raise VerificationError(f"a coset table of {n_generators} generators has shape "
                                f"(n >= 1, {2 * n_generators}), got {t.shape}", "shape")
    if not np.issubdtype(t.dtype, np.integer):
        raise VerificationError(f"coset table entries must be integers, got {t.dtype}", "shape")
    n = t.shape[0]
    bad = np.argwhere((t < 0) | (t >= n))
    if len(bad):
        c, x = map(int, bad[0])
        raise VerificationError(f"the table is not complete: coset {c}, column {x} holds "
                                f"{int(t[c, x])} (cosets are 0..{n - 1})", "complete")
    ident = np.arange(n)
    for x in range(0, 2 * n_generators, 2):
        if not np.array_equal(np.sort(t[:, x]), ident):
            raise VerificationError(f"column {x} (generator {x // 2 + 1}) is not a permutation",
                                    "permutation")
        if not np.array_equal(t[t[:, x], x + 1], ident):
            raise VerificationError(f"column {x + 1} is not the inverse of column {x}",
                                    "inverse")
    for k, r in enumerate(relators):
        image = ident
        for letter in r:
            image = t[image, column_of(letter)]
        moved = np.flatnonzero(image != ident)
        if len(moved):
            c = int(moved[0])
            raise VerificationError(f"relator {k} ({r!r}) moves coset {c} to {int(image[c])}",
                                    "relator")
    for k, w in enumerate(subgroup):
        c = 0
        for letter in w:
            c = int(t[c, column_of(letter)])
        if c != 0:
            raise VerificationError(f"subgroup generator {k} ({w!r}) moves coset 0 to {c}",
                                    "subgroup")
    rows = t.tolist()
    seen = [False] * n
    seen[0] = True
    stack = [0]
    count = 1
    while stack:
        c = stack.pop()
        for d in rows[c]:
            if not seen[d]:
                seen[d] = True
                count += 1
                stack.append(d)
    if count != n:
        raise VerificationError(f"the action is not transitive: coset 0 reaches {count} of "
                                f"{n} cosets", "transitive")


@dataclass(frozen=True, eq=False)
class CosetTable:
    """A complete, verified coset table of a subgroup of a finitely presented group.

    Built by :func:`~fpgroups.cosets.enumerate_cosets`; constructing one directly re-checks
    the table (:meth:`verify`), so no CosetTable holds a false claim about its lower bound.

    Parameters
    ----------
    presentation : Presentation
        The group G.
    subgroup : tuple of Word
        Generators of the subgroup H.
    table : numpy.ndarray
        int32, shape ``(index, 2 * n_generators)``; stored read-only, in the breadth-first
        numbering of the module's notes when ``standardize`` (the default).
    certificate : CosetCertificate, optional
        Filled in by the enumeration; rebuilt from the checks when not given.

    Attributes
    ----------
    index : int
        [G : H], the number of cosets.

    Examples
    --------
    >>> import numpy as np, fpgroups as fg
    >>> P = fg.Presentation.parse("<a | a^3>")
    >>> T = CosetTable(P, (), np.array([[1, 2], [2, 0], [0, 1]]))
    >>> T.index, T.permutations()
    (3, ((1, 2, 0),))
    >>> CosetTable(P, (), np.array([[1, 1], [0, 0]]))
    Traceback (most recent call last):
    ...
    fpgroups.errors.VerificationError: relator 0 (Word([1, 1, 1])) moves coset 0 to 1
    """

    presentation: Presentation
    subgroup: tuple[Word, ...]
    table: np.ndarray = field(repr=False)
    certificate: CosetCertificate | None = field(default=None, repr=False)
    standardize: bool = field(default=True, repr=False)
    # set by the enumeration after construction, never by a caller (not an init field:
    # a constructor argument let a hand-made table claim the enumeration's upper bound)
    provenance: object = field(default=None, init=False, repr=False)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        P = self.presentation
        if not isinstance(P, Presentation):
            raise InvalidArgumentError(
                f"presentation must be an fpgroups.Presentation, got {type(P).__name__}")
        sub = tuple(P.word(w) for w in self.subgroup)
        t = np.array(self.table, dtype=np.int64)
        verify_table(t, P.n_generators, P.relators, sub)
        if self.standardize:
            t = _standardize(t)
        t = t.astype(np.int32)
        t.setflags(write=False)
        object.__setattr__(self, "subgroup", sub)
        object.__setattr__(self, "table", t)
        cert = self.certificate
        if cert is None:
            cert = CosetCertificate(int(t.shape[0]), CHECKS)
        elif cert.index != t.shape[0]:
            raise VerificationError(f"the certificate claims index {cert.index}, the table has "
                                    f"{t.shape[0]} rows", "index")
        object.__setattr__(self, "certificate", cert)

    @property
    def enumerated(self) -> bool:
        """True when the table comes from our enumeration, whose soundness gives index <= n.

        A table built by hand is only verified as an action (index >= n; see the module's
        notes): it may be the action on the cosets of a larger subgroup, so it proves the
        lower bound alone, and :class:`~fpgroups.cosets.FiniteSolver` refuses it.
        """
        return self.provenance is ENUMERATED

    @property
    def index(self) -> int:
        """[G : H]: the number of cosets."""
        return int(self.table.shape[0])

    def __len__(self) -> int:
        return self.index

    def verify(self) -> None:
        """Re-check the table (:func:`verify_table`); raise VerificationError if it fails."""
        verify_table(self.table, self.presentation.n_generators, self.presentation.relators,
                     self.subgroup)

    def prove_upper_bound(self, max_seconds: float | None = None) -> bool | None:
        """Re-prove ``index <= n`` from the table alone (the deduction closure).

        :func:`~fpgroups.cosets.upper_bound.prove_upper_bound` shows every Schreier
        generator of the stabilizer of coset 0 lies in H, by code that shares nothing with
        the enumeration; with :meth:`verify` (index >= n) the index is then proven twice
        over. True: proven; False: the closure did not reach every edge (the bound then
        rests on the enumeration's soundness, and for a table built by hand is unproven);
        None: out of budget. The answer is cached.

        Examples
        --------
        >>> import fpgroups as fg
        >>> fg.enumerate_cosets(fg.Presentation.parse("<a, b | a^3, b^2, (a b)^2>")
        ...                     ).prove_upper_bound()
        True
        """
        if "upper" not in self._cache:
            found = prove_upper_bound(self.table, self.presentation.relators, self.subgroup,
                                      max_seconds=max_seconds)
            if found is None:
                return None
            self._cache["upper"] = found
        return self._cache["upper"]

    def permutations(self) -> tuple[tuple[int, ...], ...]:
        """Return each generator's permutation of the cosets ``0..index-1`` (image tuples).

        Coset 0 is the subgroup; entry ``k`` of tuple ``i`` is the coset ``k . g_{i+1}``.
        """
        cached = self._cache.get("perms")
        if cached is None:
            cached = tuple(tuple(self.table[:, 2 * i].tolist())
                           for i in range(self.presentation.n_generators))
            self._cache["perms"] = cached
        return cached

    def _rows(self) -> list[list[int]]:
        rows = self._cache.get("rows")
        if rows is None:
            rows = self.table.tolist()
            self._cache["rows"] = rows
        return rows

    def coset_of(self, word: WordInput, start: int = 0) -> int:
        """Return the coset ``start . word`` (by default the coset H word)."""
        w = self.presentation.word(word)
        if isinstance(start, bool) or not isinstance(start, int) or not 0 <= start < self.index:
            raise InvalidArgumentError(f"start must be a coset 0..{self.index - 1}, got {start!r}")
        rows = self._rows()
        c = start
        for letter in w:
            c = rows[c][2 * (letter - 1) if letter > 0 else -2 * letter - 1]
        return c

    def transversal(self) -> tuple[Word, ...]:
        """Return the shortlex-least word (letters ``a A b B ...``) of each coset, by coset.

        Found by a breadth-first search from coset 0 trying letters in that order; the
        table's numbering is that search's, so the words come in shortlex order.
        """
        cached = self._cache.get("transversal")
        if cached is None:
            cached = tuple(Word._from_reduced(w) for w in _bfs_words(self._rows()))
            self._cache["transversal"] = cached
        return cached

    def to_dict(self) -> dict[str, Any]:
        """Return a JSON-friendly dict: index, subgroup words and the table's rows."""
        P = self.presentation
        return {"index": self.index, "subgroup": [P.format(w) for w in self.subgroup],
                "columns": [n + s for n in P.generators for s in ("", "^-1")],
                "table": self.table.tolist()}


def _letter_of(column: int) -> int:
    return column // 2 + 1 if column % 2 == 0 else -(column // 2 + 1)


def _bfs_words(rows: list[list[int]]) -> list[tuple[int, ...]]:
    """Return the breadth-first (shortlex-least) word of each coset, indexed by coset."""
    n = len(rows)
    words: list[tuple[int, ...] | None] = [None] * n
    words[0] = ()
    queue = [0]
    letters = [_letter_of(x) for x in range(len(rows[0]) if rows else 0)]
    for c in queue:
        wc = words[c]
        for x, d in enumerate(rows[c]):
            if words[d] is None:
                words[d] = wc + (letters[x],)  # type: ignore[operator]
                queue.append(d)
    return words  # type: ignore[return-value]


def _standardize(t: np.ndarray) -> np.ndarray:
    """Renumber the cosets in breadth-first order from coset 0 (letters in column order)."""
    rows = t.tolist()
    n = len(rows)
    new = [-1] * n
    new[0] = 0
    order = [0]
    for c in order:
        for d in rows[c]:
            if new[d] < 0:
                new[d] = len(order)
                order.append(d)
    perm = np.array(new, dtype=np.int64)
    out = np.empty_like(t)
    out[perm] = perm[t]
    return out
