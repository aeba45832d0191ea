"""The Smith normal form modulo a maximal minor (issue 13, item 10) against sympy's.

Matrices past ``_SMALL`` entries are reduced modulo ``2 |D|`` (``D`` an exact nonzero
maximal minor, :func:`fpgroups.invariants._modular.rank_and_minor`); the properties force
that path on small matrices too and compare with sympy's ``smith_normal_form`` (an
independent implementation) and with our plain integer reduction.
"""

import random
from unittest import mock

import sympy
from hypothesis import given, settings, strategies as st
from sympy.matrices.normalforms import smith_normal_form as sympy_snf

from fpgroups.invariants import abelian, smith_normal_form
from fpgroups.invariants._modular import rank_and_minor


def _sympy_diag(M):
    S = sympy_snf(sympy.Matrix(M), domain=sympy.ZZ)
    k = min(S.shape)
    return sorted(abs(int(S[i, i])) for i in range(k) if S[i, i] != 0)


_SMALL_ENTRIES = st.integers(-6, 6)


def _matrices(max_side=7, entries=_SMALL_ENTRIES):
    return st.integers(1, max_side).flatmap(lambda m: st.integers(1, max_side).flatmap(
        lambda n: st.lists(st.lists(entries, min_size=n, max_size=n), min_size=m,
                           max_size=m)))


def _with_dependent_rows(M, k):
    """Append combinations of the rows (rank deficiency, torsion from multiples)."""
    rnd = random.Random(k)
    out = [list(r) for r in M]
    for _ in range(k):
        a, b = rnd.randrange(len(M)), rnd.randrange(len(M))
        ca, cb = rnd.randint(-3, 3), rnd.randint(-3, 3)
        out.append([ca * x + cb * y for x, y in zip(M[a], M[b], strict=True)])
    return out


@settings(max_examples=150, deadline=None)
@given(_matrices(), st.integers(0, 3))
def test_modular_smith_agrees_with_sympy(M, k):
    M = _with_dependent_rows(M, k)
    with mock.patch.object(abelian, "_SMALL", 0):    # the modular path at every size
        got = abelian._smith(M, None)
    assert got == _sympy_diag(M)


@settings(max_examples=150, deadline=None)
@given(_matrices(5, st.integers(-40, 40)))
def test_rank_and_minor_are_exact(M):
    r, D = rank_and_minor(M)
    S = sympy.Matrix(M)
    assert r == S.rank()
    if r:
        assert D != 0 and D % abs(int(sympy.prod(_sympy_diag(M)))) == 0


def test_dense_100_by_100_against_the_plain_reduction():
    rnd = random.Random(3)
    M = [[rnd.randint(-3, 3) for _ in range(100)] for _ in range(60)]
    M += [[2 * x for x in M[0]], [a + 3 * b for a, b in zip(M[1], M[2], strict=True)]]
    got = smith_normal_form(M)
    assert got == abelian._smith_reduce([list(r) for r in M if any(r)], None)
    assert len(got) == 60
