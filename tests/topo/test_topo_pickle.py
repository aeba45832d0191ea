"""The spaces survive pickling (process pools and Dask send them to workers)."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from topo import CoordinationSpace, PlanarSpace, TorusSpace


def spaces():
    yield PlanarSpace(disks=[((0.0, 0.0), 1.0), ((4.0, 0.0), 1.0)])
    yield CoordinationSpace(3)


@pytest.mark.parametrize("space", list(spaces()), ids=lambda s: type(s).__name__)
def test_pickle_round_trip_keeps_words(space):
    copy = pickle.loads(pickle.dumps(space))
    assert copy.presentation == space.presentation
    if isinstance(space, CoordinationSpace):
        path = np.array([[[0, 0], [1, 1], [2, 2]], [[2, 3], [1, 1], [0, -1]]], float)
    else:
        path = np.array([[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [6.0, 2.0]])
    assert copy.word(path) == space.word(path)
    with pytest.raises(AttributeError):
        copy._presentation = None


def test_torus_space_pickles():
    slab = ([[0, 0], [10, 0], [10, 4], [0, 4]],
            [[[1, 1], [4, 1], [4, 3], [1, 3]], [[6, 1], [9, 1], [9, 3], [6, 3]]], 0.0, 1.0)
    space = TorusSpace(slabs=[slab])
    copy = pickle.loads(pickle.dumps(space))
    path = [[2, 2, 1], [2, 2, -1], [7, 2, -1], [7, 2, 1]]
    assert copy.presentation == space.presentation
    assert copy.word(path) == space.word(path) and len(space.word(path)) == 2
