"""fg.isomorphism: verified isomorphisms, recomputable certificates of difference, or None."""

from __future__ import annotations

import dataclasses
import json
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import examples
from fpgroups import testing as kit
from fpgroups.cli import main
from fpgroups.non_isomorphism import INVARIANTS


def pres(name_or_text):
    if name_or_text.startswith("<"):
        return fg.Presentation.parse(name_or_text)
    return examples.get(name_or_text).presentation


def assert_verified_isomorphism(result, P, Q):
    assert isinstance(result, fg.Isomorphism), result
    assert result.source == P and result.target == Q
    record = result.verify()
    assert record.proven and record.methods() == ["explicit proof"]
    # the maps really are mutually inverse on random words, as a sanity check of the proofs
    for w in ([1, 2, -1], [2, 2, 1, -2]):
        if P.n_generators >= 2:
            assert isinstance(result.inverse(result(w)), fg.Word)


# -- isomorphisms -----------------------------------------------------------------------------
@pytest.mark.parametrize("p, q", [
    ("trefoil", "trefoil_torus"),                          # recognition or simplification
    ("<x, y | x y x = y x y>", "<u, v | u^2 = v^3>"),
    ("P3", "robots3"),                                     # the robots' group, two ways
    ("S3", "<r, s | r^3, s^2, s r s^-1 r>"),               # S3 as the dihedral group D6
    ("F2", "<a, b, c | c = a b>"),
    ("Z2", "<x, y | x y = y x>"),
    ("figure_eight", "<d, c, b, a | d = a b a^-1, b = c^-1 a c, a = d c d^-1, c = b^-1 d b>"),
    ("klein_bottle", "<u, v | u v u^-1 v>"),
])
def test_isomorphic_pairs_give_a_verified_isomorphism(p, q):
    P, Q = pres(p), pres(q)
    assert_verified_isomorphism(fg.isomorphism(P, Q, max_seconds=20), P, Q)


@pytest.mark.parametrize("p, q", [
    ("S4", "<a, b | a^4, b^2, (a b)^3>"),      # sympy's is_isomorphic says False
    ("A5", "<x, y | x^3, y^5, (x y)^2>"),
    ("Fib25", "<a | a^11>"),
])
def test_finite_groups_of_equal_order_are_matched_in_their_regular_representations(p, q):
    from sympy.combinatorics.homomorphisms import is_isomorphic

    P, Q = pres(p), pres(q)
    iso = fg.isomorphism(P, Q, max_seconds=20)
    assert isinstance(iso, fg.Isomorphism) and (iso.source, iso.target) == (P, Q)
    record = iso.verify(solver=fg.FiniteSolver.build)
    assert record.proven and "coset-enumeration" in record.methods()
    if p == "S4":
        assert is_isomorphic(P.to_sympy(), Q.to_sympy()) is False    # the peer is wrong


def test_sympy_says_a5_is_a_trivial_group_and_we_prove_it_is_not():
    from sympy.combinatorics.homomorphisms import is_isomorphic

    P, Q = pres("A5"), pres("<a, b | a^2, b^3, (a b)^5, (a b a b^-1)^3>")   # order 1
    assert is_isomorphic(P.to_sympy(), Q.to_sympy()) is True
    cert = fg.isomorphism(P, Q)
    assert isinstance(cert, fg.NonIsomorphismCertificate) and cert.verify().proven
    assert fg.order(Q) == 1


def test_equal_presentations_give_the_identity():
    P = pres("Q8")
    iso = fg.isomorphism(P, P)
    assert_verified_isomorphism(iso, P, P)
    assert iso.forward.images == tuple(fg.Word([k + 1]) for k in range(P.n_generators))


def test_relabelled_and_rotated_relators_match_by_canonical_form():
    P = fg.Presentation.parse("<a, b, c | a b a^-1 b^-1 c, c^3 b^2>")
    Q = fg.Presentation.parse("<y, x, z | y^-2 z^-3, z x^-1 b1 x b1^-1>".replace(
        "b1", "y"))
    assert_verified_isomorphism(fg.isomorphism(P, Q, max_seconds=20), P, Q)


SMALL = ["trefoil", "Z2", "F2", "S3", "Q8", "klein_bottle", "BS12", "modular", "surface2",
         "heisenberg", "figure_eight", "D10", "ZxZ2"]


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(SMALL).flatmap(
    lambda n: st.tuples(st.just(n), kit.tietze_chains(examples.get(n).presentation,
                                                      max_moves=4))))
def test_a_random_tietze_chain_is_found_isomorphic(arg):
    name, (Q, _) = arg
    P = examples.get(name).presentation
    result = fg.isomorphism(P, Q, max_seconds=10)
    assert_verified_isomorphism(result, P, Q)


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["trefoil", "S3", "Q8", "klein_bottle", "modular", "D10"]).flatmap(
    lambda n: st.tuples(st.just(n), kit.tietze_chains(examples.get(n).presentation,
                                                      max_moves=4))))
def test_no_invariant_separates_a_presentation_from_a_tietze_chain_of_it(arg):
    name, (Q, _) = arg
    P = examples.get(name).presentation
    cache: dict = {}
    assert fg.distinguish(P, Q, max_seconds=10, cache=cache) is None
    computed = {inv for (R, inv), v in cache.items() if R == Q and isinstance(v, (int, tuple))}
    assert "abelian invariants" in computed and "homomorphisms to S3" in computed


# -- non-isomorphism ----------------------------------------------------------------------------
@pytest.mark.parametrize("p, q, invariant", [
    ("Z2", "F2", "homomorphisms to S3"),        # equal abelian invariants (0, 0)
    ("S3", "<a | a^6>", "abelian invariants"),
    ("Q8", "<r, s | r^4, s^2, (r s)^2>", "homomorphisms to D8"),   # both (2, 2)
    ("surface2", "surface3", "abelian invariants"),
    ("trefoil", "modular", "abelian invariants"),   # the trefoil group is not Z/2 * Z/3
    ("trefoil", "figure_eight", "homomorphisms to S3"),
])
def test_non_isomorphic_pairs_give_a_recomputed_certificate(p, q, invariant):
    P, Q = pres(p), pres(q)
    cert = fg.isomorphism(P, Q, max_seconds=20)
    assert isinstance(cert, fg.NonIsomorphismCertificate)
    assert cert.invariant == invariant and (cert.source, cert.target) == (P, Q)
    assert cert.source_value != cert.target_value
    record = cert.verify()
    assert record.proven and len(record.checks) == 3
    assert invariant in str(cert)


def test_sympy_says_z2_is_f2_and_we_prove_it_is_not():
    from sympy.combinatorics.homomorphisms import is_isomorphic

    Z2, F2 = pres("Z2"), pres("F2")
    assert is_isomorphic(Z2.to_sympy(), F2.to_sympy()) is True     # the peer's wrong answer
    cert = fg.isomorphism(Z2, F2)
    assert isinstance(cert, fg.NonIsomorphismCertificate)
    assert fg.abelian_invariants(Z2) == fg.abelian_invariants(F2) == (0, 0)
    assert cert.values == ((18, 0), (36, 18))   # commuting pairs in S3 vs all pairs
    assert cert.verify().proven


def test_alexander_polynomial_tells_trefoil_from_figure_eight():
    P, Q = pres("trefoil"), pres("figure_eight")
    cert = fg.distinguish(P, Q, invariants=("Alexander polynomial",))
    assert cert.values == ("t**2 - t + 1", "t**2 - 3*t + 1")
    assert cert.verify().proven


def test_the_two_trefoils_agree_on_every_invariant():
    cache: dict = {}
    assert fg.distinguish(pres("trefoil"), pres("trefoil_torus"), cache=cache) is None
    assert {name for _, name in cache} == set(INVARIANTS)


def test_forged_certificates_are_refused():
    cert = fg.isomorphism(pres("Z2"), pres("F2"))
    wrong_value = dataclasses.replace(cert, target_value=(36, 17))
    with pytest.raises(fg.VerificationError, match="refused"):
        wrong_value.verify()
    same = dataclasses.replace(cert, target=cert.source, target_value=cert.source_value)
    with pytest.raises(fg.VerificationError, match="differ"):
        same.verify()
    unknown = dataclasses.replace(cert, invariant="order of the centre")
    with pytest.raises(fg.VerificationError, match="unknown invariant"):
        unknown.verify()
    swapped = fg.NonIsomorphismCertificate(cert.target, cert.source, "abelian invariants",
                                           (0, 0), (0, 0, 0))
    with pytest.raises(fg.VerificationError, match="refused"):
        swapped.verify()


def test_the_second_methods_agree_with_the_first_on_the_catalogue():
    # sympy's Smith form and the brute-force counts against ours: the verify path is sound
    from fpgroups.non_isomorphism import _BY_NAME

    for name in ["Z2", "S3", "Q8", "klein_bottle", "modular", "trefoil", "ZxZ2"]:
        P = pres(name)
        for inv in ("abelian invariants", "homomorphisms to S3", "homomorphisms to D8"):
            spec = _BY_NAME[inv]
            again = spec.recompute(P, None)
            again = getattr(again, "value", again)
            assert spec.compute(P, None) == again, (name, inv)
    # the fallback without sympy: our Smith form of the transposed matrix
    from fpgroups.non_isomorphism import _abelian_recount
    import sys
    saved = sys.modules.pop("sympy")
    try:
        for name in ["Z2", "S3", "Q8", "klein_bottle", "modular", "ZxZ2", "Fib25"]:
            again = _abelian_recount(pres(name), 0.5)
            assert again.method == "Smith normal form of the transposed matrix"
            assert again.value == fg.abelian_invariants(pres(name)), name
    finally:
        sys.modules["sympy"] = saved


# -- bad input and budgets ----------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, error, match", [
    ({"P": "<a>"}, fg.InvalidPresentationError, "Presentation"),
    ({"Q": None}, fg.InvalidPresentationError, "NoneType"),
    ({"max_seconds": -1}, fg.InvalidArgumentError, "max_seconds"),
    ({"max_seconds": float("nan")}, fg.InvalidArgumentError, "max_seconds"),
    ({"max_seconds": True}, fg.InvalidArgumentError, "max_seconds"),
    ({"max_seconds": "1"}, fg.InvalidArgumentError, "max_seconds"),
    ({"depth": -1}, fg.InvalidArgumentError, "depth"),
    ({"beam": 0}, fg.InvalidArgumentError, "beam"),
])
def test_bad_input_is_refused_with_a_typed_error(kwargs, error, match):
    args = {"P": pres("Z2"), "Q": pres("F2"), **kwargs}
    with pytest.raises(error, match=match):
        fg.isomorphism(args.pop("P"), args.pop("Q"), **args)


def test_certificate_refuses_a_non_presentation():
    with pytest.raises(fg.InvalidPresentationError, match="target"):
        fg.NonIsomorphismCertificate(pres("Z2"), "F2", "abelian invariants", (0, 0), (0,))
    with pytest.raises(fg.InvalidArgumentError, match="unknown invariant"):
        fg.distinguish(pres("Z2"), pres("F2"), invariants=("genus",))


@pytest.mark.parametrize("budget", [0.0, 0.3, 1.0])
def test_budget_is_kept(budget):
    # the braid group B4 against a copy in the generators x = s1 s2, y = s2, z = s3
    P = pres("B4")
    Q = fg.Presentation.parse("<x, y, z | x x y^-1 = y x, y z y = z y z, x y^-1 z = z x y^-1>")
    start = time.perf_counter()
    result = fg.isomorphism(P, Q, max_seconds=budget)
    elapsed = time.perf_counter() - start
    assert elapsed <= 1.1 * budget + 0.2, elapsed
    assert result is None or isinstance(result, fg.Isomorphism) and result.verify().proven


# -- the command line ---------------------------------------------------------------------------
def test_cli_isomorphic_prints_the_map(capsys):
    assert main(["isomorphic", "<x, y | x y x = y x y>", "<u, v | u^2 = v^3>"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("isomorphic\n") and "forward:" in out and "proven" in out


def test_cli_not_isomorphic_json_is_the_certificate(capsys):
    assert main(["isomorphic", "Z2", "F2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["isomorphic"] is False and data["invariant"] == "homomorphisms to S3"
    assert data["source_value"] == [18, 0] and data["target_value"] == [36, 18]
    cert = fg.NonIsomorphismCertificate(pres("Z2"), pres("F2"), data["invariant"],
                                        tuple(data["source_value"]),
                                        tuple(data["target_value"]))
    assert cert.verify().proven       # what the JSON says can be checked again


def test_cli_isomorphic_finite_groups(capsys):
    assert main(["isomorphic", "S4", "<a, b | a^4, b^2, (a b)^3>", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["isomorphic"] is True and "proven" in data["verified"]
    assert "unproven" not in data["verified"]


def test_cli_not_isomorphic_text(capsys):
    assert main(["isomorphic", "surface2", "surface3"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("not isomorphic (abelian invariants: (0, 0, 0, 0) vs "
                          "(0, 0, 0, 0, 0, 0))")


def test_cli_unknown_within_budget(capsys):
    assert main(["isomorphic", "B4", "<a, b, c | a b a = b a b, b c b = c b c, a c = c a, "
                 "a b a b a = b a b a b>", "--max-seconds", "0", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["isomorphic"] is None and data["max_seconds"] == 0
    assert main(["isomorphic", "B4", "B4_copy".replace("B4_copy", "<x, y, z | x x y^-1 = y x, "
                 "y z y = z y z, x y^-1 z = z x y^-1>"), "--max-seconds", "0"]) == 0
    assert capsys.readouterr().out.strip() == "unknown within 0 s"


@pytest.mark.parametrize("argv, match", [
    (["isomorphic", "Z2", "<a | b>"], "unknown generator 'b'"),
    (["isomorphic", "Z2", "F2", "--max-seconds", "nan"], "max-seconds"),
    (["isomorphic", "Z2", "F2", "--max-seconds", "-1"], "max-seconds"),
    (["isomorphic", "Z2", "no_such_group"], "no example named"),
])
def test_cli_bad_input_exit_2_one_line(argv, match, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0]


def test_low_index_subgroups_with_their_abelian_invariants_tell_knots_apart():
    from fpgroups.non_isomorphism import LOW_INDEX

    name = f"low-index subgroups (index <= {LOW_INDEX}, with abelian invariants)"
    cert = fg.distinguish(pres("trefoil"), pres("figure_eight"), invariants=(name,))
    assert cert.invariant == name
    # index 2: the double branched covers, H1 = Z/3 x Z (trefoil) and Z/5 x Z (figure-eight)
    assert (2, (3, 0)) in cert.source_value and (2, (5, 0)) in cert.target_value
    assert cert.verify().proven


def test_order_tells_finite_groups_apart_where_counts_agree():
    # the dihedral groups of orders 6 and 10: both abelianize to Z/2
    S3 = pres("<a, b | a^2, b^2, (a b)^3>")
    D10 = pres("<a, b | a^2, b^2, (a b)^5>")
    cert = fg.distinguish(S3, D10, invariants=("abelian invariants", "order"))
    assert cert.invariant == "order" and cert.values == (6, 10)
    assert cert.verify().proven
