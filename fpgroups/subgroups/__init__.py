"""Subgroups of finite index: Sims' low-index search and Reidemeister-Schreier.

:func:`low_index_subgroups` lists the conjugacy classes of subgroups of index <= n (each a
:class:`Subgroup`: its coset action, Schreier generators and ``verify()``);
:func:`count_subgroups` counts them by index. :func:`subgroup_presentation` presents a
subgroup of finite index from its coset action, with the inclusion homomorphism.

Examples
--------
>>> import fpgroups as fg
>>> T = fg.examples.get("trefoil").presentation
>>> fg.count_subgroups(T, 6)
{1: 1, 2: 1, 3: 2, 4: 3, 5: 2, 6: 8}
"""

from .low_index import (LowIndexSearch, Subgroup, check_permutation_action, count_subgroups,
                        low_index_subgroups)
from .reidemeister_schreier import (SubgroupPresentation, schreier_presentation,
                                    subgroup_presentation)

__all__ = ["LowIndexSearch", "Subgroup", "low_index_subgroups", "count_subgroups",
           "check_permutation_action", "SubgroupPresentation", "subgroup_presentation",
           "schreier_presentation"]
