"""Three robots: the paper's five classes, and classes proven distinct by braids.

Braids (planning.braid_check over fpgroups.braids: Artin's faithful action of B_3 on F_3) decide
homotopy from the motions alone, independently of the surfaces, the words and the
Knuth-Bendix certificate that the search relies on.
"""

from __future__ import annotations

import numpy as np
import pytest

import fpgroups as fg
from fpgroups import Word
from planning import grid_graph, homotopy_classes, joint_grid_graph, scenarios
from planning.braid_check import braid_distinct_pairs, loop_braid, same_class_by_braids
from planning.errors import InvalidPathError
from planning.testing import validate_path
import topo
from _support.planning_toys import baseline_robots


@pytest.fixture(scope="module")
def robots():
    space = topo.CoordinationSpace(3)
    solver = fg.word_problem(space.presentation)
    J = joint_grid_graph(grid_graph((7, 7), connectivity=4), 3)
    return space, solver, J


@pytest.fixture(scope="module")
def row_paths(robots):
    space, solver, J = robots
    return homotopy_classes(J, scenarios.ROBOTS3_ROW_START, scenarios.ROBOTS3_ROW_GOAL,
                            space, k=8, solver=solver)


def test_paper_five_classes_reproduced(robots):
    space, solver, _ = robots
    sc = scenarios.robots3()
    paths = sc.run(solver=solver)
    P = space.presentation
    paper = [P.word(w) for w in scenarios.ROBOTS3_PAPER_WORDS]
    s, g = sc.graph.nearest(sc.start), sc.graph.nearest(sc.goal)
    match = []
    for p in paths:
        validate_path(sc.graph, space, p, s, g)
        hits = [i for i, w in enumerate(paper) if solver.equal(p.word, w) is True]
        assert len(hits) == 1
        match.append(hits[0])
    assert sorted(match) == [0, 1, 2, 3, 4]
    assert [p.cost for p in paths] == [8.0, 8.0, 12.0, 12.0, 14.0]
    # independently of the words: the five motions are pairwise non-homotopic
    assert braid_distinct_pairs([p.points for p in paths]) == []


def test_row_classes_pairwise_distinct_by_braids(row_paths):
    assert len(row_paths) == 8
    assert braid_distinct_pairs([p.points for p in row_paths]) == []


def test_dehn_keyed_baseline_repeats_a_class(robots, row_paths):
    """Dehn's algorithm is not complete for Z x F2: keyed by Dehn-reduced words, the
    straightforward planner reports 5 "classes" of which two are one class."""
    space, solver, J = robots
    dehn = fg.DehnSolver(space.presentation)
    assert dehn.complete is not True
    s = J.nearest(scenarios.ROBOTS3_ROW_START)
    g = J.nearest(scenarios.ROBOTS3_ROW_GOAL)
    found = baseline_robots(J, space, s, g, 5, key=lambda w: dehn.reduce(Word(w)).letters)
    keys = [dehn.reduce(Word(w)) for _, w, _ in found]
    assert len(set(keys)) == 5                                  # 5 distinct Dehn keys ...
    same = braid_distinct_pairs([J.points(nodes) for _, _, nodes in found])
    assert same                                                 # ... not 5 classes
    for j, i in same:
        assert solver.equal(Word(found[i][1]), Word(found[j][1])) is True
    # ours: same costs, 5 distinct classes
    assert [c for c, _, _ in found] == [p.cost for p in row_paths[:5]]
    assert braid_distinct_pairs([p.points for p in row_paths[:5]]) == []


def test_braids_agree_with_the_solver(robots, row_paths):
    """On every pair of motions (ours and the free-reduction baseline's), braid
    triviality of the loop and the solver's equality of the words agree."""
    space, solver, J = robots
    s = J.nearest(scenarios.ROBOTS3_ROW_START)
    g = J.nearest(scenarios.ROBOTS3_ROW_GOAL)
    found = baseline_robots(J, space, s, g, 8)
    motions = [p.points for p in row_paths] + [J.points(n) for _, _, n in found]
    words = [p.word for p in row_paths] + [Word(w) for _, w, _ in found]
    agree = 0
    for i in range(len(motions)):
        for j in range(i):
            assert space.word(motions[i]) == words[i]
            assert same_class_by_braids(motions[i], motions[j]) is \
                solver.equal(words[i], words[j])
            agree += 1
    assert agree == len(motions) * (len(motions) - 1) // 2


def test_loop_braid_is_a_pure_braid(row_paths):
    from fpgroups.braids import braid_permutation
    b = loop_braid(row_paths[1].points, row_paths[2].points)
    assert b and braid_permutation(b, 3) == (0, 1, 2)


def test_loop_braid_bad_inputs(row_paths):
    a = row_paths[0].points
    with pytest.raises(InvalidPathError, match="same first and last"):
        loop_braid(a, a[:-1])
    with pytest.raises(InvalidPathError, match="motions"):
        loop_braid(a[:, :, 0], a[:, :, 0])
    clash = np.array([[[0., 0.], [2., 0.]], [[1., 0.], [1., 0.]], [[0., 0.], [2., 0.]]])
    with pytest.raises(InvalidPathError, match="collide"):
        loop_braid(clash, clash)
