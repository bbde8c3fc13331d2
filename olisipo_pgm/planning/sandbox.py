"""Planner processes: a memory limit inside the child, a wall-clock limit enforced by the parent.

Also the files and messages of planners that run as commands (LPG, a command template).
"""

from __future__ import annotations

import contextlib
import gc
import math
import os
import pickle
import re
import select
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable

from ..errors import PlanError, PlannerError
from ..supervision import guard_own_group, kill_group
from .base import NoPlan, PlanRequest
from .plans import TimedPlan
from .state import replan_template


def _first_line(text: str, default: str) -> str:
    text = str(text).strip()
    return text.splitlines()[0] if text else default


_MIB = 1 << 20

#: What a planner that could not allocate memory tends to print (Python, C++, C and glibc).
_OUT_OF_MEMORY = re.compile(r"MemoryError|bad_alloc|out of memory|cannot allocate memory|memory exhausted",
                            re.IGNORECASE)


def _set_address_limit(limit: int) -> None:
    """Limit this process's address space to ``limit`` bytes (``RLIMIT_AS``), never above the hard limit."""
    import resource

    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def _memory_preexec(memory_mib: float | None) -> Callable[[], None] | None:
    """The ``preexec_fn`` of a planner command: its address space limited to ``memory_mib`` MiB.

    The limit is absolute here: ``exec`` gives the planner a fresh address space.
    """
    if memory_mib is None:
        return None
    import resource  # noqa: F401 - imported here, in the parent: the forked child only finds it loaded

    limit = int(memory_mib * _MIB)
    return lambda: _set_address_limit(limit)


def _address_space() -> int:
    """The size of this process's address space in bytes (Linux ``/proc/self/statm``), 0 where unknown."""
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def _die_with_parent(parent: int) -> None:
    """In a planner's child: be killed when the forking thread ends (Linux ``PR_SET_PDEATHSIG``).

    The parent enforces the timeout; a parent killed mid-call (SIGKILL, a worker
    stopped) would otherwise leave the child planning on, with nobody waiting.
    Elsewhere a no-op; a parent already gone ends the child at once.
    """
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)   # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:   # it died before the request took effect
        os._exit(70)


#: The exit status of a planner process that ran out of memory before it could answer.
_EXIT_OUT_OF_MEMORY = 71


def _memory_reason(who: str, memory_mib: float | None) -> str:
    """``planner tamer: ran out of memory (limit 2048 MiB)``."""
    limit = "" if memory_mib is None else f" (limit {memory_mib:g} MiB)"
    return f"{who}: ran out of memory{limit}"


def _output_reason(who: str, limit_mib: float) -> str:
    """``planner command 'x': no plan (output over 64 MiB)``."""
    return f"{who}: no plan (output over {limit_mib:g} MiB)"


def _died_reason(who: str, returncode: int, memory_mib: float | None, output: str = "") -> str:
    """Why a planner process that died on a signal gave no plan."""
    sig = _signal_name(returncode)
    memory = ("" if memory_mib is None or -returncode not in (signal.SIGABRT, signal.SIGSEGV, signal.SIGKILL,
                                                               signal.SIGBUS)
              else f"; perhaps out of memory, limit {memory_mib:g} MiB")
    last = f" (last output: {output}{memory})" if output else (f" ({memory[2:]})" if memory else "")
    return f"{who} died on {sig} without a plan{last}"


#: Planner processes that were closed and may still be exiting; reaped by :func:`_reap_children`.
_CHILDREN: list[int] = []

_HEADER = 8   # bytes of a message's length, big-endian


def _reap_children() -> None:
    """Wait for the planner processes that have exited since they were closed (no zombies are kept)."""
    for pid in list(_CHILDREN):
        try:
            done, _ = os.waitpid(pid, os.WNOHANG)
        except ChildProcessError:
            done = pid
        if done:
            with contextlib.suppress(ValueError):   # another thread reaped it first
                _CHILDREN.remove(pid)


def _close_descriptors_except(keep: tuple[int, ...]) -> None:
    """Close every file descriptor of this process but those in ``keep``."""
    try:
        fds = [int(name) for name in os.listdir("/proc/self/fd")]
    except OSError:   # not Linux
        fds = list(range(3, 256))
    for fd in fds:
        if fd not in keep:
            with contextlib.suppress(OSError):
                os.close(fd)


def _write_message(fd: int, data: bytes) -> None:
    view = memoryview(len(data).to_bytes(_HEADER, "big") + data)
    while view:
        view = view[os.write(fd, view):]


def _read_message(fd: int, deadline: float | None) -> tuple[bytes | None, bool]:
    """Read one message; return ``(data, timed_out)`` (data None at the end of the pipe or a timeout)."""
    buf = bytearray()
    want = _HEADER
    header = True
    poller = select.poll()   # not select.select, which refuses descriptors numbered 1024 and above
    poller.register(fd, select.POLLIN)
    while len(buf) < want:
        wait = None if deadline is None else max(0.0, deadline - time.monotonic())
        if not poller.poll(None if wait is None else max(0, math.ceil(wait * 1000))):
            return None, True
        chunk = os.read(fd, min(1 << 20, want - len(buf)))
        if not chunk:
            return None, False
        buf += chunk
        if header and len(buf) == _HEADER:
            want = _HEADER + int.from_bytes(buf, "big")
            header = False
    return bytes(buf[_HEADER:]), False


class _PlannerProcess:
    """A forked child process that runs one planner's calls on one problem, one call at a time.

    The child is forked at the first call, so it shares this process's
    address space as it was then (the problem, the imported engine); a call
    sends it the state to plan from (pickled) and reads back the answer (a
    plan, a :class:`NoPlan`, or an error's message).  It keeps serving calls,
    so a call costs a pipe's round trip, not a fork.  Its address space is
    limited (``RLIMIT_AS``) to the one at the fork plus ``memory_mib``; it
    ends itself after running out of memory, or when it has grown past half
    the limit.  The parent kills it when a call runs past its timeout.  A
    call that finds it gone (killed, dead, ended) forks a new one.

    Parameters
    ----------
    solve : callable
        ``solve(state) -> TimedPlan | NoPlan``, run in the child.
    who : str
        ``planner tamer``, for the reasons.
    memory_mib : float or None
    """

    def __init__(self, solve: Callable[[frozenset[str] | None], TimedPlan | NoPlan], who: str,
                 memory_mib: float | None):
        import threading

        self.solve = solve
        self.who = who
        self.memory_mib = memory_mib
        self.lock = threading.Lock()    # one call at a time (the plus executor plans from threads)
        self.pid: int | None = None
        self.owner: int | None = None   # the process that forked it (a fork of ours must not use it)
        self.requests = self.answers = -1
        self.forks = 0

    def call(self, state: frozenset[str] | None, timeout: float | None) -> TimedPlan | NoPlan:
        """Plan from ``state`` in the child; a timeout, running out of memory or a death is a NoPlan."""
        with self.lock:
            _reap_children()
            if self.pid is not None and self.owner == os.getpid() and self._exited():
                self._close_pipes()   # it died between calls (killed from outside): reaped, replaced
                self.pid = None
            if self.pid is None or self.owner != os.getpid():
                self._fork()
            deadline = None if timeout is None else time.monotonic() + timeout
            try:
                _write_message(self.requests, pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL))
                data, timed_out = _read_message(self.answers, deadline)
            except OSError:   # the child is gone (a broken pipe): said below
                data, timed_out = None, False
            except BaseException:   # interrupted while it works: it is not left running
                self.close(kill=True)
                raise
            if timed_out:
                self.close(kill=True)
                return NoPlan(f"{self.who}: timed out after {timeout:g} s")
            if data is None:
                returncode = self.close(wait=True)
                if returncode is not None and returncode < 0:
                    return NoPlan(_died_reason(self.who, returncode, self.memory_mib))
                if returncode == _EXIT_OUT_OF_MEMORY:
                    return NoPlan(_memory_reason(self.who, self.memory_mib))
                return NoPlan(f"{self.who}: its process ended (status {returncode}) without an answer")
            (kind, value), retire = pickle.loads(data)
            if retire:
                self.close()
        if kind == "ok":
            return value
        if kind == "memory" or (_OUT_OF_MEMORY.search(value) and self.memory_mib is not None):
            return NoPlan(_memory_reason(self.who, self.memory_mib))
        raise PlannerError(value)

    def close(self, kill: bool = False, wait: bool = False) -> int | None:
        """End the child (its requests' pipe closed; ``kill``: SIGKILL); with ``wait``, its return code."""
        if self.pid is None or self.owner != os.getpid():
            self.pid = None
            return None
        self._close_pipes()
        pid, self.pid = self.pid, None
        if kill:
            kill_group(pid)   # the child leads its group (guard_own_group): what it started goes too
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        if wait or kill:
            try:
                return os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
            except ChildProcessError:
                return None
        _CHILDREN.append(pid)   # it exits on the end of its requests; reaped at a later call
        return None

    def _exited(self) -> bool:
        """Whether the child has exited (reaping it)."""
        try:
            return os.waitpid(self.pid, os.WNOHANG)[0] != 0
        except ChildProcessError:   # reaped by someone else
            return True

    def _close_pipes(self) -> None:
        for fd in (self.requests, self.answers):
            with contextlib.suppress(OSError):
                os.close(fd)
        self.requests = self.answers = -1

    def __del__(self, _suppress=contextlib.suppress):
        # contextlib is bound here: at interpreter exit the module's globals may be gone already
        with _suppress(Exception):
            self.close()

    def _fork(self) -> None:
        limit = None if self.memory_mib is None else _address_space() + int(self.memory_mib * _MIB)
        for stream in (sys.stdout, sys.stderr):   # what is buffered would be written twice
            with contextlib.suppress(Exception):
                stream.flush()
        req_r, req_w = os.pipe()
        ans_r, ans_w = os.pipe()
        parent = os.getpid()
        pid = os.fork()
        if pid == 0:   # the child: serves calls until its requests end, then exits, whatever happens
            code = 0
            try:
                # every descriptor but the standard streams and its own two pipe ends: another
                # process's pipes, and a results folder's lock (an flock held while any copy of its
                # descriptor is open: the next run on that folder would be refused)
                _close_descriptors_except((0, 1, 2, req_r, ans_w))
                # the parent's objects are left out of every collection: a collection would touch,
                # hence copy, every page they are on
                gc.freeze()
                for sig in (signal.SIGINT, signal.SIGTERM):   # not the parent's handlers
                    signal.signal(sig, signal.SIG_DFL)
                _die_with_parent(parent)
                # a group of its own with a guard in it: what an engine starts (a binary) ends with this child
                guard_own_group()
                if limit is not None:
                    _set_address_limit(limit)
                self._serve(req_r, ans_w, limit)
            except MemoryError:   # out of memory where no answer could be built or sent
                code = _EXIT_OUT_OF_MEMORY
            except BaseException:   # noqa: BLE001 - the parent reports the missing answer
                code = 70
            finally:
                os._exit(code)
        os.close(req_r)
        os.close(ans_w)
        self.pid, self.owner, self.requests, self.answers = pid, os.getpid(), req_w, ans_r
        self.forks += 1

    def _serve(self, requests: int, answers: int, limit: int | None) -> None:
        """The child's loop: read a state, plan, answer; return at the end of the requests."""
        while True:
            data, _ = _read_message(requests, None)
            if data is None:
                return
            try:
                answer = ("ok", self.solve(pickle.loads(data)))
            except MemoryError:
                answer = ("memory", "")
            except (PlannerError, PlanError) as exc:
                answer = ("error", str(exc))
            except Exception as exc:   # noqa: BLE001 - reported to the parent as one line
                answer = ("error", f"{self.who} crashed: {type(exc).__name__}: {_first_line(str(exc), '')}")
            retire = answer[0] == "memory" or (
                limit is not None and _address_space() > limit - int(self.memory_mib * _MIB) // 2)
            try:
                out = pickle.dumps((answer, retire), protocol=pickle.HIGHEST_PROTOCOL)
            except MemoryError:
                out, retire = pickle.dumps((("memory", ""), True)), True
            _write_message(answers, out)
            if retire:
                return


@contextlib.contextmanager
def _pddl_files(request: PlanRequest, rerun: bool = False):
    """Yield ``(domain, problem, rename)``: the original files as absolute paths, or files written for the state.

    The files for a state come from the problem's :class:`~olisipo_pgm.planning.state.ReplanTemplate`:
    its domain, written once, and its problem with the state's ``:init``, the bytes unified-planning's
    writer gives for the re-initialised problem, without building that problem.  With ``rerun``
    (from ``:init`` too) the domain is the stricter one of a stochastic planner's rerun
    (:meth:`ReplanTemplate.domain`).
    """
    problem = request.problem
    template = replan_template(problem) if request.state is not None or rerun else None
    if template is None:
        yield os.path.abspath(problem.domain_path), os.path.abspath(problem.problem_path), None
        return
    state = problem.init if request.state is None else request.state
    with tempfile.TemporaryDirectory(prefix="olisipo-") as tmp:
        d, p = os.path.join(tmp, "domain.pddl"), os.path.join(tmp, "problem.pddl")
        for path, text in ((d, template.domain(rerun)), (p, template.problem_text(state))):
            with open(path, "w") as fh:
                fh.write(text)
        yield d, p, template.rename


def _signal_name(returncode: int) -> str:
    """``SIGSEGV`` for a process killed by signal 11 (a negative return code)."""
    import signal

    try:
        return signal.Signals(-returncode).name
    except ValueError:
        return f"signal {-returncode}"


def _tail(proc: subprocess.CompletedProcess) -> str:
    """The last line the process wrote (stderr first), for an error message."""
    return ((proc.stderr or "").strip() or (proc.stdout or "").strip() or "no output").splitlines()[-1].strip()
