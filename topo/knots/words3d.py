"""Vectorized words of straight 3-D segments in a link complement.

A segment's projection cuts through the regions of the diagram. In each bounded region
``i`` it enters and leaves either above or below the lifted surface ``U_i``; when the two
differ it has crossed ``U_i`` (once, up to pairs that cancel), and contributes ``u_i``
(upward) or ``u_i^-1`` (downward). Where the segment passes over or under a strand, its
side is decided by the strand's height there; at the segment's end points, by the
surface's height function (:meth:`~topo.knots.diagram.Diagram.locate`). Because the letters of
a piece depend only on its two end states, splitting a segment never changes its word,
and the word of a path is the free reduction of its segments' letters.

Tie rule (degenerate geometry, perturbed deterministically): a segment whose projection
passes through a crossing point (within ``RELATIVE_TOLERANCE`` times the diagram's size,
strictly inside the segment) meets that crossing's vertical segment or passes beside it.
It is treated as if it were pushed infinitesimally to its own right (in the projection)
near the crossing: the crossing lies on its left. Its two events there are ordered, and
their pieces chosen, as for that pushed segment, so its word is the word of a generic
nearby path (:func:`_crossing_ties`). The rule depends only on the segment's direction, so
splitting a segment at a point away from the crossing keeps its word. A segment *ending*
at a crossing point is not covered by this rule.

Reversal (issue 13): a segment and its reverse get inverse words. A strand met exactly at
an end point of the segment is no event at either end (the end's state comes from point
location); the end test uses the parameter measured from that end, which is the very
number the reversed segment computes; the strand parameter and the end heights are
measured from the segment's lexicographically smaller end, and the pieces' faces are
propagated from that end, so both directions label every piece alike even where point
location and the events disagree by rounding.

All of it is numpy work over all segments at once (millions of grid edges).
"""

from __future__ import annotations

import numpy as np

from .crossings import RELATIVE_TOLERANCE, _cross, candidate_pairs

__all__ = ["SegmentWords", "segment_letters"]

_CLEAR_CELLS = 1 << 22      # cells of the strand-free mask (at most)


class SegmentWords:
    """Mixin: ``segment_words`` for a space with ``frame`` and ``diagram``.

    Also ``free_segments_indexed`` when its tubes are a :class:`~topo.knots.tubes.TubeIndex`
    ``_tube`` in the diagram frame.
    """

    def free_segments_indexed(self, points, tails, heads) -> np.ndarray:
        """Compute ``free_segments(points[tails], points[heads])``, screened once per point.

        See :meth:`topo.knots.tubes.TubeIndex.free_segments_indexed`.

        Examples
        --------
        >>> from topo.knots import LinkComplement
        >>> from topo.knot_catalogue import trefoil
        >>> K = LinkComplement.from_polygons(trefoil())
        >>> K.free_segments_indexed([[0, 0, 5], [0, 0, -5], [9, 9, 9]], [0, 0], [1, 2]).tolist()
        [True, True]
        """
        return self._tube.free_segments_indexed(self._to_frame(points), tails, heads)

    def _to_frame(self, points) -> np.ndarray:
        """World points ``(N, 3)`` in diagram coordinates, ``frame @ (p - origin)``.

        No copy for the z-projection about the world origin.
        """
        p = np.asarray(points, dtype=float).reshape(-1, 3)
        origin = getattr(self, "origin", None)
        if origin is not None and origin.any():
            p = p - origin   # exact for points near the curves (Sterbenz)
        R = self.frame
        if np.array_equal(R, np.eye(3)):
            return p
        return np.stack([p[:, 0] * R[i, 0] + p[:, 1] * R[i, 1] + p[:, 2] * R[i, 2]
                         for i in range(3)], axis=1)

    def segment_words(self, starts, ends, chunk: int = 1_000_000
                      ) -> tuple[np.ndarray, np.ndarray]:
        """Letters of many segments, as CSR arrays ``(offsets, letters)`` (int64).

        Segment ``k``'s letters, in order, are ``letters[offsets[k]:offsets[k+1]]``.
        Segments are not checked against the tubes (use :meth:`free_segments`).

        Examples
        --------
        >>> from topo.knots import LinkComplement
        >>> from topo.knot_catalogue import trefoil
        >>> K = LinkComplement.from_polygons(trefoil())
        >>> off, let = K.segment_words([[0, 0, 5], [9, 9, 9]], [[0, 0, -5], [9, 9, 8]])
        >>> off.tolist(), let.tolist()
        ([0, 1, 1], [-2])
        """
        s = self._to_frame(starts)
        e = self._to_frame(ends)
        offs, lets = [np.zeros(1, dtype=np.int64)], []
        base = 0
        for k in range(0, len(s), chunk):
            o, let = segment_letters(self.diagram, s[k:k + chunk], e[k:k + chunk])
            offs.append(o[1:] + base)
            lets.append(let)
            base += len(let)
        letters = np.concatenate(lets) if lets else np.zeros(0, dtype=np.int64)
        return np.concatenate(offs), letters

    def segment_words_indexed(self, points, tails, heads, chunk: int = 1_000_000
                              ) -> tuple[np.ndarray, np.ndarray]:
        """Compute ``segment_words(points[tails], points[heads])``, letter for letter.

        This is for many segments between few points (the edges of a graph). The end point
        states (face, side of its surface) are computed once per point; a segment whose
        projection provably meets no strand's bounding box (a mask of cells around the
        projected strands) gets its letter from its end states alone, exactly as
        :func:`segment_letters` would (its projection stays in one face); the others go
        through :func:`segment_letters`, with their candidate pairs read from the same cells
        (:class:`_StrandCells`) when they are short.

        Examples
        --------
        >>> from topo.knots import LinkComplement
        >>> from topo.knot_catalogue import trefoil
        >>> K = LinkComplement.from_polygons(trefoil())
        >>> P = [[0, 0, 5], [0, 0, -5], [9, 9, 9], [9, 9, 8]]
        >>> off, let = K.segment_words_indexed(P, [0, 2], [1, 3])
        >>> off.tolist(), let.tolist()
        ([0, 1, 1], [-2])
        """
        p = self._to_frame(points)
        t = np.asarray(tails, dtype=np.int64).reshape(-1)
        h = np.asarray(heads, dtype=np.int64).reshape(-1)
        D = self.diagram
        face, above = _point_states(D, p)
        cells = _StrandCells(D, p[:, :2], t, h)
        far = cells.clear(t, h)
        short = cells.short
        N = len(t)
        count = np.empty(N, np.int64)
        letter = np.empty(N, np.int64)
        step = 1 << 18   # chunks: temporaries recycled, no fresh pages per operation
        for k in range(0, N, step):
            tk, hk, fk = t[k:k + step], h[k:k + step], far[k:k + step]
            out_face = np.where(fk, face[tk], 0)
            up = above[hk]
            count[k:k + step] = fk & (out_face > 0) & (above[tk] != up)
            letter[k:k + step] = np.where(up, out_face, -out_face)
        changed = count.astype(bool)
        near = np.flatnonzero(~far)
        parts = []
        for k in range(0, len(near), chunk):
            q = near[k:k + chunk]
            tq, hq = t[q], h[q]
            ends = (face[tq], above[tq], face[hq], above[hq])
            pa, pb = p[tq], p[hq]
            # candidate pairs: from the cells for short segments, else by sweep and prune
            sq = np.flatnonzero(short[q])
            lq = np.flatnonzero(~short[q])
            qi, sj = cells.pairs(pa[sq, :2], pb[sq, :2], tq[sq], hq[sq])
            qi2, sj2 = candidate_pairs(pa[lq, :2], pb[lq, :2], D.segs.start[:, :2],
                                       D.segs.end[:, :2])
            pairs = np.r_[sq[qi], lq[qi2]], np.r_[sj, sj2]
            o, let = segment_letters(D, pa, pb, ends, pairs)
            count[q] = np.diff(o)
            parts.append(let)
        offsets = np.zeros(N + 1, dtype=np.int64)
        np.cumsum(count, out=offsets[1:])
        letters = np.zeros(int(offsets[-1]), dtype=np.int64)
        letters[offsets[:-1][changed]] = letter[changed]
        if parts:
            mask = np.zeros(len(letters), bool)
            slots = np.repeat(offsets[near], count[near]) + \
                (np.arange(int(count[near].sum())) -
                 np.repeat(np.cumsum(count[near]) - count[near], count[near]))
            mask[slots] = True
            letters[mask] = np.concatenate(parts)
        return offsets, letters


def _point_states(D, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Face of each point's projection and whether it is on or above that face's surface."""
    face, f = D.locate(p[:, :2])
    return face, p[:, 2] >= np.nan_to_num(f)


class _StrandCells:
    """The projected strands' bounding boxes painted on cells of size ``c`` over points.

    A segment between two points whose cells differ by at most one in x and y has its
    box in the (at most 2 x 2) cells its end cells span. ``floor((x - lo) / c)`` is
    monotone in the float ``x``, so two boxes that share a point share the cell of their
    common coordinate ``max(min_1, min_2)`` (per axis): a segment none of whose cells is
    painted has no candidate pair in :func:`segment_letters` (never a wrong "clear"), and
    the pairs of the others are found at that one cell each, without duplicates.
    """

    def __init__(self, D, xy: np.ndarray, t: np.ndarray, h: np.ndarray):
        segs = D.segs
        sample = np.abs(xy[h[:4096]] - xy[t[:4096]]).max() if len(t) else 0.0
        self.lo = lo = xy.min(0)
        span = float((xy.max(0) - lo).max())
        self.c = c = max(1.001 * float(sample), span / np.sqrt(_CLEAR_CELLS), 1e-300)
        cell = np.floor((xy - lo) / c).astype(np.int64)
        self.shape = shape = cell.max(0) + 1
        self.cx, self.cy = cell[:, 0].astype(np.int32), cell[:, 1].astype(np.int32)
        self.smin = np.minimum(segs.start[:, :2], segs.end[:, :2])
        self.smax = np.maximum(segs.start[:, :2], segs.end[:, :2])
        a = np.floor((self.smin - lo) / c)
        b = np.floor((self.smax - lo) / c)
        inside = np.flatnonzero(np.all((b >= 0) & (a <= shape - 1), axis=1))
        a = np.clip(a[inside], 0, shape - 1).astype(np.int64)
        b = np.clip(b[inside], 0, shape - 1).astype(np.int64)
        self.sa = np.full((len(segs.start), 2), -1, np.int64)
        self.sa[inside] = a
        span_xy = b - a + 1
        n_cells = span_xy[:, 0] * span_xy[:, 1]
        strand = np.repeat(inside, n_cells)
        local = np.arange(int(n_cells.sum())) - np.repeat(np.cumsum(n_cells) - n_cells,
                                                           n_cells)
        sy = np.repeat(span_xy[:, 1], n_cells)
        key = (np.repeat(a[:, 0], n_cells) + local // sy) * shape[1] + \
            np.repeat(a[:, 1], n_cells) + local % sy
        order = np.argsort(key, kind="stable")
        self.cell_strands = strand[order]
        self.cell_ptr = np.zeros(int(shape[0] * shape[1]) + 1, np.int64)
        np.cumsum(np.bincount(key, minlength=int(shape[0] * shape[1])),
                  out=self.cell_ptr[1:])
        self.painted = np.diff(self.cell_ptr) > 0

    def clear(self, t: np.ndarray, h: np.ndarray, chunk: int = 1 << 18) -> np.ndarray:
        """Return the segments whose end cells are adjacent and whose cells meet no strand box.

        Sets :attr:`short` (the end cells are adjacent). Chunked: small temporaries are
        recycled by the allocator instead of faulting in fresh pages.
        """
        ok = np.empty(len(t), bool)
        short = np.empty(len(t), bool)
        for k in range(0, len(t), chunk):
            ok[k:k + chunk], short[k:k + chunk] = self._clear(t[k:k + chunk], h[k:k + chunk])
        self.short = short
        return ok

    def _clear(self, t: np.ndarray, h: np.ndarray):
        W = int(self.shape[1])
        xt, xh, yt, yh = self.cx[t], self.cx[h], self.cy[t], self.cy[h]
        ok = np.ones(len(t), bool)
        for u, v in ((xh, xt), (yh, yt)):  # |cell[h] - cell[t]| <= 1 per axis
            d = u - v
            d += 1
            ok &= d.view(np.uint32) <= 2
        short = ok.copy()
        xt, xh = xt.astype(np.int64) * W, xh.astype(np.int64) * W
        for x, y in ((xt, yt), (xh, yh), (xt, yh), (xh, yt)):
            ok &= ~self.painted[x + y]
        return ok, short

    def pairs(self, xy_a: np.ndarray, xy_b: np.ndarray, ta: np.ndarray, tb: np.ndarray):
        """Return the candidate pairs ``(row, strand)`` of short segments ``ta[row] -> tb[row]``.

        The rows are point indices, with end coordinates ``xy_a``, ``xy_b``. These are
        exactly the pairs whose closed boxes overlap, as
        :func:`~topo.knots.crossings.candidate_pairs` finds them.
        """
        W = int(self.shape[1])
        qa = np.c_[np.minimum(self.cx[ta], self.cx[tb]), np.minimum(self.cy[ta], self.cy[tb])]
        qb = np.c_[np.maximum(self.cx[ta], self.cx[tb]), np.maximum(self.cy[ta], self.cy[tb])]
        rows, strands = [], []
        for dx in (0, 1):
            for dy in (0, 1):
                r = np.flatnonzero((qa[:, 0] + dx <= qb[:, 0]) & (qa[:, 1] + dy <= qb[:, 1]))
                cx, cy = qa[r, 0] + dx, qa[r, 1] + dy
                key = cx.astype(np.int64) * W + cy
                first = self.cell_ptr[key]
                counts = self.cell_ptr[key + 1] - first
                rr = np.repeat(r, counts)
                pos = np.repeat(first - np.cumsum(counts) + counts, counts) + \
                    np.arange(int(counts.sum()))
                ss = self.cell_strands[pos]
                canon = (np.repeat(cx, counts) == np.maximum(qa[rr, 0], self.sa[ss, 0])) & \
                    (np.repeat(cy, counts) == np.maximum(qa[rr, 1], self.sa[ss, 1]))
                rows.append(rr[canon])
                strands.append(ss[canon])
        qi, sj = np.concatenate(rows), np.concatenate(strands)
        amin = np.minimum(xy_a[qi], xy_b[qi])
        amax = np.maximum(xy_a[qi], xy_b[qi])
        keep = np.all((amin <= self.smax[sj]) & (self.smin[sj] <= amax), axis=1)
        return qi[keep], sj[keep]


def segment_letters(D, a: np.ndarray, b: np.ndarray, ends=None, pairs=None
                    ) -> tuple[np.ndarray, np.ndarray]:
    """CSR letters of segments ``a[k] -> b[k]`` given in diagram coordinates.

    ``ends``, if given, is ``(face_a, above_a, face_b, above_b)``: the end point states
    (:func:`_point_states`) already computed; ``pairs``, the candidate (segment, strand)
    pairs (those of :func:`~topo.knots.crossings.candidate_pairs`, in any order: events are
    ordered by segment, parameter, then strand).
    """
    N = len(a)
    segs = D.segs
    if ends is None:
        face_a, above_a = _point_states(D, a)
        face_b, above_b = _point_states(D, b)
    else:
        face_a, above_a, face_b, above_b = ends
    # events: the segment's projection crosses a projected curve segment
    if pairs is None:
        pairs = candidate_pairs(a[:, :2], b[:, :2], segs.start[:, :2], segs.end[:, :2])
    qi, sj = pairs
    r = b[qi, :2] - a[qi, :2]
    s = segs.end[sj, :2] - segs.start[sj, :2]
    denom = _cross(r, s)
    qp = segs.start[sj, :2] - a[qi, :2]
    # reversal-exact (issue 13): the end test uses the parameter measured from b, which is
    # the very number the reversed segment computes from its start; the strand parameter is
    # measured from the segment's lexicographically smaller end in both directions
    qb = segs.start[sj, :2] - b[qi, :2]
    pa, pb = a[qi, :2], b[qi, :2]
    from_b = (pb[:, 0] < pa[:, 0]) | ((pb[:, 0] == pa[:, 0]) & (pb[:, 1] < pa[:, 1]))
    with np.errstate(divide="ignore", invalid="ignore"):
        t = _cross(qp, s) / denom
        t_b = _cross(qb, s) / -denom
        u = np.where(from_b, _cross(qb, -r) / -denom, _cross(qp, r) / denom)
    hit = (denom != 0) & (t > 0) & (t_b > 0) & (u >= 0) & (u < 1)
    qi, sj, t, u, denom = qi[hit], sj[hit], t[hit], u[hit], denom[hit]
    t_b, from_b = t_b[hit], from_b[hit]
    piece = D.piece_at(sj, u)
    t_tied, tie, piece = _crossing_ties(D, a, b, qi, sj, t, denom, piece)
    t_b = np.where(t_tied != t, 1.0 - t_tied, t_b)
    t = t_tied
    to_left = denom < 0  # cross(strand, segment) > 0: moving onto the strand's left
    after = np.where(to_left, D.left_face[piece], D.right_face[piece])
    before = np.where(to_left, D.right_face[piece], D.left_face[piece])
    z_seg = np.where(from_b, b[qi, 2] + t_b * (a[qi, 2] - b[qi, 2]),
                     a[qi, 2] + t * (b[qi, 2] - a[qi, 2]))
    z_strand = segs.start[sj, 2] + u * (segs.end[sj, 2] - segs.start[sj, 2])
    above = z_seg > z_strand
    order = np.lexsort((sj, tie, t, qi))  # ties in t: by the tie rule, then by strand
    qi, after, above, before = qi[order], after[order], above[order], before[order]
    M = len(qi)
    count = np.bincount(qi, minlength=N)
    first_piece = np.cumsum(count + 1) - (count + 1)
    rank = np.arange(M) - np.repeat(np.cumsum(count) - count, count)
    n_pieces = N + M
    entry = np.empty(n_pieces, dtype=bool)
    leave = np.empty(n_pieces, dtype=bool)
    face = np.empty(n_pieces, dtype=np.int64)
    entry[first_piece], face[first_piece] = above_a, face_a
    leave[first_piece + count] = above_b
    pos = first_piece[qi] + rank
    leave[pos] = above
    entry[pos + 1], face[pos + 1] = above, after
    # the pieces' faces are propagated from the segment's lexicographically smaller end, so
    # a segment and its reverse label every piece alike even where point location and the
    # events disagree by rounding (an end within 1e-152 of a strand; issue 13)
    seg_from_b = (b[:, 0] < a[:, 0]) | ((b[:, 0] == a[:, 0]) & (b[:, 1] < a[:, 1]))
    back = seg_from_b[qi]
    face[pos[back]] = before[back]
    face[(first_piece + count)[seg_from_b]] = face_b[seg_from_b]
    changed = (face > 0) & (entry != leave)
    letters = np.where(leave, face, -face)[changed]
    owner = np.repeat(np.arange(N), count + 1)[changed]
    offsets = np.zeros(N + 1, dtype=np.int64)
    np.cumsum(np.bincount(owner, minlength=N), out=offsets[1:])
    return offsets, letters.astype(np.int64)


def _crossing_ties(D, a, b, qi, sj, t, denom, piece):
    """Apply the tie rule (module docstring) to the events ``(qi, sj)``.

    The events are those of :func:`segment_letters`; returns their parameters, a secondary
    order key and pieces.

    Segment ``q`` (direction ``r``) passing through crossing ``c`` is pushed by ``-d *
    perp(r)`` (``perp`` = quarter turn to the left, ``d -> 0+``). On strand segment ``s`` of
    ``c`` its event moves to parameter ``t_c - d (r . s) / cross(r, s)`` and its strand
    parameter by ``-d |r|^2 / cross(r, s)``: before the crossing on the strand (the
    piece ending there) when ``cross(r, s) > 0``, after it (the piece starting there)
    otherwise. Both events get the common parameter ``t_c`` (the projection of ``c``) and
    the key ``-(r . s) / cross(r, s)``; other events get key 0.
    """
    tie = np.zeros(len(qi))
    if len(qi) == 0 or len(D.ev_seg) == 0:
        return t, tie, piece
    tol = RELATIVE_TOLERANCE * D.segs.scale
    lo = np.searchsorted(D.ev_seg, sj, "left")
    n_ev = np.searchsorted(D.ev_seg, sj, "right") - lo
    r = b[qi, :2] - a[qi, :2]
    rr = np.einsum("ij,ij->i", r, r)
    s = D.segs.end[sj, :2] - D.segs.start[sj, :2]
    t = t.copy()
    piece = piece.copy()
    for k in range(int(n_ev.max()) if len(n_ev) else 0):
        rows = np.flatnonzero(n_ev > k)
        e = lo[rows] + k
        real = D.ev_cross[e] >= 0      # spatial graphs: events at graph vertices too
        rows, e = rows[real], e[real]
        v = D.crossings.point[D.ev_cross[e]][:, :2] - a[qi[rows], :2]
        rk, nr = r[rows], np.sqrt(rr[rows])
        dist = np.abs(_cross(rk, v)) / nr
        tc = np.einsum("ij,ij->i", v, rk) / rr[rows]
        inner = tol / nr
        snap = (dist <= tol) & (tc > inner) & (tc < 1 - inner)
        rows, e, tc = rows[snap], e[snap], tc[snap]
        t[rows] = tc
        tie[rows] = -np.einsum("ij,ij->i", r[rows], s[rows]) / denom[rows]
        before = D.ev_prev[e]
        piece[rows] = np.where((denom[rows] > 0) & (before >= 0), before, e)
    return t, tie, piece
