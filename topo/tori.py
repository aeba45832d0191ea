"""R^3 minus unlinked, unknotted solid tori and slab handlebodies: spanning disks, free group.

Section 2.4 of the paper (Figures 4(a), 4(b) and 5(d)): each hole of an unknotted,
unlinked obstacle is spanned by a disk ``U_i`` whose boundary lies on the obstacle;
``pi_1`` of the complement is free on one generator per hole, and a path's word records
its signed crossings of the disks.

Two obstacle kinds:

* :class:`SolidTorus` (centre, unit axis, major radius R, minor radius r < R). Its
  surface is the disk ``{h = 0, rho < R - r}`` in the plane through the centre normal to
  the axis (``h`` = height along the axis, ``rho`` = distance from the axis).
* :class:`SlabHandlebody`: a planar polygon with g polygonal holes, thickened to
  ``|z - z0| <= thickness / 2``: an unknotted genus-g handlebody. Its surfaces are the
  holes' cross-sections at ``z = z0``.

Crossing a surface in the direction of its normal (the torus axis; +z for slabs) writes
``u_i``; the other way ``u_i^-1``. Half-open rule: a point exactly on a surface's plane
counts as on its positive side, so splitting a segment never changes its word.

Examples
--------
>>> from topo import TorusSpace
>>> space = TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 2.0, 0.5), ((6, 0, 0), (0, 0, 1), 2.0, 0.5)])
>>> space.presentation.format(space.word([[0, 0, -1], [0, 0, 1], [6, 0, 1], [6, 0, -1]]))
'u1 u2^-1'
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fpgroups import Presentation, Word

from ._csr import as_segments, build_csr
from ._geometry2d import (points_in_polygon, points_strictly_in_polygon,
                          segments_cross_boundary, segments_hit_polygon)
from .errors import InvalidObstacleError
from .space import SpaceBase

__all__ = ["TorusSpace", "SolidTorus", "SlabHandlebody"]


@dataclass(frozen=True)
class SolidTorus:
    """A closed solid torus: points at distance <= minor from the core circle."""

    center: tuple[float, float, float]
    axis: tuple[float, float, float]
    major: float
    minor: float


@dataclass(frozen=True)
class SlabHandlebody:
    """A closed polygon-with-holes in a horizontal plane, thickened in z (genus = #holes)."""

    outer: tuple[tuple[float, float], ...]
    holes: tuple[tuple[tuple[float, float], ...], ...]
    z: float
    thickness: float


class TorusSpace(SpaceBase):
    """R^3 minus disjoint, unlinked, unknotted solid tori and slab handlebodies.

    Generators ``u1..un``: tori first (one each), then the holes of each slab in order.

    Parameters
    ----------
    tori : sequence of (center, axis, major, minor) or SolidTorus
    slabs : sequence of (outer, holes, z, thickness) or SlabHandlebody
    check : bool
        Sampled sanity checks that obstacles are disjoint and that no obstacle meets
        another's spanning surfaces (so the surfaces satisfy Proposition 1). These checks
        sample curves and surfaces; they are not proofs.

    Raises
    ------
    InvalidObstacleError
        Malformed obstacles, or (with ``check``) obstacles that meet each other or a
        spanning surface of another obstacle.

    Examples
    --------
    >>> slab = ([[0, 0], [10, 0], [10, 4], [0, 4]], [[[1, 1], [4, 1], [4, 3], [1, 3]],
    ...         [[6, 1], [9, 1], [9, 3], [6, 3]]], 0.0, 1.0)
    >>> space = TorusSpace(slabs=[slab])
    >>> space.presentation.generators
    ('u1', 'u2')
    >>> space.word([[2, 2, 1], [2, 2, -1], [7, 2, -1], [7, 2, 1]])   # down hole 1, up hole 2
    Word([-1, 2])
    """

    dim = 3
    __slots__ = ("_tori", "_slabs", "_presentation", "_surfaces")

    def __init__(self, tori=(), slabs=(), *, check: bool = True):
        for what, items in (("tori", tori), ("slabs", slabs)):
            if isinstance(items, (str, bytes, dict)) or not hasattr(items, "__iter__"):
                raise InvalidObstacleError(f"{what} must be a sequence, got "
                                           f"{type(items).__name__}")
        ts = tuple(_torus(k, t) for k, t in enumerate(tori))
        ss = tuple(_slab(k, s) for k, s in enumerate(slabs))
        surfaces = [("torus", i, None) for i in range(len(ts))]
        for i, s in enumerate(ss):
            surfaces += [("slab", i, h) for h in range(len(s.holes))]
        n = len(surfaces)
        self._set("_tori", ts)
        self._set("_slabs", ss)
        self._set("_surfaces", tuple(surfaces))
        self._set("_presentation", Presentation(
            [f"u{i + 1}" for i in range(n)], name=f"R3 minus {len(ts)} tori, {len(ss)} slabs"))
        if check:
            self._check_disjoint()

    @property
    def presentation(self) -> Presentation:
        """The free group, one generator per hole."""
        return self._presentation

    @property
    def obstacles(self) -> tuple:
        """The obstacles: :class:`SolidTorus` objects, then :class:`SlabHandlebody` objects."""
        return self._tori + self._slabs

    @property
    def surfaces(self) -> tuple[tuple[str, int, int | None], ...]:
        """For generator i+1: ``('torus', k, None)`` or ``('slab', k, hole)``."""
        return self._surfaces

    def __repr__(self) -> str:
        return f"TorusSpace(<{len(self._tori)} tori, {len(self._slabs)} slabs>)"

    # -- free space ----------------------------------------------------------------
    def obstacle_hits(self, starts, ends) -> np.ndarray:
        """(m, n_obstacles) bool: segment k meets closed obstacle i (tori, then slabs)."""
        a, b = as_segments(starts, ends, (3,), "obstacle_hits")
        cols = [_segments_hit_torus(a, b, t) for t in self._tori]
        cols += [_segments_hit_slab(a, b, s) for s in self._slabs]
        return np.stack(cols, axis=1) if cols else np.zeros((len(a), 0), bool)

    # -- words ---------------------------------------------------------------------
    def segment_words(self, starts, ends) -> tuple[np.ndarray, np.ndarray]:
        """Signed surface crossings of many segments, in CSR layout (see PlanarSpace).

        Examples
        --------
        >>> space = TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 2.0, 0.5)])
        >>> off, let = space.segment_words([[0, 0, 1], [5, 0, 1]], [[0, 0, -1], [5, 0, -1]])
        >>> off.tolist(), let.tolist()
        ([0, 1, 1], [-1])
        """
        a, b = as_segments(starts, ends, (3,), "segment_words")
        segs, lets, ts = [], [], []
        gen = 1
        for t in self._tori:
            c, ax = np.array(t.center), np.array(t.axis)
            h0, h1 = (a - c) @ ax, (b - c) @ ax
            k = np.flatnonzero((h0 < 0) != (h1 < 0))
            tt = h0[k] / (h0[k] - h1[k])
            q = a[k] + tt[:, None] * (b[k] - a[k]) - c
            rho2 = np.einsum("ij,ij->i", q, q) - (q @ ax) ** 2
            ok = rho2 < (t.major - t.minor) ** 2
            segs.append(k[ok])
            lets.append(np.where(h0[k[ok]] < 0, gen, -gen))
            ts.append(tt[ok])
            gen += 1
        for s in self._slabs:
            h0, h1 = a[:, 2] - s.z, b[:, 2] - s.z
            k = np.flatnonzero((h0 < 0) != (h1 < 0))
            tt = h0[k] / (h0[k] - h1[k])
            q = a[k, :2] + tt[:, None] * (b[k, :2] - a[k, :2])
            for hole in s.holes:
                ok = points_strictly_in_polygon(q, np.array(hole))
                segs.append(k[ok])
                lets.append(np.where(h0[k[ok]] < 0, gen, -gen))
                ts.append(tt[ok])
                gen += 1
        if segs:
            seg, let, tt = np.concatenate(segs), np.concatenate(lets), np.concatenate(ts)
        else:
            seg = let = np.zeros(0, np.int64)
            tt = np.zeros(0)
        return build_csr(len(a), seg, let, [tt, let])

    def word(self, path) -> Word:
        """Return the freely reduced word of a polyline in R^3.

        Raises
        ------
        ObstacleCollisionError
            Names the first segment that meets an obstacle, and the obstacle (0-based,
            tori first).
        InvalidPathError
            If ``path`` is not a non-empty, finite (T, 3) array.

        Examples
        --------
        >>> space = TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 2.0, 0.5)])
        >>> space.word([[0, 0, 1], [0, 0, -1], [0, 0, 1]])
        Word([])
        """
        return super().word(path)

    # -- checks ----------------------------------------------------------------------
    def _check_disjoint(self) -> None:
        """Check on samples that skeletons avoid each other and surfaces avoid other obstacles."""
        for i, pts in enumerate(self._samples()):
            hits = self.obstacle_hits(pts, pts)
            hits[:, i] = False
            if hits.any():
                j = int(np.argwhere(hits)[0][1])
                raise InvalidObstacleError(
                    f"obstacle {i} or its spanning surface meets obstacle {j}: the obstacles "
                    "must be disjoint and unlinked, and surfaces must avoid other obstacles")

    def _samples(self):
        ang = np.linspace(0, 2 * np.pi, 721)[:-1]
        for t in self._tori:
            c, ax = np.array(t.center), np.array(t.axis)
            e1 = np.cross(ax, [1.0, 0, 0] if abs(ax[0]) < 0.9 else [0, 1.0, 0])
            e1 /= np.linalg.norm(e1)
            e2 = np.cross(ax, e1)
            rings = []
            for rad in np.linspace(0, t.major + t.minor, 25):   # the disk and the torus' span
                rings.append(c + rad * (np.cos(ang)[:, None] * e1 + np.sin(ang)[:, None] * e2))
            yield np.concatenate(rings)
        for s in self._slabs:
            out = np.array(s.outer)
            lo, hi = out.min(axis=0), out.max(axis=0)
            gx, gy = np.meshgrid(np.linspace(lo[0], hi[0], 60), np.linspace(lo[1], hi[1], 60))
            pts = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, s.z)])
            yield pts[points_in_polygon(pts[:, :2], out)]


def _torus(k, t) -> SolidTorus:
    if isinstance(t, SolidTorus):
        t = (t.center, t.axis, t.major, t.minor)
    try:
        center, axis, major, minor = t
        c = np.asarray(center, float)
        a = np.asarray(axis, float)
        major, minor = float(major), float(minor)
    except (TypeError, ValueError):
        raise InvalidObstacleError(f"torus {k}: expected (center, axis, major, minor)") from None
    if c.shape != (3,) or a.shape != (3,) or not np.linalg.norm(a) > 0 \
            or not 0 < minor < major or not np.isfinite([*c, *a, major, minor]).all():
        raise InvalidObstacleError(f"torus {k}: needs 3-D centre and axis, 0 < minor < major")
    a = a / np.linalg.norm(a)
    return SolidTorus(tuple(c.tolist()), tuple(a.tolist()), major, minor)


def _slab(k, s) -> SlabHandlebody:
    if isinstance(s, SlabHandlebody):
        return s
    try:
        outer, holes, z, thickness = s
        out = np.asarray(outer, float)
        hs = [np.asarray(h, float) for h in holes]
        z, thickness = float(z), float(thickness)
    except (TypeError, ValueError):
        raise InvalidObstacleError(f"slab {k}: expected (outer, holes, z, thickness)") from None
    for poly in [out, *hs]:
        if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3 or \
                not np.isfinite(poly).all():
            raise InvalidObstacleError(f"slab {k}: polygons must be finite (V>=3, 2) arrays")
    if not (np.isfinite(z) and np.isfinite(thickness)):
        raise InvalidObstacleError(f"slab {k}: z and thickness must be finite numbers")
    for j, h in enumerate(hs):
        if not points_strictly_in_polygon(h, out).all():
            raise InvalidObstacleError(
                f"slab {k}: hole {j} is not strictly inside the outer polygon")
    if not float(thickness) > 0:
        raise InvalidObstacleError(f"slab {k}: thickness must be positive")
    return SlabHandlebody(tuple(map(tuple, out.tolist())),
                          tuple(tuple(map(tuple, h.tolist())) for h in hs),
                          float(z), float(thickness))


def _segments_hit_torus(a: np.ndarray, b: np.ndarray, t: SolidTorus) -> np.ndarray:
    """Exact up to rounding: min over the segment of the torus quartic F(p) <= 0."""
    c, ax = np.array(t.center), np.array(t.axis)
    q0, w = a - c, b - a
    h0, hw = q0 @ ax, w @ ax
    n2 = np.stack([np.einsum("ij,ij->i", q0, q0), 2 * np.einsum("ij,ij->i", q0, w),
                   np.einsum("ij,ij->i", w, w)], axis=1)           # |q|^2, low degree first
    h2 = np.stack([h0 * h0, 2 * h0 * hw, hw * hw], axis=1)
    s = n2.copy()
    s[:, 0] += t.major ** 2 - t.minor ** 2
    quartic = _polymul(s, s)
    quartic[:, :3] -= 4 * t.major ** 2 * (n2 - h2)
    inside = (_polyval(quartic, 0.0) <= 0) | (_polyval(quartic, 1.0) <= 0)
    deriv = quartic[:, 1:] * np.arange(1, 5)                        # cubic, low first
    lead = deriv[:, 3]
    ok = lead > 1e-300 * np.abs(deriv).max(axis=1).clip(1e-300)
    if ok.any():
        d = deriv[ok]
        comp = np.zeros((len(d), 3, 3))
        comp[:, 1, 0] = comp[:, 2, 1] = 1.0
        comp[:, :, 2] = -d[:, :3] / d[:, 3:4]
        roots = np.linalg.eigvals(comp)
        real = np.abs(roots.imag) <= 1e-9 * (1 + np.abs(roots.real))
        tr = np.clip(roots.real, 0.0, 1.0)
        vals = np.stack([_polyval(quartic[ok], tr[:, j]) for j in range(3)], axis=1)
        inside[ok] |= ((vals <= 0) & real).any(axis=1)
    return inside


def _polymul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    out = np.zeros((len(p), p.shape[1] + q.shape[1] - 1))
    for i in range(p.shape[1]):
        for j in range(q.shape[1]):
            out[:, i + j] += p[:, i] * q[:, j]
    return out


def _polyval(p: np.ndarray, t) -> np.ndarray:
    out = np.zeros(len(p))
    for k in range(p.shape[1] - 1, -1, -1):
        out = out * t + p[:, k]
    return out


def _segments_hit_slab(a: np.ndarray, b: np.ndarray, s: SlabHandlebody) -> np.ndarray:
    """Clip to the slab's z-range, then test the projected piece against polygon-with-holes."""
    half = 0.5 * s.thickness
    lo_z, hi_z = s.z - half, s.z + half
    dz = b[:, 2] - a[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        t_lo = (lo_z - a[:, 2]) / dz
        t_hi = (hi_z - a[:, 2]) / dz
    t0 = np.where(dz == 0, 0.0, np.minimum(t_lo, t_hi)).clip(0, 1)
    t1 = np.where(dz == 0, 1.0, np.maximum(t_lo, t_hi)).clip(0, 1)
    flat_in = (dz != 0) | ((a[:, 2] >= lo_z) & (a[:, 2] <= hi_z))
    meets_slab = flat_in & (t0 <= t1)
    out = np.zeros(len(a), bool)
    k = np.flatnonzero(meets_slab)
    if not len(k):
        return out
    p = a[k, :2] + t0[k, None] * (b[k, :2] - a[k, :2])
    q = a[k, :2] + t1[k, None] * (b[k, :2] - a[k, :2])
    hit = segments_hit_polygon(p, q, np.array(s.outer))
    for hole in s.holes:
        hv = np.array(hole)
        in_hole = points_strictly_in_polygon(p, hv) & points_strictly_in_polygon(q, hv) \
            & ~segments_cross_boundary(p, q, hv)
        hit &= ~in_hole
    out[k] = hit
    return out
