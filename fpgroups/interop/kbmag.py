"""Presentations as KBMAG rewriting-system input files."""

from __future__ import annotations

from ..presentation import Presentation
from ..words import Word

__all__ = ['to_kbmag']


# -- KBMAG -------------------------------------------------------------------------------
def _kbmag_names(P: Presentation) -> tuple[list[str], list[str]]:
    taken = set()
    names = []
    for g in P.generators:
        n = g.replace("+", "p").replace("-", "m")
        while n in taken:
            n += "_"
        taken.add(n)
        names.append(n)
    inverses = []
    for n in names:
        inv = n.upper() if n.islower() and n.upper() not in taken else n + "_inv"
        while inv in taken:
            inv += "_"
        taken.add(inv)
        inverses.append(inv)
    return names, inverses


def to_kbmag(P: Presentation, ordering: str = "shortlex") -> str:
    """KBMAG input for the group: each generator then its inverse, relators = IdWord.

    Generator names with ``+``/``-`` are written with ``p``/``m`` (KBMAG names are
    identifiers); inverses are the upper-case name or ``name_inv``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> print(fg.Presentation.parse("<a, b | a b a^-1 b^-1>").to_kbmag())
    _RWS := rec(
      isRWS := true,
      ordering := "shortlex",
      generatorOrder := [a,A,b,B],
      inverses := [A,a,B,b],
      equations := [
        [a*b*A*B,IdWord]
      ]
    );
    """
    names, inverses = _kbmag_names(P)
    order, invs = [], []
    for n, i in zip(names, inverses, strict=True):
        order += [n, i]
        invs += [i, n]

    def word(w: Word) -> str:
        if not w:
            return "IdWord"
        return "*".join(names[x - 1] if x > 0 else inverses[-x - 1] for x in w)

    eqs = ",\n".join(f"    [{word(r)},IdWord]" for r in P.relators if r)
    return ("_RWS := rec(\n  isRWS := true,\n"
            f'  ordering := "{ordering}",\n'
            f"  generatorOrder := [{','.join(order)}],\n"
            f"  inverses := [{','.join(invs)}],\n"
            f"  equations := [\n{eqs}\n  ]\n);")
