"""Obstacles and paths in and out: knots from a PD code or 3-D points, paths to numpy/CSV.

- :func:`link_from_points`: a :class:`~topo.LinkComplement` from closed 3-D polygons
  given as arrays, nested lists, or a CSV file with columns ``x, y, z`` and an optional
  ``component``.
- :func:`polygons_from_pd` / :func:`link_from_pd`: a knot or link from a planar-diagram
  (PD) code, as SnapPy and spherogram write it (``[(1, 5, 2, 4), (3, 1, 4, 6), (5, 3, 6, 2)]``
  or a ``spherogram.Link``). The diagram is drawn on a grid by spherogram's orthogonal
  embedding (the optional ``knots`` extra); each strand is lifted to height ``+h`` where it
  passes over a crossing and ``-h`` where it passes under, so the z-projection of the
  polygons is that diagram.
- :func:`save_path` / :func:`load_path`: one path (``(T, d)`` or ``(T, N, 2)`` points, or
  anything with ``.points`` such as a planning ``HomotopyPath``) to and from ``.csv``,
  ``.npy`` or ``.txt`` files.

Examples
--------
>>> import numpy as np
>>> from topo.interop import link_from_points
>>> t = 2 * np.pi * np.arange(96) / 96
>>> trefoil = np.c_[np.sin(t) + 2 * np.sin(2 * t), np.cos(t) - 2 * np.cos(2 * t), -np.sin(3 * t)]
>>> K = link_from_points(trefoil + 0.01 * np.random.default_rng(0).normal(size=trefoil.shape))
>>> import fpgroups as fg
>>> fg.alexander_polynomial(K.presentation)
t**2 - t + 1
"""

from __future__ import annotations

import ast
import csv
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from fpgroups.errors import MissingExtraError

from .errors import InvalidObstacleError, InvalidPathError
from .knots.complement import LinkComplement

__all__ = ["link_from_points", "link_from_pd", "polygons_from_pd", "read_polygons_csv",
           "save_path", "load_path"]

PathLike = str | Path


def link_from_points(points: PathLike | np.ndarray | Sequence, **options):
    """Build the complement of closed 3-D polygons given as points (arrays or a CSV file).

    Parameters
    ----------
    points : array (n, 3), sequence of arrays, or a path to a CSV file
        One closed polygon per component (closing edge implied; a repeated first vertex
        at the end is dropped). A CSV file is read by :func:`read_polygons_csv`.
    **options
        Passed to :meth:`LinkComplement.from_polygons` (``radius``, ``projection``...).

    Returns
    -------
    LinkComplement

    Raises
    ------
    InvalidObstacleError
        Points that are not (n, 3) with n >= 3 per component, or non-finite values.
    """
    if isinstance(points, (str, Path)):
        components = read_polygons_csv(points)
    else:
        arr = points if isinstance(points, np.ndarray) else None
        if arr is not None and arr.ndim == 2:
            components = [arr]
        else:
            components = list(points)
    return LinkComplement.from_polygons([_closed_polygon(c, i)
                                         for i, c in enumerate(components)], **options)


def read_polygons_csv(source: PathLike | io.TextIOBase) -> list[np.ndarray]:
    """Read closed polygons from CSV: columns ``x, y, z`` and optionally ``component``.

    Rows of one component are consecutive vertices; without a ``component`` column the
    file holds one polygon. A header row is required.

    Raises
    ------
    InvalidObstacleError
        Missing columns (the message names them) or a value that is not a number (row
        and column named).
    """
    text = Path(source).read_text() if isinstance(source, (str, Path)) else source.read()
    rows = list(csv.DictReader(io.StringIO(text)))
    header = [h.strip().lower() for h in (csv.DictReader(io.StringIO(text)).fieldnames or [])]
    missing = [c for c in ("x", "y", "z") if c not in header]
    if missing:
        raise InvalidObstacleError(
            f"polygon CSV needs columns x, y, z (missing {', '.join(missing)}; found "
            f"{', '.join(header) or 'no header'})")
    groups: dict[str, list] = {}
    for n, row in enumerate(rows, start=2):
        row = {k.strip().lower(): v for k, v in row.items() if k is not None}
        try:
            xyz = [float(row[c]) for c in ("x", "y", "z")]
        except (TypeError, ValueError):
            bad = next(c for c in ("x", "y", "z") if not _is_float(row.get(c)))
            raise InvalidObstacleError(f"polygon CSV row {n}, column {bad}: {row.get(bad)!r} "
                                       "is not a number") from None
        groups.setdefault(str(row.get("component", "0")).strip(), []).append(xyz)
    return [np.array(v) for v in groups.values()]


def polygons_from_pd(pd: Any, height: float = 0.3, size: float = 8.0) -> list[np.ndarray]:
    """Build closed 3-D polygons whose z-projection is the diagram of a PD code.

    Parameters
    ----------
    pd : sequence of 4-tuples, str, or spherogram.Link
        The PD code (KnotTheory/SnapPy convention, as accepted by ``spherogram.Link``),
        its text, or a Link.
    height : float
        Height of over- and under-passes, in grid units of the drawing.
    size : float
        The polygons are scaled to fit a box of this width, centred at the origin.

    Returns
    -------
    list of ndarray (n_k, 3)
        One polygon per component.

    Raises
    ------
    MissingExtraError
        If spherogram (the ``knots`` extra) is not installed.
    InvalidObstacleError
        If the code is not a PD code spherogram accepts.
    """
    try:
        import spherogram
        from spherogram.links.orthogonal import OrthogonalLinkDiagram
    except ImportError:
        raise MissingExtraError("topo.interop.polygons_from_pd (a knot from a PD code)",
                                "spherogram", "knots") from None
    if isinstance(pd, str):
        try:
            pd = ast.literal_eval(pd.strip())
        except (ValueError, SyntaxError):
            raise InvalidObstacleError(f"not a PD code: {pd!r} (write it like "
                                       "[(1, 5, 2, 4), (3, 1, 4, 6), (5, 3, 6, 2)])") from None
    try:
        link = pd if isinstance(pd, spherogram.Link) else spherogram.Link(
            [tuple(int(i) for i in c) for c in pd])
    except Exception as e:  # spherogram raises bare exceptions on malformed codes
        raise InvalidObstacleError(f"spherogram rejects the PD code {pd!r}: {e}") from None
    if len(link.crossings) == 0:
        raise InvalidObstacleError("the PD code has no crossings (use link_from_points for an "
                                   "unknot or unlink)")
    positions, arrows, crossings = OrthogonalLinkDiagram(link).plink_data()
    return _lift(np.array(positions, float), arrows, crossings, height, size)


def link_from_pd(pd: Any, height: float = 0.3, size: float = 8.0, **options):
    """Build the complement of the knot or link of a PD code (see :func:`polygons_from_pd`).

    Raises
    ------
    MissingExtraError
        If spherogram (the ``knots`` extra) is not installed.
    """
    return LinkComplement.from_polygons(polygons_from_pd(pd, height, size), **options)


def save_path(path: Any, file: PathLike) -> Path:
    """Write one path's points to ``.csv`` (with a header), ``.npy`` or ``.txt``.

    ``(T, d)`` points get columns ``x, y[, z]``; joint robot paths ``(T, N, 2)`` get
    ``x1, y1, x2, y2, ...``. ``path`` may be an array or have ``.points``.

    Examples
    --------
    >>> import tempfile, os
    >>> f = os.path.join(tempfile.mkdtemp(), "p.csv")
    >>> _ = save_path([[0, 0], [1, 0.5]], f)
    >>> load_path(f).tolist()
    [[0.0, 0.0], [1.0, 0.5]]
    """
    pts = np.asarray(getattr(path, "points", path), dtype=float)
    if pts.ndim not in (2, 3) or pts.shape[0] < 1:
        raise InvalidPathError(f"a path is (T, d) or (T, N, 2) points, got shape {pts.shape}")
    file = Path(file)
    if file.suffix == ".npy":
        np.save(file, pts)
        return file
    flat = pts.reshape(len(pts), -1)
    if pts.ndim == 3:
        header = [f"{c}{i + 1}" for i in range(pts.shape[1]) for c in "xy"[:pts.shape[2]]]
    else:
        header = list("xyz"[:pts.shape[1]]) if pts.shape[1] <= 3 else \
            [f"c{i + 1}" for i in range(pts.shape[1])]
    delimiter = "," if file.suffix == ".csv" else " "
    np.savetxt(file, flat, delimiter=delimiter, header=delimiter.join(header), comments="",
               fmt="%.17g")
    return file


def load_path(file: PathLike) -> np.ndarray:
    """Read a path written by :func:`save_path` (or any CSV/text with such a header).

    Raises
    ------
    InvalidPathError
        If the file has no rows or a header that is neither ``x, y[, z]`` nor
        ``x1, y1, x2, y2, ...``.
    """
    file = Path(file)
    if file.suffix == ".npy":
        return np.load(file)
    delimiter = "," if file.suffix == ".csv" else None
    with open(file) as fh:
        header = fh.readline().replace(",", " ").split()
    data = np.atleast_2d(np.loadtxt(file, delimiter=delimiter, skiprows=1, dtype=float))
    if data.size == 0:
        raise InvalidPathError(f"{file}: no points")
    if header and header[0] == "x1":
        if len(header) % 2:
            raise InvalidPathError(f"{file}: robot columns come in x, y pairs, got {header}")
        return data.reshape(len(data), len(header) // 2, 2)
    if not header or header[0] not in ("x", "c1") or len(header) != data.shape[1]:
        raise InvalidPathError(f"{file}: header {header} does not match {data.shape[1]} columns")
    return data


# -- helpers --------------------------------------------------------------------------
def _is_float(v) -> bool:
    try:
        float(v)
        return True
    except (TypeError, ValueError):
        return False


def _closed_polygon(c, i: int) -> np.ndarray:
    a = np.asarray(c, dtype=float)
    if a.ndim != 2 or a.shape[1] != 3:
        raise InvalidObstacleError(f"component {i}: a polygon is (n, 3) points, got shape "
                                   f"{a.shape}")
    if len(a) > 1 and np.allclose(a[0], a[-1]):
        a = a[:-1]
    if len(a) < 3:
        raise InvalidObstacleError(f"component {i}: a closed polygon needs 3 or more vertices, got "
                                   f"{len(a)}")
    if not np.isfinite(a).all():
        raise InvalidObstacleError(f"component {i}: points must be finite")
    return a


def _lift(pos: np.ndarray, arrows, crossings, height: float, size: float) -> list:
    # plink's positions are used as they are (x right, y up; over = larger z): with this,
    # linking numbers of the polygons equal spherogram's (tests/topo/test_interop_topo.py)
    step = np.diff(np.unique(pos[:, 0]))
    unit = float(step.min()) if step.size else 1.0
    over: dict[int, list] = {}
    for c in crossings:
        a_over, a_under = int(c[0]), int(c[1])
        p = _intersection(pos, arrows[a_over], arrows[a_under])
        over.setdefault(a_over, []).append((p, +1.0))
        over.setdefault(a_under, []).append((p, -1.0))
    nxt = {a[0]: (i, a[1]) for i, a in enumerate(arrows)}
    seen, components = set(), []
    for start in range(len(arrows)):
        if start in seen:
            continue
        pts, i = [], start
        while i not in seen:
            seen.add(i)
            u, v = arrows[i]
            pts.append([*pos[u], 0.0])
            passes = sorted(over.get(i, []),
                            key=lambda q: np.linalg.norm(q[0] - pos[u]))
            pts.extend([*p, s * height * unit] for p, s in passes)
            i = nxt[v][0]
        components.append(np.array(pts))
    allpts = np.vstack(components)
    centre = (allpts.max(0) + allpts.min(0)) / 2
    centre[2] = 0.0
    scale = size / float(np.ptp(allpts[:, :2], axis=0).max() or 1.0)
    return [(c - centre) * scale for c in components]


def _intersection(pos, a, b) -> np.ndarray:
    p, r = pos[a[0]], pos[a[1]] - pos[a[0]]
    q, s = pos[b[0]], pos[b[1]] - pos[b[0]]
    denom = r[0] * s[1] - r[1] * s[0]
    if abs(denom) < 1e-12:
        raise InvalidObstacleError("spherogram's drawing has parallel strands at a crossing")
    t = ((q - p)[0] * s[1] - (q - p)[1] * s[0]) / denom
    return p + t * r
