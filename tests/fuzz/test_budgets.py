"""Budget suite: every budgeted call ends within 1.1 x budget + 0.2 s on long relators.

Issue 13 item 9: ``word_problem(budget=)``, ``check_dehn(max_seconds=)``,
``knuth_bendix(max_seconds=)`` and ``search_orderings(budget=)`` on presentations whose
relators have 10^3..10^4 letters. Each call runs in a child process with an address-space
limit (:data:`MEMORY_LIMIT`) and a kill timeout, so a call that overruns by minutes or asks
for gigabytes (the Dehn automaton's cubic table) fails its test instead of taking the shared
machine with it; the wall time is measured in the child around the call alone (imports
excluded). ``check_dehn`` and ``word_problem`` overran by minutes here before item 9 was
fixed (killed after 20 s); all eight cases keep the budget now.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

#: the budget given to every call, in seconds
BUDGET = 0.5
#: the issue's bound: wall time <= SLACK * budget + GRACE
SLACK, GRACE = 1.1, 0.2
#: the child's address-space limit and kill timeout
MEMORY_LIMIT = 2 * 2**30
KILL_AFTER = 6.0

ROOT = Path(__file__).resolve().parents[2]

_CHILD = textwrap.dedent("""
    import json, random, resource, sys, time
    resource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))
    sys.path.insert(0, {root!r})
    import fpgroups as fg
    from fpgroups.rewriting.ordering_search import search_orderings

    rng = random.Random({length})
    def relator(n):
        letters = []
        while len(letters) < n:
            x = rng.choice([1, -1, 2, -2, 3, -3])
            if not letters or letters[-1] != -x:
                letters.append(x)
        return letters
    P = fg.Presentation(["a", "b", "c"], [relator({length}), relator({length} // 2),
                                          [1, 2, -1, -2]])
    calls = {{
        "word_problem": lambda: fg.word_problem(P, budget={budget}, cache=False),
        "check_dehn": lambda: fg.check_dehn(P, max_seconds={budget}),
        "knuth_bendix": lambda: fg.knuth_bendix(P, max_seconds={budget}),
        "search_orderings": lambda: search_orderings(P, budget={budget}),
    }}
    t0 = time.perf_counter()
    try:
        calls[{call!r}]()
        outcome = "returned"
    except fg.FPGroupsError as e:
        outcome = type(e).__name__
    except MemoryError:
        outcome = "MemoryError"
    print(json.dumps({{"seconds": time.perf_counter() - t0, "outcome": outcome}}))
""")


def _run(call: str, length: int) -> dict:
    code = _CHILD.format(limit=MEMORY_LIMIT, root=str(ROOT), length=length, budget=BUDGET,
                         call=call)
    try:
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              timeout=KILL_AFTER, cwd=ROOT)
    except subprocess.TimeoutExpired:
        return {"seconds": float("inf"), "outcome": f"killed after {KILL_AFTER} s"}
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        return {"seconds": float("inf"), "outcome": f"exit {done.returncode}: {last}"}
    return json.loads(done.stdout.strip().splitlines()[-1])


CASES = [
    pytest.param("knuth_bendix", 1000, id="knuth_bendix-1e3"),
    pytest.param("knuth_bendix", 10000, id="knuth_bendix-1e4"),
    pytest.param("search_orderings", 1000, id="search_orderings-1e3"),
    pytest.param("search_orderings", 10000, id="search_orderings-1e4"),
    pytest.param("check_dehn", 1000, id="check_dehn-1e3"),
    pytest.param("check_dehn", 10000, id="check_dehn-1e4"),
    pytest.param("word_problem", 1000, id="word_problem-1e3"),
    pytest.param("word_problem", 10000, id="word_problem-1e4"),
]


@pytest.mark.parametrize("call, length", CASES)
def test_budget_is_kept_on_long_relators(call, length):
    result = _run(call, length)
    bound = SLACK * BUDGET + GRACE
    assert result["seconds"] <= bound, (
        f"{call}(relators of {length} letters, budget {BUDGET} s) took "
        f"{result['seconds']:.2f} s (bound {bound:.2f} s); outcome {result['outcome']}")
