"""Search for an ordering under which Knuth-Bendix completion finishes.

Whether completion terminates depends on the ordering: Z x F2 completes with 14 rules
under shortlex ``a A p P q Q`` and never under ``a p q A P Q``; the robots' presentation,
the surface groups and BS(1,2) complete under wreath orderings and never under shortlex
(docs/ARCHITECTURE.md). :func:`search_orderings` runs many completions side by side
(:class:`OrderingRace`), round-robin with doubling slices of work (so a quick success is
found quickly, whatever its place in the list), and keeps the first confluent system in a
fixed priority, so the answer does not depend on the machine's speed or load. With
``processes=2`` the candidates are split between two forked worker processes, and the
winner is chosen by the same priority.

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

from .._runner import OutOfBudget, Runner, budget_exceeded, check_on_budget
from ..errors import InvalidArgumentError
from ..presentation import Presentation
from ..tietze.moves import add_generator
from .completion import KnuthBendix
from .orderings import Ordering, ShortLex, Wreath, index_letter
from .system import RewritingSystem

__all__ = ["search_orderings", "search_jobs", "search_with_new_generator", "interleave",
           "new_generator_jobs", "new_generator_presentations",
           "candidate_orderings", "OrderingSearch", "OrderingRace", "Attempt",
           "STEPS_PER_SECOND"]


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
    """Yield the orderings to try, most promising first (lazy; n! grows fast).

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

    first: list[Ordering] = [ShortLex.default(n)]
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
                     orderings: list[Ordering] | None = None,
                     on_budget: str = "return") -> OrderingSearch:
    """Run Knuth-Bendix under many orderings at once; keep the first confluent system.

    The completions share the budget round-robin in slices of *work*, not of seconds
    (see :class:`OrderingRace`), and the winner is the first confluent one in a fixed
    priority (earliest round, then earliest candidate): the same presentation gives the
    same ordering and rules on every run and every machine, with ``processes=1`` or more,
    as long as the budget suffices (a budget too small can only turn the answer into
    "nothing found").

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
        First slice per ordering, in seconds of work at a nominal rate of
        :data:`STEPS_PER_SECOND` Knuth-Bendix steps; slices double every round, and each
        round admits more candidates.
    orderings : list of Ordering, optional
        Try these instead of :func:`candidate_orderings`.
    on_budget : {'return', 'raise'}
        When no confluent system is found within ``budget`` (or every candidate was
        dropped at ``max_rules``): ``'return'`` (default) the unsuccessful result,
        ``'raise'`` a :class:`~fpgroups.errors.BudgetExceededError` whose ``partial`` is it.

    Returns
    -------
    OrderingSearch

    Raises
    ------
    BudgetExceededError
        With ``on_budget='raise'``, when nothing was found within the budget.

    .. warning:: Whether any ordering gives a finite confluent system is undecidable, and
       there are infinitely many orderings: the search is always bounded by ``budget``.
    """
    if not isinstance(P, Presentation):
        raise InvalidArgumentError(f"search_orderings needs a Presentation, got {type(P).__name__}")
    if isinstance(budget, bool) or not isinstance(budget, (int, float)) or \
            not 0 < budget < float("inf"):
        raise InvalidArgumentError(f"budget must be a positive number of seconds, got {budget!r}")
    check_on_budget(on_budget)
    cands = iter(orderings) if orderings is not None else candidate_orderings(P)
    found = search_jobs(((P, o) for o in cands), budget, processes=processes,
                        max_rules=max_rules, quantum=quantum, presentation=P)
    if on_budget == "raise" and not found.confluent:
        raise budget_exceeded(f"search_orderings found no confluent system within its "
                              f"budget (budget={budget} s, max_rules={max_rules}) after "
                              f"{len(found.attempts)} orderings; the attempts are the "
                              "error's .partial", found, f"budget={budget}")
    return found


def search_jobs(jobs: Iterable[tuple[Presentation, Ordering]], budget: float = 2.0, *,
                processes: int = 1, max_rules: int = 4000, quantum: float = 0.0005,
                presentation: Presentation | None = None,
                max_steps: int | None = None) -> OrderingSearch:
    """Search orderings as :func:`search_orderings` does, for several presentations at once.

    The candidates are (presentation, ordering) pairs, for instance of a presentation
    and its simplification. ``max_steps`` bounds the race by work as well (with
    ``processes > 1``, each worker's race over its share): when the work runs out before
    ``budget`` seconds do, the answer is the same on every run (the front door's
    determinism); ``budget`` stays the wall-clock cap.

    The winning system's ``presentation`` says which presentation it is for; the
    result's ``presentation`` is that one (or ``presentation`` when nothing won).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("heisenberg").presentation
    >>> Q, iso = fg.simplify(P, allow_longer=True)     # two generators, longer relators
    >>> jobs = interleave(((Q, o) for o in candidate_orderings(Q)),
    ...                   ((P, o) for o in candidate_orderings(P)))
    >>> search_jobs(jobs, budget=2.0).presentation == P
    True
    """
    start = time.perf_counter()
    if processes > 1 and hasattr(os, "fork"):
        found, attempts = _parallel(jobs, budget, processes, max_rules, quantum, max_steps)
    else:
        race = OrderingRace(jobs, max_rules=max_rules, quantum=quantum)
        race.run(max_seconds=budget, max_steps=max_steps)
        found, attempts = race.system(), race.attempts()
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


#: The nominal speed (Knuth-Bendix steps per second) that turns ``quantum`` into a slice
#: of work; measured 0.4 to 1.2 million on the catalogue (2025 laptop core). Only the
#: schedule depends on it, never the validity of an answer.
STEPS_PER_SECOND = 500_000


class OrderingRace(Runner):
    """Knuth-Bendix completions under many orderings, side by side (a Runner).

    Round ``r`` admits candidates until ``2 + 2r`` are active (in the order of ``jobs``),
    then runs each active completion for a slice of ``quantum * STEPS_PER_SECOND * 2^r``
    steps (:class:`~fpgroups.rewriting.completion.KnuthBendix` steps: work, not seconds).
    A completion that exceeds ``max_rules`` (or finishes without confluence) is dropped;
    the first that finishes confluent wins. Because slices are measured in work, the
    schedule, and so the winner, is the same on every run and every machine; a race cut
    into several runs (by time or steps) resumes the completion whose slice was cut and
    ends with the same winner as one run.

    Parameters
    ----------
    jobs : iterable of (Presentation, Ordering)
        The candidates, in priority order (consumed lazily).
    max_rules : int
    quantum : float
        First slice, in seconds at the nominal rate :data:`STEPS_PER_SECOND`.
    worker, workers : int
        Take only the jobs ``worker, worker + workers, ...`` (the share of one process in
        a parallel search); job indices stay those of the whole list.

    Attributes
    ----------
    winner : KnuthBendix or None
    winner_index : int or None
        Index of the winning job in ``jobs``.
    round : int
        The current round.

    Notes
    -----
    ``steps`` counts the steps of all completions; ``stopped_by`` is ``'finished'`` (a
    winner, or no candidate left), ``'time'``, ``'steps'`` or ``'predicate'``.

    .. warning:: There are infinitely many orderings and none may give a finite
       confluent system (undecidable): run with ``max_seconds`` or ``max_steps``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("BS12").presentation
    >>> race = OrderingRace((P, o) for o in candidate_orderings(P))
    >>> race.run_for(2.0)
    >>> race.stopped_by, race.winner_index, len(race.system())
    ('finished', 1, 8)
    """

    def __init__(self, jobs: Iterable[tuple[Presentation, Ordering]], *,
                 max_rules: int = 4000, quantum: float = 0.0005, worker: int = 0,
                 workers: int = 1):
        super().__init__()
        if isinstance(quantum, bool) or not isinstance(quantum, (int, float)) or quantum <= 0:
            raise InvalidArgumentError(f"quantum must be a positive number, got {quantum!r}")
        self._jobs = itertools.islice(iter(jobs), worker, None, workers)
        self._next_index = worker
        self._stride = workers
        self.max_rules = max_rules
        self._quantum_steps = max(1, round(quantum * STEPS_PER_SECOND))
        self.active: list[tuple[int, KnuthBendix]] = []
        self._records: dict[int, list] = {}
        self._exhausted = False
        self.round = 0
        self._admitted = False     # candidates admitted for this round
        self._pos = 0              # next active completion to run in this round
        self._slice_end: int | None = None   # kb.steps at which the current slice ends
        self.winner: KnuthBendix | None = None
        self.winner_index: int | None = None
        self.winner_round: int | None = None

    @property
    def finished(self) -> bool:
        """True when a completion won or no candidate is left."""
        return self.winner is not None or (self._exhausted and not self.active)

    def _admit(self) -> None:
        want = 2 + 2 * self.round
        while not self._exhausted and len(self.active) < want:
            job = next(self._jobs, None)
            if job is None:
                self._exhausted = True
                break
            P, o = job
            index = self._next_index
            self._next_index += self._stride
            self.active.append((index, KnuthBendix(P, o, max_rules=self.max_rules)))
            self._records[index] = [_label(P, o), 0, 0.0, "running"]
        self._admitted = True

    def _step(self) -> None:
        if not self._admitted:
            self._admit()
            return
        if self._pos >= len(self.active):
            self.round += 1
            self._pos = 0
            self._admitted = False
            return
        index, kb = self.active[self._pos]
        if self._slice_end is None:
            self._slice_end = kb.steps + (self._quantum_steps << self.round)
        allowed = self._slice_end - kb.steps
        left = self._steps_left()
        if left is not None:
            allowed = min(allowed, left)
        before = kb.steps
        kb.run(max_seconds=self._seconds_left(), max_steps=allowed)
        self.steps += kb.steps - before
        rec = self._records[index]
        rec[1], rec[2] = len(kb.rules), kb.elapsed
        if kb.stopped_by == "time" or (kb.stopped_by == "steps" and
                                       kb.steps < self._slice_end):
            raise OutOfBudget(kb.stopped_by)   # the race's budget: resume this slice later
        self._slice_end = None
        if kb.finished and kb.confluent:
            rec[3] = "confluent"
            self.winner, self.winner_index, self.winner_round = kb, index, self.round
            return
        if kb.stopped_by == "max_rules" or kb.finished:
            rec[3] = "dropped"
            del self.active[self._pos]
            return
        self._pos += 1

    def system(self) -> RewritingSystem | None:
        """Return the winner's confluent system (None while there is no winner)."""
        return None if self.winner is None else RewritingSystem.from_runner(self.winner)

    def attempts(self) -> list[Attempt]:
        """Every candidate admitted so far, in job order."""
        return [Attempt(*self._records[i]) for i in sorted(self._records)]


def _label(P: Presentation, o: Ordering) -> str:
    short = P.total_length() <= 60 and len(str(P)) < 120   # never print a long one to measure it
    return f"{o.describe(P.generators)} on {P}" if short else \
        f"{o.describe(P.generators)} on {P.n_generators} generators"


def _parallel(jobs, budget, processes, max_rules, quantum, max_steps=None):
    """Fork workers over disjoint shares of the candidates.

    The winner is the success with the least (round, job index), accepted once every
    other worker has finished that round (or stopped): the same winner on every run,
    whichever worker is faster.
    """
    import pickle
    import select
    jobs = list(itertools.islice(jobs, 5000))
    deadline = time.perf_counter() + budget
    pipes, pids = [], []
    for w in range(processes):
        r, wfd = os.pipe()
        pid = os.fork()
        if pid == 0:  # worker: report every round, then the win or the end; exit at once
            os.close(r)
            code = 0
            try:
                _worker(jobs, w, processes, max_rules, quantum, deadline, wfd, max_steps)
            except BaseException:
                code = 1
            os._exit(code)
        os.close(wfd)
        pipes.append(r)
        pids.append(pid)
    done_round = {r: -1 for r in pipes}    # the last round each worker finished
    ended: set[int] = set()
    wins: dict[int, tuple] = {}           # pipe -> (round, index, rules, ordering, elapsed)
    attempts: dict[int, list] = {}        # pipe -> its attempts (the latest report)
    buffers = {r: b"" for r in pipes}
    best = None
    try:
        while True:
            if wins:
                best = min(wins.values(), key=lambda win: win[:2])
                if all(r in ended or r in wins or done_round[r] >= best[0] for r in pipes):
                    break
            if len(ended) == len(pipes):
                break
            left = deadline - time.perf_counter()
            ready, _, _ = select.select([r for r in pipes if r not in ended], [], [],
                                        max(0.0, left) + 1.0)
            if not ready:
                break
            for r in ready:
                chunk = os.read(r, 1 << 20)
                if not chunk:
                    ended.add(r)
                    continue
                buffers[r] += chunk
                while len(buffers[r]) >= 8:
                    size = int.from_bytes(buffers[r][:8], "big")
                    if len(buffers[r]) < 8 + size:
                        break
                    message = pickle.loads(buffers[r][8:8 + size])
                    buffers[r] = buffers[r][8 + size:]
                    kind = message[0]
                    if kind == "round":
                        done_round[r] = message[1]
                    else:
                        attempts[r] = message[-1]
                        ended.add(r)
                        if kind == "won":
                            wins[r] = message[1:6]
        if wins:
            best = min(wins.values(), key=lambda win: win[:2])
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
    merged = sorted((rec for records in attempts.values() for rec in records),
                    key=lambda rec: rec[0])
    result = None
    if best is not None:
        _, index, rules, ordering, elapsed = best
        result = _system_from_table(jobs[index][0], rules, ordering, elapsed)
    return result, [Attempt(*rec[1:]) for rec in merged]


def _worker(jobs, worker, workers, max_rules, quantum, deadline, fd, max_steps=None):
    """One worker of :func:`_parallel`: a race over its share, reporting each round."""
    import pickle

    def send(message):
        data = pickle.dumps(message)
        data = len(data).to_bytes(8, "big") + data
        while data:
            data = data[os.write(fd, data):]

    race = OrderingRace(iter(jobs), max_rules=max_rules, quantum=quantum, worker=worker,
                        workers=workers)
    while True:
        current = race.round
        race.run_until(lambda race, current=current: race.round != current,
                       max(0.0, deadline - time.perf_counter()),
                       max_steps=None if max_steps is None else max(0, max_steps - race.steps))
        records = [[i, *race._records[i]] for i in sorted(race._records)]
        if race.winner is not None:
            kb = race.winner
            send(("won", race.winner_round, race.winner_index, dict(kb.rules), kb.ordering,
                  kb.elapsed, records))
            return
        if race.stopped_by != "predicate":   # finished without a winner, out of time or steps
            send(("end", records))
            return
        send(("round", current))


def _system_from_table(P, table, ordering, elapsed):
    """Rebuild a system from a worker's rules, re-verifying confluence here (not trusted).

    The rules come from our own completion of P in the worker, so they hold in P.
    """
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
