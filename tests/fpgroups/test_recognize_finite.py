"""recognize names finite groups (issue 16, parts 5 and 6), with verified isomorphisms."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import examples
from fpgroups.permgroups import (alternating_group, apply_word, cyclic_group, dihedral_group,
                                 direct_product, psl2, quaternion_group, symmetric_group)
from fpgroups.recognition.finite import (FiniteRecognition, _find_images, recognize_finite,
                                         standard_candidates)
from fpgroups.testing import tietze_chains

F27 = "<a, b, c, d, e, f, g | a b = c, b c = d, c d = e, d e = f, e f = g, f g = a, g a = b>"

CASES = [
    ("<a, b | a^2, b^3, (a b)^2>", "S3", 6),
    ("<a, b | a^4, a^2 = b^2, b^-1 a b a>", "Q8", 8),
    ("<r, s | r^5, s^2, (r s)^2>", "D10", 10),
    ("<a, b, c | a^2, b^2, c^2, (a b)^3, (b c)^3, (a c)^2>", "S4", 24),
    ("<a, b | a^2, b^3, (a b)^5>", "A5", 60),
    ("<a, b | a^2, b^3, (a b)^7, [a, b]^4>", "PSL(2,7)", 168),
    ("<a, b | a^3, b^2, (a b)^3>", "A4", 12),
    ("<a, b | a^2, b^2, (a b)^6>", "D12", 12),
    ("<a, b | a^2, b^2, [a, b]>", "Z/2 x Z/2", 4),
    ("<a, b, c | a^3, b^2, c^2, (b c)^3, [a, b], [a, c]>", "Z/3 x S3", 18),
    ("<a, b, c | a^2, b^3, c^2, (b c)^3, [a, b], [a, c]>", "Z/2 x A4", 24),
    ("<a, b | a^6, a^3 = b^2, b^-1 a b a>", "Q12", 12),
    (examples.get("Fib25").presentation, "Z/11", 11),
]


def _check(P: fg.Presentation, r, name: str, order: int) -> None:
    assert r.name == name, r.reason
    ev = r.verification
    assert isinstance(ev, FiniteRecognition) and ev.order == order
    assert r.iso.source == P and r.iso.target == r.standard
    assert r.iso.verify(solver=ev.solver).proven
    # independently of verify: the images of P's relators are trivial in the standard
    # group's permutation representation, and the round trip fixes the standard generators
    S = next(G for G in standard_candidates(order) if G.name == name)
    images = [apply_word(S.group.generators, w, S.group.degree) for w in r.iso.forward.images]
    one = S.group.identity
    assert all(apply_word(images, rel, S.group.degree) == one for rel in P.relators)
    back = [apply_word(images, w, S.group.degree) for w in r.iso.backward.images]
    assert back == list(S.group.generators)


@pytest.mark.parametrize("P, name, order", CASES, ids=[c[1] for c in CASES])
def test_finite_groups_are_named(P, name, order):
    P = fg.Presentation.parse(P) if isinstance(P, str) else P
    r = fg.recognize(P)
    _check(P, r, name, order)


@pytest.mark.parametrize("name", ["S3", "Q8", "D10", "S4", "Fib25"])
def test_verified_through_the_front_door_too(name):
    """The default decider (fg.word_problem) proves the small ones as well."""
    r = fg.recognize(examples.get(name).presentation)
    assert r.name == examples.get(name).facts["isomorphism_type"]
    assert r.iso.verify().proven


def test_fibonacci_f27_is_z29():
    P = fg.Presentation.parse(F27)
    r = recognize_finite(P, max_seconds=60)
    assert r is not None and r.name == "Z/29" and r.method == "coset-enumeration"
    assert r.iso.verify(solver=r.solver).proven
    assert r.element_orders == {1: 1, 29: 28}


def test_trivial_groups_proven_by_a_solver_are_named():
    """Part 6: a group whose complete solver proves it trivial is '1', not unnamed."""
    P = fg.Presentation.parse("<a, b, c | a^-1 b a b^-2, b^-1 c b c^-2, c^-1 a c a^-2>")
    assert fg.simplify(P)[0].n_generators > 0       # simplification alone does not see it
    r = fg.recognize(P)
    assert r.name == "1" and str(r.standard) == "<>"
    assert r.iso.verify(solver=r.verification.solver).proven


def test_a_wrong_candidate_is_refused():
    """A4 and D12 both have order 12: the invariants differ, and so does the search."""
    P = fg.Presentation.parse("<a, b | a^3, b^2, (a b)^3>")
    Q, _ = fg.simplify(P)
    assert _find_images(Q, [3, 2], dihedral_group(12), None) is None
    assert _find_images(Q, [3, 2], alternating_group(4), None) is not None
    r = fg.recognize(P)
    assert r.name == "A4"
    assert r.verification.element_orders != dihedral_group(12).group.element_order_statistics()


def test_infinite_and_unknown_groups_are_not_named():
    assert recognize_finite(examples.get("modular").presentation) is None   # Z/2 * Z/3
    assert recognize_finite(fg.Presentation.parse("<a, b | a^2, b^2>")) is None
    assert recognize_finite(examples.get("trefoil").presentation) is None  # H1 = Z: at once
    # SL(2,3) (order 24) is none of the standard groups: not named, not guessed
    sl23 = fg.Presentation.parse("<a, b | a^3 = b^3, a^3 = (a b)^2, a^6>")
    assert recognize_finite(sl23) is None
    assert recognize_finite(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^5>"),
                            max_order=59) is None


def test_candidates_by_order():
    assert [G.name for G in standard_candidates(12)] == ["Z/12", "Z/2 x Z/6", "A4", "D12",
                                                         "Q12", "Z/2 x S3"]
    assert [G.name for G in standard_candidates(1)] == ["1"]
    names60 = [G.name for G in standard_candidates(60)]
    assert "A5" in names60 and "PSL(2,5)" not in names60
    assert all(G.order == 120 for G in standard_candidates(120))
    assert "S5" in [G.name for G in standard_candidates(120)]


def test_bad_input_is_refused():
    with pytest.raises(fg.InvalidPresentationError):
        recognize_finite("<a | a^2>")
    with pytest.raises(fg.InvalidArgumentError, match="max_order"):
        recognize_finite(fg.Presentation.parse("<a | a^2>"), max_order=0)
    with pytest.raises(fg.InvalidArgumentError, match="max_seconds"):
        recognize_finite(fg.Presentation.parse("<a | a^2>"), max_seconds=-1)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_names_survive_random_tietze_chains(data):
    text, name, order = data.draw(st.sampled_from(CASES[:5] + [CASES[6], CASES[12]]))
    P = fg.Presentation.parse(text) if isinstance(text, str) else text
    Q, _ = data.draw(tietze_chains(P, max_moves=4))
    r = recognize_finite(Q, max_seconds=20)
    assert r is not None and r.name == name
    assert r.iso.source == Q and r.iso.verify(solver=r.solver).proven


def test_direct_products_of_standard_groups_are_named():
    for G in (direct_product(cyclic_group(3), symmetric_group(3)),
              direct_product(cyclic_group(2), alternating_group(4))):
        r = recognize_finite(G.presentation)
        assert r is not None and r.name == G.name
        assert r.iso.verify(solver=r.solver).proven


# -- part 6: simplification uses what the solvers prove ----------------------------------------
def test_simplify_q8_is_no_worse_than_gap():
    """GAP's SimplifiedFpGroup reaches total relator length 8; a^4 is redundant."""
    P = fg.Presentation.parse("<a, b | a^4, a^2 b^-2, b a b^-1 a>")
    Q, iso = fg.simplify(P)
    assert Q.total_length() <= 8 and Q.n_generators == 2
    record = iso.verify()
    assert record.proven and record.methods() == ["explicit proof"]
    assert recognize_finite(Q).name == "Q8"


def test_simplify_collapses_a_group_a_solver_proves_trivial():
    P = fg.Presentation.parse("<a, b, c | a^-1 b a b^-2, b^-1 c b c^-2, c^-1 a c a^-2>")
    assert fg.simplify(P)[0].n_generators == 3          # Tietze moves alone do not see it
    solver = fg.word_problem(P)
    Q, iso = fg.simplify(P, solver=solver)
    assert str(Q) == "<>" and iso.source == P
    assert iso.verify(solver=lambda R: solver if R == P else None).proven
    # a nontrivial group is simplified as usual; a solver for another group is refused
    S3 = examples.get("S3").presentation
    assert fg.simplify(S3, solver=fg.word_problem(S3))[0].n_generators == 2
    with pytest.raises(fg.TietzeError, match="not for"):
        fg.simplify(S3, solver=solver)
    with pytest.raises(fg.TietzeError, match="must be an fpgroups Solver"):
        fg.simplify(S3, solver="kb")


@pytest.mark.parametrize("G", [symmetric_group(5), alternating_group(6), psl2(11),
                               quaternion_group(16), dihedral_group(14), cyclic_group(360)],
                         ids=lambda G: G.name)
def test_each_family_names_its_own_standard_presentation(G):
    r = recognize_finite(G.presentation, max_seconds=30)
    assert r is not None and r.name == G.name and r.order == G.order
    assert r.iso.verify(solver=r.solver).proven
