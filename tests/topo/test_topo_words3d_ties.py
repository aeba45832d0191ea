"""The tie rule of :mod:`topo.knots.words3d`: a segment through a crossing point (meeting the
crossing's vertical segment, or passing above or below it) gets the word of the nearby
segment pushed to its right, in the plain and the indexed code paths, and splitting it
(away from the crossing) does not change its word."""

import numpy as np
import pytest

from topo import knot_catalogue as kc
from topo.knots import LinkComplement

_K = {}


def _trefoil_handcuff():
    """A spatial graph (as in tests/topo/test_topo_spatial_graphs.py): trefoil loop, bridge,
    round loop."""
    T = kc.trefoil(sigma=0)[0] + [-5.0, 0.0, 0.0]
    T = np.roll(T, -int(np.argmax(T[:, 0])), axis=0)
    s = 2 * np.pi * np.arange(1, 24) / 24
    right = np.c_[4.5 - 1.5 * np.cos(s), -1.5 * np.sin(s), 0.05 * np.sin(2 * s)]
    V = np.array([T[0], [3.0, 0.1, 0.0]])
    return V, [(0, 0, T[1:]), (0, 1, [[0.0, 0.3, 0.1]]), (1, 1, right)]


def _space(name):
    if name not in _K:
        _K[name] = (LinkComplement.from_graph(*_trefoil_handcuff(), radius=0.15)
                    if name == "handcuff" else LinkComplement.from_polygons(kc.get(name)))
    return _K[name]


def _words(K, starts, ends):
    off, let = K.segment_words(np.asarray(starts) @ K.frame, np.asarray(ends) @ K.frame)
    return [let[off[k]:off[k + 1]].tolist() for k in range(len(off) - 1)]


def _path_word(K, pts):
    """Freely reduced letters of a polyline (diagram coordinates), by both code paths."""
    pts = np.asarray(pts)
    world = pts @ K.frame
    off, let = K.segment_words(world[:-1], world[1:])
    n = len(pts)
    off2, let2 = K.segment_words_indexed(world, np.arange(n - 1), np.arange(1, n))
    assert off.tolist() == off2.tolist() and let.tolist() == let2.tolist()
    out = []
    for x in let.tolist():
        if out and out[-1] == -x:
            out.pop()
        else:
            out.append(x)
    return out


@pytest.mark.parametrize("name", ["trefoil", "figure_eight", "handcuff"])
def test_a_segment_through_a_crossing_gets_a_nearby_sides_word(name):
    K = _space(name)
    D = K.diagram
    cr = D.crossings
    checked = 0
    for c in range(D.n_crossings):
        p = cr.point[c][:2]
        hi, lo = float(cr.height_over[c]), float(cr.height_under[c])
        for ang in (0.0, 0.7, 2.0, 4.1):
            d = 2.5 * min(K.radius, 0.1) * np.array([np.cos(ang), np.sin(ang)])
            right = np.array([d[1], -d[0]]) / np.linalg.norm(d)   # right of direction d
            for z in (lo - 3 * K.radius, 0.5 * (lo + hi), hi + 3 * K.radius):
                assert hi - lo > 2 * K.radius
                a, b = np.r_[p - d, z], np.r_[p + d, z]
                assert K.free_segments([a @ K.frame], [b @ K.frame]).all()
                eps = 1e-4 * K.radius
                exact, to_right, to_left = _words(
                    K, [a, a + np.r_[eps * right, 0], a - np.r_[eps * right, 0]],
                    [b, b + np.r_[eps * right, 0], b - np.r_[eps * right, 0]])
                assert exact == to_right                         # the documented side
                assert exact in (to_right, to_left)
                # the same word through the indexed path, and under splitting
                for cuts in ([0.3], [0.2, 0.45, 0.8], [0.6, 0.9]):
                    pts = [a] + [a + f * (b - a) for f in cuts] + [b]
                    assert _path_word(K, pts) == exact
                assert _path_word(K, [a, b]) == exact
                checked += 1
    assert checked == 12 * D.n_crossings


def test_the_dipping_path_through_the_crossing_point_is_trivial():
    """The route of ``test_a_path_that_dips_under_a_crossing_and_comes_back_is_trivial``
    with the first route's offset 0 (through the crossing point at mid height)."""
    K = _space("trefoil")
    s = K.solver()
    D = K.diagram
    for c in range(D.n_crossings):
        p = D.crossings.point[c][:2]
        hi, lo = float(D.crossings.height_over[c]), float(D.crossings.height_under[c])
        mid = 0.5 * (hi + lo)
        seg = D.crossings.over[c]
        t = D.segs.end[seg, :2] - D.segs.start[seg, :2]
        t /= np.linalg.norm(t)
        rho = 3 * K.radius
        nrm = np.array([-t[1], t[0]])
        top = hi + 4 * K.radius
        a, b = p + 2.5 * K.radius * nrm, p - 2.5 * K.radius * nrm
        for o2 in (0.3, -0.3):
            path = [np.r_[a, top], np.r_[a, mid], np.r_[b, mid],
                    np.r_[b + o2 * rho * t, mid + 0.01 * rho],
                    np.r_[a + o2 * rho * t, mid], np.r_[a, mid], np.r_[a, top]]
            world = np.array(path) @ K.frame
            assert K.free_segments(world[:-1], world[1:]).all()
            w = K.word(world)
            assert s.is_identity(w) is True
