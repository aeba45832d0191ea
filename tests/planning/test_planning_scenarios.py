"""The paper's scenarios on the topo spaces, shortening, and the command line."""

from __future__ import annotations

import json

import numpy as np
import pytest

import fpgroups as fg
from planning import scenarios, shorten
from planning.classes import abelian_key_matrix
from planning.cli import main
from planning.testing import validate_path


@pytest.fixture(scope="module")
def planar_run():
    sc = scenarios.planar()
    return sc, sc.run()


def test_planar_five_classes(planar_run):
    sc, paths = planar_run
    s, g = sc.graph.nearest(sc.start), sc.graph.nearest(sc.goal)
    assert len(paths) == 5 and len({p.normal_form for p in paths}) == 5
    for p in paths:
        validate_path(sc.graph, sc.space, p, s, g)


def test_shortening_keeps_word_and_shortens(planar_run):
    sc, paths = planar_run
    for p in paths:
        q = shorten(p, sc.space)
        assert q.word == p.word and q.cost <= p.cost + 1e-9
        assert np.allclose(q.points[0], p.points[0]) and np.allclose(q.points[-1], p.points[-1])
        assert sc.space.free_segments(q.points[:-1], q.points[1:]).all()
        assert sc.space.word(q.points) == p.word


def test_planar_loops():
    sc = scenarios.planar(loops=True)
    loops = sc.run(k=4)
    assert all(p.word and p.nodes[0] == p.nodes[-1] for p in loops)


def test_tori_four_classes():
    sc = scenarios.tori(spacing=1.0)
    paths = sc.run()
    assert len(paths) == 4 and len({p.normal_form for p in paths}) == 4
    q = shorten(paths[0], sc.space)
    assert q.word == paths[0].word and q.cost <= paths[0].cost + 1e-9


def test_robots3_five_distinct_classes():
    # the headline claim: the front door decides the robots' group (Z x F2) with a
    # canonical, complete solver; a SolverError here is a regression and fails
    sc = scenarios.robots3()
    solver = fg.word_problem(sc.space.presentation)
    assert solver.canonical and solver.complete is True
    paths = sc.run(solver=solver)
    s, g = sc.graph.nearest(sc.start), sc.graph.nearest(sc.goal)
    assert len(paths) == 5
    for p in paths:
        validate_path(sc.graph, sc.space, p, s, g)
        assert p.distinct is True
    nfs = [p.normal_form for p in paths]
    assert len(set(nfs)) == 5
    for i in range(5):
        for j in range(i):
            assert solver.equal(paths[i].word, paths[j].word) is False
    # the abelianization (Z^3 for P_3) is an independent invariant: where it differs the
    # classes are distinct without trusting the rewriting system
    K = abelian_key_matrix(sc.space.presentation)
    assert K.shape[0] == 3


def test_cli_json_and_plot(tmp_path, capsys):
    pytest.importorskip("matplotlib", reason="figures need the plot extra (matplotlib)")
    out = tmp_path / "fig.png"
    assert main(["demo", "planar", "--k", "3", "--json", "--shorten", "--plot", str(out)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["classes"]) == 3 and out.stat().st_size > 1000
    assert all(c["shortened_cost"] <= c["cost"] + 1e-9 for c in data["classes"])


def test_cli_bad_scenario():
    with pytest.raises(SystemExit):
        main(["demo", "nowhere"])
