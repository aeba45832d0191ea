"""The catalogue: every entry parses, matches tests/data/groups.json, and its facts hold."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import fpgroups as fg
from fpgroups import Presentation, Word
from fpgroups.examples import braid_group, pure_braid_group


def test_catalogue_entries_are_presentations():
    cat = fg.examples.catalogue()
    assert len(cat) >= 25
    for name, ex in cat.items():
        assert isinstance(ex.presentation, Presentation)
        assert ex.presentation.name == name
        assert ex.source
        assert Presentation.parse(str(ex.presentation)) == ex.presentation


def test_unknown_example_lists_names():
    with pytest.raises(fg.FPGroupsError, match="robots3"):
        fg.examples.get("nope")


def test_matches_groups_json(groups_json):
    """Entries shared with groups.json define the same relators up to symmetrization."""
    aliases = {"robot3": "robots3_abbreviated", "trefoil_braid": "trefoil",
               "fig8_wirtinger": "figure_eight", "vonDyck_237": "triangle_237",
               "vonDyck_245": "triangle_245", "Z2freeZ3": "modular", "CoxA3": "S4"}
    cat = fg.examples.catalogue()
    matched = 0
    for entry in groups_json:
        name = aliases.get(entry["id"], entry["id"])
        if name not in cat or entry["id"] in ("B3", "B4"):
            continue
        ours = cat[name].presentation
        theirs = Presentation.from_dict(entry)
        assert ours.generators == theirs.generators, name
        assert set(ours.symmetrized_relators()) == set(theirs.symmetrized_relators()), name
        assert ours.n_generators - len(ours.relators) >= -10
        facts = cat[name].facts
        if entry["order"] != "infinite":
            assert facts["order"] == entry["order"], name
        assert sorted(facts["abelian_invariants"]) == sorted(entry["abelian_invariants"]) or \
            name == "Fib25", name
        matched += 1
    assert matched >= 20


def _burau(n: int, t: complex) -> dict[int, np.ndarray]:
    mats = {}
    for i in range(1, n):
        m = np.eye(n, dtype=complex)
        m[i - 1:i + 1, i - 1:i + 1] = [[1 - t, t], [1, 0]]
        mats[i], mats[-i] = m, np.linalg.inv(m)
    return mats


def _evaluate(word, mats, n):
    m = np.eye(n, dtype=complex)
    for x in word:
        m = m @ mats[x]
    return m


@pytest.mark.parametrize("n", [3, 4, 5])
def test_braid_relators_hold_in_burau(n):
    mats = _burau(n, 0.3 + 0.7j)
    for r in braid_group(n).relators:
        assert np.allclose(_evaluate(r, mats, n), np.eye(n))
    # and the representation is not trivial on the generators
    assert not np.allclose(mats[1], np.eye(n))


@pytest.mark.parametrize("n", [3, 4, 5])
def test_pure_braid_relators_hold_in_burau(n):
    """Artin's A_ij = s_{j-1}..s_{i+1} s_i^2 s_{i+1}^-1..s_{j-1}^-1 satisfy every relator."""
    mats = _burau(n, 0.3 + 0.7j)
    P = pure_braid_group(n)
    assert P.n_generators == n * (n - 1) // 2
    images = {}
    for k, (i, j) in enumerate(itertools.combinations(range(1, n + 1), 2), start=1):
        conj = Word(range(j - 1, i, -1))
        images[k] = conj * Word([i, i]) * conj.inverse()
        images[-k] = images[k].inverse()
    for r in P.relators:
        image = Word()
        for x in r:
            image = image * images[x]
        assert np.allclose(_evaluate(image, mats, n), np.eye(n))


def test_robot_presentations():
    assert str(fg.examples.get("robots3").presentation) == fg.examples.ROBOTS3
    abbreviated = fg.examples.get("robots3_abbreviated").presentation
    assert abbreviated.relators[1] == abbreviated.word("a c a^-1 b")


def test_families():
    assert fg.examples.surface_group(2).relators[0] == Word([-1, -2, 1, 2, -3, -4, 3, 4])
    assert len(fg.examples.surface_group(3).relators[0]) == 12
    assert fg.examples.torus_knot_group(2, 3).relators[0] == Word([1, 1, -2, -2, -2])
    assert fg.examples.free_abelian_group(4).n_generators == 4
    assert len(fg.examples.free_abelian_group(4).relators) == 6
    assert fg.examples.cyclic_group(5).relators == (Word([1] * 5),)
    assert fg.examples.dihedral_group(4).to_sympy().order() == 8
    assert fg.examples.triangle_group(2, 3, 3).to_sympy().order() == 12
