"""Carry a presentation onto a standard one that it matches up to relabelling.

Shared by the recognizers (:mod:`~fpgroups.recognition.search`,
:mod:`~fpgroups.recognition.braid_groups`): once a matcher has found the generator order and
signs under which the relators of ``Q`` are those of ``standard`` up to cyclic permutation
and inversion, :func:`conform` writes the Tietze moves (each with explicit proofs) that
reach ``standard`` exactly.
"""

from __future__ import annotations

from ..errors import VerificationError
from ..homomorphism import Isomorphism
from ..tietze.moves import relabel, replace_relator

__all__ = ["conform"]


def conform(Q, iso, order, signs, standard) -> Isomorphism:
    """Relabel Q onto the standard generators, then write its relators exactly.

    ``iso`` goes from the original presentation to ``Q``; the result goes from it to
    ``standard``. New generator ``j`` is ``Q``'s generator ``order[j]`` to the power
    ``signs[j]`` (as :func:`~fpgroups.tietze.moves.relabel`).

    Raises
    ------
    VerificationError
        If the moves do not reach ``standard`` (the match was wrong: never a wrong map).
    """
    R, step = relabel(Q, order, signs, standard.generators)
    iso = iso.then(step)
    keys = [r.cyclic_normal_form() for r in R.relators]
    rel_order = [keys.index(s.cyclic_normal_form()) for s in standard.relators]
    R, step = relabel(R, relator_order=rel_order)
    iso = iso.then(step)
    for k, s in enumerate(standard.relators):
        if R.relators[k] != s:
            R, step = replace_relator(R, k, s)
            iso = iso.then(step)
    if R != standard:   # the moves above reach it by construction; never return a wrong map
        raise VerificationError(f"internal error: the moves reached {R}, not {standard}",
                                check="recognize")
    return iso
