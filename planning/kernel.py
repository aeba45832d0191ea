"""The one search kernel: Dijkstra / A* on the h-augmented graph, vectorized.

States are pairs (vertex, class id). The kernel is a bucketed label-setting search
(delta-stepping): states are grouped into buckets of width ``delta`` of their key
``f = g + h`` (``h`` = 0 for Dijkstra, a consistent heuristic for A*); a bucket is
processed in rounds, each round expanding *all* of its newly improved states at once
with numpy (arcs, labels, class products, relaxation); a state improved again within
the bucket is expanded again. When a bucket is exhausted every state with
``f < (bucket + 1) * delta`` is final (the usual delta-stepping argument: arcs have
nonnegative reduced cost, so no later state can improve it). Goal states that are final
are reported cheapest first.

Ties (documented, deterministic):

- between classes at the goal, costs within ``1e-9 * max(1, cost)`` of the first of a
  group count as equal, and such a group is ordered by the shortlex order of the normal
  forms (:meth:`ClassTable.sort_key`);
- between equal-cost predecessors of a state discovered in the same round, the first
  in (class id, vertex id) order of the tails, then in arc order, wins; a later round
  replaces a predecessor only by a strictly cheaper one. Which of several equal-cost
  paths represents a class can therefore depend on ``delta``; its cost and class cannot.

A round is relaxed in chunks of about ``_ARC_CHUNK`` arcs: numpy temporaries then stay
small (in cache, no fresh pages from the allocator), which is worth a factor of 2-3 on
the 3-robot graph; chunking does not change the result (see ``LiftedSearch._relax``).

State data live in a paged table: pages of 256 vertex slots are allocated per class on
first touch, so memory follows the explored region, not ``classes x vertices``.

Budgets (:class:`Budget`): ``max_states`` caps the state slots, the page index entries
and the queued entries (each at most ``max_states``: about 50 bytes per state in all,
so the default :data:`DEFAULT_MAX_STATES` = 2^24 stays under 1 GB), checked *before*
a table grows; ``max_seconds`` is checked before every round, every chunk of arcs and
every 64 new class products. Either raises :class:`~planning.errors.SearchBudgetError`
(the classes already reported stand: each is final).
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable, Iterator

import numpy as np

from .errors import SearchBudgetError, UnreachableError

__all__ = ["LiftedSearch", "Budget", "DEFAULT_MAX_STATES"]

#: default cap on the states (and page index and queue entries) of one search
DEFAULT_MAX_STATES = 1 << 24

_BITS = 8                      # least page size: 256 vertex slots
_INDEX_BITS = 14               # page index entries per class: about 2^14 at most
_MISSING = -(1 << 62)          # page_base of a page not allocated yet (any slot < 0)
_ARC_CHUNK = 1 << 17           # arcs relaxed per chunk of the frontier


class Budget:
    """Time and memory bounds of one search; each check raises SearchBudgetError.

    Parameters
    ----------
    max_seconds : float or None
        Wall-clock seconds from the budget's creation (None: no limit).
    max_states : int
        Cap on the state slots, the page index entries and the queued entries.
    """

    def __init__(self, max_seconds: float | None = None,
                 max_states: int = DEFAULT_MAX_STATES):
        self.max_seconds, self.max_states = max_seconds, int(max_states)
        self.deadline = None if max_seconds is None else time.perf_counter() + max_seconds

    def remaining(self) -> float | None:
        """Return the seconds left (None: no limit)."""
        return None if self.deadline is None else self.deadline - time.perf_counter()

    def check_time(self) -> None:
        """Raise SearchBudgetError once ``max_seconds`` has run out."""
        if self.deadline is not None and time.perf_counter() >= self.deadline:
            raise SearchBudgetError(f"the search ran out of time (max_seconds="
                                    f"{self.max_seconds})", None,
                                    f"max_seconds={self.max_seconds}", self.max_seconds)

    def check_states(self, need: int, what: str) -> None:
        """Raise SearchBudgetError if ``need`` entries of ``what`` exceed ``max_states``."""
        if need > self.max_states:
            raise SearchBudgetError(f"the search needs {need} {what}, more than max_states="
                                    f"{self.max_states}", None,
                                    f"max_states={self.max_states}", self.max_states)


class _StateTable:
    """dist / parent per (class, vertex), paged by class and vertex block.

    ``page_base[c * n_pages + (v >> bits)]`` is the first slot of the page holding
    vertex ``v`` of class ``c`` (or a large negative number), so a slot is one gather
    and one add: ``page_base[...] + (v & mask)``. Pages hold ``2^bits`` vertex slots:
    256, or more for an id space over 2^22, so that a class needs at most about 2^14
    page index entries (the index is dense in classes x vertex blocks: with pages of
    256, each class of the 6 x 10^7-id graph of five robots took 236,000 entries).
    """

    def __init__(self, n_vertices: int, budget: Budget | None = None):
        self.budget = budget = budget or Budget()
        self.bits = bits = max(_BITS, int(n_vertices).bit_length() - _INDEX_BITS)
        self.mask = (1 << bits) - 1
        self.n_pages = (n_vertices >> bits) + 1
        budget.check_states(self.n_pages, "page index entries")
        self.max_pages = budget.max_states >> bits         # whole pages of states
        if not self.max_pages:
            budget.check_states(1 << bits, f"states (the table grows by pages of "
                                           f"{1 << bits})")
        self.page_base = np.full(min(16, budget.max_states // self.n_pages) * self.n_pages,
                                 _MISSING, np.int64)
        self.used = 0
        self.dist = np.zeros(0)
        # parents as int32 (vertex ids < 2**31: see planning.joint.MAX_JOINT_IDS)
        index = np.int32 if n_vertices < 2 ** 31 else np.int64
        self.pv = np.zeros(0, index)
        self.pc = np.zeros(0, np.int32)
        self.done = np.zeros(0, bool)
        self._alloc(min(64, self.max_pages))

    def _alloc(self, pages: int) -> None:
        size, k = pages << self.bits, self.dist.shape[0]
        for name, fill in (("dist", np.inf), ("pv", -1), ("pc", -1), ("done", False)):
            old = getattr(self, name)
            new = np.empty(size, old.dtype)
            new[:k] = old
            new[k:] = fill
            setattr(self, name, new)

    def reserve(self, n_classes: int) -> None:
        """Make room in the page index for class ids below ``n_classes``."""
        need = n_classes * self.n_pages
        if need > self.page_base.shape[0]:
            self.budget.check_states(need, "page index entries (classes x vertex blocks)")
            size = min(max(need, 2 * self.page_base.shape[0]), self.budget.max_states)
            grown = np.full(size, _MISSING, np.int64)
            grown[:self.page_base.shape[0]] = self.page_base
            self.page_base = grown

    def slots(self, c: np.ndarray, v: np.ndarray, n_classes: int | None = None) -> np.ndarray:
        """Return the slots of the states ``(c, v)``, allocating pages on first touch.

        Pass ``n_classes`` (an upper bound on ``c``) to save a pass over ``c``.
        """
        if not c.size:
            return np.zeros(0, np.int64)
        self.reserve(int(c.max()) + 1 if n_classes is None else n_classes)
        key = c * self.n_pages
        key += v >> self.bits
        low = v & self.mask
        s = self.page_base[key]
        s += low
        if s.min() < 0:
            keys = np.unique(key[s < 0])
            need = self.used + keys.shape[0]
            bits = self.bits
            if need > (self.dist.shape[0] >> bits):
                self.budget.check_states(need << bits, "states")
                self._alloc(min(max(need, 2 * (self.dist.shape[0] >> bits)), self.max_pages))
            self.page_base[keys] = np.arange(self.used, need, dtype=np.int64) << bits
            self.used = need
            s = self.page_base[key]
            s += low
        return s

    def slot(self, c: int, v: int) -> int:
        key = c * self.n_pages + (v >> self.bits)
        s = int(self.page_base[key]) if key < self.page_base.shape[0] else -1
        return -1 if s < 0 else s + (v & self.mask)


class LiftedSearch:
    """Iterate over ``(class_id, cost)`` at the goal, cheapest first (see module doc).

    Parameters
    ----------
    lgraph : LabelledGraph
    start, goal : int
    classes : ClassTable
    heuristic : callable(vertex array) -> float array
        Consistent lower bound on the cost to the goal (zeros for Dijkstra).
    skip_identity : bool
        Do not report the identity class (shortest non-trivial loops).
    max_cost : float
        Prune states with ``g + h > max_cost``.
    max_classes_per_vertex : int, optional
        Expand at most this many classes at any vertex (a pruning heuristic: classes
        may be missed, never reported wrongly).
    delta : float
        Bucket width.
    progress : callable(dict), optional
        Called after every bucket.
    budget : Budget, optional
        Time and memory bounds (default: no time limit, :data:`DEFAULT_MAX_STATES`).

    Raises
    ------
    SearchBudgetError
        While iterating, when the budget runs out.
    """

    def __init__(self, lgraph, start: int, goal: int, classes, heuristic: Callable,
                 *, skip_identity: bool = False, max_cost: float = np.inf,
                 max_classes_per_vertex: int | None = None, delta: float = 1.0,
                 progress: Callable[[dict], None] | None = None,
                 budget: Budget | None = None):
        self.lg, self.start, self.goal, self.classes = lgraph, int(start), int(goal), classes
        self.h, self.skip_identity, self.max_cost = heuristic, skip_identity, float(max_cost)
        self.cap, self.delta, self.progress = max_classes_per_vertex, float(delta), progress
        self.budget = budget or Budget()
        self.table = _StateTable(lgraph.n_vertices, self.budget)
        self._queued = 0
        self.stats = {"rounds": 0, "buckets": 0, "expanded": 0, "arcs": 0}

    def path(self, c: int) -> list[int]:
        """Vertex sequence of the recorded path to ``(goal, c)``."""
        T, v, nodes = self.table, self.goal, []
        while v >= 0:
            nodes.append(v)
            s = T.slot(c, v)
            v, c = int(T.pv[s]), int(T.pc[s])
        return nodes[::-1]

    def cost(self, c: int) -> float:
        """Return the cost of class ``c`` at the goal (inf if not reached yet)."""
        s = self.table.slot(c, self.goal)
        return np.inf if s < 0 else float(self.table.dist[s])

    def __iter__(self) -> Iterator[tuple[int, float]]:
        T, n, delta = self.table, self.lg.n_vertices, self.delta
        self._seen = seen = np.zeros(n, bool)
        settled = np.zeros(n, bool)
        per_vertex = np.zeros(n, np.int32) if self.cap else None
        pending: dict[int, list] = {}
        heap: list[int] = []
        start = np.array([self.start], np.int64)
        zero = np.zeros(1, np.int64)
        T.dist[T.slots(zero, start)] = 0.0
        seen[self.start] = True
        self._push(pending, heap, int(self.h(start)[0] // delta), zero, start, np.zeros(1))
        at_goal: set[int] = set()
        t0 = time.perf_counter()
        while heap:
            b = heapq.heappop(heap)
            parts = pending.pop(b)
            self._queued -= sum(p[0].shape[0] for p in parts)
            fc = np.concatenate([p[0] for p in parts])
            fv = np.concatenate([p[1] for p in parts])
            fg = np.concatenate([p[2] for p in parts])
            merged = True
            while fv.size:
                if merged:
                    # live states (an entry is stale once its state improved), in (class,
                    # vertex) order: the deterministic tie-break between equal predecessors
                    # (one chunk's output is already live, unique and in that order)
                    live = T.dist[T.slots(fc, fv)] == fg
                    fc, fv, fg = fc[live], fv[live], fg[live]
                    order = np.argsort(fc * n + fv, kind="stable")
                    fc, fv, fg = fc[order], fv[order], fg[order]
                    if not fv.size:
                        break
                self.stats["rounds"] += 1
                self.budget.check_time()
                if self.cap:
                    fc, fv, fg = self._apply_cap(fc, fv, fg, per_vertex)
                settled[fv] = True
                if settled[self.goal] and (fv == self.goal).any():
                    at_goal.update(fc[fv == self.goal].tolist())
                self.stats["expanded"] += fv.size
                step = max(1, _ARC_CHUNK // max(1, self.lg.max_degree))
                nxt = [self._relax(fc[i:i + step], fv[i:i + step], fg[i:i + step], b,
                                   pending, heap) for i in range(0, fv.size, step)]
                merged = len(nxt) > 1
                fc, fv, fg = nxt[0] if not merged else (np.concatenate([x[i] for x in nxt])
                                                        for i in range(3))
            self.stats["buckets"] += 1
            limit = (b + 1) * delta if heap else np.inf
            if self.progress is not None:
                self.progress({"bucket": b, "f": limit, "classes": len(self.classes),
                               "states": int(T.used) << T.bits, "seconds":
                               time.perf_counter() - t0, **self.stats})
            yield from self._emit(at_goal, limit)
            if not settled[self.goal] and np.count_nonzero(seen) == np.count_nonzero(settled):
                break
        if not settled[self.goal]:
            bound = "" if np.isinf(self.max_cost) else f" within cost {self.max_cost}"
            raise UnreachableError(f"goal vertex {self.goal} cannot be reached from vertex "
                                   f"{self.start}{bound}", self.goal)

    def _relax(self, fc, fv, fg, b: int, pending, heap):
        """Relax the arcs leaving a chunk of the frontier (in (class, vertex) order).

        Improved states of bucket ``b`` are returned (they are expanded in the next
        round); those of later buckets are pushed. Chunks keep the temporaries small
        (cache-resident, no fresh pages); the result equals relaxing the whole frontier
        at once: a later chunk replaces a state's predecessor only by a strictly
        cheaper one, and within a chunk the cheapest, then first generated, wins.
        """
        T, n = self.table, self.lg.n_vertices
        self.budget.check_time()
        arcs, hv, w, lab = self.lg.arcs_of(fv)
        self.stats["arcs"] += hv.size
        nc = np.repeat(fc, arcs)
        ng = np.repeat(fg, arcs)
        ng += w
        moved = np.flatnonzero(lab)
        if moved.size:
            nc[moved] = self.classes.product(nc[moved], lab[moved], self.lg.labels.words,
                                             check=self.budget.check_time)
        slots = T.slots(nc, hv, len(self.classes))
        better = np.flatnonzero(ng < T.dist[slots])
        # tail of each improving arc: arcs are grouped by tail, in frontier order
        src = np.searchsorted(np.cumsum(arcs), better, side="right")
        hv, nc, ng, slots = hv[better], nc[better], ng[better], slots[better]
        nf = ng + self.h(hv)
        if self.max_cost < np.inf:
            ok = nf <= self.max_cost * (1 + 1e-12)
            src, hv, nc, ng, nf, slots = src[ok], hv[ok], nc[ok], ng[ok], nf[ok], slots[ok]
        # one candidate per state: the cheapest, then the first generated
        order = np.lexsort((ng, nc * n + hv))
        ss = slots[order]
        first = np.ones(ss.shape[0], bool)
        first[1:] = ss[1:] != ss[:-1]
        pick = order[first]
        src, hv, nc, ng, nf, slots = (src[pick], hv[pick], nc[pick], ng[pick], nf[pick],
                                      slots[pick])
        T.dist[slots], T.pv[slots], T.pc[slots] = ng, fv[src], fc[src]
        self._seen[hv] = True
        nb = np.maximum(np.floor(nf / self.delta).astype(np.int64), b)
        now = nb == b
        if not now.all():
            later = ~now
            lb, lc, lv, lg_ = nb[later], nc[later], hv[later], ng[later]
            for bb in np.unique(lb).tolist():
                m = lb == bb
                self._push(pending, heap, bb, lc[m], lv[m], lg_[m])
        return nc[now], hv[now], ng[now]

    def _push(self, pending, heap, b, c, v, g) -> None:
        self._queued += c.shape[0]
        self.budget.check_states(self._queued, "queued states")
        lst = pending.get(b)
        if lst is None:
            pending[b] = lst = []
            heapq.heappush(heap, b)
        lst.append((c, v, g))

    def _apply_cap(self, fc, fv, fg, counts):
        """Keep states already expanded, and new ones while their vertex has room."""
        T = self.table
        slots = T.slots(fc, fv)
        old = T.done[slots]
        order = np.lexsort((fc, fg, fv))
        fvs = fv[order]
        start = np.r_[0, np.flatnonzero(fvs[1:] != fvs[:-1]) + 1]
        new_sorted = (~old[order]).astype(np.int64)
        run = np.cumsum(new_sorted)
        base = np.repeat(run[start] - new_sorted[start], np.diff(np.r_[start, fvs.size]))
        rank = run - base                                   # 1-based rank of new states
        keep_sorted = old[order] | (counts[fvs] + rank <= self.cap)
        keep = np.zeros(fv.size, bool)
        keep[order] = keep_sorted
        newly = keep & ~old
        np.add.at(counts, fv[newly], 1)
        T.done[slots[newly]] = True
        return fc[keep], fv[keep], fg[keep]

    def _emit(self, at_goal: set, limit: float):
        """Yield the final goal classes below ``limit``, in cost-then-shortlex order."""
        if not at_goal:
            return
        items = sorted((self.cost(c), c) for c in at_goal)
        out = []
        i = 0
        while i < len(items):
            c0 = items[i][0]
            tol = 1e-9 * max(1.0, abs(c0))
            j = i
            while j < len(items) and items[j][0] <= c0 + tol:
                j += 1
            if c0 + tol >= limit:
                break
            group = sorted(items[i:j], key=lambda it: self.classes.sort_key(it[1]))
            out.extend(group)
            i = j
        for cost, c in out:
            at_goal.discard(c)
            if self.skip_identity and c == 0:
                continue
            yield c, cost
