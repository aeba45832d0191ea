"""Arc labels: the letters each arc of a graph picks up in a space, interned to ids.

An arc's label is the word of its straight segment, from the space's vectorized
``segment_words``. Labels are interned: id 0 is the empty word (most arcs), other ids
index :attr:`LabelTable.words`. :class:`LabelledGraph` pairs a graph with a space:
for a :class:`~planning.graphs.Graph` all labels are computed once, in one call (for a
symmetric graph only one arc per edge is sent to the space, the reverse arc getting the
inverse word); for a :class:`~planning.joint.JointGraph` labels are computed for the
arcs of each newly expanded vertex, in one call per batch, and cached together with the
arcs themselves (a joint vertex is expanded once per class that reaches it: the arcs
are generated and labelled only the first time).

Examples
--------
>>> import numpy as np
>>> t = LabelTable(3)
>>> t.intern_csr(np.array([0, 0, 1, 3]), np.array([2, 1, -3])).tolist()
[0, 1, 2]
>>> t.words[2]
Word([1, -3])
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from fpgroups import Word
from .errors import InvalidSpaceError, NotAGraphError
from .graphs import Graph
from .joint import JointGraph

if TYPE_CHECKING:
    from topo.space import Space

__all__ = ["LabelTable", "LabelledGraph"]

#: segments per call to the space when labelling under a time budget
_LABEL_CHUNK = 1 << 17


class LabelTable:
    """Interned arc words over ``n_generators`` generators (id 0 = empty word)."""

    def __init__(self, n_generators: int):
        self.n_generators = int(n_generators)
        self.words: list[Word] = [Word()]
        self._ids: dict[tuple, int] = {(): 0}
        G = self.n_generators
        self._base = 2 * G + 1
        self._max_len = max(1, int(62 * math.log(2) / math.log(self._base + 1)) - 2)
        self._key_ids: dict[int, int] = {}

    def __len__(self) -> int:
        return len(self.words)

    def intern(self, letters) -> int:
        """Id of a letter sequence (freely reduced first)."""
        w = Word(letters)
        i = self._ids.get(w.letters)
        if i is None:
            i = self._ids[w.letters] = len(self.words)
            self.words.append(w)
        return i

    def inverse_ids(self) -> np.ndarray:
        """``inv[i]`` is the id of the inverse of label ``i`` (interning as needed)."""
        return np.array([self.intern(w.inverse()) for w in list(self.words)], np.int64)

    def intern_csr(self, offsets: np.ndarray, letters: np.ndarray) -> np.ndarray:
        """Ids of the segments ``letters[offsets[k]:offsets[k + 1]]`` (vectorized).

        Raises
        ------
        InvalidSpaceError
            If the space's offsets are empty or a letter is outside ``+-1..n_generators``.
        """
        offsets = np.asarray(offsets, dtype=np.int64)
        letters = np.asarray(letters, dtype=np.int64)
        m = offsets.shape[0] - 1
        if m < 0:
            raise InvalidSpaceError("segment offsets must have at least one entry")
        lengths = np.diff(offsets)
        G = self.n_generators
        if letters.size and (np.any(letters == 0) or np.abs(letters).max() > G):
            bad = int(letters[(letters == 0) | (np.abs(letters) > G)][0])
            raise InvalidSpaceError(f"the space returned letter {bad}, outside +-1..{G}", bad)
        ids = np.zeros(m, np.int64)
        short = (lengths > 0) & (lengths <= self._max_len)
        if short.any():
            B = self._base
            in_short = np.repeat(short, lengths)
            codes = letters[in_short] + G                      # 0..2G, G never used
            short_len = lengths[short]
            packed_starts = np.cumsum(short_len) - short_len
            pos = np.arange(codes.shape[0]) - np.repeat(packed_starts, short_len)
            keys = np.add.reduceat(codes * np.int64(B) ** pos, packed_starts)
            keys = keys + short_len * np.int64(B) ** self._max_len
            uniq, first, inv = np.unique(keys, return_index=True, return_inverse=True)
            seg_start = offsets[:-1][short][first]
            seg_len = short_len[first]
            out = np.empty(uniq.shape[0], np.int64)
            for j, key in enumerate(uniq.tolist()):
                i = self._key_ids.get(key)
                if i is None:
                    a = int(seg_start[j])
                    i = self._key_ids[key] = self.intern(letters[a:a + int(seg_len[j])].tolist())
                out[j] = i
            ids[short] = out[inv.reshape(-1)]
        for k in np.flatnonzero(lengths > self._max_len).tolist():
            ids[k] = self.intern(letters[offsets[k]:offsets[k + 1]].tolist())
        return ids


class LabelledGraph:
    """A graph together with the labels of its arcs in a space.

    Parameters
    ----------
    graph : Graph or JointGraph
    space : Space
        Its ``presentation`` and ``segment_words(starts, ends)`` are used (and
        ``segment_words_indexed`` when it has one).
    check : callable, optional
        A budget's time check, called between chunks of arcs while a Graph's arcs are
        labelled (it raises to stop); the labels do not depend on it.

    Examples
    --------
    >>> import numpy as np
    >>> import fpgroups as fg
    >>> from planning import grid_graph
    >>> class OneRay:  # crossing x = 0.5 above y = 0.5 from right to left is letter 1
    ...     presentation = fg.Presentation.parse("<u>")
    ...     def segment_words(self, s, e):
    ...         up = (s[:, 1] > .5) & (e[:, 1] > .5)
    ...         sign = np.where(up & (s[:, 0] > .5) & (e[:, 0] < .5), 1,
    ...                         np.where(up & (s[:, 0] < .5) & (e[:, 0] > .5), -1, 0))
    ...         return np.r_[0, np.cumsum(sign != 0)], sign[sign != 0]
    >>> L = LabelledGraph(grid_graph((2, 2), connectivity=4), OneRay())
    >>> src, heads, w, labels = L.expand(np.array([3]))
    >>> heads.tolist(), [L.labels.words[i] for i in labels]
    ([1, 2], [Word([1]), Word([])])
    """

    def __init__(self, graph, space: Space, *, check: Callable[[], None] | None = None):
        if not isinstance(graph, (Graph, JointGraph)):
            raise NotAGraphError("expected a planning Graph or JointGraph, got "
                                 f"{type(graph).__name__}", type(graph).__name__)
        self.graph = graph
        self.space = space
        self.labels = LabelTable(space.presentation.n_generators)
        self.n_vertices = graph.n_vertices
        self._arange = np.arange(1 << 16, dtype=np.int64)
        if isinstance(graph, Graph):
            self._max_degree = int(np.diff(graph.indptr).max()) if graph.n_vertices else 0
        else:
            self._max_degree = graph.max_degree
        self._check = check
        if isinstance(graph, Graph):
            self._arc_labels = self._label_all_arcs(graph).astype(np.int32, copy=False)
        else:
            # per joint vertex, its arcs in a growing flat store (filled on first expansion):
            # a vertex is expanded in many classes, its arcs and labels are computed once
            self._first = np.full(graph.n_vertices, -1, np.int64)   # -1 = not expanded yet
            self._count = np.zeros(graph.n_vertices, np.int64)
            self._heads = np.zeros(0, np.int64)
            self._weights = np.zeros(0)
            self._labels = np.zeros(0, np.int32)
            self._stored = 0

    @property
    def max_degree(self) -> int:
        """An upper bound on the number of arcs leaving a vertex."""
        return self._max_degree

    def _segment_ids(self, starts, ends) -> np.ndarray:
        offsets, letters = self.space.segment_words(starts, ends)
        return self.labels.intern_csr(offsets, letters)

    def _edge_ids(self, g: Graph, tails: np.ndarray, heads: np.ndarray) -> np.ndarray:
        """Return the label ids of the segments ``tails -> heads`` between vertices of ``g``.

        A space with ``segment_words_indexed(points, tails, heads)`` (same result as
        ``segment_words`` on the gathered end points) gets the indices.
        """
        indexed = getattr(self.space, "segment_words_indexed", None)
        if self._check is None or tails.shape[0] <= _LABEL_CHUNK:
            if indexed is None:
                return self._segment_ids(g.positions[tails], g.positions[heads])
            offsets, letters = indexed(g.positions, tails, heads)
            return self.labels.intern_csr(offsets, letters)
        # under a time budget: ask the space chunk by chunk (checking the budget between
        # chunks), then intern the concatenation at once, so ids are the same as unchunked
        parts_o, parts_l, base = [np.zeros(1, np.int64)], [], 0
        for lo in range(0, tails.shape[0], _LABEL_CHUNK):
            self._check()
            t, h = tails[lo:lo + _LABEL_CHUNK], heads[lo:lo + _LABEL_CHUNK]
            if indexed is None:
                offsets, letters = self.space.segment_words(g.positions[t], g.positions[h])
            else:
                offsets, letters = indexed(g.positions, t, h)
            offsets = np.asarray(offsets, dtype=np.int64)
            if offsets.shape != (t.shape[0] + 1,):
                raise InvalidSpaceError(f"segment offsets must have {t.shape[0] + 1} "
                                        f"entries, got {offsets.shape}", offsets.shape)
            parts_o.append(offsets[1:] - offsets[0] + base)
            parts_l.append(np.asarray(letters, dtype=np.int64)[offsets[0]:offsets[-1]])
            base = int(parts_o[-1][-1]) if parts_o[-1].size else base
        self._check()
        return self.labels.intern_csr(np.concatenate(parts_o), np.concatenate(parts_l))

    def _label_all_arcs(self, g: Graph) -> np.ndarray:
        tails = g.tails()
        if not g.symmetric:
            return self._edge_ids(g, tails, g.indices)
        half = np.flatnonzero(tails < g.indices)
        ids = self._edge_ids(g, tails[half], g.indices[half])
        labels = np.zeros(g.n_arcs, np.int32)
        labels[half] = ids
        inv = self.labels.inverse_ids()
        labels[g.reverse_arcs()[half]] = inv[ids]
        return labels

    def expand(self, vertices: np.ndarray):
        """Arcs leaving ``vertices``: ``(src, heads, weights, label_ids)``."""
        vertices = np.asarray(vertices, dtype=np.int64)
        counts, heads, weights, labels = self.arcs_of(vertices)
        return np.repeat(np.arange(vertices.shape[0]), counts), heads, weights, labels

    def arcs_of(self, vertices: np.ndarray):
        """Arcs leaving ``vertices``, grouped by tail in ``vertices`` order.

        Returns
        -------
        counts : int array
            Number of arcs leaving each vertex.
        heads, weights, labels : arrays
            Of all the arcs (labels as int32 ids into :attr:`labels`).
        """
        if isinstance(self.graph, Graph):
            first = self.graph.indptr[vertices]
            counts = self.graph.indptr[vertices + 1] - first
            idx = self._ranges(first, counts)
            return counts, self.graph.indices[idx], self.graph.weights[idx], \
                self._arc_labels[idx]
        fresh = vertices[self._first[vertices] < 0]
        if fresh.size:
            self._store(np.unique(fresh))
        counts = self._count[vertices]
        idx = self._ranges(self._first[vertices], counts)
        return counts, self._heads[idx], self._weights[idx], self._labels[idx]

    def _ranges(self, first: np.ndarray, counts: np.ndarray) -> np.ndarray:
        """Concatenation of ``range(first[i], first[i] + counts[i])``."""
        ends = np.cumsum(counts)
        total = int(ends[-1]) if ends.size else 0
        if total > self._arange.shape[0]:
            self._arange = np.arange(max(total, 2 * self._arange.shape[0]), dtype=np.int64)
        idx = np.repeat(first - (ends - counts), counts)
        idx += self._arange[:total]
        return idx

    def _store(self, new: np.ndarray) -> None:
        """Generate, label and append the arcs of joint vertices seen for the first time."""
        src, heads, weights, _, starts, ends = self.graph.arcs(new)
        P = self.graph.base.positions
        labels = self._segment_ids(P[starts], P[ends])
        need = self._stored + src.shape[0]
        if need > self._heads.shape[0]:
            size = max(need, 2 * self._heads.shape[0], 1 << 16)
            for name in ("_heads", "_weights", "_labels"):
                old = getattr(self, name)
                grown = np.zeros(size, old.dtype)
                grown[:self._stored] = old[:self._stored]
                setattr(self, name, grown)
        lo = self._stored
        self._heads[lo:need] = heads
        self._weights[lo:need] = weights
        self._labels[lo:need] = labels
        counts = np.bincount(src, minlength=new.shape[0])
        self._count[new] = counts
        self._first[new] = lo + np.cumsum(counts) - counts
        self._stored = need

    def path_word(self, points: np.ndarray) -> Word:
        """Word of a polyline from the same ``segment_words`` code as the arc labels."""
        offsets, letters = self.space.segment_words(points[:-1], points[1:])
        return Word(np.asarray(letters, dtype=np.int64).tolist())
