"""The Knuth-Bendix completion engine: a resumable runner over internal words.

:class:`KnuthBendix` completes the rewriting system of a group presentation under a
reduction ordering. It follows the runner contract of libsemigroups: :meth:`run_for`,
:meth:`run_until`, :meth:`run`, and the states ``finished`` / ``stopped_by``. Completion
need not terminate (whether a finite confluent system exists is undecidable), so every
run is bounded by time, rule count or rule length, and a run stopped by a bound never
reports ``confluent``.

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

A time budget is honoured inside long steps too: rewriting a long word, forming the
critical pairs of a long rule and interreduction read the clock as they go, and a step
cut by the deadline resumes where it stopped (a partly rewritten word is equal to the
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
from collections.abc import Callable, Iterator
from typing import Any

from ..errors import FPGroupsError
from ..presentation import Presentation
from .orderings import Ordering, as_ordering, encode

__all__ = ["KnuthBendix", "reduce_with_trie"]

_RHS = ""  # the trie key holding a rule's right side (no letter is the empty string)


class _OutOfTime(Exception):
    """A long step passed the run's deadline; ``word`` (equal to the input in the group,
    its first ``irreducible`` letters irreducible) lets the step resume later."""

    def __init__(self, word: str = "", irreducible: int = 0):
        super().__init__("deadline")
        self.word = word
        self.irreducible = irreducible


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
    stack: list[str] = list(s[:irreducible])
    push = stack.append
    inp = list(s[irreducible:])
    inp.reverse()
    pop = inp.pop
    extend = inp.extend
    tick = -1 if deadline is None else 256   # -1 never counts down to 0
    while inp:
        tick -= 1
        if not tick:
            if time.perf_counter() > deadline:
                raise _OutOfTime("".join(stack) + "".join(reversed(inp)), len(stack))
            tick = 256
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
    return "".join(stack)


class KnuthBendix:
    """Resumable Knuth-Bendix completion for a group presentation.

    Parameters
    ----------
    presentation : Presentation
    ordering : Ordering, str or sequence, optional
        See :func:`fpgroups.rewriting.orderings.as_ordering` (default: shortlex ``a A b B ...``).
    max_rules : int, optional
        Stop when the system has more rules than this.
    max_length : int, optional
        Set aside equations whose left side is longer than this (then the result cannot be
        confluent unless they become joinable).

    Warnings
    --------
    Termination is undecidable: always run with a time or rule bound.
    """

    def __init__(self, presentation: Presentation, ordering: Any = None,
                 max_rules: int | None = None, max_length: int | None = None):
        if not isinstance(presentation, Presentation):
            raise FPGroupsError("knuth_bendix needs an fpgroups.Presentation, got "
                                f"{type(presentation).__name__}")
        for name, value in (("max_rules", max_rules), ("max_length", max_length)):
            if value is not None and (isinstance(value, bool) or not isinstance(value, int)
                                      or value < 0):
                raise FPGroupsError(f"{name} must be a non-negative integer or None, got "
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
        self._by_first: dict[str, set[str]] = {}
        self._by_last: dict[str, set[str]] = {}
        self._deferred: list[tuple[str, str]] = []
        self._pending: list[list] = []    # equations [u, ku, v, kv] (prefixes irreducible)
        self._stale: dict[str, int] = {}   # rules whose right side must be re-reduced
        self._overlaps: Iterator | None = None  # the critical pairs being formed
        self._pairs_so_far: list | None = None
        self._deadline: float | None = None
        self.stopped_by: str | None = None
        self.elapsed = 0.0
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
    def run_for(self, seconds: float) -> None:
        """Run for at most ``seconds`` (resumable)."""
        self.run_until(None, seconds)

    def run(self, max_seconds: float | None = None) -> None:
        """Run until finished, or until a bound (``max_seconds``, rules, length) stops it."""
        self.run_until(None, max_seconds)

    def run_until(self, stop: Callable[["KnuthBendix"], bool] | None,
                  max_seconds: float | None = None,
                  progress: Callable[["KnuthBendix"], None] | None = None) -> None:
        """Run until finished, ``stop(self)`` is true, or ``max_seconds`` have passed.

        ``stopped_by`` is then None (finished), 'stop', 'max_seconds', 'max_rules' or
        'max_length'. The deadline is also checked inside long steps (rewriting a long
        word, forming the critical pairs of a long rule, interreduction), which then
        resume where they stopped on the next run.
        """
        start = time.perf_counter()
        deadline = None if max_seconds is None else start + max_seconds
        self._deadline = deadline
        self.stopped_by = None
        heap = self._heap
        rules = self.rules
        last_progress = start
        try:
            while not self.finished:
                if deadline is not None and time.perf_counter() >= deadline:
                    self.stopped_by = "max_seconds"
                    break
                if self.max_rules is not None and len(rules) > self.max_rules:
                    self.stopped_by = "max_rules"
                    break
                if stop is not None and stop(self):
                    self.stopped_by = "stop"
                    break
                if self._overlaps is not None:
                    self._form_pairs()
                elif self._pending or self._stale:
                    self._drain()
                else:
                    _, _, lhs = heapq.heappop(heap)
                    if lhs in rules and lhs not in self._processed:
                        self._mark_processed(lhs)
                        self._overlaps = self._critical_pairs(lhs)
                if progress is not None:
                    now = time.perf_counter()
                    if now - last_progress > 0.2:
                        progress(self)
                        last_progress = now
        except _OutOfTime:
            self.stopped_by = "max_seconds"
        finally:
            self._deadline = None
        if self.finished and self.stopped_by is None and self._deferred_unresolved():
            self.stopped_by = "max_length"
        self.elapsed += time.perf_counter() - start

    # -- completion ------------------------------------------------------------------------
    def _check_clock(self) -> None:
        if self._deadline is not None and time.perf_counter() > self._deadline:
            raise _OutOfTime

    def _critical_pairs(self, lhs: str) -> Iterator[list]:
        """The overlaps of ``lhs`` with the processed rules, one position at a time (the
        rules do not change while this generator is pending)."""
        rules = self.rules
        rhs = rules[lhs]
        n = len(lhs)
        by_first, by_last = self._by_first, self._by_last
        # lhs then M: a proper suffix of lhs is a proper prefix of M
        for p in range(1, n):
            tail = lhs[p:]
            t = n - p
            yield [(rhs + m[t:], lhs[:p] + rules[m]) for m in by_first.get(lhs[p], ())
                   if len(m) > t and m.startswith(tail)]
        # M then lhs: a proper suffix of M is a proper prefix of lhs (M == lhs done above)
        for k in range(1, n):
            head = lhs[:k]
            yield [(rules[m] + lhs[k:], m[:-k] + rhs) for m in by_last.get(lhs[k - 1], ())
                   if m != lhs and len(m) > k and m.endswith(head)]

    def _form_pairs(self) -> None:
        """Collect the pending rule's critical pairs (resumable), then queue them."""
        if self._pairs_so_far is None:
            self._pairs_so_far = []
        pairs = self._pairs_so_far
        for chunk in self._overlaps:
            pairs += chunk
            self._check_clock()
        self._overlaps = None
        self._pairs_so_far = None
        self.n_pairs += len(pairs)
        pairs.sort(key=lambda uv: len(uv[0]) + len(uv[1]))
        self._queue(pairs)

    def _queue(self, equations: list[tuple[str, str]]) -> None:
        # [u, ku, v, kv]: u[:ku] and v[:kv] are known to be irreducible
        self._pending.extend([u, 0, v, 0] for u, v in reversed(equations))

    def _drain(self) -> None:
        """Add the pending equations (shortest first) with interreduction; resumable: an
        interrupted rewriting keeps its partial result, which is equal in the group."""
        stack = self._pending
        key = self._key
        rules = self.rules
        stale = self._stale
        deadline = self._deadline
        clock = time.perf_counter
        trie = self._trie
        while stack or stale:
            if deadline is not None and clock() > deadline:
                raise _OutOfTime
            if stale:  # re-reduce right sides before the next equation
                lhs, k = next(iter(stale.items()))
                if lhs in rules:
                    try:
                        new = reduce_with_trie(self._trie, rules[lhs], deadline, k)
                    except _OutOfTime as out:
                        rules[lhs] = out.word
                        self._node(lhs)[_RHS] = out.word
                        stale[lhs] = out.irreducible
                        raise
                    rules[lhs] = new
                    self._node(lhs)[_RHS] = new
                del stale[lhs]
                continue
            eq = stack[-1]
            try:
                if eq[1] < len(eq[0]):
                    eq[0] = reduce_with_trie(trie, eq[0], deadline, eq[1])
                    eq[1] = len(eq[0])
                if eq[3] < len(eq[2]):
                    eq[2] = reduce_with_trie(trie, eq[2], deadline, eq[3])
                    eq[3] = len(eq[2])
            except _OutOfTime as out:
                side = 0 if eq[1] < len(eq[0]) else 2
                eq[side], eq[side + 1] = out.word, out.irreducible
                raise
            stack.pop()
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
            for lhs in [m for m in rules if u in m and m != u]:
                stack.append([lhs, 0, rules[lhs], 0])
                self._remove(lhs)
            for lhs, rhs in rules.items():
                if len(rhs) >= len(u) and u in rhs:
                    stale[lhs] = 0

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
            self._by_first[lhs[0]].discard(lhs)
            self._by_last[lhs[-1]].discard(lhs)

    def _mark_processed(self, lhs: str) -> None:
        self._processed.add(lhs)
        self._by_first.setdefault(lhs[0], set()).add(lhs)
        self._by_last.setdefault(lhs[-1], set()).add(lhs)

    def inverse(self, s: str) -> str:
        """The inverse of an internal word."""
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
