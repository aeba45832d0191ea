"""Low-index subgroups: every conjugacy class of subgroups of index at most n.

A subgroup H of index k in G = <X | R> is the same thing as a transitive action of G on
k points with H the stabilizer of point 0 (the cosets ``H g``, acted on from the right).
Sims' backtrack search builds these actions as *coset tables*, one entry at a time:
each partial table is a partial permutation of the cosets for every generator, the
first undefined entry (row by row, letter by letter) is filled with every coset it can
take (or a new one while fewer than n exist), and three tests prune the tree:

- *scanning* (Felsch's principle): each new entry ``c . x = d`` is traced through every
  cyclic rotation of every relator (and its inverse) that starts with ``x``; a rotation
  that closes on a different coset kills the branch, and one with a single gap left
  fills the gap (a deduction, itself traced);
- *canonicity*: the table is kept only when it is the least, in row-major order, of the
  tables obtained by renumbering the cosets in order of first appearance from each coset
  in turn; a renumbering that is smaller at the first place where both are defined is
  smaller in every completion, so the branch goes. Exactly one table of each conjugacy
  class survives (its base point is the one that gives the least table);
- the index bound n.

A complete table that survives is a transitive action in which every relator fixes every
coset (each relator's cycle at each coset was traced when its last entry was filled).

The search is a :class:`~fpgroups._runner.Runner` (:class:`LowIndexSearch`); steps are
branches tried. :func:`low_index_subgroups` and :func:`count_subgroups` drive it within a
budget.

References
----------
C. C. Sims, *Computation with Finitely Presented Groups*, Cambridge University Press
(1994), ch. 5.6 ("Low-index subgroups").
M. Culler, N. M. Dunfield et al., *low_index* (2023): the same search, in C++.

Examples
--------
>>> import fpgroups as fg
>>> F2 = fg.Presentation.free(2)
>>> [H.index for H in fg.low_index_subgroups(F2, 3)]
[1, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3]
>>> fg.count_subgroups(F2, 5, conjugacy_classes=False)
{1: 1, 2: 3, 3: 13, 4: 71, 5: 461}
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

from .._runner import Runner, budget_exceeded, check_on_budget, deadline_after
from ..errors import InvalidArgumentError, InvalidPermutationActionError
from ..presentation import Presentation
from ..words import Word

__all__ = ["Subgroup", "LowIndexSearch", "low_index_subgroups", "count_subgroups",
           "MAX_INDEX", "act", "check_permutation_action", "schreier_transversal"]

#: the largest index the search accepts (a guard against asking for the impossible: the
#: number of subgroups of index n of F2 alone grows like n!)
MAX_INDEX = 64

#: branches tried per runner step before the budget is looked at again
_BATCH = 256


def act(permutations: Sequence[Sequence[int]], coset: int, w: Word) -> int:
    """Return the coset ``coset . w`` under the right action given by ``permutations``.

    ``permutations[i][c]`` is the image of coset ``c`` under generator ``i + 1``.

    Examples
    --------
    >>> act(((1, 2, 0),), 0, Word([1, 1]))
    2
    >>> act(((1, 2, 0),), 0, Word([-1]))
    2
    """
    c = coset
    inverses: dict[int, list[int]] = {}
    for x in w:
        if x > 0:
            c = permutations[x - 1][c]
        else:
            inv = inverses.get(-x)
            if inv is None:
                p = permutations[-x - 1]
                inv = [0] * len(p)
                for i, j in enumerate(p):
                    inv[j] = i
                inverses[-x] = inv
            c = inv[c]
    return c


def _is_sequence(x: object) -> bool:
    """Return True for a list, tuple, range or numpy array; False for text or a mapping."""
    return (not isinstance(x, (str, bytes, Mapping)) and hasattr(x, "__len__")
            and hasattr(x, "__iter__"))


def check_permutation_action(P: Presentation, permutations: object
                             ) -> tuple[tuple[int, ...], ...]:
    """Check that ``permutations`` is a transitive action of ``P``; return it as tuples.

    It must hold one permutation of ``range(k)`` (the same k >= 1 for all) per generator
    of ``P``, every relator must fix every point, and the action must be transitive.

    Raises
    ------
    InvalidPermutationActionError
        Naming the generator whose entry is not a permutation, the relator and coset that
        fail, or the coset that cannot be reached from coset 0.

    Examples
    --------
    >>> P = Presentation.parse("<a | a^2>")
    >>> check_permutation_action(P, [[1, 0]])
    ((1, 0),)
    >>> check_permutation_action(P, [[1, 2, 0]])
    Traceback (most recent call last):
    ...
    fpgroups.errors.InvalidPermutationActionError: relator 1 (a^2) does not fix coset 0 ...
    """
    if not isinstance(P, Presentation):
        raise InvalidArgumentError(f"need an fpgroups.Presentation, got {type(P).__name__}")
    if not _is_sequence(permutations):
        raise InvalidPermutationActionError(
            f"a permutation action is a sequence of one permutation per generator, got "
            f"{type(permutations).__name__}")
    items: list = list(permutations)  # type: ignore[call-overload]
    if len(items) != P.n_generators:
        raise InvalidPermutationActionError(
            f"{len(items)} permutations given for {P.n_generators} generators "
            f"({', '.join(P.generators) or 'none'})")
    perms: list[tuple[int, ...]] = []
    k = None
    for g, p in zip(P.generators, items, strict=True):
        if not _is_sequence(p):
            raise InvalidPermutationActionError(
                f"the entry of generator {g!r} is a {type(p).__name__}, not a sequence of "
                f"coset numbers")
        try:       # ints, or integers of other types (numpy); never bools
            if any(isinstance(i, bool) for i in p):
                raise TypeError
            t = tuple(operator.index(i) for i in p)
        except TypeError:
            raise InvalidPermutationActionError(
                f"the entry of generator {g!r} holds something other than integer coset "
                f"numbers") from None
        if k is None:
            k = len(t)
        if len(t) != k or sorted(t) != list(range(k)):
            raise InvalidPermutationActionError(
                f"the entry of generator {g!r} is not a permutation of 0..{(k or 1) - 1}: {t}")
        perms.append(t)
    if k is None:   # no generators: the trivial group acts on one point only
        k = 1
    if k < 1:
        raise InvalidPermutationActionError("a permutation action needs at least one coset")
    for i, r in enumerate(P.relators):
        for c in range(k):
            d = act(perms, c, r)
            if d != c:
                raise InvalidPermutationActionError(
                    f"relator {i + 1} ({P.format(r)}) does not fix coset {c} (it sends it "
                    f"to {d})")
    seen = {0}
    todo = [0]
    while todo:
        c = todo.pop()
        for p in perms:
            for d in (p[c], p.index(c)):
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
    if len(seen) != k:
        missing = min(set(range(k)) - seen)
        raise InvalidPermutationActionError(
            f"the action is not transitive: coset {missing} cannot be reached from coset 0")
    return tuple(perms)


def _inverses(permutations: Sequence[Sequence[int]]) -> list[list[int]]:
    out = []
    for p in permutations:
        q = [0] * len(p)
        for i, j in enumerate(p):
            q[j] = i
        out.append(q)
    return out


def schreier_transversal(permutations: tuple[tuple[int, ...], ...]
                         ) -> tuple[tuple[Word, ...], frozenset[tuple[int, int]]]:
    """Return coset representatives closed under prefixes, and the edges of their tree.

    The representatives ``u_c`` (``u_0`` empty) come from a breadth-first spanning tree of
    the action, letters in the order a, a^-1, b, b^-1, ...; the tree's edges are given
    as pairs ``(c, i)`` meaning ``c -> c . g_(i+1)`` (whichever way the tree uses it).

    Examples
    --------
    >>> reps, tree = schreier_transversal(((1, 2, 0),))
    >>> reps, sorted(tree)
    ((Word([]), Word([1]), Word([-1])), [(0, 0), (2, 0)])
    """
    k = len(permutations[0]) if permutations else 1
    inverse = _inverses(permutations)
    reps: list[Word] = [Word()] * k
    reached = [False] * k
    reached[0] = True
    tree = set()
    queue = [0]
    for c in queue:
        rc = reps[c]
        for g in range(len(permutations)):
            for sign, d in ((1, permutations[g][c]), (-1, inverse[g][c])):
                if not reached[d]:
                    reached[d] = True
                    reps[d] = rc * Word._from_reduced((sign * (g + 1),))
                    tree.add((c, g) if sign == 1 else (d, g))
                    queue.append(d)
    return tuple(reps), frozenset(tree)


def _schreier_generators(permutations: tuple[tuple[int, ...], ...]) -> tuple[Word, ...]:
    """Return the Schreier generators ``u_c x u_(c.x)^-1`` of the stabilizer of coset 0.

    One per (coset, generator) edge off the tree of :func:`schreier_transversal`; they
    generate the stabilizer freely in the free group (Schreier's lemma).
    """
    reps, tree = schreier_transversal(permutations)
    return tuple(reps[c] * Word._from_reduced((g + 1,)) * reps[permutations[g][c]].inverse()
                 for c in range(len(reps)) for g in range(len(permutations))
                 if (c, g) not in tree)


@dataclass(frozen=True)
class Subgroup:
    """A subgroup of finite index of a presented group, given by its coset action.

    Attributes
    ----------
    group : Presentation
        The group G (the subgroup's own presentation: :func:`subgroup_presentation`).
    permutations : tuple of tuple of int
        ``permutations[i][c]``: the coset ``c . g_(i+1)`` (right action on the cosets
        ``H w``); coset 0 is H itself.
    index : int
        ``[G : H]``, the number of cosets.
    generators : tuple of Word
        Schreier generators of H (words of G), from a Schreier transversal of the table.
    conjugates : int
        The number of subgroups conjugate to H (``index / [N(H) : H]``).

    Examples
    --------
    >>> import fpgroups as fg
    >>> H = fg.low_index_subgroups(fg.Presentation.parse("<a, b | a^2, b^3>"), 2)[1]
    >>> H.index, H.is_normal, H.verify()
    (2, True, True)
    """

    group: Presentation
    permutations: tuple[tuple[int, ...], ...]
    conjugates: int = 1
    generators: tuple[Word, ...] = field(default=(), compare=False)

    @property
    def index(self) -> int:
        """The index of the subgroup (the number of cosets)."""
        return len(self.permutations[0]) if self.permutations else 1

    @property
    def is_normal(self) -> bool:
        """True when H is normal (its only conjugate is itself)."""
        return self.conjugates == 1

    @classmethod
    def from_permutations(cls, P: Presentation, permutations: object) -> Subgroup:
        """Build the stabilizer of coset 0 of a transitive action (checked) of ``P``."""
        perms = check_permutation_action(P, permutations)
        k = len(perms[0]) if perms else 1
        auts = sum(1 for s in range(k) if _renumbered(perms, s) == _renumbered(perms, 0))
        return cls(P, perms, k // auts, _schreier_generators(perms))

    def coset_table(self) -> tuple[tuple[int, ...], ...]:
        """Return the coset table: one row per coset, columns g1, g1^-1, g2, g2^-1, ..."""
        k = self.index
        inv = _inverses(self.permutations)
        return tuple(tuple(x for p, q in zip(self.permutations, inv, strict=True)
                           for x in (p[c], q[c])) for c in range(k))

    def contains(self, w: object) -> bool:
        """Return True when the word ``w`` of G lies in H (it fixes coset 0)."""
        return act(self.permutations, 0, self.group.word(w)) == 0  # type: ignore[arg-type]

    def verify(self) -> bool:
        """Re-check the subgroup with code of its own; raise on failure, return True.

        Checks that each generator's entry is a permutation, every relator fixes every
        coset, the action is transitive (:func:`check_permutation_action`), every listed
        generator fixes coset 0, ``is_normal`` holds exactly when every generator fixes
        every coset, and ``conjugates`` is the index over the number of cosets with the
        same stabilizer.

        Raises
        ------
        InvalidPermutationActionError
            Naming the check that fails.
        """
        perms = check_permutation_action(self.group, self.permutations)
        k = self.index
        for w in self.generators:
            if act(perms, 0, w) != 0:
                raise InvalidPermutationActionError(
                    f"generator {self.group.format(w)} does not fix coset 0")
        # the cosets c with Stab(c) = H: those fixed by every generator of H
        same = [c for c in range(k) if all(act(perms, c, w) == c for w in self.generators)]
        if len(self.generators) == 0 and k > 1:
            raise InvalidPermutationActionError("a subgroup of index > 1 has no generators")
        if k % len(same) or k // len(same) != self.conjugates:
            raise InvalidPermutationActionError(
                f"{self.conjugates} conjugates claimed, but {len(same)} of {k} cosets have "
                "the same stabilizer")
        return True

    def __repr__(self) -> str:
        gens = ", ".join(self.group.format(w) for w in self.generators[:4])
        more = ", ..." if len(self.generators) > 4 else ""
        return (f"<Subgroup of index {self.index}{' (normal)' if self.is_normal else ''} "
                f"generated by {gens}{more}>")


def _renumbered(perms: tuple[tuple[int, ...], ...], s: int) -> tuple[int, ...]:
    """Return the coset table renumbered from base coset ``s`` (a complete action), row-major."""
    inv = _inverses(perms)
    new = {s: 0}
    order = [s]
    out = []
    for old in order:
        for p, q in zip(perms, inv, strict=True):
            for e in (p[old], q[old]):
                if e not in new:
                    new[e] = len(order)
                    order.append(e)
                out.append(new[e])
    return tuple(out)


class LowIndexSearch(Runner):
    """Sims' backtrack search for the conjugacy classes of subgroups of index <= n.

    A :class:`~fpgroups._runner.Runner`: ``run(max_seconds=...)`` and friends advance
    the search and can be called again to resume; a step is one branch tried (one coset
    table entry set, with its deductions and canonicity test). Found subgroups are in
    :attr:`subgroups`, in the order the search meets them (least index first within a
    branch, not overall); :attr:`finished` once the whole tree is searched.

    Parameters
    ----------
    P : Presentation
    n : int
        The largest index, 1 <= n <= :data:`MAX_INDEX`.

    Examples
    --------
    >>> import fpgroups as fg
    >>> search = LowIndexSearch(fg.examples.get("trefoil").presentation, 4)
    >>> search.run(max_seconds=10)
    >>> search.finished, sorted(H.index for H in search.subgroups)
    (True, [1, 2, 3, 3, 4, 4, 4])
    """

    def __init__(self, P: Presentation, n: int):
        super().__init__()
        if not isinstance(P, Presentation):
            raise InvalidArgumentError(f"low_index_subgroups needs an fpgroups.Presentation, "
                                       f"got {type(P).__name__}")
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise InvalidArgumentError(f"the index bound n must be an integer >= 1, got {n!r}")
        if n > MAX_INDEX:
            raise InvalidArgumentError(f"the index bound n must be at most {MAX_INDEX} "
                                       f"(fpgroups.subgroups.low_index.MAX_INDEX), got {n}")
        self.presentation = P
        self.n = n
        self.subgroups: list[Subgroup] = []
        m = P.n_generators
        self._m = m
        self._L = L = 2 * m
        # rotations[x]: the rest of every cyclic rotation of every relator and its inverse
        # that starts with letter x (column 2i for generator i+1, 2i+1 for its inverse)
        rotations: list[set[tuple[int, ...]]] = [set() for _ in range(L)]
        for r in P.relators:
            core = r.cyclically_reduce()
            for w in (core, core.inverse()):
                cols = [2 * (x - 1) if x > 0 else 2 * (-x - 1) + 1 for x in w]
                for i in range(len(cols)):
                    rot = cols[i:] + cols[:i]
                    rotations[rot[0]].add(tuple(rot[1:]))
        self._rotations = [sorted(s, key=lambda t: (len(t), t)) for s in rotations]
        # the coset table, flat: entry (c, x) at c * L + x holds the *row offset* d * L of
        # the coset d = c . x (or -1), so tracing a word is one subscript per letter
        self._table = [-1] * (n * L)
        self._ncos = 1
        self._trail: list[int] = []          # flat positions set (each with its inverse)
        # frames: [position, candidates (row offsets), next candidate, trail mark, ncos mark]
        self._stack: list[list] = []
        self._done = False
        self._same = 1                       # automorphisms of the table last tested
        if L == 0:        # the trivial group: its only subgroup is itself, of index 1
            self.subgroups.append(Subgroup(P, (), 1, ()))
            self._done = True
        else:
            self._expand(0)

    @property
    def finished(self) -> bool:
        """True once every branch has been searched."""
        return self._done

    # -- the search --------------------------------------------------------------------
    def _expand(self, pos: int) -> None:
        """Push the branches of the first undefined entry at or after ``pos`` (row-major)."""
        T = self._table
        L = self._L
        ncos = self._ncos
        end = ncos * L
        while pos < end and T[pos] >= 0:
            pos += 1
        if pos == end:
            self._record()
            if not self._stack:
                self._done = True
            return
        y = (pos % L) ^ 1
        cands = [d for d in range(0, end, L) if T[d + y] < 0]
        if ncos < self.n:
            cands.append(end)
        self._stack.append([pos, cands, 0, len(self._trail), ncos])

    def _undo(self, mark: int) -> None:
        T = self._table
        trail = self._trail
        L = self._L
        while len(trail) > mark:
            p = trail.pop()
            d = T[p]
            T[p] = -1
            T[d + ((p % L) ^ 1)] = -1

    def _step(self) -> None:
        stack = self._stack
        T = self._table
        trail = self._trail
        L = self._L
        tried = 0
        left = self._steps_left()
        batch = _BATCH if left is None else max(1, min(_BATCH, left))
        while stack and tried < batch:
            frame = stack[-1]
            pos, cands, i, mark, ncos = frame
            while len(trail) > mark:           # undo to the frame's state
                p = trail.pop()
                e = T[p]
                T[p] = -1
                T[e + ((p % L) ^ 1)] = -1
            self._ncos = ncos
            if i == len(cands):
                stack.pop()
                continue
            frame[2] = i + 1
            d = cands[i]
            tried += 1
            if d == ncos * L:
                self._ncos = ncos + 1
            T[pos] = d
            x = pos % L
            T[d + (x ^ 1)] = pos - x
            trail.append(pos)
            if self._deduce(pos):
                same = self._canonical()
                if same >= 0:
                    self._same = same
                    self._expand(pos)
        self.steps += tried
        if not stack:
            self._undo(0)
            self._done = True

    def _deduce(self, pos0: int) -> bool:
        """Trace the relators through the new entry at ``pos0`` and its deductions.

        Returns False when a relator cannot close (the branch is dead).
        """
        T = self._table
        rotations = self._rotations
        trail = self._trail
        L = self._L
        queue = [pos0]
        while queue:
            pos = queue.pop()
            x = pos % L
            c = pos - x                    # the row offset of the coset
            start = T[pos]
            for rest in rotations[x]:
                k = len(rest)
                f = start
                i = 0
                while i < k:
                    y = T[f + rest[i]]
                    if y < 0:
                        break
                    f = y
                    i += 1
                if i == k:
                    if f != c:
                        return False
                    continue
                b = c
                j = k - 1
                while j >= i:
                    y = T[b + (rest[j] ^ 1)]
                    if y < 0:
                        break
                    b = y
                    j -= 1
                if j < i:
                    return False
                if j == i:
                    z = rest[i]
                    T[f + z] = b
                    T[b + (z ^ 1)] = f
                    trail.append(f + z)
                    queue.append(f + z)
        return True

    def _canonical(self) -> int:
        """Compare the table with its renumberings from every other coset.

        Returns -1 when one is smaller where both are defined (not canonical), else the
        number of base cosets (0 included) whose renumbering is the same table (only
        meaningful for a complete table: the order of the automorphism group).
        """
        T = self._table
        L = self._L
        end = self._ncos * L
        same = 1
        for s in range(L, end, L):
            new = [-1] * end          # old row offset -> new row offset
            order = [s]               # new coset number -> old row offset
            new[s] = 0
            top = L                   # the next new row offset
            verdict = 0               # 0: equal so far; 1: larger or undecided
            for r in range(0, end, L):
                if r >= top:
                    verdict = 1
                    break
                old = order[r // L]
                for x in range(L):
                    e = T[old + x]
                    t = T[r + x]
                    if e < 0 or t < 0:
                        verdict = 1
                        break
                    ne = new[e]
                    if ne < 0:
                        ne = new[e] = top
                        top += L
                        order.append(e)
                    if ne != t:
                        if ne < t:
                            return -1
                        verdict = 1
                        break
                if verdict:
                    break
            if verdict == 0:
                same += 1
        return same

    def _record(self) -> None:
        """Keep the complete, canonical table on top of the search as a :class:`Subgroup`."""
        T = self._table
        L = self._L
        k = self._ncos
        same = self._same           # _canonical() of this (complete) table, just computed
        perms = tuple(tuple(T[c * L + 2 * g] // L for c in range(k)) for g in range(self._m))
        self.subgroups.append(Subgroup(self.presentation, perms, k // same,
                                       _schreier_generators(perms)))


def _sorted(subgroups: Sequence[Subgroup]) -> tuple[Subgroup, ...]:
    return tuple(sorted(subgroups, key=lambda H: (H.index, _renumbered(H.permutations, 0))))


def low_index_subgroups(P: Presentation, n: int, *, max_seconds: float | None = None,
                        on_budget: str = "raise",
                        progress: Callable[[LowIndexSearch], None] | None = None
                        ) -> tuple[Subgroup, ...]:
    """Return one subgroup of each conjugacy class of subgroups of index <= n of ``P``.

    Parameters
    ----------
    P : Presentation
    n : int
        The largest index (1 <= n <= :data:`MAX_INDEX`).
    max_seconds : float, optional
        Wall-clock budget (None: none; the search always ends, but may take long).
    on_budget : {'raise', 'return'}
        When the budget runs out: raise :class:`~fpgroups.errors.BudgetExceededError`
        (its ``partial`` holds the subgroups found so far), or return them.
    progress : callable, optional
        Called with the :class:`LowIndexSearch` about 5 times a second.

    Returns
    -------
    tuple of Subgroup
        Sorted by index, then by coset table; each verifiable with ``verify()``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> S3 = fg.examples.get("S3").presentation
    >>> [(H.index, H.is_normal) for H in fg.low_index_subgroups(S3, 6)]
    [(1, True), (2, True), (3, False), (6, True)]
    """
    check_on_budget(on_budget)
    deadline_after(max_seconds)          # refuses a negative, infinite or NaN budget
    search = LowIndexSearch(P, n)
    search.run_until(None, max_seconds, progress)
    found = _sorted(search.subgroups)
    if not search.finished and on_budget == "raise":
        raise budget_exceeded(f"low-index search up to index {n} out of budget "
                              f"(max_seconds={max_seconds}) after {search.steps} branches "
                              f"and {len(found)} subgroups", found, f"max_seconds={max_seconds}")
    return found


def count_subgroups(P: Presentation, n: int, *, conjugacy_classes: bool = True,
                    max_seconds: float | None = None) -> dict[int, int]:
    """Count the subgroups of each index 1..n of ``P`` (SnapPy's ``covers`` counts).

    Parameters
    ----------
    conjugacy_classes : bool
        True (default): conjugacy classes of subgroups (connected covers up to
        equivalence, as SnapPy's ``covers`` lists them); False: subgroups.
    max_seconds : float, optional
        Budget; :class:`~fpgroups.errors.BudgetExceededError` when it runs out.

    Returns
    -------
    dict
        index -> number, for every index 1..n (0 where there is none).

    Examples
    --------
    >>> import fpgroups as fg
    >>> fg.count_subgroups(fg.Presentation.parse("<a, b | [a, b]>"), 6, conjugacy_classes=False)
    {1: 1, 2: 3, 3: 4, 4: 7, 5: 6, 6: 12}
    """
    counts = dict.fromkeys(range(1, n + 1), 0) if isinstance(n, int) else {}
    for H in low_index_subgroups(P, n, max_seconds=max_seconds):
        counts[H.index] += 1 if conjugacy_classes else H.conjugates
    return counts
