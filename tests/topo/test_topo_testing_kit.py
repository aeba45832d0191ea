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

from fpgroups import testing as fg_testing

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
        # links: the words should agree in the group, but at tie positions they do not
        # (a known topo bug, the strict xfail below)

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


@pytest.mark.xfail(strict=True, reason="topo bug: LinkComplement.word's tie rule pushes a "
                   "segment to its right, so a path and its reverse get words of different "
                   "nearby paths; here they are different group elements")
def test_trefoil_reversed_degenerate_loop_has_the_inverse_word():
    loop = TREFOIL_BACK_AND_FORTH
    fg_testing.assert_same_element(TREFOIL.presentation, TREFOIL.word(loop[::-1]),
                                   TREFOIL.word(loop).inverse(), solver=LINK_SOLVER)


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
