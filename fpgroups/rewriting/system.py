"""Rewriting systems for groups: Knuth-Bendix completion, normal forms, confluence checks.

:func:`knuth_bendix` completes a presentation under a reduction ordering
(:mod:`fpgroups.rewriting.orderings`) and returns a :class:`RewritingSystem`. When the system is
confluent, :meth:`RewritingSystem.normal_form` is canonical: equal elements have equal
normal forms, so they can be hashed. Rewriting runs an Aho-Corasick automaton of the left
sides (one table look-up per letter), so long words rewrite in time proportional to the
number of rewriting steps, not to the number of rules.

``confluent`` is True only when completion resolved every critical pair;
:meth:`RewritingSystem.check_confluence` re-verifies that from scratch with independent
code (a fresh automaton, all overlaps of all left sides, every relator reducing to 1).
For a finite group, the number of irreducible words (:meth:`RewritingSystem.size`,
counted on the automaton) is the group's order: an independent check against coset
enumeration.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a^4, a^2 = b^2, b^-1 a b a>")   # Q8
>>> rws = fg.knuth_bendix(P)
>>> rws.confluent, rws.size()
(True, 8)
>>> P.format(rws.normal_form("a^4")), P.format(rws.normal_form("a^-4"))
('1', '1')
>>> bool(rws.check_confluence())
True
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from .._progress import completion_progress as _progress_reporter
from .._runner import budget_exceeded, check_on_budget
from ..errors import (InvalidArgumentError, InvalidRuleError, NotProvenError,
                      SolverError)
from ..presentation import Presentation, WordInput
from ..proofs import conjugacy_proof
from ..solvers.base import Solver
from ..words import Word, letter_runs
from ._automaton import _build_automaton
from .completion import KnuthBendix
from .orderings import Ordering, as_ordering, encode, index_letter

__all__ = ['knuth_bendix', 'RewritingSystem', 'ConfluenceCheck', 'RewritingSolver']

#: The runner's reasons (:mod:`fpgroups._runner`) in this module's older vocabulary.
_STOPPED_BY = {"time": "max_seconds", "predicate": "stop"}


def knuth_bendix(P: Presentation, ordering: Any = None, *, max_rules: int | None = None,
                 max_seconds: float | None = 10.0, max_length: int | None = None,
                 stop: Callable[[KnuthBendix], bool] | None = None,
                 progress: Any = None, on_budget: str = "return") -> RewritingSystem:
    """Knuth-Bendix completion of a group presentation.

    Parameters
    ----------
    P : Presentation
    ordering : Ordering, str or sequence, optional
        ``'shortlex'`` (default, letters ``a A b B ...``), ``'recursive'``, a list of
        letter names least first (shortlex), or an :class:`~fpgroups.rewriting.orderings.Ordering`.
    max_rules : int, optional
        Stop when the system exceeds this many rules.
    max_seconds : float or None, default 10
        Time budget; None runs until completion (which may never come).
    max_length : int, optional
        Set equations with longer left sides aside (the result is then confluent only if
        they become joinable).
    stop : callable, optional
        ``stop(kb)`` is called between steps; True stops the run.
    progress : bool or callable, optional
        Called with the runner about 5 times a second. By default a tqdm bar is shown
        on long runs when tqdm is installed and stderr is a terminal; False disables it.
    on_budget : {'return', 'raise'}
        What to do when ``max_seconds`` or ``max_rules`` stops the run: ``'return'``
        (default) the unfinished system, ``'raise'`` a
        :class:`~fpgroups.errors.BudgetExceededError` whose ``partial`` is that system.

    Returns
    -------
    RewritingSystem
        ``confluent`` is True only if completion finished; ``stopped_by`` says which bound
        stopped an unfinished run ('max_seconds', 'max_rules', 'stop', 'max_length').

    Raises
    ------
    BudgetExceededError
        With ``on_budget='raise'``, when the time or rule budget ran out (not for ``stop``
        or ``max_length``, which the caller asked for).

    .. warning:: Whether a finite confluent system exists is undecidable, and completion
       may run for ever: keep a bound.

    Examples
    --------
    >>> import fpgroups as fg
    >>> rws = fg.knuth_bendix(fg.examples.get("BS12").presentation, "recursive")
    >>> rws.confluent, rws.size()
    (True, inf)
    >>> stopped = fg.knuth_bendix(fg.examples.get("B3").presentation, max_rules=50)
    >>> stopped.confluent, stopped.stopped_by
    (False, 'max_rules')
    """
    if max_seconds is not None and (isinstance(max_seconds, bool) or
                                    not isinstance(max_seconds, (int, float))):
        raise InvalidArgumentError(f"max_seconds must be a number or None, got {max_seconds!r}")
    check_on_budget(on_budget)
    kb = KnuthBendix(P, ordering, max_rules=max_rules, max_length=max_length)
    reporter = _progress_reporter(progress)
    try:
        kb.run_until(stop, max_seconds, progress=reporter)
    finally:
        if reporter is not None and hasattr(reporter, "close"):
            reporter.close()
    system = RewritingSystem.from_runner(kb)
    if on_budget == "raise" and kb.stopped_by in ("time", "max_rules"):
        budget = (f"max_seconds={max_seconds}" if kb.stopped_by == "time" else
                  f"max_rules={max_rules}")
        raise budget_exceeded(f"knuth_bendix ran out of its budget ({budget}) after "
                              f"{len(kb.rules)} rules, {kb.elapsed:.3f} s; the partial "
                              "system is the error's .partial", system, budget)
    return system


@dataclass(frozen=True)
class ConfluenceCheck:
    """The result of :meth:`RewritingSystem.check_confluence` (truthy when confluent).

    Attributes
    ----------
    confluent : bool
    pairs_checked : int
        Number of critical pairs (overlaps of left sides) examined.
    reason : str
        What failed, or what was verified.
    counterexample : tuple or None
        An overlap word and its two different irreducible reductions (letter tuples).
    """

    confluent: bool
    pairs_checked: int
    reason: str
    counterexample: tuple | None = None

    def __bool__(self) -> bool:
        return self.confluent


class RewritingSystem:
    """A finite rewriting system for a group presentation (immutable).

    Parameters
    ----------
    presentation : Presentation
    rules : iterable of (word, word)
        Left and right sides as letter sequences (``+i``/``-i``), including or not the
        inverse rules ``x x^-1 -> 1`` (they are always added).
    ordering : Ordering, optional
        The ordering the rules were oriented by (None for a hand-made system).
    confluent : bool, optional
        As reported by completion; None (default) runs :meth:`check_confluence`.
    stopped_by : str, optional
        Which bound stopped completion, None if it finished confluent: 'max_seconds',
        'max_rules', 'max_length', 'stop' (the caller's predicate), 'steps' (the runner's
        vocabulary 'time' and 'predicate' reads 'max_seconds' and 'stop' here).

    A hand-made system's confluence is always re-checked (``confluent=True`` is a claim,
    not a proof), and its rules are *shown to hold in P* only when each rule
    ``l -> r`` has ``l r^-1`` trivial or a conjugate of a relator (or its inverse);
    otherwise ``rules_hold`` is False and ``is_identity``/``equal`` never answer True
    (the rules might present a proper quotient of P). Systems built by completion
    derive every rule from the relators, so ``rules_hold`` is True for them.

    Attributes
    ----------
    rules : tuple of (tuple, tuple)
        All rules, inverse rules first, as letter tuples.
    confluent : bool
    rules_hold : bool
        True when every rule is known to hold in P (completion, or a one-factor proof).
    stopped_by : str or None
    elapsed : float
        Seconds spent in completion.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a | a^3>")
    >>> rws = RewritingSystem(P, [((1, 1), (-1,)), ((-1, -1), (1,))])
    >>> rws.confluent, rws.size(), rws.format_rules()
    (True, 3, ['a A -> 1', 'A a -> 1', 'a^2 -> A', 'A^2 -> a'])
    """

    def __init__(self, presentation: Presentation, rules, ordering: Ordering | None = None,
                 confluent: bool | None = None, stopped_by: str | None = None,
                 elapsed: float = 0.0, stats: dict | None = None, *,
                 _derived: bool = False):
        if not isinstance(presentation, Presentation):
            raise InvalidArgumentError("a RewritingSystem needs an fpgroups.Presentation")
        n = presentation.n_generators
        table: dict[str, str] = {chr(k) + chr(k ^ 1): "" for k in range(2 * n)}
        checked_rules = []
        for rule in rules:
            try:
                lhs, rhs = rule
                lhs, rhs = tuple(lhs), tuple(rhs)
            except (TypeError, ValueError):
                raise InvalidRuleError(f"a rule must be a pair (left, right) of letter "
                                    f"sequences, got {rule!r}") from None
            checked_rules.append((lhs, rhs))
        for lhs, rhs in checked_rules:
            for side in (lhs, rhs):
                for x in side:
                    if not isinstance(x, int) or x == 0 or abs(x) > n:
                        raise InvalidRuleError(f"rule letter {x!r} is not a letter of {n} "
                                            "generators")
            ls = "".join(chr(2 * x - 2 if x > 0 else -2 * x - 1) for x in lhs)
            if not ls:
                raise InvalidRuleError("a rule has an empty left side")
            table[ls] = "".join(chr(2 * x - 2 if x > 0 else -2 * x - 1) for x in rhs)
        self._init(presentation, table, ordering, stopped_by, elapsed, stats or {})
        # a caller's confluent=True is re-checked; only False (a stopped run) is taken as is
        self._confluent = False if confluent is False else bool(self.check_confluence())
        self._rules_hold = _derived or _rules_hold(presentation, checked_rules)

    @classmethod
    def from_runner(cls, kb: KnuthBendix) -> RewritingSystem:
        """Return the current system of a Knuth-Bendix runner.

        The runner is a :class:`~fpgroups.rewriting.completion.KnuthBendix`.
        """
        self = object.__new__(cls)
        confluent = kb.confluent
        if confluent:
            stopped_by = None
        elif kb.finished:   # nothing left to do, but equations were set aside
            stopped_by = "max_length"
        else:
            stopped_by = _STOPPED_BY.get(kb.stopped_by, kb.stopped_by)
        self._init(kb.presentation, dict(kb.rules), kb.ordering, stopped_by, kb.elapsed,
                   {"critical_pairs": kb.n_pairs, "steps": kb.steps})
        self._confluent = confluent
        self._rules_hold = True  # completion derives every rule from the relators
        return self

    def _init(self, P, table, ordering, stopped_by, elapsed, stats):
        self._P = P
        self._m = 2 * P.n_generators
        self._table = table
        self._ordering = ordering
        self._stopped_by = stopped_by
        self._elapsed = elapsed
        self._stats = stats
        self._automaton = None

    # -- attributes ------------------------------------------------------------------------
    presentation = property(lambda self: self._P, doc="The presentation.")
    ordering = property(lambda self: self._ordering, doc="The ordering (or None).")
    confluent = property(lambda self: self._confluent,
                         doc="True only when every critical pair was resolved.")
    rules_hold = property(lambda self: self._rules_hold,
                          doc="True when every rule is known to hold in the presentation.")
    stopped_by = property(lambda self: self._stopped_by,
                          doc="The bound that stopped completion, None when it finished.")
    elapsed = property(lambda self: self._elapsed, doc="Seconds spent in completion.")
    stats = property(lambda self: dict(self._stats), doc="Counters from completion.")

    @property
    def rules(self) -> tuple[tuple[tuple[int, ...], tuple[int, ...]], ...]:
        """All rules as (left, right) letter tuples: inverse rules, then shortest left first."""
        items = sorted(self._table.items(), key=lambda kv: (not _is_inverse_rule(*kv),
                                                            len(kv[0]), kv[0]))
        return tuple((tuple(index_letter(ord(c)) for c in lhs),
                      tuple(index_letter(ord(c)) for c in rhs)) for lhs, rhs in items)

    def __len__(self) -> int:
        return len(self._table)

    def __setattr__(self, name, value):
        if name.startswith("_"):
            object.__setattr__(self, name, value)
        else:
            raise AttributeError(f"RewritingSystem is immutable: cannot set {name!r}")

    def format_rules(self) -> list[str]:
        """Return the rules as text in the presentation's generator names."""
        gens = self._P.generators

        def fmt(side):
            if not side:
                return "1"
            names = []
            for x, k in letter_runs(side):
                g = gens[abs(x) - 1]
                name = g if x > 0 else (g.upper() if len(g) == 1 and g.islower() else f"{g}^-1")
                names.append(name if k == 1 else f"{name}^{k}")
            return " ".join(names)
        return [f"{fmt(lhs)} -> {fmt(rhs)}" for lhs, rhs in self.rules]

    def to_dict(self) -> dict:
        """Return a JSON-friendly certificate: ordering, rules, confluence."""
        spec = getattr(self._ordering, "spec", None)
        return {"presentation": str(self._P),
                "ordering": self._ordering.describe(self._P.generators)
                if self._ordering is not None else None,
                "ordering_spec": spec() if spec else None,
                "rules": self.format_rules(), "confluent": self._confluent,
                "stopped_by": self._stopped_by}

    def __repr__(self) -> str:
        state = "confluent" if self._confluent else f"not confluent ({self._stopped_by})"
        order = self._ordering.describe(self._P.generators) if self._ordering else "no ordering"
        return f"<RewritingSystem {len(self)} rules, {state}, {order}>"

    # -- rewriting -------------------------------------------------------------------------
    def normal_form(self, w: WordInput) -> Word:
        """Return the irreducible word ``w`` rewrites to (canonical when ``confluent``)."""
        word = self._P.word(w)
        if not word:
            return word
        out = self._rewrite(word.letters)
        return Word._from_reduced(tuple(out))

    def is_identity(self, w: WordInput) -> bool | None:
        """Return True if ``w`` rewrites to 1 (and the rules hold in P).

        False only when confluent; else None.
        """
        if not self.normal_form(w):
            return True if self._rules_hold else None
        return False if self._confluent else None

    def equal(self, u: WordInput, v: WordInput) -> bool | None:
        """Return True if equal normal forms (and the rules hold in P).

        False only when confluent; else None.
        """
        if self.normal_form(u) == self.normal_form(v):
            return True if self._rules_hold else None
        return False if self._confluent else None

    def reduce_internal(self, s: str) -> str:
        """Rewrite an internal word (see :func:`fpgroups.rewriting.orderings.encode`)."""
        letters = [index_letter(ord(c)) for c in s]
        return encode(self._rewrite(letters)) if letters else ""

    def _rewrite(self, letters) -> list[int]:
        goto, lengths, rhss, conv = self._get_automaton()
        out: list[int] = []
        states = [0]
        inp = [conv[x] for x in reversed(letters)]
        pop, extend = inp.pop, inp.extend
        push_state, push_out = states.append, out.append
        while inp:
            k = pop()
            t = goto[states[-1] + k]
            if t < 0:
                r = ~t
                n = lengths[r] - 1
                if n:
                    del out[-n:]
                    del states[-n:]
                extend(rhss[r])
            else:
                push_out(k)
                push_state(t)
        return [(k >> 1) + 1 if not k & 1 else -((k >> 1) + 1) for k in out]

    def _get_automaton(self):
        if self._automaton is None:
            self._automaton = _build_automaton(self._table, self._m)
        return self._automaton

    # -- checks and counting ------------------------------------------------------------------
    def check_confluence(self) -> ConfluenceCheck:
        """Re-verify confluence from scratch (independently of completion).

        Checks that every rule decreases in the ordering (so rewriting terminates; skipped
        for a system without ordering), that every relator rewrites to 1, and that every
        overlap of two left sides (including one inside another) has a single normal form.
        """
        # without an ordering, termination is shown by the default shortlex ordering (a
        # hand-made system like a -> b, b -> a would otherwise make this check loop)
        order = self._ordering if self._ordering is not None else \
            as_ordering(None, self._P.generators)
        key = order.key
        red = self.reduce_internal
        for lhs, rhs in self._table.items():
            if not key(rhs) < key(lhs):
                which = "the ordering" if self._ordering is not None else \
                    "the default shortlex ordering (termination not shown: pass ordering=)"
                return ConfluenceCheck(False, 0, f"rule {self._fmt(lhs)} -> {self._fmt(rhs)} "
                                       f"does not decrease in {which}")
        for i, r in enumerate(self._P.relators):
            if red(encode(r)):
                return ConfluenceCheck(False, 0, f"relator {i} does not rewrite to 1")
        checked = 0
        items = list(self._table.items())
        for lhs, rhs in items:
            n = len(lhs)
            for m, mr in items:
                # proper overlaps: a suffix of lhs is a prefix of m
                for p in range(max(1, n - len(m) + 1), n):
                    if m.startswith(lhs[p:]):
                        checked += 1
                        a, b = red(rhs + m[n - p:]), red(lhs[:p] + mr)
                        if a != b:
                            return self._failed(checked, lhs + m[n - p:], a, b)
                # inclusions: m occurs inside lhs
                if m != lhs and len(m) <= n:
                    at = lhs.find(m)
                    while at >= 0:
                        checked += 1
                        a, b = red(rhs), red(lhs[:at] + mr + lhs[at + len(m):])
                        if a != b:
                            return self._failed(checked, lhs, a, b)
                        at = lhs.find(m, at + 1)
        return ConfluenceCheck(True, checked, f"all {checked} critical pairs resolve, every "
                               "relator rewrites to 1")

    def _failed(self, checked, word, a, b):
        def letters(s):
            return tuple(index_letter(ord(c)) for c in s)
        return ConfluenceCheck(False, checked, f"the overlap {self._fmt(word)} has two normal "
                               f"forms {self._fmt(a)} and {self._fmt(b)}",
                               (letters(word), letters(a), letters(b)))

    def _fmt(self, s: str) -> str:
        w = [index_letter(ord(c)) for c in s]
        return " ".join(f"{self._P.generators[abs(x) - 1]}{'' if x > 0 else '^-1'}"
                        for x in w) or "1"

    def count_irreducible(self) -> float:
        """Count the irreducible words (``math.inf`` if infinite) on the automaton.

        Every element has at least one irreducible representative, so this bounds the
        group's order from above; with a confluent system it is the order.
        """
        goto, _, _, _ = self._get_automaton()
        m = self._m
        count: dict[int, int] = {}
        on_path: set[int] = set()
        stack = [(0, 0)]
        on_path.add(0)
        while stack:
            s, k = stack[-1]
            if k < m:
                stack[-1] = (s, k + 1)
                t = goto[s + k]
                if t < 0:
                    continue
                if t in on_path:
                    return math.inf
                if t not in count:
                    on_path.add(t)
                    stack.append((t, 0))
            else:
                stack.pop()
                on_path.discard(s)
                count[s] = 1 + sum(count[t] for t in (goto[s + j] for j in range(m)) if t >= 0)
        return count[0]

    def size(self) -> float:
        """Return the order of the group (``math.inf`` when infinite), from a confluent system.

        Raises
        ------
        NotProvenError
            If the system is not confluent (then irreducible words only bound the order),
            or its rules are not known to hold in the presentation (then it may present a
            proper quotient, whose order is not the group's).
        """
        if not self._confluent:
            raise NotProvenError("the rewriting system is not confluent, so counting "
                                 "irreducible words only bounds the order from above")
        if not self._rules_hold:
            raise NotProvenError("the rules are not shown to hold in the presentation (neither "
                                 "derived by completion nor conjugates of relators): the "
                                 "count would be the order of a quotient")
        return self.count_irreducible()

    def normal_forms(self, max_length: int) -> Iterator[Word]:
        """Yield the irreducible words of length <= ``max_length``, shortlex by internal letters."""
        goto, _, _, _ = self._get_automaton()
        m = self._m
        layer: list[tuple[int, tuple[int, ...]]] = [(0, ())]
        for length in range(max_length + 1):
            nxt: list[tuple[int, tuple[int, ...]]] = []
            for s, letters in layer:
                yield Word._from_reduced(letters)
                if length < max_length:
                    for k in range(m):
                        t = goto[s + k]
                        if t >= 0:
                            nxt.append((t, letters + (index_letter(k),)))
            layer = nxt


def _rules_hold(P: Presentation, rules) -> bool:
    """Return True when each rule ``l -> r`` has ``l r^-1`` trivial or a relator's conjugate."""
    for lhs, rhs in rules:
        w = Word(list(lhs)) * Word(list(rhs)).inverse()
        if w and conjugacy_proof(P, w) is None:
            return False
    return True


def _is_inverse_rule(lhs: str, rhs: str) -> bool:
    return not rhs and len(lhs) == 2 and ord(lhs[0]) ^ 1 == ord(lhs[1])


class RewritingSolver(Solver):
    """Normal forms of a confluent rewriting system: canonical and complete.

    Parameters
    ----------
    system : RewritingSystem
        Must be confluent; confluence is re-verified from scratch here
        (:meth:`~fpgroups.rewriting.RewritingSystem.check_confluence`).
    search : OrderingSearch, optional
        How the ordering was found (reported in the certificate).

    Raises
    ------
    SolverError
        If the system is not confluent, fails the independent check, or has rules not
        known to hold in its presentation (a hand-made system might present a quotient).

    Examples
    --------
    >>> import fpgroups as fg
    >>> s = RewritingSolver(fg.knuth_bendix(fg.examples.get("Z2").presentation))
    >>> s.equal("a b", "b a"), s.certificate["ordering"]
    (True, 'shortlex a < A < b < B')
    """

    canonical = True
    complete = True
    method = "knuth-bendix"

    def __init__(self, system, search=None):
        if not isinstance(system, RewritingSystem):
            raise SolverError(f"RewritingSolver needs a RewritingSystem, got "
                              f"{type(system).__name__}")
        super().__init__(system.presentation)
        if not system.confluent:
            raise SolverError(f"the rewriting system is not confluent ({system.stopped_by})")
        check = system.check_confluence()
        if not check:
            raise SolverError(f"the rewriting system fails its confluence check: {check.reason}")
        if not system.rules_hold:
            raise SolverError("the rewriting system has rules not shown to hold in its "
                              "presentation (neither derived by completion nor conjugates "
                              "of relators), so its normal forms may be those of a quotient")
        self.system = system
        self._check = check
        self._search = search

    @property
    def certificate(self) -> dict:
        """The ordering, the rules and the confluence check (and the search that found it)."""
        P = self.presentation
        order = self.system.ordering
        return {"ordering": order.describe(P.generators) if order is not None else None,
                "rules": self.system.format_rules(), "confluence": self._check.reason,
                "search": self._search.describe() if self._search is not None else None,
                "isomorphism": None}

    def _reduce(self, word: Word) -> Word:
        return self.system.normal_form(word)
