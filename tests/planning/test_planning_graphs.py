"""Graph builders: grids, networkx input, the joint graph, arc labels."""

from __future__ import annotations

import dataclasses
import itertools

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning import Graph, InvalidGraphError, grid_graph, joint_grid_graph
from planning.labels import LabelledGraph, LabelTable
from _support.planning_toys import DiskRaySpace


@pytest.mark.parametrize("shape,conn,edges", [
    ((5, 4), 4, 5 * 3 + 4 * 4),
    ((5, 4), 8, 5 * 3 + 4 * 4 + 2 * 4 * 3),
    ((3, 3, 3), 6, 3 * 3 * 2 * 3),
    ((3, 3, 3), 26, (27 * 26 - sum(1 for a, b in itertools.permutations(
        itertools.product(range(3), repeat=3), 2)
        if max(abs(x - y) for x, y in zip(a, b, strict=True)) > 1)) // 2),
])
def test_grid_edge_counts(shape, conn, edges):
    G = grid_graph(shape, connectivity=conn)
    assert G.n_arcs == 2 * edges and G.symmetric
    assert np.allclose(G.weights, np.linalg.norm(G.positions[G.indices]
                                                 - G.positions[G.tails()], axis=1))


def test_hex_grid_is_triangular_lattice():
    G = grid_graph((6, 6), connectivity="hex", spacing=2.0)
    assert np.allclose(G.weights, 2.0)
    assert np.diff(G.indptr).max() == 6


def test_mask_space_and_callable():
    mask = np.ones((5, 5), bool)
    mask[2, 2] = False
    G = grid_graph((5, 5), connectivity=8, free=mask)
    assert G.n_vertices == 24
    H = grid_graph((5, 5), connectivity=8, free=lambda p: ~((p[:, 0] == 2) & (p[:, 1] == 2)))
    assert H.n_arcs == G.n_arcs
    space = DiskRaySpace([((2.0, 2.0), 0.3)])
    S = grid_graph((5, 5), connectivity=8, space=space)
    # the disk also blocks the diagonals through (2, 2) and the edges through it
    assert S.n_vertices == 24 and S.n_arcs == G.n_arcs


def test_networkx_roundtrip():
    H = nx.random_geometric_graph(30, 0.4, seed=3)
    G = Graph.from_networkx(H)
    assert G.n_arcs == 2 * H.number_of_edges()
    D = G.to_networkx()
    assert D.number_of_edges() == G.n_arcs
    with pytest.raises(InvalidGraphError, match="no 'pos'"):
        Graph.from_networkx(nx.path_graph(3))


def test_bad_graph_inputs():
    with pytest.raises(InvalidGraphError, match="connectivity"):
        grid_graph((3, 3), connectivity=6)
    with pytest.raises(InvalidGraphError, match="shape"):
        grid_graph((3,))
    with pytest.raises(InvalidGraphError, match="mask"):
        grid_graph((3, 3), free=np.ones((2, 2), bool))
    with pytest.raises(InvalidGraphError, match="weight"):
        Graph(np.zeros((2, 2)), [0, 1, 2], [1, 0], [1.0, -1.0])
    with pytest.raises(InvalidGraphError, match="not a vertex"):
        Graph(np.zeros((2, 2)), [0, 1, 2], [1, 5], [1.0, 1.0])


def test_graph_is_immutable():
    G = grid_graph((3, 3))
    with pytest.raises(ValueError, match="read-only"):
        G.weights[0] = 5.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        G.metric = None


def test_joint_graph_degree_and_collisions():
    base = grid_graph((7, 7), connectivity=4)
    J = joint_grid_graph(base, 3)
    assert J.n_vertices == 49 ** 3 and J.max_degree == 124
    centre = J.encode([[0 * 7 + 0, 3 * 7 + 3, 6 * 7 + 6]])
    _, heads, w, _ = J.expand(centre)
    r = J.decode(heads)
    assert np.all(r[:, 0] != r[:, 1]) and np.all(r[:, 1] != r[:, 2])
    assert heads.size == 3 * 5 * 3 - 1          # corner robots: 2 moves + stay each
    assert set(w.tolist()) == {1.0, 2.0, 3.0}
    # a swap along one edge is not a move
    pair = joint_grid_graph(grid_graph((2, 1), connectivity=4), 2)
    _, heads, _, _ = pair.expand(pair.encode([[0, 1]]))
    assert heads.size == 0


def test_joint_graph_diagonals_cannot_cross():
    J = joint_grid_graph(grid_graph((2, 2), connectivity=8), 2)
    a = J.encode([[0, 1]])                        # (0,0) and (0,1)
    _, heads, _, _ = J.expand(a)
    assert J.encode([[3, 2]])[0] not in heads.tolist()     # crossing diagonals meet
    assert J.encode([[2, 3]])[0] in heads.tolist()         # parallel moves do not


def test_joint_to_graph_matches_expand():
    J = joint_grid_graph(grid_graph((3, 3), connectivity=4), 2)
    G = J.to_graph()
    v = int(J.encode([[0, 4]])[0])
    _, heads, w, _ = J.expand(np.array([v]))
    assert sorted(heads.tolist()) == G.neighbors(v).tolist()
    assert G.symmetric


@settings(max_examples=20, deadline=None)
@given(st.lists(st.lists(st.integers(-3, 3).filter(bool), max_size=7), min_size=1,
                max_size=30))
def test_label_table_interning(segments):
    t = LabelTable(3)
    offsets = np.r_[0, np.cumsum([len(s) for s in segments])]
    letters = np.array([x for s in segments for x in s], dtype=np.int64)
    ids = t.intern_csr(offsets, letters)
    from fpgroups import Word
    for s, i in zip(segments, ids, strict=True):
        assert t.words[i] == Word(s)
    assert t.intern_csr(offsets, letters).tolist() == ids.tolist()


def test_symmetric_labels_match_direct_computation():
    space = DiskRaySpace([((2.5, 2.5), 0.7), ((5.5, 2.2), 0.6)])
    G = grid_graph((8, 6), connectivity=8, space=space)
    L = LabelledGraph(G, space)
    _, heads, _, labels = L.expand(np.arange(G.n_vertices))
    off, let = space.segment_words(G.positions[G.tails()], G.positions[G.indices])
    from fpgroups import Word
    direct = [Word(let[off[a]:off[a + 1]].tolist()) for a in range(G.n_arcs)]
    assert [L.labels.words[i] for i in labels] == direct
