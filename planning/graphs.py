"""Discrete graphs of a configuration space, stored as arrays.

A :class:`Graph` is a directed graph in CSR form (``indptr``, ``indices``, ``weights``)
with a real position per vertex; an undirected graph stores each edge as two arcs.
:meth:`Graph.from_arcs` builds one from arc arrays, :meth:`Graph.from_networkx` from any
networkx graph with node positions. Everything is numpy work: no Python object per edge.

Regular grids over obstacles are built by :func:`planning.grids.grid_graph`; the product
graph of several robots is :class:`planning.joint.JointGraph` (:func:`joint_grid_graph`),
which generates its arcs on demand.

Examples
--------
>>> from planning import grid_graph
>>> G = grid_graph((3, 2), connectivity=4)
>>> G.n_vertices, G.n_arcs
(6, 14)
>>> G.neighbors(0).tolist()
[1, 2]
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from fpgroups.errors import MissingExtraError

from ._checks import finite_array
from .errors import InvalidGraphError, InvalidQueryError

__all__ = ["Graph"]


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Graph:
    """A directed graph with vertex positions, in CSR arrays (immutable).

    Parameters
    ----------
    positions : array (n, d)
        Coordinates of the vertices.
    indptr : int array (n + 1,)
        Arcs leaving vertex ``v`` are ``indptr[v]:indptr[v + 1]``.
    indices : int array (m,)
        Head of each arc.
    weights : float array (m,)
        Nonnegative cost of each arc.
    metric : {'euclidean', 'manhattan', None}
        A metric whose distance never exceeds the cost of a path between two vertices
        (so its distance to the goal is an admissible, consistent A* heuristic); None
        when no such metric is known.
    symmetric : bool
        True when every arc ``u -> v`` has the reverse arc ``v -> u`` of the same weight
        (its segment is then the same straight segment, traversed backwards).

    Raises
    ------
    InvalidGraphError
        If the arrays are inconsistent (shapes, out-of-range heads), a position is not
        finite, or a weight is negative or not finite.

    Examples
    --------
    >>> import numpy as np
    >>> G = Graph(np.array([[0., 0.], [1., 0.]]), np.array([0, 1, 2]), np.array([1, 0]),
    ...           np.array([1., 1.]))
    >>> G.tails().tolist(), G.symmetric
    ([0, 1], True)
    """

    positions: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray
    weights: np.ndarray
    metric: str | None = "euclidean"
    symmetric: bool | None = None

    def __post_init__(self):
        pos = finite_array(self.positions, "positions", InvalidGraphError)
        if pos.ndim != 2:
            raise InvalidGraphError(f"positions must be an (n, d) array, got shape {pos.shape}",
                                    pos.shape)
        n = pos.shape[0]
        try:
            indptr = np.asarray(self.indptr, dtype=np.int64)
            indices = np.asarray(self.indices, dtype=np.int64)
        except (TypeError, ValueError, OverflowError):
            raise InvalidGraphError("indptr and indices must be arrays of integers",
                                    "indptr/indices") from None
        weights = np.asarray(finite_array(self.weights, "weights", InvalidGraphError))
        if indptr.shape != (n + 1,) or indptr[0] != 0 or np.any(np.diff(indptr) < 0):
            raise InvalidGraphError(f"indptr must be a nondecreasing array of n + 1 = {n + 1} "
                                    "offsets starting at 0", indptr.shape)
        m = int(indptr[-1])
        if indices.shape != (m,) or weights.shape != (m,):
            raise InvalidGraphError(f"indices and weights must have indptr[-1] = {m} entries, "
                                    f"got {indices.shape} and {weights.shape}")
        if m and (indices.min() < 0 or indices.max() >= n):
            bad = int(indices[(indices < 0) | (indices >= n)][0])
            raise InvalidGraphError(f"arc head {bad} is not a vertex (0..{n - 1})", bad)
        if m and not np.all(weights >= 0):
            bad = int(np.flatnonzero(~(weights >= 0))[0])
            raise InvalidGraphError(f"arc {bad} has weight {weights[bad]}: weights must be "
                                    "nonnegative finite numbers", bad)
        if self.metric not in ("euclidean", "manhattan", None):
            raise InvalidGraphError(f"unknown metric {self.metric!r}", self.metric)
        for name, arr in (("positions", pos), ("indptr", indptr), ("indices", indices),
                          ("weights", weights)):
            object.__setattr__(self, name, _readonly(arr))
        if self.symmetric is None:
            object.__setattr__(self, "symmetric", self._is_symmetric())

    def __repr__(self) -> str:
        return (f"<Graph {self.n_vertices} vertices, {self.n_arcs} arcs, dim {self.dim}, "
                f"metric {self.metric!r}>")

    # -- basic queries -------------------------------------------------------------
    @property
    def n_vertices(self) -> int:
        """Number of vertices."""
        return self.positions.shape[0]

    @property
    def n_arcs(self) -> int:
        """Number of arcs (twice the number of edges of an undirected graph)."""
        return self.indices.shape[0]

    @property
    def dim(self) -> int:
        """Dimension of the vertex positions."""
        return self.positions.shape[1]

    def tails(self) -> np.ndarray:
        """Tail vertex of every arc."""
        return np.repeat(np.arange(self.n_vertices), np.diff(self.indptr))

    def neighbors(self, v: int) -> np.ndarray:
        """Heads of the arcs leaving ``v``."""
        return self.indices[self.indptr[v]:self.indptr[v + 1]]

    def arc(self, u: int, v: int) -> int:
        """Index of the arc ``u -> v``.

        Raises
        ------
        InvalidQueryError
            If there is no such arc.
        """
        lo, hi = self.indptr[u], self.indptr[u + 1]
        hit = np.flatnonzero(self.indices[lo:hi] == v)
        if not hit.size:
            raise InvalidQueryError(f"no arc {u} -> {v} in the graph", (u, v))
        return int(lo + hit[0])

    def expand(self, vertices: np.ndarray):
        """All arcs leaving ``vertices`` (vectorized).

        Returns
        -------
        src : int array
            Position in ``vertices`` of each arc's tail.
        heads, weights : arrays
        arcs : int array
            Arc indices (the keys of arc labels).
        """
        starts = self.indptr[vertices]
        counts = self.indptr[vertices + 1] - starts
        src = np.repeat(np.arange(len(vertices)), counts)
        first = np.cumsum(counts) - counts
        arcs = np.repeat(starts - first, counts) + np.arange(src.shape[0])
        return src, self.indices[arcs], self.weights[arcs], arcs

    def points(self, nodes: Sequence[int]) -> np.ndarray:
        """Positions of a vertex sequence, shape (T, d)."""
        return self.positions[np.asarray(nodes, dtype=np.int64)]

    def nearest(self, point) -> int:
        """Return the vertex nearest to ``point`` (lowest index among equally near ones).

        Raises
        ------
        InvalidQueryError
            If ``point`` has the wrong dimension or a coordinate that is not finite (a NaN
            would otherwise be "nearest" to vertex 0), or the graph has no vertex.
        """
        p = finite_array(point, "point").reshape(-1)
        if p.shape != (self.dim,):
            raise InvalidQueryError(f"a point of this graph has {self.dim} coordinates, got "
                                    f"{p.tolist()}", point)
        if not self.n_vertices:
            raise InvalidQueryError("the graph has no vertex to be nearest to a point",
                                    p.tolist())
        return int(np.argmin(((self.positions - p) ** 2).sum(1)))

    def heuristic(self, goal: int, kind: str | None) -> Callable[[np.ndarray], np.ndarray]:
        """Distance to ``goal`` in the metric ``kind`` as a function of vertex arrays."""
        if kind is None:
            return lambda v: np.zeros(len(v))
        diff = self.positions - self.positions[goal]
        h = np.sqrt((diff ** 2).sum(1)) if kind == "euclidean" else np.abs(diff).sum(1)
        return h.__getitem__

    # -- conversions ---------------------------------------------------------------
    @classmethod
    def from_arcs(cls, positions, tails, heads, weights, metric: str | None = "euclidean",
                  symmetric: bool | None = None) -> Graph:
        """Build a graph from arc arrays.

        The arcs are sorted by tail, then head; duplicates keep the cheapest arc.

        Examples
        --------
        >>> G = Graph.from_arcs([[0, 0], [1, 0], [2, 0]], [0, 1, 2, 1], [1, 0, 1, 2],
        ...                     [1., 1., 1., 1.])
        >>> G.neighbors(1).tolist()
        [0, 2]
        """
        positions = finite_array(positions, "positions", InvalidGraphError)
        if positions.ndim != 2:
            raise InvalidGraphError("positions must be an (n, d) array, got shape "
                                    f"{positions.shape}", positions.shape)
        n = positions.shape[0]
        try:
            tails = np.asarray(tails, dtype=np.int64).reshape(-1)
            heads = np.asarray(heads, dtype=np.int64).reshape(-1)
        except (TypeError, ValueError, OverflowError):
            raise InvalidGraphError("tails and heads must be arrays of vertex ids",
                                    "tails/heads") from None
        weights = finite_array(weights, "weights", InvalidGraphError).reshape(-1)
        if not tails.shape == heads.shape == weights.shape:
            raise InvalidGraphError(f"tails, heads and weights must have one entry per arc, "
                                    f"got {tails.shape[0]}, {heads.shape[0]} and "
                                    f"{weights.shape[0]}", (tails.shape, heads.shape,
                                                            weights.shape))
        order = np.lexsort((weights, heads, tails))
        tails, heads, weights = tails[order], heads[order], weights[order]
        keep = np.ones(tails.shape[0], bool)
        keep[1:] = (tails[1:] != tails[:-1]) | (heads[1:] != heads[:-1])
        tails, heads, weights = tails[keep], heads[keep], weights[keep]
        if tails.size and (tails.min() < 0 or tails.max() >= n):
            raise InvalidGraphError(f"an arc tail is not a vertex (0..{n - 1})")
        indptr = np.zeros(n + 1, np.int64)
        np.cumsum(np.bincount(tails, minlength=n), out=indptr[1:])
        return cls(positions, indptr, heads, weights, metric, symmetric)

    @classmethod
    def from_networkx(cls, G, pos: str = "pos", weight: str | None = "weight",
                      metric: str | None = "euclidean") -> Graph:
        """Convert a networkx graph whose nodes carry positions.

        Nodes are numbered in ``G.nodes`` order (``graph.nodes_of`` is not kept: use
        ``list(G.nodes)`` to map back). An edge without ``weight`` costs the Euclidean
        length of its segment.

        Raises
        ------
        InvalidGraphError
            If a node has no position attribute, or positions or weights that are not
            finite numbers.

        Examples
        --------
        >>> import networkx as nx
        >>> H = nx.path_graph(3)
        >>> nx.set_node_attributes(H, {i: (float(i), 0.0) for i in H}, "pos")
        >>> Graph.from_networkx(H).n_arcs
        4
        """
        nodes = list(G.nodes)
        index = {u: i for i, u in enumerate(nodes)}
        try:
            positions = finite_array([G.nodes[u][pos] for u in nodes], f"node {pos!r}",
                                     InvalidGraphError)
            positions = positions.reshape(len(nodes), -1) if nodes else np.zeros((0, 2))
        except KeyError:
            missing = next(u for u in nodes if pos not in G.nodes[u])
            raise InvalidGraphError(f"node {missing!r} has no {pos!r} attribute", missing) from None
        tails, heads, weights = [], [], []
        directed = G.is_directed()
        for u, v, data in G.edges(data=True):
            a, b = index[u], index[v]
            w = data.get(weight) if weight else None
            if w is None:
                w = float(np.linalg.norm(positions[a] - positions[b]))
            tails.append(a), heads.append(b), weights.append(w)
            if not directed:
                tails.append(b), heads.append(a), weights.append(w)
        return cls.from_arcs(positions, tails, heads, weights, metric)

    def to_networkx(self):
        """Return a ``networkx.DiGraph`` with ``pos`` and ``weight`` attributes."""
        # a base dependency, imported here because it takes longer than all of planning
        import networkx as nx
        D = nx.DiGraph()
        for v, p in enumerate(self.positions):
            D.add_node(v, pos=tuple(p.tolist()))
        D.add_weighted_edges_from(zip(self.tails().tolist(), self.indices.tolist(),
                                      self.weights.tolist(), strict=True))
        return D

    def to_scipy(self):
        """Return the weighted adjacency as a ``scipy.sparse.csr_matrix`` (needs scipy).

        Raises
        ------
        MissingExtraError
            If scipy is not installed.
        """
        try:
            from scipy.sparse import csr_matrix
        except ImportError:
            raise MissingExtraError("planning.Graph.to_scipy", "scipy", "scipy") from None
        return csr_matrix((self.weights, self.indices, self.indptr),
                          shape=(self.n_vertices, self.n_vertices))

    def _is_symmetric(self) -> bool:
        n = self.n_vertices
        t = self.tails()
        fwd = t * n + self.indices
        back = self.indices * n + t
        o1, o2 = np.argsort(fwd, kind="stable"), np.argsort(back, kind="stable")
        return bool(np.array_equal(fwd[o1], back[o2])
                    and np.array_equal(self.weights[o1], self.weights[o2]))

    def reverse_arcs(self) -> np.ndarray:
        """For a symmetric graph, the index of the reverse of every arc (cached).

        CSR arcs are sorted by (tail, head); a stable sort by head lists them by
        (head, tail), which for a symmetric arc set is the CSR order of the reversed
        arcs: the ``i``-th of that list is the reverse of arc ``i``.
        """
        rev = getattr(self, "_reverse", None)
        if rev is None:
            rev = np.argsort(self.indices, kind="stable")
            rev.setflags(write=False)
            object.__setattr__(self, "_reverse", rev)
        return rev
