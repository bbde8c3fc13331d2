"""No process olisipo starts outlives it (issue 23, and the planner groups of issue 21).

The processes a run started are found by walking the process tree from /proc
(each one with its start time, so that a reused pid is not mistaken for it),
the run is ended one way or another, and none of them may be alive a few
seconds later.  The fast tests drive :mod:`olisipo_pgm.supervision` directly;
the slow ones run whole experiments in a session of their own.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from olisipo_pgm.supervision import EXIT_ORPHANED, GroupGuard, run_in_group, watch_parent

LINUX = sys.platform.startswith("linux")
pytestmark = pytest.mark.skipif(not LINUX, reason="walks /proc")

#: Seconds within which every process a run started must be gone after it ended (issue 23: 5 s).
GONE_WITHIN = 5.0

#: Generous bound on reaching a state the test waits for (imports on a loaded machine).
PATIENCE = 180.0


def _stat(pid: int) -> tuple[int, int, int] | None:
    """``(ppid, pgid, start time)`` of ``pid``, None if it is gone or a zombie."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text[text.rindex(")") + 2:].split()
    if fields[0] in ("Z", "X"):
        return None
    return int(fields[1]), int(fields[2]), int(fields[19])


def _processes() -> dict[int, tuple[int, int, int]]:
    out = {}
    for name in os.listdir("/proc"):
        if name.isdigit():
            st = _stat(int(name))
            if st is not None:
                out[int(name)] = st
    return out


def descendants(root: int) -> set[tuple[int, int]]:
    """Every live process below ``root`` in the process tree, as ``(pid, start time)``."""
    procs = _processes()
    children: dict[int, list[int]] = {}
    for pid, (ppid, _, _) in procs.items():
        children.setdefault(ppid, []).append(pid)
    out, todo = set(), [root]
    while todo:
        for c in children.get(todo.pop(), []):
            out.add((c, procs[c][2]))
            todo.append(c)
    return out


def alive(found: set[tuple[int, int]]) -> set[tuple[int, int]]:
    """Those of ``found`` still running (same pid, same start time)."""
    out = set()
    for pid, start in found:
        st = _stat(pid)
        if st is not None and st[2] == start:
            out.add((pid, start))
    return out


def wait_gone(found: set[tuple[int, int]], within: float = GONE_WITHIN) -> set[tuple[int, int]]:
    """Wait up to ``within`` seconds for every process of ``found`` to end; return those left."""
    end = time.monotonic() + within
    left = alive(found)
    while left and time.monotonic() < end:
        time.sleep(0.05)
        left = alive(found)
    return left


def group_members(pgid: int, within: float = GONE_WITHIN) -> set[int]:
    """The live processes of group ``pgid``, after waiting up to ``within`` seconds for it to empty."""
    end = time.monotonic() + within
    while True:
        left = {pid for pid, (_, g, _) in _processes().items() if g == pgid}
        if not left or time.monotonic() >= end:
            return left
        time.sleep(0.05)


# -- planner commands in a group of their own -------------------------------------------------------


def test_a_timeout_kills_the_command_s_whole_group(tmp_path):
    pids = tmp_path / "pids"
    run = run_in_group(f"sleep 60 & echo $! > {pids}; sleep 60", shell=True, timeout=0.5)
    assert run.timed_out and run.returncode is None
    background = int(pids.read_text())
    assert not wait_gone({(background, _stat(background)[2])} if _stat(background) else set())


def test_output_past_the_limit_stops_the_command():
    run = run_in_group("yes", shell=True, output_limit=1 << 20, timeout=60)
    assert run.over_limit and not run.timed_out and run.returncode is None
    assert len(run.stdout) <= (1 << 20) + (1 << 16)


def test_a_finished_command_leaves_nothing_in_its_group(tmp_path):
    pids = tmp_path / "pids"
    run = run_in_group(f"(sleep 60 >/dev/null 2>&1 &) ; echo $$ > {pids}; echo done", shell=True, timeout=30)
    assert run.returncode == 0 and run.stdout == "done\n"
    assert not group_members(int(pids.read_text()))


def test_an_exception_in_the_caller_kills_the_group(tmp_path, monkeypatch):
    pids = tmp_path / "pids"
    import olisipo_pgm.supervision as sup

    me, real = os.getpid(), sup.select.poll

    class Interrupted:   # an interrupt while the command runs (in this process, not in its forked guard)
        def __init__(self):
            self.inner, self.calls = real(), 0

        def register(self, *a):
            self.inner.register(*a)

        def unregister(self, *a):
            self.inner.unregister(*a)

        def poll(self, *a):
            self.calls += 1
            if os.getpid() == me and self.calls > 1:
                raise KeyboardInterrupt
            return self.inner.poll(*a)

    monkeypatch.setattr(sup.select, "poll", Interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_in_group(f"echo $$ > {pids}; echo started; sleep 60", shell=True, timeout=60)
    monkeypatch.undo()
    assert not group_members(int(pids.read_text()))


def _owner_of_a_group(tmp_path: Path) -> tuple[int, int, set[tuple[int, int]]]:
    """Fork a process that runs a hanging command in a guarded group; return (owner, pgid, its processes)."""
    pids = tmp_path / "pids"
    owner = os.fork()
    if owner == 0:
        try:
            run_in_group(f"echo $$ > {pids}.tmp; mv {pids}.tmp {pids}; sleep 60 & sleep 60", shell=True)
        finally:
            os._exit(0)
    end = time.monotonic() + PATIENCE
    while not pids.exists() and time.monotonic() < end:
        time.sleep(0.02)
    pgid = int(pids.read_text())
    found = descendants(owner)
    while len(found) < 4 and time.monotonic() < end:   # the shell, two sleeps and the guard
        time.sleep(0.02)
        found = descendants(owner)
    return owner, pgid, found


def test_the_guard_kills_the_group_when_its_owner_is_killed(tmp_path):
    owner, pgid, found = _owner_of_a_group(tmp_path)
    assert len(found) >= 4   # the shell, two sleeps, the guard
    os.kill(owner, signal.SIGKILL)
    os.waitpid(owner, 0)
    assert not wait_gone(found)
    assert not group_members(pgid)


def test_the_guard_outlives_a_kill_of_its_owner_s_group(tmp_path):
    owner = os.fork()
    if owner == 0:   # a session of its own: the owner's group is killed whole, as a terminal or CI would
        os.setsid()
        sub = os.fork()
        if sub == 0:
            try:
                run_in_group(f"echo $$ > {tmp_path}/pids.tmp; mv {tmp_path}/pids.tmp {tmp_path}/pids; "
                             "sleep 60 & sleep 60", shell=True)
            finally:
                os._exit(0)
        os.waitpid(sub, 0)
        os._exit(0)
    end = time.monotonic() + PATIENCE
    while not (tmp_path / "pids").exists() and time.monotonic() < end:
        time.sleep(0.02)
    pgid = int((tmp_path / "pids").read_text())
    found = descendants(owner)
    while len(found) < 5 and time.monotonic() < end:   # the owner, the shell, two sleeps and the guard
        time.sleep(0.02)
        found = descendants(owner)
    os.killpg(owner, signal.SIGKILL)
    os.waitpid(owner, 0)
    assert not wait_gone(found)
    assert not group_members(pgid)


def test_a_released_guard_is_reaped_and_leaves_no_zombie():
    sleeper = subprocess.Popen(["sleep", "60"], process_group=0)
    g = GroupGuard(sleeper.pid)
    pid = g.pid
    assert _stat(pid) is not None
    g.release()
    assert sleeper.wait(PATIENCE) == -signal.SIGKILL
    assert g.pid is None and not Path(f"/proc/{pid}").exists()   # reaped, not a zombie


# -- a worker process watches its parent ----------------------------------------------------------------


def test_a_worker_ends_within_a_second_of_its_parent_s_death_even_mid_computation(tmp_path):
    parent = os.fork()
    if parent == 0:
        worker = os.fork()
        if worker == 0:
            watch_parent(os.getppid())
            (tmp_path / "worker.tmp").write_text(str(os.getpid()))
            os.replace(tmp_path / "worker.tmp", tmp_path / "worker")   # never seen empty (a CI run read '')
            while True:   # a long pure-Python computation, as PGen is
                sum(i * i for i in range(1000))
        time.sleep(3600)
        os._exit(0)
    end = time.monotonic() + PATIENCE
    while not (tmp_path / "worker").exists() and time.monotonic() < end:
        time.sleep(0.02)
    worker = int((tmp_path / "worker").read_text())
    found = {(worker, _stat(worker)[2])}
    os.kill(parent, signal.SIGKILL)
    os.waitpid(parent, 0)
    assert not wait_gone(found, 1.0)


def test_watching_a_parent_that_is_already_gone_ends_at_once():
    pid = os.fork()
    if pid == 0:
        watch_parent(os.getppid() + 1 if os.getppid() != 1 else 2)
        os._exit(0)
    assert os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) == EXIT_ORPHANED


# -- whole experiments ------------------------------------------------------------------------------------

#: A dispatcher whose every happening is a long pure-Python computation while the flag file exists.
BUSY = '''
import os
import time

from olisipo_pgm.baselines import EsterelDispatcher
from olisipo_pgm.dispatch import register_dispatcher

FLAG = {flag!r}


class Busy(EsterelDispatcher):
    name = "busy"

    def next(self, observation):
        if os.path.exists(FLAG):
            with open(os.path.join(os.path.dirname(FLAG), f"worker-{{os.getpid()}}"), "a") as fh:
                fh.write("x")
            end = time.monotonic() + {seconds}
            while time.monotonic() < end:
                sum(i * i for i in range(1000))
        return super().next(observation)


register_dispatcher("busy", "{module}:Busy", "Esterel, slowly")
'''


def _experiment(tmp_path: Path, out: Path, *extra: str, driver: str | None = None) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])}
    args = ["experiment", "sf3/p1", "--dispatchers", "busy,esterel", "--trials", "4", "--workers", "2",
            "--out", str(out), "--plugin", "busy_plugin", "--no-plots", *extra]
    cmd = [sys.executable, "-m", "olisipo_pgm", *args] if driver is None else [sys.executable, driver, *args]
    return subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)


def _write_plugin(tmp_path: Path, seconds: float = 30.0) -> Path:
    flag = tmp_path / "marks" / "slow"
    flag.parent.mkdir()
    flag.write_text("")
    (tmp_path / "busy_plugin.py").write_text(textwrap.dedent(BUSY).format(flag=str(flag), seconds=seconds,
                                                                          module="busy_plugin"))
    return flag


def _wait_for_busy_workers(tmp_path: Path, proc: subprocess.Popen) -> set[tuple[int, int]]:
    """Wait until two workers are inside busy trials; return every process below the run (planners included)."""
    end = time.monotonic() + PATIENCE
    found: set[tuple[int, int]] = set()
    while time.monotonic() < end:
        assert proc.poll() is None, proc.stderr.read().decode()
        found |= descendants(proc.pid)
        if len(list((tmp_path / "marks").glob("worker-*"))) >= 2:
            time.sleep(0.5)
            return found | descendants(proc.pid)
        time.sleep(0.1)
    raise AssertionError("the workers never started their trials")


def _session(sid: int) -> set[int]:
    out = set()
    for name in os.listdir("/proc"):
        with contextlib.suppress(OSError, ValueError, IndexError):
            text = Path(f"/proc/{name}/stat").read_text()
            if int(text[text.rindex(")") + 2:].split()[3]) == sid:
                out.add(int(name))
    return out


def _cleanup(proc: subprocess.Popen) -> None:
    """Kill what a failed test left in the run's session (its own, planner groups included: nothing else)."""
    for pid in _session(proc.pid) | {proc.pid}:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
    proc.wait()
    for stream in (proc.stdout, proc.stderr):
        if stream is not None:
            stream.close()


DRIVER = '''
import signal
import sys

from olisipo_pgm.cli import main


def boom(signum, frame):
    raise RuntimeError("an exception in the main process")


signal.signal(signal.SIGUSR1, boom)
sys.exit(main(sys.argv[1:]))
'''


@pytest.mark.slow
@pytest.mark.parametrize("how", ["SIGKILL", "SIGTERM", "SIGINT", "exception"])
def test_no_process_of_an_experiment_outlives_its_main_process(tmp_path, how):
    flag = _write_plugin(tmp_path)
    driver = tmp_path / "driver.py"
    driver.write_text(DRIVER)
    out = tmp_path / "out"
    proc = _experiment(tmp_path, out, driver=str(driver) if how == "exception" else None)
    try:
        found = _wait_for_busy_workers(tmp_path, proc)
        assert len(found) >= 3   # two loky workers, loky's resource tracker, the planners' children
        sig = {"SIGKILL": signal.SIGKILL, "SIGTERM": signal.SIGTERM, "SIGINT": signal.SIGINT,
               "exception": signal.SIGUSR1}[how]
        found.add((proc.pid, _stat(proc.pid)[2]))
        os.kill(proc.pid, sig)   # the main process only, not its group
        left = wait_gone(found)
        assert not left, f"alive {GONE_WITHIN:g} s after {how}: {sorted(left)}"
        code = proc.wait(PATIENCE)
        if how == "exception":
            assert "RuntimeError: an exception in the main process" in proc.stderr.read().decode()
        elif how == "SIGINT":
            assert code == 130
    finally:
        _cleanup(proc)
    # what is written stays written, and --resume gives the uninterrupted result
    flag.unlink()
    rest = _experiment(tmp_path, out, "--resume")
    assert rest.wait(PATIENCE) == 0, rest.stderr.read().decode()
    rest.stderr.close()
    ref = _experiment(tmp_path, tmp_path / "ref")
    assert ref.wait(PATIENCE) == 0, ref.stderr.read().decode()
    ref.stderr.close()

    def lines(folder: Path) -> list[dict]:
        return sorted((json.loads(x) for x in (folder / "trials.jsonl").read_text().splitlines()),
                      key=lambda o: (o["dispatcher"], o["trial"]))

    assert lines(out) == lines(tmp_path / "ref")
    assert sorted(p.name for p in out.iterdir() if p.name.startswith(".olisipo-tmp")) == []


# -- Dask: the cluster is not ours, its trials stop when their client is gone ------------------------------

CLUSTER = '''
import sys
import time

from distributed import LocalCluster

cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None,
                       protocol="tcp", host="127.0.0.1")
print(cluster.scheduler_address, flush=True)
time.sleep(3600)
'''


@pytest.mark.slow
def test_a_dask_trial_stops_at_its_next_happening_when_its_client_is_killed(tmp_path):
    pytest.importorskip("distributed")
    _write_plugin(tmp_path, seconds=1.0)
    (tmp_path / "cluster.py").write_text(CLUSTER)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])}
    cluster = subprocess.Popen([sys.executable, str(tmp_path / "cluster.py")], cwd=tmp_path, env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, start_new_session=True,
                               text=True)
    try:
        address = cluster.stdout.readline().strip()
        assert address.startswith("tcp://"), address
        proc = _experiment(tmp_path, tmp_path / "out", "--backend", "dask", "--scheduler", address)
        try:
            marks = tmp_path / "marks"
            end = time.monotonic() + PATIENCE
            while not list(marks.glob("worker-*")) and time.monotonic() < end:
                assert proc.poll() is None, proc.stderr.read().decode()
                time.sleep(0.1)
            (mark,) = marks.glob("worker-*")   # the cluster's one worker process
            while len(mark.read_text()) < 3 and time.monotonic() < end:   # inside a trial
                time.sleep(0.1)
            os.kill(proc.pid, signal.SIGKILL)
            at_kill = len(mark.read_text())
            # wait until the cluster is idle: no happening for three seconds
            last, since = at_kill, time.monotonic()
            while time.monotonic() - since < 3.0 and time.monotonic() < end:
                time.sleep(0.2)
                now = len(mark.read_text())
                if now != last:
                    last, since = now, time.monotonic()
            # the happening under way when the client died, and at most one more begun before the
            # scheduler told the worker (each happening takes a second)
            assert last - at_kill <= 2, (at_kill, last)
        finally:
            _cleanup(proc)
        assert cluster.poll() is None   # the cluster's workers are not ours to end
    finally:
        _cleanup(cluster)


@pytest.mark.slow
@pytest.mark.parametrize("how", ["SIGKILL", "SIGINT"])
def test_no_process_of_a_hanging_planner_command_outlives_olisipo(tmp_path, how):
    data = Path(__file__).resolve().parents[1] / "olisipo_pgm" / "data" / "sf3"
    hang = tmp_path / "hang.sh"
    hang.write_text("sleep 300 &\nsleep 300\n")
    proc = subprocess.Popen([sys.executable, "-m", "olisipo_pgm", "experiment", "--domain", str(data / "domain.pddl"),
                             "--problem", str(data / "problem.pddl"), "--model", "deterministic",
                             "--planner-cmd", f"sh {hang} {{domain}} {{problem}}", "--planner-timeout", "600",
                             "--out", str(tmp_path / "out"), "--trials", "1", "--workers", "1"],
                            cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        end = time.monotonic() + PATIENCE
        found: set[tuple[int, int]] = set()
        while time.monotonic() < end:   # the shell, its two sleeps and the guard
            assert proc.poll() is None, proc.stderr.read().decode()
            found |= descendants(proc.pid)
            if len(found) >= 4:
                break
            time.sleep(0.05)
        assert len(found) >= 4
        os.kill(proc.pid, signal.SIGKILL if how == "SIGKILL" else signal.SIGINT)
        left = wait_gone(found)
        assert not left, f"alive {GONE_WITHIN:g} s after {how}: {sorted(left)}"
        proc.wait(PATIENCE)
    finally:
        _cleanup(proc)


def test_a_command_planner_printing_without_end_is_no_plan_past_its_output_limit():
    from olisipo_pgm.data import bundled
    from olisipo_pgm.pddl import load_problem
    from olisipo_pgm.planning.command import CommandPlanner

    problem = load_problem(*bundled("sf3").pddl_paths())
    planner = CommandPlanner("yes {domain} {problem}", timeout=120, output_limit_mib=1)
    planner = planner.tolerant() if hasattr(planner, "tolerant") else planner
    assert planner.plan(problem) is None
    assert planner.last_failure == "planner command 'yes {domain} {problem}': no plan (output over 1 MiB)"
