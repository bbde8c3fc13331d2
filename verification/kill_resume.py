"""Kill ``olisipo experiment`` at random points, resume it, and count duplicated and lost outcomes.

Each *kill point* is one sequence on a fresh results folder:

1. ``olisipo experiment ... --workers 1`` is started and SIGKILLed after a
   random delay (it may finish first: that point then tests nothing but a
   clean resume);
2. ``--resume`` is started in a driver whose ``os.fsync`` and ``os.replace``
   sleep (so that the kill lands inside a rewrite or an append with a fair
   chance) and SIGKILLed again: at a random delay, or, for every third point,
   as soon as it is inside the rewrite ``--resume`` does first (a marker file
   tells);
3. ``--resume`` runs to the end.

The folder's ``trials.jsonl`` is then compared line by line with the one of
an uninterrupted run with the same seed: a *duplicated* outcome is a second
line for a (problem, dispatcher, trial), a *lost* one is missing, a *wrong*
one differs.  Between the steps the script also checks that the outcomes
file is never emptied by a kill (every outcome present before a kill is
present after it).

Usage::

    python verification/kill_resume.py              # 50 kill points
    python verification/kill_resume.py --points 8 --seed 3

The exit status is 1 if any outcome was duplicated, lost or wrong.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: The experiment every kill point runs (small, but several chunks per dispatcher).
EXPERIMENT = ["experiment", "sf3/p1", "--dispatchers", "esterel,sequential", "--trials", "24",
              "--workers", "1", "--no-plots"]

#: A driver that runs the command line with a slow ``os.fsync`` and ``os.replace``; with
#: ``OLISIPO_KILL_MARKER`` set it creates that file when it first sleeps inside a rewrite.
DRIVER = r"""
import os, sys, time
slow = float(os.environ.get("OLISIPO_KILL_SLOW", "0"))
marker = os.environ.get("OLISIPO_KILL_MARKER")
real_fsync, real_replace = os.fsync, os.replace

def fsync(fd):
    if marker and os.path.basename(os.readlink(f"/proc/self/fd/{fd}")).startswith(".olisipo-tmp-"):
        open(marker, "a").close()   # inside write_atomic: the temporary file is written, not renamed
    time.sleep(slow)
    real_fsync(fd)

def replace(src, dst):
    time.sleep(slow)
    real_replace(src, dst)

os.fsync, os.replace = fsync, replace
from olisipo_pgm.cli import main
sys.exit(main(sys.argv[1:]))
"""


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


def experiment_argv(out: Path, seed: int, resume: bool = False, driver: bool = False) -> list[str]:
    """The command of one run of :data:`EXPERIMENT` into ``out`` (through :data:`DRIVER` if asked)."""
    head = [sys.executable, "-c", DRIVER] if driver else [sys.executable, "-m", "olisipo_pgm"]
    return head + EXPERIMENT + ["--seed", str(seed), "--out", str(out)] + (["--resume"] if resume else [])


def run_to_end(out: Path, seed: int, resume: bool = False) -> subprocess.CompletedProcess:
    """Run the experiment into ``out`` until it ends; raise if it fails."""
    r = subprocess.run(experiment_argv(out, seed, resume), env=_env(), capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"olisipo experiment failed ({r.returncode}): {r.stderr.strip()[-2000:]}")
    return r


def run_and_kill(argv: list[str], delay: float | None, env: dict[str, str],
                 marker: Path | None = None, limit: float = 120.0,
                 watch: Path | None = None, lines: int = 0) -> str:
    """Start ``argv``, SIGKILL it after ``delay`` seconds or once ``marker`` exists; say what happened.

    With ``watch``, the ``delay`` counts from the moment ``watch`` holds at least
    ``lines`` complete lines (so that kill points spread over a run whatever the
    machine's speed).

    Returns
    -------
    str
        ``"killed"``, ``"killed in rewrite"`` (the marker appeared) or ``"finished"``
        (the process ended before the kill).
    """
    proc = subprocess.Popen(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    t0 = time.monotonic()
    what = "killed"
    armed = watch is None or lines <= 0
    while proc.poll() is None:
        if not armed:
            armed = len(file_lines(watch)) >= lines
            t0 = time.monotonic()
        now = time.monotonic() - t0
        if marker is not None and marker.exists():
            what = "killed in rewrite"
            break
        if (delay is not None and now >= delay) or now >= limit:
            break
        time.sleep(0.005)
    if proc.poll() is not None:
        err = proc.stderr.read().decode(errors="replace")
        proc.stderr.close()
        if proc.returncode != 0:
            raise RuntimeError(f"the run failed before its kill ({proc.returncode}): {err.strip()[-2000:]}")
        return "finished"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    proc.stderr.close()
    return what


def file_lines(path: Path) -> list[dict]:
    """Every complete JSON line of a results file (duplicates kept; a torn last line skipped)."""
    if not path.exists():
        return []
    out = []
    lines = path.read_text().splitlines()
    for n, line in enumerate(lines, 1):
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            if n != len(lines):
                raise
    return out


def _key(row: dict) -> tuple:
    return (row["problem"], row["dispatcher"], row["trial"])


@dataclass
class Tally:
    """What the kill points found."""

    points: int = 0
    duplicated: int = 0
    lost: int = 0
    wrong: int = 0
    lost_by_a_kill: int = 0            # outcomes present before a kill and missing after it
    states: Counter = field(default_factory=Counter)

    def bad(self) -> int:
        return self.duplicated + self.lost + self.wrong + self.lost_by_a_kill


def compare(final: list[dict], clean: list[dict]) -> tuple[int, int, int]:
    """``(duplicated, lost, wrong)`` of a final results file against the uninterrupted one."""
    counts = Counter(_key(r) for r in final)
    duplicated = sum(c - 1 for c in counts.values())
    want = {_key(r): r for r in clean}
    got = {_key(r): r for r in final}
    lost = len(set(want) - set(got)) + len(set(got) - set(want))
    wrong = sum(1 for k in set(want) & set(got) if want[k] != got[k])
    return duplicated, lost, wrong


def kill_point(folder: Path, seed: int, rng: random.Random, clean: list[dict], clean_seconds: float,
               in_rewrite: bool, slow: float = 0.25) -> tuple[tuple[int, int, int], int, list[str]]:
    """Run one kill point (see the module) in ``folder``.

    Returns
    -------
    ((int, int, int), int, list of str)
        :func:`compare`'s counts, the outcomes a kill lost, and where each kill landed.
    """
    out = folder / "out"
    env = _env()
    # Kill after a random number of outcomes is written, plus a random part of a chunk's time.
    what = [run_and_kill(experiment_argv(out, seed), rng.uniform(0, 0.6), env,
                         watch=out / "trials.jsonl", lines=rng.randrange(len(clean)))]
    before = {_key(r) for r in file_lines(out / "trials.jsonl")}
    if what[0] == "killed":
        what[0] += (" before any outcome" if not before else " with every outcome written"
                    if len(before) == len(clean) else " with some outcomes written")
    marker = folder / "in-rewrite"
    slow_env = {**env, "OLISIPO_KILL_SLOW": str(slow)}
    if in_rewrite:
        slow_env["OLISIPO_KILL_MARKER"] = str(marker)
    what.append(run_and_kill(experiment_argv(out, seed, resume=True, driver=True),
                             None if in_rewrite else rng.uniform(0, 0.6), slow_env,
                             marker if in_rewrite else None, watch=out / "trials.jsonl",
                             lines=0 if in_rewrite else rng.randrange(len(clean))))
    after = {_key(r) for r in file_lines(out / "trials.jsonl")}
    lost_by_kill = len(before - after)
    run_to_end(out, seed, resume=True)
    return compare(file_lines(out / "trials.jsonl"), clean), lost_by_kill, what


def clean_run(folder: Path, seed: int) -> tuple[list[dict], float]:
    """The uninterrupted run's outcomes and its wall time."""
    t0 = time.monotonic()
    run_to_end(folder, seed)
    return file_lines(folder / "trials.jsonl"), time.monotonic() - t0


def concurrent_runs(folder: Path, seed: int) -> tuple[int, str]:
    """Start two runs on one folder at once (the second ``--resume``); return the losers' count and message."""
    env = _env()
    a = subprocess.Popen(experiment_argv(folder, seed), env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    b = subprocess.Popen(experiment_argv(folder, seed, resume=True), env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    ra, ea = a.wait(), a.stderr.read()
    rb, eb = b.wait(), b.stderr.read()
    refused = [e.strip() for r, e in ((ra, ea), (rb, eb)) if r == 2]
    return len(refused), refused[0] if refused else ""


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=50, help="kill points (default 50)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the kill delays and of the experiment")
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    tally = Tally()
    with tempfile.TemporaryDirectory(prefix="olisipo-kill-") as tmp:
        tmp = Path(tmp)
        clean, seconds = clean_run(tmp / "clean", args.seed)
        print(f"uninterrupted run: {len(clean)} outcomes in {seconds:.1f} s")
        for i in range(args.points):
            (cmp, lost_by_kill, what) = kill_point(tmp / f"p{i}", args.seed, rng, clean, seconds,
                                                   in_rewrite=(i % 3 == 2))
            tally.points += 1
            tally.duplicated += cmp[0]
            tally.lost += cmp[1]
            tally.wrong += cmp[2]
            tally.lost_by_a_kill += lost_by_kill
            tally.states[f"run {what[0]}"] += 1
            tally.states[f"resume {what[1]}"] += 1
            print(f"point {i + 1:>3}: run {what[0]}, resume {what[1]}: duplicated {cmp[0]}, lost {cmp[1]},"
                  f" wrong {cmp[2]}, lost by the kill {lost_by_kill}", flush=True)
        refused, msg = concurrent_runs(tmp / "concurrent", args.seed)
        final = file_lines(tmp / "concurrent" / "trials.jsonl")
        dup, lost, wrong = compare(final, clean)
    print()
    print(f"{tally.points} kill points: duplicated {tally.duplicated}, lost {tally.lost}, wrong {tally.wrong},"
          f" lost by a kill {tally.lost_by_a_kill}")
    print("where the kills landed: " + ", ".join(f"{k}: {v}" for k, v in sorted(tally.states.items())))
    print(f"two runs at once on one folder: {refused} refused ({msg!r}); the other left duplicated {dup},"
          f" lost {lost}, wrong {wrong}")
    return 1 if tally.bad() or dup or lost or wrong or refused != 1 else 0


if __name__ == "__main__":
    sys.exit(main())
