"""Homomorphisms and isomorphisms: application, composition, well-definedness, verify."""

from __future__ import annotations

import pytest
from hypothesis import given, settings

import fpgroups as fg
from fpgroups import proofs as pf
from fpgroups.proofs import Consequence, Factor

from _support.strategies import words

Z2 = fg.Presentation.parse("<a, b | [a, b]>")
F2 = fg.Presentation.parse("<x, y>")


@settings(max_examples=50, deadline=None)
@given(words(2, 15), words(2, 15), words(2, 4), words(2, 4))
def test_homomorphism_laws(u, v, ix, iy):
    h = fg.Homomorphism(F2, F2, [ix, iy])
    assert h(u * v) == h(u) * h(v)
    assert h(u.inverse()) == h(u).inverse()
    g = fg.Homomorphism(F2, F2, [iy, ix])
    assert h.then(g)(u) == g(h(u))


def test_images_by_name_and_text():
    h = fg.Homomorphism(Z2, F2, {"a": "x y", "b": "y^-1"})
    assert h.images == (F2.word("x y"), F2.word("y^-1"))
    assert h.format() == "a -> x y, b -> y^-1"


def test_mismatched_images():
    with pytest.raises(fg.HomomorphismError, match="1 images given for 2 source generators"):
        fg.Homomorphism(Z2, F2, ["x"])
    with pytest.raises(fg.HomomorphismError, match="'c', which is not a generator"):
        fg.Homomorphism(Z2, F2, {"a": "x", "c": "y"})
    with pytest.raises(fg.HomomorphismError, match="no image given for source generator 'b'"):
        fg.Homomorphism(Z2, F2, {"a": "x"})
    with pytest.raises(fg.HomomorphismError, match="image of 'b' is not a word of the target"):
        fg.Homomorphism(Z2, F2, ["x", "z"])
    with pytest.raises(fg.HomomorphismError, match="image of 'a'"):
        fg.Homomorphism(Z2, F2, [[3], [1]])
    h = fg.Homomorphism(Z2, F2, ["x", "y"])
    with pytest.raises(fg.HomomorphismError, match="cannot compose"):
        h.then(h)


def test_well_defined_by_complete_solver_or_refuted():
    # the target is free, so free reduction decides: [x, y] != 1 in F2
    h = fg.Homomorphism(Z2, F2, ["x", "y"])
    with pytest.raises(fg.VerificationError, match="relator 1 .* fails: .* is nontrivial"):
        h.check_well_defined()
    ok = fg.Homomorphism(Z2, F2, ["x", "x^-1"])
    rec = ok.check_well_defined()
    assert rec.proven and rec.methods() == ["free reduction"]


def test_explicit_proof_and_unproven():
    swap = fg.Homomorphism(Z2, Z2, ["b", "a"])
    # [b, a] = b^-1 a^-1 b a is a conjugate of [a, b]^-1: the proof is one factor
    proof = pf.conjugacy_proof(Z2, swap(Z2.relators[0]))
    assert swap.check_well_defined([proof]).methods() == ["explicit proof"]
    with pytest.raises(fg.VerificationError, match="explicit proof is wrong"):
        swap.check_well_defined([Consequence((Factor(0),))])
    def no_solver(P):  # an injected decider that knows no complete method
        return None

    rec = swap.check_well_defined(solver=no_solver)
    assert not rec.proven and rec.checks[0].status == "unproven"
    iso = fg.Isomorphism(swap, swap)
    with pytest.raises(fg.VerificationError, match="unproven"):
        iso.verify(solver=no_solver)
    assert not iso.verify(strict=False, solver=no_solver).proven
    # the default decider (the front door, registered at import) proves them
    assert swap.check_well_defined().methods() == ["standard-form"]
    assert iso.verify().proven


def test_injected_solver_instance_and_wrong_presentation():
    swap = fg.Homomorphism(Z2, Z2, ["b", "a"])
    s = fg.word_problem(Z2)
    assert swap.check_well_defined(solver=s).proven
    with pytest.raises(fg.HomomorphismError, match="not for"):
        swap.check_well_defined(solver=fg.word_problem(fg.examples.get("trefoil").presentation))


def test_isomorphism_is_immutable_and_pickles():
    import pickle
    Q, iso = fg.simplify(fg.Presentation.parse("<a, b, c | a b c^-1, [a, b]>"))
    for name in ("forward", "backward", "description", "_proofs"):
        with pytest.raises(AttributeError, match="immutable"):
            setattr(iso, name, None)
    back = pickle.loads(pickle.dumps(iso))
    assert back.source == iso.source and back.target == iso.target
    assert back.verify().proven


def test_isomorphism_checks_round_trips():
    f = fg.Homomorphism(F2, F2, ["x y", "y"])
    g_bad = fg.Homomorphism(F2, F2, ["x", "y"])
    with pytest.raises(fg.VerificationError, match="round trip"):
        fg.Isomorphism(f, g_bad).verify()
    g = fg.Homomorphism(F2, F2, ["x y^-1", "y"])
    rec = fg.Isomorphism(f, g).verify()
    assert rec.proven and rec.methods() == ["free reduction"]
    with pytest.raises(fg.HomomorphismError, match="backward map"):
        fg.Isomorphism(f, fg.Homomorphism(F2, Z2, ["a", "b"]))


@settings(max_examples=30, deadline=None)
@given(words(3, 10))
def test_composed_and_inverted_isomorphisms(w):
    P = fg.examples.get("robots3").presentation
    Q, iso = fg.simplify(P)
    R, iso2 = fg.tietze.add_generator(Q, "p", "c d")
    chain = iso.then(iso2)
    assert chain.verify().proven and len(chain.steps) == len(iso.steps) + 1
    inv = chain.inverted()
    assert inv.source == R and inv.target == P and inv.verify().proven
    v = R.word(list(w))
    assert inv(v) == chain.inverse(v)


def test_lift_generator_proofs_on_words():
    P = fg.examples.get("robots3").presentation
    Q, iso = fg.simplify(P)
    src = iso.proofs[2]
    w = P.word("b a^-1 d b^-1 c b")

    def F(v):
        return iso.backward._apply(iso.forward._apply(v))

    proof = pf.lift_generator_proofs(w, F, src)
    assert proof.proves(P, w.inverse() * F(w))
