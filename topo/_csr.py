"""Compressed-sparse-row letter lists.

Segment k's letters are ``letters[offsets[k]:offsets[k+1]]``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fpgroups import Word

from .errors import InvalidPathError

__all__ = ["build_csr", "csr_word", "as_segments"]


def build_csr(n_segments: int, segment: np.ndarray, letters: np.ndarray,
              keys: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Sort crossings by segment, then by ``keys`` (most significant first); CSR arrays.

    Examples
    --------
    >>> off, let = build_csr(3, np.array([2, 0, 2]), np.array([5, 6, -7]),
    ...                      [np.array([0.9, 0.1, 0.2])])
    >>> off.tolist(), let.tolist()
    ([0, 1, 1, 3], [6, -7, 5])
    """
    segment = np.asarray(segment, np.int64)
    order = np.lexsort(tuple(reversed([segment, *keys])))
    counts = np.bincount(segment, minlength=n_segments)
    offsets = np.zeros(n_segments + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    return offsets, np.asarray(letters, np.int64)[order]


def csr_word(offsets: np.ndarray, letters: np.ndarray) -> Word:
    """Return the free reduction of all letters in order (the word of the whole polyline)."""
    return Word(letters[offsets[0]:offsets[-1]].tolist())


def as_segments(starts, ends, tail: tuple[int, ...], what: str
                ) -> tuple[np.ndarray, np.ndarray]:
    """Validate two arrays of shape ``(m, *tail)`` as float64 (raises InvalidPathError)."""
    a = np.asarray(starts, dtype=float)
    b = np.asarray(ends, dtype=float)
    if a.shape != b.shape or a.ndim != 1 + len(tail) or a.shape[1:] != tail:
        raise InvalidPathError(
            f"{what}: starts and ends must both have shape (m, {', '.join(map(str, tail))}); "
            f"got {a.shape} and {b.shape}")
    if not (np.isfinite(a).all() and np.isfinite(b).all()):
        raise InvalidPathError(f"{what}: coordinates must be finite")
    return a, b
