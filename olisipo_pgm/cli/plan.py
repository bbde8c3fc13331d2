"""``olisipo plan``: print the validated time-triggered plan of a problem."""

from __future__ import annotations

import argparse

from .common import (add_json_arg, add_plan_args, add_problem_args, emit_json, load_problem_from_args,
                     plan_from_args)

ORDER = 10


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plan", help="plan a problem and print the validated time-triggered plan",
        description="Plan DOMAIN PROBLEM (or a bundled name such as sf3) with a unified-planning engine,"
                    " read a plan file, or run a planner command; the plan is validated against the"
                    " problem and printed.")
    add_problem_args(p)
    add_plan_args(p)
    add_json_arg(p)
    p.set_defaults(func=run)


def format_plan(plan, problem) -> str:
    """Return the plan as a readable table (time, action, duration)."""
    rows = [(f"{s.time:.4f}".rstrip("0").rstrip(".") if s.time else "0", s.action,
             "-" if s.duration is None else f"{s.duration:g}") for s in sorted(
                 plan.steps, key=lambda s: s.time)]
    w0 = max([len("time")] + [len(r[0]) for r in rows])
    w1 = max([len("action")] + [len(r[1]) for r in rows])
    lines = [f"{'time':>{w0}}  {'action':<{w1}}  duration"]
    lines += [f"{t:>{w0}}  {a:<{w1}}  {d}" for t, a, d in rows]
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    spec, problem = load_problem_from_args(args)
    plan = plan_from_args(args, spec, problem)
    if plan is None:
        if args.json:
            emit_json(None)
        else:
            print(f"no plan found for {spec.name}")
        return 1
    if args.json:
        emit_json(plan.to_json())
        return 0
    n = len(plan.steps)
    print(f"plan for {spec.name} from {plan.source}: {n} action{'s' * (n != 1)},"
          f" makespan {plan.makespan(problem):g} (validated)")
    print(format_plan(plan, problem))
    return 0
