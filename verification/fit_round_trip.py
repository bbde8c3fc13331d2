"""The fitted model's round trip through an experiment (issue 11, part 3).

For each bundled configuration (default sf3/p1 and af3/p1):

1. run closed-loop trials of every dispatcher in the world of the *true*
   model (the bundled probability file), keeping the world's traces, exactly
   what ``olisipo simulate --dispatcher D --traces FILE`` writes;
2. fit a model from those traces (``olisipo_pgm.fit.fit_model``, maximum
   likelihood, one parameter per ground action and fact; what the traces do
   not inform keeps docs/MODEL.md's defaults) and write it as a probability file;
3. run the experiment twice on a master seed the fitting did not use -- once
   with the true model, once with the fitted one (the world *and* the
   dispatchers use the file given, as in ``olisipo experiment --model``) -- and
   compare each dispatcher's success rate.  Both runs give their configuration
   the same name, so trial k of both draws from the same random stream (common
   random numbers): what differs between them is the model, not the luck of
   the draws.

A fitted model is good for what a user does with it when the experiment it
predicts has the success rates of the real one: the fitted run's rate must lie
inside the true run's 95 % Wilson interval (the paper's intervals).  The exit
status is 1 if any rate falls outside the 99.9 % interval.

Usage::

    python verification/fit_round_trip.py                       # 1000 fitting trials, 1000 per experiment
    python verification/fit_round_trip.py --fit-trials 300 --trials 300 sf3/p1
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from olisipo_pgm.data import bundled
from olisipo_pgm.experiment import (Z_PAPER, bundled_config, file_config, run_experiment, run_trial,
                                    trial_seed, wilson_interval)
from olisipo_pgm.fit import FittedModel, fit_model, trace_records
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import CachedPlanner, make_planner
from olisipo_pgm.dispatch import make_dispatcher

Z999 = 3.2905
DISPATCHERS = ("olisipo", "esterel")


@dataclass(frozen=True)
class Row:
    problem: str
    dispatcher: str
    true_k: int
    fitted_k: int
    n: int

    @property
    def true_interval(self) -> tuple[float, float]:
        return wilson_interval(self.true_k, self.n, Z_PAPER)

    @property
    def difference(self) -> float:
        """The fitted run's success rate minus the true run's."""
        return (self.fitted_k - self.true_k) / self.n

    def inside(self, z: float = Z_PAPER) -> bool:
        lo, hi = wilson_interval(self.true_k, self.n, z)
        return lo <= self.fitted_k / self.n <= hi


def fitting_traces(name: str, trials: int, seed: int, dispatchers=DISPATCHERS) -> list[dict]:
    """Closed-loop traces of every dispatcher in the true model's world (what ``simulate --traces`` writes)."""
    b = bundled(name)
    problem = load_problem(*b.pddl_paths())
    model = load_model(b.model, problem)
    planner = CachedPlanner(make_planner(b.planner).tolerant())
    records: list[dict] = []
    for d in dispatchers:
        for k in range(trials):
            worlds: list = []
            run_trial(problem, model, lambda: make_dispatcher(d, problem, model, planner),
                      trial_seed(seed, f"{name}/{d}", k), keep_trace=True, world_out=worlds)
            records += trace_records(worlds[0], f"{d}-{k}")
    return records


def round_trip(name: str, fit_trials: int = 1000, trials: int = 1000, seed: int = 2026,
               folder: str | Path | None = None, dispatchers=DISPATCHERS,
               prior: tuple[float, float] | None = None) -> tuple[FittedModel, list[Row]]:
    """Fit ``name``'s model from closed-loop traces; return the fit and the two experiments' rows.

    ``prior`` is passed to :func:`~olisipo_pgm.fit.fit_model` (a strong wrong
    prior makes a bad fit, the control that shows the comparison can fail).
    """
    b = bundled(name)
    problem = load_problem(*b.pddl_paths())
    fitted = fit_model(problem, fitting_traces(name, fit_trials, seed, dispatchers), prior=prior)
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(folder or tmp)
        base.mkdir(parents=True, exist_ok=True)
        path = base / f"{name.replace('/', '_')}_fitted.yaml"
        path.write_text(fitted.to_yaml())
        true_cfg = bundled_config(name)
        # the same name and master seed: the same trial seeds, so only the model differs
        fit_cfg = file_config(true_cfg.domain, true_cfg.problem, str(path), name=name,
                              planner=true_cfg.planner)
        runs = {}
        for label, cfg in (("true", true_cfg), ("fitted", fit_cfg)):
            r = run_experiment([cfg], dispatchers, trials=trials, seed=seed + 1, out=base / f"exp-{label}",
                               overwrite=True)
            runs[label] = {d: s.successes for p in r.summaries for d, s in p.dispatchers.items()}
    rows = [Row(name, d, runs["true"][d], runs["fitted"][d], trials) for d in dispatchers]
    return fitted, rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", default=["sf3/p1", "af3/p1"])
    ap.add_argument("--fit-trials", type=int, default=1000, help="trials per dispatcher to fit from")
    ap.add_argument("--trials", type=int, default=1000, help="trials per dispatcher per experiment")
    ap.add_argument("--seed", type=int, default=2026)
    args = ap.parse_args(argv)
    print(f"fit from {args.fit_trials} closed-loop trials per dispatcher (true model), then"
          f" {args.trials} trials per dispatcher with the true and with the fitted model")
    print(f"{'problem':<8} {'dispatcher':<10} {'true k/n':>10} {'95% interval':>17} {'fitted k/n':>11}"
          f" {'diff':>7}  inside 95%")
    bad = 0
    for name in args.names:
        t0 = time.perf_counter()
        fitted, rows = round_trip(name, args.fit_trials, args.trials, args.seed)
        for r in rows:
            lo, hi = r.true_interval
            print(f"{r.problem:<8} {r.dispatcher:<10} {r.true_k:>5}/{r.n:<4} [{lo:.4f}, {hi:.4f}]"
                  f" {r.fitted_k:>6}/{r.n:<4} {r.difference:>+7.4f}  {'yes' if r.inside() else 'NO'}")
            bad += not r.inside(Z999)
        informed = sum(p.informed for p in fitted.parameters)
        print(f"  {name}: {informed} parameters informed by {fitted.lines} happenings,"
              f" {len(fitted.uninformed)} not ({time.perf_counter() - t0:.0f} s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
