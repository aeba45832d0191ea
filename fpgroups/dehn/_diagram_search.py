"""The search of :func:`~fpgroups.dehn.check_dehn` (:class:`DehnSearch`, a runner).

Its trivial words are boundaries of van Kampen diagrams glued one relator at a time,
commutators of powers of commuting pairs, and cyclic words with trivial abelianization
proven trivial by rewriting.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Iterator
from dataclasses import dataclass

from .._runner import OutOfBudget, Runner
from ..presentation import Presentation
from ..proofs import Consequence, Factor
from ..rewriting.completion import KnuthBendix
from ..rewriting.ordering_search import STEPS_PER_SECOND, search_orderings
from ..rewriting.system import RewritingSystem
from ..words import Word
from ._enumeration import _TrivialWords
from .algorithm import DehnSolver, symmetrized_with_provenance

# (word, proof, dehn_output, cyclic, proof_kind): what DehnSearch.best() returns
_Counterexample = tuple[Word, Consequence | None, Word, bool, str]


@dataclass
class _Node:
    """A trivial cyclically reduced word with the recipe of its proof."""

    word: Word
    proof: Consequence | None = None          # set for relators; else built from parent
    parent: _Node | None = None
    rotation: int = 0
    factor: Factor | None = None
    glued: Word = Word()
    unconjugate: Word = Word()

    def consequence(self) -> Consequence:
        if self.proof is None:
            p = self.parent
            x = p.word[: self.rotation]
            base = p.consequence().conjugate(x) * Consequence((self.factor,))
            self.proof = base.conjugate(self.unconjugate)
        return self.proof


__all__ = ["DehnSearch"]


class DehnSearch(Runner):
    """The counterexample search of :func:`~fpgroups.dehn.check_dehn` (a Runner).

    Three strategies in three phases (``phase``): ``'diagrams'`` glues relators to build
    trivial words as van Kampen diagram boundaries, shortest first, and tries
    commutators of powers of the commuting pairs it meets, for the first
    ``first_phase_candidates`` candidates; ``'enumeration'`` enumerates cyclic words with
    trivial abelianization, shortest first, proven trivial by a rewriting system (one
    length per step, resumable within a length); ``'diagrams again'`` resumes the diagram
    search up to ``max_candidates``; then ``'done'``. A cyclic counterexample (one even
    cyclic Dehn reduction leaves nonempty) ends the search; a linear one lets it look a
    little longer for a cyclic one.

    Parameters
    ----------
    P : Presentation
    max_length : int
        Longest word the diagram search builds (commutators of powers may be longer).
    max_candidates : int
        Trivial words tried in all (``stopped_by='max_candidates'`` when reached).
    first_phase_candidates : int, optional
        The diagram search's first share (default: half of ``max_candidates``).

    Notes
    -----
    A step is a candidate tested, or 1024 nodes of the enumeration tree. ``finished`` is
    True when a counterexample ended the search or every phase is done (``best()`` is
    then the verdict's evidence, or None). The search is deterministic: slices give the
    same result as one run (the rewriting system of the enumeration comes from
    :func:`~fpgroups.rewriting.ordering_search.search_orderings`, deterministic too, or
    from a completion bounded in steps).

    .. warning:: Whether Dehn's algorithm is complete for a presentation is undecidable;
       the search may never end without a bound (``max_candidates``, time or steps).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("Z2").presentation
    >>> search = DehnSearch(P, max_length=8)
    >>> search.run(max_steps=2)
    >>> search.stopped_by, search.best() is None
    ('steps', True)
    >>> search.run_for(5.0)
    >>> search.stopped_by, P.format(search.best()[0])
    ('finished', 'a^-2 b^-2 a^2 b^2')
    """

    def __init__(self, P: Presentation, max_length: int = 12, max_candidates: int = 100_000,
                 first_phase_candidates: int | None = None):
        super().__init__()
        self.P = P
        self.solver = DehnSolver(P)
        self.max_length = max_length
        self.max_candidates = max_candidates
        self.cap = max(1, max_candidates // 2) if first_phase_candidates is None else \
            first_phase_candidates
        self.phase = "diagrams"
        self.sym = symmetrized_with_provenance(P)
        self.by_first: dict[int, list] = {}
        for z, i, e, h in self.sym:
            self.by_first.setdefault(z[0], []).append((z, Factor(i, e, h)))
        self.seen: set[Word] = set()
        self.pairs: set[tuple[Word, Word]] = set()
        self.candidates = 0
        self.reached = 0
        self.exhausted = False
        self.stopped = ""
        self.strong: _Counterexample | None = None   # cyclic Dehn reduction misses it
        self.weak: _Counterexample | None = None     # only linear Dehn reduction misses it
        self.weak_at = 0
        self.start = time.monotonic()
        self.system: RewritingSystem | None = None  # the enumeration's rewriting system
        self._heap: list = []             # the diagram search's frontier
        self._counter = 0
        self._candidates = None           # the diagram search's position (a generator)
        self.enumeration: dict = {}
        self._enum: _TrivialWords | None = None
        self._pass: Iterator[Word | None] | None = None  # the current length's walk
        self._length = 0

    # -- results ------------------------------------------------------------------------
    def best(self):
        """``(word, proof, dehn_output, cyclic, proof_kind)`` of the best counterexample."""
        return self.strong or self.weak

    def stats(self) -> dict:
        return {"candidates": self.candidates, "max_length": self.max_length,
                "max_length_reached": self.reached, "commuting_pairs": len(self.pairs),
                "exhausted": self.exhausted, "stopped": self.stopped,
                "enumeration": dict(self.enumeration),
                "seconds": round(time.monotonic() - self.start, 3)}

    # -- the runner ---------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        """True when a counterexample ended the search or every phase is done."""
        return self.phase == "done"

    def _bound(self) -> str | None:
        if self.candidates >= self.max_candidates:
            self.stopped = f"candidate cap {self.max_candidates}"
            return "max_candidates"
        return None

    def _step(self) -> None:
        if self.phase == "enumeration":
            self._enumeration_step()
            return
        self._diagrams()
        if self.strong is not None:
            self.phase = "done"
        elif self.phase == "diagrams":
            if self.exhausted or self.candidates >= self.cap or self._weak_done():
                self.next_phase()
        elif self.exhausted or self._weak_done():   # the cap is the runner's bound
            self.phase = "done"

    def _after_run(self) -> None:
        # the report's wording of why the search stopped (DehnCheck.searched["stopped"])
        if self.stopped_by == "time":
            self.stopped = "time budget"
        elif self.stopped_by == "steps":
            self.stopped = "step budget"
        elif self.stopped_by == "max_candidates":
            self.stopped = f"candidate cap {self.max_candidates}"

    def next_phase(self) -> None:
        """End the current phase now (``check_dehn`` gives the diagrams half of the time)."""
        if self.phase == "diagrams":
            self.cap = self.max_candidates
            self.phase = "enumeration"
        elif self.phase == "enumeration":
            self._pass = None
            more = self.strong is None and not self.exhausted and \
                self.candidates < self.max_candidates
            self.phase = "diagrams again" if more else "done"
            if more:
                self.stopped = ""
        else:
            self.phase = "done"

    def _out_of_budget(self) -> bool:
        if self.candidates >= self.cap:
            self.stopped = f"candidate cap {self.cap}"
            return True
        reason = self._budget_spent()
        if reason is not None:
            self.stopped = "time budget" if reason == "time" else "step budget"
            return True
        return False

    def _weak_done(self) -> bool:
        return self.weak is not None and self.candidates > self.weak_at + 2000

    def _done(self) -> bool:
        # a cyclic counterexample ends the search; a linear one lets it look a bit longer
        if self.strong is not None or self._weak_done():
            return True
        return self._out_of_budget()

    def test(self, word: Word, proof_of, kind: str = "conjugates") -> None:
        """Try a trivial word.

        ``proof_of()`` builds its proof when it is a counterexample (None for
        ``kind='rewriting'``: then ``self.system`` is the proof).
        """
        self.candidates += 1
        self.steps += 1
        out = self.solver._reduce(word)
        if not out:
            return
        if self.solver.cyclic_reduce(word):
            if self.strong is None or len(word) < len(self.strong[0]):
                self.strong = (word, proof_of(), out, True, kind)
        elif self.weak is None:
            self.weak = (word, proof_of(), out, False, kind)
            self.weak_at = self.candidates

    # -- strategies 1-2: diagrams and commutators -----------------------------------------
    def _diagrams(self) -> None:
        """One candidate of the diagram search (none when done or out of budget)."""
        if self._candidates is None:
            self._candidates = self._diagram_candidates()
        if self._done():
            return
        item = next(self._candidates, None)   # None: exhausted (the generator says so)
        if item is not None:
            self.test(*item)

    def _diagram_candidates(self):
        """Yield every candidate of strategies 1-2 in order, as ``(word, proof_of)``.

        One generator holds the whole search's position, so a budget can stop it between
        any two candidates and the next run go on from there.
        """
        for i, r in enumerate(self.P.relators):
            u, core = r.cyclic_decomposition()
            if not core:
                continue
            key = core.cyclic_normal_form()
            if key in self.seen:
                continue
            self.seen.add(key)
            node = _Node(core, proof=Consequence((Factor(i, 1, u),)))
            yield from self.commutators(node)
            self._push(node)
        heap = self._heap
        while heap:
            length, _, node = heapq.heappop(heap)
            self.reached = max(self.reached, length)
            for child in self.expand(node):
                yield child.word, child.consequence
                yield from self.commutators(child)
                self._push(child)
        self.exhausted = True

    def _push(self, node: _Node) -> None:
        heapq.heappush(self._heap, (len(node.word), self._counter, node))
        self._counter += 1

    def expand(self, node: _Node):
        """Glue one relator to the boundary of ``node`` along a common segment."""
        w = node.word.letters
        n = len(w)
        for rot in range(n):
            rotated = Word._from_reduced(w[rot:] + w[:rot])
            for z, factor in self.by_first.get(-rotated[-1], ()):
                m, core = (rotated * z).cyclic_decomposition()
                if not core or len(core) > self.max_length:
                    continue
                key = core.cyclic_normal_form()
                if key in self.seen:
                    continue
                self.seen.add(key)
                yield _Node(core, parent=node, rotation=rot, factor=factor, glued=z,
                            unconjugate=m)

    def commutators(self, node: _Node):
        """If a rotation of the word is ``u^-1 v^-1 u v``, the commutators of powers to try."""
        w = node.word.letters
        n = len(w)
        if n % 2:
            return
        half = n // 2
        for rot in range(n):
            t = w[rot:] + w[:rot]
            for i in range(1, half):
                j = half - i
                u = Word._from_reduced(tuple(-x for x in reversed(t[:i])))
                v = Word._from_reduced(tuple(-x for x in reversed(t[i:i + j])))
                if t[i + j: 2 * i + j] != u.letters or t[2 * i + j:] != v.letters:
                    continue
                if (u, v) in self.pairs:
                    continue
                self.pairs.add((u, v))
                proof = node.consequence().conjugate(Word._from_reduced(w[:rot]))
                yield from self.powers(u, v, proof)

    def powers(self, u: Word, v: Word, proof: Consequence):
        """Yield the commutators ``[u^m, v^n]`` with their proofs, as ``(word, proof_of)``.

        The proofs come from ``[xy, z] = y^-1 [x,z] y [y,z]`` and
        ``[x, yz] = [x,z] z^-1 [x,y] z``.
        """
        limit = 4 * self.max_length
        col = [proof]                      # col[m-1] proves [u^m, v]
        for m in range(1, 5):
            if m > 1:
                col.append(col[-1].conjugate(u) * proof)
            row = col[m - 1]               # proves [u^m, v^n], n = 1, 2, ...
            um = u ** m
            for n in range(1, 5):
                if n > 1:
                    row = col[m - 1] * row.conjugate(v)
                word = um.commutator(v ** n)
                if len(word) > limit:
                    break
                if m * n > 1:
                    yield word, (lambda row=row: row)

    # -- strategy 3: enumeration of trivial words -----------------------------------------
    def _enumeration_step(self) -> None:
        """Test the next length of cyclic words with trivial abelianization image.

        Enumerate cyclically reduced words up to cyclic permutation and inversion,
        shortest first, whose abelianization image is 0; keep those a rewriting system
        (Knuth-Bendix under the ordering search) rewrites to 1, and test them. One
        length per step; a budget suspends the length's walk and the next run resumes it.
        """
        info = self.enumeration
        if self._enum is None:
            self._start_enumeration()
            return
        if self._pass is None:
            if self._length >= self.max_length:
                self.next_phase()
                return
            self._length += 1
            self._pass = self._enum.of_length(self._length)
        try:
            for word in self._pass:
                if word is None:         # 1024 nodes of the tree walked
                    self.steps += 1024
                    info["words"], info["abelian_zero"] = self._enum.leaves, \
                        self._enum.abelian_zero
                    self._check_budget()
                    continue
                info["trivial"] += 1
                self.test(word, lambda: None, kind="rewriting")
                if self.strong is not None:
                    self.phase = "done"
                    return
                if self._out_of_budget():
                    return
        except OutOfBudget as out:
            self.stopped = self.stopped or ("time budget" if out.reason == "time" else
                                            "step budget")
            raise
        finally:
            info["words"], info["abelian_zero"] = self._enum.leaves, self._enum.abelian_zero
        self._pass = None
        info["complete_up_to"] = self._length
        if self.weak is not None and self._length > len(self.weak[0]):
            self.next_phase()   # a linear counterexample: one length more at most

    def _start_enumeration(self) -> None:
        """Set up the triviality oracle of the enumeration.

        The oracle is a confluent system from the ordering search (a small part of the
        time left), else the rules of a completion bounded in steps.
        """
        info = self.enumeration
        self.stopped = ""
        left = self._seconds_left()
        if left is not None and left <= 0:
            info["skipped"] = "no time left after the diagram search"
            self.next_phase()
            return
        budget = 2.0 if left is None else min(0.3 * left, 2.0)
        found = search_orderings(self.P, budget=budget)
        if found.confluent:
            system = found.system
        else:
            seconds = 0.5 if left is None else min(0.1 * left, 0.5)
            kb = KnuthBendix(self.P)
            kb.run(max_seconds=seconds, max_steps=int(seconds * STEPS_PER_SECOND))
            system = RewritingSystem.from_runner(kb)
        self.system = system
        info.update(rewriting=_describe_system(self.P, system),
                    rewriting_confluent=system.confluent,
                    orderings_tried=len(found.attempts), words=0, trivial=0,
                    complete_up_to=0, abelian_zero=0)
        self._enum = _TrivialWords(self.P, system)

    def enumeration_story(self) -> str:
        info = self.enumeration
        if not info:
            return "no word enumeration (candidate cap reached)"
        if "skipped" in info:
            return f"no word enumeration ({info['skipped']})"
        done = info["complete_up_to"]
        stop = f", stopped by the {self.stopped}" if self.stopped else ""
        return (f"enumeration: {info['words']} cyclic words (up to rotation and inversion), "
                f"{info['abelian_zero']} with trivial abelianization, every length <= "
                f"{done} done{stop}; {info['trivial']} of them proven "
                f"trivial by {info['rewriting']}, all reduced to 1 by cyclic Dehn")


def _describe_system(P: Presentation, system) -> str:
    kind = "a confluent rewriting system" if system.confluent else \
        ("a rewriting system from a stopped Knuth-Bendix run (not confluent, but every "
         "rule is derived from the relators, so rewriting to 1 is a proof)")
    return (f"{kind} ({len(system)} rules, {system.ordering.describe(P.generators)})")
