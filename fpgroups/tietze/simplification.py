"""The ``simplify`` strategy: Tietze moves to a fixed point, never losing the isomorphism.

In the spirit of GAP's ``SimplifiedFpGroup`` / ``TzGo`` (Havas, Kenne, Richardson,
Robertson): repeat

1. *clean*: cyclically reduce relators, drop trivial ones and duplicates (equal up to
   cyclic permutation and inversion);
2. *shorten*: when a cyclic subword of one relator is more than half of (a cyclic
   permutation of) another relator or its inverse, replace it by the shorter rest; this
   includes sympy's reduction of powers modulo a relator ``g^n``;
3. *eliminate*: among the generators occurring exactly once in some relator, eliminate
   the one whose substitution grows the total relator length least;

and at that fixed point try *equal-length substitutions* (GAP's ``TzSearchEqual``): chains
of substitutions of exactly half a relator, kept when they make a relator redundant; repeat
until nothing changes (or ``max_seconds`` runs out: every intermediate presentation is a
valid result, so the run stops where it is). Every step is a move of :mod:`fpgroups.tietze`
carrying explicit proofs, so the returned isomorphism verifies by free reduction alone. The
result is never longer than the input: when eliminations made it longer (total relator
length, then number of generators), the shortest presentation met on the way is returned.
Memory stays linear in the input (rotations are read by index, never materialized).

Examples
--------
>>> import fpgroups as fg
>>> P = fg.examples.get("robots3").presentation
>>> Q, iso = fg.simplify(P)
>>> Q.n_generators, Q.total_length()
(3, 12)
>>> iso.verify().proven
True

References
----------
G. Havas, P. E. Kenne, J. S. Richardson, E. F. Robertson, "A Tietze transformation
program", in *Computational Group Theory* (1984), 69-73; GAP's ``tietze.gi``.
"""

from __future__ import annotations

from .._runner import deadline_after, past
from ..errors import TietzeError
from ..homomorphism import Homomorphism, Isomorphism
from ..presentation import Presentation
from ..proofs import Consequence, Factor
from ..solvers.base import Solver
from ..words import Word
from .moves import eliminate_generator, relabel, remove_relator, replace_relator

__all__ = ["simplify", "clean", "shorten"]


def simplify(P: Presentation, *, eliminate: bool = True, max_rounds: int = 10_000,
             max_seconds: float | None = None, allow_longer: bool = False,
             max_steps: int | None = None, solver: Solver | None = None
             ) -> tuple[Presentation, Isomorphism]:
    """Simplify a presentation by Tietze moves.

    Parameters
    ----------
    P : Presentation
    eliminate : bool
        Eliminate generators (default True); False only cleans and shortens relators.
    max_rounds : int
        A bound on the number of moves (each move shortens or removes something, so the
        procedure terminates anyway; the bound only guards against surprises).
    max_seconds : float, optional
        Wall-clock budget (checked inside the searches for a move, so the call ends within
        about 1.1 times it plus 0.2 s); when it runs out, the best presentation reached so
        far is returned with its isomorphism. None (default): no time bound.
    max_steps : int, optional
        Work budget: candidate substitutions and eliminations examined. A run bounded by
        steps stops at the same point on every machine (the front door's determinism);
        ``max_seconds`` is then the wall-clock cap. None (default): no bound.
    allow_longer : bool
        False (default): never return a presentation longer than ``P`` (total relator
        length, then number of generators); when eliminations made it longer, the
        shortest presentation met on the way is returned. True: return where the moves
        ended, fewest generators first (what a search over generating sets wants, such as
        :func:`~fpgroups.recognition.recognize`'s).
    solver : Solver, optional
        A complete solver for ``P`` (``fg.word_problem(P)``, a coset-table solver...).
        When it proves every generator trivial, the result is ``<>`` at once: Tietze moves
        alone may never see that a group is trivial, and this layer calls no solver of its
        own. That isomorphism carries no explicit proofs: verify it with
        ``iso.verify(solver=...)`` (the same solver), or the default decider.

    Returns
    -------
    (Q, iso) : tuple
        The simplified presentation and an :class:`~fpgroups.homomorphism.Isomorphism`
        ``P -> Q`` whose ``verify()`` needs no solver (except after a collapse by
        ``solver``).

    Raises
    ------
    TietzeError
        A bad bound, or a ``solver`` that is not a Solver for ``P``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> Q, iso = fg.simplify(fg.Presentation.parse("<a, b | a^2, a^5 b^3>"))
    >>> str(Q)
    '<b | b^6>'
    """
    if not isinstance(P, Presentation):
        raise TietzeError(f"simplify needs an fpgroups.Presentation, got {type(P).__name__}")
    if isinstance(max_rounds, bool) or not isinstance(max_rounds, int) or max_rounds < 0:
        raise TietzeError(f"max_rounds must be a non-negative integer, got {max_rounds!r}")
    if max_steps is not None and (isinstance(max_steps, bool) or not isinstance(max_steps, int)
                                  or max_steps < 0):
        raise TietzeError(f"max_steps must be a non-negative integer or None, got {max_steps!r}")
    budget = _Budget(deadline_after(max_seconds), max_steps)
    if solver is not None:
        collapsed = _collapse_if_trivial(P, solver)
        if collapsed is not None:
            return collapsed
    Q, iso = relabel(P)  # identity move: the chain always has a start
    best = (_size(Q), Q, iso)
    for _ in range(max_rounds):
        if budget.spent():
            break
        Q, iso = clean(Q, iso)
        best = min(best, (_size(Q), Q, iso), key=lambda b: b[0])
        Q, iso, shortened = shorten(Q, iso, budget=budget)
        if shortened:
            best = min(best, (_size(Q), Q, iso), key=lambda b: b[0])
            continue
        move = _best_elimination(Q, budget) if eliminate and not budget.spent() else None
        if move is None:
            # at the fixed point only: a relator made redundant by equal-length moves
            Q, iso, dropped = _equal_length_step(Q, iso, budget)
            if dropped:
                continue
            break
        Q, step = eliminate_generator(Q, *move)
        iso = iso.then(step)
    if not allow_longer and _size(Q) > best[0]:   # eliminations made it longer
        Q, iso = best[1], best[2]
    if budget.spent():
        return Q, iso       # out of budget: the cosmetic last move is skipped
    return _prefer_positive(Q, iso)


def _collapse_if_trivial(P: Presentation, solver: Solver
                         ) -> tuple[Presentation, Isomorphism] | None:
    """Return ``(<>, iso)`` when the complete ``solver`` proves every generator trivial."""
    if not isinstance(solver, Solver):
        raise TietzeError(f"solver must be an fpgroups Solver, got {type(solver).__name__}")
    if solver.presentation != P:
        raise TietzeError(f"the solver given is for {solver.presentation}, not for {P}")
    if solver.complete is not True or P.n_generators == 0:
        return None
    if not all(solver.is_identity(P.generator(k + 1)) is True for k in range(P.n_generators)):
        return None
    E = Presentation([], name=P.name)
    iso = Isomorphism(Homomorphism(P, E, [()] * P.n_generators), Homomorphism(E, P, []),
                      description=f"every generator proven trivial by {solver.method}")
    return E, iso


class _Budget:
    """A wall-clock deadline and a count of steps left, spent by the move searches."""

    def __init__(self, deadline: float | None = None, steps: int | None = None):
        self.deadline, self.steps = deadline, steps

    def spend(self, n: int = 1) -> bool:
        """Count ``n`` steps of work; return True when the budget is spent."""
        if self.steps is not None:
            self.steps -= n
        return self.spent()

    def spent(self) -> bool:
        """Return True when the steps or the time have run out."""
        return (self.steps is not None and self.steps < 0) or past(self.deadline)


def _size(Q: Presentation) -> tuple[int, int]:
    """Return what "shorter" means: (total relator length, number of generators)."""
    return (Q.total_length(), Q.n_generators)


def _prefer_positive(Q: Presentation, iso: Isomorphism) -> tuple[Presentation, Isomorphism]:
    """Write a relator with more inverse letters than positive ones as its inverse."""
    for k, r in enumerate(Q.relators):
        if 2 * sum(1 for x in r if x < 0) > len(r):
            Q, step = replace_relator(Q, k, r.inverse())
            iso = iso.then(step)
    return Q, iso


def clean(Q: Presentation, iso: Isomorphism) -> tuple[Presentation, Isomorphism]:
    """Cyclically reduce relators and drop trivial and duplicate ones (moves appended)."""
    for k, r in enumerate(Q.relators):
        if not r.is_cyclically_reduced():
            Q, step = replace_relator(Q, k, r.cyclically_reduce())
            iso = iso.then(step)
    k = 0
    seen: set[Word] = set()
    while k < len(Q.relators):
        r = Q.relators[k]
        key = r.cyclic_normal_form()
        if not r or key in seen:
            Q, step = remove_relator(Q, k)
            iso = iso.then(step)
            continue
        seen.add(key)
        k += 1
    return Q, iso


def shorten(Q: Presentation, iso: Isomorphism, *, budget: _Budget | None = None
            ) -> tuple[Presentation, Isomorphism, bool]:
    """Apply the best length-reducing substitution, if any (relators cyclically reduced).

    ``budget`` (the simplification's steps and deadline) stops the search early; the
    best substitution found by then is applied.
    """
    found = _best_substitution(Q.relators, budget or _Budget())
    if found is None:
        return Q, iso, False
    Q, iso = _apply_substitution(Q, iso, found)
    return Q, iso, True


def _apply_substitution(Q: Presentation, iso: Isomorphism, move: tuple
                        ) -> tuple[Presentation, Isomorphism]:
    """Replace relator i by the substitution ``move = (i, j, p, e, q, L)`` (with its proofs)."""
    i, j, p, e, q, _ = move
    ri, rj = Q.relators[i], Q.relators[j]
    D = rj if e == 1 else rj.inverse()
    d1 = D[:q]
    R = D[q:] * d1
    A = ri[:p]
    Rt = ri[p:] * A
    new = R.inverse() * Rt
    a, c = new.cyclic_decomposition()
    proof = Consequence((Factor(j, -e, d1), Factor(i, 1, A))).conjugate(a)
    back = Consequence((Factor(j, e, d1 * A.inverse()), Factor(i, 1, a.inverse() * A.inverse())))
    Q, step = replace_relator(Q, i, c, proof, back)
    return Q, iso.then(step)


def _substituted(ri: Word, move: tuple, rj: Word) -> Word:
    """Return the relator :func:`_apply_substitution` puts in place of ``ri``."""
    _, _, p, e, q, _ = move
    D = rj if e == 1 else rj.inverse()
    R = D[q:] * D[:q]
    return (R.inverse() * (ri[p:] * ri[:p])).cyclic_decomposition()[1]


def _moves_on(rels: tuple[Word, ...], i: int, budget: _Budget):
    """Yield the substitutions ``(i, j, p, e, q, L)`` into relator i with ``2L >= len(r_j)``.

    Equal-length ones (``2L == len(r_j)``) included: they keep the total length and are the
    moves :func:`_equal_length_step` chains.
    """
    t = rels[i].letters
    n = len(t)
    for j, rj in enumerate(rels):
        if j == i or not rj:
            continue
        m = len(rj)
        if 2 * min(m, n) < m:
            continue
        for e, D in ((1, rj.letters), (-1, rj.inverse().letters)):
            for q in range(m):
                for p in range(n):
                    if t[p] != D[q]:
                        continue
                    if budget.spend(1):
                        return
                    L = 1
                    limit = min(m, n)
                    while L < limit and t[(p + L) % n] == D[(q + L) % m]:
                        L += 1
                    if 2 * L >= m:
                        yield (i, j, p, e, q, L)


#: States explored per relator by the equal-length search (it is a bounded heuristic).
EQUAL_LENGTH_STATES = 60
#: Longest chain of equal-length substitutions tried before a relator is dropped or shortened.
EQUAL_LENGTH_DEPTH = 3


def _equal_length_step(Q: Presentation, iso: Isomorphism, budget: _Budget
                       ) -> tuple[Presentation, Isomorphism, bool]:
    """Chain substitutions that keep a relator's length until it is redundant.

    GAP's Tietze program also makes substitutions of exactly half a relator
    (``TzSearchEqual``): they change no length, but can turn a relator into a copy of
    another (then :func:`clean` drops it) or open a shortening. A breadth-first search,
    per relator, over chains of at most :data:`EQUAL_LENGTH_DEPTH` such moves (at most
    :data:`EQUAL_LENGTH_STATES` states) looks for a relator that becomes trivial or equal
    to another up to rotation and inversion; the chain found is applied, each move with
    its proofs, and :func:`clean` drops the copy. It runs only at the fixed point of the
    other moves (a presentation they already simplify fully is returned as before). Q8's
    ``<a, b | a^4, a^2 b^-2, b a b^-1 a>`` loses ``a^4`` so.
    """
    rels = Q.relators
    for i, ri in enumerate(rels):
        others = {r.cyclic_normal_form() for k, r in enumerate(rels) if k != i}
        seen = {ri.cyclic_normal_form()}
        frontier: list[tuple[Word, list]] = [(ri, [])]
        for _ in range(EQUAL_LENGTH_DEPTH):
            nxt: list[tuple[Word, list]] = []
            for w, path in frontier:
                current = rels[:i] + (w,) + rels[i + 1:]
                for move in _moves_on(current, i, budget):
                    new = _substituted(w, move, rels[move[1]])
                    key = new.cyclic_normal_form()
                    if key in seen:
                        continue
                    seen.add(key)
                    if not new or key in others:
                        for m in path + [move]:
                            Q, iso = _apply_substitution(Q, iso, m)
                        return Q, iso, True
                    if len(new) == len(ri) and len(seen) < EQUAL_LENGTH_STATES:
                        nxt.append((new, path + [move]))
                if budget.spent():
                    return Q, iso, False
            frontier = nxt
            if not frontier:
                break
    return Q, iso, False


def _best_substitution(rels: tuple[Word, ...], budget: _Budget):
    """(i, j, p, e, q, L): the substitution shortening relator i most, or None.

    Relator i read cyclically from position p agrees for L letters with the rotation
    by q of relator j to the power e, and 2L > len(relator j). Rotations are read by
    index (memory linear in the relators); ``budget`` ends the search early.
    """
    rotations: dict[int, list[tuple[int, int, int, tuple]]] = {}
    for j, rj in enumerate(rels):
        m = len(rj)
        for e, D in ((1, rj.letters), (-1, rj.inverse().letters)):
            for q in range(m):
                rotations.setdefault(D[q], []).append((j, e, q, D))
    best, best_gain = None, 0
    for i, ri in enumerate(rels):
        t = ri.letters
        n = len(t)
        if n == 0:
            continue
        for p in range(n):
            candidates = rotations.get(t[p], ())
            if budget.spend(1 + len(candidates)):
                return best
            for j, e, q, D in candidates:
                if j == i:
                    continue
                m = len(D)
                if 2 * min(m, n) <= m:
                    continue
                L = 1
                limit = min(m, n)
                while L < limit and t[(p + L) % n] == D[(q + L) % m]:
                    L += 1
                if 2 * L <= m:
                    continue
                Rt = Word._from_reduced(t[p:] + t[:p])
                R = Word._from_reduced(D[q:] + D[:q])
                new = R.inverse() * Rt
                gain = n - len(new.cyclically_reduce())
                if gain > best_gain:
                    best, best_gain = (i, j, p, e, q, L), gain
    return best


def _best_elimination(Q: Presentation, budget: _Budget):
    """Return the (generator, relator) whose elimination grows the total length least, or None.

    ``budget`` ends the search early (with the best move found so far, or None).
    """
    best, best_key = None, None
    rels = Q.relators
    for k, r in enumerate(rels):
        if budget.spend(1 + len(r)):
            return best
        counts: dict[int, int] = {}
        for x in r:
            counts[abs(x)] = counts.get(abs(x), 0) + 1
        for g, c in counts.items():
            if c != 1:
                continue
            pos = next(i for i, x in enumerate(r) if abs(x) == g)
            u = r[pos + 1:] * r[:pos]
            value = u.inverse() if r[pos] > 0 else u
            growth = -len(r)
            for j, s in enumerate(rels):
                if j != k and g in s.generators_used():
                    growth += len(_substitute(s, g, value).cyclically_reduce()) - len(s)
            key = (growth, len(r), g, k)
            if best_key is None or key < best_key:
                best, best_key = (g, k), key
    return best


def _substitute(w: Word, g: int, value: Word) -> Word:
    """Return ``w`` with ``g`` replaced by ``value`` (linear time: one free reduction)."""
    out: list[int] = []
    ins, inv = value.letters, value.inverse().letters
    for x in w:
        if x == g:
            out.extend(ins)
        elif x == -g:
            out.extend(inv)
        else:
            out.append(x)
    return Word(out)
