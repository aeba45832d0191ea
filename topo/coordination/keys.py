"""Class keys of robot motions from their braids: the planner's word problem for every N.

The class of a joint motion of N robots is its pure braid (pi_1 of the ordered
configuration space of N points in the plane is P_N: Artin 1925, Fox--Neuwirth 1962).
:class:`BraidKeySolver` keys the words of :class:`~topo.coordination.CoordinationSpace`
by the braid they map to under the geometric braid map
(:func:`~topo.coordination.braids.braid_images`: the braid reading of each generator's
loop, no Knuth--Bendix): :meth:`BraidKeySolver.class_key` is a canonical form of that
braid, and :meth:`BraidKeySolver.extend_key` extends the key of ``w`` to the key of
``w * v`` without recomputing ``w``, which is what the h-augmented search needs (it
extends a class by an arc's letters: :class:`planning.classes.ClassTable`'s ``'keyed'``
mode).

What the keys prove:

- different keys: different braids, hence different elements of the coordination
  group (the braid map is a homomorphism: the constructor checks that every relator
  maps to the trivial braid, exactly, by Artin's faithful action) and different
  homotopy classes of motions;
- equal keys: equal braids, hence homotopic motions (the braid classifies them).
  Equal *as words of the presentation* is a further claim, that the presentation is
  faithful: ``complete`` is True, and :meth:`is_identity` answers True, only when an
  isomorphism to P_N has been verified (``isomorphism=`` in the constructor).

The canonical form is :func:`braid_key`, Garside's left normal form (one function, so
the canonical form can be swapped without touching the search); :func:`artin_key`
(Artin's action) is a second, independent one for cross-checks.

Examples
--------
>>> from topo import CoordinationSpace
>>> s = BraidKeySolver(CoordinationSpace(3))
>>> k = s.class_key("u12 u23")
>>> s.extend_key(s.class_key("u12"), s.presentation.word("u23")) == k
True
>>> s.class_key("u12 u13- u23") == s.class_key("u23 u12 u13-")    # A12 A13 A23 is central
True
>>> s.class_key("u12 u23") == s.class_key("u23 u12")
False
>>> s.is_identity("u12 u12^-1"), s.is_identity("u12")
(True, False)

References
----------
E. Artin, *Theorie der Zöpfe*, Abh. Math. Sem. Hamburg 4 (1925);
R. Fox and L. Neuwirth, *The braid groups*, Math. Scand. 10 (1962);
S. Bhattacharya and R. Ghrist, *Path homotopy invariants and their application to
optimal trajectory planning*, Ann. Math. Artif. Intell. 84 (2018), section 4.
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from typing import Any

from fpgroups import Isomorphism, Word
from fpgroups.braids import LeftNormalForm, artin_action, braid_is_trivial, left_normal_form
from fpgroups.errors import SolverError, VerificationError
from fpgroups.presentation import WordInput
from fpgroups.solvers.base import Solver

from ..errors import DerivationMismatchError
from .braids import braid_images
from .space import CoordinationSpace

__all__ = ["BraidKey", "BraidKeySolver", "braid_key", "extend_braid_key", "key_order",
           "artin_key"]

#: The class key: Garside's left normal form of the braid (frozen, hashable).
BraidKey = LeftNormalForm


def braid_key(braid: Sequence[int], n: int) -> BraidKey:
    """Return the canonical form of a braid word on ``n`` strands (the class key).

    It is Garside's left normal form (:func:`fpgroups.braids.left_normal_form`): equal
    braids and only they have equal keys.

    Raises
    ------
    fpgroups.errors.InvalidWordError
        If ``n < 1`` or a letter is not ``±k`` with ``1 <= k < n``.

    Examples
    --------
    >>> braid_key([1, -1], 2) == braid_key([], 2), braid_key([1, 1], 2) == braid_key([], 2)
    (True, False)
    """
    return left_normal_form(braid, n)


def extend_braid_key(key: BraidKey, braid: Sequence[int], n: int) -> BraidKey:
    """Return the key of ``b * braid`` from the key of ``b`` (``b`` is not recomputed).

    The product of left normal forms left-weights the new factors in
    (:meth:`fpgroups.braids.LeftNormalForm.__mul__`).

    Examples
    --------
    >>> extend_braid_key(braid_key([1, 2], 3), [-2, 1], 3) == braid_key([1, 2, -2, 1], 3)
    True
    """
    if not isinstance(key, LeftNormalForm) or key.n != n:
        raise SolverError(f"{key!r} is not the key of a braid on {n} strands")
    return key * left_normal_form(braid, n)


def key_order(key: BraidKey) -> tuple:
    """Return a total order on keys: canonical length, then ``inf``, then the factors.

    Examples
    --------
    >>> key_order(braid_key([], 3)) < key_order(braid_key([1], 3))
    True
    """
    return (len(key.factors), key.inf, key.factors)


def artin_key(braid: Sequence[int], n: int) -> tuple:
    """Return a second canonical key: the images of ``x_1..x_n`` under Artin's action.

    Independent of Garside's normal form (Artin's action is faithful), for cross-checks.

    Examples
    --------
    >>> artin_key([1, 2, 1], 3) == artin_key([2, 1, 2], 3)
    True
    """
    return tuple(w.letters for w in artin_action(braid, n))


class BraidKeySolver(Solver):
    """Braid keys for the words of a coordination space (see the module docstring).

    Parameters
    ----------
    space : CoordinationSpace
    isomorphism : Isomorphism, optional
        An isomorphism from ``space.presentation`` to P_N (as
        :func:`~topo.coordination.braids.pure_braid_isomorphism`); it is verified
        strictly here, and then ``complete`` is True: a trivial braid proves a word
        trivial in the presentation too.

    Attributes
    ----------
    n : int
        Number of strands (robots).
    images : tuple of tuple of int
        The braid word of each generator.

    Raises
    ------
    topo.errors.DerivationMismatchError
        If a relator of the presentation maps to a nontrivial braid (never, for the
        derived relators: it would be a bug in their derivation).
    fpgroups.errors.VerificationError
        If ``isomorphism`` does not verify.
    """

    canonical = False
    method = "braid"

    def __init__(self, space, *, isomorphism: Isomorphism | None = None):
        if not isinstance(space, CoordinationSpace):
            raise SolverError(f"BraidKeySolver needs a CoordinationSpace, got "
                              f"{type(space).__name__}")
        super().__init__(space.presentation)
        n = space.n_robots
        images = braid_images(space)
        table = tuple(tuple(images[name]) for name in space.generator_names)
        self.space, self.n, self.images = space, n, table
        self._steps: dict[Word, LeftNormalForm] = {}
        for k, r in enumerate(self.presentation.relators):
            if not braid_is_trivial(self.braid(r), n):
                raise DerivationMismatchError(
                    f"relator {k + 1} ({self.presentation.format(r)}) maps to a nontrivial "
                    "braid: the braid map is not a homomorphism")
        self.complete = None
        self.isomorphism = None
        if isomorphism is not None:
            if isomorphism.source != self.presentation:
                raise VerificationError("the isomorphism is not from this space's "
                                        "presentation", check="source")
            isomorphism.verify(strict=True)
            self.isomorphism = isomorphism
            self.complete = True

    @property
    def certificate(self) -> Any:
        """Why braid keys decide classes (and, with ``complete``, words)."""
        return {"homomorphism": "every relator maps to the trivial braid (Artin's action)",
                "classes": "pi_1 of the ordered configuration space is P_N (Artin; "
                           "Fox-Neuwirth): equal braids are homotopic motions",
                "isomorphism": self.isomorphism}

    def braid(self, w: WordInput) -> list[int]:
        """Return the braid word of a word of the presentation (its image in P_N < B_N)."""
        word = self.presentation.word(w)
        out: list[int] = []
        table = self.images
        for x in word:
            b = table[abs(x) - 1]
            out.extend(b if x > 0 else [-y for y in reversed(b)])
        return out

    def class_key(self, w: WordInput) -> Hashable:
        """Return the canonical key of the braid of ``w`` (:func:`braid_key`)."""
        return braid_key(self.braid(w), self.n)

    def extend_key(self, key: Hashable, w: WordInput) -> Hashable:
        """Return the key of ``u * w`` given the key of ``u`` (``w``'s form is cached)."""
        word = self.presentation.word(w)
        step = self._steps.get(word)
        if step is None:
            step = self._steps[word] = braid_key(self.braid(word), self.n)
        if not isinstance(key, LeftNormalForm) or key.n != self.n:
            raise SolverError(f"{key!r} is not the key of a braid on {self.n} strands")
        return key * step

    def key_order(self, key: Hashable) -> tuple:
        """Return the deterministic order of keys (:func:`key_order`)."""
        return key_order(key)  # type: ignore[arg-type]

    def _reduce(self, word: Word) -> Word:
        return word          # not canonical: classes are compared by their keys

    def is_identity(self, w: WordInput) -> bool | None:
        """Return False when the braid is nontrivial (proven), True when trivial and ``complete``.

        A word that freely reduces to the empty word is trivial whatever ``complete``.
        """
        word = self.presentation.word(w)
        if not word:
            return True
        if braid_is_trivial(self.braid(word), self.n):
            return True if self.complete is True else None
        return False

    def equal(self, u: WordInput, v: WordInput) -> bool | None:
        """Decide ``u == v`` as :meth:`is_identity` decides ``u v^-1``."""
        P = self.presentation
        return self.is_identity(P.word(u) * P.word(v).inverse())
