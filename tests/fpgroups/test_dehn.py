"""Tests for fpgroups.dehn: Dehn's algorithm, its traces (proofs) and its certificates."""

from __future__ import annotations

import itertools
import json
import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fpgroups as fg
from fpgroups.dehn.algorithm import (TREFOIL_DEHN, DehnSolver, _Automaton, _HashMatcher,
                                     dehn_method, symmetrized_with_provenance)
from fpgroups.words import Word

from _support.data import DATA
NAMES = fg.examples.names()
COMPLETE = ["F2", "surface2", "surface3", "modular"]          # C'(1/6) (or free)
SOLVERS = {name: DehnSolver(fg.examples.get(name).presentation) for name in NAMES}
SOLVERS["trefoil_dehn"] = DehnSolver(fg.Presentation.parse(TREFOIL_DEHN))


def random_trivial(P: fg.Presentation, rng: random.Random, factors: int) -> Word:
    """A product of ``factors`` random conjugates of relators (trivial by construction)."""
    g = P.n_generators
    out = Word()
    for _ in range(factors):
        c = Word([rng.choice((1, -1)) * rng.randint(1, g) for _ in range(rng.randint(0, 5))])
        r = rng.choice(P.relators)
        out = out * (r if rng.random() < 0.5 else r.inverse()).conjugate(c)
    return out


def has_long_subword(P: fg.Presentation, w: Word, cyclic: bool = False) -> bool:
    """Independent brute force: does ``w`` contain more than half of a symmetrized relator?"""
    words = list(w.cyclic_permutations()) if cyclic and w else [w]
    for z in P.symmetrized_relators():
        for k in range(len(z) // 2 + 1, len(z) + 1):
            if any(len(u) >= k and u.find(z[:k]) >= 0 for u in words):
                return True
    return False


def naive_dehn(P: fg.Presentation, w: Word) -> Word:
    """Textbook Dehn's algorithm: rescan from the start after every replacement."""
    subs = []
    for z in P.symmetrized_relators():
        for k in range(len(z) // 2 + 1, len(z) + 1):
            subs.append((z[:k], z[k:].inverse()))
    changed = True
    while changed:
        changed = False
        for s, t in subs:
            i = w.find(s)
            if i >= 0:
                w = w[:i] * t * w[i + len(s):]
                changed = True
                break
    return w


solver_names = st.sampled_from(sorted(SOLVERS))
seeds = st.integers(0, 2**32 - 1)


def some_word(name: str, seed: int) -> Word:
    s = SOLVERS[name]
    P = s.presentation
    rng = random.Random(seed)
    if P.relators and rng.random() < 0.6:
        w = random_trivial(P, rng, rng.randint(1, 6))
        noise = [rng.choice((1, -1)) * rng.randint(1, P.n_generators) for _ in range(3)]
        return w * Word(noise) if rng.random() < 0.3 else w
    return Word([rng.choice((1, -1)) * rng.randint(1, P.n_generators)
                 for _ in range(rng.randint(0, 30))])


# -- laws ------------------------------------------------------------------------------------
@settings(max_examples=150, deadline=None)
@given(solver_names, seeds)
def test_reduction_never_changes_the_element(name, seed):
    s = SOLVERS[name]
    w = some_word(name, seed)
    r = s.reduce(w, trace=True)
    assert r.output == s.reduce(w)
    r.check()                                     # free reduction alone checks the proof
    assert r.consequence().proves(s.presentation, w * r.output.inverse())
    for step in r.replacements:                   # each step: removed * inserted^-1 in R*
        assert len(step.inserted) < len(step.removed)


@settings(max_examples=150, deadline=None)
@given(solver_names, seeds)
def test_reduced_words_have_no_long_subword(name, seed):
    s = SOLVERS[name]
    out = s.reduce(some_word(name, seed))
    assert not has_long_subword(s.presentation, out)
    assert s.long_subword(out) is None


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(COMPLETE[1:]), seeds, st.integers(1, 12))
def test_trivial_words_vanish_on_c_prime_one_sixth(name, seed, factors):
    s = SOLVERS[name]
    assert s.complete is True
    w = random_trivial(s.presentation, random.Random(seed), factors)
    assert s.reduce(w) == Word()
    assert s.is_identity(w) is True
    assert s.cyclic_reduce(w) == Word()


@settings(max_examples=150, deadline=None)
@given(solver_names, seeds)
def test_cyclic_agrees_with_linear(name, seed):
    s = SOLVERS[name]
    P = s.presentation
    w = some_word(name, seed).cyclically_reduce()
    lin = s.reduce(w)
    cyc = s.cyclic_reduce(w, trace=True)
    cyc.check()
    assert cyc.output == s.cyclic_reduce(w)
    assert cyc.output.is_cyclically_reduced()
    assert not has_long_subword(P, cyc.output, cyclic=True)
    assert len(cyc.output) <= len(lin.cyclically_reduce())
    if lin.is_cyclically_reduced() and not has_long_subword(P, lin, cyclic=True):
        assert cyc.output == lin                  # nothing hides across the seam
    if s.complete:
        assert (not lin) == (not cyc.output)


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(COMPLETE[1:]), seeds)
def test_agrees_with_naive_dehn(name, seed):
    s = SOLVERS[name]
    P = s.presentation
    w = some_word(name, seed)
    naive = naive_dehn(P, w)
    assert not has_long_subword(P, naive)
    assert (not naive) == (not s.reduce(w))


def test_surface_words_with_nonzero_exponent_sum_are_not_trivial():
    s = SOLVERS["surface2"]
    rng = random.Random(5)
    for _ in range(50):
        w = random_trivial(s.presentation, rng, 4) * Word([1])
        assert s.is_identity(w) is False           # complete: a nonempty result is a proof


# -- certificates ----------------------------------------------------------------------------
def test_complete_only_with_a_certificate():
    assert SOLVERS["surface2"].complete is True
    assert "C'(1/6)" in SOLVERS["surface2"].certificate
    for name in ("Z2", "robots3", "trefoil", "B3", "trefoil_dehn"):
        assert SOLVERS[name].complete is None
        assert SOLVERS[name].certificate is None
    P = fg.examples.get("Z2").presentation
    assert DehnSolver(P).is_identity("a^2 b^2 a^-2 b^-2") is None      # not shown trivial
    assumed = DehnSolver(P, hypothesis="my hypothesis")
    assert assumed.complete is None and assumed.certificate is None
    assert assumed.hypothesis == "my hypothesis"
    assert SOLVERS["surface2"].canonical is False and SOLVERS["surface2"].method == "dehn"


def test_a_callers_certificate_never_makes_dehn_complete():
    """Issue 13.7a: DehnSolver(Z2, certificate=...) was complete for Z^2 (not hyperbolic)."""
    Z2 = fg.examples.get("Z2").presentation
    with pytest.raises(fg.NotProvenError, match="'hyperbolic, trust me'"):
        DehnSolver(Z2, certificate="hyperbolic, trust me")
    assumed = DehnSolver(Z2, hypothesis="hyperbolic, trust me")
    assert assumed.complete is None and assumed.certificate is None
    assert assumed.is_identity("a b") is None            # never False without a proof
    assert assumed.is_identity("a b a^-1 b^-1") is True   # a reduction to 1 is a proof
    # a certificate the solver verifies itself (C'(1/6)) is accepted, and stored as its own
    S2 = fg.examples.get("surface2").presentation
    s = DehnSolver(S2, certificate="C'(1/6)")
    assert s.complete is True and "Greendlinger" in s.certificate
    with pytest.raises(fg.SolverError):
        DehnSolver(S2, hypothesis="")


def test_dehn_method_registry_hook():
    assert dehn_method(fg.examples.get("surface2").presentation).complete is True
    assert dehn_method(fg.examples.get("robots3").presentation) is None


def test_robots_linear_and_cyclic():
    s = SOLVERS["robots3"]
    P = s.presentation
    w = P.word("d a c d^-1 c^-1 a^-1")       # docs/ARCHITECTURE.md: d commutes with a c
    assert s.reduce(w) == w                     # linear Dehn is stuck
    assert s.cyclic_reduce(w) == Word()
    assert s.normal_form("d a c d^-1") != s.normal_form("a c")


def test_provenance_is_exact():
    for name in NAMES:
        P = fg.examples.get(name).presentation
        entries = symmetrized_with_provenance(P)
        assert {z for z, *_ in entries} == set(P.symmetrized_relators())
        for z, i, e, h in entries:
            base = P.relators[i] if e == 1 else P.relators[i].inverse()
            assert base.conjugate(h) == z


def test_trefoil_dehn_presentation_is_the_trefoil_group():
    """Independent check: homomorphism counts into S3 and S4 match the knot data."""
    P = fg.Presentation.parse(TREFOIL_DEHN)

    def count(n):
        perms = list(itertools.permutations(range(n)))
        mul = {(p, q): tuple(q[p[i]] for i in range(n)) for p in perms for q in perms}
        inv = {p: tuple(sorted(range(n), key=p.__getitem__)) for p in perms}
        ident = tuple(range(n))
        total = 0
        for x1, x2 in itertools.product(perms, repeat=2):
            c = mul[(x2, x1)]                                   # C = L2 L1 (apply x2 first)
            images = {1: c, 2: x1, 3: x2, 4: mul[(c, inv[x2])]}
            ok = True
            for r in P.relators:
                g = ident
                for x in r:
                    g = mul[(g, images[x] if x > 0 else inv[images[-x]])]
                ok = ok and g == ident
            total += ok
        return total
    # every homomorphism is fixed by L1, L2 (they generate), so the count is exact
    counts = {"S3": count(3), "S4": count(4)}
    path = DATA / "knots" / "invariants.json"
    expected = json.loads(path.read_text())["curves"]["3_1"]["homomorphisms"]
    assert counts == {"S3": expected["S3"]["homs"], "S4": expected["S4"]["homs"]}


# -- bad input and value semantics ----------------------------------------------------------
def test_bad_input():
    P = fg.examples.get("surface2").presentation
    with pytest.raises(fg.SolverError):
        DehnSolver("<a | a^2>")
    with pytest.raises(fg.SolverError):
        DehnSolver(P, certificate="")
    s = SOLVERS["surface2"]
    with pytest.raises(fg.InvalidWordError) as e:
        s.reduce([1, 9])
    assert e.value.letter == 9
    with pytest.raises(fg.UnknownGeneratorError) as e:
        s.normal_form("a z")
    assert e.value.name == "z"


def test_reduction_record_is_immutable():
    r = SOLVERS["Z2"].reduce("a b a^-1", trace=True)
    with pytest.raises(AttributeError):
        r.output = Word()
    assert r.replacements[0].position == 0 and r.output == Word([2])


# -- long relators: the hash matcher (issue 13.9) ------------------------------------------
_LETTERS = st.sampled_from([1, -1, 2, -2, 3, -3])


@settings(max_examples=200, deadline=None)
@given(st.lists(st.lists(_LETTERS, min_size=1, max_size=9), min_size=1, max_size=3),
       st.lists(_LETTERS, max_size=30))
def test_hash_matcher_replaces_exactly_as_the_automaton(relators, letters):
    rels = [fg.Word(r) for r in relators]
    if not any(r.cyclically_reduce() for r in rels):
        return
    P = fg.Presentation(["a", "b", "c"], rels)
    auto, hashed = _Automaton(P), _HashMatcher(P)
    w = fg.Word(letters)
    assert hashed.run(w.letters, None) == auto.run(w.letters, None)
    assert hashed.find(w.letters) == auto.find(w.letters)
    core = fg.Word(auto.run(w.letters, None)).cyclically_reduce().letters
    if auto.run(core, None) == list(core):
        assert (hashed.seam_match(core) >= 0) == (auto.seam_match(core) >= 0)


def test_long_relators_build_in_linear_memory():
    """Issue 13.9: the automaton stored every more-than-half prefix of every rotation."""
    import tracemalloc
    rng = random.Random(3)
    r = fg.Word([rng.choice([1, 2, -1, -2]) for _ in range(20_000)])
    P = fg.Presentation(["a", "b"], [r])
    tracemalloc.start()
    s = DehnSolver(P)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 60_000_000              # the automaton: about 8 * 10^8 states
    assert s.complete is True             # C'(1/6) proven in near-linear time (issue 13.10)
    assert "Greendlinger" in s.certificate
    assert s.is_identity(r.conjugate(P.word("a b"))) is True
    half = r[:10_001]
    assert s.reduce(half) == r[10_001:].inverse()
    trace = s.reduce(r * P.word("a"), trace=True)
    trace.check()
