"""A property-testing kit: hypothesis strategies and assertions for presented groups.

For users who test their own code with the toolkit, and for our own tests:

- strategies: :func:`words`, :func:`presentations` (the catalogue and the families of
  :mod:`fpgroups.examples`), :func:`random_presentations`, :func:`tietze_chains` (an
  isomorphic presentation with its proven isomorphism), :func:`trivial_words` (a word
  with its proof of triviality);
- assertions: :func:`assert_isomorphic` and :func:`assert_same_element`, which pass only
  on a proof and fail with an ``AssertionError`` that says what was, and what could not
  be, shown.

Needs the ``test`` extra (``pip install 'fpgroups[test]'``) for hypothesis. Strategies
for loops in the spaces of :mod:`topo` are in :mod:`topo.testing`, the validator of
planning results in :mod:`planning.testing`.

Examples
--------
>>> from hypothesis import given, settings
>>> import fpgroups as fg
>>> from fpgroups import testing as fg_testing
>>> P = fg.examples.get("trefoil").presentation
>>> @settings(max_examples=5, database=None)
... @given(fg_testing.tietze_chains(P, max_moves=3))
... def simplify_keeps_the_group(chain):
...     Q, iso = chain
...     R, to_R = fg.simplify(Q)
...     assert iso.then(to_R).verify().proven
>>> simplify_keeps_the_group()

References
----------
.. [1] R. C. Lyndon and P. E. Schupp, *Combinatorial Group Theory*, Springer 1977,
   ch. II.2 (Tietze transformations) and ch. V.1 (products of conjugates of relators,
   van Kampen diagrams).
"""

from __future__ import annotations

import warnings
from math import gcd

from .errors import FPGroupsError, MissingExtraError, SolverError, VerificationError

try:
    from hypothesis import strategies as st
except ModuleNotFoundError as e:  # only the optional third-party import is guarded
    raise MissingExtraError("fpgroups.testing", "hypothesis", "test") from e

from . import examples
from .front_door import word_problem
from .homomorphism import Isomorphism
from .isomorphism_search import isomorphism
from .non_isomorphism import NonIsomorphismCertificate
from .presentation import Presentation
from .proofs import Consequence, Factor
from .tietze import moves as _moves
from .words import Word

__all__ = ["words", "presentations", "random_presentations", "generator_names",
           "tietze_chains", "trivial_words", "assert_isomorphic", "assert_same_element"]

#: Parameters of the families :func:`presentations` draws from (kept small: fast to solve).
FAMILIES = (
    ("free_group", examples.free_group, [(n,) for n in range(0, 4)]),
    ("free_abelian_group", examples.free_abelian_group, [(n,) for n in range(1, 4)]),
    ("cyclic_group", examples.cyclic_group, [(n,) for n in range(1, 9)]),
    ("dihedral_group", examples.dihedral_group, [(n,) for n in range(2, 7)]),
    ("braid_group", examples.braid_group, [(n,) for n in range(2, 5)]),
    ("pure_braid_group", examples.pure_braid_group, [(3,)]),
    ("surface_group", examples.surface_group, [(g,) for g in range(1, 3)]),
    ("torus_knot_group", examples.torus_knot_group,
     [(p, q) for p in range(2, 6) for q in range(p + 1, 8) if gcd(p, q) == 1]),
    ("triangle_group", examples.triangle_group, [(2, 3, 5), (2, 3, 7), (2, 4, 5), (3, 3, 4)]),
)


# -- strategies ------------------------------------------------------------------------------
def words(P: Presentation | int, max_length: int = 20) -> st.SearchStrategy[Word]:
    """Freely reduced words of ``P`` (or of the free group on ``P`` generators).

    Parameters
    ----------
    P : Presentation or int
        The presentation, or a number of generators.
    max_length : int
        At most this many letters are drawn; free reduction may shorten the word.

    Returns
    -------
    SearchStrategy of Word
        Shrinks towards the empty word and towards low generators.

    Examples
    --------
    >>> import fpgroups as fg
    >>> from hypothesis import find
    >>> P = fg.examples.get("Z2").presentation
    >>> P.format(find(words(P, 6), lambda w: len(w) >= 2))
    'a^2'
    """
    n = P.n_generators if isinstance(P, Presentation) else int(P)
    if n <= 0:
        return st.just(Word())
    letter = st.builds(lambda g, s: g * s, st.integers(1, n), st.sampled_from([1, -1]))
    return st.lists(letter, max_size=max_length).map(Word)


def presentations(*, catalogue: bool = True, families: bool = True,
                  max_generators: int | None = None, finite: bool | None = None
                  ) -> st.SearchStrategy[Presentation]:
    """Presentations from the catalogue and from the families of :mod:`fpgroups.examples`.

    Parameters
    ----------
    catalogue : bool
        Draw the named examples (:func:`fpgroups.examples.catalogue`).
    families : bool
        Draw small members of the families: free, free abelian, cyclic, dihedral, braid,
        pure braid, surface, torus-knot and triangle groups.
    max_generators : int, optional
        Only presentations with at most this many generators.
    finite : bool, optional
        Only catalogue entries known to be finite (True) or infinite (False); families
        are then left out (their order is not recorded).

    Returns
    -------
    SearchStrategy of Presentation
        Shrinks towards the first catalogue entries (free groups).

    Raises
    ------
    FPGroupsError
        If the options leave nothing to draw.

    Examples
    --------
    >>> from hypothesis import find
    >>> P = find(presentations(max_generators=2), lambda P: len(P.relators) == 3)
    >>> P.n_generators <= 2 and len(P.relators) == 3
    True
    """
    pool: list[Presentation] = []
    if catalogue:
        for example in examples.catalogue().values():
            order = example.facts.get("order")
            if finite is None or (order != "infinite") == finite:
                pool.append(example.presentation)
    if families and finite is None:
        for _, build, arguments in FAMILIES:
            pool.extend(build(*a) for a in arguments)
    if max_generators is not None:
        pool = [P for P in pool if P.n_generators <= max_generators]
    pool = list(dict.fromkeys(pool))  # equal presentations once (F2 is in both)
    if not pool:
        raise FPGroupsError("presentations(): no presentation matches the options")
    return st.sampled_from(pool)


_FIRST = "abcdefghijklmnopqrstuvwxyz"

#: Generator names as the parser accepts them: multi-letter, digits, ``_``, a ``+``/``-`` end.
generator_names = st.builds(lambda head, tail, sign: head + tail + sign,
                            st.sampled_from(list(_FIRST + "_")),
                            st.text(alphabet=_FIRST + "0123456789_", max_size=4),
                            st.sampled_from(["", "", "", "+", "-"]))


@st.composite
def random_presentations(draw, max_generators: int = 4, max_relators: int = 4,
                         max_length: int = 12) -> Presentation:
    """Random presentations with random (multi-letter, ``+``/``-`` suffixed) generator names.

    Good for parsers, printers and interop; for group theory prefer :func:`presentations`,
    whose groups are known.

    Parameters
    ----------
    max_generators, max_relators : int
    max_length : int
        Letters drawn per relator (before free reduction).

    Examples
    --------
    >>> from hypothesis import find
    >>> find(random_presentations(), lambda P: len(P.relators) >= 1).n_generators
    1
    """
    gens = draw(st.lists(generator_names, min_size=1, max_size=max_generators, unique=True))
    rels = draw(st.lists(words(len(gens), max_length), max_size=max_relators))
    return Presentation(gens, rels)


@st.composite
def tietze_chains(draw, P: Presentation | st.SearchStrategy, max_moves: int = 6,
                  min_moves: int = 0) -> tuple[Presentation, Isomorphism]:
    """Draw a presentation ``Q`` reached from ``P`` by random Tietze moves, with ``iso: P -> Q``.

    The moves are those of :mod:`fpgroups.tietze`: add a consequence of the relators
    (with its explicit proof), add a conjugate of a relator and remove one of the two,
    add a generator ``g = w``, eliminate a generator that occurs once in a relator,
    replace a relator by a cyclic permutation or inverse of itself, and permute or invert
    the generators. Every move carries proofs, so ``iso.verify()`` is proven by free
    reduction alone (no solver), and ``iso.replay()`` checks it move by move.

    Parameters
    ----------
    P : Presentation or SearchStrategy of Presentation
    max_moves, min_moves : int
        Bounds on the number of moves (0 moves: ``Q == P`` with the identity).

    Returns
    -------
    SearchStrategy of (Presentation, Isomorphism)
        Shrinks towards fewer and simpler moves.

    Examples
    --------
    >>> import fpgroups as fg
    >>> from hypothesis import find
    >>> P = fg.examples.get("trefoil").presentation
    >>> Q, iso = find(tietze_chains(P), lambda c: c[0].n_generators == 3)
    >>> iso.source == P, iso.target == Q, iso.verify().proven
    (True, True, True)

    References
    ----------
    Lyndon and Schupp, *Combinatorial Group Theory*, ch. II.2 (Tietze's theorem).
    """
    start: Presentation = draw(P) if isinstance(P, st.SearchStrategy) else P
    Q, iso = _moves.relabel(start)  # the identity, so that a chain of no moves is one too
    for _ in range(draw(st.integers(min_moves, max_moves), label="moves")):
        Q, step = _random_move(draw, Q, len(iso.steps))
        iso = iso.then(step)
    return Q, iso


@st.composite
def trivial_words(draw, P: Presentation, max_factors: int = 4,
                  max_conjugator_length: int = 6) -> tuple[Word, Consequence]:
    """Draw a word trivial in ``P`` with its proof: a product of conjugates of relators.

    Parameters
    ----------
    P : Presentation
    max_factors : int
        At most this many factors ``g^-1 r^e g``.
    max_conjugator_length : int
        Letters drawn per conjugator ``g``.

    Returns
    -------
    SearchStrategy of (Word, Consequence)
        ``proof.proves(P, word)`` is True; the word may be empty (it shrinks to that).
        For a presentation with no relators only the empty word is trivial.

    Examples
    --------
    >>> import fpgroups as fg
    >>> from hypothesis import find
    >>> P = fg.examples.get("Z2").presentation
    >>> w, proof = find(trivial_words(P), lambda wp: len(wp[1]) == 2 and len(wp[0]) > 4)
    >>> proof.proves(P, w)
    True

    References
    ----------
    Lyndon and Schupp, *Combinatorial Group Theory*, ch. II.1 and V.1: the normal closure
    of the relators consists of exactly these products (van Kampen's lemma).
    """
    if not P.relators:
        return Word(), Consequence(())
    factor = st.builds(Factor, st.integers(0, len(P.relators) - 1), st.sampled_from([1, -1]),
                       words(P, max_conjugator_length))
    proof = Consequence(tuple(draw(st.lists(factor, max_size=max_factors))))
    return proof.word(P), proof


# -- assertions ------------------------------------------------------------------------------
def assert_isomorphic(P: Presentation, Q: Presentation, iso: Isomorphism | None = None, *,
                      solver=None, max_seconds: float | None = 10.0) -> Isomorphism:
    """Assert that ``P`` and ``Q`` present isomorphic groups, on a verified isomorphism.

    With ``iso`` given, it must go from ``P`` to ``Q`` and verify (explicit proofs, free
    reduction, or the complete solver ``solver`` / the front door). Without it, the
    isomorphism is searched by :func:`fpgroups.isomorphism` (simplification to a common
    form, recognition, Nielsen moves) within ``max_seconds``.

    Parameters
    ----------
    P, Q : Presentation
    iso : Isomorphism, optional
    solver : callable or Solver, optional
        Passed to :meth:`Isomorphism.verify` for checks the proofs leave open.
    max_seconds : float, optional
        Budget of the search when no ``iso`` is given (default 10 s).

    Returns
    -------
    Isomorphism
        ``P -> Q``, verified.

    Raises
    ------
    AssertionError
        When the given isomorphism does not verify, or none was found. The message says
        whether the groups were *shown different* (an invariant differs: the
        :class:`~fpgroups.non_isomorphism.NonIsomorphismCertificate`) or only *not shown
        isomorphic* (undecided within the budget).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("trefoil").presentation
    >>> Q = fg.examples.get("trefoil_torus").presentation
    >>> assert_isomorphic(P, Q).verify().proven
    True
    >>> assert_isomorphic(P, fg.examples.get("F1").presentation)
    Traceback (most recent call last):
    ...
    AssertionError: not isomorphic, shown by an invariant: ...
    """
    if iso is not None:
        return _check_given_isomorphism(P, Q, iso, solver)
    if P == Q:
        return _verified(_moves.relabel(P)[1], P, Q, "the identity", solver)
    result = isomorphism(P, Q, max_seconds=max_seconds)
    if isinstance(result, NonIsomorphismCertificate):
        raise AssertionError(f"not isomorphic, shown by an invariant: {result} "
                             f"(P = {P}, Q = {Q})")
    if result is not None:
        return _verified(result, P, Q, "the isomorphism found", solver)
    raise AssertionError(
        f"not shown isomorphic (undecided, not shown different): {P} and {Q}; no invariant "
        f"of fpgroups.distinguish separates them and fpgroups.isomorphism found no "
        f"isomorphism within max_seconds={max_seconds}. Pass iso= an isomorphism P -> Q "
        "to check it")


def assert_same_element(P: Presentation, u, v, solver=None) -> str:
    """Assert that the words ``u`` and ``v`` are proven equal in the group of ``P``.

    Parameters
    ----------
    P : Presentation
    u, v : Word, text or letters
    solver : Solver or callable, optional
        A solver for ``P`` or a function ``P -> Solver``; default the front door
        (:func:`fpgroups.word_problem`).

    Returns
    -------
    str
        The method that proved it (``'free reduction'`` when ``u`` and ``v`` are equal
        words).

    Raises
    ------
    AssertionError
        ``"different: ..."`` when the solver proves them different, ``"undecided: ..."``
        when it cannot decide (an incomplete solver, or no solver); both name the two
        words and their normal forms.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("Z2").presentation
    >>> assert_same_element(P, "a b", "b a")
    'standard-form'
    >>> assert_same_element(P, "a b", "b")
    Traceback (most recent call last):
    ...
    AssertionError: different: a b (normal form a b) and b (normal form b) are different ...
    """
    uw, vw = P.word(u), P.word(v)
    if uw == vw:
        return "free reduction"
    shown = f"{P.format(uw)} and {P.format(vw)}"
    try:
        s = _solver_for(P, solver)
    except SolverError as e:
        raise AssertionError(f"undecided: no word-problem solver for {P} to compare {shown} "
                             f"({e})") from None
    nf_u, nf_v = P.format(s.normal_form(uw)), P.format(s.normal_form(vw))
    shown = f"{P.format(uw)} (normal form {nf_u}) and {P.format(vw)} (normal form {nf_v})"
    answer = s.equal(uw, vw)
    if answer is True:
        return s.method
    if answer is False:
        raise AssertionError(f"different: {shown} are different elements of {P} "
                             f"(decided by {s.method})")
    raise AssertionError(f"undecided: {shown} could not be shown equal or different in {P} "
                         f"(method {s.method}, complete={s.complete})")


# -- helpers ---------------------------------------------------------------------------------
def _random_move(draw, Q: Presentation, serial: int):
    """One random Tietze move on Q: ``(new presentation, its isomorphism)``."""
    nrel = len(Q.relators)
    kind = draw(st.integers(0, 5), label="move")
    if kind == 0 and nrel:  # a product of two conjugates of relators, with its proof
        i, j = draw(st.integers(0, nrel - 1)), draw(st.integers(0, nrel - 1))
        proof = Consequence((Factor(i, 1, draw(words(Q, 4))), Factor(j, -1)))
        return _moves.add_relator(Q, proof.word(Q), proof)
    if kind == 1 and nrel:  # add a conjugate (its proof is found), then remove one of the two
        i = draw(st.integers(0, nrel - 1))
        Q1, first = _moves.add_relator(Q, Q.relators[i].inverse().conjugate(draw(words(Q, 3))))
        Q2, second = _moves.remove_relator(Q1, draw(st.sampled_from([i, nrel])))
        return Q2, first.then(second)
    if kind == 2:
        name = _fresh_name(Q, serial)
        return _moves.add_generator(Q, name, draw(words(Q, 5)))
    if kind == 3:
        options = sorted((g, k) for k, r in enumerate(Q.relators)
                         for g in r.generators_used() if sum(abs(x) == g for x in r) == 1)
        if options:
            g, k = draw(st.sampled_from(options))
            return _moves.eliminate_generator(Q, g, k)
    if kind == 4 and nrel:
        i = draw(st.integers(0, nrel - 1))
        r = Q.relators[i]
        rot = draw(st.integers(0, max(len(r) - 1, 0)))
        new = r[rot:] * r[:rot]
        return _moves.replace_relator(Q, i, new if draw(st.booleans()) else new.inverse())
    n = Q.n_generators
    order = draw(st.permutations(list(range(1, n + 1))))
    signs = draw(st.lists(st.sampled_from([1, -1]), min_size=n, max_size=n))
    relator_order = draw(st.permutations(list(range(nrel))))
    return _moves.relabel(Q, order, signs, relator_order=relator_order)


def _fresh_name(Q: Presentation, serial: int) -> str:
    k = serial
    while f"g{k}" in Q.generators:
        k += 1
    return f"g{k}"


def _check_given_isomorphism(P, Q, iso, solver) -> Isomorphism:
    if not isinstance(iso, Isomorphism):
        raise AssertionError(f"iso must be an fpgroups.Isomorphism, got {type(iso).__name__}")
    if iso.source != P:
        raise AssertionError(f"the isomorphism starts at {iso.source}, not at P = {P}")
    if iso.target != Q:
        raise AssertionError(f"the isomorphism ends at {iso.target}, not at Q = {Q}")
    return _verified(iso, P, Q, "the given isomorphism", solver)


def _verified(iso: Isomorphism, P, Q, how: str, solver) -> Isomorphism:
    try:
        iso.verify(solver=solver)
    except VerificationError as e:
        raise AssertionError(f"{how} {P} -> {Q} does not verify: {e}") from None
    return iso


def _solver_for(P: Presentation, solver):
    if solver is None:
        with warnings.catch_warnings():  # an incomplete solver says "undecided" below instead
            warnings.simplefilter("ignore")
            return word_problem(P)
    if callable(solver) and not hasattr(solver, "is_identity"):
        solver = solver(P)
    if getattr(solver, "presentation", P) != P:
        raise SolverError(f"the solver given is for {solver.presentation}, not for {P}")
    return solver
