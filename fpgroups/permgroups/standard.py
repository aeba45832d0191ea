"""Standard finite groups: a name, a standard presentation and a faithful permutation group.

Each :class:`StandardGroup` pairs a presentation with permutations of its generators, in
order: ``group.generators[k]`` is the image of ``presentation.generators[k]``. The
permutations satisfy the relators (checked on construction), so the map from the presented
group onto the permutation group is a homomorphism; the presentations are the classical
ones of the references, whose groups have exactly the order of the permutation group (the
tests re-prove each order with a complete rewriting system).

Names follow GAP's conventions: ``'D10'`` is the dihedral group of **order** 10
(``DihedralGroup(10)``), ``'Q8'`` and ``'Q12'`` the generalized quaternion (dicyclic) groups
of order 4m, ``'Z/n'`` cyclic, ``'S4'``, ``'A5'``, ``'PSL(2,7)'``, and direct products are
joined by ``' x '``.

References
----------
H. S. M. Coxeter and W. O. J. Moser, *Generators and Relations for Discrete Groups*,
Springer 1980, sections 6.2 (S_n), 6.3 (A_n, Carmichael's presentation) and 7.5 (PSL(2,p));
J. G. Sunday, *Presentations of the groups SL(2,m) and PSL(2,m)*, Canad. J. Math. 24 (1972)
(the relator ``(x^4 y x^((p+1)/2) y)^2``).

Examples
--------
>>> G = symmetric_group(4)
>>> G.name, G.order, str(G.presentation)  # doctest: +NORMALIZE_WHITESPACE
('S4', 24, '<s1, s2, s3 | s1^2, s2^2, s3^2, s1 s2 s1 s2 s1 s2, s2 s3 s2 s3 s2 s3, s1 s3 s1 s3>')
>>> psl2(7).order, dihedral_group(10).name, quaternion_group(8).group.order()
(168, 'D10', 8)
>>> direct_product(cyclic_group(2), symmetric_group(3)).name
'Z/2 x S3'
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import InvalidArgumentError, UnknownGroupError
from ..examples import cyclic_group as _cyclic_presentation
from ..examples import dihedral_group as _dihedral_presentation
from ..presentation import Presentation
from ..words import Word
from .group import PermutationGroup
from .permutation import Permutation, apply_word, from_cycles

__all__ = ["StandardGroup", "cyclic_group", "dihedral_group", "quaternion_group",
           "symmetric_group", "alternating_group", "psl2", "direct_product", "abelian_group",
           "trivial_group", "MAX_SYMMETRIC_DEGREE", "PSL2_PRIMES"]

#: S_n and A_n are built for n up to this degree (the issue's n <= 7).
MAX_SYMMETRIC_DEGREE = 7
#: The primes p for which PSL(2, p) is offered by default (p = 2, 3, 5 are S3, A4, A5).
PSL2_PRIMES = (7, 11, 13)


@dataclass(frozen=True)
class StandardGroup:
    """A named finite group: its standard presentation and a faithful permutation group.

    Attributes
    ----------
    name : str
    presentation : Presentation
        The standard presentation; its generators map, in order, to ``group.generators``.
    group : PermutationGroup
    order : int
        The order of ``group`` (and of the presented group: see the module's references).
    factors : tuple of StandardGroup
        For a direct product, its factors (empty otherwise).
    """

    name: str
    presentation: Presentation
    group: PermutationGroup
    order: int = field(init=False)
    factors: tuple[StandardGroup, ...] = ()

    def __post_init__(self):
        gens = self.group.generators
        if len(gens) != self.presentation.n_generators:
            raise InvalidArgumentError(f"{self.name}: {len(gens)} permutations for "
                                       f"{self.presentation.n_generators} generators")
        one = self.group.identity
        for r in self.presentation.relators:
            if apply_word(gens, r, self.group.degree) != one:
                raise InvalidArgumentError(f"{self.name}: the relator "
                                           f"{self.presentation.format(r)} fails on the "
                                           "permutations")
        object.__setattr__(self, "order", self.group.order())


def _make(name: str, P: Presentation, perms: list[Permutation], degree: int,
          factors: tuple = ()) -> StandardGroup:
    return StandardGroup(name, Presentation(P.generators, P.relators, name=name),
                         PermutationGroup(perms, degree), factors)


def _positive(n: object, what: str, low: int = 1) -> int:
    if isinstance(n, bool) or not isinstance(n, int) or n < low:
        raise InvalidArgumentError(f"{what} must be an int >= {low}, got {n!r}")
    return n


def trivial_group() -> StandardGroup:
    """Return the trivial group ``'1'``: ``<>`` acting on one point."""
    return _make("1", Presentation([]), [], 1)


def cyclic_group(n: int) -> StandardGroup:
    """Return Z/n: ``<a | a^n>``, a acting as disjoint cycles of its prime-power orders.

    The degree is the sum of the prime powers of n (Z/5040 acts on 37 points, not 5040).

    Examples
    --------
    >>> cyclic_group(5).group.generators
    ((1, 2, 3, 4, 0),)
    >>> cyclic_group(6).group.generators, cyclic_group(6).order
    (((1, 0, 3, 4, 2),), 6)
    """
    n = _positive(n, "the order of a cyclic group")
    if n == 1:
        return trivial_group()
    lengths = _prime_powers(n)
    degree = sum(lengths)
    perm = [0] * degree
    start = 0
    for k in lengths:
        for i in range(k):
            perm[start + i] = start + (i + 1) % k
        start += k
    return _make(f"Z/{n}", _cyclic_presentation(n), [tuple(perm)], degree)


def _prime_powers(n: int) -> list[int]:
    out = []
    p = 2
    while p * p <= n:
        if n % p == 0:
            q = 1
            while n % p == 0:
                n //= p
                q *= p
            out.append(q)
        p += 1
    if n > 1:
        out.append(n)
    return out


def dihedral_group(order: int) -> StandardGroup:
    """Return the dihedral group of order ``order`` = 2m (GAP's ``DihedralGroup(2m)``).

    Named ``'D2m'``: GAP's convention, D10 has order 10.

    ``<r, s | r^m, s^2, (r s)^2>`` with r the rotation and s a reflection of the m-gon.
    Order 4 is the Klein four-group, named ``'Z/2 x Z/2'`` by :func:`abelian_group`.

    Examples
    --------
    >>> D = dihedral_group(10)
    >>> D.name, D.order, str(D.presentation)
    ('D10', 10, '<r, s | r^5, s^2, r s r s>')
    """
    order = _positive(order, "the order of a dihedral group", 6)
    if order % 2:
        raise InvalidArgumentError(f"a dihedral group has even order, got {order}")
    m = order // 2
    r = tuple((i + 1) % m for i in range(m))
    s = tuple((-i) % m for i in range(m))
    return _make(f"D{order}", _dihedral_presentation(m), [r, s], m)


def quaternion_group(order: int) -> StandardGroup:
    """Return the generalized quaternion (dicyclic) group of order 4m, m >= 2: ``'Q8'``...

    ``<x, y | x^(2m), x^m y^-2, y^-1 x y x>``, acting regularly on the elements
    ``x^i y^j`` (``y x = x^-1 y``, ``y^2 = x^m``).

    Examples
    --------
    >>> str(quaternion_group(8).presentation)
    '<x, y | x^4, x^2 y^-2, y^-1 x y x>'
    """
    order = _positive(order, "the order of a quaternion group", 8)
    if order % 4:
        raise InvalidArgumentError(f"a generalized quaternion group has order 4m, got {order}")
    m = order // 4
    P = Presentation.parse(f"<x, y | x^{2 * m}, x^{m} y^-2, y^-1 x y x>")

    def point(i: int, j: int) -> int:
        return 2 * (i % (2 * m)) + j

    x = [0] * order
    y = [0] * order
    for i in range(2 * m):
        x[point(i, 0)] = point(i + 1, 0)        # x^i x
        x[point(i, 1)] = point(i - 1, 1)        # x^i y x = x^(i-1) y
        y[point(i, 0)] = point(i, 1)            # x^i y
        y[point(i, 1)] = point(i + m, 0)        # x^i y^2 = x^(i+m)
    return _make(f"Q{order}", P, [tuple(x), tuple(y)], order)


def symmetric_group(n: int) -> StandardGroup:
    """Return S_n (n <= 7) in its Coxeter presentation on the transpositions ``s_i = (i, i+1)``.

    ``s_i^2``, ``(s_i s_{i+1})^3``, ``(s_i s_j)^2`` for ``|i - j| > 1``. S_1 is the trivial
    group and S_2 is Z/2 (named so).
    """
    n = _positive(n, "the degree of a symmetric group")
    if n > MAX_SYMMETRIC_DEGREE:
        raise UnknownGroupError(f"S_n is built for n <= {MAX_SYMMETRIC_DEGREE}, got {n}")
    if n <= 2:
        return cyclic_group(n)
    m = n - 1
    names = [f"s{i}" for i in range(1, m + 1)]
    rels = [Word([i, i]) for i in range(1, m + 1)]
    rels += [Word([i, i + 1] * 3) for i in range(1, m)]
    rels += [Word([i, j] * 2) for i in range(1, m + 1) for j in range(i + 2, m + 1)]
    perms = [from_cycles([(i, i + 1)], n) for i in range(m)]
    return _make(f"S{n}", Presentation(names, rels), perms, n)


def alternating_group(n: int) -> StandardGroup:
    """Return A_n (3 <= n <= 7) in Carmichael's presentation on 3-cycles ``(0, 1, i+1)``.

    ``x_i^3`` and ``(x_i x_j)^2`` for ``i < j`` (Coxeter and Moser, 6.3). A_3 is Z/3.
    """
    n = _positive(n, "the degree of an alternating group", 3)
    if n > MAX_SYMMETRIC_DEGREE:
        raise UnknownGroupError(f"A_n is built for n <= {MAX_SYMMETRIC_DEGREE}, got {n}")
    if n == 3:
        return cyclic_group(3)
    m = n - 2
    names = [f"x{i}" for i in range(1, m + 1)]
    rels = [Word([i] * 3) for i in range(1, m + 1)]
    rels += [Word([i, j] * 2) for i in range(1, m + 1) for j in range(i + 1, m + 1)]
    perms = [from_cycles([(0, 1, i + 2)], n) for i in range(m)]
    return _make(f"A{n}", Presentation(names, rels), perms, n)


def psl2(p: int) -> StandardGroup:
    """Return PSL(2, p) for a prime p >= 5, acting on the projective line ``{0..p-1, oo = p}``.

    ``<x, y | x^p, y^2, (x y)^3, (x^4 y x^((p+1)/2) y)^2>`` with ``x: z -> z + 1`` and
    ``y: z -> -1/z`` (Sunday 1972; Coxeter and Moser 7.5). Named ``'PSL(2,p)'`` (PSL(2,5)
    is A5; recognition prefers that name).

    Examples
    --------
    >>> G = psl2(7)
    >>> G.order, G.group.degree
    (168, 8)
    """
    p = _positive(p, "p", 5)
    if any(p % d == 0 for d in range(2, int(p ** 0.5) + 1)):
        raise UnknownGroupError(f"PSL(2, p) is built for primes p, got {p}")
    inf = p
    x = tuple(inf if z == inf else (z + 1) % p for z in range(p + 1))

    def minus_inverse(z: int) -> int:
        if z == inf:
            return 0
        return inf if z == 0 else (-pow(z, -1, p)) % p

    y = tuple(minus_inverse(z) for z in range(p + 1))
    P = Presentation.parse(f"<x, y | x^{p}, y^2, (x y)^3, (x^4 y x^{(p + 1) // 2} y)^2>")
    return _make(f"PSL(2,{p})", P, [x, y], p + 1)


def direct_product(*factors: StandardGroup) -> StandardGroup:
    """Return the direct product: generators renamed a, b, c, ..., disjoint points.

    Relators: each factor's, plus the commutator of every pair of generators from
    different factors. The name joins the factors' names with ``' x '``.

    Examples
    --------
    >>> G = direct_product(cyclic_group(2), cyclic_group(2))
    >>> G.name, str(G.presentation)
    ('Z/2 x Z/2', '<a, b | a^2, b^2, a^-1 b^-1 a b>')
    """
    if len(factors) < 2 or not all(isinstance(f, StandardGroup) for f in factors):
        raise InvalidArgumentError("direct_product needs two or more StandardGroups")
    flat: list[StandardGroup] = []
    for f in factors:
        flat.extend(f.factors or (f,))
    n = sum(f.presentation.n_generators for f in flat)
    names = [chr(ord("a") + k) for k in range(n)] if n <= 26 else [f"g{k + 1}" for k in
                                                                      range(n)]
    rels: list[Word] = []
    perms: list[Permutation] = []
    degree = sum(f.group.degree for f in flat)
    offset_gen = offset_pt = 0
    blocks = []
    for f in flat:
        k = f.presentation.n_generators
        shift = {i: i + offset_gen for i in range(1, k + 1)}
        rels += [Word([shift[abs(x)] * (1 if x > 0 else -1) for x in r])
                 for r in f.presentation.relators]
        d = f.group.degree
        for g in f.group.generators:
            perm = list(range(degree))
            for i in range(d):
                perm[offset_pt + i] = offset_pt + g[i]
            perms.append(tuple(perm))
        blocks.append(range(offset_gen + 1, offset_gen + k + 1))
        offset_gen += k
        offset_pt += d
    for bi, block in enumerate(blocks):
        for other in blocks[bi + 1:]:
            rels += [Word([i]).commutator(Word([j])) for i in block for j in other]
    name = " x ".join(f.name for f in flat)
    return _make(name, Presentation(names, rels), perms, degree, tuple(flat))


def abelian_group(invariants: tuple[int, ...]) -> StandardGroup:
    """Return the finite abelian group with these invariant factors (each > 1): ``(2, 6)``.

    One factor is the cyclic group; several are their direct product,
    ``'Z/2 x Z/6'``.
    """
    ks = [_positive(k, "an invariant factor", 2) for k in invariants]
    if not ks:
        return trivial_group()
    if len(ks) == 1:
        return cyclic_group(ks[0])
    return direct_product(*(cyclic_group(k) for k in ks))
