"""Benchmark PGen (the branch and bound of OLISIPO) from the initial state, and within the executor.

1. the paper's configurations SF3 p1..p10 and AF3 p1..p8 (bundled probability
   files, the bundled planner's plan): median time over repeats, target
   <= 10 ms per call;
2. the anytime table (issue 12): generated factory problems SF3..SF10 and
   AF3..AF10 (the bundled planner's plans, seeded random probability files),
   the robot-delivery problems (LPG's plans, seeded random probability files
   written by :mod:`olisipo_pgm.generator`; none are bundled) and the bundled
   IPC temporal problems (LPG's plans, their bundled probability files).  For
   each: the time to the first solution, the answer and its upper bound after
   0.1 / 1 / 10 s, the time to the proof (capped, ``--proof-cap``; only run
   where 10 s did not prove it), and, where the optimum is proven, how far the
   1 s answer is from it.  Every budgeted call's wall time is checked against
   ``1.1 B + 50 ms``;
3. warm against cold PGen calls in the executor on the delivery problems: each
   trial runs the executor (``warm_start=True``) in the perturbed world, and every
   PGen call after the first on the same plan (a call after a perturbation) is
   run again cold, from a fresh PGen with the same observation and hints.

Usage::

    python verification/benchmark_search.py            # everything (about 25 minutes, loaded machine)
    python verification/benchmark_search.py --quick    # a subset, a few minutes
    python verification/benchmark_search.py --json results.json --out verification/search_benchmark.txt

Timings are wall-clock on the machine that runs it (its load average is
printed); nothing here is asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from olisipo_pgm.data import bundled, bundled_names, expand_names
from olisipo_pgm.generator import ModelRanges, write_factory, write_models
from olisipo_pgm.model import load_model
from olisipo_pgm.partial_order import build_plan_graph, relax
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import make_planner
from olisipo_pgm.search import PGen

#: Random models for robot delivery: starts and effects fail now and then, facts decay a little,
#: nothing appears on its own (a robot does not teleport, an order does not deliver itself).
DELIVERY_RANGES = ModelRanges(success=(0.7, 0.95), effect=(0.8, 0.95), appear=(0.0, 0.0), disappear=(0.0, 0.03))


def timed_search(searcher: PGen, repeats: int, budget: float | None):
    """Run PGen ``repeats`` times (once if a run is slow); return the last result and the times."""
    times = []
    result = None
    for i in range(repeats):
        t0 = time.perf_counter()
        result = searcher.search(budget=budget)
        times.append(time.perf_counter() - t0)
        if times[-1] > 0.5:
            break
    return result, times


def row(name, nodes, result, times) -> dict:
    rel_gap = 0.0 if result.optimal or not result.p_bound else (result.p_bound - result.p_success) / result.p_bound
    return {"problem": name, "happenings": nodes, "median_ms": statistics.median(times) * 1000,
            "runs": len(times), "expanded": result.stats.expanded, "optimal": result.optimal,
            "p_success": result.p_success, "p_bound": result.p_bound, "relative_gap": rel_gap,
            "transpositions": result.stats.transpositions}


def print_table(title: str, rows: list[dict]) -> list[str]:
    """Print the table of the paper's configurations; return its lines."""
    lines = [f"\n### {title}\n",
             "| problem | happenings | median ms | runs | expanded | optimal | P(A∩G) | bound | gap |",
             "| --- | ---: | ---: | ---: | ---: | :---: | ---: | ---: | ---: |"]
    for r in rows:
        if "error" in r:
            lines.append(f"| {r['problem']} | - | - | - | - | - | {r['error']} | - | - |")
            continue
        gap = "0" if r["optimal"] else f"{r['relative_gap']:.1%}"
        lines.append(f"| {r['problem']} | {r['happenings']} | {r['median_ms']:.2f} | {r['runs']} | {r['expanded']} |"
                     f" {'yes' if r['optimal'] else 'no'} | {r['p_success']:.4g} | {r['p_bound']:.4g} | {gap} |")
    print("\n".join(lines), flush=True)
    return lines


def bench_paper(repeats: int, budget: float | None) -> list[dict]:
    out = []
    cache = {}
    for name in expand_names(["sf3/p*", "af3/p*"], with_model=True):
        b = bundled(name)
        key = b.pddl_paths()
        if key not in cache:
            problem = load_problem(*key)
            plan = make_planner(b.planner).plan(problem)
            cache[key] = (problem, relax(build_plan_graph(problem, plan)))
        problem, graph = cache[key]
        searcher = PGen(problem, load_model(b.model, problem), graph)
        searcher.search()  # warm-up (compiles the evaluator's happenings)
        result, times = timed_search(searcher, repeats, budget)
        out.append(row(name, len(graph.nodes()), result, times))
    return out


ANYTIME = (0.1, 1.0, 10.0)


def _problem_rows(quick: bool, seed: int, workdir: Path, log) -> list[tuple[str, str, object, object, object]]:
    """``(family, name, problem, model, Π^f)`` of every problem of the anytime table (or an error row)."""
    rows = []
    machines = range(3, 7) if quick else range(3, 11)
    tamer = make_planner("tamer")
    for kind in ("sf", "af"):
        for m in machines:
            g = write_factory(workdir / f"{kind}{m}", kind, m, configs=1, seed=seed)
            problem = load_problem(g.domain, g.problem)
            plan = tamer.plan(problem)
            if plan is None:
                rows.append(("factory", f"{kind}{m}", None, None, "no plan"))
                continue
            rows.append(("factory", f"{kind}{m}", problem, load_model(g.models[0], problem),
                         relax(build_plan_graph(problem, plan))))
    lpg = make_planner("lpg", timeout=60)
    delivery = sorted(n for n in bundled_names() if n.startswith("delivery/"))
    if quick:
        delivery = ["delivery/w4_m3_g2", "delivery/w5_m3_g2", "delivery/w4_m3_g3"]
    for name in delivery:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        plan = lpg.plan(problem)
        if plan is None:
            rows.append(("delivery", name, None, None, "LPG found no plan"))
            continue
        (path,) = write_models(workdir / name.replace("/", "_"), problem, configs=1, seed=seed,
                               ranges=DELIVERY_RANGES, change_static=False)
        rows.append(("delivery", name, problem, load_model(path, problem), relax(build_plan_graph(problem, plan))))
    ipc = sorted(n for n in bundled_names() if n.startswith("ipc/"))
    if quick:
        ipc = ["ipc/depots/p01", "ipc/driverlog/p01", "ipc/satellite/p01"]
    for name in ipc:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        plan = lpg.plan(problem)
        if plan is None:
            rows.append(("ipc", name, None, None, "LPG found no plan"))
            continue
        rows.append(("ipc", name, problem, load_model(b.model, problem), relax(build_plan_graph(problem, plan))))
    log(f"{len(rows)} problems planned")
    return rows


def _run(problem, model, graph, budget: float | None):
    """One search from a fresh PGen (no caches from an earlier run); ``(result, wall seconds)``."""
    searcher = PGen(problem, model, graph)
    t0 = time.perf_counter()
    result = searcher.search(budget=budget)
    return result, time.perf_counter() - t0


def needs_no_proof_run(name: str) -> bool:
    """Problems whose proof is not attempted beyond the largest budget (3-goal delivery: the gap
    after 10 s is above 95 %, a proof would only spend the run's time)."""
    return name.startswith("delivery/") and name.endswith("_g3")


def bench_anytime(rows, proof_cap: float, budgets=ANYTIME) -> list[dict]:
    """The anytime table: one dict per problem (see the module's docstring)."""
    out = []
    for family, name, problem, model, graph in rows:
        if problem is None:
            out.append({"family": family, "problem": name, "error": graph})
            continue
        r = {"family": family, "problem": name, "happenings": len(graph.nodes()), "anytime": {},
             "overruns": [], "searched": budgets[-1]}
        proven = None
        for b in budgets:
            if proven is not None:   # proven within a smaller budget: a larger one gives the same
                r["anytime"][b] = r["anytime"][budgets[budgets.index(b) - 1]]
                continue
            res, wall = _run(problem, model, graph, b)
            r["anytime"][b] = {"p": res.p_success, "bound": res.p_bound, "optimal": res.optimal,
                               "wall": wall, "expanded": res.stats.expanded}
            r["overruns"].append(wall - (1.1 * b + 0.05))
            if r.get("first_solution") is None:
                r["first_solution"] = res.stats.first_solution
            if res.optimal:
                proven = (res.p_success, res.stats.seconds)
        if proven is None and proof_cap > budgets[-1] and not needs_no_proof_run(name):
            res, wall = _run(problem, model, graph, proof_cap)
            r["overruns"].append(wall - (1.1 * proof_cap + 0.05))
            r["proof_cap"] = proof_cap
            if res.optimal:
                proven = (res.p_success, res.stats.seconds)
            else:
                r["capped"] = {"p": res.p_success, "bound": res.p_bound}
        r["optimum"] = None if proven is None else proven[0]
        r["proof_seconds"] = None if proven is None else proven[1]
        one = r["anytime"].get(1.0)
        if proven is not None and one is not None and proven[0] > 0:
            r["gap_1s_to_optimum"] = (proven[0] - one["p"]) / proven[0]
        out.append(r)
        print(_anytime_line(r), flush=True)
    return out


def _rel_gap(p: float, bound: float | None) -> float:
    return 0.0 if not bound else max(0.0, bound - p) / bound


def _anytime_line(r: dict) -> str:
    if "error" in r:
        return f"| {r['problem']} | - | {r['error']} |" + " - |" * 8
    cells = [r["problem"], str(r["happenings"]),
             "-" if r.get("first_solution") is None else f"{1000 * r['first_solution']:.1f}"]
    for b in ANYTIME:
        a = r["anytime"].get(b)
        if a is None:
            cells.append("-")
        elif a["optimal"]:
            cells.append(f"{a['p']:.4g} (proven)")
        else:
            cells.append(f"{a['p']:.4g} / {a['bound']:.4g} ({_rel_gap(a['p'], a['bound']):.0%})")
    if r["proof_seconds"] is not None:
        cells.append(f"{r['proof_seconds']:.2f}")
    elif "capped" in r:
        cells.append(f"> {r['proof_cap']:g} (gap {_rel_gap(r['capped']['p'], r['capped']['bound']):.0%})")
    else:
        cells.append(f"> {r['searched']:g} (no longer run)")
    g = r.get("gap_1s_to_optimum")
    cells.append("-" if g is None else f"{g:.2%}")
    cells.append(f"{1000 * max(r['overruns']):+.0f}")
    return "| " + " | ".join(cells) + " |"


ANYTIME_HEADER = ("| problem | happenings | first solution ms | after 0.1 s: P(A∩G) / bound (gap) | after 1 s |"
                  " after 10 s | proof s | 1 s answer below the optimum | worst wall − (1.1 B + 50 ms), ms |\n"
                  "| --- | ---: | ---: | --- | --- | --- | ---: | ---: | ---: |")


def summarise_anytime(rows: list[dict]) -> list[str]:
    """The targets of issue 12, one line each, from the anytime rows."""
    ok = [r for r in rows if "error" not in r]
    by = {r["problem"]: r for r in ok}
    lines = []

    def proven_within(names, limit):
        got = [by[n] for n in names if n in by]
        done = [r for r in got if r["proof_seconds"] is not None and r["proof_seconds"] <= limit]
        return got, done

    for label, names in (("SF3-SF6", [f"sf{m}" for m in range(3, 7)]), ("AF3-AF10", [f"af{m}" for m in range(3, 11)])):
        got, done = proven_within(names, 10.0)
        missed = [r["problem"] for r in got if r not in done]
        lines.append(f"proven optimal within 10 s, {label}: {len(done)} of {len(got)}"
                     + (f" (missed: {', '.join(missed)})" if missed else ""))
    g2 = [r for r in ok if r["problem"].startswith("delivery/") and r["problem"].endswith("_g2")]
    if g2:
        times = [r["proof_seconds"] if r["proof_seconds"] is not None else float("inf") for r in g2]
        done = sum(t <= 10.0 for t in times)
        med = statistics.median(times)
        lines.append(f"2-goal delivery: proven within 10 s {done} of {len(g2)}; median time to proof"
                     f" {'> cap' if med == float('inf') else f'{med:.2f} s'} (target <= 2 s)")
    known = [r for r in ok if r.get("gap_1s_to_optimum") is not None]
    if known:
        within = sum(r["gap_1s_to_optimum"] <= 0.05 for r in known)
        worst = max(known, key=lambda r: r["gap_1s_to_optimum"])
        lines.append(f"1 s answer within 5 % of the proven optimum: {within} of {len(known)} where the optimum is"
                     f" known (worst {worst['problem']}, {worst['gap_1s_to_optimum']:.1%} below)")
    g3 = [r for r in ok if r["problem"].startswith("delivery/") and r["problem"].endswith("_g3")]
    if g3:
        gaps = [_rel_gap(r["anytime"][1.0]["p"], r["anytime"][1.0]["bound"]) for r in g3]
        lines.append(f"3-goal delivery, reported gap to the bound after 1 s: median {statistics.median(gaps):.1%},"
                     f" worst {max(gaps):.1%} (target <= 50 %)")
    over = [o for r in ok for o in r["overruns"]]
    if over:
        lines.append(f"wall time within 1.1 B + 50 ms: {sum(o <= 0 for o in over)} of {len(over)} budgeted calls;"
                     f" worst margin {1000 * max(over):+.1f} ms")
    return lines


class _FirstPlanThenLPG:
    """The benchmark's own first plan (so the trials search the table's Π^f), LPG for replans."""

    name = "lpg"

    def __init__(self, plan, inner):
        self.first, self.inner = plan, inner

    def plan(self, problem, state=None):
        return self.first if state is None else self.inner.plan(problem, state)


def bench_warm(names: list[str], budget: float, trials: int, seed: int, workdir: Path) -> dict:
    """Warm PGen calls of the executor against cold ones from the same observations (see the docstring)."""
    from olisipo_pgm.executor import OlisipoExecutor
    from olisipo_pgm.experiment import run_trial, trial_seed
    from olisipo_pgm.planning import CachedPlanner

    lpg = make_planner("lpg", timeout=60)
    calls_out = []
    for name in names:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        plan = lpg.plan(problem)
        if plan is None:
            continue
        (path,) = write_models(workdir / ("warm_" + name.replace("/", "_")), problem, configs=1, seed=seed,
                               ranges=DELIVERY_RANGES, change_static=False)
        model = load_model(path, problem)
        planner = _FirstPlanThenLPG(plan, CachedPlanner(lpg.tolerant()))
        for k in range(trials):
            made = []

            def make():
                ex = OlisipoExecutor(problem, model, planner, budget=budget)
                inner, calls = ex._search, []

                def recording(state, executing, hints, floors=()):
                    result = inner(state, executing, hints, floors)
                    calls.append((state, executing, [tuple(h) for h in hints], ex.relaxed_graph, result))
                    return result

                ex._search = recording
                made.append(calls)
                return ex

            run_trial(problem, model, make, trial_seed(seed, name, k), name=name, trial=k)
            calls = made[0]
            for i in range(1, len(calls)):
                state, executing, hints, graph, warm = calls[i]
                if graph is not calls[i - 1][3]:
                    continue   # after a replan: a new Π^f, nothing to start from
                cold = PGen(problem, model, graph).search(state, executing, budget=budget, hints=hints)
                calls_out.append({"problem": name, "trial": k, "call": i,
                                  "warm_seconds": warm.stats.seconds, "cold_seconds": cold.stats.seconds,
                                  "warm_nodes": warm.stats.expanded, "cold_nodes": cold.stats.expanded,
                                  "warm_optimal": warm.optimal, "cold_optimal": cold.optimal,
                                  "same_order": warm.nodes == cold.nodes})
    return {"budget": budget, "calls": calls_out}


def summarise_warm(w: dict) -> list[str]:
    calls = w["calls"]
    if not calls:
        return ["warm start: no PGen call after a perturbation on the same plan"]
    ratio = [c["warm_seconds"] / c["cold_seconds"] for c in calls]
    nodes = [c["warm_nodes"] / max(1, c["cold_nodes"]) for c in calls]
    big = [c for c in calls if c["cold_nodes"] > 1]
    lines = [f"warm start ({len(calls)} calls after a perturbation, budget {w['budget']:g} s): median warm/cold"
             f" seconds {statistics.median(ratio):.2f}, nodes {statistics.median(nodes):.2f} (target <= 0.25);"
             f" the same order in {sum(c['same_order'] for c in calls)}"]
    if big:
        rb = [c["warm_seconds"] / c["cold_seconds"] for c in big]
        nb = [c["warm_nodes"] / c["cold_nodes"] for c in big]
        lines.append(f"  of which {len(big)} calls that expand more than the root: median seconds"
                     f" {statistics.median(rb):.2f}, nodes {statistics.median(nb):.2f};"
                     f" median cold {1000 * statistics.median(c['cold_seconds'] for c in big):.1f} ms,"
                     f" warm {1000 * statistics.median(c['warm_seconds'] for c in big):.1f} ms")
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats and problems")
    ap.add_argument("--repeats", type=int, default=None, help="repeats per paper configuration")
    ap.add_argument("--seed", type=int, default=0, help="seed of the random probability files and trials")
    ap.add_argument("--proof-cap", type=float, default=None,
                    help="seconds for a proof where 10 s did not give one, except on 3-goal delivery"
                         " (default 25; 0 with --quick)")
    ap.add_argument("--warm-trials", type=int, default=None, help="trials per delivery problem (default 6)")
    ap.add_argument("--warm-budget", type=float, default=2.0, help="PGen budget in the warm trials (default 2 s)")
    ap.add_argument("--json", metavar="FILE", help="also write the rows as JSON")
    ap.add_argument("--out", metavar="FILE", help="also write the printed tables to this file")
    args = ap.parse_args(argv)
    repeats = args.repeats or (5 if args.quick else 30)
    proof_cap = args.proof_cap if args.proof_cap is not None else (0.0 if args.quick else 25.0)
    budgets = (0.1, 1.0) if args.quick else ANYTIME
    text: list[str] = []

    def log(line: str = "") -> None:
        print(line, flush=True)
        text.append(line)

    results: dict[str, object] = {}
    t0 = time.perf_counter()
    log(f"load average at the start {tuple(round(x, 2) for x in os.getloadavg())} on {os.cpu_count()} cpus")
    results["paper"] = bench_paper(repeats, None)
    text.extend(print_table(f"SF3 / AF3 configurations from :init (median of {repeats})", results["paper"]))
    medians = [r["median_ms"] for r in results["paper"]]
    log(f"\nmedian of medians {statistics.median(medians):.2f} ms, worst median {max(medians):.2f} ms"
        f" (target <= 10 ms); all proven optimal: {all(r['optimal'] for r in results['paper'])}")

    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        rows = _problem_rows(args.quick, args.seed, work, log)
        log(f"\n### Anytime PGen from :init: fresh PGen per run, budgets {', '.join(f'{b:g}' for b in budgets)} s"
            + (f", then a proof capped at {proof_cap:g} s where {budgets[-1]:g} s did not give one"
               " (not on 3-goal delivery)\n"
               if proof_cap > budgets[-1] else " (no longer proof)\n"))
        log(ANYTIME_HEADER)
        anytime = bench_anytime(rows, proof_cap, budgets)
        text.extend(_anytime_line(r) for r in anytime)
        results["anytime"] = anytime
        log("")
        for line in summarise_anytime(anytime):
            log(line)
        warm_names = (["delivery/w4_m3_g3"] if args.quick else
                      ["delivery/w4_m3_g2", "delivery/w4_m3_g3", "delivery/w5_m4_g3", "delivery/w6_m4_g3"])
        warm = bench_warm(warm_names, args.warm_budget, args.warm_trials or (3 if args.quick else 6),
                          args.seed, work)
        results["warm"] = warm
        log("")
        for line in summarise_warm(warm):
            log(line)
    log(f"\ntotal {time.perf_counter() - t0:.0f} s; load average at the end"
        f" {tuple(round(x, 2) for x in os.getloadavg())}")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2, default=str))
    if args.out:
        Path(args.out).write_text("\n".join(text) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
