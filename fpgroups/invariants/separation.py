"""Certificates of inequality: homomorphisms to abelian and finite groups that separate words.

Two words whose images under a homomorphism differ are different elements of the group:
the homomorphism is the proof. :func:`separate` looks for one, cheapest first, within a
budget: the abelianization (the Smith-form map onto ``Z/d1 x ... x Z^r``, exact for every
abelian quotient), then the transitive actions of degree <= 7 (the coset actions of the
subgroups of index <= 7, from Sims' low-index search, :mod:`fpgroups.subgroups`: every
homomorphism to ``S_n``, ``n <= 7``, up to conjugacy, that is not a product of smaller
ones), then homomorphisms to PSL(2, 7), PSL(2, 11), PSL(2, 13) up to conjugacy
(:func:`~fpgroups.invariants.quotients.homomorphism_search`, the backtracking of
:func:`~fpgroups.count_homomorphisms`). The homomorphisms found are kept per presentation
(:class:`QuotientFamily`, cached), so later words are checked against them at once and the
search resumes where it stopped. Only non-abelian images are kept: an abelian one
separates two words only if the abelianization does.

A :class:`SeparatingQuotient` checks itself (:meth:`SeparatingQuotient.verify`) by
evaluating every relator and both words with its own, simple code.

Finitely generated residually finite groups (knot and link groups, braid groups,
3-manifold groups) have a separating finite quotient for every pair of different
elements, but it may be larger than any searched here: ``None`` means "not found".

Examples
--------
>>> import fpgroups as fg
>>> P = fg.examples.get("trefoil").presentation   # <x, y | x y x = y x y>
>>> cert = separate(P, "x y", "y x")
>>> cert.describe()
'separated by a homomorphism onto S3'
>>> cert.verify()
True
>>> separate(P, "x y x", "y x y") is None   # the relator: equal, so never separated
True

References
----------
.. [1] R. C. Lyndon and P. E. Schupp, *Combinatorial Group Theory*, Springer 1977,
   ch. IV.4 (residual finiteness and the word problem).
.. [2] J. Hempel, Residual finiteness for 3-manifolds, in *Combinatorial Group Theory and
   Topology*, Ann. of Math. Studies 111 (1987) (knot groups are residually finite).
"""

from __future__ import annotations

import time
from collections import OrderedDict
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import lru_cache, partial
from math import factorial
from typing import Any

from ..errors import FPGroupsError, InvalidArgumentError, UnknownGroupError, VerificationError
from ..permgroups import psl2
from ..presentation import Presentation, WordInput
from ..tietze.simplification import simplify as _simplify
from ..words import Word
from .abelian import _require_presentation, abelianization_map
from ..subgroups.low_index import LowIndexSearch
from .quotients import TICK_NODES, _closure, _inv, homomorphism_search, permutation_group

__all__ = ["SeparatingQuotient", "QuotientFamily", "Separator", "separate", "quotient_family",
           "SOURCES", "MAX_MEMBERS", "MAX_FAMILY_NODES"]

#: The sources of permutation quotients, cheapest first: the transitive actions of degree
#: <= 7 (on the cosets of the subgroups of index <= 7, Sims' low-index search: every
#: homomorphism to S_n for n <= 7 that is not a product of smaller ones, A_n and
#: PSL(2, 5) = A5 among the images, up to conjugacy), then PSL(2, p) for p = 7, 11, 13 on
#: the projective line (from :func:`fpgroups.permgroups.psl2`, searched element by
#: element: its actions have degree 8, 12 and 14).
SOURCES: tuple[str, ...] = ("index<=7", "PSL(2,7)", "PSL(2,11)", "PSL(2,13)")

#: Most members one source adds (then the next source gets its turn): a free-ish group
#: has thousands of subgroups of index <= 7.
SOURCE_MEMBERS = 600

#: Most homomorphisms kept per presentation (each word check evaluates all of them).
MAX_MEMBERS = 2_000

#: Most search nodes spent per presentation over all calls (then the family is final):
#: a 3-generator group has about 380 million nodes into S7 (15,000 to 60,000 a second).
MAX_FAMILY_NODES = 2_000_000

#: Tietze simplification steps before the search (once per presentation).
SIMPLIFY_STEPS = 200_000

#: Search nodes a call of :func:`separate` may spend by default (work, not wall clock, so
#: the answer does not depend on the machine's load; ``max_seconds`` caps it).
DEFAULT_NODES = 400_000


@dataclass(frozen=True)
class SeparatingQuotient:
    """A homomorphism from a presented group that sends two words to different elements.

    Attributes
    ----------
    presentation : Presentation
        The source group.
    kind : str
        ``'abelian'``: the target is ``Z/m1 x ... x Z/mk`` (``moduli``; 0 stands for Z)
        and ``images`` are integer vectors; ``'permutation'``: the target is the symmetric
        group ``target`` and ``images`` are permutations (tuples of the images of points
        ``0..d-1``; a word acts from the left to the right: ``x y`` sends ``i`` to
        ``y[x[i]]``).
    target : str
        The target's name ('Z', 'Z/2 x Z', 'S4').
    moduli : tuple of int
        The abelian target's moduli (empty for a permutation group).
    images : tuple of tuple of int
        One image per generator of ``presentation``.
    u, v : Word
        The two words.
    u_image, v_image : tuple of int
        Their images, which differ.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a^2, b^2>")
    >>> c = separate(P, "a", "b")
    >>> c.kind, c.target, c.u_image, c.v_image
    ('abelian', 'Z/2 x Z/2', (1, 0), (0, 1))
    >>> c.verify()
    True
    """

    presentation: Presentation = field(repr=False)
    kind: str
    target: str
    moduli: tuple[int, ...]
    images: tuple[tuple[int, ...], ...]
    u: Word
    v: Word
    u_image: tuple[int, ...]
    v_image: tuple[int, ...]

    def verify(self) -> bool:
        """Re-check the certificate by evaluation; return True or raise.

        Every relator must map to the identity, both words to their recorded images, and
        these must differ. The evaluation is written here afresh (points followed through
        the word, or exponent sums taken letter by letter), independent of the search.

        Raises
        ------
        VerificationError
            Naming the failed check.
        """
        P = self.presentation
        if len(self.images) != P.n_generators:
            raise VerificationError(f"{len(self.images)} images for {P.n_generators} "
                                    "generators", check="images")
        # exact integers only: a float modulus or image makes the sums round, and 0.1 * 6
        # modulo 0.1 * 3 "proves" a^6 != 1 in Z/3 (bool is refused as not a number)
        numbers = [*self.moduli, *(x for img in self.images for x in img),
                   *self.u_image, *self.v_image]
        bad = next((x for x in numbers if isinstance(x, bool) or not isinstance(x, int)), None)
        if bad is not None or any(m < 0 for m in self.moduli):
            raise VerificationError("images and moduli must be integers (moduli non-negative), "
                                    f"got {bad!r}", check="images")
        if self.kind == "abelian":
            evaluate = self._abelian_value
            identity: tuple[int, ...] = (0,) * len(self.moduli)
            for img in self.images:
                if len(img) != len(self.moduli):
                    raise VerificationError(f"image {img} has not {len(self.moduli)} "
                                            "coordinates", check="images")
        elif self.kind == "permutation":
            evaluate = self._permutation_value
            degree = len(self.images[0]) if self.images else 0
            identity = tuple(range(degree))
            for img in self.images:
                if sorted(img) != list(identity):
                    raise VerificationError(f"image {img} is not a permutation of "
                                            f"0..{degree - 1}", check="images")
        else:
            raise VerificationError(f"unknown kind {self.kind!r}", check="kind")
        for r in P.relators:
            if evaluate(r) != identity:
                raise VerificationError(f"relator {P.format(r)} does not map to the identity "
                                        f"of {self.target}", check="relator")
        for name, w, image in (("u", self.u, self.u_image), ("v", self.v, self.v_image)):
            if evaluate(w) != tuple(image):
                raise VerificationError(f"the image of {name} = {P.format(w)} is "
                                        f"{evaluate(w)}, not {image}", check=name)
        if tuple(self.u_image) == tuple(self.v_image):
            raise VerificationError("the two images are equal: nothing is separated",
                                    check="images differ")
        return True

    def _abelian_value(self, w: Word) -> tuple[int, ...]:
        sums = [0] * len(self.moduli)
        for x in w.letters:
            sign, img = (1 if x > 0 else -1), self.images[abs(x) - 1]
            for i, c in enumerate(img):
                sums[i] += sign * c
        return tuple(s % m if m else s for s, m in zip(sums, self.moduli, strict=True))

    def _permutation_value(self, w: Word) -> tuple[int, ...]:
        degree = len(self.images[0])
        out = []
        for point in range(degree):
            for x in w.letters:
                img = self.images[abs(x) - 1]
                point = img[point] if x > 0 else img.index(point)
            out.append(point)
        return tuple(out)

    def image_order(self) -> int:
        """Return the order of the image (0 when infinite; an abelianization map is onto)."""
        if self.kind == "abelian":
            return 0 if 0 in self.moduli else _product(self.moduli)
        return len(_closure(list(self.images), len(self.images[0])))

    def describe(self) -> str:
        """Return one line: which quotient separates ('onto S4', 'the abelianization Z')."""
        if self.kind == "abelian":
            return f"separated by the abelianization {self.target}"
        degree = len(self.images[0])
        order = self.image_order()
        if order == _target_order(self.target):
            return f"separated by a homomorphism onto {self.target}"
        if self.target.startswith("S") and order * 2 == factorial(degree):
            return f"separated by a homomorphism onto A{degree} in {self.target}"
        return f"separated by a homomorphism to {self.target} (image of order {order})"

    def to_dict(self) -> dict[str, Any]:
        """Return the certificate as JSON-ready data (generator names to images)."""
        P = self.presentation
        return {"kind": self.kind, "target": self.target, "moduli": list(self.moduli),
                "images": {g: list(img) for g, img in zip(P.generators, self.images,
                                                          strict=True)},
                "u": P.format(self.u), "v": P.format(self.v),
                "u_image": list(self.u_image), "v_image": list(self.v_image),
                "description": self.describe()}


def separate(P: Presentation, u: WordInput, v: WordInput = (), *,
             max_seconds: float | None = 1.0,
             max_nodes: int | None = DEFAULT_NODES) -> SeparatingQuotient | None:
    """Return a homomorphism that sends ``u`` and ``v`` to different elements, or None.

    Tries the abelianization, then the homomorphisms found so far for ``P`` (cached), then
    resumes the search into :data:`SOURCES`, cheapest first, until the budget runs out.

    Parameters
    ----------
    P : Presentation
    u, v : word (text, letters or Word)
        ``v`` defaults to the empty word: then a certificate proves ``u`` nontrivial.
    max_seconds : float or None
        Wall-clock cap of this call (default 1 s; None: none).
    max_nodes : int or None
        Search nodes this call may add to the family (default :data:`DEFAULT_NODES`;
        None: up to :data:`MAX_FAMILY_NODES` in all). A work bound, so the answer depends
        on the work done, not on the machine's load (the clock is only a cap).

    Returns
    -------
    SeparatingQuotient or None
        A certificate (it passes ``verify()``), or None when none was found in the budget.

    Raises
    ------
    InvalidArgumentError
        For a budget that is not a positive number (or None).
    UnknownGeneratorError, InvalidWordError
        For a word not in ``P``'s generators.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("figure_eight").presentation
    >>> separate(P, "a").describe()   # a meridian is nontrivial
    'separated by the abelianization Z'
    """
    _require_presentation(P, "separate")
    uw, vw = P.word(u), P.word(v)
    for name, value in (("max_seconds", max_seconds), ("max_nodes", max_nodes)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                  or not value > 0):
            raise InvalidArgumentError(f"{name} must be a positive number or None, got "
                                       f"{value!r}")
    if uw == vw:
        return None
    return quotient_family(P).separate(uw, vw, max_seconds=max_seconds, max_nodes=max_nodes)


@dataclass(frozen=True)
class Separator:
    """A separation oracle for solvers: ``separator(u, v)`` is :func:`separate` with a budget.

    The front door attaches one to every solver it hands out that is not complete
    (:attr:`fpgroups.Solver.separation`); it is a value (it pickles with the solver).

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.examples.get("figure_eight").presentation
    >>> Separator(P)(P.word("a"), P.word("")).target
    'Z'
    """

    presentation: Presentation = field(repr=False)
    max_seconds: float | None = 1.0
    max_nodes: int | None = DEFAULT_NODES

    def __call__(self, u: Word, v: Word) -> SeparatingQuotient | None:
        """Return a certificate separating the words ``u`` and ``v``, or None."""
        return separate(self.presentation, u, v, max_seconds=self.max_seconds,
                        max_nodes=self.max_nodes)


def quotient_family(P: Presentation) -> QuotientFamily:
    """Return the cached :class:`QuotientFamily` of ``P`` (a new one the first time)."""
    _require_presentation(P, "quotient_family")
    family = _FAMILIES.get(P)
    if family is None:
        family = _FAMILIES[P] = QuotientFamily(P)
        while len(_FAMILIES) > _FAMILIES_SIZE:
            _FAMILIES.popitem(last=False)
    else:
        _FAMILIES.move_to_end(P)
    return family


class QuotientFamily:
    """The quotients of one presentation found so far, and the resumable search for more.

    Attributes
    ----------
    presentation : Presentation
    abelian : (moduli, images) or None
        The abelianization map (:func:`~fpgroups.invariants.abelian.abelianization_map`),
        once computed.
    members : list of (str, tuple of permutations)
        Non-abelian homomorphisms from the sources of :data:`SOURCES`, one per conjugacy
        class: the target's name ('S5', 'PSL(2,7)') and the images of ``presentation``'s
        generators.
    nodes : int
        Search nodes spent so far.
    exhausted : bool
        True when every source is searched (or a cap reached): the family is final.

    Examples
    --------
    >>> import fpgroups as fg
    >>> fam = quotient_family(fg.examples.get("trefoil").presentation)
    >>> fam.extend(max_nodes=10_000)
    >>> [name for name, _ in fam.members][:2]
    ['S3', 'S4']
    """

    def __init__(self, presentation: Presentation):
        self.presentation = presentation
        self.abelian: tuple[tuple[int, ...], tuple[tuple[int, ...], ...]] | None = None
        self.members: list[tuple[str, tuple[tuple[int, ...], ...]]] = []
        self._inverses: list[tuple[tuple[int, ...], ...]] = []
        self.nodes = 0
        self.exhausted = False
        self._sources = iter(SOURCES)
        self._search: Iterator[Any] | None = None
        self._source = ""
        self._from_source = 0
        self._words: list[Word] | None = None   # generators of P written in the simplified Q

    # -- checking words ----------------------------------------------------------------
    def separate(self, u: Word, v: Word, *, max_seconds: float | None = 1.0,
                 max_nodes: int | None = DEFAULT_NODES) -> SeparatingQuotient | None:
        """Return a certificate separating the presentation's words ``u`` and ``v``, or None."""
        deadline = None if max_seconds is None else time.monotonic() + max_seconds
        cert = self._abelian_certificate(u, v, max_seconds)
        if cert is not None:
            return cert
        for i in range(len(self.members)):
            cert = self._member_certificate(i, u, v)
            if cert is not None:
                return cert
        for i in self._grow(deadline, max_nodes):
            cert = self._member_certificate(i, u, v)
            if cert is not None:
                return cert
        return None

    def extend(self, *, max_seconds: float | None = None,
               max_nodes: int | None = DEFAULT_NODES) -> None:
        """Search on for more homomorphisms within the budget (all of it: no early stop)."""
        deadline = None if max_seconds is None else time.monotonic() + max_seconds
        for _ in self._grow(deadline, max_nodes):
            pass

    def images(self, w: Word) -> tuple:
        """Return the images of ``w`` under the abelianization and every member (a key).

        Words with different keys are different elements (a certificate is
        :meth:`separate`'s).
        """
        out: list[tuple[int, ...]] = [self._abelian_image(w)]
        out.extend(self._member_image(i, w) for i in range(len(self.members)))
        return tuple(out)

    def _abelian_image(self, w: Word) -> tuple[int, ...]:
        if self.abelian is None:
            self.abelian = abelianization_map(self.presentation)
        moduli, images = self.abelian
        sums = [0] * len(moduli)
        for g, e in enumerate(w.exponent_sums(self.presentation.n_generators)):
            if e:
                for i, c in enumerate(images[g]):
                    sums[i] += e * c
        return tuple(s % m if m else s for s, m in zip(sums, moduli, strict=True))

    def _member_image(self, i: int, w: Word) -> tuple[int, ...]:
        images, inverses = self.members[i][1], self._inverses[i]
        acc = tuple(range(len(images[0])))
        for x in w.letters:
            p = images[x - 1] if x > 0 else inverses[-x - 1]
            acc = tuple(p[j] for j in acc)
        return acc

    def _abelian_certificate(self, u: Word, v: Word, max_seconds) -> SeparatingQuotient | None:
        if self.abelian is None:
            self.abelian = abelianization_map(self.presentation, max_seconds=max_seconds)
        moduli, images = self.abelian
        if not moduli:
            return None
        a, b = self._abelian_image(u), self._abelian_image(v)
        if a == b:
            return None
        target = " x ".join(f"Z/{m}" if m else "Z" for m in moduli)
        return SeparatingQuotient(self.presentation, "abelian", target, moduli, images,
                                  u, v, a, b)

    def _member_certificate(self, i: int, u: Word, v: Word) -> SeparatingQuotient | None:
        a, b = self._member_image(i, u), self._member_image(i, v)
        if a == b:
            return None
        name, images = self.members[i]
        return SeparatingQuotient(self.presentation, "permutation", name, (), images,
                                  u, v, a, b)

    # -- the search ----------------------------------------------------------------------
    def _grow(self, deadline: float | None, max_nodes: int | None) -> Iterator[int]:
        """Advance the search within the budget, yielding the index of each new member."""
        if self.exhausted:
            return
        if self._words is None and not self._prepare():
            return
        limit = MAX_FAMILY_NODES if max_nodes is None else \
            min(MAX_FAMILY_NODES, self.nodes + int(max_nodes))
        while self.nodes < limit and len(self.members) < MAX_MEMBERS:
            if deadline is not None and time.monotonic() > deadline:
                return
            if self._search is None:
                self._source = next(self._sources, "")
                if not self._source:
                    self.exhausted = True
                    return
                self._search = _stream(self._Q, self._source)
                self._from_source = 0
            found = next(self._search, _DONE)
            if found is _DONE or self._from_source >= SOURCE_MEMBERS:
                self._search = None
                continue
            if found is None:
                self.nodes += TICK_NODES
                continue
            name, images = found
            member = self._lift(images)
            if member is not None:
                self._from_source += 1
                self.members.append((name, member))
                self._inverses.append(tuple(_inv(p) for p in member))
                yield len(self.members) - 1
        if self.nodes >= MAX_FAMILY_NODES or len(self.members) >= MAX_MEMBERS:
            self.exhausted = True

    def _prepare(self) -> bool:
        """Simplify the presentation once (fewer generators: a far smaller search)."""
        P = self.presentation
        try:   # bounded by steps (the same result on every run), not by the call's clock
            self._Q, iso = _simplify(P, max_steps=SIMPLIFY_STEPS)
        except FPGroupsError:
            self._Q, iso = P, None
        if self._Q.n_generators <= 1:   # cyclic: every quotient is abelian
            self.exhausted = True
            return False
        self._words = [Word([g]) if iso is None else iso(Word([g]))
                       for g in range(1, P.n_generators + 1)]
        return True

    def _lift(self, q_images) -> tuple[tuple[int, ...], ...] | None:
        """Images of P's generators from those of Q's; None if the image is abelian."""
        degree = len(q_images[0])
        inverses = [_inv(p) for p in q_images]
        if all(_commute(p, q) for p in q_images for q in q_images):
            return None
        images = []
        for w in self._words or ():
            acc = tuple(range(degree))
            for x in w.letters:
                p = q_images[x - 1] if x > 0 else inverses[-x - 1]
                acc = tuple(p[j] for j in acc)
            images.append(acc)
        return tuple(images)


def _stream(Q: Presentation, source: str) -> Iterator[tuple[str, Any] | None]:
    """Yield ``(target name, images of Q's generators)`` per homomorphism of a source.

    ``None`` is yielded after about :data:`TICK_NODES` units of work (search nodes, or
    low-index branches), so the caller keeps its budget and can resume later.

    ``'index<=n'``: Sims' low-index search (:class:`fpgroups.subgroups.LowIndexSearch`);
    each conjugacy class of subgroups of index ``k <= n`` is a transitive action on its
    ``k`` cosets, a homomorphism to ``S_k`` (every transitive one, up to conjugacy: an
    intransitive image in ``S_n`` is a product of transitive ones of smaller degree).
    A group name: the homomorphisms into it up to conjugacy
    (:func:`~fpgroups.invariants.quotients.homomorphism_search`).
    """
    if source.startswith("index<="):
        search = LowIndexSearch(Q, int(source[7:]))
        seen = 0
        def found_more(runner: LowIndexSearch, seen: int = 0) -> bool:
            return len(runner.subgroups) > seen

        while True:
            search.run_until(partial(found_more, seen=seen), max_steps=TICK_NODES)
            for H in search.subgroups[seen:]:
                if H.index > 1:
                    yield f"S{H.index}", H.permutations
            seen = len(search.subgroups)
            if search.finished:
                return
            yield None
    for found in homomorphism_search(Q, _elements(source)):
        if found is None:
            yield None
        elif found[2]:                      # least among its conjugates
            yield source, found[0]


@lru_cache(maxsize=len(SOURCES))
def _elements(name: str) -> list[tuple[int, ...]]:
    """Return every element of the source group ``name`` ('S5', 'PSL(2,7)'), sorted."""
    if name.startswith("PSL(2,"):
        return permutation_group(psl2(int(name[6:-1])).group.generators)
    return permutation_group(name)


def _target_order(name: str) -> int:
    """Return the order of the target group ``name`` ('S4': 24, 'PSL(2,7)': 168)."""
    if name.startswith("PSL(2,"):
        p = int(name[6:-1])
        return p * (p * p - 1) // 2
    if name[:1] in "SA" and name[1:].isdigit():
        return factorial(int(name[1:])) // (2 if name[0] == "A" else 1)
    raise UnknownGroupError(f"unknown target group {name!r}")


def _commute(p, q) -> bool:
    return all(p[q[i]] == q[p[i]] for i in range(len(p)))


def _product(xs) -> int:
    out = 1
    for x in xs:
        out *= x
    return out


_DONE: Any = object()    # the end of a source's search

_FAMILIES: OrderedDict[Presentation, QuotientFamily] = OrderedDict()
_FAMILIES_SIZE = 64
