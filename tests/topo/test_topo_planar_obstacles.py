"""PlanarSpace refuses polygons that are not simple and obstacles that meet (issue 13, item 6).

The even-odd rule made a pentagram's centre free; two touching obstacles are one obstacle
with two generators. Each is an InvalidObstacleError naming the polygon (obstacle index),
the edges and a shared point.
"""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from topo import PlanarSpace
from topo.errors import InvalidObstacleError

SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]
_ang = np.pi / 2 + 4 * np.pi * np.arange(5) / 5
PENTAGRAM = np.c_[np.cos(_ang), np.sin(_ang)]


@pytest.mark.parametrize("polygon, message", [
    (PENTAGRAM, r"polygon 0 is not simple: edges 0 and 2 meet at \[-0\.22"),
    ([[0, 0], [1, 1], [1, 0], [0, 1]],
     r"polygon 0 is not simple: edges 0 and 2 meet at \[0\.5, 0\.5\]"),
    ([[0, 0], [2, 0], [1, 0], [1, 1]], r"polygon 0 is not simple: edges 0 and 1 overlap"),
    ([[0, 0], [1, 0], [1, 0], [1, 1]], r"polygon 0 is not simple: edge 1 has length 0"),
    ([[0, 0], [2, 0], [2, 2], [1, 0], [0, 2]], r"polygon 0 is not simple: edges \d and \d meet"),
])
def test_a_polygon_that_is_not_simple_is_refused(polygon, message):
    with pytest.raises(InvalidObstacleError, match=message):
        PlanarSpace(polygons=[SQUARE + np.array([5, 5]), polygon][::-1])


def test_pentagram_centre_is_not_silently_free():
    with pytest.raises(InvalidObstacleError):
        PlanarSpace(polygons=[PENTAGRAM])


@pytest.mark.parametrize("kwargs, message", [
    (dict(polygons=[SQUARE, [[1, 0], [2, 0], [2, 1], [1, 1]]]),
     r"obstacles 0 and 1 \(polygons\) meet: edge 0 of polygon 0 and edge 0 of polygon 1 at "
     r"\[1\.0, 0\.0\]"),
    (dict(polygons=[SQUARE, [[1, 1], [2, 1], [2, 2], [1, 2]]]),
     r"obstacles 0 and 1 \(polygons\) meet: .* at \[1\.0, 1\.0\]"),
    (dict(polygons=[SQUARE, [[0.5, 0.5], [3, 0.5], [3, 3]]]),
     r"obstacles 0 and 1 \(polygons\) meet"),
    (dict(polygons=[[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1], [2, 1], [2, 2], [1, 2]]]),
     r"obstacle 1 \(polygon\) lies inside obstacle 0"),
    (dict(polygons=[[[0, 0], [4, 0], [4, 4], [0, 4]]], disks=[((2, 2), 0.5)]),
     r"obstacle 1 \(disk\) lies inside obstacle 0"),
    (dict(polygons=[SQUARE], disks=[((2, 0.5), 1.0)]),
     r"obstacles 0 \(polygon\) and 1 \(disk\) meet: edge 1 of polygon 0"),
    (dict(disks=[((0, 0), 1.0), ((2, 0), 1.0)]), r"obstacles 0 and 1 \(disks\) meet"),
])
def test_obstacles_that_meet_are_refused(kwargs, message):
    with pytest.raises(InvalidObstacleError, match=message):
        PlanarSpace(**kwargs)


def test_separate_simple_obstacles_are_accepted():
    S = PlanarSpace(polygons=[SQUARE, [[3, 0], [4, 0], [3.5, 1]],
                              [[0, 5], [1, 5], [1, 5.5], [1, 6], [0, 6]]],   # collinear vertex
                    disks=[((0.5, 3), 1.0)])
    assert S.presentation.n_generators == 4


@settings(max_examples=50, deadline=None)
@given(n=st.integers(3, 12), seed=st.integers(0, 2 ** 32 - 1))
def test_star_shaped_polygons_are_accepted_and_their_shuffles_refused(n, seed):
    rng = np.random.default_rng(seed)
    ang = np.sort(rng.uniform(0, 2 * np.pi, n))
    if np.min(np.diff(np.r_[ang, ang[0] + 2 * np.pi])) < 1e-3:
        return
    r = rng.uniform(0.5, 1.0, n)
    poly = np.c_[r * np.cos(ang), r * np.sin(ang)]
    PlanarSpace(polygons=[poly])      # simple (star-shaped about the origin): accepted
    # the same vertices in an order that winds twice round the origin cannot be simple
    if n >= 5 and n % 2 == 1:
        twice = poly[(2 * np.arange(n)) % n]
        with pytest.raises(InvalidObstacleError, match="polygon 0 is not simple"):
            PlanarSpace(polygons=[twice])
