"""fpgroups: finitely presented groups, with proofs.

Words, presentations (parse, print, GAP/KBMAG/sympy/SnapPy interop), Tietze moves with
tracked isomorphisms, invariants, recognition of standard groups, and word-problem solvers
that say how much their answers are worth, behind one front door (:func:`word_problem`).
The layers, lowest first, are listed in ``docs/ARCHITECTURE.md``; every name below is
imported eagerly, so a broken module fails ``import fpgroups`` instead of vanishing.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
>>> w = P.word("a b")
>>> P.format(w * w.inverse())
'1'
"""

from importlib.metadata import PackageNotFoundError as _PackageNotFoundError
from importlib.metadata import version as _version

# Grouped by layer, lowest first (docs/ARCHITECTURE.md); tests/test_layers.py keeps the order.
# 0: errors
from .errors import (BudgetExceededError, FPGroupsError, HomomorphismError,
                     InvalidArgumentError, InvalidOrderingError, InvalidPresentationError,
                     InvalidRuleError, InvalidWordError, MissingExtraError, NotProvenError,
                     ParseError, SolverError, TietzeError, UnknownExampleError,
                     UnknownGeneratorError, UnknownGroupError, UnreadableInputError,
                     VerificationError, WordTooLongError, NestingTooDeepError)
from .errors import BatchError, TaskTimeoutError, UnreachableSchedulerError, WorkerDiedError
from ._runner import Runner
# 1: values
from .words import Word, free_reduce
from .presentation import Presentation
# 1: the lazy symmetrized relators R* (issue 13.10)
from .symmetrized import SymmetrizedRelators
from .proofs import Consequence, Factor
# 2: maps, interop, the catalogue
from .homomorphism import Homomorphism, Isomorphism
from .interop import from_snappy, to_snappy
from . import examples
# 3: Tietze moves, the solver contract
from .tietze import simplify
from .solvers import FreeSolver, IncompleteSolverWarning, IsomorphicSolver, Solver
# 4: invariants, rewriting, Dehn
from .invariants import abelian_invariants, alexander_polynomial, count_homomorphisms
from .rewriting import (KnuthBendix, OrderingRace, RewritingSolver, RewritingSystem,
                        knuth_bendix, search_orderings)
from .dehn import DehnSearch, DehnSolver, check_dehn, small_cancellation
# 4: coset enumeration (Todd-Coxeter), orders, the finite solver (issue 16, parts 1-2)
from .cosets import (CosetCertificate, CosetEnumeration, CosetTable, FiniteSolver,
                     enumerate_cosets, order)
from .errors import EnumerationBudgetError
# 4: subgroups of finite index (issue 16 parts 3-4: low-index search, Reidemeister-Schreier)
from .errors import InvalidPermutationActionError
from .subgroups import (LowIndexSearch, Subgroup, SubgroupPresentation, count_subgroups,
                        low_index_subgroups, subgroup_presentation)
# 5: recognition
from .recognition import Recognition, RecognitionSearch, recognize
# 2 and 5: permutation groups and naming finite groups (issue 16, parts 5-6)
from . import permgroups
from .permgroups import PermutationGroup, StandardGroup
from .errors import GroupTooLargeError, InvalidPermutationError
from .recognition import FiniteRecognition, recognize_finite
# 6: the front door
from .front_door import word_problem
# separation certificates (issue 14.1): answers with evidence (layer 3), quotients (layer 4)
from .solvers import Decision
from .invariants import (QuotientFamily, SeparatingQuotient, Separator, abelianization_map,
                         quotient_family, separate)
# Garside braid solver (issue 14 part 2; layers 2, 3, 5): normal forms, B_n/P_n solver, naming
from .braids import LeftNormalForm, left_normal_form
from .solvers import BraidSolver
from .recognition import recognize_braid_group
# robots keyed by braids (issue 14 part 3; layer 4): explicit proofs by relator substitutions
from .dehn import search_proof
# 6: isomorphic or not, with proof (issue 16 part 7)
from .non_isomorphism import NonIsomorphismCertificate, distinguish
from .finite_isomorphism import finite_isomorphism
from .isomorphism_search import isomorphism

try:
    __version__ = _version("fpgroups")
except _PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0+unknown"

__all__ = [
    # errors
    "FPGroupsError", "ParseError", "UnknownGeneratorError", "InvalidWordError",
    "InvalidPresentationError", "VerificationError", "TietzeError", "HomomorphismError",
    "SolverError", "NotProvenError", "BudgetExceededError", "MissingExtraError",
    "InvalidArgumentError", "InvalidOrderingError", "InvalidRuleError", "UnknownGroupError",
    "UnknownExampleError", "UnreadableInputError", "WordTooLongError", "NestingTooDeepError",
    "BatchError", "TaskTimeoutError", "WorkerDiedError", "UnreachableSchedulerError",
    # values
    "Word", "free_reduce", "Presentation", "Factor", "Consequence",
    "SymmetrizedRelators",  # the lazy R* (issue 13.10)
    # maps, interop, catalogue
    "Homomorphism", "Isomorphism", "from_snappy", "to_snappy", "examples",
    # Tietze, solvers
    "simplify", "Solver", "FreeSolver", "IsomorphicSolver", "IncompleteSolverWarning",
    # invariants, rewriting, Dehn
    "abelian_invariants", "alexander_polynomial", "count_homomorphisms",
    "KnuthBendix", "RewritingSystem", "RewritingSolver", "knuth_bendix", "search_orderings",
    "DehnSolver", "check_dehn", "small_cancellation",
    # recognition, front door
    "recognize", "Recognition", "word_problem",
    # isomorphic or not, with proof (issue 16 part 7)
    "isomorphism", "NonIsomorphismCertificate", "distinguish", "finite_isomorphism",
    # the runners (fpgroups._runner.Runner: run_for, run_until, finished, stopped_by)
    "Runner", "OrderingRace", "DehnSearch", "RecognitionSearch",
    # permutation groups and naming finite groups (issue 16, parts 5-6)
    "permgroups", "PermutationGroup", "StandardGroup", "GroupTooLargeError",
    "InvalidPermutationError", "FiniteRecognition", "recognize_finite",
    # coset enumeration, orders, the finite solver (issue 16, parts 1-2)
    "CosetEnumeration", "CosetTable", "CosetCertificate", "enumerate_cosets",
    "EnumerationBudgetError", "FiniteSolver", "order",
    # subgroups of finite index (issue 16 parts 3-4: low-index search, Reidemeister-Schreier)
    "InvalidPermutationActionError", "LowIndexSearch", "Subgroup", "SubgroupPresentation",
    "count_subgroups", "low_index_subgroups", "subgroup_presentation",
    # separation certificates (issue 14.1)
    "Decision", "SeparatingQuotient", "QuotientFamily", "Separator", "separate",
    "quotient_family", "abelianization_map",
    # Garside braid solver (issue 14 part 2)
    "LeftNormalForm", "left_normal_form", "BraidSolver", "recognize_braid_group",
    # robots keyed by braids (issue 14 part 3)
    "search_proof",
]
