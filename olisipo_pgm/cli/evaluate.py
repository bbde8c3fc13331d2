"""``olisipo evaluate``: P(A) and P(A ∩ G) of a total order of happenings, fast and exact."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from ..errors import InputError
from ..files import check_regular
from .common import (add_json_arg, add_model_arg, add_plan_args, add_problem_args, add_state_arg,
                     MIN_NORMAL, check_draw_path, emit_json, format_probability, load_model_from_args,
                     load_problem_from_args,
                     no_plan_message, number, plan_from_args, probability_json, read_state)

ORDER = 30


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "evaluate", help="P(A) and P(A ∩ G) of an order of happenings (fast evaluator and exact DBN)",
        description="Evaluate a total order of happenings on its plan DBN (docs/MODEL.md, section 3): the"
                    " probability P(A) that every happening succeeds and P(A ∩ G) that the goal holds"
                    " as well. Without --order the plan's own happenings are used, sorted by time (ties:"
                    " ends before starts, then plan order).")
    add_problem_args(p)
    add_plan_args(p)
    add_model_arg(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--order", metavar="HAPPENING", nargs="+",
                   help='happenings in canonical form, one argument each, e.g.'
                        ' "start (go_maintain_machine m1)" "end (go_maintain_machine m1)"')
    g.add_argument("--order-file", metavar="FILE",
                   help="a file with one happening per line (blank lines and ; or # comments ignored)")
    add_state_arg(p, "the observed state at layer 0, its true facts", "the model's belief over :init")
    p.add_argument("--executing", metavar="ACTION", nargs="+", action="extend", default=[],
                   help="actions executing at layer 0")
    from ..exact import METHODS

    exact = "; ".join(f"{m.name}: {m.description}" + (f" (needs {m.needs})" if m.needs else "")
                      for m in METHODS.values())
    p.add_argument("--method", choices=("fast", "exact", "both", *METHODS), default="both",
                   help="the incremental evaluator (fast), exact variable elimination on the pruned DBN"
                        " (exact), both (default), or the fast evaluator beside one exact method by name: "
                        + exact)
    p.add_argument("--exact-limit", metavar="VARIABLES", type=number(int, 1, 1000, what="a number of variables"),
                   default=DEFAULT_EXACT_LIMIT,
                   help="skip exact inference, saying so in one line, when the largest factor variable"
                        " elimination would build (estimated on the DBN's graph, min-fill order) spans more"
                        f" than this many binary variables (default {DEFAULT_EXACT_LIMIT}: 2^"
                        f"{DEFAULT_EXACT_LIMIT} entries)")
    p.add_argument("--draw", metavar="FILE",
                   help="draw the pruned DBN: FILE.dot (DOT text) or an image such as FILE.png")
    p.add_argument("--export", metavar="FILE",
                   help="write the pruned DBN as FILE.bif, FILE.xmlbif (or .xml), FILE.uai or FILE.net, with"
                        " FILE.evidence.json (the evidence of A and of A ∩ G, the expected values, the node"
                        " names) beside it, and FILE.evid for UAI")
    add_json_arg(p)
    p.set_defaults(func=run)


#: Exact inference is skipped above a largest factor of this many binary variables (2**24 entries, 128 MB
#: of float64 for that factor alone).
DEFAULT_EXACT_LIMIT = 24


def read_order_file(path: str, problem) -> list:
    """Read one happening per line."""
    if os.path.lexists(path) and not os.path.isdir(path):
        check_regular(path, "an order file (one happening per line)")
    try:
        text = Path(path).read_text()
    except FileNotFoundError:
        raise InputError("no such file: expected an order file (one happening per line)", path) from None
    except (IsADirectoryError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the order file: {exc}", path) from None
    out = []
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split(";", 1)[0].split("#", 1)[0].strip()
        if not line:
            continue
        try:
            out.append(problem.happening(line))
        except ValueError as exc:
            raise InputError(f"expected a happening of problem {problem.name}: {exc}", path, n,
                             raw.find(line) + 1) from None
    return out


def _print_line(key: str, out: dict) -> None:
    """One result line: ``fast   P(A) = ...   P(A ∩ G) = ...`` (the exact one with its network's size)."""
    r = out[key]
    extra = (f"   ({r['method']}, pruned DBN: {r['nodes']} nodes, {r['edges']} edges)" if key == "exact" else "")
    pa, ps = (format_probability(r[k] or 0.0, r.get("log10_" + k), fixed=True) for k in ("p_actions", "p_success"))
    if key == "exact" and "fast" in out and out["fast"]["p_success"] is None and r["p_success"] < MIN_NORMAL:
        extra += "   (exact inference underflows to 0 below the smallest float)"
    print(f"{key:<5}  P(A) = {pa}   P(A ∩ G) = {ps}{extra}")


def parse_order(texts: list[str], problem) -> list:
    out = []
    for i, text in enumerate(texts, 1):
        try:
            out.append(problem.happening(text))
        except ValueError as exc:
            raise InputError(f"--order argument {i}: expected a happening of problem {problem.name}"
                             f" such as 'start (name a1)', {exc}") from None
    return out


def run(args: argparse.Namespace) -> int:
    if args.draw:
        check_draw_path(args.draw)   # before the work, not after it
    spec, problem = load_problem_from_args(args)
    model = load_model_from_args(args, spec, problem)
    if args.order:
        order = parse_order(args.order, problem)
    elif args.order_file:
        order = read_order_file(args.order_file, problem)
    else:
        plan, planner = plan_from_args(args, spec, problem)
        if plan is None:
            print(no_plan_message(spec, planner) + "; give --order or --order-file", file=sys.stderr)
            return 1
        order = list(plan.order(problem))
    belief = None
    executing: frozenset[str] = frozenset()
    if args.state is not None or args.executing:
        from .search import read_executing

        if args.state is not None:
            from ..model import belief_from_state

            belief = belief_from_state(read_state(args.state, problem), problem.facts)
        executing = read_executing(args.executing, problem)

    from ..dbn import release_open_actions
    from ..evaluator import IncrementalEvaluator

    # Structural errors (an end of an action that is not open) are the user's order.
    try:
        ev = IncrementalEvaluator(problem, model, belief, executing)
        for h in order:
            ev.push(h)
        # docs/MODEL.md section 3: actions the order leaves open carry no over-all requirement.
        released = release_open_actions(problem, model, order, executing)
        if released[0] is not problem:   # the order leaves an action open: evaluate it restated
            problem, model, order_m, executing = released
            ev = IncrementalEvaluator(problem, model, belief, executing)
            for h in order_m:
                ev.push(h)
        else:
            order_m = order
    except ValueError as exc:   # the order file, where the order came from one
        raise InputError(f"invalid order: {exc}", args.order_file) from None
    out: dict = {"order": [str(h) for h in order]}
    if args.method not in ("exact",):
        from ..evaluator import log10_of_scaled

        # below the smallest float a probability is given by its log10 (docs/MODEL.md section 9)
        out["fast"] = {**probability_json("p_actions", ev.p_actions, log10_of_scaled(*ev.scaled_p_actions)),
                       **probability_json("p_success", ev.p_success(), log10_of_scaled(*ev.scaled_p_success()))}
    pruned = None
    if args.export:
        from ..export import export_format

        export_format(args.export)   # a bad extension is refused before any work
    from ..exact import METHODS, exact_method

    exact_name = "ve" if args.method in ("exact", "both") else args.method if args.method in METHODS else None
    if exact_name is not None:
        exact_method(exact_name)   # a method whose extra is missing is refused in one line, before any work
    # the goal node's table spans every goal fact: a lower bound of the largest factor, known before the
    # network is built (peg solitaire p01's 33 goal facts would need a table of 2^34 entries)
    goal_family = len({lit.fact for lit in problem.goal}) + 1
    if (args.draw or args.export) and goal_family > args.exact_limit:
        raise InputError(f"the pruned DBN's goal node would have a table of 2^{goal_family} entries (one per"
                         f" value of its {goal_family - 1} goal facts and itself), above --exact-limit"
                         f" {args.exact_limit}: no network to draw or export")
    if exact_name is not None and goal_family > args.exact_limit:
        out["exact_skipped"] = {"largest_factor": goal_family, "largest_factor_is_lower_bound": True,
                                "exact_limit": args.exact_limit, "method": exact_name}
        exact_name = None
    if exact_name is not None or args.draw or args.export:
        from ..dbn import build_pruned_dbn

        pruned = build_pruned_dbn(problem, model, order_m, belief, executing)
    if not args.json:
        # the fast line first: exact inference may take long (issue 19)
        print(f"order of {len(order)} happening{'s' * (len(order) != 1)} for {spec.name}:")
        for i, h in enumerate(order, 1):
            print(f"  {i:>3}  {h}")
        if "fast" in out:
            _print_line("fast", out)
        sys.stdout.flush()
    if exact_name is not None:
        from ..dbn import import_pgmpy
        from ..exact import evaluate_dbn, ve_largest_factor

        width = ve_largest_factor(pruned, args.exact_limit)   # stops once above the limit
        if width > args.exact_limit:   # a lower bound: the estimate stops at the first factor above the limit
            out["exact_skipped"] = {"largest_factor": width, "largest_factor_is_lower_bound": True,
                                    "exact_limit": args.exact_limit, "method": exact_name}
        else:
            if exact_name == "ve":
                import_pgmpy()   # not part of the time reported
            t0 = time.perf_counter()
            r = evaluate_dbn(pruned, exact_name, pruned=True)
            out["exact"] = {"p_actions": r.p_actions, "p_success": r.p_success, "nodes": r.nodes,
                            "edges": r.edges, "method": exact_name, "largest_factor": width,
                            "seconds": round(time.perf_counter() - t0, 6)}
    if not args.json and "exact" in out:
        _print_line("exact", out)
    elif not args.json and "exact_skipped" in out:
        width = out["exact_skipped"]["largest_factor"]
        print(f"exact  skipped: its largest factor would span at least {width} variables (2^{width} entries),"
              f" above --exact-limit {args.exact_limit}")
    if args.draw:
        from ..drawing import draw_dbn

        out["draw"] = {"path": args.draw, "method": draw_dbn(pruned, args.draw)}
    if args.export:
        from ..export import write_dbn

        values = out.get("fast") or out.get("exact") or {}   # (None: below the smallest float)
        written = write_dbn(pruned, args.export, values.get("p_actions"), values.get("p_success"))
        out["export"] = {"format": written.format, "paths": [str(p) for p in written.paths]}
    if args.json:
        emit_json(out)
        return 0
    if "draw" in out:
        print(f"pruned DBN drawn to {args.draw} ({out['draw']['method']})")
    if "export" in out:
        print(f"pruned DBN exported as {out['export']['format'].upper()}: {', '.join(out['export']['paths'])}")
    return 0
