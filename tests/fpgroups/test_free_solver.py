"""The free-group solver and the solver contract."""

from __future__ import annotations

import pytest
from hypothesis import given

import fpgroups as fg
from fpgroups import FreeSolver, Presentation, SolverError, Word
from _support.strategies import words


def test_front_door_on_free_groups():
    for n in (1, 2, 3):
        s = fg.word_problem(fg.examples.free_group(n))
        assert isinstance(s, FreeSolver)
        assert (s.canonical, s.complete, s.method) == (True, True, "free")
        assert s.certificate


@given(words(3), words(3))
def test_free_solver_decides(u, v):
    s = FreeSolver(fg.examples.free_group(3))
    assert s.normal_form(u) == u
    assert s.equal(u, v) is (u == v)
    assert s.is_identity(u * v * v.inverse() * u.inverse()) is True
    assert s.is_identity(u) is (len(u) == 0)
    assert s.normal_form(s.normal_form(u)) == s.normal_form(u)


def test_free_solver_accepts_text_and_checks_range():
    s = FreeSolver(Presentation.parse("<x, y>"))
    assert s.normal_form("x y y^-1 x") == Word([1, 1])
    assert s.equal("x y", [1, 2]) is True
    with pytest.raises(fg.InvalidWordError):
        s.normal_form([3])
    with pytest.raises(fg.UnknownGeneratorError):
        s.normal_form("z")


def test_free_solver_refuses_relators():
    with pytest.raises(SolverError, match="word_problem"):
        FreeSolver(Presentation.parse("<a | a^2>"))
    P = Presentation.parse("<a, b | a a^-1>")  # a trivial relator: still free
    assert FreeSolver(P).complete is True


def test_front_door_bad_input():
    with pytest.raises(SolverError):
        fg.word_problem("<a | a^2>")
