"""Start-up of the commands a new user runs first: the time to the first line of output, and to the end.

Run: ``python verification/startup.py [--repeat 3] [--timeout 120] [DIR ...]``.  Each DIR
holds an IPC domain as ``domain.pddl`` and ``p01.pddl`` (an unseen one, say); without DIR the
bundled IPC p01 problems are timed.  For each problem and command (``check``, ``plan``,
``evaluate --model deterministic --method fast``, ``search --model deterministic --budget 1``) the
figures are the medians over the repeats of a fresh ``olisipo`` process, measured from its start:
the first line it prints to standard output, and its exit.  "-" with the exit status marks a
command that failed or ran out of ``--timeout``.  The one-minute load average is printed before
and after (the machine may be shared).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

COMMANDS = {
    "check": [],
    "plan": [],
    "evaluate": ["--model", "deterministic", "--method", "fast"],
    "search": ["--model", "deterministic", "--budget", "1"],
}


def time_command(argv: list[str], timeout: float) -> tuple[float | None, float | None, int | None]:
    """Return (seconds to the first stdout line, seconds to the exit, exit status) of one run."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd="/")
    first = None
    try:
        assert proc.stdout is not None
        for _ in proc.stdout:
            if first is None:
                first = time.perf_counter() - t0
        code = proc.wait(timeout=max(1.0, timeout - (time.perf_counter() - t0)))
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        return None, None, None
    return first, time.perf_counter() - t0, code


def problems(dirs: list[str]) -> list[tuple[str, list[str]]]:
    """(label, the positional arguments) of each problem to time."""
    if dirs:
        return [(Path(d).name, [str(Path(d) / "domain.pddl"), str(Path(d) / "p01.pddl")]) for d in dirs]
    from olisipo_pgm.data import IPC_DOMAINS

    return [(f"ipc/{d}/p01", [f"ipc/{d}/p01"]) for d in IPC_DOMAINS]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="*", metavar="DIR")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--commands", default=",".join(COMMANDS))
    ap.add_argument("--olisipo", metavar="PATH", help="the olisipo command to time (default: this environment's)")
    args = ap.parse_args()
    exe = [args.olisipo or str(Path(sys.executable).with_name("olisipo"))]   # the console script
    if not Path(exe[0]).is_file():
        sys.exit(f"startup.py: no olisipo script beside {sys.executable}: install the package in this environment")
    print(f"load average before: {os.getloadavg()[0]:.2f}; medians of {args.repeat} fresh processes, seconds")
    print(f"{'problem':<22} {'command':<9} {'first line':>10} {'total':>8}")
    for label, pos in problems(args.dirs):
        for cmd in args.commands.split(","):
            runs = [time_command([*exe, cmd, *pos, *COMMANDS[cmd]], args.timeout) for _ in range(args.repeat)]
            ok = [r for r in runs if r[2] == 0 and r[0] is not None]
            if len(ok) < len(runs):
                codes = sorted({"timeout" if r[2] is None else str(r[2]) for r in runs if r not in ok})
                print(f"{label:<22} {cmd:<9} {'-':>10} {'-':>8}  (exit {', '.join(codes)})")
                continue
            first = statistics.median(r[0] for r in ok)
            total = statistics.median(r[1] for r in ok)
            print(f"{label:<22} {cmd:<9} {first:>10.2f} {total:>8.2f}", flush=True)
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
