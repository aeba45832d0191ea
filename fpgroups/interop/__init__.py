"""Presentations to and from other tools: GAP, KBMAG, sympy and SnapPy's printed groups.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a^2, [a, b]>")
>>> fg.Presentation.from_gap(P.to_gap()) == P
True
"""

from .gap import from_gap, to_gap
from .kbmag import to_kbmag
from .snappy import from_snappy, snappy_word, to_snappy
from .sympy import from_sympy, to_sympy

__all__ = ["to_gap", "from_gap", "to_kbmag", "to_sympy", "from_sympy", "from_snappy",
           "to_snappy", "snappy_word"]
