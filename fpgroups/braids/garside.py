"""Garside's left-greedy normal form of braids: a canonical form that decides B_n.

Every braid on ``n`` strands is uniquely ``Δ^k A_1 ⋯ A_r`` where Δ is the half twist,
each ``A_i`` is a *simple* braid (a positive braid in which any two strands cross at most
once) other than 1 and Δ, and each pair is *left-weighted*: the finishing set of ``A_i``
(the ``s_j`` that divide it on the right) contains the starting set of ``A_{i+1}`` (the
``s_j`` that divide it on the left). Simple braids are in bijection with permutations of
the strands, so a normal form is an integer and a tuple of permutations; equal braids have
equal normal forms and the word problem of B_n is decided by comparing them.

Conventions. A braid word is a sequence of nonzero integers, ``+k`` for ``s_k`` and ``-k``
for its inverse (1 <= k < n), as in :mod:`fpgroups.braids.action`. A simple braid is
stored as its permutation in the convention of
:func:`~fpgroups.braids.action.braid_permutation` (0-based; entry ``i`` is the strand, by
its starting position, that ends at position ``i``), so that the permutation of a product
is the composition ``(u v)[i] = u[v[i]]``; Δ is ``(n-1, ..., 1, 0)``.

Algorithm. A negative letter is ``s_k^-1 = Δ^-1 (Δ s_k^-1)`` with ``Δ s_k^-1`` simple, and
``X Δ^-1 = Δ^-1 τ(X)`` for Garside's automorphism ``τ(s_k) = s_{n-k}`` moves every Δ^-1
to the front; the positive rest is multiplied in one simple factor at a time, each new
factor left-weighted against the tail of the sequence (at most one pass from the right,
stopping at the first pair that does not change), and factors equal to Δ leave through the
front. Left-weighting a pair ``(A, B)`` moves the greatest left divisor of ``B`` that keeps
``A`` simple (``∂A ∧ B``) into ``A``, found one crossing at a time from descent sets; the
pairs met are cached (at most 2^15 of them, so memory stays bounded).

Examples
--------
>>> from fpgroups.braids import left_normal_form
>>> nf = left_normal_form([1, 2, 1], 3)        # s1 s2 s1 is the half twist Δ of B_3
>>> nf.inf, nf.factors
(1, ())
>>> left_normal_form([-1], 3).inf, left_normal_form([-1], 3).factors
(-1, ((1, 2, 0),))
>>> left_normal_form([1, 2, -1, -2, 1, -1], 3).is_identity()
False
>>> left_normal_form([1, 2, 1, -2, -1, -2], 3).is_identity()
True

References
----------
F. A. Garside, The braid group and other groups, Quart. J. Math. Oxford 20 (1969) 235-254;
D. B. A. Epstein et al., *Word Processing in Groups* (1992), chapter 9 (Thurston);
E. A. Elrifai and H. R. Morton, Algorithms for positive braids, Quart. J. Math. Oxford 45
(1994) 479-497.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache, lru_cache

from ..errors import InvalidArgumentError
from .action import _braid_letters, _is_int

__all__ = ["LeftNormalForm", "left_normal_form"]

Perm = tuple[int, ...]


@dataclass(frozen=True)
class LeftNormalForm:
    """The left normal form ``Δ^inf · A_1 ⋯ A_r`` of a braid on ``n`` strands.

    Build it with :func:`left_normal_form`; the constructor checks the conditions that make
    the form unique (each factor a permutation of ``range(n)``, neither the identity nor Δ,
    consecutive factors left-weighted) and raises :class:`~fpgroups.errors.InvalidArgumentError`
    otherwise. Frozen and hashable: equal braids give equal (``==``) forms.

    Attributes
    ----------
    n : int
        Number of strands.
    inf : int
        The power ``k`` of the half twist Δ (Garside's infimum).
    factors : tuple of tuple of int
        The simple factors ``A_1..A_r`` as permutations (convention of the module docstring).

    Examples
    --------
    >>> x = left_normal_form([1, -2], 3)
    >>> x.inf, x.sup, x.canonical_length
    (-1, 1, 2)
    >>> (x * x.inverse()).is_identity()
    True
    >>> left_normal_form(x.to_braid(), 3) == x
    True
    """

    n: int
    inf: int
    factors: tuple[Perm, ...]

    def __post_init__(self) -> None:
        n = self.n
        if not _is_int(n) or n < 1:
            raise InvalidArgumentError(f"the number of strands must be an integer >= 1, got {n!r}")
        if not _is_int(self.inf) or (n <= 1 and self.inf != 0):
            raise InvalidArgumentError(f"inf must be an integer (0 for n = 1), got {self.inf!r}")
        identity, delta = _identity(n), _delta(n)
        previous: Perm | None = None
        for index, factor in enumerate(self.factors):
            if not isinstance(factor, tuple) or sorted(factor) != list(identity):
                raise InvalidArgumentError(
                    f"factor {index} ({factor!r}) is not a permutation of range({n}) as a tuple")
            if factor == identity or factor == delta:
                raise InvalidArgumentError(f"factor {index} is the identity or Δ: {factor!r}")
            if previous is not None and _left_weight(previous, factor)[0] != previous:
                raise InvalidArgumentError(
                    f"factors {index - 1} and {index} are not left-weighted")
            previous = factor

    @property
    def sup(self) -> int:
        """Garside's supremum ``inf + r``."""
        return self.inf + len(self.factors)

    @property
    def canonical_length(self) -> int:
        """The number ``r`` of simple factors other than Δ."""
        return len(self.factors)

    def is_identity(self) -> bool:
        """Return True iff the braid is trivial (``Δ^0`` and no factor)."""
        return self.inf == 0 and not self.factors

    def to_braid(self) -> list[int]:
        """Return a braid word of the form: Δ^inf, then each factor's canonical positive word.

        The word is a function of the normal form alone, hence canonical: equal braids give
        identical words. Each simple factor is written by repeatedly taking its smallest
        starting crossing; ``Δ^-1`` is the inverse of Δ's word.

        Examples
        --------
        >>> left_normal_form([2, 1, 2, 1], 3).to_braid()
        [1, 2, 1, 1]
        >>> left_normal_form([-1], 3).to_braid()
        [-1, -2, -1, 1, 2]
        """
        out: list[int] = []
        if self.inf:
            d = list(_simple_word(_delta(self.n)))
            if self.inf < 0:
                d = [-x for x in reversed(d)]
            out.extend(d * abs(self.inf))
        for factor in self.factors:
            out.extend(_simple_word(factor))
        return out

    def permutation(self) -> Perm:
        """Return the strand permutation (as :func:`~fpgroups.braids.action.braid_permutation`)."""
        perm = _delta(self.n) if self.inf % 2 else _identity(self.n)
        for factor in self.factors:
            perm = _compose(perm, factor)
        return perm

    def __mul__(self, other: LeftNormalForm) -> LeftNormalForm:
        """Return the normal form of the product, left-weighting ``other``'s factors in."""
        if not isinstance(other, LeftNormalForm):
            return NotImplemented
        if other.n != self.n:
            raise InvalidArgumentError(f"cannot multiply braids on {self.n} and {other.n} strands")
        # Δ^a A Δ^b B = Δ^(a+b) τ^b(A) B, and τ keeps a sequence left-weighted
        factors = list(self.factors)
        if other.inf % 2:
            factors = [_tau(f) for f in factors]
        builder = _Builder(self.n, factors)
        for factor in other.factors:
            builder.push(factor)
        return builder.result(self.inf + other.inf)

    def inverse(self) -> LeftNormalForm:
        """Return the normal form of the inverse braid."""
        word = [-x for x in reversed(self.to_braid())]
        return left_normal_form(word, self.n)

    def __str__(self) -> str:
        parts = [f"Δ^{self.inf}"] + [str(list(f)) for f in self.factors]
        return " · ".join(parts) + f" (B_{self.n})"


def left_normal_form(braid: Sequence[int], n: int) -> LeftNormalForm:
    """Return the Garside left normal form of a braid word on ``n`` strands.

    Parameters
    ----------
    braid : sequence of int
        The braid word (``+k`` for ``s_k``, ``-k`` for its inverse, 1 <= k < n).
    n : int
        Number of strands (n >= 1).

    Returns
    -------
    LeftNormalForm
        ``Δ^inf A_1 ⋯ A_r``; equal braids give equal forms (the word problem of B_n).

    Raises
    ------
    InvalidWordError
        If ``n`` is not an integer >= 1 or a letter is not ``±k`` with 1 <= k < n (names the
        letter and its index).

    Examples
    --------
    >>> left_normal_form([1, 3, -1], 4) == left_normal_form([3], 4)
    True
    >>> left_normal_form([1, 1], 2)
    LeftNormalForm(n=2, inf=2, factors=())
    """
    letters = _braid_letters(braid, n)
    if n == 1:
        return LeftNormalForm(1, 0, ())
    positive, negative = _generators(n)
    remaining = sum(1 for x in letters if x < 0)
    builder = _Builder(n, [])
    negatives = remaining
    for x in letters:
        if x > 0:
            k = x - 1
        else:
            remaining -= 1
            k = -x - 1
        if remaining % 2:      # an odd number of Δ^-1 to its right pass over it: τ
            k = n - 2 - k
        builder.push(positive[k] if x > 0 else negative[k])
    return builder.result(-negatives)


class _Builder:
    """A left-weighted sequence of simple factors, with the Δs that left through the front."""

    __slots__ = ("identity", "delta", "factors", "deltas")

    def __init__(self, n: int, factors: list[Perm]):
        self.identity = _identity(n)
        self.delta = _delta(n)
        self.factors = factors
        self.deltas = 0

    def push(self, b: Perm) -> None:
        """Multiply on the right by the simple factor ``b``."""
        if b == self.identity:
            return
        factors = self.factors
        factors.append(b)
        j = len(factors) - 1
        while j > 0:
            a = factors[j - 1]
            a2, b2 = _left_weight(a, factors[j])
            if a2 == a:
                break
            factors[j - 1] = a2
            if b2 == self.identity:    # only the new, rightmost factor can be absorbed
                del factors[j]
            else:
                factors[j] = b2
            j -= 1
        if factors[0] == self.delta:   # Δs stand first in a left-weighted sequence
            k = 0
            while k < len(factors) and factors[k] == self.delta:
                k += 1
            del factors[:k]
            self.deltas += k

    def result(self, inf: int) -> LeftNormalForm:
        return LeftNormalForm(len(self.identity), inf + self.deltas, tuple(self.factors))


@lru_cache(maxsize=1 << 15)
def _left_weight(a: Perm, b: Perm) -> tuple[Perm, Perm]:
    """Left-weight the pair of simple factors ``(a, b)``: return ``(a c, c^-1 b)``.

    ``c = ∂a ∧ b`` is grown one crossing ``s_k`` at a time: ``k`` in the starting set of
    what is left of ``b`` (``b^-1[k] > b^-1[k+1]``) and ``a c s_k`` still simple
    (``(a c)[k] < (a c)[k+1]``). The greedy result is the greatest such divisor: a larger
    common divisor would offer one more such crossing.
    """
    n = len(a)
    x = list(a)
    binv = [0] * n
    for i, v in enumerate(b):
        binv[v] = i
    changed = False
    k = 0
    while k < n - 1:
        if binv[k] > binv[k + 1] and x[k] < x[k + 1]:
            x[k], x[k + 1] = x[k + 1], x[k]            # a c <- a c s_k
            binv[k], binv[k + 1] = binv[k + 1], binv[k]  # b <- s_k b
            changed = True
            k = 0 if k == 0 else k - 1                 # a new crossing may open at k-1
        else:
            k += 1
    if not changed:
        return a, b
    rest = [0] * n
    for i, v in enumerate(binv):
        rest[v] = i
    return tuple(x), tuple(rest)


@cache
def _identity(n: int) -> Perm:
    return tuple(range(n))


@cache
def _delta(n: int) -> Perm:
    return tuple(range(n - 1, -1, -1))


@cache
def _generators(n: int) -> tuple[tuple[Perm, ...], tuple[Perm, ...]]:
    """Return the simple factors ``s_k`` and ``Δ s_k^-1`` (0-based k), as permutations."""
    positive, negative = [], []
    for k in range(n - 1):
        s = list(range(n))
        s[k], s[k + 1] = k + 1, k
        positive.append(tuple(s))
        negative.append(tuple(n - 1 - v for v in s))     # w0 ∘ s_k
    return tuple(positive), tuple(negative)


def _compose(u: Perm, v: Perm) -> Perm:
    return tuple(u[i] for i in v)


def _tau(p: Perm) -> Perm:
    """Garside's automorphism ``Δ p Δ^-1`` (``s_k -> s_{n-k}``): ``w0 p w0``."""
    n = len(p)
    return tuple(n - 1 - p[n - 1 - i] for i in range(n))


@lru_cache(maxsize=1 << 14)
def _simple_word(p: Perm) -> tuple[int, ...]:
    """Return the positive word of a simple braid, smallest starting crossing first."""
    n = len(p)
    inv = [0] * n
    for i, v in enumerate(p):
        inv[v] = i
    out = []
    k = 0
    while k < n - 1:
        if inv[k] > inv[k + 1]:
            out.append(k + 1)
            inv[k], inv[k + 1] = inv[k + 1], inv[k]
            k = 0 if k == 0 else k - 1
        else:
            k += 1
    return tuple(out)
