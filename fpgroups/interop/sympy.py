"""Presentations to and from sympy's ``FpGroup`` and ``FreeGroup``."""

from __future__ import annotations

from ..errors import InvalidPresentationError
from ..presentation import Presentation
from ..words import Word

__all__ = ['to_sympy', 'from_sympy']


# -- sympy -------------------------------------------------------------------------------
def to_sympy(P: Presentation):
    """Return a sympy ``FpGroup`` on symbols named like the generators.

    Examples
    --------
    >>> import fpgroups as fg
    >>> G = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^2>").to_sympy()
    >>> G.order()
    6
    """
    from sympy import Symbol
    from sympy.combinatorics.fp_groups import FpGroup
    from sympy.combinatorics.free_groups import free_group

    if not P.generators:
        raise InvalidPresentationError("sympy cannot represent a presentation on no generators")
    F, *gens = free_group([Symbol(g) for g in P.generators])
    rels = []
    for r in P.relators:
        e = F.identity
        for x in r:
            e = e * (gens[x - 1] if x > 0 else gens[-x - 1] ** -1)
        rels.append(e)
    return FpGroup(F, rels)


def from_sympy(group) -> Presentation:
    """From a sympy ``FpGroup`` or ``FreeGroup``; generator names are the symbol names.

    Raises
    ------
    InvalidPresentationError
        ``group`` is not a sympy ``FpGroup`` or ``FreeGroup`` (the message names its type),
        or a symbol name is not a valid generator name.

    Examples
    --------
    >>> from sympy.combinatorics.free_groups import free_group
    >>> from sympy.combinatorics.fp_groups import FpGroup
    >>> F, a, b = free_group("a b")
    >>> print(from_sympy(FpGroup(F, [a**2, b**3])))
    <a, b | a^2, b^3>
    """
    try:
        from sympy.combinatorics.fp_groups import FpGroup
        from sympy.combinatorics.free_groups import FreeGroup
    except ImportError:                  # without sympy nothing can be a sympy group
        FpGroup = FreeGroup = ()         # noqa: N806
    if isinstance(group, FpGroup):
        free, relators = group.free_group, list(group.relators)
    elif isinstance(group, FreeGroup):
        free, relators = group, []
    else:
        raise InvalidPresentationError(
            f"expected a sympy FpGroup or FreeGroup, got {type(group).__name__} {group!r:.60}")
    names = [str(s) for s in free.symbols]
    index = {s: i + 1 for i, s in enumerate(free.symbols)}
    words = []
    for r in relators:
        letters = []
        for sym, exp in r.array_form:
            letters += [index[sym] if exp > 0 else -index[sym]] * abs(exp)
        words.append(Word(letters))
    return Presentation(names, words)
