"""Tests for spatial-graph complements (topo.knots.spatial_graphs, LinkComplement.from_graph)."""

import numpy as np
import pytest
import sympy

import fpgroups as fg
from fpgroups import Word
from topo import knot_catalogue as kc
from topo.errors import GeometryError, IrregularProjectionError, NotALinkError
from topo.knots import LinkComplement
from topo.knots.spatial_graphs import vertex_loop

DIRECTIONS = [None, (0.3, 0.2, 1.0), (1.0, 0.2, 0.4), (0.1, 1.0, 0.3)]
t = sympy.Symbol("t")


def meridian(K, component):
    """The Dehn word of a meridian of some piece of edge ``component``: u_R^-1 u_L."""
    D = K.diagram
    for p in range(D.n_pieces):
        if D.segs.component[D.ev_seg[p]] == component:
            L, R = int(D.left_face[p]), int(D.right_face[p])
            return (Word([-R]) if R else Word()) * (Word([L]) if L else Word())
    raise AssertionError(f"no piece on edge {component}")


def killed(K, components):
    P = K.presentation
    return P.with_relators(list(P.relators) + [meridian(K, c) for c in components])


@pytest.mark.parametrize("name", ["theta", "handcuff"])
@pytest.mark.parametrize("direction", DIRECTIONS)
def test_unknotted_genus2_complement_is_free_of_rank_2(name, direction):
    K = LinkComplement.from_graph(*kc.get_graph(name), projection=direction)
    P = K.presentation
    assert fg.abelian_invariants(P) == (0, 0)
    r = fg.recognize(P)
    assert r is not None and r.name == "F2" and r.iso.verify().proven
    # filling the handlebody back (killing the edge meridians) leaves the trivial group
    assert fg.abelian_invariants(killed(K, range(3))) == ()
    # deficiency V/2 + 1 = 2 (Euler's formula for the planar map)
    assert P.n_generators - len(P.relators) == 2


def _trefoil_handcuff():
    T = kc.trefoil(sigma=0)[0] + [-5.0, 0.0, 0.0]
    T = np.roll(T, -int(np.argmax(T[:, 0])), axis=0)
    s = 2 * np.pi * np.arange(1, 24) / 24
    right = np.c_[4.5 - 1.5 * np.cos(s), -1.5 * np.sin(s), 0.05 * np.sin(2 * s)]
    V = np.array([T[0], [3.0, 0.1, 0.0]])
    return V, [(0, 0, T[1:]), (0, 1, [[0.0, 0.3, 0.1]]), (1, 1, right)]


def test_handcuff_with_a_trefoil_loop_is_the_free_product():
    """Split by a sphere the bridge crosses once: the group is G(3_1) * Z."""
    H = LinkComplement.from_graph(*_trefoil_handcuff(), radius=0.15)
    K = LinkComplement.from_polygons(kc.trefoil(sigma=0))
    assert H.diagram.n_crossings == 3 and fg.abelian_invariants(H.presentation) == (0, 0)
    assert fg.count_homomorphisms(H.presentation, "S3").homs == \
        6 * fg.count_homomorphisms(K.presentation, "S3").homs
    # kill the bridge's and the right loop's meridians: the trefoil group remains
    Q = killed(H, [1, 2])
    assert fg.abelian_invariants(Q) == (0,)
    assert sympy.expand(fg.alexander_polynomial(Q) - (t**2 - t + 1)) == 0


def test_torus_knot_linked_with_genus2_obstacle():
    H = LinkComplement.from_graph(*kc.torus_knot_genus2(), radius=0.12)
    assert fg.abelian_invariants(H.presentation) == (0, 0, 0)
    assert H.rejected   # the handlebody's plane is seen edge-on along z: rotated, and said
    # filling the handlebody back leaves the (3,8) torus knot
    Q = killed(H, [0, 1, 2])
    expected = sympy.cancel((t**24 - 1) * (t - 1) / ((t**3 - 1) * (t**8 - 1)))
    assert sympy.expand(fg.alexander_polynomial(Q) - expected) == 0
    s = H.solver()
    assert s.complete is True and s.method == "knuth-bendix"


def test_vertex_loops_are_freely_trivial_and_edge_meridians_are_not():
    K = LinkComplement.from_graph(*kc.theta_graph(), projection=(1.0, 0.2, 0.4))
    for v in (0, 1):
        loop = vertex_loop(K, v)
        assert K.free_segments(loop[:-1], loop[1:]).all()
        assert K.word(loop) == Word()
    s = fg.word_problem(K.presentation)
    for c in range(3):
        assert s.is_identity(meridian(K, c)) is False


def test_path_words_split_and_perturb_consistently():
    K = LinkComplement.from_graph(*kc.theta_graph(), projection=(1.0, 0.2, 0.4))
    rng = np.random.default_rng(2)
    s = fg.word_problem(K.presentation)
    for _ in range(30):
        path = np.vstack([[0, 0, 5], rng.uniform(-3, 3, (4, 3)), [0, 0, -5]])
        if not K.free_segments(path[:-1], path[1:]).all():
            continue
        bumped = path + np.r_[[0], rng.normal(scale=1e-3, size=4), [0]][:, None]
        if K.free_segments(bumped[:-1], bumped[1:]).all():
            assert s.equal(K.word(path), K.word(bumped)) is True


def test_bad_graphs_raise_typed_errors():
    V, E = kc.theta_graph()
    with pytest.raises(GeometryError, match="vertex 5"):
        LinkComplement.from_graph(V, [(0, 5)])
    with pytest.raises(GeometryError, match="loop"):
        LinkComplement.from_graph(V, [(0, 0, [[1, 1, 1.0]])])
    with pytest.raises(GeometryError):
        LinkComplement.from_graph(V, [])
    with pytest.raises(IrregularProjectionError):   # the theta's plane seen edge-on
        LinkComplement.from_graph(V, E, projection=(1, 0, 0))
    K = LinkComplement.from_graph(V, E)
    with pytest.raises(NotALinkError, match="spatial graphs"):
        K.wirtinger()
    assert not K.weinbaum_c4_t4()
