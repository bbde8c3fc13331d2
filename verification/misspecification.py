"""Success against misspecification σ per dispatcher, with the oracle and the ceiling as lines.

Each configuration is run believing models drawn around its own (``olisipo experiment --misspecify``:
every parameter's log-odds plus N(0, σ²), :mod:`olisipo_pgm.misspecify`), ``--draws`` draws per σ,
the world following the configuration's own model on its own trial streams.  σ = 0 is the oracle.
Writes ``OUT/misspecification.md`` (success per σ pooled over the draws, 95 % Wilson intervals, and per
draw), ``OUT/misspecification_<name>.png`` and ``OUT/summary.json``; the draws themselves are in
``OUT/believed/``.  The ceiling is read from ``verification/reproduction_plus/summary.json`` (the same
world) when it is there.

Usage::

    python verification/misspecification.py --names sf3/p1 af3/p1 --draws 3 --trials 300
    python verification/misspecification.py --names ipc/zenotravel/p02 --draws 1 --trials 100 --dispatchers olisipo

Timings and the machine's load are printed, never asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from olisipo_pgm.data import expand_names  # noqa: E402
from olisipo_pgm.dispatch import dispatcher_colour  # noqa: E402
from olisipo_pgm.experiment import bundled_config, run_experiment, write_atomic  # noqa: E402
from olisipo_pgm.misspecify import misspecified_configs  # noqa: E402
from olisipo_pgm.statistics import wilson_interval  # noqa: E402


def _ceilings() -> dict[str, float]:
    path = HERE / "reproduction_plus" / "summary.json"
    if not path.exists():
        return {}
    s = json.loads(path.read_text())
    return {p["name"]: p["ceiling"]["p_optimal_give_up"] for p in s["problems"]
            if p.get("ceiling") and p["ceiling"].get("p_optimal_give_up") is not None}


def _plot(name: str, entry: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    sigmas = entry["sigmas"]
    for d, rows in entry["pooled"].items():
        y = [rows[str(s)]["rate"] for s in sigmas]
        lo = [rows[str(s)]["rate"] - rows[str(s)]["wilson"][0] for s in sigmas]
        hi = [rows[str(s)]["wilson"][1] - rows[str(s)]["rate"] for s in sigmas]
        ax.errorbar(sigmas, y, yerr=[lo, hi], marker="o", capsize=3, color=dispatcher_colour(d), label=d)
        if "0.0" in rows or "0" in rows:
            o = rows.get("0.0") or rows["0"]
            ax.axhline(o["rate"], color=dispatcher_colour(d), ls="--", lw=0.8, label=f"{d} oracle (σ = 0)")
    if entry.get("ceiling") is not None:
        ax.axhline(entry["ceiling"], color="r", ls=":", lw=1, label=f"ceiling {entry['ceiling']:.3f}")
    ax.set_xlabel("σ (log-odds noise of the believed model)")
    ax.set_ylabel("success rate (95% Wilson)")
    ax.set_title(f"{name}: {entry['draws']} draw(s) per σ, {entry['trials']} trials each")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--names", nargs="+", default=["sf3/p1", "af3/p1"])
    ap.add_argument("--sigmas", default="0,0.5,1,2")
    ap.add_argument("--draws", type=int, default=3)
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--draw-seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--dispatchers", default="olisipo,esterel")
    ap.add_argument("--out", default=str(HERE / "misspecification"))
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    sigmas = [float(s) for s in args.sigmas.split(",")]
    ds = [d.strip() for d in args.dispatchers.split(",") if d.strip()]
    summary_path = out / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    ceilings = _ceilings()
    for name in expand_names(args.names):
        drawn = misspecified_configs([bundled_config(name)], sigmas, args.draws, args.draw_seed, out / "believed")
        load0 = os.getloadavg()[0]
        t0 = time.perf_counter()
        with tempfile.TemporaryDirectory() as scratch:
            r = run_experiment([c for c, _, _ in drawn], ds, trials=args.trials, seed=args.seed,
                               workers=args.workers, out=scratch, oracles=False)
        wall = time.perf_counter() - t0
        by = {s.name: s for s in r.summaries}
        per_draw, pooled = {}, {}
        for d in ds:
            per_draw[d], pooled[d] = [], {}
            for sigma in sigmas:
                k = n = 0
                for c, s, j in drawn:
                    if s != sigma:
                        continue
                    x = by[c.name].dispatchers[d]
                    per_draw[d].append({"sigma": s, "draw": j, "successes": x.successes, "trials": x.trials,
                                        "believed": str(Path(c.model).relative_to(out))})
                    k += x.successes
                    n += x.trials
                pooled[d][str(sigma)] = {"successes": k, "trials": n, "rate": k / n, "wilson": wilson_interval(k, n)}
        entry = {"sigmas": sigmas, "draws": args.draws, "trials": args.trials, "seed": args.seed,
                 "draw_seed": args.draw_seed, "ceiling": ceilings.get(name), "pooled": pooled, "per_draw": per_draw,
                 "seconds": wall, "load": [load0, os.getloadavg()[0]], "workers": args.workers}
        summary[name] = entry
        _plot(name, entry, out / f"misspecification_{name.replace('/', '_')}.png")
        write_atomic(summary_path, json.dumps(summary, indent=1) + "\n")
        print(f"{name}: {len(drawn)} beliefs x {len(ds)} dispatchers x {args.trials} trials in {wall:.0f} s"
              f" (load {load0:.1f})", flush=True)
    _write_md(summary, out / "misspecification.md")
    print(f"written: {out / 'misspecification.md'}")
    return 0


def _write_md(summary: dict, path: Path) -> None:
    lines = ["# Success against misspecification σ (generated by verification/misspecification.py)", ""]
    for name, e in summary.items():
        ds = list(e["pooled"])
        lines += [f"## {name}", "", f"{e['draws']} believed model(s) per σ, {e['trials']} trials each (seed"
                  f" {e['seed']}, draws seeded {e['draw_seed']}); σ = 0 is the oracle; ceiling"
                  f" {'-' if e['ceiling'] is None else round(e['ceiling'], 4)}; {e['seconds']:.0f} s on"
                  f" {e['workers']} workers at load {e['load'][0]:.1f}.", ""]
        lines += ["| σ | " + " | ".join(f"{d} (pooled) | {d} per draw" for d in ds) + " |",
                  "|---|" + "---|---|" * len(ds)]
        for sigma in e["sigmas"]:
            cells = [f"{sigma:g}"]
            for d in ds:
                p = e["pooled"][d][str(sigma)]
                cells.append(f"{p['successes']}/{p['trials']} = {p['rate']:.4f} [{p['wilson'][0]:.4f},"
                             f" {p['wilson'][1]:.4f}]")
                cells.append(", ".join(f"{x['successes'] / x['trials']:.3f}" for x in e["per_draw"][d]
                                       if x["sigma"] == sigma))
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    write_atomic(path, "\n".join(lines) + "\n")


if __name__ == "__main__":
    raise SystemExit(main())
