"""``olisipo fit``: the probability model from execution traces (olisipo_pgm.fit)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from ..errors import InputError
from .common import emit_json, load_problem_from_args

ORDER = 75


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "fit", help="estimate the probability model from execution traces",
        description="Estimate success(a), effect(a, f), appear(f), disappear(f) and the layer-0 belief from"
                    " execution traces (JSON Lines, one line per happening: trial, step, happening,"
                    " succeeded, before, after; see olisipo_pgm.fit), by maximum likelihood with a Wilson 95%"
                    " interval, or with --prior the Beta posterior mean and its 95% credible interval, and"
                    " write them as a probability YAML file. Parameters the traces do not inform are listed"
                    " and left at the defaults of docs/MODEL.md.")
    p.add_argument("traces", metavar="TRIALS.jsonl|TRACE_DIR",
                   help="a trace file, or a directory whose *.jsonl files are read")
    p.add_argument("--domain", metavar="DOMAIN|NAME", required=True,
                   help="the domain file, or a bundled name such as sf3")
    p.add_argument("--problem", metavar="PROBLEM", help="the problem file (with a domain file)")
    p.add_argument("--prior", metavar="A,B", help="a Beta(A, B) prior on every parameter, e.g. 1,1")
    p.add_argument("--share", choices=("ground", "schema"), default="ground",
                   help="one parameter per ground action and fact (default), or one per action schema,"
                        " schema and predicate, and predicate (the layer-0 belief stays per fact)")
    p.add_argument("--out", metavar="FILE", required=True, help="the probability YAML file to write")
    p.add_argument("--json", action="store_true", help="print every parameter as JSON")
    p.set_defaults(func=run)


def parse_prior(text: str | None) -> tuple[float, float] | None:
    if text is None:
        return None
    try:
        a, b = (float(x) for x in text.split(","))
    except ValueError:
        raise InputError(f"--prior: expected two positive numbers A,B such as 1,1, found {text!r}") from None
    if not (a > 0 and b > 0 and math.isfinite(a) and math.isfinite(b)):
        raise InputError(f"--prior: expected two positive numbers A,B such as 1,1, found {text!r}")
    return a, b


def run(args: argparse.Namespace) -> int:
    from ..fit import fit_model, read_traces

    prior = parse_prior(args.prior)
    args.pddl, args.pddl_problem = args.domain, args.problem
    spec, problem = load_problem_from_args(args)
    fit = fit_model(problem, read_traces(args.traces, problem), prior, args.share)
    out = Path(args.out)
    from ..files import write_atomic

    write_atomic(out, fit.to_yaml(), "the fitted model")
    if args.json:
        emit_json({**fit.to_json(), "out": str(out)})
        return 0
    how = ("maximum likelihood, Wilson 95% intervals" if prior is None
           else f"Beta{prior} posterior, 95% credible intervals")
    print(f"{fit.trials} trials, {fit.lines} happenings of {spec.name}: {how}")
    print(f"{'parameter':<10} {'of':<52} {'k/n':>11} {'estimate':>9} {'95% interval':>19}")
    for p in fit.parameters:
        if p.informed:
            print(f"{p.kind:<10} {p.key:<52} {f'{p.k}/{p.n}':>11} {p.estimate:>9.4f}"
                  f"   [{p.low:.4f}, {p.high:.4f}]")
    if fit.uninformed:
        print(f"not informed by the traces ({len(fit.uninformed)}, left at docs/MODEL.md's defaults):")
        for p in fit.uninformed:
            print(f"  {p.kind} {p.key}")
    print(f"fitted model written to {out}")
    return 0
