"""``fpgroups low-index``: the conjugacy classes of subgroups of index <= n (Sims' search)."""

from __future__ import annotations

from typing import Any

from ..._progress import progress_bar
from ..._runner import deadline_after
from ...errors import InvalidArgumentError
from ...invariants.abelian import abelian_invariants
from ...subgroups.low_index import low_index_subgroups
from ...subgroups.reidemeister_schreier import subgroup_presentation
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run"]

NAME = "low-index"
HELP = "subgroups of index <= n up to conjugacy (covers), with their coset actions"
EPILOG = 'example: fpgroups low-index "<x, y | x y x = y x y>" --index 4 --homology'


def add_arguments(parser) -> None:
    """Add the ``low-index`` arguments (presentation, index, budget, homology) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--index", type=int, required=True, help="largest index n (>= 1)")
    parser.add_argument("--budget", type=float, default=60.0,
                        help="seconds (default 60); exit 2 when the search does not finish")
    parser.add_argument("--homology", action="store_true",
                        help="also the abelian invariants of each subgroup "
                             "(Reidemeister-Schreier)")
    parser.add_argument("--permutations", action="store_true",
                        help="print each subgroup's coset action (always in --json)")


def run(args) -> int:
    """Print the subgroups of index <= n and their counts; return the exit status 0."""
    P = load_presentation(args.presentation)
    if args.index < 1:
        raise InvalidArgumentError(f"--index must be at least 1, got {args.index}")
    deadline_after(args.budget, "--budget")
    bar = progress_bar(None, "low-index search", unit=" branches")
    seen = [0]

    def progress(search):
        bar.update(search.steps - seen[0])
        seen[0] = search.steps
        bar.set_postfix(subgroups=len(search.subgroups))
    try:
        subs = low_index_subgroups(P, args.index, max_seconds=args.budget, progress=progress)
    finally:
        bar.close()
    counts = {k: 0 for k in range(1, args.index + 1)}
    for H in subs:
        counts[H.index] += 1
    rows: list[dict[str, Any]] = []
    for H in subs:
        row: dict[str, Any] = {"index": H.index, "normal": H.is_normal, "conjugates": H.conjugates,
               "generators": [P.format(w) for w in H.generators],
               "permutations": [list(p) for p in H.permutations]}
        if args.homology:
            S = subgroup_presentation(P, H, max_seconds=min(args.budget, 10.0))
            row["abelian_invariants"] = list(abelian_invariants(S.presentation))
        rows.append(row)
    lines = [f"presentation  {P}",
             "classes       " + ", ".join(f"index {k}: {c}" for k, c in counts.items())]
    for i, row in enumerate(rows):
        gens = row["generators"]
        shown = ", ".join(gens[:4]) + (", ..." if len(gens) > 4 else "")
        kind = "normal" if row["normal"] else f"{row['conjugates']} conjugates"
        line = f"{i + 1:>4}. index {row['index']} ({kind})  <{shown}>"
        if args.homology:
            line += f"  H1 {tuple(row['abelian_invariants'])}"
        if args.permutations:
            line += "  " + " ".join(str(tuple(p)) for p in row["permutations"])
        lines.append(line)
    data = {"presentation": str(P), "index": args.index,
            "counts": {str(k): c for k, c in counts.items()},
            "subgroups_total": sum(H.conjugates for H in subs), "subgroups": rows}
    emit(args, data, "\n".join(lines))
    return 0
