"""The paper's experiments as ready-made scenarios (they use the topo spaces).

- :func:`planar`: Figure 4(a)-(c): a hexagonal grid in the plane with five obstacles,
  5 classes between two points (or, with ``loops=True``, the shortest loops at a point).
- :func:`tori`: Figure 4(d): two unlinked solid tori in R^3 on a 26-connected grid,
  4 classes.
- :func:`figure_eight`: the figure-eight knot complement on a 40^3 grid, 5 classes; no
  confluent rewriting system is known, so classes are told apart by separating quotients
  (the abelianization, homomorphisms to S4, ...: issue 14.4).
- :func:`robots3`: Figure 6: three point robots on a 7x7 4-connected grid (joint
  degree up to 124), trading places, 5 classes; the group is Z x F2, decided by the
  front door's confluent rewriting system through its tracked isomorphism (or, with
  ``keys='braid'``, by the motions' braids).
- :func:`robots4`, :func:`robots5`: four robots trading places on a 7x7 grid, five on a
  6x6 grid, 5 classes each, keyed by braids
  (:class:`topo.coordination.keys.BraidKeySolver`: no Knuth-Bendix).

Examples
--------
>>> from planning import scenarios
>>> sc = scenarios.planar()
>>> sc.name, sc.k, sc.space.presentation.n_generators
('planar', 5, 5)
>>> [round(p.cost, 1) for p in sc.run()][:2]
[145.0, 147.0]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

import fpgroups as fg
from topo import CoordinationSpace, PlanarSpace, TorusSpace
from topo import knot_catalogue as kc
from topo.coordination.keys import BraidKeySolver
from topo.knots import LinkComplement

from .errors import InvalidQueryError
from .grids import grid_graph
from .joint import joint_grid_graph
from .search import homotopy_classes

if TYPE_CHECKING:
    from topo.space import Space

__all__ = ["Scenario", "planar", "tori", "robots3", "robots4", "robots5", "trefoil", "hopf",
           "torus_knot_genus2", "figure_eight", "SCENARIOS", "get", "ROBOTS3_PAPER_WORDS"]


@dataclass(frozen=True, eq=False)
class Scenario:
    """A space, a graph, a start and a goal, and how many classes to find.

    Attributes
    ----------
    name, description : str
    space : Space
    graph : Graph or JointGraph
    start, goal : array
        Coordinates (robots: (N, 2)).
    k : int
    solver : fpgroups.Solver or None
        None means the front door's choice for ``space.presentation``.
    options : dict
        Default options of :meth:`run` (e.g. ``max_states`` for a large joint graph).
    """

    name: str
    description: str
    space: Space
    graph: Any
    start: np.ndarray
    goal: np.ndarray
    k: int
    solver: fg.Solver | None = field(default=None, repr=False)
    options: dict = field(default_factory=dict, repr=False)

    def run(self, k: int | None = None, **options):
        """Return the scenario's optimal paths in distinct classes (see homotopy_classes)."""
        options.setdefault("solver", self.solver)
        for key, value in self.options.items():
            options.setdefault(key, value)
        return homotopy_classes(self.graph, self.start, self.goal, self.space,
                                k=self.k if k is None else k, **options)


def planar(loops: bool = False, spacing: float = 1.0) -> Scenario:
    """Figure 4(a)-(c): five obstacles in [0, 100]^2 on a hexagonal grid.

    With ``loops=True`` the start is also the goal: the shortest non-trivial loops.
    """
    space = PlanarSpace(
        polygons=[np.array([[44.0, 42.0], [60.0, 46.0], [56.0, 60.0], [42.0, 56.0]]),
                  np.array([[14.0, 18.0], [34.0, 14.0], [26.0, 34.0]])],
        disks=[((28.0, 66.0), 10.0), ((72.0, 28.0), 11.0), ((76.0, 76.0), 8.0)])
    nx = int(round(100 / spacing)) + 1
    ny = int(100 / (spacing * np.sqrt(3) / 2)) + 1
    graph = grid_graph((nx, ny), connectivity="hex", spacing=spacing, space=space)
    start = np.array([4.0, 4.0]) if not loops else np.array([50.0, 26.0])
    goal = np.array([96.0, 96.0]) if not loops else start
    start, goal = graph.points([graph.nearest(start)])[0], graph.points([graph.nearest(goal)])[0]
    what = "shortest loops" if loops else "5 classes between two points"
    return Scenario("planar-loops" if loops else "planar",
                    f"Figure 4: hexagonal grid, 5 obstacles, {what}", space, graph, start, goal,
                    5)


def tori(spacing: float = 0.5) -> Scenario:
    """Figure 4(d): two unlinked solid tori; paths from one side to the other."""
    space = TorusSpace(tori=[((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 2.5, 0.6),
                             ((7.0, 0.0, 0.0), (1.0, 0.0, 0.0), 2.5, 0.6)])
    lo = np.array([-4.0, -4.0, -4.0])
    hi = np.array([11.0, 4.0, 4.0])
    shape = tuple(int(round(s)) + 1 for s in (hi - lo) / spacing)
    graph = grid_graph(shape, connectivity=26, origin=lo, spacing=spacing, space=space)
    start = graph.points([graph.nearest([-3.0, 0.0, -3.0])])[0]
    goal = graph.points([graph.nearest([10.0, 0.0, 3.0])])[0]
    return Scenario("tori", "Figure 4(d): two unlinked solid tori, 26-connected grid",
                    space, graph, start, goal, 4)


#: start and goal of :func:`robots3` (robots 1, 2, 3 as (x, y) on the 7x7 grid): robots 1
#: and 3 trade places, robot 2 ends where it started. Found by a search over random
#: place trades: its 5 cheapest classes are exactly the paper's five (Figure 6).
ROBOTS3_START = np.array([[4.0, 1.0], [2.0, 2.0], [3.0, 4.0]])
ROBOTS3_GOAL = np.array([[3.0, 4.0], [2.0, 2.0], [4.0, 1.0]])

#: Figure 6's words, in the paper's letters written with our generator names: the paper's
#: full-letter N = 3 relators hold verbatim under that reading (the only other letter
#: map that preserves them, u12 -> u12^-1, u23 -> u23^-1, u13/+ -> u13-^-1,
#: u13/- -> u13+^-1, reproduces at most four of the five words on the 7x7 grid)
ROBOTS3_PAPER_WORDS = ("u13-^-1 u12^-1", "u23", "u23 u13+^-1", "u23 u13+^-1 u23^-1", "")

#: the trade along one row used by the benchmarks (5 classes all of cost 12)
ROBOTS3_ROW_START = np.array([[1.0, 3.0], [3.0, 3.0], [5.0, 3.0]])
ROBOTS3_ROW_GOAL = np.array([[5.0, 3.0], [3.0, 3.0], [1.0, 3.0]])


def robots3(start=None, goal=None, keys: str = "standard-form") -> Scenario:
    """Figure 6: three robots on a 7x7 grid trading places (5 classes).

    With the default start and goal the five classes are the paper's
    (:data:`ROBOTS3_PAPER_WORDS`, as group elements), cheapest first: the empty word and
    u23 u13+^-1 u23^-1 (cost 8), u23 and u13-^-1 u12^-1 (12), u23 u13+^-1 (14). The paper
    lists them in another order (the empty word last); its figure gives no coordinates.

    ``keys='standard-form'`` (default) keys classes by the front door's solver (a
    confluent rewriting system through a verified isomorphism); ``keys='braid'`` by the
    braids of the words (:class:`~topo.coordination.keys.BraidKeySolver`): the same
    classes at the same costs (equal-cost classes may come in another order: the
    tie-break is each key's own canonical order).
    """
    return _robots("robots3", "Figure 6: 3 robots on a 7x7 grid, joint degree 124", 3, 7,
                   ROBOTS3_START if start is None else start,
                   ROBOTS3_GOAL if goal is None else goal, keys)


#: start and goal of :func:`robots4`: robots 1 and 3 trade places along the middle row
#: of the 7x7 grid past robot 2, robot 4 above it; robots 2 and 4 end where they started
#: (5 classes of cost 12; two pairs trading across a square take 8x as long, 4 classes
#: of cost 12 and one of 14)
ROBOTS4_START = np.array([[1.0, 3.0], [3.0, 3.0], [5.0, 3.0], [3.0, 5.0]])
ROBOTS4_GOAL = np.array([[5.0, 3.0], [3.0, 3.0], [1.0, 3.0], [3.0, 5.0]])

#: start and goal of :func:`robots5` on the 6x6 grid: robots 1 and 3 trade places along
#: a row past robot 2 (as :data:`ROBOTS3_ROW_START`), robots 2, 4 and 5 end where they
#: started (5 classes of cost 12)
ROBOTS5_START = np.array([[0.0, 2.0], [2.0, 2.0], [4.0, 2.0], [0.0, 4.0], [4.0, 4.0]])
ROBOTS5_GOAL = np.array([[4.0, 2.0], [2.0, 2.0], [0.0, 2.0], [0.0, 4.0], [4.0, 4.0]])


def robots4(start=None, goal=None, keys: str = "braid") -> Scenario:
    """Four robots on a 7x7 grid trading places, 5 classes keyed by their braids.

    The joint graph has 49^4 ids and joint degree up to 624. ``keys`` as in
    :func:`robots3` (``'standard-form'`` asks the front door for P_4's presentation).
    """
    return _robots("robots4", "4 robots on a 7x7 grid trading places, joint degree 624",
                   4, 7, ROBOTS4_START if start is None else start,
                   ROBOTS4_GOAL if goal is None else goal, keys)


def robots5(start=None, goal=None, keys: str = "braid") -> Scenario:
    """Five robots on a 6x6 grid trading places, 5 classes keyed by their braids.

    The joint graph has 36^5 (about 6 x 10^7) ids and joint degree up to 3,124; the
    search keeps arrays over every id (about 1.1 GB: 1.5 GB in all), so the scenario
    raises ``max_states`` to the id count.
    """
    return _robots("robots5", "5 robots on a 6x6 grid trading places, joint degree 3124",
                   5, 6, ROBOTS5_START if start is None else start,
                   ROBOTS5_GOAL if goal is None else goal, keys)


def _robots(name, description, n, side, start, goal, keys) -> Scenario:
    if keys not in ("braid", "standard-form"):
        raise InvalidQueryError(f"keys must be 'braid' or 'standard-form', got {keys!r}",
                                keys)
    space = CoordinationSpace(n)
    graph = joint_grid_graph(grid_graph((side, side), connectivity=4), n)
    solver = BraidKeySolver(space) if keys == "braid" else None
    options = {} if n < 4 else {
        # buckets of one unit: the search settles f <= C* + 1 only (the default width,
        # the heaviest arc at the start, is N: five robots explored f < 15 for C* = 12,
        # 10x the time and memory); the state cap follows the id count
        "bucket_width": 1.0, "max_states": max(1 << 27, graph.n_vertices)}
    return Scenario(name, description, space, graph, np.asarray(start, dtype=float),
                    np.asarray(goal, dtype=float), 5, solver, options)


def _knot_scenario(name, description, polygons, radius, resolution, k, lo=-4.5, hi=4.5,
                   graph=None):
    space = LinkComplement.from_polygons(polygons, radius=radius) if graph is None else \
        LinkComplement.from_graph(*graph, radius=radius)
    spacing = (hi - lo) / (resolution - 1)
    graph = grid_graph((resolution,) * 3, connectivity=26, origin=lo, spacing=spacing,
                       space=space)
    start = graph.points([graph.nearest([lo, 0.3, 0.2])])[0]
    goal = graph.points([graph.nearest([hi, -0.3, -0.2])])[0]
    return Scenario(name, description, space, graph, start, goal, k, space.solver())


def trefoil(resolution: int = 100) -> Scenario:
    """Figure 7(a): the trefoil complement on a resolution^3 26-connected grid, 5 classes."""
    return _knot_scenario("trefoil", "Figure 7(a): trefoil complement, cubical grid",
                          kc.trefoil(), 0.35, resolution, 5)


def hopf(resolution: int = 100) -> Scenario:
    """Figure 7(b): the Hopf link complement on a resolution^3 grid, 5 classes."""
    return _knot_scenario("hopf", "Figure 7(b): Hopf link complement, cubical grid",
                          [c - [1.0, 0.0, 0.0] for c in kc.hopf()], 0.35, resolution, 5)


def figure_eight(resolution: int = 40) -> Scenario:
    """Return the figure-eight knot complement on a resolution^3 26-connected grid, 5 classes.

    The front door finds no confluent rewriting system for its Dehn presentation, so the
    solver is Dehn's algorithm (``complete=None``): it proves words equal, and the
    separation oracle it carries proves classes different (the abelianization Z, then
    homomorphisms onto A4 in S4 and to S5). All five classes come back proven distinct
    (``distinct=True``; before separation certificates, two had ``distinct=None``).
    """
    return _knot_scenario("figure-eight", "figure-eight knot complement, cubical grid",
                          kc.figure_eight(), 0.35, resolution, 5)


def torus_knot_genus2(resolution: int = 40) -> Scenario:
    """Figure 7(c): the (3,8) torus knot threading one hole of a genus-2 handlebody.

    The handlebody is the tube around an unknotted theta graph
    (:func:`topo.knot_catalogue.torus_knot_genus2`); the complement's group has
    H1 = Z^3 and a confluent rewriting system (front door), 20 classes.
    """
    return _knot_scenario("torus-knot", "Figure 7(c): (3,8) torus knot linked with a "
                          "genus-2 obstacle", None, 0.12, resolution, 20,
                          graph=kc.torus_knot_genus2())


SCENARIOS = {"planar": planar, "planar-loops": lambda: planar(loops=True), "tori": tori,
             "robots3": robots3, "robots4": robots4, "robots5": robots5, "trefoil": trefoil,
             "hopf": hopf, "torus-knot": torus_knot_genus2, "figure-eight": figure_eight}


def get(name: str) -> Scenario:
    """Return a scenario by name.

    The name is a key of :data:`SCENARIOS`: ``planar``, ``planar-loops``, ``tori``,
    ``robots3``, ``robots4``, ``robots5``, ``trefoil``, ``hopf``, ``torus-knot``,
    ``figure-eight``.

    Raises
    ------
    InvalidQueryError
        For an unknown name.
    """
    try:
        build = SCENARIOS[name]
    except KeyError:
        raise InvalidQueryError(f"unknown scenario {name!r} (choose from "
                                f"{', '.join(SCENARIOS)})", name) from None
    return build()
