"""Linear-time normal forms in Z^m x F_k, the robots' group among them.

In the standard presentation ``<z_1..z_m, y_1..y_k | [z_i, z_j], [z_i, y_j]>`` the map
``w -> (exponent sums of the z_i, w with the z_i deleted)`` is a homomorphism onto
``Z^m x F_k`` (every relator maps to the identity) with an inverse ``(v, f) -> z^v f``, so
an element is determined by that pair. The normal form ``z_1^v1 .. z_m^vm f`` (``f``
freely reduced) is therefore canonical and the word problem is decided in one linear
pass, where a rewriting system has to move each central letter across the word.

Examples
--------
>>> import fpgroups as fg
>>> Q = fg.Presentation.parse("<a, p, q | [a, p], [a, q]>")
>>> s = DirectProductSolver(Q, 1)
>>> Q.format(s.normal_form("p a q a^-1 a p^-1 a"))
'a^2 p q p^-1'
>>> s.equal("a p", "p a"), s.equal("p q", "q p")
(True, False)
"""

from __future__ import annotations

from ..errors import SolverError
from ..presentation import Presentation
from ..words import Word, free_reduce
from .base import Solver

__all__ = ["DirectProductSolver", "direct_product_presentation"]


def direct_product_presentation(m: int, k: int, names=None) -> Presentation:
    """Return the standard presentation of ``Z^m x F_k``: the first m generators are central.

    Examples
    --------
    >>> str(direct_product_presentation(1, 2, ["a", "p", "q"]))
    '<a, p, q | a^-1 p^-1 a p, a^-1 q^-1 a q>'
    """
    n = m + k
    names = list(names) if names is not None else [f"x{i + 1}" for i in range(n)]
    rels = [Word([i]).commutator(Word([j])) for i in range(1, m + 1)
            for j in range(i + 1, n + 1)]
    return Presentation(names, rels)


class DirectProductSolver(Solver):
    """Canonical, complete solver for the standard presentation of ``Z^m x F_k``.

    Parameters
    ----------
    presentation : Presentation
        Must have exactly the relators of :func:`direct_product_presentation` (up to
        inversion and cyclic permutation); checked, so the certificate is honest.
    m : int
        Number of central generators (the first m).

    Raises
    ------
    SolverError
        If the relators are not those of the standard presentation.
    """

    canonical = True
    complete = True
    method = "standard-form"

    def __init__(self, presentation: Presentation, m: int):
        super().__init__(presentation)
        n = presentation.n_generators
        if not 0 <= m <= n:
            raise SolverError(f"{m} central generators asked for in a presentation on {n}")
        expected = direct_product_presentation(m, n - m, presentation.generators)
        key = {r.cyclic_normal_form() for r in expected.relators}
        given = {r.cyclic_normal_form() for r in presentation.relators if r}
        if given != key:
            raise SolverError(
                f"{presentation} is not the standard presentation of Z^{m} x F{n - m} "
                "(relators [z_i, x] for the first m generators z_i and every other x)")
        self.m = m

    @property
    def certificate(self) -> str:
        """Why the solver is complete: the normal form of a direct product Z^m x F_k."""
        return (f"Z^{self.m} x F{self.presentation.n_generators - self.m}: w -> (exponent "
                "sums of the central generators, w with them deleted) is an isomorphism "
                "onto the direct product, so z^v f (f freely reduced) is a normal form")

    def _reduce(self, word: Word) -> Word:
        m = self.m
        sums = [0] * (m + 1)
        rest = []
        for x in word:
            if -m <= x <= m:
                sums[abs(x)] += 1 if x > 0 else -1
            else:
                rest.append(x)
        central: list[int] = []
        for i in range(1, m + 1):
            e = sums[i]
            central += [i] * e if e > 0 else [-i] * -e
        return Word._from_reduced(tuple(central) + free_reduce(rest))
