"""planning's errors: the hierarchy, one typed leaf per kind of bad argument, the named
extras, and the command-line wrapper shared with fpgroups."""

from __future__ import annotations

import argparse
import io
import pickle
import sys

import numpy as np
import pytest

import fpgroups as fg
import fpgroups.cli
import fpgroups.errors
import planning
import planning.cli
from planning import (Graph, InvalidGraphError, InvalidPathError, InvalidQueryError,
                      InvalidSpaceError, JointGraph, NotAFreeVertexError, NotAGraphError,
                      NotASpaceError, PlanningError, SearchBudgetError, UnreachableError,
                      grid_graph, homotopy_classes, joint_grid_graph, scenarios, shorten)
from planning import batch, plot
from planning.braid_check import loop_braid
from planning.errors import __all__ as ERRORS
from planning.labels import LabelledGraph, LabelTable
from _support.planning_toys import DiskRaySpace

ONE = DiskRaySpace([((3.5, 3.5), 1.2)])
LEAVES = [InvalidGraphError, NotAGraphError, InvalidQueryError, NotAFreeVertexError,
          InvalidPathError, InvalidSpaceError, NotASpaceError, UnreachableError]


# -- the hierarchy ----------------------------------------------------------------------
@pytest.mark.parametrize("leaf", LEAVES)
def test_every_leaf_is_a_planning_fpgroups_and_value_error(leaf):
    assert issubclass(leaf, PlanningError)
    assert issubclass(leaf, fg.FPGroupsError) and issubclass(leaf, ValueError)
    e = leaf("bad thing", 7)
    assert e.value == 7 and str(e) == "bad thing"


@pytest.mark.parametrize("leaf", LEAVES + [PlanningError])
def test_every_leaf_survives_pickling_with_its_value(leaf):
    e = pickle.loads(pickle.dumps(leaf("bad thing", [7])))
    assert type(e) is leaf and str(e) == "bad thing" and e.value == [7]


def test_search_budget_error_is_a_budget_error_with_its_partial_result():
    assert issubclass(SearchBudgetError, PlanningError)
    assert issubclass(SearchBudgetError, fg.BudgetExceededError)
    e = pickle.loads(pickle.dumps(SearchBudgetError("out", [1, 2], "max_seconds=1", 1.0)))
    assert (str(e), e.partial, e.budget, e.value) == ("out", [1, 2], "max_seconds=1", 1.0)


def test_not_a_graph_is_also_a_type_error():
    assert issubclass(NotAGraphError, TypeError) and issubclass(NotAGraphError,
                                                                InvalidGraphError)
    assert issubclass(NotAFreeVertexError, InvalidQueryError)


def test_errors_are_exported_and_left_fpgroups():
    assert set(LEAVES) | {PlanningError, SearchBudgetError} == {
        getattr(planning.errors, n) for n in ERRORS}
    assert all(getattr(planning, n) is getattr(planning.errors, n) for n in ERRORS)
    assert set(ERRORS) <= set(planning.__all__)
    for name in ("PlanningError", "UnreachableError"):
        assert not hasattr(fpgroups.errors, name) and name not in fpgroups.errors.__all__
        assert not hasattr(fg, name)


# -- each bad argument raises its leaf, with the value ---------------------------------
def test_invalid_graphs():
    with pytest.raises(InvalidGraphError, match="connectivity") as e:
        grid_graph((3, 3), connectivity=5)
    assert e.value.value == 5
    with pytest.raises(InvalidGraphError, match="returned 1 values"):
        grid_graph((3, 3), free=lambda p: np.ones(1, bool))
    with pytest.raises(InvalidGraphError, match="metric"):
        Graph(np.zeros((2, 2)), [0, 1, 2], [1, 0], [1.0, 1.0], metric="chebyshev")
    with pytest.raises(InvalidGraphError, match="positions"):
        Graph(np.zeros(2), [0, 0, 0], [], [])
    with pytest.raises(InvalidGraphError, match="tail"):
        Graph.from_arcs([[0, 0], [1, 0]], [0, 2], [1, 0], [1.0, 1.0])
    with pytest.raises(InvalidGraphError, match="distinct vertices") as e:
        joint_grid_graph(grid_graph((2, 1), connectivity=4), 3)
    assert e.value.value == 3


def test_not_a_graph():
    G = grid_graph((3, 3), connectivity=4)
    for build in (lambda: homotopy_classes([[0, 1]], 0, 1, ONE),
                  lambda: LabelledGraph("G", ONE),
                  lambda: JointGraph(G.to_networkx(), 2)):
        with pytest.raises(NotAGraphError) as e:
            build()
        assert isinstance(e.value, TypeError)


def test_invalid_queries():
    G = grid_graph((3, 3), connectivity=4)
    with pytest.raises(InvalidQueryError, match="no arc 0 -> 8") as e:
        G.arc(0, 8)
    assert e.value.value == (0, 8)
    with pytest.raises(InvalidQueryError, match="2 coordinates"):
        G.nearest([0.0, 0.0, 0.0])
    with pytest.raises(InvalidQueryError, match="unknown scenario 'nowhere'") as e:
        scenarios.get("nowhere")
    assert e.value.value == "nowhere"
    with pytest.raises(InvalidQueryError, match="k must be"):
        homotopy_classes(G, 0, 1, ONE, k=-1)


def test_start_or_goal_not_a_free_vertex():
    G = grid_graph((8, 8), connectivity=8, space=ONE)
    with pytest.raises(NotAFreeVertexError, match="goal vertex -1") as e:
        homotopy_classes(G, 0, -1, ONE)
    assert e.value.value == -1
    with pytest.raises(NotAFreeVertexError, match="not near a free vertex"):
        homotopy_classes(G, (0, 0), (30.0, 30.0), ONE)
    J = joint_grid_graph(grid_graph((3, 3), connectivity=4), 2)
    with pytest.raises(NotAFreeVertexError, match="two robots"):
        homotopy_classes(J, J.encode([[0, 0]])[0], J.encode([[8, 7]])[0], ONE)
    with pytest.raises(NotAFreeVertexError, match="out of range"):
        J.encode([[0, 9]])


def test_invalid_paths():
    with pytest.raises(InvalidPathError, match="at least one point"):
        shorten(np.zeros((0, 2)), ONE)
    nine = np.zeros((2, 9, 2))
    nine[:, :, 0] = np.arange(9)
    with pytest.raises(InvalidPathError, match="at most 8 robots") as e:
        loop_braid(nine, nine)
    assert e.value.value == 9


def test_a_space_breaking_its_contract():
    with pytest.raises(InvalidSpaceError, match="letter 4") as e:
        LabelTable(3).intern_csr(np.array([0, 1]), np.array([4]))
    assert e.value.value == 4
    with pytest.raises(InvalidSpaceError, match="offsets"):
        LabelTable(3).intern_csr(np.array([], np.int64), np.array([], np.int64))


# -- missing optional dependencies name their extra ------------------------------------
def _without(monkeypatch, *modules):
    for name in modules:
        monkeypatch.setitem(sys.modules, name, None)


def test_figures_without_matplotlib_name_the_plot_extra(monkeypatch):
    _without(monkeypatch, "matplotlib", "matplotlib.pyplot", "matplotlib.patches")
    for draw in (lambda: plot.plot_paths(ONE, []), lambda: plot.plot_robots([]),
                 lambda: plot.plot_knot_scene(ONE, []),
                 lambda: plot.save_knot_figure(object(), "never.png")):
        with pytest.raises(fg.MissingExtraError, match=r"fpgroups\[plot\]") as e:
            draw()
        assert e.value.extra == "plot" and e.value.package == "matplotlib"


def test_to_scipy_without_scipy_names_its_extra(monkeypatch):
    _without(monkeypatch, "scipy", "scipy.sparse")
    with pytest.raises(fg.MissingExtraError, match="scipy") as e:
        grid_graph((2, 2), connectivity=4).to_scipy()
    assert e.value.extra == "scipy"


def test_hplan_batch_on_dask_without_distributed_names_the_batch_extra(monkeypatch, capsys):
    _without(monkeypatch, "distributed")
    args = planning.cli.build_parser().parse_args(
        ["batch", "planar", "--queries", "1", "--k", "1", "--dask-workers", "1"])
    with pytest.raises(fg.MissingExtraError, match=r"fpgroups\[batch\]") as e:
        batch.run_batch_command(args)
    assert e.value.extra == "batch"
    capsys.readouterr()
    assert planning.cli.main(["batch", "planar", "--queries", "1", "--k", "1",
                              "--dask-workers", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("hplan batch: error:") and "[batch]" in err[0]


# -- one command-line wrapper for both programs ----------------------------------------
def test_both_command_lines_share_run_command():
    assert planning.cli.run_command is fpgroups.cli.run_command


@pytest.mark.parametrize("raised, code, stderr", [
    (PlanningError("first line\nsecond line"), 2, "prog cmd: error: first line\n"),
    (fg.FPGroupsError(""), 2, "prog cmd: error: FPGroupsError\n"),
    (KeyboardInterrupt(), 130, "prog cmd: interrupted\n"),
])
def test_run_command_turns_errors_into_exit_codes(raised, code, stderr, capsys):
    def run(args):
        raise raised
    assert fpgroups.cli.run_command(run, argparse.Namespace(command="cmd"), prog="prog") == code
    assert capsys.readouterr().err == stderr


def test_run_command_passes_results_and_other_errors():
    ns = argparse.Namespace(command="cmd")
    assert fpgroups.cli.run_command(lambda a: None, ns, prog="p") == 0
    assert fpgroups.cli.run_command(lambda a: 3, ns, prog="p") == 3
    with pytest.raises(ZeroDivisionError):   # a bug is not bad input: it keeps its traceback
        fpgroups.cli.run_command(lambda a: 1 / 0, ns, prog="p")


def test_run_command_stops_quietly_on_a_closed_pipe(monkeypatch):
    def run(args):
        raise BrokenPipeError
    stderr = io.StringIO()
    monkeypatch.setattr(sys, "stderr", stderr)
    assert fpgroups.cli.run_command(run, argparse.Namespace(command="cmd"), prog="p") == 0
    assert stderr.closed


def test_hplan_bad_k_is_one_line_and_exit_2(capsys):
    assert planning.cli.main(["demo", "planar", "--k", "0"]) == 2
    err = capsys.readouterr().err
    assert err == "hplan demo: error: --k must be a positive number of classes, got 0\n"


def test_search_options_are_checked_before_any_work():
    G = grid_graph((3, 3), connectivity=4)
    with pytest.raises(InvalidQueryError, match="bucket_width") as e:
        homotopy_classes(G, 0, 8, ONE, bucket_width=0)
    assert e.value.value == 0
    with pytest.raises(InvalidQueryError, match="max_classes_per_vertex"):
        homotopy_classes(G, 0, 8, ONE, max_classes_per_vertex=0)


def test_a_start_whose_arcs_all_weigh_nothing_still_searches():
    pos = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]
    G = Graph.from_arcs(pos, [0, 1, 1, 2], [1, 0, 2, 1], [0.0, 0.0, 1.0, 1.0])
    [path] = homotopy_classes(G, 0, 2, DiskRaySpace([((1.0, 5.0), 0.5)]), k=1)
    assert path.cost == 1.0 and path.nodes == (0, 1, 2)
