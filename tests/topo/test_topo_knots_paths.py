"""Path words in knot complements (issue 8, "Verification"): longitudes commute with
meridians, loops under a crossing are trivial, the trefoil is T(2,3), the torus-knot demo."""

import itertools
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fpgroups as fg
from fpgroups import Word
from fpgroups.tietze.simplification import simplify
from topo import knot_catalogue as kc
from topo.knots import LinkComplement

_K = {}


def _space(name):
    if name not in _K:
        _K[name] = LinkComplement.from_polygons(kc.get(name))
    return _K[name]


# -- homomorphisms to S_n, by brute force on a simplified presentation ---------------------
def _compose(p, q):  # apply p, then q
    return tuple(q[p[i]] for i in range(len(p)))


def _inverse(p):
    out = [0] * len(p)
    for i, x in enumerate(p):
        out[x] = i
    return tuple(out)


def _evaluate(w, images):
    r = tuple(range(len(images[0])))
    for x in w:
        r = _compose(r, images[x - 1] if x > 0 else _inverse(images[-x - 1]))
    return r


def _homs(P, degree):
    """All homomorphisms to S_degree of the group of P, as a function on words of P."""
    Q, iso = simplify(P)
    elems = list(itertools.permutations(range(degree)))
    ident = tuple(range(degree))
    out = []
    for img in itertools.product(elems, repeat=Q.n_generators):
        if all(_evaluate(r, img) == ident for r in Q.relators):
            out.append(img)
    return Q, iso, out, ident


def _generates_all(images, degree):
    seen = {tuple(range(degree))}
    frontier = list(seen)
    while frontier:
        g = frontier.pop()
        for s in images:
            h = _compose(g, s)
            if h not in seen:
                seen.add(h)
                frontier.append(h)
    return len(seen) == len(list(itertools.permutations(range(degree))))


# -- loops ----------------------------------------------------------------------------------
def _longitude_and_meridian(K, factor):
    """A push-off of the knot (blackboard normal, distance factor*radius) and a meridian
    circle of the same radius, both closed loops at the push-off's first point."""
    c = K.components[0]
    d = K.frame[2]
    tang = np.roll(c, -1, axis=0) - np.roll(c, 1, axis=0)
    tang /= np.linalg.norm(tang, axis=1)[:, None]
    normal = np.cross(tang, d)
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    eps = factor * K.radius
    pushed = c + eps * normal
    longitude = np.vstack([pushed, pushed[:1]])
    n0, t0 = normal[0], tang[0]
    b0 = np.cross(t0, n0)
    ang = np.linspace(0, 2 * np.pi, 33)
    meridian = c[0] + eps * (np.cos(ang)[:, None] * n0 + np.sin(ang)[:, None] * b0)
    meridian[-1] = meridian[0] = longitude[0]
    return longitude, meridian


def _free(K, path):
    path = np.asarray(path)
    return bool(K.free_segments(path[:-1], path[1:]).all())


def _loops(K):
    for factor in (1.75, 1.5, 2.0):
        lon, mer = _longitude_and_meridian(K, factor)
        if _free(K, lon) and _free(K, mer):
            return lon, mer
    pytest.fail("no push-off at 1.5-2 tube radii stays outside the tube")


def _h1_image(K, w):
    """Exponent sum in H1 = Z of a Dehn word, through the proven Dehn -> Wirtinger iso."""
    return sum(1 if x > 0 else -1 for x in K.dehn_to_wirtinger()(w))


def _gauss_linking(loop, curve):
    a = np.asarray(loop)
    b = np.vstack([curve, curve[:1]])
    da, db = np.diff(a, axis=0), np.diff(b, axis=0)
    ma, mb = 0.5 * (a[1:] + a[:-1]), 0.5 * (b[1:] + b[:-1])
    r = ma[:, None, :] - mb[None, :, :]
    cr = np.cross(da[:, None, :], db[None, :, :])
    return float(np.sum(np.einsum("ijk,ijk->ij", cr, r) / np.linalg.norm(r, axis=2) ** 3)
                 / (4 * np.pi))


def test_trefoil_longitude_commutes_with_its_meridian():
    K = _space("trefoil")
    lon, mer = _loops(K)
    m, lw = K.word(mer), K.word(lon)
    s = K.solver()
    assert s.complete is True
    assert abs(_h1_image(K, m)) == 1                       # a meridian generates H1
    assert s.is_identity(m) is False
    assert s.is_identity(lw) is False                      # the longitude is nontrivial too
    assert _h1_image(K, lw) == round(_gauss_linking(lon, K.components[0]))
    assert abs(_h1_image(K, m)) == abs(round(_gauss_linking(mer, K.components[0])))
    assert s.equal(m * lw, lw * m) is True
    assert s.is_identity(m.commutator(lw)) is True
    # control (the check is not vacuous): m does not commute with some conjugate of itself
    n = K.presentation.n_generators
    assert any(s.equal(m * m.conjugate(Word([x])), m.conjugate(Word([x])) * m) is False
               for x in range(1, n + 1))
    _, iso, homs, ident = _homs(K.presentation, 3)
    onto = [h for h in homs if _generates_all(h, 3)]
    assert onto                                            # the trefoil is 3-colourable
    for h in onto:                                         # m is nontrivial in every S3 image
        assert _evaluate(iso(m), h) != ident


@pytest.mark.parametrize("degree", [3, 4])
def test_figure_eight_longitude_commutes_with_its_meridian_in_every_sn_image(degree):
    """The figure-eight's solver is incomplete: the commutator [m, l] must die under every
    homomorphism to S3 and S4 (the peripheral subgroup is abelian), while m does not
    commute with every element in some image (so the check is not vacuous)."""
    K = _space("figure_eight")
    lon, mer = _loops(K)
    m, lw = K.word(mer), K.word(lon)
    assert abs(_h1_image(K, m)) == 1
    Q, iso, homs, ident = _homs(K.presentation, degree)
    cm, comm = iso(m), iso(m.commutator(lw))
    assert homs
    for h in homs:
        assert _evaluate(comm, h) == ident
    nonabelian = [h for h in homs
                  if any(_evaluate(Word([i + 1]).commutator(Word([j + 1])), h) != ident
                         for i in range(Q.n_generators) for j in range(Q.n_generators))]
    if degree == 4:
        assert nonabelian                                  # 4_1 maps onto A4 inside S4
        # the longitude lies in G'', so it dies in metabelian images such as A4; its
        # word is still no free identity, and its H1 image is its linking number
        assert lw.cyclically_reduce() != Word()
        assert _h1_image(K, lw) == round(_gauss_linking(lon, K.components[0]))
    for h in homs:
        if any(p != ident for p in h):
            assert _evaluate(cm, h) != ident               # m normally generates the group


def _crossing_frame_data(K, c):
    D = K.diagram
    cr = D.crossings
    base = K.crossing_loop(c, n=24) @ K.frame.T           # diagram coordinates
    p = cr.point[c]
    rho = float(np.linalg.norm(base[0, :2] - p))
    return p, rho, float(cr.height_over[c]), float(cr.height_under[c])


@settings(max_examples=12, deadline=None)
@given(st.integers(0, 10**6))
def test_a_deformed_loop_around_a_crossing_is_trivial(seed):
    """A loop passing under the over-strand on both sides of the crossing (around the
    vertical segment), deformed in radius and height: freely nontrivial, trivial in G."""
    rng = np.random.default_rng(seed)
    for name in ("trefoil", "figure_eight"):
        K = _space(name)
        c = int(rng.integers(K.diagram.n_crossings))
        p, rho, hi, lo = _crossing_frame_data(K, c)
        n = 40
        ang = 0.3 + 2 * np.pi * np.arange(n + 1) / n
        radius = rho * rng.uniform(0.6, 1.4, n + 1)
        radius[-1] = radius[0]
        mid, room = 0.5 * (hi + lo), 0.5 * (hi - lo) - K.radius
        h = mid + 0.3 * room * rng.uniform(-1, 1, n + 1)
        h[-1] = h[0]
        loop = np.c_[p[0] + radius * np.cos(ang), p[1] + radius * np.sin(ang), h] @ K.frame
        assert _free(K, loop)
        w = K.word(loop)
        assert w.cyclically_reduce() != Word()            # a relator, not freely trivial
        if name == "trefoil":
            assert K.solver().is_identity(w) is True
        else:
            _, iso, homs, ident = _homs(K.presentation, 4)
            assert all(_evaluate(iso(w), g) == ident for g in homs)
            assert fg.abelian_invariants(K.presentation.with_relators(
                list(K.presentation.relators) + [w])) == (0,)


def test_a_path_that_dips_under_a_crossing_and_comes_back_is_trivial():
    """From high above a crossing, down beside it, under the over-strand (and over the
    under-strand), back by another route under the same strand, and up again: trivial.
    With both routes on one side of the crossing the word is freely trivial; with the
    routes on either side (around the vertical segment) it is a relator, trivial in G.

    (A route through the crossing point itself meets the vertical segment; the tie rule
    of ``topo.knots.words3d`` counts it as pushed to its right, tested in
    ``test_topo_words3d_ties.py``.)"""
    K = _space("trefoil")
    s = K.solver()
    for c in range(K.diagram.n_crossings):
        p, rho, hi, lo = _crossing_frame_data(K, c)
        mid = 0.5 * (hi + lo)
        seg = K.diagram.crossings.over[c]
        t = K.diagram.segs.end[seg, :2] - K.diagram.segs.start[seg, :2]
        t /= np.linalg.norm(t)
        nrm = np.array([-t[1], t[0]])
        top = hi + 4 * K.radius
        a, b = p + 2.5 * K.radius * nrm, p - 2.5 * K.radius * nrm   # either side of over
        for o1, o2, freely in ((0.1, 0.3, True), (-0.3, 0.3, False)):
            path = [np.r_[a, top], np.r_[a, mid], np.r_[a + o1 * rho * t, mid],
                    np.r_[b + o1 * rho * t, mid], np.r_[b + o2 * rho * t, mid + 0.01 * rho],
                    np.r_[a + o2 * rho * t, mid], np.r_[a, mid], np.r_[a, top]]
            world = np.array(path) @ K.frame
            assert _free(K, world), c
            w = K.word(world)
            assert s.is_identity(w) is True
            assert (w == Word()) is freely


def test_trefoil_dehn_presentation_is_recognized_as_t23():
    K = _space("trefoil")
    r = fg.recognize(K.presentation)
    assert r.name == "T(2,3)"
    assert str(r.standard) == "<u, v | u^2 v^-3>"
    assert r.iso.verify().proven
    assert r.abelian_invariants == (0,)


def test_torus_knot_demo_runs():
    # no timeout and no skip: a slow demo must not pass as a skip (the durations report
    # shows its time), and a broken one fails here
    root = Path(__file__).resolve().parents[2]
    out = subprocess.run([sys.executable, "-m", "planning", "demo", "torus-knot", "--k", "3"],
                         cwd=root, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip()
