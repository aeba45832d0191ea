"""The plane minus obstacles: one ray per obstacle, the free group, and path words.

Section 2.2 of the paper: put a representative point inside each obstacle, draw
non-intersecting rays from them (parallel by default), and write ``u_i`` each time a
path crosses ray i from its right to its left (``u_i^-1`` for left to right). The word is
a complete homotopy invariant for paths with fixed end points; ``pi_1`` is free on one
generator per obstacle.

Examples
--------
>>> from topo import PlanarSpace
>>> space = PlanarSpace(disks=[((0.0, 0.0), 1.0), ((4.0, 0.0), 1.0)])
>>> space.presentation.generators
('u1', 'u2')
>>> loop = [[2, -2], [2, 2], [-2, 2], [-2, -2], [2, -2]]   # counterclockwise round obstacle 1
>>> space.presentation.format(space.word(loop))
'u1'
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fpgroups import Presentation, Word

from ._csr import as_segments, build_csr
from ._geometry2d import (box_pairs, closed_segments_meet, points_in_disk, points_in_polygon,
                          points_strictly_in_polygon, segments_hit_disk, segments_hit_polygon)
from .errors import InvalidObstacleError, InvalidPathError
from .space import SpaceBase

__all__ = ["PlanarSpace", "Disk", "Polygon", "Ray"]


@dataclass(frozen=True)
class Disk:
    """A closed disk obstacle."""

    center: tuple[float, float]
    radius: float


@dataclass(frozen=True)
class Polygon:
    """A closed simple polygon obstacle (vertices in order, either orientation)."""

    vertices: tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class Ray:
    """The ray ``origin + s * direction`` (s > 0): the surface U_i of obstacle i."""

    origin: tuple[float, float]
    direction: tuple[float, float]


class PlanarSpace(SpaceBase):
    """The plane minus closed polygonal and circular obstacles, with one ray per obstacle.

    Obstacle ``i`` (0-based; polygons first, then disks) gives generator ``u{i+1}``
    (letter ``i + 1``). Crossing ray i from its right to its left (looking along the
    ray) writes ``u_{i+1}``; so a counterclockwise loop round obstacle i alone is
    ``u_{i+1}``.

    Parameters
    ----------
    polygons : sequence of (V, 2) arrays
        Simple polygons (closed: the boundary is part of the obstacle).
    disks : sequence of (center, radius)
        Closed disks.
    direction : (2,) array, optional
        Common direction of the rays. Default ``(0, 1)`` (straight up), or the first of a
        few fixed tilted directions when two representative points share an x-coordinate
        (the rays would overlap).
    representatives : (n, 2) array, optional
        One point strictly inside each obstacle (default: the disk centres, and for
        polygons the midpoint of the first interior chord of a horizontal line).

    Raises
    ------
    InvalidObstacleError
        Malformed obstacles, a polygon that is not simple (its edges cross, touch or fold
        back: the message names the polygon and the edges), obstacles that meet or contain
        one another (named, with a point they share), a representative point not inside
        its obstacle, or rays that intersect.

    Notes
    -----
    Half-open rule: a point exactly on the line of ray i counts as being on its *right*.
    So a segment ending on the ray line records the crossing only if it came from the
    left, and one starting there records it only if it goes to the left; splitting a
    segment anywhere never changes its letters. With the default vertical rays the side
    test is exact in floating point (it compares x-coordinates).

    Examples
    --------
    >>> space = PlanarSpace(polygons=[[[0, 0], [1, 0], [1, 1], [0, 1]]])
    >>> space.rays[0]
    Ray(origin=(0.5, 0.5), direction=(0.0, 1.0))
    >>> space.word([[1.5, 2.0], [-0.5, 2.0]])   # right to left above the square
    Word([1])
    >>> space.free_points([[0.5, 0.5], [2.0, 2.0]]).tolist()
    [False, True]
    """

    dim = 2
    __slots__ = ("_obstacles", "_reps", "_dir", "_presentation", "_frame", "_sorted_u",
                 "_sorted_idx", "_sorted_v")

    def __init__(self, polygons=(), disks=(), *, direction=None, representatives=None):
        obstacles: list = []
        polygons = _obstacle_list(polygons, "polygons")
        disks = _obstacle_list(disks, "disks")
        for k, poly in enumerate(polygons):
            try:
                v = np.asarray(poly, dtype=float)
            except (TypeError, ValueError):
                raise InvalidObstacleError(
                    f"polygon {k}: vertices must be a finite (V>=3, 2) array, got "
                    f"{poly!r:.80}") from None
            if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3 or not np.isfinite(v).all():
                raise InvalidObstacleError(
                    f"polygon {k}: vertices must be a finite (V>=3, 2) array")
            obstacles.append(Polygon(tuple(map(tuple, v.tolist()))))
        for k, disk in enumerate(disks):
            try:
                center, radius = disk
                c = tuple(float(x) for x in center)
                r = float(radius)
            except (TypeError, ValueError):
                raise InvalidObstacleError(
                    f"disk {k}: expected (center, radius), got {disk!r}") from None
            if len(c) != 2 or not r > 0 or not np.isfinite(c).all() or not np.isfinite(r):
                raise InvalidObstacleError(f"disk {k}: needs a 2-D centre and a positive radius")
            obstacles.append(Disk(c, r))
        _check_obstacles(obstacles)
        n = len(obstacles)
        if representatives is None:
            reps = np.array([_default_representative(o) for o in obstacles], float).reshape(n, 2)
        else:
            reps = np.asarray(representatives, float)
            if reps.shape != (n, 2):
                raise InvalidObstacleError(
                    f"representatives must have shape ({n}, 2), got {reps.shape}")
        for i, o in enumerate(obstacles):
            if not _strictly_inside(o, reps[i]):
                raise InvalidObstacleError(
                    f"representative point {reps[i].tolist()} of obstacle {i} is not strictly "
                    "inside it")
        d = _choose_direction(reps, direction)
        set_ = SpaceBase._set
        set_(self, "_obstacles", tuple(obstacles))
        set_(self, "_reps", reps)
        reps.setflags(write=False)
        set_(self, "_dir", d)
        set_(self, "_presentation", Presentation([f"u{i + 1}" for i in range(n)],
                                                 name=f"plane minus {n} obstacles"))
        # frame: u = coordinate across the rays (x for upward rays), v = along them
        e_v = d / np.hypot(*d)
        frame = np.array([[e_v[1], -e_v[0]], [e_v[0], e_v[1]]])
        set_(self, "_frame", frame)
        uv = reps @ frame.T
        order = np.argsort(uv[:, 0], kind="stable")
        set_(self, "_sorted_u", uv[order, 0].copy())
        set_(self, "_sorted_v", uv[order, 1].copy())
        set_(self, "_sorted_idx", order.astype(np.int64))
        if n > 1 and np.any(np.diff(self._sorted_u) == 0):
            raise InvalidObstacleError(f"rays overlap: two representative points lie on one line "
                                       f"in direction {d.tolist()}; choose another direction")

    # -- attributes ----------------------------------------------------------------
    @property
    def presentation(self) -> Presentation:
        """The free group on ``u1..un`` (one generator per obstacle)."""
        return self._presentation

    @property
    def obstacles(self) -> tuple:
        """The obstacles (:class:`Polygon` and :class:`Disk`), in generator order."""
        return self._obstacles

    @property
    def representatives(self) -> np.ndarray:
        """(n, 2) read-only array of representative points."""
        return self._reps

    @property
    def direction(self) -> np.ndarray:
        """The common direction of the rays."""
        return self._dir.copy()

    @property
    def rays(self) -> tuple[Ray, ...]:
        """The rays, one per obstacle (origin = representative point)."""
        d = tuple(self._dir.tolist())
        return tuple(Ray(tuple(p), d) for p in self._reps.tolist())

    def __repr__(self) -> str:
        return f"PlanarSpace(<{len(self._obstacles)} obstacles>, direction={self._dir.tolist()})"

    # -- free space ----------------------------------------------------------------
    def obstacle_hits(self, starts, ends) -> np.ndarray:
        """(m, n) bool: segment k meets (closed) obstacle i."""
        a, b = as_segments(starts, ends, (2,), "obstacle_hits")
        out = np.zeros((len(a), len(self._obstacles)), bool)
        for i, o in enumerate(self._obstacles):
            if isinstance(o, Disk):
                out[:, i] = segments_hit_disk(a, b, o.center, o.radius)
            else:
                out[:, i] = segments_hit_polygon(a, b, np.array(o.vertices))
        return out

    def free_points(self, points) -> np.ndarray:
        """Return True where a point is outside every (closed) obstacle."""
        p = np.asarray(points, float)
        if p.ndim != 2 or p.shape[1] != 2:
            raise InvalidPathError(f"points must have shape (m, 2), got {p.shape}")
        free = np.ones(len(p), bool)
        for o in self._obstacles:
            if isinstance(o, Disk):
                free &= ~points_in_disk(p, o.center, o.radius)
            else:
                free &= ~points_in_polygon(p, np.array(o.vertices))
        return free

    # -- words ---------------------------------------------------------------------
    def segment_words(self, starts, ends) -> tuple[np.ndarray, np.ndarray]:
        """Signed ray crossings of many segments at once, in CSR layout.

        Parameters
        ----------
        starts, ends : (m, 2) arrays

        Returns
        -------
        offsets : (m + 1,) int64
        letters : int64
            Segment k's crossings, in order along it: ``letters[offsets[k]:offsets[k+1]]``
            (``+i`` for a right-to-left crossing of ray i-1's ray). Obstacles are not
            checked here (see :meth:`free_segments`).

        Examples
        --------
        >>> space = PlanarSpace(disks=[((0, 0), 1), ((3, 0), 1)])
        >>> off, let = space.segment_words([[5, 2], [-1, -2]], [[-1, 2], [5, -2]])
        >>> off.tolist(), let.tolist()
        ([0, 2, 2], [2, 1])
        """
        a, b = as_segments(starts, ends, (2,), "segment_words")
        m = len(a)
        ua = a @ self._frame.T
        ub = b @ self._frame.T
        lo = np.minimum(ua[:, 0], ub[:, 0])
        hi = np.maximum(ua[:, 0], ub[:, 0])
        first = np.searchsorted(self._sorted_u, lo, side="left")
        last = np.searchsorted(self._sorted_u, hi, side="right")
        counts = last - first
        total = int(counts.sum())
        seg = np.repeat(np.arange(m, dtype=np.int64), counts)
        starts_of = np.repeat(np.cumsum(counts) - counts, counts)
        pos = first[seg] + (np.arange(total, dtype=np.int64) - starts_of)
        ru, rv = self._sorted_u[pos], self._sorted_v[pos]
        a0 = ua[seg, 0] - ru
        a1 = ub[seg, 0] - ru
        crossing = (a0 < 0) != (a1 < 0)
        seg, pos, a0, a1 = seg[crossing], pos[crossing], a0[crossing], a1[crossing]
        rv = rv[crossing]
        b0 = ua[seg, 1] - rv
        b1 = ub[seg, 1] - rv
        den = a0 - a1
        along = (a0 * b1 - a1 * b0) * np.sign(den)   # sign of (v - v_i) at the crossing
        hit = along > 0
        seg, pos, a0, den = seg[hit], pos[hit], a0[hit], den[hit]
        t = a0 / den
        sign = np.where(a0 >= 0, 1, -1)
        letters = sign * (self._sorted_idx[pos] + 1)
        return build_csr(m, seg, letters, [t, letters])

    def word(self, path) -> Word:
        """Return the freely reduced word of a polyline (its h-signature).

        Parameters
        ----------
        path : (T, 2) array
            Vertices of the polyline (T >= 1).

        Raises
        ------
        ObstacleCollisionError
            Names the first segment that meets an obstacle, and the obstacle.
        InvalidPathError
            If ``path`` has the wrong shape.

        Examples
        --------
        >>> space = PlanarSpace(disks=[((0, 0), 1)])
        >>> space.word([[2, -1], [2, 2], [-2, 2], [2, 2]])
        Word([])
        """
        return super().word(path)


def _obstacle_list(items, what: str) -> list:
    """Return ``items`` as a list, or raise naming ``what`` if it is not a sequence of them."""
    if isinstance(items, (str, bytes, dict)) or not hasattr(items, "__iter__"):
        raise InvalidObstacleError(f"{what} must be a sequence, got {type(items).__name__}")
    return list(items)


def _check_obstacles(obstacles) -> None:
    """Raise unless the polygons are simple and no two obstacles meet (issue 13, item 6).

    The even-odd rule of :func:`points_in_polygon` made a pentagram's centre free, and
    obstacles that meet are one obstacle with two generators (the group would be wrong).
    Obstacle ``i`` is named by its index (polygons first, then disks), edge ``e`` of a
    polygon joins its vertices ``e`` and ``e + 1``.
    """
    polys = [(i, np.array(o.vertices)) for i, o in enumerate(obstacles) if isinstance(o, Polygon)]
    for i, v in polys:
        nxt = np.roll(v, -1, axis=0)
        same = np.all(v == nxt, axis=1)
        if same.any():
            e = int(np.argmax(same))
            raise InvalidObstacleError(f"polygon {i} is not simple: edge {e} has length 0 "
                                       f"(vertex {e} repeats at {v[e].tolist()})")
        prv = np.roll(v, 1, axis=0)   # edges e-1 and e fold back onto each other at vertex e
        turn = (v[:, 0] - prv[:, 0]) * (nxt[:, 1] - prv[:, 1]) - \
            (v[:, 1] - prv[:, 1]) * (nxt[:, 0] - prv[:, 0])
        back = np.einsum("ij,ij->i", prv - v, nxt - v) > 0
        fold = (turn == 0) & back
        if fold.any():
            e = int(np.argmax(fold))
            raise InvalidObstacleError(f"polygon {i} is not simple: edges {(e - 1) % len(v)} and "
                                       f"{e} overlap (it folds back at vertex {e}, "
                                       f"{v[e].tolist()})")
    if polys:
        a0 = np.concatenate([v for _, v in polys])
        a1 = np.concatenate([np.roll(v, -1, axis=0) for _, v in polys])
        owner = np.concatenate([np.full(len(v), i) for i, v in polys])
        edge = np.concatenate([np.arange(len(v)) for _, v in polys])
        size = np.concatenate([np.full(len(v), len(v)) for _, v in polys])
        p, q = box_pairs(np.minimum(a0, a1), np.maximum(a0, a1))
        same = owner[p] == owner[q]
        d = (edge[q] - edge[p]) % size[p]
        adjacent = same & ((d == 1) | (d == size[p] - 1))
        p, q = p[~adjacent], q[~adjacent]
        meet = closed_segments_meet(a0[p], a1[p], a0[q], a1[q])
        if meet.any():
            k = int(np.argmax(meet))
            x, y = int(p[k]), int(q[k])
            point = _meeting_point(a0[x], a1[x], a0[y], a1[y])
            if owner[x] == owner[y]:
                raise InvalidObstacleError(
                    f"polygon {owner[x]} is not simple: edges {edge[x]} and {edge[y]} meet at "
                    f"{point}")
            raise InvalidObstacleError(
                f"obstacles {owner[x]} and {owner[y]} (polygons) meet: edge {edge[x]} of "
                f"polygon {owner[x]} and edge {edge[y]} of polygon {owner[y]} at {point}")
    boxes = np.array([_box(o) for o in obstacles]).reshape(-1, 4)
    p, q = box_pairs(boxes[:, :2], boxes[:, 2:])
    for i, j in zip(p.tolist(), q.tolist(), strict=True):
        A, B = obstacles[i], obstacles[j]
        if isinstance(A, Disk) and isinstance(B, Disk):
            if np.hypot(*np.subtract(A.center, B.center)) <= A.radius + B.radius:
                raise InvalidObstacleError(f"obstacles {i} and {j} (disks) meet")
            continue
        if isinstance(A, Disk):
            i, j, A, B = j, i, B, A
        va = np.array(A.vertices)
        if isinstance(B, Disk):
            hit = segments_hit_disk(va, np.roll(va, -1, axis=0), B.center, B.radius)
            if hit.any():
                raise InvalidObstacleError(f"obstacles {i} (polygon) and {j} (disk) meet: edge "
                                           f"{int(np.argmax(hit))} of polygon {i} meets the disk")
            if points_in_polygon(np.array([B.center]), va)[0]:
                raise InvalidObstacleError(f"obstacle {j} (disk) lies inside obstacle {i} "
                                           "(polygon)")
            continue
        vb = np.array(B.vertices)   # boundaries do not meet: one inside the other?
        if points_in_polygon(va[:1], vb)[0]:
            raise InvalidObstacleError(f"obstacle {i} (polygon) lies inside obstacle {j} "
                                       "(polygon)")
        if points_in_polygon(vb[:1], va)[0]:
            raise InvalidObstacleError(f"obstacle {j} (polygon) lies inside obstacle {i} "
                                       "(polygon)")


def _box(o) -> tuple[float, float, float, float]:
    """Return the bounding box ``(xmin, ymin, xmax, ymax)`` of an obstacle."""
    if isinstance(o, Disk):
        (x, y), r = o.center, o.radius
        return (x - r, y - r, x + r, y + r)
    v = np.array(o.vertices)
    return (*v.min(0).tolist(), *v.max(0).tolist())


def _meeting_point(a, b, c, d) -> list[float]:
    """Return a point shared by closed segments ``ab`` and ``cd`` (known to meet)."""
    r, s = b - a, d - c
    den = r[0] * s[1] - r[1] * s[0]
    if den != 0:
        t = ((c[0] - a[0]) * s[1] - (c[1] - a[1]) * s[0]) / den
        return (a + min(max(t, 0.0), 1.0) * r).tolist()
    for p in (a, b, c, d):   # collinear overlap: an end point lies on the other segment
        if closed_segments_meet(p[None], p[None], *(np.array([x]) for x in
                                ((c, d) if p is a or p is b else (a, b))))[0]:
            return p.tolist()
    return a.tolist()


def _default_representative(o) -> tuple[float, float]:
    if isinstance(o, Disk):
        return o.center
    v = np.array(o.vertices)
    ys = np.unique(v[:, 1])
    if len(ys) < 2:
        raise InvalidObstacleError("a polygon with all vertices at one height has no interior")
    mid = len(ys) // 2
    y = 0.5 * (ys[mid - 1] + ys[mid])   # a height through the interior, at no vertex
    q = np.roll(v, -1, axis=0)
    straddle = (v[:, 1] > y) != (q[:, 1] > y)
    xs = np.sort(v[straddle, 0] + (y - v[straddle, 1]) * (q[straddle, 0] - v[straddle, 0])
                 / (q[straddle, 1] - v[straddle, 1]))
    return (0.5 * (xs[0] + xs[1]), y)


def _strictly_inside(o, point) -> bool:
    p = np.asarray(point, float).reshape(1, 2)
    if isinstance(o, Disk):
        return bool(np.hypot(*(p[0] - o.center)) < o.radius)
    return bool(points_strictly_in_polygon(p, np.array(o.vertices))[0])


_FALLBACK_DIRECTIONS = [(1.0, 7.0), (-1.0, 5.0), (2.0, 9.0), (-3.0, 11.0), (1.0, 3.0)]


def _choose_direction(reps: np.ndarray, direction) -> np.ndarray:
    if direction is not None:
        d = np.asarray(direction, float)
        if d.shape != (2,) or not np.isfinite(d).all() or not np.hypot(*d) > 0:
            raise InvalidObstacleError(f"direction must be a nonzero 2-vector, got {direction!r}")
        return d
    for cand in [(0.0, 1.0), *_FALLBACK_DIRECTIONS]:
        d = np.array(cand)
        u = reps @ np.array([d[1], -d[0]])
        if len(np.unique(u)) == len(u):
            return d
    raise InvalidObstacleError("could not choose a ray direction; pass direction=...")
