"""``olisipo plan``: print the validated time-triggered plan of a problem."""

from __future__ import annotations

import argparse
import sys
import time

from .common import (add_json_arg, add_plan_args, add_problem_args, add_up_validate_arg, emit_json,
                     load_problem_from_args, no_plan_message, plan_from_args, read_state)

ORDER = 10


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plan", help="plan a problem and print the validated time-triggered plan",
        description="Plan DOMAIN PROBLEM (or a bundled name such as sf3) with a planner by name, read a"
                    " plan file, or run a planner command; the plan is validated against the problem and"
                    " printed. --json prints an object: the steps in time order, the makespan, the"
                    " planner and the time it took.")
    add_problem_args(p)
    add_plan_args(p)
    p.add_argument("--state", "--from-state", dest="state", metavar="STATE",
                   help="plan from this observed state instead of :init: a file ('-': standard input) or"
                        " the facts inline, as '(robot_at m2) (machine_is_working m2)' or a YAML/JSON list"
                        ' \'["(robot_at m2)"]\' (--from-state is the old name)')
    add_up_validate_arg(p)
    add_json_arg(p)
    p.set_defaults(func=run)


def time_ordered(plan) -> list:
    """The plan's steps sorted by start time (ties in plan order)."""
    return sorted(plan.steps, key=lambda s: s.time)


def format_plan(plan, problem) -> str:
    """Return the plan as a readable table (time, action, duration)."""
    rows = [(f"{s.time:.4f}".rstrip("0").rstrip(".") if s.time else "0", s.action,
             "-" if s.duration is None else f"{s.duration:g}") for s in time_ordered(plan)]
    w0 = max([len("time")] + [len(r[0]) for r in rows])
    w1 = max([len("action")] + [len(r[1]) for r in rows])
    lines = [f"{'time':>{w0}}  {'action':<{w1}}  duration"]
    lines += [f"{t:>{w0}}  {a:<{w1}}  {d}" for t, a, d in rows]
    return "\n".join(lines)


def plan_json(spec, plan, problem, planner, seconds: float) -> dict:
    """The ``--json`` object of ``olisipo plan`` (``steps`` None, with a ``reason``, when there is no plan)."""
    out = {"problem": spec.name, "planner": planner.name, "solve_seconds": round(seconds, 6)}
    if getattr(planner, "chosen_because", None):
        out["planner_choice"] = planner.chosen_because
    if plan is None:
        return {**out, "steps": None, "makespan": None, "reason": planner.last_failure}
    steps = [{"time": s.time, "action": s.action, "duration": s.duration} for s in time_ordered(plan)]
    return {**out, "source": plan.source, "steps": steps, "makespan": plan.makespan(problem), "validated": True}


def run(args: argparse.Namespace) -> int:
    spec, problem = load_problem_from_args(args)
    state = None if args.state is None else read_state(args.state, problem)
    t0 = time.perf_counter()
    plan, planner = plan_from_args(args, spec, problem, state)   # with the default planner's fallback
    seconds = time.perf_counter() - t0
    if args.json:
        emit_json(plan_json(spec, plan, problem, planner, seconds))
        return 0 if plan is not None else 1
    if plan is None:
        print(no_plan_message(spec, planner), file=sys.stderr)
        return 1
    n = len(plan.steps)
    print(f"plan for {spec.name} from {plan.source}: {n} action{'s' * (n != 1)},"
          f" makespan {plan.makespan(problem):g} (validated, {seconds:.2f} s)")
    print(format_plan(plan, problem))
    return 0
