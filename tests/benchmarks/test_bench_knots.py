"""Benchmarks for topo.knots: diagram construction and vectorized edge labels.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_knots.py --benchmark-enable -q
"""

import numpy as np
import pytest

import fpgroups as fg
from topo import knot_catalogue as kc
from topo.knots import LinkComplement


def _grid_edges(n):
    g = np.linspace(-4.5, 4.5, n)
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    P = np.c_[X.ravel(), Y.ravel(), Z.ravel()]
    idx = np.arange(n ** 3).reshape(n, n, n)
    E = [np.c_[idx[:n - a, :n - b, :n - c].ravel(), idx[a:, b:, c:].ravel()]
         for a, b, c in ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
    E = np.concatenate(E)
    return P[E[:, 0]], P[E[:, 1]]


def test_bench_build_resampled_trefoil(benchmark):
    polys = kc.trefoil(n=10000, sigma=0.0)
    K = benchmark(LinkComplement.from_polygons, polys)
    assert str(fg.alexander_polynomial(K.presentation)) == "t**2 - t + 1"


def test_bench_build_torus_3_8(benchmark):
    polys = kc.torus_knot(3, 8, n=487)
    K = benchmark(LinkComplement.from_polygons, polys)
    assert K.diagram.n_crossings == 16 and fg.abelian_invariants(K.presentation) == (0,)


@pytest.mark.parametrize("n", [30])
def test_bench_segment_words_grid(benchmark, n):
    """n=100 (3e6 edges) by hand: set n=100 here; n=30 keeps the CI run cheap."""
    K = LinkComplement.from_polygons(kc.trefoil(), radius=0.3)
    s, e = _grid_edges(n)
    off, let = benchmark(K.segment_words, s, e)
    assert len(off) == len(s) + 1 and len(let) > 0
    # a column of vertical edges through the central region spells u^-1 once in total
    col = np.flatnonzero(np.abs(s[:, 0] - e[:, 0]) + np.abs(s[:, 1] - e[:, 1]) == 0)
    assert np.all(np.diff(off)[col] <= 1)


def test_bench_indexed_grid_queries(benchmark):
    """segment_words_indexed + free_segments_indexed on a 30^3 grid's undirected edges."""
    from planning import grid_graph
    K = LinkComplement.from_polygons(kc.trefoil(), radius=0.3)
    G = grid_graph((30,) * 3, connectivity=26, origin=-4.5, spacing=9 / 29)
    t, h = G.tails(), G.indices
    t, h = t[t < h], h[t < h]

    def run():
        return K.segment_words_indexed(G.positions, t, h), \
            K.free_segments_indexed(G.positions, t, h)

    (off, let), ok = benchmark(run)
    o2, l2 = K.segment_words(G.positions[t], G.positions[h])
    assert np.array_equal(off, o2) and np.array_equal(let, l2)
    assert np.array_equal(ok, K.free_segments(G.positions[t], G.positions[h]))


def test_bench_free_segments_grid(benchmark):
    K = LinkComplement.from_polygons(kc.trefoil(), radius=0.3)
    s, e = _grid_edges(30)
    ok = benchmark(K.free_segments, s, e)
    assert 0.9 < ok.mean() < 1.0


# -- the paper's 3-D scenarios: build and search timed separately, scipy's Dijkstra floor --
import os  # noqa: E402
import time  # noqa: E402

FULL = os.environ.get("KNOTS_BENCH_FULL") == "1"
_RES = {"trefoil": (100, 16), "hopf": (100, 16), "torus-knot": (40, 16)}


@pytest.mark.parametrize("name", ["trefoil", "hopf", "torus-knot"])
def test_bench_knot_scenario(benchmark, name):
    """Full paper grids (100^3, 100^3, 40^3) with KNOTS_BENCH_FULL=1; 16^3 otherwise.

    Run: KNOTS_BENCH_FULL=1 .venv/bin/python -m pytest tests/benchmarks/test_bench_knots.py
         -k scenario --benchmark-enable -q -s
    """
    from scipy.sparse.csgraph import dijkstra

    from planning import scenarios
    res = _RES[name][0 if FULL else 1]
    make = {"trefoil": scenarios.trefoil, "hopf": scenarios.hopf,
            "torus-knot": scenarios.torus_knot_genus2}[name]
    t0 = time.perf_counter()
    sc = make(resolution=res)
    build = time.perf_counter() - t0
    t1 = time.perf_counter()
    paths = benchmark.pedantic(sc.run, rounds=1, iterations=1)
    search = time.perf_counter() - t1
    G = sc.graph
    s, g = G.nearest(sc.start), G.nearest(sc.goal)
    t2 = time.perf_counter()
    dist = dijkstra(G.to_scipy(), indices=s)
    floor = time.perf_counter() - t2
    print(f"\n{name} {res}^3: {G.n_vertices} vertices, {G.n_arcs} arcs; build {build:.2f} s, "
          f"search ({len(paths)} classes) {search:.2f} s, total {build + search:.2f} s; "
          f"scipy dijkstra {floor:.2f} s; search/dijkstra {search / floor:.1f}x")
    benchmark.extra_info.update(build=build, search=search, dijkstra=floor)
    assert len(paths) == sc.k
    costs = [p.cost for p in paths]
    assert all(b >= a - 1e-9 for a, b in zip(costs, costs[1:], strict=False))
    assert costs[0] >= dist[g] - 1e-9
    assert len({p.normal_form for p in paths}) == sc.k
