"""Projected crossings of closed 3-D polygons, found and checked with numpy.

A projection is a rotation of space whose third axis is the viewing direction: points are
rotated into the frame ``(e1, e2, d)``, the diagram lives in the first two coordinates and
the third is the height. :func:`find_crossings` finds every transverse double point of the
projected polygons with a sweep-and-prune over x-intervals (no Python loop over segment
pairs) and :func:`check_regular` rejects a projection, with a reason, when the diagram is
not regular. All tolerances are relative to the size of the projection, so a curve scaled
by 0.01 or resampled to 10^4 vertices is treated exactly like the original.

Examples
--------
>>> import numpy as np
>>> sq = np.array([[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0.]])
>>> other = np.array([[1, -1, 1], [1, 3, 1], [3, 3, 1], [3, -1, 1.]])
>>> segs = segment_table([sq, other])
>>> c = find_crossings(segs)
>>> len(c.over), bool(np.all(c.height_over > c.height_under))
(2, True)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InvalidObstacleError, IrregularProjectionError

__all__ = ["SegmentTable", "Crossings", "segment_table",
           "projection_frame", "candidate_pairs", "find_crossings", "check_regular",
           "RELATIVE_TOLERANCE"]

RELATIVE_TOLERANCE = 1e-9
"""Degeneracy tolerance, as a fraction of the projection's diameter."""

_MIN_SINE = 1e-7  # crossings flatter than this are not transverse


@dataclass(frozen=True, eq=False)
class SegmentTable:
    """The segments of closed polygons, in curve order, in the projection frame.

    Attributes
    ----------
    start, end : ndarray (S, 3)
        Segment end points (segment k of a component joins its vertices k and k+1).
    component : ndarray (S,) of int
        Component of each segment.
    next, prev : ndarray (S,) of int
        The following and preceding segment along the same component.
    first : ndarray (n_components + 1,) of int
        Segments of component k are ``first[k]:first[k+1]``.
    node_start, node_end : ndarray (S,) of int, optional
        For spatial graphs (:mod:`topo.knots.spatial_graphs`): the graph vertex a segment
        starts or ends at, ``-1`` inside an edge; ``next``/``prev`` are ``-1`` at a vertex.
        None for closed polygons.
    """

    start: np.ndarray
    end: np.ndarray
    component: np.ndarray
    next: np.ndarray
    prev: np.ndarray
    first: np.ndarray
    node_start: np.ndarray | None = None
    node_end: np.ndarray | None = None

    def adjacent(self, i: np.ndarray, j: np.ndarray) -> np.ndarray:
        """Return True where segments ``i[k]`` and ``j[k]`` share an end point by construction.

        That is, they are consecutive along a curve, or meet at a graph vertex.
        """
        adj = (self.next[i] == j) | (self.next[j] == i)
        if self.node_start is not None:
            ends_i = (self.node_start[i], self.node_end[i])
            ends_j = (self.node_start[j], self.node_end[j])
            for a in ends_i:
                for b in ends_j:
                    adj |= (a >= 0) & (a == b)
        return adj

    @property
    def n(self) -> int:
        """Number of segments."""
        return len(self.start)

    @property
    def scale(self) -> float:
        """Diameter of the projected bounding box (the length the tolerances refer to)."""
        xy = np.concatenate([self.start[:, :2], self.end[:, :2]])
        return float(np.linalg.norm(xy.max(0) - xy.min(0))) or 1.0


@dataclass(frozen=True, eq=False)
class Crossings:
    """Transverse double points of a projected diagram (arrays indexed by crossing).

    Attributes
    ----------
    over, under : ndarray of int
        Global indices of the over and under segments.
    t_over, t_under : ndarray of float
        Parameters in [0, 1) of the crossing point along those segments.
    point : ndarray (C, 2)
        The crossing in the projection plane.
    height_over, height_under : ndarray
        Heights of the two strands there (``height_over > height_under``).
    """

    over: np.ndarray
    under: np.ndarray
    t_over: np.ndarray
    t_under: np.ndarray
    point: np.ndarray
    height_over: np.ndarray
    height_under: np.ndarray

    def __len__(self) -> int:
        return len(self.over)


def projection_frame(direction) -> np.ndarray:
    """Return a rotation matrix whose last row is the unit viewing direction.

    Rows ``(e1, e2, d)`` are right-handed, so projecting along ``d = (0, 0, 1)`` is the
    identity and the diagram is seen from the +d side ('over' means larger ``p @ d``).

    Examples
    --------
    >>> projection_frame([0, 0, 1])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    try:
        d = np.asarray(direction, dtype=float).reshape(3)
    except (TypeError, ValueError):
        raise InvalidObstacleError(f"projection direction {direction!r:.80} is not a 3-vector"
                                   ) from None
    norm = np.linalg.norm(d)
    if not np.isfinite(norm) or norm == 0:
        raise InvalidObstacleError(f"projection direction {direction!r} is not a nonzero vector")
    d = d / norm
    if np.allclose(d, [0, 0, 1]):
        return np.eye(3)
    helper = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    e1 = np.cross(helper, d)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d, e1)
    return np.array([e1, e2, d])


def segment_table(components) -> SegmentTable:
    """Build the segment table of closed polygons (closing edge implied).

    Raises
    ------
    InvalidObstacleError
        If a component has fewer than 3 vertices, a non-finite coordinate, or a repeated
        consecutive vertex (the message names the component and vertex).
    """
    starts, ends, comp, first = [], [], [], [0]
    for k, c in enumerate(components):
        v = np.asarray(c, dtype=float)
        if v.ndim != 2 or v.shape[1] != 3 or len(v) < 3:
            raise InvalidObstacleError(f"component {k} must be an (n, 3) array with n >= 3, "
                                       f"got shape {v.shape}")
        if not np.all(np.isfinite(v)):
            raise InvalidObstacleError(f"component {k} has a non-finite coordinate")
        w = np.roll(v, -1, axis=0)
        lengths = np.linalg.norm(w - v, axis=1)
        if np.any(lengths == 0):
            i = int(np.argmax(lengths == 0))
            raise InvalidObstacleError(f"component {k}: vertex {i} repeats the next vertex "
                                       "(the closing edge is implied; do not repeat the first)")
        starts.append(v)
        ends.append(w)
        comp.append(np.full(len(v), k))
        first.append(first[-1] + len(v))
    if not starts:
        raise InvalidObstacleError("no components given")
    first_a = np.array(first)
    n = first_a[-1]
    idx = np.arange(n)
    component = np.concatenate(comp)
    lo, hi = first_a[component], first_a[component + 1]
    nxt = np.where(idx + 1 < hi, idx + 1, lo)
    prv = np.where(idx - 1 >= lo, idx - 1, hi - 1)
    return SegmentTable(np.concatenate(starts), np.concatenate(ends), component, nxt, prv,
                        first_a)


def candidate_pairs(a0: np.ndarray, a1: np.ndarray, b0=None, b1=None, pad: float = 0.0
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs of 2-D segments whose padded bounding boxes overlap (sweep and prune).

    With only ``a`` given, pairs ``i < j`` within ``a``; with ``b``, pairs ``(i, j)`` of an
    ``a`` segment and a ``b`` segment. The work is proportional to the number of pairs
    whose x-intervals overlap, not to the number of all pairs.
    """
    axmin = np.minimum(a0[:, 0], a1[:, 0]) - pad
    axmax = np.maximum(a0[:, 0], a1[:, 0]) + pad
    self_pairs = b0 is None
    if self_pairs:
        b0, b1, bxmin, bxmax = a0, a1, axmin, axmax
    else:
        bxmin = np.minimum(b0[:, 0], b1[:, 0]) - pad
        bxmax = np.maximum(b0[:, 0], b1[:, 0]) + pad
    order = np.argsort(bxmin, kind="stable")
    sorted_min = bxmin[order]
    # pairs where the b interval starts inside the a interval ...
    lo = np.searchsorted(sorted_min, axmin, "left")
    hi = np.searchsorted(sorted_min, axmax, "right")
    i1, j1 = _expand(lo, hi)
    pi, pj = i1, order[j1]
    if not self_pairs:
        # ... and pairs where the a interval starts strictly inside the b interval
        order_a = np.argsort(axmin, kind="stable")
        amin_sorted = axmin[order_a]
        lo2 = np.searchsorted(amin_sorted, bxmin, "right")
        hi2 = np.searchsorted(amin_sorted, bxmax, "right")
        j2, i2 = _expand(lo2, hi2)
        pi = np.concatenate([pi, order_a[i2]])
        pj = np.concatenate([pj, j2])
    else:
        keep = pi != pj  # a pair may be found from both ends: normalize and deduplicate
        pi, pj = pi[keep], pj[keep]
        pi, pj = np.minimum(pi, pj), np.maximum(pi, pj)
        if len(pi):
            key = np.unique(pi.astype(np.int64) * len(a0) + pj)
            pi, pj = key // len(a0), key % len(a0)
    aymin = np.minimum(a0[pi, 1], a1[pi, 1]) - pad
    aymax = np.maximum(a0[pi, 1], a1[pi, 1]) + pad
    bymin = np.minimum(b0[pj, 1], b1[pj, 1]) - pad
    bymax = np.maximum(b0[pj, 1], b1[pj, 1]) + pad
    keep = (aymin <= bymax) & (bymin <= aymax)
    return pi[keep], pj[keep]


def _expand(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All pairs ``(i, j)`` with ``lo[i] <= j < hi[i]``, vectorized."""
    counts = np.maximum(hi - lo, 0)
    total = int(counts.sum())
    rows = np.repeat(np.arange(len(lo)), counts)
    starts = np.repeat(lo - np.cumsum(counts) + counts, counts)
    return rows, starts + np.arange(total)


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _point_segment_distance(p, a, b) -> np.ndarray:
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    return np.linalg.norm(a + t[:, None] * ab - p, axis=1)


def check_regular(segs: SegmentTable, direction=None) -> None:
    """Raise :class:`IrregularProjectionError` unless the projected diagram is regular.

    Regular means: no segment projects to (almost) a point; consecutive segments do not
    fold back onto each other; no vertex lies (almost) on a non-adjacent segment; all
    double points are transverse; no three strands meet in a point. "Almost" is
    :data:`RELATIVE_TOLERANCE` times the diameter of the projection.
    """
    delta = RELATIVE_TOLERANCE * segs.scale
    p0, p1 = segs.start[:, :2], segs.end[:, :2]
    d = p1 - p0
    length = np.linalg.norm(d, axis=1)
    bad = np.flatnonzero(length <= delta)
    if len(bad):
        raise IrregularProjectionError(
            f"segment {bad[0]} is parallel to the viewing direction (projects to a point)",
            direction)
    has_next = segs.next >= 0
    nd = d[segs.next]
    fold = (np.abs(_cross(d, nd)) <= _MIN_SINE * length * length[segs.next]) & \
        (np.einsum("ij,ij->i", d, nd) < 0) & has_next
    if np.any(fold):
        s = int(np.argmax(fold))
        raise IrregularProjectionError(
            f"segments {s} and {int(segs.next[s])} fold back onto each other in projection",
            direction)
    i, j = candidate_pairs(p0, p1, pad=delta)
    adjacent = segs.adjacent(i, j)
    i, j = i[~adjacent], j[~adjacent]
    for (s, t) in ((i, j), (j, i)):
        for q in (p0, p1):
            dist = _point_segment_distance(q[t], p0[s], p1[s])
            hit = np.flatnonzero(dist <= delta)
            if len(hit):
                k = hit[0]
                which = "start" if q is p0 else "end"
                raise IrregularProjectionError(
                    f"the {which} vertex of segment {t[k]} lies on segment {s[k]} in "
                    "projection", direction)


def find_crossings(segs: SegmentTable, direction=None) -> Crossings:
    """All transverse double points of the projected diagram, with over/under strands.

    Raises
    ------
    IrregularProjectionError
        If a crossing is not transverse, or three strands meet in one point.
    InvalidObstacleError
        If two strands meet in space (the polygons are not disjoint and embedded).
    """
    delta = RELATIVE_TOLERANCE * segs.scale
    p0, p1 = segs.start[:, :2], segs.end[:, :2]
    i, j = candidate_pairs(p0, p1)
    adjacent = segs.adjacent(i, j)
    i, j = i[~adjacent], j[~adjacent]
    r, s = p1[i] - p0[i], p1[j] - p0[j]
    denom = _cross(r, s)
    qp = p0[j] - p0[i]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = _cross(qp, s) / denom
        u = _cross(qp, r) / denom
    hit = (denom != 0) & (t >= 0) & (t < 1) & (u >= 0) & (u < 1)
    i, j, t, u, r, s, denom = i[hit], j[hit], t[hit], u[hit], r[hit], s[hit], denom[hit]
    sine = np.abs(denom) / (np.linalg.norm(r, axis=1) * np.linalg.norm(s, axis=1))
    if np.any(sine < _MIN_SINE):
        k = int(np.argmin(sine))
        raise IrregularProjectionError(
            f"segments {i[k]} and {j[k]} cross almost tangentially (sine {sine[k]:.1e})",
            direction)
    zi = segs.start[i, 2] + t * (segs.end[i, 2] - segs.start[i, 2])
    zj = segs.start[j, 2] + u * (segs.end[j, 2] - segs.start[j, 2])
    gap = np.abs(zi - zj)
    if np.any(gap <= delta):
        k = int(np.argmin(gap))
        raise InvalidObstacleError(f"segments {i[k]} and {j[k]} intersect in space: the polygons "
                                   "must be disjoint and embedded")
    top = zi > zj
    over, under = np.where(top, i, j), np.where(top, j, i)
    t_over, t_under = np.where(top, t, u), np.where(top, u, t)
    point = p0[i] + t[:, None] * r
    result = Crossings(over, under, t_over, t_under, point, np.maximum(zi, zj),
                       np.minimum(zi, zj))
    _check_no_triple_points(segs, result, delta, direction)
    return result


def _check_no_triple_points(segs, c: Crossings, delta, direction) -> None:
    seg = np.concatenate([c.over, c.under])
    par = np.concatenate([c.t_over, c.t_under])
    order = np.lexsort((par, seg))
    seg, par = seg[order], par[order]
    length = np.linalg.norm(segs.end[seg, :2] - segs.start[seg, :2], axis=1)
    close = (seg[1:] == seg[:-1]) & ((par[1:] - par[:-1]) * length[1:] <= delta)
    if np.any(close):
        k = int(np.argmax(close))
        raise IrregularProjectionError(
            f"two crossings on segment {seg[k]} coincide (three strands meet in a point)",
            direction)
