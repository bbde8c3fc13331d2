"""The results store of an experiment: trial outcomes in a JSON-lines file, in a locked folder.

Every finished chunk of trials is appended to ``OUT/trials.jsonl`` and
fsynced, so an interrupt or a failing trial loses nothing already written.  A
results folder is locked for a run (:func:`results_lock`: a second run on it
refuses, naming the holder's pid), its outcomes are keyed by (problem,
dispatcher, trial) and read back without duplicates (:func:`read_outcomes`),
and every rewrite in it is atomic (:func:`write_atomic`).
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import os
import threading
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from .errors import InputError
from .files import TMP_PREFIX, atomic_path, check_regular, write_atomic, write_failure

__all__ = ["TrialOutcome", "LOCK_NAME", "read_outcomes", "atomic_path", "write_atomic", "results_lock"]


@dataclass(frozen=True, slots=True)
class TrialOutcome:
    """The outcome of one trial (one line of the JSON-lines results file).

    Attributes
    ----------
    problem, dispatcher : str
    trial : int
        Index of the trial within its problem.
    success : bool
        The goal holds and nothing executes when the dispatcher stops (docs/MODEL.md §5).
    replans : int
        Planner calls after the first plan (M2).
    happenings : int
        Happenings dispatched, failed attempts included (M3).
    reason : str or None
        Why a failed trial stopped.
    seed : int
        The master seed.
    """

    problem: str
    dispatcher: str
    trial: int
    success: bool
    replans: int
    happenings: int
    reason: str | None = None
    seed: int = 0

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, obj: Mapping[str, Any]) -> TrialOutcome:
        return cls(str(obj["problem"]), str(obj["dispatcher"]), int(obj["trial"]), bool(obj["success"]),
                   int(obj["replans"]), int(obj["happenings"]), obj.get("reason"), int(obj.get("seed", 0)))





#: The lock file of a results folder (held with ``fcntl.flock`` for a whole run; holds the pid).
LOCK_NAME = ".olisipo-lock"

#: Bytes of the lock file's content: the holder's pid, a newline, spaces.
_LOCK_WIDTH = 16

# Results folders this process holds the lock of: resolved path -> [fd, depth].
_HELD: dict[str, list[int]] = {}
_HELD_LOCK = threading.Lock()


def _outcome_key(o: TrialOutcome) -> tuple[str, str, int]:
    return (o.problem, o.dispatcher, o.trial)


def read_outcomes(path: str | Path) -> list[TrialOutcome]:
    """Read a JSON-lines results file, one outcome per (problem, dispatcher, trial).

    A truncated last line (an interrupted write) is ignored.  A line that
    repeats an earlier outcome exactly is dropped; two lines that give the
    same trial different outcomes are an error.

    Parameters
    ----------
    path : str or Path
        The ``trials.jsonl`` file; a missing file holds no outcomes.

    Returns
    -------
    list of TrialOutcome
        In the order of their first line.

    Raises
    ------
    InputError
        On a malformed line other than the last, on conflicting duplicates
        (naming both line numbers), or when the path cannot be read (a folder).
    """
    path = Path(path)
    out: list[TrialOutcome] = []
    if not path.exists() and not path.is_symlink():
        return out
    if path.is_dir():
        raise InputError("is a folder: expected the results file (JSON lines) there", str(path))
    check_regular(path, "the results file (JSON lines)")   # not /dev/zero, a FIFO, a loop: read to no end
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the results file: {getattr(exc, 'strerror', None) or exc}",
                         str(path)) from None
    lines = text.splitlines()
    seen: dict[tuple[str, str, int], tuple[int, TrialOutcome]] = {}
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            o = TrialOutcome.from_json(json.loads(line))
        except (json.JSONDecodeError, KeyError, TypeError, ValueError, AttributeError) as exc:
            if n == len(lines):
                break  # the last line of an interrupted run
            raise InputError(f"expected one trial outcome (JSON) per line, found {line[:60]!r}: {exc}",
                             str(path), n) from None
        key = _outcome_key(o)
        first = seen.get(key)
        if first is None:
            seen[key] = (n, o)
            out.append(o)
        elif first[1] != o:
            raise InputError(f"trial {key[2]} of {key[1]} on {key[0]} has two different outcomes, on lines"
                             f" {first[0]} and {n}: expected one outcome per (problem, dispatcher, trial)",
                             str(path), n)
    return out


def _prepare_folder(outdir: Path) -> None:
    if outdir.is_symlink() and not outdir.exists():   # mkdir would say "File exists"
        try:
            os.stat(outdir)
        except OSError as exc:
            kind = "a symlink loop" if exc.errno == errno.ELOOP else "a dangling symlink"
            raise InputError(f"is {kind}: expected a results folder (--out DIR)", str(outdir)) from None
    if outdir.exists() and not outdir.is_dir():
        raise InputError("is a file: expected a results folder (--out DIR)", str(outdir))
    try:
        outdir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the results folder: {exc.strerror}", str(outdir)) from None


@contextlib.contextmanager
def results_lock(out: str | Path) -> Iterator[Path]:
    """Hold the exclusive lock of a results folder (created if missing) for the ``with`` block.

    The lock is ``fcntl.flock`` on ``OUT/.olisipo-lock``, which records the
    holder's pid.  The kernel releases it when its process ends, however it
    ends, so a lock file left by a dead process is simply taken over.  The
    same process may nest the lock (the command line holds it around the
    run and the report).  Temporary files an interrupted rewrite left are
    removed once the lock is held.

    Yields
    ------
    Path
        The folder.

    Raises
    ------
    InputError
        If ``out`` is a file, cannot be created or written, or another process
        holds the lock (its pid named).
    """
    outdir = Path(out)
    _prepare_folder(outdir)
    key = os.path.realpath(outdir)
    with _HELD_LOCK:
        held = _HELD.get(key)
        if held is not None:
            held[1] += 1
    if held is not None:
        try:
            yield outdir
        finally:
            with _HELD_LOCK:
                held[1] -= 1
        return
    lock_path = outdir / LOCK_NAME
    try:
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o644)
    except IsADirectoryError:
        raise InputError("is a folder: expected the results folder's lock file there", str(lock_path)) from None
    except OSError as exc:
        raise InputError(f"cannot write in the results folder: {exc.strerror}", str(outdir)) from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        try:
            pid = os.pread(fd, 64, 0).decode(errors="replace").strip() or "unknown"
        finally:
            os.close(fd)
        raise InputError(f"another run (pid {pid}) is using this results folder: wait for it to end or"
                         " choose another --out", str(outdir)) from None
    except OSError as exc:
        os.close(fd)
        raise InputError(f"cannot lock the results folder: {exc.strerror}", str(outdir)) from None
    try:
        # The pid in one write of a fixed width, then the length cut to it: the file never reads empty
        # or mixed with an earlier holder's pid (readers strip the padding).
        try:
            os.pwrite(fd, f"{os.getpid()}\n".ljust(_LOCK_WIDTH).encode(), 0)
            os.ftruncate(fd, _LOCK_WIDTH)
        except OSError as exc:
            raise write_failure(exc, lock_path, "the results folder's lock") from None
        with _HELD_LOCK:
            _HELD[key] = [fd, 1]
        for stale in outdir.glob(TMP_PREFIX + "*"):
            with contextlib.suppress(OSError):
                stale.unlink()
        yield outdir
    finally:
        with _HELD_LOCK:
            _HELD.pop(key, None)
        os.close(fd)   # releases the flock


def _read_settings(meta_path: Path) -> dict[str, Any] | None:
    """The settings a results folder was made with (None without ``settings.json``)."""
    if not meta_path.exists() and not meta_path.is_symlink():
        return None
    check_regular(meta_path, "the results' settings (JSON)")
    try:
        text = meta_path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the results' settings: {getattr(exc, 'strerror', None) or exc}",
                         str(meta_path)) from None
    try:
        prev = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"expected the settings of the results as a JSON object, found {exc.msg.lower()}"
                         " (a damaged file: restore it, or pass --overwrite to start afresh)",
                         str(meta_path), exc.lineno, exc.colno) from None
    if not isinstance(prev, dict):
        raise InputError(f"expected the settings of the results as a JSON object, found"
                         f" {type(prev).__name__}", str(meta_path))
    return prev


class _ResultsWriter:
    """Append outcomes to ``trials.jsonl``, one line per key, each batch fsynced."""

    def __init__(self, path: Path, kept: Iterable[TrialOutcome], resume: bool):
        self.path = path
        self.written: dict[tuple[str, str, int], TrialOutcome] = {}
        if resume:
            kept = list(kept)
            # Keep the valid outcomes, drop anything else (a truncated last line, duplicates):
            # a new file, renamed over the old one, so a crash here loses nothing.
            write_atomic(path, "".join(json.dumps(o.to_json()) + "\n" for o in kept))
            self.written.update((_outcome_key(o), o) for o in kept)
        else:
            write_atomic(path, "")
        try:
            self.fd: int | None = os.open(path, os.O_WRONLY | os.O_APPEND)
        except OSError as exc:
            raise write_failure(exc, path, "the trial outcomes") from None

    def append(self, rows: Iterable[Mapping[str, Any]]) -> list[TrialOutcome]:
        """Append the rows not written yet; return them as outcomes."""
        new = []
        lines = []
        for r in rows:
            o = TrialOutcome.from_json(r)
            old = self.written.get(_outcome_key(o))
            if old is not None:
                if old != o:   # the same seed gives the same trial: a difference is a bug
                    raise RuntimeError(f"trial {_outcome_key(o)} ran twice with different outcomes:"
                                       f" {old} and {o}")
                continue
            self.written[_outcome_key(o)] = o
            new.append(o)
            lines.append(json.dumps(o.to_json()) + "\n")
        if lines:
            try:
                view = memoryview("".join(lines).encode())
                while view:
                    view = view[os.write(self.fd, view):]
                os.fsync(self.fd)
            except OSError as exc:   # a full disk: what is written stays, at most a torn last line
                raise write_failure(exc, self.path, "the trial outcomes", "the outcomes written so far are kept:"
                                    " make room and run the same command with --resume") from None
        return new

    def close(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None
