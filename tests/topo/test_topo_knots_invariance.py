"""Link complements do not depend on where the curves are placed (issue 13, item 4).

Diagram coordinates are taken relative to a local origin (``LinkComplement.origin``), so a
trefoil moved by up to 1e12 or scaled by 1e-9..1e9 gives the same presentation and the
same path words as the original, and the null-homotopic meridian-longitude commutator
stays trivial.
"""

import sys
from pathlib import Path

import numpy as np
from hypothesis import given, settings, strategies as st

from topo import knot_catalogue as kc
from topo.knots import LinkComplement

sys.path.insert(0, str(Path(__file__).parent))
from test_topo_knots_paths import _loops  # noqa: E402

BASE = LinkComplement.from_polygons(kc.get("trefoil"))
LON, MER = _loops(BASE)
SOLVER = BASE.solver()


def _moved(scale, offset):
    o = np.asarray(offset, dtype=float)
    K = LinkComplement.from_polygons([c * scale + o for c in BASE.components])
    return K, K.word(MER * scale + o), K.word(LON * scale + o)


def test_trefoil_moved_by_1e9_keeps_its_words_and_the_commutator_is_trivial():
    for off in (1e9, 1e12):
        K, m, lw = _moved(1.0, (off, off, off))
        assert K.presentation.relators == BASE.presentation.relators
        assert m == BASE.word(MER) and lw == BASE.word(LON)
        assert SOLVER.is_identity(m.commutator(lw)) is True


def test_tiny_trefoil_off_the_origin_builds():
    # old code: scale 1e-9 moved by 1e3 raised DerivationMismatchError at a crossing
    K, m, lw = _moved(1e-9, (1e3, -1e3 / 3, 1e3 / 7))
    assert m == BASE.word(MER) and lw == BASE.word(LON)


def test_the_local_origin_is_kept_only_where_it_is_needed():
    assert not BASE.origin.any()       # near the world origin: coordinates untouched
    K, _, _ = _moved(1.0, (1e9, 0, 0))
    assert abs(K.origin[0] - 1e9) < 10
    assert np.allclose(K.crossing_loop(0) - [1e9, 0, 0], BASE.crossing_loop(0), atol=1e-5)


@settings(max_examples=30, deadline=None)
@given(log_scale=st.floats(-9, 9), direction=st.tuples(*[st.floats(-1, 1)] * 3),
       log_offset=st.floats(0, 12))
def test_words_are_invariant_under_translation_and_scaling(log_scale, direction, log_offset):
    scale = 10.0 ** log_scale
    # the offset must not round the curve itself away: |offset| <= 1e12 * min(scale, 1)
    # keeps the rounding below 1e-4 of the curve's size
    size = 10.0 ** log_offset * min(scale, 1.0)
    K, m, lw = _moved(scale, size * np.asarray(direction))
    assert K.presentation.relators == BASE.presentation.relators
    assert m == BASE.word(MER) and lw == BASE.word(LON)
    assert np.isclose(K.radius, BASE.radius * scale, rtol=1e-4)
