"""The front door: :func:`word_problem` picks the best proven solver for a presentation.

The methods are tried in the order of :data:`METHODS` (a registry of named builders, each
``build(P, budget=..., processes=..., simplify=..., **options) -> Solver | None``):

1. ``standard-form``: a group recognized as ``Z^m x F_k`` gets linear-time normal forms
   through a verified isomorphism;
1b. ``garside``: Artin's presentation of a braid group B_n or pure braid group P_n (up to
   relabelling, as given or simplified) gets Garside's normal form
   (:class:`~fpgroups.solvers.BraidSolver`), through a verified isomorphism;
2. ``coset-enumeration``: when the abelianization is finite, Todd–Coxeter over the trivial
   subgroup on the simplified presentation, within :data:`COSET_SHARE` of the budget and at
   most :data:`COSETS_PER_SECOND` cosets a second of budget; the verified regular
   representation gives a canonical, complete :class:`~fpgroups.cosets.FiniteSolver` whose
   normal forms cost one table lookup a letter (first, within a share: after Knuth–Bendix
   nothing is left of the budget, and a small finite group is enumerated in milliseconds;
   on the order-480 presentation with relators of 120 letters enumeration explodes, HLT
   defining 14 million cosets, and completion answers in the rest of the budget);
3. ``knuth-bendix``: an ordering search for a confluent rewriting system on the
   Tietze-simplified presentation, on P itself, and on the simplified one with a generator
   added (:class:`~fpgroups.rewriting.RewritingSolver`, through an
   :class:`~fpgroups.solvers.IsomorphicSolver` when the system is for another
   presentation);
4. ``dehn``: Dehn's algorithm when proven complete (C'(1/6)); with ``dehn_hypothesis=``,
   a hypothesis the caller names that :func:`~fpgroups.dehn.check_dehn` could not refute
   gives Dehn's algorithm with the hypothesis recorded and ``complete=None`` (assumed,
   never reported complete);
5. ``dehn-incomplete``: Dehn's algorithm with ``complete=None`` and an
   :class:`~fpgroups.solvers.IncompleteSolverWarning`.

**Three-valued answers.** Every solver returned answers ``is_identity(w)`` and
``equal(u, v)`` with True only on a proof of equality (a reduction to the empty word, or
equal canonical normal forms), False only on a proof of difference (a complete solver's
verdict, or a separating quotient), and None only when neither is found within the
budget. A solver that is not complete gets a separation oracle
(:class:`~fpgroups.invariants.separation.Separator`, ``separation=True``): when its own
method leaves an answer open it looks for a homomorphism to an abelian or finite group
that separates the words (the abelianization, then the transitive actions of degree <= 7
and PSL(2, p) for p = 7, 11, 13; the quotients found are cached per presentation), and
answers False with that certificate (``solver.decide(u, v)``
returns it, ``solver.decided(u, v)`` tells whether an answer carries one). Its
``complete`` stays what it is.

**One budget.** ``budget`` seconds are one deadline for the whole call, passed to every
method: Tietze simplification gets a fifth of it in steps (:data:`SIMPLIFY_STEPS_PER_SECOND`,
once, shared by the methods), recognition (at most 4 generators, bounded by its node bound)
what it needs, Knuth-Bendix the rest but a reserve for building Dehn's algorithm (built
first when the relators are long); a method that cannot finish in time returns None and
the next one is tried, so the call ends within about 1.1 times the budget plus 0.2 s
(relators up to 10^5 letters).
**Determinism.** Where the answer depends on the budget it depends on work, not on
wall-clock luck: the ordering search is bounded by :data:`KB_STEPS_PER_SECOND` Knuth-Bendix
steps per second of its share :data:`KB_SHARE` of the budget (the wall clock is only a cap,
which a machine slower than that rate would hit), and recognition by its node bound.

Solvers proven complete are cached per presentation (and options), frozen: no caller can
change a solver another caller will be handed. Importing this module registers
:func:`word_problem` as the default decider of :meth:`fpgroups.Isomorphism.verify` and
:meth:`fpgroups.Homomorphism.check_well_defined`
(:func:`~fpgroups.homomorphism.set_default_decider`), so the homomorphism layer never
imports the solvers.

Examples
--------
>>> import fpgroups as fg
>>> s = fg.word_problem(fg.Presentation.parse("<a, b>"))
>>> s.method, s.canonical, s.complete
('free', True, True)
>>> s.equal("a b b^-1", "a"), s.is_identity("a b")
(True, False)
>>> [name for name, _ in METHODS]
['standard-form', 'garside', 'coset-enumeration', 'knuth-bendix', 'dehn', 'dehn-incomplete']
"""

from __future__ import annotations

import re
import warnings
from collections import OrderedDict
from collections.abc import Callable, Iterator
from typing import Any

from ._runner import deadline_after, seconds_left
from .cosets import FiniteSolver, enumerate_cosets
from .dehn import DehnSolver, check_dehn
from .errors import BudgetExceededError, EnumerationBudgetError, FPGroupsError, SolverError
from .homomorphism import set_default_decider
from .invariants import abelian_invariants
from .invariants.separation import DEFAULT_NODES, Separator
from .presentation import Presentation
from .recognition import match_braid_group, recognize_braid_group
from .recognition import recognize as _recognize
from .rewriting import RewritingSolver
from .rewriting.ordering_search import (
    candidate_orderings,
    interleave,
    new_generator_jobs,
    search_jobs,
)
from .solvers import (
    BraidSolver,
    DirectProductSolver,
    FreeSolver,
    IncompleteSolverWarning,
    IsomorphicSolver,
    Solver,
)
from .tietze import simplify as _simplify

__all__ = ["word_problem", "METHODS", "clear_cache", "KB_STEPS_PER_SECOND",
           "SIMPLIFY_STEPS_PER_SECOND", "SEPARATION_SECONDS", "SEPARATION_NODES",
           "COSETS_PER_SECOND", "COSET_SHARE"]


def word_problem(P: Presentation, budget: float = 2.0, *, processes: int = 1,
                 simplify: bool = True, cache: bool = True, recognize: bool = True,
                 separation: bool = True, **options) -> Solver:
    """Return the best proven word-problem solver available for ``P`` (the front door).

    1. No relators: free reduction (:class:`FreeSolver`).
    1b. Small torsion-free presentations whose relators lie in the commutator subgroup
       are offered to :func:`fpgroups.recognition`; a group recognized as ``Z^m x F_k``
       (the robots' group is ``Z x F2``) gets linear-time normal forms through the
       verified isomorphism (:class:`~fpgroups.solvers.direct_product.DirectProductSolver`,
       ``method='standard-form'``, canonical and complete). ``recognize=False`` skips it.
    1c. Artin's presentation of a braid group B_n or a pure braid group P_n (n >= 3), up to
       relabelling, as given or after simplification
       (:func:`~fpgroups.recognition.recognize_braid_group`): Garside's normal form
       (:class:`~fpgroups.solvers.BraidSolver`, ``method='garside'``, canonical and
       complete), through the verified isomorphism. ``recognize=False`` skips it too.
    2. Simplify by Tietze moves (tracked isomorphism ``iso: P -> Q``). When Q's
       abelianization is finite, enumerate Q's elements (Todd–Coxeter) within a share of
       the budget: the verified regular representation gives a
       :class:`~fpgroups.cosets.FiniteSolver` (``method='coset-enumeration'``, canonical
       and complete), through ``iso`` when needed. Otherwise search orderings for
       a confluent rewriting system of Q (then of P itself, then of Q with one generator
       added by a Tietze move); on success a :class:`RewritingSolver`, through ``iso``
       when needed: ``canonical=True, complete=True, method='knuth-bendix'``, certificate
       with the ordering, the rules and the isomorphism.
    3. Otherwise Dehn's algorithm if it is proven complete (``check_dehn`` or C'(1/6)):
       ``canonical=False, complete=True``.
    4. Otherwise Dehn's algorithm with ``complete=None`` and an
       :class:`IncompleteSolverWarning`.

    Words given to and returned by the solver are in P's own generators. Solvers proven
    complete are cached per presentation.

    The answers are three-valued: ``is_identity``/``equal`` return True with a proof of
    equality, False with a proof of difference (a complete solver's, or a separating
    quotient found by the oracle attached to every solver that is not complete), None
    only when neither is found within the oracle's budget (:data:`SEPARATION_SECONDS`,
    :data:`SEPARATION_NODES` per answer). ``solver.decide(u, v)`` gives the certificate.

    Parameters
    ----------
    P : Presentation
    budget : float
        Seconds for the whole call (default 2), one deadline shared by every method (see
        the module's notes); kept within about 1.1 times it plus 0.2 s. The Knuth-Bendix
        search is also bounded by ``KB_STEPS_PER_SECOND * KB_SHARE * budget`` steps, so the same
        input gives the same solver on every run.
    processes : int
        Worker processes for the ordering search (default 1).
    simplify : bool
        Simplify by Tietze moves first (default True).
    cache : bool
        Reuse a cached complete solver for an equal presentation (default True).
    recognize : bool
        Try the standard-form solver of a recognized ``Z^m x F_k`` and Garside's normal form
        of a recognized B_n or P_n first (default True).
    separation : bool
        Attach a separation oracle to a solver that is not complete (default True), so
        that it answers False with a separating quotient where one is found.

    Raises
    ------
    SolverError
        When no available method can build a solver for ``P``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> s = fg.word_problem(fg.examples.get("robots3").presentation)
    >>> s.method, s.canonical, s.complete
    ('standard-form', True, True)
    >>> s.equal("d a c d^-1", "a c")
    True
    >>> fg.word_problem(fg.examples.get("robots3").presentation, recognize=False).method
    'knuth-bendix'
    """
    if not isinstance(P, Presentation):
        raise SolverError(f"word_problem needs an fpgroups.Presentation, got {type(P).__name__}")
    if (isinstance(budget, bool) or not isinstance(budget, (int, float)) or not budget > 0
            or budget == float("inf")):
        raise SolverError(f"budget must be a positive number of seconds, got {budget!r}")
    deadline = deadline_after(budget, "budget")
    if isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
        raise SolverError(f"processes must be a positive integer, got {processes!r}")
    if P.is_free():
        return FreeSolver(P)._frozen()
    # a solver certified by a caller's hypothesis must not answer later calls that did
    # not name it: the hypothesis is part of the key
    key = (P, recognize, options.get("dehn_hypothesis"))
    if cache and key in _CACHE:
        _CACHE.move_to_end(key)
        return _CACHE[key]
    shared = _Shared(P, budget, deadline, simplify)
    if P.total_length() > _DEHN_FIRST_LETTERS:
        shared.dehn()   # the fallback, linear in the relators: built first, inside the budget
    for name, build in METHODS:
        if name in ("standard-form", "garside") and not recognize:
            continue
        solver = build(P, budget=budget, processes=processes, simplify=simplify,
                       deadline=deadline, shared=shared, **options)
        if solver is not None:
            if separation and solver.complete is not True:
                solver.with_separation(Separator(P, SEPARATION_SECONDS, SEPARATION_NODES))
            solver._frozen()
            if cache and solver.complete is True:
                _CACHE[key] = solver
                while len(_CACHE) > _CACHE_SIZE:
                    _CACHE.popitem(last=False)
            return solver
    raise SolverError(f"no word-problem method is available for {P}")


def clear_cache() -> None:
    """Forget every cached solver (the next call builds afresh)."""
    _CACHE.clear()


#: Budget of the separation oracle per undecided answer: a wall-clock cap, and the search
#: nodes (work: the same answer on every run) it may add to the presentation's cached
#: family of quotients (which every later answer reuses).
SEPARATION_SECONDS, SEPARATION_NODES = 1.0, DEFAULT_NODES

#: Knuth-Bendix steps per second of ``budget`` that the front door's ordering search may
#: take (a work bound, so the answer does not depend on the machine's load; a machine slower
#: than this rate is stopped by the wall-clock deadline instead). This machine does about
#: 1.3 million a second; at 350,000 the robots' groups P4 and CoordinationSpace(4) and the
#: genus-2 scene lost their confluent systems at the default budget of 2 s.
KB_STEPS_PER_SECOND = 700_000

#: Tietze simplification steps (candidate moves examined) per second of the simplification's
#: share; the wall-clock cap is three times that share, so on any machine up to three times
#: slower than the nominal rate the steps, not the clock, decide where it stops.
SIMPLIFY_STEPS_PER_SECOND = 300_000

#: Shares of the budget: simplification, and the reserve kept for
#: Dehn's algorithm at the end (at most; see :meth:`_Shared.dehn_reserve`).
SIMPLIFY_SHARE, DEHN_RESERVE_SHARE = 0.2, 0.25

#: Share of the budget that the ordering search's steps stand for (at
#: :data:`KB_STEPS_PER_SECOND`): what is left after simplification and a margin.
KB_SHARE = 0.6


#: Presentations longer than this (total relator length) get Dehn's algorithm, the fallback
#: whose construction is linear in the relators, built first so the others get what is left.
_DEHN_FIRST_LETTERS = 1_000


class _Shared:
    """What the methods of one :func:`word_problem` call share: the deadline and two builds.

    The Tietze simplification (within ``SIMPLIFY_SHARE`` of the budget) and the Dehn
    solver (linear in the relators) are built at most once per call.
    """

    def __init__(self, P: Presentation, budget: float, deadline: float | None,
                 simplify: bool):
        self.P, self.budget, self.deadline, self.simplify = P, budget, deadline, simplify
        self._simple: Any = None
        self._dehn: DehnSolver | None = None

    def left(self) -> float:
        """Return the seconds left until the deadline (never negative)."""
        left = seconds_left(self.deadline)
        return float("inf") if left is None else left

    def simplified(self):
        """``(Q, iso)`` from Tietze simplification (once), or None when it fails or is off."""
        if not self.simplify:
            return None
        steps = int(SIMPLIFY_STEPS_PER_SECOND * SIMPLIFY_SHARE * self.budget)
        if self._simple is None and self.P.total_length() > steps:
            self._simple = False    # reading the relators alone would spend the steps
        if self._simple is None:
            try:
                self._simple = _simplify(
                    self.P, allow_longer=True, max_steps=steps,
                    max_seconds=min(self.left(), 3 * SIMPLIFY_SHARE * self.budget))
            except FPGroupsError:
                self._simple = False
        return self._simple or None

    def dehn(self) -> DehnSolver:
        """Return Dehn's algorithm for P (built once)."""
        if self._dehn is None:
            self._dehn = DehnSolver(self.P)
        return self._dehn

    def dehn_reserve(self) -> float:
        """Return the seconds kept for building Dehn's algorithm (about linear in the relators)."""
        if self._dehn is not None:
            return 0.0
        letters = sum(len(r) for r in self.P.relators)
        return min(DEHN_RESERVE_SHARE * self.budget, 0.02 + 4e-6 * letters)


def _shared_of(P: Presentation, options: dict) -> _Shared:
    """Return the call's :class:`_Shared` (a fresh one for a builder called on its own)."""
    shared = options.get("shared")
    if shared is None:
        budget = options.get("budget", 2.0)
        shared = _Shared(P, budget, deadline_after(budget, "budget"),
                         options.get("simplify", True))
    return shared


#: Largest simplified presentation offered to ``recognize`` by the front door (its
#: search grows quickly with the rank: P4, with 6 generators, costs over a second).
_RECOGNIZE_MAX_GENERATORS = 4


def _standard_form_method(P: Presentation, **options) -> Solver | None:
    """Linear-time normal forms when P is recognized as ``Z^m x F_k`` (m >= 1)."""
    shared = _shared_of(P, options)
    simple = shared.simplified()
    Q = simple[0] if simple is not None else P
    if Q.n_generators > _RECOGNIZE_MAX_GENERATORS:
        return None
    try:
        invariants = abelian_invariants(Q, max_seconds=shared.left())
    except BudgetExceededError:
        return None
    if len(invariants) != Q.n_generators or any(invariants):
        return None  # relators not all in the commutator subgroup: not Z^m x F_k
    # bounded by its own node bound (work, the same on every run); the clock only caps it at
    # the deadline less the reserves, so load does not change which method answers
    found = _recognize(P, max_seconds=max(0.0, shared.left() - shared.dehn_reserve()
                                          - 0.05 * shared.budget))
    if found.name is None:
        return None
    m, k = _direct_product_shape(found.name)
    if m is None or m == 0:
        return None
    return IsomorphicSolver(P, found.iso, DirectProductSolver(found.standard, m))


def _direct_product_shape(name: str) -> tuple[int | None, int]:
    """(m, k) for the names 'Z^m', 'Z x Fk', 'Z^m x Fk' that recognize gives, else (None, 0)."""
    match = re.fullmatch(r"Z(?:\^(\d+))?(?: x F(\d+))?", name)
    if match is None or name == "Z":
        return None, 0
    return int(match.group(1) or 1), int(match.group(2) or 0)


def _garside_method(P: Presentation, **options) -> Solver | None:
    """Garside's normal form when P is Artin's presentation of B_n or P_n (n >= 3).

    Up to relabelling, as given or after the call's simplification
    (:func:`~fpgroups.recognition.recognize_braid_group`, a cheap count check first); the
    :class:`~fpgroups.solvers.BraidSolver` goes through the verified isomorphism.
    """
    simple = None
    if match_braid_group(P, small=True) is not None:     # as given (a cheap count check first)
        try:
            return BraidSolver(P)                        # Artin's presentation itself
        except SolverError:
            pass                                         # relabelled: through the isomorphism
    else:                                                # or after simplification
        simple = _shared_of(P, options).simplified()
        if simple is None or match_braid_group(simple[0], small=True) is None:
            return None
    found = recognize_braid_group(P, simplified=simple)
    if found.name is None:
        return None
    inner = BraidSolver(found.standard, kind=found.name[0])
    return IsomorphicSolver(P, found.iso, inner)


def _knuth_bendix_method(P: Presentation, budget: float = 2.0, processes: int = 1,
                         **options) -> Solver | None:
    """Run one ordering search over three presentations side by side.

    They are the simplified presentation Q, P itself, and Q with a generator added by a
    Tietze move; the first confluent system wins. The search is bounded by
    ``KB_STEPS_PER_SECOND * KB_SHARE * budget`` steps and by the deadline less the Dehn
    reserve.
    """
    shared = _shared_of(P, options)
    simple = shared.simplified()
    # the race stops within its steps; 5 per cent of the budget covers building the solver
    seconds = shared.left() - shared.dehn_reserve() - 0.05 * budget
    if seconds <= 0:
        return None
    isos: dict[int, Any] = {}
    streams: list[Iterator[tuple[Presentation, Any]]] = []
    base = P
    if simple is not None and simple[0] != P:
        base, iso = simple
        if base.is_free():
            return IsomorphicSolver(P, iso, FreeSolver(base))
        isos[id(base)] = iso
        streams.append((base, o) for o in candidate_orderings(base))
    isos[id(P)] = None
    streams.append((P, o) for o in candidate_orderings(P))
    added: dict[int, Any] = {}
    streams.append(new_generator_jobs(base, added))
    found = search_jobs(interleave(*streams), seconds, processes=processes, presentation=P,
                        max_steps=int(KB_STEPS_PER_SECOND * KB_SHARE * budget))
    if not found.confluent:
        return None
    Q = found.presentation
    inner = RewritingSolver(found.system, found)
    if id(Q) in isos:
        iso = isos[id(Q)]
    else:
        step = added[id(Q)]
        iso = step if base is P else isos[id(base)].then(step)
    return inner if iso is None else IsomorphicSolver(P, iso, inner)


#: Most cosets the front door's enumeration may define per second of budget (a work bound:
#: the same presentation gets the same answer on every run unless the clock stops it first).
COSETS_PER_SECOND = 50_000

#: Share of the budget the coset enumeration may take (before Knuth-Bendix), for relators of
#: at most :data:`COSET_SHARE_LETTERS` letters in all (in proportion beyond).
COSET_SHARE, COSET_SHARE_LETTERS = 0.25, 200


def _coset_enumeration_method(P: Presentation, budget: float = 2.0, **options
                              ) -> Solver | None:
    """Enumerate the elements (Todd–Coxeter) when the abelianization is finite."""
    shared = _shared_of(P, options)
    simple = shared.simplified()
    Q, iso = simple if simple is not None else (P, None)
    if Q.total_length() >= P.total_length():
        Q, iso = P, None    # Todd-Coxeter is faster on short relators than on few generators
    # the share shrinks with the relators' length, which every coset pays for (the
    # order-480 group with relators of 120 letters: HLT defines 14 million cosets)
    share = COSET_SHARE * min(1.0, COSET_SHARE_LETTERS / max(1, Q.total_length()))
    end = shared.left() - share * budget     # what is left when the share is spent
    try:
        invariants = abelian_invariants(Q, max_seconds=max(0.0, shared.left() - end))
    except BudgetExceededError:
        return None
    if 0 in invariants:
        return None     # Z is a quotient: infinite
    # the table's verification and numbering after the run cost about a tenth of it
    seconds = 0.85 * min(shared.left() - end,
                         shared.left() - shared.dehn_reserve() - 0.05 * budget)
    if seconds <= 0.01:
        return None
    try:
        table = enumerate_cosets(Q, max_seconds=seconds,
                                 max_cosets=max(1000, int(COSETS_PER_SECOND * share * budget)))
    except EnumerationBudgetError:
        return None
    inner = FiniteSolver(table)
    return inner if iso is None or Q == P else IsomorphicSolver(P, iso, inner)


def _dehn_method(P: Presentation, dehn_hypothesis: str | None = None, **options
                 ) -> Solver | None:
    """Dehn's algorithm when proven complete on P, or assumed by the caller's opt-in; else None.

    Proven means C'(1/6) (checked by :class:`~fpgroups.dehn.DehnSolver` itself). A
    hypothesis the caller names (``dehn_hypothesis=...``) that ``check_dehn`` could not
    refute gives a solver with ``hypothesis`` recorded and ``complete=None``: the caller
    opted into the assumption, and no answer claims more than Dehn's algorithm proves (True
    when it reduces a word to 1, None otherwise). The counterexample search is not run
    without a hypothesis: it can only refute, never prove.
    """
    shared = _shared_of(P, options)
    solver = shared.dehn()
    if solver.complete is True:
        return solver
    if dehn_hypothesis is None:
        return None
    left = shared.left()
    if left <= 0.01:
        return None         # no time to look for a counterexample: the hypothesis is unchecked
    report = check_dehn(P, hypothesis=dehn_hypothesis, max_seconds=min(2.0, left))
    if report.complete is False:
        return None
    return DehnSolver(P, hypothesis=f"{dehn_hypothesis} (not refuted by check_dehn: "
                                    f"{report.reason})")


def _brief(P: Presentation) -> str:
    """Return ``str(P)``, or a short description when it is long (a warning stays short)."""
    if P.total_length() <= 1000:
        return str(P)
    return (f"a presentation with {P.n_generators} generators and {len(P.relators)} relators "
            f"of total length {P.total_length()}")


def _dehn_incomplete(P: Presentation, **options) -> Solver | None:
    """Return the last resort: Dehn's algorithm, not known to be complete (with a warning)."""
    warnings.warn(f"no complete word-problem solver was found for {_brief(P)}: Dehn's algorithm "
                  "answers True when it proves a word trivial, False when a separating "
                  "quotient proves it nontrivial (the front door's separation oracle), "
                  "and None otherwise (complete=None)", IncompleteSolverWarning,
                  stacklevel=3)
    return _shared_of(P, options).dehn()


#: The methods tried in order for groups with relations: ``(name, build)`` pairs, where
#: ``build(P, **options)`` returns a Solver or None. The first solver returned wins.
METHODS: list[tuple[str, Callable[..., Solver | None]]] = [
    ("standard-form", _standard_form_method),
    ("garside", _garside_method),
    ("coset-enumeration", _coset_enumeration_method),
    ("knuth-bendix", _knuth_bendix_method),
    ("dehn", _dehn_method),
    ("dehn-incomplete", _dehn_incomplete),
]

_CACHE: OrderedDict = OrderedDict()
_CACHE_SIZE = 128

set_default_decider(word_problem)
