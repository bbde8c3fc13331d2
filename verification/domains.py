"""The IPC temporal benchmarks through the whole pipeline: one table row per domain × planner.

For every bundled IPC problem (``olisipo_pgm/data/ipc/<domain>/p01``, ``p02``,
see PROVENANCE.md) and every installed planner (tamer, aries, lpg), each stage
runs in turn, as a user would run them:

1. **plan**: the planner, with a time limit (``--planner-timeout``), and the
   validation every plan gets (ours, cross-checked with unified-planning's);
2. **graph**: the plan graph Π and its relaxation Π^f;
3. **evaluate**: ``P(A)`` and ``P(A ∩ G)`` of the plan's order, fast
   (:func:`olisipo_pgm.evaluator.evaluate_order`) against exact
   (:func:`olisipo_pgm.exact.evaluate_exact`); they must agree to 1e-9;
4. **search**: PGen from ``:init`` with a budget;
5. **simulate**: the plan's order open-loop in the world; the frequency of
   success must lie within the Wilson interval (z = 3.29) of the model's
   ``P(A ∩ G)``;
6. **experiment**: Olisipo against Esterel (:func:`olisipo_pgm.experiment.run_experiment`,
   PGen budgeted through ``dispatcher_options``), 30 trials of each on p01 and 15 on
   p02 (``--trials``): a trial of a 10 to 30-step plan with LPG replanning takes about
   a second on the shared 2-core machine, and the whole run must stay within 15 minutes.

Each row runs in a child process with a wall-clock limit (``--row-limit``),
since tamer does not honour time limits (it plans Floortile p01 in 150 s); a
row that runs out says which stage it had reached.

A row says ``worked`` with the figures, or the stage that failed and its
one-line reason (a planner that cannot plan a domain is a reason, not a crash).
The exit status is 1 if a check disagreed (fast != exact, world != model) or a
stage raised anything but an :class:`~olisipo_pgm.errors.OlisipoError`.

Usage::

    python verification/domains.py             # every problem; 30 trials per dispatcher on p01
    python verification/domains.py --quick     # p01 only, 10 trials
    python verification/domains.py --trials 200 --row-limit 900   # a few hundred trials
    python verification/domains.py --only matchcellar --planners tamer
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
import traceback

from olisipo_pgm.data import IPC_DOMAINS, bundled, bundled_names
from olisipo_pgm.errors import OlisipoError
from olisipo_pgm.evaluator import evaluate_order
from olisipo_pgm.exact import evaluate_exact
from olisipo_pgm.experiment import ProblemConfig, run_experiment, wilson_interval
from olisipo_pgm.model import load_model
from olisipo_pgm.partial_order import build_plan_graph, relax
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import check_timed_happenings, installed_planners, make_planner, up_verdict
from olisipo_pgm.search import PGen
from olisipo_pgm.world import simulate_open_loop

TOL = 1e-9
Z_CHECK = 3.29   # a 99.9 % interval: a world that disagrees with the model fails, sampling noise rarely does


_LOADED: dict = {}


def load(name: str):
    """The problem and model of a bundled name, loaded once (rows are forked from this process)."""
    if name not in _LOADED:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        _LOADED[name] = (problem, load_model(b.model, problem))
    return _LOADED[name]


class CheckFailed(Exception):
    """Two computations that must agree did not."""


def run_row(name: str, planner: str, *, timeout: float, budget: float, sim_trials: int,
            exp_trials: int, exact_limit: int, report=None) -> tuple[str, str, list[str]]:
    """Run every stage on one problem with one planner; return ``(status, detail, figures)``.

    ``report(stage, figures)``, when given, is called as each stage begins.
    """
    figures: list[str] = []
    stage = "load"

    class _Stages:
        def __setattr__(self, _, value):
            nonlocal stage
            stage = value
            if report is not None:
                report(value, list(figures))

    at = _Stages()
    try:
        b = bundled(name)
        problem, model = load(name)
        at.stage = "plan"
        t0 = time.perf_counter()
        plan = make_planner(planner, timeout=timeout).plan(problem)
        if plan is None:
            raise OlisipoError(f"no plan found ({make_planner(planner).name})")
        figures.append(f"{len(plan.steps)} steps, {time.perf_counter() - t0:.1f} s")
        ours = check_timed_happenings(plan.happenings(problem), problem)
        theirs = up_verdict(plan, problem)
        if (ours is None) != (theirs is None):
            raise CheckFailed(f"validators disagree: ours {ours}, unified-planning's {theirs}")
        at.stage = "graph"
        graph = build_plan_graph(problem, plan)
        relaxed = relax(graph)
        order = plan.order(problem)
        at.stage = "evaluate"
        fast = evaluate_order(problem, model, order)
        if len(order) <= exact_limit:
            exact = evaluate_exact(problem, model, order)
            if abs(fast.p_success - exact.p_success) > TOL or abs(fast.p_actions - exact.p_actions) > TOL:
                raise CheckFailed(f"fast {fast.p_success:.12g} != exact {exact.p_success:.12g}")
            figures.append(f"P(A∩G)={fast.p_success:.4f} (= exact)")
        else:
            figures.append(f"P(A∩G)={fast.p_success:.4f} (exact skipped: {len(order)} happenings)")
        at.stage = "search"
        t0 = time.perf_counter()
        result = PGen(problem, model, relaxed).search(budget=budget)
        if not result.found:
            raise OlisipoError("PGen found no order of the plan's happenings")
        figures.append(f"PGen {result.p_success:.4f}{'' if result.optimal else ' (budget)'}"
                       f" {time.perf_counter() - t0:.1f} s")
        at.stage = "simulate"
        sim = simulate_open_loop(problem, model, order, sim_trials, seed=1)
        lo, hi = wilson_interval(sim.successes, sim.trials, Z_CHECK)
        if not lo - TOL <= fast.p_success <= hi + TOL:
            raise CheckFailed(f"world {sim.successes}/{sim.trials} outside [{lo:.3f}, {hi:.3f}] around the"
                              f" model's {fast.p_success:.4f}")
        figures.append(f"world {sim.successes}/{sim.trials}")
        at.stage = "experiment"
        with tempfile.TemporaryDirectory(prefix="olisipo-domains-") as tmp:
            cfg = ProblemConfig(name, str(b.domain), str(b.problem), str(b.model), planner,
                                planner_timeout=timeout)
            res = run_experiment([cfg], ("olisipo", "esterel"), trials=exp_trials, seed=0, out=tmp,
                                 overwrite=True, dispatcher_options={"budget": budget})
        summ = res.summaries[0].dispatchers
        figures.append(" ".join(f"{d} {summ[d].successes}/{summ[d].trials}" for d in ("olisipo", "esterel")))
        return "worked", "", figures
    except CheckFailed as exc:
        return "CHECK FAILED", f"{stage}: {exc}", figures
    except OlisipoError as exc:
        return "refused" if stage in ("load", "plan") else "failed", f"{stage}: {_one_line(str(exc))}", figures
    except Exception as exc:  # noqa: BLE001 - a bug: print it, go on with the next row
        traceback.print_exc(file=sys.stderr)
        return "BUG", f"{stage}: {type(exc).__name__}: {_one_line(str(exc))}", figures


def run_row_limited(limit: float, name: str, planner: str, **options) -> tuple[str, str, list[str]]:
    """:func:`run_row` in a child process stopped after ``limit`` seconds (tamer ignores time limits)."""
    import multiprocessing as mp

    ctx = mp.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)

    def child():
        try:
            out = run_row(name, planner, report=lambda st, figs: send.send(("at", st, figs)), **options)
            send.send(("done", out))
        finally:
            send.close()

    proc = ctx.Process(target=child, daemon=True)
    proc.start()
    send.close()
    deadline = time.monotonic() + limit
    stage, figures = "load", []
    while True:
        left = deadline - time.monotonic()
        if left <= 0 or not recv.poll(left):
            proc.terminate()
            proc.join(5)
            if proc.is_alive():
                proc.kill()
            return "timed out", f"{stage}: still running after {limit:g} s", figures
        try:
            msg = recv.recv()
        except EOFError:
            proc.join(5)
            return "BUG", f"{stage}: the row's process died (status {proc.exitcode})", figures
        if msg[0] == "done":
            proc.join(5)
            return msg[1]
        stage, figures = msg[1], msg[2]


def _one_line(text: str, width: int = 160) -> str:
    line = " ".join(text.split())
    return line if len(line) <= width else line[:width - 1] + "…"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="p01 of every domain, fewer trials")
    ap.add_argument("--only", nargs="*", default=None, help="domains to run (default: all bundled)")
    ap.add_argument("--planners", nargs="*", default=None, help="planners (default: every installed one)")
    ap.add_argument("--timeout", type=float, default=None, help="planner time limit per call, seconds")
    ap.add_argument("--trials", type=int, default=None,
                    help="experiment trials per dispatcher on p01 (a quarter, at least 20, on p02)")
    ap.add_argument("--row-limit", type=float, default=None, help="wall-clock limit of one row, seconds")
    args = ap.parse_args(argv)
    timeout = args.timeout or (20.0 if args.quick else 30.0)
    exp_trials = args.trials or (10 if args.quick else 30)
    row_limit = args.row_limit or 90.0
    sim_trials = 500 if args.quick else 1000
    budget = 1.0
    planners = args.planners or [p for p in installed_planners() if p in ("tamer", "aries", "lpg")]
    domains = args.only or list(IPC_DOMAINS)
    names = [n for n in bundled_names() if n.startswith("ipc/") and n.split("/")[1] in domains
             and (not args.quick or n.endswith("/p01"))]
    t_all = time.perf_counter()
    print(f"| problem | planner | result | figures |\n|---|---|---|---|", flush=True)
    bad = 0
    for name in names:
        try:
            load(name)
        except OlisipoError:
            pass  # each row reports it
        for planner in planners:
            t0 = time.perf_counter()
            trials = exp_trials if name.endswith("/p01") else max(10, exp_trials // 2)
            status, detail, figures = run_row_limited(row_limit, name, planner, timeout=timeout,
                                                      budget=budget, sim_trials=sim_trials,
                                                      exp_trials=trials, exact_limit=400)
            bad += status in ("CHECK FAILED", "BUG")
            text = "; ".join(figures)
            if detail:
                text = (text + "; " if text else "") + detail
            print(f"| {name} | {planner} | {status} | {text} ({time.perf_counter() - t0:.0f} s) |", flush=True)
    print(f"\n{len(names)} problems × {len(planners)} planners in {time.perf_counter() - t_all:.0f} s;"
          f" {bad} check failures or bugs", flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
