"""The contract every space of topo fulfils, and the base class that implements its common part.

A *space* is a region of R^d (or of the configuration space of robots) minus obstacles,
with a presentation of its fundamental group and the h-signature of paths: surfaces
``U_i`` spanning the obstacles, one generator ``u_i`` per surface, and the word of a
path listing its signed crossings of the surfaces in order (Bhattacharya & Ghrist,
*Path Homotopy Invariants*, sections 2-4). :class:`Space` states that contract as a
:class:`typing.Protocol`; planning is written against it only. :class:`SpaceBase`
holds what the four spaces of topo share: :meth:`SpaceBase.word` (validate, check
collisions, concatenate the segment letters), immutability and pickling.

Examples
--------
>>> from topo import PlanarSpace, Space
>>> space = PlanarSpace(disks=[((0.0, 0.0), 1.0)])
>>> isinstance(space, Space)
True
>>> off, let = space.segment_words([[2, -1], [2, 2]], [[2, 2], [-2, 2]])
>>> off.tolist(), let.tolist()                  # segment k: let[off[k]:off[k + 1]]
([0, 0, 1], [1])
>>> space.word([[2, -1], [2, 2], [-2, 2]])      # the concatenation, freely reduced
Word([1])
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from fpgroups import Presentation, Word

from .errors import InvalidPathError, ObstacleCollisionError

__all__ = ["Space", "SpaceBase"]


@runtime_checkable
class Space(Protocol):
    """What planning (and any user) may rely on in a space of topo.

    Points of the space have a shape ``P``: ``(d,)`` for a region of R^d (``(2,)`` for
    :class:`~topo.PlanarSpace`, ``(3,)`` for :class:`~topo.TorusSpace` and
    :class:`~topo.LinkComplement`), ``(N, 2)`` for the joint configuration of N robots
    (:class:`~topo.CoordinationSpace`). Arrays of m points have shape ``(m, *P)``; a
    path (polyline) with T vertices has shape ``(T, *P)``, T >= 1, segment k joining
    vertices k and k+1. Coordinates are converted to float64 and must be finite.

    Attributes
    ----------
    presentation : fpgroups.Presentation
        The fundamental group: one generator per surface ``U_i`` (letter ``i`` of a
        :class:`fpgroups.Word` is generator ``i``, 1-based; ``-i`` its inverse), and the
        relators the geometry gives (none for the free groups of planar obstacles and
        unlinked tori; one per crossing for a link; the paper's relators for robots).
    obstacles : tuple
        The obstacles: :class:`~topo.planar.Polygon` and :class:`~topo.planar.Disk`
        objects, solid tori and slabs, the closed polygons of a link, or the robot pairs
        ``(i, j)`` whose collisions are the obstacles of a coordination space. The
        ``.obstacle`` of an :class:`~topo.errors.ObstacleCollisionError` is an index into
        this tuple (for robots, the pair itself, as a
        :class:`~topo.errors.RobotCollisionError`).
    """

    @property
    def presentation(self) -> Presentation:
        """The fundamental group, one generator per surface."""
        ...

    @property
    def obstacles(self) -> tuple:
        """The obstacles, indexed as in collision errors."""
        ...

    def segment_words(self, starts, ends) -> tuple[np.ndarray, np.ndarray]:
        """Return the letters of many straight segments at once, in CSR layout.

        Parameters
        ----------
        starts, ends : array_like, shape (m, *P)
            Segment k runs from ``starts[k]`` to ``ends[k]``.

        Returns
        -------
        offsets : ndarray of int64, shape (m + 1,)
            Non-decreasing, ``offsets[0] == 0`` and ``offsets[m] == len(letters)``.
        letters : ndarray of int64, shape (offsets[m],)
            Segment k's signed surface crossings, in order along it, are
            ``letters[offsets[k]:offsets[k + 1]]`` (``+i`` crossing ``U_i`` in its
            positive direction, ``-i`` the other way). Not freely reduced.

        Notes
        -----
        Obstacles are *not* checked here (see :meth:`free_segments`). Degenerate
        crossings follow each space's documented tie rule, so that splitting a segment
        at an interior point concatenates the two letter lists into the original one,
        and reversing a segment reverses and negates its letters.
        """
        ...

    def free_points(self, points) -> np.ndarray:
        """Which points avoid every (closed) obstacle.

        Parameters
        ----------
        points : array_like, shape (m, *P)

        Returns
        -------
        ndarray of bool, shape (m,)
        """
        ...

    def free_segments(self, starts, ends) -> np.ndarray:
        """Which straight segments avoid every (closed) obstacle along their whole length.

        Parameters
        ----------
        starts, ends : array_like, shape (m, *P)

        Returns
        -------
        ndarray of bool, shape (m,)
        """
        ...

    def word(self, path) -> Word:
        """Return the h-signature of a polyline: its signed surface crossings, freely reduced.

        Parameters
        ----------
        path : array_like, shape (T, *P), T >= 1

        Returns
        -------
        fpgroups.Word
            The free reduction of the concatenated :meth:`segment_words` of its
            segments (the empty word for T = 1). Two paths with the same end points
            are homotopic iff their words are equal in :attr:`presentation`.

        Raises
        ------
        ObstacleCollisionError
            If the path meets an obstacle (names the first segment and the obstacle).
        InvalidPathError
            If ``path`` does not have shape ``(T, *P)`` with T >= 1 and finite values.
        """
        ...


class SpaceBase:
    """The shared part of the spaces: :meth:`word`, immutability and pickling.

    A subclass provides ``segment_words``, ``presentation``, ``obstacles`` and either
    ``obstacle_hits(starts, ends)`` (an (m, n_obstacles) boolean array: segment k meets
    closed obstacle i), from which :meth:`free_points`, :meth:`free_segments` and the
    collision check of :meth:`word` follow, or its own versions of those. It sets its
    attributes in ``__init__`` with :meth:`_set` (ordinary assignment raises
    ``AttributeError``), and says how points look and how collisions are reported by
    overriding the hooks :meth:`_path_shape`, :meth:`_first_collision` and
    :meth:`_collision_error` where the defaults do not fit.
    Instances pickle (for process pools and Dask): :meth:`__setstate__` restores slots
    and ``__dict__`` entries past the blocked ``__setattr__``.
    """

    __slots__ = ()
    dim: int

    # -- immutability and pickling -----------------------------------------------------
    def _set(self, name: str, value) -> None:
        """Set an attribute during construction (the only way past ``__setattr__``)."""
        object.__setattr__(self, name, value)

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is immutable: cannot set {name!r}")

    def __delattr__(self, name):
        raise AttributeError(f"{type(self).__name__} is immutable: cannot delete {name!r}")

    def __setstate__(self, state) -> None:
        # pickle's default restore sets slots through __setattr__, which is blocked
        if isinstance(state, tuple) and len(state) == 2:
            dict_state, slot_state = state
        else:
            dict_state, slot_state = state, None
        for mapping in (dict_state, slot_state):
            for name, value in (mapping or {}).items():
                object.__setattr__(self, name, value)

    # -- free space ----------------------------------------------------------------------
    def free_points(self, points) -> np.ndarray:
        """Return True where a point lies outside every closed obstacle.

        See :meth:`Space.free_points`.

        Raises
        ------
        InvalidPathError
            If ``points`` does not have shape ``(m, *P)``.
        """
        p = np.asarray(points, dtype=float)
        if p.ndim != 1 + len(self._path_shape()) or p.shape[1:] != self._path_shape():
            dims = ", ".join(map(str, self._path_shape()))
            raise InvalidPathError(f"points must have shape (m, {dims}), got {p.shape}")
        return ~self.obstacle_hits(p, p).any(axis=1)

    def free_segments(self, starts, ends) -> np.ndarray:
        """Return True where the closed segment avoids every closed obstacle."""
        return ~self.obstacle_hits(starts, ends).any(axis=1)

    # -- path words --------------------------------------------------------------------
    def word(self, path) -> Word:
        """Return the freely reduced word of a polyline (its h-signature).

        See :meth:`Space.word`.

        Raises
        ------
        ObstacleCollisionError
            Names the first segment that meets an obstacle, and the obstacle.
        InvalidPathError
            If ``path`` has the wrong shape or a non-finite coordinate.
        """
        p = _as_path(path, self._path_shape())
        q, r = (p, p) if len(p) == 1 else (p[:-1], p[1:])
        hit = self._first_collision(q, r)
        if hit is not None:
            raise self._collision_error(q, r, *hit, single_point=len(p) == 1)
        if len(p) == 1:
            return Word()
        return Word(self.segment_words(q, r)[1].tolist())

    def _path_shape(self) -> tuple[int, ...]:
        """Return the shape ``P`` of one point (default ``(dim,)``)."""
        return (self.dim,)

    def _first_collision(self, starts: np.ndarray, ends: np.ndarray):
        """``(segment, obstacle)`` of the first segment that meets an obstacle, or None.

        The default reads ``self.obstacle_hits(starts, ends)``, an (m, n_obstacles)
        boolean array; the first segment wins, then the lowest obstacle index.
        """
        hits = self.obstacle_hits(starts, ends)
        if not hits.any():
            return None
        k, i = np.argwhere(hits)[0]
        return int(k), int(i)

    def _collision_error(self, starts: np.ndarray, ends: np.ndarray, segment: int, obstacle,
                         single_point: bool = False) -> ObstacleCollisionError:
        """Return the exception for segment ``segment`` meeting ``obstacle``."""
        if single_point:
            return ObstacleCollisionError(
                f"path vertex 0 ({starts[0].tolist()}) lies in obstacle {obstacle}",
                0, obstacle)
        return ObstacleCollisionError(
            f"segment {segment} ({starts[segment].tolist()} -> {ends[segment].tolist()}) "
            f"enters obstacle {obstacle}", segment, obstacle)


def _as_path(path, shape: tuple[int, ...]) -> np.ndarray:
    """Return ``path`` as a float64 array of shape ``(T, *shape)``, T >= 1.

    Raises
    ------
    InvalidPathError
        For another shape, no point at all, or non-finite coordinates.
    """
    p = np.asarray(path, dtype=float)
    if p.ndim != 1 + len(shape) or p.shape[1:] != tuple(shape) or len(p) == 0:
        dims = ", ".join(map(str, shape))
        raise InvalidPathError(f"a path must be a non-empty (T, {dims}) array, got shape "
                               f"{p.shape}")
    if not np.isfinite(p).all():
        raise InvalidPathError("path coordinates must be finite")
    return p
