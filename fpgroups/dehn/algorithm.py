"""Dehn's algorithm: shorten a word by replacing more than half of a relator.

:class:`DehnSolver` builds, once, an Aho-Corasick automaton over every subword that is
longer than half of a symmetrized relator (each with its shorter replacement). A word is
read letter by letter onto a stack together with the automaton state after each letter:
free cancellation pops, a match replaces the top of the stack and pushes the replacement
back onto the input. The stack never holds a match, so nothing is ever rescanned and the
reduction takes time linear in the length of the word (times the longest relator).

Dehn's algorithm always returns a word equal to its input in the group. It decides the
word problem only for some presentations (exactly the hyperbolic groups have one); the
solver says ``complete=True`` only with a certificate it checked itself: C'(1/6) small
cancellation (Greendlinger's lemma); a caller's hypothesis is recorded, never believed.

Long relators: the automaton holds every more-than-half prefix of every rotation (about
``n^2`` states for a relator of length ``n``), so beyond :data:`AUTOMATON_MAX_STATES` the
solver matches by rolling hashes of the ``n//2 + 1`` letters on top of the stack instead
(memory linear in the relators, the same replacements). Every reduction
can be traced, and the trace is an explicit :class:`~fpgroups.proofs.Consequence`: a
proof, checkable by free reduction alone, that the input times the inverse of the output
is trivial.

Examples
--------
>>> import fpgroups as fg
>>> s = fg.DehnSolver(fg.examples.get("surface2").presentation)
>>> s.complete, s.is_identity("a^-1 b^-1 a b c^-1 d^-1 c d")
(True, True)
>>> r = s.reduce("b^-1 a b c^-1 d^-1 c d", trace=True)
>>> s.presentation.format(r.output), r.consequence().proves(s.presentation, r.relation())
('a', True)

References
----------
M. Dehn, *Transformation der Kurven auf zweiseitigen Flächen*, Math. Ann. 72 (1912).
Lyndon & Schupp, *Combinatorial Group Theory*, V.4 (Greendlinger's lemma, Theorem 4.4).
Bhattacharya & Ghrist, *Path Homotopy Invariants*, sections 3.2-3.3.
"""

from __future__ import annotations

from collections import deque
from fractions import Fraction
from dataclasses import dataclass

from ..errors import NotProvenError, SolverError
from ..presentation import Presentation, WordInput
from ..proofs import Consequence, Factor
from ..solvers.base import Solver
from ..words import Word, prefix_function
from ._pieces import piece_ratio

__all__ = ["DehnSolver", "DehnReduction", "Replacement", "dehn_method", "TREFOIL_DEHN",
           "symmetrized_with_provenance"]

#: Dehn presentation of the standard 3-crossing trefoil diagram, derived by hand (one
#: generator per bounded region; the unbounded region O is the base point, O = 1). Regions:
#: the central triangle C and the lobes L1, L2, L3 (lobe Li between crossings i-1 and i).
#: Around crossing i the regions are C, Li, O, L(i+1); the over-arc has C | Li on its two
#: sides before the crossing and L(i+1) | O after it, so its Wirtinger generator gives
#: C Li^-1 = L(i+1) O^-1, the relator ``C Li^-1 O L(i+1)^-1`` with O deleted. Eliminating
#: C and L3 leaves L1 L2 L1 = L2 L1 L2: the trefoil group (= B3); the tests check it also
#: by counting homomorphisms to S3 (12) and S4 (96) against ``tests/data/knots``.
TREFOIL_DEHN = "<C, L1, L2, L3 | C L1^-1 L2^-1, C L2^-1 L3^-1, C L3^-1 L1^-1>"


@dataclass(frozen=True)
class Replacement:
    """One step of Dehn's algorithm: ``removed`` at ``position`` became ``inserted``.

    Attributes
    ----------
    position : int
        Offset of the removed subword in the (freely reduced) word of that moment.
    removed, inserted : Word
        ``removed * inserted^-1`` is a cyclic permutation of a relator or its inverse.
    factor : Factor
        The step as a conjugate of a relator: word before times word after^-1.
    """

    position: int
    removed: Word
    inserted: Word
    factor: Factor


@dataclass(frozen=True)
class DehnReduction:
    """The result of a traced reduction: ``conjugator^-1 input conjugator = output`` in G.

    The linear algorithm has an empty ``conjugator``; the cyclic one may rotate the word.

    Attributes
    ----------
    input, output, conjugator : Word
    replacements : tuple of Replacement
    proof : Consequence
        Proves ``conjugator^-1 input conjugator output^-1`` trivial.
    presentation : Presentation
    """

    input: Word
    output: Word
    conjugator: Word
    replacements: tuple[Replacement, ...]
    proof: Consequence
    presentation: Presentation

    def relation(self) -> Word:
        """Return the word ``conjugator^-1 input conjugator output^-1`` the proof proves trivial."""
        return self.input.conjugate(self.conjugator) * self.output.inverse()

    def consequence(self) -> Consequence:
        """Return the explicit product of conjugates of relators equal to :meth:`relation`."""
        return self.proof

    def check(self) -> None:
        """Raise :class:`~fpgroups.errors.VerificationError` unless the proof is right."""
        self.proof.check(self.presentation, self.relation())


class DehnSolver(Solver):
    """Dehn's algorithm (linear and cyclic) for a presentation.

    Parameters
    ----------
    presentation : Presentation
    certificate : str, optional
        A claim of completeness that the solver verifies itself: it is accepted only when
        :func:`~fpgroups.dehn.cancellation.small_cancellation` proves C'(1/6) (the stored
        certificate is then the library's own theorem), and refused with
        :class:`~fpgroups.errors.NotProvenError` otherwise. No caller's word makes the
        solver complete.
    hypothesis : str, optional
        A named hypothesis the caller vouches for (e.g. ``"hyperbolic: checked with another
        tool"``). It is recorded in :attr:`hypothesis` and changes nothing else: a
        hypothesis is not a proof, so ``complete`` stays None unless C'(1/6) is proven
        here. A group with a complete Dehn presentation is hyperbolic, so no hypothesis
        could be true for Z^2, Z x F2, braid groups or any nontrivial knot group (they
        contain Z^2); Weinbaum's theorem on alternating diagrams gives C(4)-T(4), a
        solvable word problem, not Dehn completeness.

    Attributes
    ----------
    complete : True or None
        True only when C'(1/6) is proven here; then a nonempty reduction proves
        non-triviality.
    hypothesis : str or None
        The caller's unproven hypothesis, recorded (never reported as ``complete``).

    Notes
    -----
    ``is_identity(w)`` is True when Dehn's algorithm reduces ``w`` to the empty word;
    False only when the solver is complete, or when a separation oracle (attached by the
    front door) finds a quotient in which ``w`` is nontrivial; None otherwise.

    Examples
    --------
    >>> import fpgroups as fg
    >>> s = DehnSolver(fg.examples.get("Z2").presentation)
    >>> s.complete, s.normal_form("a b a^-1")
    (None, Word([2]))
    >>> s.is_identity("a^2 b^2 a^-2 b^-2") is None    # trivial, but Dehn cannot see it
    True
    >>> assumed = DehnSolver(fg.examples.get("Z2").presentation, hypothesis="hyperbolic")
    >>> assumed.complete, assumed.hypothesis        # recorded, not believed
    (None, 'hyperbolic')
    """

    canonical = False
    method = "dehn"

    def __init__(self, presentation: Presentation, certificate: str | None = None, *,
                 hypothesis: str | None = None):
        super().__init__(presentation)
        for name, value in (("certificate", certificate), ("hypothesis", hypothesis)):
            if value is not None and (not isinstance(value, str) or not value):
                raise SolverError(f"a Dehn {name} must be a nonempty name, got {value!r}")
        self._automaton = _matcher(presentation)
        self.hypothesis = hypothesis
        self._certificate = _proven_certificate(presentation)
        if certificate is not None and self._certificate is None:
            raise NotProvenError(
                f"DehnSolver cannot verify the certificate {certificate!r} for {presentation}: "
                "only C'(1/6) small cancellation, checked here, makes it complete; pass "
                "hypothesis= to record an unproven assumption (complete stays None)")
        self.complete = True if self._certificate is not None else None

    @property
    def certificate(self) -> str | None:
        """Why Dehn's algorithm is complete here (None when nothing is proven)."""
        return self._certificate

    @property
    def max_relator_length(self) -> int:
        """Length of the longest symmetrized relator."""
        return self._automaton.max_length

    def _reduce(self, word: Word) -> Word:
        return Word._from_reduced(tuple(self._automaton.run(word.letters, None)))

    def _triviality_proof(self, word: Word) -> DehnReduction | None:
        """Return the traced reduction of ``word`` to the empty word (its proof), or None."""
        reduction = self.reduce(word, trace=True)
        if isinstance(reduction, DehnReduction) and not reduction.output:
            return reduction
        return None

    def reduce(self, w: WordInput, trace: bool = False) -> Word | DehnReduction:
        """Dehn-reduce ``w``; with ``trace=True`` return a :class:`DehnReduction` with proof.

        Tracing copies the prefix at each replacement (quadratic in the worst case); the
        untraced reduction is linear.

        Examples
        --------
        >>> import fpgroups as fg
        >>> s = DehnSolver(fg.examples.get("surface2").presentation)
        >>> s.presentation.format(s.reduce("a^-1 b^-1 a b c^-1"))   # 5 of 8 letters -> 3
        'd^-1 c^-1 d'
        """
        word = self.presentation.word(w)
        if not trace:
            return self._reduce(word)
        steps: list[Replacement] = []
        out = Word._from_reduced(tuple(self._automaton.run(word.letters, steps)))
        proof = Consequence(tuple(s.factor for s in steps))
        return DehnReduction(word, out, Word(), tuple(steps), proof, self.presentation)

    def cyclic_reduce(self, w: WordInput, trace: bool = False) -> Word | DehnReduction:
        """Reduce ``w`` by Dehn's algorithm read cyclically.

        The result is a cyclically reduced conjugate of ``w`` with no more-than-half relator
        subword read cyclically (for conjugacy and cyclic words).

        Examples
        --------
        >>> import fpgroups as fg
        >>> P = fg.examples.get("robots3").presentation
        >>> s = DehnSolver(P)
        >>> P.format(s.reduce("d a c d^-1 c^-1 a^-1"))     # linear Dehn is stuck
        'd a c d^-1 c^-1 a^-1'
        >>> s.cyclic_reduce("d a c d^-1 c^-1 a^-1")         # a relator hides across the seam
        Word([])
        """
        word = self.presentation.word(w)
        auto = self._automaton
        steps: list[Replacement] | None = [] if trace else None
        conj = Word()
        proof = Consequence()
        current = Word._from_reduced(tuple(auto.run(word.letters, steps)))
        if trace:
            proof = Consequence(tuple(s.factor for s in steps))
        while True:
            m, core = current.cyclic_decomposition()
            if trace and m:
                proof = proof.conjugate(m)
            conj = conj * m
            start = auto.seam_match(core.letters)
            if start < 0:
                break
            x = core[:start]
            rotated = Word._from_reduced(core.letters[start:] + core.letters[:start])
            conj = conj * x
            if trace:
                more: list[Replacement] = []
                current = Word._from_reduced(tuple(auto.run(rotated.letters, more)))
                proof = proof.conjugate(x) * Consequence(tuple(s.factor for s in more))
                steps.extend(more)
            else:
                current = Word._from_reduced(tuple(auto.run(rotated.letters, None)))
        if not trace:
            return core
        return DehnReduction(word, core, conj, tuple(steps), proof, self.presentation)

    def long_subword(self, w: WordInput) -> tuple[int, int] | None:
        """``(start, length)`` of a more-than-half relator subword of ``w``, or None.

        Examples
        --------
        >>> import fpgroups as fg
        >>> DehnSolver(fg.examples.get("Z2").presentation).long_subword("b b a b a^-1")
        (2, 3)
        """
        return self._automaton.find(self.presentation.word(w).letters)


def dehn_method(P: Presentation, **options) -> DehnSolver | None:
    """Return a :class:`DehnSolver` when Dehn's algorithm is proven complete for ``P``, else None.

    Suitable for :func:`fpgroups.word_problem` (the front door's registry).

    Examples
    --------
    >>> import fpgroups as fg
    >>> dehn_method(fg.examples.get("surface3").presentation).method
    'dehn'
    >>> dehn_method(fg.examples.get("Z2").presentation) is None
    True
    """
    solver = DehnSolver(P)
    return solver if solver.complete else None


class _Automaton:
    """Aho-Corasick automaton over the more-than-half subwords of symmetrized relators."""

    def __init__(self, P: Presentation):
        patterns: dict[tuple, tuple] = {}
        self.max_length = 0
        for z, i, e, h in symmetrized_with_provenance(P):
            n = len(z)
            self.max_length = max(self.max_length, n)
            letters = z.letters
            for k in range(n // 2 + 1, n + 1):
                s, t = letters[:k], letters[k:]
                repl = tuple(-x for x in reversed(t))
                old = patterns.get(s)
                if old is None or len(repl) < len(old[1]):
                    patterns[s] = (k, repl, i, e, h, letters)
        alphabet = [x for g in range(1, P.n_generators + 1) for x in (g, -g)]
        goto: list[dict[int, int]] = [{}]
        terminal: list[tuple | None] = [None]
        for s, data in patterns.items():
            state = 0
            for x in s:
                nxt = goto[state].get(x)
                if nxt is None:
                    nxt = len(goto)
                    goto[state][x] = nxt
                    goto.append({})
                    terminal.append(None)
                state = nxt
            terminal[state] = data
        # breadth-first: failure links, complete transitions, longest-suffix outputs
        fail = [0] * len(goto)
        out = list(terminal)
        delta: list[dict[int, int]] = [dict() for _ in goto]
        queue: deque[int] = deque()
        for x in alphabet:
            nxt = goto[0].get(x)
            if nxt is None:
                delta[0][x] = 0
            else:
                delta[0][x] = nxt
                queue.append(nxt)
        while queue:
            state = queue.popleft()
            if out[state] is None:
                out[state] = out[fail[state]]
            for x in alphabet:
                nxt = goto[state].get(x)
                if nxt is None:
                    delta[state][x] = delta[fail[state]][x]
                else:
                    fail[nxt] = delta[fail[state]][x]
                    delta[state][x] = nxt
                    queue.append(nxt)
        self.delta = delta
        self.out = out
        self.patterns = patterns

    def run(self, letters, steps: list | None) -> list[int]:
        """Dehn-reduce ``letters`` (freely reduced or not); append Replacements to ``steps``."""
        delta, out = self.delta, self.out
        stack: list[int] = []
        states = [0]
        pending = list(reversed(letters))
        pop = pending.pop
        while pending:
            x = pop()
            if stack and stack[-1] == -x:
                stack.pop()
                states.pop()
                continue
            state = delta[states[-1]][x]
            stack.append(x)
            states.append(state)
            match = out[state]
            if match is not None:
                k, repl = match[0], match[1]
                if steps is not None:
                    steps.append(_replacement(stack, match))
                del stack[-k:]
                del states[-k:]
                pending.extend(reversed(repl))
        return stack

    def find(self, letters) -> tuple[int, int] | None:
        """First (leftmost-ending) match in a freely reduced word: (start, length)."""
        delta, out = self.delta, self.out
        state = 0
        for j, x in enumerate(letters):
            state = delta[state][x]
            if out[state] is not None:
                k = out[state][0]
                return (j - k + 1, k)
        return None

    def seam_match(self, core) -> int:
        """Start of a match crossing the end of the cyclic word ``core`` (no match inside).

        Returns -1 when there is none. Matches longer than ``core`` are ignored.
        """
        n = len(core)
        if n == 0:
            return -1
        delta, out = self.delta, self.out
        state = 0
        extended = core + core[: min(n - 1, self.max_length - 1)]
        for j, x in enumerate(extended):
            state = delta[state][x]
            match = out[state]
            if match is not None and j >= n:
                k = match[0]
                if k <= n:
                    return j - k + 1
                # a longer-than-word match may hide a shorter one ending here
                for kk in range(n, n // 2, -1):
                    if tuple(extended[j - kk + 1: j + 1]) in self.patterns:
                        return j - kk + 1
        return -1


def _replacement(stack: list[int], match: tuple) -> Replacement:
    k, repl, i, e, h, _ = match
    prefix = Word._from_reduced(tuple(stack[:-k]))
    removed = Word._from_reduced(tuple(stack[-k:]))
    factor = Factor(i, e, h * prefix.inverse())
    return Replacement(len(prefix), removed, Word._from_reduced(repl), factor)


def symmetrized_with_provenance(P: Presentation) -> list[tuple[Word, int, int, Word]]:
    """Symmetrized relators ``z`` with ``(i, e, h)`` such that ``z = h^-1 r_i^e h``.

    Deduplicated by word (the first provenance is kept), in the order of
    :meth:`Presentation.symmetrized_relators`.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
    >>> z, i, e, h = symmetrized_with_provenance(P)[1]
    >>> z == P.relators[i].conjugate(h)
    True
    """
    seen: dict[Word, tuple] = {}
    for i, r in enumerate(P.relators):
        u, core = r.cyclic_decomposition()
        if not core:
            continue
        for e, base in ((1, core), (-1, core.inverse())):
            t = base.letters
            for p in range(len(t)):
                z = Word._from_reduced(t[p:] + t[:p])
                if z not in seen:
                    seen[z] = (z, i, e, u * Word._from_reduced(t[:p]))
    return list(seen.values())


#: Largest Aho-Corasick automaton built (estimated states: ``2 n^2`` per relator of length
#: ``n``); bigger presentations are matched by :class:`_HashMatcher` (linear memory).
AUTOMATON_MAX_STATES = 20_000

#: Largest total length of the relators' cyclic cores whose small cancellation conditions the
#: solver computes (near-linear time and memory since issue 13.10: R* is never materialized);
#: beyond it C'(1/6) is not checked and the solver is not complete (nothing proven).
SMALL_CANCELLATION_MAX_LETTERS = 2_000_000


def _small_cancellation_checked(P: Presentation) -> bool:
    """Return True when the relators are short enough for :func:`_proven_certificate` to decide."""
    return sum(len(r.cyclically_reduce()) for r in P.relators) <= SMALL_CANCELLATION_MAX_LETTERS


def _symmetrized_size(P: Presentation) -> int:
    """Return ``sum 2 n^2`` over the relators' cores (letters of R*, states of the automaton)."""
    return sum(2 * len(r.cyclically_reduce()) ** 2 for r in P.relators)


def _proven_certificate(P: Presentation) -> str | None:
    """Return the C'(1/6) certificate when small cancellation proves it here, else None.

    Only the piece ratio is computed (what C'(1/6) needs), as
    :attr:`~fpgroups.dehn.cancellation.SmallCancellation.dehn_certificate` words it.
    """
    if not _small_cancellation_checked(P):
        return None
    sym = P.symmetrized_relators()
    if not sym:
        return "no relators: Dehn's algorithm is free reduction in a free group"
    ratio = piece_ratio(sym)
    if ratio >= Fraction(1, 6):
        return None
    return (f"C'(1/6) small cancellation (largest piece ratio {ratio}): "
            "Greendlinger's lemma, Lyndon-Schupp V.4.4")


def _matcher(P: Presentation, force_hash: bool = False) -> _Automaton | _HashMatcher:
    """Return the Aho-Corasick automaton when it is small enough, else the hash matcher."""
    if force_hash or _symmetrized_size(P) > AUTOMATON_MAX_STATES:
        return _HashMatcher(P)
    return _Automaton(P)


_MOD = (1 << 61) - 1
_BASE = 1_000_003


def _period(t: tuple) -> int:
    """Return the least p such that ``t`` is a power of ``t[:p]`` (prefix function, linear)."""
    n = len(t)
    p = n - prefix_function(t)[-1] if n else 1
    return p if n % p == 0 else n


class _HashMatcher:
    """Dehn matching in memory linear in the relators, by rolling hashes.

    The stack never holds a match and grows one letter at a time, so a match, when one
    appears, ends at the top and has the least length ``n//2 + 1`` of its relator's
    patterns (a longer one would contain an earlier match). So it suffices to look up the
    hash of the top ``n//2 + 1`` letters, for each relator length ``n``, among the hashes
    of the cyclic subwords of that length of the relators and their inverses; every hit
    is verified letter by letter, so a collision costs time, never a wrong step. The
    replacements are those of :class:`_Automaton` (longest pattern, then shortest
    replacement, then the first relator).
    """

    def __init__(self, P: Presentation):
        self.offset = P.n_generators + 1
        self.max_length = 0
        self.bases: list[tuple[int, int, tuple, Word]] = []   # (i, e, core letters, u)
        tables: dict[int, dict[int, list[tuple[int, int]]]] = {}
        for i, r in enumerate(P.relators):
            u, core = r.cyclic_decomposition()
            n = len(core)
            if not n:
                continue
            self.max_length = max(self.max_length, n)
            k = n // 2 + 1
            table = tables.setdefault(k, {})
            bk = pow(_BASE, k, _MOD)
            for e, base in ((1, core), (-1, core.inverse())):
                t = base.letters
                b = len(self.bases)
                self.bases.append((i, e, t, u))
                doubled = t + t[:k]
                h = 0
                for x in doubled[:k]:
                    h = (h * _BASE + x + self.offset) % _MOD
                for p in range(_period(t)):
                    table.setdefault(h, []).append((b, p))
                    h = (h * _BASE + doubled[p + k] + self.offset - bk *
                         (doubled[p] + self.offset)) % _MOD
        self.levels = [(k, pow(_BASE, k, _MOD), tables[k]) for k in sorted(tables, reverse=True)]

    def _hit(self, letters, end: int, prefix: list[int], longest: int | None = None
             ) -> tuple[int, int, int] | None:
        """Return the match ending just before ``end`` (a verified table entry), or None.

        Matches longer than ``longest`` (when given) are ignored.
        """
        for k, bk, table in self.levels:
            if end < k or (longest is not None and k > longest):
                continue
            found = table.get((prefix[end] - prefix[end - k] * bk) % _MOD)
            if found is None:
                continue
            best = None
            for b, p in found:
                t = self.bases[b][2]
                n = len(t)
                if best is not None and n >= len(self.bases[best[0]][2]):
                    continue
                if all(letters[end - k + j] == t[(p + j) % n] for j in range(k)):
                    best = (b, p)
            if best is not None:
                return (k, *best)
        return None

    def _match(self, k: int, b: int, p: int, tracing: bool) -> tuple:
        """Return the match tuple of :class:`_Automaton` for rotation ``p`` of base ``b``."""
        i, e, t, u = self.bases[b]
        z = t[p:] + t[:p]
        repl = tuple(-x for x in reversed(z[k:]))
        h = u * Word._from_reduced(t[:p]) if tracing else None
        return (k, repl, i, e, h, z)

    def run(self, letters, steps: list | None) -> list[int]:
        """Dehn-reduce ``letters`` (freely reduced or not); append Replacements to ``steps``."""
        offset = self.offset
        stack: list[int] = []
        prefix = [0]
        pending = list(reversed(letters))
        pop = pending.pop
        while pending:
            x = pop()
            if stack and stack[-1] == -x:
                stack.pop()
                prefix.pop()
                continue
            stack.append(x)
            prefix.append((prefix[-1] * _BASE + x + offset) % _MOD)
            hit = self._hit(stack, len(stack), prefix)
            if hit is not None:
                match = self._match(*hit, steps is not None)
                k, repl = match[0], match[1]
                if steps is not None:
                    steps.append(_replacement(stack, match))
                del stack[-k:]
                del prefix[-k:]
                pending.extend(reversed(repl))
        return stack

    def _prefixes(self, letters) -> list[int]:
        prefix = [0]
        for x in letters:
            prefix.append((prefix[-1] * _BASE + x + self.offset) % _MOD)
        return prefix

    def find(self, letters) -> tuple[int, int] | None:
        """First (leftmost-ending) match in a freely reduced word: (start, length)."""
        prefix = self._prefixes(letters)
        for end in range(1, len(letters) + 1):
            hit = self._hit(letters, end, prefix)
            if hit is not None:
                return (end - hit[0], hit[0])
        return None

    def seam_match(self, core) -> int:
        """Start of a match crossing the end of the cyclic word ``core`` (no match inside).

        Returns -1 when there is none. Matches longer than ``core`` are ignored.
        """
        n = len(core)
        if n == 0:
            return -1
        extended = tuple(core) + tuple(core[: min(n - 1, self.max_length - 1)])
        prefix = self._prefixes(extended)
        for end in range(n + 1, len(extended) + 1):
            hit = self._hit(extended, end, prefix, longest=n)
            if hit is not None and end - hit[0] < n:
                return end - hit[0]
        return -1
