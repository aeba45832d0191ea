"""Isomorphisms between finite groups, found in their regular representations.

When two presentations have enumerated coset tables of the trivial subgroup (Todd–Coxeter:
:func:`~fpgroups.cosets.enumerate_cosets`) of the same size N, an isomorphism ``P -> Q`` is
a choice of elements ``e_i`` of Q, one per generator of P, such that every relator of P
evaluates to 1 on them (a homomorphism, by von Dyck's theorem) and they generate Q (onto,
hence one-to-one as both groups have N elements). The search backtracks over the elements
of Q whose order is that of the generator (an isomorphism preserves orders), checking each
relator as soon as its generators have images. The inverse map sends each generator of Q to
a word in the ``e_i`` found by a breadth-first search of Q.

The isomorphism is verified by the complete word-problem solvers of the two finite groups
(:class:`~fpgroups.cosets.FiniteSolver`, certified by the re-checked tables): its
``verify(solver=fg.FiniteSolver.build)`` proves it again.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.examples.get("S4").presentation                  # the Coxeter presentation
>>> Q = fg.Presentation.parse("<a, b | a^4, b^2, (a b)^3>")  # the triangle group (2, 3, 4)
>>> iso = finite_isomorphism(P, Q)
>>> iso.verify(solver=fg.FiniteSolver.build).proven
True

References
----------
.. [1] D. F. Holt, B. Eick and E. A. O'Brien, *Handbook of Computational Group Theory*,
   Chapman & Hall 2005, section 9.1 (homomorphisms from finitely presented groups: the
   backtrack over images of the generators).
"""

from __future__ import annotations

from collections import deque

from ._runner import deadline_after, past, seconds_left
from .cosets import FiniteSolver, enumerate_cosets
from .errors import BudgetExceededError, InvalidArgumentError, InvalidPresentationError
from .homomorphism import Homomorphism, Isomorphism
from .presentation import Presentation
from .words import Word

__all__ = ["finite_isomorphism", "MAX_FINITE_ORDER"]

#: Largest order for which the search is tried (the element orders take N^2 table walks).
MAX_FINITE_ORDER = 2000


class _OutOfTime(Exception):
    pass


def finite_isomorphism(P: Presentation, Q: Presentation, *, max_seconds: float | None = 10.0,
                       max_order: int = MAX_FINITE_ORDER) -> Isomorphism | None:
    """Find an isomorphism between two finite groups through their regular representations.

    Parameters
    ----------
    P, Q : Presentation
    max_seconds : float or None
        Wall-clock budget for the enumerations and the search (default 10 s).
    max_order : int
        Give up on groups larger than this.

    Returns
    -------
    Isomorphism or None
        ``P -> Q``, verified by the finite solvers of both groups; None when a group is
        not enumerated within the budget, the orders differ or exceed ``max_order``, or no
        isomorphism is found in time. None proves nothing.

    Raises
    ------
    InvalidPresentationError, InvalidArgumentError
        On bad input (named).
    """
    for side, R in (("P", P), ("Q", Q)):
        if not isinstance(R, Presentation):
            raise InvalidPresentationError(f"finite_isomorphism needs fpgroups.Presentation "
                                           f"objects, got {type(R).__name__} for {side}")
    if isinstance(max_order, bool) or not isinstance(max_order, int) or max_order < 1:
        raise InvalidArgumentError(f"max_order must be a positive integer, got {max_order!r}")
    deadline = deadline_after(max_seconds)
    try:
        tables = [enumerate_cosets(R, (), max_cosets=max(1000, 20 * max_order),
                                   max_seconds=seconds_left(deadline)) for R in (P, Q)]
    except BudgetExceededError:
        return None
    n = tables[0].index
    if n != tables[1].index or n > max_order:
        return None
    try:
        images = _search_images(P, tables[0], tables[1], deadline)
    except _OutOfTime:
        return None
    if images is None:
        return None
    TQ = tables[1]
    words = TQ.transversal()
    forward = Homomorphism(P, Q, [words[e] for e in images])
    backward = Homomorphism(Q, P, _preimages(Q, TQ, images))
    iso = Isomorphism(forward, backward, description="an isomorphism of finite groups found "
                                                     "in their regular representations")
    solvers = {P: FiniteSolver(tables[0]), Q: FiniteSolver(tables[1])}
    iso.verify(solver=lambda R: solvers[R])
    return iso


def _search_images(P: Presentation, TP, TQ, deadline) -> list[int] | None:
    """Elements of Q (coset numbers), one per generator of P, defining an isomorphism."""
    times = _multiplier(TQ)
    n = TQ.index

    def element_order(e: int) -> int:
        c, k = times(0, e, 1), 1
        while c != 0:
            c, k = times(c, e, 1), k + 1
        return k

    p_rows = TP.table.tolist()
    wanted = []
    for i in range(P.n_generators):
        c, k = p_rows[0][2 * i], 1
        while c != 0:
            c, k = p_rows[c][2 * i], k + 1
        wanted.append(k)
    orders = {}
    for e in range(n):
        if e & 63 == 0 and past(deadline):
            raise _OutOfTime
        orders[e] = element_order(e)
    candidates = [[e for e in range(n) if orders[e] == k] for k in wanted]
    due: list[list] = [[] for _ in range(P.n_generators + 1)]
    for r in P.relators:
        due[r.max_generator()].append(r.letters)
    assign: list[int] = [0] * P.n_generators
    visited = [0]

    def holds(r) -> bool:
        c = 0
        for x in r:
            c = times(c, assign[abs(x) - 1], 1 if x > 0 else -1)
        return c == 0

    def generates() -> bool:
        seen, queue = {0}, [0]
        for c in queue:
            for e in assign:
                for sign in (1, -1):
                    d = times(c, e, sign)
                    if d not in seen:
                        seen.add(d)
                        queue.append(d)
        return len(seen) == n

    def extend(k: int) -> bool:
        if k == P.n_generators:
            return generates()
        for e in candidates[k]:
            visited[0] += 1
            if visited[0] & 63 == 0 and past(deadline):
                raise _OutOfTime
            assign[k] = e
            if all(holds(r) for r in due[k + 1]) and extend(k + 1):
                return True
        return False

    if any(not holds(r) for r in due[0]):
        return None
    return list(assign) if extend(0) else None


def _preimages(Q: Presentation, TQ, images: list[int]) -> list[Word]:
    """For each generator of Q, a word in P's generators whose image is it."""
    rows = TQ.table.tolist()
    times = _multiplier(TQ)

    reached: dict[int, tuple[int, ...]] = {0: ()}
    queue = deque([0])
    while queue:
        c = queue.popleft()
        for i, e in enumerate(images):
            for sign in (1, -1):
                d = times(c, e, sign)
                if d not in reached:
                    reached[d] = reached[c] + ((i + 1) * sign,)
                    queue.append(d)
    return [Word(reached[rows[0][2 * j]]) for j in range(Q.n_generators)]


def _multiplier(TQ):
    """Return ``times(c, e, sign)``: the element ``c e^sign`` of Q, by its regular table."""
    rows = TQ.table.tolist()
    words = [w.letters for w in TQ.transversal()]

    def times(c: int, e: int, sign: int) -> int:
        if sign > 0:
            for x in words[e]:
                c = rows[c][2 * (x - 1) if x > 0 else -2 * x - 1]
        else:
            for x in reversed(words[e]):
                c = rows[c][2 * (x - 1) + 1 if x > 0 else -2 * x - 2]
        return c
    return times
