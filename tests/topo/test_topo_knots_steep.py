"""Knots with steep strands (issue 13, item 7): the crossing check is sized by the slopes.

Each crossing's relator is checked by the word of a small horizontal loop around the
crossing's vertical segment, at mid height between the strands. It passes under the
over-strand and over the under-strand ``rho`` away from the crossing in projection, so a
strand climbing more than half the vertical gap over ``rho`` put the loop on its wrong side,
and the check raised :class:`~topo.errors.DerivationMismatchError`. Before the fix 17 of
the first 30 random 25-gons failed (in their first projection, and the error was not one
that makes the constructor try another).
"""

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fpgroups as fg
from topo import knot_catalogue as kc
from topo.errors import IrregularProjectionError
from topo.knots import LinkComplement

sys.path.insert(0, str(Path(__file__).parent))
from test_topo_knots_paths import _free, _h1_image  # noqa: E402


def _random_polygon(seed, n=25):
    return np.random.default_rng(seed).normal(size=(n, 3))


def _rotation(a, b, c):
    """The rotation with Euler angles (a, b, c) about z, y, z."""
    def rz(t):
        return np.array([[np.cos(t), -np.sin(t), 0], [np.sin(t), np.cos(t), 0], [0, 0, 1]])
    cb, sb = np.cos(b), np.sin(b)
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    return rz(a) @ ry @ rz(c)


def _meridian(K):
    """A circle of 1.5 tube radii around the middle of a segment, the first where it is free."""
    c = K.components[0]
    for k in range(len(c)):
        mid, t = 0.5 * (c[k] + c[k - 1]), c[k] - c[k - 1]
        t = t / np.linalg.norm(t)
        n = np.cross(t, [1.0, 0, 0] if abs(t[0]) < 0.9 else [0, 1.0, 0])
        n /= np.linalg.norm(n)
        b = np.cross(t, n)
        ang = np.linspace(0, 2 * np.pi, 33)
        loop = mid + 1.5 * K.radius * (np.cos(ang)[:, None] * n + np.sin(ang)[:, None] * b)
        loop[-1] = loop[0]
        if _free(K, loop):
            return loop
    pytest.fail("no free meridian circle at 1.5 tube radii")


def _check_knot(K, n_generators=None):
    """The invariants of a knot: H1 = Z, a meridian maps to a generator of it."""
    assert fg.abelian_invariants(K.presentation) == (0,)
    if n_generators is not None:
        assert fg.simplify(K.presentation)[0].n_generators == n_generators
    mer = _meridian(K)
    assert abs(_h1_image(K, K.word(mer))) == 1   # nontrivial: H1 image is a generator


@pytest.mark.parametrize("seed", [0, 2, 4, 6, 8, 9])   # all six failed before
def test_random_polygons_with_steep_strands_build(seed):
    K = LinkComplement.from_polygons([_random_polygon(seed)], projection=[0, 0, 1])
    assert K.diagram.n_crossings >= 10
    _check_knot(K)


def test_the_loop_stays_between_the_strands_where_it_meets_them():
    K = LinkComplement.from_polygons([_random_polygon(0)], projection=[0, 0, 1])
    D = K.diagram
    segs, cr = D.segs, D.crossings
    for c in range(D.n_crossings):
        loop = (K.crossing_loop(c) - K.origin) @ K.frame.T
        rho = float(np.linalg.norm(loop[0, :2] - cr.point[c]))
        gap = cr.height_over[c] - cr.height_under[c]
        for s in (cr.over[c], cr.under[c]):
            d = segs.end[s] - segs.start[s]
            climb = abs(d[2]) / np.linalg.norm(d[:2]) * rho
            assert climb <= 0.25 * gap * (1 + 1e-9)


def test_a_genuine_irregularity_is_still_rejected():
    # a vertex of one strand lying on another strand in projection
    square = np.array([[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0.]])
    other = np.array([[1, 0, 1], [1, 3, 1], [3, 3, 1.]])
    with pytest.raises(IrregularProjectionError, match="lies on segment"):
        LinkComplement.from_polygons([square, other], projection=[0, 0, 1])


_ANGLES = st.floats(0, 2 * np.pi, allow_nan=False)
_KNOTS = {"trefoil": 2, "figure_eight": 2, "torus_2_5": 2}
_BASE = {name: kc.get(name) for name in _KNOTS}


@settings(max_examples=12, deadline=None)
@given(name=st.sampled_from(sorted(_KNOTS)), a=_ANGLES, b=_ANGLES, c=_ANGLES,
       steep=st.sampled_from([1.0, 4.0, 16.0]))
def test_rotated_and_steepened_catalogue_knots_keep_their_invariants(name, a, b, c, steep):
    R = _rotation(a, b, c)
    curves = [(x * [1, 1, steep]) @ R.T for x in _BASE[name]]
    _check_knot(LinkComplement.from_polygons(curves), n_generators=_KNOTS[name])


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 10 ** 6), a=_ANGLES, b=_ANGLES, c=_ANGLES)
def test_rotated_random_polygons_are_knots(seed, a, b, c):
    P = _random_polygon(seed, 20) @ _rotation(a, b, c).T
    _check_knot(LinkComplement.from_polygons([P]))
