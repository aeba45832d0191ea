"""Bad input to the algorithm modules raises a typed error naming the value, never a bare
builtin exception from deep inside (found in the review of the algorithm modules)."""

from __future__ import annotations

import pytest

import fpgroups as fg


# -- bad input: typed errors naming the value, never a bare traceback -----------------------
def _bad_input_calls():
    from fpgroups import tietze
    P = fg.Presentation.parse("<a, b | a b a^-1 b^-1>")
    Q = fg.Presentation.parse("<x | x^2>")
    idP = fg.Homomorphism(P, P, ["a", "b"])
    return {
        "images not a sequence": (lambda: fg.Homomorphism(P, P, 5), fg.HomomorphismError),
        "image is a dict": (lambda: fg.Homomorphism(P, P, [{}, "a"]), fg.HomomorphismError),
        "apply to None": (lambda: idP(None), fg.InvalidWordError),
        "compose with non-map": (lambda: idP.then(5), fg.HomomorphismError),
        "too few proofs": (lambda: idP.check_well_defined([]), fg.HomomorphismError),
        "proof of wrong type": (lambda: idP.check_well_defined([5]), fg.HomomorphismError),
        "isomorphism of non-maps": (lambda: fg.Isomorphism(5, 6), fg.HomomorphismError),
        "isomorphism bad proofs": (lambda: fg.Isomorphism(idP, idP, proofs=((), (), (), ())),
                                   fg.HomomorphismError),
        "add_relator proof type": (lambda: tietze.add_relator(P, "a b", proof=5),
                                   fg.TietzeError),
        "remove_relator str index": (lambda: tietze.remove_relator(P, "0"), fg.TietzeError),
        "remove_relator proof type": (lambda: tietze.remove_relator(P, 0, proof="x"),
                                      fg.TietzeError),
        "replace_relator float index": (lambda: tietze.replace_relator(P, 0.0, "a"),
                                        fg.TietzeError),
        "eliminate None": (lambda: tietze.eliminate_generator(P, None), fg.TietzeError),
        "eliminate float": (lambda: tietze.eliminate_generator(P, 1.5), fg.TietzeError),
        "eliminate str relator": (lambda: tietze.eliminate_generator(P, "a", relator="0"),
                                  fg.TietzeError),
        "relabel too few names": (lambda: tietze.relabel(P, names=["x"]), fg.TietzeError),
        "move on non-presentation": (lambda: tietze.add_generator("<a>", "b", "a"),
                                     fg.TietzeError),
        "simplify non-presentation": (lambda: fg.simplify("<a | a>"), fg.TietzeError),
        "simplify max_rounds": (lambda: fg.simplify(P, max_rounds="x"), fg.TietzeError),
        "abelian_invariants text": (lambda: fg.abelian_invariants("<a>"),
                                    fg.InvalidPresentationError),
        "alexander non-presentation": (lambda: fg.alexander_polynomial(5),
                                       fg.InvalidPresentationError),
        "count non-presentation": (lambda: fg.count_homomorphisms(5, "S3"),
                                   fg.InvalidPresentationError),
        "count S99": (lambda: fg.count_homomorphisms(P, "S99"), fg.UnknownGroupError),
        "count group int": (lambda: fg.count_homomorphisms(P, 5), fg.UnknownGroupError),
        "count non-permutation": (lambda: fg.count_homomorphisms(Q, [(0, 0, 1)]),
                                  fg.UnknownGroupError),
        "count mixed degrees": (lambda: fg.count_homomorphisms(Q, [(1, 0), (0, 2, 1)]),
                                fg.UnknownGroupError),
        "alexander rank 2 without meridians": (
            lambda: fg.alexander_polynomial(fg.Presentation.parse("<a, b>")),
            fg.InvalidArgumentError),
        "unknown example": (lambda: fg.examples.get("no such group"), fg.UnknownExampleError),
        "rule not a pair": (lambda: fg.RewritingSystem(Q, [((1,),)]), fg.InvalidRuleError),
        "rule letter out of range": (lambda: fg.RewritingSystem(Q, [((7,), ())]),
                                     fg.InvalidRuleError),
        "rule empty left side": (lambda: fg.RewritingSystem(Q, [((), (1,))]),
                                 fg.InvalidRuleError),
        "ordering unknown": (lambda: fg.knuth_bendix(P, ordering="nonsense"),
                             fg.InvalidOrderingError),
        "recognize text": (lambda: fg.recognize("<a>"), fg.InvalidPresentationError),
        "word_problem budget text": (lambda: fg.word_problem(P, budget="x"), fg.SolverError),
        "word_problem budget negative": (lambda: fg.word_problem(P, budget=-1),
                                         fg.SolverError),
        "check_dehn max_length text": (lambda: fg.check_dehn(P, max_length="5"),
                                       fg.SolverError),
        "knuth_bendix ordering int": (lambda: fg.knuth_bendix(P, ordering=5),
                                      fg.InvalidOrderingError),
        "knuth_bendix max_rules text": (lambda: fg.knuth_bendix(P, max_rules="x"),
                                        fg.FPGroupsError),
        "knuth_bendix max_seconds text": (lambda: fg.knuth_bendix(P, max_seconds="x"),
                                          fg.FPGroupsError),
    }


@pytest.mark.parametrize("case", sorted(_bad_input_calls()))
def test_bad_input_raises_a_typed_error(case):
    call, error = _bad_input_calls()[case]
    with pytest.raises(error):
        call()


def test_every_leaf_is_an_fpgroups_error_and_a_builtin_kind():
    """Callers can catch the root, or the builtin kind their code already handles."""
    for leaf, kind in [(fg.InvalidArgumentError, ValueError), (fg.InvalidOrderingError, ValueError),
                       (fg.InvalidRuleError, ValueError), (fg.UnknownGroupError, ValueError),
                       (fg.UnknownExampleError, LookupError),
                       (fg.UnreadableInputError, ValueError)]:
        assert issubclass(leaf, fg.FPGroupsError) and issubclass(leaf, kind)


def test_cli_reads_a_missing_file_as_a_typed_error():
    from fpgroups.cli import load_presentation
    with pytest.raises(fg.UnreadableInputError, match="cannot read"):
        load_presentation("@/no/such/file.txt")


def test_budget_exceeded_error_carries_the_partial_result_and_pickles():
    import pickle
    P = fg.examples.get("B4").presentation
    with pytest.raises(fg.BudgetExceededError) as info:
        fg.knuth_bendix(P, max_seconds=0.05, on_budget="raise")
    err = info.value
    assert isinstance(err.partial, fg.RewritingSystem) and not err.partial.confluent
    assert "max_seconds" in err.budget
    back = pickle.loads(pickle.dumps(fg.BudgetExceededError("out", partial=[1], budget="b")))
    assert (str(back), back.partial, back.budget) == ("out", [1], "b")


# -- every error class of the three error modules survives pickling (issue 13, item 15) ----
def _error_classes():
    import inspect

    import planning.errors
    import topo.errors
    from fpgroups import errors
    for module in (errors, topo.errors, planning.errors):
        for _name, cls in sorted(vars(module).items()):
            if inspect.isclass(cls) and issubclass(cls, BaseException) \
                    and cls.__module__ == module.__name__:
                yield cls


#: sample values for constructor parameters, by name; any other parameter gets a string
_SAMPLES = {"position": 3, "segment": 2, "obstacle": (1, 3), "index": 4, "letter": 9,
            "generators": ("a", "b"), "known": ("trefoil",), "direction": [0.0, 0.0, 1.0],
            "partial": [1, 2], "length": 10 ** 8, "value": {"k": -1}, "text": "<a | a c>",
            "token": "c"}


def _sample(cls):
    import inspect
    params = [p for p in list(inspect.signature(cls.__init__).parameters.values())[1:]
              if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if not params:  # (*args, **kwargs): a plain message
        return cls(f"{cls.__name__} happened")
    return cls(*[_SAMPLES.get(p.name, f"<{p.name}>") for p in params])


def _same(a, b) -> bool:
    import numpy as np
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return isinstance(b, np.ndarray) and np.array_equal(a, b)
    return type(a) is type(b) and a == b


@pytest.mark.parametrize("cls", list(_error_classes()), ids=lambda c: c.__name__)
def test_every_error_class_survives_pickling(cls):
    """Process pools and Dask send exceptions back by pickle: message and attributes stay."""
    import pickle
    err = _sample(cls)
    back = pickle.loads(pickle.dumps(err))
    assert type(back) is cls
    assert str(back) == str(err)
    assert back.args == err.args
    assert sorted(vars(back)) == sorted(vars(err))
    for name, value in vars(err).items():
        assert _same(getattr(back, name), value), name


def test_the_walk_finds_every_class():
    names = {c.__name__ for c in _error_classes()}
    assert {"ParseError", "UnknownGeneratorError", "MissingExtraError", "IrregularProjectionError",
            "ObstacleCollisionError", "RobotCollisionError", "UnreachableError"} <= names
    assert len(names) >= 35
