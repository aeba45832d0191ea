"""Reduction orderings on words over a group alphabet, for Knuth-Bendix completion.

The alphabet of a presentation with n generators has 2n letters: ``+i`` (generator i) and
``-i`` (its inverse). An ordering compares words over these letters; Knuth-Bendix orients
every equation ``u = v`` as ``max -> min``. For completion to mean anything the ordering
must be a *reduction ordering*: a well-order (no infinite descending chains) compatible
with concatenation (``u < v`` implies ``x u y < x v y``), with the empty word least.

- :class:`ShortLex`: shorter first, then lexicographic by a letter order. The default
  letter order puts each generator next to its inverse (``a A b B ...``), the order under
  which Z x F2 completes with 14 rules (docs/ARCHITECTURE.md).
- :class:`Wreath`: the wreath-product ordering of generator *levels* (Sims, *Computation
  with finitely presented groups*, section 2.1): compare the subsequences of highest-level
  letters by shortlex; if they agree, compare the pieces between them, left to right, by
  the ordering of the lower levels (recursively). Each letter on its own level gives the
  recursive ordering. Wreath orderings let a generator be eliminated (``b -> a c a^-1``
  when ``b`` is highest), which is what completes the robots' presentation, the surface
  groups and BS(1,2).
- :class:`CustomOrdering`: any sort key given by the caller (then the caller vouches that
  it is a reduction ordering).

Internally words are strings, one character per letter (see :func:`encode`), so that
substring search, slicing and comparisons run in C.

Examples
--------
>>> from fpgroups.rewriting.orderings import ShortLex, Wreath
>>> from fpgroups import Word
>>> s = ShortLex.default(2)
>>> s.describe(("a", "b"))
'shortlex a < A < b < B'
>>> s.less(Word([1, 2]), Word([2, 1]))
True
>>> w = Wreath.from_levels(("a", "b"), {"a": 1, "b": 2})
>>> w.less(Word([1, 1, 1, 1]), Word([2]))      # b outweighs any power of a
True
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from ..errors import InvalidOrderingError, UnknownGeneratorError
from ..words import Word

__all__ = ["Ordering", "ShortLex", "Wreath", "CustomOrdering", "as_ordering",
           "encode", "decode", "letter_index", "index_letter"]


# -- the internal alphabet -----------------------------------------------------------------
def letter_index(x: int) -> int:
    """Return the internal index of a letter: ``+i -> 2(i-1)``, ``-i -> 2(i-1)+1``.

    Examples
    --------
    >>> [letter_index(x) for x in (1, -1, 2, -2)]
    [0, 1, 2, 3]
    """
    return 2 * x - 2 if x > 0 else -2 * x - 1


def index_letter(k: int) -> int:
    """Inverse of :func:`letter_index`.

    Examples
    --------
    >>> [index_letter(k) for k in range(4)]
    [1, -1, 2, -2]
    """
    return k // 2 + 1 if k % 2 == 0 else -(k // 2 + 1)


_ENCODE: dict[int, str] = {}
_DECODE: dict[str, int] = {}


def encode(word: Word | Sequence[int]) -> str:
    """Return a word as the internal string (one character per letter).

    Examples
    --------
    >>> decode(encode(Word([1, -2, 3])))
    Word([1, -2, 3])
    """
    enc = _ENCODE
    try:
        return "".join([enc[x] for x in word])
    except KeyError:
        for x in word:
            if x not in enc:
                enc[x] = chr(letter_index(x))
                _DECODE[enc[x]] = x
        return "".join([enc[x] for x in word])


def decode(s: str) -> Word:
    """Return the Word of an internal string (the string must be freely reduced)."""
    dec = _DECODE
    try:
        return Word._from_reduced(tuple([dec[c] for c in s]))
    except KeyError:
        for c in s:
            if c not in dec:
                x = index_letter(ord(c))
                dec[c] = x
                _ENCODE[x] = c
        return Word._from_reduced(tuple([dec[c] for c in s]))


def _letter_name(generators: Sequence[str], k: int) -> str:
    g = generators[k // 2]
    if k % 2 == 0:
        return g
    return g.upper() if len(g) == 1 and g.islower() else f"{g}^-1"


def _parse_letters(order: Sequence[str | int], generators: Sequence[str]) -> list[int]:
    """Letter indices from names (``a``, ``A``, ``a^-1``) or signed ints."""
    out = []
    for tok in order:
        if isinstance(tok, int) and not isinstance(tok, bool):
            if not 1 <= abs(tok) <= len(generators):
                raise InvalidOrderingError(f"letter {tok} is out of range 1..{len(generators)}")
            out.append(letter_index(tok))
            continue
        name = str(tok)
        if name in generators:
            out.append(2 * generators.index(name))
        elif name.endswith("^-1") and name[:-3] in generators:
            out.append(2 * generators.index(name[:-3]) + 1)
        elif len(name) == 1 and name.isupper() and name.lower() in generators \
                and name not in generators:
            out.append(2 * generators.index(name.lower()) + 1)
        else:
            raise UnknownGeneratorError(name, tuple(generators))
    return out


def _complete_letter_order(letters: list[int], n: int) -> list[int]:
    """Add missing inverses right after their generator, then missing generators."""
    seen = set(letters)
    if len(seen) != len(letters):
        raise InvalidOrderingError("a letter appears twice in the ordering")
    out = []
    for k in letters:
        out.append(k)
        partner = k ^ 1
        if partner not in seen and partner not in out:
            out.append(partner)
    for k in range(2 * n):
        if k not in out:
            out.append(k)
    return out


# -- orderings -------------------------------------------------------------------------------
class Ordering:
    """Base class of reduction orderings on internal words (strings).

    Subclasses implement :meth:`key`: ``u < v`` iff ``key(u) < key(v)``.
    """

    n_generators: int

    def key(self, s: str) -> Any:  # pragma: no cover - abstract
        """Sort key of an internal word."""
        raise NotImplementedError

    def less(self, u: Word | Sequence[int], v: Word | Sequence[int]) -> bool:
        """Return True when ``u < v`` (words given as Words or letter sequences)."""
        return self.key(encode(u)) < self.key(encode(v))

    def describe(self, generators: Sequence[str] | None = None) -> str:  # pragma: no cover
        """Return a short human-readable description."""
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.describe()}>"


class ShortLex(Ordering):
    """Shortlex: shorter words first, then lexicographic by a letter order.

    Parameters
    ----------
    n_generators : int
    letter_order : sequence of int
        Internal letter indices (see :func:`letter_index`), least first; all 2n letters.

    Examples
    --------
    >>> ShortLex.from_order(("a", "b"), ["b", "a"]).describe(("a", "b"))
    'shortlex b < B < a < A'
    """

    def __init__(self, n_generators: int, letter_order: Sequence[int]):
        order = list(letter_order)
        if sorted(order) != list(range(2 * n_generators)):
            raise InvalidOrderingError(f"a letter order must list each of the {2 * n_generators} "
                                f"letters once, got {order}")
        self.n_generators = n_generators
        self.letter_order = tuple(order)
        rank = [0] * (2 * n_generators)
        for r, k in enumerate(order):
            rank[k] = r
        self._table = {k: chr(rank[k]) for k in range(2 * n_generators)}
        self._trans = str.maketrans(self._table)

    @classmethod
    def default(cls, n_generators: int) -> ShortLex:
        """Each generator next to its inverse: ``a < A < b < B < ...``."""
        return cls(n_generators, range(2 * n_generators))

    @classmethod
    def from_order(cls, generators: Sequence[str], order: Sequence[str | int]) -> ShortLex:
        """From letter names least first; a missing inverse follows its generator."""
        letters = _complete_letter_order(_parse_letters(order, generators), len(generators))
        return cls(len(generators), letters)

    def key(self, s: str) -> tuple:
        """Return the sort key of ``s``: its length, then its letters ranked."""
        return (len(s), s.translate(self._trans))

    def describe(self, generators: Sequence[str] | None = None) -> str:
        """Return ``shortlex`` and the letters least first, e.g. ``shortlex a < A < b < B``."""
        gens = generators or [f"x{i + 1}" for i in range(self.n_generators)]
        return "shortlex " + " < ".join(_letter_name(gens, k) for k in self.letter_order)

    def spec(self) -> dict:
        """Return a JSON-friendly description (letters as signed ints, least first)."""
        return {"kind": "shortlex", "order": [index_letter(k) for k in self.letter_order]}

    def __eq__(self, other):
        return isinstance(other, ShortLex) and other.letter_order == self.letter_order

    def __hash__(self):
        return hash(("ShortLex", self.letter_order))


class Wreath(Ordering):
    """The wreath-product ordering of letter levels, shortlex inside each level.

    Parameters
    ----------
    n_generators : int
    levels : sequence of int
        ``levels[k]`` is the level of internal letter k; higher levels dominate.
    letter_order : sequence of int, optional
        Tie-break order of letters inside a level (default ``a A b B ...``).

    Examples
    --------
    >>> from fpgroups import Word
    >>> w = Wreath.recursive(("a", "b"), ["b", "a"])    # a above b
    >>> w.less(Word([1, 2, 2, 2]), Word([2, 1]))        # a b^3 < b a
    True
    """

    def __init__(self, n_generators: int, levels: Sequence[int],
                 letter_order: Sequence[int] | None = None):
        levels = list(levels)
        if len(levels) != 2 * n_generators:
            raise InvalidOrderingError(f"need a level for each of the {2 * n_generators} letters")
        self.n_generators = n_generators
        self.levels = tuple(levels)
        self.shortlex = ShortLex(n_generators, letter_order if letter_order is not None
                                 else range(2 * n_generators))
        self._ranks = self.shortlex._trans
        distinct = sorted(set(levels), reverse=True)
        self._level_values = tuple(distinct)
        # for each level (high to low) the set of characters at that level
        self._chars = tuple(frozenset(chr(k) for k in range(2 * n_generators)
                                      if levels[k] == lv) for lv in distinct)

    @classmethod
    def from_levels(cls, generators: Sequence[str], levels: dict[str, int],
                    order: Sequence[str | int] | None = None) -> Wreath:
        """Levels per generator name (its inverse shares it); missing names get level 1."""
        for g in levels:
            if g not in generators:
                raise UnknownGeneratorError(g, tuple(generators))
        lv = []
        for g in generators:
            lv += [levels.get(g, 1)] * 2
        letters = None
        if order is not None:
            letters = _complete_letter_order(_parse_letters(order, generators), len(generators))
        return cls(len(generators), lv, letters)

    @classmethod
    def recursive(cls, generators: Sequence[str], order: Sequence[str] | None = None
                  ) -> Wreath:
        """Each generator on its own level, listed least first (inverse on the same level)."""
        order = list(order) if order is not None else list(generators)
        idx = _parse_letters(order, generators)
        if sorted(i // 2 for i in idx) != list(range(len(generators))):
            raise InvalidOrderingError("a recursive ordering lists every generator exactly once")
        return cls.from_levels(generators, {generators[k // 2]: r + 1
                                            for r, k in enumerate(idx)})

    def key(self, s: str) -> tuple:
        """Return the sort key of ``s``: the top level's letters first, then the pieces."""
        return self._key(s, 0)

    def _key(self, s: str, depth: int) -> tuple:
        chars = self._chars[depth]
        if depth == len(self._chars) - 1:
            return (len(s), s.translate(self._ranks))
        top = [c for c in s if c in chars]
        if not top:
            return (0, "", (self._key(s, depth + 1),))
        pieces = []
        start = 0
        for i, c in enumerate(s):
            if c in chars:
                pieces.append(self._key(s[start:i], depth + 1))
                start = i + 1
        pieces.append(self._key(s[start:], depth + 1))
        return (len(top), "".join(top).translate(self._ranks), tuple(pieces))

    def describe(self, generators: Sequence[str] | None = None) -> str:
        """Return ``wreath`` and the levels lowest first, joined by ``<<``."""
        gens = generators or [f"x{i + 1}" for i in range(self.n_generators)]
        groups = []
        for lv in sorted(set(self.levels)):
            names = [_letter_name(gens, k) for k in self.shortlex.letter_order
                     if self.levels[k] == lv]
            groups.append(" ".join(names))
        return "wreath " + " << ".join(groups)

    def spec(self) -> dict:
        """Return a JSON-friendly description (levels per letter, letters as signed ints)."""
        return {"kind": "wreath",
                "levels": {index_letter(k): lv for k, lv in enumerate(self.levels)},
                "order": [index_letter(k) for k in self.shortlex.letter_order]}

    def __eq__(self, other):
        return isinstance(other, Wreath) and (other.levels, other.shortlex) == (
            self.levels, self.shortlex)

    def __hash__(self):
        return hash(("Wreath", self.levels, self.shortlex.letter_order))


class CustomOrdering(Ordering):
    """An ordering given by a sort key on Words, for experiments.

    The caller vouches that ``key`` defines a reduction ordering (well-founded and
    compatible with concatenation); if it is not, completion may loop or rewriting may
    not terminate.

    Examples
    --------
    >>> from fpgroups import Word
    >>> o = CustomOrdering(1, lambda w: (len(w), list(w)), "shortlex A < a")
    >>> o.less(Word([-1]), Word([1]))
    True
    """

    def __init__(self, n_generators: int, key: Callable[[Word], Any], name: str = "custom"):
        self.n_generators = n_generators
        self._word_key = key
        self.name = name

    def key(self, s: str) -> Any:
        """Return the caller's key of ``s`` decoded to a Word."""
        return self._word_key(decode(s))

    def describe(self, generators: Sequence[str] | None = None) -> str:
        """Return the name given to the ordering."""
        return self.name

    def spec(self) -> dict:
        """Return a JSON-friendly description (the kind and the name; the key is not kept)."""
        return {"kind": "custom", "name": self.name}


def as_ordering(ordering: Any, generators: Sequence[str]) -> Ordering:
    """Turn the ``ordering=`` argument of :func:`~fpgroups.rewriting.knuth_bendix` into an Ordering.

    Accepts an :class:`Ordering`; ``'shortlex'`` (default letter order); ``'recursive'``
    (generators in order, each on its own level); ``'wreath'`` (same as recursive); or a
    sequence of letter names, least first, meaning shortlex with that letter order.

    Examples
    --------
    >>> as_ordering(["b", "a"], ("a", "b")).describe(("a", "b"))
    'shortlex b < B < a < A'
    >>> as_ordering("recursive", ("a", "b")).describe(("a", "b"))
    'wreath a A << b B'
    """
    n = len(generators)
    if isinstance(ordering, Ordering):
        if ordering.n_generators != n:
            raise InvalidOrderingError(f"the ordering is for {ordering.n_generators} generators, "
                                f"the presentation has {n}")
        return ordering
    if ordering is None or ordering == "shortlex":
        return ShortLex.default(n)
    if ordering in ("recursive", "wreath"):
        return Wreath.recursive(generators)
    if isinstance(ordering, str):
        raise InvalidOrderingError(f"unknown ordering {ordering!r}: use 'shortlex', 'recursive', "
                            "'wreath', a list of letters or an Ordering object")
    try:
        letters = list(ordering)
    except TypeError:
        raise InvalidOrderingError(f"unknown ordering {ordering!r}: use 'shortlex', 'recursive', "
                            "'wreath', a list of letters or an Ordering object") from None
    return ShortLex.from_order(generators, letters)
