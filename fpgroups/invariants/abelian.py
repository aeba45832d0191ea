"""Abelian invariants: the relation matrix of a presentation and its Smith normal form.

``abelian_invariants`` follows GAP's ``AbelianInvariants``: the torsion part as prime
powers in increasing order, then one ``0`` per infinite cyclic factor. ``(2, 0)`` means
Z/2 x Z, ``(2, 3)`` means Z/2 x Z/3 (= Z/6), ``(0, 0, 0)`` means Z^3, ``()`` the trivial
(perfect) abelianization. ``primary=False`` gives invariant factors ``d1 | d2 | ...``.

Examples
--------
>>> import fpgroups as fg
>>> fg.abelian_invariants(fg.examples.get("klein_bottle").presentation)
(2, 0)
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .._runner import OutOfBudget, budget_exceeded, deadline_after, past
from ..errors import InvalidPresentationError
from ..presentation import Presentation
from ._modular import rank_and_minor

__all__ = ['abelian_invariants', 'smith_normal_form', 'relation_matrix', 'abelianization_map']


def _require_presentation(P, what: str) -> None:
    if not isinstance(P, Presentation):
        raise InvalidPresentationError(f"{what} needs an fpgroups.Presentation, got "
                                       f"{type(P).__name__}")


# -- abelian invariants -------------------------------------------------------------------
def relation_matrix(P: Presentation) -> list[list[int]]:
    """Exponent sums: one row per relator, one column per generator."""
    return [list(r.exponent_sums(P.n_generators)) for r in P.relators]


def smith_normal_form(M: Sequence[Sequence[int]], n_columns: int | None = None, *,
                      max_seconds: float | None = None) -> list[int]:
    """Return the nonzero diagonal entries ``d1 | d2 | ...`` of the Smith normal form of ``M``.

    Parameters
    ----------
    M : sequence of sequences of int
    n_columns : int, optional
        Unused (the width is the rows'); kept for callers that pass it.
    max_seconds : float, optional
        Wall-clock budget, checked at every row operation; when it runs out a
        :class:`~fpgroups.errors.BudgetExceededError` is raised (``partial`` None).

    Examples
    --------
    >>> smith_normal_form([[2, 4], [6, 8]])
    [2, 4]
    """
    deadline = deadline_after(max_seconds)
    try:
        return _smith(M, deadline)
    except OutOfBudget:
        raise budget_exceeded(f"smith_normal_form did not finish within max_seconds="
                              f"{max_seconds}", None, f"max_seconds={max_seconds}") from None


#: matrices with at most this many entries are reduced over Z directly
_SMALL = 400


def _smith(M: Sequence[Sequence[int]], deadline: float | None,
           V: list[list[int]] | None = None) -> list[int]:
    """Return the Smith diagonal; raise :class:`OutOfBudget` when ``deadline`` passes.

    With ``V`` (a square matrix, one row per column of ``M``, usually the identity) every
    column operation is applied to ``V`` too, so that on return ``U M V = D`` for some
    unimodular ``U``: row ``j`` of ``V`` is then the image of generator ``j`` in
    ``Z/d1 x ... x Z/dk x Z^(n-k)`` (:func:`abelianization_map`). The column operations
    must then be over Z, so ``V`` always takes the exact reduction.

    Past :data:`_SMALL` entries the elimination works modulo ``N = 2 |D|``, ``D`` a nonzero
    maximal minor (:func:`~fpgroups.invariants._modular.rank_and_minor`, exact): the
    nonzero invariant factors divide ``D``, so they are the diagonal entries' gcds with
    ``N`` below ``N``, and no entry grows past ``N`` (issue 13, item 10: a dense 200 x 200
    matrix took more than 100 s, its entries growing to thousands of digits).
    """
    A = [[int(x) for x in row] for row in M if any(row)]
    if V is not None or not A or len(A) * len(A[0]) <= _SMALL:
        return _smith_reduce(A, deadline, V=V)
    r, D = rank_and_minor(A, deadline)
    N = 2 * abs(D)
    diag = sorted(math.gcd(d, N) for d in _smith_units(A, deadline, N))
    diag = [d for d in diag if d != N]
    if len(diag) != r:     # cannot happen (the rank is exact); never answer wrongly
        return _smith_reduce(A, deadline)
    return diag


def _smith_units(A: list[list[int]], deadline: float | None, N: int) -> list[int]:
    """Diagonalize ``A`` over Z/N: unit pivots first (one pass each), then the rest.

    A pivot that is a unit modulo N is scaled to 1 (multiplying a row by a unit is an
    equivalence over Z/N), its column cleared with numpy's object arrays, and its row and
    column dropped. When no entry is a unit, :func:`_smith_reduce` finishes modulo N.
    """
    B = np.array(A, dtype=object) % N
    diag: list[int] = []
    while B.size:
        if past(deadline):
            raise OutOfBudget("time")
        B = B[np.any(B != 0, axis=1)]
        if not B.size:
            break
        B = B[:, np.any(B != 0, axis=0)]
        flat = B.ravel()
        unit = next((k for k in np.flatnonzero(flat != 0).tolist()
                     if math.gcd(int(flat[k]), N) == 1), None)
        if unit is None:
            return diag + _smith_reduce(B.tolist(), deadline, N)
        i, j = divmod(unit, B.shape[1])
        B[[0, i]] = B[[i, 0]]
        B[:, [0, j]] = B[:, [j, 0]]
        B[0] = B[0] * pow(int(B[0, 0]), -1, N) % N
        B = (B[1:, 1:] - np.multiply.outer(B[1:, 0], B[0, 1:])) % N
        diag.append(1)
    return diag


def _smith_reduce(A: list[list[int]], deadline: float | None, N: int = 0,
                  V: list[list[int]] | None = None) -> list[int]:
    """Diagonalize ``A`` in place by integer row and column operations (modulo N if N).

    ``V`` (only with ``N == 0``) receives every column operation, as in :func:`_smith`.
    """
    half = N // 2

    def red(row: list[int]) -> list[int]:   # symmetric residues: |x| <= N / 2
        return [(x + half) % N - half for x in row]
    if N:
        A = [r for r in (red(row) for row in A) if any(r)]
    diag: list[int] = []

    def swap_columns(a: int, b: int) -> None:
        if V is not None:
            c = len(diag)
            for row in V:
                row[c + a], row[c + b] = row[c + b], row[c + a]

    def subtract_column(j: int, q: int) -> None:   # column j -= q * column 0
        if V is not None:
            c = len(diag)
            for row in V:
                row[c + j] -= q * row[c]

    while A:
        if past(deadline):
            raise OutOfBudget("time")
        # pivot: an entry of least absolute value
        _, i, j = min((abs(x), i, j) for i, row in enumerate(A) for j, x in enumerate(row) if x)
        A[0], A[i] = A[i], A[0]
        for row in A:
            row[0], row[j] = row[j], row[0]
        swap_columns(0, j)
        p = A[0][0]
        done = True
        for i in range(1, len(A)):  # clear the column
            if i & 15 == 0 and past(deadline):
                raise OutOfBudget("time")
            q = A[i][0] // p
            if q:
                A[i] = [a - q * b for a, b in zip(A[i], A[0], strict=True)]
                if N:
                    A[i] = red(A[i])
            if A[i][0]:
                done = False
        for j in range(1, len(A[0])):  # clear the row
            q = A[0][j] // p
            if q:
                for row in A:
                    row[j] -= q * row[0]
                    if N:
                        row[j] = (row[j] + half) % N - half
                subtract_column(j, q)
            if A[0][j]:
                done = False
        if not done:
            continue
        if any(x % p for row in A[1:] for x in row[1:]):  # enforce divisibility
            k = next(i for i in range(1, len(A)) if any(x % p for x in A[i][1:]))
            A[0] = [a + b for a, b in zip(A[0], A[k], strict=True)]
            if N:
                A[0] = red(A[0])
            continue
        diag.append(abs(p))
        A = [row[1:] for row in A[1:] if any(row[1:])]
    return diag


def abelianization_map(P: Presentation, *, max_seconds: float | None = None
                       ) -> tuple[tuple[int, ...], tuple[tuple[int, ...], ...]]:
    """Return the map of ``P`` onto its abelianization ``Z/d1 x ... x Z/dk x Z^r``.

    From the Smith normal form ``U M V = D`` of the relation matrix ``M``: generator ``j``
    goes to row ``j`` of ``V``, read modulo ``d_i`` in the torsion coordinates (those with
    ``d_i = 1`` are dropped). The kernel is exactly the span of the relators' exponent
    vectors, so two words have equal images iff they are equal in the abelianization.

    Returns
    -------
    moduli : tuple of int
        The torsion invariant factors ``d_i > 1`` (``d1 | d2 | ...``), then one ``0`` per
        free coordinate.
    images : tuple of tuple of int
        One vector (``len(moduli)`` entries, each in ``0..d_i-1`` where ``d_i > 0``) per
        generator.

    Raises
    ------
    BudgetExceededError
        When ``max_seconds`` runs out.

    Examples
    --------
    >>> import fpgroups as fg
    >>> abelianization_map(fg.Presentation.parse("<a, b | a^2 b^-2>"))
    ((2, 0), ((1, 1), (0, 1)))
    """
    _require_presentation(P, "abelianization_map")
    n = P.n_generators
    V = [[int(i == j) for j in range(n)] for i in range(n)]
    try:
        diag = _smith(relation_matrix(P), deadline_after(max_seconds), V)
    except OutOfBudget:
        raise budget_exceeded(f"abelianization_map did not finish within max_seconds="
                              f"{max_seconds}", None, f"max_seconds={max_seconds}") from None
    keep = [i for i, d in enumerate(diag) if d > 1] + list(range(len(diag), n))
    moduli = tuple(diag[i] if i < len(diag) else 0 for i in keep)
    images = tuple(tuple(V[j][i] % m if m else V[j][i] for i, m in zip(keep, moduli,
                                                                         strict=True))
                   for j in range(n))
    return moduli, images


def abelian_invariants(P: Presentation, primary: bool = True, *,
                       max_seconds: float | None = None) -> tuple[int, ...]:
    """Return the abelianization of ``P``: torsion (prime powers, GAP's convention), then 0 per Z.

    Parameters
    ----------
    primary : bool
        True: torsion as prime powers (``(2, 3)`` for Z/6). False: invariant factors
        (``(6,)``).
    max_seconds : float, optional
        Wall-clock budget of the Smith normal form and of the prime factorization (kept
        within about 1.1 times it plus 0.2 s); when it runs out a
        :class:`~fpgroups.errors.BudgetExceededError` is raised. None (default): no bound.

    Raises
    ------
    BudgetExceededError
        When ``max_seconds`` runs out.

    Examples
    --------
    >>> import fpgroups as fg
    >>> abelian_invariants(fg.Presentation.parse("<a, b | a^2, b^3>"))
    (2, 3)
    >>> abelian_invariants(fg.Presentation.parse("<a, b | a^2, b^3>"), primary=False)
    (6,)
    >>> abelian_invariants(fg.examples.get("robots3").presentation)
    (0, 0, 0)
    """
    _require_presentation(P, "abelian_invariants")
    deadline = deadline_after(max_seconds)
    try:
        diag = _smith(relation_matrix(P), deadline)
        rank = P.n_generators - len(diag)
        torsion = [d for d in diag if d > 1]
        if primary:
            torsion = sorted(q for d in torsion for q in _prime_powers(d, deadline))
    except OutOfBudget:
        raise budget_exceeded(f"abelian_invariants ({P.n_generators} generators, "
                              f"{len(P.relators)} relators) did not finish within "
                              f"max_seconds={max_seconds}", None,
                              f"max_seconds={max_seconds}") from None
    return tuple(torsion) + (0,) * rank


def _prime_powers(n: int, deadline: float | None = None) -> list[int]:
    out, p = [], 2
    while p * p <= n:
        if p & 0xFFFF == 0 and past(deadline):
            raise OutOfBudget("time")
        if n % p == 0:
            q = 1
            while n % p == 0:
                n //= p
                q *= p
            out.append(q)
        p += 1
    if n > 1:
        out.append(n)
    return out
