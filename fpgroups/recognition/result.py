"""The answer of a recognizer: a name, the standard presentation and a verified isomorphism."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..homomorphism import Isomorphism
from ..presentation import Presentation

__all__ = ["Recognition"]


@dataclass(frozen=True)
class Recognition:
    """The result of :func:`recognize`.

    Attributes
    ----------
    name : str or None
        ``'1'``, ``'Z'``, ``'F2'``, ``'Z^3'``, ``'Z x F2'``, ``'Z^2 x F3'``,
        ``'Z/2 * Z/3'``, ``'surface genus 2'``, ``'T(2,3)'``...; None when not recognized.
    standard : Presentation or None
        The standard presentation of that group.
    iso : Isomorphism or None
        From the given presentation to ``standard``; already verified.
    abelian_invariants : tuple
    reason : str
        How it was recognized, or why not.
    """

    name: str | None
    standard: Presentation | None
    iso: Isomorphism | None
    abelian_invariants: tuple = ()
    reason: str = ""
    verification: object = field(default=None, compare=False)

    @property
    def recognized(self) -> bool:
        """True when a name was found (and its isomorphism verified)."""
        return self.name is not None
