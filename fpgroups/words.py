"""Freely reduced words in a free group.

A :class:`Word` is an immutable, hashable, always freely reduced sequence of nonzero
integers: ``+i`` is the i-th generator (1-based) and ``-i`` its inverse. Names of
generators belong to a :class:`~fpgroups.presentation.Presentation`; a word is only
numbers (as in spherogram and GAP's letter representation).

Multiplication cancels only at the seam, so a product costs time linear in the
lengths of its factors; building a word letter by letter stays fast.

Examples
--------
>>> from fpgroups import Word
>>> w = Word([1, 2, -2, 3])
>>> w
Word([1, 3])
>>> w * w.inverse()
Word([])
>>> Word([1, 2]).commutator(Word([2]))
Word([-2, -1, -2, 1, 2, 2])
"""

from __future__ import annotations

import array
from collections.abc import Iterable, Iterator, Sequence
from itertools import groupby
from typing import Union, overload

from .errors import InvalidWordError, WordTooLongError

#: The longest word built by ``**`` or parsed from text (letters after free reduction).
MAX_WORD_LENGTH = 10**7

__all__ = ["Word", "free_reduce", "WordLike", "letter_runs", "prefix_function"]

WordLike = Union["Word", Iterable[int]]


def free_reduce(letters: Iterable[int]) -> tuple[int, ...]:
    """Freely reduce a sequence of letters (cancel every ``x, -x`` pair).

    One pass with a stack: linear time whatever the cancellation pattern.

    Parameters
    ----------
    letters : iterable of int
        Nonzero integers (not checked here; :class:`Word` checks).

    Returns
    -------
    tuple of int

    Examples
    --------
    >>> free_reduce([1, 2, -2, -1, 3])
    (3,)
    """
    out: list[int] = []
    push = out.append
    pop = out.pop
    top = 0  # letters are nonzero, so 0 marks the empty stack
    for x in letters:
        if x == -top:
            pop()
            top = out[-1] if out else 0
        else:
            push(x)
            top = x
    return tuple(out)


def _check_letters(letters: tuple) -> None:
    kinds = set(map(type, letters))
    if not kinds <= {int}:
        for i, x in enumerate(letters):
            if type(x) is not int:
                raise InvalidWordError(
                    f"letter {x!r} at index {i} is not an int (letters are nonzero ints: "
                    "+i for generator i, -i for its inverse)", x, i)
    if 0 in letters:
        i = letters.index(0)
        raise InvalidWordError(
            f"letter 0 at index {i}: letters are nonzero ints (+i generator i, 1-based)", 0, i)


def _to_tuple(letters: WordLike) -> tuple:
    if isinstance(letters, Word):
        return letters._letters
    if isinstance(letters, str):
        raise InvalidWordError(
            f"Word() takes integer letters, not the string {letters!r}; "
            "use Presentation.word(text) to parse names")
    if isinstance(letters, (bytes, bytearray, memoryview)):  # bytes would be letters 97, ...
        raise InvalidWordError(
            f"Word() takes integer letters, not {type(letters).__name__} {bytes(letters)[:40]!r}",
            letters)
    if isinstance(letters, (dict, set, frozenset)):  # unordered: not a sequence of letters
        raise InvalidWordError(
            f"Word() takes a sequence of integer letters, not a {type(letters).__name__}",
            letters)
    tolist = getattr(letters, "tolist", None)  # numpy arrays: convert in C
    if tolist is not None:
        letters = tolist()
    try:
        return tuple(letters)
    except TypeError:
        raise InvalidWordError(
            f"Word() takes a sequence of integer letters (or a Word), not "
            f"{type(letters).__name__} {letters!r}", letters) from None


class Word:
    """An immutable, freely reduced word in a free group.

    Parameters
    ----------
    letters : iterable of int, optional
        Nonzero integers; the word stored is their free reduction.

    Raises
    ------
    InvalidWordError
        If a letter is 0 or not an integer.

    Examples
    --------
    >>> w = Word([1, 1, -2])
    >>> len(w), w[0], w[1:]
    (3, 1, Word([1, -2]))
    >>> w ** 2
    Word([1, 1, -2, 1, 1, -2])
    >>> w.exponent_sum(1)
    2
    """

    __slots__ = ("_letters", "_hash")

    _letters: tuple[int, ...]
    _hash: int

    def __init__(self, letters: WordLike = ()):
        if isinstance(letters, Word):
            reduced = letters._letters
        else:
            raw = _to_tuple(letters)
            _check_letters(raw)
            reduced = free_reduce(raw)
        object.__setattr__(self, "_letters", reduced)
        object.__setattr__(self, "_hash", None)

    @classmethod
    def _from_reduced(cls, letters: tuple) -> Word:
        """Wrap a tuple already known to be freely reduced (no checks)."""
        w = object.__new__(cls)
        object.__setattr__(w, "_letters", letters)
        object.__setattr__(w, "_hash", None)
        return w

    @classmethod
    def identity(cls) -> Word:
        """Return the empty word.

        Examples
        --------
        >>> Word.identity()
        Word([])
        """
        return _EMPTY

    @classmethod
    def generator(cls, i: int) -> Word:
        """Return the one-letter word ``i`` (negative for an inverse).

        Examples
        --------
        >>> Word.generator(-2)
        Word([-2])
        """
        return cls((i,))

    @classmethod
    def product(cls, factors: Iterable[WordLike]) -> Word:
        """Return the product of many words in one linear pass (one free reduction at the end).

        Multiplying ``k`` words one at a time copies the growing prefix each time; this
        concatenates all letters and reduces once.

        Examples
        --------
        >>> Word.product([Word([1, 2]), Word([-2]), Word([3])])
        Word([1, 3])
        """
        letters: list[int] = []
        for f in factors:
            if isinstance(f, Word):
                letters.extend(f._letters)
            else:
                t = _to_tuple(f)
                _check_letters(t)
                letters.extend(t)
        return cls._from_reduced(free_reduce(letters))

    # -- immutability ---------------------------------------------------------------
    def __setattr__(self, name, value):
        raise AttributeError(f"Word is immutable: cannot set {name!r}")

    def __delattr__(self, name):
        raise AttributeError(f"Word is immutable: cannot delete {name!r}")

    def __reduce__(self):
        return (Word._from_reduced, (self._letters,))

    # -- sequence protocol -------------------------------------------------------
    @property
    def letters(self) -> tuple[int, ...]:
        """The letters as a tuple of ints."""
        return self._letters

    def __len__(self) -> int:
        return len(self._letters)

    def __iter__(self) -> Iterator[int]:
        return iter(self._letters)

    def __reversed__(self) -> Iterator[int]:
        return reversed(self._letters)

    def __bool__(self) -> bool:
        return bool(self._letters)

    @overload
    def __getitem__(self, index: int) -> int: ...
    @overload
    def __getitem__(self, index: slice) -> Word: ...

    def __getitem__(self, index):
        if isinstance(index, slice):
            if index.step is None or index.step == 1:
                # a contiguous subword of a reduced word is reduced
                return Word._from_reduced(self._letters[index])
            return Word(self._letters[index])
        return self._letters[index]

    def __contains__(self, sub) -> bool:
        if isinstance(sub, int):
            return sub in self._letters
        return self.find(sub) >= 0

    # -- comparison ----------------------------------------------------------------
    def __eq__(self, other) -> bool:
        if isinstance(other, Word):
            return self._letters == other._letters
        return NotImplemented

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = hash(("Word", self._letters))
            object.__setattr__(self, "_hash", h)
        return h

    def shortlex_key(self) -> tuple:
        """Sort key: shorter first, then lexicographic on the letters.

        Examples
        --------
        >>> sorted([Word([2]), Word([1, 1]), Word([1])], key=Word.shortlex_key)
        [Word([1]), Word([2]), Word([1, 1])]
        """
        return (len(self._letters), self._letters)

    def __repr__(self) -> str:
        if len(self._letters) > 40:
            head = ", ".join(map(str, self._letters[:20]))
            return f"Word([{head}, ...]  # {len(self._letters)} letters)"
        return f"Word({list(self._letters)!r})"

    # -- group operations ----------------------------------------------------------
    def __mul__(self, other: Word) -> Word:
        if not isinstance(other, Word):
            return NotImplemented
        a, b = self._letters, other._letters
        if not a:
            return other
        if not b:
            return self
        n = min(len(a), len(b))
        k = 0
        la = len(a)
        while k < n and a[la - 1 - k] == -b[k]:
            k += 1
        return Word._from_reduced(a[: la - k] + b[k:])

    def inverse(self) -> Word:
        """Return the inverse word (reversed, letters negated).

        Examples
        --------
        >>> Word([1, -2, 3]).inverse()
        Word([-3, 2, -1])
        """
        return Word._from_reduced(tuple(-x for x in reversed(self._letters)))

    def __invert__(self) -> Word:
        return self.inverse()

    def __pow__(self, n: int) -> Word:
        if not isinstance(n, int) or isinstance(n, bool):
            return NotImplemented
        if n < 0:
            return self.inverse() ** (-n)
        if n == 0 or not self._letters:
            return _EMPTY
        if n == 1:
            return self
        conj, core = self.cyclic_decomposition()
        # w = conj core conj^-1 with core cyclically reduced, so core^n needs no reduction
        length = 2 * len(conj._letters) + n * len(core._letters)
        if length > MAX_WORD_LENGTH:
            raise WordTooLongError(f"w ** {n} would have {length} letters, over the limit of "
                                   f"{MAX_WORD_LENGTH} (fpgroups.words.MAX_WORD_LENGTH)",
                                   length=length)
        body = core._letters * n
        return Word._from_reduced(conj._letters + body + conj.inverse()._letters)

    def conjugate(self, g: Word) -> Word:
        """Return the conjugate ``g^-1 w g`` (GAP's ``w^g``).

        Examples
        --------
        >>> Word([1]).conjugate(Word([2]))
        Word([-2, 1, 2])
        """
        return g.inverse() * self * g

    def commutator(self, other: Word) -> Word:
        """Return the commutator ``[w, v] = w^-1 v^-1 w v`` (GAP's ``Comm``).

        Examples
        --------
        >>> Word([1]).commutator(Word([2]))
        Word([-1, -2, 1, 2])
        """
        return self.inverse() * other.inverse() * self * other

    # -- cyclic words --------------------------------------------------------------
    def is_cyclically_reduced(self) -> bool:
        """Return True when the first letter is not the inverse of the last."""
        t = self._letters
        return len(t) < 2 or t[0] != -t[-1]

    def cyclic_decomposition(self) -> tuple[Word, Word]:
        """Split ``w = u c u^-1`` with ``c`` cyclically reduced.

        Returns
        -------
        (u, c) : tuple of Word

        Examples
        --------
        >>> Word([1, 2, 3, -1]).cyclic_decomposition()
        (Word([1]), Word([2, 3]))
        """
        t = self._letters
        i, j = 0, len(t) - 1
        while i < j and t[i] == -t[j]:
            i += 1
            j -= 1
        return Word._from_reduced(t[:i]), Word._from_reduced(t[i: j + 1])

    def cyclically_reduce(self) -> Word:
        """Return the cyclically reduced core of the word (a conjugate of it).

        Examples
        --------
        >>> Word([-2, 1, 3, 2]).cyclically_reduce()
        Word([1, 3])
        """
        return self.cyclic_decomposition()[1]

    def cyclic_permutations(self) -> Iterator[Word]:
        """Return the distinct cyclic permutations of the cyclically reduced core.

        Examples
        --------
        >>> list(Word([1, 2, 1, 2]).cyclic_permutations())
        [Word([1, 2, 1, 2]), Word([2, 1, 2, 1])]
        """
        t = self.cyclically_reduce()._letters
        seen = set()
        for i in range(len(t)):
            r = t[i:] + t[:i]
            if r not in seen:
                seen.add(r)
                yield Word._from_reduced(r)
        if not t:
            yield _EMPTY

    def cyclic_normal_form(self) -> Word:
        """Least cyclic permutation of the core of ``w`` or of ``w^-1`` (shortlex on ints).

        Two words have the same cyclic normal form iff their cores are cyclic
        permutations of each other or of each other's inverse, i.e. they define the
        same relator up to the symmetrization.

        Examples
        --------
        >>> Word([2, 1]).cyclic_normal_form() == Word([-1, -2]).cyclic_normal_form()
        True
        """
        core = self.cyclically_reduce()
        if not core:
            return core
        forward = _least_rotation(core._letters)
        backward = _least_rotation(core.inverse()._letters)
        return Word._from_reduced(min(forward, backward))

    # -- statistics and search ------------------------------------------------------
    def exponent_sum(self, generator: int) -> int:
        """Count the occurrences of ``generator`` minus those of its inverse.

        Examples
        --------
        >>> Word([1, 2, 1, -2, -2]).exponent_sum(2)
        -1
        """
        g = abs(generator)
        t = self._letters
        return t.count(g) - t.count(-g)

    def exponent_sums(self, n_generators: int | None = None) -> tuple[int, ...]:
        """Vector of exponent sums of generators 1..n (n defaults to the largest used).

        Examples
        --------
        >>> Word([1, 3, 3, -1]).exponent_sums()
        (0, 0, 2)
        """
        n = n_generators if n_generators is not None else self.max_generator()
        sums = [0] * (n + 1)
        for x in self._letters:
            if x > 0:
                sums[x] += 1
            else:
                sums[-x] -= 1
        return tuple(sums[1:])

    def max_generator(self) -> int:
        """Largest generator index used (0 for the empty word)."""
        t = self._letters
        return max(max(t), -min(t)) if t else 0

    def generators_used(self) -> frozenset[int]:
        """Return the set of generator indices (positive) that occur."""
        return frozenset(map(abs, self._letters))

    def find(self, sub: WordLike, start: int = 0) -> int:
        """Index of the first occurrence of the subword ``sub`` at or after ``start``.

        Uses a byte-level search, so it is fast on long words.

        Returns
        -------
        int
            The index, or -1 if ``sub`` does not occur.

        Examples
        --------
        >>> Word([1, 2, 3, 2, 3]).find(Word([2, 3]), 2)
        3
        """
        s = sub._letters if isinstance(sub, Word) else tuple(sub)
        t = self._letters
        if not s:
            return start if start <= len(t) else -1
        if len(s) == 1:
            try:
                return t.index(s[0], start)
            except ValueError:
                return -1
        hay = array.array("q", t).tobytes()
        needle = array.array("q", s).tobytes()
        size = 8
        pos = start * size
        while True:
            pos = hay.find(needle, pos)
            if pos < 0:
                return -1
            if pos % size == 0:
                return pos // size
            pos += size - pos % size

    def count(self, sub: WordLike) -> int:
        """Count the (possibly overlapping) occurrences of the subword ``sub``.

        Examples
        --------
        >>> Word([1, 1, 1]).count([1, 1])
        2
        """
        n = 0
        i = self.find(sub)
        while i >= 0:
            n += 1
            i = self.find(sub, i + 1)
        return n


_EMPTY = Word._from_reduced(())


def _least_rotation(t: tuple) -> tuple:
    """Return the lexicographically least rotation of ``t`` in linear time (Booth's algorithm).

    Examples
    --------
    >>> _least_rotation((3, 1, 2, 1, 1))
    (1, 1, 3, 1, 2)
    """
    n = len(t)
    doubled = t + t
    fail = [-1] * (2 * n)
    k = 0
    for j in range(1, 2 * n):
        x = doubled[j]
        i = fail[j - k - 1]
        while i != -1 and x != doubled[k + i + 1]:
            if x < doubled[k + i + 1]:
                k = j - i - 1
            i = fail[i]
        if x != doubled[k + i + 1]:   # here i == -1
            if x < doubled[k]:        # k + i + 1 == k
                k = j
            fail[j - k] = -1
        else:
            fail[j - k] = i + 1
    return doubled[k:k + n]


def letter_runs(letters: Sequence[int]) -> list[tuple[int, int]]:
    """Group equal adjacent letters: ``(letter, count)`` pairs, in order.

    The one run-length helper behind every printed form of a word (``a^2 b^-3``, GAP's
    ``F.1^2*F.2^-3``, rewriting rules ``a^2 B^3``).

    Examples
    --------
    >>> letter_runs((1, 1, -2, -2, -2, 1))
    [(1, 2), (-2, 3), (1, 1)]
    """
    return [(x, sum(1 for _ in group)) for x, group in groupby(letters)]


def prefix_function(t: Sequence[int]) -> list[int]:
    """Return Knuth-Morris-Pratt's failure function of ``t`` (linear time).

    Entry ``i`` is the length of the longest proper prefix of ``t[:i + 1]`` that is also a
    suffix of it. The one implementation behind the least period of a relator (Dehn's
    hash matcher) and the rotation that turns one word into another (the proof calculus).

    Examples
    --------
    >>> prefix_function((1, 2, 1, 2, 1))
    [0, 0, 1, 2, 3]
    """
    fail = [0] * len(t)
    k = 0
    for i in range(1, len(t)):
        while k and t[i] != t[k]:
            k = fail[k - 1]
        if t[i] == t[k]:
            k += 1
        fail[i] = k
    return fail
