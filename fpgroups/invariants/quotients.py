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

from .._runner import budget_exceeded, deadline_after, past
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


def count_homomorphisms(P: Presentation, G, simplify: bool = True, *,
                        max_seconds: float | None = None) -> HomomorphismCount:
    """Count homomorphisms from the group of ``P`` to a finite permutation group ``G``.

    Backtracking over images of the generators, checking each relator as soon as its
    generators have images; nothing is stored per homomorphism (memory stays bounded by
    ``G`` and ``P``). Conjugation by ``G`` permutes the homomorphisms, so only those whose
    first image is the least element of its conjugacy class are enumerated, each standing
    for the class's size of them; classes up to conjugacy are counted by keeping the
    homomorphisms that are least among their conjugates by the centralizer of the first
    image. Surjectivity is decided by generating the image subgroup.

    Parameters
    ----------
    G : str or sequence of permutations
        'S3', 'S4', 'A5', ... or generating permutations (tuples of images of 0..d-1).
    simplify : bool
        Simplify ``P`` first (fewer generators, the same count).
    max_seconds : float, optional
        Wall-clock budget (the simplification gets a fifth of it; the search is checked
        every few hundred nodes); when it runs out a
        :class:`~fpgroups.errors.BudgetExceededError` is raised. None (default): no bound.

    Raises
    ------
    BudgetExceededError
        When ``max_seconds`` runs out.

    Examples
    --------
    >>> import fpgroups as fg
    >>> count_homomorphisms(fg.examples.get("figure_eight").presentation, "A5")
    HomomorphismCount(homs=300, epis=0, homs_up_to_conjugacy=9, epis_up_to_conjugacy=0)
    """
    _require_presentation(P, "count_homomorphisms")
    deadline = deadline_after(max_seconds)
    if simplify:
        share = None if max_seconds is None else max_seconds / 5
        P = _simplify(P, max_seconds=share)[0]
    elems = permutation_group(G)
    order = len(elems)
    n = P.n_generators
    inverse = {p: _inv(p) for p in elems}
    due: list[list] = [[] for _ in range(n + 1)]
    for r in P.relators:
        due[r.max_generator()].append(r.letters)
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
    if n == 0:
        return HomomorphismCount(1, int(order == 1), 1, int(order == 1))
    totals = [0, 0, 0, 0]          # homs, epis, homs up to conjugacy, epis up to conjugacy
    gen_cache: dict = {}
    nodes = [0]

    def conj(g, gi, p):
        return tuple(g[p[gi[i]]] for i in range(len(g)))

    def least_among_conjugates(centralizer) -> bool:
        tail = assign[1:]
        for g in centralizer:
            gi = inverse[g]
            for p in tail:
                q = conj(g, gi, p)
                if q != p:
                    if q < p:
                        return False
                    break
        return True

    def found(size, centralizer):
        epi = _generated_order(assign, gen_cache) == order
        totals[0] += size
        totals[1] += size if epi else 0
        if least_among_conjugates(centralizer):
            totals[2] += 1
            totals[3] += 1 if epi else 0

    def extend(k, size, centralizer):
        if k == n:
            found(size, centralizer)
            return
        for p in elems:
            nodes[0] += 1
            if nodes[0] & 31 == 0 and past(deadline):
                raise budget_exceeded(f"count_homomorphisms did not finish within "
                                      f"max_seconds={max_seconds} (partial counts: "
                                      f"{totals[0]} homomorphisms so far)", None,
                                      f"max_seconds={max_seconds}")
            assign[k] = p
            if all(value(w) == identity for w in due[k + 1]):
                extend(k + 1, size, centralizer)
        assign[k] = None

    for rep, size, centralizer in _conjugacy_classes(elems, inverse, deadline, max_seconds):
        assign[0] = rep
        if all(value(w) == identity for w in due[1]):
            extend(1, size, centralizer)
        assign[0] = None
    return HomomorphismCount(*totals)


def _conjugacy_classes(elems, inverse, deadline, max_seconds):
    """Yield ``(least element, size, centralizer)`` per conjugacy class of the sorted ``elems``."""
    seen: set = set()
    for e in elems:
        if e in seen:
            continue
        if past(deadline):
            raise budget_exceeded(f"count_homomorphisms did not finish within max_seconds="
                                  f"{max_seconds}", None, f"max_seconds={max_seconds}")
        cls = set()
        centralizer = []
        for g in elems:
            gi = inverse[g]
            q = tuple(g[e[gi[i]]] for i in range(len(g)))
            cls.add(q)
            if q == e:
                centralizer.append(g)
        seen |= cls
        yield e, len(cls), centralizer


#: Largest number of image sets whose generated order is remembered (memory stays bounded).
_GENERATED_CACHE = 100_000


def _generated_order(images, cache) -> int:
    key = frozenset(images)
    if key not in cache:
        if len(cache) >= _GENERATED_CACHE:
            cache.clear()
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
