"""The reference data the tests use, kept in the repository (copied from ``tests/data``).

``groups.json`` and ``finite_groups.json``: presentations with facts from GAP's published
values; ``knots/``: polygonal knots and links with their invariants. See ``README.md``
beside the files for their sources.
"""

from __future__ import annotations

import json
from pathlib import Path

DATA = Path(__file__).resolve().parents[1] / "data"


def load(name: str):
    """The parsed JSON file ``tests/data/<name>``."""
    return json.loads((DATA / name).read_text())
