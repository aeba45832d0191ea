"""Batch runs: one function over many inputs, on local processes or a Dask cluster.

:func:`run_batch` is the one entry point every batch job goes through (Dehn completeness
sweeps here, many planning queries in :mod:`planning.batch`). It takes an *executor*:

- ``None`` (default): local worker processes (:class:`concurrent.futures.ProcessPoolExecutor`
  with ``processes`` workers, all cores if not given); ``processes=1`` runs in this process.
- any :class:`concurrent.futures.Executor` you made yourself (threads, processes, ...);
- a ``dask.distributed.Client`` (the optional ``batch`` extra: ``pip install
  fpgroups[batch]``): the work goes to the cluster's workers, local or remote.

Results come back in the order of the inputs; the first task that fails raises its own
exception here. A progress bar (tqdm) is shown when stderr is a terminal.

Examples
--------
>>> import fpgroups as fg
>>> from fpgroups.batch import check_dehn_many
>>> P = [fg.examples.get(n).presentation for n in ("Z2", "surface2")]
>>> [r.complete for r in check_dehn_many(P, max_length=8, processes=1)]
[False, True]
>>> from concurrent.futures import ThreadPoolExecutor
>>> with ThreadPoolExecutor(2) as pool:
...     run_batch(abs, [-1, 2, -3], executor=pool)
[1, 2, 3]
"""

from __future__ import annotations

import os
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from typing import Any, TypeVar
from collections.abc import Callable, Iterable, Iterator, Sequence

from ._progress import progress_bar
from .dehn.check import check_dehn
from .errors import InvalidArgumentError, MissingExtraError

__all__ = ["run_batch", "check_dehn_many", "as_executor", "open_executor"]

T = TypeVar("T")
R = TypeVar("R")


def run_batch(function: Callable[[T], R], items: Iterable[T], *, executor: Any = None,
              processes: int | None = None, progress: bool | None = None,
              desc: str = "batch") -> list[R]:
    """Apply ``function`` to every item, in parallel; results in input order.

    Parameters
    ----------
    function : callable
        Must be picklable (a module-level function or a ``functools.partial`` of one)
        unless the executor runs threads.
    items : iterable
        The inputs (each must be picklable for process and Dask executors).
    executor : None, concurrent.futures.Executor, or dask.distributed.Client
        Where to run; None means local processes (see ``processes``).
    processes : int, optional
        Worker processes when ``executor`` is None (default: ``os.cpu_count()``);
        1 runs everything in this process, without a pool.
    progress : bool, optional
        Show a tqdm bar; default: only when stderr is a terminal and tqdm is installed.
    desc : str
        Label of the progress bar.

    Returns
    -------
    list
        ``[function(item) for item in items]``, computed in parallel.

    Raises
    ------
    FPGroupsError
        If ``processes`` is not a positive integer or ``executor`` has no ``submit``.
    Exception
        The exception of the first failing task (in input order), re-raised.
    """
    items = list(items)
    if processes is not None and (not isinstance(processes, int) or processes < 1):
        raise InvalidArgumentError(f"processes must be a positive integer, got {processes!r}")
    bar = progress_bar(len(items), desc, progress)
    try:
        if executor is None and (processes == 1 or len(items) <= 1):
            out = []
            for item in items:
                out.append(function(item))
                bar.update(1)
            return out
        if executor is None:
            workers = min(processes or os.cpu_count() or 1, len(items))
            with ProcessPoolExecutor(max_workers=workers) as pool:
                return _submit_all(pool, function, items, bar)
        return _submit_all(as_executor(executor), function, items, bar)
    finally:
        bar.close()


def check_dehn_many(presentations: Sequence, *, max_length: int = 12,
                    max_seconds: float = 5.0, executor: Any = None,
                    processes: int | None = None, progress: bool | None = None) -> list:
    """:func:`fpgroups.check_dehn` over many presentations (a completeness sweep).

    Each task searches up to ``max_length`` for ``max_seconds``; the verdicts carry their
    proofs and counterexamples back (``DehnCheck``), in input order.

    Examples
    --------
    >>> import fpgroups as fg
    >>> r = check_dehn_many([fg.examples.get("robots3").presentation], processes=1)
    >>> r[0].complete, r[0].proof.proves(r[0].presentation, r[0].counterexample)
    (False, True)
    """
    from functools import partial

    task = partial(check_dehn, max_length=max_length, max_seconds=max_seconds)
    return run_batch(task, presentations, executor=executor, processes=processes,
                     progress=progress, desc="check_dehn")


@contextmanager
def open_executor(processes: int | None = None, dask_workers: int | None = None,
                  scheduler: str | None = None) -> Iterator[Any]:
    """Yield the executor a command line asks for, and close it afterwards.

    ``scheduler`` (an address such as ``tcp://host:8786``) connects a Dask Client to a
    running cluster; ``dask_workers`` starts a ``LocalCluster`` of that many one-thread
    worker processes; otherwise yields None (local processes, see :func:`run_batch`).

    Raises
    ------
    MissingExtraError
        If Dask is asked for and ``distributed`` (the ``batch`` extra) is not installed.
    """
    if scheduler is None and dask_workers is None:
        yield None
        return
    try:
        import distributed
    except ImportError:
        raise MissingExtraError("batch runs on Dask", "distributed", "batch") from None
    if scheduler is not None:
        with distributed.Client(scheduler) as client:
            yield client
        return
    with distributed.LocalCluster(n_workers=int(dask_workers), threads_per_worker=1,
                                  processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        yield client


def as_executor(executor: Any) -> Executor:
    """Return a :class:`concurrent.futures.Executor` for ``executor``.

    A ``dask.distributed.Client`` becomes its ``get_executor(pure=False)`` (every task
    runs, even with equal arguments); an object with ``submit`` is returned as is.

    Raises
    ------
    FPGroupsError
        If ``executor`` can neither submit tasks nor make an executor.
    """
    if type(executor).__module__.split(".")[0] == "distributed" and \
            hasattr(executor, "get_executor"):
        return executor.get_executor(pure=False)
    if callable(getattr(executor, "submit", None)):
        return executor
    raise InvalidArgumentError(f"executor must be a concurrent.futures.Executor or a "
                        f"dask.distributed.Client, got {type(executor).__name__}")


# -- helpers --------------------------------------------------------------------------
def _submit_all(executor: Executor, function, items, bar) -> list:
    futures = [executor.submit(function, item) for item in items]
    index = {f: i for i, f in enumerate(futures)}
    try:
        for f in as_completed(futures):
            bar.update(1)
            if f.exception() is not None:
                break
    finally:
        for f in futures:
            if not f.done():
                f.cancel()
    # raise the first failure in input order, so errors do not depend on timing
    for f in sorted((f for f in futures if f.done() and not f.cancelled()), key=index.get):
        if f.exception() is not None:
            raise f.exception()
    return [f.result() for f in futures]
