"""The planar map of a link diagram: pieces, half-edges, regions, arcs and point location.

Everything is derived from one half-edge structure. The nodes are the crossings; a
*piece* is the part of a component from one crossing to the next (the edges of the map).
Half-edge ``2p`` runs along piece ``p`` in the curve's direction, ``2p + 1`` against it,
and each half-edge has its region (face) on its left. Faces are numbered ``1..q`` for the
bounded regions (the generators of the Dehn presentation) and ``0`` for the unbounded
one, which is recognized by its clockwise (negative) area, never by a guess. A face may
meet a crossing twice; nothing is ever deduplicated.

Point location is a vertical decomposition: the projected curve, cut at the crossings,
is sorted inside x-slabs, and a point finds the strands directly above and below it by a
vectorized binary search. That also defines the height function of each lifted region
surface U_i (see :meth:`Diagram.locate`).

Examples
--------
>>> import numpy as np
>>> from topo.knots.crossings import segment_table
>>> t = np.linspace(0, 2 * np.pi, 60, endpoint=False)
>>> trefoil = np.c_[np.sin(t) + 2 * np.sin(2 * t), np.cos(t) - 2 * np.cos(2 * t), -np.sin(3 * t)]
>>> D = Diagram(segment_table([trefoil]))
>>> D.n_crossings, D.n_faces, int(D.quadrants.shape[1])
(3, 5, 4)
"""

from __future__ import annotations

import numpy as np

from ..errors import IrregularProjectionError
from ._faces import crossing_rays, trace_faces
from .crossings import (RELATIVE_TOLERANCE, SegmentTable, _cross, check_regular,
                        find_crossings)

__all__ = ["Diagram"]


class Diagram:
    """A regular link diagram (in the projection frame) and its planar map.

    Parameters
    ----------
    segs : SegmentTable
        The polygons, already rotated into the projection frame.
    direction : array_like, optional
        The viewing direction (only used in error messages).

    Attributes
    ----------
    crossings : Crossings
    n_faces : int
        Number of faces, the unbounded one (face 0) included.
    left_face, right_face : ndarray (P,)
        Faces on the left and right of each piece (in the curve's direction).
    quadrants : ndarray (C, 4)
        Faces around each crossing counterclockwise, starting with the quadrant that
        follows the outgoing over-strand.
    rays : ndarray (C, 4)
        The outgoing half-edges at each crossing, counterclockwise from the over-strand.
    arc_of_piece : ndarray (P,)
        The Wirtinger arc (0-based) each piece belongs to; arcs break at under-crossings.

    Raises
    ------
    IrregularProjectionError
        If the projection is not regular, or a split diagram has a part inside a bounded
        region of another.

    Notes
    -----
    A split diagram (parts joined by no crossing, issue 13 item 8) is accepted when each
    part lies in the unbounded region of the others: the regions are then the bounded
    regions of the parts, the Dehn presentation is the free product of the parts'
    presentations, and each lifted surface lies over its own part. A component without
    crossings is one closed piece through a marker event (``ev_cross == -1``) and one
    bounded region, a free factor Z. ``part_of_component`` labels the parts.
    """

    def __init__(self, segs: SegmentTable, direction=None):
        check_regular(segs, direction)
        self.segs = segs
        self.crossings = c = find_crossings(segs, direction)
        self.n_crossings = len(c)
        self._build_events()
        self._build_faces(direction)
        self._build_arcs()
        self._build_slabs()

    # -- events along the curve: one per strand passing a crossing ---------------------
    def _build_events(self) -> None:
        c, segs = self.crossings, self.segs
        C = len(c)
        n_comp = len(segs.first) - 1
        # a split link (issue 13, item 8): a component without crossings gets one marker
        # event (no crossing, ``ev_cross == -1``) at its first vertex, so that it is one
        # closed piece; a lone unknot keeps the event-free special case
        has_event = np.zeros(n_comp, dtype=bool)
        has_event[segs.component[c.over]] = True
        has_event[segs.component[c.under]] = True
        lonely = np.flatnonzero(~has_event) if n_comp > 1 or C else np.zeros(0, np.int64)
        self.lonely_components = lonely
        L = len(lonely)
        seg = np.concatenate([c.over, c.under, segs.first[lonely]])
        par = np.concatenate([c.t_over, c.t_under, np.zeros(L)])
        order = np.lexsort((par, seg))
        self.ev_seg, self.ev_t = seg[order], par[order]
        self.ev_cross = np.concatenate([np.arange(C), np.arange(C), np.full(L, -1)])[order]
        self.ev_over = (order < C)
        self.ev_key = self.ev_seg + self.ev_t
        comp = segs.component[self.ev_seg]
        self.ev_first = np.searchsorted(comp, np.arange(n_comp + 1))
        E = len(seg)
        idx = np.arange(E)
        lo, hi = self.ev_first[comp], self.ev_first[comp + 1]
        self.ev_next = np.where(idx + 1 < hi, idx + 1, lo)
        self.ev_prev = np.where(idx - 1 >= lo, idx - 1, hi - 1)
        where = np.empty(E, dtype=np.int64)
        where[order] = idx
        self.event_of_over, self.event_of_under = where[:C], where[C:2 * C]
        self.n_pieces = max(E, 1)  # piece p starts at event p (one closed piece if E == 0)
        self.part_of_component = _parts(n_comp, segs.component[c.over],
                                        segs.component[c.under])
        self.n_parts = int(self.part_of_component.max()) + 1

    def piece_at(self, seg: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Return the piece containing parameter ``t`` of global segment ``seg`` (vectorized)."""
        if len(self.ev_key) == 0:
            return np.zeros(len(seg), dtype=np.int64)
        idx = np.searchsorted(self.ev_key, seg + t, "right") - 1
        comp = self.segs.component[seg]
        lo, hi = self.ev_first[comp], self.ev_first[comp + 1]
        return np.where(idx < lo, hi - 1, idx)

    # -- faces ---------------------------------------------------------------------
    def _build_faces(self, direction) -> None:
        C = len(self.crossings)
        if len(self.ev_key) == 0:  # one component, no crossing: inside and outside
            area = self.piece_area(0)
            inside_left = area > 0
            self.left_face = np.array([1 if inside_left else 0])
            self.right_face = np.array([0 if inside_left else 1])
            self.n_faces = 2
            self.quadrants = np.zeros((0, 4), dtype=np.int64)
            self.rays = np.zeros((0, 4), dtype=np.int64)
            return
        self.rays = rays = crossing_rays(self)
        H = 2 * self.n_pieces
        origin = np.full(H, -1, dtype=np.int64)
        position = np.zeros(H, dtype=np.int64)
        origin[rays.ravel()] = np.repeat(np.arange(C), 4)
        position[rays.ravel()] = np.tile(np.arange(4), C)
        twin = np.arange(H) ^ 1
        # a lone component's piece is a loop through its marker: each of its half-edges
        # follows itself round its face
        nxt = np.arange(H)
        at_crossing = np.flatnonzero(origin[twin] >= 0)
        tw = twin[at_crossing]
        nxt[at_crossing] = rays[origin[tw], (position[tw] - 1) % 4]
        piece_area = np.array([self.piece_area(p) for p in range(H // 2)])
        k = self.n_parts
        # Euler's formula with k parts, the unbounded face traced once per part
        face, n_found = trace_faces(nxt, piece_area, C + 2 * k, "the diagram", direction,
                                    n_parts=k)
        self.half_face, self.next_half = face, nxt
        self.left_face, self.right_face = face[0::2], face[1::2]
        self.n_faces = n_found
        self.quadrants = face[rays]
        if k > 1:
            self._check_not_nested(direction)

    def _check_not_nested(self, direction) -> None:
        """Refuse a split diagram with a part inside a bounded region of another part.

        The Dehn presentation is the free product of the parts' presentations only when
        each part lies in the unbounded region of every other (a region with a hole is no
        disk, and its lifted surface would meet the part inside): that is checked with one
        vertex of each part against the outer boundary of every other part.
        """
        segs = self.segs
        part = self.part_of_component
        piece_part = part[segs.component[self.ev_seg]]
        outer = {}
        for h in np.flatnonzero(self.half_face == 0).tolist():
            q = int(piece_part[h >> 1])
            if q in outer:
                continue
            cycle, g = [], h
            while True:
                line = self.piece_polyline(g >> 1)[:, :2]
                cycle.append(line if g % 2 == 0 else line[::-1])
                g = int(self.next_half[g])
                if g == h:
                    break
            outer[q] = np.concatenate(cycle)
        first_comp = [int(np.argmax(part == q)) for q in range(self.n_parts)]
        for q, ring in outer.items():
            for r in range(self.n_parts):
                if r == q:
                    continue
                pt = segs.start[segs.first[first_comp[r]], :2]
                if _inside(pt, ring):
                    raise IrregularProjectionError(
                        f"split link: component {first_comp[r]} lies inside a region of "
                        f"component {first_comp[q]} in this projection (its group would not "
                        "be the free product); try another projection", direction)

    def piece_polyline(self, p: int) -> np.ndarray:
        """Return the 3-D polyline of piece ``p`` (crossing point to crossing point)."""
        segs = self.segs
        if len(self.ev_key) == 0:
            v = segs.start
            return np.vstack([v, v[:1]])
        sa, ta = self.ev_seg[p], self.ev_t[p]
        q = self.ev_next[p]
        sb, tb = self.ev_seg[q], self.ev_t[q]
        comp = segs.component[sa]
        lo, n = segs.first[comp], segs.first[comp + 1] - segs.first[comp]
        steps = (sb - sa) % n
        if steps == 0 and (tb <= ta or q == p):
            steps = n
        idx = lo + (sa - lo + 1 + np.arange(steps)) % n
        pa = segs.start[sa] + ta * (segs.end[sa] - segs.start[sa])
        pb = segs.start[sb] + tb * (segs.end[sb] - segs.start[sb])
        return np.vstack([pa, segs.start[idx], pb])

    def piece_area(self, p: int) -> float:
        """Twice-halved shoelace sum of piece ``p``'s projection (signed)."""
        xy = self.piece_polyline(p)[:, :2]
        return float(0.5 * np.sum(_cross(xy[:-1], xy[1:])))

    # -- Wirtinger arcs ----------------------------------------------------------------
    def _build_arcs(self) -> None:
        P = self.n_pieces
        arc = np.full(P, -1, dtype=np.int64)
        if len(self.ev_key) == 0:
            arc[:] = 0
            self.arc_of_piece, self.n_arcs = arc, 1
            return
        n_arcs = 0
        n_comp = len(self.segs.first) - 1
        for k in range(n_comp):   # every component has an event: the map is connected
            evs = np.arange(self.ev_first[k], self.ev_first[k + 1])
            under = evs[~self.ev_over[evs]]
            start = under[0] if len(under) else evs[0]
            rot = np.roll(evs, -(start - evs[0]))
            breaks = ~self.ev_over[rot]
            breaks[0] = True
            arc[rot] = n_arcs + np.cumsum(breaks) - 1
            n_arcs += int(breaks.sum())
        self.arc_of_piece, self.n_arcs = arc, n_arcs

    # -- point location ------------------------------------------------------------
    def _build_slabs(self) -> None:
        segs = self.segs
        S = segs.n
        brk_seg = np.concatenate([np.arange(S), self.ev_seg])
        brk_t = np.concatenate([np.zeros(S), self.ev_t])
        order = np.lexsort((brk_t, brk_seg))
        brk_seg, brk_t = brk_seg[order], brk_t[order]
        t1 = np.append(brk_t[1:], 1.0)
        t1 = np.where(np.append(brk_seg[1:] != brk_seg[:-1], True), 1.0, t1)
        a, b = segs.start[brk_seg], segs.end[brk_seg]
        p0 = a + brk_t[:, None] * (b - a)
        p1 = a + t1[:, None] * (b - a)
        piece = self.piece_at(brk_seg, 0.5 * (brk_t + t1))
        rightward = p1[:, 0] > p0[:, 0]
        self.sub_below = np.where(rightward, self.right_face[piece], self.left_face[piece])
        self.sub_p0, self.sub_p1 = p0, p1
        dx = p1[:, 0] - p0[:, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = np.where(dx != 0, 1.0 / dx, 0.0)
        self._sx0, self._sy0, self._sz0 = p0[:, 0].copy(), p0[:, 1].copy(), p0[:, 2].copy()
        self._sdy, self._sdz = (p1[:, 1] - p0[:, 1]) * inv, (p1[:, 2] - p0[:, 2]) * inv
        x0, x1 = np.minimum(p0[:, 0], p1[:, 0]), np.maximum(p0[:, 0], p1[:, 0])
        xs = np.unique(np.concatenate([x0, x1]))
        lo = np.searchsorted(xs, x0)
        hi = np.searchsorted(xs, x1)
        counts = np.maximum(hi - lo, 0)
        sub = np.repeat(np.arange(len(p0)), counts)
        slab = np.repeat(lo - np.cumsum(counts) + counts, counts) + np.arange(counts.sum())
        mid = 0.5 * (xs[slab] + xs[slab + 1])
        y_mid, _ = self._y_at(sub, mid)
        order = np.lexsort((y_mid, slab))
        sub, slab, y_mid = sub[order], slab[order], y_mid[order]
        self._order_near_ties(sub, slab, y_mid, xs)
        n_slabs = len(xs) - 1
        per = np.bincount(slab, minlength=n_slabs)
        width = max(int(per.max()) if len(per) else 0, 1)
        start = np.cumsum(per) - per
        table = np.full((n_slabs, width), -1, dtype=np.int64)
        table[slab, np.arange(len(slab)) - start[slab]] = sub
        self.slab_x, self.slab_table, self.slab_count = xs, table, per

    def _order_near_ties(self, sub: np.ndarray, slab: np.ndarray, y_mid: np.ndarray,
                         xs: np.ndarray) -> None:
        """Reorder, in place, neighbours of a slab too close at its middle to be told apart.

        Strands do not cross inside a slab, but in a sliver slab next to a crossing or an
        x-turn (3e-16 wide beside a crossing at x = -3.3e-16) the two strands leaving the
        common point differ at mid-slab by less than rounding, and sorting by ``y`` put
        them in either order: a point there got the thin face between them, and a path
        and its reverse got different words (issue 13). Such a pair is ordered by their
        slopes away from the point they share: to its right the steeper strand is above,
        to its left below.
        """
        tol = RELATIVE_TOLERANCE * self.segs.scale
        for _ in range(8):   # a few bubble passes: near ties come in pairs at a crossing
            k = np.flatnonzero((slab[1:] == slab[:-1]) & (np.abs(y_mid[1:] - y_mid[:-1]) <= tol))
            swapped = False
            for i in k.tolist():
                a, b = int(sub[i]), int(sub[i + 1])   # a is below b now
                ends_a = np.array([self.sub_p0[a, :2], self.sub_p1[a, :2]])
                ends_b = np.array([self.sub_p0[b, :2], self.sub_p1[b, :2]])
                gaps = np.linalg.norm(ends_a[:, None] - ends_b[None], axis=2)
                ia, ib = np.unravel_index(int(np.argmin(gaps)), gaps.shape)
                common_x = 0.5 * (ends_a[ia, 0] + ends_b[ib, 0])
                mid = 0.5 * (xs[slab[i]] + xs[slab[i] + 1])
                sa, sb = self._sdy[a], self._sdy[b]
                if sa == sb:
                    continue
                a_above = (sa > sb) if common_x <= mid else (sa < sb)
                if a_above:
                    sub[i], sub[i + 1] = b, a
                    swapped = True
            if not swapped:
                return

    def _y_at(self, sub: np.ndarray, x: np.ndarray, heights: bool = True):
        """Return y (and height) of sub-segments ``sub`` at abscissae ``x``."""
        dx = x - self._sx0[sub]
        y = self._sy0[sub] + dx * self._sdy[sub]
        return (y, self._sz0[sub] + dx * self._sdz[sub]) if heights else (y, None)

    def locate(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Faces of projected points and the heights of the lifted surfaces above them.

        The surface ``U_i`` over face ``i`` is the graph of the height ``F`` obtained by
        linear interpolation along the vertical chord through the point, between the
        strands directly above and below it (with vertical walls where the chord's end
        jumps to another strand). It is bounded by the face's lifted boundary, tends to
        each strand's height at the strand, and fans out over the vertical segment at
        each crossing corner, as in the paper's section 3.

        Returns
        -------
        face : ndarray of int
            0 for the unbounded face.
        height : ndarray of float
            ``F`` at the points (nan in the unbounded face).
        """
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        px, py = xy[:, 0], xy[:, 1]
        n_slabs = len(self.slab_x) - 1
        j = np.searchsorted(self.slab_x, px, "right") - 1
        inside = (j >= 0) & (j < n_slabs)
        j = np.clip(j, 0, max(n_slabs - 1, 0))
        lo = np.zeros(len(px), dtype=np.int64)
        hi = np.where(inside, self.slab_count[j], 0)
        while True:  # binary search: number of strands below the point in its slab
            active = lo < hi
            if not active.any():
                break
            mid = (lo + hi) // 2
            sub = self.slab_table[j, np.minimum(mid, self.slab_table.shape[1] - 1)]
            y, _ = self._y_at(np.maximum(sub, 0), px, heights=False)
            below = y < py
            lo = np.where(active & below, mid + 1, lo)
            hi = np.where(active & ~below, mid, hi)
        count = np.where(inside, self.slab_count[j], 0)
        has_up = inside & (lo < count)
        up = self.slab_table[j, np.minimum(lo, self.slab_table.shape[1] - 1)]
        down = self.slab_table[j, np.maximum(lo - 1, 0)]
        face = np.where(has_up, self.sub_below[np.maximum(up, 0)], 0)
        y_up, z_up = self._y_at(np.maximum(up, 0), px)
        y_dn, z_dn = self._y_at(np.maximum(down, 0), px)
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (py - y_dn) / (y_up - y_dn)
            height = np.where(face > 0, z_dn + s * (z_up - z_dn), np.nan)
        return face, height



def _parts(n_comp: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Label the parts of a link diagram: components joined by crossings (union-find)."""
    root = list(range(n_comp))

    def find(x: int) -> int:
        while root[x] != x:
            root[x] = root[root[x]]
            x = root[x]
        return x
    for x, y in set(zip(a.tolist(), b.tolist(), strict=True)):
        rx, ry = find(x), find(y)
        if rx != ry:
            root[max(rx, ry)] = min(rx, ry)
    roots = [find(x) for x in range(n_comp)]
    label = {r: i for i, r in enumerate(dict.fromkeys(roots))}
    return np.array([label[r] for r in roots], dtype=np.int64)


def _inside(p: np.ndarray, ring: np.ndarray) -> bool:
    """Even-odd test of point ``p`` against the closed polyline ``ring`` (p not on it)."""
    a, b = ring, np.roll(ring, -1, axis=0)
    straddle = (a[:, 1] > p[1]) != (b[:, 1] > p[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        x = a[:, 0] + (p[1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return bool(np.count_nonzero(straddle & (x > p[0])) % 2)
