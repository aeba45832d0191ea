"""Reidemeister-Schreier: a presentation of a subgroup of finite index, with its inclusion.

Given a transitive action of G = <X | R> on k cosets (coset 0 = H), a Schreier
transversal (coset representatives ``u_c`` closed under prefixes, from a breadth-first
spanning tree of the action) gives one generator ``s_(c,x) = u_c x u_(c.x)^-1`` per
(coset, generator) edge off the tree. Rewriting ``u_c r u_c^-1`` for every relator r
and coset c as a word in these generators gives the relators of H (Reidemeister's
theorem): ``H = <s_(c,x) | rewrite(c, r)>``. The inclusion sends ``s_(c,x)`` to its
word in G, and maps the relator ``rewrite(c, r)`` to ``u_c r u_c^-1`` exactly (the
rewriting telescopes), so its well-definedness has an explicit proof: one conjugate of
one relator per relator, checked by free reduction alone.

The presentation is then simplified by Tietze moves (:func:`fpgroups.simplify`), whose
isomorphism carries proofs too; the returned inclusion is the composite, with proofs
pushed through it (:func:`fpgroups.proofs.map_consequence`).

References
----------
W. Magnus, A. Karrass & D. Solitar, *Combinatorial Group Theory*, section 2.3.
C. C. Sims, *Computation with Finitely Presented Groups*, section 2.9.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^2>")      # S3
>>> H = fg.low_index_subgroups(P, 2)[1]                          # A3, index 2
>>> S = fg.subgroup_presentation(P, H)
>>> str(S.presentation), S.index, S.verify()
('<b_1 | b_1^3>', 2, True)
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .._parsing import is_valid_name
from ..errors import InvalidArgumentError, VerificationError
from ..homomorphism import Homomorphism, Isomorphism
from ..presentation import Presentation
from ..proofs import Consequence, Factor, map_consequence
from ..tietze.moves import relabel
from ..tietze.simplification import simplify
from ..words import Word
from .low_index import (Subgroup, _inverses, act, check_permutation_action,
                        schreier_transversal)

__all__ = ["SubgroupPresentation", "subgroup_presentation", "schreier_presentation"]


@dataclass(frozen=True)
class SubgroupPresentation:
    """A presentation of a subgroup H of finite index of P, with the inclusion H -> P.

    Attributes
    ----------
    presentation : Presentation
        The (simplified) presentation of H.
    inclusion : Homomorphism
        ``presentation -> P``: each generator of H to its word in P.
    index : int
        ``[P : H]``.
    permutations : tuple of tuple of int
        The action of P on the cosets of H (``permutations[i][c] = c . g_(i+1)``).
    proofs : tuple of Consequence
        One proof over P per relator of ``presentation``, that the inclusion sends it to 1.
    schreier : Presentation
        The unsimplified Reidemeister-Schreier presentation.
    isomorphism : Isomorphism
        ``schreier -> presentation`` (the Tietze moves, with their proofs).
    """

    presentation: Presentation
    inclusion: Homomorphism
    index: int
    permutations: tuple[tuple[int, ...], ...] = field(repr=False)
    proofs: tuple[Consequence, ...] = field(repr=False, compare=False)
    schreier: Presentation = field(repr=False, compare=False)
    isomorphism: Isomorphism = field(repr=False, compare=False)

    def verify(self) -> bool:
        """Check the inclusion: well defined (by its proofs) and into H; raise, else True.

        Raises
        ------
        VerificationError
            A relator's proof is wrong, or a generator's image does not fix coset 0.
        """
        record = self.inclusion.check_well_defined(self.proofs)
        if not record.proven:
            raise VerificationError("the inclusion is not proven well defined",
                                    check="inclusion")
        P = self.inclusion.target
        for g, w in zip(self.presentation.generators, self.inclusion.images, strict=True):
            if act(self.permutations, 0, w) != 0:
                raise VerificationError(f"generator {g} maps to {P.format(w)}, which is not "
                                        "in the subgroup (it moves coset 0)", check=g)
        self.isomorphism.verify()
        return True


def _names(P: Presentation, edges: list[tuple[int, int]]) -> list[str]:
    names = [f"{P.generators[g]}_{c}" for c, g in edges]
    if len(set(names)) == len(names) and all(is_valid_name(x) for x in names):
        return names
    return [f"s{j + 1}" for j in range(len(edges))]


def schreier_presentation(P: Presentation, permutations: object
                          ) -> tuple[Presentation, Homomorphism, tuple[Consequence, ...]]:
    """Return the unsimplified Reidemeister-Schreier presentation of the stabilizer of coset 0.

    Parameters
    ----------
    P : Presentation
    permutations : sequence of sequences of int
        A transitive action of P (one permutation of ``range(k)`` per generator; checked).

    Returns
    -------
    (H, inclusion, proofs)
        The presentation (generator ``a_c`` is ``u_c a u_(c.a)^-1``), the inclusion
        ``H -> P`` and one proof per relator of H that the inclusion kills it.

    Examples
    --------
    >>> H, inc, proofs = schreier_presentation(Presentation.parse("<a | a^4>"), [[1, 0]])
    >>> str(H), inc.format()
    ('<a_1 | a_1^2>', 'a_1 -> a^2')
    """
    perms = check_permutation_action(P, permutations)
    k = len(perms[0]) if perms else 1
    m = P.n_generators
    inverse = _inverses(perms)
    u, tree = schreier_transversal(perms)
    edges = [(c, g) for c in range(k) for g in range(m) if (c, g) not in tree]
    number = {e: j + 1 for j, e in enumerate(edges)}
    images = [u[c] * Word._from_reduced((g + 1,)) * u[perms[g][c]].inverse()
              for c, g in edges]

    def rewrite(c: int, w: Word) -> Word:
        out: list[int] = []
        for x in w:
            if x > 0:
                s = number.get((c, x - 1))
                c = perms[x - 1][c]
                if s is not None:
                    out.append(s)
            else:
                d = inverse[-x - 1][c]
                s = number.get((d, -x - 1))
                c = d
                if s is not None:
                    out.append(-s)
        return Word(out)

    relators: list[Word] = []
    proofs: list[Consequence] = []
    seen: set[Word] = set()
    for i, r in enumerate(P.relators):
        for c in range(k):
            w = rewrite(c, r)
            if not w:
                continue
            key = w.cyclic_normal_form()
            key2 = w.inverse().cyclic_normal_form()
            if key in seen or key2 in seen:
                continue
            seen.add(key)
            relators.append(w)
            # the inclusion sends w to u_c r u_c^-1 = Factor(i, 1, u_c^-1)
            proofs.append(Consequence((Factor(i, 1, u[c].inverse()),)))
    name = f"subgroup of index {k} of {P.name}" if P.name else None
    H = Presentation(_names(P, edges), relators, name=name)
    inclusion = Homomorphism(H, P, images)
    return H, inclusion, tuple(proofs)


def subgroup_presentation(P: Presentation, subgroup: object, *, simplify_result: bool = True,
                          max_seconds: float | None = 10.0) -> SubgroupPresentation:
    """Present a subgroup of finite index of ``P``, with the inclusion homomorphism.

    Parameters
    ----------
    P : Presentation
    subgroup : Subgroup, an object with ``permutations()``, or a sequence of permutations
        The coset action of P (coset 0 = the subgroup): a
        :class:`~fpgroups.subgroups.low_index.Subgroup`, a coset table with a
        ``permutations()`` method, or one permutation of ``range(k)`` per generator.
    simplify_result : bool
        Simplify by Tietze moves (default True); False keeps the Schreier presentation.
    max_seconds : float, optional
        Budget of the simplification (default 10 s; the best presentation reached is kept).

    Returns
    -------
    SubgroupPresentation

    Raises
    ------
    InvalidPermutationActionError
        If the action is not a transitive action of P (the message says where).

    Examples
    --------
    >>> import fpgroups as fg
    >>> S = fg.subgroup_presentation(fg.Presentation.parse("<a, b>"), [[1, 0], [0, 1]])
    >>> str(S.presentation), S.inclusion.format()
    ('<b_0, a_1, b_1>', 'b_0 -> b, a_1 -> a^2, b_1 -> a b a^-1')
    """
    if not isinstance(P, Presentation):
        raise InvalidArgumentError(f"subgroup_presentation needs an fpgroups.Presentation, "
                                   f"got {type(P).__name__}")
    if isinstance(subgroup, Subgroup):
        if subgroup.group != P:
            raise InvalidArgumentError("the subgroup is a subgroup of another presentation")
        permutations: object = subgroup.permutations
    elif callable(method := getattr(subgroup, "permutations", None)):
        permutations = method()
    else:
        permutations = subgroup
    perms = check_permutation_action(P, permutations)
    H, inclusion, proofs = schreier_presentation(P, perms)
    if simplify_result:
        Q, iso = simplify(H, max_seconds=max_seconds)
    else:
        Q, iso = relabel(H)                   # the identity move
    back = iso.backward                       # Q -> H
    iso_proofs = iso.proofs
    if iso_proofs is None:      # Tietze isomorphisms always carry proofs
        raise VerificationError("the Tietze isomorphism came without proofs",
                                check="simplification")
    composite = back.then(inclusion)          # Q -> P
    q_proofs = tuple(map_consequence(p, inclusion, proofs) for p in iso_proofs[1])
    k = len(perms[0]) if perms else 1
    return SubgroupPresentation(Q, composite, k, perms, q_proofs, H, iso)
