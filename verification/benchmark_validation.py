"""Benchmark plan validation: our checker is linear in the plan's length, unified-planning's is not.

The plans are long valid plans of AF3 (bundled): the robot maintains m1, then
goes round the three machines, maintaining each one it reaches, for as many
steps as asked (every step starts 0.01 after the previous one ends).  For each
length the script prints the median wall-clock seconds of

* ``ours``: :func:`olisipo_pgm.planning.validate_plan` with ``up_check=False``
  (the durations, the happenings' order and :func:`check_timed_happenings`),
  and its cost per step, which stays flat when the time is linear;
* ``up``: unified-planning's time-triggered validator alone
  (:func:`olisipo_pgm.planning.up_verdict`), only with ``--up`` and only up
  to ``--up-max`` steps (issue 13 measured 9 / 24 / 85 s for 500 / 1000 / 2000).

``validate_plan`` asks unified-planning only for plans of at most
:data:`olisipo_pgm.planning.UP_VALIDATION_MAX_STEPS` steps.

Usage::

    python verification/benchmark_validation.py              # 499 999 1999 29999 steps, ours only
    python verification/benchmark_validation.py --up         # and unified-planning's up to 2000 steps
    python verification/benchmark_validation.py --steps 100 200 --repeats 5

Timings are wall-clock on the machine that runs it (its load is printed); nothing is asserted.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from olisipo_pgm.data import bundled
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import UP_VALIDATION_MAX_STEPS, PlanStep, TimedPlan, up_verdict, validate_plan

#: Separation between one step's end and the next step's start.
GAP = 0.01


def af3_tour(n: int) -> TimedPlan:
    """A valid AF3 plan of ``n`` steps (``n`` odd and >= 5 reaches the goal; even ``n`` are rounded up)."""
    steps = [PlanStep(0.0, "(maintain_machine m1)", 1.0)]
    here, t = 1, 1.0 + GAP
    while len(steps) < max(n, 5):
        there = here % 3 + 1
        steps.append(PlanStep(round(t, 6), f"(go_to_machine m{here} m{there})", 1.0))
        t += 1.0 + GAP
        steps.append(PlanStep(round(t, 6), f"(maintain_machine m{there})", 1.0))
        t += 1.0 + GAP
        here = there
    return TimedPlan(tuple(steps), f"af3 tour of {len(steps)} steps")


def median_seconds(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, nargs="+", default=[499, 999, 1999, 29999])
    ap.add_argument("--repeats", type=int, default=3, help="repeats per length for ours (median)")
    ap.add_argument("--up", action="store_true", help="also time unified-planning's validator (slow)")
    ap.add_argument("--up-max", type=int, default=2001, help="longest plan given to unified-planning")
    args = ap.parse_args(argv)

    problem = load_problem(*bundled("af3").pddl_paths())
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())};"
          f" unified-planning's opinion in validate_plan up to {UP_VALIDATION_MAX_STEPS} steps")
    print(f"{'steps':>7}  {'ours s':>9}  {'ours us/step':>12}  {'up s':>9}")
    for n in args.steps:
        plan = af3_tour(n)
        ours = median_seconds(lambda: validate_plan(plan, problem, up_check=False), args.repeats)
        up = "-"
        if args.up and len(plan.steps) <= args.up_max:
            t0 = time.perf_counter()
            verdict = up_verdict(plan, problem)
            up = f"{time.perf_counter() - t0:9.2f}" + ("" if verdict is None else " (invalid!)")
        print(f"{len(plan.steps):7d}  {ours:9.4f}  {1e6 * ours / len(plan.steps):12.1f}  {up:>9}", flush=True)
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
