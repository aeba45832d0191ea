"""Shared test configuration: hypothesis profiles and the reference data in ``tests/data``."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from _support.data import DATA

try:
    import pytest_benchmark  # noqa: F401  (the test extra; plain pytest works without it)
except ImportError:
    @pytest.fixture
    def benchmark():
        """Without pytest-benchmark, a benchmark runs once as a plain test."""
        def run(fn, *args, **kwargs):
            return fn(*args, **kwargs)
        run.pedantic = lambda fn, args=(), kwargs=None, **_: fn(*args, **(kwargs or {}))
        return run


@pytest.hookimpl(tryfirst=True)
def pytest_configure(config):
    """Benchmarks run once as tests unless asked for (``--benchmark-enable``/``-only``)."""
    if config.pluginmanager.hasplugin("benchmark") and not (
            config.getoption("benchmark_enable", False)
            or config.getoption("benchmark_only", False)):
        config.option.benchmark_disable = True


# "ci" (the default) is derandomized so that a run is reproducible and CI cannot flake;
# HYPOTHESIS_PROFILE=thorough explores fresh random examples.
settings.register_profile("ci", deadline=None, max_examples=60, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("thorough", deadline=None, max_examples=1000,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """``tests/data``: the reference data, kept in the repository."""
    return DATA


@pytest.fixture(scope="session")
def groups_json(shared_data) -> list[dict]:
    """The entries of ``tests/data/groups.json``."""
    return json.loads((shared_data / "groups.json").read_text())["groups"]
