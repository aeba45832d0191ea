"""Regression tests for bugs found in the review of the fpgroups algorithm modules."""

from __future__ import annotations

import pytest

import fpgroups as fg
from fpgroups.rewriting.system import RewritingSystem
from fpgroups.rewriting.system import RewritingSolver


# -- hand-made rewriting systems ---------------------------------------------------------
def test_hand_made_rules_that_do_not_hold_are_never_certified():
    # a -> 1 is confluent and makes a^3 rewrite to 1, but it presents the trivial group,
    # not Z/3: the system must not claim that a is trivial in <a | a^3>
    P = fg.Presentation.parse("<a | a^3>")
    rws = RewritingSystem(P, [((1,), ()), ((-1,), ())])
    assert rws.confluent and not rws.rules_hold
    assert rws.is_identity("a") is None and rws.equal("a", "a^2") is None
    with pytest.raises(fg.SolverError, match="not shown to hold"):
        RewritingSolver(rws)


def test_hand_made_rules_that_are_relators_hold():
    P = fg.Presentation.parse("<a | a^3>")
    rws = RewritingSystem(P, [((1, 1), (-1,)), ((-1, -1), (1,))])
    assert rws.confluent and rws.rules_hold
    assert RewritingSolver(rws).is_identity("a^3") is True
    assert fg.knuth_bendix(P).rules_hold


def test_confluent_true_from_the_caller_is_rechecked():
    P = fg.Presentation.parse("<a | a^2>")
    assert not RewritingSystem(P, [], confluent=True).confluent   # a^2 is not rewritten


def test_hand_made_system_without_ordering_does_not_loop():
    # a -> b, b -> a never terminates; the check must say so instead of looping
    P = fg.Presentation.parse("<a, b | a b^-1>")
    rws = RewritingSystem(P, [((1,), (2,)), ((2,), (1,))])
    assert not rws.confluent
    assert "termination" in rws.check_confluence().reason


def test_bad_rules_and_systems_raise_typed_errors():
    P = fg.Presentation.parse("<a | a^2>")
    with pytest.raises(fg.FPGroupsError, match="pair"):
        RewritingSystem(P, [((1,),)])
    with pytest.raises(fg.SolverError, match="RewritingSystem"):
        RewritingSolver(5)


# -- the front door's cache ------------------------------------------------------------------
def test_cached_hypothesis_solver_does_not_answer_calls_without_the_hypothesis():
    import warnings
    P = fg.Presentation.parse("<a, b | a^2 b^2 a^-1 b a b^-3>")   # not C'(1/6)
    s = fg.word_problem(P, budget=0.1, dehn_hypothesis="a claim nobody proved")
    if s.method != "dehn":
        pytest.skip(f"the front door found a {s.method} solver within the budget")
    assert s.complete is True and "a claim nobody proved" in s.certificate
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plain = fg.word_problem(P, budget=0.1)
    assert plain is not s
    assert plain.complete is not True or "a claim nobody proved" not in str(plain.certificate)


# -- bad input: typed errors naming the value, never a bare traceback -----------------------
def _bad_input_calls():
    from fpgroups import tietze
    from fpgroups.proofs import Consequence, Factor
    P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
    Q = fg.Presentation.parse("<x | x^2>")
    idP = fg.Homomorphism(P, P, ["a", "b"])
    return {
        "images not a sequence": (lambda: fg.Homomorphism(P, P, 5), fg.HomomorphismError),
        "image is a dict": (lambda: fg.Homomorphism(P, P, [{}, "a"]), fg.HomomorphismError),
        "apply to None": (lambda: idP(None), fg.InvalidWordError),
        "compose with non-map": (lambda: idP.then(5), fg.HomomorphismError),
        "too few proofs": (lambda: idP.check_well_defined([]), fg.HomomorphismError),
        "proof of wrong type": (lambda: idP.check_well_defined([5]), fg.HomomorphismError),
        "isomorphism of non-maps": (lambda: fg.Isomorphism(5, 6), fg.HomomorphismError),
        "isomorphism bad proofs": (lambda: fg.Isomorphism(idP, idP, proofs=((), (), (), ())),
                                   fg.HomomorphismError),
        "add_relator proof type": (lambda: tietze.add_relator(P, "a b", proof=5),
                                   fg.TietzeError),
        "remove_relator str index": (lambda: tietze.remove_relator(P, "0"), fg.TietzeError),
        "remove_relator proof type": (lambda: tietze.remove_relator(P, 0, proof="x"),
                                      fg.TietzeError),
        "replace_relator float index": (lambda: tietze.replace_relator(P, 0.0, "a"),
                                        fg.TietzeError),
        "eliminate None": (lambda: tietze.eliminate_generator(P, None), fg.TietzeError),
        "eliminate float": (lambda: tietze.eliminate_generator(P, 1.5), fg.TietzeError),
        "eliminate str relator": (lambda: tietze.eliminate_generator(P, "a", relator="0"),
                                  fg.TietzeError),
        "relabel too few names": (lambda: tietze.relabel(P, names=["x"]), fg.TietzeError),
        "move on non-presentation": (lambda: tietze.add_generator("<a>", "b", "a"),
                                     fg.TietzeError),
        "simplify non-presentation": (lambda: fg.simplify("<a | a>"), fg.TietzeError),
        "simplify max_rounds": (lambda: fg.simplify(P, max_rounds="x"), fg.TietzeError),
        "abelian_invariants text": (lambda: fg.abelian_invariants("<a>"),
                                    fg.InvalidPresentationError),
        "alexander non-presentation": (lambda: fg.alexander_polynomial(5),
                                       fg.InvalidPresentationError),
        "count non-presentation": (lambda: fg.count_homomorphisms(5, "S3"),
                                   fg.InvalidPresentationError),
        "count S99": (lambda: fg.count_homomorphisms(P, "S99"), fg.FPGroupsError),
        "count group int": (lambda: fg.count_homomorphisms(P, 5), fg.FPGroupsError),
        "count non-permutation": (lambda: fg.count_homomorphisms(Q, [(0, 0, 1)]),
                                  fg.FPGroupsError),
        "count mixed degrees": (lambda: fg.count_homomorphisms(Q, [(1, 0), (0, 2, 1)]),
                                fg.FPGroupsError),
        "recognize text": (lambda: fg.recognize("<a>"), fg.InvalidPresentationError),
        "word_problem budget text": (lambda: fg.word_problem(P, budget="x"), fg.SolverError),
        "word_problem budget negative": (lambda: fg.word_problem(P, budget=-1),
                                         fg.SolverError),
        "check_dehn max_length text": (lambda: fg.check_dehn(P, max_length="5"),
                                       fg.SolverError),
        "knuth_bendix ordering int": (lambda: fg.knuth_bendix(P, ordering=5),
                                      fg.FPGroupsError),
        "knuth_bendix max_rules text": (lambda: fg.knuth_bendix(P, max_rules="x"),
                                        fg.FPGroupsError),
        "knuth_bendix max_seconds text": (lambda: fg.knuth_bendix(P, max_seconds="x"),
                                          fg.FPGroupsError),
    }


@pytest.mark.parametrize("case", sorted(_bad_input_calls()))
def test_bad_input_raises_a_typed_error(case):
    call, error = _bad_input_calls()[case]
    with pytest.raises(error):
        call()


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
