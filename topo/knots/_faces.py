"""Face tracing of a planar map in half-edge form: the one routine behind both diagrams.

Half-edge ``2p`` runs along piece ``p`` in the curve's direction, ``2p + 1`` against it.
Given where each half-edge goes next round the face on its left, :func:`trace_faces`
labels the cycles (the faces), finds the unbounded face by its negative (clockwise)
area, never by a guess, checks the count against Euler's formula, and numbers the faces
deterministically (:func:`renumber_faces`). :func:`crossing_rays` gives the rotation at
the crossings, shared by link and graph diagrams.
"""

from __future__ import annotations

import numpy as np

from ..errors import IrregularProjectionError
from .crossings import _cross

__all__ = ["crossing_rays", "trace_faces", "renumber_faces"]


def crossing_rays(D) -> np.ndarray:
    """Return the four outgoing half-edges at each crossing, as a ``(C, 4)`` array.

    Counterclockwise from the outgoing over-strand; ``D`` needs ``crossings``, ``segs``,
    ``event_of_over``, ``event_of_under`` and ``ev_prev``.
    """
    c, segs = D.crossings, D.segs
    d = segs.end[:, :2] - segs.start[:, :2]
    eo, eu = D.event_of_over, D.event_of_under
    of, ob = 2 * eo, 2 * D.ev_prev[eo] + 1
    uf, ub = 2 * eu, 2 * D.ev_prev[eu] + 1
    left_turn = _cross(d[c.over], d[c.under]) > 0
    return np.where(left_turn[:, None], np.c_[of, uf, ob, ub],
                    np.c_[of, ub, ob, uf]).reshape(len(c), 4)


def trace_faces(next_half: np.ndarray, piece_area: np.ndarray, expected: int, what: str,
                direction=None, n_parts: int = 1) -> tuple[np.ndarray, int]:
    """Face labels of the half-edges (0 = unbounded, 1..q bounded) and the face count.

    Parameters
    ----------
    next_half : ndarray (H,) of int
        The half-edge that follows each one round the face on its left.
    piece_area : ndarray (H // 2,)
        Signed shoelace area of each piece's projection (in the curve's direction).
    expected : int
        The number of faces of a connected plane map (Euler's formula).
    what : str
        What is traced, for the error message ("the diagram", "the projected graph").
    n_parts : int
        Number of connected parts of the map (a split link diagram): the unbounded face is
        traced once round each part, so ``n_parts`` cycles of negative area are expected;
        they become the one face 0.

    Raises
    ------
    IrregularProjectionError
        If the count differs from ``expected`` or not exactly one face has negative area
        (the map is not connected: a split link or graph in this projection).
    """
    H = len(next_half)
    face = np.full(H, -1, dtype=np.int64)
    n_found = 0
    for h0 in range(H):   # label the cycles of next_half
        if face[h0] >= 0:
            continue
        h = h0
        while face[h] < 0:
            face[h] = n_found
            h = next_half[h]
        n_found += 1
    half_area = np.empty(H)
    half_area[0::2], half_area[1::2] = piece_area, -piece_area
    area = np.bincount(face, weights=half_area, minlength=n_found)
    negative = np.flatnonzero(area < 0)
    if n_found != expected or len(negative) != n_parts:
        raise IrregularProjectionError(
            f"{what} is not connected ({n_found} faces, {expected} expected for a connected "
            "plane map; a split link or graph in this projection)", direction)
    if n_parts > 1:   # one unbounded face, traced round each part: merge the cycles
        merged = np.arange(n_found)
        merged[negative] = negative[0]
        _, compact = np.unique(merged, return_inverse=True)
        face, n_found = compact[face], n_found - n_parts + 1
        negative = compact[negative[:1]]
    return renumber_faces(face, int(negative[0]), n_found), n_found


def renumber_faces(face: np.ndarray, unbounded: int, n_faces: int) -> np.ndarray:
    """Renumber the face labels of the half-edges, so that region numbers are deterministic.

    The unbounded face becomes 0, the bounded faces 1..q in the order of their first
    half-edge.
    """
    H = len(face)
    first_seen = np.full(n_faces, H)
    np.minimum.at(first_seen, face, np.arange(H))
    order = [f for f in np.argsort(first_seen, kind="stable") if f != unbounded]
    renum = np.empty(n_faces, dtype=np.int64)
    renum[unbounded] = 0
    renum[order] = np.arange(1, n_faces)
    return renum[face]
