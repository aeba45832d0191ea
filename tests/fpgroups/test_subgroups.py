"""Low-index subgroups and Reidemeister-Schreier.

Counts are checked against published values (F2: OEIS A003319 and A057005; Z^2: sigma(n)),
against Culler-Dunfield's ``low_index`` package (the test extra) on the whole catalogue
and on knot and link groups built by ``topo``, against Hall's count of transitive
actions by brute force, against Todd-Coxeter, and by hypothesis against random actions.
Reidemeister-Schreier is checked by the Schreier index formula on free groups, by the
kernel of B_n -> S_n (abelian invariants and low-index counts of P_n, n = 3, 4) and by
the cyclic covers of the trefoil and the figure-eight knot (homology predicted by the
Alexander polynomial; the 6-fold cover of the trefoil is F2 x Z).
"""

from __future__ import annotations

import itertools
from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.subgroups import LowIndexSearch, Subgroup, count_subgroups, low_index_subgroups
from fpgroups.subgroups.low_index import _renumbered
from fpgroups.subgroups.reidemeister_schreier import schreier_presentation, subgroup_presentation

from test_tietze import random_chain

#: the figure-eight knot group on two generators (the benchmark's), and the Borromean rings'
#: group as topo's LinkComplement presentation simplifies it; both are checked against topo
FIGURE_EIGHT = fg.Presentation.parse("<a, b | a b a^-1 b^-1 a b^-1 a^-1 b a b^-1>")
BORROMEAN = fg.Presentation.parse(
    "<a, b, c, d | d^-1 c a^-1 d c^-1 a, a d c^-1 b d^-1 b^-1, "
    "a^-1 b c^-1 d c b^-1 d^-1 c>")


def low_index_counts(P: fg.Presentation, n: int) -> dict[int, int]:
    """Conjugacy classes by index, from the low_index package."""
    low_index = pytest.importorskip("low_index", reason="low_index is in the test extra "
                                    "(pip install -e .[test])")
    rels = [list(r.letters) for r in P.relators if r]
    reps = low_index.permutation_reps(P.n_generators, rels, [], n, num_threads=1)
    c = Counter(len(r[0]) for r in reps)
    return {i: c.get(i, 0) for i in range(1, n + 1)}


# -- published counts -------------------------------------------------------------------
def test_free_group_counts_are_the_published_ones():
    F2 = fg.Presentation.free(2)
    assert count_subgroups(F2, 5, conjugacy_classes=False) == {1: 1, 2: 3, 3: 13, 4: 71,
                                                               5: 461}   # OEIS A003319
    assert count_subgroups(F2, 5) == {1: 1, 2: 3, 3: 7, 4: 26, 5: 97}   # OEIS A057005
    F3 = fg.Presentation.free(3)
    assert count_subgroups(F3, 3, conjugacy_classes=False) == {1: 1, 2: 7, 3: 97}  # A003320


def test_trivial_and_degenerate_presentations():
    import numpy as np
    assert count_subgroups(fg.Presentation([], []), 3) == {1: 1, 2: 0, 3: 0}
    assert count_subgroups(fg.Presentation.parse("<a, b | a>"), 4) == {1: 1, 2: 1, 3: 1, 4: 1}
    Z2 = fg.Presentation.parse("<a | a^2>")
    S = subgroup_presentation(Z2, np.array([[1, 0]]))          # numpy integers are accepted
    assert S.index == 2 and S.presentation.n_generators == 0 and S.verify()


def test_z2_has_sigma_n_subgroups_of_index_n_all_normal():
    Z2 = fg.examples.get("Z2").presentation
    subs = low_index_subgroups(Z2, 8)
    assert all(H.is_normal for H in subs)
    sigma = {n: sum(d for d in range(1, n + 1) if n % d == 0) for n in range(1, 9)}
    assert count_subgroups(Z2, 8) == sigma
    assert count_subgroups(Z2, 8, conjugacy_classes=False) == sigma


def test_finite_groups_index_of_the_trivial_subgroup_is_the_order():
    for name, order, classes in (("S3", 6, {1: 1, 2: 1, 3: 1, 6: 1}),
                                 ("Q8", 8, {1: 1, 2: 3, 4: 1, 8: 1})):
        P = fg.examples.get(name).presentation
        subs = low_index_subgroups(P, order)
        counts = Counter(H.index for H in subs)
        assert dict(counts) == classes
        assert max(H.index for H in subs) == order          # the regular representation
        assert all(H.verify() for H in subs)


# -- against low_index ------------------------------------------------------------------
CATALOGUE_BOUND = {"surface2": 3, "surface3": 2, "P4": 3, "robots3": 4,
                   "robots3_abbreviated": 4, "F3": 4, "ZxF2": 4, "P3": 4, "Fib25": 5}


@pytest.mark.parametrize("name", fg.examples.names())
def test_catalogue_counts_agree_with_low_index(name):
    P = fg.examples.get(name).presentation
    n = CATALOGUE_BOUND.get(name, 6 if P.n_generators <= 2 else 5)
    ours = count_subgroups(P, n, max_seconds=30)
    assert ours == low_index_counts(P, n), name


@pytest.fixture(scope="module")
def link_groups():
    """Knot and link groups as topo builds them from polygons (tests only: fpgroups
    must not import topo)."""
    from topo import knot_catalogue as kc
    from topo.knots import LinkComplement
    return {name: LinkComplement.from_polygons(kc.get(name)).presentation
            for name in ("trefoil", "figure_eight", "borromean")}


def test_knot_and_link_groups_agree_with_low_index_and_topo(link_groups):
    expected = {"trefoil": (fg.examples.get("trefoil").presentation, 6),
                "figure_eight": (FIGURE_EIGHT, 5), "borromean": (BORROMEAN, 4)}
    for name, (P, n) in expected.items():
        ours = count_subgroups(P, n)
        assert ours == low_index_counts(P, n), name
        Q, _ = fg.simplify(link_groups[name])
        assert count_subgroups(Q, n) == ours, name            # topo's group, same counts
    # the figure-eight knot's classes (Riley; SnapPy's covers of 4_1)
    assert count_subgroups(FIGURE_EIGHT, 5) == {1: 1, 2: 1, 3: 1, 4: 2, 5: 4}


# -- properties -------------------------------------------------------------------------
@st.composite
def transitive_actions(draw, m=2, max_degree=5):
    k = draw(st.integers(1, max_degree))
    perms = [tuple(draw(st.permutations(range(k)))) for _ in range(m)]
    return perms


def _reachable(perms):
    seen, todo = {0}, [0]
    while todo:
        c = todo.pop()
        for p in perms:
            for d in (p[c], p.index(c)):
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
    return len(seen) == len(perms[0])


@pytest.fixture(scope="module")
def free_tables():
    F2 = fg.Presentation.free(2)
    return {(H.index, _renumbered(H.permutations, 0)): H for H in low_index_subgroups(F2, 5)}


@settings(max_examples=60)
@given(transitive_actions())
def test_every_action_of_f2_is_found_once_up_to_conjugacy(free_tables, perms):
    if not _reachable(perms):
        return
    k = len(perms[0])
    forms = {_renumbered(tuple(perms), s) for s in range(k)}
    found = [key for key in free_tables if key[0] == k and key[1] in forms]
    assert len(found) == 1
    H = Subgroup.from_permutations(fg.Presentation.free(2), perms)
    assert H.conjugates == free_tables[found[0]].conjugates
    assert H.verify()


@settings(max_examples=40)
@given(transitive_actions(m=3, max_degree=4))
def test_schreier_formula_for_subgroups_of_free_groups(perms):
    """rank(H) - 1 = index * (rank(F) - 1), before and after simplification."""
    if not _reachable(perms):
        return
    F3 = fg.Presentation.free(3)
    k = len(perms[0])
    H, inclusion, proofs = schreier_presentation(F3, perms)
    assert H.n_generators - 1 == k * (3 - 1) and not H.relators
    S = subgroup_presentation(F3, perms)
    assert S.presentation.n_generators - 1 == k * 2 and S.verify()
    for w in S.inclusion.images:                 # every image lies in the subgroup
        assert Subgroup.from_permutations(F3, perms).contains(w)


@settings(max_examples=25)
@given(st.data(), st.sampled_from(["trefoil", "S3", "klein_bottle", "modular", "Z2"]))
def test_counts_are_invariant_under_random_tietze_chains(data, name):
    """Low-index counts are invariants of the group, not of the presentation."""
    P = fg.examples.get(name).presentation
    Q, iso = random_chain(data, P, data.draw(st.integers(1, 4)))
    assert count_subgroups(Q, 4, max_seconds=30) == count_subgroups(P, 4)
    assert (count_subgroups(Q, 4, conjugacy_classes=False, max_seconds=30)
            == count_subgroups(P, 4, conjugacy_classes=False))


def test_todd_coxeter_on_the_schreier_generators_gives_back_each_subgroup():
    """Sims' search and Todd-Coxeter (fpgroups.cosets) are independent: enumerating the
    cosets of the subgroup generated by a found subgroup's Schreier generators gives the
    same index and the same action up to renumbering."""
    from fpgroups.cosets import enumerate_cosets
    for name, n in (("trefoil", 5), ("S4", 6), ("modular", 6)):
        P = fg.examples.get(name).presentation
        for H in low_index_subgroups(P, n):
            table = enumerate_cosets(P, list(H.generators), max_seconds=10)
            assert table.index == H.index, (name, H)
            K = Subgroup.from_permutations(P, table.permutations())
            assert _renumbered(K.permutations, 0) == _renumbered(H.permutations, 0)
            assert (fg.abelian_invariants(subgroup_presentation(P, table).presentation)
                    == fg.abelian_invariants(subgroup_presentation(P, H).presentation))


def test_every_subgroup_verifies_and_its_generators_lie_in_it():
    for name in ("trefoil", "modular", "BS12", "klein_bottle"):
        P = fg.examples.get(name).presentation
        for H in low_index_subgroups(P, 5):
            assert H.verify()
            assert all(H.contains(w) for w in H.generators)
            assert H.is_normal == all(fg.subgroups.low_index.act(H.permutations, c, w) == c
                                      for c in range(H.index) for w in H.generators)


def test_verify_catches_a_wrong_claim():
    P = fg.examples.get("S3").presentation
    H = low_index_subgroups(P, 3)[2]                        # index 3, not normal
    bad = Subgroup(P, H.permutations, 1, H.generators)      # claims normal
    with pytest.raises(fg.InvalidPermutationActionError, match="conjugates"):
        bad.verify()
    outside = Subgroup(P, H.permutations, H.conjugates, (P.word("b"),))
    with pytest.raises(fg.InvalidPermutationActionError, match="does not fix coset 0"):
        outside.verify()


# -- the runner -------------------------------------------------------------------------
def test_search_is_a_resumable_runner_and_keeps_budgets():
    P = fg.examples.get("surface2").presentation
    whole = LowIndexSearch(P, 3)
    whole.run()
    assert whole.finished and whole.stopped_by == "finished"
    parts = LowIndexSearch(P, 3)
    parts.run(max_steps=300)
    assert parts.stopped_by == "steps" and not parts.finished
    while not parts.finished:
        parts.run(max_steps=1000)
    assert sorted(map(repr, parts.subgroups)) == sorted(map(repr, whole.subgroups))
    assert parts.steps == whole.steps
    with pytest.raises(fg.BudgetExceededError) as err:
        low_index_subgroups(fg.Presentation.free(3), 7, max_seconds=0.05)
    assert isinstance(err.value.partial, tuple)
    found = low_index_subgroups(fg.Presentation.free(3), 7, max_seconds=0.05,
                                on_budget="return")
    assert all(H.verify() for H in found[:20])


# -- bad input --------------------------------------------------------------------------
def test_bad_input_gives_typed_errors_naming_it():
    P = fg.examples.get("trefoil").presentation
    for n in (0, -1, True, 2.0, fg.subgroups.low_index.MAX_INDEX + 1):
        with pytest.raises(fg.InvalidArgumentError, match="index bound"):
            low_index_subgroups(P, n)
    with pytest.raises(fg.InvalidArgumentError, match="Presentation"):
        low_index_subgroups("<a | a>", 2)                                # type: ignore
    with pytest.raises(fg.InvalidPermutationActionError, match="'y' is not a permutation"):
        subgroup_presentation(P, [[1, 0], [0, 0]])
    with pytest.raises(fg.InvalidPermutationActionError, match="2 generators"):
        subgroup_presentation(P, [[1, 0]])
    with pytest.raises(fg.InvalidPermutationActionError, match="not transitive"):
        subgroup_presentation(P, [[0, 1], [0, 1]])
    with pytest.raises(fg.InvalidPermutationActionError, match="relator 1"):
        subgroup_presentation(P, [[1, 0, 2], [1, 2, 0]])
    with pytest.raises(fg.InvalidPermutationActionError, match="'x'.*str"):
        subgroup_presentation(P, ["ab", [0]])
    with pytest.raises(fg.InvalidPermutationActionError, match="integer coset numbers"):
        subgroup_presentation(P, [[True, False], [0, 1]])
    with pytest.raises(fg.InvalidPermutationActionError, match="got dict"):
        subgroup_presentation(P, {"x": [0], "y": [0]})
    with pytest.raises(fg.InvalidPermutationActionError, match="at least one coset"):
        subgroup_presentation(P, [[], []])
    H = low_index_subgroups(P, 2)[1]
    with pytest.raises(fg.UnknownGeneratorError, match="'z'"):
        H.contains("x z")
    with pytest.raises(fg.InvalidArgumentError, match="another presentation"):
        subgroup_presentation(fg.Presentation.free(2), H)


# -- Reidemeister-Schreier --------------------------------------------------------------
def regular_action_of_braids(n: int) -> list[tuple[int, ...]]:
    """B_n acting on S_n through sigma_i -> (i, i+1): the cosets of the pure braid group."""
    perms = list(itertools.permutations(range(n)))
    number = {p: i for i, p in enumerate(perms)}
    out = []
    for i in range(n - 1):
        swap = list(range(n))
        swap[i], swap[i + 1] = i + 1, i
        out.append(tuple(number[tuple(p[swap[j]] for j in range(n))] for p in perms))
    return out


@pytest.mark.parametrize("n, bound", [(3, 4), (4, 2)])
def test_kernel_of_braids_onto_symmetric_group_is_the_pure_braid_group(n, bound):
    B = fg.examples.braid_group(n)
    S = subgroup_presentation(B, regular_action_of_braids(n))
    assert S.index == len(list(itertools.permutations(range(n))))
    assert S.verify()
    assert S.inclusion.check_well_defined(S.proofs).proven
    ab = fg.abelian_invariants(S.presentation)
    assert ab == (0,) * (n * (n - 1) // 2)                        # Z^3, Z^6
    assert ab == fg.abelian_invariants(fg.examples.pure_braid_group(n))
    assert (count_subgroups(S.presentation, bound)
            == count_subgroups(fg.examples.pure_braid_group(n), bound))
    # the Schreier presentation before Tietze moves presents the same group
    assert fg.abelian_invariants(S.schreier) == ab


def cyclic_cover(P: fg.Presentation, n: int) -> list[tuple[int, ...]]:
    """Every generator (a meridian) acts as +1 on Z/n: the n-fold cyclic cover."""
    return [tuple((c + 1) % n for c in range(n)) for _ in P.generators]


#: H1 of the n-fold cyclic cover of the knot complement: Z + H1 of the branched cover,
#: which is Z[t]/(Delta(t), 1 + t + ... + t^(n-1)) (Rolfsen, Knots and Links, 8.D);
#: as abelian invariants (torsion as prime powers, then one 0 per Z)
CYCLIC_COVERS = {
    "trefoil": {2: (3, 0), 3: (2, 2, 0), 4: (3, 0), 5: (0,), 6: (0, 0, 0)},
    "figure_eight": {2: (5, 0), 3: (4, 4, 0), 4: (3, 3, 5, 0),
                     5: (11, 11, 0)},
}


def test_cyclic_covers_of_knots_have_the_homology_alexander_predicts():
    for name, covers in CYCLIC_COVERS.items():
        P = fg.examples.get("trefoil").presentation if name == "trefoil" else FIGURE_EIGHT
        for n, ab in covers.items():
            S = subgroup_presentation(P, cyclic_cover(P, n))
            assert S.verify()
            assert fg.abelian_invariants(S.presentation) == ab, (name, n)


def test_six_fold_cyclic_cover_of_trefoil_is_f2_cross_z():
    """The commutator subgroup of the trefoil group is free of rank 2 (of infinite index,
    out of reach of a coset table); the kernel of G -> Z/6 contains it, and is
    F2 x Z (the monodromy of the fibration has order 6): a verified isomorphism to
    <a, b, t | [a, t], [b, t]> (fg.isomorphism), and the same abelian invariants and
    low-index counts."""
    P = fg.examples.get("trefoil").presentation
    S = subgroup_presentation(P, cyclic_cover(P, 6))
    F2xZ = fg.Presentation.parse("<a, b, t | [a, t], [b, t]>")
    assert fg.abelian_invariants(S.presentation) == fg.abelian_invariants(F2xZ)
    assert count_subgroups(S.presentation, 3) == count_subgroups(F2xZ, 3)
    iso = fg.isomorphism(S.presentation, F2xZ, max_seconds=10)
    assert isinstance(iso, fg.Isomorphism) and iso.verify().proven


def test_subgroup_presentation_accepts_tables_subgroups_and_permutations():
    P = fg.examples.get("S3").presentation
    H = low_index_subgroups(P, 3)[2]

    class Table:
        def permutations(self):
            return [list(p) for p in H.permutations]
    a = subgroup_presentation(P, H)
    b = subgroup_presentation(P, Table())
    c = subgroup_presentation(P, H.permutations, simplify_result=False)
    assert a.presentation == b.presentation
    assert c.presentation.n_generators == 3 * (2 - 1) + 1
    assert fg.abelian_invariants(a.presentation) == fg.abelian_invariants(c.presentation) == (2,)
    for S in (a, b, c):
        assert S.verify() and S.index == 3


# -- the command line -------------------------------------------------------------------
def test_low_index_command_text_and_json(capsys):
    import json

    from fpgroups.cli import main
    assert main(["low-index", "trefoil", "--index", "4", "--homology"]) == 0
    out = capsys.readouterr().out
    assert "index 1: 1, index 2: 1, index 3: 2, index 4: 3" in out
    assert "H1 (3, 0)" in out and "H1 (2, 2, 0)" in out          # the cyclic covers
    assert main(["low-index", "Z2", "--index", "4", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["counts"] == {"1": 1, "2": 3, "3": 4, "4": 7}
    assert data["subgroups_total"] == 15                           # sigma(1..4)
    Z2 = fg.examples.get("Z2").presentation
    for row in data["subgroups"]:
        assert Subgroup.from_permutations(Z2, row["permutations"]).verify()


def test_subgroup_command_presents_the_subgroup_with_its_inclusion(capsys):
    import json

    from fpgroups.cli import main
    assert main(["subgroup", "trefoil", "--gens", "x y x, x^2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    T = fg.examples.get("trefoil").presentation
    Q = fg.Presentation.parse(data["presentation"])
    inclusion = fg.Homomorphism(Q, T, data["inclusion"])
    assert data["index"] == 3 and data["verified"]
    assert Subgroup.from_permutations(T, data["permutations"]).index == 3
    assert all(Subgroup.from_permutations(T, data["permutations"]).contains(w)
               for w in inclusion.images)
    assert main(["subgroup", "S3", "--gens", "b"]) == 0
    out = capsys.readouterr().out
    assert "index         2" in out and "b_1^3" in out


@pytest.mark.parametrize("argv, match", [
    (["low-index", "trefoil", "--index", "0"], "--index"),
    (["low-index", "trefoil", "--index", "3", "--budget", "nan"], "--budget"),
    (["low-index", "F3", "--index", "7", "--budget", "0.05"], "out of budget"),
    (["subgroup", "S3", "--gens", "a c"], "unknown generator 'c'"),
    (["subgroup", "S3", "--gens", "a,"], "empty word"),
    (["subgroup", "S3", "--gens", "a", "--budget", "-1"], "--budget"),
    (["subgroup", "trefoil", "--gens", "x", "--budget", "0.2"], "no index"),  # infinite index
])
def test_subgroup_commands_exit_2_with_one_line_on_bad_input(argv, match, capsys):
    from fpgroups.cli import main
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0]


def transitive_homomorphisms(P: fg.Presentation, k: int) -> int:
    """Count the transitive homomorphisms P -> S_k by brute force (P on two generators)."""
    perms = list(itertools.permutations(range(k)))
    count = 0
    for x in perms:
        for y in perms:
            if _reachable([x, y]) and all(
                    fg.subgroups.low_index.act((x, y), c, r) == c
                    for r in P.relators for c in range(k)):
                count += 1
    return count


@pytest.mark.parametrize("name, top", [("trefoil", 5), ("klein_bottle", 4), ("modular", 5),
                                       ("BS12", 4)])
def test_counts_agree_with_hall_counting_of_transitive_actions(name, top):
    """An independent method (M. Hall, 1949): the subgroups of index k number the
    transitive homomorphisms to S_k divided by (k - 1)!."""
    import math
    P = fg.examples.get(name).presentation
    ours = count_subgroups(P, top, conjugacy_classes=False)
    for k in range(1, top + 1):
        assert transitive_homomorphisms(P, k) == ours[k] * math.factorial(k - 1), (name, k)


def test_values_pickle():
    import pickle
    P = fg.examples.get("trefoil").presentation
    H = low_index_subgroups(P, 4)[-1]
    assert pickle.loads(pickle.dumps(H)) == H
    S = subgroup_presentation(P, H)
    T = pickle.loads(pickle.dumps(S))
    assert T.presentation == S.presentation and T.verify()
