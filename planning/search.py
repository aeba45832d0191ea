"""Optimal paths in distinct homotopy classes: the public face of the h-augmented search.

:func:`homotopy_classes` returns the ``k`` cheapest paths from ``start`` to ``goal``
whose words lie in pairwise distinct classes of the space's group, cheapest first;
:func:`iter_homotopy_classes` yields them lazily; :func:`shortest_path_in_class` and
:func:`shortest_loops` are thin wrappers. All run the one kernel of
:mod:`planning.kernel` (the paper's section 2.4: states (vertex, class), an arc with no
letters keeps the class, an arc with letters moves to the class of the product).

Examples
--------
>>> import numpy as np
>>> import fpgroups as fg
>>> from planning import grid_graph, homotopy_classes
>>> class Pole:
...     '''The plane minus the disk |p - (2, 1.5)| < 0.3; the ray x = 2, y > 1.5.'''
...     presentation = fg.Presentation.parse("<u>")
...     def free_points(self, p):
...         return np.hypot(p[..., 0] - 2, p[..., 1] - 1.5) >= 0.3
...     def free_segments(self, s, e):  # enough for unit grid segments
...         return self.free_points(s) & self.free_points(e) & self.free_points((s + e) / 2)
...     def segment_words(self, s, e):  # right (x >= 2) to left above the pole is u
...         rs, re = s[:, 0] >= 2, e[:, 0] >= 2
...         dx = np.where(rs != re, e[:, 0] - s[:, 0], 1.0)
...         y = s[:, 1] + (2 - s[:, 0]) / dx * (e[:, 1] - s[:, 1])
...         sign = np.where((rs != re) & (y > 1.5), np.where(rs, 1, -1), 0)
...         return np.r_[0, np.cumsum(sign != 0)], sign[sign != 0]
>>> G = grid_graph((5, 4), connectivity=4, space=Pole())
>>> paths = homotopy_classes(G, (0, 1), (4, 1), Pole(), k=3)
>>> [(p.cost, p.format()) for p in paths]
[(4.0, '1'), (6.0, 'u^-1'), (10.0, 'u')]
"""

from __future__ import annotations

import itertools
import sys
import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

import fpgroups as fg
from fpgroups import Presentation, Word
from fpgroups.errors import VerificationError

from ._checks import cost_bound, finite_array, positive_float, positive_int
from .classes import ClassTable
from .errors import (InvalidGraphError, InvalidQueryError, NotAFreeVertexError,
                     NotAGraphError, NotASpaceError, SearchBudgetError, UnreachableError)
from .graphs import Graph
from .joint import JointGraph
from .kernel import DEFAULT_MAX_STATES, Budget, LiftedSearch
from .labels import LabelledGraph

if TYPE_CHECKING:
    from topo.space import Space

__all__ = ["HomotopyPath", "homotopy_classes", "iter_homotopy_classes",
           "shortest_path_in_class", "shortest_loops", "ClassesMayRepeatWarning"]


class ClassesMayRepeatWarning(UserWarning):
    """The solver is incomplete: two returned paths may lie in the same class."""


@dataclass(frozen=True, eq=False)
class HomotopyPath:
    """One optimal path of a class (immutable).

    Attributes
    ----------
    cost : float
        Sum of the arc weights.
    nodes : tuple of int
        Vertex sequence (joint ids for a joint graph).
    points : array (T, d) or (T, N, d)
        Positions along the path (read-only).
    word : Word
        The path's word, from the space's segment words of its segments.
    normal_form : Word
        The solver's normal form of ``word`` (canonical when the solver is).
    class_id : int
        The class's id in the search that found it (0 = identity).
    distinct : bool or None
        True when proven distinct from every path returned before it; None when the
        solver could not decide for some earlier path.
    presentation : Presentation
    method : str
        The solver's method.
    """

    cost: float
    nodes: tuple
    points: np.ndarray = field(repr=False)
    word: Word
    normal_form: Word
    class_id: int
    distinct: bool | None
    presentation: Presentation = field(repr=False)
    method: str = ""

    def format(self, which: str = "word") -> str:
        """Return the word (or ``'normal_form'``) written with generator names."""
        return self.presentation.format(self.word if which == "word" else self.normal_form)

    def __len__(self) -> int:
        return len(self.nodes)


def homotopy_classes(graph, start, goal, space: Space, k: int = 5,
                     **options) -> list[HomotopyPath]:
    """Return the ``k`` cheapest paths in pairwise distinct homotopy classes, cheapest first.

    Parameters
    ----------
    graph : Graph, JointGraph, or networkx graph with node attribute 'pos'
    start, goal : int (vertex) or coordinates (a point; for robots, an (N, d) array)
        Coordinates (finite numbers) are snapped to the nearest vertex, which must be
        free and within one arc's length; the point itself must be in the free space.
    space : Space
        Its ``presentation``, ``segment_words(starts, ends)`` and, to validate start and
        goal given as coordinates, ``free_points`` are used (the topo spaces, or any
        object with these).
    k : int
        Number of classes, a positive integer (fewer are returned only if the lifted
        graph has no more classes within ``max_cost``).
    **options
        See :func:`iter_homotopy_classes` (``max_seconds`` and ``max_states`` bound the
        search).

    Returns
    -------
    list of HomotopyPath

    Raises
    ------
    NotAFreeVertexError
        Start or goal not a free vertex of the graph.
    InvalidQueryError
        Bad options or coordinates (``k`` not a positive integer, non-finite start or
        goal, heuristic, a solver for another presentation, a bucket width, cost bound,
        budget or class cap that is not a positive number).
    NotAGraphError
        ``graph`` is not a graph (:class:`InvalidGraphError`: it has no vertex).
    NotASpaceError
        ``space`` has no ``presentation`` or ``segment_words``.
    UnreachableError
        No path from start to goal (within ``max_cost``).
    SearchBudgetError
        ``max_seconds`` or ``max_states`` ran out before ``k`` classes were found; the
        paths found until then are its ``partial``.
    """
    k = positive_int(k, "k")
    return list(itertools.islice(iter_homotopy_classes(graph, start, goal, space, **options),
                                 k))


def iter_homotopy_classes(graph, start, goal, space: Space, *, solver: fg.Solver | None = None,
                          heuristic: str | Callable | None = "auto",
                          target=None, max_cost: float = np.inf,
                          max_classes_per_vertex: int | None = None,
                          bucket_width: float | None = None,
                          progress: bool | Callable[[dict], None] | None = None,
                          lgraph: LabelledGraph | None = None,
                          max_seconds: float | None = None,
                          max_states: int = DEFAULT_MAX_STATES) -> Iterator[HomotopyPath]:
    """Yield optimal paths in distinct classes, cheapest first, lazily.

    Every argument is checked before any work, with the errors of
    :func:`homotopy_classes`.

    Parameters
    ----------
    solver : fpgroups.Solver, optional
        Decides class identity; default ``fg.word_problem(space.presentation)``. Classes
        are merged only on a proof of equality and reported ``distinct=True`` on a proof
        of difference: a complete solver's, or, for an incomplete one, a separating
        quotient from its ``separation`` oracle (the front door attaches one). Where
        neither is found paths carry ``distinct=None`` and a
        :class:`ClassesMayRepeatWarning` is issued (at the start for an incomplete
        solver without an oracle, else at the first such path).
    heuristic : 'auto', 'euclidean', 'manhattan', None, or callable(vertices) -> costs
        A* heuristic; 'auto' uses the graph's metric; None is plain Dijkstra. A callable
        must be consistent (a lower bound satisfying the triangle inequality).
    target : word, optional
        Yield only the shortest path in the class of this word (text or letters).
    max_cost : float
        Ignore paths costlier than this (a number >= 0; inf: no bound).
    max_classes_per_vertex : int, optional
        Pruning heuristic: expand at most this many classes per vertex.
    bucket_width : float, optional
        Kernel bucket width, a positive finite number (default: the largest weight of an
        arc leaving the start).
    progress : True or callable(dict), optional
        Report after every bucket (True prints to stderr).
    lgraph : LabelledGraph, optional
        Reuse arc labels computed for this graph and space by an earlier search.
    max_seconds : float, optional
        Wall-clock budget of the whole call (building the default solver, labelling the
        arcs, searching), a positive number; None (default): no limit. It is kept to
        within a few hundredths of a second: when it runs out, :class:`SearchBudgetError`
        is raised, carrying the paths found so far (``partial``). For this lazy iterator
        the clock starts at the first ``next`` and runs while the caller holds a path.
    max_states : int
        Memory cap of the search: at most this many states (vertex, class), page index
        entries and queued entries, about 50 bytes each (default
        :data:`planning.kernel.DEFAULT_MAX_STATES` = 2^24, under 1 GB). A search that
        would need more raises :class:`SearchBudgetError` (with ``partial``) before
        allocating it; so does a joint graph of more ids than this (the search keeps
        arrays over all of them).

    Raises
    ------
    SearchBudgetError
        When ``max_seconds`` or ``max_states`` runs out (after the paths already
        yielded, which stand); see also :func:`homotopy_classes`.
    """
    graph = _as_graph(graph)
    _check_space(space)
    if max_seconds is not None:
        max_seconds = positive_float(max_seconds, "max_seconds")
    budget = Budget(max_seconds, positive_int(max_states, "max_states"))
    max_cost = cost_bound(max_cost, "max_cost")
    if bucket_width is not None:
        bucket_width = positive_float(bucket_width, "bucket_width")
    if max_classes_per_vertex is not None:
        max_classes_per_vertex = positive_int(max_classes_per_vertex,
                                              "max_classes_per_vertex")
    if solver is not None and not isinstance(solver, fg.Solver):
        raise InvalidQueryError(f"solver must be an fpgroups.Solver, got "
                                f"{type(solver).__name__}", type(solver).__name__)
    if not (progress is None or isinstance(progress, bool) or callable(progress)):
        raise InvalidQueryError(f"progress must be True, False, None or a function, got "
                                f"{progress!r}", progress)
    if lgraph is not None and not isinstance(lgraph, LabelledGraph):
        raise InvalidQueryError(f"lgraph must be a LabelledGraph, got "
                                f"{type(lgraph).__name__}", type(lgraph).__name__)
    if not graph.n_vertices:
        raise InvalidGraphError("graph has no vertex (is every grid point inside an "
                                "obstacle?)", repr(graph))
    s, g = _vertex(graph, start, space, "start"), _vertex(graph, goal, space, "goal")
    found: list[HomotopyPath] = []
    try:
        yield from _search(graph, s, g, space, solver, heuristic, target, max_cost,
                           max_classes_per_vertex, bucket_width, progress, lgraph, budget,
                           found)
    except SearchBudgetError as e:
        e.partial = list(found)
        raise


def _search(graph, s, g, space, solver, heuristic, target, max_cost,
            max_classes_per_vertex, bucket_width, progress, lgraph, budget, found):
    """Run the checked search of :func:`iter_homotopy_classes`, appending to ``found``."""
    if isinstance(graph, JointGraph):
        # the arc cache and the search keep arrays over every joint id (about 18 bytes
        # each): up to 2^31 ids would be 38 GB before the first state
        budget.check_states(graph.n_vertices, "joint vertex ids (arrays of 18 bytes per id)")
    if solver is None:
        left = budget.remaining()
        if left is None:
            solver = fg.word_problem(space.presentation)
        else:
            budget.check_time()
            # the front door's default is 2 s of Knuth-Bendix: never more than is left
            solver = fg.word_problem(space.presentation, budget=min(2.0, left))
            budget.check_time()
    if solver.presentation.n_generators != space.presentation.n_generators:
        raise InvalidQueryError("the solver's presentation has "
                                f"{solver.presentation.n_generators} generators, the space's "
                                f"{space.presentation.n_generators}", solver.presentation)
    classes = ClassTable(solver)
    # an incomplete solver with a separation oracle (the front door's) proves most classes
    # distinct: warn only when a returned path is not proven distinct
    warn_late = classes.mode == "unproven" and solver.separation is not None
    if classes.mode == "unproven" and not warn_late:
        warnings.warn(f"solver {solver.method!r} is not known to be complete: returned "
                      "classes may repeat (see HomotopyPath.distinct)",
                      ClassesMayRepeatWarning, stacklevel=3)
    if lgraph is None or lgraph.graph is not graph or lgraph.space is not space:
        lgraph = LabelledGraph(graph, space, check=budget.check_time)
    h = _heuristic(graph, g, heuristic)
    if bucket_width is None:
        _, _, w0, _ = graph.expand(np.array([s], np.int64))
        # (a start whose arcs all weigh 0 would give width 0, and the kernel divides by it)
        bucket_width = float(w0.max()) if w0.size and w0.max() > 0 else 1.0
    if progress is True:
        progress = _print_progress
    target_id = None
    if target is not None:
        target_id = classes.intern(solver.presentation.word(target))
    search = LiftedSearch(lgraph, s, g, classes, h, skip_identity=(s == g and target is None),
                          max_cost=max_cost, max_classes_per_vertex=max_classes_per_vertex,
                          delta=bucket_width, progress=progress, budget=budget)
    ids: list[int] = []
    for c, cost in search:
        if target_id is not None and c != target_id:
            continue
        budget.check_time()
        nodes = search.path(c)
        path = _make_path(graph, lgraph, classes, solver, nodes, cost, c, ids)
        ids.append(c)
        found.append(path)
        if warn_late and path.distinct is None:
            warn_late = False
            warnings.warn(f"path {len(found)} is not proven distinct from an earlier one "
                          f"(solver {solver.method!r} is not complete and no separating "
                          "quotient was found): classes may repeat (see "
                          "HomotopyPath.distinct)", ClassesMayRepeatWarning, stacklevel=3)
        yield path
        if target_id is not None:
            return


def shortest_path_in_class(graph, start, goal, space: Space, word,
                           **options) -> HomotopyPath:
    """Return the cheapest path from ``start`` to ``goal`` in the class of ``word``.

    Raises
    ------
    UnreachableError
        If no path of that class exists (within ``max_cost``).
    """
    for path in iter_homotopy_classes(graph, start, goal, space, target=word, **options):
        return path
    raise UnreachableError(f"no path in the class of {word!r} was found", word)


def shortest_loops(graph, base, space: Space, k: int = 5,
                   **options) -> list[HomotopyPath]:
    """Return the ``k`` cheapest non-trivial loops at ``base`` in distinct classes.

    A class and its inverse are different classes: each loop is also found reversed.
    """
    return homotopy_classes(graph, base, base, space, k, **options)


# -- helpers -------------------------------------------------------------------------
def _as_graph(graph):
    if isinstance(graph, (Graph, JointGraph)):
        return graph
    if hasattr(graph, "nodes") and hasattr(graph, "edges"):
        return Graph.from_networkx(graph)
    raise NotAGraphError(f"expected a planning Graph, JointGraph or networkx graph, got "
                         f"{type(graph).__name__}", type(graph).__name__)


def _check_space(space) -> None:
    presentation = getattr(space, "presentation", None)
    if not isinstance(presentation, fg.Presentation) or not callable(
            getattr(space, "segment_words", None)):
        raise NotASpaceError("space must have a presentation (an fpgroups.Presentation) "
                             f"and segment_words (see topo.space.Space), got "
                             f"{type(space).__name__}", type(space).__name__)


def _vertex(graph, where, space: Space, role: str) -> int:
    if isinstance(where, (bool, np.bool_)):
        raise InvalidQueryError(f"{role} must be a vertex id or coordinates, got {where!r}",
                                where)
    if isinstance(where, (int, np.integer)):
        v = int(where)
        if not 0 <= v < graph.n_vertices:
            raise NotAFreeVertexError(f"{role} vertex {v} is not in the graph "
                                      f"(0..{graph.n_vertices - 1})", v)
        if isinstance(graph, JointGraph) and not graph.is_free([v])[0]:
            raise NotAFreeVertexError(f"{role} vertex {v} puts two robots on one vertex", v)
        return v
    point = finite_array(where, role)
    v = graph.nearest(point)             # (checks the point's dimension first)
    free = getattr(space, "free_points", None)
    if free is not None:
        ok = np.asarray(free(point[None] if point.ndim < 3 else point)).reshape(-1)
        if not ok.all():
            raise NotAFreeVertexError(f"{role} {point.tolist()} is not in the free space "
                                      "(inside an obstacle or a collision)", point.tolist())
    near = graph.points([v])[0]
    if not _within_an_arc(graph, v, point.reshape(near.shape)):
        raise NotAFreeVertexError(f"{role} {point.tolist()} is not near a free vertex of the "
                                  f"graph (nearest: {near.tolist()})", point.tolist())
    if isinstance(graph, JointGraph) and not graph.is_free([v])[0]:
        raise NotAFreeVertexError(f"{role} {point.tolist()} puts two robots on one vertex",
                                  point.tolist())
    return v


def _within_an_arc(graph, v: int, point: np.ndarray) -> bool:
    """Tell whether every robot of ``point`` is within one arc of its vertex in ``v``.

    One arc: the longest arc leaving the robot's (base) vertex, or half a unit at an
    isolated vertex. (Half the longest arc in every coordinate, the rule before, refused
    free points of a hexagonal grid's Voronoi cells, which reach 1/sqrt(3) of an arc.)
    """
    base, verts = (graph.base, graph.decode([v])[0]) if isinstance(graph, JointGraph) \
        else (graph, [v])
    pts = point.reshape(len(verts), -1)
    for u, p in zip(verts, pts, strict=True):
        w = base.weights[base.indptr[u]:base.indptr[u + 1]]
        reach = float(w.max()) if w.size and w.max() > 0 else 0.5
        gap = float(np.sqrt(((base.positions[u] - p) ** 2).sum()))
        if gap > reach * (1 + 1e-12) + 1e-12:
            return False
    return True


def _heuristic(graph, goal: int, heuristic):
    if callable(heuristic):
        return lambda v: np.asarray(heuristic(v), dtype=float)
    if heuristic == "auto":
        heuristic = graph.metric
    if heuristic not in ("euclidean", "manhattan", None):
        raise InvalidQueryError(f"unknown heuristic {heuristic!r} (use 'auto', 'euclidean', "
                                "'manhattan', None or a function)", heuristic)
    return graph.heuristic(goal, heuristic)


def _make_path(graph, lgraph, classes, solver, nodes, cost, c, found) -> HomotopyPath:
    points = graph.points(nodes)
    points.setflags(write=False)
    word = lgraph.path_word(points) if len(nodes) > 1 else Word()
    nf = solver.normal_form(word)
    if classes.intern(word) != c:
        raise VerificationError(
            f"internal error: the word {word!r} of the path found for class {c} is not in "
            "that class", "path word")
    distinct = True
    for other in found:
        d = classes.proven_distinct(c, other)
        if d is not True:
            distinct = None
    return HomotopyPath(float(cost), tuple(nodes), points, word, nf, c, distinct,
                        solver.presentation, solver.method)


def _print_progress(info: dict) -> None:
    print(f"[planning] f<={info['f']:.3f} classes={info['classes']} "
          f"expanded={info['expanded']} arcs={info['arcs']} {info['seconds']:.2f}s",
          file=sys.stderr)
