"""The figure-eight scene (issue 14.4): no confluent system, yet every class proven distinct.

Classes are told apart by separating quotients (the solver's oracle), and merged only on
a proof of equality. The 40^3 run of the issue is in tests/benchmarks; a 16^3 grid
here keeps the test fast."""

from __future__ import annotations

import warnings

import pytest

import fpgroups as fg
from planning import scenarios
from planning.classes import ClassTable
from planning.cli import main
from planning.testing import validate_path


@pytest.fixture(scope="module")
def figure_eight_run():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
        sc = scenarios.figure_eight(resolution=16)
    with warnings.catch_warnings():
        warnings.simplefilter("error")      # no ClassesMayRepeatWarning: all proven distinct
        return sc, sc.run()


def test_no_distinct_none_in_the_figure_eight_scene(figure_eight_run):
    sc, paths = figure_eight_run
    assert sc.solver.complete is not True           # Dehn's algorithm: separation decides
    assert len(paths) == 5
    assert [p.distinct for p in paths] == [True] * 5
    s, g = sc.graph.nearest(sc.start), sc.graph.nearest(sc.goal)
    for p in paths:
        validate_path(sc.graph, sc.space, p, s, g)
    costs = [p.cost for p in paths]
    assert costs == sorted(costs)


def test_figure_eight_classes_carry_certificates_that_check(figure_eight_run):
    sc, paths = figure_eight_run
    for i in range(5):
        for j in range(i):
            d = sc.solver.decide(paths[i].word, paths[j].word)
            assert d.value is False, (i, j)
            if d.by == "separation":
                assert d.certificate.verify()
            else:                                   # different abelian buckets
                assert d.by == sc.solver.method


def test_classes_are_merged_only_on_a_proof_of_equality():
    P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
    # Dehn's algorithm cannot see a^2 b^2 = b^2 a^2; with a separation oracle of almost
    # no budget nothing separates them either (they are equal): not merged, not distinct
    solver = fg.DehnSolver(P).with_separation(fg.Separator(P, max_nodes=1))
    table = ClassTable(solver)
    assert table.mode == "unproven"
    u, v = table.intern(P.word("a^2 b^2")), table.intern(P.word("b^2 a^2"))
    assert u != v and table.proven_distinct(u, v) is None
    w = table.intern(P.word("a^2 b^2 a b a^-1 b^-1"))     # reduced to u by a relator: merged
    assert w == u
    x = table.intern(P.word("a^3 b"))
    assert table.proven_distinct(u, x) is True


def test_demo_lists_the_figure_eight_scene():
    with pytest.raises(SystemExit):
        main(["demo", "no-such-scene"])
    assert "figure-eight" in scenarios.SCENARIOS
