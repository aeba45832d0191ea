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

from .errors import ParseError, UnknownGeneratorError
from .words import Word, free_reduce

__all__ = ["parse_presentation_text", "parse_word_text", "NAME_PATTERN", "is_valid_name"]

NAME_PATTERN = r"[A-Za-z_][A-Za-z0-9_]*[+-]?"
_NAME_RE = re.compile(NAME_PATTERN + r"\Z")
_TOKEN_RE = re.compile(
    r"\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<int>\d+)|(?P<op>[<>|,=*^()\[\]+\-]))")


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
    def __init__(self, tokens: _Tokens, generators: Sequence[str]):
        self.t = tokens
        self.generators = tuple(generators)
        self.index = {g: i + 1 for i, g in enumerate(self.generators)}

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

    def _name_letters(self, name: str, pos: int) -> list[int]:
        if name in self.index:
            return [self.index[name]]
        letters = []
        for ch in name:
            if ch in self.index:
                letters.append(self.index[ch])
            elif ch.isupper() and ch.lower() in self.index:
                letters.append(-self.index[ch.lower()])
            else:
                raise UnknownGeneratorError(name, self.generators, self.t.text, pos)
        return letters

    # -- grammar -------------------------------------------------------------------
    def relation(self) -> list[int]:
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
        return first + [-x for x in reversed(second)]

    def product(self) -> list[int]:
        out: list[int] = []
        while True:
            kind, val, _ = self.t.peek()
            if kind == "name" or kind == "int" or (kind == "op" and val in "(["):
                out.extend(self.factor())
            elif kind == "op" and val == "*":
                self.t.next()
                kind, val, _ = self.t.peek()
                if not (kind in ("name", "int") or val in "(["):
                    raise self.t.error("expected a factor after '*'")
            else:
                break
        return out

    def factor(self) -> list[int]:
        base = self.atom()
        while self.t.peek()[1] == "^" and self.t.peek()[0] == "op":
            self.t.next()
            kind, val, pos = self.t.peek()
            if kind == "op" and val in "+-":
                self.t.next()
                kind2, val2, pos2 = self.t.next()
                if kind2 != "int":
                    raise ParseError("expected an integer exponent", self.t.text, pos2, val2)
                n = int(val2) * (-1 if val == "-" else 1)
                base = _power(base, n)
            elif kind == "int":
                self.t.next()
                base = _power(base, int(val))
            elif kind == "name" or val in "([":
                g = self.atom()
                base = [-x for x in reversed(g)] + base + g
            else:
                raise self.t.error("expected an exponent after '^'")
        return base

    def atom(self) -> list[int]:
        kind, val, pos = self.t.peek()
        if kind == "name":
            if val == "Comm" and self.t.peek(1)[1] == "(" and "Comm" not in self.index:
                self.t.next()
                self.t.next()
                return self._commutator(")")
            name, pos = self._take_name()
            return self._name_letters(name, pos)
        if kind == "int":
            self.t.next()
            if val != "1":
                raise ParseError("only 1 (the identity) may stand as a number", self.t.text,
                                 pos, val)
            return []
        if kind == "op" and val == "(":
            self.t.next()
            inner = self.product()
            self.t.expect(")", "')'")
            return inner
        if kind == "op" and val == "[":
            self.t.next()
            return self._commutator("]")
        raise self.t.error("expected a generator, '1', '(' or '['")

    def _commutator(self, closing: str) -> list[int]:
        parts = [self.product()]
        while self.t.peek()[1] == ",":
            self.t.next()
            parts.append(self.product())
        self.t.expect(closing, f"{closing!r} closing the commutator")
        if len(parts) < 2:
            raise ParseError("a commutator needs at least two entries", self.t.text,
                             self.t.peek(-1)[2], closing)
        acc = parts[0]
        for v in parts[1:]:
            acc = list(free_reduce(_inv(acc) + _inv(v) + acc + v))
        return acc


def _inv(letters: list[int]) -> list[int]:
    return [-x for x in reversed(letters)]


def _power(letters: list[int], n: int) -> list[int]:
    if n < 0:
        return _inv(letters) * (-n)
    return letters * n


def parse_word_text(text: str, generators: Sequence[str]) -> Word:
    """Parse a word (no '=') over the named generators.

    Raises
    ------
    ParseError, UnknownGeneratorError

    Examples
    --------
    >>> parse_word_text("a^2 (a b)^-1 [a, b]", ["a", "b"])
    Word([1, 1, -2, -1, -1, -2, 1, 2])
    """
    tokens = _Tokens(text)
    parser = _WordParser(tokens, generators)
    letters = parser.product()
    if tokens.peek()[0] != "end":
        raise tokens.error("unexpected token in a word")
    return Word(letters)


def parse_relator_text(text: str, generators: Sequence[str]) -> Word:
    """Parse a relator or a relation ``u = v`` (giving ``u v^-1``).

    Examples
    --------
    >>> parse_relator_text("x y x = y x y", ["x", "y"])
    Word([1, 2, 1, -2, -1, -2])
    """
    tokens = _Tokens(text)
    parser = _WordParser(tokens, generators)
    letters = parser.relation()
    if tokens.peek()[0] != "end":
        raise tokens.error("unexpected token in a relator")
    return Word(letters)


def parse_presentation_text(text: str) -> tuple[tuple[str, ...], tuple[tuple[int, ...], ...]]:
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
    kind, val, pos = tokens.peek()
    while kind == "name":
        tokens.next()
        k2, v2, p2 = tokens.peek()
        if k2 == "op" and v2 in "+-" and p2 == pos + len(val):
            tokens.next()
            val += v2
        if val in names:
            raise ParseError(f"generator {val!r} is listed twice", text, pos, val)
        names.append(val)
        kind, val, pos = tokens.peek()
        if val != ",":
            break
        tokens.next()
        kind, val, pos = tokens.peek()
        if kind != "name":
            raise ParseError("expected a generator name after ','", text, pos, val)
    relators: list[tuple[int, ...]] = []
    if val == "|":
        tokens.next()
        parser = _WordParser(tokens, names)
        if tokens.peek()[1] != ">":
            while True:
                start = tokens.peek()
                if start[1] in (",", ">"):
                    raise ParseError("empty relator", text, start[2], start[1])
                relators.append(tuple(free_reduce(parser.relation())))
                if tokens.peek()[1] == ",":
                    tokens.next()
                    continue
                break
    elif val not in (">",):
        raise ParseError("expected ',', '|' or '>' after a generator", text, pos, val)
    tokens.expect(">", "'>' closing the presentation")
    if tokens.peek()[0] != "end":
        raise tokens.error("unexpected text after '>'")
    return tuple(names), tuple(relators)
