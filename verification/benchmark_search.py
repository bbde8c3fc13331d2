"""Benchmark PGen (the branch and bound of OLISIPO) from the initial state.

Three families, so that the table shows how PGen's cost grows with the plan:

1. the paper's configurations SF3 p1..p10 and AF3 p1..p8 (bundled probability
   files, the bundled planner's plan): median time over repeats, target
   <= 10 ms per call;
2. the robot-delivery problems (plans by LPG), with seeded random probability
   files written by :mod:`olisipo_pgm.generator` (none are bundled): proven
   optimal within the budget, or the anytime answer with its gap to the
   search's upper bound;
3. generated factory problems with m = 3 .. 10 machines (SF and AF), plans by
   the bundled planner, seeded random probability files.

Usage::

    python verification/benchmark_search.py            # everything (several minutes)
    python verification/benchmark_search.py --quick    # a subset, about a minute
    python verification/benchmark_search.py --json results.json

Timings are wall-clock on the machine that runs it; nothing here is asserted.
"""

from __future__ import annotations

import argparse
import json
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


def print_table(title: str, rows: list[dict]) -> None:
    print(f"\n### {title}\n")
    print("| problem | happenings | median ms | runs | expanded | optimal | P(A∩G) | bound | gap |")
    print("| --- | ---: | ---: | ---: | ---: | :---: | ---: | ---: | ---: |")
    for r in rows:
        if "error" in r:
            print(f"| {r['problem']} | - | - | - | - | - | {r['error']} | - | - |")
            continue
        gap = "0" if r["optimal"] else f"{r['relative_gap']:.1%}"
        print(f"| {r['problem']} | {r['happenings']} | {r['median_ms']:.2f} | {r['runs']} | {r['expanded']} |"
              f" {'yes' if r['optimal'] else 'no'} | {r['p_success']:.4g} | {r['p_bound']:.4g} | {gap} |")
    sys.stdout.flush()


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


def bench_delivery(names: list[str], budget: float, seed: int, workdir: Path) -> list[dict]:
    planner = make_planner("lpg")
    out = []
    for name in names:
        b = bundled(name)
        problem = load_problem(*b.pddl_paths())
        plan = planner.plan(problem)
        if plan is None:
            out.append({"problem": name, "error": "LPG found no plan"})
            continue
        graph = relax(build_plan_graph(problem, plan))
        (path,) = write_models(workdir / name.replace("/", "_"), problem, configs=1, seed=seed,
                               ranges=DELIVERY_RANGES, change_static=False)
        searcher = PGen(problem, load_model(path, problem), graph)
        result, times = timed_search(searcher, 3, budget)
        out.append(row(name, len(graph.nodes()), result, times))
    out.sort(key=lambda r: (r.get("happenings", 10 ** 9), r["problem"]))
    return out


def bench_factory(machines: list[int], budget: float, seed: int, repeats: int, workdir: Path) -> list[dict]:
    planner = make_planner("tamer")
    out = []
    for kind in ("sf", "af"):
        for m in machines:
            g = write_factory(workdir / f"{kind}{m}", kind, m, configs=1, seed=seed)
            problem = load_problem(g.domain, g.problem)
            plan = planner.plan(problem)
            if plan is None:
                out.append({"problem": f"{kind}{m}", "error": "no plan"})
                continue
            graph = relax(build_plan_graph(problem, plan))
            searcher = PGen(problem, load_model(g.models[0], problem), graph)
            result, times = timed_search(searcher, repeats, budget)
            out.append(row(f"{kind}{m}", len(graph.nodes()), result, times))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats and problems")
    ap.add_argument("--budget", type=float, default=10.0, help="seconds per PGen call (default 10)")
    ap.add_argument("--repeats", type=int, default=None, help="repeats per paper configuration")
    ap.add_argument("--seed", type=int, default=0, help="seed of the random probability files")
    ap.add_argument("--json", metavar="FILE", help="also write the rows as JSON")
    args = ap.parse_args(argv)
    repeats = args.repeats or (5 if args.quick else 30)
    delivery = sorted(n for n in bundled_names() if n.startswith("delivery/"))
    if args.quick:
        delivery = ["delivery/w4_m3_g2", "delivery/w5_m3_g2", "delivery/w4_m3_g3"]
    machines = list(range(3, 7)) if args.quick else list(range(3, 11))
    budget = min(args.budget, 2.0) if args.quick else args.budget

    results: dict[str, list[dict]] = {}
    t0 = time.perf_counter()
    results["paper"] = bench_paper(repeats, None)
    print_table(f"SF3 / AF3 configurations from :init (median of {repeats})", results["paper"])
    medians = [r["median_ms"] for r in results["paper"]]
    print(f"\nmedian of medians {statistics.median(medians):.2f} ms, worst median {max(medians):.2f} ms"
          f" (target <= 10 ms); all proven optimal: {all(r['optimal'] for r in results['paper'])}")

    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        results["delivery"] = bench_delivery(delivery, budget, args.seed, work)
        print_table(f"robot delivery, LPG plans, random models (seed {args.seed}), budget {budget:g} s",
                    results["delivery"])
        ok = [r for r in results["delivery"] if "error" not in r]
        half = ok[:(len(ok) + 1) // 2]
        print(f"\nproven optimal: {sum(r['optimal'] for r in ok)} of {len(ok)};"
              f" in the smaller half: {sum(r['optimal'] for r in half)} of {len(half)}")
        open_rows = [r for r in ok if not r["optimal"]]
        if open_rows:
            print(f"anytime answers: median relative gap"
                  f" {statistics.median(r['relative_gap'] for r in open_rows):.1%}")

        results["factory"] = bench_factory(machines, budget, args.seed, 5 if args.quick else 10, work)
        print_table(f"generated factory problems, m = {machines[0]}..{machines[-1]}, budget {budget:g} s",
                    results["factory"])
    print(f"\ntotal {time.perf_counter() - t0:.0f} s")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
