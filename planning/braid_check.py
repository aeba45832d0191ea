"""A cross-check of robot homotopy classes by braids, independent of the word problem.

Two motions of N point robots in the plane with the same ends are homotopic iff the
loop ``a`` followed by ``b`` reversed is contractible in the ordered configuration
space, whose fundamental group is the pure braid group P_N, a subgroup of B_N. The braid
of that loop is read from the motion itself (:func:`topo.coordination.braids.motion_braid`:
x-order swaps, signed by which robot is lower) and decided exactly by Artin's faithful action
of B_N on the free group F_N (:func:`fpgroups.braids.braid_is_trivial`). Nothing here uses
the surfaces U_{m,p/sigma}, the words of the paths, the presentation or a rewriting
system: it is a proof of distinctness (or sameness) independent of the Knuth-Bendix
certificate that :mod:`planning.classes` relies on.

Grid motions are not in general position (robots share x-coordinates, several swaps
happen at one instant), so every robot is first moved by a small constant offset,
different per robot: a straight-line homotopy, since the offsets are smaller than half
the closest approach of any two robots along the loop (computed exactly per segment).

Examples
--------
>>> import numpy as np
>>> a = np.array([[[0., 0.], [2., 0.]], [[0., 1.], [2., -1.]], [[2., 1.], [0., -1.]],
...               [[2., 0.], [0., 0.]]])      # robots 1, 2 trade places, 1 passing above
>>> b = np.array([[[0., 0.], [2., 0.]], [[0., -1.], [2., 1.]], [[2., -1.], [0., 1.]],
...               [[2., 0.], [0., 0.]]])      # the same, 1 passing below
>>> same_class_by_braids(a, a), same_class_by_braids(a, b)
(True, False)
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fpgroups.braids import braid_is_trivial
from topo.coordination.braids import motion_braid
from topo.errors import GeometryError

from ._checks import finite_array
from .errors import InvalidPathError, PlanningError

__all__ = ["loop_braid", "same_class_by_braids", "braid_distinct_pairs"]

#: offset directions per robot (distinct slopes, so no two robots stay tied)
_DIRECTIONS = np.array([[0.7071, 0.3162], [0.1961, 0.9806], [-0.5547, 0.8320],
                        [0.9578, -0.2873], [-0.3714, -0.9285], [0.8944, 0.4472],
                        [-0.9487, 0.3162], [0.2425, -0.9701]])


def loop_braid(a, b, attempts: int = 8) -> list[int]:
    """Return the braid word of motion ``a`` followed by motion ``b`` reversed.

    Parameters
    ----------
    a, b : arrays (T, N, 2)
        Joint polylines with the same first and the same last configuration.

    Raises
    ------
    InvalidPathError
        If the motions are not two (T, N, 2) arrays of finite numbers, their ends differ,
        robots collide, or there are more robots than supported.
    PlanningError
        If no offset puts the loop in general position within ``attempts`` tries.
    """
    a, b = finite_array(a, "a", InvalidPathError), finite_array(b, "b", InvalidPathError)
    if a.ndim != 3 or a.shape[1:] != b.shape[1:] or a.shape[2] != 2:
        raise InvalidPathError(f"expected two (T, N, 2) robot motions, got {a.shape} and "
                               f"{b.shape}", (a.shape, b.shape))
    if not (np.array_equal(a[0], b[0]) and np.array_equal(a[-1], b[-1])):
        raise InvalidPathError("the two motions must have the same first and last "
                               "configurations")
    loop = np.concatenate([a, b[::-1][1:]])
    n = loop.shape[1]
    if n > len(_DIRECTIONS):
        raise InvalidPathError(f"at most {len(_DIRECTIONS)} robots are supported, got {n}", n)
    gap = _closest_approach(loop)
    if not gap > 0:
        raise InvalidPathError("two robots collide along the loop", float(gap))
    for attempt in range(attempts):
        # offsets below gap / 2 keep every robot pair apart at every instant
        scale = 0.3 * gap * (0.61803 ** attempt) / n
        shift = scale * (np.arange(1, n + 1)[:, None] * _DIRECTIONS[:n])
        try:
            return motion_braid(loop + shift)
        except GeometryError:
            continue
    raise PlanningError("could not put the loop in general position", attempts)


def same_class_by_braids(a, b) -> bool:
    """Decide by braids whether motions ``a`` and ``b`` (same ends) are homotopic."""
    return braid_is_trivial(loop_braid(a, b), np.asarray(a).shape[1])


def braid_distinct_pairs(motions: Sequence) -> list[tuple[int, int]]:
    """Return the pairs ``(j, i)``, j < i, of motions that braids prove homotopic.

    The list is empty when all motions are pairwise distinct.

    Examples
    --------
    >>> import numpy as np
    >>> m = np.array([[[0., 0.], [3., 0.]], [[1., 1.], [3., 0.]]])
    >>> braid_distinct_pairs([m, m])
    [(0, 1)]
    """
    same = []
    for i in range(len(motions)):
        for j in range(i):
            if same_class_by_braids(motions[j], motions[i]):
                same.append((j, i))
    return same


def _closest_approach(loop: np.ndarray) -> float:
    """Least distance between two robots over a polyline moving at constant speed."""
    best = np.inf
    n = loop.shape[1]
    a, b = loop[:-1], loop[1:]
    for i in range(n):
        for j in range(i + 1, n):
            r0 = a[:, i] - a[:, j]
            dr = (b[:, i] - b[:, j]) - r0
            den = (dr * dr).sum(1)
            t = np.clip(-(r0 * dr).sum(1) / np.where(den > 0, den, 1.0), 0.0, 1.0)
            d = np.sqrt(((r0 + t[:, None] * dr) ** 2).sum(1))
            best = min(best, float(d.min()) if d.size else np.inf)
    return best
