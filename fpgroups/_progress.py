"""Progress bars (tqdm) for long runs that stay quiet when stderr is not a terminal.

:func:`progress_bar` counts tasks or steps; :func:`budget_bar` shows the share of a time
budget used while a bounded search runs (the Dehn counterexample search, an ordering
search). Both fall back to silence when ``tqdm`` (the ``progress`` extra) is missing, and
are silent by default in pipes, scripts and CI logs.

Examples
--------
>>> bar = progress_bar(3, "demo", enabled=False)
>>> bar.update(1); bar.close()
>>> with budget_bar(0.1, "search", enabled=False):
...     pass
"""

from __future__ import annotations

import sys
import threading
import time
from contextlib import contextmanager
from collections.abc import Iterator

__all__ = ["progress_bar", "budget_bar", "stderr_is_terminal", "completion_progress"]


def progress_bar(total: float | None, desc: str, enabled: bool | None = None,
                 unit: str = " tasks"):
    """Return a tqdm bar on stderr, or a silent stand-in with the same ``update``/``close``.

    With ``enabled=None`` the bar is shown only when stderr is a terminal and ``tqdm``
    is installed.
    """
    if enabled is None:
        enabled = stderr_is_terminal()
    if enabled:
        try:
            from tqdm import tqdm
        except ImportError:
            enabled = False
        else:
            return tqdm(total=total, desc=desc, unit=unit, leave=False, file=sys.stderr)
    return _NoBar()


@contextmanager
def budget_bar(seconds: float, desc: str, enabled: bool | None = None) -> Iterator[None]:
    """Show the seconds used out of ``seconds`` while the ``with`` body runs."""
    bar = progress_bar(round(float(seconds), 1), desc, enabled, unit="s")
    if isinstance(bar, _NoBar):
        yield
        return
    done = threading.Event()

    def tick():
        start = time.monotonic()
        while not done.wait(0.2):
            bar.n = min(round(time.monotonic() - start, 1), bar.total)
            bar.refresh()
    thread = threading.Thread(target=tick, daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()
        bar.close()


def stderr_is_terminal() -> bool:
    """Return True when stderr is an interactive terminal."""
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


class _NoBar:
    n = 0
    total = None

    def update(self, n: int = 1) -> None:
        pass

    def set_postfix(self, *args, **kwargs) -> None:
        pass

    def refresh(self) -> None:
        pass

    def close(self) -> None:
        pass


def completion_progress(progress):
    """Return the progress callback of a Knuth-Bendix run.

    That is ``progress`` itself when callable, None when False, else a tqdm bar (rules
    processed, pending pairs) when stderr is a terminal and tqdm is installed.
    """
    if progress is False:
        return None
    if callable(progress):
        return progress
    if not stderr_is_terminal():
        return None
    try:
        from tqdm import tqdm  # optional extra
    except (ImportError, AttributeError, ValueError):
        return None

    class _Bar:
        def __init__(self):
            self.bar = None

        def __call__(self, kb):
            if self.bar is None:
                self.bar = tqdm(desc="knuth-bendix", unit=" rules processed", leave=False)
            self.bar.set_postfix(rules=len(kb.rules), pending=len(kb._heap))
            self.bar.update(1)

        def close(self):
            if self.bar is not None:
                self.bar.close()
    return _Bar()
