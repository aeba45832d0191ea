"""Regular grid graphs over a free space: the graph builders of the paper's experiments.

:func:`grid_graph` builds 2-D grids (4-, 8-connected, hexagonal) and 3-D grids (6-,
26-connected) over an obstacle mask, an occupancy test or a space's ``free_points`` /
``free_segments`` (:class:`topo.space.Space`), as a :class:`~planning.graphs.Graph`.
Grids with a fixed offset table (4, 8, 6, 26) are built straight into CSR arrays, with
the reverse of every arc known from the table; the hexagonal grid goes through an arc
list (its offsets depend on the row parity).

Examples
--------
>>> G = grid_graph((3, 2), connectivity=4)
>>> G.n_vertices, G.n_arcs
(6, 14)
>>> OFFSETS[4].tolist()
[[-1, 0], [0, -1], [0, 1], [1, 0]]
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np

from ._checks import finite_array, positive_float, positive_int
from .errors import InvalidGraphError
from .graphs import Graph

if TYPE_CHECKING:
    from topo.space import Space

__all__ = ["grid_graph", "OFFSETS", "MAX_GRID_VERTICES"]

FreeTest = np.ndarray | Callable[[np.ndarray], np.ndarray] | None

_SQ3 = np.sqrt(3.0) / 2.0


def _offsets(dim: int, full: bool) -> np.ndarray:
    grids = np.stack(np.meshgrid(*([[-1, 0, 1]] * dim), indexing="ij"), -1).reshape(-1, dim)
    grids = grids[np.abs(grids).sum(1) > 0]
    if not full:
        grids = grids[np.abs(grids).sum(1) == 1]
    return grids


#: neighbour offsets per connectivity (the hexagonal grid's depend on the row parity)
OFFSETS = {4: _offsets(2, False), 8: _offsets(2, True), 6: _offsets(3, False),
           26: _offsets(3, True)}


#: default largest number of grid points :func:`grid_graph` builds (``max_vertices``):
#: building costs about 300 bytes per point on a 2-D 8-connected grid and 800 on a 3-D
#: 26-connected one, so the default stays within a few GB
MAX_GRID_VERTICES = 10 ** 7


def grid_graph(shape: Sequence[int], *, connectivity: int | str | None = None,
               origin: float | Sequence[float] = 0.0, spacing: float = 1.0,
               free: FreeTest = None, space: Space | None = None,
               max_vertices: int = MAX_GRID_VERTICES) -> Graph:
    """Build a regular grid over a box, minus the vertices and edges that are not free.

    Parameters
    ----------
    shape : (nx, ny) or (nx, ny, nz)
        Number of vertices along each axis (for 'hex': per row, and rows).
    connectivity : {4, 8, 'hex'} in 2-D, {6, 26} in 3-D
        Default 8 in 2-D and 26 in 3-D. 'hex' is the triangular lattice of a hexagonal
        cell decomposition (6 neighbours; odd rows shifted by half a spacing, rows
        ``spacing * sqrt(3) / 2`` apart), as in the paper's Figure 4.
    origin, spacing : float
        Vertex ``(i, j, ...)`` sits at ``origin + spacing * (i, j, ...)`` (finite numbers;
        ``spacing > 0``).
    free : bool array of ``shape``, or callable(points (m, d)) -> bool array, optional
        Which vertices are free (True = free).
    space : Space, optional
        Vertices must be free points and edges free segments of the space (only
        ``free_points`` and ``free_segments`` are used; ``free_segments_indexed``, when
        the space has it, tests all edges in one call).
    max_vertices : int
        Refuse a grid of more points than this, before allocating anything (default
        :data:`MAX_GRID_VERTICES`, 10^7).

    Returns
    -------
    Graph
        Edge weights are Euclidean segment lengths; vertices are numbered in row-major
        (C) order of the grid indices, obstacle vertices left out.

    Raises
    ------
    InvalidGraphError
        On a bad shape (sizes that are not positive integers, or more than
        ``max_vertices`` points), connectivity, mask, origin or spacing.

    Examples
    --------
    >>> import numpy as np
    >>> mask = np.ones((3, 3), bool); mask[1, 1] = False
    >>> G = grid_graph((3, 3), connectivity=8, free=mask)
    >>> G.n_vertices, G.metric
    (8, 'euclidean')
    >>> grid_graph((3, 3), connectivity="hex").neighbors(4).tolist()  # (1, 1): odd row
    [1, 3, 5, 6, 7, 8]
    """
    try:
        sizes = tuple(shape)
    except TypeError:
        sizes = None
    if sizes is None or len(sizes) not in (2, 3) or not all(
            isinstance(n, numbers.Integral) and not isinstance(n, (bool, np.bool_)) and n >= 1
            for n in sizes):
        raise InvalidGraphError(f"grid shape must be 2 or 3 positive integer sizes, got "
                                f"{shape!r}", shape)
    shape = tuple(int(n) for n in sizes)
    dim = len(shape)
    limit = positive_int(max_vertices, "max_vertices", InvalidGraphError)
    total = math.prod(shape)
    if total > limit:
        raise InvalidGraphError(f"a grid of shape {shape} has {total} points, more than "
                                f"max_vertices={limit}", shape)
    spacing = positive_float(spacing, "spacing", InvalidGraphError)
    origin_arr = finite_array(origin, "origin", InvalidGraphError)
    if origin_arr.ndim > 1 or origin_arr.size not in (1, dim):
        raise InvalidGraphError(f"origin must be a number or {dim} coordinates, got "
                                f"{origin!r}", origin)
    if connectivity is None:
        connectivity = 8 if dim == 2 else 26
    allowed = (4, 8, "hex") if dim == 2 else (6, 26)
    if connectivity not in allowed:
        raise InvalidGraphError(f"connectivity {connectivity!r} is not one of {allowed} for a "
                                f"{dim}-D grid", connectivity)
    idx = np.indices(shape).reshape(dim, -1).T  # row-major order
    origin = np.broadcast_to(origin_arr.reshape(-1), (dim,))
    pos = idx.astype(float)
    if connectivity == "hex":
        pos[:, 0] += 0.5 * (idx[:, 1] % 2)
        pos[:, 1] *= _SQ3
    pos = origin + spacing * pos
    ok = _free_vertices(free, shape, pos)
    if space is not None:
        ok &= np.asarray(space.free_points(pos), dtype=bool)
    metric = "manhattan" if connectivity in (4, 6) else "euclidean"
    if connectivity != "hex":
        return _offset_grid(shape, connectivity, spacing, pos, ok, space, metric)
    tails, heads = _grid_arcs(shape, idx, connectivity)
    keep = ok[tails] & ok[heads]
    tails, heads = tails[keep], heads[keep]
    if space is not None and tails.size:
        seg_ok = np.asarray(space.free_segments(pos[tails], pos[heads]), dtype=bool)
        tails, heads = tails[seg_ok], heads[seg_ok]
    new_id = np.full(pos.shape[0], -1, np.int64)
    new_id[ok] = np.arange(int(ok.sum()))
    weights = np.sqrt(((pos[heads] - pos[tails]) ** 2).sum(1))
    return Graph.from_arcs(pos[ok], new_id[tails], new_id[heads], weights, metric, True)


def _offset_grid(shape, connectivity, spacing, pos, ok, space, metric) -> Graph:
    """CSR of a grid whose neighbours are ``v + offset`` (no sort, no arc list).

    ``OFFSETS`` are in lexicographic order, so their flat (row-major) index offsets
    increase: the arcs of a vertex, taken in offset order, are sorted by head, as CSR
    wants. Offsets ``k`` and ``K - 1 - k`` are opposite: each undirected edge is tested
    once (``space.free_segments`` on offsets ``k < K / 2``) and mirrored. The reverse of
    every arc is known from the same table and cached on the graph.
    """
    offs = OFFSETS[connectivity]
    K, dim, n = len(offs), len(shape), pos.shape[0]
    strides = np.array([int(np.prod(shape[i + 1:])) for i in range(dim)], np.int64)
    flat = offs @ strides
    # (flat offsets increase among the offsets usable at all: an axis of size 1 has none)
    M = np.zeros((n, K), bool)                       # M[v, k]: arc v -> v + flat[k]
    Mg = M.reshape(tuple(shape) + (K,))
    okg = ok.reshape(shape)
    for k in range(K // 2):
        axes = list(zip(offs[k], shape, strict=True))
        tail_sl = tuple(slice(max(0, -o), s - max(0, o)) for o, s in axes)
        head_sl = tuple(slice(max(0, o), s - max(0, -o)) for o, s in axes)
        Mg[tail_sl + (k,)] = okg[tail_sl] & okg[head_sl]
    indexed = getattr(space, "free_segments_indexed", None)
    if indexed is not None:   # one call for all edges: the space screens once per point
        tails = [np.flatnonzero(M[:, k]) for k in range(K // 2)]
        sizes = np.cumsum([0] + [t.size for t in tails])
        t_all = np.concatenate(tails)
        h_all = np.concatenate([t + flat[k] for k, t in enumerate(tails)])
        free_all = np.asarray(indexed(pos, t_all, h_all), dtype=bool)
        del h_all
        for k in range(K // 2):
            t = t_all[sizes[k]:sizes[k + 1]]
            M[t[~free_all[sizes[k]:sizes[k + 1]]], k] = False
    for k in range(K // 2):
        if space is not None and indexed is None:
            t = np.flatnonzero(M[:, k])
            if t.size:
                bad = ~np.asarray(space.free_segments(pos[t], pos[t + flat[k]]), dtype=bool)
                M[t[bad], k] = False
        t = np.flatnonzero(M[:, k])
        M[t + flat[k], K - 1 - k] = True
    counts = M.sum(1, dtype=np.int64)
    indptr_old = np.zeros(n + 1, np.int64)
    np.cumsum(counts, out=indptr_old[1:])
    m = int(indptr_old[-1])
    rank = np.cumsum(M, axis=1, dtype=np.int8 if K < 127 else np.int64)
    rank -= M                                        # rank of arc (v, k) among v's arcs
    new_id = np.full(n, -1, np.int64)
    new_id[ok] = np.arange(int(ok.sum()))
    wtab = spacing * np.sqrt((offs ** 2).sum(1))
    heads = np.empty(m, np.int64)
    weights = np.empty(m)
    reverse = np.empty(m, np.int64)
    rows = max(1, (1 << 20) // K)
    for r0 in range(0, n, rows):
        f = np.flatnonzero(M[r0:r0 + rows])
        if not f.size:
            continue
        col = f % K
        h = f // K + r0 + flat[col]
        a, b = indptr_old[r0], indptr_old[r0] + f.size
        heads[a:b] = new_id[h]
        weights[a:b] = wtab[col]
        reverse[a:b] = indptr_old[h] + rank[h, K - 1 - col]
    G = Graph(pos[ok], np.r_[0, indptr_old[1:][ok]], heads, weights, metric, True)
    reverse.setflags(write=False)
    object.__setattr__(G, "_reverse", reverse)
    return G


def _free_vertices(free: FreeTest, shape, pos) -> np.ndarray:
    if free is None:
        return np.ones(pos.shape[0], bool)
    if callable(free):
        ok = np.asarray(free(pos), dtype=bool).reshape(-1)
        if ok.shape != (pos.shape[0],):
            raise InvalidGraphError(f"the free test returned {ok.shape[0]} values for "
                                    f"{pos.shape[0]} points", ok.shape)
        return ok
    mask = np.asarray(free)
    if mask.shape != shape:
        raise InvalidGraphError(f"free mask has shape {mask.shape}, the grid {shape}", mask.shape)
    return mask.astype(bool).reshape(-1)


def _grid_arcs(shape, idx, connectivity):
    """Candidate arcs between in-range grid vertices (both directions)."""
    shape_arr = np.asarray(shape)
    tails, heads = [], []
    flat = np.arange(idx.shape[0])
    if connectivity == "hex":
        odd = idx[:, 1] % 2 == 1
        even_offs = [(1, 0), (-1, 0), (0, 1), (0, -1), (-1, 1), (-1, -1)]
        odd_offs = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1)]
        groups = [(~odd, even_offs), (odd, odd_offs)]
    else:
        groups = [(np.ones(idx.shape[0], bool), OFFSETS[connectivity])]
    for rows, offs in groups:
        base = idx[rows]
        for off in np.asarray(offs):
            nb = base + off
            inside = np.all((nb >= 0) & (nb < shape_arr), axis=1)
            tails.append(flat[rows][inside])
            heads.append(np.ravel_multi_index(tuple(nb[inside].T), shape))
    return np.concatenate(tails), np.concatenate(heads)
