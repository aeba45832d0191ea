"""Counts of homomorphisms to finite permutation groups (an invariant of the group).

Examples
--------
>>> import fpgroups as fg
>>> fg.count_homomorphisms(fg.examples.get("trefoil").presentation, "S3").epis
6
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from itertools import permutations

from .._runner import budget_exceeded, deadline_after, past
from ..errors import UnknownGroupError
from ..presentation import Presentation
from ..tietze.simplification import simplify as _simplify
from .abelian import _require_presentation

__all__ = ['count_homomorphisms', 'HomomorphismCount', 'permutation_group', 'MAX_NAMED_DEGREE',
           'homomorphism_search']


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
    if P.n_generators == 0:
        return HomomorphismCount(1, int(order == 1), 1, int(order == 1))
    totals = [0, 0, 0, 0]          # homs, epis, homs up to conjugacy, epis up to conjugacy
    gen_cache: dict = {}
    for found in homomorphism_search(P, elems):
        if found is None:          # a tick: the search visited a few more nodes
            if past(deadline):
                raise budget_exceeded(f"count_homomorphisms did not finish within "
                                      f"max_seconds={max_seconds} (partial counts: "
                                      f"{totals[0]} homomorphisms so far)", None,
                                      f"max_seconds={max_seconds}")
            continue
        images, size, least = found
        epi = _generated_order(images, gen_cache) == order
        totals[0] += size
        totals[1] += size if epi else 0
        if least:
            totals[2] += 1
            totals[3] += 1 if epi else 0
    return HomomorphismCount(*totals)


#: The search yields None (a tick, for the caller's budget check) every this many nodes.
TICK_NODES = 32


def homomorphism_search(P: Presentation, elems: list[tuple[int, ...]]
                        ) -> Iterator[tuple[tuple[tuple[int, ...], ...], int, bool] | None]:
    """Yield the homomorphisms ``P -> G`` whose first image is least in its conjugacy class.

    Backtracking over images of the generators (``elems``: every element of ``G``, sorted,
    as from :func:`permutation_group`), checking each relator as soon as its generators
    have images. A word acts on points from the left to the right: the image of ``x y``
    sends ``i`` to ``y[x[i]]``. Each homomorphism is yielded as ``(images, size,
    least)``: the images of the generators, the size of the first image's conjugacy class
    (the number of conjugates of this homomorphism it stands for), and whether it is least
    among its conjugates by the centralizer of the first image (exactly one such per
    conjugacy class of homomorphisms). ``None`` is yielded every :data:`TICK_NODES`
    nodes, so a caller can keep a budget and resume the search later (memory stays
    bounded by ``G`` and ``P``).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a | a^2>")
    >>> [f for f in homomorphism_search(P, permutation_group("S3")) if f]
    [(((0, 1, 2),), 1, True), (((0, 2, 1),), 3, True)]
    """
    n = P.n_generators
    inverse = {p: _inv(p) for p in elems}
    due: list[list] = [[] for _ in range(n + 1)]
    for r in P.relators:
        due[r.max_generator()].append(r.letters)
    assign: list = [None] * n
    identity = tuple(range(len(elems[0])))

    def value(word):
        acc = None
        for x in word:
            p = assign[x - 1] if x > 0 else inverse[assign[-x - 1]]
            acc = p if acc is None else tuple(p[i] for i in acc)
        return acc

    if n == 0 or any(value(w) not in (None, identity) for w in due[0]):
        return
    nodes = [0]

    def extend(k, size, centralizer):
        if k == n:
            images = tuple(assign)
            yield images, size, _least_among_conjugates(images, centralizer, inverse)
            return
        for p in elems:
            nodes[0] += 1
            if nodes[0] % TICK_NODES == 0:
                yield None
            assign[k] = p
            if all(value(w) == identity for w in due[k + 1]):
                yield from extend(k + 1, size, centralizer)
        assign[k] = None

    for rep, size, centralizer in _conjugacy_classes(elems, inverse):
        yield None
        assign[0] = rep
        if all(value(w) == identity for w in due[1]):
            yield from extend(1, size, centralizer)
        assign[0] = None


def _least_among_conjugates(images, centralizer, inverse) -> bool:
    """Tell whether ``images`` is least (lexicographically, after the first) of its conjugates."""
    tail = images[1:]
    for g in centralizer:
        gi = inverse[g]
        for p in tail:
            q = tuple(g[p[gi[i]]] for i in range(len(g)))
            if q != p:
                if q < p:
                    return False
                break
    return True


def _conjugacy_classes(elems, inverse):
    """Yield ``(least element, size, centralizer)`` per conjugacy class of the sorted ``elems``."""
    seen: set = set()
    for e in elems:
        if e in seen:
            continue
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
