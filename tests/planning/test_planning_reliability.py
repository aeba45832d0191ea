"""Issue 13, planning's part: no silent wrong answer on hostile input, every option typed,
every search bounded in time and memory.

- item 1: NaN/inf coordinates are refused by every entry point that takes coordinates
  (they used to snap to vertex 0 and be planned from there);
- item 2: ``plan_many`` answers exactly what ``homotopy_classes`` answers, refusals
  included (it used to snap start and goal before the free-space check);
- item 13: bad options raise a typed error naming the argument;
- item 10: ``max_seconds`` and ``max_states`` bound the search, and a search stopped by
  them says so (:class:`SearchBudgetError`, with the paths found so far).
"""

from __future__ import annotations

import math
import time
import tracemalloc
from concurrent.futures import ThreadPoolExecutor

import networkx as nx
import numpy as np
import pytest
from hypothesis import event, given
from hypothesis import strategies as st

import fpgroups as fg
from planning import (Graph, InvalidGraphError, InvalidPathError, InvalidQueryError,
                      NotAFreeVertexError, NotASpaceError, PlanningError, SearchBudgetError,
                      grid_graph, homotopy_classes, iter_homotopy_classes, joint_grid_graph,
                      shorten, shortest_loops, shortest_path_in_class)
from planning import batch
from planning.batch import Query, plan_many
from planning.braid_check import loop_braid
from planning.grids import MAX_GRID_VERTICES
from planning.kernel import DEFAULT_MAX_STATES, Budget, LiftedSearch, _StateTable
from planning.shortening import polyline_length
from _support.planning_toys import DiskRaySpace

NAN, INF = math.nan, math.inf


class NotInsideSpace(DiskRaySpace):
    """A DiskRaySpace whose free test is written "not inside a disk", as topo's are.

    NaN is "not inside" every disk, so a NaN point passes the free test: what made the
    NaN start of the issue snap to vertex 0 instead of being refused.
    """

    def free_points(self, p):
        p = np.asarray(p, dtype=float).reshape(-1, 2)
        inside = np.zeros(p.shape[0], bool)
        for x, y, r in self.disks:
            inside |= np.hypot(p[:, 0] - x, p[:, 1] - y) <= r
        return ~inside


ONE = NotInsideSpace([((3.5, 3.5), 1.2)])


@pytest.fixture(scope="module")
def grid():
    return grid_graph((8, 8), connectivity=8, space=ONE)


# -- item 1: non-finite coordinates -----------------------------------------------------
BAD_POINTS = [(NAN, 1.0), (1.0, NAN), (INF, 1.0), (1.0, -INF), (NAN, NAN)]


@pytest.mark.parametrize("bad", BAD_POINTS)
@pytest.mark.parametrize("role", ["start", "goal"])
def test_non_finite_start_or_goal_is_refused_naming_it(grid, bad, role):
    # old code: the NaN start was planned from vertex 0 (cost 7 path returned)
    s, g = {"start": (bad, (7.0, 7.0)), "goal": ((0.0, 0.0), bad)}[role]
    for call, named in ((lambda: homotopy_classes(grid, s, g, ONE, k=1), role),
                        (lambda: list(iter_homotopy_classes(grid, s, g, ONE)), role),
                        (lambda: shortest_path_in_class(grid, s, g, ONE, []), role),
                        (lambda: shortest_loops(grid, bad, ONE, k=1), "start")):
        with pytest.raises(InvalidQueryError, match=f"^{named} must have finite") as e:
            call()
        assert not isinstance(e.value, NotAFreeVertexError)


@given(st.lists(st.sampled_from([0.0, 2.5, 7.0, NAN, INF, -INF]), min_size=2, max_size=2)
       .filter(lambda xy: not all(map(math.isfinite, xy))))
def test_any_non_finite_coordinate_is_refused(xy):
    G = grid_graph((4, 4), connectivity=4)
    with pytest.raises(InvalidQueryError, match="start must have finite"):
        homotopy_classes(G, xy, (3.0, 3.0), ONE, k=1)
    with pytest.raises(InvalidQueryError, match="point must have finite"):
        G.nearest(xy)


def test_non_finite_robot_configurations_are_refused():
    J = joint_grid_graph(grid_graph((3, 3), connectivity=4), 2)
    bad = [[0.0, 0.0], [NAN, 2.0]]
    with pytest.raises(InvalidQueryError, match="config must have finite"):
        J.nearest(bad)
    with pytest.raises(InvalidQueryError, match="start must have finite"):
        homotopy_classes(J, bad, [[2.0, 2.0], [0.0, 2.0]], ONE, k=1)
    with pytest.raises(InvalidQueryError, match="2 robots"):
        J.nearest([[0.0, 0.0]])


def test_graph_builders_refuse_non_finite_positions_and_weights():
    with pytest.raises(InvalidGraphError, match="positions must have finite"):
        Graph(np.array([[NAN, 0.0], [1.0, 0.0]]), [0, 1, 2], [1, 0], [1.0, 1.0])
    with pytest.raises(InvalidGraphError, match="weights must have finite"):
        Graph(np.array([[0.0, 0.0], [1.0, 0.0]]), [0, 1, 2], [1, 0], [INF, 1.0])
    with pytest.raises(InvalidGraphError, match="weights must have finite"):
        Graph.from_arcs([[0, 0], [1, 0]], [0, 1], [1, 0], [NAN, 1.0])
    with pytest.raises(InvalidGraphError, match="positions must have finite"):
        Graph.from_arcs([[0, 0], [1, INF]], [0, 1], [1, 0], [1.0, 1.0])
    with pytest.raises(InvalidGraphError, match="one entry per arc"):
        Graph.from_arcs([[0, 0], [1, 0]], [0, 1], [1], [1.0, 1.0])
    H = nx.path_graph(2)
    nx.set_node_attributes(H, {0: (0.0, 0.0), 1: (NAN, 0.0)}, "pos")
    with pytest.raises(InvalidGraphError, match="'pos' must have finite"):
        Graph.from_networkx(H)
    for origin in (NAN, (0.0, INF)):
        with pytest.raises(InvalidGraphError, match="origin must have finite"):
            grid_graph((3, 3), origin=origin)
    with pytest.raises(InvalidGraphError, match="origin must be"):
        grid_graph((3, 3), origin=(0.0, 1.0, 2.0))


def test_shortening_and_braids_refuse_non_finite_paths():
    with pytest.raises(InvalidPathError, match="path must have finite"):
        shorten(np.array([[0.0, 0.0], [NAN, 1.0], [2.0, 2.0]]), ONE)
    with pytest.raises(InvalidPathError, match="points must have finite"):
        polyline_length([[0.0, 0.0], [INF, 0.0]])
    a = np.zeros((2, 2, 2))
    a[:, 1, 0] = 1.0
    b = a.copy()
    b[0, 0, 0] = NAN
    with pytest.raises(InvalidPathError, match="b must have finite"):
        loop_braid(a, b)


def test_finite_points_still_plan(grid):
    [p] = homotopy_classes(grid, (0.2, 0.1), (6.9, 7.0), ONE, k=1)
    assert p.nodes[0] == grid.nearest((0, 0)) and p.cost > 0


def test_points_in_a_hexagonal_voronoi_cell_are_near_their_vertex():
    # the old rule (half the longest arc in every coordinate) refused free points up to
    # 1/sqrt(3) of an arc above a vertex of a hexagonal grid
    G = grid_graph((6, 6), connectivity="hex")
    v = G.nearest((2.0, 2 * math.sqrt(3) / 2))
    top = G.positions[v] + (0.0, 0.55)
    assert G.nearest(top) == v
    [p] = homotopy_classes(G, top, G.positions[0], DiskRaySpace([((9.0, 9.0), 0.1)]), k=1)
    assert p.nodes[0] == v
    with pytest.raises(NotAFreeVertexError, match="not near"):
        homotopy_classes(G, G.positions[v] + (0.0, 20.0), 0, ONE, k=1)


# -- item 13: every option checked, typed, named ------------------------------------------
@pytest.mark.parametrize("options, name", [
    ({"k": NAN}, "k"), ({"k": None}, "k"), ({"k": 2.7}, "k"), ({"k": "3"}, "k"),
    ({"k": True}, "k"), ({"k": 0}, "k"), ({"k": -1}, "k"), ({"k": np.float64(3)}, "k"),
    ({"max_cost": NAN}, "max_cost"), ({"max_cost": -1.0}, "max_cost"),
    ({"max_cost": "9"}, "max_cost"),
    ({"bucket_width": 0}, "bucket_width"), ({"bucket_width": -1}, "bucket_width"),
    ({"bucket_width": NAN}, "bucket_width"), ({"bucket_width": INF}, "bucket_width"),
    ({"bucket_width": "1"}, "bucket_width"),
    ({"max_classes_per_vertex": 0}, "max_classes_per_vertex"),
    ({"max_classes_per_vertex": 2.5}, "max_classes_per_vertex"),
    ({"max_seconds": 0}, "max_seconds"), ({"max_seconds": NAN}, "max_seconds"),
    ({"max_seconds": -1}, "max_seconds"), ({"max_seconds": "1"}, "max_seconds"),
    ({"max_states": 0}, "max_states"), ({"max_states": 1e6}, "max_states"),
    ({"solver": "free"}, "solver"), ({"progress": "yes"}, "progress"),
    ({"lgraph": object()}, "lgraph"),
])
def test_bad_options_raise_a_typed_error_naming_the_argument(grid, options, name):
    with pytest.raises(InvalidQueryError, match=f"^{name} must") as e:
        homotopy_classes(grid, 0, 5, ONE, **options)
    assert isinstance(e.value, PlanningError) and isinstance(e.value, ValueError)
    if name not in ("solver", "lgraph"):       # (those name the type they were given)
        assert e.value.value is next(iter(options.values()))


def test_integer_like_options_are_still_accepted(grid):
    a = homotopy_classes(grid, 0, 5, ONE, k=np.int64(2), max_cost=np.float64(50),
                         max_classes_per_vertex=np.int32(9), bucket_width=np.float32(1.5))
    assert len(a) == 2


@pytest.mark.parametrize("space", [None, 5, object(), DiskRaySpace.__init__])
def test_an_object_that_is_no_space_is_refused(grid, space):
    with pytest.raises(NotASpaceError, match="space must have") as e:
        homotopy_classes(grid, 0, 5, space, k=1)
    assert isinstance(e.value, TypeError)


def test_an_empty_graph_is_refused_by_name():
    empty = grid_graph((3, 3), free=np.zeros((3, 3), bool))
    for start in (0, (0.0, 0.0)):
        with pytest.raises(InvalidGraphError, match="^graph has no vertex"):
            homotopy_classes(empty, start, start, ONE, k=1)
    with pytest.raises(InvalidQueryError, match="no vertex"):
        empty.nearest((0.0, 0.0))


@pytest.mark.parametrize("kwargs, match", [
    ({"spacing": 0}, "spacing"), ({"spacing": -1.0}, "spacing"), ({"spacing": NAN}, "spacing"),
    ({"spacing": INF}, "spacing"), ({"max_vertices": 0}, "max_vertices"),
    ({"max_vertices": 8}, "more than max_vertices=8"),
])
def test_bad_grid_arguments_are_named(kwargs, match):
    with pytest.raises(InvalidGraphError, match=match):
        grid_graph((3, 3), **kwargs)


@pytest.mark.parametrize("shape", [(2.5, 3), (3, True), ("3", 3), (3,), (3, 0), 7, None,
                                   (3, 3, 3, 3)])
def test_bad_grid_shapes_are_refused(shape):
    with pytest.raises(InvalidGraphError, match="shape"):
        grid_graph(shape)


def test_a_huge_grid_is_refused_before_allocating():
    # old code: np.indices((100000, 100000)) asked for 149 GiB
    tracemalloc.start()
    t0 = time.perf_counter()
    try:
        with pytest.raises(InvalidGraphError, match="10000000000 points") as e:
            grid_graph((100000, 100000))
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert time.perf_counter() - t0 < 1.0 and peak < 1 << 20
    assert e.value.value == (100000, 100000)
    assert MAX_GRID_VERTICES == 10 ** 7
    assert grid_graph((5, 4), max_vertices=20).n_vertices == 20


def test_scenario_run_refuses_k_zero_instead_of_using_its_default():
    from planning import scenarios
    sc = scenarios.Scenario("toy", "", ONE, grid_graph((8, 8), connectivity=8, space=ONE),
                            np.array([0.0, 0.0]), np.array([7.0, 7.0]), 2)
    assert len(sc.run()) == 2
    with pytest.raises(InvalidQueryError, match="^k must"):
        sc.run(k=0)


def test_shorten_checks_its_counts():
    path = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    for kwargs in ({"rounds": 0}, {"rounds": 1.5}, {"densify": -1}, {"densify": NAN}):
        with pytest.raises(InvalidQueryError, match=next(iter(kwargs))):
            shorten(path, ONE, **kwargs)
    assert shorten(path, ONE, rounds=1, densify=0).tolist() == [[0.0, 0.0], [2.0, 0.0]]


# -- item 2: plan_many answers what homotopy_classes answers --------------------------------
def _answer_or_error(call):
    try:
        return [(p.cost, p.nodes, p.word) for p in call()]
    except PlanningError as e:
        return (type(e), str(e))


PLANAR_QUERIES = [
    Query([4.0, 4.0], [96.0, 96.0], k=2),
    Query([28.0, 66.0], [96.0, 96.0], k=2),      # start at the centre of a disk obstacle
    Query([4.0, 4.0], [50.0, 50.0], k=1),        # goal inside the quadrilateral
    Query([NAN, 1.0], [96.0, 96.0], k=1),        # NaN start
    Query([4.0, 4.0], [96.0, INF], k=1),         # infinite goal
    Query([-40.0, 4.0], [96.0, 96.0], k=1),      # far outside the grid
    Query([96.4967744, 40.16362239], [4.0, 4.0], k=2),   # top of a hexagonal cell
    Query(0, 57, k=3),                           # vertex ids
    Query([4.0, 4.0], [96.0, 96.0], k=0),        # bad k
    Query([4.0, 4.0], [96.0, 96.0], k=2.5),
]


def test_plan_many_answers_exactly_what_homotopy_classes_answers():
    # old code: the obstacle-centre start was planned from the nearest vertex, and the
    # NaN start from vertex 0, where homotopy_classes refuses both
    sc, lgraph, solver = batch._built("planar")
    direct = [_answer_or_error(lambda q=q: homotopy_classes(
        sc.graph, q.start, q.goal, sc.space, k=q.k, solver=solver)) for q in PLANAR_QUERIES]
    refused = [i for i, d in enumerate(direct) if not isinstance(d, list)]
    assert refused == [1, 2, 3, 4, 5, 8, 9]
    assert direct[1][0] is NotAFreeVertexError and "not in the free space" in direct[1][1]
    assert direct[3][0] is InvalidQueryError and direct[3][1].startswith("start must")
    one_by_one = [_answer_or_error(lambda q=q: plan_many([q], processes=1)[0])
                  for q in PLANAR_QUERIES]
    assert one_by_one == direct
    good = [q for i, q in enumerate(PLANAR_QUERIES) if i not in refused]
    with ThreadPoolExecutor(2) as pool:
        together = plan_many(good, executor=pool)
    assert [[(p.cost, p.nodes, p.word) for p in r] for r in together] == \
        [d for d in direct if isinstance(d, list)]
    with pytest.raises(NotAFreeVertexError, match="not in the free space"):
        plan_many(PLANAR_QUERIES[:3], processes=1)


def toy_scenario():
    """A small map for plan_many (module level: plan_many keys its cache by pickle)."""
    from planning import scenarios
    space = NotInsideSpace([((3.5, 3.5), 1.2), ((7.0, 2.0), 0.8)])
    return scenarios.Scenario("toy", "", space, grid_graph((10, 6), connectivity=8,
                                                           space=space),
                              np.zeros(2), np.zeros(2), 2)


COORD = st.one_of(st.floats(-3.0, 12.0), st.sampled_from([3.5, 7.0, NAN, INF]))


@given(st.tuples(COORD, COORD), st.tuples(COORD, COORD), st.integers(0, 3))
def test_plan_many_equals_homotopy_classes_on_any_query(start, goal, k):
    sc = toy_scenario()
    _, _, solver = batch._built(toy_scenario)
    q = Query(start, goal, k=k, scenario=toy_scenario)
    direct = _answer_or_error(lambda: homotopy_classes(sc.graph, start, goal, sc.space, k=k,
                                                       solver=solver))
    event("refused" if isinstance(direct, tuple) else "planned")
    assert _answer_or_error(lambda: plan_many([q], processes=1)[0]) == direct


# -- item 10: budgets -------------------------------------------------------------------------
@pytest.fixture(scope="module")
def pole():
    space = NotInsideSpace([((3.5, 3.5), 1.2)])
    return grid_graph((8, 8), connectivity=4, space=space), space


def test_a_huge_k_stops_at_the_state_cap_and_says_so(pole):
    G, space = pole
    full = homotopy_classes(G, 0, G.n_vertices - 1, space, k=6)
    tracemalloc.start()
    try:
        with pytest.raises(SearchBudgetError, match="max_states=16384") as e:
            homotopy_classes(G, 0, G.n_vertices - 1, space, k=10 ** 9, max_states=1 << 14)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    err = e.value
    assert err.budget == "max_states=16384" and err.value == 1 << 14
    assert isinstance(err, fg.BudgetExceededError) and isinstance(err, PlanningError)
    # what was found before the cap stands: the cheapest classes, in order
    assert len(err.partial) >= 6
    assert [(p.cost, p.word) for p in err.partial[:6]] == [(p.cost, p.word) for p in full]
    assert peak < 8 << 20, peak        # 16384 states of ~50 bytes, plus paths and classes


def test_the_state_table_never_grows_beyond_its_cap():
    T = _StateTable(1000, Budget(None, 4096))
    c = np.arange(16, dtype=np.int64)
    v = np.zeros(16, np.int64)
    T.slots(c, v)                              # 16 classes x 1 page: exactly the cap
    assert T.dist.shape[0] == 4096
    with pytest.raises(SearchBudgetError, match="4352 states, more than max_states=4096"):
        T.slots(np.array([0]), np.array([999]))
    assert T.dist.shape[0] == 4096
    with pytest.raises(SearchBudgetError, match="page index"):
        T.slots(np.array([5000]), np.array([0]))
    with pytest.raises(SearchBudgetError, match="pages of 256"):
        _StateTable(10, Budget(None, 100))


@pytest.mark.parametrize("budget", [0.3, 1.0])
def test_max_seconds_is_kept(budget):
    space = NotInsideSpace([((3.0, 3.0), 0.5), ((7.0, 4.0), 0.5), ((5.0, 8.0), 0.5)])
    G = grid_graph((12, 12), connectivity=8, space=space)
    t0 = time.perf_counter()
    with pytest.raises(SearchBudgetError, match="ran out of time") as e:
        homotopy_classes(G, 0, G.n_vertices - 1, space, k=10 ** 9, max_seconds=budget)
    elapsed = time.perf_counter() - t0
    assert elapsed <= 1.1 * budget + 0.2, elapsed
    assert e.value.budget == f"max_seconds={budget}" and e.value.partial
    costs = [p.cost for p in e.value.partial]
    assert all(b >= a - 1e-9 * max(1.0, a) for a, b in zip(costs[:-1], costs[1:], strict=True))


def test_the_budget_covers_building_the_default_solver_and_the_labels(monkeypatch):
    space = NotInsideSpace([((3.5, 3.5), 1.2)])
    G = grid_graph((8, 8), connectivity=4, space=space)
    asked = []
    real = fg.word_problem

    def word_problem(P, budget=2.0, **kw):
        asked.append(budget)
        return real(P, budget=budget, **kw)
    monkeypatch.setattr(fg, "word_problem", word_problem)
    homotopy_classes(G, 0, G.n_vertices - 1, space, k=1, max_seconds=0.5)
    assert asked and asked[0] <= 0.5
    slow = NotInsideSpace([((3.5, 3.5), 1.2)])
    words = slow.segment_words

    def slow_words(s, e):
        time.sleep(0.3)
        return words(s, e)
    slow.segment_words = slow_words
    t0 = time.perf_counter()
    with pytest.raises(SearchBudgetError) as e:
        homotopy_classes(G, 0, G.n_vertices - 1, slow, k=1, max_seconds=0.1, solver=fg.word_problem(
            slow.presentation))
    assert e.value.partial == [] and time.perf_counter() - t0 < 1.0


def test_a_budget_that_is_not_spent_changes_nothing(pole):
    G, space = pole
    free = homotopy_classes(G, 0, G.n_vertices - 1, space, k=5)
    held = homotopy_classes(G, 0, G.n_vertices - 1, space, k=5, max_seconds=60, max_states=1 << 20)
    assert [(p.cost, p.nodes, p.word) for p in free] == \
        [(p.cost, p.nodes, p.word) for p in held]
    assert DEFAULT_MAX_STATES == 1 << 24


def test_the_kernel_counts_its_queue_against_the_cap(pole):
    from planning.classes import ClassTable
    from planning.labels import LabelledGraph
    G, space = pole
    search = LiftedSearch(LabelledGraph(G, space), 0, G.n_vertices - 1,
                          ClassTable(fg.word_problem(space.presentation)),
                          G.heuristic(G.n_vertices - 1, "manhattan"), budget=Budget(None, 1 << 12))
    with pytest.raises(SearchBudgetError, match="max_states=4096"):
        for _ in search:
            pass
    assert search._queued <= 1 << 12


def test_a_joint_graph_of_more_ids_than_max_states_is_refused_before_allocating():
    from topo import CoordinationSpace
    space = CoordinationSpace(3)
    J = joint_grid_graph(grid_graph((7, 7), connectivity=4), 3)      # 117649 ids
    start = [[4.0, 1.0], [2.0, 2.0], [3.0, 4.0]]
    goal = [[3.0, 4.0], [2.0, 2.0], [4.0, 1.0]]
    with pytest.raises(SearchBudgetError, match="117649 joint vertex ids") as e:
        homotopy_classes(J, start, goal, space, k=1, max_states=100000)
    assert e.value.partial == [] and e.value.budget == "max_states=100000"
