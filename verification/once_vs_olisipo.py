"""The paper's open question (its section 3): does repeating PGen win anything?

Runs olisipo and olisipo-once (:mod:`olisipo_pgm.once`: PGen only when a plan is
made, a replan when the stored Γ no longer fits) on the same trials -- the same
master seed, so trial ``k`` of both sees the same random stream (common random
numbers) -- and writes ``OUT/table.md`` (per configuration: both success rates
with Wilson intervals at z = 1.9599, the paper's difference interval
[lo_O - hi_1, hi_O - lo_1], the discordant pairs and an exact McNemar p-value,
replans and PGen calls) and ``OUT/summary.json``.  The paper's 18 configurations
by default; ``--ipc`` adds the bundled IPC problems (with ``--ipc-trials``).

Olisipo's trials are also compared line by line with the committed reproduction
(``verification/reproduction/trials.jsonl.gz``, same seed and budgets): the
script prints how many of them differ (0 expected), so the ablation's
olisipo column is the reproduction's own.

Usage::

    python verification/once_vs_olisipo.py                       # 18 configurations x 2000 trials
    python verification/once_vs_olisipo.py --ipc --ipc-trials 500 --names   # the IPC problems only

Timings and the machine's load are printed, never asserted.
"""

from __future__ import annotations

import argparse
import gzip
import json
import os
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from olisipo_pgm.data import expand_names  # noqa: E402
from olisipo_pgm.experiment import bundled_config, run_experiment, write_atomic  # noqa: E402
from olisipo_pgm.statistics import improvement_interval, mcnemar_p, wilson_interval  # noqa: E402

PAIR = ("olisipo", "olisipo-once")


def _row(name: str, trials: dict, pgen: dict | None = None) -> dict:
    a = {o["trial"]: o for o in trials[(name, PAIR[0])]}
    b = {o["trial"]: o for o in trials[(name, PAIR[1])]}
    ks = sorted(set(a) & set(b))
    n = len(ks)
    sa = sum(a[k]["success"] for k in ks)
    sb = sum(b[k]["success"] for k in ks)
    only_once = sum(b[k]["success"] and not a[k]["success"] for k in ks)
    only_olisipo = sum(a[k]["success"] and not b[k]["success"] for k in ks)
    wa, wb = wilson_interval(sa, n), wilson_interval(sb, n)
    diff = improvement_interval(wa, wb)   # olisipo minus olisipo-once

    def mean(rows, key, succ):
        xs = [r[key] for r in rows if r["success"] == succ]
        return sum(xs) / len(xs) if xs else None

    return {"problem": name, "trials": n, "olisipo": sa, "olisipo-once": sb,
            "olisipo_wilson": wa, "once_wilson": wb, "difference_interval": diff,
            "only_olisipo": only_olisipo, "only_once": only_once, "mcnemar_p": mcnemar_p(only_olisipo, only_once),
            "replans_olisipo": sum(a[k]["replans"] for k in ks) / n,
            "replans_once": sum(b[k]["replans"] for k in ks) / n,
            "happenings_succ_olisipo": mean([a[k] for k in ks], "happenings", True),
            "happenings_succ_once": mean([b[k] for k in ks], "happenings", True),
            "pgen": pgen or {}}


def _fmt(k: int, n: int, w) -> str:
    return f"{k}/{n} = {k / n:.4f} [{w[0]:.4f}, {w[1]:.4f}]"


def _table(rows: list[dict]) -> list[str]:
    out = ["| problem | olisipo success [Wilson] | olisipo-once success [Wilson] | olisipo − once interval |"
           " trials only olisipo wins / only once wins | McNemar p | mean replans (all trials) olisipo / once |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        n = r["trials"]
        d = r["difference_interval"]
        out.append(f"| {r['problem']} | {_fmt(r['olisipo'], n, r['olisipo_wilson'])} |"
                   f" {_fmt(r['olisipo-once'], n, r['once_wilson'])} | [{d[0]:+.4f}, {d[1]:+.4f}] |"
                   f" {r['only_olisipo']} / {r['only_once']} | {r['mcnemar_p']:.3g} |"
                   f" {r['replans_olisipo']:.3f} / {r['replans_once']:.3f} |")
    return out


def _pooled(rows: list[dict], label: str) -> dict:
    n = sum(r["trials"] for r in rows)
    sa = sum(r["olisipo"] for r in rows)
    sb = sum(r["olisipo-once"] for r in rows)
    wa, wb = wilson_interval(sa, n), wilson_interval(sb, n)
    b = sum(r["only_olisipo"] for r in rows)
    c = sum(r["only_once"] for r in rows)
    return {"problem": label, "trials": n, "olisipo": sa, "olisipo-once": sb, "olisipo_wilson": wa,
            "once_wilson": wb, "difference_interval": improvement_interval(wa, wb), "only_olisipo": b,
            "only_once": c, "mcnemar_p": mcnemar_p(b, c),
            "replans_olisipo": sum(r["replans_olisipo"] * r["trials"] for r in rows) / n,
            "replans_once": sum(r["replans_once"] * r["trials"] for r in rows) / n}


def _compare_with_reproduction(outcomes: list[dict], trials: int) -> tuple[int, int] | None:
    ref = HERE / "reproduction" / "trials.jsonl.gz"
    if not ref.exists():
        return None
    with gzip.open(ref, "rt") as f:
        rows = [json.loads(line) for line in f if line.strip()]
    mine = {json.dumps(o, sort_keys=True) for o in outcomes if o["dispatcher"] == "olisipo"}
    problems = {o["problem"] for o in outcomes}
    theirs = {json.dumps(o, sort_keys=True) for o in rows
              if o["dispatcher"] == "olisipo" and o["problem"] in problems and o["trial"] < trials}
    return len(mine), len(mine ^ theirs)


def run(names: list[str], trials: int, seed: int, workers: int, out: Path) -> tuple[list[dict], dict]:
    configs = [bundled_config(n) for n in names]
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as scratch:
        r = run_experiment(configs, PAIR, trials=trials, seed=seed, workers=workers, out=scratch)
    wall = time.perf_counter() - t0
    outcomes = [o.to_json() for o in r.outcomes]
    grouped: dict = {}
    for o in outcomes:
        grouped.setdefault((o["problem"], o["dispatcher"]), []).append(o)
    rows = [_row(n, grouped) for n in names]
    info = {"seconds": wall, "trials_run": r.ran, "load_before": load0, "load_after": os.getloadavg(),
            "workers": workers, "pgen_calls": r.timing.pgen_calls, "pgen_seconds": r.timing.pgen,
            "planner_calls": r.timing.planner_calls}
    return rows, {"info": info, "outcomes": outcomes}


def _trials_phrase(part: dict) -> str:
    """``2000 trials each``, or, where a row has fewer (a run stopped early), which rows."""
    counts = sorted({r["trials"] for r in part["rows"]})
    if len(counts) <= 1:
        return f"{part['trials']} trials each"
    short = [f"{r['problem']} {r['trials']}" for r in part["rows"] if r["trials"] < counts[-1]]
    return f"{counts[-1]} trials each, fewer on {', '.join(short)}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--names", nargs="*", default=["sf3/p*", "af3/p*"])
    ap.add_argument("--ipc", action="store_true", help="also the bundled IPC problems (ipc/*)")
    ap.add_argument("--ipc-trials", type=int, default=2000)
    ap.add_argument("--out", default=str(HERE / "once_vs_olisipo"))
    ap.add_argument("--report-only", action="store_true", help="rewrite OUT/table.md from OUT/summary.json")
    ap.add_argument("--from-trials", metavar="LABEL=FILE",
                    help="summarise the trials.jsonl of an earlier `olisipo experiment --dispatchers"
                         " olisipo,olisipo-once` run as part LABEL (paper or ipc) instead of running it")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    summary_path = out / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    parts = []
    if args.report_only:
        pass
    elif args.names:
        parts.append(("paper", expand_names(args.names), args.trials))
    if args.ipc and not args.report_only:
        parts.append(("ipc", expand_names(["ipc/*"]), args.ipc_trials))
    if args.from_trials:
        label, _, file = args.from_trials.partition("=")
        rows_in = [json.loads(line) for line in Path(file).read_text().splitlines() if line.strip()]
        grouped: dict = {}
        for o in rows_in:
            grouped.setdefault((o["problem"], o["dispatcher"]), []).append(o)
        names = list(dict.fromkeys(o["problem"] for o in rows_in))
        n = max(o["trial"] for o in rows_in) + 1
        rows = [_row(name, grouped) for name in names]
        settings = json.loads((Path(file).parent / "settings.json").read_text())
        summary[label] = {"rows": rows, "pooled": _pooled(rows, f"all {len(rows)} ({label})"), "trials": n,
                          "seed": settings["seed"], "run": {"from": "an earlier run's trials (`olisipo experiment"
                                                                    f" --trials {n}`)"},
                          "olisipo_vs_reproduction": None}
        with gzip.open(out / f"trials_{label}.jsonl.gz", "wt") as f:
            for o in rows_in:
                f.write(json.dumps(o) + "\n")
    for label, names, n in parts:
        rows, extra = run(names, n, args.seed, args.workers, out)
        same = _compare_with_reproduction(extra["outcomes"], n) if label == "paper" else None
        info = extra["info"]
        summary[label] = {"rows": rows, "pooled": _pooled(rows, f"all {len(rows)} ({label})"),
                          "trials": n, "seed": args.seed, "run": info,
                          "olisipo_vs_reproduction": None if same is None else
                          {"olisipo_lines": same[0], "differing": same[1]}}
        with gzip.open(out / f"trials_{label}.jsonl.gz", "wt") as f:
            for o in extra["outcomes"]:
                f.write(json.dumps(o) + "\n")
        print(f"{label}: {len(names)} problems x {n} trials x 2 dispatchers in {info['seconds']:.0f} s"
              f" ({info['workers']} workers; load {info['load_before'][0]:.1f} -> {info['load_after'][0]:.1f})")
        if same is not None:
            print(f"olisipo's trials against the committed reproduction: {same[0]} lines, differing {same[1]}")
    write_atomic(summary_path, json.dumps(summary, indent=1) + "\n")
    lines = ["# olisipo against olisipo-once (generated by verification/once_vs_olisipo.py)", ""]
    for label in ("paper", "ipc"):
        if label not in summary:
            continue
        s = summary[label]
        lines += [f"## {'the 18 paper configurations' if label == 'paper' else 'the bundled IPC problems'}"
                  f" ({_trials_phrase(s)}, seed {s['seed']})", ""]
        lines += _table(s["rows"] + [s["pooled"]])
        info = s["run"]
        if "from" in info:
            lines += ["", f"Trials from {info['from']}."]
        else:
            lines += ["", f"Run: {info['seconds']:.0f} s on {info['workers']} workers, load average"
                          f" {info['load_before'][0]:.1f} before, {info['load_after'][0]:.1f} after."]
        if s.get("olisipo_vs_reproduction"):
            v = s["olisipo_vs_reproduction"]
            lines.append(f"Olisipo's {v['olisipo_lines']} trials against verification/reproduction: differing"
                         f" {v['differing']}.")
        lines.append("")
    lines += ["Success: k/n = rate [95% Wilson interval, z = 1.9599]. Difference interval: [lo_olisipo −"
              " hi_once, hi_olisipo − lo_once] (Table 1's construction). Discordant pairs: trials (same seed, same"
              " draws while both dispatch alike) that one dispatcher wins and the other loses; McNemar p: exact"
              " two-sided binomial test on them.", ""]
    write_atomic(out / "table.md", "\n".join(lines))
    print(f"written: {out / 'table.md'}, {summary_path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
