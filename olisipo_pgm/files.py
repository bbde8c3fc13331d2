"""Files that cannot be half-written, and inputs that must be regular files of a bounded size.

Every file the project writes goes through :func:`atomic_path` or
:func:`write_atomic`: a temporary file in the same folder, fsynced, renamed
over the target.  A full disk (ENOSPC), an exceeded quota (EDQUOT), a
read-only file system (EROFS) or any other failure at any step is one
:class:`~olisipo_pgm.errors.InputError` naming the path, the temporary file
is removed, and the previous file is left as it was.

Every file the project reads as a whole goes through :func:`check_regular`
first: a device, a FIFO, a socket, a folder, a symlink loop
or a file above its size limit is refused in one line before any byte is
read.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path

from .errors import InputError

__all__ = ["TMP_PREFIX", "atomic_path", "write_atomic", "write_failure", "check_regular", "fsync_dir",
           "DEFAULT_INPUT_LIMIT", "FILE_MODE"]

#: Prefix of the temporary files an atomic write makes (a results folder's lock removes stale ones).
TMP_PREFIX = ".olisipo-tmp-"

#: Default size limit of an input file, in bytes (a PDDL file, a plan, a model, traces, trial outcomes).
DEFAULT_INPUT_LIMIT = 1 << 30


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: The mode of a file an atomic write makes: what ``open(path, "w")`` would give
#: (``mkstemp`` makes its files readable by their owner only).
FILE_MODE = 0o666 & ~_umask()

_WHY = {errno.ENOSPC: "no space left on the device", errno.EROFS: "the file system is read-only",
        errno.EACCES: "permission denied", errno.EPERM: "permission denied"}
if hasattr(errno, "EDQUOT"):
    _WHY[errno.EDQUOT] = "the disk quota is exceeded"


def write_failure(exc: OSError, path: str | Path, what: str = "the file",
                  then: str = "the previous file, if any, is unchanged") -> InputError:
    """The one-line error of a failed write of ``path``: ``path: cannot write the file: no space left ...``."""
    why = _WHY.get(exc.errno) or exc.strerror or type(exc).__name__
    return InputError(f"cannot write {what}: {why}; {then}", str(path))


def fsync_dir(folder: str | Path) -> None:
    """Make a rename in ``folder`` durable (where the platform allows opening a folder)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_path(path: str | Path, what: str = "the file") -> Iterator[Path]:
    """Yield a temporary path in ``path``'s folder for a writer that wants a file name; rename it over ``path``.

    The temporary name ends with ``path``'s own name (``.olisipo-tmp-XXXX.fig4_sf3.png``), so
    writers that read the format from the suffix (matplotlib) see the right one.  If the block
    raises, the temporary file is removed and ``path`` keeps its old content.  A symlink at
    ``path`` is replaced by the file, never followed.

    Raises
    ------
    InputError
        If the folder cannot be written, or writing, syncing or renaming fails (a full disk,
        a quota, a read-only file system), naming ``path``.
    """
    path = Path(path)
    if path.is_dir():
        raise InputError(f"is a folder: expected a file name for {what}", str(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=TMP_PREFIX, suffix="." + path.name, dir=path.parent)
    except FileNotFoundError:
        raise InputError(f"cannot write {what}: no such folder", str(path.parent)) from None
    except OSError as exc:
        raise write_failure(exc, path, what) from None
    os.close(fd)
    try:
        yield Path(tmp)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, path)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise write_failure(exc, path, what) from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    fsync_dir(path.parent)


def write_atomic(path: str | Path, text: str | bytes, what: str = "the file") -> None:
    """Replace ``path`` by ``text`` (or bytes) atomically: a temporary file in the same folder, fsynced, renamed.

    A crash at any point leaves either the old file or the new one, never a
    mix or an empty file (the temporary file is removed by the next run in
    that folder, see :func:`olisipo_pgm.results.results_lock`).

    Raises
    ------
    InputError
        If the folder cannot be written or the write fails (see :func:`atomic_path`).

    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> write_atomic(d / "a.txt", "one\\n"); (d / "a.txt").read_text()
    'one\\n'
    """
    data = text.encode() if isinstance(text, str) else text
    with atomic_path(path, what) as tmp:
        fd = os.open(tmp, os.O_WRONLY | os.O_TRUNC)
        try:
            view = memoryview(data)
            while view:
                view = view[os.write(fd, view):]
        finally:
            os.close(fd)


def check_regular(path: str | Path, expected: str = "a file", limit: int | None = DEFAULT_INPUT_LIMIT) -> Path:
    """Refuse ``path`` unless it is a regular file (through symlinks) of at most ``limit`` bytes.

    Raises
    ------
    InputError
        On a missing file, a folder, a device, a FIFO, a socket, a symlink loop or a dangling
        symlink, or a file above ``limit`` (one line naming the path).
    """
    path = Path(path)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        if os.path.islink(path):
            raise InputError(f"is a dangling symlink: expected {expected}", str(path)) from None
        raise InputError(f"no such file: expected {expected}", str(path)) from None
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputError(f"is a symlink loop: expected {expected}", str(path)) from None
        raise InputError(f"cannot read it: {exc.strerror}; expected {expected}", str(path)) from None
    if stat.S_ISDIR(st.st_mode):
        raise InputError(f"is a folder: expected {expected}", str(path))
    if not stat.S_ISREG(st.st_mode):
        kind = ("a character device" if stat.S_ISCHR(st.st_mode) else "a block device" if stat.S_ISBLK(st.st_mode)
                else "a FIFO" if stat.S_ISFIFO(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode)
                else "not a regular file")
        raise InputError(f"is {kind}: expected {expected} (a regular file)", str(path))
    if limit is not None and st.st_size > limit:
        raise InputError(f"is {st.st_size / (1 << 20):.0f} MiB: expected {expected} of at most"
                         f" {limit / (1 << 20):g} MiB", str(path))
    return path
