"""Relators of the coordination space, derived from the geometry and cross-checked.

Each co-dimension-2 intersection of the surfaces ``U_{m,p/sigma}`` is linked by a small
loop; its word, computed by :meth:`CoordinationSpace.word` (the same code that labels
paths), is a relator (the paper's Proposition 2). The intersections are:

* types 1a/1b/1c: ``x_m = x_n = x_p`` (m < n < p) with the three robots at distinct
  heights, every other robot k with m < k < p to the left or to the right. The loop
  turns ``(x_m, x_n, x_p)`` once round the line ``x_m = x_n = x_p``. The y-order
  ``y_m < y_n < y_p`` gives type 1a, ``y_m < y_p < y_n`` type 1b, ``y_n < y_m < y_p`` type
  1c; the other three orders give freely trivial words (checked, then dropped).
* type 2: ``x_i = x_j`` and ``x_k = x_l`` for disjoint pairs at two different
  x-positions, every other relevant robot left of, between or right of them; the loop
  turns ``(x_i - x_j, x_k - x_l)`` once round the origin.

:func:`paper_relators` writes the paper's formulas (1a), (1b), (1c), (2) in our names,
with the fix recorded in docs/ARCHITECTURE.md (the last letter of (1a) is ``u_{n,p}^-1``) and
with our sign convention (sigma_k = '+' when robot k is to the right). Every derived
relator of type 1 equals a paper relator up to cyclic permutation and inversion, and
conversely; for type 2 the paper's "for all sigma, gamma" is more than the geometry
gives (only sign vectors of two clusters at distinct x-positions intersect).

For N = 3 the table ``a = u12, b = u13+^-1, c = u13-, d = u23`` makes the paper's
abbreviated relators ``a c d a^-1 b d^-1, a c a^-1 b, c d b d^-1`` hold verbatim (they
are our relators of types 1a, 1b, 1c). The paper's own letter table (b = u_{1,3/+} with
the paper's eq. (3) signs) does not: see docs/ARCHITECTURE.md.

Examples
--------
>>> from topo import CoordinationSpace
>>> P = CoordinationSpace(3).presentation
>>> [P.format(r) for r in P.relators]
['u12 u13- u23 u12^-1 u13+^-1 u23^-1', 'u12 u13- u12^-1 u13+^-1', 'u13- u23 u13+^-1 u23^-1']
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations, product

import numpy as np

from fpgroups import Presentation, Word
from fpgroups._runner import budget_exceeded, deadline_after, past

from ..errors import DerivationMismatchError

__all__ = ["RelatorLoop", "relator_loops", "derived_relators", "derived_presentation",
           "paper_relators", "PAPER_N3_TABLE", "paper_n3_presentation"]

#: our names for the paper's letters (N = 3): value is (generator name, exponent)
PAPER_N3_TABLE = {"a": ("u12", 1), "b": ("u13+", -1), "c": ("u13-", 1), "d": ("u23", 1)}

_Y_ORDERS = {  # (y rank of m, n, p) -> type
    (0, 1, 2): "1a", (0, 2, 1): "1b", (1, 0, 2): "1c",
    (1, 2, 0): "trivial", (2, 0, 1): "trivial", (2, 1, 0): "trivial"}


@dataclass(frozen=True)
class RelatorLoop:
    """A small loop linking one co-dimension-2 intersection, and its word.

    Attributes
    ----------
    kind : str
        '1a', '1b', '1c', '2' or 'trivial'.
    robots : tuple of int
        ``(m, n, p)`` for type 1, ``(i, j, k, l)`` for type 2 (1-based).
    sides : tuple of (int, int)
        Position of each other relevant robot: (robot, -1 left / 0 between / +1 right).
    path : numpy.ndarray
        The loop, shape (T, N, 2).
    word : Word
    """

    kind: str
    robots: tuple
    sides: tuple
    path: np.ndarray
    word: Word


def relator_loops(space, max_seconds: float | None = None) -> list[RelatorLoop]:
    """All linking loops of the co-dimension-2 intersections, with their words.

    Raises
    ------
    fpgroups.BudgetExceededError
        When ``max_seconds`` (None: no bound) runs out; the clock is read before each
        loop's word, so the call ends within the budget plus one loop's word.
    """
    n = space.n_robots
    loops: list[RelatorLoop] = []
    deadline = deadline_after(max_seconds)

    def check() -> None:
        if past(deadline):
            raise budget_exceeded(
                f"CoordinationSpace({n}): deriving the relators ran out of max_seconds="
                f"{max_seconds} after {len(loops)} loops", None, f"max_seconds={max_seconds}")
    theta = 2 * np.pi * np.arange(13) / 12 + 0.05
    theta[-1] = theta[0]
    for m, nn, p in combinations(range(1, n + 1), 3):
        others = [k for k in range(m + 1, p) if k != nn]
        for ranks, kind in _Y_ORDERS.items():
            for signs in product((-1, 1), repeat=len(others)):
                base = _base(n)
                for k, s in zip(others, signs, strict=True):
                    base[k - 1, 0] = s * (1 + 0.01 * k)
                for r, rob in zip(ranks, (m, nn, p), strict=True):
                    base[rob - 1] = (0.0, float(r))
                path = np.repeat(base[None], len(theta), axis=0)
                for shift, rob in zip((0, -2, 2), (m, nn, p), strict=True):
                    path[:, rob - 1, 0] = 0.3 * np.cos(theta + shift * np.pi / 3)
                check()
                loops.append(RelatorLoop(kind, (m, nn, p), tuple(zip(others, signs, strict=True)),
                                         path, space.word(path)))
    for (i, j), (k, ll) in combinations(combinations(range(1, n + 1), 2), 2):
        if len({i, j, k, ll}) < 4:
            continue
        relevant = [r for r in range(1, n + 1) if r not in (i, j, k, ll)
                    and (i < r < j or k < r < ll)]
        for where in (-1, 1):                      # pair (k, ll) left or right of (i, j)
            cb = 2.0 * where
            for sides in product((-1, 0, 1), repeat=len(relevant)):
                for yi, yk in product((0, 1), repeat=2):
                    base = _base(n)
                    for r, s in zip(relevant, sides, strict=True):
                        base[r - 1, 0] = (-3.0, where * 1.0, 3.0)[s + 1] + 0.01 * r
                    base[[i - 1, j - 1], 1] = (yi, 1 - yi)
                    base[[k - 1, ll - 1], 1] = (yk + 0.5, 1.5 - yk)
                    path = np.repeat(base[None], len(theta), axis=0)
                    path[:, i - 1, 0] = 0.15 * np.cos(theta)
                    path[:, j - 1, 0] = -0.15 * np.cos(theta)
                    path[:, k - 1, 0] = cb + 0.15 * np.sin(theta)
                    path[:, ll - 1, 0] = cb - 0.15 * np.sin(theta)
                    kind = "2" if (yi, yk) == (0, 0) else "trivial"
                    sides_info = (("where", where),) + tuple(zip(relevant, sides, strict=True))
                    check()
                    loops.append(RelatorLoop(kind, (i, j, k, ll), sides_info,
                                             path, space.word(path)))
    return loops


def _base(n: int) -> np.ndarray:
    """Robots far to the right, at distinct heights: they take no part in a loop."""
    return np.array([[10.0 + k, 5.0 + k] for k in range(1, n + 1)])


def derived_relators(space, max_seconds: float | None = None) -> list[tuple[str, Word]]:
    """Distinct nontrivial loop words (one per cyclic class up to inversion), by type.

    Raises
    ------
    DerivationMismatchError
        Never in practice: if a loop of a 'trivial' intersection had a nontrivial word.
    fpgroups.BudgetExceededError
        When ``max_seconds`` runs out (see :func:`relator_loops`).
    """
    seen: dict[Word, str] = {}
    out = []
    for loop in relator_loops(space, max_seconds):
        core = loop.word.cyclically_reduce()
        if loop.kind == "trivial":
            if core:
                raise DerivationMismatchError(f"loop {loop.robots} {loop.sides} should be trivial")
            continue
        key = core.cyclic_normal_form()
        if key not in seen:
            seen[key] = loop.kind
            out.append((loop.kind, _rotate(core)))
    return out


def _rotate(core: Word) -> Word:
    """Rotate ``core`` to start at the first occurrence of its least positive letter."""
    letters = core.letters
    pos = [x for x in letters if x > 0]
    if not pos:
        return core
    k = letters.index(min(pos))
    return Word(letters[k:] + letters[:k])


def derived_presentation(space, max_seconds: float | None = None) -> Presentation:
    """Return the presentation with the derived relators (types 1a, 1b, 1c, then 2).

    Raises
    ------
    fpgroups.BudgetExceededError
        When ``max_seconds`` (None: no bound) runs out (see :func:`relator_loops`).
    """
    order = {"1a": 0, "1b": 1, "1c": 2, "2": 3}
    rels = [w for _, w in sorted(derived_relators(space, max_seconds),
                                 key=lambda kw: order[kw[0]])]
    return Presentation(space.generator_names, rels,
                        name=f"coordination space of {space.n_robots} robots")


def paper_relators(space, type2: str = "all") -> list[tuple[str, Word]]:
    """Return the paper's formulas (1a) (fixed), (1b), (1c), (2) in our names.

    Parameters
    ----------
    type2 : {'all', 'geometric'}
        'all': the paper's "for all sigma, gamma"; 'geometric': only sign vectors that
        occur at an intersection (the two pairs at different x-positions).
    """
    n = space.n_robots
    gen = {(m, p, s): g + 1 for g, (m, p, s) in enumerate(space.pieces)}

    def u(m, p, signs):
        return Word([gen[(m, p, tuple(signs[k] for k in range(m + 1, p)))]])

    out = []
    for m, nn, p in combinations(range(1, n + 1), 3):
        others = [k for k in range(m + 1, p) if k != nn]
        for vals in product("+-", repeat=len(others)):
            signs = dict(zip(others, vals, strict=True))
            a = u(m, nn, signs)
            c = u(nn, p, signs)
            minus = u(m, p, {**signs, nn: "-"})
            plus = u(m, p, {**signs, nn: "+"})
            out.append(("1a", a * minus * c * a.inverse() * plus.inverse() * c.inverse()))
            out.append(("1b", a * minus * a.inverse() * plus.inverse()))
            out.append(("1c", minus * c * plus.inverse() * c.inverse()))
    pairs = list(combinations(range(1, n + 1), 2))
    for (i, j), (k, ll) in combinations(pairs, 2):
        if len({i, j, k, ll}) < 4:
            continue
        for s1 in product("+-", repeat=j - i - 1):
            for s2 in product("+-", repeat=ll - k - 1):
                sig1 = dict(zip(range(i + 1, j), s1, strict=True))
                sig2 = dict(zip(range(k + 1, ll), s2, strict=True))
                if type2 == "geometric" and not _compatible(i, j, sig1, k, ll, sig2):
                    continue
                x, y = u(i, j, sig1), u(k, ll, sig2)
                out.append(("2", x * y * x.inverse() * y.inverse()))
    return out


def _compatible(i, j, sig1, k, ll, sig2) -> bool:
    """Do the two pieces meet? Pair (k,ll) is on one side of pair (i,j), and vice versa."""
    for where in ("+", "-"):        # where: side of (k, ll) relative to (i, j)
        back = "-" if where == "+" else "+"
        if all(sig1[r] == where for r in (k, ll) if r in sig1) and \
                all(sig2[r] == back for r in (i, j) if r in sig2):
            others = set(sig1) & set(sig2) - {i, j, k, ll}
            # a robot in both ranges may sit left, between or right: any combination
            # except "right of the left pair and left of the right pair" is free
            if all(_both_ok(sig1[r], sig2[r], where) for r in others):
                return True
    return False


def _both_ok(s1: str, s2: str, where: str) -> bool:
    # (k,l) right of (i,j) (where '+'): positions left(-,-), between(+,-), right(+,+)
    return (s1, s2) != (("-", "+") if where == "+" else ("+", "-"))


def paper_n3_presentation() -> Presentation:
    """Return the paper's N = 3 presentation on a, b, c, d, verbatim (section 4.1.3)."""
    return Presentation.parse("<a, b, c, d | a c d a^-1 b d^-1, a c a^-1 b, c d b d^-1>",
                              name="paper N=3")


def paper_n3_substitution(space) -> dict[str, Word]:
    """Return the words of our generators that the paper's a, b, c, d stand for (N = 3)."""
    return {k: space.generator(name) ** e for k, (name, e) in PAPER_N3_TABLE.items()}
