"""Counts of homomorphisms to finite permutation groups (an invariant of the group).

Examples
--------
>>> import fpgroups as fg
>>> fg.count_homomorphisms(fg.examples.get("trefoil").presentation, "S3").epis
6
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import permutations

from ..errors import UnknownGroupError
from ..presentation import Presentation
from ..tietze.simplification import simplify as _simplify
from .abelian import _require_presentation

__all__ = ['count_homomorphisms', 'HomomorphismCount', 'permutation_group', 'MAX_NAMED_DEGREE']


#: Largest degree of a named group 'S<n>'/'A<n>' (S8 has 40,320 elements; every element is
#: stored and tried for every generator, so larger groups only exhaust memory).
MAX_NAMED_DEGREE = 8


# -- homomorphisms to finite permutation groups ----------------------------------------------
@dataclass(frozen=True)
class HomomorphismCount:
    """Numbers of homomorphisms ``P -> G``: all, onto, and up to conjugacy in G."""

    homs: int
    epis: int
    homs_up_to_conjugacy: int
    epis_up_to_conjugacy: int


def permutation_group(G) -> list[tuple[int, ...]]:
    """All elements of a permutation group: 'S3', 'S4', 'A5' (any Sn, An) or generators."""
    if isinstance(G, str):
        kind, deg = G[:1].upper(), G[1:]
        if kind not in "SA" or not deg.isdigit():
            raise UnknownGroupError(f"unknown group {G!r}: use 'S<n>', 'A<n>' or permutations")
        if not 1 <= int(deg) <= MAX_NAMED_DEGREE:
            raise UnknownGroupError(f"group {G!r} is out of range: degrees 1..{MAX_NAMED_DEGREE} "
                                "are supported (every element is enumerated)")
        elems = list(permutations(range(int(deg))))
        return elems if kind == "S" else [p for p in elems if _even(p)]
    try:
        gens = [tuple(p) for p in G]
    except TypeError:
        raise UnknownGroupError(f"unknown group {G!r}: use 'S<n>', 'A<n>' or a sequence of "
                            "permutations (tuples of images of 0..d-1)") from None
    if not gens:
        raise UnknownGroupError("give at least one permutation")
    degree = len(gens[0])
    for p in gens:
        if len(p) != degree or sorted(p) != list(range(degree)) or \
                any(isinstance(x, bool) or not isinstance(x, int) for x in p):
            raise UnknownGroupError(f"{p!r} is not a permutation of 0..{degree - 1} (every "
                                "generator must be a tuple of images of 0..d-1, same d)")
    return sorted(_closure(gens, degree))


def count_homomorphisms(P: Presentation, G, simplify: bool = True) -> HomomorphismCount:
    """Count homomorphisms from the group of ``P`` to a finite permutation group ``G``.

    Backtracking over images of the generators, checking each relator as soon as its
    generators have images. Surjectivity is decided by generating the image subgroup;
    classes up to conjugacy are orbits under conjugation by ``G``.

    Parameters
    ----------
    G : str or sequence of permutations
        'S3', 'S4', 'A5', ... or generating permutations (tuples of images of 0..d-1).
    simplify : bool
        Simplify ``P`` first (fewer generators, the same count).

    Examples
    --------
    >>> import fpgroups as fg
    >>> count_homomorphisms(fg.examples.get("figure_eight").presentation, "A5")
    HomomorphismCount(homs=300, epis=0, homs_up_to_conjugacy=9, epis_up_to_conjugacy=0)
    """
    _require_presentation(P, "count_homomorphisms")
    if simplify:
        P = _simplify(P)[0]
    elems = permutation_group(G)
    order = len(elems)
    n = P.n_generators
    inverse = {p: _inv(p) for p in elems}
    due: list[list] = [[] for _ in range(n + 1)]
    for r in P.relators:
        due[r.max_generator()].append(r.letters)
    homs: list[tuple] = []
    assign: list = [None] * n

    def value(word):
        acc = None
        for x in word:
            p = assign[x - 1] if x > 0 else inverse[assign[-x - 1]]
            acc = p if acc is None else tuple(p[i] for i in acc)
        return acc

    identity = tuple(range(len(elems[0])))
    if any(value(w) not in (None, identity) for w in due[0]):
        return HomomorphismCount(0, 0, 0, 0)

    def extend(k):
        if k == n:
            homs.append(tuple(assign))
            return
        for p in elems:
            assign[k] = p
            if all(value(w) == identity for w in due[k + 1]):
                extend(k + 1)
        assign[k] = None

    extend(0)
    gen_cache: dict = {}
    epis = [h for h in homs if _generated_order(h, gen_cache) == order]
    return HomomorphismCount(len(homs), len(epis), _orbits(homs, elems, inverse),
                             _orbits(epis, elems, inverse))


def _orbits(homs, elems, inverse) -> int:
    seen = set()
    count = 0
    for h in homs:
        if h in seen:
            continue
        count += 1
        for g in elems:
            gi = inverse[g]
            seen.add(tuple(tuple(g[p[gi[i]]] for i in range(len(g))) for p in h))
    return count


def _generated_order(images, cache) -> int:
    key = frozenset(images)
    if key not in cache:
        cache[key] = len(_closure(list(key), len(images[0]) if images else 0))
    return cache[key]


def _closure(gens, degree) -> set:
    identity = tuple(range(degree))
    seen = {identity}
    frontier = [identity]
    while frontier:
        nxt = []
        for p in frontier:
            for g in gens:
                q = tuple(g[i] for i in p)
                if q not in seen:
                    seen.add(q)
                    nxt.append(q)
        frontier = nxt
    return seen


def _inv(p):
    out = [0] * len(p)
    for i, x in enumerate(p):
        out[x] = i
    return tuple(out)


def _even(p) -> bool:
    seen, parity = set(), 0
    for i in range(len(p)):
        j, length = i, 0
        while j not in seen:
            seen.add(j)
            j = p[j]
            length += 1
        if length:
            parity ^= (length - 1) & 1
    return parity == 0
