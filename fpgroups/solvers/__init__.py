"""The word-problem solver contract, and solvers built from others.

Every solver subclasses :class:`Solver` and says what its answers are worth
(``canonical``, ``complete``, ``method``, ``certificate``); the algorithms that implement
it live with their families (:class:`~fpgroups.rewriting.RewritingSolver`,
:class:`~fpgroups.dehn.DehnSolver`). The front door :func:`fpgroups.word_problem` picks
one.
"""

from .base import FreeSolver, IncompleteSolverWarning, IsomorphicSolver, Solver
from .direct_product import DirectProductSolver, direct_product_presentation
from .braid import BraidSolver

__all__ = ["Solver", "FreeSolver", "IsomorphicSolver", "IncompleteSolverWarning",
           "DirectProductSolver", "direct_product_presentation", "BraidSolver"]
