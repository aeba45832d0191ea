"""Braids of robot motions, and the homomorphism from the coordination space to the braids.

:func:`motion_braid` reads a generic joint motion of N robots as a braid word: project
to the x-axis; whenever the robots at positions k and k+1 (counted from the left) swap,
write ``+k`` if the one moving right is the lower one (smaller y), else ``-k``. It shares
no code with :mod:`topo.coordination.space`. The braid algebra (Artin's faithful action,
:func:`fpgroups.braids.braid_is_trivial`) is group theory and lives in
:mod:`fpgroups.braids`.

For each generator ``u = u_{m,p/sigma}`` :func:`generator_loop` builds a closed joint
motion based at ``BASE`` (robot i at ``(i, -i)``) whose word is exactly ``u``: robots
rearrange in x while every lower-index robot is above every higher-index one (no
surface is crossed), robot m passes under robot p with the robots of ``sigma`` on the
prescribed sides, then everything is undone with m above p. Its braid
(:func:`motion_braid`, computed without the surfaces) is the image of ``u``.

Examples
--------
>>> from topo import CoordinationSpace
>>> from topo.coordination.braids import braid_images
>>> braid_images(CoordinationSpace(3))["u12"]
[1, 1]
"""

from __future__ import annotations

import numpy as np

import fpgroups as fg
from fpgroups import Word

from ..errors import DerivationMismatchError, InvalidPathError

__all__ = ["motion_braid", "base_point", "generator_loop", "braid_images", "braid_of_word",
           "pure_braid_isomorphism"]


def motion_braid(path) -> list[int]:
    """Return the braid word of a joint polyline (T, N, 2) in general position.

    Raises
    ------
    InvalidPathError
        If the path is not a finite (T, N, 2) array, two swaps happen at the same instant
        on one segment, or robots share an x-coordinate at a vertex (not general position).

    Examples
    --------
    >>> motion_braid([[[0, 0], [1, 1]], [[2, 0], [1, 1]]])   # lower robot passes right
    [1]
    """
    p = np.asarray(path, float)
    if p.ndim != 3 or p.shape[2] != 2 or len(p) == 0 or not np.isfinite(p).all():
        raise InvalidPathError(f"a joint path must be a finite (T, N, 2) array, got shape "
                               f"{p.shape}")
    n = p.shape[1]
    order = list(np.argsort(p[0, :, 0], kind="stable"))
    if len(set(p[0, :, 0])) < n:
        raise InvalidPathError("robots share an x-coordinate at the first vertex")
    out = []
    for s in range(len(p) - 1):
        a, b = p[s], p[s + 1]
        events = []
        for i in range(n):
            for j in range(i + 1, n):
                d0 = a[i, 0] - a[j, 0]
                d1 = b[i, 0] - b[j, 0]
                if d1 == 0:
                    raise InvalidPathError(f"robots {i + 1}, {j + 1} share x at vertex {s + 1}")
                if (d0 > 0) != (d1 > 0):
                    events.append((d0 / (d0 - d1), i, j))
        events.sort()
        for e in range(1, len(events)):
            if events[e][0] == events[e - 1][0]:
                raise InvalidPathError(f"two swaps at one instant on segment {s}")
        for t, i, j in events:
            pi, pj = order.index(i), order.index(j)
            if abs(pi - pj) != 1:
                raise InvalidPathError(f"non-adjacent swap on segment {s}")
            k = min(pi, pj)
            left, right = order[k], order[k + 1]
            y = a[:, 1] + t * (b[:, 1] - a[:, 1])
            out.append(k + 1 if y[left] < y[right] else -(k + 1))
            order[k], order[k + 1] = right, left
    return out


def base_point(n: int) -> np.ndarray:
    """Robot i at ``(i, -i)``: ascending in x, lower index higher up."""
    return np.array([[float(i), -float(i)] for i in range(1, n + 1)])


def generator_loop(space, g: int) -> np.ndarray:
    """Return a closed joint path (T, N, 2) from the base point whose word is generator ``g``."""
    n = space.n_robots
    m, p, sigma = space.pieces[g - 1]
    base = base_point(n)
    target = base.copy()
    jitter = 1e-3 * np.sqrt(np.arange(1, n + 1))        # general position for motion_braid
    target[:, 0] = 100.0 + np.arange(1, n + 1) + jitter
    target[m - 1, 0] = 0.0 + jitter[m - 1]
    target[p - 1, 0] = 0.5 + jitter[p - 1]
    for k, s in zip(range(m + 1, p), sigma, strict=True):
        target[k - 1, 0] = (1.5 + 0.01 * k if s == "+" else -1.0 - 0.01 * k) + jitter[k - 1]
    low = target.copy()
    low[m - 1, 1], low[p - 1, 1] = 0.0, 1.0
    passed = low.copy()
    passed[m - 1, 0] = 1.0 + jitter[m - 1]
    high = passed.copy()
    high[m - 1, 1] = 2.0
    back = high.copy()
    back[m - 1, 0] = target[m - 1, 0]
    path = [base, target, low, passed, high, back, target, base]
    return np.array(path)


def braid_images(space) -> dict[str, list[int]]:
    """Map each generator name to the braid word of its generator loop.

    Raises
    ------
    DerivationMismatchError
        If a generator loop's word is not its generator.
    """
    out = {}
    for g, name in enumerate(space.generator_names, start=1):
        loop = generator_loop(space, g)
        w = space.word(loop)
        if w != Word([g]):   # the construction and the surfaces must agree
            raise DerivationMismatchError(f"generator loop for {name} has word {w}")
        out[name] = motion_braid(loop)
    return out


def braid_of_word(images: dict[str, list[int]], names, w: Word) -> list[int]:
    """Return the braid word of a group word under the generator images."""
    out: list[int] = []
    for x in w:
        b = images[names[abs(x) - 1]]
        out.extend(b if x > 0 else [-y for y in reversed(b)])
    return out


def pure_braid_isomorphism(space):
    """Return the isomorphism to Artin's P_N presentation (``fpgroups.examples.pure_braid_group``).

    Forward: each piece is eliminated through the type-1b relators,
    ``u_{m,p/sigma} = t_mn u_{m,p/sigma'} t_mn^-1`` where n is the first '+' of sigma,
    sigma' turns it into '-', and ``t_ij`` is the all-minus piece ``u_{i,j/-...-}``;
    then ``t_ij -> A_ij``. Backward: ``A_ij -> t_ij``. Under the braid map,
    ``t_ij`` is exactly Artin's ``A_ij``. Call ``.verify()`` on the result to prove it
    (N = 3, 4: every check proven by free reduction, Knuth-Bendix and Garside's normal
    form; N = 5: the geometric side needs the explicit proofs of
    :func:`topo.coordination.proofs.proven_pure_braid_isomorphism`, which proves every
    check for N = 3, 4, 5).

    Examples
    --------
    >>> from topo import CoordinationSpace
    >>> iso = pure_braid_isomorphism(CoordinationSpace(3))
    >>> iso.forward.format()
    'u12 -> A12, u13+ -> A12 A13 A12^-1, u13- -> A13, u23 -> A23'
    """
    n = space.n_robots
    target = fg.examples.pure_braid_group(n)
    sep = "" if n < 10 else "_"
    index = {p: g + 1 for g, p in enumerate(space.pieces)}

    def artin(i, j):
        return target.word(f"A{i}{sep}{j}")

    def eliminate(m, p, sigma):
        if "+" not in sigma:
            return artin(m, p)
        k = sigma.index("+")
        t = artin(m, m + 1 + k)
        return t * eliminate(m, p, sigma[:k] + ("-",) + sigma[k + 1:]) * t.inverse()

    forward = fg.Homomorphism(space.presentation, target,
                              [eliminate(*piece) for piece in space.pieces])
    pairs = [(i, j) for i in range(1, n + 1) for j in range(i + 1, n + 1)]
    backward = fg.Homomorphism(target, space.presentation,
                               [Word([index[(i, j, ("-",) * (j - i - 1))]]) for i, j in pairs])
    return fg.Isomorphism(forward, backward)
