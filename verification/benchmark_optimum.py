"""Benchmark the exact ceiling (docs/MODEL.md section 7) on every bundled SF3 and AF3 configuration.

For each configuration: states, configurations, seconds, ``p_optimal`` and
``p_optimal_give_up`` at horizon 200 and at the shorter reported horizons;
then the medians.  ``--quick`` runs SF3 only.  Timings are printed, never
asserted (STYLE.md).

    PYTHONPATH=. python verification/benchmark_optimum.py [--quick] [--horizon H] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from olisipo_pgm.data import bundled, bundled_names  # noqa: E402
from olisipo_pgm.model import load_model  # noqa: E402
from olisipo_pgm.optimal import solve_optimum  # noqa: E402
from olisipo_pgm.pddl import load_problem  # noqa: E402


def configurations(quick: bool) -> list[str]:
    names = [n for n in bundled_names() if n.startswith("sf3/") or (not quick and n.startswith("af3/"))]
    return names


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="SF3 only")
    ap.add_argument("--horizon", type=int, default=200)
    ap.add_argument("--only", nargs="+", metavar="NAME", help="these configurations only (e.g. af3/p4)")
    ap.add_argument("--json", metavar="FILE", help="also write the rows as JSON")
    args = ap.parse_args(argv)
    names = args.only or configurations(args.quick)
    problems: dict[tuple[str, str], object] = {}
    rows = []
    print(f"{'config':8} {'states':>10} {'configs':>8} {'seconds':>8} {'p_opt':>8} {'p_give_up':>9}  by horizon"
          " (give up / never)", flush=True)
    for name in names:
        b = bundled(name)
        key = b.pddl_paths()
        if key not in problems:
            problems[key] = load_problem(*key)
        problem = problems[key]
        model = load_model(b.model, problem)
        r = solve_optimum(problem, model, horizon=args.horizon, keep_policy=False)
        by = "  ".join(f"{k}: {v.p_optimal_give_up:.4f}/{v.p_optimal:.4f}" for k, v in r.by_horizon.items())
        print(f"{name:8} {r.states:>10,} {r.configurations:>8,} {r.seconds:>8.2f} {r.p_optimal:>8.4f}"
              f" {r.p_optimal_give_up:>9.4f}  {by}", flush=True)
        rows.append({"config": name, **r.to_json()})
    for dom in ("sf3", "af3"):
        sub = [r for r in rows if r["config"].startswith(dom + "/")]
        if sub:
            print(f"median {dom}: seconds {statistics.median(r['seconds'] for r in sub):.2f},"
                  f" p_optimal {statistics.median(r['p_optimal'] for r in sub):.4f},"
                  f" p_optimal_give_up {statistics.median(r['p_optimal_give_up'] for r in sub):.4f}"
                  f" (range {min(r['p_optimal_give_up'] for r in sub):.4f}-"
                  f"{max(r['p_optimal_give_up'] for r in sub):.4f});"
                  f" p_optimal range {min(r['p_optimal'] for r in sub):.4f}-{max(r['p_optimal'] for r in sub):.4f}")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
