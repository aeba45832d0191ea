"""CoordinationSpace(n) derives its relators within ``max_seconds`` (issue 13, item 10).

Before: no budget at all (N = 8 took about 65 s on the reference machine).
"""

import pickle
import time

import pytest

import fpgroups as fg
from topo.coordination import CoordinationSpace


def test_the_derivation_keeps_its_budget_and_raises_a_typed_error():
    space = CoordinationSpace(8, max_seconds=0.5)
    t0 = time.perf_counter()
    with pytest.raises(fg.BudgetExceededError, match="max_seconds=0.5") as info:
        _ = space.presentation
    assert time.perf_counter() - t0 < 1.1 * 0.5 + 0.2
    assert info.value.budget == "max_seconds=0.5"
    assert "presentation" not in space._cache      # nothing half-built is kept


def test_a_sufficient_budget_gives_the_same_presentation():
    assert CoordinationSpace(4, max_seconds=60).presentation == CoordinationSpace(4).presentation


@pytest.mark.parametrize("bad", [-1, float("nan"), float("inf"), "1", True])
def test_bad_budgets_are_refused_naming_the_argument(bad):
    with pytest.raises(fg.InvalidArgumentError, match="max_seconds"):
        CoordinationSpace(3, max_seconds=bad)


def test_the_budget_survives_pickling():
    space = pickle.loads(pickle.dumps(CoordinationSpace(8, max_seconds=0.2)))
    with pytest.raises(fg.BudgetExceededError):
        _ = space.presentation
