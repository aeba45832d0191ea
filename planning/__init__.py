"""planning: optimal paths in distinct homotopy classes on the h-augmented graph.

Graphs (:mod:`planning.graphs`), grid builders (:mod:`planning.grids`), joint graphs of
several robots (:mod:`planning.joint`), the h-augmented Dijkstra/A* search
(:mod:`planning.search` over the kernel :mod:`planning.kernel`), curve shortening,
plots, the paper's scenarios, batches of queries, a braid cross-check of robot classes
(:mod:`planning.braid_check`) and a command line (``python -m planning demo planar``).
Errors derive from :class:`PlanningError` (:mod:`planning.errors`). The layers and the
Space contract that planning relies on are described in ``docs/ARCHITECTURE.md``.

Examples
--------
>>> from planning import grid_graph, joint_grid_graph
>>> grid_graph((3, 3), connectivity=4).n_arcs
24
"""

from . import scenarios
from .errors import (InvalidGraphError, InvalidPathError, InvalidQueryError,
                     InvalidSpaceError, NotAFreeVertexError, NotAGraphError, NotASpaceError,
                     PlanningError, SearchBudgetError, UnreachableError)
from .graphs import Graph
from .grids import grid_graph
from .joint import JointGraph, joint_grid_graph
from .search import (ClassesMayRepeatWarning, HomotopyPath, homotopy_classes,
                     iter_homotopy_classes, shortest_loops, shortest_path_in_class)
from .shortening import shorten

__all__ = [
    # graphs
    "Graph", "grid_graph", "JointGraph", "joint_grid_graph",
    # search
    "HomotopyPath", "homotopy_classes", "iter_homotopy_classes", "shortest_path_in_class",
    "shortest_loops", "ClassesMayRepeatWarning", "shorten",
    # scenarios
    "scenarios",
    # errors
    "PlanningError", "InvalidGraphError", "NotAGraphError", "InvalidQueryError",
    "NotAFreeVertexError", "InvalidPathError", "InvalidSpaceError", "NotASpaceError",
    "UnreachableError", "SearchBudgetError",
]
