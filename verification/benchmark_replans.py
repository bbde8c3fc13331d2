"""Replans without rebuilding (issue 19, item 3): where a replan's time goes, and the delivery planner calls.

Two parts, both printed, never asserted (timings depend on the machine's load):

1. ``replan``: on Depots p01 and a delivery problem, states along LPG's plan;
   per state, the time to build the state's unified-planning problem and
   write its PDDL the old way (:func:`problem_from_state_reference` and a new
   ``PDDLWriter``) and from the problem's :class:`ReplanTemplate`, the LPG run
   itself, and the validation: the project's own checker, and
   unified-planning's second opinion that trials no longer ask.
2. ``delivery``: Esterel trials on delivery problems with the seeded random
   probability files of ``benchmark_dispatchers.py`` (``DELIVERY_RANGES``),
   LPG with ``seed_retries`` 0 (the behaviour before the retries) and the
   default :data:`LPG_SEED_RETRIES`; per run the planner calls, the calls that
   reached LPG (cache misses), the rejected ones (an invalid plan or a crash,
   after the reruns) and the reruns.  Every plan our validator accepted in
   those trials is also given to unified-planning's validator, to show that
   trials dropping its opinion change no outcome there.
3. ``opinion`` (on request): the same count in trials on bundled configurations
   (``--names``, by default the IPC p01 problems), with their own planner and model.

Usage::

    python verification/benchmark_replans.py                       # both parts
    python verification/benchmark_replans.py --part delivery --trials 8 --delivery 'w[4-8]_m[35]_g2'
    python verification/benchmark_replans.py --part opinion --names 'ipc/*/p01,sf3/p1,af3/p4' --trials 20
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
from olisipo_pgm.experiment import run_trial, trial_seed  # noqa: E402
from olisipo_pgm.generator import write_models  # noqa: E402
from olisipo_pgm.model import load_model  # noqa: E402
from olisipo_pgm.pddl import load_problem  # noqa: E402
from olisipo_pgm.planning import CachedPlanner, LPGPlanner, PlanRequest, up_verdict, validate_plan  # noqa: E402
from olisipo_pgm.planning.lpg import LPG_SEED_RETRIES  # noqa: E402
from olisipo_pgm.planning.state import problem_from_state_reference, replan_template  # noqa: E402


def _ms(xs) -> str:
    return f"{1000 * statistics.median(xs):.1f} ms" if xs else "-"


def _states_along(problem, plan, k: int):
    """Up to ``k`` states along ``plan`` where nothing is executing (where a replan starts)."""
    order = plan.order(problem)
    out = []
    for i in range(1, len(order)):
        run = problem.run(order[:i], require_goal=False)
        if not run.executing and run.state not in out:
            out.append(run.state)
    step = max(1, len(out) // k)
    return out[::step][:k]


def part_replan(names, k: int) -> None:
    from unified_planning.io import PDDLWriter

    print("## Where a replan's time goes (median over states along LPG's plan)\n")
    print("| problem | states | build + write, old | template | LPG run | validate ours | unified-planning's |")
    print("|---|---|---|---|---|---|---|")
    for name in names:
        problem = load_problem(*bundled(name).pddl_paths())
        lpg = LPGPlanner()
        plan = lpg.plan(problem)
        states = _states_along(problem, plan, k)
        t0 = time.perf_counter()
        template = replan_template(problem)
        template.problem_text(problem.init)
        t_template = time.perf_counter() - t0
        old, new, run, ours, theirs = [], [], [], [], []
        for s in states:
            t0 = time.perf_counter()
            w = PDDLWriter(problem_from_state_reference(problem, s))
            w.get_domain()
            w.get_problem()
            t1 = time.perf_counter()
            template.domain()
            template.problem_text(s)
            t2 = time.perf_counter()
            out = lpg._plan(PlanRequest(problem, s))
            t3 = time.perf_counter()
            old.append(t1 - t0)
            new.append(t2 - t1)
            run.append(t3 - t2)
            if hasattr(out, "steps"):
                try:
                    t4 = time.perf_counter()
                    validate_plan(out, problem, s, up_check=False)
                    t5 = time.perf_counter()
                    up_verdict(out, problem, s)
                    t6 = time.perf_counter()
                    ours.append(t5 - t4)
                    theirs.append(t6 - t5)
                except Exception:  # noqa: BLE001 - an invalid plan is timed no further
                    pass
        print(f"| {name} | {len(states)} | {_ms(old)} | {_ms(new)} (built once in {1000 * t_template:.0f} ms)"
              f" | {_ms(run)} | {_ms(ours)} | {_ms(theirs)} |", flush=True)


class _SecondOpinion:
    """Wrap a tolerant planner: give every plan it returns to unified-planning's validator too, and count."""

    def __init__(self, inner):
        self.inner = inner
        self.name = inner.name
        self.plans = 0
        self.disagree = 0
        self.cases = []   # (problem, state, plan, unified-planning's reason) of each disagreement

    def plan(self, problem, state=None):
        out = self.inner.plan(problem, state)
        if out is not None:
            self.plans += 1
            verdict = up_verdict(out, problem, state)
            if verdict is not None:
                self.disagree += 1
                self.cases.append((problem, state, out, verdict[0]))
        return out


def _print_cases(cases) -> None:
    for problem, state, plan, why in cases:
        print(f"\n{problem.name}: unified-planning refuses a plan ours accepts: {why}")
        print("  state: " + " ".join(sorted(problem.init if state is None else state)))
        for s in sorted(plan.steps, key=lambda s: s.time):
            print(f"  {s.time:g}: {s.action} [{s.duration}]")

    def __getattr__(self, attr):
        return getattr(self.inner, attr)


def part_delivery(pattern: str, trials: int, seed: int, timeout: float, dispatchers,
                  retries_tried=(0, LPG_SEED_RETRIES)) -> None:
    names = sorted(n for n in bundled_names() if n.startswith("delivery/")
                   and fnmatch.fnmatchcase(n.split("/", 1)[1], pattern))
    work = Path(tempfile.mkdtemp(prefix="olisipo-bench-replans-"))
    print(f"\n## Delivery planner calls ({len(names)} problems, {trials} trials of {', '.join(dispatchers)},"
          f" LPG time limit {timeout:g} s)\n")
    print("| seed retries | calls | LPG calls (misses) | rejected | rejected % of LPG calls | reruns |"
          " plans UP also judged | UP disagrees | successes | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    loaded = []
    for name in names:
        problem = load_problem(*bundled(name).pddl_paths())
        (path,) = write_models(work / name.replace("/", "_"), problem, configs=1, seed=seed,
                               ranges=DELIVERY_RANGES, change_static=False)
        loaded.append((name, problem, load_model(path, problem)))
    cases = []
    for retries in retries_tried:
        lpg = LPGPlanner(timeout=timeout, seed_retries=retries)
        cache = CachedPlanner(lpg.tolerant())
        planner = _SecondOpinion(cache)
        wins = 0
        t0 = time.perf_counter()
        for name, problem, model in loaded:
            for d in dispatchers:
                for t in range(trials):
                    o = run_trial(problem, model,
                                  lambda: make_dispatcher(d, problem, model, planner, 10, 200, **(
                                      {"budget": 0.1} if d != "esterel" else {})),
                                  trial_seed(seed, name, t))
                    wins += o.success
        rate = 100 * lpg.rejected / max(1, lpg.calls)
        print(f"| {retries} | {cache.calls} | {lpg.calls} | {lpg.rejected} | {rate:.1f} % | {lpg.retries} |"
              f" {planner.plans} | {planner.disagree} | {wins}/{len(loaded) * trials * len(dispatchers)} |"
              f" {time.perf_counter() - t0:.0f} |", flush=True)
        cases.extend(planner.cases)
    _print_cases(cases)


def part_second_opinion(names, trials: int, seed: int, dispatchers) -> None:
    """Trials on bundled configurations: how often unified-planning refuses a plan our validator accepted."""
    from olisipo_pgm.experiment import _load, _load_world, bundled_config

    print(f"\n## unified-planning's opinion on the plans trials accepted ({trials} trials of"
          f" {', '.join(dispatchers)}, bundled planner and model)\n")
    print("| configuration | planner | plans | UP disagrees | seconds |")
    cases = []
    print("|---|---|---|---|---|")
    for name in names:
        config = bundled_config(name)
        problem, model, planner = _load(config)
        world = _load_world(config)
        judged = _SecondOpinion(planner.inner)
        t0 = time.perf_counter()
        for d in dispatchers:
            for t in range(trials):
                run_trial(problem, world, lambda: make_dispatcher(d, problem, model, judged, 10, 200),
                          trial_seed(seed, config.stream or config.name, t))
        print(f"| {name} | {config.planner} | {judged.plans} | {judged.disagree} |"
              f" {time.perf_counter() - t0:.0f} |", flush=True)
        cases.extend(judged.cases)
    _print_cases(cases)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=("replan", "delivery", "opinion", "both"), default="both",
                    help="both: replan and delivery; opinion: unified-planning's verdicts in trials on --names")
    ap.add_argument("--names", default="ipc/*/p01",
                    help="opinion: bundled configurations, comma-separated patterns (default 'ipc/*/p01')")
    ap.add_argument("--states", type=int, default=10, help="states per problem in the replan part (default 10)")
    ap.add_argument("--trials", type=int, default=8, help="trials per delivery problem and dispatcher (default 8)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--delivery", metavar="PATTERN", default="w[4-8]_m[35]_g2",
                    help="delivery problems whose name matches this shell pattern (default w[4-8]_m[35]_g2)")
    ap.add_argument("--dispatchers", default="esterel",
                    help="comma-separated; olisipo runs with a 0.1 s PGen budget (default esterel)")
    ap.add_argument("--planner-timeout", type=float, default=20.0)
    ap.add_argument("--retries", default=f"0,{LPG_SEED_RETRIES}",
                    help=f"delivery: LPG seed retries to compare, comma-separated (default 0,{LPG_SEED_RETRIES})")
    args = ap.parse_args(argv)
    if args.part in ("replan", "both"):
        part_replan(["ipc/depots/p01", "delivery/w6_m4_g3"], args.states)
    if args.part in ("delivery", "both"):
        part_delivery(args.delivery, args.trials, args.seed, args.planner_timeout, args.dispatchers.split(","),
                      tuple(int(r) for r in args.retries.split(",")))
    if args.part == "opinion":
        from olisipo_pgm.data import expand_names

        part_second_opinion(expand_names(args.names.split(",")), args.trials, args.seed,
                            args.dispatchers.split(","))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
