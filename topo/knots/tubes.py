"""Distances to a polygonal curve, vectorized: which points and segments avoid the tube.

The curve's segments are hashed into a uniform grid of cubic cells (a cell list); a query
point or segment is compared only with the curve segments that share a cell with its
radius-padded bounding box, with exact point-segment and segment-segment distances.

Examples
--------
>>> import numpy as np
>>> tube = TubeIndex(np.array([[0, 0, 0.]]), np.array([[1, 0, 0.]]), radius=0.1)
>>> tube.free_points(np.array([[0.5, 0.05, 0], [0.5, 0.5, 0]])).tolist()
[False, True]
>>> tube.free_segments(np.array([[0.5, -1, 0.]]), np.array([[0.5, 1, 0.]])).tolist()
[False]
"""

from __future__ import annotations

import numpy as np

from .crossings import candidate_pairs

__all__ = ["TubeIndex", "segment_distances", "closest_points", "point_segment_distances"]


class TubeIndex:
    """The open tube of radius ``radius`` around segments ``start[k] -> end[k]``."""

    def __init__(self, start: np.ndarray, end: np.ndarray, radius: float):
        self.start, self.end, self.radius = np.asarray(start, float), np.asarray(end, float), \
            float(radius)
        length = np.linalg.norm(self.end - self.start, axis=1)
        self.cell = max(float(np.median(length)), 2.0 * self.radius, 1e-12)
        lo = np.minimum(self.start, self.end) - self.radius
        hi = np.maximum(self.start, self.end) + self.radius
        self.origin = lo.min(0)
        a = np.floor((lo - self.origin) / self.cell).astype(np.int64)
        b = np.floor((hi - self.origin) / self.cell).astype(np.int64)
        self.shape = b.max(0) + 1
        seg, keys = _cells(a, b, self.shape)
        order = np.argsort(keys, kind="stable")
        self.keys, self.segs = keys[order], seg[order]

    def _candidates(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (query, curve segment) whose cells meet (a pair may repeat)."""
        a = np.floor((lo - self.origin) / self.cell).astype(np.int64)
        b = np.floor((hi - self.origin) / self.cell).astype(np.int64)
        a = np.maximum(a, 0)
        b = np.minimum(b, self.shape - 1)
        ok = np.all(a <= b, axis=1)
        idx = np.flatnonzero(ok)
        q, keys = _cells(a[idx], b[idx], self.shape)
        q = idx[q]
        first = np.searchsorted(self.keys, keys, "left")
        last = np.searchsorted(self.keys, keys, "right")
        counts = last - first
        rows = np.repeat(q, counts)
        pos = np.repeat(first - np.cumsum(counts) + counts, counts) + np.arange(counts.sum())
        return rows, self.segs[pos]  # duplicates are harmless for "any distance <= r"

    def free_points(self, points: np.ndarray) -> np.ndarray:
        """Return True for points at distance more than ``radius`` from every segment."""
        p = np.asarray(points, float).reshape(-1, 3)
        rows, segs = self._candidates(p, p)
        d = point_segment_distances(p[rows], self.start[segs], self.end[segs])
        free = np.ones(len(p), dtype=bool)
        free[rows[d <= self.radius]] = False
        return free

    def free_segments(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """Return True for segments that stay farther than ``radius`` from the curve.

        Short segments (the edges of a grid) are first screened by a dense occupancy
        mask: a segment of length ``L`` whose start lies in a cell farther than
        ``radius + L_cap`` from the curve (``L <= L_cap``) is free without further work;
        only the rest get exact segment-segment distances.
        """
        s = np.asarray(starts, float).reshape(-1, 3)
        e = np.asarray(ends, float).reshape(-1, 3)
        free = np.ones(len(s), dtype=bool)
        todo = np.arange(len(s))
        if len(s) > 50_000:
            todo = todo[~self._surely_free(s, e)]
        s, e = s[todo], e[todo]
        rows, segs = self._candidates(np.minimum(s, e), np.maximum(s, e))
        d = segment_distances(s[rows], e[rows], self.start[segs], self.end[segs])
        free[todo[rows[d <= self.radius]]] = False
        return free

    def free_segments_indexed(self, points: np.ndarray, tails, heads) -> np.ndarray:
        """Compute ``free_segments(points[tails], points[heads])``, screening once per point.

        This is for many segments between few points (the edges of a graph). Points are put
        into cells of size ``h`` (about the segments' length). A segment whose end cells
        differ by at most one along each axis is shorter than ``L = 2 sqrt(3) h``, and each
        of its points is within ``L / 2`` of an end. So it is free when both ends are
        farther than ``radius + sqrt(3) h`` from the curve (one ``free_points`` query per
        point, of a tube grown by that much); the rest are screened once more with their
        real maximal length, then get exact distances.

        Examples
        --------
        >>> import numpy as np
        >>> tube = TubeIndex(np.array([[0, 0, 0.]]), np.array([[1, 0, 0.]]), radius=0.1)
        >>> P = np.array([[0.5, -1, 0.], [0.5, 1, 0.], [5, 5, 5.], [5, 5, 6.]])
        >>> tube.free_segments_indexed(P, [0, 2], [1, 3]).tolist()
        [False, True]
        """
        p = np.asarray(points, float).reshape(-1, 3)
        t = np.asarray(tails, np.int64).reshape(-1)
        h = np.asarray(heads, np.int64).reshape(-1)
        free = np.ones(len(t), dtype=bool)
        if not len(t):
            return free
        sample = float(np.abs(p[h[:4096]] - p[t[:4096]]).max())
        lo = p.min(0)
        span = float((p.max(0) - lo).max())
        cell = max(1.001 * sample, span / 2 ** 20, 1e-12)  # edges as sampled: |d| < cell
        # a margin far above rounding: never a wrong "free"
        grow = TubeIndex(self.start, self.end,
                         (self.radius + np.sqrt(3) * cell) * (1 + 1e-9) + 1e-12)
        far = grow.free_points(p)
        q = [np.floor((p[:, axis] - lo[axis]) * (1.0 / cell)).astype(np.int32)
             for axis in range(3)]
        sure = np.empty(len(t), bool)
        step = 1 << 18   # chunks: temporaries recycled, no fresh pages per operation
        for k in range(0, len(t), step):
            tk, hk = t[k:k + step], h[k:k + step]
            ok = far[tk]
            ok &= far[hk]
            for qa in q:  # |cell(h) - cell(t)| <= 1 per axis, as one unsigned compare
                d = qa[hk]
                d -= qa[tk]
                d += 1
                ok &= d.view(np.uint32) <= 2
            sure[k:k + step] = ok
        todo = np.flatnonzero(~sure)
        s, e = p[t[todo]], p[h[todo]]
        if len(todo) > 1000:  # again with the real lengths: each point is L/2 from an end
            half = 0.5 * float(np.sqrt(np.einsum("ij,ij->i", e - s, e - s).max()))
            grow = TubeIndex(self.start, self.end, (self.radius + half) * (1 + 1e-9) + 1e-12)
            ends = np.unique(np.r_[t[todo], h[todo]])
            far = np.zeros(len(p), bool)
            far[ends] = grow.free_points(p[ends])
            keep = ~(far[t[todo]] & far[h[todo]])
            todo, s, e = todo[keep], s[keep], e[keep]
        rows, segs = self._candidates(np.minimum(s, e), np.maximum(s, e))
        d = segment_distances(s[rows], e[rows], self.start[segs], self.end[segs])
        free[todo[rows[d <= self.radius]]] = False
        return free

    def _surely_free(self, s: np.ndarray, e: np.ndarray) -> np.ndarray:
        """Segments proven free by the occupancy mask (conservative: never a wrong True)."""
        d = e - s
        length2 = np.einsum("ij,ij->i", d, d)
        cap = float(np.sqrt(length2[::97].max())) or 1e-12  # sampled; longer ones go exact
        origin, h, grid = self._mask(cap)
        shape = np.array(grid.shape)
        q = np.floor((s - origin) * (1.0 / h)).astype(np.int64)
        inside = np.all((q >= 0) & (q < shape), axis=1)
        q = np.clip(q, 0, shape - 1)
        lin = (q[:, 0] * shape[1] + q[:, 1]) * shape[2] + q[:, 2]
        near = grid.ravel()[lin] & inside
        return ~near & (length2 <= cap * cap)

    def _mask(self, cap: float):
        """Mark the cells (size h) whose centre is within radius + cap + h*sqrt(3)/2 of the curve.

        Every point of an unmarked cell is farther than radius + cap from it.
        """
        key = round(cap, 12)
        cached = getattr(self, "_masks", {})
        if key in cached:
            return cached[key]
        reach = self.radius + cap
        lo = np.minimum(self.start, self.end).min(0) - reach
        hi = np.maximum(self.start, self.end).max(0) + reach
        h = max(reach / 3, float(np.prod(hi - lo) / 4e6) ** (1 / 3))
        shape = np.maximum(np.ceil((hi - lo) / h).astype(np.int64), 1)
        centres = lo + h * (np.indices(shape).reshape(3, -1).T + 0.5)
        grow = TubeIndex(self.start, self.end, reach + h * np.sqrt(3) / 2)
        grid = (~grow.free_points(centres)).reshape(tuple(shape))
        cached[key] = (lo, h, grid)
        self._masks = cached
        return cached[key]


def _cells(a: np.ndarray, b: np.ndarray, shape: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Expand boxes of cells ``a..b`` (inclusive) into (box index, cell key) pairs."""
    span = b - a + 1
    counts = np.prod(span, axis=1)
    box = np.repeat(np.arange(len(a)), counts)
    local = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    sx, sy = span[box, 0], span[box, 1]
    ix = a[box, 0] + local % sx
    iy = a[box, 1] + (local // sx) % sy
    iz = a[box, 2] + local // (sx * sy)
    return box, (iz * shape[1] + iy) * shape[0] + ix


def point_segment_distances(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from each point ``p[k]`` to the segment ``a[k] b[k]``."""
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(denom > 0, np.einsum("ij,ij->i", p - a, ab) / denom, 0.0)
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(a + t[:, None] * ab - p, axis=1)


def segment_distances(p0, p1, q0, q1) -> np.ndarray:
    """Distance between segments ``p0[k] p1[k]`` and ``q0[k] q1[k]`` (Ericson, RTCD 5.1.9)."""
    return closest_points(p0, p1, q0, q1)[0]


def closest_points(p0, p1, q0, q1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the distance of segments ``p0[k] p1[k]``, ``q0[k] q1[k]`` and its parameters.

    Returns ``(distance, s, t)``: the closest points are ``p0 + s (p1 - p0)`` and
    ``q0 + t (q1 - q0)``, with ``s, t`` in [0, 1] (Ericson, RTCD 5.1.9).
    """
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a = np.einsum("ij,ij->i", d1, d1)
    e = np.einsum("ij,ij->i", d2, d2)
    f = np.einsum("ij,ij->i", d2, r)
    c = np.einsum("ij,ij->i", d1, r)
    b = np.einsum("ij,ij->i", d1, d2)
    denom = a * e - b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(denom > 1e-300, np.clip((b * f - c * e) / denom, 0, 1), 0.0)
        s = np.where(a > 0, s, 0.0)
        t = np.where(e > 0, (b * s + f) / e, 0.0)
        s_lo = np.where(a > 0, np.clip(-c / a, 0, 1), 0.0)
        s_hi = np.where(a > 0, np.clip((b - c) / a, 0, 1), 0.0)
    s = np.where(t < 0, s_lo, np.where(t > 1, s_hi, s))
    t = np.clip(t, 0, 1)
    return np.linalg.norm(p0 + s[:, None] * d1 - (q0 + t[:, None] * d2), axis=1), s, t


def close_strand_pairs(segs, reach: float, min_arc: float, arc_per_distance: float = 0.0,
                       run: int = 64, batch: int = 1 << 20
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Return the pairs of strands closer than ``reach`` that are far apart along the curves.

    A tube of radius ``r`` overlaps itself where two points of the curves at distance at most
    ``2 r`` are more than ``pi r`` apart along them (a circle of radius ``r`` or more has no
    such pair; nearby points of a bend never count). Points of different components (or of
    graph edges without a common vertex) are infinitely far apart along the curves; two
    edges of a graph with a common vertex are not compared (they may run side by side into
    it, as in a thickened graph).

    The curves are cut into runs of consecutive segments (at most ``run`` segments and
    about ``reach / 4`` long); pairs of runs whose padded boxes are disjoint, or whose
    points are all within ``min_arc`` of each other along the curve, are skipped whole, so
    the work follows the pairs that matter, not the sampling density.

    Parameters
    ----------
    segs : SegmentTable
        The curves (closed polygons, or the open chains of a spatial graph).
    reach : float
        Report pairs of segments at distance at most ``reach``.
    min_arc : float
        ... whose closest points are more than ``min_arc`` apart along the curves ...
    arc_per_distance : float
        ... and more than ``arc_per_distance`` times their distance.
    run, batch : int
        Segments per run; segment pairs examined at a time (memory is proportional to it).

    Returns
    -------
    i, j : ndarray of int
        Segment indices, ``i < j``, not adjacent.
    distance, arc : ndarray of float
        The distance of the closest points, and how far apart along the curves they are.
    """
    start, end = segs.start, segs.end
    n = segs.n
    length = np.linalg.norm(end - start, axis=1)
    comp = segs.component
    cum = np.concatenate([np.zeros(1), np.cumsum(length)])
    sigma0 = cum[:-1] - cum[segs.first[comp]]          # arc length at each segment's start
    total = cum[segs.first[1:]] - cum[segs.first[:-1]]  # per component
    graph = segs.node_start is not None
    if graph:
        head = segs.node_start[segs.first[:-1]]
        tail = segs.node_end[segs.first[1:] - 1]
        closed = head == tail                           # loop edges
    else:
        head = tail = np.full(len(total), -1)
        closed = np.ones(len(total), dtype=bool)
    # runs: cut where a component starts, every `run` segments, and every `span` of arc
    span = max(0.25 * float(reach), 1e-300)
    local = np.arange(n) - segs.first[comp]
    cut = (local == 0) | (local % run == 0)
    cut |= np.r_[True, np.floor(sigma0[1:] / span) != np.floor(sigma0[:-1] / span)]
    run_start = np.flatnonzero(cut)
    run_end = np.r_[run_start[1:], n]                   # exclusive
    lo = np.minimum.reduceat(np.minimum(start, end), run_start)
    hi = np.maximum.reduceat(np.maximum(start, end), run_start)
    s_lo, s_hi = cum[run_start] - cum[segs.first[comp[run_start]]], \
        cum[run_end] - cum[segs.first[comp[run_start]]]
    # candidate run pairs (A <= B): boxes within reach of each other
    ra, rb = candidate_pairs(lo[:, :2], hi[:, :2], pad=0.5 * reach)
    ra, rb = np.r_[ra, np.arange(len(run_start))], np.r_[rb, np.arange(len(run_start))]
    keep = np.all((lo[ra] - reach <= hi[rb]) & (lo[rb] - reach <= hi[ra]), axis=1)
    ra, rb = ra[keep], rb[keep]
    # ... and capsules (the run's chord, widened by its points' largest distance from it)
    c0, c1 = start[run_start], end[run_end - 1]
    run_of = np.repeat(np.arange(len(run_start)), run_end - run_start)
    dev = np.maximum.reduceat(point_segment_distances(start, c0[run_of], c1[run_of]),
                              run_start)
    gap_ab = closest_points(c0[ra], c1[ra], c0[rb], c1[rb])[0]
    keep = gap_ab - dev[ra] - dev[rb] <= reach * (1 + 1e-9) + 1e-300
    ra, rb = ra[keep], rb[keep]
    ca, cb = comp[run_start[ra]], comp[run_start[rb]]
    same = ca == cb
    a0, b0 = np.minimum(ra, rb), np.maximum(ra, rb)
    max_gap = s_hi[b0] - s_lo[a0]
    min_gap = np.maximum(0.0, s_lo[b0] - s_hi[a0])
    bound = np.where(closed[ca], np.minimum(max_gap, total[ca] - min_gap), max_gap)
    skip = same & (bound <= min_arc)
    if graph:   # edges with a common vertex are not compared
        for vi in (head[ca], tail[ca]):
            for vj in (head[cb], tail[cb]):
                skip |= ~same & (vi >= 0) & (vi == vj)
    ra, rb = ra[~skip], rb[~skip]
    out = ([], [], [], [])
    sizes = np.cumsum((run_end - run_start)[ra] * (run_end - run_start)[rb])
    first = 0
    while first < len(ra):     # batches of run pairs, about `batch` segment pairs each
        done = sizes[first - 1] if first else 0
        last = max(int(np.searchsorted(sizes, done + batch, "right")), first + 1)
        pa, pb = ra[first:last], rb[first:last]
        first = last
        na, nb = (run_end - run_start)[pa], (run_end - run_start)[pb]
        cnt = na * nb
        pair = np.repeat(np.arange(len(pa)), cnt)
        k = np.arange(int(cnt.sum())) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        i = run_start[pa][pair] + k // nb[pair]
        j = run_start[pb][pair] + k % nb[pair]
        keep = (i < j) & ~segs.adjacent(i, j)
        i, j = i[keep], j[keep]
        box = np.all((np.minimum(start[i], end[i]) - reach <= np.maximum(start[j], end[j])) &
                     (np.minimum(start[j], end[j]) - reach <= np.maximum(start[i], end[i])),
                     axis=1)
        i, j = i[box], j[box]
        d, s, t = closest_points(start[i], end[i], start[j], end[j])
        near = d <= reach
        i, j, d, s, t = i[near], j[near], d[near], s[near], t[near]
        a = sigma0[i] + s * length[i]
        b = sigma0[j] + t * length[j]
        ci, cj = comp[i], comp[j]
        gap = np.abs(a - b)
        arc = np.where(ci != cj, np.inf,
                       np.where(closed[ci], np.minimum(gap, total[ci] - gap), gap))
        if graph:
            for vi in (head[ci], tail[ci]):
                for vj in (head[cj], tail[cj]):
                    arc[(ci != cj) & (vi >= 0) & (vi == vj)] = 0.0
        far = (arc > min_arc) & (arc > arc_per_distance * d)
        for lst, v in zip(out, (i, j, d, arc), strict=True):
            lst.append(v[far])
    if not out[0]:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0), np.zeros(0)
    return tuple(np.concatenate(v) for v in out)
