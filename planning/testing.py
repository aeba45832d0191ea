"""Checks for planning results: the validator every test of a planner should call.

Part of the property-testing kit (:mod:`fpgroups.testing` for groups, :mod:`topo.testing`
for loops in the spaces). A planner's answer is not compared with one fixed path, since
ties between equally short paths may break either way; instead :func:`validate_path`
checks every property an answer must have, in the manner of networkx's tests, which
recompute a returned path's length.

Examples
--------
>>> import numpy as np
>>> from topo import PlanarSpace
>>> from planning import grid_graph, homotopy_classes
>>> from planning.testing import validate_path
>>> space = PlanarSpace(disks=[((2.0, 2.0), 0.6)])
>>> G = grid_graph((5, 5), space=space, connectivity=8)
>>> s, g = G.nearest((0, 0)), G.nearest((4, 4))
>>> paths = homotopy_classes(G, s, g, space, k=2)
>>> [round(validate_path(G, space, p, s, g), 3) for p in paths]
[6.243, 6.243]
"""

from __future__ import annotations

import numpy as np

from .errors import PlanningError

__all__ = ["validate_path"]


def validate_path(graph, space, path, start, goal, *, rtol: float = 1e-9) -> float:
    """Assert the properties every path a planner returns must have; return its cost.

    Checks, in order: the path starts at ``start`` and ends at ``goal``; consecutive
    nodes are joined by arcs of ``graph`` (a :class:`~planning.Graph`, or a
    :class:`~planning.JointGraph` through its ``expand``); ``path.cost`` is the sum of
    those arcs' weights (the graph's metric) to relative tolerance ``rtol``;
    ``path.points`` are the nodes' positions; every segment of the polyline is free in
    ``space`` (``space.free_segments``); and ``path.word`` is ``space.word`` of the
    polyline.

    Parameters
    ----------
    graph : Graph or JointGraph
    space : a topo space (``free_segments``, ``word``)
    path : HomotopyPath
        With ``nodes``, ``points``, ``cost`` and ``word``.
    start, goal : int
        Vertex (or joint vertex) ids.
    rtol : float
        Relative tolerance of the cost check.

    Returns
    -------
    float
        The cost recomputed from the arc weights.

    Raises
    ------
    AssertionError
        Naming the first property that fails, with the offending nodes or values.
    """
    nodes = list(path.nodes)
    if not nodes:
        raise AssertionError("the path has no nodes")
    if nodes[0] != start or nodes[-1] != goal:
        raise AssertionError(f"the path runs from {nodes[0]} to {nodes[-1]}, "
                             f"not from {start} to {goal}")
    cost = 0.0
    for k, (u, v) in enumerate(zip(nodes, nodes[1:], strict=False)):
        cost += _arc_weight(graph, u, v, k)
    if not abs(cost - path.cost) <= rtol * max(1.0, abs(cost)):
        raise AssertionError(f"the path's cost {path.cost!r} is not the sum {cost!r} of its "
                             "arc weights")
    points = np.asarray(path.points)
    expected = graph.points(nodes)
    if points.shape != expected.shape or not np.array_equal(points, expected):
        raise AssertionError("the path's points are not the positions of its nodes")
    if len(points) > 1:
        free = np.asarray(space.free_segments(points[:-1], points[1:]), bool)
        if not free.all():
            k = int(np.flatnonzero(~free)[0])
            raise AssertionError(f"segment {k} of the path ({nodes[k]} -> {nodes[k + 1]}) "
                                 "meets an obstacle")
    word = space.word(points)
    if word != path.word:
        fmt = space.presentation.format
        raise AssertionError(f"the path's word {fmt(path.word)} is not the word "
                             f"{fmt(word)} of its polyline")
    return cost


def _arc_weight(graph, u, v, k: int) -> float:
    """Return the weight of arc ``u -> v`` (the path's k-th); raise AssertionError if none."""
    if hasattr(graph, "arc"):
        try:
            return float(graph.weights[graph.arc(u, v)])
        except PlanningError:
            raise AssertionError(f"step {k} of the path, {u} -> {v}, is not an arc of the "
                                 "graph") from None
    _, heads, weights, _ = graph.expand(np.array([u]))
    hit = np.flatnonzero(heads == v)
    if hit.size != 1:
        raise AssertionError(f"step {k} of the path, {u} -> {v}, is not a joint move of the "
                             f"graph ({hit.size} matching moves)")
    return float(weights[hit[0]])
