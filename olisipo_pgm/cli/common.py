"""Arguments and loading shared by the subcommands.

Problems are given as ``DOMAIN PROBLEM`` paths or as one bundled name
(``sf3``, ``af3/p5``, ``delivery/w4_m3_g2``; see :mod:`olisipo_pgm.data`).  A
bundled name with a configuration (``sf3/p1``) also supplies ``--model``.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..data import Bundled, bundled, is_bundled
from ..errors import InputError

__all__ = ["ProblemSpec", "add_problem_args", "add_plan_args", "add_model_arg", "add_json_arg",
           "problem_spec", "load_problem_from_args", "load_model_from_args", "planner_from_args",
           "plan_from_args", "emit_json", "resolve_path"]


@dataclass(frozen=True, slots=True)
class ProblemSpec:
    """Where a problem comes from: two paths, plus what a bundled name implies."""

    domain: str
    problem: str
    model: str | None
    planner: str | None
    name: str


def add_problem_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("pddl", nargs="+", metavar="DOMAIN PROBLEM",
                   help="the domain and problem files, or one bundled name (sf3, af3/p5, delivery/w4_m3_g2)")


def add_plan_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("plan source (one of)")
    g = g.add_mutually_exclusive_group()
    g.add_argument("--planner", metavar="NAME",
                   help="a unified-planning temporal engine: tamer (default), aries, lpg")
    g.add_argument("--plan", metavar="FILE", help="a plan file in the POPF/OPTIC/LPG format")
    g.add_argument("--planner-cmd", metavar="CMD",
                   help='an external planner command, e.g. "popf {domain} {problem}"')


def add_model_arg(p: argparse.ArgumentParser, required: bool = True) -> None:
    p.add_argument("--model", metavar="FILE",
                   help="a probability file (YAML or the original text format) or a bundled name such as"
                        " sf3/p1" + ("" if required else " (default: deterministic)"))


def add_json_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


def problem_spec(args: argparse.Namespace) -> ProblemSpec:
    """Resolve ``args.pddl`` (two paths or one bundled name)."""
    items = list(args.pddl)
    if len(items) == 1:
        if not is_bundled(items[0]):
            raise InputError(f"expected DOMAIN PROBLEM or a bundled name (sf3, af3/p5,"
                             f" delivery/w4_m3_g2, skip_door/r1_w3), found {items[0]!r}", items[0])
        b: Bundled = bundled(items[0])
        return ProblemSpec(str(b.domain), str(b.problem), None if b.model is None else str(b.model),
                           b.planner, b.name)
    if len(items) != 2:
        raise InputError(f"expected DOMAIN PROBLEM or one bundled name, found {len(items)} arguments")
    return ProblemSpec(items[0], items[1], None, None, Path(items[1]).stem)


def resolve_path(value: str) -> str:
    """A path, or the model file of a bundled name such as ``sf3/p1``."""
    if not Path(value).exists() and is_bundled(value):
        b = bundled(value)
        if b.model is None:
            raise InputError(f"bundled name {value!r} has no probability file; try {value}/p1", value)
        return str(b.model)
    return value


def load_problem_from_args(args: argparse.Namespace):
    from ..pddl import load_problem

    spec = problem_spec(args)
    return spec, load_problem(spec.domain, spec.problem)


def load_model_from_args(args: argparse.Namespace, spec: ProblemSpec, problem, required: bool = True):
    from ..model import ProbabilityModel, load_model

    path = getattr(args, "model", None)
    if path is None:
        path = spec.model
    if path is None:
        if required:
            raise InputError("expected --model FILE (a probability file) or a bundled name such as sf3/p1")
        return ProbabilityModel.default(problem)
    return load_model(resolve_path(path), problem)


def planner_from_args(args: argparse.Namespace, spec: ProblemSpec):
    """The planner the arguments ask for (an engine, a plan file or a command)."""
    from ..planning import make_planner

    return make_planner(name=getattr(args, "planner", None) or (None if getattr(args, "plan", None)
                                                                 or getattr(args, "planner_cmd", None)
                                                                 else spec.planner),
                        plan_file=getattr(args, "plan", None),
                        command=getattr(args, "planner_cmd", None))


def plan_from_args(args: argparse.Namespace, spec: ProblemSpec, problem):
    """Plan the problem from ``:init`` as the arguments ask, validated."""
    return planner_from_args(args, spec).plan(problem)


def emit_json(obj: Any) -> None:
    json.dump(obj, sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")
