"""Split links (issue 13, item 8, first step): a typed error instead of an IndexError.

The free product of the components' groups is not built yet; until it is, a component
without crossings is refused with IrregularProjectionError saying so.
"""

import numpy as np
import pytest

from topo import knot_catalogue as kc
from topo.errors import IrregularProjectionError
from topo.knots import LinkComplement

_t = np.linspace(0, 2 * np.pi, 30, endpoint=False)
FAR_CIRCLE = np.c_[np.cos(_t) + 20, np.sin(_t), 0 * _t]


def test_trefoil_and_a_far_circle_raise_a_typed_error_naming_the_component():
    with pytest.raises(IrregularProjectionError, match="component 1 has no crossing"):
        LinkComplement.from_polygons(kc.trefoil() + [FAR_CIRCLE])


def test_the_given_projection_is_refused_with_the_reason():
    with pytest.raises(IrregularProjectionError, match="split link"):
        LinkComplement.from_polygons(kc.trefoil() + [FAR_CIRCLE], projection=[0, 0, 1])
