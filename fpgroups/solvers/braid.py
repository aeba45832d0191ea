"""A canonical, complete solver for Artin's braid groups B_n and pure braid groups P_n.

For Artin's presentation of B_n (:func:`fpgroups.examples.braid_group`, generators
``s1..s(n-1)``) a word is its own braid word, and Garside's left normal form
(:func:`fpgroups.braids.left_normal_form`) decides equality: B_n is a Garside group, so equal
braids have equal normal forms (Garside 1969; Thurston in Epstein et al. ch. 9). The normal
form returned is the braid word of the left normal form, ``Δ^inf`` then the simple factors
(:meth:`~fpgroups.braids.LeftNormalForm.to_braid`, freely reduced): a function of the element
alone, hence canonical.

For Artin's presentation of P_n (:func:`fpgroups.examples.pure_braid_group`, generators
``A_ij``) the generator ``A_ij`` is sent to the braid :func:`~fpgroups.braids.artin_generator_braid`
``(i, j)``; this map is injective because Artin's presentation *is* a presentation of the
subgroup of pure braids of B_n (Artin 1925; Birman, *Braids, Links and Mapping Class Groups*,
Lemma 1.8.2), so ``is_identity`` and ``equal`` are decided by Garside's normal form in B_n.
The normal form returned is Artin's *combed* word ``u_2 u_3 ⋯ u_n`` with ``u_j`` a freely
reduced word in ``A_1j..A_(j-1)j``: P_n is the semidirect product ``U_n ⋊ P_(n-1)`` with
``U_n = <A_1n, .., A_(n-1)n>`` free and normal (Artin's combing; Birman, Corollary 1.8.3),
so every element has exactly one such word. Combing moves each letter of ``P_(n-1)`` to the
left through the free factors with the conjugation formulas that are the presentation's own
relators (and their inverses); the words ``u_j`` can grow quickly with the length of the input
(:data:`MAX_COMBED_LENGTH` bounds them, beyond it a
:class:`~fpgroups.errors.BudgetExceededError`), so equality never goes through them.

Examples
--------
>>> import fpgroups as fg
>>> B4 = fg.examples.braid_group(4)
>>> s = BraidSolver(B4)
>>> s.equal("s1 s2 s1", "s2 s1 s2"), s.equal("s1 s3", "s3 s1"), s.is_identity("s1 s2")
(True, True, False)
>>> B4.format(s.normal_form("s2 s1 s2 s1^-1"))
's1 s2'
>>> P4 = fg.examples.pure_braid_group(4)
>>> t = BraidSolver(P4)
>>> t.kind, t.n, t.equal("A12 A34", "A34 A12")
('P', 4, True)
>>> P4.format(t.normal_form("A34 A12"))
'A12 A34'

References
----------
E. Artin, *Theorie der Zöpfe*, Abh. Math. Sem. Hamburg 4 (1925) 47-72;
F. A. Garside, The braid group and other groups, Quart. J. Math. Oxford 20 (1969) 235-254;
J. Birman, *Braids, Links and Mapping Class Groups* (1974), section 1.8;
D. B. A. Epstein et al., *Word Processing in Groups* (1992), chapter 9.
"""

from __future__ import annotations

from functools import cache
from itertools import combinations

from ..braids import LeftNormalForm, artin_generator_braid, left_normal_form
from ..errors import BudgetExceededError, SolverError
from ..examples import braid_group, pure_braid_group
from ..presentation import Presentation, WordInput
from ..words import Word
from .base import Solver

__all__ = ["BraidSolver", "MAX_COMBED_LENGTH"]

#: Longest combed word (letters of one ``u_j``) that :meth:`BraidSolver.normal_form` builds for
#: P_n before it raises :class:`~fpgroups.errors.BudgetExceededError`; equality and triviality are
#: decided by Garside's normal form and never need it.
MAX_COMBED_LENGTH = 1_000_000


class BraidSolver(Solver):
    """Garside's normal form for Artin's presentation of B_n or of P_n (canonical, complete).

    Parameters
    ----------
    presentation : Presentation
        Artin's presentation of B_n (as :func:`fpgroups.examples.braid_group`) or of P_n (as
        :func:`fpgroups.examples.pure_braid_group`): the same generators in the same order and
        the same relators up to cyclic permutation and inversion (checked, so the certificate
        is honest; names do not matter). For another presentation of these groups use
        :func:`fpgroups.word_problem`, which goes through a verified isomorphism.
    kind : {'B', 'P'}, optional
        Which family, when both fit (only on one generator and no relator: B_2 = P_2 = Z).

    Attributes
    ----------
    kind : str
        ``'B'`` or ``'P'``.
    n : int
        The number of strands.

    Raises
    ------
    SolverError
        If the presentation is not Artin's presentation of B_n or P_n.

    Examples
    --------
    >>> import fpgroups as fg
    >>> s = BraidSolver(fg.examples.braid_group(3))
    >>> s.braid_normal_form("s1 s2 s1 s2").inf
    1
    >>> s.certificate["group"], s.complete, s.canonical
    ('B3', True, True)
    """

    canonical = True
    complete = True
    method = "garside"

    def __init__(self, presentation: Presentation, kind: str | None = None):
        super().__init__(presentation)
        if kind not in (None, "B", "P"):
            raise SolverError(f"kind must be 'B', 'P' or None, got {kind!r}")
        found = _identify(presentation, kind)
        if found is None:
            raise SolverError(
                f"{presentation} is not Artin's presentation of a braid group B_n or pure braid "
                "group P_n (generators in Artin's order, relators up to cyclic permutation and "
                "inversion); use fg.word_problem(P), which recognizes other presentations")
        self.kind, self.n = found
        if self.kind == "B":
            self._images: tuple[tuple[int, ...], ...] = tuple(
                (k,) for k in range(1, self.n))
        else:
            self._images = tuple(tuple(artin_generator_braid(i, j))
                                 for i, j in combinations(range(1, self.n + 1), 2))

    @property
    def certificate(self) -> dict:
        """Why the answers are proven: the theorems, and for P_n the embedding into B_n."""
        group = f"{self.kind}{self.n}"
        out = {"group": group, "n": self.n,
               "theorem": "Garside normal form: B_n is a Garside group, so the left normal "
                          "form Δ^k A_1..A_r (left-weighted simple factors) is unique "
                          "(Garside 1969; Thurston in Epstein et al., Word Processing in "
                          "Groups, ch. 9; Elrifai-Morton 1994)"}
        if self.kind == "P":
            out["embedding"] = (
                "A_ij -> s_(j-1)..s_(i+1) s_i^2 s_(i+1)^-1..s_(j-1)^-1 (artin_generator_braid): "
                "Artin's presentation is a presentation of the pure braid subgroup of B_n, so "
                "the map is injective (Artin 1925; Birman 1974, Lemma 1.8.2)")
            out["normal_form"] = ("Artin's combing u_2 u_3 .. u_n, u_j reduced in the free "
                                  "group U_j = <A_1j..A_(j-1)j> (Birman 1974, Cor. 1.8.3)")
        return out

    def braid(self, w: WordInput) -> list[int]:
        """Return the braid word (letters ±k for ``s_k^±1``) of a word of the presentation.

        Examples
        --------
        >>> import fpgroups as fg
        >>> BraidSolver(fg.examples.pure_braid_group(3)).braid("A13^-1")
        [2, -1, -1, -2]
        """
        return self._braid(self.presentation.word(w))

    def braid_normal_form(self, w: WordInput) -> LeftNormalForm:
        """Return Garside's left normal form (in B_n) of a word of the presentation."""
        return left_normal_form(self._braid(self.presentation.word(w)), self.n)

    def is_identity(self, w: WordInput) -> bool:
        """Decide whether ``w`` is trivial (Garside's normal form; never None)."""
        return self.braid_normal_form(w).is_identity()

    def equal(self, u: WordInput, v: WordInput) -> bool:
        """Decide whether ``u`` and ``v`` are equal (Garside's normal forms; never None)."""
        return self.braid_normal_form(u) == self.braid_normal_form(v)

    def _braid(self, word: Word) -> list[int]:
        out: list[int] = []
        for x in word:
            image = self._images[abs(x) - 1]
            out.extend(image if x > 0 else [-y for y in reversed(image)])
        return out

    def _reduce(self, word: Word) -> Word:
        if self.kind == "B":
            return Word(left_normal_form(list(word), self.n).to_braid())
        return _comb(word, self.n)


def _identify(P: Presentation, kind: str | None) -> tuple[str, int] | None:
    """``(kind, n)`` when P has exactly Artin's relators of B_n or P_n, else None."""
    g = P.n_generators
    if any(len(r) > 12 for r in P.relators):    # Artin's relators are short: a cheap refusal
        return None
    given = {r.cyclic_normal_form() for r in P.relators if r}
    if kind in (None, "B") and given == _keys("B", g + 1):
        return "B", g + 1
    n = 1
    while n * (n - 1) // 2 < g:
        n += 1
    if n * (n - 1) // 2 == g and kind in (None, "P") and given == _keys("P", n):
        return "P", n
    return None


@cache
def _keys(kind: str, n: int) -> frozenset:
    P = braid_group(n) if kind == "B" else pure_braid_group(n)
    return frozenset(r.cyclic_normal_form() for r in P.relators if r)


# -- Artin's combing ---------------------------------------------------------------------------
def _comb(word: Word, n: int) -> Word:
    """Artin's combed word of a word in the generators of ``pure_braid_group(n)``."""
    pairs = list(combinations(range(1, n + 1), 2))
    index = {p: k + 1 for k, p in enumerate(pairs)}
    # u[j] is a word of the free group U_j, letter i standing for A_ij (1 <= i < j)
    u: dict[int, Word] = {j: Word() for j in range(2, n + 1)}
    for x in word:
        r, s = pairs[abs(x) - 1]
        sign = 1 if x > 0 else -1
        # (u_2 .. u_s .. u_n) x = u_2 .. (u_s x) (x^-1 u_(s+1) x) .. (x^-1 u_n x)
        u[s] = u[s] * Word([sign * r])
        for j in range(s + 1, n + 1):
            if u[j]:
                images = _conjugation(r, s, j, sign)
                u[j] = Word.product(images[abs(y) - 1] if y > 0 else images[abs(y) - 1].inverse()
                                    for y in u[j])
                if len(u[j]) > MAX_COMBED_LENGTH:
                    raise BudgetExceededError(
                        f"the combed normal form of this word in P{n} would exceed "
                        f"{MAX_COMBED_LENGTH} letters (MAX_COMBED_LENGTH); equal() and "
                        "is_identity() decide it without combing",
                        budget=f"MAX_COMBED_LENGTH={MAX_COMBED_LENGTH}")
    letters: list[int] = []
    for j in range(2, n + 1):
        letters.extend((1 if y > 0 else -1) * index[(abs(y), j)] for y in u[j])
    return Word(letters)


@cache
def _conjugation(r: int, s: int, j: int, sign: int) -> tuple[Word, ...]:
    """Images of ``A_1j..A_(j-1)j`` (letters ``1..j-1``) under ``y -> x^-1 y x``, x = A_rs^sign.

    For ``x = A_rs`` these are the relators of :func:`fpgroups.examples.pure_braid_group` read
    as rewriting rules (``s < j``); for ``x = A_rs^-1`` the inverse automorphism: with
    ``a = A_rj``, ``b = A_sj``, ``c = a b`` (fixed by conjugation by ``A_rs``) it sends
    ``a -> c^-1 a c``, ``b -> c^-1 a^-1 c c`` and ``A_ij -> d'^-1 A_ij d'`` for ``r < i < s``,
    where ``d'`` is the image of ``[a, b] = a b a^-1 b^-1``.
    """
    a, b = Word([r]), Word([s])
    c = a * b
    if sign > 0:
        image_a, image_b = c * a * c.inverse(), a * b * a.inverse()
        d = a * b * a.inverse() * b.inverse()
        inner = d                                   # A_ij -> d A_ij d^-1
    else:
        image_a, image_b = c.inverse() * a * c, c.inverse() * a.inverse() * c * c
        d = image_a * image_b * image_a.inverse() * image_b.inverse()
        inner = d.inverse()                         # A_ij -> d'^-1 A_ij d'
    out = []
    for i in range(1, j):
        y = Word([i])
        if i == r:
            out.append(image_a)
        elif i == s:
            out.append(image_b)
        elif r < i < s:
            out.append(inner * y * inner.inverse())
        else:
            out.append(y)
    return tuple(out)
