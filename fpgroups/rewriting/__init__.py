"""Rewriting systems: reduction orderings, Knuth-Bendix completion, the ordering search.

- :mod:`~fpgroups.rewriting.orderings`: shortlex, wreath and custom orderings;
- :mod:`~fpgroups.rewriting.completion`: the :class:`KnuthBendix` runner;
- :mod:`~fpgroups.rewriting.system`: :class:`RewritingSystem`, :func:`knuth_bendix`
  and :class:`RewritingSolver`;
- :mod:`~fpgroups.rewriting.ordering_search`: :func:`search_orderings`, many orderings side
  by side within one budget.

References
----------
.. [1] C. C. Sims, *Computation with Finitely Presented Groups*, Cambridge 1994, ch. 2-3.
"""

from .completion import KnuthBendix, reduce_with_trie
from .ordering_search import (Attempt, OrderingRace, OrderingSearch, candidate_orderings,
                              search_orderings, search_with_new_generator)
from .orderings import CustomOrdering, Ordering, ShortLex, Wreath, as_ordering
from .system import ConfluenceCheck, RewritingSolver, RewritingSystem, knuth_bendix

__all__ = ["Ordering", "ShortLex", "Wreath", "CustomOrdering", "as_ordering", "KnuthBendix",
           "reduce_with_trie", "RewritingSystem", "ConfluenceCheck", "knuth_bendix",
           "RewritingSolver", "search_orderings", "search_with_new_generator",
           "candidate_orderings", "OrderingSearch", "OrderingRace", "Attempt"]
