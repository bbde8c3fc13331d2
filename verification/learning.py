"""Learning curves of olisipo-learn from a uniform wrong belief, against the oracle and the ceiling.

For each configuration, R seeded chains of T trials (:func:`olisipo_pgm.learn.run_chains`) of

* ``olisipo-learn`` (posterior mean; ``--thompson`` adds the Thompson draws), starting from the uniform
  wrong belief of issue 22 (every success 0.9, every effect 0.9, every appear 0.01, every disappear
  0.05) with the default pseudo-count, its posterior carried over the chain's trials;
* ``olisipo`` believing that wrong model and never learning (``fixed``);
* the oracle: olisipo believing the world's own model;

all on the same world streams (trial t of chain r is the same draw for every mode).  Writes
``OUT/learning.md`` (success per window of trials with Wilson intervals, the ratio to the oracle over
the chains' second half, the median time of a decision), ``OUT/learning_<name>.png`` (the curves, the
oracle and the ceiling as lines) and ``OUT/summary.json``.  The ceiling is read from
``verification/reproduction_plus/summary.json`` (the same world), never recomputed here.

Usage::

    python verification/learning.py --names sf3/p1 af3/p1 --chains 4 --trials 500 --thompson

Timings and the machine's load are printed, never asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from olisipo_pgm.data import expand_names  # noqa: E402
from olisipo_pgm.experiment import bundled_config, write_atomic  # noqa: E402
from olisipo_pgm.learn import DEFAULT_PSEUDO_COUNT, run_chains  # noqa: E402
from olisipo_pgm.statistics import wilson_interval  # noqa: E402

WRONG = (0.9, 0.9, 0.01, 0.05)


def _ceilings() -> dict[str, float]:
    path = HERE / "reproduction_plus" / "summary.json"
    if not path.exists():
        return {}
    s = json.loads(path.read_text())
    return {p["name"]: p["ceiling"]["p_optimal_give_up"] for p in s["problems"]
            if p.get("ceiling") and p["ceiling"].get("p_optimal_give_up") is not None}


def _windows(success: np.ndarray, width: int) -> list[dict]:
    out = []
    for lo in range(0, success.shape[1], width):
        w = success[:, lo:lo + width]
        k, n = int(w.sum()), int(w.size)
        out.append({"from": lo, "to": lo + w.shape[1], "successes": k, "trials": n, "rate": k / n,
                    "wilson": wilson_interval(k, n)})
    return out


def _plot(name: str, curves: dict, width: int, ceiling: float | None, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    styles = {"olisipo-learn": "#e6ab02", "olisipo-learn (Thompson)": "#a6761d", "olisipo": "#1b9e77"}
    for label, rows in curves.items():
        if label == "olisipo@oracle":
            continue
        x = [(r["from"] + r["to"]) / 2 for r in rows]
        y = [r["rate"] for r in rows]
        lo = [r["wilson"][0] for r in rows]
        hi = [r["wilson"][1] for r in rows]
        shown = "olisipo (wrong belief, no learning)" if label == "olisipo" else label
        ax.plot(x, y, marker="o", ms=3, color=styles.get(label, "0.5"), label=shown)
        ax.fill_between(x, lo, hi, color=styles.get(label, "0.5"), alpha=0.2)
    o = curves["olisipo@oracle"]
    k = sum(r["successes"] for r in o)
    n = sum(r["trials"] for r in o)
    lo, hi = wilson_interval(k, n)
    ax.axhline(k / n, color="k", ls="--", lw=1, label=f"oracle {k / n:.3f} [{lo:.3f}, {hi:.3f}]")
    ax.axhspan(lo, hi, color="k", alpha=0.08)
    if ceiling is not None:
        ax.axhline(ceiling, color="r", ls=":", lw=1, label=f"ceiling {ceiling:.3f}")
    ax.set_xlabel(f"trial index in the chain (windows of {width})")
    ax.set_ylabel("success rate (95% Wilson)")
    ax.set_title(f"{name}: learning from a uniform wrong belief")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--names", nargs="+", default=["sf3/p1", "af3/p1"])
    ap.add_argument("--chains", type=int, default=4)
    ap.add_argument("--trials", type=int, default=500)
    ap.add_argument("--window", type=int, default=50)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--thompson", action="store_true", help="also the Thompson-draw variant")
    ap.add_argument("--out", default=str(HERE / "learning"))
    ap.add_argument("--report-only", action="store_true", help="rewrite OUT/learning.md from OUT/summary.json")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    summary_path = out / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    ceilings = _ceilings()
    modes = ["mean"] + (["thompson"] if args.thompson else []) + ["fixed", "oracle"]
    for name in [] if args.report_only else expand_names(args.names):
        c = bundled_config(name)
        entry: dict = {"chains": args.chains, "trials": args.trials, "seed": args.seed, "window": args.window,
                       "pseudo_count": DEFAULT_PSEUDO_COUNT, "belief": dict(zip(("success", "effect", "appear",
                                                                                  "disappear"), WRONG)),
                       "ceiling": ceilings.get(name), "modes": {}}
        for mode in modes:
            load0 = os.getloadavg()[0]
            t0 = time.perf_counter()
            r = run_chains(c, args.chains, args.trials, seed=args.seed, mode=mode,
                           uniform=None if mode == "oracle" else WRONG, workers=args.workers)
            wall = time.perf_counter() - t0
            half = r.success[:, args.trials // 2:]
            entry["modes"][r.dispatcher] = {
                "windows": _windows(r.success, args.window),
                "second_half": {"successes": int(half.sum()), "trials": int(half.size)},
                "all": {"successes": int(r.success.sum()), "trials": int(r.success.size)},
                "median_decision_seconds": float(np.median(r.median_decision)),
                "decisions": int(r.decisions.sum()), "seconds": wall, "load": [load0, os.getloadavg()[0]]}
            print(f"{name} {r.dispatcher}: {r.success.mean():.4f} over {r.success.size} trials, second half"
                  f" {half.mean():.4f}; median decision {1e6 * np.median(r.median_decision):.1f} µs;"
                  f" {wall:.0f} s (load {load0:.1f})", flush=True)
        summary[name] = entry
        curves = {d: m["windows"] for d, m in entry["modes"].items()}
        _plot(name, curves, args.window, entry["ceiling"], out / f"learning_{name.replace('/', '_')}.png")
        write_atomic(summary_path, json.dumps(summary, indent=1) + "\n")
    _write_md(summary, out / "learning.md")
    print(f"written: {out / 'learning.md'}, {summary_path}")
    return 0


def _write_md(summary: dict, path: Path) -> None:
    lines = ["# olisipo-learn: learning curves (generated by verification/learning.py)", ""]
    for name, e in summary.items():
        modes = e["modes"]
        oracle = modes["olisipo@oracle"]
        lines += [f"## {name}", "",
                  f"{e['chains']} chains x {e['trials']} trials, seed {e['seed']}; belief: every success"
                  f" {e['belief']['success']}, effect {e['belief']['effect']}, appear {e['belief']['appear']},"
                  f" disappear {e['belief']['disappear']}; pseudo-count {e['pseudo_count']:g}; ceiling"
                  f" {e['ceiling'] if e['ceiling'] is None else round(e['ceiling'], 4)}.", ""]
        head = ["trials"] + list(modes)
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for i, w in enumerate(oracle["windows"]):
            cells = [f"{w['from']}–{w['to'] - 1}"]
            for d in modes:
                x = modes[d]["windows"][i]
                cells.append(f"{x['rate']:.3f} [{x['wilson'][0]:.3f}, {x['wilson'][1]:.3f}]")
            lines.append("| " + " | ".join(cells) + " |")
        ko, no = oracle["second_half"]["successes"], oracle["second_half"]["trials"]
        lines += ["", "Second half of every chain (trials T/2 … T−1), ratio to the oracle on the same streams:", ""]
        for d, m in modes.items():
            k, n = m["second_half"]["successes"], m["second_half"]["trials"]
            lo, hi = wilson_interval(k, n)
            lines.append(f"- {d}: {k}/{n} = {k / n:.4f} [{lo:.4f}, {hi:.4f}], ratio to the oracle"
                         f" {(k / n) / (ko / no):.3f}; median decision {1e6 * m['median_decision_seconds']:.1f} µs"
                         f" ({m['decisions']} decisions, {m['seconds']:.0f} s at load {m['load'][0]:.1f})")
        lines.append("")
    write_atomic(path, "\n".join(lines) + "\n")


if __name__ == "__main__":
    raise SystemExit(main())
