"""Name finite groups, with a verified isomorphism to a standard presentation.

The route (issue 16, parts 5 and 6):

1. Simplify ``P`` to ``Q`` by Tietze moves (isomorphism kept). If ``H1`` has a free
   part the group is infinite and nothing is tried here.
2. Prove ``Q`` finite and build its **regular representation**: a coset enumeration over
   the trivial subgroup (:func:`~fpgroups.cosets.enumerate_cosets`, the table re-checked),
   or else a complete rewriting system (Knuth–Bendix) whose irreducible words are the
   elements; each generator acts on them by right multiplication. The order ``N`` is then
   a theorem, and so is every answer of the solver it gives.
3. Compute invariants of the group: ``N``, the number of elements of each order, the
   order of the centre and of the abelianization ``G/G'``; list the standard groups of
   order ``N`` (:mod:`fpgroups.permgroups.standard`: cyclic, dihedral, generalized
   quaternion, S_n, A_n, PSL(2, p), direct products) whose invariants agree.
4. For each candidate ``S``, search permutations ``h_1..h_k`` of ``S``'s permutation group,
   one per generator of ``Q``, with the orders of Q's generators, satisfying Q's relators
   (checked as soon as their letters are assigned) and generating ``S``. Then
   ``q_i -> h_i`` is a homomorphism onto ``S``; as ``|Q| = N = |S|`` it is an isomorphism.
5. Write it as an :class:`~fpgroups.homomorphism.Isomorphism` ``Q -> S``: ``q_i`` goes to
   the Schreier–Sims word of ``h_i`` in S's standard generators, and each standard
   generator to its Schreier–Sims word in the ``h_i``, i.e. in Q's generators. The composite
   ``P -> Q -> S`` is verified (``verify()``) with complete solvers for P and for S; a
   candidate with no such images is refused.

A trivial or cyclic group whose order a complete solver proves is named ``'1'`` or
``'Z/n'`` by the same route (part 6).

Examples
--------
>>> import fpgroups as fg
>>> r = recognize_finite(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^2>"))
>>> r.name, str(r.standard)
('S3', '<s1, s2 | s1^2, s2^2, s1 s2 s1 s2 s1 s2>')
>>> r.iso.verify(solver=r.solver).proven
True

References
----------
C. C. Sims, *Computation with Finitely Presented Groups*, Cambridge 1994 (rewriting systems
and the regular representation); D. F. Holt, B. Eick, E. A. O'Brien, *Handbook of
Computational Group Theory*, CRC 2005, 4.4 (Schreier–Sims) and 9.1 (homomorphisms from
presentations: images satisfying the relators).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import lru_cache, partial

from .._runner import deadline_after, seconds_left
from ..cosets import FiniteSolver, enumerate_cosets
from ..errors import (BudgetExceededError, InvalidArgumentError, InvalidPresentationError,
                      NotProvenError, SolverError, VerificationError)
from ..homomorphism import Homomorphism, Isomorphism, VerificationRecord
from ..invariants.abelian import abelian_invariants
from ..permgroups.group import PermutationGroup
from ..permgroups.permutation import (Permutation, apply_word, compose, invert,
                                       order as perm_order)
from ..permgroups.standard import (MAX_SYMMETRIC_DEGREE, PSL2_PRIMES, StandardGroup,
                                   abelian_group, alternating_group,
                                   dihedral_group, direct_product, psl2, quaternion_group,
                                   symmetric_group, trivial_group)
from ..presentation import Presentation
from ..rewriting.system import RewritingSolver, knuth_bendix
from ..solvers.base import FreeSolver, IsomorphicSolver, Solver
from ..tietze.simplification import simplify
from ..words import Word

__all__ = ["recognize_finite", "FiniteRecognition", "standard_candidates", "MAX_ORDER",
           "DEFAULT_SECONDS"]

#: Groups above this order are not named (the regular representation lists the elements).
MAX_ORDER = 6000
#: The budget of :func:`recognize_finite` when none is given (seconds).
DEFAULT_SECONDS = 3.0
#: Up to this order the isomorphism's words are shortest words (a Cayley-graph search).
SHORTEST_WORDS_ORDER = 2520
#: Coset enumeration may use this many times ``max_order`` rows before giving up.
COSET_FACTOR = 64


@dataclass(frozen=True)
class FiniteRecognition:
    """A finite group named, with the evidence (``Recognition.verification`` in :func:`recognize`).

    Attributes
    ----------
    name : str
    standard : Presentation
    iso : Isomorphism
        ``P -> standard``, verified with ``solver``.
    abelian_invariants : tuple
    order : int
        Proven by the complete solver of the presentation.
    element_orders : dict
        ``{k: number of elements of order k}``.
    centre_order, abelianization_order : int
    method : str
        How finiteness was proven (``'knuth-bendix'``).
    record : VerificationRecord
        What ``iso.verify()`` checked.
    solver : callable
        The decider used to verify (``presentation -> Solver``), for re-verification.
    """

    name: str
    standard: Presentation
    iso: Isomorphism
    abelian_invariants: tuple
    order: int
    element_orders: dict
    centre_order: int
    abelianization_order: int
    method: str
    record: VerificationRecord
    solver: Callable[[Presentation], Solver | None]

    def __str__(self) -> str:
        return str(self.record)

    @property
    def reason(self) -> str:
        """How the name was found, as one line."""
        return (f"finite group of order {self.order} ({self.method}), element orders "
                f"{self.element_orders}, centre of order {self.centre_order}, |G/G'| = "
                f"{self.abelianization_order}; isomorphism verified: {self.record}")


def recognize_finite(P: Presentation, *, max_seconds: float | None = DEFAULT_SECONDS,
                     max_order: int = MAX_ORDER) -> FiniteRecognition | None:
    """Name the finite group of ``P`` with a verified isomorphism, or return None.

    Parameters
    ----------
    P : Presentation
    max_seconds : float or None
        Wall-clock budget for the whole call (None: :data:`DEFAULT_SECONDS`).
    max_order : int
        Groups of larger order are not named.

    Returns
    -------
    FiniteRecognition or None
        None when the group is not shown finite within the budget, is larger than
        ``max_order``, or is none of the standard groups (no guess is ever returned).

    Raises
    ------
    InvalidPresentationError, InvalidArgumentError
        ``P`` is not a Presentation, or a bound is not a positive number.
    """
    if not isinstance(P, Presentation):
        raise InvalidPresentationError(f"recognize_finite needs an fpgroups.Presentation, "
                                       f"got {type(P).__name__}")
    if isinstance(max_order, bool) or not isinstance(max_order, int) or max_order < 1:
        raise InvalidArgumentError(f"max_order must be an int >= 1, got {max_order!r}")
    deadline = deadline_after(DEFAULT_SECONDS if max_seconds is None else max_seconds)
    return _recognize(P, deadline, max_order)


def _left(deadline: float | None) -> float | None:
    return seconds_left(deadline)


def _recognize(P: Presentation, deadline: float | None, max_order: int):
    ab = abelian_invariants(P, max_seconds=_left(deadline))
    if 0 in ab:
        return None                     # H1 infinite: the group is infinite
    Q, simp = simplify(P, max_seconds=_left(deadline))
    if Q.n_generators == 0:             # trivial by Tietze moves: explicit proofs, no solver
        return FiniteRecognition("1", trivial_group().presentation, simp, ab, 1, {1: 1}, 1, 1,
                                 "simplification", simp.verify(), _no_solver)
    reg = _regular_representation(Q, deadline, max_order)
    if reg is None:
        return None
    gens, words, q_solver, method = reg
    N = len(words)
    reg_gens = _Regular(gens, words)
    # abelian when the generators commute (then the centre is everything: no search)
    abelian = all(g[h[0]] == h[g[0]] for i, g in enumerate(gens) for h in gens[i + 1:])
    centre = N if abelian else _centre_order(reg_gens)
    ab_order = math.prod(ab)
    p_solver = IsomorphicSolver(P, simp, q_solver) if Q != P else q_solver
    q_orders = [_order_of_point(reg_gens, g[0]) for g in gens]
    if abelian:     # G = H1: its invariant factors name it (no element orders needed)
        invariants = _invariant_factors(ab)
        specs = [spec for spec in _simple_specs(N)
                 if spec.abelian and spec.name == _abelian_name(invariants)]
        stats = None
    else:
        specs = _specs(N)
        stats = _element_orders(reg_gens)
    spectrum = None if stats is None else frozenset(stats)
    for spec in specs:
        if _left(deadline) == 0.0:
            return None
        if spec.abelian != abelian or (spectrum is not None and spec.spectrum != spectrum):
            continue                    # cheap: no permutation group built
        S = spec.build()
        if stats is not None and (_element_order_statistics(S.name) != stats or
                                  _centre_and_abelianization(S.name) != (centre, ab_order)):
            continue
        images = _find_images(Q, q_orders, S, deadline)
        if images is None:
            continue
        s_solver = _standard_solver(S.presentation, _left(deadline))
        if s_solver is None:
            return None                 # S's word problem undecided: the iso cannot be verified
        iso = simp.then(_isomorphism(Q, S, images))
        solvers = {P: p_solver, Q: q_solver, S.presentation: s_solver}

        def decider(R: Presentation, solvers=solvers):
            return solvers.get(R)

        try:
            record = iso.verify(solver=decider)
        except VerificationError:       # never reached for a correct search; never hidden
            raise
        if stats is None:   # abelian: S is G, and its permutation group is small
            stats = _element_order_statistics(S.name)
        return FiniteRecognition(S.name, S.presentation, iso, ab, N, stats, centre, ab_order,
                                 method, record, decider)
    return None


def _no_solver(R: Presentation) -> None:
    """Return no solver: the decider of an isomorphism whose explicit proofs need none."""
    return None


# -- the regular representation ------------------------------------------------------------------
def _regular_representation(Q: Presentation, deadline: float | None, max_order: int):
    """Return ``(generator permutations, element words, complete solver, method)`` or None.

    Coset enumeration over the trivial subgroup first (half the time left), then a
    complete rewriting system; either proves the order and decides the word problem.
    """
    if Q.n_generators == 0:
        return [], [Word()], FreeSolver(Q), "no generators"
    left = _left(deadline)
    try:
        table = enumerate_cosets(Q, (), max_cosets=COSET_FACTOR * max_order,
                                 max_seconds=DEFAULT_SECONDS / 2 if left is None else left / 2)
    except BudgetExceededError:
        table = None
    if table is not None:
        if table.index > max_order:
            return None
        solver = FiniteSolver(table)
        return list(table.permutations()), list(table.transversal()), solver, \
            "coset-enumeration"
    left = _left(deadline)
    rws = knuth_bendix(Q, max_seconds=DEFAULT_SECONDS if left is None else left)
    if not rws.confluent:
        return None
    try:
        size = rws.size()
        kb_solver = RewritingSolver(rws)
    except (NotProvenError, SolverError):
        return None
    if size == math.inf or size > max_order:
        return None
    N = int(size)
    words = list(rws.normal_forms(N))
    if len(words) != N:                 # the count and the listing disagree: refuse
        return None
    index = {w: k for k, w in enumerate(words)}
    gens = [tuple(index[kb_solver.normal_form(w * Word([j]))] for w in words)
            for j in range(1, Q.n_generators + 1)]
    return gens, words, kb_solver, "knuth-bendix"


class _Regular:
    """A regular representation: generator permutations (and inverses), element words."""

    def __init__(self, gens: list[Permutation], words: list[Word]):
        self.gens = gens
        self.inverses = [invert(g) for g in gens]
        self.words = words

    def walk(self, point: int, word: Word) -> int:
        """Return the point reached from ``point`` by the word (right action)."""
        gens, inverses = self.gens, self.inverses
        for x in word:
            point = gens[x - 1][point] if x > 0 else inverses[-x - 1][point]
        return point


def _order_of_point(reg: _Regular, point: int) -> int:
    """Return the order of the element ``point`` of the regular representation."""
    w = reg.words[point]
    k, x = 1, point
    while x != 0:
        x = reg.walk(x, w)
        k += 1
    return k


def _element_orders(reg: _Regular) -> dict[int, int]:
    counts: dict[int, int] = {}
    for point in range(len(reg.words)):
        k = _order_of_point(reg, point)
        counts[k] = counts.get(k, 0) + 1
    return dict(sorted(counts.items()))


def _centre_order(reg: _Regular) -> int:
    """Count the z with ``z g = g z`` for every generator g (``0^(z g) = 0^(g z)``)."""
    return sum(1 for z in range(len(reg.words))
               if all(g[z] == reg.walk(g[0], reg.words[z]) for g in reg.gens))


def _invariant_factors(ab: tuple) -> tuple[int, ...]:
    """Return the invariant factors ``d1 | d2 | ...`` (each > 1) of a finite abelian group."""
    by_prime: dict[int, list[int]] = {}
    for d in ab:
        n, p = d, 2
        while n > 1:
            if n % p == 0:
                q = 1
                while n % p == 0:
                    n //= p
                    q *= p
                by_prime.setdefault(p, []).append(q)
            p += 1
    k = max((len(v) for v in by_prime.values()), default=0)
    factors = [1] * k
    for powers in by_prime.values():
        powers.sort(reverse=True)
        for i, q in enumerate(powers):
            factors[k - 1 - i] *= q
    return tuple(f for f in factors if f > 1)


def _abelian_name(invariants: tuple[int, ...]) -> str:
    return " x ".join(f"Z/{d}" for d in invariants) if invariants else "1"


# -- candidates ---------------------------------------------------------------------------------
def standard_candidates(order: int) -> Iterator[StandardGroup]:
    """Yield the standard groups of this order, preferred names first, each once.

    Cyclic, then the other abelian groups, S_n, A_n, PSL(2, p), dihedral, generalized
    quaternion, then direct products ``A x B`` with B nonabelian (abelian products are
    listed by their invariant factors).

    Examples
    --------
    >>> [G.name for G in standard_candidates(12)]
    ['Z/12', 'Z/2 x Z/6', 'A4', 'D12', 'Q12', 'Z/2 x S3']
    """
    for spec in _specs(order):
        yield spec.build()


@dataclass(frozen=True)
class _Spec:
    """A candidate before it is built: its name, whether abelian, its set of element orders."""

    name: str
    abelian: bool
    spectrum: frozenset
    make: Callable[[], StandardGroup]

    def build(self) -> StandardGroup:
        return _remember(self.make())


def _divisors(n: int) -> frozenset:
    return frozenset(d for d in range(1, n + 1) if n % d == 0)


def _built_spectrum(G: StandardGroup) -> frozenset:
    return frozenset(_element_order_statistics(_remember(G).name))


def _specs(order: int) -> list[_Spec]:
    """All candidates of this order, each once by name (the first, preferred, wins)."""
    out: dict[str, _Spec] = {}
    for spec in _simple_specs(order) + _product_specs(order):
        out.setdefault(spec.name, spec)
    return list(out.values())


@lru_cache(maxsize=64)
def _simple_specs_cached(order: int) -> tuple[_Spec, ...]:
    specs: list[_Spec] = []
    if order == 1:
        return (_Spec("1", True, frozenset({1}), trivial_group),)
    for inv in _abelian_invariant_lists(order):
        name = _abelian_name(inv)
        specs.append(_Spec(name, True, _divisors(inv[-1]),
                           partial(abelian_group, inv)))
    for n in range(3, MAX_SYMMETRIC_DEGREE + 1):
        if math.factorial(n) == order:
            G = symmetric_group(n)
            specs.append(_Spec(G.name, False, _built_spectrum(G), partial(_same, G)))
        if n >= 4 and math.factorial(n) // 2 == order:
            G = alternating_group(n)
            specs.append(_Spec(G.name, False, _built_spectrum(G), partial(_same, G)))
    for p in PSL2_PRIMES:
        if p * (p * p - 1) // 2 == order:
            G = psl2(p)
            specs.append(_Spec(G.name, False, _built_spectrum(G), partial(_same, G)))
    if order > 6 and order % 2 == 0:        # D6 is S3, listed above
        m = order // 2
        specs.append(_Spec(f"D{order}", False, _divisors(m) | {2},
                           partial(dihedral_group, order)))
    if order >= 8 and order % 4 == 0:
        specs.append(_Spec(f"Q{order}", False, _divisors(order // 2) | {4},
                           partial(quaternion_group, order)))
    return tuple(specs)


def _same(G: StandardGroup) -> StandardGroup:
    return G


def _product(A: _Spec, B: _Spec) -> StandardGroup:
    return direct_product(A.build(), B.build())


def _simple_specs(order: int) -> list[_Spec]:
    return list(_simple_specs_cached(order))


def _product_specs(order: int) -> list[_Spec]:
    """Direct products ``A x B`` with B nonabelian: A abelian, or A nonabelian too."""
    out = []
    for d in range(2, order):
        if order % d:
            continue
        e = order // d
        for B in _simple_specs(e):
            if B.abelian:
                continue
            for A in _simple_specs(d):
                if not A.abelian and (d > e or (d == e and A.name > B.name)):
                    continue
                spectrum = frozenset(math.lcm(x, y) for x in A.spectrum for y in B.spectrum)
                out.append(_Spec(f"{A.name} x {B.name}", False, spectrum,
                                 partial(_product, A, B)))
    return out


def _abelian_invariant_lists(order: int) -> list[tuple[int, ...]]:
    """Return the invariant-factor lists ``d1 | d2 | ...`` of the abelian groups of order."""
    def chains(rest: int, last: int) -> Iterator[tuple[int, ...]]:
        if rest == 1:
            yield ()
            return
        for d in range(2, rest + 1):
            if rest % d == 0 and d % last == 0:
                for tail in chains(rest // d, d):
                    yield (d,) + tail

    return sorted(chains(order, 1), key=lambda t: (len(t), t))


@lru_cache(maxsize=256)
def _element_order_statistics(name: str) -> dict[int, int]:
    return _BUILT[name].group.element_order_statistics()


@lru_cache(maxsize=256)
def _centre_and_abelianization(name: str) -> tuple[int, int]:
    S = _BUILT[name]
    G = S.group
    gens = G.generators
    centre = sum(1 for z in G.elements()
                 if all(compose(z, g) == compose(g, z) for g in gens))
    return centre, S.order // G.derived_subgroup().order()


_BUILT: dict[str, StandardGroup] = {}


def _remember(G: StandardGroup) -> StandardGroup:
    _BUILT.setdefault(G.name, G)
    return _BUILT[G.name]


# -- the search for images ----------------------------------------------------------------------
def _find_images(Q: Presentation, orders: list[int], S: StandardGroup,
                 deadline: float | None) -> list[Permutation] | None:
    """Permutations of S for Q's generators: right orders, relators hold, generate S."""
    G = S.group
    n = Q.n_generators
    if n == 0:
        return [] if S.order == 1 else None
    elements = list(G.elements())
    by_order: dict[int, list[Permutation]] = {}
    for g in elements:
        by_order.setdefault(perm_order(g), []).append(g)
    first = [g for g, _ in G.conjugacy_classes() if perm_order(g) == orders[0]]
    choices = [first] + [by_order.get(orders[j], []) for j in range(1, n)]
    checks: list[list[Word]] = [[] for _ in range(n)]
    for r in Q.relators:
        if r:
            checks[max(abs(x) for x in r) - 1].append(r)
    one = G.identity
    images: list[Permutation] = []
    counter = [0]

    def extend(j: int) -> bool:
        if j == n:
            return PermutationGroup(images, G.degree).order() == S.order
        for h in choices[j]:
            counter[0] += 1
            if counter[0] % 2048 == 0 and _left(deadline) == 0.0:
                return False
            images.append(h)
            if all(apply_word(images, r, G.degree) == one for r in checks[j]) and extend(j + 1):
                return True
            images.pop()
        return False

    return list(images) if extend(0) else None


def _isomorphism(Q: Presentation, S: StandardGroup, images: list[Permutation]) -> Isomorphism:
    """``Q -> S``: Q's generators to words for their images, S's generators back through them."""
    std = S.presentation
    H = PermutationGroup(images, S.group.degree)
    if S.order <= SHORTEST_WORDS_ORDER:     # shortest words: short isomorphisms to read
        in_s, in_h = _shortest(S), H.shortest_words()
        forward = [in_s[h] for h in images]
        backward = [in_h[x] for x in S.group.generators]
    else:                                   # Schreier-Sims words
        forward = [S.group.word(h) for h in images]
        backward = [H.word(x) for x in S.group.generators]
    return Isomorphism(Homomorphism(Q, std, forward), Homomorphism(std, Q, backward),
                       description=f"images in {S.name}'s permutation group satisfying the "
                                   "relators and generating it (orders equal)")


@lru_cache(maxsize=16)
def _shortest_by_name(name: str) -> dict:
    return _BUILT[name].group.shortest_words()


def _shortest(S: StandardGroup) -> dict:
    return _shortest_by_name(_remember(S).name)


_SOLVERS: dict[Presentation, Solver] = {}


def _standard_solver(S: Presentation, seconds: float | None) -> Solver | None:
    """Return a complete solver for a standard presentation (cached: they are few).

    Its regular representation by coset enumeration (A7 and PSL(2,13) have no small
    shortlex rewriting system), else a complete rewriting system.
    """
    if S in _SOLVERS:
        return _SOLVERS[S]
    if S.n_generators == 0:
        return FreeSolver(S)
    seconds = DEFAULT_SECONDS if seconds is None else seconds
    solver: Solver | None = None
    try:
        solver = FiniteSolver(enumerate_cosets(S, (), max_cosets=COSET_FACTOR * MAX_ORDER,
                                               max_seconds=seconds / 2))
    except BudgetExceededError:
        rws = knuth_bendix(S, max_seconds=seconds / 2)
        try:
            solver = RewritingSolver(rws)
        except SolverError:
            return None
    _SOLVERS[S] = solver
    return solver
