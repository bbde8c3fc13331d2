"""Benchmark PGen (the branch and bound of OLISIPO) from the initial state, and within the executor.

1. the paper's configurations SF3 p1..p10 and AF3 p1..p8 (bundled probability
   files, the bundled planner's plan): median time over repeats, target
   <= 2 ms per call;
2. PGen at scale (issue 18): generated Simple Factory problems SF4..SF12 and
   Advanced Factory problems AF4..AF16 (the bundled planner's plans; for each
   size three random models, ``random_model(problem, default_rng([seed, 1]))``
   for seeds 1, 2, 3, with the generator's default ranges, not tuned by hand),
   the robot-delivery problems (LPG's plans, seeded random models), the
   bundled IPC temporal problems (LPG's plans, their probability files) and,
   with ``--ipc-dir``, unseen IPC problems (LPG's or tamer's plans, seeded
   random models).  For each: the answer and its bound after 1 s and 10 s,
   the proof (capped, ``--proof-cap``), the answer at the default budget of
   10,000 nodes and its wall time, and where nothing proved the optimum, the
   best order of a long run (``--long``).  The references are independent of
   PGen (``reference_optimum.py``): on SF, a MILP with Π^f's temporal
   constraints (exact; up to ``--milp-up-to``) and the optimum without them
   (an upper bound); on AF, enumeration of every valid order (up to AF12).
   Every budgeted call's wall time is checked against ``1.1 B + 50 ms``;
3. warm against cold PGen calls in the executor on the delivery problems: each
   trial runs the executor (``warm_start=True``) in the perturbed world, and every
   PGen call after the first on the same plan (a call after a perturbation) is
   run again cold, from a fresh PGen with the same observation and hints.

Usage::

    python verification/benchmark_search.py --ipc-dir DIR --out verification/search_benchmark.txt
    python verification/benchmark_search.py --quick    # a subset, a few minutes
    python verification/benchmark_search.py --only factories --json factories.json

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
from olisipo_pgm.generator import ModelRanges, write_models
from olisipo_pgm.model import load_model
from olisipo_pgm.partial_order import build_plan_graph, relax
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import make_planner
from olisipo_pgm.search import PGen

sys.path.insert(0, str(Path(__file__).resolve().parent))   # reference_optimum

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


ANYTIME = (1.0, 10.0)
SEEDS = (1, 2, 3)
SF_SIZES = (4, 6, 8, 10, 12)
AF_SIZES = (4, 8, 12, 16)


def _factory_rows(kinds_sizes, seeds, workdir: Path, log) -> list[dict]:
    """Generated factories, the planner's plan, random models ``rng([seed, 1])``: one dict per problem."""
    from olisipo_pgm.generator import factory_domain, factory_problem, random_model
    import numpy as np

    tamer = make_planner("tamer")
    out = []
    for kind, sizes in kinds_sizes:
        for m in sizes:
            d = workdir / f"{kind}{m}"
            d.mkdir(parents=True, exist_ok=True)
            (d / "domain.pddl").write_text(factory_domain(kind))
            (d / "problem.pddl").write_text(factory_problem(kind, m))
            problem = load_problem(d / "domain.pddl", d / "problem.pddl")
            plan = tamer.plan(problem)
            if plan is None:
                out.append({"family": kind, "problem": f"{kind}{m}", "error": "no plan"})
                continue
            graph = relax(build_plan_graph(problem, plan))
            for seed in seeds:
                model = random_model(problem, np.random.default_rng([seed, 1]))
                out.append({"family": kind, "problem": f"{kind}{m} s{seed}", "size": m, "objects": (problem, model,
                                                                                                   graph)})
    log(f"{len(out)} generated factory problems")
    return out


def _planned_rows(names, workdir: Path, seed: int, log, ipc_dir: Path | None) -> list[dict]:
    """Robot delivery (random models), the bundled IPC problems and, from ``ipc_dir``, unseen ones."""
    import numpy as np

    from olisipo_pgm.generator import random_model

    lpg = make_planner("lpg", timeout=60)
    rows = []
    for name in names:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        plan = lpg.plan(problem)
        family = name.split("/")[0]
        if plan is None:
            rows.append({"family": family, "problem": name, "error": "LPG found no plan"})
            continue
        if name.startswith("delivery/"):
            (path,) = write_models(workdir / name.replace("/", "_"), problem, configs=1, seed=seed,
                                   ranges=DELIVERY_RANGES, change_static=False)
            model = load_model(path, problem)
        else:
            model = load_model(b.model, problem)
        rows.append({"family": family, "problem": name, "objects": (problem, model,
                                                                     relax(build_plan_graph(problem, plan)))})
    if ipc_dir is not None:
        for d in sorted(p for p in ipc_dir.iterdir() if p.is_dir()):
            for pnum in ("p01", "p02"):
                prob = d / f"{pnum}.pddl"
                dom = d / f"domain-{pnum}.pddl" if (d / f"domain-{pnum}.pddl").exists() else d / "domain.pddl"
                if not prob.exists() or not dom.exists():
                    continue
                name = f"unseen/{d.name}/{pnum}"
                try:
                    problem = load_problem(dom, prob)
                    plan = lpg.plan(problem) or make_planner("tamer", timeout=60).plan(problem)
                except Exception as exc:   # an unseen domain may be refused: a reason, not a crash
                    rows.append({"family": "unseen", "problem": name, "error": f"{type(exc).__name__}: "
                                 + str(exc).splitlines()[0][:80]})
                    continue
                if plan is None:
                    rows.append({"family": "unseen", "problem": name, "error": "no plan (LPG, tamer)"})
                    continue
                model = random_model(problem, np.random.default_rng([seed, 1]), DELIVERY_RANGES,
                                     change_static=False)
                rows.append({"family": "unseen", "problem": name,
                             "objects": (problem, model, relax(build_plan_graph(problem, plan)))})
    log(f"{len(rows)} planned problems")
    return rows


def _run(problem, model, graph, budget: float | None = None, max_nodes: int | None = None):
    """One search from a fresh PGen (no caches from an earlier run); ``(result, wall seconds)``."""
    searcher = PGen(problem, model, graph)
    t0 = time.perf_counter()
    result = searcher.search(budget=budget, max_nodes=max_nodes)
    return result, time.perf_counter() - t0


def _references(row: dict, milp_up_to: int, exhaustive_up_to: int) -> None:
    """The independent references of a generated factory (verification/reference_optimum.py)."""
    import reference_optimum as ref

    problem, model, graph = row["objects"]
    if row["family"] == "sf":
        t0 = time.perf_counter()
        row["relaxed"] = ref.sf_relaxed_optimum(problem, model)[0]
        if row["size"] <= milp_up_to:
            value, _, proven = ref.sf_milp_optimum(problem, model, graph, time_limit=900)
            if proven:
                row["exact"], row["exact_method"] = value, "MILP"
        row["reference_seconds"] = time.perf_counter() - t0
    elif row["size"] <= exhaustive_up_to:
        from olisipo_pgm.search import exhaustive_search

        t0 = time.perf_counter()
        row["exact"], row["exact_method"] = exhaustive_search(problem, model, graph).p_success, "enumeration"
        row["reference_seconds"] = time.perf_counter() - t0


def bench_anytime(rows: list[dict], proof_cap: float, long_run: float, budgets=ANYTIME) -> list[dict]:
    """Budgets, the proof (capped), the default budget in nodes and, where nothing proves it, a long run."""
    from olisipo_pgm.dispatch import DEFAULT_PGEN_NODES

    out = []
    for r in rows:
        if "error" in r:
            out.append(r)
            print(_line(r), flush=True)
            continue
        problem, model, graph = r["objects"]
        r["happenings"] = len(graph.nodes())
        r["anytime"], r["overruns"] = {}, []
        proven = None
        for b in budgets:
            if proven is not None:
                r["anytime"][b] = r["anytime"][budgets[budgets.index(b) - 1]]
                continue
            res, wall = _run(problem, model, graph, budget=b)
            r["anytime"][b] = {"p": res.p_success, "bound": res.p_bound, "optimal": res.optimal, "wall": wall,
                               "expanded": res.stats.expanded}
            r["overruns"].append(wall - (1.1 * b + 0.05))
            if res.optimal:
                proven = (res.p_success, res.stats.seconds)
        if proven is None and proof_cap > budgets[-1]:
            res, wall = _run(problem, model, graph, budget=proof_cap)
            r["overruns"].append(wall - (1.1 * proof_cap + 0.05))
            if res.optimal:
                proven = (res.p_success, res.stats.seconds)
            else:
                r["capped"] = {"p": res.p_success, "bound": res.p_bound, "seconds": proof_cap}
        r["optimum"] = None if proven is None else proven[0]
        r["proof_seconds"] = None if proven is None else proven[1]
        res, wall = _run(problem, model, graph, max_nodes=DEFAULT_PGEN_NODES)
        r["default"] = {"p": res.p_success, "bound": res.p_bound, "optimal": res.optimal, "wall": wall}
        if proven is None and long_run > 0:
            res, wall = _run(problem, model, graph, budget=long_run)
            r["long"] = {"p": res.p_success, "bound": res.p_bound, "optimal": res.optimal, "seconds": long_run}
            if res.optimal:
                r["optimum"], r["proof_seconds"] = res.p_success, res.stats.seconds
        del r["objects"]
        out.append(r)
        print(_line(r), flush=True)
    return out


def _rel_gap(p: float, bound: float | None) -> float:
    return 0.0 if not bound else max(0.0, bound - p) / bound


def _known(r: dict) -> tuple[float | None, str]:
    """The best value known independently of PGen's proof, and what it is."""
    if r.get("exact") is not None:
        return r["exact"], r["exact_method"]
    return None, ""


def _cell(a: dict | None, ref: float | None) -> str:
    if a is None:
        return "-"
    gap = _rel_gap(a["p"], a["bound"])
    text = f"{a['p']:.4g}" + (" (proven)" if a["optimal"] else f" / {a['bound']:.4g} ({gap:.0%})")
    if ref:
        text += f" = {a['p'] / ref:.1%}"
    return text


def _line(r: dict) -> str:
    if "error" in r:
        return f"| {r['problem']} | - | {r['error']} |" + " - |" * 6
    exact, how = _known(r)
    ref = exact if exact is not None else r.get("optimum")
    cells = [r["problem"], str(r["happenings"])]
    for b in ANYTIME:
        cells.append(_cell(r["anytime"].get(b), ref))
    cells.append(_cell(r.get("default"), ref) + f", {r['default']['wall']:.2f} s")
    if r["proof_seconds"] is not None:
        cells.append(f"{r['proof_seconds']:.2f}")
    elif "capped" in r:
        cells.append(f"> {r['capped']['seconds']:g}")
    else:
        cells.append("-")
    refs = []
    if exact is not None:
        agree = r["optimum"] is None or abs(r["optimum"] - exact) <= 1e-9 * exact
        refs.append(f"{how} {exact:.6g}" + ("" if agree else " (DIFFERS from PGen's proof)"))
    if r.get("relaxed") is not None:
        refs.append(f"without time <= {r['relaxed']:.6g}")
    if "long" in r:
        refs.append(f"best in {r['long']['seconds']:g} s {r['long']['p']:.4g} / {r['long']['bound']:.4g}")
    cells.append("; ".join(refs) or "-")
    return "| " + " | ".join(cells) + " |"


ANYTIME_HEADER = ("| problem | happenings | after 1 s: P(A∩G) / bound (gap) = of the optimum | after 10 s |"
                  " default budget (10,000 nodes) and its wall time | proof s | references |\n"
                  "| --- | ---: | --- | --- | --- | ---: | --- |")


def summarise_anytime(rows: list[dict]) -> list[str]:
    """The targets of issue 18, one line each, from the rows."""
    ok = [r for r in rows if "error" not in r]
    lines = []

    def fam(f, sizes=None):
        return [r for r in ok if r["family"] == f and (sizes is None or r.get("size") in sizes)]

    def proven_within(rs, limit):
        return [r for r in rs if r["proof_seconds"] is not None and r["proof_seconds"] <= limit]

    for label, rs, limit in (("SF-n up to n = 8 within 1 s", fam("sf", range(0, 9)), 1.0),
                             ("SF-10 within 10 s", fam("sf", {10}), 10.0),
                             ("AF-n up to AF16 within 10 s", fam("af"), 10.0)):
        done = proven_within(rs, limit)
        missed = [r["problem"] for r in rs if r not in done]
        lines.append(f"proven optimal, {label}: {len(done)} of {len(rs)}" + (f" (missed: {', '.join(missed)})"
                                                                               if missed else ""))
    sf = fam("sf")
    checked = [r for r in sf if r.get("exact") is not None and r["optimum"] is not None]
    agree = [r for r in checked if abs(r["optimum"] - r["exact"]) <= 1e-9 * r["exact"]]
    lines.append(f"PGen's proven SF optima equal to the independent MILP's: {len(agree)} of {len(checked)}")
    tight = [r for r in sf if r.get("relaxed") and r["optimum"] is not None]
    if tight:
        ratios = [r["optimum"] / r["relaxed"] for r in tight]
        lines.append(f"SF optima against the optimum without temporal constraints: {min(ratios):.4f} to"
                     f" {max(ratios):.4f} ({sum(x > 1 - 1e-9 for x in ratios)} of {len(ratios)} equal)")
    one = [(r, r["anytime"][1.0]["p"] / r["optimum"]) for r in sf if r["optimum"]]
    if one:
        within = [r for r, x in one if x >= 0.99]
        worst = min(one, key=lambda t: t[1])
        lines.append(f"SF 1 s answer at >= 99 % of the optimum: {len(within)} of {len(one)}"
                     f" (worst {worst[0]['problem']}, {worst[1]:.1%}; up to SF12)")
    d2 = [r for r in ok if r["family"] == "delivery" and r["problem"].endswith("_g2")]
    if d2:
        times = [r["proof_seconds"] if r["proof_seconds"] is not None else float("inf") for r in d2]
        med = statistics.median(times)
        lines.append(f"2-goal delivery: proven {sum(t < float('inf') for t in times)} of {len(d2)}; median time to"
                     f" proof {'> cap' if med == float('inf') else f'{med:.2f} s'} (target <= 0.5 s)")
    d3 = [r for r in ok if r["family"] == "delivery" and r["problem"].endswith("_g3")]
    if d3:
        gaps = [_rel_gap(r["anytime"][10.0]["p"], r["anytime"][10.0]["bound"]) for r in d3]
        lines.append(f"3-goal delivery, gap to the bound after 10 s: median {statistics.median(gaps):.1%},"
                     f" worst {max(gaps):.1%} (target <= 20 %)")
    for family, label in (("ipc", "bundled IPC"), ("unseen", "unseen IPC")):
        rs = [r for r in ok if r["family"] == family]
        if not rs:
            continue
        small = [r for r in rs if r["happenings"] <= 40]
        gaps = [_rel_gap(r["anytime"][10.0]["p"], r["anytime"][10.0]["bound"]) for r in small]
        within = sum(g <= 0.5 for g in gaps)
        lines.append(f"{label}, gap to the bound after 10 s up to 40 happenings: {within} of {len(small)}"
                     " within 50 %" + (f" (median {statistics.median(gaps):.0%})" if gaps else ""))
        behind = [(r, r["anytime"][10.0]["p"] / r["long"]["p"]) for r in rs if "long" in r and r["long"]["p"] > 0]
        if behind:
            lines.append("  10 s answer against the best of the long run: median"
                         f" {statistics.median(x for _, x in behind):.1%}, worst {min(x for _, x in behind):.1%}")
    default = [r for r in ok if r.get("default")]
    if default:
        worst = max(r["default"]["wall"] for r in default)
        lines.append(f"default budget (10,000 nodes): worst wall time {worst:.2f} s,"
                     f" proven in {sum(r['default']['optimal'] for r in default)} of {len(default)}")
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
    ap.add_argument("--quick", action="store_true", help="fewer repeats and problems, no MILP, no long runs")
    ap.add_argument("--repeats", type=int, default=None, help="repeats per paper configuration")
    ap.add_argument("--seed", type=int, default=0, help="seed of the delivery and unseen problems' models and trials")
    ap.add_argument("--proof-cap", type=float, default=None,
                    help="seconds for a proof where 10 s did not give one (default 30; 0 with --quick)")
    ap.add_argument("--long", type=float, default=None,
                    help="seconds of the long run where no proof was found: the best order known"
                         " (default 60; 0 with --quick)")
    ap.add_argument("--milp-up-to", type=int, default=None,
                    help="SF sizes up to which the MILP gives the exact optimum (default 8; 0 with --quick)")
    ap.add_argument("--ipc-dir", metavar="DIR", type=Path, default=None,
                    help="a folder of unseen IPC domains, DIR/<domain>/{domain-pNN.pddl or domain.pddl, p01.pddl,"
                         " p02.pddl} (e.g. from potassco/pddl-instances)")
    ap.add_argument("--only", choices=["factories", "planned"], default=None, help="one part of the table")
    ap.add_argument("--warm-trials", type=int, default=None, help="trials per delivery problem (default 6)")
    ap.add_argument("--warm-budget", type=float, default=2.0, help="PGen budget in the warm trials (default 2 s)")
    ap.add_argument("--json", metavar="FILE", help="also write the rows as JSON")
    ap.add_argument("--out", metavar="FILE", help="also write the printed tables to this file")
    args = ap.parse_args(argv)
    repeats = args.repeats or (5 if args.quick else 30)
    proof_cap = args.proof_cap if args.proof_cap is not None else (0.0 if args.quick else 30.0)
    long_run = args.long if args.long is not None else (0.0 if args.quick else 60.0)
    milp_up_to = args.milp_up_to if args.milp_up_to is not None else (0 if args.quick else 8)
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
        f" (target <= 2 ms); all proven optimal: {all(r['optimal'] for r in results['paper'])}")

    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        rows: list[dict] = []
        if args.only in (None, "factories"):
            sizes = ((("sf", (4, 6, 8)), ("af", (4, 8))) if args.quick
                     else (("sf", SF_SIZES), ("af", AF_SIZES)))
            factories = _factory_rows(sizes, (1,) if args.quick else SEEDS, work, log)
            log("references: the MILP up to SF%d, the optimum without time for every SF, enumeration up to AF12"
                % milp_up_to)
            for r in factories:
                if "error" not in r:
                    _references(r, milp_up_to, 12)
            rows += factories
        if args.only in (None, "planned"):
            names = sorted(n for n in bundled_names() if n.startswith(("delivery/", "ipc/")))
            if args.quick:
                names = ["delivery/w4_m3_g2", "delivery/w5_m3_g2", "delivery/w4_m3_g3", "ipc/depots/p01",
                         "ipc/driverlog/p01", "ipc/satellite/p01"]
            rows += _planned_rows(names, work, args.seed, log, args.ipc_dir)
        log(f"\n### PGen from :init: a fresh PGen per run, budgets of {', '.join(f'{b:g}' for b in ANYTIME)} s"
            + (f", then a proof capped at {proof_cap:g} s" if proof_cap > ANYTIME[-1] else "")
            + ", the default budget of 10,000 nodes"
            + (f", and a long run of {long_run:g} s where nothing proved the optimum" if long_run else "")
            + ".  'of the optimum': of the exact optimum (the MILP, enumeration) or of PGen's own proof.\n")
        log(ANYTIME_HEADER)
        anytime = bench_anytime(rows, proof_cap, long_run)
        text.extend(_line(r) for r in anytime)
        results["anytime"] = anytime
        log("")
        for line in summarise_anytime(anytime):
            log(line)
        if args.only is None:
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
