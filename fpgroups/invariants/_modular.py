"""Exact rank and a nonzero maximal minor of an integer matrix, by elimination modulo primes.

The Smith normal form of :mod:`fpgroups.invariants.abelian` works modulo ``N = 2 |D|``,
where ``D`` is a nonzero ``r x r`` minor (``r`` the rank): every nonzero invariant factor
divides ``D``, so none is lost, and no entry grows past ``N`` (plain integer elimination
of a dense 120 x 120 matrix met entries of thousands of digits). Rank and ``D`` are exact,
not probabilistic: a rank mod p never exceeds the rank, and the rank is the largest rank
found modulo primes whose product exceeds the Hadamard bound of every ``(r+1)``-minor
(so each nonzero ``(r+1)``-minor would be nonzero modulo one of them); ``D`` is recovered
by the Chinese remainder theorem from residues modulo primes whose product exceeds twice
its Hadamard bound.

References
----------
J. L. Hafner and K. S. McCurley, *Asymptotically fast triangularization of matrices over
rings*, SIAM J. Comput. 20 (1991); P. D. Domich, R. Kannan and L. E. Trotter, *Hermite
normal form computation using modulo determinant arithmetic*, Math. Oper. Res. 12 (1987).
"""

from __future__ import annotations

import math

import numpy as np

from .._runner import OutOfBudget, past

__all__ = ["rank_and_minor"]

_START = 2 ** 31 - 1     # primes below 2^31: products of two residues fit in int64


def _is_prime(n: int) -> bool:
    """Deterministic Miller-Rabin for n < 3.4e9 (bases 2, 3, 5, 7)."""
    if n < 2:
        return False
    for p in (2, 3, 5, 7):
        if n % p == 0:
            return n == p
    d, s = n - 1, 0
    while d % 2 == 0:
        d, s = d // 2, s + 1
    for a in (2, 3, 5, 7):
        x = pow(a, d, n)
        if x in (1, n - 1):
            continue
        for _ in range(s - 1):
            x = x * x % n
            if x == n - 1:
                break
        else:
            return False
    return True


def _primes():
    p = _START
    while True:
        if _is_prime(p):
            yield p
        p -= 2


def _eliminate(A: np.ndarray, p: int, deadline) -> tuple[list[int], list[int]]:
    """Gaussian elimination of ``A`` (int64, entries in [0, p)) modulo ``p``.

    Returns the pivot rows and columns (in order): a minor nonzero modulo p.
    """
    A = A.copy()
    m, n = A.shape
    rows, cols = [], []
    alive = np.ones(m, dtype=bool)
    for j in range(n):
        if past(deadline):
            raise OutOfBudget("time")
        cand = np.flatnonzero(alive & (A[:, j] != 0))
        if len(cand) == 0:
            continue
        i = int(cand[0])
        inv = pow(int(A[i, j]), p - 2, p)
        alive[i] = False
        rest = np.flatnonzero(alive & (A[:, j] != 0))
        if len(rest):
            f = (A[rest, j] * inv) % p
            A[rest] = (A[rest] - (f[:, None] * A[i][None, :]) % p) % p
        rows.append(i)
        cols.append(j)
    return rows, cols


def _log2_hadamard(M: list[list[int]], k: int) -> float:
    """log2 of the Hadamard bound of every k x k minor (the k largest row norms)."""
    norms = sorted((math.sqrt(sum(x * x for x in row)) for row in M), reverse=True)[:k]
    return sum(math.log2(max(v, 1.0)) for v in norms)


def rank_and_minor(M: list[list[int]], deadline=None) -> tuple[int, int]:
    """Return ``(r, D)``: the rank of integer matrix ``M`` and a nonzero ``r x r`` minor.

    ``D`` is 1 when ``r`` is 0. Raises :class:`OutOfBudget` when ``deadline`` passes.

    Examples
    --------
    >>> rank_and_minor([[2, 4], [6, 8]])
    (2, -8)
    >>> rank_and_minor([[1, 2], [2, 4]])
    (1, 1)
    """
    m = len(M)
    n = len(M[0]) if m else 0
    if m == 0 or n == 0:
        return 0, 1
    big = np.array(M, dtype=object)
    best: tuple[list[int], list[int]] = ([], [])
    log_product = 0.0
    for p in _primes():
        A = np.array((big % p).astype(np.int64))
        rows, cols = _eliminate(A, p, deadline)
        if len(rows) > len(best[0]):
            best = (rows, cols)
        log_product += math.log2(p)
        r = len(best[0])
        if r == min(m, n) or log_product > _log2_hadamard(M, r + 1) + 1:
            break
    rows, cols = best
    r = len(rows)
    if r == 0:
        return 0, 1
    sub = big[np.ix_(sorted(rows), cols)]
    bound = _log2_hadamard(sub.tolist(), r) + 2     # |D| < 2^bound / 2
    residue, modulus, log_product = 0, 1, 0.0
    for p in _primes():
        det = _minor_det_mod(np.array((sub % p).astype(np.int64)), p, deadline)
        # CRT: x = residue (mod modulus), x = det (mod p)
        t = (det - residue) * pow(modulus, -1, p) % p
        residue += modulus * t
        modulus *= p
        log_product += math.log2(p)
        if log_product > bound:
            break
    D = residue if residue <= modulus // 2 else residue - modulus
    return r, D


def _minor_det_mod(A: np.ndarray, p: int, deadline) -> int:
    """Return the determinant of a square int64 matrix modulo p (row swaps counted)."""
    A = A.copy()
    k = len(A)
    det = 1
    for j in range(k):
        if past(deadline):
            raise OutOfBudget("time")
        cand = np.flatnonzero(A[j:, j] != 0)
        if len(cand) == 0:
            return 0
        i = j + int(cand[0])
        if i != j:
            A[[i, j]] = A[[j, i]]
            det = -det
        piv = int(A[j, j])
        det = det * piv % p
        inv = pow(piv, p - 2, p)
        if j + 1 < k:
            f = (A[j + 1:, j] * inv) % p
            A[j + 1:] = (A[j + 1:] - (f[:, None] * A[j][None, :]) % p) % p
    return det % p
