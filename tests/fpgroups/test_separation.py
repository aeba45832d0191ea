"""Separation certificates (issue 14.1): quotients that prove two words different.

Certificates are re-checked by their own evaluation and by an independent one here;
forged certificates are refused; the issue's motivating facts (meridians and commutators
of knot and link groups proven nontrivial); and, on groups with complete solvers, a
separated pair is never equal (hypothesis)."""

from __future__ import annotations

import dataclasses
import json
import pickle
import warnings

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.cli import main
from fpgroups.invariants.separation import SOURCES, QuotientFamily, quotient_family

from test_invariants import two_bridge_knot


def two_bridge_link(p: int, q: int) -> fg.Presentation:
    """Schubert's presentation <a, b | a w = w a> of the two-bridge link b(p, q), p even."""
    eps = [(-1) ** ((i * q) // p) for i in range(1, p)]
    w = fg.Word([(2 if i % 2 == 0 else 1) * e for i, e in enumerate(eps)])
    a = fg.Word([1])
    return fg.Presentation(["a", "b"], [a * w * a.inverse() * w.inverse()], name=f"b({p},{q})")


#: the complements of the issue (Rolfsen's tables: 5_2 = b(7, 3), 6_1 = b(9, 7), the
#: Whitehead link b(8, 3); Milnor's presentation of the Borromean rings' group)
GROUPS = {
    "4_1": fg.examples.get("figure_eight").presentation,
    "5_2": two_bridge_knot(7, 3),
    "6_1": two_bridge_knot(9, 7),
    "whitehead": two_bridge_link(8, 3),
    "borromean": fg.Presentation.parse("<x, y, z | [x, [y^-1, z]], [y, [z^-1, x]]>"),
}


def _solver(P):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
        return fg.word_problem(P, budget=0.3, cache=False)


def _independent_image(cert: fg.SeparatingQuotient, w: fg.Word):
    """Evaluate ``w`` under the certificate's map: permutations composed as functions."""
    if cert.kind == "abelian":
        sums = [0] * len(cert.moduli)
        for g, e in enumerate(w.exponent_sums(cert.presentation.n_generators)):
            sums = [s + e * c for s, c in zip(sums, cert.images[g], strict=True)]
        return tuple(s % m if m else s for s, m in zip(sums, cert.moduli, strict=True))
    perm = list(range(len(cert.images[0])))
    for x in w.letters:
        img = cert.images[abs(x) - 1]
        inv = [0] * len(img)
        for i, j in enumerate(img):
            inv[j] = i
        step = img if x > 0 else inv
        perm = [step[p] for p in perm]
    return tuple(perm)


def _check_independently(cert: fg.SeparatingQuotient) -> None:
    P = cert.presentation
    zero = (0,) * len(cert.moduli) if cert.kind == "abelian" else \
        tuple(range(len(cert.images[0])))
    assert all(_independent_image(cert, r) == zero for r in P.relators)
    assert _independent_image(cert, cert.u) == cert.u_image
    assert _independent_image(cert, cert.v) == cert.v_image
    assert cert.u_image != cert.v_image


# -- the motivating facts ----------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(GROUPS))
def test_meridians_and_commutators_of_knot_and_link_groups_are_proven_nontrivial(name):
    P = GROUPS[name]
    s = _solver(P)
    assert s.complete is not True        # no complete solver: separation must do it
    a, b = P.generators[:2]
    for word in (a, f"{a}^-1", f"[{a}, {b}]", f"{a} {b} {a}^-1"):
        decision = s.decide(word)
        assert decision.value is False and decision.by == "separation", (name, word)
        assert decision.certificate.verify()
        _check_independently(decision.certificate)
    assert s.decide(a).certificate.kind == "abelian"
    assert s.decide(f"[{a}, {b}]").certificate.kind == "permutation"


def test_the_two_bridge_presentations_are_the_knots_of_the_issue():
    t = fg.alexander_polynomial(GROUPS["5_2"]).free_symbols.pop()
    assert fg.alexander_polynomial(GROUPS["5_2"]).equals(2 * t**2 - 3 * t + 2)
    assert fg.alexander_polynomial(GROUPS["6_1"]).equals(2 * t**2 - 5 * t + 2)
    for name in ("whitehead", "borromean"):
        assert fg.abelian_invariants(GROUPS[name]) == (0,) * GROUPS[name].n_generators
    # the Whitehead link has linking number 0: b's exponent sum in the relator's w
    w = GROUPS["whitehead"].relators[0]
    assert w.exponent_sums(2) == (0, 0)


def test_equal_words_are_never_separated_and_trivial_words_get_none_or_true():
    P = GROUPS["4_1"]
    r = P.relators[0]
    assert fg.separate(P, r.conjugate(P.word("a b")), "") is None
    assert fg.separate(P, "a b", "a b") is None
    assert _solver(P).decide(r.conjugate(P.word("c"))).value is True


# -- certificates check themselves, forged ones are refused ---------------------------------
def _certificates():
    P = GROUPS["4_1"]
    return [fg.separate(P, "a"), fg.separate(P, "a b", "b a"),
            fg.separate(fg.Presentation.parse("<a, b | a^2, b^6>"), "b^3", "a")]


def test_certificates_verify_and_agree_with_an_independent_evaluation():
    for cert in _certificates():
        assert cert is not None and cert.verify() is True
        _check_independently(cert)
        assert cert.describe().startswith("separated by")
        data = json.loads(json.dumps(cert.to_dict()))
        assert data["images"] == {g: list(i) for g, i in zip(cert.presentation.generators,
                                                             cert.images, strict=True)}
        assert pickle.loads(pickle.dumps(cert)) == cert


def _forgeries(cert):
    images = [list(i) for i in cert.images]
    if cert.kind == "abelian":
        images[0][0] += 1                      # a generator sent elsewhere
    else:
        images[0][0], images[0][1] = images[0][1], images[0][0]
    yield dataclasses.replace(cert, images=tuple(tuple(i) for i in images))
    yield dataclasses.replace(cert, u_image=cert.v_image)          # nothing separated
    yield dataclasses.replace(cert, v=cert.u)                      # wrong image of v
    yield dataclasses.replace(cert, images=cert.images[:-1])       # an image missing
    yield dataclasses.replace(cert, kind="magic")
    if cert.kind == "permutation":
        yield dataclasses.replace(cert, images=((0,) * len(cert.images[0]),) + cert.images[1:])


def test_forged_certificates_are_refused():
    for cert in _certificates():
        for forged in _forgeries(cert):
            with pytest.raises(fg.VerificationError):
                forged.verify()


# -- the abelianization map ------------------------------------------------------------------
@pytest.mark.parametrize("name", fg.examples.names())
def test_abelianization_map_kills_relators_and_has_the_invariant_factors(name):
    P = fg.examples.get(name).presentation
    moduli, images = fg.abelianization_map(P)
    assert list(moduli) == sorted(m for m in moduli if m) + [0] * moduli.count(0)
    assert fg.abelian_invariants(P, primary=False) == tuple(moduli)
    for r in P.relators:
        sums = [sum(e * images[g][i] for g, e in enumerate(r.exponent_sums(P.n_generators)))
                for i in range(len(moduli))]
        assert all((s % m if m else s) == 0 for s, m in zip(sums, moduli, strict=True))


@given(st.lists(st.integers(-6, 6), min_size=2, max_size=2), st.integers(-4, 4),
       st.integers(-4, 4))
@settings(max_examples=40)
def test_abelianization_separates_exactly_where_exponent_sums_differ_modulo_relators(r, x, y):
    # <a, b | a^r0 b^r1, a^6>: a^x b^y is trivial in H1 iff (x, y) is in the relators' span
    P = fg.Presentation.parse(f"<a, b | a^{r[0]} b^{r[1]}, a^6>")
    w = P.word(f"a^{x} b^{y}")
    in_span = any((x - k * r[0]) % 6 == 0 and y == k * r[1]
                  for k in range(-30, 31)) if r[1] else (y == 0 and any(
                      (x - k * r[0]) % 6 == 0 for k in range(6)))
    cert = fg.separate(P, w, "", max_nodes=1)   # the abelianization only (plus a few nodes)
    if in_span:
        assert cert is None or cert.kind != "abelian"
    else:
        assert cert is not None and cert.kind == "abelian" and cert.verify()


# -- cross-check against complete solvers (hypothesis) -------------------------------------
_COMPLETE = {"trefoil": fg.examples.get("trefoil").presentation,
             "ZxF2": fg.examples.get("ZxF2").presentation}


@given(st.sampled_from(sorted(_COMPLETE)), st.data())
@settings(max_examples=60)
def test_a_separated_pair_is_never_equal_by_a_complete_solver(name, data):
    P = _COMPLETE[name]
    n = P.n_generators
    letter = st.integers(1, n).flatmap(lambda g: st.sampled_from([g, -g]))
    u = fg.Word(data.draw(st.lists(letter, max_size=8)))
    v = fg.Word(data.draw(st.lists(letter, max_size=8)))
    if data.draw(st.booleans()):      # half the pairs equal: v = u times a conjugated relator
        v = u * P.relators[0].conjugate(fg.Word(data.draw(st.lists(letter, max_size=3))))
    solver = fg.word_problem(P)
    assert solver.complete is True
    cert = fg.separate(P, u, v, max_nodes=2_000)
    if cert is not None:
        assert cert.verify() and solver.equal(u, v) is False
    if solver.equal(u, v) is True:
        assert cert is None


# -- the search, the family, the budget ------------------------------------------------------
def test_family_is_cached_resumable_and_bounded():
    P = fg.Presentation.parse("<a, b | a b a = b a b>")    # a fresh presentation
    fam = quotient_family(P)
    assert isinstance(fam, QuotientFamily) and quotient_family(P) is fam
    fam.extend(max_nodes=64)
    first = fam.nodes
    fam.extend(max_nodes=64)
    assert fam.nodes > first                               # resumed, not restarted
    fam.extend(max_nodes=None)
    assert fam.exhausted and fam.nodes <= fg.invariants.separation.MAX_FAMILY_NODES
    names = [name for name, _ in fam.members]
    kinds = ["PSL" if n.startswith("PSL") else "coset action" for n in names]
    assert kinds == sorted(kinds, key=lambda k: k == "PSL")   # the cheapest source first
    assert SOURCES[0] == "index<=7"
    for name, images in fam.members:                       # not abelian; transitive in S_n
        assert any(p[q[i]] != q[p[i]] for p in images for q in images for i in range(len(p)))
        orbit = {0} | {p[0] for p in images}
        while len(orbit) < len(images[0]) and name.startswith("S"):
            grown = orbit | {p[i] for p in images for i in orbit}
            assert grown != orbit, name
            orbit = grown
    # B3 maps onto S3 (a -> (0 1), b -> (1 2)) and onto PSL(2, p) (through PSL(2, Z))
    assert {"S3", "PSL(2,7)", "PSL(2,11)", "PSL(2,13)"} <= set(names)
    cert = fg.separate(P, "a b", "b a")
    assert cert is not None and cert.verify()


def test_psl2_quotients_are_named_and_check():
    P = fg.examples.get("trefoil").presentation
    fam = quotient_family(P)
    fam.extend(max_nodes=None)
    said: dict[str, set[str]] = {}
    for i, (name, _) in enumerate(fam.members):
        if name.startswith("PSL"):
            cert = fam._member_certificate(i, P.word("x y"), P.word("y x"))
            if cert is not None and cert.verify():
                said.setdefault(name, set()).add(cert.describe())
    for p in (7, 11, 13):     # the trefoil maps onto PSL(2, Z), hence onto every PSL(2, p)
        assert f"separated by a homomorphism onto PSL(2,{p})" in said[f"PSL(2,{p})"]


def test_a_cyclic_group_has_only_its_abelianization():
    P = fg.Presentation.parse("<a, b | a b^-1, a^5>")
    assert fg.separate(P, "a", "a^2").kind == "abelian"
    assert fg.separate(P, "a", "b") is None
    assert quotient_family(P).exhausted and not quotient_family(P).members


def test_separate_refuses_bad_input_with_typed_errors():
    P = GROUPS["4_1"]
    with pytest.raises(fg.UnknownGeneratorError):
        fg.separate(P, "q")
    for bad in (-1, 0, float("nan"), True, "1"):
        with pytest.raises(fg.InvalidArgumentError, match="max_seconds"):
            fg.separate(P, "a", max_seconds=bad)
        with pytest.raises(fg.InvalidArgumentError, match="max_nodes"):
            fg.separate(P, "a", max_nodes=bad)
    with pytest.raises(fg.InvalidPresentationError):
        fg.separate("<a | a^2>", "a")


# -- the solver contract and the front door -------------------------------------------------
def test_complete_solvers_decide_by_themselves_and_incomplete_ones_get_the_oracle():
    s = fg.word_problem(fg.examples.get("trefoil").presentation)
    assert s.complete is True and s.separation is None
    d = s.decide("x y", "y x")
    assert d.value is False and d.by == s.method and s.decided("x y", "y x")
    assert s.decide("x y x", "y x y").value is True
    assert "equal normal forms" in s.decide("x y x", "y x y").certificate
    incomplete = _solver(GROUPS["4_1"])
    assert isinstance(incomplete.separation, fg.Separator)
    with pytest.raises(AttributeError, match="frozen"):
        incomplete.with_separation(None)
    clone = pickle.loads(pickle.dumps(incomplete))
    assert clone.decide("a").value is False


def test_true_from_dehn_carries_an_explicit_proof_that_checks():
    P = GROUPS["4_1"]
    s = _solver(P)
    u = P.word("a b") * P.relators[1].conjugate(P.word("c")) * P.word("d")
    d = s.decide(u, "a b d")
    assert d.value is True and d.by == "dehn"
    d.certificate.check()                               # raises unless the proof is right
    assert d.certificate.input == u * P.word("a b d").inverse()
    assert "explicit proof" in d.describe()
    assert s.equal(u, "a b d") is True                  # the same answer, without the proof


def test_decision_describes_itself():
    s = _solver(GROUPS["4_1"])
    assert s.decide("a").describe() == "False (separated by the abelianization Z)"
    assert s.decide("a b", "b a").describe().startswith("False (separated by a homomorphism")
    assert fg.Decision(None).describe().startswith("None")


# -- the command line --------------------------------------------------------------------------
def test_cli_equal_prints_the_kind_of_certificate(capsys):
    assert main(["equal", "figure_eight", "a b", "b a"]) == 0
    assert capsys.readouterr().out.startswith("False (separated by a homomorphism")
    assert main(["equal", "trefoil", "x y x", "y x y"]) == 0
    assert capsys.readouterr().out.startswith("True")
    assert main(["equal", "figure_eight", "d a b^-1 a^-1 b", "b", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["value"] is True and data["certificate"]["kind"] == "proof of equality"
    assert data["certificate"]["factors"] == [{"conjugator": "1", "relator": 0, "exponent": 1}]


def test_cli_equal_json_gives_a_certificate_that_checks(capsys):
    assert main(["equal", "figure_eight", "a b", "b a", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["value"] is False and data["decided_by"] == "separation"
    c = data["certificate"]
    P = fg.examples.get("figure_eight").presentation
    cert = fg.SeparatingQuotient(P, c["kind"], c["target"], tuple(c["moduli"]),
                                 tuple(tuple(c["images"][g]) for g in P.generators),
                                 P.word(c["u"]), P.word(c["v"]), tuple(c["u_image"]),
                                 tuple(c["v_image"]))
    assert cert.verify()


@pytest.mark.parametrize("argv, match", [
    (["equal", "figure_eight", "q"], "unknown generator 'q'"),
    (["equal", "<a, b | a^>", "a"], "error"),
    (["equal", "figure_eight", "a", "--budget", "-1"], "budget"),
])
def test_cli_equal_bad_input_exit_2_one_line(argv, match, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0]


def test_a_certificate_with_float_images_is_refused():
    # review: floats made the sums round, and 0.1 * 6 modulo 0.1 * 3 'proved' a^6 != 1
    # in Z/3 (where a^6 = 1)
    from fpgroups.errors import VerificationError
    from fpgroups.invariants.separation import SeparatingQuotient
    P = fg.Presentation.parse("<a | a^3>")
    x = 0.1
    m = x + x + x
    forged = SeparatingQuotient(P, "abelian", "Z/3", (m,), ((x,),), P.word("a^6"),
                                P.word(""), ((sum([x] * 6)) % m,), (0,))
    with pytest.raises(VerificationError, match="integers"):
        forged.verify()
    honest = SeparatingQuotient(P, "abelian", "Z/3", (3,), ((1,),), P.word("a"), P.word(""),
                                (1,), (0,))
    assert honest.verify()
