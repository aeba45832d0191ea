"""The coordination space of N point robots on a plane: surfaces U_{m,p/sigma} and words.

Section 4.1 of the paper. Robots ``1..N`` at ``(x_i, y_i)``; the space is R^(2N) minus the
collisions ``x_i = x_j, y_i = y_j`` (its pi_1 is the pure braid group P_N). For each pair
``m < p`` and each sign vector ``sigma`` over the robots ``m < k < p`` there is a surface

    U_{m,p/sigma} = { x_m = x_p, y_m < y_p, x_k >= x_m if sigma_k = '+', x_k <= x_m if '-' }

and one generator per surface. Our '+' means *robot k is to the right* of the pair: the
opposite of the paper's eq. (3), and the convention under which the paper's explicit
N = 3 relators hold verbatim (see :mod:`topo.coordination.relators`).

Orientation: the letter ``u_{m,p/sigma}`` is written when robot m passes from the left
of robot p to its right (``x_m - x_p`` goes from negative to non-negative) while below it
(``y_m < y_p``); the inverse when it passes back.

Ties (the documented rule; consistent under splitting segments and exact under
reversal). A configuration is read with the *half-open rule*: ``x_m = x_p`` with m < p
counts as robot m to the right of p (as if robot i were shifted by ``-i * eps``).
Along a segment a pair therefore changes side at most once, at the time ``t*`` where
``x_m = x_p``. When several robots share the x-coordinate at ``t*`` (a *cluster*), the
order change is resolved canonically: first all swaps that enter the half-open order
(positive crossings), lowest robot first, each robot passing the others left to right;
then all swaps that leave it (negative crossings), as the exact reverse of the same rule
on the reversed segment. For a robot k in the cluster this gives sigma_k = '+' iff k is
to the right of p just before ``t*`` (positive crossing) or just after it (negative
crossing). Every such resolution is a generic path in a small collision-free ball
around the configuration at ``t*``, hence homotopic to the segment: the word is always
the word of a generic path homotopic to the given one. Ties are detected exactly for
coordinates on a dyadic grid (e.g. integers or halves), where every product used is
exact in floating point.

Examples
--------
>>> from topo import CoordinationSpace
>>> space = CoordinationSpace(3)
>>> space.presentation.generators
('u12', 'u13+', 'u13-', 'u23')
>>> start = [[0, 0], [1, 1], [5, 5]]            # robot 1 below robot 2, to its left
>>> end = [[2, 0], [1, 1], [5, 5]]              # robot 1 passes to the right of robot 2
>>> space.presentation.format(space.word([start, end]))
'u12'
"""

from __future__ import annotations

from itertools import combinations, product

import numpy as np

from fpgroups import Presentation, Word

from fpgroups._runner import deadline_after
from fpgroups.errors import InvalidArgumentError as FPInvalidArgumentError
from fpgroups.errors import UnknownGeneratorError

from .._csr import as_segments, build_csr
from ..errors import InvalidArgumentError, InvalidObstacleError, RobotCollisionError
from ..space import SpaceBase
from .relators import derived_presentation

__all__ = ["CoordinationSpace", "piece_name"]


#: The most surface pieces (generators) a coordination space is built with: there are
#: ``sum_{m<p} 2^(p-m-1)`` of them: 1,013 for N = 10, over 10^9 for N = 30.
MAX_PIECES = 100_000


def _crossing_time_key(d0: np.ndarray, d1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return a sort key ``(bucket, value)`` for crossing times ``t* = d0 / (d0 - d1)``.

    The key is exactly reversed when the segment is (``d0`` and ``d1`` swap): ``t*`` is
    computed from the nearer end, as ``u = d0 / (d0 - d1)`` in the first half (bucket 0,
    value ``u``) and ``w = d1 / (d1 - d0)`` in the second (bucket 2, value ``-w``), with
    bucket 1 for ``u == w``. A single quotient rounds differently near the two ends
    (``1 / (1 + 1e-67)`` is 1.0), which ordered two crossings one way on a segment and
    the same way on its reverse (issue 13).
    """
    u = d0 / (d0 - d1)
    w = d1 / (d1 - d0)
    bucket = np.where(u < w, 0, np.where(u > w, 2, 1))
    value = np.where(u < w, u, np.where(u > w, -w, 0.0))
    return bucket, value


def piece_name(m: int, p: int, sigma: tuple[str, ...], n_robots: int) -> str:
    """Name the generator of U_{m,p/sigma}: ``u12``, ``u13+``, ``u14pm`` (``u1_10`` for N >= 10).

    One sign is written as a trailing ``+``/``-`` (which the parser accepts); two or more
    as ``p``/``m`` letters, since a name may end in only one ``+`` or ``-``.

    Examples
    --------
    >>> piece_name(1, 3, ('+',), 3), piece_name(1, 4, ('+', '-'), 4)
    ('u13+', 'u14pm')
    """
    sep = "_" if n_robots >= 10 else ""
    base = f"u{m}{sep}{p}"
    if len(sigma) == 1:
        return base + sigma[0]
    return base + "".join("p" if s == "+" else "m" for s in sigma)


class CoordinationSpace(SpaceBase):
    """N point robots on a plane (N >= 2): the paper's presentation of P_N, and path words.

    Parameters
    ----------
    n_robots : int
        Number of robots, 2 <= N <= 9 recommended (the number of generators is
        ``sum_{m<p} 2^(p-m-1)``: 4 for N = 3, 11 for N = 4, 26 for N = 5).
    max_seconds : float, optional
        Wall-clock budget of deriving the relators (on the first use of
        :attr:`presentation`; N = 8 takes about a minute). None (default): no bound.
        When it runs out, :class:`fpgroups.BudgetExceededError` is raised and nothing is
        cached, so a later use tries again with the same budget.

    Attributes
    ----------
    n_robots : int
    dim : int
        2, the dimension each robot moves in.
    pieces : tuple of (m, p, sigma)
        The surface of generator ``i + 1`` (robots 1-based, sigma over ``m < k < p``).

    Examples
    --------
    >>> space = CoordinationSpace(4)
    >>> len(space.presentation.generators), space.pieces[4]
    (11, (1, 4, ('+', '-')))
    >>> space.generator("u13p") == space.generator("u13+")
    True
    """

    dim = 2
    __slots__ = ("_n", "_pieces", "_names", "_index", "_pair_base", "_cache", "_max_seconds")

    def __init__(self, n_robots: int, max_seconds: float | None = None):
        if isinstance(n_robots, bool) or not isinstance(n_robots, (int, np.integer)) \
                or n_robots < 2:
            raise InvalidObstacleError(f"n_robots must be an integer >= 2, got {n_robots!r}")
        n = int(n_robots)
        try:
            deadline_after(max_seconds)   # validated now, naming it
        except FPInvalidArgumentError as e:
            raise InvalidArgumentError(str(e)) from None
        # sum over m < p of 2^(p-m-1) pieces: exponential in N, so counted before any is built
        # (in closed form: the sum itself took forever for n = 10**30, found by the fuzzer)
        count = (1 << n) - n - 1 if n < 64 else MAX_PIECES + 1
        if count > MAX_PIECES:
            shown = count if n < 64 else "more than 2^63"
            raise InvalidObstacleError(
                f"n_robots={n} gives {shown} surface pieces (generators), over the limit of "
                f"{MAX_PIECES} (topo.coordination.space.MAX_PIECES)")
        pieces, base = [], {}
        for m, p in combinations(range(1, n + 1), 2):
            base[(m, p)] = len(pieces)
            for sigma in product("+-", repeat=p - m - 1):
                pieces.append((m, p, tuple(sigma)))
        names = tuple(piece_name(m, p, s, n) for m, p, s in pieces)
        index = {name: i + 1 for i, name in enumerate(names)}
        for i, (_m, _p, s) in enumerate(pieces):    # aliases u13p / u13m for u13+ / u13-
            if len(s) == 1:
                index.setdefault(names[i][:-1] + ("p" if s[0] == "+" else "m"), i + 1)
        if n == 3:
            index.update({"a": 1, "b": -2, "c": 3, "d": 4})
        set_ = SpaceBase._set
        set_(self, "_n", n)
        set_(self, "_pieces", tuple(pieces))
        set_(self, "_names", names)
        set_(self, "_index", index)
        set_(self, "_pair_base", base)
        set_(self, "_cache", {})
        set_(self, "_max_seconds", max_seconds)

    def __repr__(self) -> str:
        return f"CoordinationSpace({self._n})"

    def __eq__(self, other):
        return isinstance(other, CoordinationSpace) and other._n == self._n

    def __hash__(self):
        return hash(("CoordinationSpace", self._n))

    @property
    def n_robots(self) -> int:
        """Number of robots N."""
        return self._n

    @property
    def pieces(self) -> tuple[tuple[int, int, tuple[str, ...]], ...]:
        """``(m, p, sigma)`` of each generator, in generator order."""
        return self._pieces

    @property
    def obstacles(self) -> tuple[tuple[int, int], ...]:
        """The collision sets, as robot pairs ``(i, j)`` (1-based), i < j."""
        return tuple(combinations(range(1, self._n + 1), 2))

    def generator(self, name: str) -> Word:
        """Return the one-letter word of a generator name or alias.

        Aliases: ``u13p``/``u13m`` for ``u13+``/``u13-``; for N = 3 the paper's letters
        ``a = u12``, ``b = u13+^-1``, ``c = u13-``, ``d = u23`` (the table under which the
        paper's relators ``a c d a^-1 b d^-1, a c a^-1 b, c d b d^-1`` hold verbatim).

        Examples
        --------
        >>> CoordinationSpace(3).generator("b")
        Word([-2])
        """
        try:
            return Word([self._index[name]])
        except KeyError:
            raise UnknownGeneratorError(name, self._names) from None

    @property
    def presentation(self) -> Presentation:
        """pi_1 with relators derived from the geometry (see :mod:`topo.coordination.relators`)."""
        pres = self._cache.get("presentation")
        if pres is None:
            pres = derived_presentation(self, getattr(self, "_max_seconds", None))
            self._cache["presentation"] = pres
        return pres

    @property
    def generator_names(self) -> tuple[str, ...]:
        """Generator names (available without deriving the relators)."""
        return self._names

    # -- free space ------------------------------------------------------------------
    def _joint(self, starts, ends, what):
        return as_segments(starts, ends, (self._n, 2), what)

    def collisions(self, starts, ends) -> np.ndarray:
        """(m, n_pairs) bool: robots i, j coincide somewhere on segment k (pairs in order)."""
        a, b = self._joint(starts, ends, "collisions")
        out = np.zeros((len(a), len(self.obstacles)), bool)
        for q, (i, j) in enumerate(self.obstacles):
            r0 = a[:, i - 1] - a[:, j - 1]
            r1 = b[:, i - 1] - b[:, j - 1]
            cross = r0[:, 0] * r1[:, 1] - r0[:, 1] * r1[:, 0]
            dot = r0[:, 0] * r1[:, 0] + r0[:, 1] * r1[:, 1]
            out[:, q] = (cross == 0) & (dot <= 0)
        return out

    #: The obstacles are the collisions (``free_points``, ``free_segments`` follow).
    obstacle_hits = collisions

    # -- words -------------------------------------------------------------------------
    def segment_words(self, starts, ends) -> tuple[np.ndarray, np.ndarray]:
        """Signed surface crossings of many joint segments, in CSR layout.

        Parameters
        ----------
        starts, ends : (m, N, 2) arrays

        Returns
        -------
        offsets : (m + 1,) int64
        letters : int64
            Segment k's letters in order along it: ``letters[offsets[k]:offsets[k+1]]``.
            Collisions are not checked here (see :meth:`free_segments`).

        Examples
        --------
        >>> space = CoordinationSpace(3)
        >>> a = [[[0, 0], [1, 2], [2, 1]], [[0, 0], [1, 2], [2, 1]]]
        >>> b = [[[3, 0], [1, 2], [2, 1]], [[0, 0], [1, 2], [2, 1]]]
        >>> off, let = space.segment_words(a, b)
        >>> off.tolist(), [space.presentation.generators[abs(x) - 1] for x in let]
        ([0, 2, 2], ['u12', 'u13-'])
        """
        a, b = self._joint(starts, ends, "segment_words")
        x0, x1, y0, y1 = a[:, :, 0], b[:, :, 0], a[:, :, 1], b[:, :, 1]
        vx = x1 - x0
        parts = []
        for (m, p), base in self._pair_base.items():
            i, j = m - 1, p - 1
            d0 = x0[:, i] - x0[:, j]
            d1 = x1[:, i] - x1[:, j]
            k = np.flatnonzero((d0 >= 0) != (d1 >= 0))
            if not len(k):
                continue
            d0, d1 = d0[k], d1[k]
            sden = np.sign(d0 - d1)
            e0 = y0[k, i] - y0[k, j]
            e1 = y1[k, i] - y1[k, j]
            below = (d0 * e1 - d1 * e0) * sden < 0          # y_m < y_p at the crossing
            k, d0, d1, sden = k[below], d0[below], d1[below], sden[below]
            positive = d0 < 0
            bits = np.zeros(len(k), np.int64)
            for r in range(i + 1, j):
                f0 = x0[k, r] - x0[k, i]
                f1 = x1[k, r] - x1[k, i]
                side = (d0 * f1 - d1 * f0) * sden           # sign of x_r - x_m at t*
                g = vx[k, r] - vx[k, j]                     # robot r's speed relative to p
                right = (side > 0) | ((side == 0) & np.where(positive, g <= 0, g >= 0))
                bits = 2 * bits + (~right)
            gen = base + bits + 1
            vp = vx[k, j]
            bucket, when = _crossing_time_key(d0, d1)
            parts.append((k, np.where(positive, gen, -gen), bucket, when,
                          np.where(positive, 0, 1), np.where(positive, m, -m),
                          -vp, np.where(positive, -p, p)))
        if not parts:
            return np.zeros(len(a) + 1, np.int64), np.zeros(0, np.int64)
        cols = [np.concatenate(c) for c in zip(*parts, strict=True)]
        return build_csr(len(a), cols[0], cols[1], cols[2:])

    def word(self, path) -> Word:
        """Return the freely reduced word of a joint polyline of shape (T, N, 2).

        Raises
        ------
        RobotCollisionError
            Names the first segment on which two robots meet, and the pair (1-based).
        InvalidPathError
            If ``path`` is not a non-empty, finite (T, N, 2) array.

        Examples
        --------
        >>> space = CoordinationSpace(2)
        >>> loop = [[[0, 0], [1, 0]], [[0, 0], [0, 1]], [[0, 0], [-1, 0]],
        ...         [[0, 0], [0, -1]], [[0, 0], [1, 0]]]     # robot 2 circles robot 1
        >>> space.presentation.format(space.word(loop))
        'u12'
        """
        return super().word(path)

    def _path_shape(self) -> tuple[int, ...]:
        return (self._n, 2)

    def _collision_error(self, starts, ends, segment, obstacle, single_point=False):
        i, j = self.obstacles[obstacle]
        return RobotCollisionError(
            f"robots {i} and {j} collide on segment {segment} "
            f"({starts[segment].tolist()} -> {ends[segment].tolist()})", segment, (i, j))
