"""Homomorphisms and isomorphisms between presented groups, with their verification.

A :class:`Homomorphism` sends each source generator to a word of the target. It is
well defined when every source relator maps to the identity of the target; that is
decided by an explicit :class:`~fpgroups.proofs.Consequence`, by free reduction, or by a
complete word-problem solver, and otherwise reported as *unproven*, never as proven.

An :class:`Isomorphism` is a pair of mutually inverse homomorphisms. Isomorphisms built
by Tietze moves (:mod:`fpgroups.tietze`) carry explicit proofs of all four facts (both
maps well defined, both composites the identity on generators), so ``verify()`` needs no
solver at all, and they carry the chain of moves, so they can be replayed step by step.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b>")
>>> swap = fg.Homomorphism(P, P, ["b", "a"])
>>> P.format(swap(P.word("a b^2")))
'b a^2'
>>> iso = fg.Isomorphism(swap, swap)
>>> iso.verify().methods()
['free reduction']
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from .errors import HomomorphismError, SolverError, VerificationError
from .presentation import Presentation, WordInput
from .proofs import Consequence, compose_proofs
from .words import Word

__all__ = ["Homomorphism", "Isomorphism", "Check", "VerificationRecord", "set_default_decider"]


@dataclass(frozen=True)
class Check:
    """One verified (or unproven) claim: ``name``, ``status`` and the ``method`` used."""

    name: str
    status: str  # 'proven' or 'unproven'
    method: str


@dataclass(frozen=True)
class VerificationRecord:
    """What a verification checked, and by which method."""

    checks: tuple[Check, ...]

    @property
    def proven(self) -> bool:
        """True when every check is proven."""
        return all(c.status == "proven" for c in self.checks)

    def methods(self) -> list[str]:
        """Return the distinct methods used, sorted."""
        return sorted({c.method for c in self.checks})

    def __str__(self) -> str:
        counts: dict[tuple[str, str], int] = {}
        for c in self.checks:
            counts[c.status, c.method] = counts.get((c.status, c.method), 0) + 1
        parts = [f"{n} {status} by {method}" for (status, method), n in sorted(counts.items())]
        return f"{len(self.checks)} checks: " + ", ".join(parts)


class Homomorphism:
    """A map of presented groups given by the images of the source generators.

    Parameters
    ----------
    source, target : Presentation
    images : sequence or mapping
        One target word (Word, text or letters) per source generator, in order, or a
        mapping from source generator names to target words.

    Raises
    ------
    HomomorphismError
        Wrong number of images, an unknown source generator, or an image that is not a
        word of the target (the message names the generator).

    Examples
    --------
    >>> import fpgroups as fg
    >>> Z = fg.Presentation.parse("<t>")
    >>> P = fg.Presentation.parse("<x, y | x y x = y x y>")
    >>> h = fg.Homomorphism(P, Z, {"x": "t", "y": "t"})
    >>> h.check_well_defined().proven
    True
    """

    __slots__ = ("source", "target", "images")

    source: Presentation
    target: Presentation
    images: tuple[Word, ...]

    def __init__(self, source: Presentation, target: Presentation,
                 images: Sequence[WordInput] | Mapping[str, WordInput]):
        if not isinstance(source, Presentation) or not isinstance(target, Presentation):
            raise HomomorphismError("source and target must be fpgroups.Presentation objects")
        if isinstance(images, Mapping):
            unknown = [g for g in images if g not in source.generators]
            if unknown:
                raise HomomorphismError(
                    f"image given for {unknown[0]!r}, which is not a generator of the source "
                    f"(generators: {', '.join(source.generators)})")
            missing = [g for g in source.generators if g not in images]
            if missing:
                raise HomomorphismError(f"no image given for source generator {missing[0]!r}")
            images = [images[g] for g in source.generators]
        try:
            images = list(images)
        except TypeError:
            raise HomomorphismError(f"images must be a sequence of target words (one per "
                                    f"source generator) or a mapping, got "
                                    f"{type(images).__name__}") from None
        if len(images) != source.n_generators:
            raise HomomorphismError(
                f"{len(images)} images given for {source.n_generators} source generators "
                f"({', '.join(source.generators)})")
        words = []
        for g, w in zip(source.generators, images, strict=True):
            try:
                words.append(target.word(w))
            except (ValueError, TypeError) as e:
                raise HomomorphismError(
                    f"image of {g!r} is not a word of the target: {str(e).splitlines()[0]}"
                ) from None
        object.__setattr__(self, "source", source)
        object.__setattr__(self, "target", target)
        object.__setattr__(self, "images", tuple(words))

    def __setattr__(self, name, value):
        raise AttributeError(f"Homomorphism is immutable: cannot set {name!r}")

    def __reduce__(self):
        return (Homomorphism, (self.source, self.target, self.images))

    def __call__(self, w: WordInput) -> Word:
        """Return the image of a source word."""
        return self._apply(self.source.word(w))

    def _apply(self, w: Word) -> Word:
        images = self.images
        out: list[int] = []
        for x in w:
            img = images[x - 1].letters if x > 0 else images[-x - 1].inverse().letters
            for y in img:  # free reduction at the seam, letter by letter
                if out and out[-1] == -y:
                    out.pop()
                else:
                    out.append(y)
        return Word._from_reduced(tuple(out))

    def then(self, other: Homomorphism) -> Homomorphism:
        """Return the composite ``other o self`` (first this map, then ``other``).

        Raises
        ------
        HomomorphismError
            If ``other`` does not start where this map ends.
        """
        if not isinstance(other, Homomorphism):
            raise HomomorphismError(f"can only compose with a Homomorphism, got "
                                    f"{type(other).__name__}")
        if other.source != self.target:
            raise HomomorphismError("cannot compose: the second map's source is not the "
                                    "first map's target")
        return Homomorphism(self.source, other.target,
                            [other._apply(w) for w in self.images])

    def check_well_defined(self, proofs: Sequence[Consequence | None] | None = None, *,
                           solver: Decider = None) -> VerificationRecord:
        """Check that every source relator maps to the identity of the target.

        Parameters
        ----------
        proofs : sequence of Consequence or None, optional
            One explicit proof (over the target) per source relator, or None.
        solver : Solver or callable, optional
            Decides the images that free reduction leaves: a solver for the target, or a
            function ``P -> Solver`` (None: the front door :func:`fpgroups.word_problem`,
            registered as the default by :mod:`fpgroups.front_door`). Only a solver with
            ``complete=True`` is used.

        Returns
        -------
        VerificationRecord
            One check per relator: 'explicit proof', 'free reduction', a complete
            solver's method, or 'unproven' when nothing decided it.

        Raises
        ------
        VerificationError
            If an explicit proof is wrong, or a complete solver shows that a relator's
            image is nontrivial (the map is not a homomorphism).
        """
        _check_proofs(proofs, len(self.source.relators), "source relator")
        cache: dict = {"decider": solver}
        checks = []
        for k, r in enumerate(self.source.relators):
            name = f"relator {k + 1} ({self.source.format(r)}) maps to 1"
            img = self._apply(r)
            proof = proofs[k] if proofs is not None else None
            if proof is not None:
                if not proof.proves(self.target, img):
                    raise VerificationError(f"{name}: the explicit proof is wrong", check=name)
                checks.append(Check(name, "proven", "explicit proof"))
            else:
                checks.append(_decide(self.target, img, name, cache))
        return VerificationRecord(tuple(checks))

    def format(self) -> str:
        """Return the images as text, ``a -> w, ...``."""
        return ", ".join(f"{g} -> {self.target.format(w)}"
                         for g, w in zip(self.source.generators, self.images, strict=True))

    def __repr__(self) -> str:
        return f"<Homomorphism {self.format()}>"


def _check_proofs(proofs, n: int, what: str) -> None:
    """Raise HomomorphismError unless ``proofs`` is None or n Consequences/Nones."""
    if proofs is None:
        return
    try:
        proofs = list(proofs)
    except TypeError:
        raise HomomorphismError(f"proofs must be a sequence of Consequence or None, got "
                                f"{type(proofs).__name__}") from None
    if len(proofs) != n:
        raise HomomorphismError(f"{len(proofs)} proofs given for {n} {what}s")
    for k, c in enumerate(proofs):
        if c is not None and not isinstance(c, Consequence):
            raise HomomorphismError(f"proof {k} (for {what} {k + 1}) is a "
                                    f"{type(c).__name__}, not a Consequence or None")


#: What decides a word the free reduction leaves: a solver, a function ``P -> Solver``, or
#: None for the default that :func:`set_default_decider` registered.
Decider = Any

_DEFAULT_DECIDER: list = [None]


def set_default_decider(decider: Callable[[Presentation], Any] | None) -> None:
    """Register the function ``P -> Solver`` that verification uses when none is given.

    :mod:`fpgroups.front_door` registers :func:`fpgroups.word_problem` when it is imported
    (``import fpgroups`` does), so this layer never imports the layers above it.
    """
    if decider is not None and not callable(decider):
        raise HomomorphismError(f"a default decider must be callable, got "
                                f"{type(decider).__name__}")
    _DEFAULT_DECIDER[0] = decider


def _decide(P: Presentation, w: Word, name: str, cache: dict) -> Check:
    """Is ``w`` trivial in P? Free reduction, else a complete solver, else 'unproven'."""
    if not w:
        return Check(name, "proven", "free reduction")
    if "solver" not in cache:
        cache["solver"] = _complete_solver(P, cache.get("decider"))
    solver = cache["solver"]
    if solver is False:
        return Check(name, "unproven", "none")
    answer = solver.is_identity(w)
    if answer is True:
        return Check(name, "proven", solver.method)
    if answer is False:
        raise VerificationError(f"{name} fails: {P.format(w)} is nontrivial (decided by "
                                f"{solver.method})", check=name)
    return Check(name, "unproven", solver.method)


def _complete_solver(P: Presentation, decider: Decider = None):
    """Return a solver for ``P`` that is complete, or False."""
    if decider is None:
        decider = _DEFAULT_DECIDER[0]
        if decider is None:
            return False
    if callable(decider) and not hasattr(decider, "is_identity"):
        try:
            s = decider(P)
        except SolverError:
            return False
    else:
        s = decider
    if s is None or not hasattr(s, "is_identity"):
        return False
    if getattr(s, "presentation", P) != P:
        raise HomomorphismError(f"the solver given is for {s.presentation}, not for {P}")
    return s if s.complete is True else False


class Isomorphism:
    """A pair of mutually inverse homomorphisms ``P -> Q`` and ``Q -> P``.

    Parameters
    ----------
    forward : Homomorphism
        ``P -> Q``.
    backward : Homomorphism
        ``Q -> P``.
    proofs : tuple, optional
        Explicit proofs ``(forward_relators, backward_relators, source_generators,
        target_generators)``: Consequences proving that each relator of P maps to 1 in Q,
        each relator of Q maps to 1 in P, ``x^-1 backward(forward(x))`` is 1 in P for each
        generator x of P, and ``y^-1 forward(backward(y))`` is 1 in Q for each generator
        y of Q. Tietze moves supply them; without them ``verify`` uses free reduction or a
        complete solver.
    description : str, optional
        What the isomorphism is (a Tietze move's description, for instance).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a b^-1>")
    >>> Q, iso = fg.simplify(P)
    >>> str(Q), Q.format(iso(P.word("a b")))
    ('<b>', 'b^2')
    >>> iso.verify().proven
    True
    """

    __slots__ = ("forward", "backward", "description", "_proofs", "_steps", "_pending")

    forward: Homomorphism
    backward: Homomorphism
    description: str
    _proofs: tuple | None
    _steps: tuple[Isomorphism, ...]
    _pending: tuple[Isomorphism, Isomorphism] | None

    def __init__(self, forward: Homomorphism, backward: Homomorphism,
                 proofs: tuple | None = None, description: str = "",
                 steps: tuple[Isomorphism, ...] = ()):
        if not isinstance(forward, Homomorphism) or not isinstance(backward, Homomorphism):
            raise HomomorphismError(
                f"an Isomorphism needs two Homomorphisms, got {type(forward).__name__} and "
                f"{type(backward).__name__}")
        if proofs is not None:
            if not isinstance(proofs, (tuple, list)) or len(proofs) != 4:
                raise HomomorphismError("proofs must be a 4-tuple (forward relators, "
                                        "backward relators, source generators, target "
                                        "generators)")
            for part, n, what in zip(proofs, (len(forward.source.relators),
                                              len(backward.source.relators),
                                              forward.source.n_generators,
                                              backward.source.n_generators),
                                     ("source relator", "target relator",
                                      "source generator", "target generator"),
                                     strict=True):
                _check_proofs(part, n, what)
        if forward.source != backward.target or forward.target != backward.source:
            raise HomomorphismError("the backward map must go from the forward map's target "
                                    "to its source")
        setattr_ = object.__setattr__
        setattr_(self, "forward", forward)
        setattr_(self, "backward", backward)
        setattr_(self, "description", description)
        setattr_(self, "_proofs", proofs)       # composed lazily for a chain (see proofs)
        setattr_(self, "_steps", tuple(steps))
        setattr_(self, "_pending", None)

    def __setattr__(self, name, value):
        raise AttributeError(f"Isomorphism is immutable: cannot set {name!r}")

    def __delattr__(self, name):
        raise AttributeError(f"Isomorphism is immutable: cannot delete {name!r}")

    def __reduce__(self):
        return (_rebuild_isomorphism, (self.forward, self.backward, self.proofs,
                                       self.description, self._steps))

    @property
    def source(self) -> Presentation:
        """The presentation P."""
        return self.forward.source

    @property
    def target(self) -> Presentation:
        """The presentation Q."""
        return self.forward.target

    @property
    def steps(self) -> tuple[Isomorphism, ...]:
        """The elementary moves this isomorphism is the composite of (itself if none)."""
        return self._steps or (self,)

    def __call__(self, w: WordInput) -> Word:
        """Return the image in Q of a word of P."""
        return self.forward(w)

    def inverse(self, v: WordInput) -> Word:
        """Return the image in P of a word of Q."""
        return self.backward(v)

    def inverted(self) -> Isomorphism:
        """Return the inverse isomorphism ``Q -> P``."""
        p = self.proofs
        proofs = None if p is None else (p[1], p[0], p[3], p[2])
        steps = tuple(s.inverted() for s in reversed(self._steps))
        return Isomorphism(self.backward, self.forward, proofs,
                           f"inverse of {self.description}" if self.description else "", steps)

    def then(self, other: Isomorphism) -> Isomorphism:
        """Return the composite: first this isomorphism, then ``other`` (proofs composed lazily)."""
        fwd = self.forward.then(other.forward)
        bwd = other.backward.then(self.backward)
        iso = Isomorphism(fwd, bwd, None, "", self.steps + other.steps)
        object.__setattr__(iso, "_pending", (self, other))
        return iso

    @property
    def proofs(self):
        """The explicit proofs (composed on first use for a chain), or None."""
        # walk down the left spine iteratively: chains can be longer than the recursion limit
        spine = []
        node = self
        while node._proofs is None and node._pending is not None:
            spine.append(node)
            node = node._pending[0]
        for node in reversed(spine):
            first, second = node._pending
            if first._proofs is not None and second.proofs is not None:
                object.__setattr__(node, "_proofs", compose_proofs(first, second))
            object.__setattr__(node, "_pending", None)
        return self._proofs

    def verify(self, strict: bool = True, *, solver: Decider = None) -> VerificationRecord:
        """Check both maps are well defined and both composites fix every generator.

        Parameters
        ----------
        strict : bool
            When True (default) a check that cannot be proven raises; when False it is
            recorded as 'unproven'.
        solver : callable, optional
            A function ``P -> Solver`` for the checks free reduction and the explicit
            proofs leave (None: the registered default, :func:`fpgroups.word_problem`).
            A solver instance is accepted too when source and target are one presentation.

        Returns
        -------
        VerificationRecord

        Raises
        ------
        VerificationError
            Naming the first check that failed (or, when strict, could not be proven).
        """
        p = self.proofs
        checks = list(self.forward.check_well_defined(p[0] if p else None,
                                                      solver=solver).checks)
        checks += self.backward.check_well_defined(p[1] if p else None, solver=solver).checks
        for side, hom, back, gp in (("source", self.forward, self.backward, p and p[2]),
                                    ("target", self.backward, self.forward, p and p[3])):
            pres = hom.source
            cache: dict = {"decider": solver}
            for k, g in enumerate(pres.generators):
                x = Word._from_reduced((k + 1,))
                name = f"{side} generator {g} is fixed by the round trip"
                w = x.inverse() * back._apply(hom._apply(x))
                if gp:
                    if not gp[k].proves(pres, w):
                        raise VerificationError(f"{name}: the explicit proof is wrong",
                                                check=name)
                    checks.append(Check(name, "proven", "explicit proof"))
                    continue
                checks.append(_decide(pres, w, name, cache))
        if strict:
            for c in checks:
                if c.status != "proven":
                    raise VerificationError(f"{c.name}: unproven (no explicit proof and no "
                                            "complete solver)", check=c.name)
        return VerificationRecord(tuple(checks))

    def replay(self) -> list[VerificationRecord]:
        """Verify each elementary move of the chain in order (raises at the first failure)."""
        return [s.verify() for s in self.steps]

    def format(self) -> str:
        """Return the generator images both ways, as text."""
        return (f"forward:  {self.forward.format()}\n"
                f"backward: {self.backward.format()}")

    def __repr__(self) -> str:
        return (f"<Isomorphism {self.source} -> {self.target}, "
                f"{len(self.steps)} step(s)>")


def _rebuild_isomorphism(forward, backward, proofs, description, steps):
    return Isomorphism(forward, backward, proofs, description, steps)
