"""Two presentations: isomorphic or not, with proof (:func:`isomorphism`).

The isomorphism problem is undecidable, so the answer is one of three, each honest:

- an :class:`~fpgroups.homomorphism.Isomorphism` ``P -> Q`` whose ``verify()`` passed
  (built from Tietze moves with explicit proofs: no solver is trusted; or, between finite
  groups of equal order, found in their regular representations and verified by their
  complete :class:`~fpgroups.cosets.FiniteSolver`: ``verify(solver=fg.FiniteSolver.build)``);
- a :class:`~fpgroups.non_isomorphism.NonIsomorphismCertificate`: an invariant of the group
  that differs, recomputed by a second method before it is returned;
- None: neither was found within the budget.

The search for an isomorphism, cheapest first: simplify both presentations by Tietze moves
(tracked isomorphisms) and compare them up to relabelling and inversion of generators,
cyclic permutation and inversion of relators, duplicates and relator order (a canonical
form); try relabellings under which every relator of each side is proven a consequence of
the other side's relators (one conjugate of a relator, or a traced Dehn reduction to 1);
recognize both as the same standard group (:func:`~fpgroups.recognition.recognize`, then
``iso_P`` followed by ``iso_Q^-1``); and last a meet-in-the-middle search over Nielsen
moves (the changes of generators of recognition's beam search) from both sides, keyed by
the canonical form. Between these, :func:`~fpgroups.non_isomorphism.distinguish` tries
the invariants, and when both groups are finite of the same order
:func:`~fpgroups.finite_isomorphism.finite_isomorphism` searches their regular
representations.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<x, y | x y x = y x y>")
>>> Q = fg.Presentation.parse("<u, v | u^2 = v^3>")
>>> iso = fg.isomorphism(P, Q, max_seconds=10)
>>> iso.verify().proven, P.format(iso.inverse("u"))
(True, 'y x y')
>>> str(fg.isomorphism(fg.examples.get("trefoil").presentation, Q.with_relators(["u^2 v^-5"])))
'homomorphisms to S3: 12 (onto 6) vs 6 (onto 0)'

References
----------
.. [1] C. F. Miller III, *On group-theoretic decision problems and their classification*,
   Princeton 1971 (the isomorphism problem is undecidable).
.. [2] D. F. Holt, B. Eick and E. A. O'Brien, *Handbook of Computational Group Theory*,
   Chapman & Hall 2005, section 9.4 (testing isomorphism of finitely presented groups by
   simplification, invariants and searches for maps).
"""

from __future__ import annotations

import warnings
from itertools import permutations, product

from ._runner import deadline_after, past, seconds_left
from .dehn.algorithm import DehnReduction, DehnSolver
from .errors import InvalidArgumentError, InvalidPresentationError
from .finite_isomorphism import finite_isomorphism
from .homomorphism import Homomorphism, Isomorphism
from .non_isomorphism import NonIsomorphismCertificate, distinguish
from .presentation import Presentation
from .proofs import Consequence, conjugacy_proof
from .recognition import recognize
from .recognition.search import _nielsen_child, _nielsen_moves
from .tietze.moves import relabel, remove_relator, replace_relator
from .tietze.simplification import simplify
from .words import Word

__all__ = ["isomorphism", "MAX_RELABEL_GENERATORS"]

#: Most generators for which every relabelling (n! 2^n of them) is tried.
MAX_RELABEL_GENERATORS = 5

#: Most generators for the relabellings checked relator by relator (each one runs Dehn).
_MAX_CONSEQUENCE_GENERATORS = 4

_EMPTY = Consequence(())


class _OutOfTime(Exception):
    """The budget ran out inside a search (the caller answers None)."""


def isomorphism(P: Presentation, Q: Presentation, max_seconds: float | None = 10.0, *,
                depth: int = 2, beam: int = 8, max_nodes: int = 300
                ) -> Isomorphism | NonIsomorphismCertificate | None:
    """Decide, with proof, whether ``P`` and ``Q`` present isomorphic groups, within a budget.

    Parameters
    ----------
    P, Q : Presentation
    max_seconds : float or None
        Wall-clock budget (default 10 s); the call ends within about 1.1 times it plus
        0.2 s. None: no time bound (every stage ends, bounded by its own limits:
        ``depth``, ``beam``, ``max_nodes``, the index of the low-index subgroups, the
        number of cosets; but the invariants of a large presentation may take long).
    depth : int
        Nielsen moves made from each side in the last search.
    beam : int
        Presentations kept per side and level (the shortest).
    max_nodes : int
        Presentations generated per side by the Nielsen search.

    Returns
    -------
    Isomorphism, NonIsomorphismCertificate or None
        A verified isomorphism ``P -> Q`` (explicit proofs; between finite groups found
        by their regular representations, proven by their finite solvers:
        ``verify(solver=fg.FiniteSolver.build)``); a verified certificate that they
        differ; or None when neither was found (the groups may be isomorphic or not).

    Raises
    ------
    InvalidPresentationError
        ``P`` or ``Q`` is not a Presentation.
    InvalidArgumentError
        A bad ``max_seconds``, ``depth``, ``beam`` or ``max_nodes``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> Z2, F2 = fg.examples.get("Z2").presentation, fg.examples.get("F2").presentation
    >>> cert = fg.isomorphism(Z2, F2)       # sympy's is_isomorphic says True
    >>> cert.invariant, cert.verify().proven
    ('homomorphisms to S3', True)
    """
    for side, R in (("P", P), ("Q", Q)):
        if not isinstance(R, Presentation):
            raise InvalidPresentationError(f"isomorphism needs fpgroups.Presentation objects, "
                                           f"got {type(R).__name__} for {side}")
    deadline = deadline_after(max_seconds)
    for name, value, low in (("depth", depth, 0), ("beam", beam, 1), ("max_nodes", max_nodes, 0)):
        if isinstance(value, bool) or not isinstance(value, int) or value < low:
            raise InvalidArgumentError(f"{name} must be an integer >= {low}, got {value!r}")
    try:
        return _search(P, Q, deadline, depth, beam, max_nodes)
    except _OutOfTime:
        return None


def _search(P, Q, deadline, depth, beam, max_nodes):
    if P == Q:
        return _verified(relabel(P)[1])
    cache: dict = {}
    cert = distinguish(P, Q, invariants=("abelian invariants",),
                       max_seconds=_share(deadline, 4), cache=cache)
    if cert is not None:
        return cert
    P1, to_p1 = simplify(P, max_seconds=_share(deadline, 5))
    Q1, to_q1 = simplify(Q, max_seconds=_share(deadline, 4))
    tables = _Tables(deadline)
    for side, R, iso in ((0, P1, to_p1), (1, Q1, to_q1)):
        found, _ = tables.add(side, R, iso)
        if found is not None:
            return _verified(found)
    found = _consequence_match(P1, to_p1, Q1, to_q1, deadline)
    if found is not None:
        return _verified(found)
    ab = cache.get((P, "abelian invariants"))
    if isinstance(ab, tuple) and 0 not in ab:       # H1 finite: perhaps a finite group
        found = finite_isomorphism(P, Q, max_seconds=_share(deadline, 4))
        if found is not None:       # verified by the finite solvers of both groups
            return found
    rp = recognize(P, max_seconds=_share(deadline, 4))
    rq = recognize(Q, max_seconds=_share(deadline, 3))
    if rp.recognized and rq.recognized and rp.standard == rq.standard:
        return _verified(rp.iso.then(rq.iso.inverted()))
    cert = distinguish(P, Q, max_seconds=_share(deadline, 2), cache=cache)
    if cert is not None:
        return cert
    found = _nielsen_search(tables, [(P1, to_p1)], [(Q1, to_q1)], deadline, depth, beam,
                            max_nodes)
    return None if found is None else _verified(found)


def _share(deadline, parts: int) -> float | None:
    """Return a ``1/parts`` share of the time left (None: no deadline)."""
    left = seconds_left(deadline)
    return None if left is None else left / parts


def _verified(iso: Isomorphism) -> Isomorphism:
    """Return ``iso`` once ``verify()`` proved it (a failure raises: never a wrong map)."""
    iso.verify()
    return iso


# -- canonical forms up to relabelling --------------------------------------------------------
def _canonical(R: Presentation, deadline) -> tuple | None:
    """``(key, order, signs)``: the least relabelling's sorted distinct relator forms.

    Two presentations with the same key differ only by a relabelling and inversion of
    generators, cyclic permutations and inversions of relators, duplicate or trivial
    relators and the order of relators. None when there are too many generators.
    """
    n = R.n_generators
    if n > MAX_RELABEL_GENERATORS:
        return None
    cores = [r.cyclically_reduce().letters for r in R.relators if r]
    best = None
    for k, (order, signs) in enumerate(_relabellings(n)):
        if k & 63 == 63 and past(deadline):
            raise _OutOfTime
        image = [0] * (n + 1)
        for j, (i, s) in enumerate(zip(order, signs, strict=True)):
            image[i] = (j + 1) * s
        forms = tuple(sorted({Word._from_reduced(tuple(image[x] if x > 0 else -image[-x]
                                                       for x in c)).cyclic_normal_form().letters
                              for c in cores}))
        if best is None or forms < best[0]:
            best = (forms, order, signs)
    if best is None:    # unreachable: there is always at least one relabelling
        return None
    return (n, best[0]), best[1], best[2]


def _relabellings(n: int):
    for order in permutations(range(1, n + 1)):
        for signs in product((1, -1), repeat=n):
            yield order, signs


def _to_canonical(R: Presentation, iso: Isomorphism, order, signs):
    """Tietze moves from ``R`` to its canonical form: ``(C, iso then moves)``."""
    names = [f"x{k + 1}" for k in range(R.n_generators)]
    C, step = relabel(R, list(order), list(signs), names)
    iso = iso.then(step)
    seen: set = set()
    drop = []
    for k, r in enumerate(C.relators):
        form = r.cyclic_normal_form()
        if not form or form in seen:
            drop.append(k)
        seen.add(form)
    for k in reversed(drop):
        C, step = remove_relator(C, k)
        iso = iso.then(step)
    for k, r in enumerate(C.relators):
        form = r.cyclic_normal_form()
        if r != form:
            C, step = replace_relator(C, k, form)
            iso = iso.then(step)
    rel_order = sorted(range(len(C.relators)), key=lambda k: C.relators[k].letters)
    if rel_order != list(range(len(C.relators))):
        C, step = relabel(C, relator_order=rel_order)
        iso = iso.then(step)
    return C, iso


class _Tables:
    """Canonical keys met from each side, and the presentation that met each first."""

    def __init__(self, deadline):
        self.deadline = deadline
        self.seen: tuple[dict, dict] = ({}, {})

    def add(self, side: int, R: Presentation, iso: Isomorphism):
        """Record ``R`` (reached by ``iso``); return ``(isomorphism P -> Q or None, new?)``."""
        found = _canonical(R, self.deadline)
        if found is None:
            return None, True
        key, order, signs = found
        if key in self.seen[side]:
            return None, False
        self.seen[side][key] = (R, iso, order, signs)
        other = self.seen[1 - side].get(key)
        if other is None:
            return None, True
        entries = [(R, iso, order, signs), other]
        if side == 1:
            entries.reverse()
        (C1, to_c1), (C2, to_c2) = (_to_canonical(*e) for e in entries)
        if C1 != C2:    # equal keys give equal canonical forms by construction
            return None, True
        return to_c1.then(to_c2.inverted()), True


# -- relabellings whose relators are proven consequences -------------------------------------
def _consequence_match(P1, to_p1, Q1, to_q1, deadline):
    """Find an isomorphism ``P -> Q`` through a relabelling ``P1 -> Q1`` with explicit proofs."""
    n = P1.n_generators
    if n != Q1.n_generators or n > _MAX_CONSEQUENCE_GENERATORS:
        return None
    with warnings.catch_warnings():     # Dehn is used only for the proofs it traces
        warnings.simplefilter("ignore")
        dehn = {0: DehnSolver(P1), 1: DehnSolver(Q1)}
    for k, (order, signs) in enumerate(_relabellings(n)):
        if k & 7 == 7 and past(deadline):
            raise _OutOfTime
        fwd_images = [Word()] * n
        bwd_images = []
        for j, (i, s) in enumerate(zip(order, signs, strict=True)):
            fwd_images[i - 1] = Word._from_reduced(((j + 1) * s,))
            bwd_images.append(Word._from_reduced((i * s,)))
        fwd, bwd = Homomorphism(P1, Q1, fwd_images), Homomorphism(Q1, P1, bwd_images)
        fwd_proofs = _relator_proofs(fwd, dehn[1])
        if fwd_proofs is None:
            continue
        bwd_proofs = _relator_proofs(bwd, dehn[0])
        if bwd_proofs is None:
            continue
        middle = Isomorphism(fwd, bwd, (fwd_proofs, bwd_proofs, (_EMPTY,) * n, (_EMPTY,) * n),
                             "relabelling whose relators are consequences")
        return to_p1.then(middle).then(to_q1.inverted())
    return None


def _relator_proofs(hom: Homomorphism, dehn: DehnSolver):
    """Proofs that every source relator maps to 1, or None when one is not found."""
    out = []
    for r in hom.source.relators:
        proof = _prove_trivial(hom.target, hom._apply(r), dehn)
        if proof is None:
            return None
        out.append(proof)
    return tuple(out)


def _prove_trivial(R: Presentation, w: Word, dehn: DehnSolver) -> Consequence | None:
    """Prove ``w`` trivial in R: a conjugate of a relator, or Dehn's reduction to 1."""
    proof = conjugacy_proof(R, w)
    if proof is not None:
        return proof
    traced = dehn.cyclic_reduce(w, trace=True)
    if not isinstance(traced, DehnReduction) or traced.output:
        return None
    proof = traced.proof.conjugate(traced.conjugator.inverse())
    return proof if proof.proves(R, w) else None


# -- the meet-in-the-middle search over Nielsen moves --------------------------------------------
def _nielsen_search(tables: _Tables, p_front, q_front, deadline, depth, beam, max_nodes):
    """Nielsen children from both sides, level by level, until a canonical form is shared."""
    fronts = [p_front, q_front]
    nodes = [0, 0]

    def simplified(R):
        return simplify(R, max_seconds=seconds_left(deadline), allow_longer=True)

    for _ in range(depth):
        for side in (0, 1):
            children = []
            for R, iso in fronts[side]:
                for move in _nielsen_moves(R.n_generators):
                    if nodes[side] >= max_nodes:
                        break
                    if past(deadline):
                        raise _OutOfTime
                    child = _nielsen_child(R, iso, move, simplified)
                    nodes[side] += 1
                    found, new = tables.add(side, *child)
                    if found is not None:
                        return found
                    if new:
                        children.append(child)
            children.sort(key=lambda c: (c[0].n_generators, c[0].total_length()))
            fronts[side] = children[:beam]
    return None
