"""libsemigroups (the bench extra) as a baseline: our presentations as its monoid presentations."""

from __future__ import annotations


def monoid_presentation(ls, P):
    """Return ``P`` as a libsemigroups ``Presentation``: letters ``a A b B ...`` as ``0 1 2 3 ...``.

    The inverse rules make it a group presentation; each relator is a rule ``r = 1``.
    """
    from libsemigroups_pybind11 import presentation as lp
    n = P.n_generators
    p = ls.Presentation(list(range(2 * n)))
    p.contains_empty_word(True)
    lp.add_inverse_rules(p, [k ^ 1 for k in range(2 * n)])
    for r in P.relators:
        lp.add_rule(p, [2 * x - 2 if x > 0 else -2 * x - 1 for x in r], [])
    return p
