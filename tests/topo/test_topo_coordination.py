"""CoordinationSpace: tie rules, path-word laws, derived relators, and P_N verification."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fpgroups as fg
from fpgroups import Word
from topo import CoordinationSpace
from fpgroups.braids import artin_generator_braid, braid_is_trivial, braid_permutation
from topo.coordination.braids import (braid_images, braid_of_word, generator_loop,
                                      motion_braid, pure_braid_isomorphism)
from topo.coordination.relators import (PAPER_N3_TABLE, derived_relators,
                                        paper_n3_presentation, paper_relators)
from topo.errors import GeometryError, InvalidObstacleError, RobotCollisionError

S3, S4, S5 = CoordinationSpace(3), CoordinationSpace(4), CoordinationSpace(5)

# integer grid moves: ties (shared x-coordinates) happen all the time and are exact
grid = st.integers(-3, 3).map(float)


def joint_paths(n, min_size=2, max_size=7):
    conf = st.lists(st.tuples(grid, grid), min_size=n, max_size=n, unique=True)
    return st.lists(conf, min_size=min_size, max_size=max_size).map(
        lambda p: np.array(p, float))


def free(space, path):
    return space.free_segments(path[:-1], path[1:]).all() if len(path) > 1 else \
        space.free_points(path).all()


def letters(space, path):
    return space.segment_words(path[:-1], path[1:])[1]


def test_generator_counts_and_names():
    assert S3.presentation.generators == ("u12", "u13+", "u13-", "u23")
    assert len(S4.generator_names) == 11 and len(S5.generator_names) == 26
    assert S4.generator("u13p") == S4.generator("u13+")
    with pytest.raises(fg.UnknownGeneratorError):
        S3.generator("u14")
    with pytest.raises(GeometryError):
        CoordinationSpace(1)


def test_collision_error_names_segment_and_pair():
    path = [[[0, 0], [2, 0], [5, 5]], [[0, 0], [2, 0], [5, 5]], [[2, 0], [0, 0], [5, 5]]]
    with pytest.raises(RobotCollisionError) as e:
        S3.word(path)
    assert (e.value.segment, e.value.obstacle) == (1, (1, 2))
    with pytest.raises(GeometryError):
        S3.word(np.zeros((2, 2, 2)))
    assert not S3.free_points([[[0, 0], [0, 0], [1, 1]]])[0]


def test_immutable():
    with pytest.raises(AttributeError):
        S3.n_robots = 4


# -- laws ------------------------------------------------------------------------------
@settings(max_examples=60, deadline=None)
@given(joint_paths(3), joint_paths(3))
def test_concatenation(p1, p2):
    p2 = p2 - p2[0] + p1[-1]
    if not (free(S3, p1) and free(S3, p2)):
        return
    both = np.concatenate([p1, p2[1:]])
    assert S3.word(both) == S3.word(p1) * S3.word(p2)


@settings(max_examples=60, deadline=None)
@given(joint_paths(4), st.data())
def test_splitting_and_reversal_are_exact_with_ties(path, data):
    k = data.draw(st.integers(0, len(path) - 2))
    frac = data.draw(st.sampled_from([0.5, 0.25, 0.75]))
    mid = path[k] + frac * (path[k + 1] - path[k])
    split = np.insert(path, k + 1, mid, axis=0)
    a = letters(S4, path)
    assert a.tolist() == letters(S4, split).tolist()
    assert letters(S4, path[::-1]).tolist() == (-a[::-1]).tolist()


@settings(max_examples=40, deadline=None)
@given(joint_paths(3))
def test_segment_letters_concatenate_to_the_word(path):
    if free(S3, path):
        assert Word(letters(S3, path).tolist()) == S3.word(path)


def test_loops_with_distinct_x_are_trivial():
    rng = np.random.default_rng(3)
    for _ in range(50):
        xs = np.array([0.0, 1.0, 2.0, 3.0])
        loop = np.zeros((8, 4, 2))
        loop[:, :, 0] = xs + rng.uniform(-0.4, 0.4, (8, 4))
        loop[:, :, 1] = rng.uniform(-5, 5, (8, 4))
        loop[-1] = loop[0]
        assert S4.word(loop) == Word()


@pytest.mark.parametrize("i,j", [(1, 2), (1, 3), (2, 4), (1, 4), (3, 4)])
def test_circling_maps_to_the_pair_generator_in_h1(i, j):
    n = 4
    base = np.array([[3.0 * k, 0.3 * k] for k in range(1, n + 1)])
    theta = np.linspace(0, 2 * np.pi, 40) + 0.01
    ci = base[i - 1]
    # robot j goes to a point right next to robot i (above everyone), circles, returns
    approach = np.array([ci[0] + 0.5, 50.0])
    circle = ci + 0.5 * np.column_stack([np.cos(theta), np.sin(theta)])
    circle[-1] = circle[0]
    traj = np.vstack([[base[j - 1], [base[j - 1][0], 50.0], approach], circle,
                      [approach, [base[j - 1][0], 50.0], base[j - 1]]])
    path = np.repeat(base[None], len(traj), axis=0)
    path[:, j - 1] = traj
    w = S4.word(path)
    per_pair = {}
    for g, (m, p, _) in enumerate(S4.pieces, start=1):
        per_pair[(m, p)] = per_pair.get((m, p), 0) + w.exponent_sum(g)
    expected = {pair: 0 for pair in per_pair}
    expected[(i, j)] = per_pair[(i, j)]
    assert abs(per_pair[(i, j)]) == 1 and per_pair == expected


# -- relators ----------------------------------------------------------------------------
@pytest.mark.parametrize("space", [S3, S4, S5], ids=["N3", "N4", "N5"])
def test_derived_relators_are_the_papers_formulas(space):
    derived = {w.cyclic_normal_form() for _, w in derived_relators(space)}
    geometric = {w.cyclic_normal_form() for _, w in paper_relators(space, "geometric")}
    assert derived == geometric
    kinds = {k for k, _ in derived_relators(space)}
    assert kinds == ({"1a", "1b", "1c"} if space.n_robots == 3 else {"1a", "1b", "1c", "2"})


def test_papers_type2_for_all_signs_is_too_much():
    """[u13+, u24+] etc. are in the paper's (2) but are nontrivial braids: not relators."""
    im = braid_images(S4)
    gens = S4.generator_names
    extra = [w for k, w in paper_relators(S4, "all") if k == "2"
             and w.cyclic_normal_form() not in
             {v.cyclic_normal_form() for _, v in derived_relators(S4)}]
    assert len(extra) == 4
    assert not any(braid_is_trivial(braid_of_word(im, gens, w), 4) for w in extra)


def test_paper_n3_letters_hold_verbatim_under_the_table():
    paper = paper_n3_presentation()
    subst = {k: S3.generator(name) ** e for k, (name, e) in PAPER_N3_TABLE.items()}
    ours = {r.cyclic_normal_form() for r in S3.presentation.relators}
    for r in paper.relators:
        w = Word([])
        for x in r:
            g = subst[paper.generators[abs(x) - 1]]
            w = w * (g if x > 0 else g.inverse())
        assert w.cyclic_normal_form() in ours
    # the paper's literal letters (b = u13+) give a relator that is a nontrivial braid
    im = braid_images(S3)
    literal = S3.presentation.word("u12 u13- u12^-1 u13+")
    assert not braid_is_trivial(braid_of_word(im, S3.generator_names, literal), 3)


# -- verification against P_N ----------------------------------------------------------------
def test_n3_recognized_as_z_times_f2():
    r = fg.recognize(S3.presentation)
    assert r.name == "Z x F2"
    assert r.iso.verify().proven


@pytest.mark.parametrize("space", [S3, S4, S5], ids=["N3", "N4", "N5"])
def test_abelian_invariants(space):
    n = space.n_robots
    assert fg.abelian_invariants(space.presentation) == (0,) * (n * (n - 1) // 2)


@pytest.mark.parametrize("space", [S3, S4, S5], ids=["N3", "N4", "N5"])   # N5: ~20 s
def test_homomorphism_counts_to_s3_match_pure_braid_group(space):
    ours = fg.count_homomorphisms(space.presentation, "S3")
    theirs = fg.count_homomorphisms(fg.examples.pure_braid_group(space.n_robots), "S3")
    assert ours == theirs


@pytest.mark.parametrize("space", [S3, S4, S5], ids=["N3", "N4", "N5"])
def test_braid_map_is_a_homomorphism_onto_the_pure_braids(space):
    n = space.n_robots
    im = braid_images(space)
    for name, b in im.items():
        assert braid_permutation(b, n) == tuple(range(n)), name
    for r in space.presentation.relators:
        assert braid_is_trivial(braid_of_word(im, space.generator_names, r), n)
    # surjective: A_ij is the image of the all-minus piece u_{ij/-...-}
    for g, (i, j, sigma) in enumerate(space.pieces):
        if all(s == "-" for s in sigma):
            a = artin_generator_braid(i, j)
            assert braid_is_trivial(im[space.generator_names[g]] + [-x for x in a[::-1]], n)


@pytest.mark.parametrize("space", [S3, S4], ids=["N3", "N4"])
def test_random_loops_word_and_braid_agree(space):
    """Independent check: the braid of a motion (no surfaces) equals the image of its word."""
    n = space.n_robots
    rng = np.random.default_rng(11 + n)
    im = braid_images(space)
    base = np.array([[float(i), -float(i)] for i in range(1, n + 1)])
    trivial = 0
    for _ in range(150):
        steps = rng.integers(2, 7)
        pts = [base] + [base + rng.normal(0, 1.5, base.shape) for _ in range(steps)] + [base]
        loop = np.array(pts)
        if not free(space, loop):
            continue
        w = space.word(loop)
        braid = motion_braid(loop)
        image = braid_of_word(im, space.generator_names, w)
        assert braid_is_trivial(image + [-x for x in braid[::-1]], n)
        trivial += braid_is_trivial(braid, n)
        if n == 3:   # word trivial in G (decided in Z x F2 via the verified iso) iff braid trivial
            iso = _n3_iso()
            v = iso(w)
            assert (len(v) == 0 or _z_f2_trivial(v)) == braid_is_trivial(braid, n)
    assert trivial > 0


_ISO = {}


def _n3_iso():
    if "iso" not in _ISO:
        _ISO["iso"] = fg.recognize(S3.presentation).iso
    return _ISO["iso"]


def _z_f2_trivial(v: Word) -> bool:
    """<a, p, q | [a,p], [a,q]>: a is central, so v = 1 iff a-exponent 0 and the rest reduces."""
    return v.exponent_sum(1) == 0 and Word([x for x in v if abs(x) != 1]) == Word()


def test_generator_loops_have_exactly_their_letter():
    for g in range(1, 12):
        assert S4.word(generator_loop(S4, g)) == Word([g])


@pytest.mark.parametrize("space", [S3, S4], ids=["N3", "N4"])
def test_isomorphism_to_artins_pure_braid_group_verifies(space):
    iso = pure_braid_isomorphism(space)
    record = iso.verify()          # strict: raises unless every check is proven
    assert record.proven
    # and it agrees with the geometric braid map on every generator
    im = braid_images(space)
    n = space.n_robots
    P = iso.target
    chi = {g: artin_generator_braid(int(g[1]), int(g[2])) for g in P.generators}
    for k, name in enumerate(space.generator_names):
        b = braid_of_word(chi, P.generators, iso.forward.images[k])
        assert braid_is_trivial(im[name] + [-x for x in b[::-1]], n)


def test_too_many_robots_are_refused_before_anything_is_built():
    # issue 13 item 10: CoordinationSpace(30) ran out of memory (2^29 pieces and more)
    import time

    from topo.coordination.space import MAX_PIECES
    t = time.perf_counter()
    with pytest.raises(InvalidObstacleError, match="surface pieces"):
        CoordinationSpace(30)
    assert time.perf_counter() - t < 0.1 and MAX_PIECES >= 1013
    assert len(CoordinationSpace(10).generator_names) == 1013
    with pytest.raises(InvalidObstacleError):
        CoordinationSpace(True)
