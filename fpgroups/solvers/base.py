"""Word-problem solvers: the common interface, the free-group solver, and the front door.

Every solver answers in the generators of the presentation it was built for and says how
much its answers are worth:

- ``canonical``: ``normal_form`` is a canonical representative (equal elements give equal
  normal forms), so normal forms can be hashed and compared directly.
- ``complete``: True when ``is_identity``/``equal`` decide the word problem (a ``False``
  answer is then a proof of inequality); False or None when not known to be complete, in
  which case a negative answer is ``None`` ("not shown"), unless a separating quotient
  proves it (below): never a bare ``False``.
- ``method``: the algorithm ('free', 'dehn', 'knuth-bendix', ...).
- ``certificate``: the evidence for ``complete`` (a theorem's name, a confluent system...).

**Three-valued answers.** ``is_identity(w)`` and ``equal(u, v)`` return True only with a
proof that the words are equal (the solver reduced ``u v^-1`` to the empty word by
relator applications, or compared canonical normal forms of a complete solver); False
only with a proof that they differ: a complete canonical solver's answer, or a
*separating quotient* (a homomorphism to an abelian or finite group that sends the two
words to different elements, :class:`fpgroups.SeparatingQuotient`), which any solver
handed out by the front door looks for when its own method cannot decide, within the
budget of its ``separation`` oracle; and None only when neither was found.
``decide(u, v)`` returns the answer with its evidence (a :class:`Decision`), and
``decided(u, v)`` tells whether the answer carries a certificate. ``complete`` stays the
solver's own claim: an incomplete solver with a separation oracle answers False where a
certificate is found, and None elsewhere.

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
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..errors import SolverError, VerificationError
from ..homomorphism import Isomorphism
from ..presentation import Presentation, WordInput
from ..words import Word

__all__ = ['Solver', 'Decision', 'FreeSolver', 'IsomorphicSolver', 'IncompleteSolverWarning']


@dataclass(frozen=True)
class Decision:
    """An answer to ``u == v`` with its evidence.

    Attributes
    ----------
    value : bool or None
        True: proven equal; False: proven different; None: not decided.
    certificate : Any
        For True, how it was proven: an explicit proof where the solver gives one (Dehn's
        algorithm: a :class:`~fpgroups.dehn.algorithm.DehnReduction`, whose ``check()``
        re-checks its product of conjugates of relators), else a description
        (``'reduced to the empty word by <method>'``, ``'equal normal forms of
        <method>'``); for False, either the complete solver's
        ``certificate`` (``by`` is its method) or a :class:`fpgroups.SeparatingQuotient`
        (``by`` is ``'separation'``; re-check it with its ``verify()``); None for None.
    by : str
        What decided: the solver's method, ``'separation'``, or ``''`` (undecided).
    """

    value: bool | None
    certificate: Any = None
    by: str = ""

    def describe(self) -> str:
        """Return one line: the value and the kind of its certificate."""
        if self.value is None:
            return "None (neither a proof of equality nor a separating quotient was found)"
        if self.by == "separation":
            return f"{self.value} ({self.certificate.describe()})"
        if self.value and not isinstance(self.certificate, str):
            n = len(self.certificate.proof.factors)
            return (f"True (reduced to the empty word by {self.by!r}, with an explicit proof: "
                    f"a product of {n} conjugate{'s' if n != 1 else ''} of relators)")
        if self.value:
            return f"True ({self.certificate})"
        return f"False (decided by the complete solver {self.by!r})"


#: A separation oracle: ``(u, v) -> certificate or None`` for two words of the solver's
#: presentation (the front door attaches one; see :meth:`Solver.decide`).
SeparationOracle = Callable[[Word, Word], Any]


class Solver(ABC):
    """Interface of every word-problem solver.

    Subclasses implement :meth:`_reduce` (a word to a representative of its element)
    and set the class or instance attributes ``canonical``, ``complete``, ``method``.

    ``is_identity`` and ``equal`` are three-valued (see the module docstring): True with a
    proof of equality, False with a proof of difference (a complete solver, or a
    separating quotient from the ``separation`` oracle that the front door attaches),
    None when neither is found. ``decide`` returns the evidence with the answer.
    """

    canonical: bool = False
    complete: bool | None = None
    method: str = ""
    #: ``(u, v) -> certificate or None``: looks for a quotient separating two words
    #: (set by the front door, layer 6, before it freezes the solver: this layer does
    #: not import the invariants that find them).
    separation: SeparationOracle | None = None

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

    def with_separation(self, oracle: SeparationOracle | None) -> Solver:
        """Attach a separation oracle (before freezing); returns ``self``.

        Raises
        ------
        AttributeError
            If the solver is frozen.
        """
        self.separation = oracle
        return self

    def decide(self, u: WordInput, v: WordInput = ()) -> Decision:
        """Decide ``u == v`` (``v`` defaults to the empty word) and return the evidence.

        The solver's own method first (True with its reduction: an explicit proof, a
        product of conjugates of relators, where the solver gives one, as Dehn's algorithm
        does; False when complete), then, when that leaves the answer open, the separation
        oracle (False with a separating quotient); else ``Decision(None)``.

        Examples
        --------
        >>> import fpgroups as fg, warnings
        >>> with warnings.catch_warnings():       # IncompleteSolverWarning: no confluent system
        ...     warnings.simplefilter("ignore")
        ...     s = fg.word_problem(fg.examples.get("figure_eight").presentation)
        >>> s.complete is True, s.decide("a").describe()
        (False, 'False (separated by the abelianization Z)')
        """
        return self._decide(u, v, proofs=True)

    def _decide(self, u: WordInput, v: WordInput, proofs: bool) -> Decision:
        P = self.presentation
        uw, vw = P.word(u), P.word(v)
        value = self._equal(uw, vw)
        if value is True:
            proof = self._triviality_proof(uw * vw.inverse()) if proofs else None
            if proof is not None:
                return Decision(True, proof, self.method)
            how = "equal normal forms of" if self.canonical and self.complete is True \
                else "reduced to the empty word by"
            return Decision(True, f"{how} {self.method!r}", self.method)
        if value is False:
            return Decision(False, self.certificate, self.method)
        if self.separation is not None:
            found = self.separation(uw, vw)
            if found is not None:
                return Decision(False, found, "separation")
        return Decision(None)

    def decided(self, u: WordInput, v: WordInput = ()) -> bool:
        """Tell whether ``u == v`` gets an answer that carries a certificate (not None)."""
        return self._decide(u, v, proofs=False).value is not None

    def is_identity(self, w: WordInput) -> bool | None:
        """Return True if ``w`` is proven trivial; False only if proven nontrivial; else None."""
        return self._decide(w, (), proofs=False).value

    def equal(self, u: WordInput, v: WordInput) -> bool | None:
        """Return True if proven ``u == v``; False only if proven ``u != v``; else None."""
        return self._decide(u, v, proofs=False).value

    def _triviality_proof(self, word: Word) -> Any:
        """Return an explicit proof that ``word`` (shown trivial) is trivial, or None.

        A subclass that can write one (a product of conjugates of relators) overrides it.
        """
        return None

    def _equal(self, uw: Word, vw: Word) -> bool | None:
        """Return the solver's own answer to ``uw == vw`` (no separation oracle).

        A subclass that overrides the public ``equal`` keeps its answer here.
        """
        if type(self).equal is not Solver.equal:
            return self.equal(uw, vw)
        if self.canonical and self.complete is True:
            return self._reduce(uw) == self._reduce(vw)
        return self._identity(uw * vw.inverse())

    def _identity(self, word: Word) -> bool | None:
        """Return the solver's own answer to ``word == 1`` (True: reduced to the empty word).

        A subclass that overrides the public ``is_identity`` keeps its answer here.
        """
        if type(self).is_identity is not Solver.is_identity:
            return self.is_identity(word)
        if not self._reduce(word):
            return True
        return False if self.complete is True else None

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

    def _identity(self, word: Word) -> bool | None:
        """Return the inner solver's own answer for the image of ``word`` in ``Q``."""
        return self.inner._identity(self.isomorphism(word))


class IncompleteSolverWarning(UserWarning):
    """The front door returned a solver that is not known to decide the word problem."""
