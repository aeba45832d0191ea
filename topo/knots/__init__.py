"""Knot, link and spatial-graph complements (section 3 of the paper).

- :mod:`topo.knots.complement`: :class:`LinkComplement`, the space (Dehn presentation,
  path words, free space);
- :mod:`topo.knots.crossings`: projections, segment tables and crossings;
- :mod:`topo.knots.diagram`: the planar map of a link diagram and point location;
- :mod:`topo.knots.spatial_graphs`: the planar map of a projected spatial graph;
- :mod:`topo.knots._faces`: the face tracing both planar maps share;
- :mod:`topo.knots.tubes`: distances to the curves (is a point or segment free?);
- :mod:`topo.knots.words3d`: vectorized words of straight segments;
- :mod:`topo.knots.wirtinger`: the Wirtinger presentation and the proven isomorphism.
"""

from .complement import LinkComplement
from .diagram import Diagram
from .spatial_graphs import GraphDiagram
from .wirtinger import dehn_to_wirtinger, wirtinger_presentation

__all__ = ["LinkComplement", "Diagram", "GraphDiagram", "wirtinger_presentation",
           "dehn_to_wirtinger"]
