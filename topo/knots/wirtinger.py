"""The Wirtinger presentation of a diagram, and a proven isomorphism with the Dehn one.

Wirtinger: one generator ``x_a`` per arc (a strand from one under-crossing to the next),
one relator per crossing: the product of the meridians of the four strand pieces around
it, counterclockwise from the outgoing over-strand (``x^+1`` for an outgoing piece,
``x^-1`` for an incoming one). The meridian of a piece with regions L (left) and R
(right) is ``u_R^-1 u_L`` in the Dehn group (``u`` of the unbounded region is 1).

:func:`dehn_to_wirtinger` returns an :class:`fpgroups.Isomorphism` that carries explicit
proofs (products of conjugates of relators) of all four facts ``verify()`` checks, so it
is verified by free reduction alone. The Dehn generator of region ``i`` maps to the
product of meridians along a path of regions from the unbounded one (a spanning tree of
the dual graph); for the pieces off that tree the proofs peel the complementary spanning
tree of the diagram graph leaf by leaf (tree-cotree duality), one crossing at a time.

Examples
--------
>>> from topo.knots import LinkComplement
>>> from topo.knot_catalogue import trefoil
>>> K = LinkComplement.from_polygons(trefoil())
>>> W = wirtinger_presentation(K.diagram)
>>> W.n_generators, len(W.relators)
(3, 3)
>>> dehn_to_wirtinger(K.diagram, K.presentation).verify().proven
True
"""

from __future__ import annotations

from collections import deque

from fpgroups import Presentation, Word
from fpgroups.errors import VerificationError
from fpgroups.homomorphism import Homomorphism, Isomorphism
from fpgroups.proofs import Consequence, Factor

__all__ = ["wirtinger_presentation", "dehn_to_wirtinger", "wirtinger_relator_signs"]


#: the empty proof (of the empty product); Consequence is frozen, so one instance serves
_EMPTY_PROOF = Consequence()


def _g(i: int, e: int = 1) -> Word:
    return Word._from_reduced((e * i,)) if i else Word()


def wirtinger_relator_signs(D) -> list[list[tuple[int, int]]]:
    """Per crossing, the four ``(piece, sign)`` pairs counterclockwise from the over-strand."""
    return [[(int(h) >> 1, 1 if h % 2 == 0 else -1) for h in rays] for rays in D.rays]


def wirtinger_presentation(D) -> Presentation:
    """Return the Wirtinger presentation ``<x1..xn | one relator per crossing>`` of a diagram."""
    rels = []
    for ring in wirtinger_relator_signs(D):
        rels.append(Word.product(_g(int(D.arc_of_piece[p]) + 1, s) for p, s in ring))
    return Presentation([f"x{a + 1}" for a in range(D.n_arcs)], rels,
                        name="Wirtinger presentation")


def _meridian(D, p: int) -> Word:
    return _g(int(D.right_face[p]), -1) * _g(int(D.left_face[p]))


def _block_proof(items, tail: Consequence = _EMPTY_PROOF) -> Consequence:
    """Prove ``prod(items)`` from proofs of its blocks (``("b", word, proof, sign)``).

    Valid when the product of the plain words (``("w", word)``) is proven trivial by
    ``tail``.
    """
    factors, prefix = [], Word()
    for it in items:
        if it[0] == "w":
            prefix = prefix * it[1]
        else:
            pr = it[2] if it[3] == 1 else it[2].inverse()
            factors.extend(pr.conjugate(prefix.inverse()).factors)
    return Consequence(tuple(factors)) * tail


def _solve_block(items, j: int, tail: Consequence) -> Consequence:
    """Prove block ``j`` from the proofs of the others and of the plain product (``tail``).

    Valid when the whole product is freely trivial.
    """
    before = _block_proof(items[:j])
    prefix = Word.product(it[1] for it in items[:j] if it[0] == "w")
    rest = _block_proof([("w", prefix)] + items[j + 1:], tail)
    c_j = before.inverse() * rest.inverse()   # proves Q_j B_j^s Q_j^-1
    pr = c_j.conjugate(prefix)
    return pr if items[j][3] == 1 else pr.inverse()


def dehn_to_wirtinger(D, dehn: Presentation, wirt: Presentation | None = None) -> Isomorphism:
    """Return the isomorphism Dehn -> Wirtinger with explicit proofs (see the module text)."""
    wirt = wirt or wirtinger_presentation(D)
    arc = [int(a) + 1 for a in D.arc_of_piece]
    n_faces, P = D.n_faces, len(arc)
    # dual spanning tree: Psi(face) as Wirtinger words, and the Dehn telescoping path
    psi = [None] * n_faces
    path = [None] * n_faces   # list of (piece, sign) from the unbounded face
    psi[0], path[0] = Word(), []
    tree = set()
    queue = deque([0])
    by_face = [[] for _ in range(n_faces)]
    for p in range(P):
        by_face[D.left_face[p]].append(p)
        by_face[D.right_face[p]].append(p)
    while queue:
        f = queue.popleft()
        for p in by_face[f]:
            L, R = int(D.left_face[p]), int(D.right_face[p])
            g, s = (L, 1) if f == R else (R, -1)
            if psi[g] is None:
                psi[g] = psi[f] * _g(arc[p], s)
                path[g] = path[f] + [(p, s)]
                tree.add(p)
                queue.append(g)
    # W_p = Psi_R^-1 Psi_L x_p^-1: trivial on tree pieces, peeled for the others
    def w_of(p):
        return psi[D.right_face[p]].inverse() * psi[D.left_face[p]] * _g(arc[p], -1)

    w_proof = {p: Consequence() for p in tree}
    for p in tree:
        if w_of(p):
            raise VerificationError(f"piece {p}: dual-tree meridian is not freely trivial")
    rings = wirtinger_relator_signs(D)
    unknown = [sum(1 for p, _ in ring if p not in w_proof) for ring in rings]
    ready = deque(c for c, n in enumerate(unknown) if n == 1)
    end_cross = {}
    for c, ring in enumerate(rings):
        for p, _ in ring:
            end_cross.setdefault(p, []).append(c)
    while ready:
        c = ready.popleft()
        if unknown[c] != 1:
            continue
        items, j = [], None
        for p, s in rings[c]:
            block = ("b", w_of(p), w_proof.get(p), s)
            if p not in w_proof:
                j = len(items) if s == 1 else len(items) + 1
            items += [block, ("w", _g(arc[p]))] if s == 1 else \
                [("w", _g(arc[p], -1)), block]
        p_new = next(p for p, _ in rings[c] if p not in w_proof)
        w_proof[p_new] = _solve_block(items, j, Consequence((Factor(c, 1, Word()),)))
        for c2 in end_cross[p_new]:
            unknown[c2] -= 1
            if unknown[c2] == 1:
                ready.append(c2)
    if len(w_proof) != P:
        raise VerificationError("tree-cotree peeling did not reach every piece")
    # D_p: proof in Dehn that m(rep)^-1 m(p) is trivial, along each arc
    rep, d_proof = {}, {}
    for k in range(len(D.segs.first) - 1):
        evs = list(range(D.ev_first[k], D.ev_first[k + 1])) or [0]
        unders = [p for p in evs if len(D.ev_key) and not D.ev_over[p]]
        start = evs.index(unders[0]) if unders else 0
        walk = evs[start:] + evs[:start]
        for i, p in enumerate(walk):
            if i == 0 or not D.ev_over[p]:   # an arc starts after an under-crossing
                rep[arc[p]], d_proof[p] = p, Consequence()
                continue
            c = int(D.ev_cross[p])       # passing over crossing c: m(in)^-1 m(out)
            d_proof[p] = d_proof[walk[i - 1]] * Consequence(
                (Factor(c, 1, _g(int(D.quadrants[c][0]))),))
    forward = Homomorphism(dehn, wirt, [psi[i] for i in range(1, n_faces)])
    backward = Homomorphism(wirt, dehn, [_meridian(D, rep[a]) for a in range(1, len(rep) + 1)])
    fwd_rel = []
    for c, quad in enumerate(D.quadrants):
        q3 = psi[int(quad[3])]
        (p0, _), (p2, _) = rings[c][0], rings[c][2]
        xo = _g(arc[p0])
        fwd_rel.append(_block_proof([("w", q3), ("b", w_of(p0), w_proof[p0], 1), ("w", xo),
                                     ("w", xo.inverse()), ("b", w_of(p2), w_proof[p2], -1),
                                     ("w", q3.inverse())]))
    bwd_rel = []
    for _c, ring in enumerate(rings):
        items = []
        for p, s in ring:
            m, blk = _meridian(D, p), ("b", None, d_proof[p], None)
            items += [("w", m), blk[:3] + (-1,)] if s == 1 else [blk[:3] + (1,),
                                                                 ("w", m.inverse())]
        bwd_rel.append(_block_proof(items))
    src = []
    for i in range(1, n_faces):
        items = [("w", _g(i, -1))]
        for p, s in path[i]:
            m = _meridian(D, p)
            items += [("w", m), ("b", None, d_proof[p], -1)] if s == 1 else \
                [("b", None, d_proof[p], 1), ("w", m.inverse())]
        src.append(_block_proof(items))
    tgt = []
    for a in range(1, len(rep) + 1):
        p = rep[a]
        tgt.append(_block_proof([("w", _g(a, -1)), ("b", None, w_proof[p], 1),
                                 ("w", _g(a))]))
    return Isomorphism(forward, backward, (tuple(fwd_rel), tuple(bwd_rel), tuple(src),
                                           tuple(tgt)),
                       description="Dehn -> Wirtinger (regions to products of meridians)")
