"""A catalogue of named presentations with their sources.

Used by the tests, benchmarks and docs alike. :func:`get` returns an :class:`Example`
(presentation plus the facts known about the group); the constructor functions build
families (free, free abelian, braid, pure braid, surface, triangle, torus-knot groups).

Examples
--------
>>> from fpgroups import examples
>>> str(examples.get("trefoil").presentation)
'<x, y | x y x y^-1 x^-1 y^-1>'
>>> examples.get("robots3").facts["isomorphism_type"]
'Z x F2'
>>> str(examples.braid_group(4))
'<s1, s2, s3 | s1 s2 s1 s2^-1 s1^-1 s2^-1, s1 s3 s1^-1 s3^-1, s2 s3 s2 s3^-1 s2^-1 s3^-1>'
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

from .errors import UnknownExampleError
from .presentation import Presentation
from .words import Word

__all__ = [
    "Example", "get", "names", "catalogue",
    "free_group", "free_abelian_group", "braid_group", "pure_braid_group", "surface_group",
    "triangle_group", "torus_knot_group", "cyclic_group", "dihedral_group",
    "ROBOTS3", "ROBOTS3_ABBREVIATED",
]

#: The paper's N=3 coordination-space presentation as docs/ARCHITECTURE.md reads it (section 4.1),
#: generators a = u_{1,2}, b = u_{1,3/+}, c = u_{1,3/-}, d = u_{2,3}.
ROBOTS3 = "<a, b, c, d | a c d a^-1 b^-1 d^-1, a c a^-1 b^-1, c d b^-1 d^-1>"
#: The same relators with b as the paper's abbreviation writes it (b instead of b^-1).
ROBOTS3_ABBREVIATED = "<a, b, c, d | a c d a^-1 b d^-1, a c a^-1 b, c d b d^-1>"


@dataclass(frozen=True)
class Example:
    """A named presentation with its source and known facts.

    Attributes
    ----------
    name : str
    presentation : Presentation
    source : str
        Where the presentation comes from.
    facts : dict
        Known facts: ``order`` (int or 'infinite'), ``abelian_invariants`` (torsion
        coefficients then 0 per Z factor), ``hyperbolic``, ``isomorphism_type``.
    """

    name: str
    presentation: Presentation
    source: str
    facts: dict = field(default_factory=dict, compare=False, hash=False)


# -- families ------------------------------------------------------------------------------
def free_group(n: int) -> Presentation:
    """Return the free group of rank ``n``.

    Examples
    --------
    >>> str(free_group(3))
    '<a, b, c>'
    """
    return Presentation.free(n)


def free_abelian_group(n: int) -> Presentation:
    """Z^n as ``<x1..xn | [xi, xj]>`` (letters a, b, c... for n <= 26).

    Examples
    --------
    >>> str(free_abelian_group(2))
    '<a, b | a^-1 b^-1 a b>'
    """
    P = Presentation.free(n)
    rels = [Word([i]).commutator(Word([j])) for i, j in combinations(range(1, n + 1), 2)]
    return Presentation(P.generators, rels, name=f"Z^{n}")


def cyclic_group(n: int) -> Presentation:
    """Z/n as ``<a | a^n>``."""
    return Presentation(["a"], [Word([1] * n)], name=f"Z/{n}")


def dihedral_group(n: int) -> Presentation:
    """Return the dihedral group of order 2n, ``<r, s | r^n, s^2, (r s)^2>``."""
    return Presentation.parse(f"<r, s | r^{n}, s^2, (r s)^2>", name=f"D{2 * n}")


def braid_group(n: int) -> Presentation:
    """Artin's presentation of the braid group B_n on generators s1..s(n-1).

    ``s_i s_{i+1} s_i = s_{i+1} s_i s_{i+1}`` and ``s_i s_j = s_j s_i`` for ``|i - j| >= 2``.
    """
    gens = [f"s{i}" for i in range(1, n)]
    rels = []
    for i, j in combinations(range(1, n), 2):
        a, b = Word([i]), Word([j])
        if j == i + 1:
            rels.append(a * b * a * (b * a * b).inverse())
        else:
            rels.append(a * b * a.inverse() * b.inverse())
    return Presentation(gens, rels, name=f"B{n}")


def pure_braid_group(n: int) -> Presentation:
    """Artin's presentation of the pure braid group P_n on generators A_ij (i < j).

    Relations (Birman, *Braids, Links and Mapping Class Groups*, Lemma 1.8.2), for
    ``r < s`` and ``i < j``: ``A_rs^-1 A_ij A_rs`` equals ``A_ij`` when ``s < i`` or
    ``i < r < s < j``; ``A_rj A_ij A_rj^-1`` when ``s = i``; ``A_rj A_sj A_ij A_sj^-1 A_rj^-1``
    when ``r = i < s < j``; and ``[A_rj, A_sj] A_ij [A_rj, A_sj]^-1`` (with
    ``[x, y] = x y x^-1 y^-1`` here) when ``r < i < s < j``.
    Generator names are ``A12, A13, ...`` (``A1_12`` style for n >= 10).
    """
    pairs = list(combinations(range(1, n + 1), 2))
    sep = "" if n < 10 else "_"
    gens = [f"A{i}{sep}{j}" for i, j in pairs]
    idx = {p: k + 1 for k, p in enumerate(pairs)}

    def A(i, j):
        return Word([idx[(i, j)]])

    rels = []
    for (r, s) in pairs:
        for (i, j) in pairs:
            if (r, s) == (i, j):
                continue
            if s < i or i < r < s < j:
                rhs = A(i, j)
            elif s == i:
                rhs = A(r, j) * A(i, j) * A(r, j).inverse()
            elif r == i and s < j:
                c = A(r, j) * A(s, j)
                rhs = c * A(i, j) * c.inverse()
            elif r < i < s < j:
                c = A(r, j) * A(s, j) * A(r, j).inverse() * A(s, j).inverse()
                rhs = c * A(i, j) * c.inverse()
            else:
                continue
            rels.append(A(r, s).inverse() * A(i, j) * A(r, s) * rhs.inverse())
    return Presentation(gens, rels, name=f"P{n}")


def surface_group(genus: int) -> Presentation:
    """Return the closed orientable surface group ``<a1, b1, ... | [a1, b1] ... [ag, bg]>``.

    For genus <= 13 the generators are a, b, c, d, ... as in ``tests/data/groups.json``.
    """
    names = [chr(ord("a") + k) for k in range(2 * genus)] if genus <= 13 else \
        [f"{x}{k}" for k in range(1, genus + 1) for x in "ab"]
    rel = Word()
    for k in range(genus):
        rel = rel * Word([2 * k + 1]).commutator(Word([2 * k + 2]))
    return Presentation(names, [rel], name=f"surface genus {genus}")


def triangle_group(l: int, m: int, n: int) -> Presentation:  # noqa: E741 (the conventional names of Δ(l, m, n))
    """Return the von Dyck group ``<a, b | a^l, b^m, (a b)^n>``."""
    return Presentation.parse(f"<a, b | a^{l}, b^{m}, (a b)^{n}>", name=f"D({l},{m},{n})")


def torus_knot_group(p: int, q: int) -> Presentation:
    """Return the (p, q) torus knot group ``<u, v | u^p = v^q>``."""
    return Presentation.parse(f"<u, v | u^{p} = v^{q}>", name=f"T({p},{q})")


# -- the catalogue ---------------------------------------------------------------------------
def _facts(order="infinite", ab=(), hyperbolic=None, iso=""):
    return {"order": order, "abelian_invariants": tuple(ab), "hyperbolic": hyperbolic,
            "isomorphism_type": iso}


def _build() -> dict[str, Example]:
    P = Presentation.parse
    entries = [
        ("F1", free_group(1), "free group", _facts(ab=(0,), hyperbolic=True, iso="Z")),
        ("F2", free_group(2), "free group", _facts(ab=(0, 0), hyperbolic=True, iso="F2")),
        ("F3", free_group(3), "free group", _facts(ab=(0, 0, 0), hyperbolic=True, iso="F3")),
        ("Z2", free_abelian_group(2), "free abelian group",
         _facts(ab=(0, 0), hyperbolic=False, iso="Z^2")),
        ("Z3", free_abelian_group(3), "free abelian group",
         _facts(ab=(0, 0, 0), hyperbolic=False, iso="Z^3")),
        ("ZxF2", P("<a, p, q | [a, p], [a, q]>"), "the standard form of P3 (docs/ARCHITECTURE.md)",
         _facts(ab=(0, 0, 0), hyperbolic=False, iso="Z x F2")),
        ("robots3", P(ROBOTS3),
         "Bhattacharya & Ghrist section 4.1, N=3 (the reading in docs/ARCHITECTURE.md)",
         _facts(ab=(0, 0, 0), hyperbolic=False, iso="Z x F2")),
        ("robots3_abbreviated", P(ROBOTS3_ABBREVIATED),
         "Bhattacharya & Ghrist section 4.1, abbreviated relators (b for u_{1,3/+})",
         _facts(ab=(0, 0, 0), hyperbolic=False, iso="Z x F2")),
        ("B3", braid_group(3), "Artin", _facts(ab=(0,), hyperbolic=False, iso="B3")),
        ("B4", braid_group(4), "Artin", _facts(ab=(0,), hyperbolic=False, iso="B4")),
        ("P3", pure_braid_group(3), "Artin (Birman, Lemma 1.8.2)",
         _facts(ab=(0,) * 3, hyperbolic=False, iso="Z x F2")),
        ("P4", pure_braid_group(4), "Artin (Birman, Lemma 1.8.2)",
         _facts(ab=(0,) * 6, hyperbolic=False, iso="P4")),
        ("surface2", surface_group(2), "one relator of length 8",
         _facts(ab=(0,) * 4, hyperbolic=True, iso="surface genus 2")),
        ("surface3", surface_group(3), "one relator of length 12",
         _facts(ab=(0,) * 6, hyperbolic=True, iso="surface genus 3")),
        ("trefoil", P("<x, y | x y x = y x y>"), "trefoil knot group (= B3)",
         _facts(ab=(0,), hyperbolic=False, iso="T(2,3)")),
        ("trefoil_torus", torus_knot_group(2, 3), "trefoil as the (2,3) torus knot group",
         _facts(ab=(0,), hyperbolic=False, iso="T(2,3)")),
        ("figure_eight", P("<a, b, c, d | d = a b a^-1, b = c^-1 a c, a = d c d^-1, "
                           "c = b^-1 d b>"),
         "Wirtinger presentation of 4_1 (closure of s1 s2^-1 s1 s2^-1)",
         _facts(ab=(0,), hyperbolic=False, iso="figure-eight knot group")),
        ("klein_bottle", P("<a, b | a b a^-1 b>"), "pi_1 of the Klein bottle",
         _facts(ab=(2, 0), hyperbolic=False, iso="Klein bottle group")),
        ("heisenberg", P("<x, y, z | [x, y] = z, [x, z], [y, z]>"), "discrete Heisenberg group",
         _facts(ab=(0, 0), hyperbolic=False, iso="Heisenberg")),
        ("BS12", P("<a, b | b a b^-1 = a^2>"), "Baumslag-Solitar BS(1,2)",
         _facts(ab=(0,), hyperbolic=False, iso="BS(1,2)")),
        ("ZxZ2", P("<a, b | b^2, [a, b]>"), "Z x Z/2", _facts(ab=(2, 0), hyperbolic=True)),
        ("modular", P("<a, b | a^2, b^3>"), "PSL(2,Z) = Z/2 * Z/3",
         _facts(ab=(2, 3), hyperbolic=True, iso="Z/2 * Z/3")),
        ("triangle_237", triangle_group(2, 3, 7), "von Dyck D(2,3,7)",
         _facts(ab=(), hyperbolic=True)),
        ("triangle_245", triangle_group(2, 4, 5), "von Dyck D(2,4,5)",
         _facts(ab=(2,), hyperbolic=True)),
        ("S3", P("<a, b | a^2, b^3, (a b)^2>"), "symmetric group", _facts(6, (2,), True, "S3")),
        ("Q8", P("<a, b | a^4, a^2 = b^2, b^-1 a b a>"), "quaternion group",
         _facts(8, (2, 2), True, "Q8")),
        ("D10", dihedral_group(5), "dihedral group of order 10", _facts(10, (2,), True, "D10")),
        ("S4", P("<a, b, c | a^2, b^2, c^2, (a b)^3, (b c)^3, (a c)^2>"), "Coxeter A3",
         _facts(24, (2,), True, "S4")),
        ("A5", P("<a, b | a^2, b^3, (a b)^5>"), "von Dyck D(2,3,5)", _facts(60, (), True, "A5")),
        ("Fib25", P("<a, b, c, d, e | a b = c, b c = d, c d = e, d e = a, e a = b>"),
         "Fibonacci group F(2,5)", _facts(11, (11,), True, "Z/11")),
    ]
    out = {}
    for name, pres, source, facts in entries:
        if pres.name != name:
            pres = Presentation(pres.generators, pres.relators, name=name)
        out[name] = Example(name, pres, source, facts)
    return out


_CATALOGUE: dict[str, Example] | None = None


def catalogue() -> dict[str, Example]:
    """All named examples, by name (a fresh dict; the examples are immutable)."""
    global _CATALOGUE
    if _CATALOGUE is None:
        _CATALOGUE = _build()
    return dict(_CATALOGUE)


def names() -> list[str]:
    """Return the catalogue's names, in catalogue order."""
    return list(catalogue())


def get(name: str) -> Example:
    """Return the example called ``name``.

    Raises
    ------
    FPGroupsError
        If there is no such example (the message lists the names).
    """
    cat = catalogue()
    try:
        return cat[name]
    except KeyError:
        raise UnknownExampleError(f"no example named {name!r}; known: {', '.join(cat)}") from None
