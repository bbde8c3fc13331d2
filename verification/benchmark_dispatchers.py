"""Dispatchers side by side beyond the paper's problems, and the time each decision takes.

Runs olisipo, olisipo-plus and esterel (the same world, seeds and budgets,
docs/MODEL.md section 8) on

1. the robot-delivery problems (plans by LPG) with seeded random probability
   files (``benchmark_search.DELIVERY_RANGES``), and
2. generated factory problems SF4-SF6 and AF4-AF5 (tamer, one random
   configuration each),

and prints each dispatcher's successes ``k/n`` with the Wilson interval and
olisipo-plus's difference to olisipo.  It then times every call of
``Dispatcher.next`` on SF3/AF3 configurations (planner time included: the
planner is cached per state as in the experiment) and prints the median and
the 99th percentile per dispatcher.  Timings are printed, never asserted.

Usage::

    python verification/benchmark_dispatchers.py            # 100 trials per problem and dispatcher
    python verification/benchmark_dispatchers.py --quick    # 20 trials, fewer problems
    python verification/benchmark_dispatchers.py --delivery-only --trials 20 --pgen-budget 0.1 \
        --delivery 'w[4-8]_m[35]_g2'                         # the delivery comparison alone, bounded

With a PGen budget in seconds (``--pgen-budget``, needed on the delivery
problems, where an unbounded PGen call takes seconds) the decisions depend on
the machine's speed, so these figures are not bit-reproducible.
"""

from __future__ import annotations

import argparse
import fnmatch
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

from benchmark_search import DELIVERY_RANGES  # noqa: E402

from olisipo_pgm.data import bundled, bundled_names  # noqa: E402
from olisipo_pgm.dispatch import make_dispatcher  # noqa: E402
from olisipo_pgm.errors import OlisipoError  # noqa: E402
from olisipo_pgm.experiment import run_trial, trial_seed, wilson_interval  # noqa: E402
from olisipo_pgm.generator import write_factory, write_models  # noqa: E402
from olisipo_pgm.model import load_model  # noqa: E402
from olisipo_pgm.pddl import load_problem  # noqa: E402
from olisipo_pgm.planning import CachedPlanner, make_planner  # noqa: E402

DISPATCHERS = ("olisipo", "olisipo-plus", "esterel")


class _Tolerant:
    """docs/MODEL.md section 8 inside a trial: a planner error is "no plan" for that call."""

    def __init__(self, inner):
        self.inner = inner
        self.name = inner.name
        self.failures = 0

    def plan(self, problem, state=None):
        try:
            return self.inner.plan(problem, state)
        except OlisipoError:
            self.failures += 1
            return None


class _Timed:
    """Wrap a dispatcher and record the wall time of every ``next``."""

    def __init__(self, inner, times: list[float]):
        self.inner = inner
        self.times = times
        self.name = inner.name

    def __getattr__(self, attr):
        return getattr(self.inner, attr)

    def next(self, observation):
        t0 = time.perf_counter()
        try:
            return self.inner.next(observation)
        finally:
            self.times.append(time.perf_counter() - t0)


def compare(label: str, problem, model, planner, trials: int, seed: int, budget: float | None,
            **options) -> dict:
    """Successes of every dispatcher in ``trials`` trials; ``options`` go to the dispatchers that take them."""
    row = {"problem": label}
    for d in DISPATCHERS:
        k = 0
        for t in range(trials):
            o = run_trial(problem, model,
                          lambda: make_dispatcher(d, problem, model, planner, budget=budget, **options),
                          trial_seed(seed, label, t))
            k += o.success
        row[d] = k
    row["trials"] = trials
    return row


def fmt(k: int, n: int) -> str:
    lo, hi = wilson_interval(k, n)
    return f"{k}/{n} [{lo:.3f}, {hi:.3f}]"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--trials", type=int, default=None)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--decisions-only", action="store_true", help="only the decision times on SF3/AF3")
    ap.add_argument("--pgen-budget", type=float, default=0.5,
                    help="seconds per PGen call on the delivery and factory problems (default 0.5; PGen is"
                         " not proven optimal there within seconds, see benchmark_search.py)")
    ap.add_argument("--delivery-only", action="store_true",
                    help="only the delivery comparison (no factories, no decision times)")
    ap.add_argument("--delivery", metavar="PATTERN", default="*",
                    help="delivery problems whose name (w4_m3_g2) matches this shell pattern (default: all 30)")
    ap.add_argument("--planner-timeout", type=float, default=20.0,
                    help="seconds per LPG call (default 20); a call out of time is no plan")
    ap.add_argument("--episode-budget", type=float, default=None,
                    help="olisipo-plus: seconds a planning episode may spend on alternatives on the delivery"
                         " problems (default: none, bounded by its goal orders alone; each alternative is an"
                         " LPG call of ~0.5 s there)")
    ap.add_argument("--leave-states", type=int, default=None,
                    help="olisipo-plus: places left by its Monte Carlo runs valued by a new order (default 64)")
    args = ap.parse_args(argv)
    trials = args.trials or (20 if args.quick else 100)
    plus = {k: v for k, v in (("episode_budget", args.episode_budget), ("leave_states", args.leave_states))
            if v is not None}
    rows = []
    work = Path(tempfile.mkdtemp(prefix="olisipo-bench-disp-"))
    delivery = sorted(n for n in bundled_names() if n.startswith("delivery/")
                      and fnmatch.fnmatchcase(n.split("/", 1)[1], args.delivery))
    if args.quick:
        delivery = ["delivery/w4_m3_g2"]
    if args.decisions_only:
        delivery = []
    t_start = time.perf_counter()
    lpg = _Tolerant(CachedPlanner(make_planner("lpg", timeout=args.planner_timeout)))
    for name in delivery:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        (path,) = write_models(work / name.replace("/", "_"), problem, configs=1, seed=args.seed,
                               ranges=DELIVERY_RANGES, change_static=False)
        t0 = time.perf_counter()
        rows.append(compare(name, problem, load_model(path, problem), lpg, trials, args.seed, args.pgen_budget,
                            **plus))
        rows[-1]["seconds"] = round(time.perf_counter() - t0, 1)
        print(rows[-1], flush=True)
    tamer = CachedPlanner(make_planner("tamer"))
    factories = [("sf", 4), ("af", 4)] if args.quick else [("sf", 4), ("sf", 5), ("sf", 6), ("af", 4), ("af", 5)]
    if args.decisions_only or args.delivery_only:
        factories = []
    for kind, m in factories:
        g = write_factory(work / f"{kind}{m}", kind, m, configs=1, seed=args.seed)
        problem = load_problem(g.domain, g.problem)
        rows.append(compare(f"{kind}{m}/p1", problem, load_model(g.models[0], problem), tamer, trials, args.seed,
                            args.pgen_budget))
        print(rows[-1], flush=True)

    if rows:
        print(f"\n## Successes (seed {args.seed}, {trials} trials per problem and dispatcher)\n")
        print("| problem | " + " | ".join(DISPATCHERS) + " | plus - olisipo |")
        print("|---|" + "---|" * (len(DISPATCHERS) + 1))
        for r in rows:
            n = r["trials"]
            cells = [fmt(r[d], n) for d in DISPATCHERS]
            print(f"| {r['problem']} | " + " | ".join(cells) + f" | {(r['olisipo-plus'] - r['olisipo']) / n:+.3f} |")
        total = {d: sum(r[d] for r in rows) for d in DISPATCHERS}
        n = sum(r["trials"] for r in rows)
        print(f"| all {len(rows)} | " + " | ".join(fmt(total[d], n) for d in DISPATCHERS)
              + f" | {(total['olisipo-plus'] - total['olisipo']) / n:+.3f} |")
        print(f"\n{len(rows)} problems in {time.perf_counter() - t_start:.0f} s (PGen budget {args.pgen_budget:g} s,"
              f" LPG time limit {args.planner_timeout:g} s, olisipo-plus options {plus or 'the defaults'};"
              f" {lpg.failures} LPG calls failed (an invalid plan, or a planner error) and counted as no plan)")
    if args.delivery_only:
        return 0

    print("\n## Decision time (every call of Dispatcher.next, planner included, cached per state)\n")
    names = ["sf3/p1", "sf3/p6", "af3/p1", "af3/p4", "af3/p8"]
    print("| dispatcher | calls | median ms | p99 ms |")
    print("|---|---|---|---|")
    for d in DISPATCHERS:
        times: list[float] = []
        for name in names:
            b = bundled(name)
            problem = load_problem(*b.pddl_paths())
            model = load_model(b.model, problem)
            for t in range(trials):
                run_trial(problem, model, lambda: _Timed(make_dispatcher(d, problem, model, tamer), times),
                          trial_seed(args.seed, name, t))
        times.sort()
        p99 = times[min(len(times) - 1, int(0.99 * len(times)))]
        print(f"| {d} | {len(times)} | {1000 * statistics.median(times):.3f} | {1000 * p99:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
