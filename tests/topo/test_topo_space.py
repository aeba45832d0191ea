"""The Space contract (topo.space) for every space of topo, and topo's typed errors."""

from __future__ import annotations

import pickle
import sys

import numpy as np
import pytest

import fpgroups as fg
from fpgroups import Word
from topo import (CoordinationSpace, LinkComplement, PlanarSpace, Space, SpaceBase,
                  TorusSpace)
from topo import errors as te
from topo import knot_catalogue as kc
from topo.coordination.braids import motion_braid
from topo.interop import link_from_pd


def _spaces():
    yield "planar", PlanarSpace(disks=[((0.0, 0.0), 1.0), ((4.0, 0.0), 1.0)]), \
        [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [6.0, 2.0]], [0.0, 0.0]
    yield "tori", TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 2.0, 0.5)]), \
        [[0, 0, 1], [0, 0, -1], [5, 0, -1]], [2.0, 0.0, 0.0]
    yield "robots", CoordinationSpace(3), \
        [[[0, 0], [1, 1], [2, 2]], [[2, 3], [1, 1], [0, -1]]], [[0, 0], [0, 0], [1, 1]]
    yield "trefoil", LinkComplement.from_polygons(kc.trefoil()), \
        [[0, 0, -5], [0, 0, 5], [9, 9, 9]], kc.trefoil()[0][0]


SPACES = list(_spaces())
IDS = [s[0] for s in SPACES]


@pytest.mark.parametrize("name, space, path, blocked", SPACES, ids=IDS)
def test_every_space_fulfils_the_contract(name, space, path, blocked):
    assert isinstance(space, Space) and isinstance(space, SpaceBase)
    assert isinstance(space.presentation, fg.Presentation)
    assert isinstance(space.obstacles, tuple) and len(space.obstacles) > 0
    p = np.asarray(path, float)
    off, let = space.segment_words(p[:-1], p[1:])
    assert off.dtype == np.int64 and let.dtype == np.int64
    assert off.shape == (len(p),) and off[0] == 0 and off[-1] == len(let)
    assert np.all(np.diff(off) >= 0)
    assert space.free_points(p).dtype == bool and space.free_points(p).shape == (len(p),)
    assert space.free_segments(p[:-1], p[1:]).shape == (len(p) - 1,)
    w = space.word(p)
    assert isinstance(w, Word) and w == Word(let.tolist())
    assert space.word(p[:1]) == Word()


@pytest.mark.parametrize("name, space, path, blocked", SPACES, ids=IDS)
def test_collisions_and_bad_paths_raise_typed_errors(name, space, path, blocked):
    b = np.asarray(blocked, float)[None]
    with pytest.raises(te.ObstacleCollisionError) as e:
        space.word(b)
    assert e.value.segment == 0
    with pytest.raises(te.InvalidPathError):
        space.word(np.zeros((0,) + b.shape[1:]))
    with pytest.raises(te.InvalidPathError):
        space.word(np.full((2,) + b.shape[1:], np.nan))
    with pytest.raises(te.InvalidPathError):
        space.word(np.zeros((2, 7)))


@pytest.mark.parametrize("name, space, path, blocked", SPACES, ids=IDS)
def test_spaces_are_immutable_and_pickle(name, space, path, blocked):
    with pytest.raises(AttributeError, match="immutable"):
        space.presentation = None
    with pytest.raises(AttributeError, match="immutable"):
        space.anything = 1
    with pytest.raises(AttributeError, match="immutable"):
        del space.dim
    copy = pickle.loads(pickle.dumps(space))
    assert copy.presentation == space.presentation
    assert copy.word(path) == space.word(path)
    with pytest.raises(AttributeError, match="immutable"):
        copy.presentation = None


def test_a_new_space_needs_only_the_geometry():
    """SpaceBase.word works from obstacle_hits and segment_words alone (docs: add a space)."""

    class HalfLine(SpaceBase):
        """The line minus the point 0, with the surface {0 < x} crossed at x = 1."""

        dim = 1
        __slots__ = ("_presentation",)

        def __init__(self):
            self._set("_presentation", fg.Presentation(["u"]))

        presentation = property(lambda self: self._presentation)
        obstacles = ((0.0,),)

        def obstacle_hits(self, a, b):
            a, b = np.asarray(a, float)[:, 0], np.asarray(b, float)[:, 0]
            return ((np.minimum(a, b) <= 0) & (np.maximum(a, b) >= 0))[:, None]

        def free_points(self, p):
            return ~self.obstacle_hits(p, p).any(axis=1)

        def free_segments(self, a, b):
            return ~self.obstacle_hits(a, b).any(axis=1)

        def segment_words(self, a, b):
            a, b = np.asarray(a, float)[:, 0], np.asarray(b, float)[:, 0]
            sign = np.where((a < 1) & (b >= 1), 1, np.where((a >= 1) & (b < 1), -1, 0))
            off = np.r_[0, np.cumsum(sign != 0)].astype(np.int64)
            return off, sign[sign != 0].astype(np.int64)

    space = HalfLine()
    assert isinstance(space, Space)
    assert space.word([[0.5], [2.0], [3.0], [0.7]]) == Word()
    assert space.word([[0.5], [2.0]]) == Word([1])
    with pytest.raises(te.ObstacleCollisionError, match="enters obstacle 0"):
        space.word([[0.5], [-1.0]])
    with pytest.raises(AttributeError, match="HalfLine is immutable"):
        space.x = 1


def test_error_hierarchy():
    for leaf in (te.InvalidObstacleError, te.InvalidPathError, te.IrregularProjectionError):
        assert issubclass(leaf, te.GeometryError) and issubclass(leaf, ValueError)
    assert issubclass(te.RobotCollisionError, te.ObstacleCollisionError)
    assert issubclass(te.NotALinkError, TypeError)
    assert issubclass(te.UnknownCatalogueEntryError, KeyError)
    for name in te.__all__:
        assert issubclass(getattr(te, name), (te.TopoError,)), name
    assert issubclass(te.TopoError, fg.FPGroupsError)


@pytest.mark.parametrize("error", [
    te.ObstacleCollisionError("enters", 3, 1),
    te.RobotCollisionError("collide", 2, (1, 3)),
    te.IrregularProjectionError("a fold", [0, 0, 1]),
    te.UnknownCatalogueEntryError("nope", ("trefoil",)),
], ids=lambda e: type(e).__name__)
def test_errors_pickle_with_their_attributes(error):
    """Process pools send exceptions back to the caller."""
    copy = pickle.loads(pickle.dumps(error))
    assert type(copy) is type(error) and str(copy) == str(error)
    for attr in ("segment", "obstacle", "reason", "name", "known"):
        if hasattr(error, attr):
            assert getattr(copy, attr) == getattr(error, attr)


def test_obstacles_that_cannot_be_built():
    with pytest.raises(te.InvalidObstacleError, match="torus 0"):
        TorusSpace(tori=[((0, 0, 0), (0, 0, 1), 1.0, 2.0)])
    with pytest.raises(te.InvalidObstacleError, match="slab 0"):
        TorusSpace(slabs=[([[0, 0], [1, 0], [1, 1]], [], 0.0, -1.0)])
    with pytest.raises(te.InvalidObstacleError, match="n_robots"):
        CoordinationSpace(1)
    with pytest.raises(te.InvalidObstacleError, match="component 0"):
        LinkComplement.from_polygons([np.zeros((2, 3))])
    with pytest.raises(te.InvalidObstacleError, match="too large"):
        LinkComplement.from_polygons(kc.trefoil(), radius=10.0)
    with pytest.raises(te.InvalidObstacleError, match="edge 0 names vertex 5"):
        LinkComplement.from_graph([[0, 0, 0], [1, 0, 0]], [(0, 5)])


def test_unknown_catalogue_entries():
    with pytest.raises(te.UnknownCatalogueEntryError, match="unknown catalogue entry 'nope'"):
        kc.get("nope")
    with pytest.raises(KeyError, match="unknown spatial graph 'nope'") as e:
        kc.get_graph("nope")
    assert e.value.name == "nope" and "theta" in e.value.known


def test_motion_braid_rejects_paths_not_in_general_position():
    with pytest.raises(te.InvalidPathError, match="share an x-coordinate"):
        motion_braid([[[0, 0], [0, 1]], [[1, 0], [2, 1]]])
    with pytest.raises(te.InvalidPathError, match=r"\(T, N, 2\)"):
        motion_braid([[0, 0], [1, 1]])


def test_link_from_pd_without_spherogram_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "spherogram", None)   # import now fails
    with pytest.raises(fg.errors.MissingExtraError, match=r"fpgroups\[knots\]") as e:
        link_from_pd([(1, 5, 2, 4), (3, 1, 4, 6), (5, 3, 6, 2)])
    assert e.value.extra == "knots" and e.value.package == "spherogram"
    assert not isinstance(e.value, ModuleNotFoundError)
