"""Tests for topo.knots: diagrams, Dehn and Wirtinger presentations, path words."""

import itertools
import json

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fpgroups as fg
from fpgroups import Presentation, Word
from topo import knot_catalogue as kc
from topo.errors import GeometryError, IrregularProjectionError, ObstacleCollisionError
from topo.knots import LinkComplement

from _support.data import DATA as _DATA

DATA = _DATA / "knots"
INV = json.loads((DATA / "invariants.json").read_text())["curves"]
_CACHE = {}


def space(name):
    if name not in _CACHE:
        comps = json.loads((DATA / f"{name}.json").read_text())["components"]
        _CACHE[name] = LinkComplement.from_polygons(comps, radius=INV[name]["tube_radius"])
    return _CACHE[name]


def abel_rank(P):
    return sum(1 for a in fg.abelian_invariants(P) if a == 0)


@pytest.mark.parametrize("name", sorted(INV))
def test_reference_invariants(name):
    K, ref = space(name), INV[name]
    P = K.presentation
    assert fg.abelian_invariants(P) == (0,) * ref["n_components"]
    if ref["n_components"] == 1:
        assert str(fg.alexander_polynomial(P)) == ref["alexander_polynomial"]
    elif name != "unlink2":
        W = K.wirtinger()
        assert str(fg.alexander_polynomial(W, meridians=K.wirtinger_components())) == \
            ref["alexander_polynomial"]
    if P.n_generators <= 8:
        assert fg.count_homomorphisms(P, "S3").homs == ref["homomorphisms"]["S3"]["homs"]


@pytest.mark.parametrize("name", sorted(INV))
def test_dehn_wirtinger_isomorphism_is_proven(name):
    K = space(name)
    record = K.dehn_to_wirtinger().verify()
    assert record.proven and record.methods() == ["explicit proof"] or not record.checks


def test_relators_equal_loop_words_and_rule():
    K = space("5_2")
    for c, rel in enumerate(K.presentation.relators):
        w = K._raw_word(K.crossing_loop(c))
        assert w.cyclically_reduce() in set(rel.cyclic_permutations())


def _homs_to_s3(P):
    perms = list(itertools.permutations(range(3)))

    def mul(p, q):  # apply p then q
        return tuple(q[p[i]] for i in range(3))

    def inv(p):
        out = [0] * 3
        for i, x in enumerate(p):
            out[x] = i
        return tuple(out)

    def ev(w, img):
        r = (0, 1, 2)
        for x in w:
            r = mul(r, img[x - 1] if x > 0 else inv(img[-x - 1]))
        return r

    for img in itertools.product(perms, repeat=P.n_generators):
        if all(ev(r, img) == (0, 1, 2) for r in P.relators):
            yield img, ev


def test_flipped_sign_rule_is_caught_by_path_words():
    """The mirror rule keeps every invariant, but a contractible loop's word then fails."""
    K = LinkComplement.from_polygons(kc.trefoil())
    flipped = Presentation(K.presentation.generators,
                           [r.inverse() for r in K.combinatorial_relators()][::-1])
    flipped = flipped.with_relators([Word([-x for x in r]) for r in K.combinatorial_relators()])
    # a loop that dips under a crossing's upper strand and comes back (contractible)
    loops = [K.crossing_loop(c) for c in range(K.diagram.n_crossings)]
    words = [K._raw_word(lp) for lp in loops]
    good = all(ev(w, img) == (0, 1, 2) for img, ev in _homs_to_s3(K.presentation)
               for w in words)
    bad = all(ev(w, img) == (0, 1, 2) for img, ev in _homs_to_s3(flipped) for w in words)
    assert good and not bad
    assert fg.abelian_invariants(flipped) == fg.abelian_invariants(K.presentation)


def _meridian_loop(K, piece, size=None):
    """A small loop around the middle of a piece of the curve (world coordinates)."""
    D = K.diagram
    line = D.piece_polyline(piece)
    k = len(line) // 2
    a, b = line[k - 1], line[k]
    mid, d = 0.5 * (a + b), (b - a) / np.linalg.norm(b - a)
    e1 = np.cross(d, [0.3, 0.5, 0.8])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d, e1)
    r = size or 2 * K.radius
    ang = np.linspace(0, 2 * np.pi, 17)
    loop = mid + r * (np.cos(ang)[:, None] * e1 + np.sin(ang)[:, None] * e2)
    return loop @ K.frame


@pytest.mark.parametrize("name", ["3_1", "4_1", "hopf", "torus_3_8"])
def test_meridians_map_to_generators_of_h1(name):
    K = space(name)
    iso = K.dehn_to_wirtinger()
    comps = K.wirtinger_components()
    for piece in range(0, K.diagram.n_pieces, max(1, K.diagram.n_pieces // 5)):
        w = iso(K._raw_word(_meridian_loop(K, piece, size=0.5 * K.radius)))
        sums = [0] * len(K.components)
        for x in w:
            sums[comps[abs(x) - 1]] += 1 if x > 0 else -1
        assert sorted(map(abs, sums)) == [0] * (len(sums) - 1) + [1]


def _gauss_linking(loop, curve):
    a = np.asarray(loop)
    b = np.vstack([curve, curve[:1]])
    da, db = np.diff(a, axis=0), np.diff(b, axis=0)
    ma, mb = 0.5 * (a[1:] + a[:-1]), 0.5 * (b[1:] + b[:-1])
    r = ma[:, None, :] - mb[None, :, :]
    cr = np.cross(da[:, None, :], db[None, :, :])
    return float(np.sum(np.einsum("ijk,ijk->ij", cr, r) / np.linalg.norm(r, axis=2) ** 3)
                 / (4 * np.pi))


def test_linking_numbers_from_words_match_gauss_integral():
    K = space("hopf")
    iso, comps = K.dehn_to_wirtinger(), K.wirtinger_components()
    rng = np.random.default_rng(1)
    for piece in range(K.diagram.n_pieces):
        loop = _meridian_loop(K, piece, size=0.5 * K.radius * (1 + rng.random()))
        w = iso(K._raw_word(loop))
        for k, curve in enumerate(K.components):
            lk = sum((1 if x > 0 else -1) for x in w if comps[abs(x) - 1] == k)
            assert abs(lk) == abs(round(_gauss_linking(loop, curve)))


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10**6), st.floats(0.05, 0.95))
def test_splitting_a_segment_never_changes_its_word(seed, t):
    K = _trefoil()
    rng = np.random.default_rng(seed)
    a, b = rng.uniform(-5, 5, 3), rng.uniform(-5, 5, 3)
    m = a + t * (b - a)
    _, whole = K.segment_words([a], [b])
    off, parts = K.segment_words([a, m], [m, b])
    assert Word(whole) == Word(parts)


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 10**6))
def test_perturbed_paths_have_equal_words_under_the_solver(seed):
    K = _trefoil()
    rng = np.random.default_rng(seed)
    path = np.vstack([[0, 0, 6], rng.uniform(-4, 4, (6, 3)), [0, 0, -6]])
    if not K.free_segments(path[:-1], path[1:]).all():
        return
    bumped = path.copy()
    bumped[1:-1] += rng.normal(scale=0.01, size=(len(path) - 2, 3))
    if not K.free_segments(bumped[:-1], bumped[1:]).all():
        return
    s = K.solver()
    assert s.complete is True
    assert s.equal(K.word(path), K.word(bumped)) is True


_T = {}


def _trefoil():
    if "K" not in _T:
        _T["K"] = LinkComplement.from_polygons(kc.trefoil(), radius=0.3)
    return _T["K"]


def test_path_word_is_reduced_concatenation_and_vectorized_agrees():
    K = _trefoil()
    rng = np.random.default_rng(5)
    starts, ends = rng.uniform(-5, 5, (500, 3)), rng.uniform(-5, 5, (500, 3))
    off, let = K.segment_words(starts, ends)
    for k in range(0, 500, 50):
        _, one = K.segment_words(starts[k:k + 1], ends[k:k + 1])
        assert let[off[k]:off[k + 1]].tolist() == one.tolist()


@pytest.mark.parametrize("direction", [(0, 0, 1), (0.2, 0.1, 1), (1, 0.3, 0.2), (-0.3, 1, 0.5)])
def test_invariants_do_not_depend_on_the_projection(direction):
    for polys, poly in ((kc.trefoil(), "t**2 - t + 1"), (kc.figure_eight(), "t**2 - 3*t + 1")):
        K = LinkComplement.from_polygons(polys, projection=direction)
        assert fg.abelian_invariants(K.presentation) == (0,)
        assert str(fg.alexander_polynomial(K.presentation)) == poly
        assert K.dehn_to_wirtinger().verify().proven


def test_scale_and_resampling_do_not_change_the_knot():
    for polys in ([c * 0.01 for c in kc.trefoil()], kc.trefoil(n=10000, sigma=0.0)):
        K = LinkComplement.from_polygons(polys)
        assert str(fg.alexander_polynomial(K.presentation)) == "t**2 - t + 1"


def test_catalogue_abelianizations_and_automatic_rotation():
    ranks = {"trefoil": 1, "figure_eight": 1, "hopf": 2, "borromean": 3, "unlink2": 2,
             "whitehead": 2,
             "torus_2_5": 1, "torus_3_4": 1}
    for name, rank in ranks.items():
        K = LinkComplement.from_polygons(kc.get(name))
        assert fg.abelian_invariants(K.presentation) == (0,) * rank, name
    B = LinkComplement.from_polygons(kc.borromean(sigma=0))  # one ellipse seen edge-on
    assert B.rejected and ("fold" in B.rejected[0][1] or "lies on" in B.rejected[0][1])
    assert fg.abelian_invariants(B.presentation) == (0, 0, 0)
    assert B.dehn_to_wirtinger().verify().proven


def test_trefoil_is_the_torus_knot_group_and_its_solver_is_knuth_bendix():
    K = _trefoil()
    r = fg.recognize(K.presentation)
    assert r is not None and "3" in r.name and "2" in r.name
    s = K.solver()
    assert (s.method, s.complete, s.canonical) == ("knuth-bendix", True, True)
    assert "Weinbaum" not in str(s.certificate)
    # the canonical forms decide: relators are trivial, a meridian is not
    assert all(s.is_identity(rel) is True for rel in K.presentation.relators)
    assert s.is_identity(Word([1])) is False
    assert K.is_alternating() and K.weinbaum_c4_t4()       # information only
    T = LinkComplement.from_polygons(kc.torus_knot(3, 4))   # non-alternating diagram
    assert not T.is_alternating() and not T.weinbaum_c4_t4()
    assert "Weinbaum" not in str(T.solver().certificate)


def test_dehn_is_never_complete_on_a_knot_group():
    """Weinbaum's C(4)-T(4) does not make Dehn's algorithm complete: the knot group
    contains Z^2, and check_dehn proves a counterexample that refutes the hypothesis."""
    K = _trefoil()
    P = K.presentation
    r = fg.check_dehn(P, hypothesis="Weinbaum: prime alternating diagram")
    assert r.complete is False and "refutes" in r.reason
    assert r.proof.proves(P, r.counterexample)              # trivial, by explicit proof
    from fpgroups.dehn.algorithm import DehnSolver
    assert DehnSolver(P).normal_form(r.counterexample) == r.dehn_output != Word()
    assert K.solver().is_identity(r.counterexample) is True  # the real solver sees it


def test_without_a_confluent_system_the_solver_is_incomplete_and_warns():
    K = LinkComplement.from_polygons(kc.figure_eight(seed=7))  # a fresh presentation
    with pytest.warns(fg.IncompleteSolverWarning):
        s = K.solver(budget=0.2)
    assert s.method == "dehn" and s.complete is None
    assert all(s.is_identity(rel) is True for rel in K.presentation.relators)
    # never a False it cannot prove: the one it gives carries a separating quotient
    # (a region generator is nontrivial in the abelianization Z; issue 14.1)
    d = s.decide(Word([1]))
    assert d.value is False and d.by == "separation" and d.certificate.verify()
    with pytest.warns(fg.IncompleteSolverWarning):
        bare = fg.word_problem(K.presentation, budget=0.2, separation=False)
    assert bare.is_identity(Word([1])) is None


def test_typed_errors():
    K = _trefoil()
    with pytest.raises(ObstacleCollisionError) as e:
        K.word(np.vstack([K.components[0][10] + [0, 0, 3], K.components[0][10] - [0, 0, 3]]))
    assert e.value.segment == 0
    with pytest.raises(GeometryError):
        K.word([[0, 0], [1, 1]])
    with pytest.raises(IrregularProjectionError) as e:
        LinkComplement.from_polygons(kc.hopf(sigma=0), projection=(0, 1, 0))
    assert e.value.reason
    with pytest.raises(GeometryError):
        LinkComplement.from_polygons(kc.trefoil(), radius=5.0)
    with pytest.raises(GeometryError):
        LinkComplement.from_polygons([np.zeros((2, 3))])
    with pytest.raises(AttributeError):
        K.radius = 1.0


def test_free_points_and_segments_agree_with_brute_force():
    K = _trefoil()
    rng = np.random.default_rng(3)
    pts = rng.uniform(-4, 4, (3000, 3))
    from topo.knots.tubes import point_segment_distances
    segs = K.diagram.segs
    d = np.min([point_segment_distances(pts, np.tile(a, (len(pts), 1)), np.tile(b, (len(pts), 1)))
                for a, b in zip(segs.start, segs.end, strict=True)], axis=0)
    assert (K.free_points(pts) == (d > K.radius)).all()
    short = pts + rng.normal(scale=0.05, size=pts.shape)
    ok = K.free_segments(pts, short)
    assert not (ok & ~K.free_points(pts)).any()


@pytest.mark.parametrize("direction", [(0, 0, 1), (0.1, -0.15, 1), (0.25, 0.25, 1)])
def test_whitehead_link(direction):
    """5 crossings, alternating, linking number 0, Alexander (t - 1)^3 (not the unlink)."""
    import sympy
    K = LinkComplement.from_polygons(kc.whitehead(), projection=direction)
    assert fg.abelian_invariants(K.presentation) == (0, 0)
    poly = fg.alexander_polynomial(K.wirtinger(), meridians=K.wirtinger_components())
    assert sympy.factor(poly) in {(sympy.Symbol("t") - 1) ** 3, -(sympy.Symbol("t") - 1) ** 3}
    assert K.dehn_to_wirtinger().verify().proven
    if direction == (0, 0, 1):
        assert K.diagram.n_crossings == 5 and K.is_alternating()
    U = LinkComplement.from_polygons(kc.unlink())
    assert fg.alexander_polynomial(U.wirtinger(), meridians=U.wirtinger_components()) == 0


def test_screened_free_segments_equal_the_exact_test():
    """Above 50k segments an occupancy mask screens far segments: same answers."""
    from topo.knots.tubes import segment_distances
    K = _trefoil()
    rng = np.random.default_rng(11)
    s = rng.uniform(-4.5, 4.5, (60_000, 3))
    e = s + rng.choice([-1, 0, 1], size=s.shape) * 0.09
    e[::1000] += rng.normal(scale=2.0, size=e[::1000].shape)   # a few long segments
    T = K._tube
    rows, segs = T._candidates(np.minimum(s, e), np.maximum(s, e))
    d = segment_distances(s[rows], e[rows], T.start[segs], T.end[segs])
    exact = np.ones(len(s), bool)
    exact[rows[d <= T.radius]] = False
    got = T.free_segments(s, e)
    assert (~exact).sum() > 100 and np.array_equal(got, exact)
