"""Knot obstacles from points, CSV and PD codes; paths to and from numpy/CSV; networkx."""

from __future__ import annotations

import json
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import fpgroups as fg
from fpgroups.errors import MissingExtraError
from topo.errors import GeometryError
from topo.interop import (link_from_pd, link_from_points, load_path, polygons_from_pd,
                          read_polygons_csv, save_path)


@pytest.fixture(scope="module")
def knots(shared_data):
    d = shared_data / "knots"
    return {n: json.loads((d / f"{n}.json").read_text())["components"]
            for n in ("3_1", "4_1", "hopf")}, \
        json.loads((d / "invariants.json").read_text())["curves"]


@pytest.mark.parametrize("name", ["3_1", "4_1", "hopf"])
def test_points_and_csv_give_the_tabulated_invariants(name, knots, tmp_path):
    curves, ref = knots
    comps = curves[name]
    K = link_from_points(comps)
    expect = ref[name]
    assert len(fg.abelian_invariants(K.presentation)) == expect["n_components"]
    if expect["n_components"] == 1:
        assert str(fg.alexander_polynomial(K.presentation)) == expect["alexander_polynomial"]
    c = fg.count_homomorphisms(K.presentation, "S3")
    assert c.homs == expect["homomorphisms"]["S3"]["homs"]
    # the same polygons through a CSV file with a component column
    f = tmp_path / f"{name}.csv"
    rows = ["component,x,y,z"] + [f"{i},{x!r},{y!r},{z!r}" for i, comp in enumerate(comps)
                                  for x, y, z in comp]
    f.write_text("\n".join(rows) + "\n")
    assert [np.allclose(a, b) for a, b in zip(read_polygons_csv(f), comps, strict=True)] == \
        [True] * len(comps)
    assert link_from_points(f).presentation == K.presentation


def test_repeated_first_vertex_is_dropped(knots):
    comp = np.array(knots[0]["3_1"][0])
    closed = np.vstack([comp, comp[:1]])
    assert link_from_points(closed).presentation == link_from_points(comp).presentation


def test_bad_points_and_csv(tmp_path):
    with pytest.raises(GeometryError, match=r"shape \(4, 2\)"):
        link_from_points(np.zeros((4, 2)))
    with pytest.raises(GeometryError, match="3 or more"):
        link_from_points([np.zeros((2, 3))])
    f = tmp_path / "bad.csv"
    f.write_text("x,y\n0,1\n")
    with pytest.raises(GeometryError, match="missing z"):
        read_polygons_csv(f)
    f.write_text("x,y,z\n0,1,2\n0,one,2\n")
    with pytest.raises(GeometryError, match="row 3, column y"):
        read_polygons_csv(f)


def test_pd_without_spherogram_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "spherogram", None)   # import now fails
    with pytest.raises(MissingExtraError, match=r"fpgroups\[knots\]") as e:
        polygons_from_pd([(1, 5, 2, 4), (3, 1, 4, 6), (5, 3, 6, 2)])
    assert e.value.extra == "knots" and isinstance(e.value, ImportError)


def _linking_number(A, B) -> float:
    """Half the signed crossings of two polygons in the z-projection (over = larger z)."""
    total = 0.0
    for a0, a1 in zip(A, np.roll(A, -1, axis=0), strict=True):
        for b0, b1 in zip(B, np.roll(B, -1, axis=0), strict=True):
            r, s, q = (a1 - a0)[:2], (b1 - b0)[:2], (b0 - a0)[:2]
            den = r[0] * s[1] - r[1] * s[0]
            if abs(den) < 1e-12:
                continue
            t, u = (q[0] * s[1] - q[1] * s[0]) / den, (q[0] * r[1] - q[1] * r[0]) / den
            if 0 <= t < 1 and 0 <= u < 1:
                over_a = a0[2] + t * (a1 - a0)[2] > b0[2] + u * (b1 - b0)[2]
                o, d = (r, s) if over_a else (s, r)
                total += np.sign(o[0] * d[1] - o[1] * d[0])
    return total / 2


@pytest.mark.parametrize("name", ["3_1", "4_1", "5_2"])
def test_pd_knots_match_the_tables(name, knots):
    spherogram = pytest.importorskip("spherogram", reason="the knots extra is optional")
    ref = knots[1][name]
    K = link_from_pd(spherogram.Link(name).PD_code())
    assert str(fg.alexander_polynomial(K.presentation)) == ref["alexander_polynomial"]
    for G in ("S3", "S4"):
        assert fg.count_homomorphisms(K.presentation, G).homs == ref["homomorphisms"][G]["homs"]


@pytest.mark.parametrize("name", ["L2a1", "L4a1"])
def test_pd_links_keep_spherogram_linking_numbers(name):
    spherogram = pytest.importorskip("spherogram", reason="the knots extra is optional")
    for L in (spherogram.Link(name), spherogram.Link(name).mirror()):
        A, B = polygons_from_pd(str(L.PD_code()))       # the text form too
        assert _linking_number(A, B) == L.linking_number()
    K = link_from_pd(spherogram.Link(name).PD_code())
    assert fg.abelian_invariants(K.presentation) == (0, 0)


def test_bad_pd_code():
    pytest.importorskip("spherogram", reason="the knots extra is optional")
    with pytest.raises(GeometryError, match="not a PD code"):
        polygons_from_pd("X[1, 2")
    with pytest.raises(GeometryError):
        polygons_from_pd([(1, 2, 3)])


@settings(max_examples=40, deadline=None)
@given(pts=st.tuples(st.integers(1, 6), st.sampled_from([(2,), (3,), (3, 2), (2, 2)])).flatmap(
    lambda s: arrays(float, (s[0],) + s[1], elements=st.floats(-1e6, 1e6))),
       suffix=st.sampled_from([".csv", ".npy", ".txt"]))
def test_path_round_trip(pts, suffix, tmp_path_factory):
    f = tmp_path_factory.mktemp("p") / f"path{suffix}"
    save_path(pts, f)
    back = load_path(f)
    assert back.shape == pts.shape and np.array_equal(back, pts)


def test_planned_path_round_trips_with_its_word(tmp_path):
    from planning import scenarios
    sc = scenarios.planar()
    p = sc.run(k=2)[1]
    f = save_path(p, tmp_path / "p.csv")
    assert f.read_text().splitlines()[0] == "x,y"
    assert sc.space.word(load_path(f)) == p.word


def test_robot_paths_round_trip_and_bad_headers(tmp_path):
    pts = np.arange(24, dtype=float).reshape(4, 3, 2)
    f = save_path(pts, tmp_path / "r.csv")
    assert f.read_text().splitlines()[0] == "x1,y1,x2,y2,x3,y3"
    assert np.array_equal(load_path(f), pts)
    g = tmp_path / "bad.csv"
    g.write_text("a,b\n1,2\n")
    with pytest.raises(GeometryError, match="header"):
        load_path(g)
    with pytest.raises(GeometryError, match="shape"):
        save_path(np.zeros(3), tmp_path / "x.csv")


def test_networkx_graphs_in_and_out_give_the_same_classes():
    from planning import grid_graph, homotopy_classes
    from planning.graphs import Graph
    from topo import PlanarSpace
    space = PlanarSpace(disks=[((5.0, 5.0), 1.5)])
    G = grid_graph((11, 11), connectivity=8, space=space)
    H = Graph.from_networkx(G.to_networkx())
    a = homotopy_classes(G, [0, 0], [10, 10], space, k=3)
    b = homotopy_classes(H, [0, 0], [10, 10], space, k=3)
    assert [(p.cost, p.word) for p in a] == [(p.cost, p.word) for p in b]
