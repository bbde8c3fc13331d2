"""Reproduce the paper's experiment: 18 configurations x 2000 trials x {Olisipo, Esterel}.

Writes under ``verification/reproduction/`` (or ``--out``):

* ``table.md``, ``table.csv``: Table 1 of this run;
* ``comparison.md``: side by side with the paper's own trials (bundled raw data);
* ``fig4_*.png``, ``fig5_*.png``, ``fig6_*.png``: Figures 4-6, ours and (``*_paper.png``) the paper's;
* ``summary.json``: every number, the settings, the timings and the failure reasons;
* ``trials.jsonl.gz``: every trial outcome (the raw JSONL is gzipped after the run);
* ``timings.json``: the benchmark and the full run's wall-clock times and where the time went.

Usage::

    python verification/reproduce.py                  # benchmark + full reproduction (2 workers)
    python verification/reproduce.py --benchmark-only # 2000 + 2000 trials on sf3/p1 only
    python verification/reproduce.py --trials 200     # a quicker, smaller reproduction

Timings are printed, never asserted.  The machine's other load is reported
(os.getloadavg before and after) because the numbers depend on it.
"""

from __future__ import annotations

import argparse
import dataclasses
import gzip
import io
import json
import os
import platform
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from olisipo_pgm.data import expand_names  # noqa: E402
from olisipo_pgm.experiment import bundled_config, run_experiment, write_atomic  # noqa: E402
from olisipo_pgm.report import write_report  # noqa: E402


def _split(t) -> str:
    tot = t.dispatcher + t.planner + t.world
    if tot <= 0:
        return "-"
    parts = [("executor (PGen/PExec/bookkeeping)", t.dispatcher), ("planner", t.planner), ("world", t.world)]
    out = ", ".join(f"{name} {sec:.1f} s ({100 * sec / tot:.0f}%)" for name, sec in parts)
    if t.pgen:
        out += f"; of the executor, PGen {t.pgen:.1f} s"
        if t.pgen_calls:
            out += (f" ({t.pgen_calls} calls, {t.pgen_nodes} nodes expanded,"
                    f" {1000 * t.pgen / t.pgen_calls:.2f} ms per call)")
    return out + f"; planner calls {t.planner_calls}, of which cache misses {t.planner_misses}"


def _commit() -> str:
    """The git commit of the code that ran (with "+dirty" if package files differ from it)."""
    import subprocess

    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=HERE, capture_output=True, text=True,
                              check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "olisipo_pgm"], cwd=HERE.parent,
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def benchmark(trials: int, workers: int, seed: int) -> dict:
    """2000 Olisipo + 2000 Esterel trials on sf3/p1, in a scratch directory."""
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        r = run_experiment([bundled_config("sf3/p1")], ["olisipo", "esterel"], trials=trials, seed=seed,
                           workers=workers, out=tmp)
        wall = time.perf_counter() - t0
    s = r.summaries[0]
    print(f"benchmark sf3/p1: {trials} olisipo + {trials} esterel trials in {wall:.1f} s wall"
          f" ({workers} workers, process start-up included)")
    print(f"  time inside the trials (summed over workers): {_split(r.timing)}")
    for d, x in s.dispatchers.items():
        print(f"  {d}: {x.successes}/{x.trials} successes")
    return {"trials_per_dispatcher": trials, "workers": workers, "wall_seconds": round(wall, 2),
            "timing": r.timing.to_json()}


def analyse(names: list[str], trials: int, seed: int) -> None:
    """Replay trials with traces and print why they fail: which absorbing state, and how long the
    robot stays at its first machine (for the factory domains; see ANALYSIS.md)."""
    import numpy as np

    from olisipo_pgm import experiment as E

    for name in names:
        problem, model, planner = E._load(bundled_config(name))
        machines = sorted({f.split()[1].rstrip(")") for f in problem.facts if "machine_is_working" in f})
        for d in ("olisipo", "esterel"):
            causes, dead = Counter(), Counter()
            before_move, first_repeats, moves, abandoned = [], [], [], Counter()
            for k in range(trials):
                worlds = []
                o = E.run_trial(problem, model, lambda: E.make_dispatcher(d, problem, model, planner),
                                E.trial_seed(seed, name, k), world_out=worlds, keep_trace=True)
                w = worlds[0]
                for e in w.trace:
                    if e.happening is None:
                        abandoned.update("go_to" if "go_to" in a else "maintain" for a in e.abandoned)
                tr = [e for e in w.trace if e.happening is not None]
                starts = [e.happening.action for e in tr if e.happening.is_start]
                mv = [i for i, a in enumerate(starts) if "go_to" in a]
                moves.append(len(mv))
                head = starts[:mv[0]] if mv else starts
                first_repeats.append(sum("maintain" in a for a in head))
                before_move.append(next((i for i, e in enumerate(tr) if e.happening.is_start
                                         and "go_to" in e.happening.action), len(tr)))
                if o.success:
                    causes["success"] += 1
                    continue
                s = w.state
                gone = [m for m in machines if f"(machine_is_working {m})" not in s
                        and f"(machine_is_maintained {m})" not in s]
                dead.update(gone)
                lost = any("robot_at" in f for f in problem.facts) and not any(
                    f"(robot_at {m})" in s for m in machines)
                causes["an unmaintained machine stopped" if gone else ("robot nowhere" if lost else "other")] += 1
            print(f"{name} {d}: {dict(causes)}; unmaintained machines that stopped {dict(sorted(dead.items()))};"
                  f" mean go_to starts {np.mean(moves):.2f}; maintenance starts before the first move"
                  f" {np.mean(first_repeats):.2f}; happenings before the first move {np.mean(before_move):.2f};"
                  f" actions abandoned at replans {dict(abandoned)}")


def _seed_ceilings(path: Path, configs, out: Path, horizon: int) -> None:
    """Write OUT/ceiling.json from benchmark_optimum.py's JSON rows, in run_experiment's cache format."""
    rows = {r["config"]: r for r in json.loads(path.read_text())}
    known = {}
    for c in configs:
        r = rows.get(c.name)
        if r is None or int(r["horizon"]) != horizon:
            continue
        key = json.dumps([c.name, c.domain, c.problem, c.model, horizon])
        known[key] = {"p_optimal_give_up": r["p_optimal_give_up"], "horizon": horizon, "states": r["states"],
                      "seconds": r["seconds"], "error": None}
    write_atomic(out / "ceiling.json", json.dumps(known, indent=1, sort_keys=True) + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trials", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(HERE / "reproduction"))
    ap.add_argument("--names", nargs="+", default=["sf3/p*", "af3/p*"])
    ap.add_argument("--dispatchers", default="olisipo,esterel",
                    help="comma-separated dispatchers (default olisipo,esterel: the paper's experiment)")
    ap.add_argument("--ceiling", action="store_true",
                    help="also compute every configuration's ceiling (olisipo_pgm.optimal) and the ratios to it")
    ap.add_argument("--ceiling-from", metavar="FILE",
                    help="with --ceiling: take the ceilings already computed by verification/benchmark_optimum.py"
                         " --json FILE (same horizon) instead of solving them again")
    ap.add_argument("--benchmark-only", action="store_true")
    ap.add_argument("--no-benchmark", action="store_true")
    ap.add_argument("--analyse", nargs="+", metavar="NAME",
                    help="only replay --trials trials of these configurations with traces and print why they fail")
    args = ap.parse_args(argv)
    if args.analyse:
        analyse(expand_names(args.analyse), args.trials, args.seed)
        return 0

    info = {"python": platform.python_version(), "machine": platform.machine(), "cpus": os.cpu_count(),
            "load_before": os.getloadavg(), "commit": _commit()}
    print(f"python {info['python']} on {info['cpus']} cpus, load average {info['load_before']}")
    timings: dict = {"environment": info}
    if not args.no_benchmark:
        timings["benchmark_sf3_p1"] = benchmark(args.trials, args.workers, args.seed)
    if args.benchmark_only:
        print(json.dumps(timings, indent=1))
        return 0

    names = expand_names(args.names)
    configs = [bundled_config(n) for n in names]
    ds = [d.strip() for d in args.dispatchers.split(",") if d.strip()]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    # Remove what an earlier run generated; hand-written files (ANALYSIS.md) stay.
    for pat in ("fig*.png", "table.*", "summary.json", "timings.json", "trials.jsonl*", "comparison.md",
                "settings.json", "README.md", "ceiling.json"):
        for f in out.glob(pat):
            f.unlink()
    t0 = time.perf_counter()
    done = [0]
    total = len(configs) * len(ds) * args.trials

    def progress(n):
        done[0] += n
        if done[0] % max(1, total // 20) < n:
            print(f"  {done[0]}/{total} trials, {time.perf_counter() - t0:.0f} s", flush=True)

    r = run_experiment(configs, ds, trials=args.trials, seed=args.seed,
                       workers=args.workers, out=out, progress=progress)
    wall = time.perf_counter() - t0
    ceiling_seconds = None
    if args.ceiling:   # after the trials, so that the trials' wall time is theirs alone
        if args.ceiling_from:
            _seed_ceilings(Path(args.ceiling_from), configs, out, 200)
        t1 = time.perf_counter()
        with_ceiling = run_experiment(configs, ds, trials=args.trials, seed=args.seed, workers=args.workers,
                                      out=out, resume=True, ceiling=True)
        ceiling_seconds = time.perf_counter() - t1
        # the same outcomes with the ceilings attached; the timing is the trials' run's
        r = dataclasses.replace(with_ceiling, ran=r.ran, seconds=r.seconds, timing=r.timing)
    reasons: dict = {}
    for o in r.outcomes:
        if not o.success:
            key = (o.reason or "").split(" from")[0]
            reasons.setdefault(o.problem, {}).setdefault(o.dispatcher, Counter())[key] += 1
    info["load_after"] = os.getloadavg()
    timings["full"] = {"configurations": len(configs), "trials_per_dispatcher": args.trials,
                       "workers": args.workers, "wall_seconds": round(wall, 2), "timing": r.timing.to_json()}
    if ceiling_seconds is not None:
        timings["ceiling"] = {"wall_seconds": round(ceiling_seconds, 2),
                              "per_configuration": {s.name: round(s.ceiling.seconds, 2) for s in r.summaries}}
    extra = {"settings": {"trials": args.trials, "seed": args.seed, "dispatchers": ds,
                          "max_replans": 10, "max_happenings": 200, "workers": args.workers,
                          "problems": names,
                          "command": "python verification/reproduce.py " + " ".join(argv or sys.argv[1:])},
             "timings": timings,
             "failure_reasons": {p: {d: dict(c) for d, c in v.items()} for p, v in reasons.items()},
             "planner_cache": "plans cached per observed state in each worker process (deterministic planner)"}
    rep = write_report(r, out, extra=extra)
    # The outcomes in problem, dispatcher, trial order (not completion order), gzipped without a
    # timestamp: the same run gives the same file.
    raw = out / "trials.jsonl"
    packed = io.BytesIO()
    with gzip.GzipFile(fileobj=packed, mode="wb", compresslevel=9, mtime=0) as dst:
        for o in r.outcomes:
            dst.write((json.dumps(o.to_json()) + "\n").encode())
    write_atomic(out / "trials.jsonl.gz", packed.getvalue())   # the old file stays whole until then
    raw.unlink()
    (out / "settings.json").unlink(missing_ok=True)
    (out / "ceiling.json").unlink(missing_ok=True)   # the values are in summary.json
    write_atomic(out / "timings.json", json.dumps(timings, indent=1) + "\n")

    lines = [f"full reproduction: {len(configs)} configurations x {args.trials} trials x {len(ds)} dispatchers in"
             f" {wall:.1f} s wall ({args.workers} workers); load average before"
             f" {tuple(round(x, 2) for x in info['load_before'])}, after"
             f" {tuple(round(x, 2) for x in info['load_after'])}",
             f"  time inside the trials (summed over workers): {_split(r.timing)}"]
    if "benchmark_sf3_p1" in timings:
        b = timings["benchmark_sf3_p1"]
        lines.insert(0, f"benchmark: sf3/p1, {b['trials_per_dispatcher']} olisipo + {b['trials_per_dispatcher']}"
                        f" esterel trials in {b['wall_seconds']} s wall ({b['workers']} workers)")
    if ceiling_seconds is not None and args.ceiling_from:
        lines.append(f"ceiling (exact value iteration, give-up variant): read from {args.ceiling_from}, as"
                     " verification/benchmark_optimum.py computed it (its seconds per configuration are in"
                     " timings.json)")
    elif ceiling_seconds is not None:
        lines.append(f"ceiling (exact value iteration, give-up variant): {ceiling_seconds:.1f} s wall for"
                     f" {len(configs)} configurations")
    for ours in [d for d in ("olisipo", "olisipo-plus") if d in ds]:
        if "esterel" not in ds:
            break
        worse = []
        for s in r.summaries:
            o, e = s.dispatchers[ours], s.dispatchers["esterel"]
            lo, hi = s.improvement(ours=ours)
            flags = []
            if o.rate < e.rate:
                flags.append("lower success rate")
            if lo <= 0 <= hi:
                flags.append("intervals overlap")
            if (o.mean_replans_success or 0) > (e.mean_replans_success or 0):
                flags.append("more replans")
            if (o.mean_happenings_success or 0) > (e.mean_happenings_success or 0):
                flags.append("more happenings on successes")
            if flags:
                worse.append(f"  {s.name}: {ours} {o.rate:.4f} vs esterel {e.rate:.4f}: " + ", ".join(flags))
        if worse:
            lines += [f"where {ours} is not clearly ahead of esterel:"] + worse
    if ceiling_seconds is not None:
        lines.append("ratio of each dispatcher's observed success rate to the ceiling p_optimal_give_up:")
        for s in r.summaries:
            c = s.ceiling
            if c is None or c.p_optimal_give_up is None:
                lines.append(f"  {s.name}: no ceiling ({None if c is None else c.error})")
                continue
            lines.append(f"  {s.name}: ceiling {c.p_optimal_give_up:.4f}; "
                         + ", ".join(f"{d} {s.ratio(d):.3f}" for d in ds))
    cmd = "python verification/reproduce.py " + " ".join(argv if argv is not None else sys.argv[1:])
    readme = ["# Reproduction of the paper's experiment (generated by verification/reproduce.py)", "",
              f"Command: `{cmd.strip()}` (dispatchers {', '.join(ds)}; seed {args.seed}, {args.trials} trials per"
              " dispatcher and configuration,"
              " budgets 10 replans / 200 happenings, Tamer planner with plans cached per observed state),"
              f" code at commit {info['commit']}.", "",
              "```", *lines, "```", "",
              "Analysis of the configurations where Olisipo is not ahead: see ANALYSIS.md.", "",
              "## Table 1 (this run)", "", rep["table"], "## Side by side with the paper", "",
              rep["comparison_text"], "## Files", "",
              "Figures 4-6: `fig4_replans_success_*.png`, `fig5_happenings_success_*.png`,"
              " `fig6_happenings_failure_*.png` (ours) and `*_paper.png` (from the paper's raw trials);"
              " `table.csv`, `summary.json` (every number, distributions, failure reasons, timings),"
              " `trials.jsonl.gz` (every trial).", ""]
    write_atomic(out / "README.md", "\n".join(readme))
    print(rep["table"])
    print(rep["comparison_text"])
    print("\n".join(lines))
    print(f"written to {out}: " + ", ".join(sorted(p.name for p in out.iterdir())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
