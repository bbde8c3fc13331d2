"""``olisipo search``: run PGen once and print the best order Γ with its statistics."""

from __future__ import annotations

import argparse
import sys
import gc

from ..errors import InputError
from .common import (MAX_SECONDS, WorkProgress, add_json_arg, add_model_arg, add_plan_args, add_problem_args,
                     add_quiet_arg, add_state_arg, emit_json, format_probability,
                     load_model_from_args, load_problem_from_args, no_plan_message, number, plan_from_args,
                     read_state)

ORDER = 40

#: Seconds ``olisipo search`` gives PGen unless ``--budget`` says otherwise (``--budget none``: no limit).
DEFAULT_BUDGET = 10.0

_SECONDS = number(float, 0, MAX_SECONDS, what="seconds or 'none'")


def read_budget(text: str) -> float | None:
    """``--budget``: seconds (a finite number >= 0), or ``none`` for an unbounded search (a proof)."""
    if text.strip().lower() == "none":
        return None
    return _SECONDS(text)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "search", help="find the most probable order of the plan's happenings (PGen)",
        description="Plan the problem, build the relaxed plan graph Π^f and run PGen, the branch and bound"
                    " of OLISIPO, from the initial state or an observed one: print the order Γ of happenings"
                    " that maximises P(A ∩ G), with P(A), whether it is proven optimal, and the search's"
                    " statistics.")
    add_problem_args(p)
    add_plan_args(p)
    add_model_arg(p)
    add_state_arg(p, "the observed state, its true facts", "the problem's :init")
    p.add_argument("--executing", metavar="ACTION", nargs="+", action="extend", default=[],
                   help='actions executing at the observation, e.g. "(go_maintain_machine m1)"')
    p.add_argument("--budget", metavar="SECONDS", type=read_budget, default=DEFAULT_BUDGET,
                   help=f"time budget of the search (default {DEFAULT_BUDGET:g} s): when it is spent, the"
                        " best order found so far is printed, not proven optimal, with an upper bound on"
                        " the optimum; 'none' searches until the order is proven optimal (which can take"
                        " very long on large plans)")
    p.add_argument("--max-nodes", metavar="N", type=number(int, 1, 10 ** 9, what="the number of nodes"),
                   help="budget in expanded search nodes")
    p.add_argument("--exhaustive", action="store_true",
                   help="enumerate every valid order instead (for checking; grows factorially)")
    add_json_arg(p)
    add_quiet_arg(p)
    p.set_defaults(func=run)


def search_status(pgen):
    """The progress bar's ``(n, total, postfix)`` of ``pgen``'s search under way (:class:`WorkProgress`)."""
    live = pgen.progress()
    if live is None:
        return None
    done = live.expanded + live.work
    best = ("log space" if live.log_space else "no solution yet" if live.p_incumbent is None
            else f"incumbent P(A ∩ G) {live.p_incumbent:.6g}")
    parts = [best, f"{live.solutions} solution{'s' * (live.solutions != 1)}"]
    if live.budget is not None:
        parts.append(f"{max(0.0, live.budget - live.seconds):.1f} s of {live.budget:g} s left")
    return done, live.max_nodes, ", ".join(parts)


def read_executing(names: list[str], problem) -> frozenset[str]:
    out = set()
    for name in names:
        try:
            act = problem.action(name)
        except (KeyError, ValueError):
            raise InputError(f"--executing: expected an action of problem {problem.name}, found {name!r}") from None
        if not act.durative:
            raise InputError(f"--executing: {act.name} is instantaneous, expected a durative action")
        out.add(act.name)
    return frozenset(out)


def format_result(result, state_label: str, budget_label: str = "the budget") -> str:
    lines = []
    if not result.found:
        lines.append(f"no order of Π^f reaches the goal from {state_label}"
                     + ("" if result.optimal else " within the budget"))
    else:
        lines.append(f"Γ from {state_label}: {len(result.order)} happenings,"
                     f" P(A ∩ G) = {format_probability(result.p_success, result.log10_p_success)},"
                     f" P(A) = {format_probability(result.p_actions, result.log10_p_actions)},"
                     f" {'proven optimal' if result.optimal else 'not proven optimal (budget)'}")
        if result.log10_p_success is not None:
            lines.append("  (values below the smallest float: searched in log space, docs/MODEL.md section 9)")
        w = len(str(len(result.order)))
        for i, (h, n) in enumerate(zip(result.order, result.nodes), 1):
            lines.append(f"  {i:>{w}}. {h}   [node {n}]")
    s = result.stats
    lines.append(f"search: {s.expanded} expanded, pruned {s.pruned_bound} by the bound, {s.pruned_temporal}"
                 f" by time, {s.pruned_inapplicable} dead ends, {s.solutions} solutions, {s.transpositions}"
                 f" transpositions, {s.seconds * 1000:.2f} ms")
    if not result.optimal:
        bound = "" if result.p_bound is None else f"; the optimum is at most P(A ∩ G) = {result.p_bound:.6g}"
        lines.append(f"budget: {budget_label} ended the search before its proof{bound}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from ..partial_order import build_plan_graph, relax
    from ..search import PGen, exhaustive_search

    spec, problem = load_problem_from_args(args)
    model = load_model_from_args(args, spec, problem)
    # None: PGen starts from :init (and the model's layer-0 belief, where PGen reads one)
    state = None if args.state is None else read_state(args.state, problem)
    executing = read_executing(args.executing, problem)
    plan, planner = plan_from_args(args, spec, problem)
    if plan is None:
        if args.json:
            emit_json({"problem": spec.name, "found": False, "reason": planner.last_failure})
        else:
            print(no_plan_message(spec, planner), file=sys.stderr)
        return 1
    graph = relax(build_plan_graph(problem, plan))
    if args.exhaustive:
        result = exhaustive_search(problem, model, graph, state, executing)
    else:
        pgen = PGen(problem, model, graph)
        # What is loaded by now (the libraries, the problem, the plan graph) lives until the process
        # ends: out of the collector's way, a full collection during the search no longer walks it
        # (0.2-0.3 s measured, enough to overrun a budget of 1 s by 30 %).
        gc.freeze()
        with WorkProgress(f"PGen {spec.name}", lambda: search_status(pgen), unit="node", quiet=args.quiet):
            result = pgen.search(state, executing, budget=args.budget, max_nodes=args.max_nodes)
    budget_bound = not args.exhaustive and not result.optimal   # only a budget leaves a search unproven
    if args.json:
        emit_json({**result.to_json(), "budget": None if args.exhaustive else args.budget,
                   "max_nodes": args.max_nodes, "budget_bound": budget_bound})
    else:
        nodes_spent = (args.max_nodes is not None
                       and result.stats.expanded + result.stats.incumbent_nodes > args.max_nodes)
        label = (f"the budget of {args.max_nodes} nodes" if nodes_spent
                 else f"the budget of {args.budget:g} s (--budget)" if args.budget is not None else "the budget")
        print(format_result(result, ":init" if args.state is None else args.state, label))
    return 0 if result.found else 1
