"""Tietze transformations with tracked isomorphisms, and simplification by them.

- :mod:`~fpgroups.tietze.moves`: the four elementary moves (and relabelling), each
  returning the new presentation with an :class:`~fpgroups.Isomorphism` that carries the
  proofs of its inverse;
- :mod:`~fpgroups.tietze.simplification`: :func:`simplify`, a greedy sequence of moves.

References
----------
.. [1] R. C. Lyndon and P. E. Schupp, *Combinatorial Group Theory*, Springer 1977, ch. II.2.
"""

from .moves import (
                    add_generator,
                    add_relator,
                    eliminate_generator,
                    relabel,
                    remove_relator,
                    replace_relator,
)
from .simplification import clean, shorten, simplify

__all__ = ["add_relator", "remove_relator", "add_generator", "eliminate_generator",
           "replace_relator", "relabel", "simplify", "clean", "shorten"]
