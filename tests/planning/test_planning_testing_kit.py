"""``planning.testing.validate_path``, the kit's validator of planning results.

It accepts the planner's answers, and each way a path can be wrong (ends, arcs, cost,
points, collisions, word) fails with a message naming it.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fpgroups import Word
from planning import grid_graph, homotopy_classes, joint_grid_graph
from planning.testing import validate_path
from topo import CoordinationSpace, PlanarSpace

SPACE = PlanarSpace(disks=[((2.0, 2.0), 0.6), ((5.0, 3.0), 0.6)])
GRID = grid_graph((8, 6), space=SPACE, connectivity=8)
START, GOAL = GRID.nearest((0, 0)), GRID.nearest((7, 5))
PATHS = homotopy_classes(GRID, START, GOAL, SPACE, k=4)


def _changed(path, **fields):
    return dataclasses.replace(path, **fields)


@pytest.mark.parametrize("i", range(len(PATHS)))
def test_accepts_the_planners_paths(i):
    cost = validate_path(GRID, SPACE, PATHS[i], START, GOAL)
    assert cost == pytest.approx(PATHS[i].cost)


@settings(max_examples=10, deadline=None)
@given(st.sampled_from(sorted(set(range(GRID.n_vertices)) - {START})))
def test_accepts_paths_to_any_goal(goal):
    for p in homotopy_classes(GRID, START, goal, SPACE, k=2):
        validate_path(GRID, SPACE, p, START, goal)


ROBOTS = CoordinationSpace(2)
JOINT = joint_grid_graph(grid_graph((4, 4), connectivity=4), 2)
ROBOT_START = np.array([[0.0, 0.0], [3.0, 3.0]])
ROBOT_GOAL = np.array([[3.0, 3.0], [0.0, 0.0]])     # the robots swap corners


def test_accepts_joint_paths_and_refuses_a_jump():
    s, g = JOINT.nearest(ROBOT_START), JOINT.nearest(ROBOT_GOAL)
    paths = homotopy_classes(JOINT, ROBOT_START, ROBOT_GOAL, ROBOTS, k=2)
    assert len(paths) == 2
    for p in paths:
        validate_path(JOINT, ROBOTS, p, s, g)
    p = paths[0]
    nodes = (p.nodes[0],) + p.nodes[2:]
    with pytest.raises(AssertionError, match="step 0 of the path, .* is not a joint move"):
        validate_path(JOINT, ROBOTS, _changed(p, nodes=nodes, points=JOINT.points(nodes)), s, g)


def test_fails_on_wrong_ends():
    with pytest.raises(AssertionError, match="runs from .* not from"):
        validate_path(GRID, SPACE, PATHS[0], GOAL, START)


def test_fails_on_a_step_that_is_not_an_arc():
    p = PATHS[0]
    nodes = (p.nodes[0],) + p.nodes[2:]          # skip a vertex: a jump of two grid steps
    bad = _changed(p, nodes=nodes, points=GRID.points(list(nodes)))
    with pytest.raises(AssertionError, match="step 0 of the path, .* is not an arc"):
        validate_path(GRID, SPACE, bad, START, GOAL)


def test_fails_on_a_wrong_cost():
    with pytest.raises(AssertionError, match="cost .* is not the sum .* of its arc weights"):
        validate_path(GRID, SPACE, _changed(PATHS[0], cost=PATHS[0].cost + 1e-3), START, GOAL)


def test_fails_on_points_that_are_not_the_nodes():
    points = np.array(PATHS[0].points, copy=True)
    points[1] += 0.25
    with pytest.raises(AssertionError, match="points are not the positions"):
        validate_path(GRID, SPACE, _changed(PATHS[0], points=points), START, GOAL)


def test_fails_on_a_wrong_word():
    bad = _changed(PATHS[0], word=PATHS[0].word * Word([1]))
    with pytest.raises(AssertionError, match="word .* is not the word .* of its polyline"):
        validate_path(GRID, SPACE, bad, START, GOAL)


def test_fails_on_a_collision():
    # the same graph and path checked against a space with an obstacle on the path
    p = PATHS[0]
    mid = p.points[len(p.points) // 2]
    a, b = p.points[len(p.points) // 2 - 1], mid
    blocker = PlanarSpace(disks=[(tuple(0.5 * (a + b)), 0.05)])
    with pytest.raises(AssertionError, match="segment .* meets an obstacle"):
        validate_path(GRID, blocker, p, START, GOAL)
