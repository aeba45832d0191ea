"""Split links (issue 13, item 8): the group is the free product of the parts' groups.

A diagram whose components fall into parts joined by no crossing is accepted when each
part lies in the unbounded region of the others; its regions are the parts' regions, so
the Dehn presentation is the free product of the parts' Dehn presentations, and a
component without crossings is a free factor Z. A part seen inside a region of another
is refused in that projection (another is tried). Before: IrregularProjectionError (and
an IndexError before that) for every split diagram.
"""

import itertools
import sys
from pathlib import Path

import numpy as np
import pytest

import fpgroups as fg
from fpgroups import Word
from topo import knot_catalogue as kc
from topo.errors import IrregularProjectionError
from topo.knots import LinkComplement

sys.path.insert(0, str(Path(__file__).parent))
from test_topo_knots_paths import _free  # noqa: E402

_t = np.linspace(0, 2 * np.pi, 30, endpoint=False)
FAR_CIRCLE = np.c_[np.cos(_t) + 20, np.sin(_t), 0 * _t]
TREFOIL = kc.trefoil()[0]
TWO_TREFOILS = LinkComplement.from_polygons([TREFOIL, TREFOIL + [10, 0, 0]])


def _meridian(K, comp):
    """A circle of 1.5 tube radii around a segment's middle of component ``comp``."""
    c = K.components[comp]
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
    pytest.fail("no free meridian circle")


def _h1(K, w):
    """Image in H1 = Z^components (exponent sums of meridians), via the proven iso."""
    comp = K.wirtinger_components()
    out = [0] * len(K.components)
    for x in K.dehn_to_wirtinger()(w):
        out[comp[abs(x) - 1]] += 1 if x > 0 else -1
    return out


def _perm_mul(p, q):            # p then q
    return tuple(q[i] for i in p)


def _perm_inv(p):
    out = [0] * len(p)
    for i, j in enumerate(p):
        out[j] = i
    return tuple(out)


def _image(images, w):
    g = (0, 1, 2)
    for x in w:
        g = _perm_mul(g, images[abs(x)] if x > 0 else _perm_inv(images[abs(x)]))
    return g


def _s3_homomorphisms(P, gens):
    """Every assignment of S3 to ``gens`` (others trivial) that kills P's relators on them."""
    S3 = list(itertools.permutations(range(3)))
    rels = [r for r in P.relators if {abs(x) for x in r} <= set(gens)]
    for values in itertools.product(S3, repeat=len(gens)):
        images = dict(zip(gens, values, strict=True))
        if all(_image(images, r) == (0, 1, 2) for r in rels):
            yield images


def _faces_of_component(K, comp):
    D = K.diagram
    pieces = np.flatnonzero(D.segs.component[D.ev_seg] == comp)
    faces = set(D.left_face[pieces].tolist()) | set(D.right_face[pieces].tolist())
    return sorted(faces - {0})


def test_two_unlinked_trefoils_give_the_free_product():
    K = TWO_TREFOILS
    assert K.diagram.n_parts == 2 and K.diagram.n_crossings == 6
    assert fg.abelian_invariants(K.presentation) == (0, 0)
    one = LinkComplement.from_polygons([TREFOIL]).presentation
    assert K.presentation.n_generators == 2 * one.n_generators
    assert len(K.presentation.relators) == 2 * len(one.relators)
    f1, f2 = _faces_of_component(K, 0), _faces_of_component(K, 1)
    assert not set(f1) & set(f2)         # the factors share no generator ...
    for r in K.presentation.relators:    # ... and no relator mixes them
        used = {abs(x) for x in r}
        assert used <= set(f1) or used <= set(f2)
    assert K.dehn_to_wirtinger().verify().proven


def test_the_two_meridians_do_not_commute_a_separating_homomorphism_to_s3():
    K = TWO_TREFOILS
    m1, m2 = K.word(_meridian(K, 0)), K.word(_meridian(K, 1))
    assert sorted(map(abs, _h1(K, m1))) == [0, 1] and sorted(map(abs, _h1(K, m2))) == [0, 1]
    assert _h1(K, m1) != _h1(K, m2)
    comm = m1.commutator(m2)
    f1, f2 = _faces_of_component(K, 0), _faces_of_component(K, 1)
    # a homomorphism onto S3 per factor (meridians to transpositions), checked on every
    # relator of the free product, separates the commutator from 1
    for h1 in _s3_homomorphisms(K.presentation, f1):
        a = _image(h1, m1)
        if a == (0, 1, 2):
            continue
        for h2 in _s3_homomorphisms(K.presentation, f2):
            images = {**h1, **h2}
            assert all(_image(images, r) == (0, 1, 2) for r in K.presentation.relators)
            if _image(images, comm) != (0, 1, 2):
                return
    pytest.fail("no separating homomorphism to S3")


def test_a_loop_between_the_parts_is_trivial_and_reversal_inverts():
    K = TWO_TREFOILS
    ang = np.linspace(0, 2 * np.pi, 41)
    between = np.c_[5 + 0 * ang, 4 * np.cos(ang), 4 * np.sin(ang)]   # links nothing
    assert K.word(between) == Word()
    m1 = _meridian(K, 0)
    assert K.word(m1[::-1]) == K.word(m1).inverse()


def test_two_unlinked_unknots_give_f2():
    K = LinkComplement.from_polygons([FAR_CIRCLE, FAR_CIRCLE + [5, 0, 0]])
    P = K.presentation
    assert P.n_generators == 2 and not P.relators and K.diagram.n_crossings == 0
    words = {K.word(_meridian(K, c)) for c in (0, 1)}
    assert {tuple(abs(x) for x in w) for w in words} == {(1,), (2,)}  # free generators
    assert K.is_alternating()


def test_trefoil_and_a_far_circle_give_the_trefoil_group_free_times_z():
    K = LinkComplement.from_polygons(kc.trefoil() + [FAR_CIRCLE], projection=[0, 0, 1])
    one = LinkComplement.from_polygons(kc.trefoil(), projection=[0, 0, 1]).presentation
    assert K.presentation.n_generators == one.n_generators + 1
    assert len(K.presentation.relators) == len(one.relators)
    assert fg.abelian_invariants(K.presentation) == (0, 0)
    assert K.wirtinger().n_generators == 4   # 3 arcs of the trefoil, 1 for the circle
    assert K.dehn_to_wirtinger().verify().proven
    w = K.word(_meridian(K, 1))
    assert len(w) == 1 and _h1(K, w) in ([0, 1], [0, -1])


def test_a_part_inside_a_region_of_another_is_refused_in_that_projection():
    small = np.c_[0.1 * np.cos(_t), 0.1 * np.sin(_t), 0 * _t + 3]
    with pytest.raises(IrregularProjectionError, match="component 1 lies inside a region"):
        LinkComplement.from_polygons(kc.trefoil() + [small], projection=[0, 0, 1])
    K = LinkComplement.from_polygons(kc.trefoil() + [small])   # another direction
    assert "inside a region" in K.rejected[0][1]
    assert fg.abelian_invariants(K.presentation) == (0, 0)
