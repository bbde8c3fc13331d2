"""Issue 22's speed target: a decision with learning costs at most 2x one without (median, SF3/AF3).

For every SF3 and AF3 configuration, runs R short chains of T trials of three modes of
:func:`olisipo_pgm.learn.run_chains` from issue 22's uniform wrong belief:

- ``olisipo-learn`` (the posterior's mean, updated from every observation);
- ``olisipo`` believing the same wrong prior without learning (``fixed``);
- ``olisipo`` believing the world's model (``oracle``).

The modes are interleaved chain by chain (learn, fixed, oracle for chain 0, then chain 1, ...) so
that the machine's load falls on all three alike.  A decision is one ``next`` call: the posterior
update, PExec, and PGen when the stored order no longer fits (the planner is cached).  Printed per
configuration: the median decision (the median over chains of each chain's median) and the mean
(all decisions' time, less the planner's, over their number: a planner call is cached, and
its cache miss falls on whichever mode first meets the state) of each mode, and the ratios of learn to fixed and to the
oracle; then the medians of the ratios and how many configurations are within 2x.  Figures are
printed, never asserted.

Usage::

    python verification/benchmark_learning_speed.py                 # 18 configurations, 3 chains x 100 trials
    python verification/benchmark_learning_speed.py --names af3/p4 --chains 5 --trials 200
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from olisipo_pgm.data import expand_names  # noqa: E402
from olisipo_pgm.experiment import bundled_config  # noqa: E402
from olisipo_pgm.learn import run_chains  # noqa: E402

WRONG = (0.9, 0.9, 0.01, 0.05)
MODES = ("mean", "fixed", "oracle")


def measure(name: str, chains: int, trials: int, seed: int) -> dict:
    config = bundled_config(name)
    medians = {m: [] for m in MODES}
    totals = {m: [0.0, 0, 0.0] for m in MODES}
    for r in range(chains):
        for m in MODES:
            res = run_chains(config, 1, trials, seed=seed, mode=m, uniform=None if m == "oracle" else WRONG, first=r)
            medians[m].append(float(res.median_decision[0]))
            totals[m][0] += float(res.decision_seconds[0])
            totals[m][1] += int(res.decisions[0])
            totals[m][2] += float(res.planner_seconds[0])
    med = {m: float(np.median(medians[m])) for m in MODES}
    # the mean without the planner's time: its cache misses fall on whichever mode meets a state first
    mean = {m: (totals[m][0] - totals[m][2]) / max(totals[m][1], 1) for m in MODES}
    return {"name": name, "median": med, "mean": mean, "decisions": {m: totals[m][1] for m in MODES}}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--names", nargs="*", default=["sf3/p*", "af3/p*"])
    ap.add_argument("--chains", type=int, default=3)
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    names = expand_names(args.names)
    load0, t0 = os.getloadavg()[0], time.perf_counter()
    print(f"{len(names)} configurations, {args.chains} chains x {args.trials} trials per mode, seed {args.seed};"
          f" modes interleaved per chain; load average {load0:.2f}")
    print(f"{'configuration':<14} {'median µs learn / fixed / oracle':>34} {'ratios':>13}"
          f" {'mean µs without planner':>32} {'ratios':>13}")
    rows = []
    for name in names:
        r = measure(name, args.chains, args.trials, args.seed)
        md, mn = r["median"], r["mean"]
        r["median_ratios"] = (md["mean"] / md["fixed"], md["mean"] / md["oracle"])
        r["mean_ratios"] = (mn["mean"] / mn["fixed"], mn["mean"] / mn["oracle"])
        rows.append(r)
        print(f"{name:<14} {1e6 * md['mean']:>10.1f} / {1e6 * md['fixed']:>5.1f} / {1e6 * md['oracle']:>5.1f}"
              f"      {r['median_ratios'][0]:.2f}, {r['median_ratios'][1]:.2f}"
              f" {1e6 * mn['mean']:>12.1f} / {1e6 * mn['fixed']:>5.1f} / {1e6 * mn['oracle']:>5.1f}"
              f"    {r['mean_ratios'][0]:.2f}, {r['mean_ratios'][1]:.2f}", flush=True)
    worst = [max(r["median_ratios"]) for r in rows]
    print(f"median ratio of median decisions, learn/fixed {np.median([r['median_ratios'][0] for r in rows]):.2f},"
          f" learn/oracle {np.median([r['median_ratios'][1] for r in rows]):.2f};"
          f" within 2x of both: {sum(w <= 2.0 for w in worst)} of {len(rows)} (largest {max(worst):.2f})")
    print("median ratio of mean decisions (planner excluded),"
          f" learn/fixed {np.median([r['mean_ratios'][0] for r in rows]):.2f},"
          f" learn/oracle {np.median([r['mean_ratios'][1] for r in rows]):.2f};"
          f" within 2x of both: {sum(max(r['mean_ratios']) <= 2.0 for r in rows)} of {len(rows)}")
    print(f"{time.perf_counter() - t0:.0f} s; load average {load0:.2f} -> {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
