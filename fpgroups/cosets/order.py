"""The order of a finitely presented group: coset enumeration and Knuth–Bendix side by side.

:func:`order` proves what it returns:

- ``math.inf`` when the abelianization has a free part (``abelian_invariants`` has a 0, so
  Z is a quotient), or a confluent rewriting system has infinitely many irreducible words;
- an int n when a coset enumeration finishes: over the trivial subgroup (n is the index),
  or over a cyclic subgroup H = <u> for a relator ``u^k`` (then ``|u|`` divides k, and when
  u's permutation of the cosets of H has order k, ``|u| = k`` and ``n = [G : H] k``, a table
  k times smaller than the regular one), or when Knuth–Bendix completes with finitely many
  irreducible words;
- otherwise, when the budget runs out, it raises :class:`~fpgroups.errors.EnumerationBudgetError`
  (never a guess: the order is undecidable in general).

The runners advance in turns of a few hundredths of a second (enumeration three turns in
four, Knuth–Bendix one), so the first to finish answers.

Examples
--------
>>> import fpgroups as fg
>>> order(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^7, [a, b]^4>"))
168
>>> order(fg.Presentation.parse("<a, b | a b a^-1 b^-1>"))
inf
>>> fg.Presentation.parse("<a, b | a^2, b^2, (a b)^5>").order()
10
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from .._runner import deadline_after, seconds_left
from ..errors import BudgetExceededError, EnumerationBudgetError, InvalidArgumentError
from ..invariants import abelian_invariants
from ..presentation import Presentation
from ..rewriting import KnuthBendix, RewritingSystem
from ..words import Word, prefix_function
from .enumeration import CosetEnumeration
from .table import CosetTable, column_of

__all__ = ["order", "power_relator", "permutation_order"]

#: Seconds of one turn of the coset enumeration, and of Knuth-Bendix, in :func:`order`.
ENUMERATION_TURN, KB_TURN = 0.06, 0.02


def power_relator(P: Presentation) -> tuple[Word, int] | None:
    """Return ``(u, k)`` for the relator ``u^k`` with the largest k >= 2 (None if none).

    Examples
    --------
    >>> import fpgroups as fg
    >>> power_relator(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^11>"))
    (Word([1, 2]), 11)
    """
    best: tuple[Word, int] | None = None
    for r in P.relators:
        core = r.cyclically_reduce().letters
        n = len(core)
        if n < 2:
            continue
        period = n - prefix_function(core)[-1]
        if n % period or period == n:
            continue
        k = n // period
        u = Word._from_reduced(core[:period])
        if best is None or (k, -len(u)) > (best[1], -len(best[0])):
            best = (u, k)
    return best


def permutation_order(table: CosetTable, word: Word) -> int:
    """Return the order of the permutation of the cosets by which ``word`` acts."""
    t = table.table
    image = np.arange(table.index)
    for x in word:
        image = t[image, column_of(x)]
    seen = np.zeros(table.index, dtype=bool)
    result = 1
    for start in range(table.index):
        if seen[start]:
            continue
        length = 0
        c = start
        while not seen[c]:
            seen[c] = True
            c = int(image[c])
            length += 1
        result = math.lcm(result, length)
    return result


def order(P: Presentation, *, max_seconds: float | None = 10.0, max_cosets: int | None = None,
          knuth_bendix: bool = True, strategy: str = "auto",
          progress: Callable[[CosetEnumeration], None] | None = None) -> int | float:
    """Return the order of the group P, proven (an int, or ``math.inf``).

    Parameters
    ----------
    P : Presentation
    max_seconds : float or None, default 10
        Wall-clock budget (None: until an enumeration finishes or ``max_cosets`` stops them).
    max_cosets : int, optional
        Most rows of each coset table (default: that of :class:`CosetEnumeration`).
    knuth_bendix : bool
        Run Knuth–Bendix completion (shortlex) beside the enumeration (default True).
    strategy : {'auto', 'hlt', 'felsch'}
        The enumeration's strategy.
    progress : callable, optional
        Called with the enumeration runner about 5 times a second.

    Returns
    -------
    int or float
        The order, or ``math.inf`` when P is proven infinite.

    Raises
    ------
    EnumerationBudgetError
        When no method decides within the budget (``partial``: the enumeration runner).
    InvalidArgumentError
        On a bad argument (named).
    """
    if not isinstance(P, Presentation):
        raise InvalidArgumentError(f"order needs an fpgroups.Presentation, got "
                                   f"{type(P).__name__}")
    deadline = deadline_after(max_seconds)
    if P.n_generators == 0:
        return 1
    try:
        invariants = abelian_invariants(P, max_seconds=seconds_left(deadline))
    except BudgetExceededError:
        invariants = ()
    if 0 in invariants:
        return math.inf
    power = power_relator(P)
    first = CosetEnumeration(P, [power[0]] if power else [], strategy=strategy,
                             max_cosets=max_cosets)
    current = first
    kb: KnuthBendix | None = None    # built after the first turn: small groups need none
    first_turn = True
    while True:
        left = seconds_left(deadline)
        if left is not None and left <= 0:
            break
        if current is not None:
            current.run_until(None, ENUMERATION_TURN if left is None
                              else min(ENUMERATION_TURN, left), progress)
            if current.finished:
                table = current.result()
                if current is not first or power is None:
                    return table.index
                u, k = power
                if permutation_order(table, u) == k:
                    return table.index * k
                current = CosetEnumeration(P, [], strategy=strategy, max_cosets=max_cosets)
                continue
            if current.stopped_by == "max_cosets":
                if current is first and power is not None:
                    current = CosetEnumeration(P, [], strategy=strategy, max_cosets=max_cosets)
                else:
                    current = None
        if first_turn:
            first_turn = False
            kb = KnuthBendix(P) if knuth_bendix else None
        if kb is not None:
            left = seconds_left(deadline)
            kb.run_for(KB_TURN if left is None else min(KB_TURN, left))
            if kb.finished:
                if kb.confluent:
                    size = RewritingSystem.from_runner(kb).size()
                    return size if size == math.inf else int(size)
                kb = None
        if current is None and kb is None and not first_turn:
            break
    runner = current or first
    left = seconds_left(deadline)
    why = (f"max_seconds={max_seconds}" if left is not None and left <= 0
           else f"max_cosets={runner.max_cosets}")
    raise EnumerationBudgetError(
        f"the order was not found within {why}: coset enumeration "
        f"({runner.active} cosets alive) and Knuth-Bendix did not finish", runner, why)

