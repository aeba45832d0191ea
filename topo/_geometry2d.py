"""Vectorized planar predicates: points in polygons, segments meeting polygons and disks.

Obstacles are *closed* sets: a point on the boundary is not free, and a segment that
touches the boundary is not free. All functions work on numpy arrays of many points or
segments at once, in chunks so that memory stays bounded.
"""

from __future__ import annotations

import numpy as np

__all__ = ["points_in_polygon", "points_strictly_in_polygon", "segments_hit_polygon", "box_pairs",
           "closed_segments_meet",
           "segments_cross_boundary", "points_in_disk", "segments_hit_disk", "CHUNK"]

CHUNK = 1 << 16  # segments per block in the (segments x edges) predicates


def _orient(ax, ay, bx, by, cx, cy):
    """Twice the signed area of triangle abc (> 0 counterclockwise)."""
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def points_in_polygon(points: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Return True where a point lies in the closed polygon (interior or boundary).

    Even-odd rule with a horizontal ray; boundary points are detected exactly first.

    Examples
    --------
    >>> sq = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    >>> points_in_polygon(np.array([[0.5, 0.5], [1.0, 0.5], [2.0, 0.5]]), sq).tolist()
    [True, True, False]
    """
    pts = np.asarray(points, float).reshape(-1, 2)
    out = np.empty(len(pts), bool)
    p = np.asarray(vertices, float)
    q = np.roll(p, -1, axis=0)
    for lo in range(0, len(pts), CHUNK):
        x = pts[lo:lo + CHUNK, 0:1]
        y = pts[lo:lo + CHUNK, 1:2]
        px, py, qx, qy = p[:, 0], p[:, 1], q[:, 0], q[:, 1]
        o = _orient(px, py, qx, qy, x, y)
        on_edge = (o == 0) & (np.minimum(px, qx) <= x) & (x <= np.maximum(px, qx)) \
            & (np.minimum(py, qy) <= y) & (y <= np.maximum(py, qy))
        straddle = (py > y) != (qy > y)
        # x-coordinate of the edge at height y, compared without division
        with np.errstate(invalid="ignore", divide="ignore"):
            xint = px + (y - py) * (qx - px) / (qy - py)
        crossings = np.count_nonzero(straddle & (x < xint), axis=1)
        out[lo:lo + CHUNK] = on_edge.any(axis=1) | (crossings % 2 == 1)
    return out


def points_strictly_in_polygon(points: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Return True where a point lies in the open polygon (interior, not on the boundary).

    Examples
    --------
    >>> sq = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    >>> points_strictly_in_polygon(np.array([[0.5, 0.5], [1.0, 0.5]]), sq).tolist()
    [True, False]
    """
    pts = np.asarray(points, float).reshape(-1, 2)
    return points_in_polygon(pts, vertices) & ~segments_cross_boundary(pts, pts, vertices)


def segments_hit_polygon(starts: np.ndarray, ends: np.ndarray,
                         vertices: np.ndarray) -> np.ndarray:
    """Return True where the closed segment meets the closed polygon.

    Examples
    --------
    >>> sq = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    >>> a = np.array([[-1, 0.5], [-1, 2.0], [-1, 1.0]])
    >>> b = np.array([[2, 0.5], [2, 2.0], [2, 1.0]])
    >>> segments_hit_polygon(a, b, sq).tolist()
    [True, False, True]
    """
    a = np.asarray(starts, float).reshape(-1, 2)
    return points_in_polygon(a, vertices) | segments_cross_boundary(a, ends, vertices)


def segments_cross_boundary(starts: np.ndarray, ends: np.ndarray,
                            vertices: np.ndarray) -> np.ndarray:
    """Return True where the closed segment meets the polygon's boundary (some closed edge).

    Examples
    --------
    >>> sq = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    >>> segments_cross_boundary(np.array([[0.2, 0.2]]), np.array([[0.8, 0.8]]), sq).tolist()
    [False]
    """
    a = np.asarray(starts, float).reshape(-1, 2)
    b = np.asarray(ends, float).reshape(-1, 2)
    p = np.asarray(vertices, float)
    q = np.roll(p, -1, axis=0)
    out = np.zeros(len(a), bool)
    px, py, qx, qy = p[:, 0], p[:, 1], q[:, 0], q[:, 1]
    for lo in range(0, len(a), CHUNK):
        ax, ay = a[lo:lo + CHUNK, 0:1], a[lo:lo + CHUNK, 1:2]
        bx, by = b[lo:lo + CHUNK, 0:1], b[lo:lo + CHUNK, 1:2]
        out[lo:lo + CHUNK] = _meet(ax, ay, bx, by, px, py, qx, qy).any(axis=1)
    return out


def points_in_disk(points: np.ndarray, center, radius: float) -> np.ndarray:
    """Return True where a point lies in the closed disk.

    Examples
    --------
    >>> points_in_disk(np.array([[0.0, 1.0], [0.0, 1.5]]), (0.0, 0.0), 1.0).tolist()
    [True, False]
    """
    d = np.asarray(points, float).reshape(-1, 2) - np.asarray(center, float)
    return np.einsum("ij,ij->i", d, d) <= radius * radius


def segments_hit_disk(starts: np.ndarray, ends: np.ndarray, center, radius: float
                      ) -> np.ndarray:
    """Return True where the closed segment meets the closed disk.

    Examples
    --------
    >>> segments_hit_disk(np.array([[-2.0, 0.5], [-2.0, 2.0]]),
    ...                   np.array([[2.0, 0.5], [2.0, 2.0]]), (0, 0), 1.0).tolist()
    [True, False]
    """
    a = np.asarray(starts, float).reshape(-1, 2)
    b = np.asarray(ends, float).reshape(-1, 2)
    c = np.asarray(center, float)
    ab = b - a
    ac = c - a
    den = np.einsum("ij,ij->i", ab, ab)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(den > 0, np.einsum("ij,ij->i", ac, ab) / den, 0.0)
    t = np.clip(t, 0.0, 1.0)
    closest = a + t[:, None] * ab - c
    return np.einsum("ij,ij->i", closest, closest) <= radius * radius


def box_pairs(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the pairs ``i < j`` of closed boxes ``[lo, hi]`` (rows, 2-D) that overlap.

    A sweep over x: the work is proportional to the pairs whose x-intervals overlap.

    Examples
    --------
    >>> lo = np.array([[0, 0], [1, 0], [5, 5.]])
    >>> hi = np.array([[1, 1], [2, 1], [6, 6.]])
    >>> [p.tolist() for p in box_pairs(lo, hi)]
    [[0], [1]]
    """
    order = np.argsort(lo[:, 0], kind="stable")
    xs = lo[order, 0]
    first = np.arange(len(lo)) + 1          # in sorted order: later boxes only
    last = np.searchsorted(xs, hi[order, 0], "right")
    counts = np.maximum(last - first, 0)
    i = np.repeat(np.arange(len(lo)), counts)
    j = np.repeat(first - np.cumsum(counts) + counts, counts) + np.arange(int(counts.sum()))
    i, j = order[i], order[j]
    keep = (lo[i, 1] <= hi[j, 1]) & (lo[j, 1] <= hi[i, 1])
    i, j = i[keep], j[keep]
    return np.minimum(i, j), np.maximum(i, j)


def closed_segments_meet(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray
                         ) -> np.ndarray:
    """Return True where closed segment ``a0[k] a1[k]`` meets closed segment ``b0[k] b1[k]``.

    Examples
    --------
    >>> a0, a1 = np.array([[0, 0.], [0, 0]]), np.array([[2, 2.], [1, 0]])
    >>> b0, b1 = np.array([[0, 2.], [2, 0]]), np.array([[2, 0.], [3, 0]])
    >>> closed_segments_meet(a0, a1, b0, b1).tolist()
    [True, False]
    """
    ax, ay, bx, by = a0[:, 0], a0[:, 1], a1[:, 0], a1[:, 1]
    px, py, qx, qy = b0[:, 0], b0[:, 1], b1[:, 0], b1[:, 1]
    return _meet(ax, ay, bx, by, px, py, qx, qy)


def _meet(ax, ay, bx, by, px, py, qx, qy) -> np.ndarray:
    """Return where closed segments ``ab`` and ``pq`` meet (coordinates broadcast).

    Each endpoint on the other segment's line or across it, both ways; collinear segments
    meet only where their bounding boxes overlap.
    """
    o1 = np.sign(_orient(ax, ay, bx, by, px, py))
    o2 = np.sign(_orient(ax, ay, bx, by, qx, qy))
    o3 = np.sign(_orient(px, py, qx, qy, ax, ay))
    o4 = np.sign(_orient(px, py, qx, qy, bx, by))
    hit = (o1 * o2 <= 0) & (o3 * o4 <= 0)
    collinear = (o1 == 0) & (o2 == 0) & (o3 == 0) & (o4 == 0)
    overlap = (np.maximum(np.minimum(ax, bx), np.minimum(px, qx))
               <= np.minimum(np.maximum(ax, bx), np.maximum(px, qx))) \
        & (np.maximum(np.minimum(ay, by), np.minimum(py, qy))
           <= np.minimum(np.maximum(ay, by), np.maximum(py, qy)))
    return hit & (~collinear | overlap)
