"""Alexander polynomials by Fox calculus.

Examples
--------
>>> import fpgroups as fg
>>> fg.alexander_polynomial(fg.examples.get("trefoil").presentation)
t**2 - t + 1

References
----------
.. [1] R. H. Fox, Free differential calculus II, Ann. of Math. 59 (1954).
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations

from .._runner import budget_exceeded, deadline_after, past, seconds_left
from ..errors import InvalidArgumentError, InvalidPresentationError
from ..presentation import Presentation
from ..tietze.simplification import simplify as _simplify
from .abelian import _require_presentation, abelian_invariants, relation_matrix

__all__ = ['alexander_polynomial']


def _integer_kernel(M: list[list[int]], n: int) -> list[list[int]]:
    """Return a lattice basis of ``{v in Z^n : M v = 0}`` (column operations tracking U)."""
    A = [list(row) for row in M]
    U = [[int(i == j) for j in range(n)] for i in range(n)]  # columns of U: basis vectors
    col = 0
    for row in A:
        # column gcd-elimination on this row among columns col..n-1
        while True:
            nz = [j for j in range(col, n) if row[j]]
            if len(nz) <= 1:
                break
            j0 = min(nz, key=lambda j: abs(row[j]))
            for j in nz:
                if j != j0:
                    q = row[j] // row[j0]
                    for R in A:
                        R[j] -= q * R[j0]
                    for R in U:
                        R[j] -= q * R[j0]
        nz = [j for j in range(col, n) if row[j]]
        if nz:
            j = nz[0]
            for R in A + U:
                R[col], R[j] = R[j], R[col]
            col += 1
    return [[U[i][j] for i in range(n)] for j in range(col, n)]


# -- Alexander polynomial ------------------------------------------------------------------
def alexander_polynomial(P: Presentation, meridians: Sequence[int] | None = None,
                         multivariable: bool = False, simplify: bool = True, *,
                         max_seconds: float | None = None):
    """Return the Alexander polynomial by Fox calculus, normalized.

    The Alexander matrix (Fox derivatives of the relators, pushed to the free
    abelianization) has its ``(n-1)``-minors' gcd as the polynomial; it is normalized to
    lowest degree 0 in each variable and a positive leading coefficient.

    Parameters
    ----------
    P : Presentation
        A group with free abelianization of rank 1 (a knot group), or of rank mu > 1
        when ``meridians`` says which component each generator is a meridian of
        (a Wirtinger-type presentation of a link group).
    meridians : sequence of int, optional
        Component (0-based) of each generator; every generator of component k maps to
        ``t_k`` (``t`` in the one-variable version).
    multivariable : bool
        Variables ``t1..t_mu`` (one per component) instead of ``t``. Without
        ``meridians`` the variables are a basis of the free abelianization chosen by the
        Smith normal form (so defined up to a change of basis).
    simplify : bool
        Simplify ``P`` first (the polynomial is an invariant; fewer minors), after the
        abelianization is checked (a wrong rank is refused before any work).
    max_seconds : float, optional
        Wall-clock budget (the abelianization, the simplification, and the minors, checked
        between minors); when it runs out a :class:`~fpgroups.errors.BudgetExceededError`
        is raised. None (default): no bound.

    Without ``meridians``, the generator t of the abelianization Z is chosen only up
    to sign, so of the normalized ``Delta(t)`` and ``Delta(1/t)`` the one with the
    lexicographically smaller coefficient list (leading first) is returned: ``t - 2``
    for BS(1,2) whatever the presentation (knot polynomials are symmetric anyway).

    Returns
    -------
    sympy expression

    Raises
    ------
    FPGroupsError
        One-variable polynomial asked for a group whose abelianization is not Z without
        ``meridians``.
    BudgetExceededError
        When ``max_seconds`` runs out.

    Examples
    --------
    >>> import fpgroups as fg
    >>> alexander_polynomial(fg.examples.get("figure_eight").presentation)
    t**2 - 3*t + 1
    >>> hopf = fg.Presentation.parse("<x, y | [x, y]>")
    >>> alexander_polynomial(hopf, meridians=[0, 1]), alexander_polynomial(hopf, [0, 1], True)
    (t - 1, 1)
    """
    _require_presentation(P, "alexander_polynomial")
    import sympy

    if meridians is not None and len(meridians) != P.n_generators:
        raise InvalidPresentationError(
            f"{len(meridians)} meridian labels given for {P.n_generators} generators")
    if meridians is not None:
        for k, label in enumerate(meridians):
            if isinstance(label, bool) or not isinstance(label, int) or label < 0:
                raise InvalidArgumentError(f"meridian label {k + 1} must be a component number "
                                           f">= 0, got {label!r}")
    deadline = deadline_after(max_seconds)
    if meridians is None and not multivariable:
        # the free rank of H1 first: a group that is not a knot group is refused at once
        free_rank = abelian_invariants(P, max_seconds=seconds_left(deadline)).count(0)
        if free_rank != 1:
            raise InvalidArgumentError(
                f"the abelianization has free rank {free_rank}, not 1: pass meridians=[...] "
                "(component of each generator) or multivariable=True")
    if simplify and meridians is None:
        P = _simplify(P, max_seconds=seconds_left(deadline))[0]
    n = P.n_generators
    if meridians is not None:
        mu = max(meridians) + 1 if meridians else 0
        images = [[int(meridians[i] == k) for k in range(mu)] for i in range(n)]
    else:
        basis = _integer_kernel(relation_matrix(P), n)
        mu = len(basis)
        if mu != 1 and not multivariable:
            raise InvalidArgumentError(
                f"the abelianization has free rank {mu}, not 1: pass meridians=[...] "
                "(component of each generator) or multivariable=True")
        images = [[v[i] for v in basis] for i in range(n)]
    if multivariable and mu > 1:
        ts = sympy.symbols(f"t1:{mu + 1}")
    else:
        ts = (sympy.Symbol("t"),) * max(mu, 1)
        images = [[sum(v)] for v in images]
        ts = ts[:1]
    rows = [_fox_row(r, images, n) for r in P.relators]
    matrix = []
    for row in rows:  # clear negative powers row by row (units do not change the gcd)
        low = [min((e[k] for poly in row for e in poly), default=0) for k in range(len(ts))]
        matrix.append([sympy.Add(*[c * sympy.Mul(*[t ** (e[k] - low[k])
                                                   for k, t in enumerate(ts)])
                                   for e, c in poly.items()]) for poly in row])
    size = n - 1
    if size == 0:
        return sympy.Integer(1)
    if len(matrix) < size:
        return sympy.Integer(0)
    g = sympy.Integer(0)
    for rs in combinations(range(len(matrix)), size):
        for cs in combinations(range(n), size):
            if past(deadline):
                raise budget_exceeded(f"alexander_polynomial did not finish within "
                                      f"max_seconds={max_seconds}", None,
                                      f"max_seconds={max_seconds}")
            minor = sympy.Matrix([[matrix[i][j] for j in cs] for i in rs]).det(method="berkowitz")
            g = sympy.gcd(g, sympy.expand(minor))
            if g == 1:
                return sympy.Integer(1)
    g = _normalize(g, ts)
    if meridians is None and len(ts) == 1:
        # the generator t of the abelianization Z is defined only up to sign, and
        # Delta(1/t) is as valid as Delta(t) (they agree for knots, not for BS(1,2)):
        # return the one with the smaller coefficient list, so the answer is an invariant
        t = ts[0]
        flipped = _normalize(g.subs(t, 1 / t) * t ** sympy.degree(g, t), ts)
        g = min(g, flipped, key=lambda f: sympy.Poly(f, t).all_coeffs())
    return g


def _fox_row(r, images, n) -> list[dict]:
    """Fox derivatives of ``r`` by each generator, as {exponent vector: coefficient}."""
    mu = len(images[0]) if images else 0
    row: list[dict] = [{} for _ in range(n)]
    pos = [0] * mu
    for x in r:
        g = abs(x) - 1
        if x > 0:
            key = tuple(pos)
            row[g][key] = row[g].get(key, 0) + 1
            pos = [a + b for a, b in zip(pos, images[g], strict=True)]
        else:
            pos = [a - b for a, b in zip(pos, images[g], strict=True)]
            key = tuple(pos)
            row[g][key] = row[g].get(key, 0) - 1
    return [{e: c for e, c in d.items() if c} for d in row]


def _normalize(g, ts):
    import sympy
    g = sympy.expand(g)
    if g == 0:
        return sympy.Integer(0)
    poly = sympy.Poly(g, *ts)
    lows = [min(m[k] for m in poly.monoms()) for k in range(len(ts))]
    g = sympy.expand(g / sympy.Mul(*[t ** lo for t, lo in zip(ts, lows, strict=True)]))
    if sympy.Poly(g, *ts).LC() < 0:
        g = -g
    return g
