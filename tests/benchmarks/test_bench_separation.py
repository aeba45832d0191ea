"""Benchmarks of separation certificates (issue 14): the figure-eight scene beside the trefoil.

The figure-eight complement has no confluent rewriting system from the front door, so its
classes are told apart by separating quotients; the trefoil's by a confluent system. The
goal: the figure-eight scene within 3x the trefoil scene's time at the same resolution
(40^3, the issue's grid). Both are timed in the same run, build and search apart (the
build includes the front door's ordering search, which spends its whole budget of 2 s on
the figure-eight before falling back to Dehn's algorithm).

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_separation.py
     --benchmark-enable -q -s
"""

from __future__ import annotations

import time
import warnings

import fpgroups as fg
from fpgroups.front_door import clear_cache
from planning import scenarios

RESOLUTION = 40


def _timed(make):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fg.IncompleteSolverWarning)
        t0 = time.perf_counter()
        sc = make(resolution=RESOLUTION)
        build = time.perf_counter() - t0
    t1 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("error")       # no ClassesMayRepeatWarning: all proven distinct
        paths = sc.run()
    return sc, paths, build, time.perf_counter() - t1


def test_bench_figure_eight_scene_beside_the_trefoil(benchmark):
    clear_cache()
    _, trefoil_paths, trefoil_build, trefoil_search = _timed(scenarios.trefoil)
    sc, paths, build, search = benchmark.pedantic(_timed, args=(scenarios.figure_eight,),
                                                  rounds=1, iterations=1)[0:4]
    ratio_search = search / trefoil_search
    ratio_total = (build + search) / (trefoil_build + trefoil_search)
    print(f"\nfigure-eight {RESOLUTION}^3: build {build:.2f} s, search {search:.2f} s "
          f"(solver {sc.solver.method!r}, complete={sc.solver.complete}); trefoil: build "
          f"{trefoil_build:.2f} s, search {trefoil_search:.2f} s; ratio search "
          f"{ratio_search:.2f}x, build+search {ratio_total:.2f}x (goal <= 3x)")
    benchmark.extra_info.update(build=build, search=search, trefoil_build=trefoil_build,
                                trefoil_search=trefoil_search, ratio_search=ratio_search,
                                ratio_total=ratio_total)
    assert len(paths) == 5 and len(trefoil_paths) == 5
    assert all(p.distinct is True for p in paths)
    for i in range(5):
        for j in range(i):
            assert sc.solver.equal(paths[i].word, paths[j].word) is False
