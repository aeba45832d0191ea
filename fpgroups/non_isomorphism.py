"""Certificates of non-isomorphism: an invariant of the group that differs, recomputable.

Two presentations present different groups when some invariant of the group (not of the
presentation) takes different values on them. :func:`distinguish` computes the invariants
below, cheapest first, and returns a :class:`NonIsomorphismCertificate` for the first one
that differs; the certificate's :meth:`~NonIsomorphismCertificate.verify` recomputes both
values by a *second* method (another algorithm, or the same algorithm on the given
presentation instead of the simplified one), so a forged or mistaken certificate is
refused.

The invariants, in the order tried, each with the second method ``verify`` uses:

- ``abelian invariants``: sympy's invariant factors of the relation matrix;
- ``homomorphisms to G`` for G = S3, D8, Q8, A4, D10, D12, S4, A5 (the numbers of
  homomorphisms and of epimorphisms): brute force over all images of the generators in
  small cases, else the backtrack on the presentation as given (not simplified); the
  ``Alexander polynomial`` (when H1 has free rank 1) comes right after S3: Fox calculus
  on the presentation as given;
- ``order`` (when H1 is finite): Felsch coset enumeration alone (no Knuth-Bendix);
- ``low-index subgroups``: (index, abelian invariants) of every conjugacy class of
  subgroups of index <= :data:`LOW_INDEX`, by Sims' search on the presentation as given.

Examples
--------
>>> import fpgroups as fg
>>> Z2, F2 = fg.examples.get("Z2").presentation, fg.examples.get("F2").presentation
>>> cert = fg.distinguish(Z2, F2)      # both abelianize to Z^2: S3 tells them apart
>>> str(cert)
'homomorphisms to S3: 18 (onto 0) vs 36 (onto 18)'
>>> cert.verify().proven
True
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from itertools import product
from typing import Any

from ._runner import budget_exceeded, deadline_after, past, seconds_left
from .errors import BudgetExceededError, InvalidArgumentError, InvalidPresentationError, \
    VerificationError
from .cosets import order
from .homomorphism import Check, VerificationRecord
from .invariants.abelian import (_prime_powers, abelian_invariants, relation_matrix,
                                 smith_normal_form)
from .invariants.alexander import alexander_polynomial
from .invariants.quotients import count_homomorphisms, permutation_group
from .permgroups.standard import StandardGroup, dihedral_group, quaternion_group
from .presentation import Presentation
from .subgroups.low_index import low_index_subgroups
from .subgroups.reidemeister_schreier import schreier_presentation
from .tietze.simplification import simplify

__all__ = ["NonIsomorphismCertificate", "distinguish", "INVARIANTS", "SMALL_GROUPS",
           "LOW_INDEX"]


@dataclass(frozen=True)
class NonIsomorphismCertificate:
    """A proof that two presentations present non-isomorphic groups.

    Attributes
    ----------
    source, target : Presentation
        The two presentations (P and Q).
    invariant : str
        The invariant that differs: one of :data:`INVARIANTS`' names.
    source_value, target_value
        Its values on P and on Q (tuples, ints and strings: hashable and JSON-friendly):
        the abelian invariants as a tuple, ``(homomorphisms, epimorphisms)`` for the
        counts, the normalized Alexander polynomial as text.
    method : str
        How the values were computed first (``verify`` uses a second method).

    Examples
    --------
    >>> import fpgroups as fg
    >>> S3, Z6 = fg.examples.get("S3").presentation, fg.examples.cyclic_group(6)
    >>> cert = fg.distinguish(S3, Z6)
    >>> cert.invariant, cert.values
    ('abelian invariants', ((2,), (2, 3)))
    >>> cert.verify().proven
    True
    """

    source: Presentation
    target: Presentation
    invariant: str
    source_value: Any
    target_value: Any
    method: str = field(default="", compare=False)

    def __post_init__(self):
        for side in ("source", "target"):
            if not isinstance(getattr(self, side), Presentation):
                raise InvalidPresentationError(
                    f"a NonIsomorphismCertificate's {side} must be an fpgroups.Presentation, "
                    f"got {type(getattr(self, side)).__name__}")

    @property
    def values(self) -> tuple:
        """``(source_value, target_value)``."""
        return self.source_value, self.target_value

    def verify(self, *, max_seconds: float | None = None) -> VerificationRecord:
        """Recompute both values by the second method and check that they differ.

        Parameters
        ----------
        max_seconds : float, optional
            Wall-clock budget for the recomputation (None: no bound).

        Returns
        -------
        VerificationRecord
            Three proven checks: each value recomputed, and the values differ.

        Raises
        ------
        VerificationError
            The invariant is unknown, a recomputed value is not the one claimed, or the
            two values are equal (then nothing is proven).
        BudgetExceededError
            When ``max_seconds`` runs out.
        """
        deadline = deadline_after(max_seconds)
        inv = _BY_NAME.get(self.invariant)
        if inv is None:
            raise VerificationError(f"unknown invariant {self.invariant!r} (known: "
                                    f"{', '.join(_BY_NAME)})", check="invariant")
        checks = []
        for side, P, claimed in (("source", self.source, self.source_value),
                                 ("target", self.target, self.target_value)):
            name = f"{self.invariant} of the {side} is {_format(claimed, self.invariant)}"
            value = inv.recompute(P, seconds_left(deadline))
            method = inv.second_method
            if isinstance(value, _Recomputed):
                value, method = value.value, value.method
            if value != claimed:
                raise VerificationError(f"{name}: refused, {method} gives "
                                        f"{_format(value, self.invariant)}", check=name)
            checks.append(Check(name, "proven", method))
        name = f"the {self.invariant} differ"
        if self.source_value == self.target_value:
            raise VerificationError(f"{name}: refused, both are {_format(self.source_value)}",
                                    check=name)
        checks.append(Check(name, "proven", "comparison"))
        return VerificationRecord(tuple(checks))

    def to_dict(self) -> dict:
        """Return the certificate as JSON-friendly data."""
        return {"isomorphic": False, "invariant": self.invariant,
                "source": str(self.source), "target": str(self.target),
                "source_value": _jsonable(self.source_value),
                "target_value": _jsonable(self.target_value), "method": self.method}

    def __str__(self) -> str:
        return (f"{self.invariant}: {_format(self.source_value, self.invariant)} vs "
                f"{_format(self.target_value, self.invariant)}")


def distinguish(P: Presentation, Q: Presentation, *, max_seconds: float | None = None,
                invariants: tuple[str, ...] | None = None,
                cache: dict | None = None) -> NonIsomorphismCertificate | None:
    """Look for an invariant that tells the groups of ``P`` and ``Q`` apart.

    The invariants of :data:`INVARIANTS` are tried cheapest first; each gets at most a
    third of the time left, and one that runs out of it is skipped (it proves nothing
    either way). The certificate returned has been verified.

    Parameters
    ----------
    P, Q : Presentation
    max_seconds : float, optional
        Wall-clock budget (None: no bound).
    invariants : tuple of str, optional
        Names from :data:`INVARIANTS` to try (default all, in that order).
    cache : dict, optional
        Values already computed, ``{(presentation, invariant name): value}``; filled in.

    Returns
    -------
    NonIsomorphismCertificate or None
        None when every invariant tried agrees (or ran out of time): not a proof of
        isomorphism.

    Examples
    --------
    >>> import fpgroups as fg
    >>> Q8, D8 = fg.examples.get("Q8").presentation, fg.examples.dihedral_group(4)
    >>> str(fg.distinguish(Q8, D8))
    'homomorphisms to D8: 28 (onto 0) vs 36 (onto 8)'
    """
    for side, R in (("P", P), ("Q", Q)):
        if not isinstance(R, Presentation):
            raise InvalidPresentationError(f"distinguish needs fpgroups.Presentation objects, "
                                           f"got {type(R).__name__} for {side}")
    deadline = deadline_after(max_seconds)
    names = tuple(_BY_NAME) if invariants is None else invariants
    for name in names:
        if name not in _BY_NAME:
            raise InvalidArgumentError(f"unknown invariant {name!r} (known: "
                                       f"{', '.join(_BY_NAME)})")
    cache = {} if cache is None else cache
    for name in names:
        inv = _BY_NAME[name]
        if past(deadline):
            return None
        if inv.needs_sympy and not _sympy_affordable(seconds_left(deadline)):
            continue
        share = None if deadline is None else (seconds_left(deadline) or 0.0) / 3
        values = []
        for R in (P, Q):
            if (R, name) not in cache:
                cache[R, name] = _attempt(inv, R, share, cache)
            values.append(cache[R, name])
        if _SKIPPED in values or _UNDEFINED in values:
            continue
        if values[0] != values[1]:
            cert = NonIsomorphismCertificate(P, Q, name, values[0], values[1], inv.method)
            try:
                cert.verify(max_seconds=seconds_left(deadline))
            except BudgetExceededError:
                return None
            return cert
    return None


# -- the invariants ------------------------------------------------------------------------------
_SKIPPED, _UNDEFINED = "skipped (out of time)", "undefined"


@dataclass(frozen=True)
class _Invariant:
    name: str
    method: str
    second_method: str
    compute: Callable[[Presentation, float | None], Any]
    recompute: Callable[[Presentation, float | None], Any]
    applies: Callable[[Presentation, dict], bool] = lambda P, cache: True
    needs_sympy: bool = False


@dataclass(frozen=True)
class _Recomputed:
    """A recomputed value with the method that gave it (when a recount chooses one)."""

    value: Any
    method: str


#: Seconds that importing sympy may take on first use (about 1-2 s on this machine): a
#: computation that needs sympy is skipped when less than this is left and it is not loaded.
SYMPY_IMPORT_SECONDS = 3.0


def _sympy_affordable(seconds: float | None) -> bool:
    return seconds is None or seconds >= SYMPY_IMPORT_SECONDS or "sympy" in sys.modules


def _attempt(inv: _Invariant, R: Presentation, seconds: float | None, cache: dict):
    if not inv.applies(R, cache):
        return _UNDEFINED
    try:
        return inv.compute(R, seconds)
    except BudgetExceededError:
        return _SKIPPED


def _abelian_recount(P: Presentation, max_seconds: float | None) -> _Recomputed:
    """Abelian invariants by sympy, or (sympy unloaded, little time) our Smith form of M^T."""
    if _sympy_affordable(max_seconds):
        return _Recomputed(_abelian_by_sympy(P), "sympy invariant factors")
    M = relation_matrix(P)
    n = P.n_generators
    transposed = [[M[i][j] for i in range(len(M))] for j in range(n)] if M else []
    factors = smith_normal_form(transposed, max_seconds=max_seconds) if transposed else []
    return _Recomputed(_primary(factors, n), "Smith normal form of the transposed matrix")


def _primary(factors, n: int) -> tuple:
    """Invariant factors ``d1 | d2 | ...`` of an ``n``-column matrix as abelian invariants."""
    nonzero = [abs(int(d)) for d in factors if d]
    torsion = [q for d in nonzero for q in _prime_powers(d)]
    return tuple(sorted(torsion)) + (0,) * (n - len(nonzero))


def _abelian_by_sympy(P: Presentation) -> tuple:
    """Abelian invariants from sympy's invariant factors (independent of our Smith form)."""
    from sympy import Matrix, ZZ
    from sympy.matrices.normalforms import invariant_factors

    n = P.n_generators
    rows = [row for row in relation_matrix(P) if any(row)]
    factors = [int(d) for d in invariant_factors(Matrix(rows), domain=ZZ)] if rows and n \
        else []
    return _primary(factors, n)


def _abelian(P: Presentation, max_seconds: float | None) -> tuple:
    return tuple(abelian_invariants(P, max_seconds=max_seconds))


def _alexander(simplify: bool):
    def compute(P: Presentation, max_seconds: float | None) -> str:
        return str(alexander_polynomial(P, simplify=simplify, max_seconds=max_seconds))
    return compute


def _free_rank_one(P: Presentation, cache: dict) -> bool:
    ab = cache.get((P, "abelian invariants"))
    if not isinstance(ab, tuple):
        ab = _abelian(P, None)
    return ab.count(0) == 1


def _generators(G: StandardGroup) -> list[tuple[int, ...]]:
    return [tuple(g) for g in G.group.generators]


#: The small finite groups whose homomorphism counts are invariants tried, cheapest first:
#: name -> what :func:`~fpgroups.invariants.count_homomorphisms` accepts.
SMALL_GROUPS: dict[str, Any] = {
    "S3": "S3", "D8": _generators(dihedral_group(8)), "Q8": _generators(quaternion_group(8)),
    "A4": "A4", "D10": _generators(dihedral_group(10)), "D12": _generators(dihedral_group(12)),
    "S4": "S4", "A5": "A5",
}


def _homs(group: str):
    spec = SMALL_GROUPS[group]

    def compute(P: Presentation, max_seconds: float | None) -> tuple[int, int]:
        c = count_homomorphisms(P, spec, max_seconds=max_seconds)
        return c.homs, c.epis
    return compute


#: Largest number of generator assignments the brute-force recount tries.
BRUTE_FORCE_ASSIGNMENTS = 5_000


def _homs_recount(group: str):
    spec = SMALL_GROUPS[group]

    def recompute(P: Presentation, max_seconds: float | None) -> tuple[int, int]:
        elems = permutation_group(spec)
        if len(elems) ** P.n_generators > BRUTE_FORCE_ASSIGNMENTS:
            c = count_homomorphisms(P, spec, simplify=False, max_seconds=max_seconds)
            return c.homs, c.epis
        return _brute_force_homs(P, elems, deadline_after(max_seconds), max_seconds)
    return recompute


def _brute_force_homs(P: Presentation, elems: list, deadline, max_seconds) -> tuple[int, int]:
    """Every assignment of group elements to the generators, each relator evaluated."""
    degree = len(elems[0])
    identity = tuple(range(degree))
    inverse = {}
    for p in elems:
        q = [0] * degree
        for i, x in enumerate(p):
            q[x] = i
        inverse[p] = tuple(q)
    homs = epis = 0
    orders: dict = {}
    for k, images in enumerate(product(elems, repeat=P.n_generators)):
        if k & 255 == 0 and past(deadline):
            raise budget_exceeded(f"the homomorphism recount did not finish within "
                                  f"max_seconds={max_seconds}", None,
                                  f"max_seconds={max_seconds}")
        ok = True
        for r in P.relators:
            acc = identity
            for x in r:
                g = images[x - 1] if x > 0 else inverse[images[-x - 1]]
                acc = tuple(g[i] for i in acc)
            if acc != identity:
                ok = False
                break
        if ok:
            homs += 1
            key = frozenset(images)
            if key not in orders:
                orders[key] = len(permutation_group(list(key)))
            if orders[key] == len(elems):
                epis += 1
    return homs, epis


#: Largest index of the subgroups whose abelian invariants are compared.
LOW_INDEX = 4


def _low_index(simplify_first: bool):
    def compute(P: Presentation, max_seconds: float | None) -> tuple:
        deadline = deadline_after(max_seconds)
        if simplify_first:
            share = None if max_seconds is None else max_seconds / 5
            P = simplify(P, max_seconds=share)[0]
        classes = []
        for H in low_index_subgroups(P, LOW_INDEX, max_seconds=seconds_left(deadline)):
            if past(deadline):
                raise budget_exceeded(f"the low-index invariant did not finish within "
                                      f"max_seconds={max_seconds}", None,
                                      f"max_seconds={max_seconds}")
            sub = schreier_presentation(P, H.permutations)[0]
            classes.append((H.index, tuple(abelian_invariants(
                sub, max_seconds=seconds_left(deadline)))))
        return tuple(sorted(classes))
    return compute


_LIST: list[_Invariant] = [
    _Invariant("abelian invariants", "Smith normal form (fpgroups.abelian_invariants)",
               "sympy invariant factors", _abelian, _abelian_recount),
]
_LIST += [_Invariant(f"homomorphisms to {g}", "backtrack on the simplified presentation "
                     "(fpgroups.count_homomorphisms)", "brute force or backtrack on the "
                     "presentation as given", _homs(g), _homs_recount(g)) for g in SMALL_GROUPS]
_LIST.insert(2, _Invariant("Alexander polynomial", "Fox calculus on the simplified presentation",
                           "Fox calculus on the presentation as given", _alexander(True),
                           _alexander(False), _free_rank_one, needs_sympy=True))

def _order(knuth_bendix: bool, strategy: str):
    def compute(P: Presentation, max_seconds: float | None):
        n = order(P, max_seconds=max_seconds, knuth_bendix=knuth_bendix, strategy=strategy)
        return n if isinstance(n, int) else "infinite"
    return compute


def _finite_abelianization(P: Presentation, cache: dict) -> bool:
    # with H1 infinite both groups are infinite (their abelian invariants agree by now)
    ab = cache.get((P, "abelian invariants"))
    if not isinstance(ab, tuple):
        ab = _abelian(P, None)
    return 0 not in ab


_LIST.append(_Invariant(
    "order", "coset enumeration beside Knuth-Bendix (fpgroups.order)",
    "Felsch coset enumeration alone", _order(True, "auto"), _order(False, "felsch"),
    _finite_abelianization))
_LIST.append(_Invariant(
    f"low-index subgroups (index <= {LOW_INDEX}, with abelian invariants)",
    "Sims' low-index search on the simplified presentation, Reidemeister-Schreier",
    "the same search on the presentation as given", _low_index(True), _low_index(False)))

_BY_NAME: dict[str, _Invariant] = {inv.name: inv for inv in _LIST}

#: The invariants :func:`distinguish` tries, in order (cheapest first).
INVARIANTS: tuple[str, ...] = tuple(_BY_NAME)


def _format(value, invariant: str = "") -> str:
    if invariant.startswith("homomorphisms to") and isinstance(value, tuple) and len(value) == 2:
        return f"{value[0]} (onto {value[1]})"
    return str(value)


def _jsonable(value):
    if isinstance(value, tuple):
        return [_jsonable(v) for v in value]
    return value
