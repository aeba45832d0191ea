"""The kit's loop strategies (``topo.testing``).

In every kind of space the loops are closed, avoid the obstacles, and have the words a
loop must have (reversal inverts, rotation conjugates).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import Phase, assume, find, given, settings, strategies as st

from topo import CoordinationSpace, LinkComplement, PlanarSpace, TorusSpace
from topo import testing as topo_testing

from fpgroups import Word, testing as fg_testing

PLANAR = PlanarSpace(disks=[((0.0, 0.0), 1.0), ((4.0, 0.0), 1.0)],
                     polygons=[[(1.5, 2.0), (2.5, 2.0), (2.0, 3.0)]])
TORI = TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 2.0, 0.5), ((7, 0, 0), (1, 0, 0), 2.0, 0.5)])
SLAB = TorusSpace(slabs=[([[0, 0], [10, 0], [10, 4], [0, 4]],
                          [[[1, 1], [4, 1], [4, 3], [1, 3]], [[6, 1], [9, 1], [9, 3], [6, 3]]],
                          0.0, 1.0)])
ROBOTS = CoordinationSpace(3)
_t = np.linspace(0, 2 * np.pi, 48, endpoint=False)
TREFOIL = LinkComplement.from_polygons(
    [np.c_[np.sin(_t) + 2 * np.sin(2 * _t), np.cos(_t) - 2 * np.cos(2 * _t), -np.sin(3 * _t)]],
    radius=0.3)
LINK_SOLVER = TREFOIL.solver()
SPACES = {"planar": PLANAR, "tori": TORI, "slab": SLAB, "robots": ROBOTS, "trefoil": TREFOIL}
# spaces whose word is additive over segments, so rotating a loop conjugates its word
ADDITIVE = ["planar", "tori", "slab", "robots"]


def _point_shape(space):
    return (space.n_robots, space.dim) if hasattr(space, "n_robots") else (space.dim,)


@pytest.mark.parametrize("name", list(SPACES))
def test_loops_are_closed_and_free(name):
    space = SPACES[name]

    @settings(max_examples=40, deadline=None)
    @given(topo_testing.closed_paths(space, max_vertices=5))
    def check(loop):
        assert loop.ndim == 1 + len(_point_shape(space)) and loop.shape[1:] == _point_shape(space)
        assert len(loop) >= 2 and np.array_equal(loop[0], loop[-1])
        assert space.free_points(loop).all()
        assert space.free_segments(loop[:-1], loop[1:]).all()
        space.word(loop)  # defined: raises on a segment that meets an obstacle
        # free_segments is not symmetric in floating point: TorusSpace's slab test calls
        # (0, -1e-114, 0) -> (0, -1, 0) free and its reverse not (the far end rounds onto
        # the closed slab), so reversal is checked where the reverse is free too
        back = loop[::-1]
        assume(space.free_segments(back[:-1], back[1:]).all())
        if name in ("planar", "tori", "slab", "robots"):  # letter for letter
            assert space.word(back) == space.word(loop).inverse()
        else:   # links: the words agree in the group
            fg_testing.assert_same_element(space.presentation, space.word(back),
                                           space.word(loop).inverse(), solver=LINK_SOLVER)

    check()


@pytest.mark.parametrize("name", list(SPACES))
def test_loops_reach_nontrivial_words(name):
    space = SPACES[name]
    quick = settings(max_examples=1000, phases=[Phase.generate], database=None, deadline=None)
    loop = find(topo_testing.closed_paths(space, max_vertices=6), lambda p: len(space.word(p)) > 0,
                settings=quick)
    assert np.array_equal(loop[0], loop[-1]) and space.free_segments(loop[:-1], loop[1:]).all()


TREFOIL_BACK_AND_FORTH = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [-1.20788381e-140, 0.0, 0.0],
                                   [0.0, 0.0, 0.0]])


def test_trefoil_reversed_degenerate_loop_has_the_inverse_word():
    # x = 0 lies in a slab 3e-16 wide beside the crossing at x = -3.3e-16, where the two
    # strands leaving the crossing were sorted by rounding noise: (-1.2e-140, 0, 0) got the
    # thin face between them, (0, 0, 0) the central one (issue 13)
    loop = TREFOIL_BACK_AND_FORTH
    assert TREFOIL.word(loop) == TREFOIL.word(loop[::-1]) == Word()
    fg_testing.assert_same_element(TREFOIL.presentation, TREFOIL.word(loop[::-1]),
                                   TREFOIL.word(loop).inverse(), solver=LINK_SOLVER)


def test_trefoil_out_and_back_to_a_point_below_a_curve_vertex_is_trivial():
    # the far end lies 5.6e-152 beside the strand through the curve's vertex (0, -1, 0):
    # the crossing's parameter rounded to 1.0 going out (dropped) and to 5e-153 coming
    # back (kept), so the out-and-back loop had the word u4^-1 u2 (issue 13)
    loop = np.array([[0.0, 0.0, 0.0], [-5.63628137e-152, -1.0, -1.0], [0.0, 0.0, 0.0]])
    assert TREFOIL.word(loop) == Word()
    out, back = loop[:2], loop[1:]
    assert TREFOIL.word(back) == TREFOIL.word(out).inverse()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.sampled_from([0.0, 1e-300, -5.6e-152, 1.0, -1.0, 0.5]),
                          st.sampled_from([0.0, -1.0, 1.0, 3.0, -3.0]),
                          st.sampled_from([0.0, -1.0, 1.0, 2.0])), min_size=2, max_size=4))
def test_trefoil_reversed_degenerate_paths_have_the_inverse_word(points):
    # paths through the curve's vertices' verticals, slab boundaries and tiny offsets
    path = np.array(points)
    assume(TREFOIL.free_segments(path[:-1], path[1:]).all())
    fg_testing.assert_same_element(TREFOIL.presentation, TREFOIL.word(path[::-1]),
                                   TREFOIL.word(path).inverse(), solver=LINK_SOLVER)


@pytest.mark.parametrize("name", ADDITIVE)
def test_rotating_a_loop_conjugates_its_word(name):
    space = SPACES[name]

    @settings(max_examples=25, deadline=None)
    @given(topo_testing.closed_paths(space, max_vertices=5))
    def check(loop):
        k = len(loop) // 2
        rotated = np.concatenate([loop[k:], loop[1:k + 1]])
        assert space.word(rotated) == space.word(loop).conjugate(space.word(loop[:k + 1]))

    check()


def test_points_are_free_and_in_the_bounds():
    @settings(max_examples=25, deadline=None)
    @given(topo_testing.points(PLANAR, bounds=([-3, -3], [6, 4])))
    def check(p):
        assert p.shape == (2,) and PLANAR.free_points(p[None])[0]
        assert (-3 <= p).all() and (p <= [6, 4]).all()

    check()


def test_a_given_base_point_is_kept_and_must_be_free():
    base = np.array([2.0, -2.0])

    @settings(max_examples=10, deadline=None)
    @given(topo_testing.closed_paths(PLANAR, base=base))
    def check(loop):
        assert np.array_equal(loop[0], base) and np.array_equal(loop[-1], base)

    check()
    with pytest.raises(ValueError, match="not a free point"):
        find(topo_testing.closed_paths(PLANAR, base=[0.0, 0.0]), lambda p: True)


def test_default_bounds_contain_the_obstacles():
    low, high = topo_testing.default_bounds(PLANAR)
    assert (low < [-1, -1]).all() and (high > [5, 3]).all()
    low, high = topo_testing.default_bounds(TORI)
    assert (low < [-2.5, -2.5, -2.5]).all() and (high > [9.5, 2.5, 2.5]).all()
    low, high = topo_testing.default_bounds(SLAB)
    assert (low < [0, 0, -1]).all() and (high > [10, 4, 1]).all()
    low, high = topo_testing.default_bounds(TREFOIL)  # |x|, |y| <= 3, |z| <= 1, tubes 0.3
    assert (low < [-3, -3, -1.3]).all() and (high > [3, 3, 1.3]).all()


ROBOTS_SIMULTANEOUS = np.array([[[0.0, 0.0], [7.94509996e-68, 0.0], [0.0, 1.0]],
                                [[0.0, 0.0], [0.0, 1.0], [1.0, 0.0]],
                                [[0.0, 0.0], [0.0, 1.0], [0.0, 0.5]],
                                [[0.0, 0.0], [7.94509996e-68, 0.0], [0.0, 1.0]]])


def test_robots_reversed_loop_through_simultaneous_crossings_has_the_inverse_word():
    # crossing times 0 and 8e-67 forward became 1.0 and 1.0 backward (1 / (1 + 8e-67)):
    # ordered alike both ways, the words were different elements of P_3 (issue 13)
    loop = ROBOTS_SIMULTANEOUS
    assert ROBOTS.word(loop[::-1]) == ROBOTS.word(loop).inverse()
    fg_testing.assert_same_element(ROBOTS.presentation, ROBOTS.word(loop[::-1]),
                                   ROBOTS.word(loop).inverse())


@settings(max_examples=200, deadline=None)
@given(st.lists(st.lists(st.tuples(st.sampled_from([0.0, 1.0, 0.5, -1.0, 1e-300, 7.9e-68,
                                                    1 - 2 ** -53, 3.0]),
                                   st.sampled_from([0.0, 1.0, 0.5, -1.0, 2.0])),
                         min_size=3, max_size=3), min_size=2, max_size=5))
def test_robots_reversed_segment_has_the_inverse_letters(points):
    # robots on one vertical line at tiny or dyadic offsets: simultaneous crossings
    path = np.array(points)
    assume(ROBOTS.free_segments(path[:-1], path[1:]).all())
    assert ROBOTS.word(path[::-1]) == ROBOTS.word(path).inverse()
