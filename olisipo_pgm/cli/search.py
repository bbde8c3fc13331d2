"""``olisipo search``: run PGen once and print the best order Γ with its statistics."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import InputError
from .common import (add_json_arg, add_model_arg, add_plan_args, add_problem_args, emit_json,
                     load_model_from_args, load_problem_from_args, plan_from_args)

ORDER = 40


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
    p.add_argument("--state", metavar="FILE",
                   help="the observed state: a YAML or JSON list of the true facts, e.g."
                        ' ["(machine_is_working m1)"] (default: the problem\'s :init)')
    p.add_argument("--executing", metavar="ACTION", nargs="+", action="extend", default=[],
                   help='actions executing at the observation, e.g. "(go_maintain_machine m1)"')
    p.add_argument("--budget", metavar="SECONDS", type=float,
                   help="time budget: return the best order found so far (then not proven optimal)")
    p.add_argument("--max-nodes", metavar="N", type=int, help="budget in expanded search nodes")
    p.add_argument("--exhaustive", action="store_true",
                   help="enumerate every valid order instead (for checking; grows factorially)")
    add_json_arg(p)
    p.set_defaults(func=run)


def read_state(path: str, problem) -> frozenset[str]:
    """Read an observed state: a YAML (or JSON) list of canonical facts."""
    import yaml

    try:
        text = Path(path).read_text()
    except FileNotFoundError:
        raise InputError("no such file: expected a state file (a YAML or JSON list of facts)", path) from None
    except (IsADirectoryError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the state file: {exc}", path) from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise InputError(f"YAML syntax error: {getattr(exc, 'problem', exc)}", path,
                         mark.line + 1 if mark else None, mark.column + 1 if mark else None) from None
    if data is None:
        data = []
    if not isinstance(data, list) or not all(isinstance(x, str) for x in data):
        raise InputError(f"expected a list of facts such as [\"(pred a1)\"], found {type(data).__name__}", path)
    return problem.check_state(data, source=path)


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


def format_result(result, state_label: str) -> str:
    lines = []
    if not result.found:
        lines.append(f"no order of Π^f reaches the goal from {state_label}"
                     + ("" if result.optimal else " within the budget"))
    else:
        lines.append(f"Γ from {state_label}: {len(result.order)} happenings,"
                     f" P(A ∩ G) = {result.p_success:.6g}, P(A) = {result.p_actions:.6g},"
                     f" {'proven optimal' if result.optimal else 'not proven optimal (budget)'}")
        w = len(str(len(result.order)))
        for i, (h, n) in enumerate(zip(result.order, result.nodes), 1):
            lines.append(f"  {i:>{w}}. {h}   [node {n}]")
    s = result.stats
    lines.append(f"search: {s.expanded} expanded, pruned {s.pruned_bound} by the bound, {s.pruned_temporal}"
                 f" by time, {s.pruned_inapplicable} dead ends, {s.solutions} solutions, {s.transpositions}"
                 f" transpositions, {s.seconds * 1000:.2f} ms")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from ..partial_order import build_plan_graph, relax
    from ..search import PGen, exhaustive_search

    spec, problem = load_problem_from_args(args)
    model = load_model_from_args(args, spec, problem)
    state = problem.init if args.state is None else read_state(args.state, problem)
    executing = read_executing(args.executing, problem)
    plan = plan_from_args(args, spec, problem)
    if plan is None:
        if args.json:
            emit_json(None)
        else:
            print(f"no plan found for {spec.name}")
        return 1
    graph = relax(build_plan_graph(problem, plan))
    if args.exhaustive:
        result = exhaustive_search(problem, model, graph, state, executing)
    else:
        result = PGen(problem, model, graph).search(state, executing, budget=args.budget,
                                                    max_nodes=args.max_nodes)
    if args.json:
        emit_json(result.to_json())
    else:
        print(format_result(result, ":init" if args.state is None else args.state))
    return 0 if result.found else 1
