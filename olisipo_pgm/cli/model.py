"""``olisipo model``: random probability files for a problem, a starting point for one's own domain.

The files are drawn as the bundled IPC ones were (:func:`olisipo_pgm.generator.write_models`): every
action's success, every effect's, and every fact's appear and disappear per layer, uniform within the
paper's ranges.  By default only the facts some action changes drift: a static fact (a road, a
type-like predicate) that vanished would leave most trials in a state no plan leaves.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .common import SEED, add_json_arg, add_problem_args, emit_json, load_problem_from_args, number

ORDER = 78

#: ``--configs``: how many files; capped like every number a user gives.
CONFIGS = number(int, 1, 10_000, what="the number of probability files")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "model", help="write random probability files for a problem (a start for your own domain)",
        description="Write random probability files p1.yaml ... pK.yaml for a problem into a folder, drawn"
                    " as the bundled IPC ones were: each action's success in [0.6, 0.9], each effect's in"
                    " [0.7, 0.95], each fact's appear in [0, 0.03] and disappear in [0, 0.08] per layer"
                    " (olisipo_pgm.generator.write_models). File pK depends only on the seed and K."
                    " Replace them with your robot's figures, or fit them from its traces (olisipo fit).")
    add_problem_args(p)
    p.add_argument("--out", metavar="DIR", required=True, help="the folder to write into (created if missing)")
    p.add_argument("--configs", metavar="K", type=CONFIGS, default=1, help="how many files (default 1)")
    p.add_argument("--seed", metavar="S", type=SEED, default=0, help="the seed of the draws (default 0)")
    p.add_argument("--format", choices=("yaml", "text"), default="yaml",
                   help="YAML (default) or the original Olisipo text format")
    p.add_argument("--perturb-static", action="store_true",
                   help="let static facts drift too (facts no action changes; off by default, because on"
                        " most IPC domains nearly every trial then meets a state no plan leaves)")
    add_json_arg(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..generator import write_models

    spec, problem = load_problem_from_args(args)
    paths = write_models(Path(args.out), problem, configs=args.configs, seed=args.seed, fmt=args.format,
                         change_static=args.perturb_static)
    if args.json:
        emit_json({"problem": spec.name, "files": [str(p) for p in paths], "seed": args.seed,
                   "perturb_static": args.perturb_static})
        return 0
    drift = "every fact mentioned drifts" if args.perturb_static else "the facts actions change drift"
    print(f"{len(paths)} probability file{'s' * (len(paths) != 1)} for {spec.name} (seed {args.seed}; {drift}):")
    for path in paths:
        print(f"  {path}")
    return 0
