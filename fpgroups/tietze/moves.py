"""Tietze moves, each returning ``(new_presentation, isomorphism)`` with explicit proofs.

The four moves (add or remove a relator that is a consequence, add a generator ``g = w``,
eliminate a generator occurring exactly once in a relator) and two bookkeeping moves
(replace a relator by an equivalent one, rename/permute/invert generators). Each
returned :class:`~fpgroups.homomorphism.Isomorphism` carries
:class:`~fpgroups.proofs.Consequence` proofs for all its claims, so ``iso.verify()``
checks it by free reduction alone. :func:`simplify` (in :mod:`fpgroups.tietze.simplification`)
chains these moves.

Examples
--------
>>> import fpgroups as fg
>>> from fpgroups import tietze
>>> P = fg.Presentation.parse("<a, b, c | a b c^-1>")
>>> Q, iso = tietze.eliminate_generator(P, "c")
>>> str(Q), P.format(iso.inverse(Q.word("a b")))
('<a, b>', 'a b')
>>> iso.verify().proven
True

References
----------
Magnus, Karrass & Solitar, *Combinatorial Group Theory*, section 1.5 (Tietze's theorem).
"""

from __future__ import annotations

import operator
from collections.abc import Sequence

from ..errors import TietzeError, VerificationError
from ..homomorphism import Homomorphism, Isomorphism
from ..presentation import Presentation, WordInput
from ..proofs import Consequence, Factor, conjugacy_proof, lift_generator_proofs
from ..words import Word

__all__ = ["add_relator", "remove_relator", "add_generator", "eliminate_generator",
           "replace_relator", "relabel"]

_EMPTY = Consequence(())


def _identity_iso(P: Presentation, Q: Presentation, fwd: tuple, bwd: tuple,
                  description: str) -> Isomorphism:
    """Isomorphism for moves that keep the generators (identity maps both ways)."""
    ids_p = [Word._from_reduced((i + 1,)) for i in range(P.n_generators)]
    proofs = (fwd, bwd, (_EMPTY,) * P.n_generators, (_EMPTY,) * Q.n_generators)
    return Isomorphism(Homomorphism(P, Q, ids_p), Homomorphism(Q, P, ids_p), proofs,
                       description)


def add_relator(P: Presentation, relator: WordInput, proof: Consequence | None = None
                ) -> tuple[Presentation, Isomorphism]:
    """Append a relator that is a consequence of the relators of P.

    Parameters
    ----------
    relator : Word, text or letters
    proof : Consequence, optional
        Over P, proving ``relator`` trivial; found automatically when ``relator`` is
        trivial or a cyclic permutation (or inverse) of a conjugate of a relator.

    Raises
    ------
    TietzeError
        If no proof is given or found, or the given proof does not prove it.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a | a^2>")
    >>> str(add_relator(P, "a^-2")[0])
    '<a | a^2, a^-2>'
    """
    _check_presentation(P)
    w = P.word(relator)
    proof = _need_proof(P, w, proof, "the added relator")
    Q = Presentation(P.generators, P.relators + (w,), name=P.name)
    n = len(P.relators)
    fwd = tuple(Consequence((Factor(i),)) for i in range(n))
    bwd = fwd + (proof,)
    return Q, _identity_iso(P, Q, fwd, bwd, f"add relator {_brief(P, w)}")


def remove_relator(P: Presentation, index: int, proof: Consequence | None = None
                   ) -> tuple[Presentation, Isomorphism]:
    """Remove relator ``index`` (0-based), which must be a consequence of the others.

    Parameters
    ----------
    index : int
    proof : Consequence, optional
        Over P and not using relator ``index``; found automatically when the relator is
        trivial or a cyclic permutation/inverse of a conjugate of another relator.

    Raises
    ------
    TietzeError
        Index out of range, no proof, a proof that uses the removed relator itself, or
        a proof that does not prove it.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a b, b a>")
    >>> str(remove_relator(P, 1)[0])
    '<a, b | a b>'
    """
    _check_presentation(P)
    n = len(P.relators)
    index = _index(index, "relator index")
    if not 0 <= index < n:
        raise TietzeError(f"relator index {index} out of range 0..{n - 1}")
    if proof is not None and not isinstance(proof, Consequence):
        raise TietzeError(f"proof must be a Consequence, got {type(proof).__name__}")
    others = [i for i in range(n) if i != index]
    r = P.relators[index]
    if proof is None:
        proof = conjugacy_proof(P, r, others)
        if proof is None:
            raise TietzeError(
                f"relator {index} ({P.format(r)}) is not shown to follow from the others: "
                "pass proof=Consequence(...) over the remaining relators")
    if any(f.relator == index for f in proof.factors):
        raise TietzeError(f"the proof for removing relator {index} uses relator {index} itself")
    if not proof.proves(P, r):
        raise TietzeError(f"the proof does not prove relator {index} ({P.format(r)})")
    new_index = {old: new for new, old in enumerate(others)}
    Q = Presentation(P.generators, [P.relators[i] for i in others], name=P.name)
    remapped = Consequence(tuple(Factor(new_index[f.relator], f.exponent, f.conjugator)
                                 for f in proof.factors))
    fwd = tuple(remapped if i == index else Consequence((Factor(new_index[i]),))
                for i in range(n))
    bwd = tuple(Consequence((Factor(i),)) for i in others)
    return Q, _identity_iso(P, Q, fwd, bwd, f"remove relator {_brief(P, r)}")


def replace_relator(P: Presentation, index: int, relator: WordInput,
                    proof: Consequence | None = None, back_proof: Consequence | None = None
                    ) -> tuple[Presentation, Isomorphism]:
    """Replace relator ``index`` by an equivalent one (an add and a remove in one step).

    Parameters
    ----------
    relator : Word, text or letters
        The new relator.
    proof : Consequence, optional
        Over P, proving the new relator trivial.
    back_proof : Consequence, optional
        Over the new presentation, proving the old relator trivial. Both are found
        automatically when the new relator is a conjugate of the old one or its inverse.

    Raises
    ------
    TietzeError
        If a proof is missing or wrong.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | b^-1 a b a^-1>")
    >>> str(replace_relator(P, 0, "a b a^-1 b^-1")[0])
    '<a, b | a b a^-1 b^-1>'
    """
    _check_presentation(P)
    n = len(P.relators)
    index = _index(index, "relator index")
    if not 0 <= index < n:
        raise TietzeError(f"relator index {index} out of range 0..{n - 1}")
    w = P.word(relator)
    old = P.relators[index]
    proof = _need_proof(P, w, proof, f"the new relator {index}")
    rels = list(P.relators)
    rels[index] = w
    Q = Presentation(P.generators, rels, name=P.name)
    back_proof = _need_proof(Q, old, back_proof, f"the old relator {index}")
    fwd = tuple(back_proof if i == index else Consequence((Factor(i),)) for i in range(n))
    bwd = tuple(proof if i == index else Consequence((Factor(i),)) for i in range(n))
    return Q, _identity_iso(P, Q, fwd, bwd,
                            f"replace relator {_brief(P, old)} by {_brief(P, w)}")


def add_generator(P: Presentation, name: str, word: WordInput
                  ) -> tuple[Presentation, Isomorphism]:
    """Add a generator ``name`` with the defining relator ``name = word``.

    Raises
    ------
    InvalidPresentationError
        If ``name`` is already a generator or not a valid name.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<c, d>")
    >>> str(add_generator(P, "p", "c d")[0])
    '<c, d, p | p d^-1 c^-1>'
    """
    _check_presentation(P)
    w = P.word(word)
    n = P.n_generators
    g = Word._from_reduced((n + 1,))
    Q = Presentation(P.generators + (name,), P.relators + (g * w.inverse(),), name=P.name)
    ids = [Word._from_reduced((i + 1,)) for i in range(n)]
    fwd_rel = tuple(Consequence((Factor(i),)) for i in range(len(P.relators)))
    bwd_rel = fwd_rel + (_EMPTY,)
    defining = conjugacy_proof(Q, g.inverse() * w, [len(P.relators)])
    proofs = (fwd_rel, bwd_rel, (_EMPTY,) * n, (_EMPTY,) * n + (defining,))
    iso = Isomorphism(Homomorphism(P, Q, ids), Homomorphism(Q, P, ids + [w]), proofs,
                      f"add generator {name} = {_brief(P, w)}")
    return Q, iso


def eliminate_generator(P: Presentation, generator: str | int, relator: int | None = None
                        ) -> tuple[Presentation, Isomorphism]:
    """Eliminate a generator that occurs exactly once (exponent +-1) in a relator.

    The relator, rotated to ``u g^e``, gives ``g = u^-e``; the generator is substituted
    in the other relators (cyclically reduced) and the relator is dropped.

    Parameters
    ----------
    generator : str or int
        Name or 1-based index.
    relator : int, optional
        0-based index of the relator to use; default the shortest one that qualifies.

    Raises
    ------
    TietzeError
        If the generator occurs other than exactly once in the chosen relator (or in
        every relator, when none is chosen).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a b a b^-1>")
    >>> eliminate_generator(P, "a", relator=0)
    Traceback (most recent call last):
    ...
    fpgroups.errors.TietzeError: generator 'a' occurs 2 times in relator 0 (a b a b^-1),
    not exactly once
    """
    _check_presentation(P)
    gi = P.index(generator) if isinstance(generator, str) else \
        _index(generator, "generator (a name or a 1-based index)")
    if not 1 <= gi <= P.n_generators:
        raise TietzeError(f"generator index {gi} out of range 1..{P.n_generators}")
    gname = P.generators[gi - 1]
    if relator is None:
        ok = [k for k, r in enumerate(P.relators) if _occurrences(r, gi) == 1]
        if not ok:
            raise TietzeError(f"generator {gname!r} occurs exactly once in no relator")
        relator = min(ok, key=lambda k: (len(P.relators[k]), k))
    relator = _index(relator, "relator index")
    if not 0 <= relator < len(P.relators):
        raise TietzeError(f"relator index {relator} out of range 0..{len(P.relators) - 1}")
    r = P.relators[relator]
    count = _occurrences(r, gi)
    if count != 1:
        raise TietzeError(f"generator {gname!r} occurs {count} times in relator {relator} "
                          f"({P.format(r)}), not exactly once")
    pos = next(i for i, x in enumerate(r) if abs(x) == gi)
    e = 1 if r[pos] > 0 else -1
    u = r[pos + 1:] * r[:pos]
    value = u.inverse() if e == 1 else u  # g = value in P
    renumber = {i: (i if i < gi else i - 1) for i in range(1, P.n_generators + 1) if i != gi}
    Q_gens = tuple(g for i, g in enumerate(P.generators, 1) if i != gi)
    fwd_images = [Word._from_reduced((renumber[i],)) if i != gi else
                  Word([renumber[abs(x)] * (1 if x > 0 else -1) for x in value])
                  for i in range(1, P.n_generators + 1)]
    bwd_images = [Word._from_reduced((i,)) for i in renumber]
    phi = Homomorphism(P, Presentation(Q_gens), fwd_images)
    others = [k for k in range(len(P.relators)) if k != relator]
    new_rels, conjugators = [], []
    for k in others:
        a, c = phi._apply(P.relators[k]).cyclic_decomposition()
        new_rels.append(c)
        conjugators.append(a)
    Q = Presentation(Q_gens, new_rels, name=P.name)
    phi = Homomorphism(P, Q, fwd_images)
    psi = Homomorphism(Q, P, bwd_images)
    g_proof = conjugacy_proof(P, Word._from_reduced((-gi,)) * value, [relator])
    if g_proof is None:  # g^-1 value is a rotation of the relator's inverse: never happens
        raise VerificationError(f"internal error: no proof that {P.format(value)} equals "
                                f"{P.generators[gi - 1]}", check="eliminate_generator")
    src = tuple(g_proof if i == gi else _EMPTY for i in range(1, P.n_generators + 1))

    def round_trip(v):
        return psi._apply(phi._apply(v))

    fwd, bwd = [], []
    for k in range(len(P.relators)):
        if k == relator:
            fwd.append(_EMPTY)  # phi(r) freely reduces to 1 by construction
        else:
            j = others.index(k)
            fwd.append(Consequence((Factor(j, 1, conjugators[j].inverse()),)))
    for j, k in enumerate(others):
        rk = P.relators[k]
        proof = Consequence((Factor(k),)) * lift_generator_proofs(rk, round_trip, src)
        bwd.append(proof.conjugate(psi._apply(conjugators[j])))
    proofs = (tuple(fwd), tuple(bwd), src, (_EMPTY,) * Q.n_generators)
    return Q, Isomorphism(phi, psi, proofs,
                          f"eliminate {gname} = {_brief(P, value)} using {_brief(P, r)}")


def relabel(P: Presentation, order: Sequence[int] | None = None,
            signs: Sequence[int] | None = None, names: Sequence[str] | None = None,
            relator_order: Sequence[int] | None = None) -> tuple[Presentation, Isomorphism]:
    """Permute, invert and rename generators, and permute relators.

    New generator ``j`` is old generator ``order[j]`` (1-based) raised to ``signs[j]``.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<x, y | x^2 y^-3>")
    >>> str(relabel(P, [2, 1], [-1, 1], ["u", "v"])[0])
    '<u, v | v^2 u^3>'
    """
    _check_presentation(P)
    n = P.n_generators
    if names is not None and (isinstance(names, str) or len(list(names)) != n):
        raise TietzeError(f"names must be a sequence of {n} generator names, got {names!r}")
    order = list(order) if order is not None else list(range(1, n + 1))
    signs = list(signs) if signs is not None else [1] * n
    names = list(names) if names is not None else [P.generators[i - 1] for i in order]
    if sorted(order) != list(range(1, n + 1)) or len(signs) != n or \
            any(s not in (1, -1) for s in signs):
        raise TietzeError(f"order must be a permutation of 1..{n} and signs +-1 each")
    nr = len(P.relators)
    rel_order = list(relator_order) if relator_order is not None else list(range(nr))
    if sorted(rel_order) != list(range(nr)):
        raise TietzeError(f"relator_order must be a permutation of 0..{nr - 1}")
    fwd_images: list[Word] = [Word()] * n
    for j, (i, s) in enumerate(zip(order, signs, strict=True)):
        fwd_images[i - 1] = Word._from_reduced(((j + 1) * s,))
    bwd_images = [Word._from_reduced((i * s,)) for i, s in zip(order, signs, strict=True)]
    stub = Presentation(names)
    rels = [Homomorphism(P, stub, fwd_images)._apply(P.relators[k]) for k in rel_order]
    Q = Presentation(names, rels, name=P.name)
    position = {k: j for j, k in enumerate(rel_order)}
    fwd = tuple(Consequence((Factor(position[k]),)) for k in range(nr))
    bwd = tuple(Consequence((Factor(k),)) for k in rel_order)
    proofs = (fwd, bwd, (_EMPTY,) * n, (_EMPTY,) * n)
    return Q, Isomorphism(Homomorphism(P, Q, fwd_images), Homomorphism(Q, P, bwd_images),
                          proofs, "relabel generators")


# -- helpers ---------------------------------------------------------------------------
def _occurrences(w: Word, g: int) -> int:
    return sum(1 for x in w if x == g or x == -g)


def _check_presentation(P) -> None:
    if not isinstance(P, Presentation):
        raise TietzeError(f"a Tietze move needs an fpgroups.Presentation, got "
                          f"{type(P).__name__}")


def _index(value, what: str) -> int:
    """Return ``value`` as an integer index, else raise a TietzeError naming ``what``.

    Bools and floats are refused.
    """
    if isinstance(value, bool):
        raise TietzeError(f"{what} must be an integer, got {value!r}")
    try:
        return operator.index(value)
    except TypeError:
        raise TietzeError(f"{what} must be an integer, got {value!r}") from None


#: Longest word written out in full in a move's description (longer ones are abbreviated, so
#: describing a move costs constant time, not a pass over a relator of 10^5 letters).
_BRIEF_LETTERS = 200


def _brief(P: Presentation, w: Word) -> str:
    """Return ``P.format(w)``, abbreviated for words over :data:`_BRIEF_LETTERS` letters."""
    if len(w) <= _BRIEF_LETTERS:
        return P.format(w)
    return f"{P.format(w[:20])} ... ({len(w)} letters)"


def _need_proof(P: Presentation, w: Word, proof: Consequence | None, what: str
                ) -> Consequence:
    if proof is not None and not isinstance(proof, Consequence):
        raise TietzeError(f"the proof for {what} must be a Consequence, got "
                          f"{type(proof).__name__}")
    if proof is None:
        proof = conjugacy_proof(P, w)
        if proof is None:
            raise TietzeError(
                f"{what} ({P.format(w)}) is not shown to be a consequence of the relators "
                "(it is not trivial or a conjugate of a relator): pass proof=Consequence(...)")
    elif not proof.proves(P, w):
        raise TietzeError(f"the proof given for {what} ({P.format(w)}) does not prove it: "
                          f"the product is {P.format(proof.word(P))}")
    return proof
