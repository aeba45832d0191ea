"""Todd–Coxeter coset enumeration: HLT with lookahead, and Felsch, as a resumable runner.

:class:`CosetEnumeration` enumerates the cosets of a subgroup H = <words> in G = <X | R>
(Sims, *Computation with Finitely Presented Groups*, ch. 5; Holt, Eick & O'Brien,
*Handbook of Computational Group Theory*, §5.1–5.3; the strategies of Havas' ACE):

``'hlt'``
    Haselgrove–Leech–Trotter: cosets are taken in order and every relator is traced at each
    (``scan and fill``), defining the cosets a trace needs. When the table is full, a
    *lookahead* pass traces every relator at every coset without defining any, to find
    coincidences and free rows; only when that frees none does the run stop at
    ``max_cosets``.
``'felsch'``
    A coset is defined only at the first undefined entry of the table, and every deduction
    is traced through all cyclic conjugates of the relators that start with its letter
    (``scan and deduce``): fewer cosets, more scanning.
``'auto'``
    HLT while it has defined at most :data:`AUTO_SWITCH` cosets (small enumerations, where
    it is the fastest), then Felsch on the same table after a lookahead pass (HLT's
    definitions grow the table 10 to 30 times past the index on M12 and F(2,7): Felsch
    finishes them 3 to 5 times sooner).

Coincidences are processed by Holt's union–find routine (the queue is kept between runs, so
a budget can stop it); dead rows are compacted away when the table is full and at the end.
The finished table is renumbered, verified by separate code and returned as a
:class:`~fpgroups.cosets.CosetTable`: an enumeration stopped by a bound never reports an
index.

The table lives in one Python list per column while it is built (the hot loops index
lists of ints, which CPython does faster than numpy scalars) and becomes an int32 numpy
array at the end; memory is about ``40 * 2 * n_generators`` bytes a row.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b | a^2, b^3, (a b)^5>")
>>> enumerate_cosets(P).index
60
>>> enumerate_cosets(P, ["a", "b"]).index
1
>>> E = CosetEnumeration(P, strategy="felsch")
>>> E.run(max_seconds=10); E.finished, E.result().index
(True, 60)
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .._runner import OutOfBudget, Runner
from ..errors import EnumerationBudgetError, InvalidArgumentError, VerificationError
from ..presentation import Presentation, WordInput
from ..words import Word
from .table import CHECKS, ENUMERATED, CosetCertificate, CosetTable, column_of

__all__ = ["CosetEnumeration", "enumerate_cosets", "MAX_COSETS", "MAX_ENTRIES", "STRATEGIES"]

#: Default bound on the table's rows (live and dead before compaction): 4 * 10^6 rows of
#: two generators take about 0.7 GB while building.
MAX_COSETS = 4_000_000

#: Default bound on the table's entries (rows times 2 * generators): with more generators
#: the default row bound shrinks to keep the table within about 1.5 GB.
MAX_ENTRIES = 16_000_000

STRATEGIES = ("auto", "hlt", "felsch")

#: Cosets HLT may define under ``strategy='auto'`` before the run goes on with Felsch.
AUTO_SWITCH = 4_000

#: Most deductions kept waiting in Felsch's stack; beyond it they are dropped and a full
#: scan of the table before the end finds what they would have (ACE's ``dsiz``).
_DEDUCTION_STACK = 200_000


class _Full(Exception):
    """Raised by a definition when the table has ``max_cosets`` rows."""


class CosetEnumeration(Runner):
    """The Todd–Coxeter runner (see the module's notes for the strategies).

    Parameters
    ----------
    presentation : Presentation
    subgroup : sequence of words
        Generators of H (text, letters or Words in the presentation's generators).
    strategy : {'auto', 'hlt', 'felsch'}
    max_cosets : int, optional
        Most rows of the table (the runner's own bound, ``stopped_by='max_cosets'``);
        default :data:`MAX_COSETS`, and at most :data:`MAX_ENTRIES` entries.

    Attributes
    ----------
    steps : int
        Cosets scanned (HLT) or defined (Felsch), and lookahead passes' cosets.
    defined, coincidences, max_active : int
        Cosets defined, found equal to others, and alive at the peak.

    Examples
    --------
    >>> import fpgroups as fg
    >>> E = CosetEnumeration(fg.Presentation.parse("<a, b | a^2, b^3, (a b)^7, [a, b]^4>"))
    >>> E.run(max_seconds=30)
    >>> E.stopped_by, E.result().index
    ('finished', 168)
    >>> E = CosetEnumeration(fg.Presentation.parse("<a, b | a b a^-1 b^-1>"), max_cosets=100)
    >>> E.run(max_seconds=5); E.stopped_by
    'max_cosets'
    >>> E.result()
    Traceback (most recent call last):
    ...
    fpgroups.errors.EnumerationBudgetError: coset enumeration stopped by max_cosets=100 ...
    """

    def __init__(self, presentation: Presentation, subgroup: Sequence[WordInput] = (), *,
                 strategy: str = "auto", max_cosets: int | None = None):
        super().__init__()
        if not isinstance(presentation, Presentation):
            raise InvalidArgumentError("presentation must be an fpgroups.Presentation, got "
                                       f"{type(presentation).__name__}")
        if strategy not in STRATEGIES:
            raise InvalidArgumentError(f"strategy must be one of {', '.join(STRATEGIES)}, got "
                                       f"{strategy!r}")
        if max_cosets is None:
            ncols = max(1, 2 * presentation.n_generators)
            max_cosets = max(1, min(MAX_COSETS, MAX_ENTRIES // ncols))
        if isinstance(max_cosets, bool) or not isinstance(max_cosets, int) or max_cosets < 1:
            raise InvalidArgumentError(f"max_cosets must be a positive integer, got "
                                       f"{max_cosets!r}")
        if isinstance(subgroup, (str, Word)):
            subgroup = [subgroup]
        try:
            words = tuple(presentation.word(w) for w in subgroup)
        except TypeError:
            raise InvalidArgumentError(f"subgroup must be a sequence of words, got "
                                       f"{subgroup!r}") from None
        self.presentation = presentation
        self.subgroup = words
        self.strategy = "hlt" if strategy == "auto" else strategy
        self._auto = strategy == "auto"
        self.max_cosets = max_cosets
        ncols = 2 * presentation.n_generators
        self._ncols = ncols
        # a generator with a relator x^2 is an involution: its inverse's column is its own
        # (ACE does the same), so the relator x^2 holds by construction and is dropped
        invol = {abs(r[0]) for r in (rel.cyclically_reduce() for rel in presentation.relators)
                 if len(r) == 2 and r[0] == r[1]}
        self._inv = [x if x // 2 + 1 in invol else x ^ 1 for x in range(ncols)]
        self._shadows = [2 * i - 1 for i in sorted(invol)]    # columns filled at the end
        self._active = [x for x in range(ncols) if x not in self._shadows]

        def columns(w: Word) -> tuple[int, ...]:
            return tuple(self._inv[x - 1] if x // 2 + 1 in invol and x % 2 else x
                         for x in map(column_of, w))
        rels: list[tuple[int, ...]] = []
        for rel in presentation.relators:
            core = rel.cyclically_reduce()
            if core and not (len(core) == 2 and core[0] == core[1] and abs(core[0]) in invol):
                rels.append(columns(core))
        rels.sort(key=len)
        self._subs = [columns(w) for w in words if w]
        self._cols: list[list[int]] = [[] for _ in range(ncols)]
        self._rel_columns = rels
        self._rot_cache: list[list[tuple]] | None = None     # built when Felsch first needs it
        self._rels = [self._trace(r) for r in rels]
        # cosets per step: about 20,000 letters traced, so the clock is read often enough
        # to keep a budget within a few milliseconds whatever the relators' length
        self._batch = max(1, min(256, 20_000 // max(1, sum(map(len, rels)))))
        self._subs = [self._trace(w) for w in self._subs]
        self._cap = 0
        self._p: list[int] = []
        self._n = 0                 # rows in use (live and dead)
        self._queue: list[int] = []  # coincidence queue (dead cosets to process)
        self._qpos = 0
        self._deductions: list[tuple[int, int]] = []
        self._dropped = False       # deductions were dropped: a full scan is owed
        self._c = 0                 # HLT: next coset to scan; Felsch: first row with a hole
        self._phase = "start"       # start -> main -> close -> done
        self._full = False
        self._table: CosetTable | None = None
        self._la: int | None = None     # position of a lookahead pass under way
        self._la_then = ""
        self._la_before = 0
        self.defined = 0
        self.coincidences = 0
        self.max_active = 0
        self._grow(1)
        self._new_row()             # coset 0, the subgroup

    # -- the runner ------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        """True when the table is complete and verified (:meth:`result` gives it)."""
        return self._phase == "done"

    @property
    def active(self) -> int:
        """Cosets alive now."""
        return self._n - self.coincidences

    def _bound(self) -> str | None:
        return "max_cosets" if self._full else None

    def _step(self) -> None:
        if self._qpos < len(self._queue):
            self._process_queue()
        if self._la is not None:
            self._lookahead(self._la_then)      # a pass a budget stopped: finish it first
            return
        units = self._steps_left()
        units = self._batch if units is None else max(1, min(self._batch, units))
        try:
            if self._phase == "start":
                for w in self._subs:
                    self._scan_fill(0, w)
                self._phase = "main"
                self._process_deductions()
            elif self._phase == "main":
                if self.strategy == "hlt":
                    self._hlt(units)
                else:
                    self._felsch(units)
            elif self._phase == "close":
                self._close()
        except _Full:
            self._on_full()

    def result(self) -> CosetTable:
        """Return the verified :class:`CosetTable` of a finished enumeration.

        Raises
        ------
        EnumerationBudgetError
            When the enumeration has not finished (it never reports an index then).
        """
        if self._table is None:
            why = {"time": "its time budget", "steps": "its step budget",
                   "max_cosets": f"max_cosets={self.max_cosets}"}.get(
                       self.stopped_by or "", "not having been run to the end")
            raise EnumerationBudgetError(
                f"coset enumeration stopped by {why} with {self.active} cosets alive and "
                "no index (an unfinished table bounds nothing)", self,
                f"max_cosets={self.max_cosets}" if self.stopped_by == "max_cosets"
                else str(self.stopped_by))
        return self._table

    # -- the table -------------------------------------------------------------------
    def _grow(self, need: int) -> None:
        cap = max(need, min(self.max_cosets, max(1024, 2 * self._cap)))
        extra = cap - self._cap
        if extra > 0:
            pad = [-1] * extra
            for col in self._cols:
                col.extend(pad)
            self._cap = cap

    def _new_row(self) -> int:
        d = self._n
        if d >= self.max_cosets:
            raise _Full
        if d >= self._cap:
            self._grow(d + 1)
        self._p.append(d)
        self._n = d + 1
        self.defined += 1
        active = d + 1 - self.coincidences
        if active > self.max_active:
            self.max_active = active
        return d

    def _define(self, c: int, x: int) -> int:
        d = self._new_row()
        self._cols[x][c] = d
        self._cols[self._inv[x]][d] = c
        if self.strategy == "felsch":
            self._push(c, x)
        return d

    def _push(self, c: int, x: int) -> None:
        if len(self._deductions) < _DEDUCTION_STACK:
            self._deductions.append((c, x))
        else:
            self._dropped = True

    # -- scanning --------------------------------------------------------------------
    def _rotations(self) -> list[list[tuple]]:
        """Return, per column, the traces of the relators' cyclic conjugates starting there.

        Built on first use (Felsch only): quadratic in the relators' lengths, which on
        relators of a few hundred letters costs a good part of a small budget.
        """
        if self._rot_cache is None:
            rot: list[list[tuple]] = [[] for _ in range(self._ncols)]
            seen: set[tuple[int, ...]] = set()
            for r in self._rel_columns:
                rinv = tuple(self._inv[x] for x in reversed(r))
                for w in (r, rinv):
                    for k in range(len(w)):
                        t = w[k:] + w[:k]
                        if t not in seen:
                            seen.add(t)
                            rot[t[0]].append(self._trace(t))
            self._rot_cache = rot
        return self._rot_cache

    def _trace(self, r: tuple[int, ...]) -> tuple:
        """Return ``(r, forward columns, backward columns)``: the lists a scan indexes."""
        cols = self._cols
        return (r, [cols[x] for x in r], [cols[self._inv[x]] for x in r])

    def _scan_fill(self, c: int, tr: tuple) -> None:
        """Trace a relator at c forwards and backwards, defining cosets until it closes (HLT)."""
        r, fwd, bwd = tr
        f = b = c
        i, j = 0, len(r) - 1
        while True:
            while i <= j:
                t = fwd[i][f]
                if t < 0:
                    break
                f = t
                i += 1
            else:
                if f != b:
                    self._coincidence(f, b)
                return
            while j >= i:
                t = bwd[j][b]
                if t < 0:
                    break
                b = t
                j -= 1
            else:
                self._coincidence(f, b)
                return
            if i == j:
                fwd[i][f] = b
                bwd[i][b] = f
                if self.strategy == "felsch":
                    self._push(f, r[i])
                return
            f = self._define(f, r[i])
            i += 1

    def _scan_deduce(self, c: int, tr: tuple) -> None:
        """Trace a relator at c, defining nothing: a one-letter gap is a deduction."""
        r, fwd, bwd = tr
        f = c
        i = 0
        for col in fwd:
            t = col[f]
            if t < 0:
                break
            f = t
            i += 1
        else:
            if f != c:
                self._coincidence(f, c)
            return
        b = c
        j = len(r) - 1
        while j >= i:
            t = bwd[j][b]
            if t < 0:
                break
            b = t
            j -= 1
        else:
            self._coincidence(f, b)
            return
        if i == j:
            fwd[i][f] = b
            bwd[i][b] = f
            self._push(f, r[i])

    # -- coincidences (Holt, Handbook of CGT, §5.1.3) -----------------------------------
    def _rep(self, c: int) -> int:
        p = self._p
        r = c
        while p[r] != r:
            r = p[r]
        while p[c] != r:
            p[c], c = r, p[c]
        return r

    def _merge(self, k: int, m: int) -> None:
        k, m = self._rep(k), self._rep(m)
        if k == m:
            return
        if k > m:
            k, m = m, k
        self._p[m] = k
        self._queue.append(m)
        self.coincidences += 1

    def _coincidence(self, a: int, b: int) -> None:
        self._merge(a, b)
        self._process_queue()

    def _process_queue(self) -> None:
        cols = self._cols
        inv = self._inv
        queue = self._queue
        rep = self._rep
        merge = self._merge
        felsch = self.strategy == "felsch"
        active = self._active
        while self._qpos < len(queue):
            if self._qpos & 1023 == 1023:
                self._check_budget()    # between items: the queue resumes on the next run
            e = queue[self._qpos]
            for x in active:
                colx = cols[x]
                f = colx[e]
                if f >= 0:
                    colinv = cols[inv[x]]
                    colinv[f] = -1
                    e1 = rep(e)
                    f1 = rep(f)
                    if colx[e1] >= 0:
                        merge(f1, colx[e1])
                    elif colinv[f1] >= 0:
                        merge(e1, colinv[f1])
                    else:
                        colx[e1] = f1
                        colinv[f1] = e1
                        if felsch:
                            self._push(e1, x)
            self._qpos += 1
        queue.clear()
        self._qpos = 0

    # -- HLT -------------------------------------------------------------------------
    def _hlt(self, units: int) -> None:
        p = self._p
        cols = self._cols
        rels = self._rels
        scan = self._scan_fill
        active = self._active
        done = 0
        if self._auto and self.defined > AUTO_SWITCH:
            self._lookahead("switch")
            return
        while done < units:
            c = self._c
            if c >= self._n:
                self._phase = "close"
                return
            if p[c] == c:
                for r in rels:
                    scan(c, r)
                    if p[c] != c:
                        break
                else:
                    for x in active:
                        if cols[x][c] < 0:
                            self._define(c, x)
            self._c = c + 1
            done += 1
            self.steps += 1

    def _on_full(self) -> None:
        """Make room in a full table: trace every relator everywhere, then compact."""
        self._lookahead("full")

    def _lookahead(self, then: str) -> None:
        """Trace every relator at every live coset without defining, then act on ``then``.

        Resumable: a budget that stops the pass keeps its position (``_la``), and the next
        step goes on from there before doing ``then`` ('switch' to Felsch, make room in a
        'full' table, or rescan after a failed 'close').
        """
        if self._la is None:
            self._la = 0
            self._la_then = then
            self._la_before = self.active
        p = self._p
        rels = self._rels
        scan = self._scan_deduce
        strategy, self.strategy = self.strategy, "lookahead"   # no deduction stack here
        try:
            batch = self._batch
            c = self._la
            while c < self._n:
                if c % batch == 0:
                    self._la = c
                    self.steps += batch
                    self._check_budget()
                if p[c] == c:
                    for r in rels:
                        scan(c, r)
                        if p[c] != c:
                            break
                c += 1
            if p[0] == 0:
                for w in self._subs:
                    scan(0, w)
        finally:
            self.strategy = strategy
        self._la = None
        then = self._la_then
        if then != "switch":
            self._deductions.clear()
            self._dropped = False
        if self._qpos < len(self._queue):
            self._process_queue()
        self._compact()
        if then == "switch":
            self.strategy = "felsch"
            self._c = 0
        elif then == "full":
            if self.active >= self._la_before and self._n >= self.max_cosets:
                self._full = True
        else:
            self._c = 0
            self._phase = "main"

    def _compact(self) -> None:
        """Renumber the live cosets 0..active-1 in order, dropping the dead rows."""
        if self._qpos < len(self._queue):
            return      # coincidences pending (a budget stopped them): compact later
        p = self._p
        n = self._n
        live = [c for c in range(n) if p[c] == c]
        if len(live) == n:
            return
        new = [-1] * n
        for k, c in enumerate(live):
            new[c] = k
        for col in self._cols:
            vals = [col[c] for c in live]
            col[:] = [new[v] if v >= 0 else -1 for v in vals]
            col.extend([-1] * (self._cap - len(live)))
        self._n = len(live)
        self._p = list(range(self._n))
        self.coincidences = 0
        # the next coset to scan: the first live coset at or after the old one
        c = self._c
        self._c = sum(1 for d in live if d < c) if c < n else self._n
        self._deductions = [(new[c], x) for c, x in self._deductions if new[c] >= 0]

    # -- Felsch ----------------------------------------------------------------------
    def _felsch(self, units: int) -> None:
        done = 0
        while done < units:
            self._process_deductions()
            hole = self._first_hole()
            if hole is None:
                self._phase = "close"
                return
            c, x = hole
            self._define(c, x)
            done += 1
            self.steps += 1
        self._process_deductions()

    def _first_hole(self) -> tuple[int, int] | None:
        cols = self._cols
        p = self._p
        active = self._active
        c = self._c
        n = self._n
        while c < n:
            if p[c] == c:
                for x in active:
                    if cols[x][c] < 0:
                        self._c = c
                        return c, x
            c += 1
        self._c = c
        return None

    def _process_deductions(self) -> None:
        while True:
            self._drain_deductions()
            if not (self._subs and self._p[0] == 0):
                return
            for w in self._subs:     # the subgroup's generators at coset 0, again
                self._scan_deduce(0, w)
            if not self._deductions:
                return

    def _drain_deductions(self) -> None:
        stack = self._deductions
        if not stack:
            return
        p = self._p
        cols = self._cols
        inv = self._inv
        rot = self._rotations()
        scan = self._scan_deduce
        count = 0
        while stack:
            count += 1
            if count & 31 == 0:
                self._check_budget()    # the stack is kept: the next run goes on with it
            c, x = stack.pop()
            if p[c] != c:
                continue
            try:
                for r in rot[x]:
                    scan(c, r)
                    if p[c] != c:
                        break
                d = cols[x][c]
                if d >= 0 and p[d] == d:
                    for r in rot[inv[x]]:
                        scan(d, r)
                        if p[d] != d:
                            break
            except OutOfBudget:
                stack.append((c, x))    # stopped inside a coincidence: trace it again later
                raise

    # -- the end ---------------------------------------------------------------------
    def _close(self) -> None:
        """Finish a table with no hole: compact and verify (a relator failing: scan everything)."""
        if self._qpos < len(self._queue):
            self._process_queue()
        self._compact()
        n = self._n
        cols = self._cols
        table = np.array([cols[x - 1][:n] if x in self._shadows else cols[x][:n]
                          for x in range(self._ncols)], dtype=np.int64).T.copy()
        if not self._ncols:     # no generators: one coset, a table of shape (1, 0)
            table = np.zeros((n, 0), dtype=np.int64)
        if (table < 0).any():
            self._c = 0     # cannot be complete after a coincidence: fill the holes again
            self._phase = "main"
            return
        cert = CosetCertificate(n, CHECKS, self.strategy, self.defined, self.max_active,
                                self.defined - n)
        try:    # CosetTable re-checks the table with verify_table (once: it was run twice)
            self._table = CosetTable(self.presentation, self.subgroup, table, certificate=cert)
            object.__setattr__(self._table, "provenance", ENUMERATED)
        except VerificationError as err:
            if err.check not in ("relator", "subgroup"):
                raise
            self._lookahead("close")    # a relator fails somewhere: trace them all
            return
        self._phase = "done"


def enumerate_cosets(P: Presentation, subgroup: Sequence[WordInput] = (), *,
                     strategy: str = "auto", max_cosets: int | None = None,
                     max_seconds: float | None = None, progress=None) -> CosetTable:
    """Enumerate the cosets of ``<subgroup>`` in P; return the verified, complete table.

    Parameters
    ----------
    P : Presentation
    subgroup : sequence of words, optional
        Generators of H (text like ``"a b"``, letter lists or Words); empty: H = 1, and the
        table is the regular representation.
    strategy : {'auto', 'hlt', 'felsch'}
    max_cosets : int, optional
        Most rows of the table (default :data:`MAX_COSETS`, and at most :data:`MAX_ENTRIES`
        entries).
    max_seconds : float, optional
        Wall-clock budget (None: no bound but ``max_cosets``).
    progress : callable, optional
        Called with the runner about 5 times a second.

    Returns
    -------
    CosetTable

    Raises
    ------
    EnumerationBudgetError
        When ``max_cosets`` or ``max_seconds`` stops the enumeration (``partial`` is the
        resumable runner); no index is reported then.
    InvalidArgumentError, UnknownGeneratorError, InvalidWordError
        On a bad strategy or bound, or a subgroup word not in P's generators.

    Examples
    --------
    >>> import fpgroups as fg
    >>> P = fg.Presentation.parse("<a, b | a^3, b^3, (a b)^2>")
    >>> enumerate_cosets(P, ["a"], max_seconds=5).index
    4
    >>> enumerate_cosets(P, ["c"])
    Traceback (most recent call last):
    ...
    fpgroups.errors.UnknownGeneratorError: unknown generator 'c' ...
    """
    E = CosetEnumeration(P, subgroup, strategy=strategy, max_cosets=max_cosets)
    E.run_until(None, max_seconds, progress)
    if not E.finished:
        budget = (f"max_seconds={max_seconds}" if E.stopped_by == "time"
                  else f"max_cosets={E.max_cosets}")
        raise EnumerationBudgetError(
            f"coset enumeration stopped by {budget} with {E.active} cosets alive and no "
            "index (an unfinished table bounds nothing)", E, budget)
    return E.result()
