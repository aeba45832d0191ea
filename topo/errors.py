"""Exceptions raised by topo.

All derive from :class:`TopoError`, itself a :class:`fpgroups.errors.FPGroupsError`, so
callers can catch one root type. The leaves are named for the outcome and carry the
offending index or obstacle as attributes::

    TopoError
    ├── GeometryError (ValueError)          bad geometry: catch this for any of the below
    │   ├── InvalidObstacleError            obstacles that cannot be built as given
    │   ├── InvalidPathError                a path or points of the wrong shape or position
    │   └── IrregularProjectionError        a link diagram that is not regular
    ├── ObstacleCollisionError (ValueError) a path enters an obstacle
    │   └── RobotCollisionError             two robots of a joint path meet
    ├── NotALinkError (TypeError)           a link-only operation on a spatial graph
    ├── UnknownCatalogueEntryError (KeyError)
    └── DerivationMismatchError             two independent derivations disagree (a bug)

A missing optional dependency raises :class:`fpgroups.errors.MissingExtraError`.

Examples
--------
>>> from topo import PlanarSpace
>>> from topo.errors import ObstacleCollisionError
>>> space = PlanarSpace(disks=[((0.0, 0.0), 1.0)])
>>> try:
...     space.word([[-2.0, 0.0], [2.0, 0.0]])
... except ObstacleCollisionError as e:
...     print(e.segment, e.obstacle)
0 0
"""

from __future__ import annotations

import numpy as np

from fpgroups.errors import FPGroupsError
from fpgroups.errors import InvalidArgumentError as _FPInvalidArgumentError

__all__ = ["TopoError", "GeometryError", "InvalidObstacleError", "InvalidPathError",
           "IrregularProjectionError", "ObstacleCollisionError", "RobotCollisionError",
           "NotALinkError", "UnknownCatalogueEntryError", "DerivationMismatchError",
           "InvalidArgumentError"]


class TopoError(FPGroupsError):
    """Root of every exception raised by topo."""


class GeometryError(TopoError, ValueError):
    """Obstacles, rays, surfaces or paths were given in an invalid shape or position."""


class InvalidObstacleError(GeometryError):
    """Obstacles cannot be built as given.

    Malformed polygons, disks, tori, slabs, link components, graph edges or files and PD
    codes describing them; obstacles that meet; a representative point, ray or projection
    direction, or tube radius that does not fit them; a robot count below 2.
    """


class InvalidPathError(GeometryError):
    """A path, point or segment array that an operation cannot use.

    It has the wrong shape or non-finite coordinates, or is not in the general position
    the operation needs.
    """


class IrregularProjectionError(GeometryError):
    """The diagram in this projection direction is not regular.

    Attributes
    ----------
    direction : numpy.ndarray or None
        The viewing direction that was rejected.
    reason : str
        Why (names the segments involved, 0-based global segment indices).
    """

    def __init__(self, reason: str, direction=None):
        super().__init__(f"irregular projection: {reason}")
        self.reason = reason
        self.direction = None if direction is None else np.array(direction, dtype=float)


class ObstacleCollisionError(TopoError, ValueError):
    """A path enters an obstacle.

    Attributes
    ----------
    segment : int
        0-based index of the first offending segment (segment k joins vertices k, k+1).
    obstacle : int or tuple of int
        0-based obstacle index (for robots: the colliding pair ``(i, j)``, 1-based).
    """

    def __init__(self, message: str, segment: int, obstacle):
        super().__init__(message)
        self.segment = segment
        self.obstacle = obstacle


class RobotCollisionError(ObstacleCollisionError):
    """Two robots of a joint path coincide (the coordination space's obstacles)."""


class NotALinkError(TopoError, TypeError):
    """An operation defined for link complements was asked of a spatial-graph complement."""


class UnknownCatalogueEntryError(TopoError, KeyError):
    """A name that :mod:`topo.knot_catalogue` does not have.

    Attributes
    ----------
    name : str
    known : tuple of str
        The names it has.
    what : str
        What was looked up ("catalogue entry", "spatial graph").
    """

    def __init__(self, name: str, known=(), what: str = "catalogue entry"):
        self.name = name
        self.known = tuple(known)
        self.what = what
        super().__init__(f"unknown {what} {name!r}; known: {', '.join(self.known)}")

    def __str__(self) -> str:   # KeyError would quote the message
        return str(self.args[0])


class DerivationMismatchError(TopoError):
    """Two independent derivations of the same object disagree.

    The objects derived twice: the crossing relator (from the planar map and from the
    path-word code), a vertex loop that should be freely trivial, a generator loop's word.
    A mismatch is a convention or geometry bug, worth reporting.
    """


class InvalidArgumentError(TopoError, _FPInvalidArgumentError):
    """A non-geometric argument of a topo call (a budget, a count) is unusable.

    Also an :class:`fpgroups.InvalidArgumentError`, so either may be caught; the message
    names the argument.
    """
