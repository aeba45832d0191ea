"""Homotopy classes interned to integers, with the identity decided by a solver.

A class is an element of the space's group. :class:`ClassTable` gives each element met
by the search one integer id (0 is the identity) and memoizes the product ``class *
arc label``. How identity is decided depends on what the solver proves:

- ``'canonical'`` (canonical and complete solver: free reduction, a confluent rewriting
  system): normal forms are dictionary keys; distinct ids are distinct elements.
- ``'bucketed'`` (complete, not canonical: Dehn's algorithm on a certified
  presentation): words are bucketed by their abelianization image (an exact integer
  invariant) and compared with ``solver.equal`` inside a bucket; distinct ids are
  proven distinct elements.
- ``'keyed'`` (a solver with ``class_key(word)`` and ``extend_key(key, word)``, such as
  :class:`topo.coordination.keys.BraidKeySolver`): classes are dictionary entries of
  their canonical keys, and ``class * label`` extends the class's key by the label's
  letters (no word is reduced); the stored word of a class is the first word met for it
  (a representative, not a normal form). Distinct keys are proven distinct classes;
  ties are broken by the solver's ``key_order(key)`` (or the keys themselves).
- ``'unproven'`` (incomplete solver): as 'bucketed', but ``equal`` may answer None
  ("not shown"); two ids are then *not proven* distinct, and :meth:`proven_distinct`
  says so for that pair. Never silently merged, never silently claimed distinct. A
  solver from the front door carries a separation oracle: its ``equal`` answers False
  with a separating quotient (a homomorphism to a finite or abelian group) wherever it
  finds one, so most pairs are proven distinct even here.

Examples
--------
>>> import fpgroups as fg
>>> P = fg.Presentation.parse("<a, b>")
>>> t = ClassTable(fg.word_problem(P))
>>> t.mode, t.intern(P.word("a b B")), t.intern(P.word("a")), t.intern(P.word("b"))
('canonical', 1, 1, 2)
>>> t.proven_distinct(1, 2)
True
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

import fpgroups as fg
from fpgroups import Word
from fpgroups.solvers.base import Solver

__all__ = ["ClassTable", "abelian_key_matrix"]


def abelian_key_matrix(presentation) -> np.ndarray:
    """Return integer rows ``K`` with ``K @ e(r) = 0`` for every relator ``r``.

    Here ``e`` is the vector of exponent sums. ``K @ e(w)`` is then an invariant of the
    element of ``w`` (the image in the torsion-free part of the abelianization, up to a
    change of basis).

    Examples
    --------
    >>> import fpgroups as fg
    >>> abelian_key_matrix(fg.Presentation.parse("<a, b | a b a^-1 b^-1 a>")).tolist()
    [[0, 1]]
    """
    # the free coordinates of the Smith-form map onto the abelianization (integer
    # arithmetic of our own: no sympy import, which took longer than a whole search)
    moduli, images = fg.abelianization_map(presentation)
    free = [i for i, m in enumerate(moduli) if m == 0]
    rows = [[images[g][i] for g in range(presentation.n_generators)] for i in free]
    return np.array(rows, dtype=np.int64).reshape(len(rows), presentation.n_generators)


class ClassTable:
    """Interned group elements met by a search (see the module docstring).

    Parameters
    ----------
    solver : fpgroups.Solver
        Decides identity; its presentation's generators are the label letters.
    """

    def __init__(self, solver: Solver):
        self.solver = solver
        if callable(getattr(solver, "class_key", None)) and \
                callable(getattr(solver, "extend_key", None)):
            self.mode = "keyed"
        elif solver.canonical and solver.complete is True:
            self.mode = "canonical"
        elif solver.complete is True:
            self.mode = "bucketed"
        else:
            self.mode = "unproven"
        self.n_generators = solver.presentation.n_generators
        self.normal_forms: list[Word] = []
        self._by_nf: dict[Word, int] = {}
        self._buckets: dict[tuple, list[int]] = {}
        self._unproven: set[tuple[int, int]] = set()
        self._product: dict[int, int] = {}
        self._key = None if self.mode in ("canonical", "keyed") else abelian_key_matrix(
            solver.presentation)
        self.keys: list = []                     # 'keyed' mode: the key of each class
        self._by_key: dict = {}
        self.intern(Word())

    def __len__(self) -> int:
        return len(self.normal_forms)

    def intern(self, word: Word) -> int:
        """Return the id of the element of ``word`` (a new id if no known element equals it)."""
        if self.mode == "keyed":
            return self._intern_key(self.solver.class_key(word), word)  # type: ignore
        nf = self.solver.normal_form(word)
        known = self._by_nf.get(nf)
        if known is not None:
            return known
        if self.mode != "canonical":
            key = tuple((self._key @ np.array(word.exponent_sums(self.n_generators),
                                              dtype=np.int64)).tolist())
            mates = self._buckets.setdefault(key, [])
            new_id = len(self.normal_forms)
            pending = []
            for other in mates:
                same = self.solver.equal(self.normal_forms[other], nf)
                if same is True:
                    self._by_nf[nf] = other
                    return other
                if same is None:
                    pending.append(other)
            self._unproven.update((min(o, new_id), max(o, new_id)) for o in pending)
            mates.append(new_id)
        new_id = len(self.normal_forms)
        self.normal_forms.append(nf)
        self._by_nf[nf] = new_id
        return new_id

    def _intern_key(self, key, word: Word) -> int:
        """Return the id of the class of ``key`` ('keyed' mode), ``word`` representing it."""
        known = self._by_key.get(key)
        if known is not None:
            return known
        new_id = len(self.normal_forms)
        self.normal_forms.append(word)
        self.keys.append(key)
        self._by_key[key] = new_id
        return new_id

    def proven_distinct(self, i: int, j: int) -> bool | None:
        """Tell whether ids ``i`` and ``j`` are proven to be different elements.

        True when they are; None when the solver could not decide (only in 'unproven'
        mode); False when ``i == j``.
        """
        if i == j:
            return False
        return None if (min(i, j), max(i, j)) in self._unproven else True

    def product(self, classes: np.ndarray, labels: np.ndarray, label_words,
                check: Callable[[], None] | None = None) -> np.ndarray:
        """Ids of ``class * label`` for arrays of class and label ids (memoized).

        ``check`` (a budget's time check) is called before every 64th new product.
        """
        keys = classes.astype(np.int64) * (1 << 32) + labels
        uniq, inv = np.unique(keys, return_inverse=True)
        out = np.empty(uniq.shape[0], np.int64)
        memo = self._product
        fresh = 0
        for j, key in enumerate(uniq.tolist()):
            c = memo.get(key)
            if c is None:
                if check is not None and not fresh & 63:
                    check()
                fresh += 1
                cls, lab = divmod(key, 1 << 32)
                if self.mode == "keyed":
                    c = memo[key] = self._intern_key(
                        self.solver.extend_key(self.keys[cls], label_words[lab]),  # type: ignore
                        self.normal_forms[cls] * label_words[lab])
                else:
                    c = memo[key] = self.intern(self.normal_forms[cls] * label_words[lab])
            out[j] = c
        return out[inv.reshape(-1)]

    def sort_key(self, c: int) -> tuple:
        """Return the deterministic tie-break key between equal-cost classes.

        It is the shortlex order of the normal form (shorter first, then lexicographic
        on the letters as signed integers); in 'keyed' mode the order of the keys
        (canonical, so it does not depend on the search).
        """
        if self.mode == "keyed":
            order = getattr(self.solver, "key_order", None)
            return (0, order(self.keys[c]) if order is not None else self.keys[c])
        return self.normal_forms[c].shortlex_key()
