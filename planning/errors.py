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
  (:class:`topo.space.Space`); :class:`NotASpaceError`, also a ``TypeError``: the
  object given as a space is none;
- :class:`UnreachableError`: the request is well formed, but no path serves it;
- :class:`SearchBudgetError`, also an :class:`fpgroups.BudgetExceededError`: a search
  ran out of its ``max_seconds`` or ``max_states`` budget before it had found the
  classes asked for; the paths found until then are its ``partial``.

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

from fpgroups.errors import BudgetExceededError, FPGroupsError

__all__ = ["PlanningError", "InvalidGraphError", "NotAGraphError", "InvalidQueryError",
           "NotAFreeVertexError", "InvalidPathError", "InvalidSpaceError", "NotASpaceError",
           "UnreachableError", "SearchBudgetError"]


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

    def __reduce__(self):
        return (type(self), (str(self), self.value))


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


class NotASpaceError(InvalidSpaceError, TypeError):
    """The object given as a space has no ``presentation`` or no ``segment_words``."""


class UnreachableError(PlanningError):
    """The goal cannot be reached from the start.

    That is, within ``max_cost`` and in the class asked for.
    """


class SearchBudgetError(PlanningError, BudgetExceededError):
    """A search stopped at its budget before it had found the classes asked for.

    Raised by :func:`planning.homotopy_classes` and its wrappers when ``max_seconds``
    runs out or the state table would grow beyond ``max_states``: the search never
    returns fewer classes than asked for without saying so (a shorter list means the
    lifted graph has no more classes within ``max_cost``).

    Attributes
    ----------
    partial : list of HomotopyPath
        The paths found before the budget ran out (each optimal in its class).
    budget : str
        Which bound ran out: ``'max_seconds=...'`` or ``'max_states=...'``.
    value : object
        The bound's value.
    """

    def __init__(self, message: str, partial: object = None, budget: str = "",
                 value: object = None):
        PlanningError.__init__(self, message, value)
        self.partial = partial
        self.budget = budget

    def __reduce__(self):
        return (type(self), (str(self), self.partial, self.budget, self.value))
