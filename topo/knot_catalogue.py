"""A catalogue of polygonal knots and links (closed polygons, closing edge implied).

Each function returns a list of ``(n, 3)`` vertex arrays, one per component, sampled from
a classical parametrization and (by default) perturbed by seeded Gaussian noise of size
``sigma`` so the vertices are in general position. :func:`get` looks them up by name.

Examples
--------
>>> from topo import knot_catalogue as kc
>>> [len(c) for c in kc.get("hopf")]
[64, 64]
>>> sorted(kc.names())[:3]
['borromean', 'figure_eight', 'hopf']
"""

from __future__ import annotations

import numpy as np

from .errors import UnknownCatalogueEntryError

__all__ = ["trefoil", "figure_eight", "torus_knot", "hopf", "borromean", "unlink",
           "whitehead", "theta_graph", "handcuff_graph", "with_loops", "torus_knot_genus2",
           "get", "names", "get_graph", "graph_names"]


#: default of :func:`with_loops`: no graph vertices (read-only, shared by all calls)
_NO_VERTICES = np.zeros((0, 3))
_NO_VERTICES.flags.writeable = False


def _sample(f, n: int, sigma: float, seed: int) -> np.ndarray:
    t = 2 * np.pi * np.arange(n) / n
    v = np.asarray(f(t), dtype=float).T
    if sigma:
        v = v + np.random.default_rng(seed).normal(scale=sigma, size=v.shape)
    return v


def trefoil(n: int = 96, sigma: float = 0.01, seed: int = 0) -> list[np.ndarray]:
    """Return the trefoil ``(sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t)`` (3 crossings)."""
    return [_sample(lambda t: (np.sin(t) + 2 * np.sin(2 * t), np.cos(t) - 2 * np.cos(2 * t),
                               -np.sin(3 * t)), n, sigma, seed)]


def figure_eight(n: int = 120, sigma: float = 0.01, seed: int = 0) -> list[np.ndarray]:
    """Return the figure-eight knot ``((2 + cos 2t) cos 3t, (2 + cos 2t) sin 3t, sin 4t)``."""
    return [_sample(lambda t: ((2 + np.cos(2 * t)) * np.cos(3 * t),
                               (2 + np.cos(2 * t)) * np.sin(3 * t), np.sin(4 * t)),
                    n, sigma, seed)]


def torus_knot(p: int = 2, q: int = 3, n: int | None = None, sigma: float = 0.01,
               seed: int = 0) -> list[np.ndarray]:
    """Return the (p, q) torus knot.

    The curve is ``((3 + 1.2 cos qt) cos pt, (3 + 1.2 cos qt) sin pt, 1.2 sin qt)``; for
    coprime p < q its z-projection has q (p - 1) crossings.
    """
    n = n or 20 * (p + q)
    return [_sample(lambda t: ((3 + 1.2 * np.cos(q * t)) * np.cos(p * t),
                               (3 + 1.2 * np.cos(q * t)) * np.sin(p * t),
                               1.2 * np.sin(q * t)), n, sigma, seed)]


def hopf(n: int = 64, sigma: float = 0.01, seed: int = 0) -> list[np.ndarray]:
    """Two radius-2 circles, the second through the first's centre, tilted 55 degrees."""
    c, s = np.cos(np.radians(55)), np.sin(np.radians(55))
    return [_sample(lambda t: (2 * np.cos(t), 2 * np.sin(t), 0 * t), n, sigma, seed),
            _sample(lambda t: (2 + 2 * np.cos(t), 2 * np.sin(t) * c, 2 * np.sin(t) * s),
                    n, sigma, seed + 1)]


def borromean(n: int = 64, sigma: float = 0.01, seed: int = 0) -> list[np.ndarray]:
    """Three orthogonal ellipses, each seen edge-on along one axis.

    The z-projection is degenerate, so automatic projection must rotate.
    """
    return [_sample(lambda t: (2 * np.cos(t), np.sin(t), 0 * t), n, sigma, seed),
            _sample(lambda t: (0 * t, 2 * np.cos(t), np.sin(t)), n, sigma, seed + 1),
            _sample(lambda t: (np.sin(t), 0 * t, 2 * np.cos(t)), n, sigma, seed + 2)]


def unlink(k: int = 2, n: int = 64, sigma: float = 0.01, seed: int = 0) -> list[np.ndarray]:
    """``k`` unlinked circles in parallel planes with overlapping projections."""
    return [_sample(lambda t, j=j: (2 * np.cos(t) + 1.5 * j, 2 * np.sin(t), 0 * t + 1.5 * j),
                    n, sigma, seed + j) for j in range(k)]


def whitehead(n: int = 96, sigma: float = 0.005, seed: int = 0) -> list[np.ndarray]:
    """Return the Whitehead link (5 crossings, alternating, linking number 0).

    A figure-eight curve (one self-crossing) whose lobes are clasped by an ellipse passing
    alternately over and under; Alexander polynomial ``(t - 1)^3`` with both meridians
    sent to t.
    """
    return [_sample(lambda t: (np.cos(t), np.sin(2 * t) / 2, 0.15 * np.sin(t)),
                    n, sigma, seed),
            _sample(lambda t: (0.85 * np.cos(t), 0.28 * np.sin(t),
                               0.6 * np.tanh(4 * np.sin(2 * t))), n, sigma, seed + 1)]


def theta_graph(n: int = 24, sigma: float = 0.01, seed: int = 0, center=(0.0, 0.0, 0.0),
                size: float = 2.0):
    """Return an unknotted theta graph (the skeleton of a genus-2 handlebody).

    Two vertices joined by three arcs in (almost) the plane z = 0. Returns
    ``(vertices, edges)``.
    """
    c = np.asarray(center, dtype=float)
    V = c + size * np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    rng = np.random.default_rng(seed)
    s = np.pi * (np.arange(1, n) / n)
    up = np.c_[-np.cos(s), np.sin(s), 0.05 * np.sin(2 * s)]
    down = np.c_[-np.cos(s), -np.sin(s), 0.05 * np.sin(3 * s)]
    mid = np.c_[-np.cos(s), 0.1 * np.sin(2 * s), 0.05 * np.sin(s)]
    taper = np.sin(s)[:, None]  # no noise at the vertices: no accidental crossings there
    edges = [(0, 1, c + size * w + taper * rng.normal(scale=sigma, size=w.shape))
             for w in (up, mid, down)]
    return V, edges


def handcuff_graph(n: int = 24, sigma: float = 0.01, seed: int = 0):
    """Two loops joined by an edge (the other genus-2 skeleton), in (almost) a plane.

    Returns ``(vertices, edges)``.
    """
    V = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    rng = np.random.default_rng(seed)
    s = 2 * np.pi * np.arange(1, n) / n
    left = np.c_[-2 + np.cos(s), np.sin(s), 0.05 * np.sin(s)]
    right = np.c_[2 - np.cos(s), -np.sin(s), 0.05 * np.sin(2 * s)]
    bridge = np.array([[0.0, 0.05, 0.02]])
    noise = lambda w: w + rng.normal(scale=sigma, size=w.shape)  # noqa: E731
    return V, [(0, 0, noise(left)), (0, 1, bridge), (1, 1, noise(right))]


def with_loops(polygons, vertices=_NO_VERTICES, edges=()):
    """Return the spatial graph ``(vertices, edges)`` with closed polygons added to it.

    Each polygon becomes a loop edge at its first vertex, so a link and a graph can form
    one obstacle.
    """
    V = [np.asarray(vertices, dtype=float).reshape(-1, 3)]
    E = list(edges)
    n = len(V[0])
    for poly in polygons:
        poly = np.asarray(poly, dtype=float)
        V.append(poly[:1])
        E.append((n, n, poly[1:]))
        n += 1
    return np.concatenate(V), E


def torus_knot_genus2(scale: float = 0.75, n: int = 487, sigma: float = 0.01, seed: int = 0):
    """Return the paper's Figure 7(c) obstacle as ``(vertices, edges)``.

    The (3,8) torus knot threading one hole of an unknotted genus-2 handlebody (a theta
    graph in the plane y = 0 whose first hole surrounds the torus' tube; the knot passes
    through it 3 times).
    """
    c, a = 3 * scale, 1.8 * scale            # the hole: a circle around the tube at (c, 0)
    t = np.linspace(0, np.pi, 25)[1:-1]
    rng = np.random.default_rng(seed + 7)
    taper = np.sin(t)[:, None]

    def arc(x, z):
        w = np.c_[x, 0 * t, z]
        return w + taper * rng.normal(scale=sigma, size=w.shape)
    V = np.array([[c, 0.0, a], [c, 0.0, -a]])
    E = [(0, 1, arc(c - a * np.sin(t), a * np.cos(t))),
         (0, 1, arc(c + a * np.sin(t), a * np.cos(t))),
         (0, 1, arc(c - 2 * a * np.sin(t), a * np.cos(t)))]
    knot = [k * scale for k in torus_knot(3, 8, n=n, sigma=sigma, seed=seed)]
    return with_loops(knot, V, E)


_GRAPHS = {"theta": theta_graph, "handcuff": handcuff_graph,
           "torus_knot_genus2": torus_knot_genus2}


_CATALOGUE = {
    "trefoil": trefoil, "figure_eight": figure_eight, "hopf": hopf,
    "borromean": borromean, "unlink2": unlink, "whitehead": whitehead,
    "torus_2_5": lambda: torus_knot(2, 5), "torus_3_4": lambda: torus_knot(3, 4),
    "torus_3_8": lambda: torus_knot(3, 8, n=487),
}


def names() -> list[str]:
    """Names accepted by :func:`get`."""
    return list(_CATALOGUE)


def get(name: str) -> list[np.ndarray]:
    """Return the polygons of a catalogue entry.

    Raises
    ------
    UnknownCatalogueEntryError
        For an unknown name (a KeyError; the message lists the known ones).
    """
    if name not in _CATALOGUE:
        raise UnknownCatalogueEntryError(name, names())
    return _CATALOGUE[name]()


def graph_names() -> list[str]:
    """Names accepted by :func:`get_graph`."""
    return list(_GRAPHS)


def get_graph(name: str):
    """Return the ``(vertices, edges)`` of a catalogue spatial graph.

    Raises
    ------
    UnknownCatalogueEntryError
        For an unknown name (a KeyError; the message lists the known ones).

    Examples
    --------
    >>> V, E = get_graph("theta")
    >>> V.shape, len(E)
    ((2, 3), 3)
    """
    if name not in _GRAPHS:
        raise UnknownCatalogueEntryError(name, graph_names(), "spatial graph")
    return _GRAPHS[name]()
