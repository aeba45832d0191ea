"""Permutations as tuples of ints: products, inverses, orders, cycles.

A permutation of degree ``n`` is a tuple ``p`` holding each of ``0..n-1`` once; it sends
the point ``i`` to ``p[i]``. Permutations act on the **right**, as coset tables do and as
words are read: ``compose(p, q)`` is "first p, then q", so the permutation of a word
``x1 x2 ... xk`` is ``compose(x1, x2, ..., xk)`` (GAP's convention, ``i^(p*q) = (i^p)^q``).

Examples
--------
>>> p = from_cycles([(0, 1, 2)], 4)
>>> p
(1, 2, 0, 3)
>>> compose(p, p) == invert(p), order(p)
(True, 3)
>>> cycles(compose(p, from_cycles([(2, 3)], 4)))
[(0, 1, 3, 2)]
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from math import lcm

from ..errors import InvalidPermutationError, InvalidWordError
from ..words import Word

__all__ = ["Permutation", "check_permutation", "identity", "compose", "invert", "power",
           "order", "cycles", "from_cycles", "is_identity", "apply_word", "support"]

#: A permutation of ``0..n-1``: ``p[i]`` is the image of ``i``.
Permutation = tuple[int, ...]


def check_permutation(p: object, degree: int | None = None, what: str = "permutation"
                      ) -> Permutation:
    """Return ``p`` as a tuple after checking it permutes ``0..n-1`` (``n = degree`` if given).

    Raises
    ------
    InvalidPermutationError
        Naming the bad entry: not an int, out of range, repeated, or the wrong degree.

    Examples
    --------
    >>> check_permutation([1, 0, 2])
    (1, 0, 2)
    >>> check_permutation((0, 0))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    fpgroups.errors.InvalidPermutationError: permutation (0, 0): point 0 is the image of ...
    """
    if isinstance(p, (str, bytes, dict, set, frozenset)) or not isinstance(p, Iterable):
        raise InvalidPermutationError(f"{what} must be a sequence of ints (the images of "
                                      f"0..n-1), got {type(p).__name__} {p!r}")
    t = tuple(p)
    n = len(t)
    if degree is not None and n != degree:
        raise InvalidPermutationError(f"{what} {t!r} has degree {n}, expected {degree}")
    seen = [False] * n
    for i, x in enumerate(t):
        if type(x) is not int:
            raise InvalidPermutationError(f"{what} {t!r}: entry {i} is {x!r}, not an int")
        if not 0 <= x < n:
            raise InvalidPermutationError(f"{what} {t!r}: entry {i} is {x}, outside 0..{n - 1}")
        if seen[x]:
            raise InvalidPermutationError(f"{what} {t!r}: point {x} is the image of two points "
                                          f"(a permutation holds each of 0..{n - 1} once)")
        seen[x] = True
    return t


def identity(n: int) -> Permutation:
    """Return the identity permutation of degree ``n``.

    Examples
    --------
    >>> identity(3)
    (0, 1, 2)
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise InvalidPermutationError(f"a degree is an int >= 0, got {n!r}")
    return tuple(range(n))


def compose(*perms: Permutation) -> Permutation:
    """Return the product "first ``perms[0]``, then ``perms[1]``, ...".

    Examples
    --------
    >>> compose((1, 0, 2), (0, 2, 1))
    (2, 0, 1)
    """
    if not perms:
        raise InvalidPermutationError("compose needs at least one permutation")
    out = perms[0]
    for q in perms[1:]:
        out = tuple([q[i] for i in out])
    return out


def invert(p: Permutation) -> Permutation:
    """Return the inverse permutation.

    Examples
    --------
    >>> invert((1, 2, 0))
    (2, 0, 1)
    """
    out = [0] * len(p)
    for i, x in enumerate(p):
        out[x] = i
    return tuple(out)


def power(p: Permutation, k: int) -> Permutation:
    """Return ``p^k`` (``k`` may be negative), by squaring.

    Examples
    --------
    >>> power((1, 2, 0), -1)
    (2, 0, 1)
    """
    if k < 0:
        p, k = invert(p), -k
    result = tuple(range(len(p)))
    base = p
    while k:
        if k & 1:
            result = compose(result, base)
        base = compose(base, base)
        k >>= 1
    return result


def is_identity(p: Permutation) -> bool:
    """Return True when ``p`` fixes every point."""
    return all(i == x for i, x in enumerate(p))


def cycles(p: Permutation) -> list[tuple[int, ...]]:
    """Return the cycles of length > 1, each starting at its least point, in order.

    Examples
    --------
    >>> cycles((1, 0, 3, 4, 2))
    [(0, 1), (2, 3, 4)]
    """
    seen = [False] * len(p)
    out = []
    for i in range(len(p)):
        if seen[i] or p[i] == i:
            continue
        cyc = [i]
        seen[i] = True
        j = p[i]
        while j != i:
            cyc.append(j)
            seen[j] = True
            j = p[j]
        out.append(tuple(cyc))
    return out


def order(p: Permutation) -> int:
    """Return the order of ``p`` (the lcm of its cycle lengths).

    Examples
    --------
    >>> order((1, 0, 3, 4, 2))
    6
    """
    return lcm(*(len(c) for c in cycles(p))) if not is_identity(p) else 1


def support(p: Permutation) -> tuple[int, ...]:
    """Return the points ``p`` moves, in increasing order."""
    return tuple(i for i, x in enumerate(p) if i != x)


def from_cycles(cycle_list: Iterable[Sequence[int]], degree: int) -> Permutation:
    """Return the permutation of degree ``degree`` with the given (disjoint) cycles.

    Raises
    ------
    InvalidPermutationError
        A point outside ``0..degree-1`` or in two cycles.

    Examples
    --------
    >>> from_cycles([(0, 2), (1, 3)], 4)
    (2, 3, 0, 1)
    """
    p = list(range(degree))
    used: set[int] = set()
    for cyc in cycle_list:
        cyc = tuple(cyc)
        for x in cyc:
            if type(x) is not int or not 0 <= x < degree:
                raise InvalidPermutationError(f"cycle {cyc!r}: point {x!r} is not in "
                                              f"0..{degree - 1}")
            if x in used:
                raise InvalidPermutationError(f"cycle {cyc!r}: point {x} is in two cycles")
            used.add(x)
        for k, x in enumerate(cyc):
            p[x] = cyc[(k + 1) % len(cyc)]
    return tuple(p)


def apply_word(generators: Sequence[Permutation], word: Word | Iterable[int],
               degree: int | None = None) -> Permutation:
    """Return the permutation of a word in ``generators`` (letter ``+i`` is generator i, 1-based).

    Raises
    ------
    InvalidWordError
        A letter names no generator.

    Examples
    --------
    >>> apply_word([(1, 2, 0)], [1, 1, -1])
    (1, 2, 0)
    """
    if degree is None:
        if not generators:
            raise InvalidPermutationError("apply_word needs the degree when there are no "
                                          "generators")
        degree = len(generators[0])
    inverses: dict[int, Permutation] = {}
    img = list(range(degree))
    for x in word:
        k = abs(x)
        if not 1 <= k <= len(generators):
            raise InvalidWordError(f"letter {x} names no generator (there are "
                                   f"{len(generators)})", x)
        if x > 0:
            g = generators[k - 1]
        else:
            g = inverses.get(k)
            if g is None:
                g = inverses[k] = invert(generators[k - 1])
        img = [g[i] for i in img]
    return tuple(img)
