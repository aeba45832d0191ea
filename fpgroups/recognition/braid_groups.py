"""Recognize Artin's presentations of the braid groups B_n and the pure braid groups P_n.

A presentation is named ``'B<n>'`` or ``'P<n>'`` when it, or its Tietze simplification, *is*
Artin's presentation (:func:`fpgroups.examples.braid_group`,
:func:`fpgroups.examples.pure_braid_group`) up to renaming, reordering and inverting
generators and reordering, cyclically permuting and inverting relators. The match is exact:
a backtracking search assigns each generator a signed Artin generator (candidates filtered
by the lengths of the relators it occurs in) and checks, as soon as all the letters of a
relator are assigned, that its image is one of Artin's relators, each used once; nothing is
named on a resemblance. The isomorphism to Artin's presentation is made of Tietze moves
with explicit proofs (:func:`~fpgroups.recognition.conform.conform`) and verified.

Which names :func:`fpgroups.recognize` gives. B_3 is also the torus-knot group ``T(2,3)``
and P_3 is also ``Z x F2`` (its standard form, which gets linear-time normal forms): those
names are kept by :func:`~fpgroups.recognition.recognize`, which names B_n and P_n for
n >= 4 only. :func:`recognize_braid_group` names every n >= 3 (``small=True``), and the front
door's ``garside`` method uses it.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<x, y, z | y x y = x y x, x^-1 z^-1 x^-1 z x z, y z = z y>")
>>> r = recognize_braid_group(P)
>>> r.name, r.iso.verify().proven
('B4', True)
>>> recognize_braid_group(fg.examples.pure_braid_group(3)).name
'P3'
>>> recognize_braid_group(fg.Presentation.parse("<x, y | x y x = y x y x>")).name is None
True
"""

from __future__ import annotations

from collections import Counter
from math import comb

from .._runner import deadline_after, seconds_left
from ..errors import FPGroupsError, InvalidPresentationError
from ..examples import braid_group, pure_braid_group
from ..presentation import Presentation
from ..tietze.moves import relabel
from ..tietze.simplification import simplify
from ..words import Word
from .conform import conform
from .result import Recognition

__all__ = ["recognize_braid_group", "match_braid_group", "MAX_MATCH_NODES"]

#: Bound on the assignments tried by the relabelling search of one candidate (a miss within
#: it only means "not recognized"); Artin's presentations of B_n and P_n for n <= 6 need far
#: fewer.
MAX_MATCH_NODES = 200_000


def recognize_braid_group(P: Presentation, *, small: bool = True, simplified=None,
                          max_seconds: float | None = None) -> Recognition:
    """Name P ``'B<n>'`` or ``'P<n>'`` when it, or its simplification, is Artin's presentation.

    Parameters
    ----------
    P : Presentation
    small : bool
        Also name B_3 and P_3 (default True; :func:`fpgroups.recognize` passes False and
        calls them ``T(2,3)`` and ``Z x F2``).
    simplified : tuple, optional
        ``(Q, iso)`` from :func:`fpgroups.simplify` when the caller has it (the front door).
    max_seconds : float, optional
        Budget for the simplification (when ``simplified`` is not given).

    Returns
    -------
    Recognition
        With ``name`` ``'B<n>'``/``'P<n>'``, ``standard`` Artin's presentation and a verified
        ``iso``; or ``name`` None with the reason.

    Raises
    ------
    InvalidPresentationError
        If ``P`` is not a Presentation.

    Examples
    --------
    >>> import fpgroups as fg
    >>> r = recognize_braid_group(fg.examples.pure_braid_group(4))
    >>> r.name, str(r.standard) == str(fg.examples.pure_braid_group(4))
    ('P4', True)
    """
    if not isinstance(P, Presentation):
        raise InvalidPresentationError(f"recognize_braid_group needs an fpgroups.Presentation, "
                                       f"got {type(P).__name__}")
    deadline = deadline_after(max_seconds)
    start = relabel(P)
    tried = [start]
    if _shapes(P, small) == [] or match_braid_group(P, small) is None:
        if simplified is None:
            try:
                simplified = simplify(P, allow_longer=True, max_seconds=seconds_left(deadline))
            except FPGroupsError:   # a failed simplification only means "not recognized"
                simplified = None
        if simplified is not None:
            tried.append(simplified)
    for Q, iso in tried:
        found = match_braid_group(Q, small)
        if found is None:
            continue
        name, standard, order, signs = found
        final = conform(Q, iso, order, signs, standard)
        record = final.verify()
        ab = (0,) if name[0] == "B" else (0,) * standard.n_generators
        how = "as given" if Q is P else "after simplification"
        return Recognition(name, standard, final, ab,
                           f"Artin's presentation of {name} {how}, up to relabelling; "
                           f"isomorphism verified: {record}", record)
    return Recognition(None, None, None, (),
                       "not Artin's presentation of B_n or P_n (n >= 3) up to relabelling, "
                       "as given or after simplification")


def match_braid_group(Q: Presentation, small: bool = False):
    """``(name, standard, order, signs)`` when Q is Artin's presentation up to relabelling.

    ``order``/``signs`` as :func:`~fpgroups.tietze.moves.relabel` takes them (Artin's
    generator ``j`` is ``Q``'s generator ``order[j]`` to the power ``signs[j]``); None when
    no relabelling matches exactly (or the search passes :data:`MAX_MATCH_NODES`).

    Examples
    --------
    >>> import fpgroups as fg
    >>> match_braid_group(fg.Presentation.parse("<a, b | b a b = a b a>"), small=True)[0]
    'B3'
    """
    for kind, n in _shapes(Q, small):
        standard = braid_group(n) if kind == "B" else pure_braid_group(n)
        found = _relabelling(Q, standard)
        if found is not None:
            return (f"{kind}{n}", Presentation(standard.generators, standard.relators),
                    *found)
    return None


def _shapes(Q: Presentation, small: bool) -> list[tuple[str, int]]:
    """Return the (kind, n) whose generator and relator counts Q has (n >= 3; >= 4 unless small)."""
    g, r = Q.n_generators, len(Q.relators)
    if any(not 4 <= len(w) <= 12 for w in Q.relators):   # Artin's relators: 4 to 12 letters
        return []
    low = 3 if small else 4
    out = []
    if g + 1 >= low and r == comb(g, 2):
        out.append(("B", g + 1))
    n = 2
    while comb(n, 2) < g:
        n += 1
    if comb(n, 2) == g and n >= low and r == _pure_relator_count(n):
        out.append(("P", n))
    return out


def _pure_relator_count(n: int) -> int:
    """Relators of Artin's P_n: one per pair of pairs ``(r, s), (i, j)`` with ``s < j``."""
    return sum(comb(j - 1, 2) * (j - 1) for j in range(3, n + 1))


def _signature(relators, g: int) -> list[tuple]:
    """Per generator: the multiset of (relator length, occurrences) over the relators it is in."""
    out: list[Counter] = [Counter() for _ in range(g + 1)]
    for r in relators:
        counts = Counter(abs(x) for x in r)
        for x, c in counts.items():
            out[x][(len(r), c)] += 1
    return [tuple(sorted(c.items())) for c in out]


def _relabelling(Q: Presentation, standard: Presentation):
    """Search the signed bijections of generators that carry Q's relators onto the standard's."""
    g = Q.n_generators
    rels = [r.letters for r in Q.relators]
    keys = {r.cyclic_normal_form() for r in standard.relators}
    if len(keys) != len(standard.relators) or len(rels) != len(keys):
        return None
    if sorted(len(r) for r in rels) != sorted(len(r) for r in standard.relators):
        return None
    sq, st = _signature(rels, g), _signature([r.letters for r in standard.relators], g)
    candidates = {q: [t for t in range(1, g + 1) if st[t] == sq[q]] for q in range(1, g + 1)}
    if any(not c for c in candidates.values()):
        return None
    # assign generators in an order that closes relators early
    gens_of = [frozenset(abs(x) for x in r) for r in rels]
    order_q: list[int] = []
    chosen: set[int] = set()
    while len(order_q) < g:
        best = max((q for q in range(1, g + 1) if q not in chosen),
                   key=lambda q: (sum(1 for s in gens_of if q in s and s - chosen <= {q}),
                                  -len(candidates[q]), -q))
        order_q.append(best)
        chosen.add(best)
    closing: list[list[int]] = [[] for _ in range(g)]   # relators complete at each depth
    position = {q: k for k, q in enumerate(order_q)}
    for index, s in enumerate(gens_of):
        closing[max(position[q] for q in s)].append(index)
    image = [0] * (g + 1)
    used_targets: set[int] = set()
    used_keys: set[Word] = set()
    nodes = 0

    def extend(depth: int) -> bool:
        nonlocal nodes
        if depth == g:
            return True
        q = order_q[depth]
        for t in candidates[q]:
            if t in used_targets:
                continue
            for e in (1, -1):
                nodes += 1
                if nodes > MAX_MATCH_NODES:
                    return False
                image[q] = e * t
                added: list[Word] = []
                ok = True
                for index in closing[depth]:
                    key = Word(tuple(image[x] if x > 0 else -image[-x]
                                     for x in rels[index])).cyclic_normal_form()
                    if key not in keys or key in used_keys:
                        ok = False
                        break
                    used_keys.add(key)
                    added.append(key)
                if ok:
                    used_targets.add(t)
                    if extend(depth + 1):
                        return True
                    used_targets.discard(t)
                for key in added:
                    used_keys.discard(key)
        image[q] = 0
        return False

    if not extend(0):
        return None
    order, signs = [0] * g, [0] * g
    for q in range(1, g + 1):
        t = abs(image[q])
        order[t - 1], signs[t - 1] = q, 1 if image[q] > 0 else -1
    return order, signs
