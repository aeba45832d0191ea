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

from collections.abc import Sequence

from ..errors import InvalidPresentationError
from ..presentation import Presentation

__all__ = ['abelian_invariants', 'smith_normal_form', 'relation_matrix']


def _require_presentation(P, what: str) -> None:
    if not isinstance(P, Presentation):
        raise InvalidPresentationError(f"{what} needs an fpgroups.Presentation, got "
                                       f"{type(P).__name__}")


# -- abelian invariants -------------------------------------------------------------------
def relation_matrix(P: Presentation) -> list[list[int]]:
    """Exponent sums: one row per relator, one column per generator."""
    return [list(r.exponent_sums(P.n_generators)) for r in P.relators]


def smith_normal_form(M: Sequence[Sequence[int]], n_columns: int | None = None) -> list[int]:
    """Return the nonzero diagonal entries ``d1 | d2 | ...`` of the Smith normal form of ``M``.

    Examples
    --------
    >>> smith_normal_form([[2, 4], [6, 8]])
    [2, 4]
    """
    A = [list(row) for row in M if any(row)]
    diag: list[int] = []
    while A:
        # pivot: an entry of least absolute value
        _, i, j = min((abs(x), i, j) for i, row in enumerate(A) for j, x in enumerate(row) if x)
        A[0], A[i] = A[i], A[0]
        for row in A:
            row[0], row[j] = row[j], row[0]
        p = A[0][0]
        done = True
        for i in range(1, len(A)):  # clear the column
            q = A[i][0] // p
            if q:
                A[i] = [a - q * b for a, b in zip(A[i], A[0], strict=True)]
            if A[i][0]:
                done = False
        for j in range(1, len(A[0])):  # clear the row
            q = A[0][j] // p
            if q:
                for row in A:
                    row[j] -= q * row[0]
            if A[0][j]:
                done = False
        if not done:
            continue
        if any(x % p for row in A[1:] for x in row[1:]):  # enforce divisibility
            k = next(i for i in range(1, len(A)) if any(x % p for x in A[i][1:]))
            A[0] = [a + b for a, b in zip(A[0], A[k], strict=True)]
            continue
        diag.append(abs(p))
        A = [row[1:] for row in A[1:] if any(row[1:])]
    return diag


def abelian_invariants(P: Presentation, primary: bool = True) -> tuple[int, ...]:
    """Return the abelianization of ``P``: torsion (prime powers, GAP's convention), then 0 per Z.

    Parameters
    ----------
    primary : bool
        True: torsion as prime powers (``(2, 3)`` for Z/6). False: invariant factors
        (``(6,)``).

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
    diag = smith_normal_form(relation_matrix(P))
    rank = P.n_generators - len(diag)
    torsion = [d for d in diag if d > 1]
    if primary:
        torsion = sorted(q for d in torsion for q in _prime_powers(d))
    return tuple(torsion) + (0,) * rank


def _prime_powers(n: int) -> list[int]:
    out, p = [], 2
    while p * p <= n:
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
