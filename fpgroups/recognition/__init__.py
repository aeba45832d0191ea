"""Recognize standard groups, with a verified isomorphism to the standard presentation.

:func:`recognize` (in :mod:`fpgroups.recognition.search`) simplifies a presentation and
matches standard forms, with a search over changes of generators; every name it returns
carries an isomorphism whose ``verify()`` passed.
"""

from .braid_groups import match_braid_group, recognize_braid_group
from .result import Recognition
from .search import RecognitionSearch, recognize

__all__ = ["recognize", "Recognition", "RecognitionSearch", "recognize_braid_group",
           "match_braid_group"]
