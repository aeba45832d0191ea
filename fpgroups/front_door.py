"""The front door: :func:`word_problem` picks the best proven solver for a presentation.

The methods are tried in the order of :data:`METHODS` (a registry of named builders, each
``build(P, budget=..., processes=..., simplify=..., **options) -> Solver | None``):

1. ``standard-form``: a group recognized as ``Z^m x F_k`` gets linear-time normal forms
   through a verified isomorphism;
2. ``knuth-bendix``: an ordering search for a confluent rewriting system on the
   Tietze-simplified presentation, on P itself, and on the simplified one with a generator
   added (:class:`~fpgroups.rewriting.RewritingSolver`, through an
   :class:`~fpgroups.solvers.IsomorphicSolver` when the system is for another
   presentation);
3. ``dehn``: Dehn's algorithm when proven complete (C'(1/6)); with ``dehn_hypothesis=``,
   a hypothesis the caller names that :func:`~fpgroups.dehn.check_dehn` could not refute
   gives Dehn's algorithm with the hypothesis recorded and ``complete=None`` (assumed,
   never reported complete);
4. ``dehn-incomplete``: Dehn's algorithm with ``complete=None`` and an
   :class:`~fpgroups.solvers.IncompleteSolverWarning`.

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
['standard-form', 'knuth-bendix', 'dehn', 'dehn-incomplete']
"""

from __future__ import annotations

import re
import warnings
from collections import OrderedDict
from collections.abc import Callable, Iterator
from typing import Any

from .dehn import DehnSolver, check_dehn
from .errors import FPGroupsError, SolverError
from .homomorphism import set_default_decider
from .invariants import abelian_invariants
from .presentation import Presentation
from .recognition import recognize as _recognize
from .rewriting import RewritingSolver
from .rewriting.ordering_search import (
    candidate_orderings,
    interleave,
    new_generator_jobs,
    search_jobs,
)
from .solvers import (
    DirectProductSolver,
    FreeSolver,
    IncompleteSolverWarning,
    IsomorphicSolver,
    Solver,
)
from .tietze import simplify as _simplify

__all__ = ["word_problem", "METHODS", "clear_cache"]


def word_problem(P: Presentation, budget: float = 2.0, *, processes: int = 1,
                 simplify: bool = True, cache: bool = True, recognize: bool = True,
                 **options) -> Solver:
    """Return the best proven word-problem solver available for ``P`` (the front door).

    1. No relators: free reduction (:class:`FreeSolver`).
    1b. Small torsion-free presentations whose relators lie in the commutator subgroup
       are offered to :func:`fpgroups.recognition`; a group recognized as ``Z^m x F_k``
       (the robots' group is ``Z x F2``) gets linear-time normal forms through the
       verified isomorphism (:class:`~fpgroups.solvers.direct_product.DirectProductSolver`,
       ``method='standard-form'``, canonical and complete). ``recognize=False`` skips it.
    2. Simplify by Tietze moves (tracked isomorphism ``iso: P -> Q``), search orderings for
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

    Parameters
    ----------
    P : Presentation
    budget : float
        Seconds for the Knuth-Bendix searches together (default 2).
    processes : int
        Worker processes for the ordering search (default 1).
    simplify : bool
        Simplify by Tietze moves first (default True).
    cache : bool
        Reuse a cached complete solver for an equal presentation (default True).
    recognize : bool
        Try the standard-form solver of a recognized ``Z^m x F_k`` first (default True).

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
    if isinstance(budget, bool) or not isinstance(budget, (int, float)) or not budget > 0:
        raise SolverError(f"budget must be a positive number of seconds, got {budget!r}")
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
    for name, build in METHODS:
        if name == "standard-form" and not recognize:
            continue
        solver = build(P, budget=budget, processes=processes, simplify=simplify, **options)
        if solver is not None:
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


def _simplified(P: Presentation):
    """``(Q, iso)`` from Tietze simplification, or None when simplification fails."""
    try:
        return _simplify(P)
    except FPGroupsError:
        return None


#: Largest simplified presentation offered to ``recognize`` by the front door (its
#: search grows quickly with the rank: P4, with 6 generators, costs over a second).
_RECOGNIZE_MAX_GENERATORS = 4


def _standard_form_method(P: Presentation, simplify: bool = True, **_) -> Solver | None:
    """Linear-time normal forms when P is recognized as ``Z^m x F_k`` (m >= 1)."""
    simple = _simplified(P) if simplify else None
    Q = simple[0] if simple is not None else P
    if Q.n_generators > _RECOGNIZE_MAX_GENERATORS:
        return None
    invariants = abelian_invariants(Q)
    if len(invariants) != Q.n_generators or any(invariants):
        return None  # relators not all in the commutator subgroup: not Z^m x F_k
    found = _recognize(P)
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


def _knuth_bendix_method(P: Presentation, budget: float = 2.0, processes: int = 1,
                         simplify: bool = True, **_) -> Solver | None:
    """Run one ordering search over three presentations side by side.

    They are the simplified presentation Q, P itself, and Q with a generator added by a
    Tietze move; the first confluent system wins.
    """
    simple = _simplified(P) if simplify else None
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
    found = search_jobs(interleave(*streams), budget, processes=processes, presentation=P)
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


def _dehn_method(P: Presentation, dehn_hypothesis: str | None = None, **_) -> Solver | None:
    """Dehn's algorithm when proven complete on P, or assumed by the caller's opt-in; else None.

    Proven means C'(1/6) (checked by :class:`~fpgroups.dehn.DehnSolver` itself). A
    hypothesis the caller names (``dehn_hypothesis=...``) that ``check_dehn`` could not
    refute gives a solver with ``hypothesis`` recorded and ``complete=None``: the caller
    opted into the assumption, and no answer claims more than Dehn's algorithm proves (True
    when it reduces a word to 1, None otherwise). The counterexample search is not run
    without a hypothesis: it can only refute, never prove.
    """
    solver = DehnSolver(P)
    if solver.complete is True:
        return solver
    if dehn_hypothesis is None:
        return None
    report = check_dehn(P, hypothesis=dehn_hypothesis, max_seconds=2.0)
    if report.complete is False:
        return None
    return DehnSolver(P, hypothesis=f"{dehn_hypothesis} (not refuted by check_dehn: "
                                    f"{report.reason})")


def _dehn_incomplete(P: Presentation, **_) -> Solver | None:
    """Return the last resort: Dehn's algorithm, not known to be complete (with a warning)."""
    warnings.warn(f"no complete word-problem solver was found for {P}: Dehn's algorithm "
                  "answers True when it proves a word trivial and None otherwise "
                  "(complete=None)", IncompleteSolverWarning, stacklevel=3)
    return DehnSolver(P)


#: The methods tried in order for groups with relations: ``(name, build)`` pairs, where
#: ``build(P, **options)`` returns a Solver or None. The first solver returned wins.
METHODS: list[tuple[str, Callable[..., Solver | None]]] = [
    ("standard-form", _standard_form_method),
    ("knuth-bendix", _knuth_bendix_method),
    ("dehn", _dehn_method),
    ("dehn-incomplete", _dehn_incomplete),
]

_CACHE: OrderedDict = OrderedDict()
_CACHE_SIZE = 128

set_default_decider(word_problem)
