"""Tietze moves and simplify: random chains of moves give isomorphisms that verify by
explicit proofs, act as the identity on words both ways, and keep the invariants."""

from __future__ import annotations

import random
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups import tietze
from fpgroups.proofs import lift_generator_proofs
from fpgroups.invariants.abelian import abelian_invariants
from fpgroups.proofs import Consequence, Factor

from _support.strategies import words

SMALL = ["Z2", "ZxF2", "robots3", "robots3_abbreviated", "B3", "P3", "trefoil",
         "trefoil_torus", "figure_eight", "klein_bottle", "BS12", "ZxZ2", "modular", "S3",
         "Q8", "surface2", "Fib25", "heisenberg"]


def random_chain(data, P, n_moves):
    """Apply n random Tietze moves to P; returns (Q, iso)."""
    Q, iso = tietze.relabel(P)
    for _ in range(n_moves):
        kind = data.draw(st.integers(0, 5), label="move")
        nrel = len(Q.relators)
        if kind == 0 and nrel:  # add a product of two conjugates, with its explicit proof
            i, j = data.draw(st.integers(0, nrel - 1)), data.draw(st.integers(0, nrel - 1))
            g = data.draw(words(Q.n_generators, 4))
            proof = Consequence((Factor(i, 1, g), Factor(j, -1)))
            Q, step = tietze.add_relator(Q, proof.word(Q), proof)
        elif kind == 1 and nrel:  # add a conjugate (proof found), then maybe remove one
            i = data.draw(st.integers(0, nrel - 1))
            g = data.draw(words(Q.n_generators, 3))
            Q, step = tietze.add_relator(Q, Q.relators[i].inverse().conjugate(g))
            iso = iso.then(step)
            Q, step = tietze.remove_relator(Q, data.draw(st.sampled_from([i, len(Q.relators) - 1])))
        elif kind == 2:
            w = data.draw(words(Q.n_generators, 5))
            Q, step = tietze.add_generator(Q, f"g{len(iso.steps)}", w)
        elif kind == 3:
            options = [(g, k) for k, r in enumerate(Q.relators)
                       for g in r.generators_used() if sum(abs(x) == g for x in r) == 1]
            if not options:
                continue
            g, k = data.draw(st.sampled_from(sorted(options)))
            Q, step = tietze.eliminate_generator(Q, g, k)
        elif kind == 4 and nrel:
            i = data.draw(st.integers(0, nrel - 1))
            r = Q.relators[i]
            rot = data.draw(st.integers(0, max(len(r) - 1, 0)))
            new = r[rot:] * r[:rot]
            new = new if data.draw(st.booleans()) else new.inverse()
            Q, step = tietze.replace_relator(Q, i, new)
        else:
            n = Q.n_generators
            order = data.draw(st.permutations(list(range(1, n + 1))))
            signs = data.draw(st.lists(st.sampled_from([1, -1]), min_size=n, max_size=n))
            Q, step = tietze.relabel(Q, order, signs)
        iso = iso.then(step)
    return Q, iso


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_random_chains_verify_and_round_trip(data):
    P = fg.examples.get(data.draw(st.sampled_from(SMALL))).presentation
    Q, iso = random_chain(data, P, data.draw(st.integers(1, 8)))
    record = iso.verify()
    assert record.proven and record.methods() == ["explicit proof"]
    assert iso.source == P and iso.target == Q
    for rec in iso.replay():  # move by move
        assert rec.proven
    src, tgt = iso.proofs[2], iso.proofs[3]
    for pres, hom, back, proofs in ((P, iso.forward, iso.backward, src),
                                    (Q, iso.backward, iso.forward, tgt)):
        w = data.draw(words(pres.n_generators, 12)) if pres.n_generators else fg.Word()
        round_trip = back._apply(hom._apply(w))
        proof = lift_generator_proofs(w, lambda v, back=back, hom=hom: back._apply(hom._apply(v)),
                                      proofs)
        assert proof.proves(pres, w.inverse() * round_trip)  # checked by free reduction
    assert sorted(abelian_invariants(Q)) == sorted(abelian_invariants(P))


@settings(max_examples=8, deadline=None)
@given(st.data())
def test_round_trip_with_complete_solver(data):
    """Where the front door gives a complete solver, it agrees with the proofs."""
    P = fg.examples.get(data.draw(st.sampled_from(["Z2", "ZxF2", "robots3", "P3"]))).presentation
    Q, iso = random_chain(data, P, data.draw(st.integers(1, 4)))
    solver = fg.word_problem(P)
    assert solver.complete is True   # headline: complete on Z2, ZxF2, robots3 and P3
    w = data.draw(words(P.n_generators, 10))
    assert solver.equal(w, iso.inverse(iso(w))) is True


@pytest.mark.parametrize("name", fg.examples.names())
def test_simplify_catalogue(name):
    P = fg.examples.get(name).presentation
    Q, iso = fg.simplify(P)
    assert iso.verify().proven
    assert Q.n_generators <= P.n_generators
    assert sorted(abelian_invariants(Q)) == sorted(abelian_invariants(P))
    assert all(r and r.is_cyclically_reduced() for r in Q.relators)
    keys = [r.cyclic_normal_form() for r in Q.relators]
    assert len(keys) == len(set(keys))  # no duplicate relators up to rotation/inversion


def test_simplify_robots3_is_the_papers_first_step():
    P = fg.examples.get("robots3").presentation
    Q, iso = fg.simplify(P)
    assert str(Q) == "<a, c, d | a c d c^-1 a^-1 d^-1, c d a c^-1 a^-1 d^-1>"
    assert Q.format(iso(P.word("b"))) == "a c a^-1"


def test_simplify_examples_from_gap_and_sympy():
    P = fg.Presentation.parse("<a, b | a^2, a^5 b^3>")
    assert str(fg.simplify(P)[0]) == "<b | b^6>"
    Q, _ = fg.simplify(fg.Presentation.parse("<x, y | x^2, x^5, y^3>"))
    assert str(Q) == "<y | y^3>"


# -- bad input ---------------------------------------------------------------------------------
def test_eliminate_generator_occurring_twice():
    P = fg.Presentation.parse("<a, b | a b a b^-1>")
    with pytest.raises(fg.TietzeError, match="'a' occurs 2 times"):
        tietze.eliminate_generator(P, "a", 0)
    with pytest.raises(fg.TietzeError, match="exactly once in no relator"):
        tietze.eliminate_generator(P, "a")


def test_remove_relator_without_proof():
    P = fg.Presentation.parse("<a, b | a^2, b^3>")
    with pytest.raises(fg.TietzeError, match="not shown to follow"):
        tietze.remove_relator(P, 1)
    with pytest.raises(fg.TietzeError, match="uses relator 1 itself"):
        tietze.remove_relator(P, 1, Consequence((Factor(1),)))
    with pytest.raises(fg.TietzeError, match="out of range"):
        tietze.remove_relator(P, 5)


def test_add_relator_needs_a_correct_proof():
    P = fg.Presentation.parse("<a, b | a^2>")
    with pytest.raises(fg.TietzeError, match="not shown to be a consequence"):
        tietze.add_relator(P, "b")
    with pytest.raises(fg.TietzeError, match="does not prove"):
        tietze.add_relator(P, "a^4", Consequence((Factor(0),)))
    Q, iso = tietze.add_relator(P, "a^4", Consequence((Factor(0), Factor(0))))
    assert iso.verify().proven


def test_tampered_proof_is_caught():
    P = fg.examples.get("robots3").presentation
    Q, iso = fg.simplify(P)
    fwd, bwd, src, tgt = iso.proofs
    assert len(src[1]) > 0  # b -> a c a^-1 -> b needs a proof
    bad = fg.Isomorphism(iso.forward, iso.backward,
                         (fwd, bwd, (src[0], Consequence(())) + src[2:], tgt))
    with pytest.raises(fg.VerificationError, match="source generator b") as e:
        bad.verify()
    assert "round trip" in e.value.check


def test_simplify_command(capsys):
    from fpgroups.cli import main
    assert main(["simplify", "--moves", fg.examples.ROBOTS3]) == 0
    out = capsys.readouterr().out
    assert "simplified  <a, c, d |" in out and "eliminate b = a c a^-1" in out
    assert main(["simplify", "--json", "<a, b | a b^-1>"]) == 0
    assert '"simplified": "<b>"' in capsys.readouterr().out


# -- budgets and lengths (issue 13.10) -------------------------------------------------------
def _random_presentation(n_generators, n_relators, seed, longest=10):
    rng = random.Random(seed)
    letters = [s * i for i in range(1, n_generators + 1) for s in (1, -1)]
    rels = [fg.Word([rng.choice(letters) for _ in range(rng.randint(3, longest))])
            for _ in range(n_relators)]
    return fg.Presentation([f"x{i}" for i in range(n_generators)], rels)


def test_simplify_never_returns_a_longer_presentation():
    """Issue 13.10: random 16 x 32 came back several times longer than the input."""
    P = _random_presentation(16, 32, seed=0)
    Q, iso = fg.simplify(P)
    assert (Q.total_length(), Q.n_generators) <= (P.total_length(), P.n_generators)
    assert iso.verify().proven


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 5), st.integers(1, 6), st.integers(0, 10**6))
def test_simplify_is_never_longer_law(n_generators, n_relators, seed):
    P = _random_presentation(n_generators, n_relators, seed, longest=7)
    Q, iso = fg.simplify(P)
    assert (Q.total_length(), Q.n_generators) <= (P.total_length(), P.n_generators)
    assert iso.verify().proven


def test_simplify_keeps_its_time_budget():
    """Issue 13.10: 30 generators x 60 relators did not finish in 110 s."""
    P = _random_presentation(30, 60, seed=1)
    start = time.perf_counter()
    Q, iso = fg.simplify(P, max_seconds=0.5)
    assert time.perf_counter() - start <= 1.1 * 0.5 + 0.2
    assert Q.total_length() <= P.total_length()
    assert iso.verify().proven
    with pytest.raises(fg.InvalidArgumentError, match="max_seconds"):
        fg.simplify(P, max_seconds=-1)
