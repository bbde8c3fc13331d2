"""``olisipo check``: read and validate a problem, a probability file and a plan, and summarise them."""

from __future__ import annotations

import argparse
import sys

from .common import (add_json_arg, add_model_arg, add_plan_args, add_problem_args, add_up_validate_arg,
                     emit_json, load_model_from_args, load_problem_from_args, planner_from_args)

ORDER = 30


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "check", help="validate a problem, a probability file and a plan, and summarise them",
        description="Read DOMAIN PROBLEM (or a bundled name); with --model also read and validate the"
                    " probability file against it; with a plan source (--plan, --planner or"
                    " --planner-cmd) also plan or read the plan and validate it.  Bad input gives one"
                    " line 'path:line:col: message' and exit status 2.")
    add_problem_args(p)
    add_plan_args(p)
    add_model_arg(p, required=False)
    add_up_validate_arg(p)
    add_json_arg(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    spec, problem = load_problem_from_args(args)
    out: dict = {
        "problem": spec.name,
        "domain_file": spec.domain,
        "problem_file": spec.problem,
        "facts": len(problem.facts),
        "actions": len(problem.actions),
        "durative_actions": sum(a.durative for a in problem.actions.values()),
        "init": sorted(problem.init),
        "goal": [str(lit) for lit in problem.goal],
    }
    model_path = getattr(args, "model", None) or spec.model
    if model_path is not None:
        model = load_model_from_args(args, spec, problem, required=True)
        out["model"] = {"file": model.source, "success": len(model.successes), "effect": len(model.effects),
                        "appear": len(model.appears), "disappear": len(model.disappears),
                        "initial": len(model.initial), "deterministic": model.is_deterministic()}
    if args.plan or args.planner or args.planner_cmd:
        planner = planner_from_args(args, spec, problem)
        from ..planning.plan_cache import first_plan

        plan = first_plan(planner, problem)
        out["plan"] = ({"found": False, "reason": planner.last_failure} if plan is None else
                       {"found": True, "source": plan.source, "steps": len(plan.steps),
                        "makespan": plan.makespan(problem), "valid": True})
    if args.json:
        emit_json(out)
        return 0 if out.get("plan", {"found": True})["found"] else 1
    print(f"{spec.name}: {out['facts']} facts, {out['actions']} ground actions"
          f" ({out['durative_actions']} durative), {len(out['init'])} facts in :init,"
          f" goal {' '.join(out['goal'])}")
    if "model" in out:
        m = out["model"]
        print(f"model {m['file']}: success for {m['success']} actions, {m['effect']} effect probabilities,"
              f" appear {m['appear']} / disappear {m['disappear']} facts, {m['initial']} initial beliefs"
              + (" (deterministic)" if m["deterministic"] else ""))
    if "plan" in out:
        if not out["plan"]["found"]:
            why = out["plan"]["reason"]
            print("no plan found" + (f": {why}" if why else ""), file=sys.stderr)
            return 1
        pl = out["plan"]
        print(f"plan from {pl['source']}: {pl['steps']} actions, makespan {pl['makespan']:g}: valid")
    return 0
