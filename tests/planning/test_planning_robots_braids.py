"""N robots keyed by their braids: robots4, robots5, N = 6, and robots3 beside standard forms.

The search keys classes by Garside's left normal form of the words' braids
(:class:`topo.coordination.keys.BraidKeySolver`). Two independent checks of the returned
classes: a second canonical key of the same braids (Artin's action on F_N), and the braids
of the *motions* (planning.braid_check: x-order swaps of the robots, no surfaces, no
words), decided by Artin's action.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import fpgroups as fg
from fpgroups.braids import left_normal_form
from planning import grid_graph, homotopy_classes, joint_grid_graph, scenarios
from planning.braid_check import braid_distinct_pairs, loop_braid
from planning.classes import ClassTable
from planning.cli import main
from planning.errors import InvalidQueryError
from planning.testing import validate_path
from topo import CoordinationSpace
from topo.coordination.keys import BraidKeySolver, artin_key


def _check_distinct_by_both_keys(sc, paths, k=5):
    solver = sc.solver if sc.solver is not None else BraidKeySolver(sc.space)
    s, g = sc.graph.nearest(sc.start), sc.graph.nearest(sc.goal)
    assert len(paths) == k
    costs = [p.cost for p in paths]
    assert costs == sorted(costs)
    for p in paths:
        validate_path(sc.graph, sc.space, p, s, g)
        assert p.distinct is True
    n = sc.space.n_robots
    # key 1: Garside's normal form of the words' braids, recomputed from the words
    garside = [solver.class_key(p.word) for p in paths]
    assert len(set(garside)) == k
    # key 2: Artin's action on F_N of the same braids
    artin = [artin_key(solver.braid(p.word), n) for p in paths]
    assert len(set(artin)) == k
    # and the motions themselves: no two returned motions are homotopic
    assert braid_distinct_pairs([p.points for p in paths]) == []
    # the loop of two paths has a nontrivial braid, its words' image too
    ref = paths[0]
    for p in paths[1:]:
        assert not left_normal_form(loop_braid(p.points, ref.points), n).is_identity()
        assert not left_normal_form(solver.braid(p.word * ref.word.inverse()),
                                    n).is_identity()


@pytest.fixture(scope="module")
def robots4_run():
    sc = scenarios.robots4()
    return sc, sc.run()


def test_robots4_five_classes_distinct_by_both_keys(robots4_run):
    sc, paths = robots4_run
    assert sc.space.n_robots == 4 and sc.k == 5
    assert isinstance(sc.solver, BraidKeySolver)
    _check_distinct_by_both_keys(sc, paths)
    assert [p.cost for p in paths] == [12.0] * 5


def test_robots5_five_classes_distinct_by_both_keys():
    sc = scenarios.robots5()
    assert sc.graph.n_vertices == 36 ** 5
    paths = sc.run()
    _check_distinct_by_both_keys(sc, paths)
    assert [p.cost for p in paths] == [12.0] * 5


def test_six_robots_plan():
    space = CoordinationSpace(6)
    G = joint_grid_graph(grid_graph((4, 3), connectivity=4), 6)
    start = np.array([[0, 0], [1, 1], [2, 0], [3, 1], [0, 2], [3, 2]], float)
    goal = np.array([[2, 0], [1, 1], [0, 0], [3, 1], [0, 2], [3, 2]], float)
    solver = BraidKeySolver(space)
    paths = homotopy_classes(G, start, goal, space, k=3, solver=solver, bucket_width=1.0)
    s, g = G.nearest(start), G.nearest(goal)
    assert len(paths) == 3
    for p in paths:
        validate_path(G, space, p, s, g)
        assert p.distinct is True
    assert len({solver.class_key(p.word) for p in paths}) == 3
    assert braid_distinct_pairs([p.points for p in paths]) == []


def test_robots3_braid_keys_beside_standard_forms():
    std = scenarios.robots3()
    braid = scenarios.robots3(keys="braid")
    a, b = std.run(), braid.run()
    # the same classes at the same costs (ties at one cost may come in another order,
    # each key breaking them by its own canonical order)
    assert [p.cost for p in a] == [p.cost for p in b]
    solver = fg.word_problem(std.space.presentation)
    bs = braid.solver
    for p in b:
        assert p.distinct is True
    for cost in sorted({p.cost for p in a}):
        ours = [p for p in b if p.cost == cost]
        theirs = [p for p in a if p.cost == cost]
        if cost < max(p.cost for p in a):   # groups cut by k may differ in the last group
            assert {solver.normal_form(p.word) for p in ours} == \
                {solver.normal_form(p.word) for p in theirs}
            assert {bs.class_key(p.word) for p in ours} == \
                {bs.class_key(p.word) for p in theirs}
    _check_distinct_by_both_keys(braid, b)


def test_keyed_class_table_extends_keys_like_whole_words():
    space = CoordinationSpace(4)
    solver = BraidKeySolver(space)
    table = ClassTable(solver)
    assert table.mode == "keyed" and table.intern(fg.Word()) == 0
    P = space.presentation
    labels = [fg.Word(), P.word("u12 u34"), P.word("u14pm^-1"), P.word("u23 u13+")]
    rng = np.random.default_rng(5)
    cls = np.zeros(1, np.int64)
    word = fg.Word()
    for _ in range(30):
        lab = int(rng.integers(1, len(labels)))
        cls = table.product(cls, np.array([lab]), labels)
        word = word * labels[lab]
        assert int(cls[0]) == table.intern(word)
    # distinct ids are distinct keys, proven distinct
    assert len(set(table.keys)) == len(table)
    assert table.proven_distinct(0, len(table) - 1) is (len(table) > 1)


def test_cli_demo_robots4_json(capsys, robots4_run):
    assert main(["demo", "robots4", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["scenario"] == "robots4" and len(data["classes"]) == 5
    assert all(c["distinct"] is True for c in data["classes"])
    _, paths = robots4_run
    assert [c["word"] for c in data["classes"]] == [p.format() for p in paths]


def test_bad_keys_and_robot_counts_are_typed_errors():
    with pytest.raises(InvalidQueryError, match="keys"):
        scenarios.robots4(keys="dehn")
    assert "robots4" in scenarios.SCENARIOS and "robots5" in scenarios.SCENARIOS
