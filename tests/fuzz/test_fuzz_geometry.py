"""Geometry fuzz suite (issue 13): every geometric constructor under hostile input.

Each target is driven by hypothesis with NaN/inf, huge and tiny coordinates, translated and
scaled shapes, degenerate polygons and curves (collinear, repeated or too few vertices,
zero area, self-touching), wrong shapes and wrong types. Every call must return a valid
object or raise a typed error from its layer's error module (``topo.errors`` for topo,
``planning.errors`` for planning) within the CPU and memory caps of
:func:`_fuzzkit.guarded`; inputs tried per target and outcome are counted and printed at
the end of the run (``tests/fuzz/conftest.py``).
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, Phase, given, settings, strategies as st

from _fuzzkit import guarded
from fpgroups.errors import FPGroupsError

import planning.errors
import topo.errors
from planning import grid_graph
from topo import PlanarSpace, TorusSpace
from topo.coordination import CoordinationSpace
from topo.knots import LinkComplement

_settings = settings(max_examples=150, deadline=None,
                     suppress_health_check=[HealthCheck.too_slow],
                     phases=[p for p in Phase if p is not Phase.explain])


def _layer_typed(target: str, module, call, *args, **kwargs):
    """guarded(call), and a typed error must come from ``module`` (the layer's errors)."""
    def run():
        try:
            return call(*args, **kwargs)
        except FPGroupsError as e:
            assert type(e).__module__ == module.__name__, \
                f"{target}: {type(e).__module__}.{type(e).__name__} is not from " \
                f"{module.__name__}: {e}"
            raise
    return guarded(target, run)


# -- strategies ---------------------------------------------------------------------------
_NICE = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
_HOSTILE_FLOAT = st.one_of(st.floats(), st.sampled_from([float("nan"), float("inf"),
                                                         -float("inf"), 1e308, -1e308,
                                                         5e-324, 0.0, -0.0]))
_COORD = st.one_of(_NICE, _NICE, _NICE, _HOSTILE_FLOAT, st.floats(-1e300, 1e300),
                   st.floats(-1e-300, 1e-300))
_ODD = st.one_of(st.none(), st.booleans(), st.text(max_size=3), st.just([]), st.just(()),
                 st.just({}), st.just(object()), st.complex_numbers(max_magnitude=5),
                 st.binary(max_size=3))


def _points(dim, coord=_COORD, min_size=0, max_size=8):
    return st.lists(st.tuples(*[coord] * dim), min_size=min_size, max_size=max_size)


@st.composite
def _moved(draw, shape, dim):
    """A valid shape translated by up to 1e12 and scaled by 1e-9..1e9."""
    scale = 10.0 ** draw(st.floats(-9, 9))
    offset = np.array([draw(st.floats(-1e12, 1e12)) for _ in range(dim)])
    return (np.asarray(shape, float) * scale + offset).tolist()


_SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]


@st.composite
def _degenerate_polygon(draw):
    kind = draw(st.sampled_from(["collinear", "repeated", "two", "zero-area", "bowtie",
                                 "touching"]))
    x = draw(_NICE)
    return {"collinear": [[0, 0], [1, 0], [2 + x * 0, 0]],
            "repeated": [[0, 0], [0, 0], [1, 1], [0, 1]],
            "two": [[0, 0], [1, 1]],
            "zero-area": [[x, x], [x, x], [x, x]],
            "bowtie": [[0, 0], [1, 1], [1, 0], [0, 1]],
            "touching": [[0, 0], [1, 0], [0.5, 0.5], [1, 1], [0, 1], [0.5, 0.5]]}[kind]


_POLYGON = st.one_of(_points(2, min_size=3), _degenerate_polygon(), _moved(_SQUARE, 2),
                     _points(3, min_size=3, max_size=4), st.lists(_COORD, max_size=4), _ODD,
                     st.lists(_ODD, max_size=3))
_DISK = st.one_of(st.tuples(st.tuples(_COORD, _COORD), _COORD), st.tuples(_ODD, _COORD),
                  st.tuples(st.tuples(_COORD, _COORD, _COORD), _COORD), _ODD)


_VALID_POLYGON = st.one_of(_moved(_SQUARE, 2), st.builds(
    lambda x, y, s: [[x, y], [x + s, y], [x, y + s]], _NICE, _NICE, st.floats(0.1, 3)))


# -- PlanarSpace ----------------------------------------------------------------------------
@_settings
@given(st.one_of(st.lists(_VALID_POLYGON, max_size=3), st.lists(_VALID_POLYGON, max_size=3),
                 st.lists(_POLYGON, max_size=3), _ODD),
       st.one_of(st.just(()), st.just(()), st.lists(_DISK, max_size=3), _ODD))
def test_fuzz_planar_space(polygons, disks):
    space = _layer_typed("PlanarSpace", topo.errors, PlanarSpace, polygons=polygons,
                         disks=disks)
    if space is not None:
        assert space.presentation.n_generators == len(space.obstacles)
        _layer_typed("PlanarSpace.word", topo.errors, space.word, [[-1e3, -1e3], [1e3, 1e3]])


# -- TorusSpace -----------------------------------------------------------------------------
_VEC3 = st.one_of(st.tuples(_COORD, _COORD, _COORD), _ODD, st.tuples(_COORD, _COORD))
_TORUS = st.one_of(st.tuples(_VEC3, _VEC3, _COORD, _COORD), st.tuples(_VEC3, _VEC3, _COORD),
                   _ODD)
_VALID_TORUS = st.builds(lambda x, m: ((x, 0.0, 0.0), (0.0, 0.0, 1.0), 2.0 * m, 0.5 * m), _NICE,
                         st.floats(0.1, 10))
_HOLE = st.one_of(_moved([[1, 1], [2, 1], [2, 2], [1, 2]], 2), _POLYGON)
_SLAB = st.one_of(st.tuples(st.one_of(st.just([[0, 0], [4, 0], [4, 4], [0, 4]]), _POLYGON),
                            st.lists(_HOLE, max_size=2), st.one_of(_COORD, _ODD),
                            st.one_of(_COORD, _ODD)), _ODD)


@_settings
@given(st.one_of(st.lists(_VALID_TORUS, max_size=2), st.lists(_TORUS, max_size=2), _ODD),
       st.one_of(st.just(()), st.lists(_SLAB, max_size=2), _ODD))
def test_fuzz_torus_space(tori, slabs):
    space = _layer_typed("TorusSpace", topo.errors, TorusSpace, tori=tori, slabs=slabs)
    if space is not None:
        _layer_typed("TorusSpace.word", topo.errors, space.word,
                     [[-1e3, -1e3, -1e3], [1e3, 1e3, 1e3]])


# -- knots and tubes ------------------------------------------------------------------------
_T = np.linspace(0, 2 * np.pi, 40, endpoint=False)
_TREFOIL = np.c_[np.sin(_T) + 2 * np.sin(2 * _T), np.cos(_T) - 2 * np.cos(2 * _T),
                 -np.sin(3 * _T)].tolist()
_CURVE = st.one_of(_moved(_TREFOIL, 3), _moved(_TREFOIL, 3), _points(3, _NICE, 4, 12),
                   _points(3, min_size=3, max_size=10),
                   st.just([[0, 0, 0], [1, 0, 0], [2, 0, 0]]),          # collinear
                   st.just([[0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0]]),  # repeated
                   st.just([[0, 0, 0], [1, 1, 1]]),                     # too few
                   _points(2, min_size=3, max_size=5), _ODD, st.lists(_ODD, max_size=3))
_RADIUS = st.one_of(st.none(), _COORD, _ODD)
_DIRECTION = st.one_of(st.none(), st.tuples(_COORD, _COORD, _COORD), _ODD)


@_settings
@given(st.one_of(st.lists(_CURVE, min_size=1, max_size=2), st.lists(_CURVE, min_size=1,
                                                                    max_size=1),
                 _ODD, st.just([])), st.one_of(st.none(), st.none(), _DIRECTION))
def test_fuzz_link_complement(curves, projection):
    K = _layer_typed("LinkComplement.from_polygons", topo.errors,
                     LinkComplement.from_polygons, curves, projection=projection, max_tries=4)
    if K is not None:
        assert K.presentation.n_generators == K.diagram.n_faces - 1


@_settings
@given(_moved(_TREFOIL, 3), _RADIUS)
def test_fuzz_tube_radius(curve, radius):
    K = _layer_typed("LinkComplement(radius)", topo.errors, LinkComplement.from_polygons,
                     [curve], radius=radius, max_tries=4)
    if K is not None:
        assert K.radius > 0 and np.isfinite(K.radius)


# -- coordination ---------------------------------------------------------------------
_N = st.one_of(st.integers(2, 4), st.integers(2, 4), st.integers(-3, 4),
               st.integers(10 ** 3, 10 ** 30), _HOSTILE_FLOAT, _ODD, st.just(np.int64(3)))
_SECONDS = st.one_of(st.none(), st.none(), st.floats(1, 5), _HOSTILE_FLOAT, _ODD)


@_settings
@given(_N, _SECONDS)
def test_fuzz_coordination_space(n, max_seconds):
    space = _layer_typed("CoordinationSpace", topo.errors, CoordinationSpace, n,
                         max_seconds=max_seconds)
    if space is not None and space.n_robots <= 3:
        assert space.presentation.n_generators == len(space.pieces)


# -- grids ----------------------------------------------------------------------------
_SIDE = st.one_of(st.integers(1, 12), st.integers(1, 12), st.integers(-2, 12),
                  st.integers(10 ** 5, 10 ** 12), _HOSTILE_FLOAT, _ODD)
_SHAPE = st.one_of(st.tuples(_SIDE, _SIDE), st.tuples(_SIDE, _SIDE),
                   st.tuples(_SIDE, _SIDE, _SIDE),
                   st.tuples(_SIDE), st.lists(_SIDE, max_size=4), _ODD)
_CONNECTIVITY = st.one_of(st.none(), st.sampled_from([4, 6, 8, 26, "hex", 5, 0, -1, "x"]),
                          _ODD)


@_settings
@given(_SHAPE, _CONNECTIVITY, st.one_of(_NICE, _COORD, st.tuples(_COORD, _COORD), _ODD),
       st.one_of(st.floats(0.01, 10), st.floats(0.01, 10), _COORD, _ODD))
def test_fuzz_grid_graph(shape, connectivity, origin, spacing):
    G = _layer_typed("grid_graph", planning.errors, grid_graph, shape,
                     connectivity=connectivity, origin=origin, spacing=spacing)
    if G is not None:
        assert G.n_vertices <= int(np.prod([int(s) for s in shape]))


# -- regressions the fuzzer found ---------------------------------------------------------
def test_found_by_the_fuzzer_are_typed_errors_now():
    import pytest
    cases = [(PlanarSpace, ([{}],), {}), (PlanarSpace, (None,), {}),
             (PlanarSpace, ((),), {"disks": None}), (TorusSpace, (None,), {}),
             (TorusSpace, ((),), {"slabs": None}),
             (TorusSpace, ((),), {"slabs": [([[0, 0], [4, 0], [4, 4], [0, 4]], [], "z", 1)]}),
             (TorusSpace, ((),), {"slabs": [([[0, 0], [4, 0], [4, 4], [0, 4]], [],
                                             float("nan"), 1)]}),
             (LinkComplement.from_polygons, (None,), {}),
             (LinkComplement.from_polygons, (":",), {}),
             (LinkComplement.from_polygons, ([_TREFOIL],), {"projection": ""}),
             (LinkComplement.from_polygons, ([_TREFOIL],), {"projection": []}),
             (CoordinationSpace, (3,), {"max_seconds": []})]
    for call, args, kwargs in cases:     # before: TypeError / ValueError / accepted
        with pytest.raises(topo.errors.TopoError):
            call(*args, **kwargs)
    with pytest.raises(topo.errors.InvalidObstacleError, match="more than 2"):
        CoordinationSpace(10 ** 30)      # before: the piece count never finished
    with pytest.raises(topo.errors.InvalidObstacleError, match="too large"):
        LinkComplement.from_polygons([_TREFOIL], radius=9e307)   # before: numpy ValueError
