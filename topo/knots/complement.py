"""Knot and link complements: the Dehn presentation from a diagram, and path words.

The obstacles are closed 3-D polygons thickened to tubes of radius ``radius``. A regular
projection is chosen (or given); its planar map (:class:`~topo.knots.diagram.Diagram`) gives one
generator ``u_i`` per bounded region and one relator per crossing. The surface ``U_i`` is
the lift of region ``i`` to space (bounded by the strands, joined by vertical segments at
the crossings, section 3 of the paper). A path's word lists its signed crossings of the
``U_i`` in order: ``u_i`` when it passes *upward* through ``U_i`` (towards larger height
along the viewing direction), ``u_i^-1`` downward.

Each crossing's relator is computed as the word of a small horizontal loop around the
crossing's vertical segment, by the very code that computes path words, and checked
against the combinatorial rule ``u_i1 u_i2^-1 u_i3 u_i4^-1`` (regions counterclockwise
from the one after the outgoing over-strand; the unbounded region's letter is omitted).

Examples
--------
>>> import numpy as np
>>> from topo.knots import LinkComplement
>>> from topo.knot_catalogue import trefoil
>>> K = LinkComplement.from_polygons(trefoil())
>>> K.presentation.n_generators, len(K.presentation.relators)
(4, 3)
>>> K.word([[0, 0, 5], [0, 0, -5]])          # straight down through the central region
Word([-2])

References
----------
Bhattacharya & Ghrist, *Path Homotopy Invariants*, section 3 (Dehn presentation);
Weinbaum, *The word and conjugacy problems for the knot group of any tame, prime,
alternating knot*, Proc. AMS 30 (1971) (C(4)-T(4), not Dehn completeness: see
:meth:`LinkComplement.solver`).
"""

from __future__ import annotations

import numbers
import math

import numpy as np

import fpgroups as fg
from fpgroups import Presentation, Word

from ..errors import (DerivationMismatchError, InvalidObstacleError, IrregularProjectionError,
                      NotALinkError, ObstacleCollisionError)
from ..space import SpaceBase, _as_path
from .crossings import projection_frame, segment_table
from .diagram import Diagram
from .spatial_graphs import (GraphDiagram, check_vertex_loops, edge_polylines,
                             graph_segment_table, vertex_clearance)
from .tubes import TubeIndex, close_strand_pairs, segment_distances
from .wirtinger import dehn_to_wirtinger, wirtinger_presentation
from .words3d import SegmentWords

__all__ = ["LinkComplement"]

_DEFAULT_DIRECTION = (0.0, 0.0, 1.0)


class LinkComplement(SegmentWords, SpaceBase):
    """The complement of tubes around closed polygons in R^3, with its Dehn presentation.

    Use :meth:`from_polygons`. Attributes are read-only.

    Attributes
    ----------
    presentation : Presentation
        The Dehn presentation (generators ``u1..uq``, one relator per crossing).
    components : tuple of ndarray (n_k, 3)
        The closed polygons (read-only arrays), or the edge polylines of a spatial graph.
    obstacles : tuple of ndarray (n_k, 3)
        The same: obstacle ``i`` of an :class:`~topo.errors.ObstacleCollisionError` is
        the tube around ``components[i]``.
    diagram : Diagram
    frame : ndarray (3, 3)
        Rows ``e1, e2, d``; world point ``p`` has diagram coordinates
        ``frame @ (p - origin)``.
    origin : ndarray (3,)
        The local origin of the diagram coordinates (:func:`_local_origin`): the world
        origin for curves near it, else the centre of the curves' bounding box, so that
        words do not depend on where the curves are placed.
    radius : float
    rejected : tuple of (direction, reason)
        Projection directions tried and rejected before this one.
    graph : (vertices, edges) or None
        For :meth:`from_graph`: the spatial graph (``components`` are its edges).
    dim : int
        3.
    """

    dim = 3

    def __init__(self, components, frame, diagram, radius, rejected=(), graph=None,
                 origin=None):
        self._set("components", tuple(np.array(c, dtype=float) for c in components))
        for c in self.components:
            c.setflags(write=False)
        self._set("frame", frame)
        origin = np.zeros(3) if origin is None else np.array(origin, dtype=float)
        origin.setflags(write=False)
        self._set("origin", origin)
        self._set("diagram", diagram)
        self._set("radius", _validated_radius(radius))
        self._set("rejected", tuple(rejected))
        self._set("graph", graph)
        segs = diagram.segs
        if not self.radius < segs.scale:    # 9e307 broke the tube index (fuzzer)
            raise InvalidObstacleError(f"tube radius {self.radius} too large: not below the "
                                       f"curves' size {segs.scale:.4g}")
        self._set("_tube", TubeIndex(segs.start, segs.end, radius))
        self._set("_cache", {})
        self._check_radius()
        relators = self._relators()
        names = [f"u{i}" for i in range(1, diagram.n_faces)]
        self._set("presentation", Presentation(names, relators, name="Dehn presentation"))

    @property
    def obstacles(self) -> tuple[np.ndarray, ...]:
        """The closed polygons (or graph edges) whose tubes are the obstacles."""
        return self.components

    @classmethod
    def from_polygons(cls, components, projection=None, radius: float | None = None,
                      seed: int = 0, max_tries: int = 32) -> LinkComplement:
        """Build the complement of closed polygons (one ``(n, 3)`` array per component).

        Parameters
        ----------
        components : sequence of array_like (n_k, 3)
            Vertices of each closed polygon; the closing edge is implied.
        projection : array_like (3,), optional
            Viewing direction. If given and irregular, raises with the reason. If None,
            the z-axis is tried first, then directions drawn from ``seed``; rejected
            directions and reasons are kept in :attr:`rejected`.
        radius : float, optional
            Tube radius, a finite positive number; default: 0.4 times the smallest distance
            between strands at a crossing and between any two points of the curves more
            than ``pi * radius`` apart along them, at most 2% of the curve's size.

        A split link (components falling into parts joined by no crossing) gets the free
        product of the parts' Dehn presentations, in a projection where no part is seen
        inside a region of another; a component without crossings is a free factor Z.

        Raises
        ------
        IrregularProjectionError
            No regular projection (given, or found in ``max_tries`` seeded tries).
        InvalidObstacleError
            Bad polygons; a radius that is not a finite positive number; a radius so large
            that the tubes meet (at a crossing, or anywhere two strands come within twice
            the radius: the message names the segments); curves that touch.
        """
        if isinstance(components, np.ndarray) and components.ndim == 2:
            components = [components]
        if isinstance(components, (str, bytes, dict)) or not hasattr(components, "__iter__"):
            raise InvalidObstacleError(f"components must be a sequence of (n, 3) arrays, got "
                                       f"{type(components).__name__}")
        world = []
        for k, c in enumerate(components):
            try:
                world.append(np.asarray(c, dtype=float))
            except (TypeError, ValueError):
                raise InvalidObstacleError(f"component {k} must be an (n, 3) array of "
                                           f"numbers, got {c!r:.80}") from None
        segment_table(world)  # validate shapes before trying directions

        def build(frame, d, origin):
            return Diagram(segment_table([(c - origin) @ frame.T for c in world]), d)
        return cls._from_builder(world, build, projection, radius, seed, max_tries)

    @classmethod
    def from_graph(cls, vertices, edges, projection=None, radius: float | None = None,
                   seed: int = 0, max_tries: int = 32) -> LinkComplement:
        """Build the complement of a spatial graph (e.g. a genus-2 handlebody's skeleton).

        Parameters
        ----------
        vertices : array_like (V, 3)
        edges : sequence of ``(i, j)`` or ``(i, j, waypoints)``
            0-based vertex indices, ``waypoints`` an ``(m, 3)`` array of interior points
            (a loop edge ``(i, i, ...)`` needs at least two).
        projection, radius, seed, max_tries
            As in :meth:`from_polygons`.

        The Dehn presentation has one generator per bounded region of the projected graph
        and one relator per crossing; each graph vertex's loop word is checked to be
        freely trivial (:mod:`topo.knots.spatial_graphs`). ``components`` holds the edge
        polylines and ``graph`` is ``(vertices, edges)``.

        Raises
        ------
        IrregularProjectionError
            No regular projection (given, or found in ``max_tries`` seeded tries).
        InvalidObstacleError
            Bad vertices or edges (the message names them), or a tube radius that leaves
            no room at a crossing or a graph vertex.

        Examples
        --------
        >>> import fpgroups as fg
        >>> from topo import knot_catalogue as kc
        >>> H = LinkComplement.from_graph(*kc.theta_graph())
        >>> fg.abelian_invariants(H.presentation)
        (0, 0)
        """
        world = edge_polylines(vertices, edges)  # validates

        def build(frame, d, origin):
            local = [(e[0], e[1], np.asarray(e[2], dtype=float).reshape(-1, 3) - origin)
                     if len(e) == 3 else e for e in edges]
            return GraphDiagram(graph_segment_table(np.asarray(vertices, dtype=float) - origin,
                                                    local, frame), d)
        K = cls._from_builder(world, build, projection, radius, seed, max_tries,
                              graph=(np.array(vertices, dtype=float), tuple(edges)))
        return K

    @classmethod
    def _from_builder(cls, world, build, projection, radius, seed, max_tries, graph=None):
        if radius is not None:
            radius = _validated_radius(radius)
        if projection is not None:
            projection_frame(projection)   # a typed error for what is not a 3-vector
            directions = [np.asarray(projection, dtype=float).reshape(3)]
        else:
            rng = np.random.default_rng(seed)
            directions = [np.array(_DEFAULT_DIRECTION)] + \
                [rng.normal(size=3) for _ in range(max_tries - 1)]
        rejected = []
        origin = _local_origin(world)
        for d in directions:
            frame = projection_frame(d)
            try:
                diagram = build(frame, d, origin)
            except IrregularProjectionError as e:
                if projection is not None:
                    raise
                rejected.append((d / np.linalg.norm(d), e.reason))
                continue
            r = radius if radius is not None else _default_radius(diagram)
            return cls(world, frame, diagram, r, rejected, graph, origin)
        raise IrregularProjectionError(
            f"no regular projection in {len(directions)} seeded tries; last reason: "
            f"{rejected[-1][1]}", directions[-1])

    # -- the presentation -----------------------------------------------------------
    def combinatorial_relators(self) -> tuple[Word, ...]:
        """Return the relators ``u_i1 u_i2^-1 u_i3 u_i4^-1`` read off the planar map."""
        signs = np.array([1, -1, 1, -1])
        out = []
        for quad in self.diagram.quadrants:
            out.append(Word([int(s * f) for s, f in zip(signs, quad, strict=True) if f != 0]))
        return tuple(out)

    def crossing_loop(self, c: int, n: int = 8) -> np.ndarray:
        """Return a small closed horizontal loop around crossing ``c``'s vertical segment (world).

        Counterclockwise seen from the viewing direction, at mid height between the two
        strands, with radius a quarter of the distance to any other strand or vertex.
        """
        D = self.diagram
        segs, cr = D.segs, D.crossings
        p = cr.point[c]
        a, b = segs.start[:, :2], segs.end[:, :2]
        ab = b - a
        t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0, 1)
        dist = np.linalg.norm(a + t[:, None] * ab - p, axis=1)
        own = [cr.over[c], cr.under[c]]
        dist[own] = np.inf
        ends = np.linalg.norm(np.r_[a[own], b[own]] - p, axis=1)
        others = np.linalg.norm(np.delete(cr.point, c, axis=0) - p, axis=1)
        rho = 0.25 * min(dist.min(), ends.min(), others.min() if len(others) else np.inf)
        # The loop passes under the over-strand and over the under-strand where it meets
        # them in projection, rho away from the crossing: a strand climbing more than half
        # the gap over rho would put the loop on its wrong side (issue 13, item 7). Size
        # rho by the steeper strand's slope so each stays within a quarter of the gap.
        dz = np.abs(segs.end[own, 2] - segs.start[own, 2])
        slope = float(np.max(dz / np.linalg.norm(ab[own], axis=1)))
        gap = cr.height_over[c] - cr.height_under[c]
        if slope > 0:
            rho = min(rho, 0.25 * gap / slope)
        angles = 0.3 + 2 * np.pi * np.arange(n + 1) / n
        h = 0.5 * (cr.height_over[c] + cr.height_under[c])
        loop = np.c_[p[0] + rho * np.cos(angles), p[1] + rho * np.sin(angles),
                     np.full(n + 1, h)]
        return loop @ self.frame + self.origin  # back to world coordinates

    def _relators(self) -> list[Word]:
        if self.graph is not None:
            check_vertex_loops(self)
        rules = self.combinatorial_relators()
        for c, rule in enumerate(rules):
            loop = self.crossing_loop(c)
            got = self._raw_word(loop)
            if got.cyclically_reduce() not in set(rule.cyclic_permutations()):
                raise DerivationMismatchError(  # the two derivations must agree
                    f"crossing {c}: the loop word {list(got)} is not a cyclic permutation of "
                    f"the rule's relator {list(rule)}")
        return list(rules)

    def wirtinger(self) -> Presentation:
        """Return the Wirtinger presentation of the same diagram (one generator per arc).

        Raises
        ------
        NotALinkError
            For a spatial graph (not implemented there).
        """
        self._links_only("the Wirtinger presentation")
        if "wirtinger" not in self._cache:
            self._cache["wirtinger"] = wirtinger_presentation(self.diagram)
        return self._cache["wirtinger"]

    def wirtinger_components(self) -> list[int]:
        """Return the component (0-based) each Wirtinger generator is a meridian of."""
        D = self.diagram
        comp = [0] * D.n_arcs
        for p in range(D.n_pieces):
            seg = D.ev_seg[p] if len(D.ev_key) else 0
            comp[int(D.arc_of_piece[p])] = int(D.segs.component[seg])
        return comp

    def dehn_to_wirtinger(self):
        """Return the isomorphism Dehn -> Wirtinger, with explicit proofs (``verify()`` passes).

        Raises
        ------
        NotALinkError
            For a spatial graph.
        """
        return dehn_to_wirtinger(self.diagram, self.presentation, self.wirtinger())

    def is_alternating(self) -> bool:
        """Return True when every component alternates over, under, over, ... at its crossings.

        Raises
        ------
        NotALinkError
            For a spatial graph.
        """
        self._links_only("is_alternating")
        D = self.diagram
        if D.n_crossings == 0:
            return True
        return bool(np.all(D.ev_over != D.ev_over[D.ev_next]))

    def _links_only(self, what: str) -> None:
        if self.graph is not None:
            raise NotALinkError(f"{what} is implemented for links, not spatial graphs")

    def solver(self, budget: float = 2.0):
        """Return a word-problem solver for the Dehn presentation: the front door's best method.

        This is :func:`fpgroups.word_problem`: Knuth-Bendix through the tracked Tietze
        isomorphism (``complete=True, canonical=True`` when a confluent system is found),
        otherwise Dehn's algorithm with ``complete=None`` and an
        :class:`~fpgroups.IncompleteSolverWarning`.

        Dehn's algorithm is never certified complete here: a group has a presentation on
        which it is complete iff the group is word-hyperbolic, and the group of a
        nontrivial knot contains Z^2 (its peripheral subgroup). :meth:`weinbaum_c4_t4`
        (C(4)-T(4) small cancellation) gives a solvable word problem, not Dehn
        completeness; :func:`fpgroups.check_dehn` finds a proven counterexample on the
        trefoil's presentation.

        Examples
        --------
        >>> from topo.knot_catalogue import trefoil
        >>> s = LinkComplement.from_polygons(trefoil()).solver()
        >>> s.method, s.complete, s.canonical
        ('knuth-bendix', True, True)
        """
        return fg.word_problem(self.presentation, budget=budget)

    def weinbaum_c4_t4(self) -> bool:
        """Return whether Weinbaum's C(4)-T(4) theorem applies to this diagram (information only).

        True for a reduced, prime, alternating knot diagram (one component, alternating,
        no nugatory crossing, and no two faces sharing more than one piece of boundary).
        Weinbaum (1971) proved that the Dehn presentation of such a diagram (in his
        normalization) satisfies the C(4)-T(4) small cancellation conditions, which give
        algorithms for the word and conjugacy problems. It does NOT make Dehn's metric
        algorithm complete (no presentation of a group containing Z^2 is Dehn-complete),
        so :meth:`solver` never uses it as a certificate.

        Examples
        --------
        >>> from topo import knot_catalogue as kc
        >>> LinkComplement.from_polygons(kc.trefoil()).weinbaum_c4_t4()
        True
        >>> LinkComplement.from_polygons(kc.torus_knot(3, 4)).weinbaum_c4_t4()
        False
        """
        D = self.diagram
        if self.graph is not None or len(D.segs.first) != 2 or D.n_crossings == 0 or \
                not self.is_alternating():
            return False
        quads = D.quadrants
        if np.any(quads[:, 0] == quads[:, 2]) or np.any(quads[:, 1] == quads[:, 3]):
            return False  # nugatory crossing
        # diagrammatic primality: two faces share at most one piece of boundary
        pairs = np.sort(np.c_[D.left_face, D.right_face], axis=1)
        return len(np.unique(pairs, axis=0)) == len(pairs)

    #: Former name of :meth:`weinbaum_c4_t4` (information only, never a certificate).
    weinbaum_applies = weinbaum_c4_t4

    # -- geometry --------------------------------------------------------------------
    def _check_radius(self) -> None:
        D = self.diagram
        cr, segs = D.crossings, D.segs
        if len(cr):
            gap = segment_distances(segs.start[cr.over], segs.end[cr.over],
                                    segs.start[cr.under], segs.end[cr.under])
            if np.any(gap <= 2 * self.radius):
                c = int(np.argmin(gap))
                raise InvalidObstacleError(f"tube radius {self.radius} too large: the strands "
                                           f"at crossing {c} are only {gap[c]:.4g} apart")
        # anywhere else: strands within 2 r that are far apart along the curves (issue 13)
        i, j, d, _ = close_strand_pairs(segs, 2 * self.radius, np.pi * self.radius)
        if len(d):
            k = int(np.argmin(d))
            raise InvalidObstacleError(
                f"tube radius {self.radius} too large: the tubes overlap, segments {int(i[k])} "
                f"and {int(j[k])} (0-based, all components in order) are only {d[k]:.4g} "
                "apart")

    def free_points(self, points) -> np.ndarray:
        """Return True for points outside every tube (distance > radius from the curves)."""
        p = self._to_frame(points)
        return self._tube.free_points(p)

    def free_segments(self, starts, ends) -> np.ndarray:
        """Return True for straight segments that stay outside every tube."""
        s = self._to_frame(starts)
        e = self._to_frame(ends)
        return self._tube.free_segments(s, e)

    def word(self, path) -> Word:
        """Return the h-signature of a polyline ``(T, 3)``: its signed crossings of the ``U_i``.

        Raises
        ------
        ObstacleCollisionError
            If a segment of the path enters a tube (names the first such segment, and the
            component whose tube is nearest).
        InvalidPathError
            If the path is not a non-empty ``(T, 3)`` array of finite numbers.
        """
        return super().word(path)

    def _first_collision(self, starts, ends):
        ok = self.free_segments(starts, ends)
        if ok.all():
            return None
        k = int(np.argmin(ok))
        return k, int(self._nearest_component(starts[k], ends[k]))

    def _collision_error(self, starts, ends, segment, obstacle, single_point=False):
        if single_point:
            return ObstacleCollisionError("the path's only point is inside a tube", 0, obstacle)
        return ObstacleCollisionError(
            f"segment {segment} of the path enters the tube of radius {self.radius}",
            segment=segment, obstacle=obstacle)

    def _nearest_component(self, a, b) -> int:
        segs = self.diagram.segs
        a, b = self._to_frame(a)[0], self._to_frame(b)[0]
        d = segment_distances(np.tile(a, (segs.n, 1)), np.tile(b, (segs.n, 1)),
                              segs.start, segs.end)
        return segs.component[int(np.argmin(d))]

    def _raw_word(self, path) -> Word:
        """Return the word without the collision check (loops built next to the strands)."""
        path = _as_path(path, (3,))
        if len(path) < 2:
            return Word()
        offsets, letters = self.segment_words(path[:-1], path[1:])
        return Word(letters)

    def __repr__(self) -> str:
        D = self.diagram
        return (f"<LinkComplement: {len(self.components)} component(s), {D.n_crossings} "
                f"crossings, {self.presentation.n_generators} generators, radius "
                f"{self.radius:.3g}>")


def _local_origin(world) -> np.ndarray:
    """Return the origin of the diagram coordinates for curves ``world`` (item 4 of issue 13).

    Lengths, areas and tolerances are computed from coordinates relative to it, so a curve
    far from the world origin (offset 1e9 with size 1) loses no precision to cancellation.
    It is the world origin itself when the curves' bounding box centre is within the box's
    diameter of it (absolute coordinates then lose at most a bit), else that centre.
    """
    pts = np.concatenate([np.asarray(c, dtype=float).reshape(-1, 3) for c in world])
    lo, hi = pts.min(0), pts.max(0)
    centre = 0.5 * lo + 0.5 * hi
    if np.linalg.norm(centre) <= np.linalg.norm(hi - lo):
        return np.zeros(3)
    return centre


def _default_radius(diagram: Diagram) -> float:
    cr, segs = diagram.crossings, diagram.segs
    size = 0.02 * segs.scale
    if segs.node_start is not None:   # spatial graph: room for the loops at the vertices
        size = min(size, 0.2 * vertex_clearance(segs))
    r = float(size)
    if len(cr):
        gap = segment_distances(segs.start[cr.over], segs.end[cr.over],
                                segs.start[cr.under], segs.end[cr.under])
        r = float(min(r, 0.4 * gap.min()))
    # the whole self-distance (issue 13, item 3): the largest r <= size such that no two
    # points more than pi r apart along the curves are within 2.5 r of each other
    for _ in range(20):
        lower = _below_forbidden(r, *close_strand_pairs(segs, 2.5 * r, np.pi * r))
        if lower == r:
            return r
        r = lower
    # slow convergence (a bend tighter than the tube): every pair at once, then r is exact
    return _below_forbidden(r, *close_strand_pairs(segs, 2.5 * r, 0.0, np.pi / 2.5))


def _below_forbidden(r: float, i, j, d, arc) -> float:
    """Return the largest radius ``<= r`` that no pair forbids.

    A pair at distance ``d``, ``arc`` apart along the curves, forbids radii in
    ``[d / 2.5, arc / pi)``.

    Raises
    ------
    InvalidObstacleError
        If two strands far apart along the curves meet (no radius is left).
    """
    lo, hi = d / 2.5, arc / np.pi
    order = np.argsort(-hi, kind="stable")
    for lo_k, hi_k in zip(lo[order], hi[order], strict=True):  # by upper end, descending
        if hi_k <= r:
            break     # no later interval reaches r either
        if lo_k <= r:
            r = float(lo_k) * (1 - 1e-9)
    if not r > 0:
        k = int(np.argmin(d))
        raise InvalidObstacleError(f"the curves touch: segments {int(i[k])} and {int(j[k])} "
                                   "(0-based, all components in order) meet")
    return r


def _validated_radius(radius) -> float:
    """Return ``radius`` as a float, or raise if it is not a finite positive real number."""
    if isinstance(radius, bool) or not isinstance(radius, numbers.Real):
        raise InvalidObstacleError(f"radius must be a finite positive number, got {radius!r}")
    r = float(radius)
    if not (math.isfinite(r) and r > 0):
        raise InvalidObstacleError(f"radius must be a finite positive number, got {radius!r}")
    return r

