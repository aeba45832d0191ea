"""Word-problem solvers: the common interface, the free-group solver, and the front door.

Every solver answers in the generators of the presentation it was built for and says how
much its answers are worth:

- ``canonical``: ``normal_form`` is a canonical representative (equal elements give equal
  normal forms), so normal forms can be hashed and compared directly.
- ``complete``: True when ``is_identity``/``equal`` decide the word problem (a ``False``
  answer is then a proof of inequality); False or None when not known to be complete, in
  which case a negative answer is returned as ``None`` ("not shown"), never as ``False``.
- ``method``: the algorithm ('free', 'dehn', 'knuth-bendix', ...).
- ``certificate``: the evidence for ``complete`` (a theorem's name, a confluent system...).

The front door :func:`word_problem` tries, in order: free reduction; the standard forms of
recognized groups (``Z^m x F_k``; Garside's normal form for Artin's B_n and P_n);
Knuth-Bendix under an ordering search on the Tietze-simplified presentation, on P itself
and on the simplified one with a generator added (:class:`RewritingSolver`, through an
:class:`IsomorphicSolver` when the system is for another presentation); Dehn's algorithm
when proven complete; and last Dehn's algorithm with ``complete=None`` and an
:class:`IncompleteSolverWarning`.

Examples
--------
>>> import fpgroups as fg
>>> s = FreeSolver(fg.Presentation.parse("<a, b>"))
>>> s.method, s.canonical, s.complete
('free', True, True)
>>> s.equal("a b b^-1", "a"), s.is_identity("a b")
(True, False)
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

from ..errors import SolverError, VerificationError
from ..homomorphism import Isomorphism
from ..presentation import Presentation, WordInput
from ..words import Word

__all__ = ['Solver', 'FreeSolver', 'IsomorphicSolver', 'IncompleteSolverWarning']


class Solver(ABC):
    """Interface of every word-problem solver.

    Subclasses implement :meth:`_reduce` (a word to a representative of its element)
    and set the class or instance attributes ``canonical``, ``complete``, ``method``.
    """

    canonical: bool = False
    complete: bool | None = None
    method: str = ""

    _is_frozen: bool = False

    def __init__(self, presentation: Presentation):
        if not isinstance(presentation, Presentation):
            raise SolverError(
                f"a solver needs an fpgroups.Presentation, got {type(presentation).__name__}")
        self.presentation = presentation

    def __setattr__(self, name: str, value: Any) -> None:
        if self._is_frozen:
            raise AttributeError(f"{type(self).__name__} is frozen (it may be shared through "
                                 f"the front door's cache): cannot set {name!r}")
        object.__setattr__(self, name, value)

    def _frozen(self) -> Solver:
        """Make this solver (and the solvers it wraps) read-only; returns ``self``."""
        for value in list(vars(self).values()):
            if isinstance(value, Solver):
                value._frozen()
        object.__setattr__(self, "_is_frozen", True)
        return self

    @property
    def certificate(self) -> Any:
        """The evidence behind ``complete`` (None when nothing is proven)."""
        return None

    @abstractmethod
    def _reduce(self, word: Word) -> Word:
        """Reduce a (range-checked) word of the presentation."""

    def normal_form(self, w: WordInput) -> Word:
        """Return a representative of the element of ``w`` (canonical when ``self.canonical``)."""
        return self._reduce(self.presentation.word(w))

    def is_identity(self, w: WordInput) -> bool | None:
        """Return True if ``w`` is proven trivial; False only if proven nontrivial; else None."""
        if not self.normal_form(w):
            return True
        return False if self.complete is True else None

    def equal(self, u: WordInput, v: WordInput) -> bool | None:
        """Return True if proven ``u == v``; False only if proven ``u != v``; else None."""
        P = self.presentation
        uw, vw = P.word(u), P.word(v)
        if self.canonical and self.complete is True:
            return self._reduce(uw) == self._reduce(vw)
        return self.is_identity(uw * vw.inverse())

    def __repr__(self) -> str:
        return (f"<{type(self).__name__} method={self.method!r} canonical={self.canonical} "
                f"complete={self.complete} for {self.presentation}>")


class FreeSolver(Solver):
    """Free reduction: canonical and complete on a presentation with no relators.

    Raises
    ------
    SolverError
        If the presentation has a nontrivial relator (its group may not be free).

    Examples
    --------
    >>> import fpgroups as fg
    >>> s = FreeSolver(fg.Presentation.parse("<x, y>"))
    >>> s.normal_form("x y y^-1 x")
    Word([1, 1])
    """

    canonical = True
    complete = True
    method = "free"

    def __init__(self, presentation: Presentation):
        super().__init__(presentation)
        if not presentation.is_free():
            raise SolverError(
                "FreeSolver needs a presentation without relators; use fg.word_problem(P) "
                "for a group with relations")

    @property
    def certificate(self) -> str:
        """Why the solver is complete: the group is free."""
        return "no relators: the group is free and freely reduced words are its normal forms"

    def _reduce(self, word: Word) -> Word:
        return word  # Words are always freely reduced


class IsomorphicSolver(Solver):
    """A solver for ``P`` through an isomorphism ``P -> Q`` and a solver for ``Q``.

    ``normal_form(w)`` is ``iso.inverse(inner.normal_form(iso(w)))``: a word in P's own
    generators, canonical when the inner solver is (equal elements of P have equal images
    in Q, so equal inner normal forms). ``is_identity`` asks the inner solver about
    ``iso(w)``, which is trivial exactly when ``w`` is (``iso`` is an isomorphism, proven
    by the explicit Tietze proofs that ``iso.verify()`` checks: the constructor runs that
    check and refuses an isomorphism it cannot prove).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b, c | a b c^-1, [a, b]>")
    >>> Q, iso = fg.simplify(P)
    >>> s = IsomorphicSolver(P, iso, fg.RewritingSolver(fg.knuth_bendix(Q)))
    >>> s.equal("c", "b a"), s.canonical, s.method
    (True, True, 'knuth-bendix')
    """

    def __init__(self, presentation: Presentation, isomorphism, inner: Solver):
        super().__init__(presentation)
        if not isinstance(isomorphism, Isomorphism) or not isinstance(inner, Solver):
            raise SolverError(f"IsomorphicSolver needs an Isomorphism and a Solver, got "
                              f"{type(isomorphism).__name__} and {type(inner).__name__}")
        if isomorphism.source != presentation or isomorphism.target != inner.presentation:
            raise SolverError("the isomorphism must go from the presentation to the inner "
                              "solver's presentation")
        # the answers are only as good as the isomorphism: prove it here (explicit proofs,
        # or the inner solver for words of its own presentation), or refuse
        try:
            isomorphism.verify(strict=True,
                               solver=lambda R: inner if R == inner.presentation else None)
        except VerificationError as e:
            raise SolverError(f"the isomorphism is not proven, so it cannot carry the inner "
                              f"solver's answers: {e}") from None
        self.isomorphism = isomorphism
        self.inner = inner
        self.canonical = inner.canonical
        self.complete = inner.complete
        self.method = inner.method

    @property
    def certificate(self) -> Any:
        """The inner solver's certificate, with the isomorphism added."""
        inner = self.inner.certificate
        if isinstance(inner, dict):
            return {**inner, "isomorphism": self.isomorphism}
        return {"inner": inner, "isomorphism": self.isomorphism}

    def _reduce(self, word: Word) -> Word:
        return self.isomorphism.inverse(self.inner._reduce(self.isomorphism(word)))

    def is_identity(self, w: WordInput) -> bool | None:
        """Return the inner solver's answer for the image of ``w`` in ``Q``."""
        return self.inner.is_identity(self.isomorphism(self.presentation.word(w)))


class IncompleteSolverWarning(UserWarning):
    """The front door returned a solver that is not known to decide the word problem."""
