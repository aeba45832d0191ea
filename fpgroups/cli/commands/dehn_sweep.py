"""``fpgroups dehn-sweep``: Dehn completeness of many presentations, in parallel."""

from __future__ import annotations

from ... import examples
from ...batch import check_dehn_many, open_executor
from ...errors import InvalidArgumentError
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "dehn-sweep"
HELP = ("check_dehn over many presentations at once, on local processes or a Dask "
        "cluster (one verdict per line)")
EPILOG = ('example: fpgroups dehn-sweep robots3 surface2 Z2 "<x, y | x y x = y x y>"\n'
          '         fpgroups dehn-sweep --all --max-length 10 --processes 2 --json\n'
          '         fpgroups dehn-sweep --all --dask-workers 2        (needs fpgroups[batch])\n'
          '         fpgroups dehn-sweep --all --scheduler tcp://host:8786')


def add_arguments(parser) -> None:
    """Add the ``dehn-sweep`` arguments (presentations, bounds, where to run) to ``parser``."""
    parser.add_argument("presentations", nargs="*", help=PRESENTATION_HELP)
    parser.add_argument("--all", action="store_true", help="every catalogue group")
    parser.add_argument("--max-length", type=int, default=12,
                        help="longest trivial word built by each search (default 12)")
    parser.add_argument("--max-seconds", type=float, default=2.0,
                        help="time budget of each search (default 2)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--processes", type=int, default=None,
                       help="local worker processes (default: all cores; 1 = no pool)")
    where.add_argument("--dask-workers", type=int, default=None,
                       help="start a Dask LocalCluster with this many workers")
    where.add_argument("--scheduler", default=None,
                       help="address of a running Dask scheduler to send the work to")


def run(args) -> int:
    """Check Dehn completeness of each presentation (a verdict a line); return the exit status 0."""
    import time

    names = list(args.presentations) + (examples.names() if args.all else [])
    if not names:
        raise InvalidArgumentError("give presentations or catalogue names, or --all")
    Ps = [load_presentation(n) for n in names]
    with open_executor(args.processes, args.dask_workers, args.scheduler) as executor:
        t0 = time.perf_counter()
        results = check_dehn_many(Ps, max_length=args.max_length,
                                  max_seconds=args.max_seconds, executor=executor,
                                  processes=args.processes)
        seconds = time.perf_counter() - t0
    verdict = {True: "complete", False: "INCOMPLETE", None: "unknown"}
    width = max(len(n) for n in names)
    lines = [f"{n:<{width}}  {verdict[r.complete]:<10}  {r.reason}"
             for n, r in zip(names, results, strict=True)]
    lines.append(f"{len(results)} presentations in {seconds:.2f} s")
    data = {"seconds": seconds,
            "results": [{"name": n, **r.to_dict()} for n, r in zip(names, results, strict=True)]}
    emit(args, data, "\n".join(lines))
    return 0
