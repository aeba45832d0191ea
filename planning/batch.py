"""Many planning queries at once, on local processes or a Dask cluster.

A :class:`Query` names a map (a scenario name such as ``"planar"``, or any picklable
zero-argument callable returning a :class:`~planning.scenarios.Scenario`), a start, a goal
and ``k``. :func:`plan_many` sends the queries through :func:`fpgroups.batch.run_batch`
(local processes by default, any ``concurrent.futures`` executor, or a
``dask.distributed.Client``). Each worker builds a map once and keeps it, with its arc
labels and its word-problem solver, for every later query on the same map, so a batch of
queries on one map pays the set-up once per worker, not once per query.

Examples
--------
>>> from planning.batch import Query, plan_many
>>> qs = [Query([4, 4], [96, 96], k=2), Query([4, 96], [96, 4], k=2)]
>>> [[round(p.cost) for p in paths] for paths in plan_many(qs, processes=1)]
[[145, 147], [149, 151]]
"""

from __future__ import annotations

import argparse
import json
import pickle
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np

import fpgroups as fg
from fpgroups.batch import open_executor, run_batch

from . import scenarios as _scenarios
from .errors import InvalidQueryError
from .graphs import Graph
from .labels import LabelledGraph
from .search import homotopy_classes

__all__ = ["Query", "plan_many", "random_queries", "warm", "add_batch_parser",
           "run_batch_command"]


@dataclass(frozen=True)
class Query:
    """One planning request: ``k`` classes from ``start`` to ``goal`` on ``scenario``.

    Attributes
    ----------
    start, goal : array_like or int
        Points, ``(N, 2)`` for N robots, or vertex ids: exactly what
        :func:`planning.homotopy_classes` accepts (points are snapped to the nearest
        vertex after the same checks: finite, in the free space, near a free vertex).
    k : int
    scenario : str or callable
        A name from :data:`planning.scenarios.SCENARIOS`, or a picklable zero-argument
        callable returning a Scenario (its graph and space are used, not its start/goal).
    """

    start: Any
    goal: Any
    k: int = 5
    scenario: str | Callable[[], Any] = "planar"


def plan_many(queries: Sequence[Query], *, executor: Any = None,
              processes: int | None = None, progress: bool | None = None,
              **options) -> list:
    """Answer every query; the k cheapest classes of each, in input order.

    Parameters
    ----------
    queries : sequence of Query
    executor, processes, progress
        As in :func:`fpgroups.batch.run_batch` (``executor`` may be a Dask Client).
    **options
        Passed to :func:`planning.homotopy_classes` (``heuristic``, ``max_cost``...).

    Returns
    -------
    list of list of HomotopyPath
        ``[homotopy_classes(graph, q.start, q.goal, space, k=q.k, **options) for q in
        queries]`` on each query's scenario: the same classes, or the same error.

    Raises
    ------
    InvalidQueryError
        For an unknown scenario name or a query that is not a Query.
    PlanningError
        The error :func:`planning.homotopy_classes` raises for a query (the first
        failing query's, as :func:`fpgroups.batch.run_batch` re-raises it).
    """
    queries = list(queries)
    for q in queries:
        if not isinstance(q, Query):
            raise InvalidQueryError(f"plan_many needs Query objects, got {type(q).__name__}",
                                    q)
        if isinstance(q.scenario, str) and q.scenario not in _scenarios.SCENARIOS:
            raise InvalidQueryError(f"unknown scenario {q.scenario!r} (choose from "
                                    f"{', '.join(_scenarios.SCENARIOS)})", q.scenario)
    return run_batch(partial(_answer, options=options), queries, executor=executor,
                     processes=processes, progress=progress, desc="queries")


def random_queries(scenario: str, n: int, k: int = 5, seed: int = 0) -> list[Query]:
    """``n`` queries between random free vertices of a scenario's graph (seeded).

    Raises
    ------
    InvalidQueryError
        For an unknown scenario or one whose graph is a joint (several robots) graph.

    Examples
    --------
    >>> len(random_queries("planar", 3, k=2))
    3
    """
    sc = _built(scenario)[0]
    graph = sc.graph
    rng = np.random.default_rng(seed)
    if not isinstance(graph, Graph):
        raise InvalidQueryError(f"random_queries needs a single-robot graph; {scenario!r} "
                                f"has {type(graph).__name__}", scenario)
    picks = rng.choice(graph.n_vertices, size=(n, 2), replace=True)
    pts = graph.points(picks.ravel()).reshape(n, 2, -1)
    return [Query(a, b, k, scenario) for a, b in pts]


def warm(scenario: str | Callable[[], Any]) -> None:
    """Build a map (graph, arc labels, solver) in this process's cache, ahead of queries.

    With Dask, ``client.run(warm, "planar")`` builds it once on every worker.
    """
    _built(scenario)


def add_batch_parser(sub) -> None:
    """Add the ``hplan batch`` subcommand (used by :mod:`planning.cli`)."""
    p = sub.add_parser(
        "batch", help="answer many random start/goal queries on one map, in parallel",
        description="Answer many seeded random start/goal queries on one scenario's map "
        "(k classes each), on local processes or a Dask cluster; each worker builds the "
        "map once.",
        epilog="example: hplan batch planar --queries 32 --k 5 --processes 2\n"
               "         hplan batch planar --queries 32 --dask-workers 2 --json"
               "   (needs fpgroups[batch])\n"
               "         hplan batch tori --scheduler tcp://host:8786",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", choices=[n for n in _scenarios.SCENARIOS if n != "robots3"])
    p.add_argument("--queries", type=int, default=16, help="number of queries (default 16)")
    p.add_argument("--k", type=int, default=5, help="classes per query (default 5)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random queries")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--processes", type=int, default=None,
                       help="local worker processes (default: all cores; 1 = no pool)")
    where.add_argument("--dask-workers", type=int, default=None,
                       help="start a Dask LocalCluster with this many workers")
    where.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    p.add_argument("--json", action="store_true", help="print JSON")


def run_batch_command(args) -> int:
    """Run ``hplan batch``; prints one line per query and the timings.

    Raises
    ------
    InvalidQueryError
        If ``--queries`` or ``--k`` is not positive.
    MissingExtraError
        If Dask is asked for and ``distributed`` (the ``batch`` extra) is not installed.
    """
    if args.queries < 1 or args.k < 1:
        raise InvalidQueryError(f"--queries and --k must be positive (got {args.queries}, "
                                f"{args.k})", (args.queries, args.k))
    queries = random_queries(args.scenario, args.queries, k=args.k, seed=args.seed)
    with open_executor(args.processes, args.dask_workers, args.scheduler) as executor:
        t0 = time.perf_counter()
        if executor is not None:       # Dask: build the map once on every worker first
            executor.run(warm, args.scenario)
        t1 = time.perf_counter()
        results = plan_many(queries, executor=executor, processes=args.processes)
        t2 = time.perf_counter()
    rows = [{"start": np.asarray(q.start).tolist(), "goal": np.asarray(q.goal).tolist(),
             "costs": [p.cost for p in r], "words": [p.format() for p in r]}
            for q, r in zip(queries, results, strict=True)]
    if args.json:
        print(json.dumps({"scenario": args.scenario, "setup_seconds": t1 - t0,
                          "query_seconds": t2 - t1, "queries": rows}))
        return 0
    for i, row in enumerate(rows, 1):
        costs = " ".join(f"{c:.2f}" for c in row["costs"])
        print(f"{i:3d}  {np.round(row['start'], 2).tolist()} -> "
              f"{np.round(row['goal'], 2).tolist()}  costs {costs}")
    where = (f"{args.dask_workers} Dask workers" if args.dask_workers else
             f"Dask scheduler {args.scheduler}" if args.scheduler else
             f"{args.processes or 'all'} local process(es)")
    extra = f" (+ {t1 - t0:.2f} s building the map on each worker)" if executor else ""
    print(f"{len(rows)} queries in {t2 - t1:.2f} s on {where}{extra}")
    return 0


# -- worker side ----------------------------------------------------------------------
_CACHE: dict = {}


def _built(scenario):
    key = scenario if isinstance(scenario, str) else pickle.dumps(scenario)
    hit = _CACHE.get(key)
    if hit is None:
        sc = _scenarios.get(scenario) if isinstance(scenario, str) else scenario()
        solver = sc.solver if sc.solver is not None else fg.word_problem(sc.space.presentation)
        hit = _CACHE[key] = (sc, LabelledGraph(sc.graph, sc.space), solver)
    return hit


def _answer(query: Query, options: dict) -> list:
    # start and goal go to homotopy_classes as given: it snaps them itself, after the
    # checks (finite, in the free space, near a free vertex) that snapping first skipped
    sc, lgraph, solver = _built(query.scenario)
    return homotopy_classes(sc.graph, query.start, query.goal, sc.space, k=query.k,
                            solver=solver, lgraph=lgraph, **options)
