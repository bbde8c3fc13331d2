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
    p.add_argument("--from-state", metavar="FILE",
                   help="plan from this state instead of :init: a file of the true facts, e.g."
                        " '(robot_at m2) (machine_is_working m2)' ('-': standard input)")
    add_json_arg(p)
    p.set_defaults(func=run)


def read_state(path: str, problem) -> frozenset[str]:
    """Read the true facts of a state from a file (``-``: standard input); ``;`` starts a comment."""
    import re
    import sys
    from pathlib import Path

    from ..errors import InputError

    try:
        text = sys.stdin.read() if path == "-" else Path(path).read_text()
    except OSError as exc:
        raise InputError(f"cannot read the state file: {exc.strerror}", path) from None
    facts = []
    for n, line in enumerate(text.splitlines(), 1):
        code = line.split(";", 1)[0]
        # blank out the facts (same length, so columns stay right) and complain about what is left
        rest = re.sub(r"\([^()]*\)", lambda m: " " * len(m.group(0)), code)
        if rest.strip():
            raise InputError(f"expected facts such as (pred a1 a2), found {' '.join(rest.split())!r}",
                             path, n, len(rest) - len(rest.lstrip()) + 1)
        for m in re.finditer(r"\([^()]*\)", code):
            try:
                facts.append(problem.fact(m.group(0)))
            except ValueError as exc:
                raise InputError(f"{exc}: expected a fact of problem {problem.name}", path, n,
                                 m.start() + 1) from None
    return frozenset(facts)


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
    from .common import planner_from_args

    spec, problem = load_problem_from_args(args)
    if args.from_state is not None:
        plan = planner_from_args(args, spec).plan(problem, read_state(args.from_state, problem))
    else:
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
