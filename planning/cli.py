"""Command line: ``python -m planning demo|batch ...`` (console script ``hplan``).

``demo SCENARIO`` prints the classes found (cost, word) and, with ``--plot out.png``,
writes the figure; ``--shorten`` also shortens the planar and 3-D paths within their
classes. ``batch SCENARIO`` answers many random start/goal queries on one map, on local
processes or a Dask cluster (:mod:`planning.batch`). ``--json`` prints machine-readable
results; a progress bar is shown on long runs when stderr is a terminal; bad input ends
with one line on stderr and exit code 2 (:func:`fpgroups.cli.run_command`, shared with
the ``fpgroups`` command line).

Examples
--------
>>> from planning.cli import main
>>> main(["demo", "planar", "--k", "2"])  # doctest: +ELLIPSIS
planar: Figure 4...
  1  cost 145.000  u2^-1 u1^-1 u4^-1 u5^-1
  2  cost 147.000  ...
0
"""

from __future__ import annotations

import argparse
import json
import os
import time
from collections.abc import Sequence

from fpgroups._progress import progress_bar
from fpgroups.cli import run_command
from fpgroups.errors import MissingExtraError

from . import plot, scenarios
from .batch import add_batch_parser, run_batch_command
from .errors import InvalidQueryError
from .shortening import shorten

__all__ = ["main", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    """Build the ``hplan`` / ``python -m planning`` argument parser."""
    parser = argparse.ArgumentParser(
        prog="hplan", description="Optimal paths in distinct homotopy classes "
        "(Bhattacharya & Ghrist): the paper's experiments.",
        epilog="examples:\n  hplan demo planar --plot planar.png\n"
               "  hplan demo robots3 --json\n  hplan batch planar --queries 16 --processes 2\n"
               "every COMMAND has --help with an example and --json for scripts",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    demo = sub.add_parser("demo", help="run one of the paper's scenarios",
                          description="Run one of the paper's scenarios: the k cheapest "
                          "paths in distinct homotopy classes, with their words.",
                          epilog="example: python -m planning demo planar --k 5 --plot out.png"
                          "\n         python -m planning demo tori --shorten --json",
                          formatter_class=argparse.RawDescriptionHelpFormatter)
    demo.add_argument("scenario", nargs="?", default="planar", choices=list(scenarios.SCENARIOS))
    demo.add_argument("--k", type=int, default=None, help="number of classes")
    demo.add_argument("--dijkstra", action="store_true", help="plain Dijkstra, no heuristic")
    demo.add_argument("--shorten", action="store_true",
                      help="shorten the paths within their classes (not for robots)")
    demo.add_argument("--plot", metavar="FILE", help="write a figure (png, pdf, svg)")
    demo.add_argument("--json", action="store_true", help="print JSON")
    demo.add_argument("--progress", action="store_true",
                      help="print one line per search bucket (a bar is shown on terminals)")
    add_batch_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (2 on a bad request)."""
    args = build_parser().parse_args(argv)
    run = run_batch_command if args.command == "batch" else _demo
    return run_command(run, args, prog="hplan")


def _demo(args) -> int:
    if args.k is not None and args.k < 1:
        raise InvalidQueryError(f"--k must be a positive number of classes, got {args.k}",
                                args.k)
    if args.plot:
        _check_plot_file(args.plot)   # before the search, not after it
    t0 = time.perf_counter()
    sc = scenarios.get(args.scenario)
    t1 = time.perf_counter()
    opts = {"heuristic": None} if args.dijkstra else {}
    bar = None
    if args.progress:
        opts["progress"] = True
    else:
        bar = progress_bar(None, f"{sc.name} search", unit=" buckets")
        if hasattr(bar, "set_postfix_str"):  # a real bar: fed by the kernel's reports
            opts["progress"] = lambda info: (bar.update(1), bar.set_postfix(
                classes=info["classes"], expanded=info["expanded"]))
    try:
        paths = sc.run(k=args.k, **opts)
    finally:
        if bar is not None:
            bar.close()
    t2 = time.perf_counter()
    short = None
    robots = sc.name.startswith("robots")
    if args.shorten and not robots:
        short = [shorten(p, sc.space) for p in paths]
    if args.json:
        print(json.dumps({
            "scenario": sc.name, "build_seconds": t1 - t0, "search_seconds": t2 - t1,
            "classes": [{"cost": p.cost, "word": p.format(), "normal_form":
                         p.format("normal_form"), "distinct": p.distinct,
                         "points": p.points.tolist(),
                         **({"shortened_cost": short[i].cost} if short else {})}
                        for i, p in enumerate(paths)]}))
    else:
        print(f"{sc.name}: {sc.description}")
        for i, p in enumerate(paths):
            extra = f"  shortened {short[i].cost:.3f}" if short else ""
            print(f"  {i + 1}  cost {p.cost:.3f}  {p.format()}{extra}")
    if args.plot:
        if robots:
            side = int(round(len(sc.graph.base.positions) ** 0.5))
            fig = plot.plot_robots(paths, grid=(side, side))
        else:
            fig = plot.plot_paths(sc.space, paths, shortened=short, title=sc.description)
        try:
            plot.save(fig, args.plot)
        except OSError as e:
            raise InvalidQueryError(f"--plot: cannot write {args.plot!r}: "
                                    f"{e.strerror or e}", args.plot) from None
        if not args.json:
            print(f"figure written to {args.plot}")
    return 0


def _check_plot_file(path: str) -> None:
    """Refuse a ``--plot`` file whose folder is missing or whose format matplotlib lacks.

    Raises
    ------
    InvalidQueryError
        Naming the file, for a missing folder, or an extension that is not a format.
    MissingExtraError
        If matplotlib (the ``plot`` extra) is not installed.
    """
    try:
        from matplotlib.backend_bases import FigureCanvasBase
    except ImportError:
        raise MissingExtraError("--plot (figures)", "matplotlib", "plot") from None
    formats = sorted(FigureCanvasBase.get_supported_filetypes())
    folder = os.path.dirname(os.path.abspath(path))
    extension = os.path.splitext(path)[1].lower().lstrip(".")
    if extension not in formats:
        shown = f"extension '.{extension}'" if extension else "no extension"
        raise InvalidQueryError(f"--plot {path!r}: {shown}; use one of "
                                f"{', '.join('.' + f for f in formats)}", path)
    if not os.path.isdir(folder):
        raise InvalidQueryError(f"--plot {path!r}: folder {folder!r} does not exist", path)
