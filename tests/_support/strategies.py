"""Hypothesis strategies shared by the tests."""

from __future__ import annotations

from hypothesis import strategies as st

from fpgroups import Presentation, Word


def letters(n_generators: int = 3, max_size: int = 40):
    """Lists of nonzero letters in -n..n (not reduced)."""
    gen = st.integers(1, n_generators)
    return st.lists(st.builds(lambda g, s: g * s, gen, st.sampled_from([1, -1])),
                    max_size=max_size)


def words(n_generators: int = 3, max_size: int = 40):
    """Freely reduced Words on n generators."""
    return letters(n_generators, max_size).map(Word)


_first = "abcdefghijklmnopqrstuvwxyz"
names = st.builds(lambda head, tail, sign: head + tail + sign,
                  st.sampled_from(list(_first + "_")),
                  st.text(alphabet=_first + "0123456789_", max_size=4),
                  st.sampled_from(["", "", "", "+", "-"]))


@st.composite
def presentations(draw, max_generators: int = 4, max_relators: int = 4, max_length: int = 12):
    """Random presentations with multi-letter (and +/- suffixed) generator names."""
    gens = draw(st.lists(names, min_size=1, max_size=max_generators, unique=True))
    rels = draw(st.lists(words(len(gens), max_length), max_size=max_relators))
    return Presentation(gens, rels)
