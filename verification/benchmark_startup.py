"""Time to first output of every command on every problem of issue 19's start-up target (2 s).

Each run is a fresh ``python -m olisipo_pgm COMMAND ...`` process whose
standard output and standard error are one pseudo-terminal (what a user at a
terminal sees, progress bars included); the time is from the process's start
to the first byte it writes, after which its process group is killed (no run
waits for the command to finish).  Two cache states, each in a fresh
``OLISIPO_CACHE_DIR``:

* cold: the cache folder empty (the problem is read and grounded, the planner runs);
* warm: the folder filled beforehand by one ``olisipo plan`` of the problem
  (the ground problem and, for tamer and lpg, the first plan are kept).

The operating system's file cache is warm in both (a first untimed run reads
the libraries).  The median of ``--repeat`` runs is printed, in seconds, with
``>T`` for a run that wrote nothing within ``--timeout`` seconds.

Usage::

    python verification/benchmark_startup.py                    # every command x problem, 3 runs each
    python verification/benchmark_startup.py --commands plan,evaluate --problems sf3/p1 --repeat 5
    python verification/benchmark_startup.py --source /tmp/old  # another copy of the package (PYTHONPATH)

``fit`` reads traces that ``olisipo simulate --traces`` writes first (untimed);
``demo`` takes no problem: ``--demo`` times it with a cold cache.
"""

from __future__ import annotations

import argparse
import fcntl
import os
import pty
import select
import shutil
import signal
import statistics
import struct
import subprocess
import sys
import tempfile
import termios
import time
from pathlib import Path

#: Peg solitaire p01 (IPC 2008 temporal, not bundled): its domain and problem files, from ``--pegsol DIR``
#: (``DIR/domain.pddl`` and ``DIR/p01.pddl``, e.g. from potassco/pddl-instances).
PEGSOL: tuple[str, str] | None = None

#: The problems of the target: the bundled families (one of each) and every IPC p01 (then peg
#: solitaire, with ``--pegsol``).
PROBLEMS = ["sf3/p1", "af3/p1", "delivery/w4_m3_g2", "delivery/w8_m5_g3", "skip_door/r1_w3",
            "ipc/depots/p01", "ipc/driverlog/p01", "ipc/floortile/p01", "ipc/matchcellar/p01",
            "ipc/rovers/p01", "ipc/satellite/p01", "ipc/zenotravel/p01"]

COMMANDS = ["check", "plan", "graph", "evaluate", "search", "optimum", "simulate", "experiment", "fit"]

#: The commands that need a model (a file problem is given ``--model deterministic``).
_NEEDS_MODEL = {"evaluate", "search", "optimum", "simulate", "experiment"}


def problem_args(problem: str) -> list[str]:
    """The positional arguments of ``problem`` (peg solitaire's two files, else the bundled name)."""
    return list(PEGSOL) if problem == "pegsol/p01" else [problem]


def command_line(command: str, problem: str, work: Path) -> list[str] | None:
    """The arguments after ``olisipo`` for ``command`` on ``problem`` (None: not applicable)."""
    files = problem == "pegsol/p01"
    # delivery, skip_door and files come without a probability file: the deterministic model
    own_model = problem.startswith(("sf3/", "af3/", "ipc/"))
    model = ["--model", "deterministic"] if not own_model and command in _NEEDS_MODEL else []
    if command == "experiment":
        where = (["--domain", PEGSOL[0], "--problem", PEGSOL[1]] if files else [problem])
        return ["experiment", *where, *model, "--out", str(work / "results"), "--overwrite"]
    if command == "fit":
        traces = work / f"traces-{problem.replace('/', '_')}.jsonl"
        if not traces.is_file():
            return None
        where = ["--domain", PEGSOL[0], "--problem", PEGSOL[1]] if files else ["--domain", problem]
        return ["fit", *where, str(traces), "--out", str(work / "fitted.yaml")]
    return [command, *problem_args(problem), *model]


def first_output(argv: list[str], env: dict, cwd: Path, timeout: float) -> float | None:
    """Seconds from the start of ``python -m olisipo_pgm ARGV`` to its first byte (None: none in time)."""
    master, slave = pty.openpty()
    # a terminal of 80 columns: a pseudo-terminal starts at 0 x 0, where tqdm prints bars of no width
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "olisipo_pgm", *argv], stdin=subprocess.DEVNULL,
                            stdout=slave, stderr=slave, env=env, cwd=cwd, start_new_session=True)
    os.close(slave)
    seconds = None
    try:
        ready, _, _ = select.select([master], [], [], timeout)
        if ready:
            try:
                if os.read(master, 1):
                    seconds = time.perf_counter() - t0
            except OSError:   # the process ended without writing (EIO on Linux)
                pass
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()
        os.close(master)
    return seconds


def run_to_end(argv: list[str], env: dict, cwd: Path, timeout: float) -> None:
    """Run ``olisipo ARGV`` to its end (untimed), output discarded."""
    try:
        subprocess.run([sys.executable, "-m", "olisipo_pgm", *argv], env=env, cwd=cwd, timeout=timeout,
                       stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        pass


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--commands", default=",".join(COMMANDS), help="comma-separated (default: all)")
    ap.add_argument("--problems", help="comma-separated (default: the target's bundled problems, then pegsol/p01"
                    " with --pegsol)")
    ap.add_argument("--pegsol", metavar="DIR", help="a folder with peg solitaire's domain.pddl and p01.pddl")
    ap.add_argument("--repeat", type=int, default=3, help="runs per cell and cache state (default 3)")
    ap.add_argument("--cold-repeat", type=int, help="runs per cell with a cold cache (default: --repeat)")
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds to wait for a first byte (default 30)")
    ap.add_argument("--source", help="a folder holding another olisipo_pgm package, put first on PYTHONPATH")
    ap.add_argument("--states", default="cold,warm", help="cache states: cold, warm or both (default)")
    ap.add_argument("--demo", action="store_true", help="also time 'olisipo demo' (no problem; cold cache)")
    args = ap.parse_args(argv)
    global PEGSOL
    if args.pegsol:
        PEGSOL = (str(Path(args.pegsol) / "domain.pddl"), str(Path(args.pegsol) / "p01.pddl"))
    commands = args.commands.split(",")
    problems = (args.problems or ",".join(PROBLEMS + (["pegsol/p01"] if PEGSOL else []))).split(",")
    if "pegsol/p01" in problems and PEGSOL is None:
        ap.error("pegsol/p01 needs --pegsol DIR (its domain.pddl and p01.pddl)")
    states = args.states.split(",")
    work = Path(tempfile.mkdtemp(prefix="olisipo-startup-"))
    base = dict(os.environ)
    base.pop("OLISIPO_CACHE_DIR", None)
    if args.source:
        base["PYTHONPATH"] = os.pathsep.join([args.source, base.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    scratch = {**base, "OLISIPO_CACHE_DIR": str(work / "scratch-cache")}
    run_to_end(["check", "sf3"], scratch, work, 120)   # the file cache: libraries read once, untimed
    if "fit" in commands:
        for problem in problems:
            traces = work / f"traces-{problem.replace('/', '_')}.jsonl"
            model = [] if problem.startswith(("sf3/", "af3/", "ipc/")) else ["--model", "deterministic"]
            run_to_end(["simulate", *problem_args(problem), *model, "--trials", "5", "--traces", str(traces)],
                       scratch, work, 300)
    runs = f"{args.repeat}" + (f" ({args.cold_repeat} cold)" if args.cold_repeat else "")
    print(f"# time to first output, median of {runs} fresh processes (s); cold: empty"
          f" OLISIPO_CACHE_DIR, warm: filled by one 'olisipo plan'; '>T': nothing within {args.timeout:g} s")
    print(f"# python {sys.version.split()[0]}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}"
          + (f", source {args.source}" if args.source else ""))
    head = ["problem"] + [f"{c} {s}" for c in commands for s in states]
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join("---" for _ in head) + "|")
    misses = []
    for problem in problems:
        warm_dir = work / f"warm-{problem.replace('/', '_')}"
        if "warm" in states:
            run_to_end(["plan", *problem_args(problem)], {**base, "OLISIPO_CACHE_DIR": str(warm_dir)}, work, 300)
        cells = [problem]
        for command in commands:
            line = command_line(command, problem, work)
            for state in states:
                if line is None:
                    cells.append("n/a")
                    continue
                times = []
                repeat = args.cold_repeat if state == "cold" and args.cold_repeat else args.repeat
                for i in range(repeat):
                    if state == "cold":
                        cache = work / f"cold-{i}"
                        shutil.rmtree(cache, ignore_errors=True)
                    else:
                        cache = warm_dir
                    t = first_output(line, {**base, "OLISIPO_CACHE_DIR": str(cache)}, work, args.timeout)
                    times.append(float("inf") if t is None else t)
                m = statistics.median(times)
                cells.append(f">{args.timeout:g}" if m == float("inf") else f"{m:.2f}")
                if m > 2.0:
                    misses.append(f"{command} {problem} ({state}): {cells[-1]} s")
        print("| " + " | ".join(cells) + " |", flush=True)
    if args.demo:
        times = [first_output(["demo"], {**base, "OLISIPO_CACHE_DIR": str(work / f"demo-{i}")}, work,
                              args.timeout) or float("inf") for i in range(args.repeat)]
        print(f"\n# demo (cold cache): {statistics.median(times):.2f} s")
    print("\n# over 2 s: " + ("none" if not misses else "; ".join(misses)))
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
