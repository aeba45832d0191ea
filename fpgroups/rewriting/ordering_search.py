"""Search for an ordering under which Knuth-Bendix completion finishes.

Whether completion terminates depends on the ordering: Z x F2 completes with 14 rules
under shortlex ``a A p P q Q`` and never under ``a p q A P Q``; the robots' presentation,
the surface groups and BS(1,2) complete under wreath orderings and never under shortlex
(DESIGN.md). :func:`search_orderings` runs many completions side by side, round-robin
with doubling time slices (so a quick success is found quickly, whatever its place in the
list), and keeps the first confluent system. With ``processes=2`` the candidates are
split between two forked worker processes.

Candidates, in order: shortlex ``a A b B ...``; the recursive (wreath) orderings with the
generators in order and reversed; shortlex with the generators reversed; then the other
recursive orderings and shortlex letter orders, permutation by permutation.

Examples
--------
>>> import fpgroups as fg
>>> from fpgroups.rewriting.ordering_search import search_orderings
>>> found = search_orderings(fg.examples.get("surface2").presentation, budget=2.0)
>>> found.confluent, found.ordering.describe(found.presentation.generators)
(True, 'wreath a A << b B << c C << d D')
"""

from __future__ import annotations

import itertools
import os
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

from ..errors import FPGroupsError
from ..presentation import Presentation
from ..tietze.moves import add_generator
from .completion import KnuthBendix
from .orderings import Ordering, ShortLex, Wreath, index_letter
from .system import RewritingSystem

__all__ = ["search_orderings", "search_jobs", "search_with_new_generator", "interleave",
           "new_generator_jobs", "new_generator_presentations",
           "candidate_orderings", "OrderingSearch", "Attempt"]


@dataclass(frozen=True)
class Attempt:
    """One ordering tried: its description, rules reached, seconds spent, outcome."""

    ordering: str
    rules: int
    seconds: float
    outcome: str  # 'confluent', 'running' (not finished when the search ended), 'dropped'


@dataclass(frozen=True)
class OrderingSearch:
    """The result of :func:`search_orderings`.

    Attributes
    ----------
    presentation : Presentation
    system : RewritingSystem or None
        The first confluent system found (None when the budget ran out).
    ordering : Ordering or None
        The ordering that won.
    seconds : float
        Wall-clock time of the search.
    attempts : tuple of Attempt
        Every ordering tried, in order of the candidate list.
    """

    presentation: Presentation
    system: RewritingSystem | None
    ordering: Ordering | None
    seconds: float
    attempts: tuple[Attempt, ...] = field(default=())

    @property
    def confluent(self) -> bool:
        """True when some ordering gave a confluent system."""
        return self.system is not None and self.system.confluent

    def describe(self) -> str:
        """One line: which ordering won, how many rules, how long."""
        if not self.confluent:
            return f"no confluent system after {len(self.attempts)} orderings in " \
                   f"{self.seconds * 1000:.1f} ms"
        return (f"{self.ordering.describe(self.presentation.generators)}: "
                f"{len(self.system)} rules in {self.seconds * 1000:.1f} ms")


def candidate_orderings(P: Presentation) -> Iterator[Ordering]:
    """The orderings to try, most promising first (lazy; n! grows fast).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
    >>> [o.describe(P.generators) for o in candidate_orderings(P)][:3]
    ['shortlex a < A < b < B', 'wreath a A << b B', 'wreath b B << a A']
    """
    gens = P.generators
    n = len(gens)
    seen: set[Ordering] = set()

    def fresh(o):
        if o in seen:
            return False
        seen.add(o)
        return True

    first = [ShortLex.default(n)]
    if n:
        first += [Wreath.recursive(gens), Wreath.recursive(gens, gens[::-1]),
                  ShortLex.from_order(gens, gens[::-1])]
    for o in first:
        if fresh(o):
            yield o
    for perm in itertools.permutations(gens):
        for o in (Wreath.recursive(gens, perm), ShortLex.from_order(gens, perm)):
            if fresh(o):
                yield o


def search_orderings(P: Presentation, budget: float = 2.0, *, processes: int = 1,
                     max_rules: int = 4000, quantum: float = 0.0005,
                     orderings: list[Ordering] | None = None) -> OrderingSearch:
    """Run Knuth-Bendix under many orderings at once; keep the first confluent system.

    Parameters
    ----------
    P : Presentation
    budget : float
        Wall-clock seconds for the whole search.
    processes : int
        1 (default) runs in this process; 2 or more fork worker processes that share the
        candidates (POSIX only; falls back to 1 elsewhere).
    max_rules : int
        A completion that grows past this many rules is dropped.
    quantum : float
        First time slice per ordering (seconds); slices double every round, and each
        round admits more candidates.
    orderings : list of Ordering, optional
        Try these instead of :func:`candidate_orderings`.

    Returns
    -------
    OrderingSearch
    """
    if not isinstance(P, Presentation):
        raise FPGroupsError(f"search_orderings needs a Presentation, got {type(P).__name__}")
    cands = iter(orderings) if orderings is not None else candidate_orderings(P)
    return search_jobs(((P, o) for o in cands), budget, processes=processes,
                       max_rules=max_rules, quantum=quantum, presentation=P)


def search_jobs(jobs: Iterable[tuple[Presentation, Ordering]], budget: float = 2.0, *,
                processes: int = 1, max_rules: int = 4000, quantum: float = 0.0005,
                presentation: Presentation | None = None) -> OrderingSearch:
    """Like :func:`search_orderings`, over (presentation, ordering) pairs of several
    presentations at once (for instance a presentation and its simplification).

    The winning system's ``presentation`` says which presentation it is for; the
    result's ``presentation`` is that one (or ``presentation`` when nothing won).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("heisenberg").presentation
    >>> Q, iso = fg.simplify(P)
    >>> jobs = interleave(((Q, o) for o in candidate_orderings(Q)),
    ...                   ((P, o) for o in candidate_orderings(P)))
    >>> search_jobs(jobs, budget=2.0).presentation == P
    True
    """
    start = time.perf_counter()
    if processes > 1 and hasattr(os, "fork"):
        found, attempts = _parallel(jobs, budget, processes, max_rules, quantum)
    else:
        found, attempts = _round_robin(jobs, budget, max_rules, quantum)
    seconds = time.perf_counter() - start
    if found is None:
        return OrderingSearch(presentation, None, None, seconds, tuple(attempts))
    return OrderingSearch(found.presentation, found, found.ordering, seconds,
                          tuple(attempts))


def interleave(*iterables: Iterable) -> Iterator:
    """Round-robin merge of iterables (``interleave('ab', 'xyz') -> a x b y z``).

    Examples
    --------
    >>> "".join(interleave("ab", "xyz"))
    'axbyz'
    """
    its = [iter(it) for it in iterables]
    while its:
        for it in list(its):
            try:
                yield next(it)
            except StopIteration:
                its.remove(it)


def _round_robin(jobs, budget, max_rules, quantum, worker=0, workers=1):
    """The scheduler: round r runs 2 + 2r candidates for ``quantum * 2^r`` seconds each."""
    deadline = time.perf_counter() + budget
    jobs = itertools.islice(jobs, worker, None, workers)
    active: list[KnuthBendix] = []
    attempts: dict[int, list] = {}
    exhausted = False
    slice_ = quantum
    rnd = 0
    while time.perf_counter() < deadline:
        want = 2 + 2 * rnd
        while not exhausted and len(active) < want:
            job = next(jobs, None)
            if job is None:
                exhausted = True
                break
            P, o = job
            kb = KnuthBendix(P, o, max_rules=max_rules)
            attempts[id(kb)] = [_label(P, o), 0, 0.0, "running"]
            active.append(kb)
        if not active:
            break
        for kb in list(active):
            left = deadline - time.perf_counter()
            if left <= 0:
                break
            kb.run_for(min(slice_, left))
            rec = attempts[id(kb)]
            rec[1], rec[2] = len(kb.rules), kb.elapsed
            if kb.finished and kb.confluent:
                rec[3] = "confluent"
                return RewritingSystem.from_runner(kb), _attempts(attempts)
            if kb.stopped_by in ("max_rules", "max_length") or kb.finished:
                rec[3] = "dropped"
                active.remove(kb)
        slice_ *= 2
        rnd += 1
    return None, _attempts(attempts)


def _label(P: Presentation, o: Ordering) -> str:
    return f"{o.describe(P.generators)} on {P}" if len(str(P)) < 120 else \
        f"{o.describe(P.generators)} on {P.n_generators} generators"


def _attempts(records: dict) -> list[Attempt]:
    return [Attempt(*rec) for rec in records.values()]


def _parallel(jobs, budget, processes, max_rules, quantum):
    """Fork workers over disjoint slices of the candidates; the first success wins."""
    import pickle
    import select
    jobs = list(itertools.islice(jobs, 5000))
    pipes, pids = [], []
    for w in range(processes):
        r, wfd = os.pipe()
        pid = os.fork()
        if pid == 0:  # worker: search its share, send the result, exit without cleanup
            os.close(r)
            code = 0
            try:
                found, attempts = _round_robin(iter(jobs), budget, max_rules, quantum,
                                               w, processes)
                if found is None:
                    data = pickle.dumps((None, None, None, 0.0, attempts))
                else:
                    which = next(i for i, (Q, _) in enumerate(jobs)
                                 if Q is found.presentation)
                    data = pickle.dumps((dict(found._table), which, found.ordering,
                                         found.elapsed, attempts))
                with os.fdopen(wfd, "wb") as f:
                    f.write(data)
            except BaseException:
                code = 1
            os._exit(code)
        os.close(wfd)
        pipes.append(r)
        pids.append(pid)
    result, attempts = None, []
    buffers = {r: b"" for r in pipes}
    open_pipes = list(pipes)
    try:
        while open_pipes and result is None:
            ready, _, _ = select.select(open_pipes, [], [], budget + 1.0)
            if not ready:
                break
            for r in ready:
                chunk = os.read(r, 1 << 20)
                if chunk:
                    buffers[r] += chunk
                    continue
                open_pipes.remove(r)
                try:
                    rules, which, ordering, elapsed, att = pickle.loads(buffers[r])
                except Exception:
                    continue
                attempts += att
                if rules is not None and result is None:
                    result = _system_from_table(jobs[which][0], rules, ordering, elapsed)
    finally:
        for pid in pids:
            try:
                os.kill(pid, 9)
            except ProcessLookupError:
                pass
            try:
                os.waitpid(pid, 0)
            except ChildProcessError:
                pass
        for r in pipes:
            os.close(r)
    return result, attempts


def _system_from_table(P, table, ordering, elapsed):
    """A system rebuilt from a worker's rules: confluence re-verified here (not trusted);
    the rules come from our own completion of P in the worker, so they hold in P."""
    rules = [(tuple(index_letter(ord(c)) for c in lhs),
              tuple(index_letter(ord(c)) for c in rhs)) for lhs, rhs in table.items()]
    return RewritingSystem(P, rules, ordering, confluent=None, elapsed=elapsed,
                            _derived=True)


def search_with_new_generator(P: Presentation, budget: float = 1.0, *,
                              max_word_length: int = 3, orderings_per_word: int = 4,
                              name: str = "z"):
    """Add a generator ``z = w`` by a Tietze move, then search orderings; first success wins.

    The words ``w`` tried are the cyclic subwords of length 2, then 3 (up to
    ``max_word_length``) of the relators (see :func:`new_generator_presentations`); for
    each, the first ``orderings_per_word`` candidate orderings run side by side. This
    finds finite confluent systems that no ordering of the original presentation gives:
    B3 = <x, y | x y x = y x y> completes with 8 rules after adding ``z = x y``.

    Returns
    -------
    (OrderingSearch, Isomorphism) or None
        The search on the new presentation and the isomorphism ``P -> Q``; None when no
        candidate completed within the budget.

    Examples
    --------
    >>> import fpgroups as fg
    >>> found, iso = search_with_new_generator(fg.examples.get("B3").presentation)
    >>> found.confluent, iso.target.n_generators
    (True, 3)
    """
    isos: dict[int, object] = {}
    jobs = new_generator_jobs(P, isos, max_word_length, orderings_per_word, name)
    found = search_jobs(jobs, budget, presentation=P)
    if not found.confluent:
        return None
    return found, isos[id(found.presentation)]


def new_generator_jobs(P: Presentation, isos: dict, max_word_length: int = 3,
                       orderings_per_word: int = 4, name: str = "z") -> Iterator:
    """(presentation, ordering) jobs for P with one generator added; fills ``isos``.

    ``isos[id(Q)]`` is the Tietze isomorphism ``P -> Q`` of each presentation yielded.
    """
    for Q, iso in new_generator_presentations(P, max_word_length, name):
        isos[id(Q)] = iso
        for o in itertools.islice(candidate_orderings(Q), orderings_per_word):
            yield Q, o


def new_generator_presentations(P: Presentation, max_word_length: int = 3,
                                name: str = "z") -> Iterator:
    """``(Q, iso)`` for each Tietze move adding ``name = w``, w a cyclic subword of a relator.

    Words of length 2 come first, then 3, and so on up to ``max_word_length``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> Q, iso = next(new_generator_presentations(fg.Presentation.parse("<x, y | x y x = y x y>")))
    >>> str(Q)
    '<x, y, z | x y x y^-1 x^-1 y^-1, z y^-1 x^-1>'
    """
    while name in P.generators:
        name += "_"
    seen: set = set()
    for length in range(2, max_word_length + 1):
        for r in P.relators:
            t = r.cyclically_reduce().letters
            if len(t) <= length:
                continue
            doubled = t + t
            for i in range(len(t)):
                w = doubled[i:i + length]
                if w in seen or any(w[j] == -w[j + 1] for j in range(length - 1)):
                    continue
                seen.add(w)
                yield add_generator(P, name, list(w))
