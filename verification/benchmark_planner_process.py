"""Benchmark what running a unified-planning engine in a child process costs per call.

:class:`olisipo_pgm.planning.UPPlanner` runs the engine (tamer by default) in a
forked child under a memory limit, killed at the timeout.  For each problem the
script times, over ``--repeats`` calls (median, seconds):

* ``in process``: the engine in this process (``UPPlanner._solve``, what the
  child runs: the call before issue 13);
* ``child``: the same call in a forked child (``UPPlanner._plan``, the problem's planner process);
* ``overhead``: their difference, the price of the limits (the process is
  forked at the problem's first call, printed apart, and then serves every call);

from ``:init`` and from the observed states a replan sees (the states after
each prefix of the plan's happenings, which is what the dispatchers ask for).
The plan returned in the child is checked to be the one returned in process.

Usage::

    python verification/benchmark_planner_process.py                 # sf3/p1 and af3/p1, 15 repeats
    python verification/benchmark_planner_process.py --names sf3 af3/p4 --repeats 30

Timings are wall-clock on the machine that runs it (its load is printed); nothing is asserted.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from olisipo_pgm.data import bundled
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import NoPlan, PlanRequest, UPPlanner, sort_simultaneous_steps


def _median_seconds(fn, repeats: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def _canonical(out):
    return out if isinstance(out, NoPlan) else sort_simultaneous_steps(out)


def _states(problem, planner) -> list[frozenset[str] | None]:
    """``None`` (``:init``) and the states after every prefix of the plan's happenings."""
    plan = planner.plan(problem)
    states: list[frozenset[str] | None] = [None]
    s = problem.init
    for h in plan.order(problem)[:-1]:
        s = problem.successor(s, h)
        if not problem.goal_holds(s):
            states.append(s)
    return states


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--names", nargs="+", default=["sf3/p1", "af3/p1"])
    ap.add_argument("--engine", default="tamer")
    ap.add_argument("--repeats", type=int, default=15)
    args = ap.parse_args(argv)
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}; {args.engine},"
          f" median of {args.repeats} calls per state")
    print(f"{'problem':<10} {'state':<8} {'in process s':>13} {'child s':>9} {'overhead s':>11}")
    for name in args.names:
        problem = load_problem(*bundled(name).pddl_paths())
        planner = UPPlanner(args.engine)
        t0 = time.perf_counter()
        planner.plan(problem)   # the first call forks the problem's planner process
        first = time.perf_counter() - t0
        overheads = []
        for k, state in enumerate(_states(problem, planner)):
            request = PlanRequest(problem, state)
            _ = request.up_problem   # built once, outside both timings, as Planner.plan does
            here, p_here = _median_seconds(lambda: planner._solve(request), args.repeats)
            child, p_child = _median_seconds(lambda: planner._plan(request), args.repeats)
            if _canonical(p_here) != _canonical(p_child):
                raise SystemExit(f"{name}: the child's plan differs from the one found in process")
            overheads.append(child - here)
            label = ":init" if state is None else f"after {k}"
            print(f"{name:<10} {label:<8} {here:13.4f} {child:9.4f} {child - here:11.4f}", flush=True)
        print(f"{name:<10} {'median':<8} {'':>13} {'':>9} {statistics.median(overheads):11.4f}"
              f"   (first call, with the fork and validation: {first:.4f} s)")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
