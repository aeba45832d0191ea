"""The fuzzers' guard: only ``FPGroupsError`` escapes, within a time and memory cap.

:func:`guarded` runs one reader call on one input and fails the example when anything but
an :class:`fpgroups.FPGroupsError` subclass escapes, or when the call takes more than
:data:`CPU_SECONDS` of CPU time or :data:`PEAK_BYTES` of memory, plus an allowance for each
generator and letter of a presentation it returns (a legitimate answer of 10^6 letters costs
what it costs). CPU time rather than wall time keeps the cap meaningful on a loaded machine.
Memory is the rise of the process's peak resident size (``ru_maxrss``) over its resident size
before the call: ``tracemalloc`` measured exactly but slowed the parser 40-fold, which made
the time cap meaningless. A call that stays below an earlier peak of the process is not
measured (it used less than that peak). :data:`COUNTS` counts the inputs tried per target
and outcome; ``tests/fuzz/conftest.py`` prints it at the end of the run.
"""

from __future__ import annotations

import gc
import os
import resource
import time
from collections import Counter
from typing import Any

import pytest
from hypothesis import event

import fpgroups as fg

#: CPU seconds one reader call may take (before the per-letter allowance). The issue's 1 s is
#: doubled because CPU time inflates on the shared machine: an input that the fuzzer reported
#: at 1.18 s takes 0.055 s alone.
CPU_SECONDS = 2.0
#: bytes one reader call may hold at its peak (before the per-letter allowance)
PEAK_BYTES = 200 * 2**20
#: allowance per generator or relator letter of a returned presentation or word
CPU_PER_LETTER = 1e-5   # 0.4 us measured unloaded; the machine is shared
BYTES_PER_LETTER = 200

#: (target, outcome) -> number of inputs; outcome is "ok" or the error class name
COUNTS: Counter = Counter()


def _size(result: Any) -> int:
    if isinstance(result, fg.Presentation):
        return result.n_generators + result.total_length()
    if isinstance(result, fg.Word):
        return len(result)
    return 0


def _rss() -> int:
    """Return the resident size of this process in bytes (Linux ``/proc``; 0 elsewhere)."""
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def _peak() -> int:
    """Return the peak resident size of this process in bytes."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def guarded(target: str, call, *args, **kwargs) -> Any:
    """Run ``call(*args, **kwargs)``: return its result, or None after a typed error.

    Fails the example (with the input in the message) on any other exception or when the
    caps are exceeded.
    """
    # objects alive now (hypothesis' own state) are frozen out of the cyclic collector, so a
    # collection during the call costs what the reader allocated, not the harness's heap
    gc.freeze()
    before, peak_before = _rss(), _peak()
    t0 = time.process_time()
    result, outcome = None, "ok"
    try:
        result = call(*args, **kwargs)
    except fg.FPGroupsError as e:
        outcome = type(e).__name__
    except BaseException as e:  # noqa: BLE001  (what the fuzzer is looking for)
        if isinstance(e, KeyboardInterrupt):
            raise
        shown = ", ".join([repr(a)[:300] for a in args] +
                          [f"{k}={v!r:.300}" for k, v in kwargs.items()])
        pytest.fail(f"{target}({shown}) raised the untyped {type(e).__name__}: {e!s:.300}")
    finally:
        cpu = time.process_time() - t0
        peak = _peak()
        gc.unfreeze()
        # below an earlier peak (another test's) the rise is not measurable: count it as 0
        used = peak - before if peak > peak_before else 0
    COUNTS[target, outcome] += 1
    event(f"{target}: {outcome}")
    size = _size(result)
    cpu_cap = CPU_SECONDS + CPU_PER_LETTER * size
    mem_cap = PEAK_BYTES + BYTES_PER_LETTER * size
    if cpu > cpu_cap or used > mem_cap:
        shown = ", ".join(repr(a)[:300] for a in args)
        pytest.fail(f"{target}({shown}) took {cpu:.2f} s CPU (cap {cpu_cap:.2f}) and "
                    f"{used / 2**20:.1f} MB (cap {mem_cap / 2**20:.1f}); outcome "
                    f"{outcome}")
    return result


def summary() -> list[str]:
    """Return one line per target: inputs tried, and how many gave each outcome."""
    targets = sorted({t for t, _ in COUNTS})
    lines = []
    for t in targets:
        outcomes = {o: n for (tt, o), n in COUNTS.items() if tt == t}
        total = sum(outcomes.values())
        parts = ", ".join(f"{o} {n}" for o, n in sorted(outcomes.items(), key=lambda x: -x[1]))
        lines.append(f"{t}: {total} inputs ({parts})")
    return lines
