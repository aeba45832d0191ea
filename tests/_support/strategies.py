"""Hypothesis strategies shared by the tests: thin wrappers of :mod:`fpgroups.testing`.

The kit is the one implementation; these keep the names and signatures the test files
use (``words(n_generators, max_size)``, ``presentations(max_generators, ...)``).
"""

from __future__ import annotations

from hypothesis import strategies as st

from fpgroups import testing as fg_testing
from fpgroups.testing import tietze_chains, trivial_words  # noqa: F401  (re-exported)

names = fg_testing.generator_names


def letters(n_generators: int = 3, max_size: int = 40):
    """Lists of nonzero letters in -n..n (not reduced)."""
    gen = st.integers(1, n_generators)
    return st.lists(st.builds(lambda g, s: g * s, gen, st.sampled_from([1, -1])),
                    max_size=max_size)


def words(n_generators: int = 3, max_size: int = 40):
    """Freely reduced Words on n generators (:func:`fpgroups.testing.words`)."""
    return fg_testing.words(n_generators, max_size)


def presentations(max_generators: int = 4, max_relators: int = 4, max_length: int = 12):
    """Random presentations with multi-letter names (the kit's ``random_presentations``)."""
    return fg_testing.random_presentations(max_generators, max_relators, max_length)
