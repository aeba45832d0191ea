"""The coordination space's presentation is P_N: an isomorphism with explicit proofs.

:func:`proven_pure_braid_isomorphism` returns the isomorphism of
:func:`~topo.coordination.braids.pure_braid_isomorphism` carrying explicit proofs
(products of conjugates of relators, :mod:`fpgroups.proofs`) for the checks on the
geometric side, so that ``iso.verify()`` proves every check for N = 5 (and N = 3, 4)
without Knuth--Bendix:

- *source generators* (``x^-1 B(F(x))`` trivial in the geometric presentation C): each
  piece ``u_{m,p/sigma}`` is eliminated through a type-1b relator
  ``u_{m,p/sigma} = t u_{m,p/sigma'} t^-1``; the proof is that relator's conjugate,
  times the (conjugated) proof for ``u_{m,p/sigma'}``;
- *backward relators* (Artin's relators, mapped to C, trivial there): each Artin
  relator ``a`` is first proven in ``Q = <A_ij | F(r) : r a relator of C>`` (one
  conjugate of an image when it is one, else by the bounded substitution search
  :func:`fpgroups.dehn.proof_search.search_proof`), and the proof is pushed to C along
  ``B`` (:func:`fpgroups.proofs.map_consequence`), each ``B(F(r))`` being proven from
  ``r`` and the generator proofs (:func:`fpgroups.proofs.lift_generator_proofs`);
- *target generators*: ``A_ij -> t_ij -> A_ij`` is the identity (free reduction);
- *forward relators* (C's relators, mapped to P_N, trivial there): decided by Garside's
  normal form (the front door's ``garside`` method for Artin's presentation of P_N).

Examples
--------
>>> from topo import CoordinationSpace
>>> iso = proven_pure_braid_isomorphism(CoordinationSpace(3))
>>> record = iso.verify()
>>> record.proven, len(record.checks)
(True, 12)
"""

from __future__ import annotations

from fpgroups import Homomorphism, Isomorphism, Presentation, Word
from fpgroups.dehn.proof_search import search_proof
from fpgroups.errors import VerificationError
from fpgroups.proofs import Consequence, Factor, conjugacy_proof, lift_generator_proofs, \
    map_consequence

from .braids import pure_braid_isomorphism

__all__ = ["proven_pure_braid_isomorphism"]


def proven_pure_braid_isomorphism(space, *, max_seconds: float = 10.0) -> Isomorphism:
    """Return the isomorphism to Artin's P_N with explicit proofs (see the module docstring).

    Parameters
    ----------
    space : CoordinationSpace
    max_seconds : float
        Budget of each proof search for an Artin relator (most need none: they are
        conjugates of images of the geometric relators).

    Returns
    -------
    Isomorphism
        Its ``proofs`` hold a proof for every source generator, every target generator
        and every Artin relator found within the budget (None for one not found, which
        ``verify`` then leaves to a solver); the forward relators are None (decided in
        P_N).

    Raises
    ------
    fpgroups.errors.VerificationError
        If a type-1b relator that the elimination relies on is missing (a bug in the
        derivation of the relators).
    """
    base = pure_braid_isomorphism(space)
    F, B = base.forward, base.backward
    C, P = F.source, F.target
    index = {piece: g + 1 for g, piece in enumerate(space.pieces)}

    gen_proofs: list[Consequence | None] = [None] * C.n_generators

    def generator_proof(m, p, sigma) -> Consequence:
        g = index[(m, p, sigma)]
        done = gen_proofs[g - 1]
        if done is not None:
            return done
        if "+" not in sigma:
            proof = Consequence(())                          # B(F(t_mp)) = t_mp
        else:
            k = sigma.index("+")
            prime = sigma[:k] + ("-",) + sigma[k + 1:]
            n = m + 1 + k
            t = Word([index[(m, n, ("-",) * (n - m - 1))]])
            y = Word([index[(m, p, prime)]])
            x = Word([g])
            step = conjugacy_proof(C, x.inverse() * t * y * t.inverse())
            if step is None:
                raise VerificationError(
                    f"no type-1b relator {C.format(x)} = {C.format(t * y * t.inverse())}",
                    check="type-1b relator")
            proof = step * generator_proof(m, p, prime).conjugate(t.inverse())
        gen_proofs[g - 1] = proof
        return proof

    for piece in space.pieces:
        generator_proof(*piece)
    proofs_c = [p for p in gen_proofs if p is not None]

    # Q: Artin's generators, relators the images of C's; each proven in C from its relator
    kept = [k for k, r in enumerate(C.relators) if F._apply(r)]
    Q = Presentation(P.generators, [F._apply(C.relators[k]) for k in kept])
    q_proofs = [Consequence((Factor(k, 1, Word()),))
                * lift_generator_proofs(C.relators[k], None, proofs_c) for k in kept]
    to_c = Homomorphism(Q, C, B.images)
    backward: list[Consequence | None] = []
    for a in P.relators:
        proof = conjugacy_proof(Q, a)
        if proof is None:
            proof = search_proof(Q, a, max_nodes=200_000, max_seconds=max_seconds)
        backward.append(None if proof is None else map_consequence(proof, to_c, q_proofs))
    target = [Consequence(()) for _ in P.generators]
    forward: list[Consequence | None] = [None] * len(C.relators)
    return Isomorphism(F, B, (forward, backward, proofs_c, target),
                       f"coordination space of {space.n_robots} robots to Artin's P_"
                       f"{space.n_robots}: explicit proofs on the geometric side")
