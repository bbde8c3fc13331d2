"""The adapter of LPG-td, run from the binary that up-lpg ships.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import re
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


def lpg_binary() -> str | None:
    """Path of the LPG-td binary shipped by up-lpg, or None when up-lpg is not installed."""
    spec = importlib.util.find_spec("up_lpg")
    if spec is None or not spec.submodule_search_locations:
        return None
    for loc in spec.submodule_search_locations:
        p = Path(loc) / ("winlpg.exe" if os.name == "nt" else "lpg")
        if p.is_file():
            return str(p)
    return None


#: Reruns of LPG with another seed after an invalid plan or a failed run (``LPGPlanner(seed_retries=...)``).
#: LPG-td's local search binds one robot to both robot parameters of the delivery domain's
#: ``wait_load_at_machine`` on some seeds, a plan the validator refuses; another seed usually plans it.
LPG_SEED_RETRIES = 3

#: What LPG-td 1.4 writes in its plan file (after the ``;`` header) when it finds no plan.
_LPG_NO_SOLUTION = re.compile(r"^\s*no solution\s*$", re.IGNORECASE | re.MULTILINE)


class LPGPlanner(Planner):
    """LPG-td, run from the binary that up-lpg ships.

    up-lpg 0.1.3's own reader rejects the plans of the binary it bundles (LPG-td
    1.4 prints ``[1.0000])``, a stray parenthesis), so this class runs the
    binary itself and reads the plan file with :func:`parse_plan_text`.

    LPG-td ends in three ways without a plan, each "no plan" with its reason in
    :attr:`Planner.last_failure`: a plan file reading ``no solution``; no plan
    file, having printed that the goals cannot be reached; and death on a
    signal (a segmentation fault on some unsolvable problems, e.g. a replan from
    a state where an abandoned move left a robot nowhere).  An exit with a
    positive status and no plan is a failure (:class:`PlannerError`).

    LPG is a local-search planner: some seeds give an invalid plan (one robot
    bound to both robot parameters of the delivery domain's
    ``wait_load_at_machine``) or a failed run.  :meth:`Planner.plan` then reruns
    it with seed ``seed + k`` for the ``k``-th rerun, at most ``seed_retries``
    times, each counted in :attr:`Planner.retries`.  A rerun's domain is
    stricter (:meth:`~olisipo_pgm.planning.state.ReplanTemplate.domain`): it
    leaves out the instances that break their own over-all condition
    (:func:`~olisipo_pgm.planning.state.self_contradictory_bindings`, written
    as ``(at start (not (= ?r ?h)))``) and requires every over-all condition
    at the start too.  LPG-td's temporal semantics admits plans that break
    those, PDDL 2.1's and our validator's do not.  The seeds are fixed, so a
    call's answer depends only on the state and a plan cache stays exact.

    Parameters
    ----------
    seed : int
        LPG's random seed for the first run: a fixed seed makes runs repeatable.
    seed_retries : int
        Reruns after an invalid plan or a failed run (default :data:`LPG_SEED_RETRIES`; 0: none).
    timeout : float, optional
        CPU time limit passed to LPG (``-cputime``), and a wall-clock limit on the process.
    memory_mib : float, optional
        Address-space limit of the LPG process in MiB (default :data:`DEFAULT_PLANNER_MEMORY`;
        None: none); running out of it is "no plan".
    """

    name = "lpg"

    def __init__(self, seed: int = 1, timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY, seed_retries: int = LPG_SEED_RETRIES):
        super().__init__(timeout, memory_mib)
        if isinstance(seed_retries, bool) or not isinstance(seed_retries, int) or seed_retries < 0:
            raise PlannerError(f"planner lpg: expected a number of seed retries >= 0, found {seed_retries!r}")
        self.seed = seed
        self.seed_retries = seed_retries

    def __repr__(self) -> str:
        return "LPGPlanner()"

    def _plan(self, request: PlanRequest) -> TimedPlan | NoPlan:
        binary = lpg_binary()
        if binary is None:
            raise PlannerError("planner lpg is not installed: pip install 'olisipo_pgm[lpg]' (up-lpg)")
        problem = request.problem
        # a rerun gets a stricter domain, whose plans LPG-td's temporal semantics gets right more often
        # (ReplanTemplate.domain); the first run gets the files unchanged, so its plans are those of before
        with _pddl_files(request, rerun=request.attempt > 0) as (dom, prob, rename), \
                tempfile.TemporaryDirectory(prefix="olisipo-lpg-") as tmp:
            cmd = [binary, "-o", dom, "-f", prob, "-n", "1", "-out", "plan", "-seed", str(self.seed + request.attempt)]
            if self.timeout is not None:
                cmd += ["-cputime", str(int(max(1, self.timeout)))]
            try:
                run = run_in_group(cmd, cwd=tmp, timeout=None if self.timeout is None else self.timeout + 5,
                                   output_limit=int(DEFAULT_PLANNER_OUTPUT_LIMIT * (1 << 20)),
                                   preexec=_memory_preexec(self.memory_mib))
            except OSError as exc:
                raise PlannerError(f"planner lpg cannot run: {exc.strerror}") from None
            if run.timed_out:
                return NoPlan(f"planner lpg: timed out after {self.timeout:g} s")
            if run.over_limit:
                return NoPlan(_output_reason("planner lpg", DEFAULT_PLANNER_OUTPUT_LIMIT))
            proc = subprocess.CompletedProcess(cmd, run.returncode, run.stdout, run.stderr)
            out = os.path.join(tmp, "plan")
            text = Path(out).read_text(errors="replace") if os.path.isfile(out) else None
        if text is not None and _LPG_NO_SOLUTION.search(text):
            return NoPlan("planner lpg: no solution")
        if text is None:
            if self.memory_mib is not None and _OUT_OF_MEMORY.search(proc.stdout + proc.stderr):
                return NoPlan(_memory_reason("planner lpg", self.memory_mib))
            if proc.returncode < 0:
                return NoPlan(f"planner lpg died on {_signal_name(proc.returncode)} without a plan"
                              f" (last output: {_tail(proc)})")
            if proc.returncode > 0 and "no solution" not in proc.stdout.lower() \
                    and "can not be reached" not in proc.stdout.lower():
                exc = PlannerError(f"planner lpg failed on {problem.problem_path} (status"
                                   f" {proc.returncode}): {_tail(proc)}")
                exc.retryable = True   # a crash of this seed's search: another seed may plan
                raise exc
            return NoPlan(f"planner lpg: no solution ({_tail(proc)})")
        return parse_plan_text(text, problem, "lpg", rename)
