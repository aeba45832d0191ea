"""Recognize standard groups, with a verified isomorphism to the standard presentation.

:func:`recognize` (in :mod:`fpgroups.recognition.search`) simplifies a presentation and
matches standard forms, with a search over changes of generators; every name it returns
carries an isomorphism whose ``verify()`` passed. Finite groups are named by
:func:`recognize_finite` (in :mod:`fpgroups.recognition.finite`) from their regular
representation, which ``recognize`` tries first when H1 is finite.
"""

from .braid_groups import match_braid_group, recognize_braid_group
from .finite import FiniteRecognition, recognize_finite, standard_candidates
from .result import Recognition
from .search import RecognitionSearch, recognize

__all__ = ["recognize", "Recognition", "RecognitionSearch", "recognize_finite",
           "FiniteRecognition", "standard_candidates", "recognize_braid_group",
           "match_braid_group"]
