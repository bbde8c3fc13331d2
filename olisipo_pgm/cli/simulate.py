"""``olisipo simulate``: run the perturbed world, open-loop against the DBN or closed-loop with a dispatcher.

Open-loop (``--open-loop``) dispatches one fixed order (the plan's time order
by default, or ``--order``) in ``--trials`` fresh worlds and prints how often
every happening succeeded and the goal held, next to the DBN's ``P(A ∩ G)``
for that order.  Closed-loop (``--dispatcher NAME``) runs trials of a
dispatcher exactly as ``olisipo experiment`` does and prints their outcomes.
``--traces FILE`` writes what the world did in every trial as JSON Lines
(one line per happening: trial, step, happening, succeeded, state before and
after), the trace format ``olisipo fit`` reads.
"""

from __future__ import annotations

import argparse
import sys

from ..dispatch import DISPATCHERS, check_options, make_dispatcher, options_for, trial_options
from ..errors import InputError
from .common import (DEFAULT_PGEN_BUDGET, HAPPENINGS, REPLANS, SEED, TRIALS, TrialProgress, add_dispatcher_args,
                     add_json_arg, add_model_arg, add_pgen_budget_arg, add_quiet_arg, add_world_model_arg,
                     load_model_path, world_model_path,
                     add_plan_args, add_problem_args, dispatcher_options_from_args, emit_json, import_plugins,
                     format_probability, load_model_from_args, load_problem_from_args, no_plan_message, plain_text,
                     plan_from_args)

ORDER = 50


def register(sub) -> None:
    p = sub.add_parser("simulate", help="run the perturbed world open-loop (against the DBN) or closed-loop",
                       description=plain_text(__doc__), formatter_class=argparse.RawDescriptionHelpFormatter)
    add_problem_args(p)
    add_plan_args(p)
    add_model_arg(p)
    add_world_model_arg(p)
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--open-loop", action="store_true",
                      help="dispatch one fixed order, whatever happens (default when --dispatcher is absent)")
    mode.add_argument("--dispatcher", metavar="NAME",
                      help="run closed-loop trials of this dispatcher: " + ", ".join(DISPATCHERS)
                           + " (or one of a --plugin module)")
    p.add_argument("--order", nargs="+", metavar="H",
                   help="the happenings of the open-loop order, e.g. 'start (a x)' 'end (a x)'"
                        " (default: the plan's time order)")
    p.add_argument("--trials", type=TRIALS, default=1000, metavar="N", help="number of trials (default 1000)")
    p.add_argument("--seed", type=SEED, default=0, metavar="S", help="master seed (default 0)")
    p.add_argument("--max-replans", type=REPLANS, default=10, metavar="N",
                   help="closed loop: replan budget (default 10)")
    p.add_argument("--max-happenings", type=HAPPENINGS, default=200, metavar="N",
                   help="closed loop: happening budget (default 200)")
    p.add_argument("--traces", metavar="FILE",
                   help="write every trial's trace as JSON Lines (the format olisipo fit reads)")
    add_pgen_budget_arg(p, closed_loop=True)
    add_dispatcher_args(p)
    add_json_arg(p)
    add_quiet_arg(p)
    p.set_defaults(func=run)


def _searching() -> list[str]:
    """The registered dispatchers that take a PGen budget (the ``budget`` option)."""
    return [name for name in DISPATCHERS if "budget" in DISPATCHERS[name].options()]


def _order(args, spec, problem):
    if args.order:
        out = []
        for text in args.order:
            try:
                out.append(problem.happening(text))
            except ValueError as exc:
                raise InputError(f"--order: {exc}") from None
        return tuple(out)
    plan, planner = plan_from_args(args, spec, problem)
    if plan is None:   # as plan, evaluate and search: exit status 1
        print(no_plan_message(spec, planner) + "; give --order or --plan", file=sys.stderr)
        return None
    return tuple(plan.order(problem))


def _write_traces(args, worlds) -> None:
    """Write the trials' traces to ``--traces`` (trial ``k`` is named ``k``); say so on stderr."""
    if worlds is None:
        return
    import sys

    from ..fit import trace_records, write_traces

    records = [line for k, w in enumerate(worlds) for line in trace_records(w, k)]
    write_traces(args.traces, records)
    print(f"wrote {len(records)} trace lines of {len(worlds)} trials to {args.traces}", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    if args.trials < 1:
        raise InputError(f"--trials: expected a positive number, found {args.trials}")
    import_plugins(args.plugin)
    if args.dispatcher is not None:
        args.dispatcher = args.dispatcher.strip().lower()
        DISPATCHERS.lookup(args.dispatcher)
        check_options([args.dispatcher], dispatcher_options_from_args(args))
    spec, problem = load_problem_from_args(args)
    model = load_model_from_args(args, spec, problem)
    args.world_model = world_model_path(args.world_model)
    args.world = model if args.world_model is None else load_model_path(args.world_model, problem)
    if args.dispatcher is None:
        if args.pgen_budget is not None:
            raise InputError("--pgen-budget is for closed-loop runs (--dispatcher); an open loop runs no PGen")
        if args.dispatcher_option:
            raise InputError("--dispatcher-option is for closed-loop runs (--dispatcher)")
        return _open_loop(args, spec, problem, model)
    if args.order:
        raise InputError("--order is for --open-loop runs; a dispatcher makes its own order")
    if args.pgen_budget is not None and args.dispatcher not in _searching():
        raise InputError(f"--pgen-budget: dispatcher {args.dispatcher} runs no PGen; expected one of"
                         f" {', '.join(_searching())}")
    return _closed_loop(args, spec, problem, model)


def _open_loop(args, spec, problem, model) -> int:
    from ..evaluator import evaluate_order
    from ..world import simulate_open_loop

    order = _order(args, spec, problem)
    if order is None:
        return 1
    try:   # an order the evaluator refuses (an end before its start) is the user's, as in evaluate
        ev = evaluate_order(problem, model, order)
    except ValueError as exc:
        raise InputError(f"invalid order: {exc}") from None
    worlds = [] if args.traces else None
    bar = TrialProgress(args.trials, f"{spec.name} open loop", args.quiet)
    try:
        r = simulate_open_loop(problem, args.world, order, args.trials, seed=args.seed, world_out=worlds,
                               progress=bar.trial)
    finally:
        bar.close()
    _write_traces(args, worlds)
    out = {"order": [str(h) for h in order], "trials": r.trials, "successes": r.successes,
           "p_success": r.p_success, "p_model": ev.p_success,
           "all_succeeded": r.all_succeeded, "p_actions": r.p_actions, "p_actions_model": ev.p_actions}
    if args.world_model is not None:   # docs/MODEL.md section 10: the world's own DBN beside the belief's
        ew = evaluate_order(problem, args.world, order)
        out.update({"model": model.source, "world_model": args.world_model, "p_world_model": ew.p_success,
                    "p_actions_world_model": ew.p_actions})
    if args.json:
        emit_json(out)
    else:
        from ..statistics import wilson_interval

        lo, hi = wilson_interval(r.successes, r.trials, 3.2905)
        print("order:", " ; ".join(out["order"]))
        print(f"goal reached in {r.successes}/{r.trials} = {r.p_success:.4f} [99.9% Wilson {lo:.4f},"
              f" {hi:.4f}]; the DBN's P(A ∩ G) = {format_probability(ev.p_success, ev.log10_p_success, True)}")
        print(f"every happening succeeded in {r.all_succeeded}/{r.trials} = {r.p_actions:.4f};"
              f" the DBN's P(A) = {format_probability(ev.p_actions, ev.log10_p_actions, True)}")
        if args.world_model is not None:
            print(f"the world follows {args.world_model}: its DBN's P(A ∩ G) ="
                  f" {format_probability(out['p_world_model'], fixed=True)},"
                  f" P(A) = {format_probability(out['p_actions_world_model'], fixed=True)}"
                  f" (the DBN's figures above are the belief's,"
                  f" {model.source or 'deterministic'})")
    return 0


def _closed_loop(args, spec, problem, model) -> int:
    from ..experiment import run_trial, summarise_outcomes, trial_seed
    from ..planning import CachedPlanner

    # A planner that cannot run on the problem at all is the user's input: it raises here, before
    # the first trial; no plan from :init (after the default planner's fallback) is exit status 1.
    # Inside the trials a failing planner gives no plan for that call, with its reason in the
    # outcome (docs/MODEL.md section 8).
    first, inner = plan_from_args(args, spec, problem)
    if first is None:
        print(no_plan_message(spec, inner), file=sys.stderr)
        return 1
    planner = CachedPlanner(inner.tolerant())
    given = dispatcher_options_from_args(args)
    options = options_for(args.dispatcher, given)
    outcomes = []
    worlds = [] if args.traces else None
    bar = TrialProgress(args.trials, f"{spec.name} {args.dispatcher}", args.quiet)
    for k in range(args.trials):
        o = run_trial(problem, args.world,
                      lambda: make_dispatcher(args.dispatcher, problem, model, planner, args.max_replans,
                                              args.max_happenings,
                                              **trial_options(args.dispatcher, options, args.seed, spec.name, k)),
                      trial_seed(args.seed, spec.name, k), name=spec.name, trial=k, master_seed=args.seed,
                      keep_trace=worlds is not None, world_out=worlds)
        outcomes.append(o)
        bar.update(1)
        bar.outcomes([o])
    bar.close()
    _write_traces(args, worlds)
    s = summarise_outcomes((o.success, o.replans, o.happenings) for o in outcomes)
    budget = args.pgen_budget or DEFAULT_PGEN_BUDGET
    out = {"problem": spec.name, "dispatcher": args.dispatcher, "pgen_budget": budget.to_json(),
           "dispatcher_options": given, **s.to_json(),
           **({"model": model.source, "world_model": args.world_model} if args.world_model is not None else {}),
           # the planner's calls, answered by the cache, rerun with another seed, rejected (issue 19)
           "planner": {"calls": planner.calls, "cache_hits": planner.hits, "retries": planner.retries,
                       "rejected": planner.rejected},
           "outcomes": [{"trial": o.trial, "success": o.success, "replans": o.replans,
                         "happenings": o.happenings, "reason": o.reason} for o in outcomes]}
    if args.json:
        emit_json(out)
    else:
        print(f"{spec.name}, {args.dispatcher}: success {s.successes}/{s.trials} = {s.rate:.4f}"
              f" [95% Wilson {s.wilson[0]:.4f}, {s.wilson[1]:.4f}]"
              + (f"; {budget}" if args.dispatcher in _searching() else "")
              + (f"; the world follows {args.world_model}, the dispatcher believes"
                 f" {model.source or 'the deterministic model'}" if args.world_model is not None else ""))
        fmt = lambda v: "-" if v is None else f"{v:.3f}"  # noqa: E731
        print(f"mean replans over successes {fmt(s.mean_replans_success)}, mean happenings over successes"
              f" {fmt(s.mean_happenings_success)}, over failures {fmt(s.mean_happenings_failure)}")
        for o in outcomes[:20]:
            print(f"  trial {o.trial}: {'success' if o.success else 'failure'}, {o.replans} replans,"
                  f" {o.happenings} happenings" + (f" ({o.reason})" if o.reason else ""))
        if len(outcomes) > 20:
            print(f"  ... {len(outcomes) - 20} more (--json lists every trial)")
    return 0 if s.successes else 1
