"""Exceptions raised by planning.

Every planning error derives from :class:`PlanningError`, itself an
:class:`fpgroups.FPGroupsError` (and a ``ValueError``), so a caller can catch all of
fpgroups, topo and planning with one type, or planning alone. The leaves are named for
what went wrong, as networkx names ``NodeNotFound`` and ``NetworkXNoPath``, and carry the
offending value as ``value``:

- :class:`InvalidGraphError`: a graph's arrays, grid shape, connectivity or free mask
  are inconsistent (:class:`NotAGraphError`, also a ``TypeError``: the object given as
  a graph is none);
- :class:`InvalidQueryError`: a request's options are bad (``k``, heuristic, solver,
  scenario name); :class:`NotAFreeVertexError`: its start or goal is not a free vertex
  of the graph;
- :class:`InvalidPathError`: a path or robot motion given as input is malformed;
- :class:`InvalidSpaceError`: a space answered outside its contract
  (:class:`topo.space.Space`);
- :class:`UnreachableError`: the request is well formed, but no path serves it.

Examples
--------
>>> import planning
>>> try:
...     planning.grid_graph((3, 3), connectivity=5)
... except planning.InvalidGraphError as e:
...     print(e.value)
5
>>> issubclass(planning.NotAFreeVertexError, planning.PlanningError)
True
"""

from __future__ import annotations

from fpgroups.errors import FPGroupsError

__all__ = ["PlanningError", "InvalidGraphError", "NotAGraphError", "InvalidQueryError",
           "NotAFreeVertexError", "InvalidPathError", "InvalidSpaceError",
           "UnreachableError"]


class PlanningError(FPGroupsError, ValueError):
    """A planning request cannot be served (root of planning's errors).

    Raised as is only where no leaf fits (:func:`planning.braid_check.loop_braid` finding
    no offset that puts a loop in general position).

    Attributes
    ----------
    value : object
        The offending start, goal, vertex, option or array (None when not applicable).
    """

    def __init__(self, message: str, value: object = None):
        super().__init__(message)
        self.value = value


class InvalidGraphError(PlanningError):
    """A graph cannot be built.

    Causes: inconsistent CSR arrays, positions, metric, grid shape, connectivity, free
    mask or free test, or a joint graph too large or too small.
    """


class NotAGraphError(InvalidGraphError, TypeError):
    """The object given as a graph is not a planning Graph, JointGraph or networkx graph."""


class InvalidQueryError(PlanningError):
    """A request's options are bad.

    Causes: ``k`` or a count that is not positive, an unknown heuristic or scenario, a
    solver for another presentation, a missing arc, a point of the wrong dimension.
    """


class NotAFreeVertexError(InvalidQueryError):
    """A start or goal is not a free vertex of the graph.

    Causes: out of range, inside an obstacle, far from every vertex, or two robots on
    one vertex.
    """


class InvalidPathError(PlanningError):
    """A path or robot motion given as input is malformed.

    Causes: bad shape, no point, ends that differ, robots that collide, more robots
    than supported.
    """


class InvalidSpaceError(PlanningError):
    """A space answered outside its contract.

    Causes: letters out of range or segment offsets of the wrong length from
    ``segment_words``.
    """


class UnreachableError(PlanningError):
    """The goal cannot be reached from the start.

    That is, within ``max_cost`` and in the class asked for.
    """
