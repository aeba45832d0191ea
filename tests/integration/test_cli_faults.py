"""The command lines under hostile input and Ctrl-C (issue 13, item 14).

Each case ends with one line on stderr, a non-zero exit code and no process left behind:
binary and endless ``@FILE`` arguments, ``--plot`` files that cannot be written, Dask
schedulers that are malformed or do not answer, ``--dask-workers 0``, and a SIGINT to the
whole process group (what Ctrl-C sends) during a parallel ``dehn-sweep``.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fpgroups.cli import MAX_FILE_BYTES

ROOT = Path(__file__).resolve().parents[2]


def run(*args, timeout=120):
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout, env=env)


def one_line_error(p, needle: str, rc: int = 2) -> str:
    lines = p.stderr.strip().splitlines()
    assert p.returncode == rc, (p.returncode, p.stderr[-2000:])
    assert len(lines) == 1 and "Traceback" not in p.stderr, p.stderr[-2000:]
    assert needle in lines[0], lines[0]
    return lines[0]


def _closed_port() -> int:
    with socket.socket() as s:      # bound, then closed: nothing listens there
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad")
    (d / "binary.bin").write_bytes(b"\xff\xfe\x00\x01<a | a^2>")
    (d / "nul.txt").write_bytes(b"<a | a\x00^2>")
    (d / "latin1.txt").write_bytes("<a | a^2> caf\xe9".encode("latin-1"))
    with open(d / "huge.txt", "wb") as fh:
        fh.truncate(MAX_FILE_BYTES + 1)         # sparse: no disk used
    return d


@pytest.mark.parametrize("name, needle", [
    ("binary.bin", "not UTF-8 text (byte 0xff at offset 0)"),
    ("latin1.txt", "not UTF-8 text (byte 0xe9 at offset 13)"),
    ("nul.txt", "not text (NUL byte at offset 6)"),
    ("huge.txt", f"longer than the limit of {MAX_FILE_BYTES} bytes"),
    (".", "Is a directory"),
])
def test_bad_at_files_give_one_line(bad_files, name, needle):
    p = run("fpgroups", "invariants", f"@{bad_files / name}")
    assert str(bad_files / name) in one_line_error(p, needle)


def test_an_endless_device_is_read_no_further_than_the_cap():
    t0 = time.monotonic()
    p = run("fpgroups", "invariants", "@/dev/zero", timeout=60)
    one_line_error(p, "longer than the limit")
    assert time.monotonic() - t0 < 30


def test_a_fifo_is_refused_naming_it_not_read_forever(tmp_path):
    """Before: ``open`` of a FIFO with no writer blocked the command line for ever."""
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    t0 = time.monotonic()
    p = run("fpgroups", "invariants", f"@{fifo}", timeout=60)
    line = one_line_error(p, "not a regular file (a FIFO")
    assert str(fifo) in line and time.monotonic() - t0 < 30
    import fpgroups as fg
    from fpgroups.cli import load_presentation
    old = signal.signal(signal.SIGALRM, lambda *a: pytest.fail("the loader blocked"))
    signal.alarm(20)
    try:
        with pytest.raises(fg.UnreadableInputError, match="FIFO"):
            load_presentation(f"@{fifo}")
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def test_the_loader_raises_typed_errors(bad_files):
    import fpgroups as fg
    from fpgroups.cli import load_presentation
    for name in ("binary.bin", "nul.txt", "huge.txt"):
        with pytest.raises(fg.UnreadableInputError, match="cannot read"):
            load_presentation(f"@{bad_files / name}")
    good = bad_files / "good.txt"
    good.write_text("<a | a^3>\n", encoding="utf-8")
    assert str(load_presentation(f"@{good}")) == "<a | a^3>"


@pytest.mark.parametrize("plot, needle", [
    ("{tmp}/no/such/folder/out.png", "does not exist"),
    ("{tmp}/out.xyz", "extension '.xyz'; use one of"),
    ("{tmp}/out", "no extension; use one of"),
])
def test_plot_files_that_cannot_be_written_are_refused_before_the_search(tmp_path, plot,
                                                                         needle):
    pytest.importorskip("matplotlib", reason="figures need the plot extra (matplotlib)")
    p = run("planning", "demo", "planar", "--k", "1", "--plot", plot.format(tmp=tmp_path))
    assert p.stdout == ""                    # refused before the search, not after it
    one_line_error(p, needle)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("module, command", [("fpgroups", ["dehn-sweep", "Z2"]),
                                             ("planning", ["batch", "planar"])])
@pytest.mark.parametrize("where, needle", [
    (["--scheduler", "nonsense"], "is not an address like tcp://host:8786"),
    (["--scheduler", "tcp://127.0.0.1:99999"], "port 99999 out of range"),
    (["--scheduler", "foo://host:1"], "unknown scheme 'foo'"),
    (["--scheduler", "tcp://127.0.0.1:{port}"], "cannot reach the Dask scheduler"),
    (["--dask-workers", "0"], "--dask-workers) must be a positive integer, got 0"),
    (["--dask-workers", "-2"], "must be a positive integer, got -2"),
])
def test_bad_dask_options_give_one_line(module, command, where, needle):
    pytest.importorskip("distributed", reason="needs the batch extra (dask.distributed)")
    where = [w.format(port=_closed_port()) for w in where]
    t0 = time.monotonic()
    p = run(module, *command, *where, timeout=60)
    one_line_error(p, needle)
    assert time.monotonic() - t0 < 30        # --dask-workers 0 hung before


def test_open_executor_errors_are_typed():
    pytest.importorskip("distributed", reason="needs the batch extra (dask.distributed)")
    import fpgroups as fg
    from fpgroups.batch import open_executor
    with pytest.raises(fg.UnreachableSchedulerError) as info, \
            open_executor(scheduler=f"tcp://127.0.0.1:{_closed_port()}", connect_timeout=2):
        pass
    assert info.value.address.startswith("tcp://127.0.0.1:")
    for workers in (0, -1, 1.5, True):
        with pytest.raises(fg.InvalidArgumentError, match="dask_workers"), \
                open_executor(dask_workers=workers):
            pass


# -- Ctrl-C ---------------------------------------------------------------------------
def _group(pgid: int) -> list[int]:
    """Live (non-zombie) processes of process group ``pgid``: /proc, else POSIX ``ps``."""
    if not os.path.isdir("/proc"):
        rows = subprocess.run(["ps", "-A", "-o", "pid=,pgid=,stat="], capture_output=True,
                              text=True, check=True).stdout.split("\n")
        return [int(r.split()[0]) for r in rows
                if r.split() and int(r.split()[1]) == pgid and r.split()[2][0] not in "ZX"]
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] not in "ZX":
            out.append(int(d))
    return out


def test_ctrl_c_during_a_parallel_sweep_leaves_one_line_and_no_process():
    """SIGINT to the whole process group, as a terminal's Ctrl-C sends it.

    Before: each worker printed a KeyboardInterrupt traceback (``Process ForkProcess-1``).
    """
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    p = subprocess.Popen([sys.executable, "-m", "fpgroups", "dehn-sweep", "--all",
                          "--max-length", "40", "--max-seconds", "60", "--processes", "2"],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=env, start_new_session=True)   # its own group: pgid = p.pid
    try:
        deadline = time.monotonic() + 60
        while len(_group(p.pid)) < 3 and time.monotonic() < deadline:  # parent + 2 workers
            time.sleep(0.05)
        assert len(_group(p.pid)) >= 3, "the workers did not start"
        time.sleep(3)                      # well into the sweep
        os.killpg(p.pid, signal.SIGINT)
        out, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
    assert p.returncode == 130, (p.returncode, err[-2000:])
    assert err.strip().splitlines() == ["fpgroups dehn-sweep: interrupted"], err[-3000:]
    deadline = time.monotonic() + 5
    while _group(p.pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert _group(p.pid) == []             # no worker left behind


@pytest.mark.parametrize("pool, n_procs", [(["--processes", "2"], 3),
                                           (["--dask-workers", "2"], 4)],
                         ids=["processes", "dask"])
def test_ctrl_c_during_a_batch_leaves_one_line_and_no_worker(pool, n_procs):
    """SIGINT to the process group of ``hplan batch`` on local processes or a Dask cluster.

    Before: each Dask worker printed a KeyboardInterrupt traceback and the cluster's close
    logged cancelled tasks. The workers now start with SIGINT ignored (a Ctrl-C during the
    cluster's start is ignored, so it is sent again until the command ends).
    """
    if "--dask-workers" in pool:
        pytest.importorskip("distributed", reason="needs the batch extra (dask.distributed)")
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    p = subprocess.Popen([sys.executable, "-m", "planning", "batch", "planar", "--queries",
                          "100000", *pool], cwd=ROOT, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env, start_new_session=True)
    try:
        deadline = time.monotonic() + 90
        while len(_group(p.pid)) < n_procs and time.monotonic() < deadline:
            time.sleep(0.05)
        assert len(_group(p.pid)) >= n_procs, "the workers did not start"
        time.sleep(3)
        for _ in range(8):
            os.killpg(p.pid, signal.SIGINT)
            try:
                out, err = p.communicate(timeout=15)
                break
            except subprocess.TimeoutExpired:
                continue
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
    assert p.returncode == 130, (p.returncode, err[-2000:])
    assert err.strip().splitlines() == ["hplan batch: interrupted"], err[-3000:]
    deadline = time.monotonic() + 10
    while _group(p.pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert _group(p.pid) == []
