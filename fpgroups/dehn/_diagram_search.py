"""The search of :func:`~fpgroups.dehn.check_dehn`: trivial words as boundaries of van Kampen
diagrams glued one relator at a time, and commutators of powers of commuting pairs.
"""

from __future__ import annotations

import heapq
import time
from dataclasses import dataclass

from ..presentation import Presentation
from ..proofs import Consequence, Factor
from ..rewriting.ordering_search import search_orderings
from ..rewriting.system import knuth_bendix
from ..words import Word
from ._enumeration import _Stop, _TrivialWords
from .algorithm import DehnSolver, symmetrized_with_provenance


@dataclass
class _Node:
    """A trivial cyclically reduced word with the recipe of its proof."""

    word: Word
    proof: Consequence | None = None          # set for relators; else built from parent
    parent: "_Node | None" = None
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


class _Search:
    def __init__(self, P: Presentation, max_length: int, deadline: float, cap: int):
        self.P = P
        self.solver = DehnSolver(P)
        self.max_length = max_length
        self.deadline = deadline
        self.cap = cap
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
        self.strong = None
        self.weak = None
        self.start = time.monotonic()
        self.system = None          # the rewriting system of the enumeration, if any
        self._heap: list | None = None   # the diagram search's state, kept to resume it
        self._counter = 0
        self._expanding = None
        self.enumeration: dict = {}

    # -- results ------------------------------------------------------------------------
    def best(self):
        return self.strong or self.weak

    def stats(self) -> dict:
        return {"candidates": self.candidates, "max_length": self.max_length,
                "max_length_reached": self.reached, "commuting_pairs": len(self.pairs),
                "exhausted": self.exhausted, "stopped": self.stopped,
                "enumeration": dict(self.enumeration),
                "seconds": round(time.monotonic() - self.start, 3)}

    def _out_of_budget(self) -> bool:
        if self.candidates >= self.cap:
            self.stopped = f"candidate cap {self.cap}"
            return True
        if time.monotonic() > self.deadline:
            self.stopped = "time budget"
            return True
        return False

    def _done(self) -> bool:
        # a cyclic counterexample ends the search; a linear one lets it look a bit longer
        if self.strong is not None:
            return True
        if self.weak is not None and self.candidates > self.weak_at + 2000:
            return True
        return self._out_of_budget()

    def test(self, word: Word, proof_of, kind: str = "conjugates") -> None:
        """Try a trivial word; ``proof_of()`` builds its proof when it is a counterexample
        (None for ``kind='rewriting'``: then ``self.system`` is the proof)."""
        self.candidates += 1
        out = self.solver._reduce(word)
        if not out:
            return
        if self.solver.cyclic_reduce(word):
            if self.strong is None or len(word) < len(self.strong[0]):
                self.strong = (word, proof_of(), out, True, kind)
        elif self.weak is None:
            self.weak = (word, proof_of(), out, False, kind)
            self.weak_at = self.candidates

    # -- strategies ---------------------------------------------------------------------
    def run(self) -> None:
        """The diagram search, resumable (call again with a later deadline or a new cap)."""
        if self._heap is None:
            self._heap = []
            for i, r in enumerate(self.P.relators):
                u, core = r.cyclic_decomposition()
                if not core:
                    continue
                key = core.cyclic_normal_form()
                if key in self.seen:
                    continue
                self.seen.add(key)
                node = _Node(core, proof=Consequence((Factor(i, 1, u),)))
                self.commutators(node)
                self._push(node)
        heap = self._heap
        while heap or self._expanding is not None:
            if self._done():
                return
            if self._expanding is None:
                length, _, node = heapq.heappop(heap)
                self.reached = max(self.reached, length)
                self._expanding = self.expand(node)
            for child in self._expanding:
                self.test(child.word, child.consequence)
                self.commutators(child)
                self._push(child)
                if self._done():
                    return
            self._expanding = None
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

    def commutators(self, node: _Node) -> None:
        """If a rotation of the word is ``u^-1 v^-1 u v``, try commutators of powers."""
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
                self.powers(u, v, proof)
                if self._done():
                    return

    def powers(self, u: Word, v: Word, proof: Consequence) -> None:
        """Test ``[u^m, v^n]`` with proofs from ``[xy, z] = y^-1 [x,z] y [y,z]`` and
        ``[x, yz] = [x,z] z^-1 [x,y] z``."""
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
                    self.test(word, lambda row=row: row)
                if self._done():
                    return

    # -- strategy 3: enumeration of trivial words -----------------------------------------
    def enumerate_trivial(self) -> None:
        """Enumerate cyclically reduced words up to cyclic permutation and inversion,
        shortest first, whose abelianization image is 0; keep those a rewriting system
        (Knuth-Bendix under the ordering search) rewrites to 1, and test them."""
        info = self.enumeration
        left = self.deadline - time.monotonic()
        if left <= 0:
            info["skipped"] = "no time left after the diagram search"
            return
        found = search_orderings(self.P, budget=min(0.3 * left, 2.0))
        system = found.system if found.confluent else \
            knuth_bendix(self.P, max_seconds=min(0.1 * left, 0.5), progress=False)
        self.system = system
        info.update(rewriting=_describe_system(self.P, system),
                    rewriting_confluent=system.confluent,
                    orderings_tried=len(found.attempts), words=0, trivial=0,
                    complete_up_to=0)
        enum = _TrivialWords(self.P, system)
        try:
            for n in range(1, self.max_length + 1):
                for word in enum.of_length(n, self):
                    info["trivial"] += 1
                    self.test(word, lambda: None, kind="rewriting")
                    if self.strong is not None or self._out_of_budget():
                        return
                info["complete_up_to"] = n
                if self.weak is not None:  # a linear counterexample: one length more at most
                    if n > len(self.weak[0]):
                        return
        except _Stop:
            self.stopped = self.stopped or "time budget"
        finally:
            info["words"] = enum.leaves
            info["abelian_zero"] = enum.abelian_zero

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
