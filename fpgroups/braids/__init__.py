"""Braid groups: Artin's action on the free group, and Garside's normal form.

A braid word on ``n`` strands is a sequence of nonzero integers: ``+k`` is Artin's
generator ``s_k`` (strands k and k+1 cross, 1 <= k < n), ``-k`` its inverse, as in
:func:`fpgroups.examples.braid_group`.

- :mod:`~fpgroups.braids.action`: Artin's faithful action on F_n (:func:`artin_action`,
  :func:`braid_is_trivial`), the strand permutation, the pure braid generators ``A_ij``;
- :mod:`~fpgroups.braids.garside`: the left-greedy (Garside) normal form
  :func:`left_normal_form`, a canonical form that decides the word problem of B_n.

Examples
--------
>>> from fpgroups.braids import braid_is_trivial, left_normal_form
>>> braid_is_trivial([1, 2, 1, -2, -1, -2], 3)
True
>>> left_normal_form([1, 2, 1], 3) == left_normal_form([2, 1, 2], 3)
True
"""

from .action import artin_action, artin_generator_braid, braid_is_trivial, braid_permutation
from .garside import LeftNormalForm, left_normal_form

__all__ = ["artin_action", "braid_is_trivial", "braid_permutation", "artin_generator_braid",
           "LeftNormalForm", "left_normal_form"]
