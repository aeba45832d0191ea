"""Speed of the h-augmented search against the straightforward planner and scipy.

By default (CI) the scenes are small so that one run of each benchmark is cheap. For the
issue's figures set ``PLANNING_BENCH_FULL=1``:

    PLANNING_BENCH_FULL=1 .venv/bin/python -m pytest tests/benchmarks/test_bench_planning.py \
        --benchmark-enable -q

Full scenes: planar 400x400 8-connected grid with 5 disks, 10 classes; robots3: 3 robots
on a 7x7 grid (joint degree 124), 5 and 20 classes, plain Dijkstra and scipy's floor on the
7x7 joint graph (CI: 80x80, 6 classes; 8 classes; Dijkstra and floor on a 5x5 grid). The
baseline is a networkx graph with a word on every arc and heapq over (vertex, freely
reduced word) states (robots: the same heapq over joint states with per-vertex neighbour
generation; keyed by Dehn-reduced words it reports repeated classes, which the motions'
braids prove: 5 classes in CI, 20 in full).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from _support.planning_toys import baseline_classes, baseline_graph, baseline_robots  # noqa: E402

from fpgroups import Word  # noqa: E402
from planning import grid_graph, homotopy_classes, joint_grid_graph  # noqa: E402
from planning.braid_check import braid_distinct_pairs  # noqa: E402
from planning.labels import LabelledGraph  # noqa: E402

import topo  # noqa: E402

FULL = bool(os.environ.get("PLANNING_BENCH_FULL"))
N = 400 if FULL else 80
K = 10 if FULL else 6
DISKS = [((0.25, 0.30), 0.075), ((0.625, 0.625), 0.1), ((0.75, 0.25), 0.0625),
         ((0.30, 0.75), 0.0875), ((0.50, 0.45), 0.05)]


@pytest.fixture(scope="module")
def planar():
    space = topo.PlanarSpace(disks=[((x * N, y * N), r * N) for (x, y), r in DISKS])
    G = grid_graph((N, N), connectivity=8, space=space)
    s, g = G.nearest((0.025 * N, 0.025 * N)), G.nearest((0.975 * N, 0.975 * N))
    return space, G, LabelledGraph(G, space), s, g


@pytest.fixture(scope="module")
def planar_reference(planar):
    space, G, L, s, g = planar
    return [round(p.cost, 9) for p in homotopy_classes(G, s, g, space, k=K, lgraph=L)]


def test_planar_astar(benchmark, planar, planar_reference):
    space, G, L, s, g = planar
    paths = benchmark(lambda: homotopy_classes(G, s, g, space, k=K, lgraph=L))
    assert [round(p.cost, 9) for p in paths] == planar_reference
    assert len({p.normal_form for p in paths}) == K


def test_planar_dijkstra(benchmark, planar, planar_reference):
    space, G, L, s, g = planar
    paths = benchmark(lambda: homotopy_classes(G, s, g, space, k=K, lgraph=L, heuristic=None))
    assert [round(p.cost, 9) for p in paths] == planar_reference


def test_planar_labels(benchmark, planar):
    space, G, L, s, g = planar
    L2 = benchmark(lambda: LabelledGraph(G, space))
    assert np.array_equal(L2._arc_labels, L._arc_labels)


def test_planar_baseline_astar(benchmark, planar, planar_reference):
    space, G, L, s, g = planar
    D = baseline_graph(G, space)
    found = benchmark.pedantic(lambda: baseline_classes(D, G.positions, s, g, K),
                               rounds=1, iterations=1)
    assert np.allclose([c for c, _ in found], planar_reference)


def test_planar_scipy_floor(benchmark, planar):
    csgraph = pytest.importorskip("scipy.sparse.csgraph", reason="needs scipy (the test extra)")
    space, G, L, s, g = planar
    A = G.to_scipy()
    d = benchmark(lambda: csgraph.dijkstra(A, indices=s))
    assert np.isfinite(d[g])


# -- robots ----------------------------------------------------------------------------
ROBOT_START = np.array([[1.0, 3.0], [3.0, 3.0], [5.0, 3.0]])
ROBOT_GOAL = ROBOT_START[::-1].copy()


@pytest.fixture(scope="module")
def robots():
    import fpgroups as fg
    space = topo.CoordinationSpace(3)
    solver = fg.word_problem(space.presentation)   # a headline claim: must not regress
    assert solver.complete is True
    return space, solver


def _robots_run(space, solver, k, heuristic="auto"):
    J = joint_grid_graph(grid_graph((7, 7), connectivity=4), 3)
    return homotopy_classes(J, ROBOT_START, ROBOT_GOAL, space, k=k, solver=solver,
                            heuristic=heuristic)


def test_robots3_astar_end_to_end(benchmark, robots):
    space, solver = robots
    paths = benchmark(lambda: _robots_run(space, solver, 5))
    assert len({p.normal_form for p in paths}) == 5 and all(p.distinct for p in paths)


def test_robots3_20_classes(benchmark, robots):
    space, solver = robots
    paths = benchmark.pedantic(lambda: _robots_run(space, solver, 20 if FULL else 8),
                               rounds=1, iterations=1)
    nfs = [p.normal_form for p in paths]
    assert len(set(nfs)) == len(nfs)
    assert all(solver.equal(a, b) is False for i, a in enumerate(nfs) for b in nfs[:i])
    # and independently of the rewriting system: the motions' braids
    assert braid_distinct_pairs([p.points for p in paths]) == []


# CI: the same trade on a 5x5 grid (15,625 joint ids); full: the 7x7 grid (117,649)
SIDE = 7 if FULL else 5
SMALL_START = np.array([[0.0, 2.0], [2.0, 2.0], [4.0, 2.0]])


def _robots_scene():
    if FULL:
        return ROBOT_START, ROBOT_GOAL
    return SMALL_START, SMALL_START[::-1].copy()


def test_robots3_dijkstra(benchmark, robots):
    space, solver = robots
    start, goal = _robots_scene()

    def run():
        J = joint_grid_graph(grid_graph((SIDE, SIDE), connectivity=4), 3)
        return homotopy_classes(J, start, goal, space, k=5, solver=solver, heuristic=None)
    paths = benchmark.pedantic(run, rounds=1, iterations=1)
    astar = [p.cost for p in homotopy_classes(
        joint_grid_graph(grid_graph((SIDE, SIDE), connectivity=4), 3), start, goal, space,
        k=5, solver=solver)]
    assert [p.cost for p in paths] == astar and all(p.distinct for p in paths)


def test_robots3_scipy_floor(benchmark, robots):
    csgraph = pytest.importorskip("scipy.sparse.csgraph", reason="needs scipy (the test extra)")
    start, goal = _robots_scene()
    J = joint_grid_graph(grid_graph((SIDE, SIDE), connectivity=4), 3)
    A = J.to_graph().to_scipy()
    s = int(J.nearest(start))
    d = benchmark(lambda: csgraph.dijkstra(A, indices=s))
    assert np.isfinite(d[int(J.nearest(goal))])


def test_robots3_dehn_keyed_baseline(benchmark, robots):
    """The straightforward planner keyed by Dehn-reduced words (the paper's method):
    it reports k "classes" of which some coincide (proven by braids, independently of
    the words and of the rewriting system); ours returns k pairwise distinct ones."""
    import fpgroups as fg
    space, solver = robots
    k = 20 if FULL else 5
    dehn = fg.DehnSolver(space.presentation)
    J = joint_grid_graph(grid_graph((7, 7), connectivity=4), 3)
    s, g = J.nearest(ROBOT_START), J.nearest(ROBOT_GOAL)
    found = benchmark.pedantic(
        lambda: baseline_robots(J, space, s, g, k, key=lambda w: dehn.reduce(Word(w)).letters),
        rounds=1, iterations=1)
    same = braid_distinct_pairs([J.points(nodes) for _, _, nodes in found])
    distinct = len(found) - len({i for _, i in same})
    print(f"\nDehn keys: {len(found)} reported, {distinct} distinct classes (braids)")
    assert len(found) == k and same
    ours = _robots_run(space, solver, k)
    assert braid_distinct_pairs([p.points for p in ours]) == []


def test_robots3_baseline_astar(benchmark, robots):
    space, solver = robots
    J = joint_grid_graph(grid_graph((7, 7), connectivity=4), 3)
    s, g = J.nearest(ROBOT_START), J.nearest(ROBOT_GOAL)
    found = benchmark.pedantic(lambda: baseline_robots(J, space, s, g, 5), rounds=1,
                               iterations=1)
    ours = _robots_run(space, solver, 5)
    assert [c for c, _, _ in found] == [p.cost for p in ours]
