"""Presentations to and from GAP's ``FreeGroup`` / ``F / [ ... ]`` syntax.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a^2, [a, b]>")
>>> print(P.to_gap())
F := FreeGroup("a", "b");;
G := F / [ F.1^2, F.1^-1*F.2^-1*F.1*F.2 ];;
>>> fg.Presentation.from_gap(P.to_gap()) == P
True
"""

from __future__ import annotations

import re

from .._parsing import parse_relator_text
from ..errors import ParseError
from ..presentation import MAX_GENERATORS, Presentation
from ..words import Word, letter_runs

__all__ = ['to_gap', 'from_gap']


# -- GAP ---------------------------------------------------------------------------------
def _gap_word(word: Word, var: str = "F") -> str:
    if not word:
        return f"One({var})"
    parts = []
    for x, k in letter_runs(word.letters):
        run = k if x > 0 else -k
        parts.append(f"{var}.{abs(x)}" + ("" if run == 1 else f"^{run}"))
    return "*".join(parts)


def to_gap(P: Presentation) -> str:
    """GAP code defining the group as ``G``; generators keep their names in ``FreeGroup``.

    Relators refer to ``F.i`` so that no name can clash with a GAP variable or keyword.
    """
    names = ", ".join(f'"{g}"' for g in P.generators)
    rels = ", ".join(_gap_word(r) for r in P.relators)
    return f"F := FreeGroup({names});;\nG := F / [ {rels} ];;" if rels else \
        f"F := FreeGroup({names});;\nG := F / [ ];;"


_NAME = r"[A-Za-z_][A-Za-z0-9_]*"
_ASSIGN = re.compile(rf"^\s*(?P<name>{_NAME})\s*:=\s*(?P<expr>.*)$", re.S)
_CALL = re.compile(rf"^\s*(?P<fn>{_NAME})\s*\((?P<args>.*)\)\s*$", re.S)
_QUOTIENT = re.compile(rf"^\s*(?P<var>{_NAME})\s*/\s*(?P<rels>.+)$", re.S)
_GEN_REF = re.compile(rf"(?P<var>{_NAME})\s*(?:\.\s*(?P<dot>[0-9]+)|\[\s*(?P<idx>[0-9]+)\s*\])")
_WORD_NAMES = re.compile(_NAME)
#: statements that read or print but define nothing; skipped
_HARMLESS = {"Size", "Print", "Display", "Order", "IsFinite", "StructureDescription",
             "AbelianInvariants", "Length", "View", "RelatorsOfFpGroup", "LoadPackage"}


def _number(digits: str) -> int:
    """Return the value of ASCII ``digits``, or ``MAX_GENERATORS + 1`` past any valid index.

    Python refuses to convert more than 4300 digits, so a long index or count is compared
    by its length first: it is out of range whatever its value.
    """
    return int(digits) if len(digits) <= 8 else MAX_GENERATORS + 1


def _shown(digits: str) -> str:
    """Return ``digits`` cut to 20 characters for a message (``...`` marks the cut)."""
    return digits if len(digits) <= 20 else digits[:20] + "..."


def _clean(text: str) -> str:
    r"""GAP text without ``#`` comments and with ``\``-newline continuations joined."""
    out, k, n = [], 0, len(text)
    in_string = False
    while k < n:
        ch = text[k]
        if in_string:
            if ch == "\\" and k + 1 < n:
                if text[k + 1] == "\n":      # a continuation inside a string
                    k += 2
                    continue
                out.append(text[k:k + 2])
                k += 2
                continue
            if ch == '"':
                in_string = False
            out.append(ch)
        elif ch == '"':
            in_string = True
            out.append(ch)
        elif ch == "#":
            while k < n and text[k] != "\n":
                k += 1
            continue
        elif ch == "\\" and k + 1 < n and text[k + 1] == "\n":
            k += 2
            continue
        else:
            out.append(ch)
        k += 1
    return "".join(out)


def _split(text: str, sep: str) -> list[tuple[int, str]]:
    """Split ``text`` at top-level ``sep`` characters (outside strings and brackets).

    Returns ``(offset, piece)`` pairs; blank pieces are dropped.
    """
    parts, depth, start, in_string = [], 0, 0, False
    for k, ch in enumerate(text):
        if in_string:
            if ch == '"' and text[k - 1] != "\\":
                in_string = False
            continue
        if ch == '"':
            in_string = True
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append((start, text[start:k]))
            start = k + 1
    parts.append((start, text[start:]))
    return [(o, t) for o, t in parts if t.strip()]


def _split_top_level(text: str) -> list[str]:
    return [t.strip() for _, t in _split(text, ",")]


def from_gap(text: str) -> Presentation:
    r"""Read a finitely presented group from GAP code.

    Understood: ``F := FreeGroup("a", "b")`` (also ``FreeGroup(2)``, ``FreeGroup(["a"])``,
    ``FreeGroup(2, "x")``), generator variables (``a := F.1``, ``gens :=
    GeneratorsOfGroup(F); x := gens[1]``, ``AssignGeneratorVariables(F)``), relator lists
    (``rels := [ ... ]``), the quotient ``G := F / [ ... ]``, ``F / rels`` or ``F /
    ParseRelators(F, "a^2, b^3")`` (also with ``GeneratorsOfGroup(F)``), words with ``*``,
    ``^``, ``Comm(u, v)``, ``LeftNormedComm([u, v, w])``, ``One(F)``/``Identity(F)``;
    ``#`` comments and GAP's ``\``-newline line continuations (as ``Print`` writes long
    lines). Statements that only read (``Size(G);``, ``Print(...)``) are skipped. Anything
    else raises: no relator is ever dropped silently.

    Raises
    ------
    ParseError
        When no ``FreeGroup`` is defined, a statement is not understood, or a relator
        fails to parse (:class:`~fpgroups.UnknownGeneratorError` for an unknown name).

    Examples
    --------
    >>> import fpgroups as fg
    >>> text = 'F := FreeGroup("a", "b");; G := F / ParseRelators(F, "a^2, b^3");;'
    >>> fg.Presentation.from_gap(text)
    Presentation.parse('<a, b | a^2, b^3>')
    """
    if not isinstance(text, str):
        raise ParseError(f"GAP code must be text, got {type(text).__name__}", "", 0, "")
    clean = _clean(text)
    free: dict[str, tuple[str, ...]] = {}        # free group variable -> generator names
    gen_lists: dict[str, str] = {}               # variable -> its free group (GeneratorsOfGroup)
    aliases: dict[str, str] = {}                 # variable -> generator name
    rel_lists: dict[str, tuple[str, list]] = {}  # variable -> (free group, relators)
    result: tuple[str, list] | None = None       # (free group, relators) of the last quotient

    def fail(reason: str, offset: int, token: str) -> ParseError:
        return ParseError(reason, clean, offset, token[:60])

    def free_of(name: str, offset: int) -> str:
        name = name.strip()
        if name in free:
            return name
        m = _CALL.match(name)
        if m and m.group("fn") == "GeneratorsOfGroup" and m.group("args").strip() in free:
            return m.group("args").strip()
        if name in gen_lists:
            return gen_lists[name]
        raise fail(f"{name!r} is not a free group defined by FreeGroup(...) above", offset, name)

    def words(var: str, expr: str, offset: int) -> list:
        """Read the relators of a GAP list ``[ ... ]`` or ``ParseRelators(F, "...")``."""
        gens = free[var]
        expr = expr.strip()
        call = _CALL.match(expr)
        if call and call.group("fn") == "ParseRelators":
            args = _split(call.group("args"), ",")
            if len(args) != 2:
                raise fail("ParseRelators needs (generators, \"relators\")", offset, expr)
            if free_of(args[0][1], offset) != var:
                raise fail("ParseRelators must use the generators of the quotient's free "
                           "group", offset, args[0][1])
            body = args[1][1].strip()
            if not (len(body) >= 2 and body[0] == body[-1] == '"'):
                raise fail("ParseRelators needs its relators as one quoted string", offset,
                           body)
            return [parse_relator_text(r, gens) for r in _split_top_level(body[1:-1])]
        if expr in rel_lists:
            owner, rels = rel_lists[expr]
            if owner != var:
                raise fail(f"{expr!r} holds relators of {owner!r}, not of {var!r}", offset,
                           expr)
            return list(rels)
        if not (expr.startswith("[") and expr.endswith("]")):
            raise fail("expected a list of relators [ ... ] or ParseRelators(...)", offset,
                       expr)
        return [parse_relator_text(_translate(r, var, gens), gens)
                for r in _split_top_level(expr[1:-1])]

    def _translate(rel: str, var: str, gens: tuple[str, ...]) -> str:
        def ref(m: re.Match) -> str:
            owner = m.group("var")
            digits = m.group("dot") or m.group("idx")
            i = _number(digits)
            if m.group("dot") is not None and owner in free:
                names = free[owner]
            elif m.group("idx") is not None and owner in gen_lists:
                names = free[gen_lists[owner]]
            else:
                return m.group(0)
            if not 1 <= i <= len(names):
                raise fail(f"{owner} has {len(names)} generators, not {_shown(digits)}", 0,
                           m.group(0))
            return f" {names[i - 1]} "
        rel = _GEN_REF.sub(ref, rel)
        rel = re.sub(rf"(?:One|Identity)\s*\(\s*{_NAME}\s*\)", " 1 ", rel)
        rel = _left_normed(rel)
        if aliases:
            rel = _WORD_NAMES.sub(lambda t: aliases.get(t.group(0), t.group(0)), rel)
        return rel

    for offset, stmt in _split(clean, ";"):
        body = stmt.strip()
        at = offset + (len(stmt) - len(stmt.lstrip()))
        assign = _ASSIGN.match(body)
        name, expr = (assign.group("name"), assign.group("expr").strip()) if assign else \
            (None, body)
        call = _CALL.match(expr)
        fn = call.group("fn") if call else None
        if fn == "FreeGroup" and name:
            free[name] = _free_group_names(call.group("args"), clean, at)
            continue
        if fn == "GeneratorsOfGroup" and name:
            gen_lists[name] = free_of(call.group("args"), at)
            continue
        if fn == "AssignGeneratorVariables" and name is None:
            for g in free[free_of(call.group("args"), at)]:
                aliases[g] = g
            continue
        quotient = _QUOTIENT.match(expr) if fn is None else None
        if quotient:
            var = free_of(quotient.group("var"), at)
            result = (var, words(var, quotient.group("rels"), at))
            if name:
                rel_lists.pop(name, None)
            continue
        ref = _GEN_REF.fullmatch(expr)
        if ref and name:
            owner = ref.group("var")
            i = _number(ref.group("dot") or ref.group("idx"))
            names = free.get(owner) if ref.group("dot") is not None else \
                free.get(gen_lists.get(owner, ""))
            if names is None or not 1 <= i <= len(names):
                raise fail(f"{expr!r} is not a generator of a free group defined above", at,
                           expr)
            aliases[name] = names[i - 1]
            continue
        if name and expr.startswith("[") and len(free) >= 1:
            var = next(reversed(free))
            rel_lists[name] = (var, words(var, expr, at))
            continue
        if fn in _HARMLESS and name is None:
            continue
        raise fail("cannot read this GAP statement (fpgroups reads FreeGroup, generator "
                   "variables, relator lists and F / [...]; nothing is guessed)", at, body)
    if not free:
        raise ParseError("no 'F := FreeGroup(...)' found in the GAP text", clean, 0, "")
    if result is None:
        if rel_lists:
            raise ParseError("relators are defined but no quotient F / rels uses them",
                             clean, 0, "")
        return Presentation(next(reversed(free.values())), ())
    var, relators = result
    return Presentation(free[var], relators)


_LEFT_NORMED = re.compile(r"LeftNormedComm\s*\(\s*\[")


def _left_normed(rel: str) -> str:
    """``LeftNormedComm([u, v, w])`` as the parser's left-normed commutator ``[u, v, w]``."""
    while True:
        m = _LEFT_NORMED.search(rel)
        if m is None:
            return rel
        depth, k = 1, m.end()
        while k < len(rel) and depth:
            depth += {"[": 1, "(": 1, "]": -1, ")": -1}.get(rel[k], 0)
            k += 1
        close = re.match(r"\s*\)", rel[k:])
        if depth or close is None:
            raise ParseError("unclosed LeftNormedComm([ ... ])", rel, m.start(), "LeftNormedComm")
        rel = rel[:m.start()] + "[" + rel[m.end():k - 1] + "]" + rel[k + close.end():]


def _free_group_names(args: str, text: str, offset: int) -> tuple[str, ...]:
    """Read the generator names of ``FreeGroup(args)``.

    The arguments are a count, quoted names, a list of them, or a count and a prefix.
    """
    parts = [t.strip() for _, t in _split(args, ",")]
    if len(parts) == 1 and parts[0].startswith("[") and parts[0].endswith("]"):
        parts = [t.strip() for _, t in _split(parts[0][1:-1], ",")]
    count = _number(parts[0]) if parts and re.fullmatch(r"[0-9]+", parts[0]) else None
    if count is not None and count > MAX_GENERATORS:
        raise ParseError(f"FreeGroup({_shown(parts[0])}) has more than {MAX_GENERATORS} "
                         "generators (MAX_GENERATORS)", text, offset, _shown(parts[0]))
    if len(parts) == 1 and count is not None:
        return tuple(f"f{i + 1}" for i in range(count))
    if len(parts) == 2 and count is not None and re.fullmatch(r'"[^"]*"', parts[1]):
        return tuple(f"{parts[1][1:-1]}{i + 1}" for i in range(count))
    if all(re.fullmatch(r'"[^"]*"', p) for p in parts):
        return tuple(p[1:-1] for p in parts)
    raise ParseError("FreeGroup arguments must be a count, quoted names, or a list of them",
                     text, offset, args[:60])
