"""Presentations with long relators, for the front door's budget tests."""

from __future__ import annotations

import fpgroups as fg


def order_480_with_long_relators(seed=0, length=120):
    """S5 x Z/4 (order 480), each relator lengthened past ``length`` letters by Tietze moves.

    Relator i becomes r_i * u^-1 r_j u (j != i, another current relator, u random), so the
    group never changes; the relators end up between 120 and 240 letters long.
    """
    import random
    base = fg.Presentation.parse("<a, b, c | a^2, b^5, (a b)^4, (a b^-1 a b)^3, c^4, [a, c], "
                                 "[b, c]>")
    rng = random.Random(seed)
    rels = list(base.relators)
    for i in range(len(rels)):
        while len(rels[i]) < length:
            j = rng.choice([k for k in range(len(rels)) if k != i])
            u = fg.Word([rng.choice([1, 2, 3, -1, -2, -3]) for _ in range(rng.randint(3, 8))])
            w = rels[i] * rels[j].conjugate(u)
            if len(w) > len(rels[i]):
                rels[i] = w
    return fg.Presentation(["a", "b", "c"], rels)
