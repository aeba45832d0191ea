"""The Knuth-Bendix completion engine: a resumable runner over internal words.

:class:`KnuthBendix` completes the rewriting system of a group presentation under a
reduction ordering. It is a :class:`~fpgroups._runner.Runner` (the contract of
libsemigroups): :meth:`~fpgroups._runner.Runner.run_for`,
:meth:`~fpgroups._runner.Runner.run_until`, :meth:`~fpgroups._runner.Runner.run`, and the
states ``finished`` / ``stopped_by``. Completion need not terminate (whether a finite
confluent system exists is undecidable), so every run is bounded by time, steps, rule
count or rule length, and a run stopped by a bound never reports ``confluent``.

The procedure (Sims, *Computation with finitely presented groups*, section 2.5):

- the inverse rules ``x x^-1 -> 1`` for every letter are built in; each relator ``r``
  gives the equation ``r = 1``;
- every new equation is reduced on both sides, cancelled on the left and right (valid in
  a group), oriented by the ordering and added; then the system is interreduced (rules
  whose left side became reducible are removed and their equation re-added, right sides
  are re-reduced), so the system is always reduced;
- rules are processed shortest first; processing a rule forms its critical pairs
  (overlaps of left sides) with every processed rule, shortest overlap first.

``confluent`` is True only when every rule has been processed, no equation is pending and
no equation was set aside for exceeding ``max_length``.

A time or step budget is honoured inside long steps too: rewriting a long word, forming
the critical pairs of a long rule and interreduction check it as they go, and a step
cut by the budget resumes where it stopped (a partly rewritten word is equal to the
original in the group, so keeping it loses nothing). On ``<a | a^1000>`` a 0.5 s budget
used to take 37 s (one step rewrote a 2000-letter overlap under a 500-letter rule).

Words are internal strings (:func:`fpgroups.rewriting.orderings.encode`). Rewriting walks a trie of
the *reversed* left sides from the top of a stack: the stack holds an irreducible prefix,
so only a suffix ending at the newest letter can match, and the walk stops at the first
missing branch (no loop over the rules).

Examples
--------
>>> import fpgroups as fg
>>> from fpgroups.rewriting.completion import KnuthBendix
>>> kb = KnuthBendix(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^2>"))
>>> kb.run_for(1.0)
>>> kb.finished, kb.confluent, len(kb.rules) > 0
(True, True, True)
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Iterator
from typing import Any

from .._runner import OutOfBudget, Runner
from ..errors import InvalidArgumentError
from ..presentation import Presentation
from .orderings import Ordering, as_ordering, encode

__all__ = ["KnuthBendix", "reduce_with_trie"]

_RHS = ""  # the trie key holding a rule's right side (no letter is the empty string)


class _OutOfTime(OutOfBudget):
    """A long step ran out of the run's budget.

    ``word`` (equal to the input in the group, its first ``irreducible`` letters
    irreducible) lets the step resume later; ``letters`` is how many letters were
    rewritten before it stopped (the work done).
    """

    def __init__(self, word: str = "", irreducible: int = 0, reason: str = "time",
                 letters: int = 0):
        super().__init__(reason)
        self.word = word
        self.irreducible = irreducible
        self.letters = letters


def reduce_with_trie(root: dict, s: str, deadline: float | None = None,
                     irreducible: int = 0) -> str:
    """Rewrite ``s`` to an irreducible word with a reversed-left-side trie.

    With a ``deadline`` (a :func:`time.perf_counter` value) the clock is read every 256
    letters and ``_OutOfTime`` is raised once it has passed, carrying the partly rewritten
    word: one rewriting of a long word under long rules can take longer than a whole time
    budget. ``irreducible`` says that ``s[:irreducible]`` is known to be irreducible (a
    resumed rewriting starts after it).

    Examples
    --------
    >>> root = {}
    >>> node = root.setdefault("b", {}).setdefault("a", {})   # rule ab -> c
    >>> node[""] = "c"
    >>> reduce_with_trie(root, "aab")
    'ac'
    """
    if deadline is None:
        return _rewrite(root, s, irreducible, None, None)[0]
    return _rewrite(root, s, irreducible, deadline, None)[0]


def _rewrite(root: dict, s: str, irreducible: int, deadline: float | None,
             max_letters: int | None) -> tuple[str, int]:
    """:func:`reduce_with_trie` with a work budget: ``(word, letters rewritten)``.

    The budget is exact: ``_OutOfTime(reason='steps')`` is raised after exactly
    ``max_letters`` letters, so a run cut into slices stops at the same points (and, the
    rewriting being resumable, ends in the same state) as one run. The clock is read
    every 256 letters.
    """
    stack: list[str] = list(s[:irreducible])
    push = stack.append
    inp = list(s[irreducible:])
    inp.reverse()
    pop = inp.pop
    extend = inp.extend
    if deadline is None and max_letters is None:
        chunk = -1   # never counts down to 0
    else:
        chunk = 256 if max_letters is None else min(256, max_letters)
    tick = chunk
    done = 0
    while inp:
        if not tick:
            done += chunk
            if max_letters is not None and done >= max_letters:
                raise _OutOfTime("".join(stack) + "".join(reversed(inp)), len(stack),
                                 "steps", done)
            if deadline is not None and time.perf_counter() > deadline:
                raise _OutOfTime("".join(stack) + "".join(reversed(inp)), len(stack),
                                 "time", done)
            chunk = 256 if max_letters is None else min(256, max_letters - done)
            tick = chunk
        tick -= 1
        c = pop()
        push(c)
        node = root.get(c)
        i = len(stack) - 1
        while node is not None:
            rhs = node.get(_RHS)
            if rhs is not None:
                del stack[i:]
                extend(rhs[::-1])
                break
            i -= 1
            if i < 0:
                break
            node = node.get(stack[i])
    return "".join(stack), done + chunk - tick


class KnuthBendix(Runner):
    """Resumable Knuth-Bendix completion for a group presentation (a Runner).

    Parameters
    ----------
    presentation : Presentation
    ordering : Ordering, str or sequence, optional
        See :func:`fpgroups.rewriting.orderings.as_ordering` (default: shortlex ``a A b B ...``).
    max_rules : int, optional
        Stop when the system has more rules than this (``stopped_by='max_rules'``; checked
        after every rule added).
    max_length : int, optional
        Set aside equations whose left side is longer than this (then the result cannot be
        confluent unless they become joinable; the run can still finish).

    Notes
    -----
    ``stopped_by`` is ``'finished'``, ``'time'``, ``'steps'``, ``'predicate'`` or
    ``'max_rules'`` (see :mod:`fpgroups._runner`). A step is one unit of work: a letter
    rewritten, a processed rule examined for an overlap, a rule scanned in
    interreduction, an equation or rule taken from a queue. Runs bounded by steps stop at
    the same point on every machine; a run cut into slices (by steps or by time) ends in
    the same state as one run, because a step cut short resumes where it stopped.

    .. warning:: Completion need not terminate (whether a finite confluent system exists
       for a given ordering is undecidable): always run with a time, step or rule bound.

    Examples
    --------
    >>> import fpgroups as fg
    >>> kb = KnuthBendix(fg.examples.get("B3").presentation)
    >>> kb.run(max_steps=200)
    >>> kb.stopped_by, kb.finished
    ('steps', False)
    >>> kb = KnuthBendix(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^2>"))
    >>> kb.run_for(1.0)
    >>> kb.stopped_by, kb.confluent, len(kb.rules)
    ('finished', True, 8)
    """

    def __init__(self, presentation: Presentation, ordering: Any = None,
                 max_rules: int | None = None, max_length: int | None = None):
        super().__init__()
        if not isinstance(presentation, Presentation):
            raise InvalidArgumentError("knuth_bendix needs an fpgroups.Presentation, got "
                                f"{type(presentation).__name__}")
        for name, value in (("max_rules", max_rules), ("max_length", max_length)):
            if value is not None and (isinstance(value, bool) or not isinstance(value, int)
                                      or value < 0):
                raise InvalidArgumentError(f"{name} must be a non-negative integer or None, got "
                                    f"{value!r}")
        self.presentation = presentation
        self.ordering: Ordering = as_ordering(ordering, presentation.generators)
        self.max_rules = max_rules
        self.max_length = max_length
        n = presentation.n_generators
        self._key = self.ordering.key
        self._inv = str.maketrans({chr(k): chr(k ^ 1) for k in range(2 * n)})
        self.rules: dict[str, str] = {}
        self._trie: dict = {}
        self._heap: list = []
        self._seq = 0
        self._processed: set[str] = set()
        # processed left sides by first and last letter: dicts, not sets, so that the
        # critical pairs come in an order that does not depend on string hashing
        # (PYTHONHASHSEED), and every process completes the same way
        self._by_first: dict[str, dict[str, None]] = {}
        self._by_last: dict[str, dict[str, None]] = {}
        self._deferred: list[tuple[str, str]] = []
        self._pending: list[list] = []    # equations [u, ku, v, kv] (prefixes irreducible)
        self._stale: dict[str, int] = {}   # rules whose right side must be re-reduced
        self._overlaps: Iterator | None = None  # the critical pairs being formed
        self._pairs_so_far: list | None = None
        self.n_pairs = 0
        for k in range(2 * n):  # inverse rules: their mutual overlaps are trivial
            lhs = chr(k) + chr(k ^ 1)
            self._insert(lhs, "")
            self._mark_processed(lhs)
        # the relators are added by the first run, within its budget
        self._queue([(encode(r), "") for r in presentation.relators])

    # -- state -----------------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        """True when nothing is left to process (whether or not the result is confluent)."""
        return not (self._heap or self._pending or self._stale or self._overlaps)

    @property
    def confluent(self) -> bool:
        """True only when completion finished with every critical pair resolved."""
        return self.finished and not self._deferred_unresolved()

    def _deferred_unresolved(self) -> bool:
        red = self.reduce
        self._deferred = [(u, v) for u, v in self._deferred if red(u) != red(v)]
        return bool(self._deferred)

    def reduce(self, s: str) -> str:
        """Rewrite an internal word with the current rules."""
        return reduce_with_trie(self._trie, s)

    # -- runner contract ---------------------------------------------------------------
    def _bound(self) -> str | None:
        if self.max_rules is not None and len(self.rules) > self.max_rules:
            return "max_rules"
        return None

    def _step(self) -> None:
        if self._overlaps is not None:
            self._form_pairs()
        elif self._pending or self._stale:
            self._drain()
        else:
            _, _, lhs = heapq.heappop(self._heap)
            self.steps += 1
            if lhs in self.rules and lhs not in self._processed:
                self._mark_processed(lhs)
                self._overlaps = self._critical_pairs(lhs)

    # -- completion ------------------------------------------------------------------------
    def _critical_pairs(self, lhs: str) -> Iterator[tuple[int, list]]:
        """Yield the overlaps of ``lhs`` with the processed rules, one position at a time.

        Each comes with the number of rules examined (the rules do not change while this
        is pending).
        """
        rules = self.rules
        rhs = rules[lhs]
        n = len(lhs)
        by_first, by_last = self._by_first, self._by_last
        # lhs then M: a proper suffix of lhs is a proper prefix of M
        for p in range(1, n):
            tail = lhs[p:]
            t = n - p
            ms = by_first.get(lhs[p], ())
            yield len(ms) + 1, [(rhs + m[t:], lhs[:p] + rules[m]) for m in ms
                                if len(m) > t and m.startswith(tail)]
        # M then lhs: a proper suffix of M is a proper prefix of lhs (M == lhs done above)
        for k in range(1, n):
            head = lhs[:k]
            ms = by_last.get(lhs[k - 1], ())
            yield len(ms) + 1, [(rules[m] + lhs[k:], m[:-k] + rhs) for m in ms
                                if m != lhs and len(m) > k and m.endswith(head)]

    def _form_pairs(self) -> None:
        """Collect the pending rule's critical pairs (resumable), then queue them."""
        if self._pairs_so_far is None:
            self._pairs_so_far = []
        pairs = self._pairs_so_far
        for cost, chunk in self._overlaps:
            pairs += chunk
            self.steps += cost
            self._check_budget()
        self._overlaps = None
        self._pairs_so_far = None
        self.n_pairs += len(pairs)
        pairs.sort(key=lambda uv: len(uv[0]) + len(uv[1]))
        self._queue(pairs)

    def _queue(self, equations: list[tuple[str, str]]) -> None:
        # [u, ku, v, kv]: u[:ku] and v[:kv] are known to be irreducible
        self._pending.extend([u, 0, v, 0] for u, v in reversed(equations))

    def _reduce_counted(self, s: str, irreducible: int) -> str:
        """Rewrite under the run's budget, counting the letters as steps."""
        try:
            word, letters = _rewrite(self._trie, s, irreducible, self._deadline,
                                     self._steps_left())
        except _OutOfTime as out:
            self.steps += out.letters
            raise
        self.steps += letters
        return word

    def _drain(self) -> None:
        """Add the pending equations (shortest first) with interreduction.

        Resumable: an interrupted rewriting keeps its partial result, which is equal in
        the group.
        """
        stack = self._pending
        key = self._key
        rules = self.rules
        stale = self._stale
        while stack or stale:
            self._check_budget()
            if stale:  # re-reduce right sides before the next equation
                lhs, k = next(iter(stale.items()))
                if lhs in rules:
                    try:
                        new = self._reduce_counted(rules[lhs], k)
                    except _OutOfTime as out:
                        rules[lhs] = out.word
                        self._node(lhs)[_RHS] = out.word
                        stale[lhs] = out.irreducible
                        raise
                    rules[lhs] = new
                    self._node(lhs)[_RHS] = new
                del stale[lhs]
                self.steps += 1
                continue
            eq = stack[-1]
            try:
                if eq[1] < len(eq[0]):
                    eq[0] = self._reduce_counted(eq[0], eq[1])
                    eq[1] = len(eq[0])
                if eq[3] < len(eq[2]):
                    eq[2] = self._reduce_counted(eq[2], eq[3])
                    eq[3] = len(eq[2])
            except _OutOfTime as out:
                side = 0 if eq[1] < len(eq[0]) else 2
                eq[side], eq[side + 1] = out.word, out.irreducible
                raise
            stack.pop()
            self.steps += 1
            u, v = eq[0], eq[2]
            if u == v:
                continue
            u, v = _cancel(u, v)
            if key(u) < key(v):
                u, v = v, u
            if self.max_length is not None and len(u) > self.max_length:
                self._deferred.append((u, v))
                continue
            self._insert(u, v)
            self._seq += 1
            heapq.heappush(self._heap, (len(u) + len(v), self._seq, u))
            # interreduce: remove rules containing u on the left, re-reduce right sides
            self.steps += 1 + (len(rules) >> 3)   # two scans in C: cheap per rule
            for lhs in [m for m in rules if u in m and m != u]:
                stack.append([lhs, 0, rules[lhs], 0])
                self._remove(lhs)
            for lhs, rhs in rules.items():
                if len(rhs) >= len(u) and u in rhs:
                    stale[lhs] = 0
            # the rule bound is checked after every rule, so that a run cut into slices
            # meets it at the same point as one run
            bound = self._bound()
            if bound is not None:
                raise OutOfBudget(bound)

    def _node(self, lhs: str) -> dict:
        node = self._trie
        for c in reversed(lhs):
            node = node[c]
        return node

    def _insert(self, lhs: str, rhs: str) -> None:
        self.rules[lhs] = rhs
        node = self._trie
        for c in reversed(lhs):
            node = node.setdefault(c, {})
        node[_RHS] = rhs

    def _remove(self, lhs: str) -> None:
        del self.rules[lhs]
        path = []
        node = self._trie
        for c in reversed(lhs):
            path.append((node, c))
            node = node[c]
        del node[_RHS]
        for parent, c in reversed(path):  # prune empty branches
            if parent[c]:
                break
            del parent[c]
        if lhs in self._processed:
            self._processed.discard(lhs)
            del self._by_first[lhs[0]][lhs]
            del self._by_last[lhs[-1]][lhs]

    def _mark_processed(self, lhs: str) -> None:
        self._processed.add(lhs)
        self._by_first.setdefault(lhs[0], {})[lhs] = None
        self._by_last.setdefault(lhs[-1], {})[lhs] = None

    def inverse(self, s: str) -> str:
        """Return the inverse of an internal word."""
        return s.translate(self._inv)[::-1]


def _cancel(u: str, v: str) -> tuple[str, str]:
    """Cancel a common prefix and suffix (``x u y = x v y`` iff ``u = v`` in a group)."""
    i = 0
    n = min(len(u), len(v))
    while i < n and u[i] == v[i]:
        i += 1
    if i:
        u, v = u[i:], v[i:]
        n -= i
    j = 0
    while j < n and u[-1 - j] == v[-1 - j]:
        j += 1
    if j:
        u, v = u[:len(u) - j], v[:len(v) - j]
    return u, v
