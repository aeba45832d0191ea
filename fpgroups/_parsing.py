"""Parser for presentations and words written as text.

Grammar (whitespace is free between tokens)::

    presentation := '<' [names] ['|' [relation {',' relation}]] '>'
    relation     := product ['=' product]          # u = v means the relator u v^-1
    product      := factor {['*'] factor}         # juxtaposition, spaces or '*'
    factor       := atom {'^' exponent}
    exponent     := ['+'|'-'] integer | atom       # a^b is the conjugate b^-1 a b (GAP)
    atom         := name | '1' | '(' product ')' | '[' product ',' product {',' product} ']'
                  | 'Comm' '(' product ',' product ')'

``[u, v] = u^-1 v^-1 u v`` (GAP's convention); ``[a, b, c] = [[a, b], c]`` (left-normed).
A name is ``[A-Za-z_][A-Za-z0-9_]*``, optionally followed by ``+`` or ``-`` when that
longer name is a declared generator (``u13+``). A name that is not a generator is read as
juxtaposed one-letter generators when every character is one, where an upper-case letter
stands for the inverse of its lower-case generator (``abAB``) unless it is a generator
itself.

Examples
--------
>>> from fpgroups._parsing import parse_presentation_text
>>> parse_presentation_text("<x, y | x y x = y x y>")
(('x', 'y'), ((1, 2, 1, -2, -1, -2),))
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from .errors import NestingTooDeepError, ParseError, UnknownGeneratorError, WordTooLongError
from .words import MAX_WORD_LENGTH, Word

__all__ = ["parse_presentation_text", "parse_word_text", "NAME_PATTERN", "is_valid_name",
           "MAX_WORD_LENGTH", "MAX_NESTING", "MAX_EXPONENT_DIGITS"]

NAME_PATTERN = r"[A-Za-z_][A-Za-z0-9_]*[+-]?"
_NAME_RE = re.compile(NAME_PATTERN + r"\Z")
_TOKEN_RE = re.compile(
    r"\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<int>[0-9]+)|(?P<op>[<>|,=*^()\[\]+\-]))")


# The longest word a relator or word text may expand to (letters after free reduction) is
# MAX_WORD_LENGTH of fpgroups.words: ``<a | a^100000000>`` is 17 characters, and without a
# bound it would ask for gigabytes.

#: The deepest nesting of brackets the parser reads (it recurses once per level).
MAX_NESTING = 200

#: The most digits an exponent may have. Python refuses to convert integers of more than
#: 4300 digits (``sys.set_int_max_str_digits``), and no word with a longer exponent can be
#: built unless it cancels, so longer exponents are refused with a ParseError.
MAX_EXPONENT_DIGITS = 500


class _Runs:
    """A freely reduced word as runs ``letters[i] ** counts[i]`` (the parser's values).

    Powers of one letter stay one run however large the exponent, so ``a^1000000000
    a^-1000000000 b`` reduces to ``b`` without building a billion letters; every other
    value is bounded by :data:`MAX_WORD_LENGTH` before it is built.

    A power of a longer word is kept symbolic, ``conj core^n conj^-1`` with ``core``
    cyclically reduced (``_lazy``), until its runs are needed (issue 13, item 11): nested
    powers multiply exponents, ``w^n w^-m`` adds them, and a power raised to 0 or cancelled
    never builds its letters (``((..(a b)^2..)^2)^0``, 100 characters, built 8.4 million
    letters and took 416 MB).
    """

    __slots__ = ("_letters", "_counts", "length", "_lazy")

    def __init__(self, letters=None, counts=None, length=0, lazy=None):
        self._letters: list[int] = letters if letters is not None else []
        self._counts: list[int] = counts if counts is not None else []
        self.length = length
        #: None, or (conj, core, n): the value is conj core^n conj^-1 (n >= 1, runs unbuilt)
        self._lazy: tuple[_Runs, _Runs, int] | None = lazy

    @property
    def letters(self) -> list[int]:
        self._force()
        return self._letters

    @property
    def counts(self) -> list[int]:
        self._force()
        return self._counts

    def _force(self) -> None:
        """Build the runs of a symbolic power (its length was bounded when it was made)."""
        if self._lazy is None:
            return
        conj, core, n = self._lazy
        self._lazy = None
        core_l, core_c = core.letters, core.counts
        if core_l[0] == core_l[-1] and len(core_l) > 1:   # x^p M x^q: ends merge
            x, p, q = core_l[0], core_c[0], core_c[-1]
            mid_l, mid_c = core_l[1:-1], core_c[1:-1]
            body = _Runs([x] + (mid_l + [x]) * n,
                         [p] + (mid_c + [p + q]) * (n - 1) + mid_c + [q], n * core.length)
        else:
            body = _Runs(core_l * n, core_c * n, n * core.length)
        out = conj.copy().extend(body).extend(conj.inverse())
        self._letters, self._counts = out._letters, out._counts

    @classmethod
    def of(cls, letters) -> _Runs:
        out = cls()
        for x in letters:
            out.push(x, 1)
        return out

    def push(self, x: int, k: int) -> None:
        """Append ``x^k`` (k > 0), cancelling or merging with the last run."""
        letters, counts = self.letters, self.counts
        while k and letters:
            y = letters[-1]
            if y == x:
                counts[-1] += k
                self.length += k
                return
            if y != -x:
                break
            c = counts[-1]
            if c > k:
                counts[-1] = c - k
                self.length -= k
                return
            letters.pop()
            counts.pop()
            self.length -= c
            k -= c
        if k:
            letters.append(x)
            counts.append(k)
            self.length += k

    def extend(self, other: _Runs) -> _Runs:
        """Append ``other`` (cancellation happens only at the junction)."""
        if other.length == 0:
            return self
        if self.length == 0:       # adopt other, symbolic or not (its lists copied)
            self._letters, self._counts = list(other._letters), list(other._counts)
            self.length, self._lazy = other.length, other._lazy
            return self
        if self._lazy is not None and other._lazy is not None and self._merge(other):
            return self
        o_letters, o_counts = other.letters, other.counts
        letters, counts = self.letters, self.counts
        j, n = 0, len(o_letters)
        carry = o_counts[0] if n else 0        # what is left of other's run j
        while j < n and letters:
            x, y = o_letters[j], letters[-1]
            if y == x:
                counts[-1] += carry
                self.length += carry
                j += 1
                carry = o_counts[j] if j < n else 0
                break
            if y != -x:
                break
            c = counts[-1]
            if c > carry:
                counts[-1] = c - carry
                self.length -= carry
                j += 1
                carry = o_counts[j] if j < n else 0
                break
            letters.pop()
            counts.pop()
            self.length -= c
            carry -= c
            if carry == 0:
                j += 1
                carry = o_counts[j] if j < n else 0
        if j < n:
            letters.append(o_letters[j])
            counts.append(carry)
            letters.extend(o_letters[j + 1:])
            counts.extend(o_counts[j + 1:])
            self.length += carry + sum(o_counts[j + 1:])
        return self

    def _merge(self, other: _Runs) -> bool:
        """``c w^n c^-1 . c w^m c^-1 = c w^(n+m) c^-1`` (and ``w^-1``): True when done."""
        if self._lazy is None or other._lazy is None:
            return False
        conj, core, n = self._lazy
        conj2, core2, m = other._lazy
        if conj._key() != conj2._key():
            return False
        if core._key() == core2._key():
            k = n + m
        elif core._key() == core2.inverse()._key():
            k = n - m
        else:
            return False
        if k == 0:
            self._letters, self._counts, self.length, self._lazy = [], [], 0, None
        else:
            base = core if k > 0 else core2
            self.length = 2 * conj.length + abs(k) * core.length
            self._lazy = (conj, base, abs(k))
        return True

    def _key(self) -> tuple[tuple[int, ...], tuple[int, ...]]:
        return tuple(self.letters), tuple(self.counts)

    def copy(self) -> _Runs:
        if self._lazy is not None:
            return _Runs(length=self.length, lazy=self._lazy)
        return _Runs(list(self._letters), list(self._counts), self.length)

    def inverse(self) -> _Runs:
        if self._lazy is not None:
            conj, core, n = self._lazy
            return _Runs(length=self.length, lazy=(conj, core.inverse(), n))
        return _Runs([-x for x in reversed(self._letters)], self._counts[::-1], self.length)

    def power(self, n: int, where) -> _Runs:
        """Return ``self ** n`` = conj core^n conj^-1 with core cyclically reduced."""
        if n < 0:
            return self.inverse().power(-n, where)
        if n == 0 or self.length == 0:
            return _Runs()
        if n == 1:
            return self.copy()
        if self._lazy is not None:           # (c w^m c^-1)^n = c w^(mn) c^-1
            conj, core, m = self._lazy
            where(2 * conj.length + n * m * core.length)
            return _Runs(length=2 * conj.length + n * m * core.length, lazy=(conj, core, n * m))
        letters, counts = self.letters, self.counts
        i, j = 0, len(letters) - 1
        conj_l: list[int] = []
        conj_c: list[int] = []
        core_l, core_c = letters, counts
        while True:
            if i == j:                       # one run left: a power of one letter
                core_l, core_c = [letters[i]], [counts[i]]
                break
            if letters[i] != -letters[j]:
                core_l, core_c = letters[i:j + 1], counts[i:j + 1]
                break
            a, b = counts[i], counts[j]
            conj_l.append(letters[i])
            conj_c.append(min(a, b))
            if a > b:                        # run j is used up; run i keeps a - b
                core_l, core_c = letters[i:j], [a - b] + counts[i + 1:j]
                break
            if b > a:                        # run i is used up; run j keeps b - a
                core_l, core_c = letters[i + 1:j + 1], counts[i + 1:j] + [b - a]
                break
            i, j = i + 1, j - 1
        conj = _Runs(conj_l, conj_c, sum(conj_c))
        core_len = sum(core_c)
        if len(core_l) == 1:
            body = _Runs([core_l[0]], [core_c[0] * n], core_c[0] * n)
            out = conj.copy().extend(body)
            return out.extend(conj.inverse())
        where(2 * conj.length + n * core_len)   # symbolic: built when needed (_force)
        core = _Runs(list(core_l), list(core_c), core_len)
        return _Runs(length=2 * conj.length + n * core_len, lazy=(conj, core, n))

    def expand(self) -> tuple[int, ...]:
        out: list[int] = []
        for x, k in zip(self.letters, self.counts, strict=True):
            out.extend([x] * k)
        return tuple(out)


def is_valid_name(name: str) -> bool:
    """Return True when ``name`` can be a generator name (``a``, ``u12``, ``x_1``, ``u13+``)."""
    return isinstance(name, str) and bool(_NAME_RE.match(name))


class _Tokens:
    """A token stream with positions; names may absorb a trailing +/- if declared."""

    def __init__(self, text: str):
        self.text = text
        self.items: list[tuple[str, str, int]] = []  # (kind, value, position)
        pos = 0
        n = len(text)
        while pos < n:
            m = _TOKEN_RE.match(text, pos)
            if m is None or m.end() == pos:
                rest = text[pos:].lstrip()
                if not rest:
                    break
                at = n - len(rest)
                raise ParseError("unexpected character", text, at, rest[0])
            kind = m.lastgroup
            self.items.append((kind, m.group(kind), m.start(kind)))
            pos = m.end()
        self.i = 0

    def peek(self, offset: int = 0) -> tuple[str, str, int]:
        j = self.i + offset
        if j < len(self.items):
            return self.items[j]
        return ("end", "", len(self.text))

    def next(self) -> tuple[str, str, int]:
        tok = self.peek()
        self.i += 1
        return tok

    def expect(self, value: str, what: str) -> None:
        kind, val, pos = self.next()
        if val != value or kind != "op":
            raise ParseError(f"expected {what}", self.text, pos, val)

    def error(self, reason: str) -> ParseError:
        _, val, pos = self.peek()
        return ParseError(reason, self.text, pos, val)


class _WordParser:
    def __init__(self, tokens: _Tokens, generators: Sequence[str],
                 max_word_length: int = MAX_WORD_LENGTH, dry: bool = False):
        self.t = tokens
        self.dry = dry              # check syntax and names only: every value is empty
        self.generators = tuple(generators)
        self.index = {g: i + 1 for i, g in enumerate(self.generators)}
        self.max_word_length = max_word_length
        self.depth = 0

    # -- limits --------------------------------------------------------------------
    def _bound(self, length: int, pos: int | None = None) -> None:
        if length > self.max_word_length:
            at = self.t.peek(-1)[2] if pos is None else pos
            raise WordTooLongError(
                f"the word would have {length} letters, over the limit of "
                f"{self.max_word_length} (max_word_length)", self.t.text, at,
                self.t.peek(-1)[1], length=length)

    def _enter(self, pos: int, token: str) -> None:
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise NestingTooDeepError(f"brackets nested deeper than {MAX_NESTING} levels",
                                      self.t.text, pos, token)

    def letters(self, runs: _Runs) -> tuple[int, ...]:
        """Return the letters of a parsed value, refused when longer than the limit."""
        self._bound(runs.length)
        return runs.expand()

    def _integer(self, digits: str, pos: int) -> int:
        """Return the value of an exponent's digits, refused past MAX_EXPONENT_DIGITS."""
        if len(digits) > MAX_EXPONENT_DIGITS:
            raise ParseError(f"an exponent has {len(digits)} digits, more than "
                             f"{MAX_EXPONENT_DIGITS} (MAX_EXPONENT_DIGITS)", self.t.text, pos,
                             digits[:20] + "...")
        return int(digits)

    # -- names ---------------------------------------------------------------------
    def _take_name(self) -> tuple[str, int]:
        """Read a name token, absorbing a following +/- when the result is declared."""
        _, val, pos = self.t.next()
        kind2, val2, pos2 = self.t.peek()
        if kind2 == "op" and val2 in "+-" and pos2 == pos + len(val) \
                and (val + val2) in self.index:
            self.t.next()
            val = val + val2
        return val, pos

    def _name_letters(self, name: str, pos: int) -> _Runs:
        if name in self.index:
            return _Runs() if self.dry else _Runs([self.index[name]], [1], 1)
        letters = []
        for ch in name:
            if ch in self.index:
                letters.append(self.index[ch])
            elif ch.isupper() and ch.lower() in self.index:
                letters.append(-self.index[ch.lower()])
            else:
                raise UnknownGeneratorError(name, self.generators, self.t.text, pos)
        return _Runs() if self.dry else _Runs.of(letters)

    # -- grammar -------------------------------------------------------------------
    def relation(self) -> _Runs:
        """Product ['=' product]: u = v gives the relator u v^-1."""
        first = self.product()
        if self.t.peek()[1] != "=":
            return first
        self.t.next()
        second = self.product()
        kind, val, pos = self.t.peek()
        if (kind, val) == ("op", "="):
            raise ParseError("a relation has one '='; write u = v, v = w as two relators",
                             self.t.text, pos, val)
        return first.extend(second.inverse())

    def product(self) -> _Runs:
        out = _Runs()
        while True:
            kind, val, _ = self.t.peek()
            if kind == "name" or kind == "int" or (kind == "op" and val in "(["):
                out.extend(self.factor())
                if len(out._letters) > self.max_word_length:   # runs, not letters:
                    self._bound(out.length)    # a^N a^-N with N over the limit is fine
            elif kind == "op" and val == "*":
                self.t.next()
                kind, val, _ = self.t.peek()
                if not (kind in ("name", "int") or val in "(["):
                    raise self.t.error("expected a factor after '*'")
            else:
                break
        return out

    def factor(self) -> _Runs:
        base = self.atom()
        while self.t.peek()[1] == "^" and self.t.peek()[0] == "op":
            self.t.next()
            kind, val, pos = self.t.peek()
            if kind == "op" and val in "+-":
                self.t.next()
                kind2, val2, pos2 = self.t.next()
                if kind2 != "int":
                    raise ParseError("expected an integer exponent", self.t.text, pos2, val2)
                n = self._integer(val2, pos2) * (-1 if val == "-" else 1)
                base = base.power(n, lambda length, p=pos2: self._bound(length, p))
            elif kind == "int":
                self.t.next()
                n = self._integer(val, pos)
                base = base.power(n, lambda length, p=pos: self._bound(length, p))
            elif kind == "name" or val in "([":
                g = self.atom()
                self._bound(base.length + 2 * g.length, pos)
                base = g.inverse().extend(base).extend(g)
            else:
                raise self.t.error("expected an exponent after '^'")
        return base

    def atom(self) -> _Runs:
        kind, val, pos = self.t.peek()
        if kind == "name":
            if val == "Comm" and self.t.peek(1)[1] == "(" and "Comm" not in self.index:
                self.t.next()
                self.t.next()
                return self._commutator(")", pos)
            name, pos = self._take_name()
            return self._name_letters(name, pos)
        if kind == "int":
            self.t.next()
            if val != "1":
                raise ParseError("only 1 (the identity) may stand as a number", self.t.text,
                                 pos, val)
            return _Runs()
        if kind == "op" and val == "(":
            self._enter(pos, val)
            self.t.next()
            inner = self.product()
            self.t.expect(")", "')'")
            self.depth -= 1
            return inner
        if kind == "op" and val == "[":
            self.t.next()
            return self._commutator("]", pos)
        raise self.t.error("expected a generator, '1', '(' or '['")

    def _commutator(self, closing: str, pos: int) -> _Runs:
        self._enter(pos, closing)
        parts = [self.product()]
        while self.t.peek()[1] == ",":
            self.t.next()
            parts.append(self.product())
        self.t.expect(closing, f"{closing!r} closing the commutator")
        self.depth -= 1
        if len(parts) < 2:
            raise ParseError("a commutator needs at least two entries", self.t.text,
                             self.t.peek(-1)[2], closing)
        acc = parts[0]
        for v in parts[1:]:
            self._bound(2 * (acc.length + v.length), pos)
            acc = acc.inverse().extend(v.inverse()).extend(acc).extend(v)
        return acc


def _two_passes(tokens: _Tokens, generators: Sequence[str], max_word_length: int, read):
    """Return ``read(parser)`` after a dry run of it that checks syntax and names only.

    The dry run builds no letters, so a syntax error or an unknown name is reported in time
    linear in the text even after a subterm that would expand to millions of letters.
    """
    start = tokens.i
    read(_WordParser(tokens, generators, max_word_length, dry=True))
    tokens.i = start
    return read(_WordParser(tokens, generators, max_word_length))


def parse_word_text(text: str, generators: Sequence[str],
                    max_word_length: int = MAX_WORD_LENGTH) -> Word:
    """Parse a word (no '=') over the named generators.

    Raises
    ------
    ParseError, UnknownGeneratorError

    Examples
    --------
    >>> parse_word_text("a^2 (a b)^-1 [a, b]", ["a", "b"])
    Word([1, 1, -2, -1, -1, -2, 1, 2])
    """
    def read(parser: _WordParser) -> tuple[int, ...]:
        value = parser.product()
        if tokens.peek()[0] != "end":
            raise tokens.error("unexpected token in a word")
        return parser.letters(value)

    tokens = _Tokens(text)
    return Word._from_reduced(_two_passes(tokens, generators, max_word_length, read))


def parse_relator_text(text: str, generators: Sequence[str],
                        max_word_length: int = MAX_WORD_LENGTH) -> Word:
    """Parse a relator or a relation ``u = v`` (giving ``u v^-1``).

    Examples
    --------
    >>> parse_relator_text("x y x = y x y", ["x", "y"])
    Word([1, 2, 1, -2, -1, -2])
    """
    def read(parser: _WordParser) -> tuple[int, ...]:
        value = parser.relation()
        if tokens.peek()[0] != "end":
            raise tokens.error("unexpected token in a relator")
        return parser.letters(value)

    tokens = _Tokens(text)
    return Word._from_reduced(_two_passes(tokens, generators, max_word_length, read))


def parse_presentation_text(text: str, max_word_length: int = MAX_WORD_LENGTH
                            ) -> tuple[tuple[str, ...], tuple[tuple[int, ...], ...]]:
    """Parse ``<gens | relators>`` into generator names and relator letter tuples.

    Raises
    ------
    ParseError
        With the position and token at fault; nothing half-parsed is returned.
    """
    if not isinstance(text, str):
        raise ParseError(f"expected a string, got {type(text).__name__}")
    tokens = _Tokens(text)
    tokens.expect("<", "'<' opening the presentation")
    names: list[str] = []
    seen: set[str] = set()
    kind, val, pos = tokens.peek()
    while kind == "name":
        tokens.next()
        k2, v2, p2 = tokens.peek()
        if k2 == "op" and v2 in "+-" and p2 == pos + len(val):
            tokens.next()
            val += v2
        if val in seen:
            raise ParseError(f"generator {val!r} is listed twice", text, pos, val)
        seen.add(val)
        names.append(val)
        kind, val, pos = tokens.peek()
        if val != ",":
            break
        tokens.next()
        kind, val, pos = tokens.peek()
        if kind != "name":
            raise ParseError("expected a generator name after ','", text, pos, val)
    def read(parser: _WordParser) -> list[tuple[int, ...]]:
        relators: list[tuple[int, ...]] = []
        if tokens.peek()[1] != ">":
            while True:
                start = tokens.peek()
                if start[1] in (",", ">"):
                    raise ParseError("empty relator", text, start[2], start[1])
                relators.append(parser.letters(parser.relation()))
                if tokens.peek()[1] == ",":
                    tokens.next()
                    continue
                break
        tokens.expect(">", "'>' closing the presentation")
        if tokens.peek()[0] != "end":
            raise tokens.error("unexpected text after '>'")
        return relators

    relators: list[tuple[int, ...]] = []
    if val == "|":
        tokens.next()
        relators = _two_passes(tokens, names, max_word_length, read)
    elif val not in (">",):
        raise ParseError("expected ',', '|' or '>' after a generator", text, pos, val)
    else:
        tokens.expect(">", "'>' closing the presentation")
        if tokens.peek()[0] != "end":
            raise tokens.error("unexpected text after '>'")
    return tuple(names), tuple(relators)
