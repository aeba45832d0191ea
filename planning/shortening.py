"""Homotopy-preserving curve shortening (the paper's Figure 4(b)).

Greedy string pulling: from the current point, jump to the farthest later point of the
polyline that it sees by a free straight segment whose word equals the word of the part
of the polyline it replaces (so the replaced loop is null-homotopic: its word is trivial
and words are complete invariants). The polyline is then densified and pulled again, so
that corners can slide along obstacles. All candidate segments of a step are tested in
one vectorized call to the space. The result's word is checked against the input's
(through the solver) before it is returned.

Works for planar and 3-D paths (T, d) and for joint robot paths (T, N, 2) alike: only
the space's ``free_segments`` and ``segment_words`` are used.

Examples
--------
>>> import numpy as np
>>> from planning.shortening import shorten, polyline_length
>>> class Empty:  # the plane with nothing in it
...     import fpgroups as fg
...     presentation = fg.Presentation.parse("<u>")
...     def free_segments(self, s, e): return np.ones(len(s), bool)
...     def segment_words(self, s, e): return np.zeros(len(s) + 1, np.int64), np.zeros(0, np.int64)
...     def word(self, p): return self.presentation.word([])
>>> staircase = np.array([[0, 0], [1, 0], [1, 1], [2, 1], [2, 2]], float)
>>> short = shorten(staircase, Empty())
>>> short.tolist(), round(polyline_length(short), 6)
([[0.0, 0.0], [2.0, 2.0]], 2.828427)
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

import fpgroups as fg
from fpgroups import Word
from fpgroups.errors import VerificationError

from ._checks import finite_array, positive_int
from .errors import InvalidPathError
from .search import HomotopyPath

if TYPE_CHECKING:
    from topo.space import Space

__all__ = ["shorten", "polyline_length"]


def polyline_length(points: np.ndarray) -> float:
    """Total length; for joint paths (T, N, d) the sum of the robots' lengths.

    Raises
    ------
    InvalidPathError
        If a coordinate is not finite.
    """
    p = finite_array(points, "points", InvalidPathError)
    if p.shape[0] < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(p, axis=0), axis=-1).sum())


def shorten(path, space: Space, *, solver: fg.Solver | None = None, rounds: int = 4,
            densify: int = 3):
    """Shorten a path within its homotopy class (end points fixed).

    Parameters
    ----------
    path : HomotopyPath or array (T, d) / (T, N, d)
    space : Space
        Its ``free_segments``, ``segment_words`` and ``presentation`` are used.
    solver : fpgroups.Solver, optional
        Compares words (default ``fg.word_problem(space.presentation)``).
    rounds : int
        Pull, densify (``densify`` points per segment), pull again: this many times
        (a positive integer; ``densify`` an integer >= 0).

    Returns
    -------
    HomotopyPath (with ``nodes=()``, the new points and their length as cost) or array

    Raises
    ------
    InvalidPathError
        If the path has no point or a coordinate that is not finite.
    InvalidQueryError
        If ``rounds`` or ``densify`` is not an integer in range.
    VerificationError
        If the shortened path's word is not equal to the original's (never expected).
    """
    is_path = isinstance(path, HomotopyPath)
    pts = np.array(finite_array(path.points if is_path else path, "path", InvalidPathError))
    if pts.ndim < 2 or pts.shape[0] < 1:
        raise InvalidPathError(f"a path needs at least one point, got shape {pts.shape}",
                               pts.shape)
    rounds = positive_int(rounds, "rounds")
    densify = positive_int(densify, "densify", minimum=0)
    if solver is None:
        solver = fg.word_problem(space.presentation)
    before = _word(space, pts)
    for r in range(rounds):
        pts = _pull(pts, space, solver)
        if r < rounds - 1:
            pts = _densify(pts, densify)
    pts = _pull(pts, space, solver)
    after = _word(space, pts)
    if solver.equal(before, after) is not True:
        raise VerificationError(f"shortening changed the word from {before!r} to {after!r}",
                                "shorten")
    if not is_path:
        return pts
    pts.setflags(write=False)
    return dataclasses.replace(path, nodes=(), points=pts, cost=polyline_length(pts),
                               word=after, normal_form=solver.normal_form(after))


def _word(space: Space, pts) -> Word:
    if pts.shape[0] < 2:
        return Word()
    _, letters = space.segment_words(pts[:-1], pts[1:])
    return Word(np.asarray(letters, dtype=np.int64).tolist())


def _densify(pts: np.ndarray, k: int) -> np.ndarray:
    if pts.shape[0] < 2 or k < 1:
        return pts
    t = (np.arange(k + 1) / (k + 1))[:-1]
    a, b = pts[:-1], pts[1:]
    shape = (-1,) + (1,) * (pts.ndim - 1)
    inner = a[:, None] + t.reshape((1,) + shape) * (b - a)[:, None]
    return np.concatenate([inner.reshape((-1,) + pts.shape[1:]), pts[-1:]])


def _pull(pts: np.ndarray, space: Space, solver) -> np.ndarray:
    """One greedy pass: from each kept point, the farthest valid shortcut."""
    T = pts.shape[0]
    if T < 3:
        return pts
    offsets, letters = space.segment_words(pts[:-1], pts[1:])
    letters = np.asarray(letters, dtype=np.int64).tolist()
    prefix = [Word()]
    for k in range(T - 1):
        prefix.append(prefix[-1] * Word._from_reduced(
            tuple(letters[offsets[k]:offsets[k + 1]])) if offsets[k + 1] > offsets[k]
            else prefix[-1])
    canonical = solver.canonical and solver.complete is True
    nf = [solver.normal_form(w) for w in prefix] if canonical else prefix
    keep = [0]
    i = 0
    while i < T - 1:
        js = np.arange(i + 2, T)
        best = i + 1
        if js.size:
            starts = np.repeat(pts[i:i + 1], js.size, axis=0)
            free = np.asarray(space.free_segments(starts, pts[js]), dtype=bool)
            cand = js[free]
            if cand.size:
                so, sl = space.segment_words(starts[free], pts[cand])
                sl = np.asarray(sl, dtype=np.int64).tolist()
                for idx in range(cand.size - 1, -1, -1):
                    j = int(cand[idx])
                    seg = Word(sl[so[idx]:so[idx + 1]])
                    if canonical:
                        same = solver.normal_form(prefix[i] * seg) == nf[j]
                    else:
                        same = solver.equal(prefix[i] * seg, prefix[j]) is True
                    if same:
                        best = j
                        break
        keep.append(best)
        i = best
    return pts[keep]
