"""Diagrams of spatial graphs: the planar map of a projected graph with crossings.

A spatial graph is given by vertices in R^3 and edges (straight, or polylines through
waypoints). Its projection is a planar map whose nodes are the crossings (degree 4) and
the graph's vertices (any degree); the pieces are the parts of the edges between nodes.
:class:`GraphDiagram` builds that map with the same half-edge structure as
:class:`~topo.knots.diagram.Diagram` (faces on the left, the unbounded face found by its
negative area), so the Dehn presentation, the lifted surfaces ``U_i`` and the path words
of :class:`~topo.knots.complement.LinkComplement` work unchanged: one generator per bounded region,
one relator per crossing.

At a graph vertex the surfaces of the regions around it meet only at the vertex, inside
the obstacle: there is no codimension-2 intersection in the complement, hence no
relator. :func:`vertex_loop` makes that a checked fact: the
word of a loop on a small sphere around the vertex that encircles all its edges (the
Wirtinger vertex relation, product of the edge meridians) is computed by the path-word
code and must be freely trivial. Euler's formula agrees: with V trivalent vertices and C
crossings there are ``C + V/2 + 1`` bounded regions and C relators, deficiency
``V/2 + 1`` (2 for a genus-2 handlebody, whose exterior has Euler characteristic -1).

Examples
--------
>>> import numpy as np
>>> V = np.array([[-1, 0, 0], [1, 0, 0.]])
>>> E = [(0, 1, [[0, 1, 0.1]]), (0, 1, [[0, 0.05, -0.1]]), (0, 1, [[0, -1, 0.]])]
>>> segs = graph_segment_table(V, E)
>>> D = GraphDiagram(segs)
>>> D.n_crossings, D.n_faces          # a planar theta graph: two bounded regions
(0, 3)
"""

from __future__ import annotations

import numpy as np

from ..errors import (DerivationMismatchError, InvalidObstacleError,
                      IrregularProjectionError)
from ._faces import crossing_rays, trace_faces
from .crossings import _MIN_SINE, SegmentTable, _cross, check_regular, find_crossings
from .diagram import Diagram
from .tubes import point_segment_distances

__all__ = ["graph_segment_table", "edge_polylines", "GraphDiagram", "vertex_loop",
           "check_vertex_loops", "vertex_clearance"]


def edge_polylines(vertices, edges) -> list[np.ndarray]:
    """Return the polyline ``(m, 3)`` of every edge, from its first vertex to its second.

    Parameters
    ----------
    vertices : array_like (V, 3)
    edges : sequence of ``(i, j)`` or ``(i, j, waypoints)``
        0-based vertex indices; ``waypoints`` is an ``(m, 3)`` array of interior points.

    Raises
    ------
    InvalidObstacleError
        Bad shapes, an index out of range (named), a loop edge with fewer than two
        waypoints, or two consecutive equal points.
    """
    V = np.asarray(vertices, dtype=float)
    if V.ndim != 2 or V.shape[1] != 3 or len(V) < 1 or not np.all(np.isfinite(V)):
        raise InvalidObstacleError(f"vertices must be a finite (V, 3) array, got shape {V.shape}")
    if len(edges) == 0:
        raise InvalidObstacleError("a spatial graph needs at least one edge")
    out = []
    for k, e in enumerate(edges):
        if len(e) not in (2, 3):
            raise InvalidObstacleError(f"edge {k} must be (i, j) or (i, j, waypoints), got {e!r}")
        i, j = int(e[0]), int(e[1])
        for v in (i, j):
            if not 0 <= v < len(V):
                raise InvalidObstacleError(f"edge {k} names vertex {v}; vertices are "
                                           f"0..{len(V) - 1}")
        way = np.asarray(e[2], dtype=float).reshape(-1, 3) if len(e) == 3 else np.zeros((0, 3))
        if not np.all(np.isfinite(way)):
            raise InvalidObstacleError(f"edge {k} has a non-finite waypoint")
        if i == j and len(way) < 2:
            raise InvalidObstacleError(f"edge {k} is a loop at vertex {i}: it needs at least two "
                                       "waypoints")
        line = np.vstack([V[i], way, V[j]])
        if np.any(np.linalg.norm(np.diff(line, axis=0), axis=1) == 0):
            raise InvalidObstacleError(f"edge {k} repeats a point (consecutive equal points)")
        out.append(line)
    return out


def graph_segment_table(vertices, edges, frame=None) -> SegmentTable:
    """Return the segment table of a spatial graph (one component per edge, open chains).

    ``frame`` (3x3) rotates into the projection frame first (default: identity).
    """
    lines = edge_polylines(vertices, edges)
    if frame is not None:
        lines = [line @ np.asarray(frame).T for line in lines]
    starts = np.concatenate([line[:-1] for line in lines])
    ends = np.concatenate([line[1:] for line in lines])
    counts = np.array([len(line) - 1 for line in lines])
    first = np.r_[0, np.cumsum(counts)]
    comp = np.repeat(np.arange(len(lines)), counts)
    idx = np.arange(first[-1])
    last = first[1:] - 1
    nxt = np.where(idx + 1 < first[comp + 1], idx + 1, -1)
    prv = np.where(idx > first[comp], idx - 1, -1)
    node_start = np.full(len(idx), -1)
    node_end = np.full(len(idx), -1)
    node_start[first[:-1]] = [int(e[0]) for e in edges]
    node_end[last] = [int(e[1]) for e in edges]
    return SegmentTable(starts, ends, comp, nxt, prv, first, node_start, node_end)


class GraphDiagram(Diagram):
    """The planar map of a projected spatial graph (see the module text).

    Attributes are those of :class:`~topo.knots.diagram.Diagram` (``left_face``,
    ``right_face``, ``quadrants``, ``locate``, ...), plus ``piece_nodes`` (start and end
    node of each piece: crossings ``0..C-1``, graph vertex ``v`` as node ``C + v``).
    There are no Wirtinger arcs (``arc_of_piece`` is None).

    Raises
    ------
    IrregularProjectionError
        If the projection is not regular (including two edges leaving a vertex in the
        same projected direction) or the projected graph is not connected.
    """

    def __init__(self, segs: SegmentTable, direction=None):
        if segs.node_start is None:
            raise InvalidObstacleError("GraphDiagram needs a graph segment table "
                                       "(graph_segment_table)")
        check_regular(segs, direction)
        self.segs = segs
        self.crossings = find_crossings(segs, direction)
        self.n_crossings = len(self.crossings)
        self._build_events()
        self._build_faces(direction)
        self.arc_of_piece, self.n_arcs = None, 0
        self._build_slabs()

    def _build_events(self) -> None:
        c, segs = self.crossings, self.segs
        C, K = len(c), len(segs.first) - 1
        seg = np.concatenate([c.over, c.under, segs.first[:-1]])
        par = np.concatenate([c.t_over, c.t_under, np.zeros(K)])
        kind = np.r_[np.ones(2 * C), np.zeros(K)]  # an edge's start marker sorts first
        order = np.lexsort((kind, par, seg))
        self.ev_seg, self.ev_t = seg[order], par[order]
        self.ev_cross = np.r_[np.arange(C), np.arange(C), np.full(K, -1)][order]
        self.ev_over = order < C
        self.ev_key = self.ev_seg + self.ev_t
        comp = segs.component[self.ev_seg]
        self.ev_first = np.searchsorted(comp, np.arange(K + 1))
        E = len(seg)
        idx = np.arange(E)
        lo, hi = self.ev_first[comp], self.ev_first[comp + 1]
        self.ev_next = np.where(idx + 1 < hi, idx + 1, -1)
        self.ev_prev = np.where(idx - 1 >= lo, idx - 1, -1)
        where = np.empty(E, dtype=np.int64)
        where[order] = idx
        self.event_of_over, self.event_of_under = where[:C], where[C:2 * C]
        self.n_pieces = E
        last_seg = segs.first[1:] - 1
        start = np.where(self.ev_cross >= 0, self.ev_cross, C + segs.node_start[self.ev_seg])
        nx = np.maximum(self.ev_next, 0)
        end = np.where(self.ev_next >= 0, self.ev_cross[nx], C + segs.node_end[last_seg[comp]])
        self.piece_nodes = np.c_[start, end]

    def piece_polyline(self, p: int) -> np.ndarray:
        """Return the 3-D polyline of piece ``p`` (node to node, in the edge's direction)."""
        segs = self.segs
        sa, ta = int(self.ev_seg[p]), float(self.ev_t[p])
        q = int(self.ev_next[p])
        k = int(segs.component[sa])
        if q >= 0:
            sb, tb = int(self.ev_seg[q]), float(self.ev_t[q])
            pb = segs.start[sb] + tb * (segs.end[sb] - segs.start[sb])
        else:
            sb = int(segs.first[k + 1]) - 1
            pb = segs.end[sb]
        pa = segs.start[sa] + ta * (segs.end[sa] - segs.start[sa])
        return np.vstack([pa, segs.start[sa + 1:sb + 1], pb])

    def _build_faces(self, direction) -> None:
        C, P = len(self.crossings), self.n_pieces
        H = 2 * P
        lines = [self.piece_polyline(p) for p in range(P)]
        origin = self.piece_nodes.T.ravel(order="F")  # 2p: start node, 2p+1: end node
        heading = np.empty((H, 2))
        for p, line in enumerate(lines):
            heading[2 * p] = line[1, :2] - line[0, :2]
            heading[2 * p + 1] = line[-2, :2] - line[-1, :2]
        # crossings keep the link convention (rays from the outgoing over-strand)
        self.rays = crossing_rays(self)
        ring = {n: list(self.rays[n]) for n in range(C)}
        for h in np.flatnonzero(origin >= C):   # graph vertices: sort by angle
            ring.setdefault(int(origin[h]), []).append(int(h))
        for n in range(C, int(origin.max()) + 1 if H else C):
            if n not in ring:
                continue
            hs = ring[n]
            ang = np.arctan2(heading[hs, 1], heading[hs, 0])
            ring[n] = [hs[i] for i in np.argsort(ang, kind="stable")]
            self._check_vertex_directions(n - C, heading[ring[n]], direction)
        nxt = np.empty(H, dtype=np.int64)
        for _n, hs in ring.items():
            for pos, h in enumerate(hs):   # arriving along twin(h): turn to the ray before h
                nxt[h ^ 1] = hs[(pos - 1) % len(hs)]
        piece_area = np.array([0.5 * np.sum(_cross(ln[:-1, :2], ln[1:, :2])) for ln in lines])
        expected = P - len(ring) + 2  # Euler's formula for a connected plane graph
        face, n_found = trace_faces(nxt, piece_area, expected, "the projected graph",
                                    direction)
        self.half_face, self.next_half = face, nxt
        self.left_face, self.right_face = face[0::2], face[1::2]
        self.n_faces = n_found
        self.quadrants = face[self.rays]
        self.vertex_rays = {n - C: hs for n, hs in ring.items() if n >= C}

    def _check_vertex_directions(self, v: int, heading: np.ndarray, direction) -> None:
        """Edges leaving a vertex must leave in different projected directions."""
        k = len(heading)
        for a in range(k):
            u, w = heading[a], heading[(a + 1) % k]
            if k > 1 and abs(_cross(u, w)) <= _MIN_SINE * np.linalg.norm(u) * \
                    np.linalg.norm(w) and np.dot(u, w) > 0:
                raise IrregularProjectionError(
                    f"two edges leave graph vertex {v} in the same projected direction",
                    direction)


def vertex_loop(space, v: int, n: int = 24) -> np.ndarray:
    """Return a loop around graph vertex ``v`` that encircles all the edges at ``v``.

    The loop (world coordinates) lies on a small sphere around ``v`` and is contractible
    through the cap it bounds. The sphere's radius is 0.45 times the distance from the
    vertex to anything not incident to it (and to the first bend of its edges); the loop is
    a circle around the direction farthest from all edge directions, as wide as the tube
    allows.

    Raises
    ------
    InvalidObstacleError
        If the tube radius leaves no room for such a loop.
    """
    D, r = space.diagram, space.radius
    segs = D.segs
    hs = D.vertex_rays[v]
    lines = []
    for h in hs:
        line = D.piece_polyline(h >> 1)
        lines.append(line[::-1] if h % 2 else line)
    center = lines[0][0]
    dist_all = point_segment_distances(np.tile(center, (segs.n, 1)), segs.start, segs.end)
    end_dist = np.linalg.norm(segs.end - center, axis=1)
    start_dist = np.linalg.norm(segs.start - center, axis=1)
    rho = 10 * r
    for _ in range(30):  # shrink until only the edges' first runs come near the sphere
        near = np.zeros(segs.n, dtype=bool)
        for h in hs:
            forward = h % 2 == 0
            k = int(D.ev_seg[h >> 1]) if forward else \
                int(segs.first[segs.component[D.ev_seg[h >> 1]] + 1] - 1)
            extra = 1                      # the run, and one segment past the exit
            while k >= 0 and not near[k]:
                near[k] = True
                if (end_dist[k] if forward else start_dist[k]) >= rho:
                    if extra == 0:
                        break
                    extra -= 1
                k = int(segs.next[k] if forward else segs.prev[k])
        far = dist_all[~near].min() if (~near).any() else np.inf
        if far >= rho + 1.5 * r:
            break
        rho = 0.8 * rho
    if rho <= 1.1 * r:
        raise InvalidObstacleError(f"tube radius {r} too large at graph vertex {v}: no room for "
                                   f"its vertex loop (sphere radius {rho:.3g})")
    exits = []   # where each edge leaves the sphere, and every own point inside it
    for ln in lines:
        dist = np.linalg.norm(ln - center, axis=1)
        k = int(np.argmax(dist >= rho))
        t = (rho - dist[k - 1]) / (dist[k] - dist[k - 1])
        inside = ln[k:][dist[k:] < rho]     # the edge may come back into the ball
        exits += list(ln[1:k] - center) + [ln[k - 1] + t * (ln[k] - ln[k - 1]) - center] + \
            list(inside[np.linalg.norm(inside - center, axis=1) > 0] - center)
    exits = np.array([e / np.linalg.norm(e) for e in exits])
    # direction on the sphere farthest from every exit (Fibonacci sampling, seeded-free)
    k = np.arange(400) + 0.5
    phi, z = np.pi * (1 + 5 ** 0.5) * k, 1 - 2 * k / 400
    cand = np.c_[np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z]
    ang = np.arccos(np.clip(cand @ exits.T, -1, 1)).min(axis=1)
    w = cand[int(np.argmax(ang))]
    alpha = ang.max() - 2.0 * np.arcsin(min(1.0, r / rho))
    if alpha <= 0:
        raise InvalidObstacleError(f"tube radius {r} too large at graph vertex {v}: its edges "
                                   "leave no free cap for the vertex loop")
    e1 = np.cross(w, [0.31, 0.57, 0.76])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(w, e1)
    t = 2 * np.pi * np.arange(n + 1) / n
    ring = np.cos(alpha) * w + np.sin(alpha) * (np.cos(t)[:, None] * e1 +
                                                 np.sin(t)[:, None] * e2)
    return (center + rho * ring) @ space.frame + space.origin


def vertex_clearance(segs: SegmentTable) -> float:
    """Return the smallest distance from a graph vertex to an edge not incident to it."""
    best = np.inf
    for v in np.unique(segs.node_start[segs.node_start >= 0]):
        at = (segs.node_start == v) | (segs.node_end == v)
        others = np.flatnonzero(~np.isin(segs.component, np.unique(segs.component[at])))
        if len(others):
            p = segs.start[np.argmax(segs.node_start == v)]
            best = min(best, point_segment_distances(np.tile(p, (len(others), 1)),
                                                     segs.start[others],
                                                     segs.end[others]).min())
    return float(best)


def check_vertex_loops(space) -> None:
    """Check that every vertex loop's word is freely trivial.

    There is no relator at a graph vertex; see the module text.

    Raises
    ------
    InvalidObstacleError
        If a vertex loop meets the tube (the radius is too large there).
    DerivationMismatchError
        If a vertex loop's word is not freely trivial (inconsistent surfaces).
    """
    for v in sorted(space.diagram.vertex_rays):
        loop = vertex_loop(space, v)
        if not space.free_segments(loop[:-1], loop[1:]).all():
            raise InvalidObstacleError(f"the loop around graph vertex {v} meets the tube")
        w = space._raw_word(loop)
        if len(w):
            raise DerivationMismatchError(f"graph vertex {v}: its loop word {list(w)} is not "
                                          "freely trivial (inconsistent surfaces at the vertex)")
