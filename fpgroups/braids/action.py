"""Braid words: Artin's faithful action on the free group, triviality and permutations.

A braid word on ``n`` strands is a sequence of nonzero integers: ``+k`` is Artin's
generator ``s_k`` (strands k and k+1 cross, 1 <= k < n), ``-k`` its inverse, as in
:func:`fpgroups.examples.braid_group`. :func:`braid_is_trivial` decides the word
problem of B_n exactly through Artin's action on the free group F_n (Artin 1925),

    ``s_k: x_k -> x_k x_{k+1} x_k^-1, x_{k+1} -> x_k``,

which is faithful: a braid is trivial iff it fixes every ``x_i``.

Examples
--------
>>> from fpgroups.braids import braid_is_trivial
>>> braid_is_trivial([1, 2, 1, -2, -1, -2], 3)     # s1 s2 s1 = s2 s1 s2
True
>>> braid_is_trivial([1, 1], 2)
False

References
----------
E. Artin, *Theorie der Zöpfe*, Abh. Math. Sem. Hamburg 4 (1925);
J. Birman, *Braids, Links and Mapping Class Groups* (1974), Corollary 1.8.3.
"""

from __future__ import annotations

from collections.abc import Sequence
from numbers import Integral

from ..errors import InvalidWordError
from ..words import Word

__all__ = ["artin_action", "braid_is_trivial", "braid_permutation", "artin_generator_braid"]


def artin_action(braid: Sequence[int], n: int) -> tuple[Word, ...]:
    """Images of ``x_1..x_n`` under the automorphism of F_n of a braid word.

    Parameters
    ----------
    braid : sequence of int
        The braid word (``+k`` for ``s_k``, ``-k`` for its inverse, 1 <= k < n).
    n : int
        Number of strands (n >= 1).

    Returns
    -------
    tuple of Word
        The image of ``x_i`` at index ``i - 1`` (letters ``1..n`` of F_n).

    Raises
    ------
    InvalidWordError
        If ``n`` is not a positive integer or a letter is not ``±k`` with 1 <= k < n
        (names the letter and its index).

    Examples
    --------
    >>> artin_action([1], 2)
    (Word([1, 2, -1]), Word([1]))
    """
    letters = _braid_letters(braid, n)
    images = [Word([k]) for k in range(1, n + 1)]
    for letter in letters:
        k = abs(letter) - 1
        a, b = images[k], images[k + 1]
        if letter > 0:
            images[k], images[k + 1] = a * b * a.inverse(), a
        else:
            images[k], images[k + 1] = b, b.inverse() * a * b
    return tuple(images)


def braid_is_trivial(braid: Sequence[int], n: int) -> bool:
    """Decide exactly whether the braid word is the identity of B_n.

    Exact because Artin's representation is faithful.

    Raises
    ------
    InvalidWordError
        As :func:`artin_action`.

    Examples
    --------
    >>> braid_is_trivial([1, -1, 2, 3, -3, -2], 4)
    True
    """
    return all(w == Word([k + 1]) for k, w in enumerate(artin_action(braid, n)))


def braid_permutation(braid: Sequence[int], n: int) -> tuple[int, ...]:
    """Return the permutation of strand positions (0-based; the identity for pure braids).

    Entry ``i`` is the strand (by its starting position) that ends at position ``i``.

    Raises
    ------
    InvalidWordError
        As :func:`artin_action`.

    Examples
    --------
    >>> braid_permutation([1, 2], 3), braid_permutation([1, 1], 2)
    ((1, 2, 0), (0, 1))
    """
    letters = _braid_letters(braid, n)
    perm = list(range(n))
    for letter in letters:
        k = abs(letter) - 1
        perm[k], perm[k + 1] = perm[k + 1], perm[k]
    return tuple(perm)


def artin_generator_braid(i: int, j: int) -> list[int]:
    """``A_ij = s_{j-1} ... s_{i+1} s_i^2 s_{i+1}^-1 ... s_{j-1}^-1`` (1-based, i < j).

    The braid word of the generator ``A_ij`` of :func:`fpgroups.examples.pure_braid_group`.

    Raises
    ------
    InvalidWordError
        Unless ``1 <= i < j`` are integers.

    Examples
    --------
    >>> artin_generator_braid(1, 3)
    [2, 1, 1, -2]
    """
    if not (_is_int(i) and _is_int(j) and 1 <= i < j):
        raise InvalidWordError(f"A_ij needs integers 1 <= i < j, got i={i!r}, j={j!r}")
    up = list(range(j - 1, i, -1))
    return up + [i, i] + [-k for k in reversed(up)]


def _is_int(x) -> bool:
    return isinstance(x, Integral) and not isinstance(x, bool)   # numpy integers count


def _braid_letters(braid: Sequence[int], n: int) -> list[int]:
    """Return the letters as ints, checked against ``n`` strands (raises InvalidWordError)."""
    if not _is_int(n) or n < 1:
        raise InvalidWordError(f"the number of strands must be an integer >= 1, got {n!r}")
    out = []
    for index, letter in enumerate(braid):
        if not _is_int(letter) or not 1 <= abs(int(letter)) < n:
            raise InvalidWordError(
                f"braid letter {letter!r} at index {index} is not ±k with 1 <= k < {n} "
                f"(for {n} strands)", letter=letter, index=index)
        out.append(int(letter))
    return out
