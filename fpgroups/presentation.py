"""Finite group presentations ``<generators | relators>``.

A :class:`Presentation` is immutable: named generators and relators stored as
:class:`~fpgroups.words.Word` (letter ``+i`` is the i-th generator, 1-based). It parses
and prints the usual notation, converts to and from GAP, KBMAG and sympy, and builds the
symmetrized relator set that Dehn's algorithm and small cancellation theory use.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^5>")
>>> P.generators
('a', 'b')
>>> str(P)
'<a, b | a^2, b^3, a b a b a b a b a b>'
>>> P.format(P.word("a b^-1 b^-1"))
'a b^-2'
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

from ._parsing import (MAX_WORD_LENGTH, is_valid_name, parse_presentation_text, parse_relator_text,
                       parse_word_text)
from .errors import InvalidPresentationError, InvalidWordError, UnknownGeneratorError
from .symmetrized import SymmetrizedRelators
from .words import Word, letter_runs

#: The most generators ``Presentation.free`` and the GAP reader's ``FreeGroup(n)`` build.
MAX_GENERATORS = 10**6

__all__ = ["Presentation", "WordInput"]

WordInput = Word | str | Iterable[int]


def _sequence(value, argument: str, items: str, refused: tuple[type, ...]) -> tuple:
    """Return ``value`` as a tuple, refusing what is not an ordered sequence of ``items``.

    ``None``, numbers, bytes and dicts (whose iteration would silently give integers or
    keys) raise :class:`InvalidPresentationError` naming ``argument``.
    """
    if isinstance(value, refused) or value is None:
        raise InvalidPresentationError(
            f"{argument} must be a sequence of {items}, not {type(value).__name__} "
            f"{value!r:.60}")
    try:
        return tuple(value)
    except TypeError:
        raise InvalidPresentationError(
            f"{argument} must be a sequence of {items}, not {type(value).__name__} "
            f"{value!r:.60}") from None


class Presentation:
    """An immutable group presentation.

    Parameters
    ----------
    generators : sequence of str
        Distinct generator names (``a``, ``u12``, ``x_1``, ``u13+``).
    relators : sequence of Word, str or int sequences
        Relators; text is parsed over ``generators`` and may be a relation ``u = v``.
    name : str, optional
        A label used in reports (not part of equality).

    Raises
    ------
    InvalidPresentationError
        Duplicate or malformed generator names, a relator letter out of range, an argument
        that is not a sequence (None, a number, bytes, a dict; a set of generators, whose
        order would change from run to run), or a name that is not a string.
    ParseError
        A relator given as text does not parse.

    Examples
    --------
    >>> P = Presentation(["x", "y"], ["x y x = y x y"])
    >>> P.relators
    (Word([1, 2, 1, -2, -1, -2]),)
    >>> P.word([1, -2]) == P.word("x y^-1")
    True
    """

    __slots__ = ("_generators", "_relators", "_name", "_cache")

    _generators: tuple[str, ...]
    _relators: tuple[Word, ...]
    _name: str | None
    _cache: dict

    def __init__(self, generators: Sequence[str], relators: Sequence[WordInput] = (),
                 name: str | None = None):
        if isinstance(generators, str):
            raise InvalidPresentationError(
                f"generators must be a sequence of names, not the string {generators!r} "
                "(use Presentation.parse for text like '<a, b | ...>')")
        gens = _sequence(generators, "generators", "names",
                         (bytes, bytearray, memoryview, dict, set, frozenset))
        if isinstance(relators, str):
            raise InvalidPresentationError(
                f"relators must be a sequence of relators, not the string {relators!r} "
                "(wrap one relator in a list: [\"a^2\"])")
        rels_in = _sequence(relators, "relators", "relators",
                            (bytes, bytearray, memoryview, dict))
        if name is not None and not isinstance(name, str):
            raise InvalidPresentationError(
                f"name must be a string or None, not {type(name).__name__} {name!r}")
        for i, g in enumerate(gens):
            if not is_valid_name(g):
                raise InvalidPresentationError(
                    f"generator {i + 1} has an invalid name {g!r} (names look like a, u12, "
                    "x_1 or u13+)")
        if len(set(gens)) != len(gens):
            dup = next(g for g in gens if gens.count(g) > 1)
            raise InvalidPresentationError(f"generator {dup!r} is listed twice")
        rels = []
        for k, r in enumerate(rels_in):
            if isinstance(r, str):
                rels.append(parse_relator_text(r, gens))
                continue
            try:
                w = r if isinstance(r, Word) else Word(r)
            except InvalidWordError as e:
                raise InvalidPresentationError(f"relator {k}: {e}") from None
            if w.max_generator() > len(gens):
                raise InvalidPresentationError(
                    f"relator {k} uses generator {w.max_generator()} but there are only "
                    f"{len(gens)} generators")
            rels.append(w)
        object.__setattr__(self, "_generators", gens)
        object.__setattr__(self, "_relators", tuple(rels))
        object.__setattr__(self, "_name", name)
        object.__setattr__(self, "_cache", {})

    # -- construction ---------------------------------------------------------------
    @classmethod
    def parse(cls, text: str, name: str | None = None, *,
              max_word_length: int = MAX_WORD_LENGTH) -> Presentation:
        """Parse ``<a, b | r1, r2>`` (relators, relations ``u = v``, powers, commutators).

        Parameters
        ----------
        text : str
        name : str, optional
        max_word_length : int
            Refuse a relator that would expand to more letters than this, before building
            it (default 10^7): exponents are reduced where they cancel, so ``a^1000000000
            a^-1000000000 b`` is ``b``, but ``a^100000000`` is refused.

        Raises
        ------
        ParseError
            Names the position and the offending token (:class:`~fpgroups.WordTooLongError`
            over the length limit, :class:`~fpgroups.NestingTooDeepError` past 200 levels of
            brackets).

        Examples
        --------
        >>> Presentation.parse("<u12, u13p | [u12, u13p]^2>").relators[0]
        Word([-1, -2, 1, 2, -1, -2, 1, 2])
        """
        gens, rels = parse_presentation_text(text, max_word_length)
        return cls(gens, [Word._from_reduced(r) for r in rels], name=name)

    @classmethod
    def free(cls, n: int, names: Sequence[str] | None = None) -> Presentation:
        """Return the free group of rank ``n`` (generators ``a, b, ...``, or ``x1..xn`` if n > 26).

        Examples
        --------
        >>> str(Presentation.free(2))
        '<a, b>'
        """
        if isinstance(n, bool) or not isinstance(n, int) or not 0 <= n <= MAX_GENERATORS:
            raise InvalidPresentationError(f"the rank of a free group must be an integer in "
                                           f"0..{MAX_GENERATORS} (MAX_GENERATORS), got {n!r}")
        if names is None:
            names = [chr(ord("a") + i) for i in range(n)] if n <= 26 else \
                [f"x{i + 1}" for i in range(n)]
        return cls(names, (), name=f"F{n}")

    # -- attributes ----------------------------------------------------------------
    @property
    def generators(self) -> tuple[str, ...]:
        """Generator names, in order (generator i is ``generators[i - 1]``)."""
        return self._generators

    @property
    def relators(self) -> tuple[Word, ...]:
        """Relators as freely reduced words."""
        return self._relators

    @property
    def name(self) -> str | None:
        """Optional label."""
        return self._name

    @property
    def n_generators(self) -> int:
        """Number of generators."""
        return len(self._generators)

    def total_length(self) -> int:
        """Sum of the relator lengths."""
        return sum(map(len, self._relators))

    def is_free(self) -> bool:
        """Return True when there are no nontrivial relators (then the group is free)."""
        return all(len(r) == 0 for r in self._relators)

    def index(self, generator: str) -> int:
        """1-based index of a generator name."""
        try:
            return self._generators.index(generator) + 1
        except ValueError:
            raise UnknownGeneratorError(generator, self._generators) from None

    def generator(self, g: str | int) -> Word:
        """Return the generator (by name or 1-based index) as a one-letter word."""
        i = self.index(g) if isinstance(g, str) else g
        if not 1 <= abs(i) <= self.n_generators:
            raise InvalidWordError(f"generator index {i} out of range 1..{self.n_generators}", i)
        return Word._from_reduced((i,))

    # -- words -----------------------------------------------------------------------
    def word(self, w: WordInput) -> Word:
        """Return a word of this presentation from text, letters, or a Word (range-checked).

        Raises
        ------
        ParseError, UnknownGeneratorError, InvalidWordError

        Examples
        --------
        >>> P = Presentation.parse("<a, b>")
        >>> P.word("a b A"), P.word([1, 2, -1])
        (Word([1, 2, -1]), Word([1, 2, -1]))
        """
        if isinstance(w, str):
            return parse_word_text(w, self._generators)
        word = w if isinstance(w, Word) else Word(w)
        if word.max_generator() > self.n_generators:
            bad = next(x for x in word if abs(x) > self.n_generators)
            raise InvalidWordError(
                f"letter {bad} is out of range: the presentation has {self.n_generators} "
                "generators", bad)
        return word

    def format(self, w: WordInput, style: str = "default") -> str:
        """Write a word with generator names: runs as powers, ``1`` for the identity.

        Parameters
        ----------
        style : {'default', 'gap', 'kbmag'}
            'gap' and 'kbmag' join letters with ``*``.

        Examples
        --------
        >>> P = Presentation.parse("<a, c, d>")
        >>> P.format([1, -2, 3, 3])
        'a c^-1 d^2'
        >>> P.format([1, -2], style="gap")
        'a*c^-1'
        """
        word = self.word(w)
        if not word:
            return "IdWord" if style == "kbmag" else "1"
        parts = []
        for x, k in letter_runs(word.letters):
            run = k if x > 0 else -k
            name = self._generators[abs(x) - 1]
            parts.append(name if run == 1 else f"{name}^{run}")
        return ("*" if style in ("gap", "kbmag") else " ").join(parts)

    def __str__(self) -> str:
        gens = ", ".join(self._generators)
        if not self._relators:
            return f"<{gens}>"
        return f"<{gens} | {', '.join(self.format(r) for r in self._relators)}>"

    def __repr__(self) -> str:
        label = f", name={self._name!r}" if self._name else ""
        return f"Presentation.parse({str(self)!r}{label})"

    # -- value semantics ---------------------------------------------------------------
    def __setattr__(self, name, value):
        raise AttributeError(f"Presentation is immutable: cannot set {name!r}")

    def __delattr__(self, name):
        raise AttributeError(f"Presentation is immutable: cannot delete {name!r}")

    def __eq__(self, other) -> bool:
        if isinstance(other, Presentation):
            return (self._generators, self._relators) == (other._generators, other._relators)
        return NotImplemented

    def __hash__(self) -> int:
        return hash(("Presentation", self._generators, self._relators))

    def __reduce__(self):
        return (Presentation, (self._generators, self._relators, self._name))

    def with_relators(self, relators: Sequence[WordInput]) -> Presentation:
        """Return a presentation with the same generators and other relators."""
        return Presentation(self._generators, relators, name=self._name)

    def renamed(self, names: Sequence[str]) -> Presentation:
        """Return a presentation with the same relators and other generator names."""
        if len(names) != self.n_generators:
            raise InvalidPresentationError(
                f"{len(names)} names given for {self.n_generators} generators")
        return Presentation(names, self._relators, name=self._name)

    # -- derived data ----------------------------------------------------------------
    def symmetrized_relators(self) -> SymmetrizedRelators:
        """All cyclic permutations of the relators and their inverses (R*), lazily.

        Freely and cyclically reduced, trivial ones dropped, deduplicated, in a
        deterministic order (relator by relator, its rotations, then its inverse's). The
        result is a :class:`~fpgroups.symmetrized.SymmetrizedRelators`: a sequence that
        iterates, indexes and compares equal to the tuple of those words, but stores each
        cyclic word once, so it is built in time linear in the relators' length.

        Examples
        --------
        >>> P = Presentation.parse("<a, b | a b a^-1 b^-1>")
        >>> len(P.symmetrized_relators())
        8
        >>> P2 = Presentation.parse("<a | a^3>")
        >>> P2.symmetrized_relators()
        (Word([1, 1, 1]), Word([-1, -1, -1]))
        """
        cached = self._cache.get("symmetrized")
        if cached is not None:
            return cached
        result = SymmetrizedRelators(self._relators)
        self._cache["symmetrized"] = result
        return result

    # -- interop (implemented in fpgroups.interop) ---------------------------------------
    def to_gap(self) -> str:
        """GAP code ``F := FreeGroup(...);; G := F / [...];;`` (see :mod:`fpgroups.interop`)."""
        from .interop.gap import to_gap
        return to_gap(self)

    @classmethod
    def from_gap(cls, text: str) -> Presentation:
        """Read GAP code as written by :meth:`to_gap` (``FreeGroup`` then ``F / [...]``)."""
        from .interop.gap import from_gap
        return from_gap(text)

    def to_kbmag(self, ordering: str = "shortlex") -> str:
        """KBMAG rewriting-system input (``_RWS := rec(...)``) for this group."""
        from .interop.kbmag import to_kbmag
        return to_kbmag(self, ordering=ordering)

    def to_sympy(self):
        """Return a sympy ``FpGroup`` (or ``FreeGroup`` when there are no relators)."""
        from .interop.sympy import to_sympy
        return to_sympy(self)

    @classmethod
    def from_sympy(cls, group) -> Presentation:
        """From a sympy ``FpGroup`` or ``FreeGroup``."""
        from .interop.sympy import from_sympy
        return from_sympy(group)

    # -- the order (implemented in fpgroups.cosets) -------------------------------------
    def order(self, **options) -> int | float:
        """Return the group's order, proven (see :func:`fpgroups.cosets.order`)."""
        from .cosets.order import order
        return order(self, **options)

    def to_dict(self) -> dict:
        """Return a JSON-friendly dict: generators and relators as text."""
        return {"generators": list(self._generators),
                "relators": [self.format(r) for r in self._relators],
                **({"name": self._name} if self._name else {})}

    @classmethod
    def from_dict(cls, data: dict) -> Presentation:
        """Inverse of :meth:`to_dict` (also reads the entries of ``tests/data/groups.json``)."""
        if not isinstance(data, Mapping) or "generators" not in data:
            raise InvalidPresentationError(
                "a presentation dict needs 'generators' (and optionally 'relators'), got "
                f"{type(data).__name__} {data!r:.60}")
        return cls(data["generators"], data.get("relators", ()),
                   name=data.get("name") or data.get("id"))
