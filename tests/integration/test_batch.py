"""Batch runs: local processes, threads and a real Dask LocalCluster give the serial answers."""

from __future__ import annotations

import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import fpgroups as fg
from fpgroups.batch import as_executor, check_dehn_many, run_batch
from fpgroups._progress import progress_bar
from fpgroups.errors import FPGroupsError
from planning.errors import InvalidQueryError
from planning.batch import Query, plan_many, random_queries

NAMES = ["F2", "Z2", "surface2", "robots3", "trefoil"]


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    distributed = pytest.importorskip("distributed",
                                      reason="needs the batch extra (dask.distributed)")
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
        local_directory=str(tmp_path_factory.mktemp("dask")))
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def _verdicts(results):
    return [(r.complete, r.counterexample, r.certificate) for r in results]


@pytest.fixture(scope="module")
def presentations():
    return [fg.examples.get(n).presentation for n in NAMES]


@pytest.fixture(scope="module")
def serial_dehn(presentations):
    return check_dehn_many(presentations, max_length=8, processes=1)


def test_serial_sweep_matches_check_dehn(presentations, serial_dehn):
    direct = [fg.check_dehn(P, max_length=8) for P in presentations]
    assert _verdicts(serial_dehn) == _verdicts(direct)
    for r in serial_dehn:
        if r.complete is False:  # every counterexample comes back with its proof
            assert r.proof.proves(r.presentation, r.counterexample)


def test_local_processes_match_serial(presentations, serial_dehn):
    assert _verdicts(check_dehn_many(presentations, max_length=8, processes=2)) == \
        _verdicts(serial_dehn)


def test_dask_localcluster_matches_serial(client, presentations, serial_dehn):
    assert len(client.scheduler_info()["workers"]) == 2
    out = check_dehn_many(presentations, max_length=8, executor=client)
    assert _verdicts(out) == _verdicts(serial_dehn)
    assert [str(r.presentation) for r in out] == [str(P) for P in presentations]


def test_dask_planning_queries_match_serial(client):
    qs = random_queries("planar", 6, k=3, seed=4)
    serial = plan_many(qs, processes=1)
    remote = plan_many(qs, executor=client)
    assert [[(p.cost, p.word) for p in ps] for ps in remote] == \
        [[(p.cost, p.word) for p in ps] for ps in serial]
    for ps in remote:
        assert len(ps) == 3 and all(p.distinct for p in ps)
        assert [p.cost for p in ps] == sorted(p.cost for p in ps)


def test_results_keep_input_order_whatever_finishes_first():
    def slow_identity(x):
        time.sleep(0.02 * (5 - x))
        return x
    with ThreadPoolExecutor(4) as pool:
        assert run_batch(slow_identity, range(5), executor=pool) == [0, 1, 2, 3, 4]


@pytest.mark.parametrize("where", ["serial", "processes", "dask"])
def test_first_failure_is_raised(where, request):
    opts = {"serial": {"processes": 1}, "processes": {"processes": 2}}.get(where)
    if opts is None:
        opts = {"executor": request.getfixturevalue("client")}
    with pytest.raises(ValueError, match="'x'"):
        run_batch(int, ["1", "x", "3"], **opts)


def test_bad_arguments_are_typed_errors():
    with pytest.raises(FPGroupsError, match="processes"):
        run_batch(abs, [1], processes=0)
    with pytest.raises(FPGroupsError, match="executor"):
        as_executor(object())
    with pytest.raises(InvalidQueryError, match="nowhere"):
        plan_many([Query([0, 0], [1, 1], scenario="nowhere")], processes=1)
    with pytest.raises(InvalidQueryError, match="Query"):
        plan_many([([0, 0], [1, 1])], processes=1)


def test_empty_batch_and_quiet_progress(capsys):
    assert run_batch(abs, [], processes=2) == []
    assert run_batch(abs, [-2, 3], processes=1) == [2, 3]  # stderr is not a terminal here
    assert capsys.readouterr().err == ""
    bar = progress_bar(2, "x", enabled=False)
    bar.update(2)
    bar.close()


def test_random_queries_are_seeded_and_on_the_graph():
    a, b = random_queries("planar", 4, seed=3), random_queries("planar", 4, seed=3)
    assert [np.allclose(x.start, y.start) and np.allclose(x.goal, y.goal)
            for x, y in zip(a, b, strict=True)] == [True] * 4
    with pytest.raises(InvalidQueryError, match="single-robot"):
        random_queries("robots3", 2)


# -- issue 13, item 15: deterministic failures, per-task timeout, dead workers named ------
def _fail_late_or_early(x):
    """Item 0 fails after a while, item 1 at once: completion order is the reverse of input."""
    time.sleep(0.6 if x == 0 else 0.0)
    if x in (0, 1):
        raise ValueError(f"item {x} failed")
    return x


def _sleep_or_die(x):
    import os
    import signal
    if x == "die":
        os.kill(os.getpid(), signal.SIGKILL)
    if x == "hang":
        time.sleep(60)
    return x


def _collide(x):
    from topo.errors import RobotCollisionError
    raise RobotCollisionError(f"robots meet on segment {x}", x, (1, 3))


@pytest.mark.parametrize("where", ["processes", "threads", "dask"])
def test_first_failure_in_input_order_not_the_first_to_finish(where, request):
    """Item 1 fails first in time, item 0 first in the input: item 0's error is raised."""
    if where == "processes":
        opts = {"processes": 2}
    elif where == "threads":
        opts = {"executor": ThreadPoolExecutor(2)}
    else:
        opts = {"executor": request.getfixturevalue("client")}
    with pytest.raises(ValueError, match="item 0 failed"):
        run_batch(_fail_late_or_early, [0, 1, 2, 3], **opts)


def test_a_task_over_its_timeout_is_stopped_and_named():
    import multiprocessing
    before = set(multiprocessing.active_children())     # e.g. the Dask fixture's workers
    t0 = time.monotonic()
    with pytest.raises(fg.TaskTimeoutError, match="item 1 .'hang'. ran longer") as info:
        run_batch(_sleep_or_die, ["a", "hang", "b", "c"], processes=2, timeout=1.0)
    assert time.monotonic() - t0 < 10          # not the 60 s the task asks for
    assert (info.value.index, info.value.item, info.value.timeout) == (1, "'hang'", 1.0)
    assert set(multiprocessing.active_children()) <= before   # hung worker killed and reaped
    # one process, and threads (which cannot be stopped, but the batch does not wait)
    with pytest.raises(fg.TaskTimeoutError):
        run_batch(_sleep_or_die, ["hang"], processes=1, timeout=0.5)
    pool = ThreadPoolExecutor(1)
    t0 = time.monotonic()
    with pytest.raises(fg.TaskTimeoutError, match="item 0"):
        run_batch(time.sleep, [3.0, 0.0], executor=pool, timeout=0.3)
    assert time.monotonic() - t0 < 2.5
    pool.shutdown(wait=False, cancel_futures=True)
    assert run_batch(_sleep_or_die, ["a", "b"], processes=2, timeout=30) == ["a", "b"]


def test_a_killed_worker_names_its_item():
    import multiprocessing
    before = set(multiprocessing.active_children())
    with pytest.raises(fg.WorkerDiedError, match=r"item 2 \('die'\) died \(killed by signal 9\)") \
            as info:
        run_batch(_sleep_or_die, ["a", "b", "die", "c"], processes=2)
    assert (info.value.index, info.value.exitcode) == (2, -9)
    assert set(multiprocessing.active_children()) <= before


def test_an_error_comes_back_from_a_worker_with_its_attributes():
    from topo.errors import RobotCollisionError
    with pytest.raises(RobotCollisionError, match="segment 4") as info:
        run_batch(_collide, [4, 5], processes=2)
    assert (info.value.segment, info.value.obstacle) == (4, (1, 3))


@pytest.mark.parametrize("timeout", [0, -1, float("nan"), float("inf"), "1", True])
def test_bad_timeouts_are_typed_errors(timeout):
    with pytest.raises(fg.InvalidArgumentError, match="timeout"):
        run_batch(abs, [1], timeout=timeout)


def _refuse(*args):
    raise TypeError("this error cannot be rebuilt")


class _Unreadable(Exception):
    """Pickles, but cannot be unpickled (whatever reducers Dask or tblib install)."""

    def __init__(self, a, b):
        super().__init__(f"{a} {b}")

    def __reduce__(self):
        return _refuse, self.args


def _raise_unreadable(x):
    raise _Unreadable(x, x)


def test_an_answer_that_cannot_be_read_back_names_its_item():
    with pytest.raises(fg.BatchError, match=r"batch item 0 \(7\): its answer cannot be read"):
        run_batch(_raise_unreadable, [7, 8], processes=2)


def _exit_on_die(x):
    import os
    if x == "die":
        os._exit(9)
    return x


def test_a_dead_dask_worker_names_its_item(tmp_path):
    distributed = pytest.importorskip("distributed",
                                      reason="needs the batch extra (dask.distributed)")
    import dask
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), \
            distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                     dashboard_address=":0",
                                     local_directory=str(tmp_path)) as cluster, \
            distributed.Client(cluster) as c:
        with pytest.raises(fg.WorkerDiedError, match=r"batch item 1 \('die'\)") as info:
            run_batch(_exit_on_die, ["a", "die", "b"], executor=c)
    assert info.value.index == 1
