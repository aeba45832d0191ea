"""topo: group presentations and path words from geometry.

Planar obstacles, unlinked tori, knot and link complements, and the coordination space
of N robots (see docs/ARCHITECTURE.md). Each space fulfils the :class:`~topo.space.Space` contract:
``.presentation`` (an :class:`fpgroups.Presentation`), ``.obstacles``, ``.word(path)``,
the vectorized ``.segment_words(starts, ends)`` (CSR arrays of letters),
``.free_points`` and ``.free_segments``.

Layout: :mod:`topo.space` (the contract and the shared base), :mod:`topo.errors`,
:mod:`topo.planar`, :mod:`topo.tori`, :mod:`topo.knots` (link and spatial-graph
complements), :mod:`topo.coordination` (N robots), :mod:`topo.knot_catalogue`,
:mod:`topo.interop`.
"""

from .space import Space, SpaceBase
from .planar import PlanarSpace
from .tori import TorusSpace
from .knots import LinkComplement
from .coordination import CoordinationSpace
# robots keyed by braids (issue 14 part 3)
from .coordination import BraidKeySolver, proven_pure_braid_isomorphism

__all__ = ["Space", "SpaceBase", "PlanarSpace", "TorusSpace", "LinkComplement",
           "CoordinationSpace", "BraidKeySolver", "proven_pure_braid_isomorphism"]
