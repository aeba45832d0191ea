"""Hypothesis strategies for points and closed paths in the spaces of :mod:`topo`.

Part of the property-testing kit (:mod:`fpgroups.testing` has the group-theoretic
strategies and assertions, :mod:`planning.testing` the validator of planning results).
The strategies use only a space's public contract: ``dim`` (and ``n_robots`` for a
:class:`~topo.CoordinationSpace`, whose points are ``(N, 2)`` arrays), ``free_points``,
``free_segments`` and, for default bounds, ``obstacles`` (or a link's ``components``).
So they work for :class:`~topo.PlanarSpace`, :class:`~topo.TorusSpace`,
:class:`~topo.CoordinationSpace`, :class:`~topo.LinkComplement` and any space that
follows the same contract.

Coordinates are hypothesis floats: shrinking drives them to round values, so paths
through ray origins, crossings and other degenerate positions are tried on purpose.
Needs the ``test`` extra (``pip install 'fpgroups[test]'``).

Examples
--------
>>> import numpy as np
>>> from hypothesis import given, settings
>>> from topo import PlanarSpace
>>> from topo import testing as topo_testing
>>> space = PlanarSpace(disks=[((0.0, 0.0), 1.0), ((4.0, 0.0), 1.0)])
>>> @settings(max_examples=10, database=None)
... @given(topo_testing.closed_paths(space))
... def inverse_loop_has_inverse_word(loop):
...     assert space.word(loop[::-1]) == space.word(loop).inverse()
>>> inverse_loop_has_inverse_word()
"""

from __future__ import annotations

import numpy as np

from fpgroups import MissingExtraError

try:
    from hypothesis import reject
    from hypothesis import strategies as st
except ModuleNotFoundError as e:
    raise MissingExtraError("topo.testing", "hypothesis", "test") from e

__all__ = ["points", "closed_paths", "default_bounds"]


def points(space, bounds=None, *, tries: int = 20) -> st.SearchStrategy[np.ndarray]:
    """Free points of ``space`` (outside every obstacle).

    Parameters
    ----------
    space : a topo space
    bounds : (low, high), optional
        Corners of the sampling box, each broadcastable to a point's shape
        (default :func:`default_bounds`).
    tries : int
        Points drawn before giving up on an example (hypothesis then draws another).

    Returns
    -------
    SearchStrategy of ndarray
        Shape ``(dim,)``, or ``(N, 2)`` for a coordination space.

    Examples
    --------
    >>> from hypothesis import find
    >>> from topo import PlanarSpace
    >>> space = PlanarSpace(disks=[((0.0, 0.0), 1.0)])
    >>> p = find(points(space), lambda p: True)
    >>> bool(space.free_points(p[None])[0])
    True
    """
    shape, low, high = _box(space, bounds)
    return st.composite(lambda draw: _free_point(draw, space, shape, low, high, tries))()


@st.composite
def closed_paths(draw, space, max_vertices: int = 6, *, min_vertices: int = 2, base=None,
                 bounds=None, tries: int = 20) -> np.ndarray:
    """Generate closed polylines (loops) in the free part of ``space``.

    Vertices are drawn one by one, each free and joined to the previous one by a free
    segment; the path then backs up until the segment home to the base point is free
    (at worst to the constant loop), so every result is a loop of free segments.

    Parameters
    ----------
    space : a topo space
    max_vertices, min_vertices : int
        Vertices drawn besides the base point (``min_vertices=0`` allows the constant
        loop). Fewer remain when no free vertex is found in ``tries`` draws or when the
        path backs up to close.
    base : array, optional
        A fixed base point (must be free); default a drawn free point.
    bounds : (low, high), optional
        Sampling box (default :func:`default_bounds`).
    tries : int
        Candidates drawn per vertex before stopping there.

    Returns
    -------
    SearchStrategy of ndarray
        Shape ``(T, dim)`` or ``(T, N, 2)`` with ``T >= 2`` and ``path[0] == path[-1]``;
        ``space.free_segments(path[:-1], path[1:])`` is all True, so ``space.word(path)``
        is defined.

    Raises
    ------
    ValueError
        If ``base`` is given and not a free point of ``space``.

    Examples
    --------
    >>> from hypothesis import given, settings
    >>> from topo import CoordinationSpace
    >>> space = CoordinationSpace(3)
    >>> @settings(max_examples=5, database=None)
    ... @given(closed_paths(space, max_vertices=4))
    ... def loops_are_closed(loop):
    ...     assert loop.shape[1:] == (3, 2) and (loop[0] == loop[-1]).all()
    ...     space.word(loop)          # defined: no two robots meet on the way
    >>> loops_are_closed()
    """
    shape, low, high = _box(space, bounds)
    if base is None:
        start = _free_point(draw, space, shape, low, high, tries)
    else:
        start = np.array(base, dtype=float).reshape(shape)
        if not space.free_points(start[None])[0]:
            raise ValueError(f"the base point {start.tolist()} is not a free point of {space!r}")
    path = [start]
    for _ in range(draw(st.integers(min_vertices, max(min_vertices, max_vertices)),
                        label="vertices")):
        for _attempt in range(tries):
            q = _coordinates(draw, shape, low, high)
            if space.free_points(q[None])[0] and space.free_segments(path[-1][None], q[None])[0]:
                path.append(q)
                break
        else:
            break
    # back up until the way home is free (down to the constant loop: free_segments need
    # not be symmetric in floating point, so path[1] -> start is checked too)
    while len(path) > 1 and not space.free_segments(path[-1][None], start[None])[0]:
        path.pop()
    path.append(start.copy())
    return np.stack(path)


def default_bounds(space, margin: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Return a box around the obstacles of ``space``, with a margin.

    The box is widened by ``margin`` and a quarter of its size. It reads the obstacles'
    public geometry (disk centres and radii, polygon vertices, torus centres and radii,
    slab outlines, link components); a coordination space gets ``[-2, 2]`` per
    coordinate, a space with no readable obstacle ``[-5, 5]``.

    Returns
    -------
    (low, high) : ndarrays of shape ``(dim,)``

    Examples
    --------
    >>> from topo import PlanarSpace
    >>> low, high = default_bounds(PlanarSpace(disks=[((0.0, 0.0), 1.0)]))
    >>> low.tolist(), high.tolist()
    ([-2.5, -2.5], [2.5, 2.5])
    """
    dim = int(space.dim)
    if hasattr(space, "n_robots"):
        return np.full(dim, -2.0), np.full(dim, 2.0)
    lows, highs = [], []
    for corner_low, corner_high in _extents(space, dim):
        lows.append(corner_low)
        highs.append(corner_high)
    if not lows:
        return np.full(dim, -5.0), np.full(dim, 5.0)
    low, high = np.min(lows, axis=0), np.max(highs, axis=0)
    pad = margin + 0.25 * (high - low)
    return low - pad, high + pad


# -- helpers ---------------------------------------------------------------------------------
def _extents(space, dim: int):
    """``(low, high)`` corners of each obstacle whose geometry can be read."""
    for c in getattr(space, "components", ()) or ():
        c = np.asarray(c, float)
        r = float(getattr(space, "radius", 0.0))
        yield c.min(axis=0) - r, c.max(axis=0) + r
    for o in getattr(space, "obstacles", ()) or ():
        if hasattr(o, "major"):                                   # solid torus
            c, r = np.asarray(o.center, float), float(o.major) + float(o.minor)
            yield c - r, c + r
        elif hasattr(o, "radius") and hasattr(o, "center"):       # disk
            c, r = np.asarray(o.center, float), float(o.radius)
            yield c - r, c + r
        elif hasattr(o, "vertices"):                              # polygon
            v = np.asarray(o.vertices, float)
            yield v.min(axis=0), v.max(axis=0)
        elif hasattr(o, "outer"):                                 # slab handlebody
            v = np.asarray(o.outer, float)
            z, t = float(o.z), float(o.thickness)
            yield (np.r_[v.min(axis=0), z - t], np.r_[v.max(axis=0), z + t])


def _box(space, bounds):
    dim = int(space.dim)
    shape = (int(space.n_robots), dim) if hasattr(space, "n_robots") else (dim,)
    low, high = default_bounds(space) if bounds is None else bounds
    low = np.broadcast_to(np.asarray(low, float), shape)
    high = np.broadcast_to(np.asarray(high, float), shape)
    return shape, low, high


def _coordinates(draw, shape, low, high) -> np.ndarray:
    flat = [draw(st.floats(float(lo), float(hi), allow_nan=False, allow_infinity=False,
                           allow_subnormal=False))
            for lo, hi in zip(low.ravel(), high.ravel(), strict=True)]
    return np.array(flat, dtype=float).reshape(shape)


def _free_point(draw, space, shape, low, high, tries: int) -> np.ndarray:
    for _ in range(tries):
        p = _coordinates(draw, shape, low, high)
        if space.free_points(p[None])[0]:
            return p
    reject()
