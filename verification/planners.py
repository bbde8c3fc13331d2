"""Solve times of the planners that work here, on SF3, AF3 and robot-delivery problems.

Run: ``python verification/planners.py [--repeat 5]``.  Each figure is the
median wall-clock time of ``make_planner(name).plan(problem)`` (planning plus
validation) over the repeats, after one warm-up call; "-" marks a planner that
cannot plan the problem (with the reason).
"""

from __future__ import annotations

import argparse
import statistics
import time

from olisipo_pgm.data import bundled
from olisipo_pgm.errors import OlisipoError
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import available_engines, make_planner

PROBLEMS = ["sf3", "af3", "delivery/w4_m3_g2", "delivery/w5_m4_g3", "delivery/w6_m4_g3",
            "delivery/w7_m5_g2", "delivery/w8_m5_g3"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    engines = available_engines()
    print(f"planners available: {', '.join(engines)}; median of {args.repeat} runs after a warm-up\n")
    print(f"{'problem':<20} {'planner':<7} {'median s':>9} {'actions':>7} {'makespan':>9}")
    for name in PROBLEMS:
        problem = load_problem(*bundled(name).pddl_paths())
        for engine in engines:
            planner = make_planner(engine)
            try:
                plan = planner.plan(problem)
            except OlisipoError as exc:
                print(f"{name:<20} {engine:<7} {'-':>9}  {str(exc).split(':')[-1].strip()[:60]}")
                continue
            if plan is None:
                print(f"{name:<20} {engine:<7} {'-':>9}  no plan")
                continue
            times = []
            for _ in range(args.repeat):
                t = time.perf_counter()
                planner.plan(problem)
                times.append(time.perf_counter() - t)
            print(f"{name:<20} {engine:<7} {statistics.median(times):>9.3f} {len(plan.steps):>7}"
                  f" {plan.makespan(problem):>9.2f}")


if __name__ == "__main__":
    main()
