"""Cross-check P(A) and P(A ∩ G) on every bundled probability configuration, with every exact method.

For each of sf3/p1 … sf3/p10 and af3/p1 … af3/p8 the problem is planned with
tamer; the plan's order and a sample of other valid total orders of the same
happenings (random linear extensions, each checked with GroundProblem.run)
are evaluated by

- the fast incremental evaluator (olisipo_pgm.evaluator),
- every exact method of olisipo_pgm.exact.METHODS whose dependency is
  installed (pgmpy variable elimination, an opt_einsum contraction, pyAgrum's
  LazyPropagation) on the pruned DBN, built directly,
- exact variable elimination on the unpruned DBN,

(plus a prefix of the plan's order that leaves an action open); the pruned
DBN obtained by applying the three rules to the unpruned one must equal the
directly built one.  Robot delivery problems (planned with LPG, a seeded
random model as in benchmark.py) are checked the same way when LPG is
installed.  A table is printed, then the largest disagreement of each exact
method with the fast evaluator; the exit status is 1 if any two values differ
by more than 1e-9 or the two pruned networks differ.

Usage::

    python verification/cross_check.py           # 6 orders per configuration, 3 delivery problems
    python verification/cross_check.py --quick   # the plan's order and 1 other, 1 delivery problem (CI)
"""

from __future__ import annotations

import argparse
import random
import sys
import time

from olisipo_pgm.data import bundled, expand_names
from olisipo_pgm.dbn import build_dbn, build_pruned_dbn, prune, release_open_actions
from olisipo_pgm.evaluator import IncrementalEvaluator, evaluate_order
from olisipo_pgm.exact import METHODS, available_methods, evaluate_dbn
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import HappeningKind, load_problem
from olisipo_pgm.planning import make_planner

TOL = 1e-9


def random_valid_orders(problem, happenings, k, rng, attempts=400):
    """Up to ``k`` distinct valid orders of ``happenings`` (other than the plan's), by random walks.

    Each step picks uniformly among the remaining happenings whose conditions hold in the
    deterministic state, that respect start-before-end and break no over-all literal of an open
    action; a walk that gets stuck is dropped; the finished order is checked with run().
    """
    found: list[tuple] = []
    seen = {tuple(happenings)}
    for _ in range(attempts):
        if len(found) >= k:
            break
        state, open_, left, order = problem.init, set(), list(happenings), []
        while left:
            options = []
            for h in left:
                if h.kind is HappeningKind.END and h.action not in open_:
                    continue
                if h.kind is HappeningKind.START and h.action in open_:
                    continue
                if not all(lit.holds(state) for lit in problem.conditions(h)):
                    continue
                nxt = problem.successor(state, h)
                after = (open_ | {h.action}) if h.kind is HappeningKind.START else (open_ - {h.action})
                if all(lit.holds(nxt) for a in after for lit in problem.invariants(a)):
                    options.append((h, nxt, after))
            if not options:
                break
            h, state, open_ = rng.choice(options)
            open_ = set(open_)
            left.remove(h)
            order.append(h)
        if left:
            continue
        t = tuple(order)
        if t not in seen and problem.run(t).valid:
            seen.add(t)
            found.append(t)
    return found


def check_order(problem, model, order, methods):
    """Evaluate ``order`` every way; return the values, the largest disagreement per method, and
    whether the two pruned networks are the same."""
    # docs/MODEL.md's value (actions left open carry no over-all requirement) ...
    fast = evaluate_order(problem, model, order)
    rp, rm, ro, rx = release_open_actions(problem, model, order)
    direct = build_pruned_dbn(rp, rm, ro, executing=rx)
    unpruned = build_dbn(rp, rm, ro, executing=rx)
    by_rules = prune(unpruned)[0]
    results = {m: evaluate_dbn(direct, m, pruned=True) for m in methods}
    results["ve unpruned"] = evaluate_dbn(unpruned, "ve", pruned=False)
    diffs = {k: max(abs(r.p_actions - fast.p_actions), abs(r.p_success - fast.p_success))
             for k, r in results.items()}
    # ... and the prefix value the search prunes with: pushes against the network of the raw order.
    ev = IncrementalEvaluator(problem, model)
    for h in order:
        ev.push(h)
    prefix = evaluate_dbn(build_pruned_dbn(problem, model, order), "ve", pruned=True)
    diffs["prefix"] = max(abs(ev.p_actions - prefix.p_actions), abs(ev.p_success() - prefix.p_success))
    return fast, results, diffs, by_rules.same_as(direct)


def delivery_cases(names):
    """``(name, problem, model, plan order)`` of robot delivery problems planned with LPG, or a reason."""
    from olisipo_pgm.generator import random_model

    try:
        lpg = make_planner("lpg")
    except Exception as exc:   # LPG is an optional planner
        return [], f"robot delivery skipped: {exc}"
    out = []
    for name in names:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        plan = lpg.plan(problem)
        if plan is None:
            return out, f"{name}: LPG found no plan"
        out.append((name, problem, random_model(problem, 7, change_static=False), plan.order(problem)))
    return out, None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="the plan's order and one other per configuration")
    ap.add_argument("--orders", type=int, default=None, help="other valid orders per configuration")
    ap.add_argument("--seed", type=int, default=2021)
    ap.add_argument("names", nargs="*", default=["sf3/p*", "af3/p*"],
                    help="bundled configurations (shell patterns), default sf3/p* af3/p*")
    ap.add_argument("--delivery", nargs="*", default=None, metavar="NAME",
                    help="robot delivery problems to check too (default: w4_m3_g2, w6_m4_g3, w8_m5_g3;"
                         " --quick: w4_m3_g2; none: --delivery with no name)")
    args = ap.parse_args(argv)
    k = args.orders if args.orders is not None else (1 if args.quick else 5)
    names = expand_names(args.names, with_model=True)
    methods = available_methods()
    missing = [m for m in METHODS if m not in methods]
    if args.delivery is None:
        args.delivery = ["w4_m3_g2"] if args.quick else ["w4_m3_g2", "w6_m4_g3", "w8_m5_g3"]
    planner = make_planner("tamer")
    problems: dict = {}
    plans: dict = {}
    bad = 0
    checked = 0
    worst = {m: 0.0 for m in [*methods, "ve unpruned", "prefix"]}
    t0 = time.perf_counter()
    print("exact methods: " + "; ".join(f"{m} ({METHODS[m].description})" for m in methods)
          + (f"; not installed: {', '.join(missing)}" if missing else ""))
    header = (f"{'config':<18} {'order':<6} {'N':>3} {'P(A) fast':>12} {'P(A∩G) fast':>12}"
              f" {'P(A∩G) VE pruned':>17} {'P(A∩G) VE full':>15} {'nodes':>11} {'max |diff|':>11}  ok")
    print(header)
    print("-" * len(header))

    def check(name, problem, model, orders):
        nonlocal bad, checked
        for label, order in orders:
            fast, results, diffs, same = check_order(problem, model, order, methods)
            diff = max(diffs.values())
            for m, d in diffs.items():
                worst[m] = max(worst[m], d)
            ok = diff <= TOL and same
            bad += not ok
            checked += 1
            ve_p, ve_u = results["ve"], results["ve unpruned"]
            print(f"{name:<18} {label:<6} {len(order):>3} {fast.p_actions:>12.8f} {fast.p_success:>12.8f}"
                  f" {ve_p.p_success:>17.8f} {ve_u.p_success:>15.8f} {f'{ve_p.nodes}/{ve_u.nodes}':>11}"
                  f" {diff:>11.2e}  {'yes' if ok else 'NO'}" + ("" if same else "  (pruned networks differ)"))

    def with_prefix(plan, others):
        orders = [("plan", plan)] + [(f"alt{i}", o) for i, o in enumerate(others, 1)]
        # A prefix that stops just after a start (an action left open) checks the prefix semantics.
        starts = [i for i, h in enumerate(plan, 1) if h.kind is HappeningKind.START]
        if starts:
            cut = starts[len(starts) // 2]
            orders.append((f"pre{cut}", plan[:cut]))
        return orders

    for name in names:
        b = bundled(name)
        key = b.pddl_paths()
        if key not in problems:
            problems[key] = load_problem(*key)
            plan = planner.plan(problems[key])
            if plan is None:
                print(f"{name}: tamer found no plan", file=sys.stderr)
                return 1
            plans[key] = plan.order(problems[key])
        problem = problems[key]
        model = load_model(b.model, problem)
        rng = random.Random(f"{args.seed}/{name}")
        check(name, problem, model, with_prefix(plans[key], random_valid_orders(problem, plans[key], k, rng)))
    n_delivery = 0
    if args.delivery:
        cases, reason = delivery_cases([f"delivery/{d.removeprefix('delivery/')}" for d in args.delivery])
        for name, problem, model, plan in cases:
            rng = random.Random(f"{args.seed}/{name}")
            check(name, problem, model, with_prefix(plan, random_valid_orders(problem, plan, min(k, 2), rng)))
            n_delivery += 1
        if reason:
            print(reason)
    print("-" * len(header))
    print("largest |difference| from the fast evaluator: "
          + ", ".join(f"{m} {d:.2e}" for m, d in worst.items() if m != "prefix")
          + f"; prefix value vs VE {worst['prefix']:.2e}")
    print(f"{checked} orders on {len(names)} configurations and {n_delivery} delivery problems in"
          f" {time.perf_counter() - t0:.1f} s:"
          f" {'no disagreement above 1e-9' if not bad else f'{bad} DISAGREEMENTS'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
