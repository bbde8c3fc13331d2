"""The IPC temporal benchmarks through the whole pipeline: one table row per problem × planner.

For every bundled IPC problem (``olisipo_pgm/data/ipc/<domain>/p01``, ``p02``,
see PROVENANCE.md) and every installed planner (tamer, aries, lpg), each stage
runs in turn, as a user would run them:

1. **plan**: the planner, with a time limit (``--timeout``), and the
   validation every plan gets (ours, cross-checked with unified-planning's);
2. **graph**: the plan graph Π and its relaxation Π^f;
3. **evaluate**: ``P(A)`` and ``P(A ∩ G)`` of the plan's order, fast
   (:func:`olisipo_pgm.evaluator.evaluate_order`) against exact
   (:func:`olisipo_pgm.exact.evaluate_exact`); they must agree to 1e-9;
4. **search**: PGen from ``:init`` with a budget (``--search-budget``);
5. **simulate**: the plan's order open-loop in the world; the frequency of
   success must lie within the Wilson interval (z = 3.29) of the model's
   ``P(A ∩ G)``;
6. **experiment**: Olisipo against Esterel, ``--trials`` trials of each on p01
   and ``--trials-p02`` on p02, with PGen budgeted (``--pgen-budget``) and the
   planner time-limited inside the trials.  The trials are those of
   :func:`olisipo_pgm.experiment.run_experiment` (the same
   :func:`~olisipo_pgm.experiment.run_trial`, seeds and tolerant cached
   planner), run on the problem this process already loaded.  Olisipo's trial
   ``k`` and Esterel's alternate, so that a row stopped by its time limit
   (``--row-limit``) still compares the two on the same trials, and says so.

Every stage but the experiment runs first on every row, then the experiments
of the rows that worked, so that the time refusals and time-outs leave is
shared among the experiments.  Rows run in child processes, ``--workers`` at
a time, each with a wall-clock
limit, since tamer does not honour time limits (it plans Floortile p01 in
150 s): the plan stage is stopped ``--timeout`` + 15 s after it began, the
row after ``--row-limit`` seconds or its share of the time the run has left
(``--total-limit``, 870 s by default: a row refused in a second leaves its
time to the rows after it); a row stopped says which stage it had reached,
with the trials it had run.  ``--out FILE`` also writes the table to FILE.

A row says ``worked`` with the figures, or the stage that failed and its
one-line reason (a planner that cannot plan a domain is a reason, not a crash).
The exit status is 1 if a check disagreed (fast != exact, world != model) or a
stage raised anything but an :class:`~olisipo_pgm.errors.OlisipoError`.

Usage::

    python verification/domains.py                       # every problem; 200 trials per dispatcher on p01
    python verification/domains.py --out verification/domains.txt
    python verification/domains.py --quick               # p01 only, 10 trials
    python verification/domains.py --only matchcellar --planners tamer
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import re
import sys
import time
import traceback
from multiprocessing.connection import wait

from olisipo_pgm.data import IPC_DOMAINS, bundled, bundled_names
from olisipo_pgm.dispatch import make_dispatcher
from olisipo_pgm.errors import OlisipoError
from olisipo_pgm.evaluator import evaluate_order
from olisipo_pgm.exact import evaluate_exact
from olisipo_pgm.experiment import run_trial, trial_seed, wilson_interval
from olisipo_pgm.model import load_model
from olisipo_pgm.partial_order import build_plan_graph, relax
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import (CachedPlanner, check_timed_happenings, installed_planners, make_planner,
                                  up_verdict)
from olisipo_pgm.search import PGen
from olisipo_pgm.world import simulate_open_loop

TOL = 1e-9
Z_CHECK = 3.29   # a 99.9 % interval: a world that disagrees with the model fails, sampling noise rarely does
Z_PAPER = 1.9599
COLUMNS = ("plan", "fast − exact", "PGen", "world vs model", "Olisipo vs Esterel, success [95 % Wilson]")
PLAN_SLACK = 15.0   # seconds the plan stage may run beyond the planner's time limit (loading, validation)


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


class OutOfTime(Exception):
    """The row's time was up before the stage could run."""


def _rate(k: int, n: int) -> str:
    lo, hi = wilson_interval(k, n, Z_PAPER)
    return f"{k}/{n} [{lo:.3f}, {hi:.3f}]"


def run_experiment_stage(name: str, problem, model, planner_name: str, *, trials: int, timeout: float,
                         budget: float, deadline: float | None = None, seed: int = 0,
                         progress=None) -> str:
    """Olisipo's and Esterel's trials ``0 .. trials-1``, alternating, until done or ``deadline``.

    Returns the figure: both success counts with their 95 % Wilson intervals,
    and how many trials ran when the deadline stopped them.  ``progress(text)``,
    when given, gets the figure so far after every pair of trials (a row killed
    in a trial keeps it).
    """
    planner = CachedPlanner(make_planner(planner_name, timeout=timeout).tolerant())
    wins = {"olisipo": 0, "esterel": 0}
    ran = 0
    for k in range(trials):
        if deadline is not None and time.monotonic() > deadline:
            break
        for d in wins:
            o = run_trial(problem, model,
                          lambda d=d: make_dispatcher(d, problem, model, planner, budget=budget),
                          trial_seed(seed, name, k), name=name, trial=k, master_seed=seed)
            wins[d] += o.success
        ran += 1
        if progress is not None:
            progress(_versus(wins, ran, trials))
    if ran == 0:
        raise OutOfTime("no time left for a trial within the row's limit")
    return _versus(wins, ran, trials, stopped=ran < trials)


def _versus(wins: dict, ran: int, trials: int, stopped: bool = False) -> str:
    text = f"olisipo {_rate(wins['olisipo'], ran)} vs esterel {_rate(wins['esterel'], ran)}"
    return f"{text} (time limit: {ran} of {trials} trials)" if stopped else text


def run_row(name: str, planner: str, *, timeout: float, search_budget: float, pgen_budget: float,
            sim_trials: int, exp_trials: int, exact_limit: int, deadline: float | None = None,
            report=None, phase: str = "all") -> tuple[str, str, dict[str, str]]:
    """Run the stages on one problem with one planner; return ``(status, detail, figures)``.

    ``phase`` is ``"all"``, ``"checks"`` (every stage but the experiment) or
    ``"experiment"`` (that stage alone).  ``report(stage, figures)``, when
    given, is called as each stage begins; ``deadline`` (``time.monotonic()``)
    stops the experiment's trials early.
    """
    figures: dict[str, str] = {}
    stage = "load"

    def at(value: str) -> None:
        nonlocal stage
        stage = value
        if report is not None:
            report(value, dict(figures))

    def progress(text: str) -> None:
        figures[COLUMNS[-1]] = text
        if report is not None:
            report("experiment", dict(figures))

    try:
        problem, model = load(name)
        if phase == "experiment":
            at("experiment")
            figures[COLUMNS[-1]] = run_experiment_stage(name, problem, model, planner, trials=exp_trials,
                                                        timeout=timeout, budget=pgen_budget, deadline=deadline,
                                                        progress=progress)
            return "worked", "", figures
        at("plan")
        t0 = time.perf_counter()
        engine = make_planner(planner, timeout=timeout)
        plan = engine.plan(problem)
        if plan is None:
            raise OlisipoError(f"no plan found ({engine.last_failure or engine.name})")
        figures["plan"] = f"{len(plan.steps)} step{'s' * (len(plan.steps) != 1)}, {time.perf_counter() - t0:.1f} s"
        ours = check_timed_happenings(plan.happenings(problem), problem)
        theirs = up_verdict(plan, problem)
        if (ours is None) != (theirs is None):
            raise CheckFailed(f"validators disagree: ours {ours}, unified-planning's {theirs}")
        at("graph")
        relaxed = relax(build_plan_graph(problem, plan))
        order = plan.order(problem)
        at("evaluate")
        fast = evaluate_order(problem, model, order)
        if len(order) <= exact_limit:
            exact = evaluate_exact(problem, model, order)
            diff = max(abs(fast.p_success - exact.p_success), abs(fast.p_actions - exact.p_actions))
            if diff > TOL:
                raise CheckFailed(f"fast {fast.p_success:.12g} != exact {exact.p_success:.12g}")
            figures["fast − exact"] = f"{diff:.0e} (P(A∩G) {fast.p_success:.4f})"
        else:
            figures["fast − exact"] = f"exact skipped: {len(order)} happenings (P(A∩G) {fast.p_success:.4f})"
        at("search")
        t0 = time.perf_counter()
        result = PGen(problem, model, relaxed).search(budget=search_budget)
        if not result.found:
            raise OlisipoError("PGen found no order of the plan's happenings")
        figures["PGen"] = (f"{result.p_success:.4f}{'' if result.optimal else ' (budget)'}"
                           f" {time.perf_counter() - t0:.1f} s")
        at("simulate")
        sim = simulate_open_loop(problem, model, order, sim_trials, seed=1)
        lo, hi = wilson_interval(sim.successes, sim.trials, Z_CHECK)
        if not lo - TOL <= fast.p_success <= hi + TOL:
            raise CheckFailed(f"world {sim.successes}/{sim.trials} outside [{lo:.3f}, {hi:.3f}] around the"
                              f" model's {fast.p_success:.4f}")
        figures["world vs model"] = f"{sim.successes}/{sim.trials} vs {fast.p_success:.4f}"
        if phase == "checks":
            return "worked", "", figures
        at("experiment")
        figures[COLUMNS[-1]] = run_experiment_stage(name, problem, model, planner, trials=exp_trials,
                                                    timeout=timeout, budget=pgen_budget, deadline=deadline,
                                                    progress=progress)
        return "worked", "", figures
    except CheckFailed as exc:
        return "CHECK FAILED", f"{stage}: {exc}", figures
    except OutOfTime as exc:
        return "timed out", f"{stage}: {exc}", figures
    except OlisipoError as exc:
        # the file the message names is the row's own problem: say it short
        text = str(exc).replace(str(bundled(name).problem), name + ".pddl")
        return "refused" if stage in ("load", "plan") else "failed", f"{stage}: {_one_line(text)}", figures
    except Exception as exc:  # noqa: BLE001 - a bug: print it, go on with the next row
        traceback.print_exc(file=sys.stderr)
        return "BUG", f"{stage}: {type(exc).__name__}: {_one_line(str(exc))}", figures


class _Row:
    """One row running in a forked child, with its deadlines and the last stage it reported."""

    def __init__(self, index: int, name: str, planner: str, limit: float, plan_limit: float, options: dict):
        self.index, self.name, self.planner = index, name, planner
        self.limit, self.plan_limit = limit, plan_limit
        self.stage, self.figures = "load", {}
        self.started = time.monotonic()
        self.stage_started = self.started
        # the experiment stops starting trials a little before the row's limit (a pair of trials takes
        # up to ~10 s on a loaded machine), so that the row ends by itself and reports them
        options = {**options, "deadline": self.started + limit - max(10.0, 0.15 * limit)}
        ctx = mp.get_context("fork")
        self.recv, send = ctx.Pipe(duplex=False)

        def child():
            try:
                out = run_row(name, planner, report=lambda st, figs: send.send(("at", st, figs)), **options)
                send.send(("done", out))
            finally:
                send.close()

        self.proc = ctx.Process(target=child, daemon=True)
        self.proc.start()
        send.close()

    def deadline(self) -> float:
        end = self.started + self.limit
        return min(end, self.stage_started + self.plan_limit) if self.stage == "plan" else end

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.join(5)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join(5)

    def poll(self) -> tuple[str, str, dict] | None:
        """Read what the child sent; the row's outcome once it is over, else None."""
        now = time.monotonic()
        if now >= self.deadline():
            self.stop()
            if self.stage == "plan" and now < self.started + self.limit:
                return ("timed out", f"plan: {self.planner} still planning after {now - self.stage_started:.0f} s"
                        f" (it ignores the {self.plan_limit - PLAN_SLACK:g} s time limit)", self.figures)
            what = " in a trial" if self.stage == "experiment" else ""
            return "timed out", f"{self.stage}: still running{what} after {self.limit:.3g} s", self.figures
        while self.recv.poll():
            try:
                msg = self.recv.recv()
            except EOFError:
                self.proc.join(5)
                return "BUG", f"{self.stage}: the row's process died (status {self.proc.exitcode})", self.figures
            if msg[0] == "done":
                self.proc.join(5)
                return msg[1]
            if msg[1] != self.stage:
                self.stage_started = time.monotonic()
            self.stage, self.figures = msg[1], msg[2]
        return None


def run_rows(jobs: list[tuple[str, str]], workers: int, limit: float, plan_limit: float, options_of,
             emit, end: float | None = None, floor: float = 30.0) -> None:
    """Run ``jobs`` (problem, planner) ``workers`` at a time; ``emit(index, job, outcome, seconds)`` in order.

    Each row may run ``limit`` seconds; with ``end`` (``time.monotonic()``) a row
    gets at most its share of the time left, ``(end - now) * workers / rows left``
    (but ``floor`` seconds at least), so that rows that end early (refused)
    leave their time to the others and the whole run ends near ``end``.
    """
    pending = list(enumerate(jobs))
    running: list[_Row] = []
    done: dict[int, tuple] = {}
    printed = 0
    while pending or running:
        while pending and len(running) < workers:
            i, (name, planner) = pending.pop(0)
            mine = limit
            if end is not None:
                busy = sum(max(0.0, r.started + r.limit - time.monotonic()) for r in running)
                share = ((end - time.monotonic()) * workers - busy) / (len(pending) + 1)
                mine = max(floor, min(limit, share))
            running.append(_Row(i, name, planner, mine, plan_limit, options_of(name, planner)))
        left = max(0.0, min(r.deadline() for r in running) - time.monotonic())
        wait([r.recv for r in running], timeout=left + 0.05)
        for r in list(running):
            out = r.poll()
            if out is not None:
                running.remove(r)
                done[r.index] = (out, time.monotonic() - r.started)
        while printed in done:
            emit(printed, jobs[printed], *done.pop(printed))
            printed += 1


def _one_line(text: str, width: int = 220) -> str:
    line = re.sub(r"\.{4,}", "…", " ".join(text.split()).replace("|", "/"))   # LPG prints rows of dots
    return line if len(line) <= width else line[:width - 1] + "…"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="p01 of every domain, 10 trials")
    ap.add_argument("--only", nargs="*", default=None, help="domains to run (default: all bundled)")
    ap.add_argument("--planners", nargs="*", default=None, help="planners (default: every installed one)")
    ap.add_argument("--timeout", type=float, default=None,
                    help="planner time limit per call, replans included, seconds (default 20)")
    ap.add_argument("--trials", type=int, default=None,
                    help="experiment trials per dispatcher on p01 (default 200; 10 with --quick)")
    ap.add_argument("--trials-p02", type=int, default=None,
                    help="experiment trials per dispatcher on p02 (default: a quarter of --trials, at least 10)")
    ap.add_argument("--pgen-budget", type=float, default=0.25,
                    help="seconds per PGen call inside the trials (default 0.25)")
    ap.add_argument("--search-budget", type=float, default=1.0,
                    help="seconds of the search stage's PGen call (default 1)")
    ap.add_argument("--row-limit", type=float, default=None,
                    help="wall-clock limit of one row, seconds (default 600; 90 with --quick)")
    ap.add_argument("--total-limit", type=float, default=None,
                    help="seconds the whole run may take, loading included: each row gets its share of the"
                         " time left (default 870, within 15 minutes; none with --quick)")
    ap.add_argument("--workers", type=int, default=2, help="rows run at the same time (default 2)")
    ap.add_argument("--out", metavar="FILE", help="also write the table to FILE")
    args = ap.parse_args(argv)
    timeout = args.timeout or 20.0
    exp_trials = args.trials or (10 if args.quick else 200)
    p02_trials = args.trials_p02 or max(10, exp_trials // 4)
    row_limit = args.row_limit or (90.0 if args.quick else 600.0)
    total_limit = args.total_limit or (None if args.quick else 870.0)
    sim_trials = 500 if args.quick else 1000
    planners = args.planners or [p for p in installed_planners() if p in ("tamer", "aries", "lpg")]
    domains = args.only or list(IPC_DOMAINS)
    names = [n for n in bundled_names() if n.startswith("ipc/") and n.split("/")[1] in domains
             and (not args.quick or n.endswith("/p01"))]
    t_all = time.perf_counter()
    end = None if total_limit is None else time.monotonic() + total_limit
    for name in names:   # once here: the rows are forked from this process
        try:
            load(name)
        except OlisipoError:
            pass  # each row reports it
    t_load = time.perf_counter() - t_all
    lines: list[str] = []

    def say(line: str) -> None:
        lines.append(line)
        print(line, flush=True)

    say(f"Options: planner time limit {timeout:g} s; search stage PGen {args.search_budget:g} s; in trials PGen"
        f" {args.pgen_budget:g} s; {exp_trials} trials per dispatcher on p01, {p02_trials} on p02; row limit"
        f" {row_limit:g} s" + ("" if total_limit is None else f", each row's share of the {total_limit:g} s of"
                               " the run at most") + f"; {args.workers} rows at a time; load average"
        f" {_load_average()} at the start.\n")
    say("| problem | planner | result | " + " | ".join(COLUMNS) + " | s |")
    say("|---" * (len(COLUMNS) + 4) + "|")
    bad = 0
    totals = {"worked": 0}

    def options_of(name: str, planner: str) -> dict:
        return {"timeout": timeout, "search_budget": args.search_budget, "pgen_budget": args.pgen_budget,
                "sim_trials": sim_trials, "exp_trials": exp_trials if name.endswith("/p01") else p02_trials,
                "exact_limit": 400}

    def emit(_, job, outcome, seconds) -> None:
        nonlocal bad
        name, planner = job
        status, detail, figures = outcome
        bad += status in ("CHECK FAILED", "BUG")
        totals[status] = totals.get(status, 0) + 1
        cells = [figures.get(c, "") for c in COLUMNS]
        if detail:   # the reason goes in the first column the row did not reach
            at = next((i for i, c in enumerate(cells) if not c), len(cells) - 1)
            cells[at] = (cells[at] + "; " if cells[at] else "") + detail
        say(f"| {name} | {planner} | {status} | " + " | ".join(cells) + f" | {seconds:.0f} |")

    # Two phases: every stage but the experiment on every row (refusals and time-outs are found in
    # seconds), then the experiments of the rows that worked, each given its share of the time left.
    jobs = [(n, p) for n in names for p in planners]
    first: dict[int, tuple] = {}
    run_rows(jobs, max(1, args.workers), row_limit, timeout + PLAN_SLACK,
             lambda n, p: {**options_of(n, p), "phase": "checks"},
             lambda i, job, outcome, seconds: first.__setitem__(i, (outcome, seconds)))
    t_checks = time.perf_counter() - t_all
    worked = [i for i in range(len(jobs)) if first[i][0][0] == "worked"]
    second: dict[int, tuple] = {}
    run_rows([jobs[i] for i in worked], max(1, args.workers), row_limit, timeout + PLAN_SLACK,
             lambda n, p: {**options_of(n, p), "phase": "experiment"},
             lambda k, job, outcome, seconds: second.__setitem__(worked[k], (outcome, seconds)), end=end)
    for i, job in enumerate(jobs):
        outcome, seconds = first[i]
        if i in second:
            (status, detail, figures), more = second[i]
            outcome, seconds = (status, detail, {**outcome[2], **figures}), seconds + more
        emit(i, job, outcome, seconds)
    say(f"\n{len(names)} problems × {len(planners)} planners = {len(jobs)} rows in"
        f" {time.perf_counter() - t_all:.0f} s ({t_load:.0f} s loading, {t_checks - t_load:.0f} s every stage but"
        f" the experiment, {time.perf_counter() - t_all - t_checks:.0f} s the experiments of {len(worked)} rows); "
        + ", ".join(f"{v} {k}" for k, v in totals.items()) + f"; {bad} check failures or bugs;"
        f" load average {_load_average()} at the end.")
    if args.out:
        with open(args.out, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
    return 1 if bad else 0


def _load_average() -> str:
    try:
        return "/".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "unknown"


if __name__ == "__main__":
    sys.exit(main())
