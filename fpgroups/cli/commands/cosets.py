"""``fpgroups cosets``: Todd-Coxeter enumeration of the cosets of a subgroup (index, table)."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from ..._progress import progress_bar
from ...cosets.enumeration import enumerate_cosets
from .. import PRESENTATION_HELP, emit, load_presentation

__all__ = ["NAME", "HELP", "EPILOG", "add_arguments", "run", "enumeration_bar"]

NAME = "cosets"
HELP = "enumerate the cosets of a subgroup (Todd-Coxeter): index, and the table on request"
EPILOG = ('example: fpgroups cosets "<a, b | a^2, b^3, (a b)^5>" --subgroup "b, a b a b^-1"\n'
          '         fpgroups cosets A5 --subgroup "a" --table --json')


def add_arguments(parser) -> None:
    """Add the ``cosets`` arguments (presentation, subgroup, table, budget) to ``parser``."""
    parser.add_argument("presentation", help=PRESENTATION_HELP)
    parser.add_argument("--subgroup", default="",
                        help="comma-separated words generating the subgroup (default: 1)")
    parser.add_argument("--table", action="store_true",
                        help="print the coset table (one row per coset)")
    parser.add_argument("--budget", type=float, default=10.0, help="seconds (default 10)")
    parser.add_argument("--strategy", default="auto", choices=("auto", "hlt", "felsch"),
                        help="enumeration strategy (default auto)")
    parser.add_argument("--max-cosets", type=int, default=None,
                        help="most rows of the table (default 4,000,000, fewer with more "
                             "than 2 generators: 16 million entries)")


@contextmanager
def enumeration_bar(desc: str) -> Iterator:
    """Yield a progress callback (cosets defined, alive) shown on terminals only."""
    bar = progress_bar(None, desc, unit=" cosets")

    def update(runner) -> None:
        bar.n = runner.defined
        bar.set_postfix(alive=runner.active)
        bar.refresh()
    try:
        yield update
    finally:
        bar.close()


def run(args) -> int:
    """Print the index (and the table); exit 2 with one line when stopped by the budget."""
    P = load_presentation(args.presentation)
    words = [w.strip() for w in args.subgroup.split(",") if w.strip()]
    with enumeration_bar("cosets") as bar:
        T = enumerate_cosets(P, [P.word(w) for w in words], strategy=args.strategy,
                             max_cosets=args.max_cosets, max_seconds=args.budget,
                             progress=bar)
    cert = T.certificate
    lines = [f"presentation  {P}",
             f"subgroup      <{', '.join(P.format(w) for w in T.subgroup)}>",
             f"index         {T.index}",
             f"enumeration   {cert.strategy}: {cert.cosets_defined} cosets defined, at most "
             f"{cert.max_active} alive; table verified ({'; '.join(cert.checks)})"]
    data = {"presentation": str(P), "subgroup": [P.format(w) for w in T.subgroup],
            "index": T.index, "strategy": cert.strategy,
            "cosets_defined": cert.cosets_defined, "max_active": cert.max_active}
    if args.table:
        columns = [n + s for n in P.generators for s in ("", "^-1")]
        width = max(len(str(T.index)), *map(len, columns))
        lines.append("coset " + " ".join(c.rjust(width) for c in columns))
        for c, row in enumerate(T.table.tolist()):
            lines.append(f"{c:>5} " + " ".join(str(x).rjust(width) for x in row))
        data["columns"] = columns
        data["table"] = T.table.tolist()
    emit(args, data, "\n".join(lines))
    return 0
