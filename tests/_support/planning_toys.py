"""Tiny spaces implementing the topo contract, for testing planning independently of topo.

``DiskRaySpace``: the plane minus closed disks, with one vertical ray upwards from each
centre; crossing ray i from its right (x >= cx) to its left is letter +(i+1) (half-open
rule: a point with x == cx counts as right of the ray). The group is free.
"""

from __future__ import annotations

import numpy as np

import fpgroups as fg
from fpgroups import Word


class DiskRaySpace:
    def __init__(self, disks):
        self.disks = [(float(x), float(y), float(r)) for (x, y), r in disks]
        n = len(self.disks)
        self.presentation = fg.Presentation.parse(
            "<" + ", ".join(f"u{i + 1}" for i in range(n)) + ">")

    def free_points(self, p):
        p = np.asarray(p, dtype=float).reshape(-1, 2)
        ok = np.ones(p.shape[0], bool)
        for x, y, r in self.disks:
            ok &= np.hypot(p[:, 0] - x, p[:, 1] - y) > r
        return ok

    def free_segments(self, s, e):
        s, e = np.asarray(s, float).reshape(-1, 2), np.asarray(e, float).reshape(-1, 2)
        d = e - s
        ok = np.ones(s.shape[0], bool)
        for x, y, r in self.disks:
            c = np.array([x, y])
            dd = (d * d).sum(1)
            t = np.clip(((c - s) * d).sum(1) / np.where(dd > 0, dd, 1), 0, 1)
            q = s + t[:, None] * d
            ok &= np.hypot(q[:, 0] - x, q[:, 1] - y) > r
        return ok

    def segment_words(self, s, e):
        s, e = np.asarray(s, float).reshape(-1, 2), np.asarray(e, float).reshape(-1, 2)
        m = s.shape[0]
        seg, par, let = [], [], []
        for i, (x, y, _r) in enumerate(self.disks):
            rs, re = s[:, 0] >= x, e[:, 0] >= x
            change = rs != re
            dx = np.where(change, e[:, 0] - s[:, 0], 1.0)
            t = (x - s[:, 0]) / dx
            yc = s[:, 1] + t * (e[:, 1] - s[:, 1])
            hit = change & (yc > y)
            k = np.flatnonzero(hit)
            seg.append(k), par.append(t[k]), let.append(np.where(rs[k], i + 1, -(i + 1)))
        seg, par, let = np.concatenate(seg), np.concatenate(par), np.concatenate(let)
        order = np.lexsort((par, seg))
        seg, let = seg[order], let[order]
        offsets = np.zeros(m + 1, np.int64)
        np.cumsum(np.bincount(seg, minlength=m), out=offsets[1:])
        return offsets, let.astype(np.int64)

    def word(self, path):
        p = np.asarray(path, float)
        if len(p) < 2:
            return Word()
        _, letters = self.segment_words(p[:-1], p[1:])
        return Word(letters.tolist())


def baseline_graph(graph, space):
    """The straightforward graph: a networkx DiGraph with a 'word' tuple on every arc."""
    import networkx as nx
    tails, heads = graph.tails(), graph.indices
    offsets, letters = space.segment_words(graph.positions[tails], graph.positions[heads])
    D = nx.DiGraph()
    D.add_nodes_from(range(graph.n_vertices))
    arcs = zip(tails.tolist(), heads.tolist(), graph.weights.tolist(), strict=True)
    for a, (u, v, w) in enumerate(arcs):
        D.add_edge(u, v, weight=w, word=tuple(letters[offsets[a]:offsets[a + 1]].tolist()))
    return D


def baseline_classes(D, positions, start, goal, k, *, astar=True, key=None, loops=False):
    """The straightforward planner: heapq over (vertex, freely reduced word) states.

    ``key`` maps a word tuple to a class key (default: the word itself, i.e. free
    reduction). Returns [(cost, word tuple)] for the first k distinct keys at the goal.
    """
    import heapq
    from fpgroups.words import free_reduce
    goal_p = positions[goal]
    h = (lambda v: float(np.hypot(*(positions[v] - goal_p)))) if astar else (lambda v: 0.0)
    key = key or (lambda w: w)
    heap = [(h(start), 0.0, start, ())]
    best, closed, found, tick = {}, set(), [], 0
    while heap and len(found) < k:
        f, g, v, w = heapq.heappop(heap)
        state = (v, key(w))
        if state in closed:
            continue
        closed.add(state)
        if v == goal and not (loops and not w):
            found.append((g, w))
        for u, data in D[v].items():
            w2 = free_reduce(w + data["word"])
            s2 = (u, key(w2))
            g2 = g + data["weight"]
            if s2 not in closed and g2 < best.get(s2, np.inf):
                best[s2] = g2
                tick += 1
                heapq.heappush(heap, (g2 + h(u), g2, u, w2))
    return found


def baseline_robots(J, space, start, goal, k, key=None, astar=True):
    """The straightforward robots planner: heapq over (joint vertex, key(word)) states,
    arcs generated per popped state, Manhattan-sum A* heuristic.

    ``key`` maps a freely reduced word tuple to a class key (default: the word: free
    reduction; e.g. ``lambda w: dehn.reduce(Word(w)).letters`` for Dehn keys). Returns
    ``[(cost, word tuple, joint vertex list)]`` for the first k keys reaching the goal.
    """
    import heapq
    from fpgroups.words import free_reduce
    key = key or (lambda w: w)
    h = J.heuristic(goal, "manhattan" if astar else None)
    heap = [(float(h(np.array([start]))[0]), 0.0, start, ())]
    best, closed, parent, found = {}, set(), {}, []
    while heap and len(found) < k:
        f, g, v, w = heapq.heappop(heap)
        state = (v, key(w))
        if state in closed:
            continue
        closed.add(state)
        if v == goal:
            nodes, s = [], state
            while s is not None:
                nodes.append(s[0])
                s = parent.get(s)
            found.append((g, w, nodes[::-1]))
        _, heads, wts, moves = J.expand(np.array([v]))
        s, e = J.segments(moves)
        off, let = space.segment_words(s, e)
        hh = h(heads)
        for a, (u, c) in enumerate(zip(heads.tolist(), wts.tolist(), strict=True)):
            w2 = free_reduce(w + tuple(let[off[a]:off[a + 1]].tolist()))
            s2 = (u, key(w2))
            g2 = g + c
            if s2 not in closed and g2 < best.get(s2, np.inf):
                best[s2] = g2
                parent[s2] = state
                heapq.heappush(heap, (g2 + hh[a], g2, u, w2))
    return found
