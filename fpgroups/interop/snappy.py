r"""Presentations to and from SnapPy's ``fundamental_group()`` (no SnapPy needed).

SnapPy prints a fundamental group as::

    Generators:
       a,b
    Relators:
       aaabABBAb

Generators are single lower-case letters; in relators an upper-case letter is the
inverse of its lower-case generator. :func:`from_snappy` reads that text, or any object
with ``generators()`` and ``relators()`` methods returning such strings (a real
``snappy`` ``FundamentalGroup``); :func:`to_snappy` writes it; :func:`snappy_word` reads
one word in the same letters (SnapPy's ``meridian()``, ``longitude()``,
``peripheral_curves()``).

Examples
--------
>>> import fpgroups as fg
>>> text = "Generators:\n   a,b\nRelators:\n   aaabABBAb\n"
>>> P = from_snappy(text)          # the figure-eight knot complement, SnapPy's m004
>>> print(P)
<a, b | a^3 b a^-1 b^-2 a^-1 b>
>>> fg.alexander_polynomial(P)
t**2 - 3*t + 1
>>> to_snappy(P) == text
True
>>> P.format(snappy_word(P, "aBAb"))
'a b^-1 a^-1 b'
"""

from __future__ import annotations

from typing import Any

from ..errors import ParseError, UnknownGeneratorError
from ..presentation import Presentation
from ..words import Word

__all__ = ["from_snappy", "to_snappy", "snappy_word"]


def from_snappy(group: str | Any, name: str | None = None) -> Presentation:
    """Return the presentation of SnapPy's ``fundamental_group()`` text (or object).

    Parameters
    ----------
    group : str or object
        The printed group (``str(M.fundamental_group())``), or an object with
        ``generators()`` and ``relators()`` methods (SnapPy's ``FundamentalGroup``).
    name : str, optional
        Name of the presentation.

    Returns
    -------
    Presentation

    Raises
    ------
    ParseError
        Missing ``Generators:``/``Relators:`` sections or a generator that is not one
        lower-case letter (the message shows the offending token).
    UnknownGeneratorError
        A relator letter that names no generator (shows its position).
    """
    if isinstance(group, str):
        gens, rels = _sections(group)
    elif callable(getattr(group, "generators", None)) and \
            callable(getattr(group, "relators", None)):
        gens, rels = _strings(group.generators(), "generators"), \
            _strings(group.relators(), "relators")
    else:
        raise ParseError(f"from_snappy needs SnapPy's printed fundamental group or a "
                         f"FundamentalGroup, got {type(group).__name__}", "", 0, "")
    for g in gens:
        if len(g) != 1 or not g.isalpha() or not g.islower():
            raise ParseError("a SnapPy generator must be one lower-case letter", ",".join(gens),
                             ",".join(gens).find(g), g)
    if len(set(gens)) != len(gens):
        dup = next(g for g in gens if gens.count(g) > 1)
        raise ParseError("generator listed twice", ",".join(gens), ",".join(gens).find(dup), dup)
    return Presentation(gens, [_letters(r, gens) for r in rels], name=name)


def to_snappy(P: Presentation) -> str:
    """SnapPy's text for ``P`` (generators must be single lower-case letters).

    Raises
    ------
    ParseError
        If a generator is not one lower-case letter (SnapPy's format cannot write it).
    """
    for g in P.generators:
        if len(g) != 1 or not g.isalpha() or not g.islower():
            raise ParseError("SnapPy's format needs one-letter lower-case generators",
                             ", ".join(P.generators), ", ".join(P.generators).find(g), g)
    rels = ["".join(P.generators[x - 1] if x > 0 else P.generators[-x - 1].upper()
                    for x in r) or "1" for r in P.relators]   # "1": a trivial relator
    return "Generators:\n   " + ",".join(P.generators) + "\nRelators:\n" + \
        "".join(f"   {r}\n" for r in rels)


def snappy_word(P: Presentation, text: str) -> Word:
    """Return a word written in SnapPy's letters (``'aBAb'``) over ``P``'s generators.

    Raises
    ------
    UnknownGeneratorError
        A letter that names no generator of ``P``.
    """
    return _letters(text.strip(), P.generators)


# -- helpers --------------------------------------------------------------------------
def _sections(text: str) -> tuple[list[str], list[str]]:
    lines = [ln.strip() for ln in text.strip().splitlines()]
    try:
        g = next(i for i, ln in enumerate(lines) if ln.lower().startswith("generators:"))
        r = next(i for i, ln in enumerate(lines) if ln.lower().startswith("relators:"))
    except StopIteration:
        missing = "Generators:" if not any(ln.lower().startswith("generators:")
                                           for ln in lines) else "Relators:"
        raise ParseError(f"SnapPy group text needs a {missing!r} section", text,
                         len(text), "") from None
    if r < g:
        raise ParseError("'Generators:' must come before 'Relators:'", text,
                         text.find(lines[r]), lines[r])
    gen_text = " ".join([lines[g][len("generators:"):]] + lines[g + 1:r])
    gens = [t.strip() for t in gen_text.replace(" ", ",").split(",") if t.strip()]
    tail = [lines[r][len("relators:"):]] + lines[r + 1:]
    rels = [t for ln in tail for t in ln.replace(",", " ").split()]
    return gens, rels


def _strings(items: Any, what: str) -> list[str]:
    """Return the names or words a FundamentalGroup-like object gave, each as a string."""
    if isinstance(items, (str, bytes)) or not hasattr(items, "__iter__"):
        raise ParseError(f"the group's {what}() must give a list of strings, got "
                         f"{type(items).__name__} {items!r:.60}", "", 0, "")
    out = list(items)
    for x in out:
        if not isinstance(x, str):
            raise ParseError(f"the group's {what}() must give strings, got "
                             f"{type(x).__name__} {x!r:.60}", "", 0, "")
    return out


def _letters(word: str, gens) -> Word:
    index = {g: i + 1 for i, g in enumerate(gens)}
    out = []
    for pos, ch in enumerate(word):
        if ch in index:
            out.append(index[ch])
        elif ch.isupper() and ch.lower() in index:
            out.append(-index[ch.lower()])
        elif ch == "1" and len(word) == 1:
            continue
        else:
            raise UnknownGeneratorError(ch, tuple(gens), word, pos)
    return Word(out)
