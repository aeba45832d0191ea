"""The h-augmented search: validity, optimality against brute force and a baseline,
class identity modes, options and errors. Uses a toy space (tests/planning_toys.py)
so that it does not depend on topo."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import Word
from fpgroups.solvers.base import Solver
from planning import (ClassesMayRepeatWarning, InvalidQueryError, NotAFreeVertexError,
                      UnreachableError, grid_graph, homotopy_classes, iter_homotopy_classes,
                      shortest_loops, shortest_path_in_class)
from planning.classes import ClassTable
from _support.planning_toys import DiskRaySpace, baseline_classes, baseline_graph
from planning.testing import validate_path

ONE = DiskRaySpace([((3.5, 3.5), 1.2)])
TWO = DiskRaySpace([((3.0, 3.0), 1.0), ((7.0, 4.0), 1.0)])


def brute_force(graph, space, start, goal, max_len):
    """Min cost per class over all walks of at most ``max_len`` unit arcs (4-grid)."""
    labels = {}
    tails = graph.tails()
    offsets, letters = space.segment_words(graph.positions[tails], graph.positions[graph.indices])
    for a, (u, v) in enumerate(zip(tails.tolist(), graph.indices.tolist(), strict=True)):
        labels.setdefault(u, []).append((v, Word(letters[offsets[a]:offsets[a + 1]].tolist())))
    layer, best = {(start, Word())}, {}
    for length in range(max_len + 1):
        for v, w in layer:
            if v == goal and w not in best:
                best[w] = float(length)
        layer = {(u, w * lab) for v, w in layer for u, lab in labels[v]}
    return best


@pytest.fixture(scope="module")
def grid_one():
    return grid_graph((8, 8), connectivity=4, space=ONE)


def test_paths_are_valid_and_sorted(grid_one):
    paths = homotopy_classes(grid_one, (0, 0), (7, 7), ONE, k=6)
    assert len(paths) == 6
    costs = [p.cost for p in paths]
    assert costs == sorted(costs)
    for p in paths:
        validate_path(grid_one, ONE, p, grid_one.nearest((0, 0)), grid_one.nearest((7, 7)))
        assert p.distinct is True and p.method == "free"
    assert len({p.normal_form for p in paths}) == 6


def test_matches_brute_force(grid_one):
    s, g = grid_one.nearest((1, 2)), grid_one.nearest((6, 4))
    max_len = 17
    brute = brute_force(grid_one, ONE, s, g, max_len)
    paths = [p for p in homotopy_classes(grid_one, s, g, ONE, k=12) if p.cost <= max_len]
    assert {p.word: p.cost for p in paths} == brute


def test_astar_dijkstra_and_bucket_widths_agree():
    G = grid_graph((11, 9), connectivity=8, space=TWO)
    s, g = G.nearest((0, 0)), G.nearest((10, 8))
    ref = [(round(p.cost, 9), p.normal_form) for p in homotopy_classes(G, s, g, TWO, k=8)]
    for opts in ({"heuristic": None}, {"bucket_width": 0.3}, {"bucket_width": 7.0},
                 {"heuristic": None, "bucket_width": 5.0}):
        got = [(round(p.cost, 9), p.normal_form) for p in homotopy_classes(G, s, g, TWO, k=8,
                                                                           **opts)]
        assert got == ref, opts


def test_against_straightforward_baseline():
    G = grid_graph((11, 9), connectivity=8, space=TWO)
    s, g = G.nearest((0, 4)), G.nearest((10, 4))
    ours = homotopy_classes(G, s, g, TWO, k=10)
    base = baseline_classes(baseline_graph(G, TWO), G.positions, s, g, 10)
    assert np.allclose([p.cost for p in ours], [c for c, _ in base])
    kth = ours[-1].cost
    strict = {p.word for p in ours if p.cost < kth - 1e-9}
    assert strict == {Word(w) for c, w in base if c < kth - 1e-9}


def test_deterministic_and_tie_break(grid_one):
    a = homotopy_classes(grid_one, (0, 3), (7, 3), ONE, k=5)
    b = homotopy_classes(grid_one, (0, 3), (7, 3), ONE, k=5)
    assert [p.nodes for p in a] == [p.nodes for p in b]
    # above and below the symmetric disk: equal costs, ordered by shortlex of the class
    for p, q in zip(a, a[1:], strict=False):
        if abs(p.cost - q.cost) < 1e-9:
            assert p.normal_form.shortlex_key() < q.normal_form.shortlex_key()


def test_loops_are_nontrivial(grid_one):
    loops = shortest_loops(grid_one, (1, 1), ONE, k=4)
    assert all(p.word and p.nodes[0] == p.nodes[-1] for p in loops)
    assert {p.format() for p in loops[:2]} == {"u1", "u1^-1"}
    assert loops[0].cost == loops[1].cost


def test_target_class(grid_one):
    all_paths = homotopy_classes(grid_one, (0, 0), (7, 7), ONE, k=6)
    want = all_paths[-1]
    got = shortest_path_in_class(grid_one, (0, 0), (7, 7), ONE, want.word)
    assert got.normal_form == want.normal_form and got.cost == want.cost
    got = shortest_path_in_class(grid_one, (0, 0), (7, 7), ONE, "u1^2")
    assert got.normal_form == Word([1, 1])


def test_max_cost_and_cap(grid_one):
    paths = homotopy_classes(grid_one, (0, 0), (7, 7), ONE, k=50, max_cost=30)
    assert paths and max(p.cost for p in paths) <= 30
    capped = homotopy_classes(grid_one, (0, 0), (7, 7), ONE, k=3, max_classes_per_vertex=3)
    assert len(capped) == 3 and len({p.normal_form for p in capped}) == 3


def test_lazy_generator_and_progress(grid_one):
    seen = []
    gen = iter_homotopy_classes(grid_one, (0, 0), (7, 7), ONE, progress=seen.append)
    first = next(gen)
    assert first.cost == 14.0 and seen and "expanded" in seen[-1]


def test_errors(grid_one):
    with pytest.raises(NotAFreeVertexError, match="not in the free space"):
        homotopy_classes(grid_one, (3.5, 3.5), (7, 7), ONE)
    with pytest.raises(NotAFreeVertexError, match="not in the graph"):
        homotopy_classes(grid_one, 10_000, 0, ONE)
    with pytest.raises(InvalidQueryError, match="k must be"):
        homotopy_classes(grid_one, 0, 1, ONE, k=0)
    with pytest.raises(InvalidQueryError, match="unknown heuristic"):
        homotopy_classes(grid_one, 0, 1, ONE, heuristic="chebyshev")
    mask = np.ones((6, 6), bool)
    mask[3, :] = False                                   # a wall: two components
    walled = grid_graph((6, 6), connectivity=8, free=mask)
    with pytest.raises(UnreachableError):
        homotopy_classes(walled, (0, 0), (5, 5), ONE)
    with pytest.raises(UnreachableError, match="within cost"):
        homotopy_classes(grid_one, (0, 0), (7, 7), ONE, max_cost=5)


# -- class identity ------------------------------------------------------------------
class Z2Solver(Solver):
    """Z^2 = <a, b | [a, b]>: complete, deliberately not canonical (returns the word)."""
    canonical, complete, method = False, True, "test-z2"

    def _reduce(self, word):
        return word

    def is_identity(self, w):
        return not any(self.presentation.word(w).exponent_sums(2))


class Unsure(Z2Solver):
    complete, method = None, "test-unsure"

    def is_identity(self, w):
        return True if not self.presentation.word(w) else None


Z2 = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")


def test_bucketed_mode_merges_equal_elements():
    t = ClassTable(Z2Solver(Z2))
    assert t.mode == "bucketed"
    ab, ba = t.intern(Z2.word("a b")), t.intern(Z2.word("b a"))
    assert ab == ba and t.intern(Z2.word("a")) != ab
    assert t.proven_distinct(ab, t.intern(Z2.word("a")))


def test_unproven_mode_never_claims_distinct():
    t = ClassTable(Unsure(Z2))
    assert t.mode == "unproven"
    ab, ba = t.intern(Z2.word("a b")), t.intern(Z2.word("b a"))
    assert ab != ba and t.proven_distinct(ab, ba) is None
    assert t.proven_distinct(ab, t.intern(Z2.word("a")))  # abelianization tells them apart


def test_incomplete_solver_warns_and_marks(grid_one):
    class NotSure(fg.FreeSolver):
        complete, method = None, "unsure-free"

        def equal(self, u, v):
            return True if self.normal_form(u) == self.normal_form(v) else None

    with pytest.warns(ClassesMayRepeatWarning):
        paths = homotopy_classes(grid_one, (0, 3), (7, 3), ONE, k=3,
                                 solver=NotSure(ONE.presentation))
    assert paths[0].distinct is True  # nothing before it
    # u1 and u1^-1 have different exponent sums: still proven distinct
    assert all(p.distinct in (True, None) for p in paths)


def test_solver_for_other_presentation_rejected(grid_one):
    with pytest.raises(InvalidQueryError, match="generators"):
        homotopy_classes(grid_one, 0, 5, ONE, solver=fg.word_problem(
            fg.Presentation.parse("<a, b>")))


# -- properties ----------------------------------------------------------------------
@settings(max_examples=15, deadline=None)
@given(cx=st.floats(2.0, 5.0), cy=st.floats(2.0, 5.0), r=st.floats(0.4, 1.4),
       sx=st.integers(0, 7), gx=st.integers(0, 7), conn=st.sampled_from([4, 8, "hex"]))
def test_property_valid_distinct_sorted(cx, cy, r, sx, gx, conn):
    # the hexagonal 8x8 grid is only 6.06 high: a disk reaching its top row leaves the
    # free region simply connected (one class), which is right but not this test's case
    assume(conn != "hex" or cy + r < 5.9)
    space = DiskRaySpace([((cx, cy), r)])
    G = grid_graph((8, 8), connectivity=conn, space=space)
    s, g = G.nearest((sx, 0)), G.nearest((gx, 7 if conn != "hex" else 6))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        paths = homotopy_classes(G, s, g, space, k=4)
    assert len(paths) == 4
    assert all(a.cost <= b.cost + 1e-12 for a, b in zip(paths, paths[1:], strict=False))
    assert len({p.normal_form for p in paths}) == 4
    for p in paths:
        validate_path(G, space, p, s, g)
    dijkstra = homotopy_classes(G, s, g, space, k=4, heuristic=None)
    assert np.allclose([p.cost for p in dijkstra], [p.cost for p in paths])
