"""The fuzz suite prints how many inputs each reader was given, and what came back."""

from __future__ import annotations

import _fuzzkit


def pytest_terminal_summary(terminalreporter):
    """Print the inputs tried per fuzz target (issue 13 asks for the numbers)."""
    lines = _fuzzkit.summary()
    if lines:
        terminalreporter.section("fuzz inputs per target")
        for line in lines:
            terminalreporter.write_line(line)
