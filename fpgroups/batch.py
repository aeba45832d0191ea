"""Batch runs: one function over many inputs, on local processes or a Dask cluster.

:func:`run_batch` is the one entry point every batch job goes through (Dehn completeness
sweeps here, many planning queries in :mod:`planning.batch`). It takes an *executor*:

- ``None`` (default): local worker processes (one pipe each, one task at a time, so
  the parent knows which item each runs; ``processes`` workers, all cores if not given);
  ``processes=1`` runs in this process.
- any :class:`concurrent.futures.Executor` you made yourself (threads, processes, ...);
- a ``dask.distributed.Client`` (the optional ``batch`` extra: ``pip install
  fpgroups[batch]``): the work goes to the cluster's workers, local or remote.

Results come back in the order of the inputs; the first task in input order that fails
raises its own exception here (whichever finishes first), a task over its ``timeout`` raises
:class:`~fpgroups.errors.TaskTimeoutError` and a worker that dies
:class:`~fpgroups.errors.WorkerDiedError`, both naming the item. Local worker processes
ignore Ctrl-C (the parent stops them: no traceback from each, no process left behind).
A progress bar (tqdm) is shown when stderr is a terminal.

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

import logging
import math
import multiprocessing
import os
import reprlib
import signal
import socket
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, BrokenExecutor, Executor, wait
from contextlib import contextmanager
from multiprocessing import connection
from numbers import Real
from typing import Any, TypeVar

from ._progress import progress_bar
from .dehn.check import check_dehn
from .errors import (BatchError, InvalidArgumentError, MissingExtraError, TaskTimeoutError,
                     UnreachableSchedulerError, WorkerDiedError)

__all__ = ["run_batch", "check_dehn_many", "as_executor", "open_executor"]

T = TypeVar("T")
R = TypeVar("R")


def run_batch(function: Callable[[T], R], items: Iterable[T], *, executor: Any = None,
              processes: int | None = None, progress: bool | None = None,
              desc: str = "batch", timeout: float | None = None) -> list[R]:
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
        1 runs everything in this process, without a pool (with a ``timeout``: in one
        worker process, so that a task over its time can be stopped).
    progress : bool, optional
        Show a tqdm bar; default: only when stderr is a terminal and tqdm is installed.
    desc : str
        Label of the progress bar.
    timeout : float, optional
        Per-task limit in seconds (default: none). A task that runs longer raises
        :class:`~fpgroups.errors.TaskTimeoutError` naming its item. On local processes
        (``executor=None``) the time counts from the moment a worker starts the task,
        and the worker is killed. On another executor (at most as many tasks in flight
        as it has workers, when it says how many) the time counts from submission; the
        task is cancelled, but a thread that is already running it cannot be stopped.

    Returns
    -------
    list
        ``[function(item) for item in items]``, computed in parallel.

    Raises
    ------
    InvalidArgumentError
        If ``processes`` is not a positive integer, ``timeout`` not a positive number,
        or ``executor`` has no ``submit``.
    TaskTimeoutError
        A task ran longer than ``timeout`` (names the item).
    WorkerDiedError
        The worker process running a task died (killed, out of memory); names the item.
    Exception
        The exception of the first failing task in input order, re-raised: whichever
        tasks finish first, the same input gives the same error. Tasks after it are
        cancelled (local workers running them are stopped); tasks before it finish, in
        case one of them fails too.
    """
    items = list(items)
    if processes is not None and (isinstance(processes, bool) or not isinstance(processes, int)
                                  or processes < 1):
        raise InvalidArgumentError(f"processes must be a positive integer, got {processes!r}")
    if timeout is not None and (isinstance(timeout, bool) or not isinstance(timeout, Real)
                                or not math.isfinite(timeout) or timeout <= 0):
        raise InvalidArgumentError(f"timeout must be a positive number of seconds, "
                                   f"got {timeout!r}")
    bar = progress_bar(len(items), desc, progress)
    try:
        if not items:
            return []
        if executor is None and timeout is None and (processes == 1 or len(items) == 1):
            out = []
            for item in items:
                out.append(function(item))
                bar.update(1)
            return out
        if executor is None:
            workers = min(processes or os.cpu_count() or 1, len(items))
            return _run_local(function, items, workers, bar, timeout)
        return _submit_all(as_executor(executor), function, items, bar, timeout)
    finally:
        bar.close()


def check_dehn_many(presentations: Sequence, *, max_length: int = 12,
                    max_seconds: float = 5.0, executor: Any = None,
                    processes: int | None = None, progress: bool | None = None,
                    timeout: float | None = None) -> list:
    """:func:`fpgroups.check_dehn` over many presentations (a completeness sweep).

    Each task searches up to ``max_length`` for ``max_seconds``; the verdicts carry their
    proofs and counterexamples back (``DehnCheck``), in input order. ``timeout`` is
    :func:`run_batch`'s per-task limit (a safety net over ``max_seconds``).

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
                     progress=progress, desc="check_dehn", timeout=timeout)


@contextmanager
def open_executor(processes: int | None = None, dask_workers: int | None = None,
                  scheduler: str | None = None, *,
                  connect_timeout: float = 10.0) -> Iterator[Any]:
    """Yield the executor a command line asks for, and close it afterwards.

    ``scheduler`` (an address such as ``tcp://host:8786``) connects a Dask Client to a
    running cluster, waiting at most ``connect_timeout`` seconds; ``dask_workers`` starts
    a ``LocalCluster`` of that many one-thread worker processes; otherwise yields None
    (local processes, see :func:`run_batch`).

    Raises
    ------
    InvalidArgumentError
        If ``dask_workers`` is not a positive integer or ``scheduler`` is not an address
        (``tcp://host:port``, ``tls://...``, ...).
    UnreachableSchedulerError
        If no scheduler answers at ``scheduler`` within ``connect_timeout`` seconds.
    MissingExtraError
        If Dask is asked for and ``distributed`` (the ``batch`` extra) is not installed.
    """
    if scheduler is None and dask_workers is None:
        yield None
        return
    if dask_workers is not None and (isinstance(dask_workers, bool) or
                                     not isinstance(dask_workers, int) or dask_workers < 1):
        raise InvalidArgumentError(f"dask_workers (--dask-workers) must be a positive "
                                   f"integer, got {dask_workers!r}")
    try:
        import distributed
    except ImportError:
        raise MissingExtraError("batch runs on Dask", "distributed", "batch") from None
    if scheduler is not None:
        with _connect(distributed, scheduler, connect_timeout) as client:
            yield client
        return
    # workers' logs off (CRITICAL only): a task's failure reaches us through its future;
    # what the workers log while the cluster closes after Ctrl-C (cancelled tasks, a lost
    # heartbeat) is noise on the one-line contract (issue 13, item 14)
    with _workers_ignore_sigint():
        cluster = distributed.LocalCluster(n_workers=dask_workers, threads_per_worker=1,
                                           processes=True, dashboard_address=None,
                                           silence_logs=logging.CRITICAL)
    with cluster, distributed.Client(cluster) as client:
        yield client


@contextmanager
def _workers_ignore_sigint() -> Iterator[None]:
    """Start worker processes with SIGINT ignored (they inherit it), then restore ours.

    Ctrl-C sends SIGINT to the whole process group: Dask's worker processes printed a
    KeyboardInterrupt traceback each (issue 13, item 14). Ignoring it while the cluster
    starts lets only this process see it later; closing the cluster then stops the
    workers. A Ctrl-C during the start itself (seconds) is ignored. Off the main thread
    (where signals cannot be set) nothing changes.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def _connect(distributed, scheduler, timeout: float):
    """Connect a Client to the scheduler at ``scheduler``, or raise a typed error naming it.

    A TCP address is probed with a plain socket first: a Client that cannot connect
    leaves a background loop that prints tracebacks at exit.
    """
    from distributed.comm import registry
    from distributed.comm.addressing import parse_address, parse_host_port

    what = f"scheduler (--scheduler) {scheduler!r}"
    if not isinstance(scheduler, str) or not scheduler.strip():
        raise InvalidArgumentError(f"{what} is not an address like tcp://host:8786")
    try:
        scheme, location = parse_address(scheduler)
        if scheme not in registry.backends:
            raise ValueError(f"unknown scheme {scheme!r} (known: "
                             f"{', '.join(sorted(registry.backends))})")
        host, port = parse_host_port(location) if scheme in ("tcp", "tls") else (None, None)
        if port is not None and not 0 < port < 65536:
            raise ValueError(f"port {port} out of range")
    except (ValueError, TypeError) as e:
        raise InvalidArgumentError(f"{what} is not an address like tcp://host:8786: {e}") \
            from None
    if host is not None:
        try:
            socket.create_connection((host, port), timeout=timeout).close()
        except OSError as e:
            reason = "no answer" if isinstance(e, TimeoutError) else (e.strerror or str(e))
            raise UnreachableSchedulerError(f"cannot reach the Dask {what}: {reason}",
                                            scheduler) from None
    try:
        return distributed.Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError) as e:
        raise UnreachableSchedulerError(f"cannot reach the Dask {what}: {e}",
                                        scheduler) from None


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
def _show(item) -> str:
    return reprlib.repr(item)


def _first(failure, index: int, error: BaseException):
    """Keep the failure of the lowest input index (``failure`` is None or ``(index, error)``)."""
    return (index, error) if failure is None or index < failure[0] else failure


# local worker processes: one pipe each, one task at a time, so the parent knows which item
# each worker runs (for the per-task timeout and to name the item of a worker that dies)
def _worker_main(conn, function) -> None:
    # Ctrl-C goes to the whole process group: the parent stops the workers, they do not
    # print a KeyboardInterrupt traceback each
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    while True:
        try:
            task = conn.recv()
        except (EOFError, OSError):
            return
        if task is None:
            return
        index, item = task
        try:
            reply = (index, True, function(item))
        except Exception as e:  # sent back to the parent, which re-raises it
            reply = (index, False, e)
        try:
            conn.send(reply)
        except Exception as e:  # the result or the error does not pickle
            conn.send((index, False, BatchError(
                f"batch item {index} ({_show(reply[2])[:80]}...): its "
                f"{'result' if reply[1] else 'error'} cannot be sent back: {e}", index)))


class _Worker:
    def __init__(self, ctx, function):
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_worker_main, args=(child, function), daemon=True)
        self.process.start()
        child.close()
        self.index: int | None = None   # the item it runs
        self.deadline = math.inf

    def give(self, index: int, item, timeout: float | None) -> None:
        self.conn.send((index, item))
        self.index = index
        self.deadline = math.inf if timeout is None else time.monotonic() + timeout

    def stop(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.index = None


def _start_workers(ctx, function, n: int) -> list[_Worker]:
    # the workers inherit an ignored SIGINT, so a Ctrl-C right after a fork cannot reach
    # one before it ignores SIGINT itself
    main = threading.current_thread() is threading.main_thread()
    old = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
    try:
        return [_Worker(ctx, function) for _ in range(n)]
    finally:
        if main:
            signal.signal(signal.SIGINT, old)


def _run_local(function, items: list, workers: int, bar, timeout: float | None) -> list:
    ctx = multiprocessing.get_context()
    pool: list[_Worker] = []
    results: list = [None] * len(items)
    failure = None
    clean = False               # every task answered: the workers may exit by themselves
    todo = iter(range(len(items)))
    try:
        pool = _start_workers(ctx, function, workers)
        for w in pool:
            index = next(todo, None)
            if index is not None:
                w.give(index, items[index], timeout)
        while True:
            busy = [w for w in pool if w.index is not None]
            if not busy:
                break
            wait_for = None
            if timeout is not None:
                wait_for = max(0.0, min(w.deadline for w in busy) - time.monotonic())
            ready = set(connection.wait([w.conn for w in busy] + [w.process.sentinel
                                                                  for w in busy], wait_for))
            for w in busy:
                index = w.index
                if w.conn in ready or w.conn.poll():
                    try:
                        _, ok, value = w.conn.recv()
                    except (EOFError, OSError):
                        ok, value = False, None
                    except Exception as e:  # a result or error that does not unpickle here
                        ok, value = False, BatchError(
                            f"batch item {index} ({_show(items[index])}): its answer cannot "
                            f"be read back: {type(e).__name__}: {e}", index, _show(items[index]))
                    if value is None and not ok:    # the pipe closed: the worker died
                        w.process.join(1)
                        failure = _first(failure, index, _died(index, items[index],
                                                               w.process.exitcode))
                        w.stop()
                        continue
                    w.index = None
                    if ok:
                        results[index] = value
                        bar.update(1)
                    else:
                        failure = _first(failure, index, value)
                elif w.process.sentinel in ready:
                    w.process.join(1)
                    failure = _first(failure, index, _died(index, items[index],
                                                           w.process.exitcode))
                    w.index = None
                elif time.monotonic() >= w.deadline:
                    w.stop()
                    failure = _first(failure, index, TaskTimeoutError(
                        f"batch item {index} ({_show(items[index])}) ran longer than its "
                        f"timeout of {timeout:g} s", index, _show(items[index]), timeout))
            if failure is not None:
                # later items cannot change the outcome; earlier ones still run
                for w in pool:
                    if w.index is not None and w.index > failure[0]:
                        w.stop()
                continue
            for w in pool:
                if w.index is None and w.process.is_alive():
                    index = next(todo, None)
                    if index is None:
                        break
                    w.give(index, items[index], timeout)
        if failure is not None:
            raise failure[1]
        clean = True
        return results
    finally:
        _shutdown(pool, clean)


def _died(index: int, item, exitcode: int | None) -> WorkerDiedError:
    how = (f"killed by signal {-exitcode}" if exitcode is not None and exitcode < 0 else
           f"exit code {exitcode}")
    return WorkerDiedError(f"the worker process running batch item {index} ({_show(item)}) "
                           f"died ({how})", index, _show(item), exitcode)


def _shutdown(pool: list[_Worker], clean: bool) -> None:
    """Stop every worker and reap it: no child process outlives the batch."""
    for w in pool:
        if clean and w.process.is_alive():
            try:
                w.conn.send(None)
            except OSError:
                pass
        else:
            w.stop()
    for w in pool:
        w.process.join(2 if clean else 1)
        if w.process.is_alive():
            w.process.kill()
            w.process.join()
        w.conn.close()


def _capacity(executor) -> int | None:
    """How many tasks ``executor`` runs at once, when it can be known."""
    n = getattr(executor, "_max_workers", None)
    if isinstance(n, int) and n > 0:
        return n
    client = getattr(executor, "_client", None)      # distributed's ClientExecutor
    if client is not None and hasattr(client, "nthreads"):
        try:
            return max(1, sum(client.nthreads().values()))
        except Exception:  # a cluster that cannot say: submit everything at once
            return None
    return None


def _submit_all(executor: Executor, function, items, bar, timeout: float | None = None) -> list:
    n = len(items)
    # no more tasks in flight than the executor runs at once (when it can say): a timeout
    # then counts from about the task's start, and a dead worker's item is the one named
    limit = _capacity(executor) or n
    futures: dict = {}           # in flight: future -> index
    deadline: dict = {}
    results: list = [None] * n
    failure = None
    todo = iter(range(n))
    try:
        while True:
            while failure is None and len(futures) < limit:
                index = next(todo, None)
                if index is None:
                    break
                f = executor.submit(function, items[index])
                futures[f] = index
                deadline[f] = math.inf if timeout is None else time.monotonic() + timeout
            if not futures:
                break
            wait_for = None
            if timeout is not None:
                wait_for = max(0.0, min(deadline.values()) - time.monotonic())
            done, _ = wait(list(futures), timeout=wait_for, return_when=FIRST_COMPLETED)
            now = time.monotonic()
            for f in list(futures):
                index = futures[f]
                if f in done:
                    del futures[f], deadline[f]
                    error = f.exception()
                    if error is None:
                        results[index] = f.result()
                        bar.update(1)
                    else:
                        failure = _first(failure, index, _named(error, index, items[index]))
                elif now >= deadline[f]:
                    f.cancel()
                    del futures[f], deadline[f]
                    failure = _first(failure, index, TaskTimeoutError(
                        f"batch item {index} ({_show(items[index])}) ran longer than its "
                        f"timeout of {timeout:g} s", index, _show(items[index]), timeout))
            if failure is not None:
                for f in list(futures):
                    if futures[f] > failure[0]:
                        f.cancel()
                        del futures[f], deadline[f]
        if failure is not None:
            raise failure[1]
        return results
    finally:
        for f in futures:
            f.cancel()


def _named(error: BaseException, index: int, item) -> BaseException:
    """Name the item of a task whose worker died; other errors are the task's own."""
    if isinstance(error, BrokenExecutor) or type(error).__name__ == "KilledWorker":
        return WorkerDiedError(f"a worker died while batch item {index} ({_show(item)}) was "
                               f"in flight: {error}", index, _show(item))
    return error
