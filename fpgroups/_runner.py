"""The runner contract: one shape for every procedure that may not terminate.

Knuth-Bendix completion, the ordering search, the Dehn completeness search and
recognition's beam search may run for ever (or for longer than anyone waits), so each is
a :class:`Runner`: an object holding the state of the work, advanced by :meth:`Runner.run`,
:meth:`Runner.run_for` and :meth:`Runner.run_until`, each of which stops at a bound and can
be called again to continue where it stopped. The shape follows libsemigroups' ``Runner``.

Budgets come in two units. *Seconds* (``max_seconds``) are wall-clock time and are kept
inside long steps too. *Steps* (``max_steps``) are units of work that each runner defines
(letters rewritten, candidates tested, presentations generated): a run bounded by steps
stops at the same point on every machine, so a schedule measured in steps (the ordering
search's time slices) gives the same answer on every run.

Why a run last stopped is :attr:`Runner.stopped_by`, one of

``None``
    never run;
``'finished'``
    the work is done (:attr:`Runner.finished` is True); running again does nothing;
``'time'``
    the ``max_seconds`` budget ran out (:attr:`Runner.timed_out` is True);
``'steps'``
    the ``max_steps`` budget ran out;
``'predicate'``
    ``run_until``'s predicate returned True;
a runner's own bound, named by its parameter
    ``'max_rules'`` (:class:`~fpgroups.rewriting.completion.KnuthBendix`),
    ``'max_candidates'`` (the Dehn search), ...: the runner will not go further under
    this bound (running again stops at once).

After any run, ``finished`` is True exactly when ``stopped_by == 'finished'``.

Examples
--------
>>> class Countdown(Runner):
...     '''Count from n down to 0, one step at a time.'''
...     def __init__(self, n):
...         super().__init__()
...         self.n = n
...     @property
...     def finished(self):
...         return self.n == 0
...     def _step(self):
...         self.n -= 1
...         self.steps += 1
>>> c = Countdown(10)
>>> c.run(max_steps=3)
>>> c.n, c.stopped_by, c.finished
(7, 'steps', False)
>>> c.run_until(lambda r: r.n <= 5)
>>> c.n, c.stopped_by
(5, 'predicate')
>>> c.run_for(1.0)
>>> c.n, c.stopped_by, c.finished, c.timed_out
(0, 'finished', True, False)
"""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from typing import TypeVar

from .errors import BudgetExceededError, InvalidArgumentError

# the runner itself, so run_until's callbacks see its own type (a KnuthBendix, ...)
_R = TypeVar("_R", bound="Runner")

__all__ = ["Runner", "OutOfBudget", "check_on_budget", "budget_exceeded", "deadline_after",
           "seconds_left", "past"]

#: The reasons every runner may give in ``stopped_by`` (runners add their own bounds).
STOP_REASONS = ("finished", "time", "steps", "predicate")


class OutOfBudget(Exception):
    """Raised inside a long step when the run's time or step budget has run out.

    The runner catches it and stops with ``stopped_by = reason``; the step must leave
    its state so that the next run resumes it (see ``KnuthBendix``'s rewriting).
    """

    def __init__(self, reason: str = "time"):
        super().__init__(reason)
        self.reason = reason


class Runner(ABC):
    """Abstract base of resumable procedures bounded by time, steps or a predicate.

    A subclass defines :attr:`finished` and :meth:`_step` (one unit of work, which adds
    what it did to ``self.steps`` and may call :meth:`_check_budget` inside long loops),
    and may define :meth:`_bound` (its own bound, checked between steps).

    Attributes
    ----------
    stopped_by : str or None
        Why the last run stopped (see the module's vocabulary).
    steps : int
        Units of work done over all runs (each runner says what a unit is).
    elapsed : float
        Seconds spent in runs, over all runs.
    """

    def __init__(self) -> None:
        self.stopped_by: str | None = None
        self.steps = 0
        self.elapsed = 0.0
        self._deadline: float | None = None     # perf_counter() value, during a run
        self._step_limit: int | None = None     # a value of self.steps, during a run

    # -- what a subclass provides ------------------------------------------------------
    @property
    @abstractmethod
    def finished(self) -> bool:
        """True when the work is done (not merely stopped by a bound)."""

    @abstractmethod
    def _step(self) -> None:
        """Do one unit of work (resumable if it raises :class:`OutOfBudget`)."""

    def _bound(self) -> str | None:
        """Return the name of the runner's own bound when it is reached, else None."""
        return None

    def _after_run(self) -> None:  # noqa: B027 (an optional hook, empty by default)
        """Do the bookkeeping at the end of every run (a hook; nothing by default)."""

    # -- the contract ----------------------------------------------------------------------
    @property
    def timed_out(self) -> bool:
        """True when the last run stopped because its time budget ran out."""
        return self.stopped_by == "time"

    def run(self, max_seconds: float | None = None, *, max_steps: int | None = None) -> None:
        """Run until finished or a bound stops it (``max_seconds``, ``max_steps``, own bounds).

        .. warning:: Without a bound, a runner whose procedure does not terminate runs
           for ever; pass ``max_seconds`` or ``max_steps``.
        """
        self.run_until(None, max_seconds, max_steps=max_steps)

    def run_for(self, seconds: float) -> None:
        """Run for at most ``seconds`` of wall-clock time (then resumable)."""
        self.run_until(None, seconds)

    def run_until(self: _R, predicate: Callable[[_R], bool] | None,
                  max_seconds: float | None = None,
                  progress: Callable[[_R], None] | None = None, *,
                  max_steps: int | None = None) -> None:
        """Run until finished, ``predicate(self)`` is true, or a budget runs out.

        Parameters
        ----------
        predicate : callable or None
            Called between steps; True stops the run (``stopped_by='predicate'``).
        max_seconds : float, optional
            Wall-clock budget of this run (``stopped_by='time'``), kept inside long steps.
        progress : callable, optional
            Called with the runner about 5 times a second.
        max_steps : int, optional
            Work budget of this run in the runner's units (``stopped_by='steps'``).
        """
        for name, value in (("max_seconds", max_seconds), ("max_steps", max_steps)):
            if value is not None and (isinstance(value, bool) or
                                      not isinstance(value, (int, float)) or value < 0):
                raise InvalidArgumentError(f"{name} must be a non-negative number or None, got "
                                    f"{value!r}")
        start = time.perf_counter()
        self._deadline = None if max_seconds is None else start + max_seconds
        self._step_limit = None if max_steps is None else self.steps + int(max_steps)
        self.stopped_by = None
        last_progress = start
        try:
            while True:
                if self.finished:
                    self.stopped_by = "finished"
                    break
                reason = self._budget_spent() or self._bound()
                if reason is None and predicate is not None and predicate(self):
                    reason = "predicate"
                if reason is not None:
                    self.stopped_by = reason
                    break
                self._step()
                if progress is not None:
                    now = time.perf_counter()
                    if now - last_progress > 0.2:
                        progress(self)
                        last_progress = now
        except OutOfBudget as out:
            self.stopped_by = out.reason
        finally:
            self._deadline = None
            self._step_limit = None
            self.elapsed += time.perf_counter() - start
        self._after_run()

    # -- helpers for subclasses ------------------------------------------------------------
    def _budget_spent(self) -> str | None:
        """Return 'steps' or 'time' when this run's budget has run out, else None."""
        if self._step_limit is not None and self.steps >= self._step_limit:
            return "steps"
        if self._deadline is not None and time.perf_counter() >= self._deadline:
            return "time"
        return None

    def _check_budget(self) -> None:
        """Raise :class:`OutOfBudget` when this run's budget has run out (for long steps)."""
        reason = self._budget_spent()
        if reason is not None:
            raise OutOfBudget(reason)

    def _steps_left(self) -> int | None:
        """Return the steps this run may still take (None: unbounded)."""
        return None if self._step_limit is None else max(0, self._step_limit - self.steps)

    def _seconds_left(self) -> float | None:
        """Return the seconds this run may still take (None: unbounded; never negative)."""
        return None if self._deadline is None else max(0.0, self._deadline - time.perf_counter())


# -- on_budget="return" | "raise": the drivers' choice when a budget runs out ---------------
ON_BUDGET = ("return", "raise")


def check_on_budget(on_budget: object) -> None:
    """Refuse an ``on_budget`` argument other than ``'return'`` or ``'raise'``.

    Examples
    --------
    >>> check_on_budget("raise")
    >>> check_on_budget("ignore")
    Traceback (most recent call last):
    ...
    fpgroups.errors.InvalidArgumentError: on_budget must be 'return' or 'raise', got 'ignore'
    """
    if on_budget not in ON_BUDGET:
        raise InvalidArgumentError(f"on_budget must be 'return' or 'raise', got {on_budget!r}")


def budget_exceeded(message: str, partial: object, budget: str) -> BudgetExceededError:
    """Return a :class:`~fpgroups.errors.BudgetExceededError` carrying the partial result.

    Attributes set on the error: ``partial`` (what the procedure had when it stopped, the
    result ``on_budget='return'`` would have returned) and ``budget`` (which bound ran
    out, e.g. ``'max_seconds=0.5'``).

    Examples
    --------
    >>> err = budget_exceeded("out of time (max_seconds=1)", partial=[1, 2], budget="max_seconds=1")
    >>> err.partial, err.budget, str(err)
    ([1, 2], 'max_seconds=1', 'out of time (max_seconds=1)')
    """
    err = BudgetExceededError(message, partial, budget)
    return err


# -- deadlines: one wall-clock bound passed down through calls that are not runners ---------
def deadline_after(max_seconds: float | None, name: str = "max_seconds") -> float | None:
    """Return the ``time.perf_counter()`` value at which ``max_seconds`` from now ends.

    None means no bound. A value that is not a non-negative number raises
    :class:`~fpgroups.errors.InvalidArgumentError` naming ``name``.

    Examples
    --------
    >>> deadline_after(None) is None
    True
    >>> deadline_after(-1)
    Traceback (most recent call last):
    ...
    fpgroups.errors.InvalidArgumentError: max_seconds must be a non-negative number or None, got -1
    """
    if max_seconds is None:
        return None
    if (isinstance(max_seconds, bool) or not isinstance(max_seconds, (int, float))
            or not max_seconds >= 0 or max_seconds == float("inf")):
        raise InvalidArgumentError(f"{name} must be a non-negative number or None, got "
                                   f"{max_seconds!r}")
    return time.perf_counter() + max_seconds


def seconds_left(deadline: float | None) -> float | None:
    """Return the seconds until ``deadline`` (never negative; None: no deadline)."""
    return None if deadline is None else max(0.0, deadline - time.perf_counter())


def past(deadline: float | None) -> bool:
    """Return True when ``deadline`` (a ``perf_counter`` value or None) has passed."""
    return deadline is not None and time.perf_counter() >= deadline
