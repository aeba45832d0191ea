"""PlanarSpace: ray words, the half-open rule, obstacles, vectorized labelling."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from fpgroups import Word
from topo import PlanarSpace
from topo.errors import (GeometryError, InvalidObstacleError, InvalidPathError,
                         ObstacleCollisionError, TopoError)

SPACE = PlanarSpace(polygons=[[[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]],
                    disks=[((5.0, 1.0), 1.0), ((9.0, -2.0), 1.5)])

coords = st.integers(-24, 40).map(lambda k: k / 2)        # a dyadic grid: ties are exact
points = st.tuples(coords, coords)
paths = st.lists(points, min_size=2, max_size=8).map(lambda p: np.array(p, float))


def winding(loop: np.ndarray, c) -> int:
    """Winding number by summing angles (independent of the rays)."""
    d = loop - np.asarray(c)
    ang = np.arctan2(d[:, 1], d[:, 0])
    return int(round(np.sum(np.angle(np.exp(1j * np.diff(ang)))) / (2 * np.pi)))


def letters_of(space, path):
    off, let = space.segment_words(path[:-1], path[1:])
    return off, let


def test_counterclockwise_loop_is_the_generator():
    loop = np.array([[7, -1], [7, 3], [3, 3], [3, -1], [7, -1]], float)
    assert SPACE.word(loop) == Word([2])
    assert SPACE.word(loop[::-1]) == Word([-2])


def test_paper_style_word_and_presentation():
    assert SPACE.presentation.generators == ("u1", "u2", "u3")
    assert SPACE.presentation.is_free()
    path = [[-1, 5], [3, 5], [3, -5], [7, -5], [7, 5], [3, 5]]   # over 1, under and round 2
    assert SPACE.presentation.format(SPACE.word(path)) == "u1^-1 u2"


def test_collision_error_names_segment_and_obstacle():
    with pytest.raises(ObstacleCollisionError) as e:
        SPACE.word([[-1, 5], [3, 5], [5, 3], [5, -3]])
    assert (e.value.segment, e.value.obstacle) == (2, 1)
    assert isinstance(e.value, TopoError)
    with pytest.raises(ObstacleCollisionError):
        SPACE.word([[0.5, 0.5]])


@pytest.mark.parametrize("bad", [np.zeros((3, 3)), np.zeros((0, 2)), [[0, np.nan]]])
def test_bad_path_shapes(bad):
    with pytest.raises(InvalidPathError) as e:
        SPACE.word(bad)
    assert isinstance(e.value, GeometryError) and isinstance(e.value, ValueError)


def test_bad_obstacles():
    with pytest.raises(InvalidObstacleError, match="disk 0"):
        PlanarSpace(disks=[((0, 0), -1)])
    with pytest.raises(InvalidObstacleError, match="polygon 0"):
        PlanarSpace(polygons=[[[0, 0], [1, 1]]])
    with pytest.raises(InvalidObstacleError, match="representative point"):
        PlanarSpace(disks=[((0, 0), 1)], representatives=[[3, 3]])
    with pytest.raises(InvalidObstacleError, match="direction"):
        PlanarSpace(disks=[((0, 0), 1)], direction=(0, 0))
    with pytest.raises(InvalidPathError, match=r"shape \(m, 2\)"):
        SPACE.free_points([1, 2])
    with pytest.raises(InvalidPathError, match="finite"):
        SPACE.segment_words([[0, 0]], [[np.inf, 0]])


def test_vertically_aligned_obstacles_get_tilted_rays():
    space = PlanarSpace(disks=[((0, 0), 1), ((0, 5), 1)])
    assert space.direction.tolist() != [0.0, 1.0]
    loop = np.array([[3, -3], [3, 8], [-3, 8], [-3, -3], [3, -3]], float)
    assert sorted(space.word(loop).letters) == [1, 2]


def test_immutable():
    with pytest.raises(AttributeError):
        SPACE.direction = (1, 0)
    with pytest.raises(ValueError):
        SPACE.representatives[0, 0] = 3.0


def test_free_points_and_segments_against_sampling():
    rng = np.random.default_rng(1)
    a = rng.uniform(-3, 12, (400, 2))
    b = rng.uniform(-3, 12, (400, 2))
    free = SPACE.free_segments(a, b)
    t = np.linspace(0, 1, 2001)
    for k in range(len(a)):
        samples = a[k] + t[:, None] * (b[k] - a[k])
        sampled_free = SPACE.free_points(samples).all()
        if free[k]:
            assert sampled_free
        # sampling can miss a graze, so only the other direction is exact


@settings(max_examples=80, deadline=None)
@given(paths)
def test_concatenated_segment_letters_are_the_path_word(path):
    off, let = letters_of(SPACE, path)
    assert off[0] == 0 and off[-1] == len(let) and np.all(np.diff(off) >= 0)
    assume(SPACE.free_segments(path[:-1], path[1:]).all())
    assert Word(let.tolist()) == SPACE.word(path)


@settings(max_examples=80, deadline=None)
@given(paths, st.data())
def test_splitting_and_reversing(path, data):
    k = data.draw(st.integers(0, len(path) - 2))
    frac = data.draw(st.sampled_from([0.5, 0.25, 0.75]))
    split = np.insert(path, k + 1, path[k] + frac * (path[k + 1] - path[k]), axis=0)
    _, a = letters_of(SPACE, path)
    _, b = letters_of(SPACE, split)
    assert a.tolist() == b.tolist()
    _, r = letters_of(SPACE, path[::-1])
    assert r.tolist() == (-a[::-1]).tolist()


@settings(max_examples=60, deadline=None)
@given(paths)
def test_loop_exponent_sums_are_winding_numbers(path):
    loop = np.vstack([path, path[:1]])
    assume(SPACE.free_segments(loop[:-1], loop[1:]).all())
    sums = SPACE.word(loop).exponent_sums(3)
    assert list(sums) == [winding(loop, c) for c in SPACE.representatives]


def test_many_segments_match_one_by_one():
    rng = np.random.default_rng(7)
    a = rng.uniform(-5, 15, (300, 2))
    b = rng.uniform(-5, 15, (300, 2))
    off, let = SPACE.segment_words(a, b)
    for k in range(300):
        one = SPACE.segment_words(a[k:k + 1], b[k:k + 1])[1]
        assert let[off[k]:off[k + 1]].tolist() == one.tolist()
