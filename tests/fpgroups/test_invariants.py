"""Invariants: abelian invariants against groups.json (GAP) and the catalogue, the Smith
normal form against sympy, Alexander polynomials and homomorphism counts against
``tests/data/knots/invariants.json``, and invariance under Tietze moves."""

from __future__ import annotations

import json
from collections import Counter

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.invariants.abelian import abelian_invariants, smith_normal_form
from fpgroups.invariants.alexander import alexander_polynomial
from fpgroups.invariants.quotients import count_homomorphisms, permutation_group

from test_tietze import random_chain

t = sympy.Symbol("t")


def two_bridge_knot(p: int, q: int) -> fg.Presentation:
    """Schubert's presentation <a, b | a w = w b> of the two-bridge knot b(p, q), q odd."""
    eps = [(-1) ** ((i * q) // p) for i in range(1, p)]
    w = fg.Word([(2 if i % 2 == 0 else 1) * e for i, e in enumerate(eps)])
    a, b = fg.Word([1]), fg.Word([2])
    return fg.Presentation(["a", "b"], [a * w * b.inverse() * w.inverse()], name=f"b({p},{q})")


#: presentations of the knot/link groups of tests/data/knots, built independently of topo
KNOT_GROUPS = {
    "unknot": (fg.examples.free_group(1), None),
    "3_1": (fg.examples.get("trefoil").presentation, None),
    "4_1": (fg.examples.get("figure_eight").presentation, None),
    "5_1": (fg.examples.torus_knot_group(2, 5), None),
    "5_2": (two_bridge_knot(7, 3), None),
    "torus_3_8": (fg.examples.torus_knot_group(3, 8), None),
    "hopf": (fg.Presentation.parse("<x, y | [x, y]>"), [0, 1]),
    "unlink2": (fg.examples.free_group(2), [0, 1]),
}


@pytest.fixture(scope="module")
def knot_invariants(shared_data):
    return json.loads((shared_data / "knots" / "invariants.json").read_text())["curves"]


def test_groups_json_abelian_invariants(groups_json):
    for entry in groups_json:
        P = fg.Presentation.from_dict(entry)
        assert Counter(abelian_invariants(P)) == Counter(entry["abelian_invariants"]), entry["id"]


@pytest.mark.parametrize("name", fg.examples.names())
def test_catalogue_abelian_invariants(name):
    ex = fg.examples.get(name)
    assert Counter(abelian_invariants(ex.presentation)) == Counter(ex.facts["abelian_invariants"])


def test_conventions():
    assert abelian_invariants(fg.Presentation.parse("<a, b | a^2, [a, b]>")) == (2, 0)
    assert abelian_invariants(fg.Presentation.parse("<a | a^12>")) == (3, 4)
    assert abelian_invariants(fg.Presentation.parse("<a | a^12>"), primary=False) == (12,)
    assert abelian_invariants(fg.Presentation.parse("<a | a>")) == ()
    assert abelian_invariants(fg.Presentation.parse("<>")) == ()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.lists(st.integers(-6, 6), min_size=3, max_size=3), min_size=1, max_size=4))
def test_smith_normal_form_against_sympy(rows):
    from sympy.matrices.normalforms import invariant_factors
    expected = [abs(int(d)) for d in invariant_factors(sympy.Matrix(rows)) if d != 0]
    assert smith_normal_form(rows) == expected


@pytest.mark.parametrize("curve", sorted(KNOT_GROUPS))
def test_alexander_polynomials(curve, knot_invariants):
    P, meridians = KNOT_GROUPS[curve]
    data = knot_invariants[curve]
    got = alexander_polynomial(P, meridians=meridians)
    assert sympy.expand(got - sympy.sympify(data["alexander_polynomial"], {"t": t})) == 0
    if data["alexander_multivariable"] is not None:
        multi = alexander_polynomial(P, meridians=meridians, multivariable=True)
        assert sympy.expand(multi - sympy.sympify(data["alexander_multivariable"])) == 0


def test_alexander_trefoil_both_presentations_and_figure_eight():
    for name in ("trefoil", "trefoil_torus", "B3"):
        assert alexander_polynomial(fg.examples.get(name).presentation) == t ** 2 - t + 1
    assert alexander_polynomial(fg.examples.get("figure_eight").presentation) == t**2 - 3*t + 1
    assert alexander_polynomial(two_bridge_knot(5, 3)) == t ** 2 - 3 * t + 1
    # without simplifying first: same answer from the 4-generator Wirtinger presentation
    P = fg.examples.get("figure_eight").presentation
    assert alexander_polynomial(P, simplify=False) == t ** 2 - 3 * t + 1


def test_alexander_needs_rank_one_or_meridians():
    with pytest.raises(fg.FPGroupsError, match="free rank 2"):
        alexander_polynomial(fg.examples.get("Z2").presentation)
    with pytest.raises(fg.InvalidPresentationError, match="3 meridian labels"):
        alexander_polynomial(fg.examples.get("Z2").presentation, meridians=[0, 1, 1])


@pytest.mark.parametrize("curve", sorted(KNOT_GROUPS))
@pytest.mark.parametrize("group", ["S3", "S4", "A5"])
def test_homomorphism_counts(curve, group, knot_invariants):
    P, _ = KNOT_GROUPS[curve]
    expected = knot_invariants[curve]["homomorphisms"][group]
    got = count_homomorphisms(P, group)
    assert (got.homs, got.epis, got.homs_up_to_conjugacy, got.epis_up_to_conjugacy) == \
        (expected["homs"], expected["epis"], expected["homs_up_to_conjugacy"],
         expected["epis_up_to_conjugacy"])


def test_homomorphism_counts_closed_forms():
    S3 = permutation_group("S3")
    assert len(S3) == 6 and len(permutation_group("A5")) == 60
    assert count_homomorphisms(fg.examples.free_group(3), "S3").homs == 6 ** 3
    # Hom(Z^2, G) = commuting pairs = |G| * (number of conjugacy classes)
    assert count_homomorphisms(fg.examples.get("Z2").presentation, "S4").homs == 24 * 5
    # a generating set instead of a name; S3 onto itself: |Aut(S3)| = 6 epimorphisms
    gens = [(1, 0, 2), (1, 2, 0)]
    assert count_homomorphisms(fg.examples.get("S3").presentation, gens).epis == 6
    with pytest.raises(fg.FPGroupsError, match="unknown group"):
        count_homomorphisms(fg.examples.free_group(1), "Q8")


def test_counts_tell_groups_apart():
    counts = {n: count_homomorphisms(fg.examples.get(n).presentation, "S3")
              for n in ("trefoil", "figure_eight", "ZxF2", "robots3")}
    assert counts["trefoil"] != counts["figure_eight"]
    assert counts["robots3"] == counts["ZxF2"]


KNOTS = ["trefoil", "figure_eight", "B3", "BS12", "trefoil_torus"]


@settings(max_examples=15, deadline=None)
@given(st.data())
def test_invariants_unchanged_by_tietze_moves(data):
    name = data.draw(st.sampled_from(KNOTS + ["robots3", "klein_bottle", "Q8", "S3"]))
    P = fg.examples.get(name).presentation
    Q, iso = random_chain(data, P, data.draw(st.integers(1, 5)))
    assert abelian_invariants(Q) == abelian_invariants(P)
    assert count_homomorphisms(Q, "S3") == count_homomorphisms(P, "S3")
    if name in KNOTS:
        assert alexander_polynomial(Q) == alexander_polynomial(P)
        assert alexander_polynomial(fg.simplify(Q)[0]) == alexander_polynomial(P)


def test_invariants_command(capsys):
    from fpgroups.cli import main
    assert main(["invariants", "<x, y | x y x = y x y>", "--groups", "S3"]) == 0
    out = capsys.readouterr().out
    assert "t**2 - t + 1" in out and "12 (onto 6)" in out
    assert main(["invariants", "--json", "<x, y | [x, y]>", "--meridians", "0,1",
                 "--groups", ""]) == 0
    assert '"alexander": "t - 1"' in capsys.readouterr().out


# -- the Alexander polynomial is an invariant of the group ---------------------------------
def test_alexander_polynomial_does_not_depend_on_the_orientation_of_t():
    # found by hypothesis in test_invariants_unchanged_by_tietze_moves: inverting b in
    # BS(1,2) changed 2t - 1 into t - 2 (Delta(t) against Delta(1/t))
    from fpgroups import tietze
    t = __import__("sympy").Symbol("t")
    P = fg.Presentation.parse("<a, b | b^-1 a b a^-2>")
    Q, _ = tietze.relabel(P, [1, 2], [1, -1])
    assert fg.alexander_polynomial(P) == fg.alexander_polynomial(Q) == t - 2
    assert fg.alexander_polynomial(fg.examples.get("trefoil").presentation) == t**2 - t + 1


# -- budgets (issue 13.10) -------------------------------------------------------------------
def test_count_homomorphisms_keeps_its_budget_and_memory():
    """F8 -> A5 kept every homomorphism in a list: 3 GB in 25 s."""
    import time
    import tracemalloc
    F8 = fg.Presentation.free(8)
    tracemalloc.start()
    start = time.perf_counter()
    with pytest.raises(fg.BudgetExceededError, match="max_seconds=1"):
        fg.count_homomorphisms(F8, "A5", max_seconds=1.0)
    elapsed = time.perf_counter() - start
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert elapsed <= 1.1 * 1.0 + 0.2
    assert peak < 20_000_000


def test_count_homomorphisms_by_classes_agrees_with_brute_force():
    """Counting one homomorphism per conjugacy class of the first image changes nothing."""
    import itertools

    from fpgroups.invariants.quotients import permutation_group
    for name, G in (("robots3", "S3"), ("trefoil", "S4"), ("klein_bottle", "A4")):
        P = fg.examples.get(name).presentation
        elems = permutation_group(G)
        inverse = {p: tuple(sorted(range(len(p)), key=p.__getitem__)) for p in elems}

        identity = tuple(range(len(elems[0])))

        def image(w, assign, inverse=inverse, identity=identity):
            acc = identity
            for x in w:
                p = assign[x - 1] if x > 0 else inverse[assign[-x - 1]]
                acc = tuple(p[i] for i in acc)
            return acc
        homs = [h for h in itertools.product(elems, repeat=P.n_generators)
                if all(image(r, h) == identity for r in P.relators)]
        orbits = {min(tuple(tuple(g[p[inverse[g][i]]] for i in range(len(g))) for p in h)
                      for g in elems) for h in homs}
        count = fg.count_homomorphisms(P, G, simplify=False)
        assert (count.homs, count.homs_up_to_conjugacy) == (len(homs), len(orbits))


def test_abelian_invariants_and_alexander_keep_their_budgets():
    """abelian_invariants on 200 generators took 64 s; alexander simplified before H1."""
    import random
    import time
    rng = random.Random(0)
    g = 200
    letters = [s * i for i in range(1, g + 1) for s in (1, -1)]
    rels = [fg.Word([rng.choice(letters) for _ in range(rng.randint(20, 40))]) for _ in range(g)]
    P = fg.Presentation([f"x{i}" for i in range(g)], rels)
    start = time.perf_counter()
    with pytest.raises(fg.BudgetExceededError, match="200 generators"):
        fg.abelian_invariants(P, max_seconds=0.5)
    assert time.perf_counter() - start <= 1.1 * 0.5 + 0.2
    Z2 = fg.examples.get("Z2").presentation
    with pytest.raises(fg.InvalidArgumentError, match="free rank 2"):
        fg.alexander_polynomial(Z2, max_seconds=0.5)
    start = time.perf_counter()
    with pytest.raises(fg.BudgetExceededError):
        fg.alexander_polynomial(P, max_seconds=0.5)     # H1 itself is out of budget
    assert time.perf_counter() - start <= 1.1 * 0.5 + 0.2
    assert fg.abelian_invariants(fg.examples.get("klein_bottle").presentation,
                                 max_seconds=1.0) == (2, 0)
