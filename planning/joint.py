"""The joint graph of several robots moving on one base graph, generated on demand.

A joint vertex is an ordered tuple of distinct base vertices (one per robot), numbered
``r_0 + n r_1 + n^2 r_2 + ...`` for a base graph of ``n`` vertices (so vertex ids range
over ``n ** n_robots``, configurations with two robots on one vertex being isolated
ids). A joint arc moves every robot along an arc of the base graph or keeps it in place
(at least one robot moves), provided no two robots meet while all of them move at once,
straight and at constant speed (this removes arcs ending on a shared vertex and swaps
along one edge). Its cost is the sum of the moving robots' arc weights: on a 4-connected
unit grid, the paper's Manhattan sum.

Arcs are never stored: :meth:`JointGraph.expand` generates the arcs of a batch of
vertices with numpy from a padded table of base moves, so building the graph is
instantaneous whatever its size (the 7x7, 3-robot graph of the paper has 49^3 ids and
joint degree up to 124). :meth:`JointGraph.to_graph` materializes it when wanted.

Examples
--------
>>> from planning import grid_graph, joint_grid_graph
>>> J = joint_grid_graph(grid_graph((2, 2), connectivity=4), 2)
>>> J.n_vertices, J.max_degree
(16, 8)
>>> src, heads, w, moves = J.expand(J.encode([[0, 3]]))
>>> sorted(J.decode(heads).tolist())
[[0, 1], [0, 2], [1, 2], [1, 3], [2, 1], [2, 3]]
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ._checks import finite_array
from .errors import InvalidGraphError, InvalidQueryError, NotAFreeVertexError, NotAGraphError
from .graphs import Graph

__all__ = ["JointGraph", "joint_grid_graph"]

#: largest id space a joint graph may have (the search keeps per-vertex arrays of it)
MAX_JOINT_IDS = 1 << 31


@dataclass(frozen=True, eq=False)
class JointGraph:
    """Product graph of ``n_robots`` robots on ``base`` (see the module docstring).

    Attributes
    ----------
    base : Graph
    n_robots : int
    stay : bool
        Whether a robot may stay in place while others move.

    Raises
    ------
    NotAGraphError
        If ``base`` is not a :class:`~planning.graphs.Graph`.
    InvalidGraphError
        If the robots cannot stand on distinct vertices, or the id space exceeds
        :data:`MAX_JOINT_IDS`.
    """

    base: Graph
    n_robots: int
    stay: bool = True

    def __post_init__(self):
        if not isinstance(self.base, Graph):
            raise NotAGraphError("the base of a joint graph must be a planning.Graph",
                                 type(self.base).__name__)
        N, n = int(self.n_robots), self.base.n_vertices
        if N < 1 or N > n:
            raise InvalidGraphError(f"{N} robots cannot stand on distinct vertices of a "
                                    f"{n}-vertex graph", N)
        if float(n) ** N > MAX_JOINT_IDS:
            raise InvalidGraphError(f"{n}^{N} joint vertex ids exceed {MAX_JOINT_IDS}; use a "
                                    "coarser base graph", n ** N)
        deg = np.diff(self.base.indptr)
        D = int(deg.max()) if n else 0
        opts = D + (1 if self.stay else 0)
        nbr = np.full((n, opts), -1, np.int64)
        wt = np.zeros((n, opts))
        col = np.arange(self.base.n_arcs) - np.repeat(self.base.indptr[:-1], deg)
        tails = self.base.tails()
        nbr[tails, col] = self.base.indices
        wt[tails, col] = self.base.weights
        if self.stay:
            nbr[:, D] = np.arange(n)
        combos = np.array(list(itertools.product(range(opts), repeat=N)), np.int64)
        if self.stay:
            combos = combos[~np.all(combos == D, axis=1)]
        object.__setattr__(self, "n_robots", N)
        object.__setattr__(self, "_nbr", nbr)
        object.__setattr__(self, "_wt", wt)
        object.__setattr__(self, "_combos", combos)
        object.__setattr__(self, "_radix", n ** np.arange(N, dtype=np.int64))
        object.__setattr__(self, "_conflicts", _conflicting_moves(self.base))

    def __repr__(self) -> str:
        return (f"<JointGraph {self.n_robots} robots on {self.base!r}, "
                f"{self.n_vertices} ids, {self.max_degree} moves per vertex>")

    # -- ids ------------------------------------------------------------------------
    @property
    def n_vertices(self) -> int:
        """Size of the joint id space, ``n ** n_robots``."""
        return self.base.n_vertices ** self.n_robots

    @property
    def max_degree(self) -> int:
        """Number of joint moves generated per vertex before validity filtering."""
        return self._combos.shape[0]

    @property
    def metric(self) -> str | None:
        """The base graph's metric (sums of per-robot distances are admissible)."""
        return self.base.metric

    def encode(self, configs) -> np.ndarray:
        """Joint ids of configurations given as base vertex tuples, shape (m, N).

        Raises
        ------
        NotAFreeVertexError
            If a base vertex is out of range.
        """
        c = np.asarray(configs, dtype=np.int64).reshape(-1, self.n_robots)
        if c.size and (c.min() < 0 or c.max() >= self.base.n_vertices):
            raise NotAFreeVertexError(f"base vertex out of range in {c.tolist()}", c.tolist())
        return self._encode(c)

    def _encode(self, c: np.ndarray) -> np.ndarray:
        out = c[..., -1].copy()
        n = self.base.n_vertices
        for i in range(self.n_robots - 2, -1, -1):
            out *= n
            out += c[..., i]
        return out

    def decode(self, ids) -> np.ndarray:
        """Decode joint ids into base vertex tuples (m, N)."""
        rest = np.asarray(ids, dtype=np.int64).reshape(-1)
        n = self.base.n_vertices
        out = np.empty((rest.shape[0], self.n_robots), np.int64)
        for i in range(self.n_robots):
            rest, out[:, i] = np.divmod(rest, n)
        return out

    def is_free(self, ids) -> np.ndarray:
        """Return True where no two robots share a base vertex."""
        r = np.sort(self.decode(ids), axis=1)
        return np.all(r[:, 1:] != r[:, :-1], axis=1)

    def points(self, nodes) -> np.ndarray:
        """Robot positions along a joint vertex sequence, shape (T, N, d)."""
        return self.base.positions[self.decode(nodes)]

    def nearest(self, config) -> int:
        """Joint id of the configuration nearest to robot positions ``config`` (N, d).

        Raises
        ------
        InvalidQueryError
            If ``config`` is not ``n_robots`` points of the base graph, or has a
            coordinate that is not finite.
        """
        c = finite_array(config, "config")
        if c.size != self.n_robots * self.base.dim:
            raise InvalidQueryError(f"a configuration of {self.n_robots} robots has "
                                    f"{self.n_robots} x {self.base.dim} coordinates, got "
                                    f"shape {c.shape}", c.shape)
        c = c.reshape(self.n_robots, -1)
        return int(self.encode([[self.base.nearest(p) for p in c]])[0])

    # -- arcs -----------------------------------------------------------------------
    def expand(self, vertices: np.ndarray):
        """All valid joint arcs leaving ``vertices`` (collision-free starts assumed).

        Returns
        -------
        src : int array
            Position in ``vertices`` of each arc's tail.
        heads, weights : arrays
        moves : int array
            ``tail * max_degree + combo``: a key naming the arc.
        """
        vertices = np.asarray(vertices, dtype=np.int64)
        src, heads, weights, combo, _, _ = self.arcs(vertices)
        return src, heads, weights, vertices[src] * self.max_degree + combo

    def arcs(self, vertices: np.ndarray):
        """Like :meth:`expand`, with the robots' base vertices at both ends of each arc.

        Returns
        -------
        src, heads, weights : arrays
            As :meth:`expand` (arcs grouped by tail, in ``vertices`` order).
        combo : int array
            Index of each arc's move among the :attr:`max_degree` candidate moves.
        starts, ends : int arrays (K, n_robots)
            Base vertex of every robot at the tail and at the head.

        Examples
        --------
        >>> from planning import grid_graph, joint_grid_graph
        >>> J = joint_grid_graph(grid_graph((2, 1), connectivity=4), 1)
        >>> src, heads, w, combo, starts, ends = J.arcs(J.encode([[0]]))
        >>> heads.tolist(), starts.tolist(), ends.tolist()
        ([1], [[0]], [[1]])
        """
        vertices = np.asarray(vertices, dtype=np.int64)
        r = self.decode(vertices)                                       # (B, N)
        M, N = self.max_degree, self.n_robots
        # per robot: the base vertex reached by each candidate move, (B, M); one 2-D
        # gather per robot is much cheaper than one (B, M, N) fancy index
        cand = [self._nbr[r[:, i]][:, self._combos[:, i]] for i in range(N)]
        ok = cand[0] >= 0
        for c in cand[1:]:
            ok &= c >= 0
        flat = np.flatnonzero(ok)
        src, combo = np.divmod(flat, M)
        starts = r[src]
        ends = np.empty_like(starts)
        for i in range(N):
            ends[:, i] = cand[i].ravel()[flat]
        keep = ~self._meet(starts, ends)
        if not keep.all():
            src, combo, starts, ends = src[keep], combo[keep], starts[keep], ends[keep]
        opts = self._nbr.shape[1]
        wt = self._wt.ravel()
        weights = wt[starts[:, 0] * opts + self._combos[combo, 0]]
        for i in range(1, N):
            weights = weights + wt[starts[:, i] * opts + self._combos[combo, i]]
        return src, self._encode(ends), weights, combo, starts, ends

    def _meet(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """Return True where two robots moving straight at constant speed ever coincide.

        Same end vertex and swaps along one edge are tested directly; any other meeting
        (edges crossing inside, an edge through a vertex where a robot stays) is looked
        up in the precomputed table of conflicting arc pairs of the base graph (empty for
        grids whose edges meet only at vertices, such as 4-connected and hexagonal).
        """
        hit = np.zeros(starts.shape[0], bool)
        conflicts = self._conflicts
        n = self.base.n_vertices
        for i, j in itertools.combinations(range(self.n_robots), 2):
            hit |= (ends[:, i] == ends[:, j]) | ((ends[:, i] == starts[:, j])
                                                 & (ends[:, j] == starts[:, i]))
            if conflicts.size:
                key = ((starts[:, i] * n + ends[:, i]) * n + starts[:, j]) * n + ends[:, j]
                pos = np.searchsorted(conflicts, key)
                hit |= conflicts[np.minimum(pos, conflicts.size - 1)] == key
        return hit

    def segments(self, moves: np.ndarray):
        """Start and end robot positions (K, N, d) of the arcs named by ``moves``."""
        tails, combo = np.divmod(np.asarray(moves, dtype=np.int64), self.max_degree)
        uniq, inv = np.unique(tails, return_inverse=True)
        r = self.decode(uniq)[inv.reshape(-1)]
        ends = self._nbr[r, self._combos[combo]]
        return self.base.positions[r], self.base.positions[ends]

    def heuristic(self, goal: int, kind: str | None) -> Callable[[np.ndarray], np.ndarray]:
        """Sum over robots of the base ``kind`` distance to the robot's goal vertex."""
        goals = self.decode([goal])[0]
        per = [self.base.heuristic(int(g), kind) for g in goals]
        if kind is None:
            return lambda v: np.zeros(len(v))
        tables = np.stack([np.asarray(h(np.arange(self.base.n_vertices))) for h in per])

        def h(v):
            r = self.decode(v)
            return tables[np.arange(self.n_robots), r].sum(1)
        return h

    def to_graph(self, chunk: int = 8192) -> Graph:
        """Materialize the joint graph as a :class:`Graph`.

        Positions are flattened to ``(n ** N, N * d)``; configurations with a shared
        vertex have no arcs.
        """
        ids = np.arange(self.n_vertices, dtype=np.int64)
        ids = ids[self.is_free(ids)]
        tails, heads, weights = [], [], []
        for lo in range(0, ids.shape[0], chunk):
            part = ids[lo:lo + chunk]
            src, h, w, _ = self.expand(part)
            tails.append(part[src]), heads.append(h), weights.append(w)
        pos = self.points(np.arange(self.n_vertices)).reshape(self.n_vertices, -1)
        return Graph.from_arcs(pos, np.concatenate(tails), np.concatenate(heads),
                               np.concatenate(weights), metric="euclidean", symmetric=True)


def _conflicting_moves(base: Graph, chunk: int = 2048) -> np.ndarray:
    """Return the sorted keys of the pairs of moves along which two robots meet.

    A pair of moves ``a -> b`` and ``c -> d`` (arcs or stays ``a -> a``, ``a != c``,
    ``b != d``, not a swap) has key ``((a * n + b) * n + c) * n + d``; two robots moving
    at once along them meet when the edges cross or an edge runs through a vertex.
    """
    n = base.n_vertices
    tails = np.r_[base.tails(), np.arange(n)]
    heads = np.r_[base.indices, np.arange(n)]
    P = base.positions
    a, d = P[tails], P[heads] - P[tails]
    reach = np.sqrt((d * d).sum(1))
    scale = 1e-18 * max(1.0, float(np.abs(P).max()) ** 2) if P.size else 0.0
    keys = []
    for lo in range(0, tails.shape[0], chunk):
        i = np.arange(lo, min(lo + chunk, tails.shape[0]))
        a0 = a[i, None, :] - a[None, :, :]
        dd = d[i, None, :] - d[None, :, :]
        near = (np.sqrt((a0 * a0).sum(2)) <= reach[i, None] + reach[None, :] + 1e-9)
        near &= (tails[i, None] != tails[None, :]) & (heads[i, None] != heads[None, :])
        near &= ~((heads[i, None] == tails[None, :]) & (tails[i, None] == heads[None, :]))
        ii, jj = np.nonzero(near)
        if not ii.size:
            continue
        a0, dd = a0[ii, jj], dd[ii, jj]
        den = (dd * dd).sum(1)
        t = np.clip(-(a0 * dd).sum(1) / np.where(den > 0, den, 1.0), 0.0, 1.0)
        gap = a0 + t[:, None] * dd
        meet = (gap * gap).sum(1) <= scale
        e1, e2 = i[ii[meet]], jj[meet]
        keys.append(((tails[e1] * n + heads[e1]) * n + tails[e2]) * n + heads[e2])
    return np.unique(np.concatenate(keys)) if keys else np.zeros(0, np.int64)


def joint_grid_graph(base: Graph, n_robots: int, stay: bool = True) -> JointGraph:
    """Build the joint graph of ``n_robots`` robots on ``base`` (see :class:`JointGraph`).

    Examples
    --------
    >>> from planning import grid_graph
    >>> J = joint_grid_graph(grid_graph((7, 7), connectivity=4), 3)
    >>> J.n_vertices, J.max_degree
    (117649, 124)
    """
    return JointGraph(base, n_robots, stay)
