"""Figures: obstacles, rays or surfaces, and the k paths in distinct colours (matplotlib).

:func:`plot_paths` draws planar scenes (obstacles, rays) and 3-D scenes (solid tori,
their spanning disks) with each path in its own colour and its word in the legend;
:func:`plot_robots` draws snapshots of joint robot paths as in the paper's Figure 6
(one row per class, robots' traces up to each snapshot time). Needs the ``plot`` extra
(matplotlib): without it every figure function raises :class:`fpgroups.MissingExtraError`
naming it.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from planning import scenarios
>>> from planning.plot import plot_paths
>>> sc = scenarios.planar()
>>> fig = plot_paths(sc.space, sc.run(k=2), title="planar")
>>> len(fig.axes[0].lines) >= 2
True
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from fpgroups.errors import MissingExtraError

from .shortening import shorten

if TYPE_CHECKING:
    from topo.space import Space

__all__ = ["plot_paths", "plot_robots", "save", "plot_knot_scene", "save_knot_figure"]


def _plt():
    """``matplotlib.pyplot``, imported on first use (an optional dependency)."""
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        raise MissingExtraError("planning.plot (figures)", "matplotlib", "plot") from None
    return plt


def plot_paths(space: Space, paths: Sequence, *, ax=None, title: str | None = None,
               graph=None, start=None, goal=None, shortened: Sequence | None = None):
    """Draw the space's obstacles and the paths (2-D or 3-D, chosen from the points).

    Parameters
    ----------
    space : Space
        Its ``obstacles`` (disks, polygons, solid tori), ``rays`` and ``components``
        are drawn where it has them; anything else is skipped.
    paths : sequence of HomotopyPath
    shortened : sequence of HomotopyPath, optional
        Drawn dashed over the graph paths (same colours).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    MissingExtraError
        If matplotlib (the ``plot`` extra) is not installed.
    """
    plt = _plt()
    dim = np.asarray(paths[0].points).shape[-1] if paths else 2
    if ax is None:
        fig = plt.figure(figsize=(7, 6))
        ax = fig.add_subplot(111, projection="3d" if dim == 3 else None)
    fig = ax.figure
    if dim == 3:
        _draw_space_3d(ax, space)
    else:
        _draw_obstacles_2d(ax, space)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, p in enumerate(paths):
        c = colours[i % len(colours)]
        pts = np.asarray(p.points)
        label = f"{i + 1}: cost {p.cost:.2f}, {p.format() or '1'}"
        # paths often share stretches: earlier ones are drawn wider, so a later path
        # lying on top of an earlier one leaves it visible as a border
        width = 1.6 + 2.4 * (len(paths) - 1 - i) / max(len(paths) - 1, 1)
        ax.plot(*pts.T, color=c, lw=width, label=label, solid_capstyle="round")
        if shortened is not None and i < len(shortened):
            ax.plot(*np.asarray(shortened[i].points).T, color=c, lw=1.2, ls="--")
    if paths:
        first = np.asarray(paths[0].points)
        ax.plot(*first[0][:, None], "ko", ms=6)
        ax.plot(*first[-1][:, None], "k*", ms=10)
    if dim == 2:
        _draw_rays_2d(ax, space)
        ax.set_aspect("equal")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
    if title:
        ax.set_title(title)
    return fig


def _draw_obstacles_2d(ax, space) -> None:
    from matplotlib.patches import Circle, Polygon as MPolygon
    for ob in getattr(space, "obstacles", ()):
        if hasattr(ob, "radius"):
            ax.add_patch(Circle(ob.center, ob.radius, color="0.6", zorder=1))
        elif hasattr(ob, "vertices"):
            ax.add_patch(MPolygon(np.asarray(ob.vertices), closed=True, color="0.6", zorder=1))


def _draw_rays_2d(ax, space) -> None:
    rays = getattr(space, "rays", ())
    if rays:
        ax.autoscale_view()
        xlim, ylim = ax.get_xlim(), ax.get_ylim()
        span = 2.0 * (abs(xlim[1] - xlim[0]) + abs(ylim[1] - ylim[0]))
        for i, r in enumerate(rays):
            o, d = np.asarray(r.origin), np.asarray(r.direction)
            end = o + span * d / np.linalg.norm(d)
            ax.plot([o[0], end[0]], [o[1], end[1]], color="tab:red", lw=0.8, alpha=0.6,
                    zorder=1)
            ax.annotate(f"u{i + 1}", o, color="tab:red", fontsize=8)
        ax.set_xlim(xlim), ax.set_ylim(ylim)


def _draw_space_3d(ax, space) -> None:
    # knot and link complements (topo.knots.LinkComplement): the closed polygons
    for comp in getattr(space, "components", ()):
        loop = np.vstack([comp, comp[:1]])
        ax.plot(*loop.T, color="0.35", lw=4, alpha=0.55, solid_capstyle="round")
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 40), np.linspace(0, 2 * np.pi, 16))
    for i, ob in enumerate(getattr(space, "obstacles", ())):
        if not hasattr(ob, "major"):
            continue
        c, a = np.asarray(ob.center, float), np.asarray(ob.axis, float)
        a = a / np.linalg.norm(a)
        e1 = np.cross(a, [1.0, 0, 0] if abs(a[0]) < 0.9 else [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(a, e1)
        ring = ob.major + ob.minor * np.cos(v)
        pts = (c[:, None, None] + ring * (np.cos(u) * e1[:, None, None]
                                          + np.sin(u) * e2[:, None, None])
               + ob.minor * np.sin(v) * a[:, None, None])
        ax.plot_wireframe(*pts, color="0.5", lw=0.3, alpha=0.5)
        disk = c[:, None] + (ob.major - ob.minor) * (np.cos(u[0]) * e1[:, None]
                                                     + np.sin(u[0]) * e2[:, None])
        ax.plot(*disk, color="tab:red", lw=0.8)
        ax.text(*c, f"u{i + 1}", color="tab:red")


def plot_robots(paths: Sequence, *, snapshots: int = 5, grid: tuple | None = None,
                presentation=None):
    """Plot Figure 6: one row per class, ``snapshots`` panels per row.

    Each panel shows each robot's trace up to that time (circles: robots now; squares:
    their goals).

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = _plt()
    rows = len(paths)
    fig, axes = plt.subplots(rows, snapshots, figsize=(2.2 * snapshots, 2.3 * rows),
                             squeeze=False)
    colours = ["tab:red", "tab:blue", "tab:green", "tab:orange", "tab:purple"]
    for r, p in enumerate(paths):
        pts = np.asarray(p.points)                       # (T, N, 2)
        T, N = pts.shape[0], pts.shape[1]
        times = np.linspace(0, T - 1, snapshots).round().astype(int)
        lo, hi = pts.reshape(-1, 2).min(0) - 0.5, pts.reshape(-1, 2).max(0) + 0.5
        if grid is not None:
            lo, hi = np.array([-0.5, -0.5]), np.array(grid, float) - 0.5
        for s, t in enumerate(times):
            ax = axes[r, s]
            for i in range(N):
                col = colours[i % len(colours)]
                ax.plot(pts[:t + 1, i, 0], pts[:t + 1, i, 1], color=col, lw=1.5)
                ax.plot(*pts[t, i], "o", color=col, ms=7)
                ax.plot(*pts[-1, i], "s", color=col, ms=4, alpha=0.4)
                ax.annotate(str(i + 1), pts[t, i], ha="center", va="center", fontsize=6,
                            color="white")
            ax.set_xlim(lo[0], hi[0]), ax.set_ylim(lo[1], hi[1])
            ax.set_aspect("equal"), ax.set_xticks([]), ax.set_yticks([])
            if s == 0:
                ax.set_ylabel(f"cost {p.cost:g}\n{p.format() or '1'}", fontsize=7)
    fig.tight_layout()
    return fig


def save(fig, path: str) -> str:
    """Write a figure (format from the file name) and close it."""
    fig.savefig(path, dpi=120, bbox_inches="tight")
    _plt().close(fig)
    return path


def plot_knot_scene(space, paths: Sequence, *, shortened: Sequence | None = None,
                    title: str | None = None, view=(28, -62)):
    """Plot a 3-D figure of a link or spatial-graph complement.

    It shows the obstacle as a shaded tube of the space's radius, the graph paths (thin)
    and their shortened versions (thick).

    Parameters
    ----------
    space : topo.knots.LinkComplement
    paths : sequence of HomotopyPath
    shortened : sequence of HomotopyPath, optional
    view : (elevation, azimuth) in degrees

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = _plt()
    fig = plt.figure(figsize=(8, 7))
    ax = fig.add_subplot(111, projection="3d")
    closed = getattr(space, "graph", None) is None
    for comp in space.components:
        line = np.vstack([comp, comp[:1]]) if closed else np.asarray(comp)
        X, Y, Z = _tube_mesh(line, space.radius)
        ax.plot_surface(X, Y, Z, color="0.55", alpha=0.45, linewidth=0, shade=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, p in enumerate(paths):
        c = colours[i % len(colours)]
        label = f"{i + 1}: cost {p.cost:.2f}, {p.format() or '1'}"
        thin = shortened is not None and i < len(shortened)
        ax.plot(*np.asarray(p.points).T, color=c, lw=0.8 if thin else 2.0,
                alpha=0.6 if thin else 1.0, label=label)
        if thin:
            ax.plot(*np.asarray(shortened[i].points).T, color=c, lw=2.2)
    if paths:
        pts = np.asarray(paths[0].points)
        ax.scatter(*pts[0], color="k", s=30)
        ax.scatter(*pts[-1], color="k", marker="*", s=80)
    ax.view_init(*view)
    allpts = np.vstack([np.asarray(c) for c in space.components] +
                       [np.asarray(p.points) for p in paths])
    ax.set_box_aspect(tuple(np.maximum(np.ptp(allpts, axis=0), 1e-9)))
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=7)
    if title:
        ax.set_title(title)
    return fig


def save_knot_figure(scenario, path: str, *, k: int | None = None,
                     shorten_paths: bool = True) -> str:
    """Run a knot scenario (``planning.scenarios.trefoil()`` ...) and save its 3-D figure.

    Returns the file name. The title gives the grid, the number of classes and the time.

    Raises
    ------
    MissingExtraError
        If matplotlib (the ``plot`` extra) is not installed (checked before the search).
    """
    _plt()
    t0 = time.perf_counter()
    paths = scenario.run(k=k)
    elapsed = time.perf_counter() - t0
    short = [shorten(p, scenario.space, solver=scenario.solver) for p in paths] \
        if shorten_paths else None
    G = scenario.graph
    title = (f"{scenario.description}\n{G.n_vertices} vertices, {len(paths)} classes, "
             f"search {elapsed:.1f} s")
    return save(plot_knot_scene(scenario.space, paths, shortened=short, title=title), path)


def _tube_mesh(line: np.ndarray, radius: float, n: int = 12):
    """Surface arrays of a tube of ``radius`` around a polyline (parallel-transport rings)."""
    line = np.asarray(line, dtype=float)
    tang = np.gradient(line, axis=0)
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    normal = np.cross(tang[0], [0.3, 0.5, 0.8])
    normal /= np.linalg.norm(normal)
    rings = []
    ang = np.linspace(0, 2 * np.pi, n + 1)
    for t in tang:
        normal = normal - np.dot(normal, t) * t
        normal /= np.linalg.norm(normal)
        b = np.cross(t, normal)
        rings.append(np.cos(ang)[:, None] * normal + np.sin(ang)[:, None] * b)
    pts = line[:, None, :] + radius * np.array(rings)
    return pts[..., 0], pts[..., 1], pts[..., 2]
