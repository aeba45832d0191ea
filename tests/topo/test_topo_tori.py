"""TorusSpace: spanning-disk words for solid tori and slab handlebodies."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from fpgroups import Word
from topo import TorusSpace
from topo.errors import GeometryError, ObstacleCollisionError

TWO = TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 2.0, 0.5), ((7, 0, 0), (1, 0, 0), 2.0, 0.5)])
SLAB = TorusSpace(slabs=[([[0, 0], [10, 0], [10, 4], [0, 4]],
                          [[[1, 1], [4, 1], [4, 3], [1, 3]], [[6, 1], [9, 1], [9, 3], [6, 3]]],
                          0.0, 1.0)])

c = st.integers(-12, 28).map(lambda k: k / 2)
paths = st.lists(st.tuples(c, c, c), min_size=2, max_size=7).map(lambda p: np.array(p, float))


def test_figure_5d_four_classes():
    """Two unlinked tori: going through neither, one, the other, or both holes."""
    start, goal = [-5.0, 0, 0], [12.0, 0, 0]
    routes = [[start, [-5, 0, 5], [12, 0, 5], goal],
              [start, [0, 0, -3], [0, 0, 3], [12, 0, 3], goal],
              [start, [-5, 0, 4], [4, 0, 4], [4, 0, 0], [10, 0, 0], goal],
              [start, [0, 0, -3], [0, 0, 3], [4, 0, 3], [4, 0, 0], [10, 0, 0], goal]]
    words = [TWO.word(r) for r in routes]
    assert words == [Word(), Word([1]), Word([2]), Word([1, 2])]


def test_collision_and_bad_input():
    with pytest.raises(ObstacleCollisionError) as e:
        TWO.word([[-5, 0, 0], [2, 0, 0]])
    assert (e.value.segment, e.value.obstacle) == (0, 0)
    with pytest.raises(GeometryError):
        TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 1.0, 2.0)])
    with pytest.raises(GeometryError):    # linked: torus 2 passes through torus 1's disk
        TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 2.0, 0.3), ((2, 0, 0), (0, 1, 0), 2.0, 0.3)])
    with pytest.raises(AttributeError):
        TWO.x = 1


def test_genus_two_slab():
    assert SLAB.presentation.generators == ("u1", "u2")
    assert SLAB.word([[2, 2, 1], [2, 2, -1], [7, 2, -1], [7, 2, 1]]) == Word([-1, 2])
    assert not SLAB.free_points([[5, 2, 0]])[0] and SLAB.free_points([[2, 2, 0]])[0]


def test_free_segments_against_sampling():
    rng = np.random.default_rng(5)
    for space in (TWO, SLAB):
        a = rng.uniform(-4, 11, (300, 3))
        b = rng.uniform(-4, 11, (300, 3))
        free = space.free_segments(a, b)
        t = np.linspace(0, 1, 3001)
        for k in range(len(a)):
            sampled = space.free_points(a[k] + t[:, None] * (b[k] - a[k])).all()
            if free[k]:
                assert sampled
            elif not sampled:
                continue
            else:   # exact test says it hits, sampling missed: must be a graze
                d = space.obstacle_hits(a[k:k + 1], b[k:k + 1])
                assert d.any()


@settings(max_examples=60, deadline=None)
@given(paths, st.data())
def test_split_reverse_concatenate(path, data):
    for space in (TWO, SLAB):
        off, let = space.segment_words(path[:-1], path[1:])
        k = data.draw(st.integers(0, len(path) - 2))
        split = np.insert(path, k + 1, 0.5 * (path[k] + path[k + 1]), axis=0)
        assert space.segment_words(split[:-1], split[1:])[1].tolist() == let.tolist()
        assert space.segment_words(path[::-1][:-1], path[::-1][1:])[1].tolist() == \
            (-let[::-1]).tolist()
        if space.free_segments(path[:-1], path[1:]).all():
            assert space.word(path) == Word(let.tolist())
