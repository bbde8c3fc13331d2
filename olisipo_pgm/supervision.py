"""No process that olisipo starts outlives it: worker processes watch their parent, planners run in guarded groups.

Three mechanisms, one per kind of process (docs: README, "What a killed run leaves behind"):

- A **worker process** (loky) runs :func:`watch_parent` as its initializer: a
  daemon thread that ends the worker within :data:`WATCH_INTERVAL` seconds of
  its parent's death, whatever killed the parent (SIGKILL, the OOM killer) and
  whatever the worker is doing (a trial, a long PGen call: pure Python gives
  the thread its turn every few milliseconds).  ``PR_SET_PDEATHSIG`` is not
  used for workers: it fires when the *thread* that started the process ends,
  and loky starts replacement workers from its own threads.
- A **planner command** runs in a process group of its own
  (:func:`run_in_group`), killed as a group at its timeout, when its output
  passes a limit, at an interrupt or an exception, and at the end of the call
  (what it left in the background).  A :class:`GroupGuard`, a process forked
  into that group, kills the group when the process that started it dies: the
  guard holds the reading end of a pipe whose only writing end its owner holds,
  and the kernel closes that end however the owner ends.
- A **planner child** (the forked process of a unified-planning engine) leads
  a group of its own with a guard in it (:func:`guard_own_group`), so that the
  processes an engine starts end with it.

A Dask cluster's workers are not ours: :func:`dask_task_cancelled` tells a
trial running on one that its client is gone (its task was cancelled), and the
trial stops at its next happening.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import subprocess
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

__all__ = ["WATCH_INTERVAL", "EXIT_ORPHANED", "watch_parent", "GroupGuard", "guard_own_group", "kill_group",
           "GroupRun", "run_in_group", "dask_task_cancelled"]

#: Seconds between two looks at the parent (a worker) or the owner (a guard).
WATCH_INTERVAL = 0.1

#: The exit status of a worker process that ended because its parent died.
EXIT_ORPHANED = 75

_WATCHED: set[int] = set()
_WATCHED_LOCK = threading.Lock()


def watch_parent(parent: int, interval: float = WATCH_INTERVAL) -> None:
    """End this process (status :data:`EXIT_ORPHANED`) as soon as process ``parent`` is no longer its parent.

    Meant as a worker process's initializer (``initargs=(os.getpid(),)`` in
    the parent); calling it again with the same parent does nothing.  The
    watch is a daemon thread polling ``os.getppid()``: a process whose parent
    dies is given another parent (PID 1 or a subreaper), whichever way the
    parent died.  The planner children of this process end with it (their own
    parent-death signal and guards).

    Parameters
    ----------
    parent : int
        The pid of the process this one must not outlive.
    interval : float
        Seconds between two looks.
    """
    with _WATCHED_LOCK:
        if parent in _WATCHED:
            return
        _WATCHED.add(parent)
    if os.getppid() != parent:   # gone before the watch began
        os._exit(EXIT_ORPHANED)

    def watch() -> None:
        while True:
            time.sleep(interval)
            if os.getppid() != parent:
                os._exit(EXIT_ORPHANED)

    threading.Thread(target=watch, name="olisipo-parent-watch", daemon=True).start()


def _close_descriptors_except(keep: Sequence[int]) -> None:
    """Close every file descriptor of this process but those in ``keep``."""
    try:
        fds = [int(name) for name in os.listdir("/proc/self/fd")]
    except OSError:   # not Linux
        fds = list(range(256))
    for fd in fds:
        if fd not in keep:
            with contextlib.suppress(OSError):
                os.close(fd)


def kill_group(pgid: int) -> None:
    """SIGKILL every process of group ``pgid`` (a group already gone is fine)."""
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pgid, signal.SIGKILL)


def _guard(pgid: int, owner_end: int, owner: int, interval: float) -> None:
    """The guard's life: wait for its owner to end (the pipe closes) or die, then kill the group."""
    # Only SIGKILL ends a guard early: an interrupt or a termination of olisipo's group reaches it
    # when it is olisipo's, and it must outlive its owner long enough to kill the planner's group.
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
        with contextlib.suppress(OSError, ValueError):
            signal.signal(sig, signal.SIG_IGN)
    with contextlib.suppress(OSError):
        os.setpgid(0, pgid)   # in the group, a kill of olisipo's own group does not reach it
    poller = select.poll()
    poller.register(owner_end, select.POLLIN | select.POLLHUP)
    while True:
        try:
            ready = poller.poll(int(interval * 1000))
        except InterruptedError:
            ready = []
        if ready or os.getppid() != owner:
            break
    kill_group(pgid)


class GroupGuard:
    """A process that kills process group ``pgid`` when its owner (this process) releases it or dies.

    Forked from this process; the child closes every descriptor but the reading
    end of a pipe whose writing end only this process holds (it is not
    inheritable), joins the group, ignores interrupts and terminations, and
    waits for the end of that pipe.

    Parameters
    ----------
    pgid : int
        The group to guard.
    interval : float
        Seconds between two looks at the owner's pid (a second way to see it gone).
    """

    def __init__(self, pgid: int, interval: float = WATCH_INTERVAL):
        self.pgid = pgid
        r, w = os.pipe()
        owner = os.getpid()
        pid = os.fork()
        if pid == 0:   # the guard: only calls into the os module, then _exit, whatever happens
            try:
                _close_descriptors_except((r,))
                _guard(pgid, r, owner, interval)
            finally:
                os._exit(0)
        os.close(r)
        self.pid: int | None = pid
        self._end = w

    def release(self) -> None:
        """Kill the group, end the guard and reap it."""
        kill_group(self.pgid)
        if self.pid is None:
            return
        with contextlib.suppress(OSError):
            os.close(self._end)
        pid, self.pid = self.pid, None
        with contextlib.suppress(ChildProcessError):
            os.waitpid(pid, 0)

    def __enter__(self) -> GroupGuard:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def guard_own_group(interval: float = WATCH_INTERVAL) -> int | None:
    """In a freshly forked planner child: lead a new process group and start its guard.

    The guard kills the group (the processes a planner engine started, and
    itself) when this process ends, however it ends; it is this process's
    child, reaped by whoever inherits it.  Returns the guard's pid (None where
    a group cannot be made).
    """
    try:
        os.setpgid(0, 0)
    except OSError:
        return None
    return GroupGuard(os.getpid(), interval).pid


@dataclass(frozen=True, slots=True)
class GroupRun:
    """What :func:`run_in_group` saw: the return code (None if killed), output, and why it stopped early."""

    returncode: int | None
    stdout: str
    stderr: str
    timed_out: bool = False
    over_limit: bool = False


def _libc_prctl() -> Callable[..., int] | None:
    """libc's ``prctl`` (Linux), loaded in the parent: a forked child only calls it."""
    try:
        import ctypes

        return ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None


_PR_SET_PDEATHSIG = 1


def _group_preexec(then: Callable[[], None] | None) -> Callable[[], None]:
    """The child's setup: a group of its own; killed if the calling thread dies before its guard is up."""
    prctl = _libc_prctl()

    def preexec() -> None:
        os.setpgid(0, 0)
        if prctl is not None:
            prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if then is not None:
            then()
    return preexec


def run_in_group(args: str | Sequence[str], *, shell: bool = False, cwd: str | None = None,
                 timeout: float | None = None, output_limit: int | None = None,
                 preexec: Callable[[], None] | None = None) -> GroupRun:
    """Run a command in a process group of its own, guarded; read its output up to ``output_limit`` bytes.

    The group is killed (SIGKILL) at the timeout, when stdout and stderr
    together pass ``output_limit``, at any exception in this process (an
    interrupt included), and at the end of the call; its guard kills it if this
    process dies first.

    Parameters
    ----------
    args : str or sequence of str
        The command (a string with ``shell=True``).
    cwd : str, optional
    timeout : float, optional
        Wall-clock seconds; None: none.
    output_limit : int, optional
        Bytes of output read at most; None: no limit.
    preexec : callable, optional
        Run in the child before the command (after it joined its own group), e.g. a memory limit.

    Raises
    ------
    OSError
        If the command cannot be started.
    """
    proc = subprocess.Popen(args, shell=shell, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, preexec_fn=_group_preexec(preexec), close_fds=True)
    guard = None
    out_fd, err_fd = proc.stdout.fileno(), proc.stderr.fileno()
    chunks: dict[int, list[bytes]] = {out_fd: [], err_fd: []}
    timed_out = over_limit = False
    try:
        guard = GroupGuard(proc.pid)
        deadline = None if timeout is None else time.monotonic() + timeout
        poller = select.poll()
        for fd in chunks:
            poller.register(fd, select.POLLIN | select.POLLHUP)
        open_fds, total = set(chunks), 0
        while open_fds:
            wait = None if deadline is None else deadline - time.monotonic()
            if wait is not None and wait <= 0:
                timed_out = True
                break
            for fd, _ in poller.poll(None if wait is None else max(1, int(wait * 1000))):
                data = os.read(fd, 1 << 16)
                if not data:
                    poller.unregister(fd)
                    open_fds.discard(fd)
                    continue
                chunks[fd].append(data)
                total += len(data)
            if output_limit is not None and total > output_limit:
                over_limit = True
                break
        if timed_out or over_limit:
            kill_group(proc.pid)
        wait = None if deadline is None or timed_out or over_limit else max(0.0, deadline - time.monotonic())
        try:
            returncode = proc.wait(wait)
        except subprocess.TimeoutExpired:   # its output closed, the process itself still running
            timed_out = True
            kill_group(proc.pid)
            proc.wait()
            returncode = None
    finally:
        kill_group(proc.pid)   # what it left behind, or everything on an exception here
        if guard is not None:
            guard.release()
        with contextlib.suppress(ChildProcessError):
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()
    if timed_out or over_limit:
        returncode = None
    out, err = (b"".join(chunks[fd]).decode(errors="replace") for fd in (out_fd, err_fd))
    return GroupRun(returncode, out, err, timed_out, over_limit)


def dask_task_cancelled() -> Callable[[], bool] | None:
    """In a task on a Dask worker: a function telling whether the task was cancelled (its client gone).

    None outside a Dask worker (or without ``distributed``).  A cluster's
    workers are not olisipo's to end: when the client that submitted a task
    dies, the scheduler releases its futures and the worker marks the running
    task cancelled; a trial that asks at each happening stops there.
    """
    try:
        from distributed import get_worker
        from distributed.worker import thread_state
    except ImportError:
        return None
    try:
        worker = get_worker()
        key = thread_state.key
    except (ValueError, AttributeError):
        return None

    def cancelled() -> bool:
        task = worker.state.tasks.get(key)
        return task is None or task.state in ("cancelled", "released", "forgotten")

    return cancelled
