"""``olisipo experiment``: the paper's experiment on bundled configurations or on your own files.

Runs ``--trials`` trials of every dispatcher on every problem in the perturbed
world, appends each finished chunk of trials to ``OUT/trials.jsonl`` (an
interrupt loses nothing; ``--resume`` continues), and writes Table 1
(``table.md``, ``table.csv``), ``summary.json``, Figures 4-6 (PNG) and, for the
paper's configurations, the side-by-side with the paper (``comparison.md``).

Examples::

    olisipo experiment sf3/p1 'af3/*' --trials 2000 --workers 2
    olisipo experiment --domain d.pddl --problem p.pddl --model probs.yaml --dispatchers olisipo,sequential
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
from pathlib import Path

from ..dispatch import DISPATCHERS
from ..errors import InputError
from .common import (DEFAULT_PGEN_BUDGET, DETERMINISTIC, HAPPENINGS, REPLANS, SECONDS, SEED, TRIALS, WORKERS,
                     TrialProgress, add_dispatcher_args, add_json_arg, add_pgen_budget_arg, add_plan_args,
                     add_quiet_arg, add_world_model_arg, check_scheduler, dispatcher_options_from_args, domain_names,
                     emit_json, import_plugins, plain_text, resolve_path, world_model_path)

ORDER = 60


def add_run_args(p: argparse.ArgumentParser, trials: int, out: str, workers_help: str) -> None:
    """Arguments shared by ``experiment`` and ``demo``."""
    p.add_argument("--dispatchers", default="olisipo,esterel", metavar="D1,D2",
                   help="comma-separated dispatchers among " + ", ".join(DISPATCHERS) + " (default olisipo,esterel)")
    p.add_argument("--trials", type=TRIALS, default=trials, metavar="N",
                   help=f"trials per dispatcher per problem (default {trials})")
    p.add_argument("--seed", type=SEED, default=0, metavar="S", help="master seed (default 0)")
    p.add_argument("--workers", type=WORKERS, default=None, metavar="W", help=workers_help)
    p.add_argument("--out", default=out, metavar="DIR", help=f"results directory (default {out})")
    p.add_argument("--max-replans", type=REPLANS, default=10, metavar="N", help="replan budget per trial (default 10)")
    p.add_argument("--max-happenings", type=HAPPENINGS, default=200, metavar="N",
                   help="happening budget per trial (default 200)")
    add_pgen_budget_arg(p)
    p.add_argument("--ceiling", action="store_true",
                   help="also compute each configuration's ceiling, the optimal policy's success"
                        " probability (as olisipo optimum; about 1 s for SF3, minutes for AF3), and print"
                        " every dispatcher's ratio to it")
    add_dispatcher_args(p)
    p.add_argument("--no-plots", action="store_true", help="do not draw Figures 4-6")
    add_json_arg(p)
    add_quiet_arg(p)


def register(sub) -> None:
    p = sub.add_parser("experiment", help="run the paper's experiment: dispatchers in the perturbed world",
                       description=plain_text(__doc__), formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("names", nargs="*", metavar="NAME",
                   help="bundled configurations or patterns: sf3/p1, 'af3/*', 'sf3/p[1-5]'")
    p.add_argument("--domain", metavar="FILE", help="a PDDL domain (with --problem and --model)")
    p.add_argument("--problem", metavar="FILE", help="a PDDL problem")
    p.add_argument("--model", metavar="FILE",
                   help="the probability model of --domain/--problem, required with them: a probability"
                        " file, a bundled configuration such as sf3/p1, or 'deterministic' (bundled names"
                        " supply their own)")
    add_plan_args(p)
    add_world_model_arg(p)
    p.add_argument("--misspecify", metavar="SIGMA[,SIGMA...]",
                   help="run each configuration believing models drawn around its own (docs/MODEL.md section"
                        " 10): every parameter's log-odds plus N(0, SIGMA^2), one configuration NAME~σ=SIGMA per"
                        " SIGMA (and draw); the world follows the configuration's model; the draws are written to"
                        " OUT/believed/. SIGMA 0 is the oracle")
    p.add_argument("--misspecify-draws", type=TRIALS, default=1, metavar="K",
                   help="with --misspecify: believed models drawn per SIGMA (default 1)")
    p.add_argument("--misspecify-seed", type=SEED, default=0, metavar="S",
                   help="with --misspecify: the seed of the draws (default 0)")
    add_run_args(p, 100, "olisipo-results", "parallel worker processes (default: every core)")
    p.add_argument("--backend", choices=["loky", "dask"], default="loky",
                   help="joblib backend: local processes (loky, default) or a Dask cluster")
    p.add_argument("--scheduler", metavar="ADDR", help="Dask scheduler address, e.g. tcp://host:8786")
    p.add_argument("--dask-timeout", metavar="SECONDS", type=SECONDS, default=DASK_TIMEOUT,
                   help="with --scheduler: seconds to wait for the scheduler to answer; one that does not"
                        f" is refused in one line (default {DASK_TIMEOUT:g})")
    p.add_argument("--resume", action="store_true", help="keep the trials already in OUT and run the rest")
    p.add_argument("--overwrite", action="store_true", help="discard the trials already in OUT")
    p.set_defaults(func=run)


def configs_from_args(args: argparse.Namespace) -> list:
    """The problem configurations asked for (bundled names and patterns, or files)."""
    from ..data import expand_names
    from ..experiment import bundled_config, file_config

    out = []
    planner = getattr(args, "planner", None)
    if args.names:
        names = expand_names(args.names)
        if getattr(args, "plan", None) or getattr(args, "planner_cmd", None):
            raise InputError("--plan and --planner-cmd go with --domain/--problem, not bundled names")
        out += [bundled_config(n, planner) for n in names]
    if args.domain or args.problem:
        if not (args.domain and args.problem):
            raise InputError("expected both --domain FILE and --problem FILE")
        for f in (args.domain, args.problem):
            if not Path(f).is_file():
                raise InputError("no such file", f)
        if args.model is None:
            raise InputError("expected --model FILE with --domain and --problem (a probability file, a bundled"
                             f" configuration such as sf3/p1, or --model {DETERMINISTIC})")
        model = None if args.model == DETERMINISTIC and not Path(args.model).exists() else resolve_path(args.model)
        if model is not None and not Path(model).is_file():
            raise InputError("no such file: expected a probability file", model)
        if planner is None and not (args.plan or args.planner_cmd):
            planner = _default_planner(args, args.domain, args.problem)
        out.append(file_config(args.domain, args.problem, model, planner=planner, plan_file=args.plan,
                               planner_cmd=args.planner_cmd))
    elif args.model:
        raise InputError("--model goes with --domain and --problem; a bundled name such as sf3/p1 has its own")
    timeout = getattr(args, "planner_timeout", None)
    if timeout is not None:
        out = [dataclasses.replace(c, planner_timeout=timeout) for c in out]
    memory = getattr(args, "planner_memory", None)
    if memory is not None:
        out = [dataclasses.replace(c, planner_memory=memory) for c in out]
    if not out:
        raise InputError("expected bundled names (sf3/p1, 'af3/*') or --domain FILE --problem FILE --model FILE")
    world = world_model_path(getattr(args, "world_model", None))
    if world is not None:
        out = [dataclasses.replace(c, world_model=world) for c in out]
    return out


def _default_planner(args: argparse.Namespace, domain: str, problem: str) -> str:
    """The planner of files given with no plan source: chosen on the problem's features, said on stderr.

    Where that planner finds no plan from ``:init``, the other installed planners are asked in
    turn (:func:`~olisipo_pgm.planning.plan_cache.fallback_first_plan`), under the run's planner
    limits; the first that plans it is used for every trial.  The reason is kept in
    ``args.planner_choice`` for the report's settings.
    """
    from ..pddl import load_problem
    from ..planning.plan_cache import cached_default_planner
    from .common import first_plan_or_fallback, planner_named

    ground = load_problem(domain, problem)
    name, because = cached_default_planner(ground)   # kept: it needs unified-planning
    _, used, why = first_plan_or_fallback(args, planner_named(args, name), ground)
    if why is not None:
        name, because = used.name, why
    used.close()   # the trials' workers make their own
    if because is not None:
        print(f"olisipo: planner {name}: {because} (name one with --planner)", file=sys.stderr)
        args.planner_choice = {"planner": name, "because": because}
    return name


def parse_dispatchers(text: str) -> list[str]:

    ds = [d.strip().lower() for d in text.split(",") if d.strip()]
    bad = [d for d in ds if d not in DISPATCHERS]
    if bad or not ds:
        raise InputError(f"--dispatchers: expected names among {', '.join(DISPATCHERS)}, found {text!r}")
    return list(dict.fromkeys(ds))


#: Default ``--dask-timeout``: seconds to wait for a Dask scheduler's connection.
DASK_TIMEOUT = 10.0


def execute(args: argparse.Namespace, configs, resume: bool, overwrite: bool, backend: str = "loky",
            scheduler: str | None = None, title: str = "experiment") -> int:
    """Run, report and print; shared by ``experiment`` and ``demo``."""
    from ..experiment import results_lock

    if args.trials < 1:
        raise InputError(f"--trials: expected a positive number, found {args.trials}")
    import_plugins(getattr(args, "plugin", None) or ())
    dispatchers = parse_dispatchers(args.dispatchers)
    budget = getattr(args, "pgen_budget", None) or DEFAULT_PGEN_BUDGET
    options = dispatcher_options_from_args(args)
    workers = args.workers if args.workers is not None else (os.cpu_count() or 1)
    if workers < 1:
        raise InputError(f"--workers: expected a positive number, found {workers}")
    out = Path(args.out)
    with results_lock(out):   # the run and its report, so that no other run mixes into the folder
        bar = TrialProgress(len(configs) * len(dispatchers) * args.trials, title, getattr(args, "quiet", False))
        return _run_and_report(args, configs, dispatchers, budget, options, workers, out, bar, bar.update,
                               resume, overwrite, backend, scheduler)


def _run_and_report(args, configs, dispatchers, budget, options, workers, out, bar, progress, resume,
                    overwrite, backend, scheduler) -> int:
    """Run the experiment and write its report (the results folder locked by the caller)."""
    from ..experiment import run_experiment
    from ..report import write_report

    try:
        result = run_experiment(configs, dispatchers, trials=args.trials, seed=args.seed, workers=workers,
                                backend=backend, scheduler=scheduler, out=out, resume=resume,
                                overwrite=overwrite, max_replans=args.max_replans,
                                max_happenings=args.max_happenings, progress=progress, on_outcomes=bar.outcomes,
                                ceiling=getattr(args, "ceiling", False),
                                dispatcher_options=options,
                                oracles=False if getattr(args, "misspecified", None) else None,
                                dask_timeout=getattr(args, "dask_timeout", DASK_TIMEOUT))
    except KeyboardInterrupt:
        bar.close()
        from ..experiment import read_outcomes

        kept = len(read_outcomes(out / "trials.jsonl"))
        print(f"interrupted: {kept} trial outcomes kept in {out / 'trials.jsonl'};"
              " run the same command with --resume to continue", file=sys.stderr)
        return 130
    finally:
        bar.close()
    extra = {"settings": {"trials": args.trials, "seed": args.seed, "dispatchers": dispatchers,
                          "max_replans": args.max_replans, "max_happenings": args.max_happenings,
                          "pgen_budget": budget.to_json(), "dispatcher_options": options, "workers": workers,
                          "backend": backend,
                          "problems": [c.name for c in configs],
                          **({"models": {c.name: c.model for c in configs},
                              "world_models": {c.name: c.world_model for c in configs}}
                             if any(c.world_model is not None for c in configs) else {}),
                          "planners": {c.name: c.planner or c.plan_file or c.planner_cmd for c in configs},
                          **({"misspecify": args.misspecified} if getattr(args, "misspecified", None) else {}),
                          **({"planner_choice": args.planner_choice}
                             if getattr(args, "planner_choice", None) else {})},
             "run": {"trials_run": result.ran, "seconds": round(result.seconds, 3),
                     "timing": result.timing.to_json(),
                     "planner_cache": "plans cached per observed state in each worker process"
                                      " (the planners are deterministic)"}}
    rep = write_report(result, out, plots=not args.no_plots, extra=extra, domains=domain_names(configs))
    if args.json:
        emit_json({**result.to_json(), "results": str(result.results_file),
                   "files": {k: str(v) for k, v in rep.items() if k in ("table_md", "table_csv", "summary",
                                                                        "comparison")},
                   "figures": [str(p) for p in rep["figures"]], "seconds": round(result.seconds, 3)})
        return 0
    # a narrow table for the terminal; the wide one (intervals, ceiling, means) is in table.md (issue 19)
    import shutil

    from ..report import table_text

    print(table_text(result.summaries, shutil.get_terminal_size((100, 24)).columns))
    print(f"(success k/n = rate [95% Wilson]; improvement: the paper's interval; the full table with the"
          f" means is {rep['table_md']})\n")
    if rep["comparison_text"]:
        print("Side by side with the paper (its raw trials, bundled):\n")
        print(rep["comparison_text"])
    print(f"{result.ran} trials run in {result.seconds:.1f} s with {workers} worker(s)"
          f" ({len(result.outcomes) - result.ran} already in the file); planner plans are cached per"
          " observed state (the planner is deterministic).")
    print(f"trial outcomes: {result.results_file}")
    print(f"table: {rep['table_md']} and {rep['table_csv']}; summary: {rep['summary']}"
          + (f"; comparison: {rep['comparison']}" if "comparison" in rep else ""))
    if rep["figures"]:
        print(f"figures ({len(rep['figures'])}): " + ", ".join(str(p) for p in rep["figures"]))
    return 0


def run(args: argparse.Namespace) -> int:
    if args.resume and args.overwrite:
        raise InputError("--resume and --overwrite exclude each other")
    if args.scheduler and args.backend != "dask":
        raise InputError("--scheduler goes with --backend dask")
    if args.scheduler:
        check_scheduler(args.scheduler, args.dask_timeout)
    configs = configs_from_args(args)
    if args.misspecify is not None:
        from ..misspecify import misspecified_configs, parse_sigmas

        if args.world_model is not None:
            raise InputError("--misspecify draws the beliefs around each configuration's own model, which the"
                             " world follows: it does not go with --world-model")
        sigmas = parse_sigmas(args.misspecify)
        drawn = misspecified_configs(configs, sigmas, args.misspecify_draws, args.misspecify_seed,
                                     Path(args.out) / "believed")
        configs = [c for c, _, _ in drawn]
        args.misspecified = {"sigmas": list(sigmas), "draws": args.misspecify_draws, "seed": args.misspecify_seed,
                             "configurations": {c.name: {"sigma": s, "draw": j, "believed": c.model,
                                                         "world": c.world_model} for c, s, j in drawn}}
    return execute(args, configs, args.resume, args.overwrite, args.backend, args.scheduler)
