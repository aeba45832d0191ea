"""The fast paths of the 3-D grid build: offset-table CSR, indexed tube and word queries.

Each is checked against the plain method it replaces (brute-force arc lists,
``free_segments`` and ``segment_words`` on gathered end points): equal, not close.
"""


import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from planning import Graph, grid_graph
from topo import knot_catalogue as kc
from topo.knots import LinkComplement


def _brute_arcs(shape, conn, ok):
    P = np.indices(shape).reshape(len(shape), -1).T
    D = np.abs(P[:, None, :] - P[None, :, :])
    adj = (D.max(2) == 1) & ((D.sum(2) == 1) if conn in (4, 6) else True)
    adj &= ok[:, None] & ok[None, :]
    new = np.cumsum(ok) - 1
    t, h = np.nonzero(adj)
    return new[t], new[h]


@settings(max_examples=40, deadline=None)
@given(st.sampled_from([(2, 4), (2, 8), (3, 6), (3, 26)]), st.data())
def test_offset_grid_equals_brute_force(dc, data):
    dim, conn = dc
    shape = tuple(data.draw(st.lists(st.integers(1, 4), min_size=dim, max_size=dim)))
    mask = np.array(data.draw(st.lists(st.booleans(), min_size=int(np.prod(shape)),
                                       max_size=int(np.prod(shape))))).reshape(shape)
    G = grid_graph(shape, connectivity=conn, free=mask, spacing=0.5)
    t, h = _brute_arcs(shape, conn, mask.reshape(-1))
    assert G.tails().tolist() == t.tolist() and G.indices.tolist() == h.tolist()
    w = np.linalg.norm(G.positions[G.indices] - G.positions[G.tails()], axis=1)
    assert np.allclose(G.weights, w, rtol=1e-14, atol=0)
    rev = G.reverse_arcs()
    assert np.array_equal(G.tails()[rev], G.indices) and np.array_equal(G.indices[rev],
                                                                       G.tails())
    plain = Graph(G.positions, G.indptr, G.indices, G.weights)  # generic reverse_arcs
    assert np.array_equal(plain.reverse_arcs(), rev) and plain.symmetric


@pytest.fixture(scope="module")
def spaces():
    return [LinkComplement.from_polygons(kc.trefoil(), radius=0.35),
            LinkComplement.from_polygons([c - [1.0, 0, 0] for c in kc.hopf()], radius=0.35),
            LinkComplement.from_graph(*kc.torus_knot_genus2(), radius=0.12)]


@pytest.mark.parametrize("which", [0, 1, 2])
def test_grid_with_space_equals_plain_queries(spaces, which):
    K = spaces[which]
    G = grid_graph((21, 19, 17), connectivity=26, origin=-4.5, spacing=0.45, space=K)
    t, h = G.tails(), G.indices
    assert K.free_segments(G.positions[t], G.positions[h]).all()
    # every candidate edge of the full grid: the ones left out are exactly the blocked ones
    F = grid_graph((21, 19, 17), connectivity=26, origin=-4.5, spacing=0.45)
    ft, fh = F.tails(), F.indices
    okv = K.free_points(F.positions)
    cand = okv[ft] & okv[fh]
    plain = cand & K.free_segments(F.positions[ft], F.positions[fh])
    assert plain.sum() == G.n_arcs
    assert np.array_equal(K.free_segments_indexed(F.positions, ft, fh)[cand], plain[cand])
    o1, l1 = K.segment_words(G.positions[t], G.positions[h])
    o2, l2 = K.segment_words_indexed(G.positions, t, h)
    assert np.array_equal(o1, o2) and np.array_equal(l1, l2) and len(l1) > 0


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2), st.integers(0, 2 ** 32 - 1),
       st.sampled_from([0.05, 0.3, 1.0, 4.0]), st.sampled_from([1.0, 4.0]))
def test_indexed_queries_equal_plain_ones(spaces, which, seed, step, box):
    """Random points and segments of any length (short, long, degenerate, repeated)."""
    K = spaces[which]
    rng = np.random.default_rng(seed)
    P = rng.uniform(-box, box, (400, 3))
    if seed % 3 == 0:
        P = np.round(P, 1)                       # many coincidences, axis-aligned cases
    t = rng.integers(0, 400, 1500)
    h = np.clip(t + rng.integers(-5, 6, 1500), 0, 399)
    P[h] = P[t] + np.clip(P[h] - P[t], -step, step)
    t[:5] = h[:5]                                # zero-length segments
    o1, l1 = K.segment_words(P[t], P[h])
    o2, l2 = K.segment_words_indexed(P, t, h)
    assert np.array_equal(o1, o2) and np.array_equal(l1, l2)
    assert np.array_equal(K.free_segments(P[t], P[h]), K.free_segments_indexed(P, t, h))


def test_indexed_queries_on_empty_input(spaces):
    K = spaces[0]
    P = np.zeros((3, 3))
    off, let = K.segment_words_indexed(P, [], [])
    assert off.tolist() == [0] and let.tolist() == []
    assert K.free_segments_indexed(P, [], []).tolist() == []
