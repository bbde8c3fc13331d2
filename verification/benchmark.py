"""Time one incremental push against one exact evaluation of the same prefix.

For prefixes of 10, 20 and 40 layers of long plans, this measures

- the median time of one ``IncrementalEvaluator.push`` of the prefix's last
  happening onto an evaluator holding the rest of the prefix (what one step of
  the search costs);
- the median time of one exact evaluation of the whole prefix: building its
  pruned DBN directly and running pgmpy variable elimination on it (P(A) and
  P(A ∩ G) together), and the same on the unpruned DBN;

- the median time of one evaluation of the whole prefix by the fast
  evaluator (a new ``IncrementalEvaluator`` and one push per happening);
- the median time of one exact evaluation of the same pruned DBN (built
  once beforehand, its build timed apart) by pyAgrum's LazyPropagation
  (``olisipo_pgm.exact`` method ``agrum``; skipped when pyAgrum is not
  installed) and by pgmpy variable elimination;

checks that they all agree within 1e-9, prints a table, then fast / pyAgrum /
pgmpy VE side by side for the whole prefix, and ends with the line
``speedup fast/exact: <x>`` (exact pruned over one push, 20 layers, robot
delivery).

Plans: robot delivery ``delivery/w8_m5_g3`` planned with LPG (30 happenings,
106 facts), and, for the 40-layer prefix, the Advanced Factory chain with 11
machines (maintain m1, go to m2, maintain m2, …: 42 happenings) with a seeded
random probability model; if LPG is not available the factory chain is used
throughout.

Usage::

    python verification/benchmark.py           # 7 exact runs, 2000 pushes per case
    python verification/benchmark.py --quick   # 3 exact runs, 300 pushes
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from olisipo_pgm.data import bundled
from olisipo_pgm.dbn import build_dbn, build_pruned_dbn, import_pgmpy
from olisipo_pgm.evaluator import IncrementalEvaluator
from olisipo_pgm.exact import METHODS, evaluate_dbn
from olisipo_pgm.generator import factory_domain, factory_problem, random_model
from olisipo_pgm.pddl import Happening, load_problem


def factory_chain(machines: int, seed: int = 7):
    """The AF problem with ``machines`` machines, its sequential order, and a random model."""
    d = Path(tempfile.mkdtemp(prefix="olisipo-bench-"))
    (d / "domain.pddl").write_text(factory_domain("af"))
    (d / "problem.pddl").write_text(factory_problem("af", machines))
    problem = load_problem(d / "domain.pddl", d / "problem.pddl")
    order = []
    for i in range(1, machines + 1):
        order += [Happening.parse(f"start (maintain_machine m{i})"),
                  Happening.parse(f"end (maintain_machine m{i})")]
        if i < machines:
            order += [Happening.parse(f"start (go_to_machine m{i} m{i + 1})"),
                      Happening.parse(f"end (go_to_machine m{i} m{i + 1})")]
    check = problem.run(order)
    if not check.valid:
        raise RuntimeError(f"the factory chain is not a valid plan: {check.reason}")
    return f"af{machines} chain", problem, random_model(problem, seed), tuple(order)


def delivery_plan(name: str = "delivery/w8_m5_g3", seed: int = 7):
    from olisipo_pgm.planning import make_planner

    b = bundled(name)
    problem = load_problem(*b.pddl_paths())
    plan = make_planner("lpg").plan(problem)
    if plan is None:
        return None
    return name, problem, random_model(problem, seed, change_static=False), tuple(plan.order(problem))


def time_push(problem, model, prefix, repeats: int) -> float:
    ev = IncrementalEvaluator(problem, model)
    for h in prefix[:-1]:
        ev.push(h)
    last = prefix[-1]
    times = []
    clock = time.perf_counter_ns
    for _ in range(repeats):
        t0 = clock()
        ev.push(last)
        t1 = clock()
        ev.pop()
        times.append(t1 - t0)
    return statistics.median(times) * 1e-9


def time_order(problem, model, prefix, repeats: int) -> float:
    """Median time of evaluating the whole prefix with a fresh fast evaluator."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        ev = IncrementalEvaluator(problem, model)
        for h in prefix:
            ev.push(h)
        ev.p_success()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def median_time(f, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def time_exact(build, problem, model, prefix, repeats: int, method: str = "ve"):
    times = []
    result = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = evaluate_dbn(build(problem, model, prefix), method)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), result


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    args = ap.parse_args(argv)
    exact_runs, pushes = (3, 300) if args.quick else (7, 2000)
    import_pgmpy()
    chain = factory_chain(11)
    try:
        delivery = delivery_plan()
    except Exception as exc:   # LPG missing or failing: fall back on the factory chain
        print(f"(robot delivery unavailable: {exc}; using the factory chain)")
        delivery = None
    cases = []
    for layers in (10, 20, 40):
        src = delivery if delivery is not None and len(delivery[3]) >= layers else chain
        cases.append((layers, src))
    header = (f"{'plan':<20} {'layers':>6} {'push (µs)':>10} {'exact pruned (ms)':>18}"
              f" {'exact unpruned (ms)':>20} {'pruned/push':>12} {'unpruned/push':>14}")
    print(header)
    print("-" * len(header))
    speedup_20 = None
    bad = False
    agrum = METHODS["agrum"].available()
    side_by_side = []
    for layers, (name, problem, model, order) in cases:
        prefix = order[:layers]
        push = time_push(problem, model, prefix, pushes)
        t_order = time_order(problem, model, prefix, max(20, pushes // 20))
        t_pruned, r_pruned = time_exact(build_pruned_dbn, problem, model, prefix, exact_runs)
        t_full, r_full = time_exact(build_dbn, problem, model, prefix, max(1, exact_runs // 2))
        checked = [r_pruned, r_full]
        t_agrum = None
        dbn = build_pruned_dbn(problem, model, prefix)
        t_build = median_time(lambda: build_pruned_dbn(problem, model, prefix), exact_runs)
        t_ve = median_time(lambda: evaluate_dbn(dbn, "ve"), exact_runs)
        if agrum:
            evaluate_dbn(dbn, "agrum")   # warm pyAgrum up
            t_agrum = median_time(lambda: evaluate_dbn(dbn, "agrum"), exact_runs)
            checked.append(evaluate_dbn(dbn, "agrum"))
        side_by_side.append((name, layers, t_order, t_build, t_agrum, t_ve))
        ev = IncrementalEvaluator(problem, model)
        for h in prefix:
            ev.push(h)
        for r in checked:
            if abs(r.p_actions - ev.p_actions) > 1e-9 or abs(r.p_success - ev.p_success()) > 1e-9:
                print(f"DISAGREEMENT on {name} / {layers}: fast {ev.p_actions}, {ev.p_success()};"
                      f" exact {r.p_actions}, {r.p_success}", file=sys.stderr)
                bad = True
        print(f"{name:<20} {layers:>6} {push * 1e6:>10.2f} {t_pruned * 1e3:>18.1f} {t_full * 1e3:>20.1f}"
              f" {t_pruned / push:>12.0f} {t_full / push:>14.0f}")
        if layers == 20:
            speedup_20 = t_pruned / push
    print("-" * len(header))
    print()
    header = (f"{'whole prefix':<20} {'layers':>6} {'fast (ms)':>10} {'pyAgrum (ms)':>13} {'pgmpy VE (ms)':>14}"
              f" {'build DBN (ms)':>15} {'pyAgrum/fast':>13} {'VE/pyAgrum':>11}")
    print(header)
    print("-" * len(header))
    for name, layers, t_order, t_build, t_agrum, t_ve in side_by_side:
        agrum_cols = ((f"{'(no pyAgrum)':>13}", "", "") if t_agrum is None else
                      (f"{t_agrum * 1e3:>13.2f}", f" {t_agrum / t_order:>13.0f}", f" {t_ve / t_agrum:>11.1f}"))
        print(f"{name:<20} {layers:>6} {t_order * 1e3:>10.3f} {agrum_cols[0]} {t_ve * 1e3:>14.1f}"
              f" {t_build * 1e3:>15.1f}{agrum_cols[1]}{agrum_cols[2]}")
    print("-" * len(header))
    print("(fast: a new evaluator and one push per happening; pyAgrum and pgmpy VE: P(A) and P(A ∩ G) on the"
          " pruned DBN, built once beforehand in 'build DBN')")
    print(f"speedup fast/exact: {speedup_20:.0f}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
