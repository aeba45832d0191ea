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
from ..presentation import Presentation
from ..words import Word

__all__ = ['to_gap', 'from_gap']


# -- GAP ---------------------------------------------------------------------------------
def _gap_word(word: Word, var: str = "F") -> str:
    if not word:
        return f"One({var})"
    parts = []
    letters = word.letters
    i, n = 0, len(letters)
    while i < n:
        x = letters[i]
        j = i
        while j < n and letters[j] == x:
            j += 1
        run = (j - i) * (1 if x > 0 else -1)
        parts.append(f"{var}.{abs(x)}" + ("" if run == 1 else f"^{run}"))
        i = j
    return "*".join(parts)


def to_gap(P: Presentation) -> str:
    """GAP code defining the group as ``G``; generators keep their names in ``FreeGroup``.

    Relators refer to ``F.i`` so that no name can clash with a GAP variable or keyword.
    """
    names = ", ".join(f'"{g}"' for g in P.generators)
    rels = ", ".join(_gap_word(r) for r in P.relators)
    return f"F := FreeGroup({names});;\nG := F / [ {rels} ];;" if rels else \
        f"F := FreeGroup({names});;\nG := F / [ ];;"


_FREE_RE = re.compile(r"(?P<var>[A-Za-z_]\w*)\s*:=\s*FreeGroup\s*\((?P<args>[^)]*)\)")


_ASSIGN_RE = re.compile(r"(?P<name>[A-Za-z_]\w*)\s*:=\s*(?P<var>[A-Za-z_]\w*)\.(?P<i>\d+)\s*;")


def _split_top_level(text: str) -> list[str]:
    parts, depth, start = [], 0, 0
    for k, ch in enumerate(text):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(text[start:k])
            start = k + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def from_gap(text: str) -> Presentation:
    """Read a presentation from GAP code.

    The code is ``F := FreeGroup("a", ...);; G := F / [ ... ];;`` (also ``FreeGroup(n)``,
    ``a := F.1;`` assignments, ``Comm(u, v)``, ``One(F)`` and ``u^v``).

    Raises
    ------
    ParseError
        When no ``FreeGroup`` or no ``F / [...]`` quotient is found, or a relator fails.
    """
    m = _FREE_RE.search(text)
    if m is None:
        raise ParseError("no 'F := FreeGroup(...)' found in the GAP text", text, 0, "")
    var, args = m.group("var"), m.group("args").strip()
    if re.fullmatch(r"\d+", args):
        gens = [f"f{i + 1}" for i in range(int(args))]
    else:
        gens = re.findall(r'"([^"]*)"', args)
        if not gens and args:
            raise ParseError("FreeGroup arguments must be a count or quoted names", text,
                             m.start("args"), args)
    q = re.search(re.escape(var) + r"\s*/\s*\[", text[m.end():])
    if q is None:
        return Presentation(gens, ())
    start = m.end() + q.end()
    depth, k = 1, start
    while k < len(text) and depth:
        depth += {"[": 1, "]": -1}.get(text[k], 0)
        k += 1
    if depth:
        raise ParseError("unclosed '[' in the GAP relator list", text, start - 1, "[")
    body = text[start:k - 1]
    aliases = {a.group("name"): gens[int(a.group("i")) - 1] for a in _ASSIGN_RE.finditer(text)
               if a.group("var") == var and 1 <= int(a.group("i")) <= len(gens)}

    def translate(rel: str) -> str:
        rel = re.sub(re.escape(var) + r"\.(\d+)", lambda t: f" {gens[int(t.group(1)) - 1]} "
                     if 1 <= int(t.group(1)) <= len(gens) else t.group(0), rel)
        rel = re.sub(r"One\s*\(\s*" + re.escape(var) + r"\s*\)", " 1 ", rel)
        if aliases:
            rel = re.sub(r"[A-Za-z_]\w*", lambda t: aliases.get(t.group(0), t.group(0)), rel)
        return rel

    relators = [parse_relator_text(translate(r), gens) for r in _split_top_level(body)]
    return Presentation(gens, relators)
