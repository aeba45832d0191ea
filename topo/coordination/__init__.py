"""The coordination space of N point robots on a plane (section 4 of the paper).

- :mod:`topo.coordination.space`: :class:`CoordinationSpace`, its surfaces and path words;
- :mod:`topo.coordination.relators`: the relators derived from the geometry and the
  paper's formulas, cross-checked;
- :mod:`topo.coordination.braids`: :func:`motion_braid` (the braid of a joint motion)
  and the homomorphism to the pure braid group (the braid algebra itself is
  :mod:`fpgroups.braids`);
- :mod:`topo.coordination.keys`: :class:`BraidKeySolver`, class keys of motions from
  their braids (Garside's normal form), extended arc by arc by the planner;
- :mod:`topo.coordination.proofs`: :func:`proven_pure_braid_isomorphism`, the
  isomorphism to P_N with explicit proofs (every check of ``verify`` proven, N = 5 too).
"""

from .space import CoordinationSpace, piece_name
from .relators import derived_presentation, paper_relators
from .braids import braid_images, motion_braid, pure_braid_isomorphism
from .keys import BraidKeySolver, braid_key
from .proofs import proven_pure_braid_isomorphism

__all__ = ["CoordinationSpace", "piece_name", "derived_presentation", "paper_relators",
           "motion_braid", "braid_images", "pure_braid_isomorphism",
           "BraidKeySolver", "braid_key", "proven_pure_braid_isomorphism"]
