"""The adapter of an external planner command such as ``popf {domain} {problem}``.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import tempfile
from pathlib import Path

from ..errors import PlannerError
from ..supervision import run_in_group
from .base import DEFAULT_PLANNER_MEMORY, DEFAULT_PLANNER_OUTPUT_LIMIT, NoPlan, Planner, PlanRequest
from .plans import TimedPlan
from .sandbox import (_OUT_OF_MEMORY, _memory_preexec, _memory_reason, _output_reason, _pddl_files, _signal_name,
                      _tail)
from .text import parse_plan_text


class CommandPlanner(Planner):
    """An external planner command such as ``"popf {domain} {problem}"``.

    The template's ``{domain}`` and ``{problem}`` are replaced by (quoted)
    absolute file paths, since the command runs in a temporary directory;
    with a ``{plan}`` field the planner is expected to write its plan to that
    file, otherwise its standard output is read, keeping the last block of
    plan lines.  Replanning writes the re-initialised problem with
    unified-planning's PDDL writer.

    Parameters
    ----------
    template : str
    timeout : float, optional
        Wall-clock limit; a planner that runs out of time found no plan.
    memory_mib : float, optional
        Address-space limit of the command's processes in MiB (``RLIMIT_AS``, inherited by
        what the shell starts; default :data:`DEFAULT_PLANNER_MEMORY`; None: none).  A
        command that runs out of it (it prints ``MemoryError``, ``bad_alloc``, ``out of
        memory``...) found no plan.
    output_limit_mib : float, optional
        What is read of its output (stdout and stderr together), in MiB (default
        :data:`DEFAULT_PLANNER_OUTPUT_LIMIT`); past it the call found no plan.

    The command runs in a process group of its own, killed as a group at the
    timeout, past the output limit, at an interrupt and at the end of the call,
    and by a guard process if this one dies (:func:`olisipo_pgm.supervision.run_in_group`).
    """

    def __init__(self, template: str, timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY,
                 output_limit_mib: float = DEFAULT_PLANNER_OUTPUT_LIMIT):
        for key in ("{domain}", "{problem}"):
            if key not in template:
                raise PlannerError(f"planner command {template!r}: expected a {key} field, e.g."
                                   " 'popf {domain} {problem}'")
        try:
            template.format(domain="d", problem="p", plan="o")
        except (KeyError, IndexError, ValueError) as exc:
            raise PlannerError(f"planner command {template!r}: bad template ({exc}); the fields are"
                               " {domain}, {problem} and {plan}") from None
        super().__init__(timeout, memory_mib)
        self.template = template
        self.name = template
        self.output_limit_mib = output_limit_mib

    def _plan(self, request: PlanRequest) -> TimedPlan | NoPlan:
        problem = request.problem
        with _pddl_files(request) as (dom, prob, rename), \
                tempfile.TemporaryDirectory(prefix="olisipo-cmd-") as tmp:
            plan_path = os.path.join(tmp, "plan.txt")
            cmd = self.template.format(domain=shlex.quote(dom), problem=shlex.quote(prob),
                                       plan=shlex.quote(plan_path))
            run = run_in_group(cmd, shell=True, cwd=tmp, timeout=self.timeout,
                               output_limit=int(self.output_limit_mib * (1 << 20)),
                               preexec=_memory_preexec(self.memory_mib))
            if run.timed_out:
                return NoPlan(f"planner command {self.template!r}: timed out after {self.timeout:g} s")
            if run.over_limit:
                return NoPlan(_output_reason(f"planner command {self.template!r}", self.output_limit_mib))
            proc = subprocess.CompletedProcess(cmd, run.returncode, run.stdout, run.stderr)
            if "{plan}" in self.template:
                if not os.path.isfile(plan_path):
                    return self._no_plan(proc)
                text = Path(plan_path).read_text(errors="replace")
                plan = parse_plan_text(text, problem, self.template, rename)
            else:
                plan = parse_plan_text(proc.stdout, problem, self.template, rename, lenient=True)
        if not plan.steps and not problem.goal_holds(request.init):
            return self._no_plan(proc)
        return plan

    def _no_plan(self, proc: subprocess.CompletedProcess) -> NoPlan:
        if self.memory_mib is not None and proc.returncode != 0 and _OUT_OF_MEMORY.search(
                (proc.stdout or "") + (proc.stderr or "")):
            return NoPlan(_memory_reason(f"planner command {self.template!r}", self.memory_mib))
        if proc.returncode < 0:
            return NoPlan(f"planner command {self.template!r} died on {_signal_name(proc.returncode)}"
                          f" without a plan (last output: {_tail(proc)})")
        if proc.returncode != 0:
            raise PlannerError(f"planner command {self.template!r} failed with status {proc.returncode}:"
                               f" {_tail(proc)}")
        return NoPlan(f"planner command {self.template!r} printed no plan (last output: {_tail(proc)})")
