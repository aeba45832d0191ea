"""CoordinationSpace(N) is isomorphic to P_N, every check of ``iso.verify()`` proven.

The geometric side carries explicit proofs (topo.coordination.proofs); the P_N side is
decided by Garside's normal form. The count of proven checks is kept so that a
regression shows: N = 5 has 183 checks (112 geometric relators, 35 Artin relators,
26 + 10 generators), all proven (43 before issue 14).
"""

from __future__ import annotations

from collections import Counter

import pytest

from fpgroups.errors import VerificationError
from fpgroups.proofs import Consequence, Factor
from topo import CoordinationSpace
from topo.coordination.keys import BraidKeySolver
from topo.coordination.proofs import proven_pure_braid_isomorphism

_ISO = {}


def _iso(n):
    if n not in _ISO:
        _ISO[n] = proven_pure_braid_isomorphism(CoordinationSpace(n))
    return _ISO[n]


@pytest.mark.parametrize("n, total", [(3, 12), (4, 51), (5, 183)])
def test_every_check_proven(n, total):
    record = _iso(n).verify()          # strict: raises unless every check is proven
    assert record.proven and len(record.checks) == total
    kinds = Counter((c.name.split(" ")[0], c.method) for c in record.checks)
    # the geometric side by explicit proofs (or free reduction), never by a solver
    assert all(m in ("explicit proof", "free reduction") for (side, m) in kinds
               if side in ("source", "target"))
    if n == 5:
        assert kinds[("relator", "explicit proof")] == 35      # Artin's relators in C
        assert kinds[("source", "explicit proof")] == 26
        assert kinds[("relator", "garside")] + kinds[("relator", "free reduction")] == 112


def test_the_explicit_proofs_check_themselves():
    iso = _iso(5)
    fwd, back, src, tgt = iso.proofs
    C, P = iso.source, iso.target
    assert all(p is None for p in fwd) and None not in back and None not in src
    for a, proof in zip(P.relators, back, strict=True):
        assert proof.proves(C, iso.backward(a))
    # a wrong proof is refused, naming the check
    bad = (fwd, [Consequence((Factor(0, 1),))] + list(back[1:]), src, tgt)
    from fpgroups import Isomorphism
    with pytest.raises(VerificationError, match="explicit proof is wrong"):
        Isomorphism(iso.forward, iso.backward, bad).verify()


def test_braid_keys_decide_words_with_the_proven_isomorphism():
    space = CoordinationSpace(5)
    s = BraidKeySolver(space, isomorphism=_iso(5))
    assert s.complete is True
    P = space.presentation
    r = P.relators[-1]
    w = P.word("u13+ u24-") * r * P.word("u24-^-1 u13+^-1")
    assert s.is_identity(w) is True and s.is_identity(P.word("u15ppm")) is False
