"""The finite solver: the word problem of a finite group from its regular representation.

When the enumeration of the cosets of the trivial subgroup finishes, its table is G acting
on itself (the regular representation): the coset of a word *is* its element. Tracing a
word through the table decides the word problem in time linear in its length, and the
shortlex-least word of the coset (letters ``a A b B ...``, the table's transversal) is a
canonical normal form.

Examples
--------
>>> import fpgroups as fg
>>> s = FiniteSolver.build(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^5>"))
>>> s.method, s.canonical, s.complete, s.size()
('coset-enumeration', True, True, 60)
>>> s.normal_form("(a b)^4"), s.equal("(a b)^4", "b^-1 a"), s.is_identity("a b")
(Word([-2, 1]), True, False)
"""

from __future__ import annotations

from typing import Any

from ..errors import SolverError
from ..presentation import Presentation
from ..solvers import Solver
from ..words import Word
from .enumeration import enumerate_cosets
from .table import CosetTable

__all__ = ["FiniteSolver"]


class FiniteSolver(Solver):
    """Canonical, complete word problem of a finite group from its verified regular table.

    Parameters
    ----------
    table : CosetTable
        The enumerated table of the cosets of the trivial subgroup (``table.enumerated``),
        or a table built by hand whose upper bound :meth:`CosetTable.prove_upper_bound`
        proves; any other table proves only a lower bound on the index and is refused.

    Attributes
    ----------
    table : CosetTable
        The certificate: complete, re-checked by separate code, from the enumeration.
    """

    canonical = True
    complete = True
    method = "coset-enumeration"

    def __init__(self, table: CosetTable):
        if not isinstance(table, CosetTable):
            raise SolverError(f"FiniteSolver needs a CosetTable, got {type(table).__name__}")
        if any(len(w) for w in table.subgroup):
            raise SolverError("FiniteSolver needs the table of the trivial subgroup (the regular "
                              f"representation), got the cosets of {len(table.subgroup)} "
                              "subgroup generators")
        if not table.enumerated and table.prove_upper_bound() is not True:
            raise SolverError("FiniteSolver needs a table from enumerate_cosets, or one whose "
                              "upper bound CosetTable.prove_upper_bound() proves: this table "
                              "proves only that the index is at least its size")
        super().__init__(table.presentation)   # the table was verified when it was built
        self.table = table

    @classmethod
    def build(cls, P: Presentation, *, max_seconds: float | None = None,
              max_cosets: int | None = None, strategy: str = "auto") -> FiniteSolver:
        """Enumerate the elements of P and return the solver (EnumerationBudgetError if stopped)."""
        return cls(enumerate_cosets(P, (), strategy=strategy, max_cosets=max_cosets,
                                    max_seconds=max_seconds))

    def size(self) -> int:
        """Return the order of the group (the number of cosets of the trivial subgroup)."""
        return self.table.index

    def element(self, w: Any) -> int:
        """Return the element of a word as its coset number (0 is the identity)."""
        return self.table.coset_of(w)

    @property
    def certificate(self) -> dict:
        """The verified table and its certificate (index, checks, enumeration record)."""
        return {"theorem": "a complete coset table of the trivial subgroup from Todd-Coxeter "
                           "is the regular representation (Sims, ch. 5)",
                "order": self.table.index, "table": self.table,
                "certificate": self.table.certificate}

    def _reduce(self, word: Word) -> Word:
        return self.table.transversal()[self.table.coset_of(word)]   # cached by the table
