"""The runner contract (fpgroups._runner.Runner), checked once for every runner.

Each runner comes with an input it finishes on (for resumption and determinism) and a
hard input it does not finish on quickly (for the budget). Results are compared, never
timings, except the one budget assertion (wall time <= budget * 1.1 + 0.2 s).
"""

import os
import subprocess
import sys
import time

import pytest

import fpgroups as fg
from fpgroups import examples
from fpgroups._runner import STOP_REASONS, Runner
from fpgroups.dehn._diagram_search import DehnSearch
from fpgroups.errors import BudgetExceededError, FPGroupsError
from fpgroups.cosets import CosetEnumeration
from fpgroups.recognition import RecognitionSearch
from fpgroups.rewriting.completion import KnuthBendix
from fpgroups.rewriting.ordering_search import OrderingRace, candidate_orderings, search_orderings
from fpgroups.rewriting.system import RewritingSystem, knuth_bendix
from fpgroups.subgroups import LowIndexSearch


def _P(name):
    return examples.get(name).presentation


def _race(P):
    return OrderingRace((P, o) for o in candidate_orderings(P))


def _kb_outcome(kb):
    return kb.finished, kb.confluent, dict(kb.rules)


def _race_outcome(race):
    kb = race.winner
    return race.winner_index, race.winner_round, None if kb is None else dict(kb.rules)


def _dehn_outcome(search):
    best = search.best()
    return search.phase, search.candidates, None if best is None else (best[0], best[3], best[4])


def _recognition_outcome(search):
    r = search.result
    return None if r is None else (r.name, str(r.standard), str(r.iso.forward) if r.iso else None)


def _low_index_outcome(search):
    return search.finished, sorted((H.index, H.permutations) for H in search.subgroups)


def _cosets_outcome(E):
    T = E.result() if E.finished else None
    return None if T is None else (T.index, T.table.tobytes())


_PSL27 = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^7, [a, b]^4>")
_TRIANGLE_333 = fg.Presentation.parse("<a, b | a^3, b^3, (a b)^3>")   # infinite


# name: (make on an input it finishes on, outcome, make on a hard input)
RUNNERS = {
    "knuth-bendix": (lambda: KnuthBendix(_P("BS12"), "recursive"), _kb_outcome,
                     lambda: KnuthBendix(_P("B4"))),
    "ordering-search": (lambda: _race(_P("surface2")), _race_outcome,
                        lambda: _race(_P("B4"))),
    "dehn-search": (lambda: DehnSearch(_P("Z2"), 8), _dehn_outcome,
                    lambda: DehnSearch(_P("ZxZ2"), 20, 10**9)),
    "recognition": (lambda: RecognitionSearch(_P("robots3")), _recognition_outcome,
                    lambda: RecognitionSearch(_P("P4"), depth=6, beam=50, max_nodes=10**6)),
    "low-index": (lambda: LowIndexSearch(_P("surface2"), 3), _low_index_outcome,
                  lambda: LowIndexSearch(_P("F3"), 12)),
    "coset-enumeration": (lambda: CosetEnumeration(_PSL27), _cosets_outcome,
                          lambda: CosetEnumeration(_TRIANGLE_333)),
}
OWN_BOUNDS = {"max_rules", "max_candidates", "max_cosets"}


@pytest.fixture(params=sorted(RUNNERS))
def runner(request):
    return RUNNERS[request.param]


def _consistent(r: Runner):
    assert r.stopped_by in STOP_REASONS or r.stopped_by in OWN_BOUNDS, r.stopped_by
    assert r.finished == (r.stopped_by == "finished")
    assert r.timed_out == (r.stopped_by == "time")


def test_every_runner_is_a_runner(runner):
    make, _, hard = runner
    assert isinstance(make(), Runner) and isinstance(hard(), Runner)
    r = make()
    assert r.stopped_by is None and r.steps == 0 and not r.finished


def test_run_for_a_tiny_time_then_resume_gives_the_result_of_one_run(runner):
    make, outcome, _ = runner
    one = make()
    one.run()
    _consistent(one)
    assert one.finished and one.stopped_by == "finished"
    split = make()
    split.run_for(1e-4)
    _consistent(split)
    split.run()
    _consistent(split)
    assert split.finished and outcome(split) == outcome(one)
    assert split.steps == one.steps
    split.run()                       # finished: running again does nothing
    assert split.stopped_by == "finished" and outcome(split) == outcome(one)


def test_slices_of_steps_give_the_result_of_one_run(runner):
    make, outcome, _ = runner
    one = make()
    one.run()
    split = make()
    slices = 0
    while not split.finished:
        split.run(max_steps=max(1, one.steps // 7))
        _consistent(split)
        if not split.finished:
            assert split.stopped_by == "steps"
        slices += 1
        assert slices < 1000
    assert slices > 1 and outcome(split) == outcome(one) and split.steps == one.steps


def test_run_until_a_predicate_stops(runner):
    make, _, _ = runner
    r = make()
    calls = []

    def predicate(runner_):
        calls.append(runner_.steps)
        return len(calls) >= 2
    r.run_until(predicate)
    assert r.stopped_by == "predicate" and not r.finished and not r.timed_out
    _consistent(r)
    assert len(calls) == 2
    r.run()                            # and the run resumes to the end
    assert r.finished


def test_the_budget_is_kept_on_a_hard_input(runner):
    _, _, hard = runner
    r = hard()
    budget = 0.3
    t = time.perf_counter()
    r.run_for(budget)
    elapsed = time.perf_counter() - t
    assert elapsed <= budget * 1.1 + 0.2, f"run_for({budget}) took {elapsed:.2f} s"
    assert r.stopped_by == "time" and r.timed_out and not r.finished
    _consistent(r)
    t = time.perf_counter()
    r.run_for(budget)                  # the budget is per run, and kept again
    assert time.perf_counter() - t <= budget * 1.1 + 0.2


def test_bad_budgets_are_refused(runner):
    make, _, _ = runner
    for bad in (-1, "1", True):
        with pytest.raises(FPGroupsError, match="must be a non-negative number"):
            make().run(max_seconds=bad)
        with pytest.raises(FPGroupsError, match="must be a non-negative number"):
            make().run(max_steps=bad)


# -- the drivers keep their budgets ---------------------------------------------------------
@pytest.mark.parametrize("call", [
    lambda: knuth_bendix(_P("B4"), max_seconds=0.3, progress=False),
    lambda: search_orderings(_P("B4"), budget=0.3),
    lambda: fg.check_dehn(_P("ZxZ2"), max_length=20, max_seconds=0.3, max_candidates=10**9),
], ids=["knuth_bendix", "search_orderings", "check_dehn"])
def test_drivers_keep_their_budget(call):
    t = time.perf_counter()
    call()
    elapsed = time.perf_counter() - t
    assert elapsed <= 0.3 * 1.1 + 0.2, f"took {elapsed:.2f} s on a 0.3 s budget"


# -- determinism (part 6): the same input gives the same ordering and rules ----------------
@pytest.mark.parametrize("name", ["robots3", "heisenberg", "surface3"])
def test_the_ordering_search_gives_one_answer(name):
    P = _P(name)
    answers = set()
    for _ in range(10):
        found = search_orderings(P, budget=10.0)
        assert found.confluent
        answers.add((found.ordering.describe(P.generators), found.system.rules))
    assert len(answers) == 1, answers
    found = search_orderings(P, budget=10.0, processes=2)
    assert found.confluent
    # the parallel race splits the candidates between workers, so its winner may differ
    # from one process's, but it is the same on every run
    parallel = {(found.ordering.describe(P.generators), found.system.rules)}
    for _ in range(2):
        again = search_orderings(P, budget=10.0, processes=2)
        parallel.add((again.ordering.describe(P.generators), again.system.rules))
    assert len(parallel) == 1, parallel


def test_robots3_gets_the_wreath_ordering_in_generator_order():
    P = _P("robots3")
    one = search_orderings(P, budget=10.0)
    assert one.ordering.describe(P.generators) == "wreath a A << b B << c C << d D"
    assert len(one.system) == 16
    two = search_orderings(P, budget=10.0, processes=2)
    assert two.ordering == one.ordering
    # the same completion, rebuilt in the parent from the worker's rules: the
    # RewritingSystem constructor adds back the inverse rules that interreduction removed
    assert set(two.system.rules) >= set(one.system.rules)
    extra = set(two.system.rules) - set(one.system.rules)
    assert all(len(lhs) == 2 and not rhs for lhs, rhs in extra)


def test_completion_does_not_depend_on_string_hashing():
    code = ("import fpgroups as fg; from fpgroups.rewriting.completion import KnuthBendix; "
            "kb = KnuthBendix(fg.examples.get('heisenberg').presentation); "
            "kb.run(max_steps=20000); print(sorted(kb.rules.items()), kb.steps)")
    outs = set()
    for seed in ("1", "2", "3"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        outs.add(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                capture_output=True, text=True,
                                cwd=os.path.dirname(os.path.dirname(os.path.dirname(
                                    os.path.abspath(__file__))))).stdout)
    assert len(outs) == 1


# -- on_budget="raise" ----------------------------------------------------------------------
def test_knuth_bendix_raises_with_the_partial_system():
    B4 = _P("B4")
    with pytest.raises(BudgetExceededError, match=r"max_seconds=0\.05") as info:
        knuth_bendix(B4, max_seconds=0.05, on_budget="raise", progress=False)
    partial = info.value.partial
    assert isinstance(partial, RewritingSystem) and not partial.confluent
    assert partial.stopped_by == "max_seconds" and info.value.budget == "max_seconds=0.05"
    with pytest.raises(BudgetExceededError, match="max_rules=30") as info:
        knuth_bendix(B4, max_rules=30, on_budget="raise")
    assert info.value.partial.stopped_by == "max_rules"
    assert isinstance(info.value, fg.SolverError)          # still caught as before
    # finished runs and the caller's own stops do not raise
    assert knuth_bendix(_P("Z2"), on_budget="raise").confluent
    assert knuth_bendix(B4, stop=lambda kb: True, on_budget="raise").stopped_by == "stop"
    # the default returns the partial system, as before
    assert knuth_bendix(B4, max_rules=30).stopped_by == "max_rules"


def test_search_orderings_raises_with_the_partial_search():
    with pytest.raises(BudgetExceededError, match=r"budget=0\.05") as info:
        search_orderings(_P("B4"), budget=0.05, on_budget="raise")
    partial = info.value.partial
    assert not partial.confluent and partial.attempts
    assert search_orderings(_P("BS12"), budget=5.0, on_budget="raise").confluent
    assert not search_orderings(_P("B4"), budget=0.05).confluent


def test_check_dehn_raises_with_the_partial_verdict():
    ZxZ2 = _P("ZxZ2")
    with pytest.raises(BudgetExceededError, match=r"max_seconds=0\.3") as info:
        fg.check_dehn(ZxZ2, max_length=20, max_seconds=0.3, max_candidates=10**9,
                      on_budget="raise")
    assert info.value.partial.complete is None
    assert info.value.partial.searched["stopped"] == "time budget"
    with pytest.raises(BudgetExceededError, match="max_candidates=50"):
        fg.check_dehn(ZxZ2, max_candidates=50, on_budget="raise")
    # a proven answer is returned whatever on_budget says
    assert fg.check_dehn(_P("Z2"), max_length=8, on_budget="raise").complete is False
    assert fg.check_dehn(_P("surface2"), on_budget="raise").complete is True


@pytest.mark.parametrize("call", [
    lambda: knuth_bendix(_P("Z2"), on_budget="ignore"),
    lambda: search_orderings(_P("Z2"), on_budget="ignore"),
    lambda: fg.check_dehn(_P("Z2"), on_budget="ignore"),
])
def test_on_budget_must_be_return_or_raise(call):
    with pytest.raises(FPGroupsError, match="on_budget must be 'return' or 'raise'"):
        call()
