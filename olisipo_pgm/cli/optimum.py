"""``olisipo optimum``: the ceiling of docs/MODEL.md section 7, the best success probability of any executor.

Exact value iteration of the world (:mod:`olisipo_pgm.optimal`) from the
layer-0 belief: ``p_optimal`` (never giving up) and ``p_optimal_give_up``
(failing, as every executor here does, where no deterministic plan reaches
the goal), with ``--horizon`` happenings (default 200, failed ones included),
the values at shorter horizons, the number of states, the time, and the
policy's first decisions from the most likely initial state, every happening
assumed to take all its effects.
"""

from __future__ import annotations

import argparse
import math

from ..dispatch import DEFAULT_MAX_HAPPENINGS
from ..errors import InputError
from .common import (WorkProgress, add_json_arg, add_model_arg, add_problem_args, add_quiet_arg, emit_json,
                     load_model_from_args, load_problem_from_args, number, plain_text, progress_wanted)

ORDER = 45


def register(sub) -> None:
    p = sub.add_parser("optimum", help="the ceiling: the optimal policy's success probability (exact)",
                       description=plain_text(__doc__), formatter_class=argparse.RawDescriptionHelpFormatter)
    add_problem_args(p)
    add_model_arg(p)
    p.add_argument("--horizon", type=number(int, 0, what="the number of happenings"),
                   default=DEFAULT_MAX_HAPPENINGS, metavar="H",
                   help=f"happenings that may be dispatched, failed ones included (default {DEFAULT_MAX_HAPPENINGS})")
    add_json_arg(p)
    add_quiet_arg(p)
    p.set_defaults(func=run)


class IterationStatus:
    """What the value iteration has done, for the progress bar (:class:`WorkProgress`).

    :meth:`step` is ``solve_optimum``'s ``progress``: it records the step and,
    at most every ``every`` seconds, the initial values (computed in the
    iteration's own thread, where they are valid); :meth:`__call__` is the
    bar's ``status``.
    """

    def __init__(self, every: float = 0.5):
        import time

        self.k, self.steps, self.values = 0, None, None
        self.every, self._clock, self._last = every, time.monotonic, -math.inf

    def step(self, k: int, steps: int, values) -> None:
        self.k, self.steps = k, steps
        now = self._clock()
        if now - self._last >= self.every:
            self._last = now
            self.values = values()

    def __call__(self):
        if self.steps is None:
            return 0, None, "building the tables of the world's states"
        text = f"horizon {self.k} of {self.steps}"
        if self.values is not None:
            text += (f", p_optimal_give_up >= {self.values[0]:.6f}, p_optimal >= {self.values[-1]:.6f}"
                     if len(self.values) > 1 else f", value >= {self.values[0]:.6f}")
        return self.k, self.steps, text


def run(args: argparse.Namespace) -> int:
    from ..optimal import nominal_decisions, solve_optimum

    if args.horizon < 0:
        raise InputError(f"--horizon: expected a non-negative number of happenings, found {args.horizon}")
    spec, problem = load_problem_from_args(args)
    model = load_model_from_args(args, spec, problem)
    if progress_wanted(args.quiet):   # the bar's values are the ones at the horizons reached so far
        status = IterationStatus()
        with WorkProgress(f"optimum {spec.name}", status, unit="step", delay=0.25):
            r = solve_optimum(problem, model, horizon=args.horizon, progress=status.step)
    else:
        r = solve_optimum(problem, model, horizon=args.horizon)
    steps, end = nominal_decisions(problem, r.policy)
    out = {"problem": spec.name, **{k: v for k, v in r.to_json().items() if k != "problem"},
           "first_decisions": [{"happening": str(s.happening), "steps_left": s.steps_left,
                                "succeeded": s.succeeded} for s in steps],
           "first_decisions_end": end, "policy_bytes": r.policy.nbytes,
           "fixpoint": r.fixpoint, "iterations": r.iterations,
           "lower_bounds": r.fixpoint is None and r.iterations is not None and r.iterations < r.horizon}
    if args.json:
        emit_json(out)
        return 0
    print(f"{spec.name}: {r.states:,} states ({r.configurations:,} configurations × {r.fact_vectors:,} fact"
          f" vectors, consistent ones), horizon {r.horizon}, {r.seconds:.2f} s")
    print(f"p_optimal_give_up {r.p_optimal_give_up:.6f}   (failing in dead ends, as every executor here)")
    print(f"p_optimal {r.p_optimal:.6f}   (never giving up)")
    if r.fixpoint is not None and r.fixpoint < r.horizon:
        print(f"the values reach their fixpoint at horizon {r.fixpoint}: every longer horizon has the same"
              f" values, so the iteration stopped there")
    elif r.iterations is not None and r.iterations < r.horizon:
        print(f"stopped after {r.iterations:,} happenings (the limit of the iteration) without reaching the"
              f" values' fixpoint: the values are lower bounds of horizon {r.horizon}'s")
    print("by horizon:  " + "  ".join(f"{k}: {v.p_optimal_give_up:.4f} / {v.p_optimal:.4f}"
                                      for k, v in r.by_horizon.items()) + "   (give up / never)")
    print("first decisions from the most likely initial state, every effect taking place:")
    for s in steps:
        print(f"  {s.steps_left:4d} left: {s.happening}" + ("" if s.succeeded else "   (fails: conditions false)"))
    print(f"  -> {end}")
    return 0
