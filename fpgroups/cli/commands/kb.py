"""``fpgroups kb``: Knuth-Bendix completion (ordering search by default) and normal forms."""

from __future__ import annotations

from ..._progress import budget_bar
from ...errors import InvalidArgumentError
from ...examples import get
from ...rewriting.ordering_search import search_orderings
from ...rewriting.system import knuth_bendix
from .. import PRESENTATION_HELP, emit, load_presentation

NAME = "kb"
HELP = "complete a rewriting system (searching orderings) and print rules and normal forms"
EPILOG = ('example: fpgroups kb "<a, b | a^4, a^2 = b^2, b^-1 a b a>" --word "a^-4" --rules\n'
          '         fpgroups kb --example robots3 --ordering recursive')


def add_arguments(parser) -> None:
    """Add the ``kb`` arguments (presentation or example, ordering, budget, words) to ``parser``."""
    parser.add_argument("presentation", nargs="?", help=PRESENTATION_HELP)
    parser.add_argument("--example", help="a catalogue name instead (fpgroups.examples)")
    parser.add_argument("--ordering", default="search",
                        help="'search' (default: try many orderings), 'shortlex', "
                             "'recursive', or letters least first like 'b,B,a,A'")
    parser.add_argument("--budget", type=float, default=2.0, help="seconds (default 2)")
    parser.add_argument("--processes", type=int, default=1,
                        help="worker processes for the ordering search (default 1)")
    parser.add_argument("--word", action="append", default=[],
                        help="a word to put in normal form (repeatable)")
    parser.add_argument("--rules", action="store_true", help="print every rule")


def run(args) -> int:
    """Complete a rewriting system, print it and the normal forms; return the exit status 0."""
    if args.example:
        P = get(args.example).presentation
    elif args.presentation:
        P = load_presentation(args.presentation)
    else:
        raise InvalidArgumentError("give a presentation or --example NAME")
    if args.ordering == "search":
        with budget_bar(args.budget, "ordering search"):  # shown on terminals only
            found = search_orderings(P, budget=args.budget, processes=args.processes)
        rws, how = found.system, found.describe()
        if rws is None:
            rws = knuth_bendix(P, max_seconds=0.0, progress=False)  # just the inverse rules
    else:
        ordering = args.ordering if args.ordering in ("shortlex", "recursive", "wreath") \
            else [t.strip() for t in args.ordering.split(",") if t.strip()]
        rws = knuth_bendix(P, ordering, max_seconds=args.budget)
        how = f"{rws.ordering.describe(P.generators)}: {len(rws)} rules in " \
              f"{rws.elapsed * 1000:.1f} ms"
    size = rws.size() if rws.confluent else None
    forms = {w: P.format(rws.normal_form(w)) for w in args.word}
    lines = [f"presentation  {P}", f"result        {how}",
             f"confluent     {rws.confluent}" +
             ("" if rws.confluent else f" (stopped by {rws.stopped_by})"),
             f"order         {size}" if size is not None else "order         unknown"]
    lines += [f"normal form   {w}  ->  {nf}" for w, nf in forms.items()]
    if args.rules:
        lines += ["rules:"] + [f"  {r}" for r in rws.format_rules()]
    data = {**rws.to_dict(), "result": how,
            "order": (str(size) if size is not None else None), "normal_forms": forms}
    emit(args, data, "\n".join(lines))
    return 0
