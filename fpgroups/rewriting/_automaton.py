"""The Aho-Corasick automaton of a rewriting system's left sides (one look-up per letter)."""

from __future__ import annotations


def _build_automaton(table: dict[str, str], m: int):
    """Aho-Corasick automaton of the left sides.

    Returns ``(goto, lengths, rhss, conv)``: states are premultiplied by ``m`` so that
    ``goto[state + letter]`` is the next state, or ``~r`` when left side ``r`` ends here;
    ``rhss[r]`` is rule r's right side reversed (as internal letters); ``conv`` maps a signed
    letter ``x`` to its internal index at ``conv[x]`` (negative indices wrap around).
    """
    children: list[list[int]] = [[-1] * m]
    match: list[int] = [-1]
    lhs_list, lengths, rhss = [], [], []
    for r, (lhs, rhs) in enumerate(table.items()):
        s = 0
        for c in lhs:
            k = ord(c)
            t = children[s][k]
            if t < 0:
                t = len(children)
                children.append([-1] * m)
                match.append(-1)
                children[s][k] = t
            s = t
        match[s] = r
        lhs_list.append(lhs)
        lengths.append(len(lhs))
        rhss.append([ord(c) for c in reversed(rhs)])
    n_states = len(children)
    goto = [0] * (n_states * m)
    fail = [0] * n_states
    order = []
    for k in range(m):
        t = children[0][k]
        if t >= 0:
            fail[t] = 0
            order.append(t)
    i = 0
    while i < len(order):
        s = order[i]
        i += 1
        for k in range(m):
            t = children[s][k]
            if t >= 0:
                f = fail[s]
                while f and children[f][k] < 0:
                    f = fail[f]
                cand = children[f][k]
                fail[t] = cand if cand >= 0 and cand != t else 0
                if match[t] < 0 and match[fail[t]] >= 0:
                    match[t] = match[fail[t]]  # a left side ends here as a suffix
                order.append(t)
    # transitions in BFS order, so a state's failure row is complete before it is used
    for s in [0] + order:
        for k in range(m):
            t = children[s][k]
            if t < 0:
                t = goto[fail[s] * m + k] // m if s else 0
            goto[s * m + k] = t * m
    for s in range(n_states):
        for k in range(m):
            t = goto[s * m + k] // m
            if match[t] >= 0:
                goto[s * m + k] = ~match[t]
    n_gen = m // 2
    conv = [0] * (2 * n_gen + 1)
    for x in range(1, n_gen + 1):
        conv[x] = 2 * x - 2
        conv[-x] = 2 * x - 1
    return goto, lengths, rhss, conv
