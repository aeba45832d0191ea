"""The tube radius of a link complement is validated and fits the whole curve (issue 13, item 3).

A radius must be a finite positive number (NaN turned collisions off, 0 was accepted, -1
gave numpy's ValueError); tubes may not overlap anywhere, not only at crossings (a hairpin
with strands 0.05 apart got the default radius 0.2).
"""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from topo import knot_catalogue as kc
from topo.errors import InvalidObstacleError
from topo.knots import LinkComplement


@pytest.mark.parametrize("radius", [float("nan"), 0.0, -1.0, float("inf"), -0.0, True, "0.1",
                                    [0.1]])
def test_a_radius_that_is_not_a_finite_positive_number_is_refused(radius):
    with pytest.raises(InvalidObstacleError, match="radius must be a finite positive number"):
        LinkComplement.from_polygons(kc.trefoil(), radius=radius)
    with pytest.raises(InvalidObstacleError, match="radius"):
        LinkComplement.from_graph(*kc.theta_graph(), radius=radius)


def test_numpy_radius_is_accepted():
    K = LinkComplement.from_polygons(kc.trefoil(), radius=np.float32(0.25))
    assert K.radius == pytest.approx(0.25) and type(K.radius) is float


def hairpin(gap, length=10.0, n=60):
    """A closed thin loop: two straight strands ``gap`` apart, joined at both ends."""
    x = np.linspace(0.0, length, n)
    out = np.c_[x, np.zeros(n), np.zeros(n)]
    back = np.c_[x[::-1], np.full(n, gap), np.zeros(n)]
    return np.vstack([out, back])


def _brute_force_overlap(K, r):
    """Pairs of sample points more than pi r apart along the curve and within 2 r (slow)."""
    c = K.components[0]
    ring = np.vstack([c, c[:1]])
    pts, arc = [], []
    for k in range(len(c)):
        a, b = ring[k], ring[k + 1]
        for t in np.linspace(0, 1, 8, endpoint=False):
            pts.append(a + t * (b - a))
            arc.append(t * np.linalg.norm(b - a))
        arc[-8:] = list(np.array(arc[-8:]) + (sum(np.linalg.norm(np.diff(ring[:k + 1], axis=0),
                                                                 axis=1)) if k else 0.0))
    pts, arc = np.array(pts), np.array(arc)
    total = float(np.sum(np.linalg.norm(np.diff(ring, axis=0), axis=1)))
    d = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    along = np.abs(arc[:, None] - arc[None])
    along = np.minimum(along, total - along)
    return bool(np.any((d <= 2 * r) & (along > np.pi * r)))


def test_hairpin_default_radius_fits_the_strands_not_just_the_crossings():
    K = LinkComplement.from_polygons([hairpin(0.05)])   # old default: 0.2 (2% of its size)
    assert 0 < K.radius < 0.025
    assert not _brute_force_overlap(K, K.radius)
    assert _brute_force_overlap(K, 0.2)                  # the old default really overlapped


@pytest.mark.parametrize("radius", [0.2, 0.026])
def test_hairpin_radius_too_large_for_the_strands_is_refused(radius):
    with pytest.raises(InvalidObstacleError, match=r"tubes overlap, segments \d+ and \d+"):
        LinkComplement.from_polygons([hairpin(0.05)], radius=radius)


def test_hairpin_radius_that_fits_is_accepted():
    K = LinkComplement.from_polygons([hairpin(0.05)], radius=0.024)
    mid = [[5.0, 0.025, 1.0], [5.0, 0.025, -1.0]]     # between the strands, straight down
    assert len(K.word(mid)) == 1


@settings(max_examples=15, deadline=None)
@given(gap=st.floats(0.01, 1.0), length=st.floats(3.0, 30.0))
def test_default_radius_of_a_hairpin_leaves_room_between_its_strands(gap, length):
    K = LinkComplement.from_polygons([hairpin(gap, length)])
    assert K.radius <= 0.4 * gap * (1 + 1e-6)
    with pytest.raises(InvalidObstacleError, match="tubes overlap"):
        LinkComplement.from_polygons([hairpin(gap, length)], radius=0.51 * gap)


def test_catalogue_default_radii_are_unchanged():
    # the whole-curve check only lowers the radius where tubes would overlap
    assert LinkComplement.from_polygons(kc.trefoil()).radius == pytest.approx(0.14968, abs=1e-5)
    assert LinkComplement.from_polygons(kc.get("whitehead")).radius == \
        pytest.approx(0.04483, abs=1e-5)
