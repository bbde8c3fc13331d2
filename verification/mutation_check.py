"""Plant known bugs in a copy of the package, run the relevant tests on each, and report which survive.

Each *mutant* is one textual substitution in one module of a temporary copy
of the repository (``olisipo_pgm/``, ``tests/``, ``verification/`` and
``pyproject.toml``).  The tests named for it run against the copy
(``PYTHONPATH`` pointing there; the slow tier is left out, except for a
mutant planted for a test of the slow tier, which names that test and runs
it); the mutant is *killed* when they fail and *survives* when they pass.  A substitution whose
text is no longer in the code (a refactor moved it) is reported as
``not applicable`` rather than silently skipped; the unmutated copy is run
first and must pass, or no table is printed.

Usage::

    python verification/mutation_check.py              # every mutant
    python verification/mutation_check.py --only pbound,dedup

The exit status is 1 if a mutant survives or the unmutated copy fails.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Mutant:
    """One planted bug: replace the first ``old`` in ``module`` by ``new``; ``tests`` should catch it.

    ``slow``: the tests are of the slow tier (named by node id), run whatever their marks.
    """

    name: str
    what: str
    module: str
    old: str
    new: str
    tests: tuple[str, ...]
    slow: bool = False


MUTANTS = (
    Mutant("delete-effect", "a delete effect takes place with probability e instead of 1 - e (the model's"
           " arithmetic, which the world, the evaluator and the DBN read)",
           "olisipo_pgm/compiled.py",
           "return effect if positive else 1.0 - effect",
           "return effect if positive else effect",
           ("tests/test_world.py", "tests/test_compiled.py")),
    Mutant("end-success", "the success check of an end is skipped: ends always succeed (world)",
           "olisipo_pgm/world.py",
           "            ok = ok and a not in self._violated",
           "            ok = True",
           ("tests/test_world.py",)),
    # The slow tier's tests, made cheaper (issue 20), keep their power: the AF3 Monte Carlo against the
    # exact ceiling (horizon 40, 1000 trials) still catches the world's dynamics going wrong.
    Mutant("delete-effect-af3", "as delete-effect, caught by the AF3 Monte Carlo against the ceiling",
           "olisipo_pgm/compiled.py",
           "return effect if positive else 1.0 - effect",
           "return effect if positive else effect",
           ("tests/test_optimal.py::test_monte_carlo_af3_p1",), slow=True),
    Mutant("drift-swap-af3", "the world swaps appear and disappear in its spontaneous changes",
           "olisipo_pgm/world.py",
           "new = np.where(s, uf >= t.disappear, uf < t.appear)",
           "new = np.where(s, uf >= t.appear, uf < t.disappear)",
           ("tests/test_optimal.py::test_monte_carlo_af3_p1",), slow=True),
    Mutant("process-seed", "olisipo-plus's closed-loop values draw from a seed that depends on the process's history",
           "olisipo_pgm/plus.py",
           "closed[i] = value(i, self.rollouts, 0)",
           "closed[i] = value(i, self.rollouts, len(_CHOICES))",
           ("tests/test_plus.py::test_same_seed_same_outcomes_for_any_worker_count",)),
    Mutant("no-adopt", "a worker runs its task without registering the plug-ins sent with it",
           "olisipo_pgm/experiment.py",
           "    adopt(plugins)\n",
           "",
           ("tests/test_dispatch.py",)),
    Mutant("wilson-z2", "Wilson interval with z where z² belongs",
           "olisipo_pgm/statistics.py", "    z2 = z * z\n", "    z2 = z\n",
           ("tests/test_experiment.py",)),
    Mutant("wilson-z", "Wilson z = 1.96 instead of the paper's 1.9599",
           "olisipo_pgm/statistics.py", "Z_PAPER = 1.9599", "Z_PAPER = 1.96",
           ("tests/test_experiment.py", "tests/test_report.py", "tests/test_wilson_paper.py")),
    Mutant("improvement", "Table 1's improvement interval with its bounds swapped",
           "olisipo_pgm/statistics.py",
           "return (olisipo[0] - baseline[1], olisipo[1] - baseline[0])",
           "return (olisipo[0] - baseline[0], olisipo[1] - baseline[1])",
           ("tests/test_experiment.py",)),
    Mutant("pexec-first", "PExec takes the first compatible layer instead of the lattermost",
           "olisipo_pgm/executor.py",
           "for i in range(len(self._gamma), -1, -1):",
           "for i in range(0, len(self._gamma) + 1):",
           ("tests/test_executor.py",)),
    Mutant("pbound", "a budgeted search reports its best value so far as p_bound",
           "olisipo_pgm/search.py",
           "p_bound = best_p if optimal else max([best_p, *frontier])",
           "p_bound = best_p",
           ("tests/test_search_bounds.py",)),
    Mutant("drift", "an off-by-one in the evaluator's drift exponent (conditions of a happening)",
           "olisipo_pgm/evaluator.py",
           "            k = n - lf\n            if k > 0:   # advance to layer n",
           "            k = n - lf + 1\n            if k > 0:   # advance to layer n",
           ("tests/test_evaluator.py",)),
    Mutant("interference", "interference edges for a broken condition are dropped (plan graph)",
           "olisipo_pgm/partial_order.py",
           '                    _add(g, p, n, "interference", 0.0, INF, True, str(lit))',
           "                    pass",
           ("tests/test_partial_order.py",)),
    Mutant("dedup", "outcomes are not deduplicated on read",
           "olisipo_pgm/results.py",
           "        if first is None:\n            seen[key] = (n, o)",
           "        if True:\n            seen[key] = (n, o)",
           ("tests/test_results_folder.py",)),
    Mutant("shared-lock", "the results folder's lock is shared, not exclusive",
           "olisipo_pgm/results.py",
           "fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)",
           "fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)",
           ("tests/test_results_folder.py",)),
    Mutant("rewrite-in-place", "the rewrite --resume does first writes trials.jsonl in place",
           "olisipo_pgm/results.py",
           '            write_atomic(path, "".join(json.dumps(o.to_json()) + "\\n" for o in kept))',
           '            path.write_text("".join(json.dumps(o.to_json()) + "\\n" for o in kept))',
           ("tests/test_results_folder.py",)),
    Mutant("yaml-duplicates", "duplicate YAML keys are accepted (the last value wins)",
           "olisipo_pgm/model.py",
           "            if key in seen:\n                raise DuplicateKeyError",
           "            if False:\n                raise DuplicateKeyError",
           ("tests/test_cli_bad_input.py", "tests/test_model.py")),
    Mutant("nan-flags", "numeric flags accept nan and inf",
           "olisipo_pgm/cli/common.py",
           "        if kind is float and not math.isfinite(x):",
           "        if False:",
           ("tests/test_cli_bad_input.py",)),
    Mutant("stale-invariants", "the validator rechecks no over-all condition after a time point",
           "olisipo_pgm/planning/validation.py",
           "        for other in sorted(suspects):",
           "        for other in sorted(suspects & set()):",
           ("tests/test_planning.py",)),
    Mutant("contradictory-goal", "a goal with g and (not g) is handed to the planner",
           "olisipo_pgm/pddl/vocabulary.py",
           "            if not lit.positive and lit.fact in wanted:",
           "            if not lit.positive and lit.fact in wanted and False:",
           ("tests/test_pddl.py",)),
    Mutant("no-memory-limit", "planner commands run without their address-space limit",
           "olisipo_pgm/planning/sandbox.py",
           "    limit = int(memory_mib * _MIB)\n    return lambda: _set_address_limit(limit)",
           "    return None",
           ("tests/test_planning.py",)),
    Mutant("floor-ties", "a floor prunes orders equal to it (the greedy incumbent wins ties)",
           "olisipo_pgm/search.py",
           "threshold = math.nextafter(value, 0.0)",
           "threshold = value",
           ("tests/test_search.py",)),
    Mutant("decay-count", "the goal bound's decay counts one happening more than must follow",
           "olisipo_pgm/bounds.py",
           "needed = o.bit_count() + fresh.bit_count() + (fresh & durative_bits).bit_count()",
           "needed = o.bit_count() + fresh.bit_count() + (fresh & durative_bits).bit_count() + 1",
           ("tests/test_bounds.py", "tests/test_search_bounds.py")),
    Mutant("scale-off-by-one", "rescaling P(A) records a power of two too many",
           "olisipo_pgm/evaluator.py",
           "return ldexp(m, SCALE_BITS), scale + SCALE_BITS - e",
           "return ldexp(m, SCALE_BITS), scale + SCALE_BITS - e + 1",
           ("tests/test_evaluator.py",)),
    Mutant("no-log-pass", "the first pass is not guarded, so values below the smallest float tie at 0",
           "olisipo_pgm/search.py",
           "executing=ex, guard=True)",
           "executing=ex, guard=False)",
           ("tests/test_search.py",)),
    Mutant("report-in-place", "report tables are written in place, not through a renamed temporary file",
           "olisipo_pgm/report.py",
           '    write_atomic(outdir / "table.md", table)',
           '    (outdir / "table.md").write_text(table)',
           ("tests/test_report.py",)),
    # PGen at scale (issue 18): merging, dead ends and the layer prices, each exact.
    Mutant("merge-untimed", "merging ignores the STN: prefixes that differ only in their schedule are merged",
           "olisipo_pgm/search.py",
           "return (used, o, s, tuple(beliefs)), value, not self.order_independent(used)",
           "return (used, o, s, tuple(beliefs)), value, False",
           ("tests/test_search_scale.py",)),
    Mutant("merge-all-folded", "every touched goal fact is folded into the value, even one an unused node sets",
           "olisipo_pgm/structure.py",
           "got = ((reads | (goal & sets)) & touched, goal & ~reads & ~sets & touched)",
           "got = (reads & touched, goal & ~reads & touched)",
           ("tests/test_search_scale.py", "tests/test_search.py")),
    Mutant("dead-end-deletes", "the dead-end test also lets a node fire only on facts no node deletes",
           "olisipo_pgm/structure.py",
           "                if reached & cond[k] != cond[k]:",
           "                if reached & cond[k] != cond[k] or cond[k] & self.delete[k]:",
           ("tests/test_search_scale.py",)),
    Mutant("layer-held-base", "a group with a held fact is valued from its facts' last layer (stay factors twice)",
           "olisipo_pgm/layer_bound.py",
           "        if held:\n            base = layer\n",
           "",
           ("tests/test_search_scale.py",)),
    Mutant("layer-no-slack", "the layer-price bound loses its margin for rounding",
           "olisipo_pgm/layer_bound.py",
           "SLACK = 1.0 + 1e-9",
           "SLACK = 1.0 - 1e-6",
           ("tests/test_search_scale.py",)),
)


def copy_tree(dest: Path) -> None:
    """Copy what the tests need into ``dest`` (no caches, no results)."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache", ".hypothesis", "*.png")
    for name in ("olisipo_pgm", "tests", "verification"):
        shutil.copytree(ROOT / name, dest / name, ignore=ignore)
    for name in ("pyproject.toml", "README.md"):
        if (ROOT / name).exists():
            shutil.copy2(ROOT / name, dest / name)


def run_tests(copy: Path, tests: tuple[str, ...], timeout: float, slow: bool = False) -> tuple[str, float, str]:
    """Run ``tests`` in ``copy`` (the fast tier of them, or all of them with ``slow``).

    Returns ``("pass" | "fail" | "timeout", seconds, last line)``.
    """
    env = {**os.environ, "PYTHONPATH": str(copy), "PYTHONDONTWRITEBYTECODE": "1"}
    env.pop("CI", None)
    argv = [sys.executable, "-m", "pytest", "-q", "-x", "-m", "" if slow else "not slow", "-p", "no:cacheprovider",
            *tests]
    t0 = time.monotonic()
    try:
        r = subprocess.run(argv, cwd=copy, env=env, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", time.monotonic() - t0, ""
    lines = [ln for ln in r.stdout.strip().splitlines() if ln.strip()]
    return ("pass" if r.returncode == 0 else "fail"), time.monotonic() - t0, (lines[-1] if lines else "")


def apply(copy: Path, m: Mutant) -> bool:
    """Plant ``m`` in ``copy``; False when its text is not in the module."""
    path = copy / m.module
    text = path.read_text()
    if m.old not in text:
        return False
    path.write_text(text.replace(m.old, m.new, 1))
    return True


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--only", help="comma-separated mutant names")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds per test run (default 900)")
    args = ap.parse_args(argv)
    chosen = [m for m in MUTANTS if not args.only or m.name in args.only.split(",")]
    rows = []
    with tempfile.TemporaryDirectory(prefix="olisipo-mutants-") as tmp:
        base = Path(tmp) / "base"
        copy_tree(base)
        for slow in (False, True):
            files = tuple(sorted({t for m in chosen if m.slow == slow for t in m.tests}))
            if not files:
                continue
            status, secs, last = run_tests(base, files, args.timeout, slow)
            print(f"unmutated copy, {len(files)} {'slow tests' if slow else 'test files'}: {status} in"
                  f" {secs:.0f} s ({last})", flush=True)
            if status != "pass":
                print("the unmutated copy must pass: no table")
                return 1
        for m in chosen:
            copy = Path(tmp) / m.name
            copy_tree(copy)
            if not apply(copy, m):
                rows.append((m, "not applicable", 0.0, "substitution text not found"))
            else:
                status, secs, last = run_tests(copy, m.tests, args.timeout, m.slow)
                rows.append((m, {"fail": "killed", "pass": "SURVIVED", "timeout": "killed (timeout)"}[status],
                             secs, last))
            shutil.rmtree(copy, ignore_errors=True)
            r = rows[-1]
            print(f"{m.name}: {r[1]} in {r[2]:.0f} s ({r[3]})", flush=True)
    print()
    print("| mutant | planted bug | module | tests | result |")
    print("|---|---|---|---|---|")
    for m, result, _, _ in rows:
        print(f"| {m.name} | {m.what} | {m.module} | {', '.join(Path(t).name for t in m.tests)} | {result} |")
    survived = [m.name for m, result, _, _ in rows if result in ("SURVIVED", "not applicable")]
    killed = sum(1 for _, result, _, _ in rows if result.startswith("killed"))
    print(f"\n{killed} of {len(rows)} killed" + (f"; survived or not applicable: {', '.join(survived)}"
                                                 if survived else ""))
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())
