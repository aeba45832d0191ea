"""Argument checks shared by planning's entry points: one message per kind of bad value.

Each check returns the value in the form the caller uses (a float array, an int, a float)
or raises the planning error the caller names, with the argument's name in the message
and the offending value as the error's ``value``. Non-finite coordinates (NaN, inf) are
refused everywhere a coordinate enters planning: a NaN compares false with everything,
so it would otherwise pick vertex 0 as its nearest vertex, pass free-space tests that
are written as "not inside", or switch a collision test off.

Examples
--------
>>> finite_array([[0.0, 1.0]], "start").tolist()
[[0.0, 1.0]]
>>> try:
...     finite_array([float("nan"), 1.0], "start")
... except InvalidQueryError as e:
...     print(e)
start must have finite coordinates, got [nan, 1.0]
>>> positive_int(3, "k")
3
>>> try:
...     positive_int(2.7, "k")
... except InvalidQueryError as e:
...     print(e)
k must be a positive integer, got 2.7
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .errors import InvalidQueryError, PlanningError

__all__ = ["finite_array", "positive_int", "positive_float", "cost_bound", "MAX_SHOWN"]

#: how many entries of a bad array a message shows
MAX_SHOWN = 6


def _shown(a: np.ndarray) -> str:
    flat = a.reshape(-1)
    if flat.size <= MAX_SHOWN:
        return str(a.tolist())
    return f"an array of shape {a.shape} (first bad entry {flat[~np.isfinite(flat)][0]})"


def finite_array(value, name: str, error: type[PlanningError] = InvalidQueryError,
                 ) -> np.ndarray:
    """Return ``value`` as a float array with finite entries, or raise ``error``.

    Parameters
    ----------
    value : array_like
        Coordinates (a point, a path, vertex positions).
    name : str
        The argument's name, for the message.
    error : PlanningError subclass
        Raised on a value that is not numbers or has a NaN or infinite entry.
    """
    if isinstance(value, (str, bytes)) or value is None:
        raise error(f"{name} must be an array of numbers, got {value!r}", value)
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise error(f"{name} must be an array of numbers, got {value!r}", value) from None
    if not np.isfinite(a).all():
        raise error(f"{name} must have finite coordinates, got {_shown(a)}", a.tolist()
                    if a.size <= MAX_SHOWN else a.shape)
    return a


def positive_int(value, name: str, error: type[PlanningError] = InvalidQueryError,
                 minimum: int = 1) -> int:
    """Return ``value`` as an int ``>= minimum``, or raise ``error``.

    Integers only (numpy integers too): not bools, floats (``2.7``, ``nan``) or text
    (``"3"``), which ``int()`` would silently convert.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) \
            or int(value) < minimum:
        kind = "a positive integer" if minimum == 1 else f"an integer >= {minimum}"
        raise error(f"{name} must be {kind}, got {value!r}", value)
    return int(value)


def positive_float(value, name: str, error: type[PlanningError] = InvalidQueryError,
                   ) -> float:
    """Return ``value`` as a finite float ``> 0``, or raise ``error``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real) \
            or not math.isfinite(float(value)) or not float(value) > 0:
        raise error(f"{name} must be a positive finite number, got {value!r}", value)
    return float(value)


def cost_bound(value, name: str, error: type[PlanningError] = InvalidQueryError) -> float:
    """Return ``value`` as a float ``>= 0`` (``inf`` allowed: no bound), or raise ``error``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real) \
            or not float(value) >= 0:
        raise error(f"{name} must be a nonnegative number (inf: no bound), got {value!r}",
                    value)
    return float(value)
