"""Explicit proofs that a word is trivial: products of conjugates of relators.

A word ``w`` is trivial in ``<X | R>`` exactly when, in the free group on X, it equals a
product ``prod_k g_k^-1 r_{i_k}^{e_k} g_k`` of conjugates of relators (or their inverses).
Such a product is a certificate anyone can check by free reduction alone: no solver, no
trust. Tietze moves, Dehn traces and counterexample searches all hand back these.

Examples
--------
>>> import fpgroups as fg
>>> from fpgroups.proofs import Consequence, Factor
>>> P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
>>> proof = Consequence((Factor(0, 1, P.word("a")),))   # a^-1 (a b a^-1 b^-1) a
>>> proof.word(P) == P.word("b a^-1 b^-1 a")
True
>>> proof.proves(P, P.word("b a^-1 b^-1 a"))
True
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from .errors import VerificationError
from .words import Word, prefix_function

if TYPE_CHECKING:
    from .presentation import Presentation

__all__ = ["Factor", "Consequence", "map_consequence", "lift_generator_proofs", "conjugacy_proof",
           "compose_proofs"]


@dataclass(frozen=True)
class Factor:
    """One factor ``g^-1 r_i^e g`` of a product of conjugates of relators.

    Attributes
    ----------
    relator : int
        0-based index into ``P.relators``.
    exponent : int
        +1 or -1.
    conjugator : Word
        ``g`` (the factor is ``g^-1 r^e g``, GAP's ``r^g``).
    """

    relator: int
    exponent: int = 1
    conjugator: Word = Word()

    def word(self, P: Presentation) -> Word:
        """Return the factor as a word of the free group on ``P``'s generators."""
        if not 0 <= self.relator < len(P.relators):
            raise VerificationError(
                f"proof refers to relator {self.relator}, but the presentation has "
                f"{len(P.relators)} relators", check="relator index")
        if self.exponent not in (1, -1):
            raise VerificationError(f"proof factor exponent {self.exponent} is not +1 or -1",
                                    check="exponent")
        r = P.relators[self.relator]
        return (r if self.exponent == 1 else r.inverse()).conjugate(self.conjugator)


@dataclass(frozen=True)
class Consequence:
    """A product of conjugates of relators: a proof that its value is trivial.

    Attributes
    ----------
    factors : tuple of Factor
        In order of multiplication.
    """

    factors: tuple[Factor, ...] = ()

    def word(self, P: Presentation) -> Word:
        """Return the product, freely reduced."""
        out = Word()
        for f in self.factors:
            out = out * f.word(P)
        return out

    def proves(self, P: Presentation, w: Word) -> bool:
        """Return True when the product is ``w`` in the free group (so ``w`` is trivial in P)."""
        return self.word(P) == w

    def check(self, P: Presentation, w: Word) -> None:
        """Raise :class:`VerificationError` unless this proves ``w`` trivial in P."""
        got = self.word(P)
        if got != w:
            raise VerificationError(
                f"the product of {len(self.factors)} conjugates of relators is "
                f"{P.format(got)!s}, not {P.format(w)!s}", check="consequence")

    def __mul__(self, other: Consequence) -> Consequence:
        return Consequence(self.factors + other.factors)

    def inverse(self) -> Consequence:
        """Return a proof for the inverse word."""
        return Consequence(tuple(Factor(f.relator, -f.exponent, f.conjugator)
                                 for f in reversed(self.factors)))

    def conjugate(self, g: Word) -> Consequence:
        """Return a proof for ``g^-1 w g``."""
        return Consequence(tuple(Factor(f.relator, f.exponent, f.conjugator * g)
                                 for f in self.factors))

    def __len__(self) -> int:
        return len(self.factors)


# -- proof calculus: moving proofs along homomorphisms ---------------------------------
def map_consequence(proof: Consequence, hom,
                    relator_proofs: Sequence[Consequence]) -> Consequence:
    """Push a proof over ``hom.source`` to one over ``hom.target``.

    If ``proof`` proves ``w`` trivial in the source and ``relator_proofs[i]`` proves
    ``hom(r_i)`` trivial in the target, the result proves ``hom(w)`` trivial.
    """
    factors: list[Factor] = []
    for f in proof.factors:
        d = relator_proofs[f.relator]
        d = d if f.exponent == 1 else d.inverse()
        factors.extend(d.conjugate(hom._apply(f.conjugator)).factors)
    return Consequence(tuple(factors))


def lift_generator_proofs(w: Word, image, generator_proofs: Sequence[Consequence]
                          ) -> Consequence:
    """Return a proof that ``w^-1 F(w)`` is trivial, from proofs that each ``x^-1 F(x)`` is.

    ``image`` is the map F on words; ``generator_proofs[i]`` proves ``x^-1 F(x)`` for
    generator ``x = i + 1``. With ``F(h_i) = h_i t_i`` and ``p_i = h_1 ... h_i`` one has
    ``w^-1 F(w) = prod_i (p_i^-1 w)^-1 t_i (p_i^-1 w)``.
    """
    factors: list[Factor] = []
    prefix = Word()
    for h in w:
        letter = Word._from_reduced((h,))
        prefix = prefix * letter
        t = generator_proofs[h - 1] if h > 0 else \
            generator_proofs[-h - 1].inverse().conjugate(letter)
        factors.extend(t.conjugate(prefix.inverse() * w).factors)
    return Consequence(tuple(factors))


def conjugacy_proof(P: Presentation, w: Word, indices: Sequence[int] | None = None
                    ) -> Consequence | None:
    """Return a one-factor proof when ``w`` is a conjugate of a relator or its inverse, else None.

    Covers cyclic permutations and inverses of relators (the usual Tietze side condition).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
    >>> conjugacy_proof(P, P.word("b a^-1 b^-1 a")).proves(P, P.word("b a^-1 b^-1 a"))
    True
    """
    if not w:
        return Consequence(())
    a, c = w.cyclic_decomposition()
    rng = range(len(P.relators)) if indices is None else indices
    for i in rng:
        r = P.relators[i]
        for e in (1, -1):
            re = r if e == 1 else r.inverse()
            b, d = re.cyclic_decomposition()
            if len(d) != len(c):
                continue
            k = _rotation(d.letters, c.letters)
            if k is None:
                continue
            u = d[:k]  # d = u v, c = v u = u^-1 d u
            proof = Consequence((Factor(i, e, b * u * a.inverse()),))
            if proof.proves(P, w):
                return proof
    return None


def _rotation(d: tuple, c: tuple) -> int | None:
    """K with ``c == d[k:] + d[:k]``, or None (linear time: Knuth-Morris-Pratt over ``d d``).

    Examples
    --------
    >>> _rotation((1, 2, 3), (3, 1, 2)), _rotation((1, 2), (1, 1))
    (2, None)
    """
    n = len(d)
    if n != len(c):
        return None
    if n == 0:
        return 0
    fail = prefix_function(c)
    k = 0
    for i in range(2 * n - 1):
        x = d[i % n]
        while k and x != c[k]:
            k = fail[k - 1]
        if x == c[k]:
            k += 1
            if k == n:
                return i - n + 1
    return None


def compose_proofs(first, second) -> tuple:
    """Proofs for ``first`` then ``second`` (two isomorphisms with explicit proofs)."""
    f1, b1, s1, t1 = first.proofs
    f2, b2, s2, t2 = second.proofs
    phi1, psi1 = first.forward, first.backward
    phi2, psi2 = second.forward, second.backward
    fwd = tuple(map_consequence(c, phi2, f2) for c in f1)
    bwd = tuple(map_consequence(c, psi1, b1) for c in b2)
    def mid_round(v):
        return psi2._apply(phi2._apply(v))

    src = []
    for k in range(first.source.n_generators):
        lifted = lift_generator_proofs(phi1.images[k], mid_round, s2)
        src.append(s1[k] * map_consequence(lifted, psi1, b1))
    def inner_round(v):
        return phi1._apply(psi1._apply(v))

    tgt = []
    for k in range(second.target.n_generators):
        lifted = lift_generator_proofs(psi2.images[k], inner_round, t1)
        tgt.append(t2[k] * map_consequence(lifted, phi2, f2))
    return fwd, bwd, tuple(src), tuple(tgt)
