"""Is Dehn's algorithm complete for a presentation? A proof, a counterexample, or "unknown".

:func:`check_dehn` answers ``complete=True`` only with a theorem it checked (C'(1/6), or no
relators); a hypothesis the caller names is recorded in ``hypothesis`` and, when the search
does not refute it, leaves ``complete=None`` (assumed, not proven); ``complete=False`` only with a
counterexample: a word proven trivial (by an explicit product of conjugates of relators,
checked here by free reduction, or by a rewriting system from Knuth-Bendix completion that
rewrites it to 1: ``proof_kind`` says which) that Dehn's algorithm leaves nonempty; and ``None``
otherwise, saying how far it searched. Whether Dehn's algorithm is complete is undecidable
in general, so the search can only ever be bounded.

The search builds trivial words as boundaries of van Kampen diagrams, gluing one relator
at a time along a common segment (a product of few conjugates of relators, shortest
words first, every intermediate word within ``max_length``). Words of the shape
``u^-1 v^-1 u v`` among them, and relators of that shape, give commuting pairs; their
commutators of powers ``[u^m, v^n]`` come with proofs from the commutator identities and
are the typical counterexamples in groups containing Z^2 (which are never hyperbolic, so
no presentation of them is Dehn-complete).

These two strategies get half of the time and of the candidates. The third enumerates
cyclically reduced words up to rotation and inversion, shortest first, keeping those whose
abelianization image is 0 (exponent sums in the relators' lattice); the triviality oracle
is a confluent system from the ordering search (a small part of the budget), or else the
rules of a stopped completion (every rule follows from the relators, so rewriting to 1 is
still a proof; only "not trivial" would need confluence, and it is never claimed). Then
the diagram search resumes with what is left.

Examples
--------
>>> import fpgroups as fg
>>> r = fg.check_dehn(fg.examples.get("Z2").presentation, max_length=8)
>>> r.complete, r.presentation.format(r.counterexample)
(False, 'a^-2 b^-2 a^2 b^2')
>>> r.proof.proves(r.presentation, r.counterexample)
True
>>> fg.check_dehn(fg.examples.get("surface2").presentation).complete
True
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

from ..errors import SolverError, VerificationError
from ..presentation import Presentation
from ..proofs import Consequence
from ..words import Word
from .._runner import budget_exceeded, check_on_budget
from ._diagram_search import DehnSearch, _describe_system
from .algorithm import _proven_certificate, _small_cancellation_checked, _symmetrized_size

__all__ = ['check_dehn', 'DehnCheck', 'SEARCH_MAX_LETTERS']

#: Largest symmetrized relator set (letters of all rotations of the relators and their
#: inverses, ``2 n^2`` for a relator of length ``n``) that the counterexample search builds;
#: longer relators get "nothing proven" at once (memory stays linear in the input).
SEARCH_MAX_LETTERS = 500_000


@dataclass(frozen=True)
class DehnCheck:
    """The verdict of :func:`check_dehn`.

    Attributes
    ----------
    presentation : Presentation
    complete : True, False or None
        True: proven complete (by a theorem checked here); False: a counterexample is
        proven; None: nothing proven (a caller's hypothesis included).
    reason : str
        The theorem, the hypothesis, the counterexample's story, or how far the search went.
    certificate : str or None
        The theorem behind ``complete=True`` (never a caller's hypothesis).
    counterexample : Word or None
        A trivial word that Dehn's algorithm does not reduce to the empty word.
    proof : Consequence or None
        Proves ``counterexample`` trivial (check with ``proof.check(P, counterexample)``).
    dehn_output : Word or None
        What (linear) Dehn's algorithm leaves of the counterexample.
    cyclic : bool
        True when even cyclic Dehn reduction leaves the counterexample nonempty.
    searched : dict
        Candidates tried, lengths reached, commuting pairs, rewriting system, seconds.
    proof_kind : str or None
        ``'conjugates'`` (``proof`` is a product of conjugates of relators) or
        ``'rewriting'`` (``system`` rewrites the counterexample to the empty word).
    system : RewritingSystem or None
        For ``proof_kind='rewriting'``: the system found by Knuth-Bendix completion (its
        ordering and rules are in ``to_dict()``); every rule is derived from the relators.
    hypothesis : str or None
        The caller's hypothesis, recorded; with ``complete=None`` it was not refuted (an
        assumption the caller may act on, not a proof), with ``complete=False`` it is
        refuted by the counterexample.
    """

    presentation: Presentation
    complete: bool | None
    reason: str
    certificate: str | None = None
    counterexample: Word | None = None
    proof: Consequence | None = None
    dehn_output: Word | None = None
    cyclic: bool = False
    searched: dict = field(default_factory=dict, compare=False)
    proof_kind: str | None = None
    system: Any = field(default=None, compare=False)
    hypothesis: str | None = None

    def summary(self) -> str:
        """Human-readable verdict with the certificate or the counterexample."""
        P = self.presentation
        verdict = {True: "complete", False: "NOT complete", None: "unknown"}[self.complete]
        lines = [f"Dehn's algorithm on {P}: {verdict}", f"  {self.reason}"]
        if self.counterexample is not None:
            lines += [f"  counterexample  {P.format(self.counterexample)}",
                      f"  Dehn leaves     {P.format(self.dehn_output)}"]
            if self.proof_kind == "rewriting":
                rules = self.system.format_rules()
                lines.append(f"  proof           rewrites to 1 under {len(rules)} rules, "
                             f"{self.system.ordering.describe(P.generators)}")
                lines += [f"    {rule}" for rule in rules[:12]]
                if len(rules) > 12:
                    lines.append(f"    ... {len(rules) - 12} more")
                return "\n".join(lines)
            lines.append(f"  proof           product of {len(self.proof)} conjugates of "
                         "relators")
            lines += [f"    {'+' if f.exponent > 0 else '-'}r{f.relator + 1} conjugated by "
                      f"{P.format(f.conjugator)}" for f in self.proof.factors[:12]]
            if len(self.proof) > 12:
                lines.append(f"    ... {len(self.proof) - 12} more")
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """JSON-friendly form (words as text)."""
        P = self.presentation
        out = {"presentation": str(P), "complete": self.complete, "reason": self.reason,
               "certificate": self.certificate, "hypothesis": self.hypothesis,
               "searched": dict(self.searched)}
        if self.counterexample is not None:
            out.update(counterexample=P.format(self.counterexample),
                       dehn_output=P.format(self.dehn_output), cyclic=self.cyclic,
                       proof_kind=self.proof_kind)
            if self.proof_kind == "rewriting":
                out["proof"] = self.system.to_dict()      # ordering, rules, confluent
            else:
                out["proof"] = [{"relator": f.relator, "exponent": f.exponent,
                                 "conjugator": P.format(f.conjugator)}
                                for f in self.proof.factors]
        return out


def check_dehn(P: Presentation, max_length: int = 12, max_seconds: float = 5.0,
               hypothesis: str | None = None, max_candidates: int = 100_000, *,
               on_budget: str = "return") -> DehnCheck:
    """Prove Dehn's algorithm complete for ``P``, or find a proven counterexample.

    Parameters
    ----------
    P : Presentation
    max_length : int
        Longest trivial word built by the diagram search (commutators of powers may be
        up to four times longer); raised to the longest relator's length + 2 if smaller.
    max_seconds : float
        Time budget of the search (checked between candidates, every 1024 enumerated
        words, and inside Knuth-Bendix completion).
    hypothesis : str, optional
        A named hypothesis the caller vouches for (e.g. ``"hyperbolic: checked with
        another tool"``). It is recorded in ``hypothesis`` and never makes
        ``complete`` True: not refuted, the verdict is ``complete=None`` with a reason
        saying it is assumed; a proven counterexample refutes it (as it refutes the
        common misreading of Weinbaum's theorem for knot diagrams: knot groups contain
        Z^2).
    max_candidates : int
        Cap on the number of trivial words tried (the diagram search's first phase gets
        half of it).
    on_budget : {'return', 'raise'}
        When the search proves nothing and stopped because ``max_seconds`` or
        ``max_candidates`` ran out (not because it was exhausted): ``'return'`` (default)
        the ``complete=None`` verdict, ``'raise'`` a
        :class:`~fpgroups.errors.BudgetExceededError` whose ``partial`` is that verdict.

    Returns
    -------
    DehnCheck

    Raises
    ------
    SolverError
        If ``P`` is not a Presentation or a bound is not positive.
    BudgetExceededError
        With ``on_budget='raise'``, as above.

    .. warning:: Whether Dehn's algorithm is complete is undecidable in general: the
       search is bounded by ``max_seconds`` and ``max_candidates`` and may end with
       "unknown". The search itself is :class:`~fpgroups.dehn._diagram_search.DehnSearch`.

    Examples
    --------
    >>> import fpgroups as fg
    >>> r = check_dehn(fg.examples.get("robots3").presentation)
    >>> r.complete, r.cyclic
    (False, True)
    """
    if not isinstance(P, Presentation):
        raise SolverError(f"check_dehn needs an fpgroups.Presentation, got {type(P).__name__}")
    for name, value in (("max_length", max_length), ("max_seconds", max_seconds),
                        ("max_candidates", max_candidates)):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SolverError(f"check_dehn bound {name} must be a number, got {value!r}")
    check_on_budget(on_budget)
    if max_length < 1 or max_seconds <= 0 or max_candidates < 1:
        raise SolverError(f"check_dehn bounds must be positive (max_length={max_length}, "
                          f"max_seconds={max_seconds}, max_candidates={max_candidates})")
    start = time.perf_counter()
    certificate = _proven_certificate(P)
    if certificate is not None:
        return DehnCheck(P, True, certificate, certificate=certificate,
                         searched={"candidates": 0})
    size = _symmetrized_size(P)
    if size > SEARCH_MAX_LETTERS:
        # the search holds every rotation of every relator: refuse to grow past the input
        reason = (f"nothing proven: the relators are too long for the counterexample search "
                  f"(their {size} rotation letters exceed SEARCH_MAX_LETTERS="
                  f"{SEARCH_MAX_LETTERS}; C'(1/6) "
                  + ("does not hold)" if _small_cancellation_checked(P) else
                     "was not checked either)"))
        if hypothesis:
            reason = (f"assumed by the caller's hypothesis {hypothesis!r}, not proven here; "
                      f"{reason}")
        searched = {"candidates": 0, "exhausted": False, "stopped": "SEARCH_MAX_LETTERS"}
        return DehnCheck(P, None, reason, searched=searched, hypothesis=hypothesis)
    # gluing needs room for a whole relator: raise the bound to the longest one + 2
    longest = max((len(r.cyclically_reduce()) for r in P.relators), default=0)
    max_length = max(max_length, longest + 2)
    # strategies 1-2 (diagrams, commutators) get half of the time and of the candidates;
    # then strategy 3 (enumeration with a rewriting system as the triviality oracle) until
    # the budget ends or every length is done; then the diagram search resumes
    search = DehnSearch(P, max_length, max_candidates)
    setup = time.perf_counter() - start     # building the search counts against the budget
    search.run_until(lambda s: s.phase != "diagrams", max(0.0, max_seconds / 2 - setup))
    if search.phase == "diagrams" and search.stopped_by == "time":
        search.next_phase()
    search.run(max_seconds=max(0.0, max_seconds - setup - search.elapsed))
    stats = search.stats()
    found = search.best()
    if found is not None:
        word, proof, out, cyclic, kind = found
        how = ("even cyclic Dehn reduction leaves it nonempty" if cyclic else
               "linear Dehn reduction leaves it nonempty (cyclic reduction removes it)")
        system = None
        if kind == "rewriting":
            system = search.system
            if system.is_identity(word) is not True:  # never report an unchecked proof
                raise VerificationError(f"internal error: the rewriting system does not "
                                        f"rewrite {P.format(word)} to 1", check="check_dehn")
            reason = (f"counterexample of length {len(word)}, found by enumerating "
                      f"cyclically reduced words with trivial abelianization and proven "
                      f"trivial by rewriting: {_describe_system(P, system)} rewrites it to "
                      f"1; {how}")
        else:
            proof.check(P, word)  # never report an unchecked proof
            reason = (f"counterexample of length {len(word)}, trivial by a product of "
                      f"{len(proof)} conjugates of relators; {how}")
        if hypothesis:
            reason += f"; this refutes the supplied hypothesis {hypothesis!r}"
        return DehnCheck(P, False, reason, counterexample=word, proof=proof, dehn_output=out,
                         cyclic=cyclic, searched=stats, proof_kind=kind, system=system,
                         hypothesis=hypothesis)
    ran_out = search.stopped_by in ("time", "max_candidates")
    if on_budget == "raise" and ran_out:
        budget = (f"max_seconds={max_seconds}" if search.stopped_by == "time" else
                  f"max_candidates={max_candidates}")
        partial = _unknown(P, search, stats, max_length)
        raise budget_exceeded(f"check_dehn proved nothing within its budget ({budget}): "
                              f"{partial.reason}", partial, budget)
    unknown = _unknown(P, search, stats, max_length)
    if hypothesis:
        return DehnCheck(P, None, f"assumed by the caller's hypothesis {hypothesis!r}, not "
                         f"proven here (no counterexample among {stats['candidates']} trivial "
                         f"words); {unknown.reason}", searched=stats, hypothesis=hypothesis)
    return unknown


def _unknown(P: Presentation, search: DehnSearch, stats: dict, max_length: int) -> DehnCheck:
    """Return the verdict "nothing proven", saying how far the search went."""
    how = ("the diagram search was exhausted" if stats["exhausted"] else
           f"the search stopped ({stats['stopped']})")
    return DehnCheck(P, None,
                     f"nothing proven: {stats['candidates']} trivial words tried (diagrams "
                     f"with every word of length <= {max_length}, reached length "
                     f"{stats['max_length_reached']}; commutators of powers of "
                     f"{stats['commuting_pairs']} commuting pairs); {how}; "
                     f"{search.enumeration_story()}", searched=stats)
