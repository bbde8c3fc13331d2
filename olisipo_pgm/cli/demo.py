"""``olisipo demo``: the paper's comparison in about a minute.

Runs Olisipo and ROSPlan's Esterel dispatcher in the perturbed world on four
bundled configurations of the paper (SF3 p1 and p6, AF3 p1 and p5), prints
Table 1 for them, the side-by-side with the paper's own trials, and where it
wrote the figures.  The results directory is overwritten on every run; use
``olisipo experiment`` for runs you want to keep or resume.
"""

from __future__ import annotations

import argparse
import os

from .common import plain_text
from .experiment import add_run_args, execute

ORDER = 5

#: The configurations of the demo: two of each domain, an easy and a hard one.
DEMO_NAMES = ("sf3/p1", "sf3/p6", "af3/p1", "af3/p5")


def register(sub) -> None:
    p = sub.add_parser("demo", help="compare Olisipo with Esterel on four of the paper's problems (~1 min)",
                       description=plain_text(__doc__), formatter_class=argparse.RawDescriptionHelpFormatter)
    add_run_args(p, 500, "olisipo-demo", "parallel worker processes (default: up to 2)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..experiment import bundled_config

    if args.workers is None:
        args.workers = min(2, os.cpu_count() or 1)
    configs = [bundled_config(n) for n in DEMO_NAMES]
    return execute(args, configs, resume=False, overwrite=True, title="demo")
