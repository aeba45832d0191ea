"""Meridians of knot and link complements built by topo are proven nontrivial (issue 14.1).

A small loop around a strand (in the plane normal to the curve) is a meridian; its word in
the Dehn presentation is nontrivial, which Dehn's algorithm alone can never say (its
``complete`` is None here): the front door's separation oracle proves it, and the
certificate checks by evaluation."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import fpgroups as fg
from topo import knot_catalogue as kc
from topo.knots import LinkComplement


def _meridian(curve: np.ndarray, i: int, rho: float, m: int = 24) -> np.ndarray:
    p = curve[i]
    t = curve[(i + 1) % len(curve)] - curve[i - 1]
    t = t / np.linalg.norm(t)
    a = np.cross(t, [0.0, 0.0, 1.0])
    if np.linalg.norm(a) < 0.1:
        a = np.cross(t, [1.0, 0.0, 0.0])
    a /= np.linalg.norm(a)
    b = np.cross(t, a)
    th = np.linspace(0, 2 * np.pi, m + 1)
    return p + rho * (np.cos(th)[:, None] * a + np.sin(th)[:, None] * b)


@pytest.mark.parametrize("name", ["figure_eight", "whitehead", "borromean"])
def test_meridians_of_topo_complements_are_proven_nontrivial(name):
    polys = kc.get(name)
    K = LinkComplement.from_polygons(polys, radius=0.04)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
        s = fg.word_problem(K.presentation, budget=0.5)
        bare = fg.word_problem(K.presentation, budget=0.5, separation=False)
    assert s.complete is not True
    checked = 0
    for curve in polys:
        for i in range(0, len(curve), max(1, len(curve) // 4)):
            loop = _meridian(curve, i, 0.07)
            if not (K.free_points(loop).all() and K.free_segments(loop[:-1], loop[1:]).all()):
                continue
            w = K.word(loop)
            assert w, "a meridian crosses the diagram's regions"
            d = s.decide(w)
            assert d.value is False and d.by == "separation"
            assert d.certificate.verify() and d.certificate.u == w
            assert bare.is_identity(w) is None          # what the issue found
            checked += 1
    assert checked >= 3 * len(polys)
