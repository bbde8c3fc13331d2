"""The ground-problem cache: what :func:`~olisipo_pgm.pddl.load_problem` made of two files, kept by their contents.

Reading and grounding a problem costs unified-planning's import (about a
second) and its parse (a second or more on a large domain) on every command.
A problem read once is kept, pickled, under a key made of the two files'
bytes and the versions of olisipo_pgm, unified-planning and Python: an edited
file, or an upgrade, is a new key, so nothing stale is read. Only problems that
loaded without error are kept. unified-planning's parse is redone, in the
process that needs it (a planner, a validator), from the files themselves
(:class:`~olisipo_pgm.pddl.loading.ParseLater`).

The folder is ``$OLISIPO_CACHE_DIR``, by default ``$XDG_CACHE_HOME/olisipo_pgm/ground``
(``~/.cache/olisipo_pgm/ground``); ``OLISIPO_CACHE_DIR=off`` (or empty) turns
the cache off. It holds at most :data:`MAX_ENTRIES` problems of at most
:data:`MAX_ENTRY_BYTES` each, the least recently used dropped first. A file
that cannot be read back (truncated, from another version) is a miss and is
removed.
"""

from __future__ import annotations

import hashlib
import os
import pickle
import sys
import tempfile
from pathlib import Path

#: The cache folder's environment variable (``off`` or empty: no cache).
CACHE_ENV = "OLISIPO_CACHE_DIR"
#: Problems kept at most; the least recently used go first.
MAX_ENTRIES = 64
#: A problem whose pickle is larger is not kept.
MAX_ENTRY_BYTES = 64 * 2 ** 20


def cache_dir() -> Path | None:
    """The cache folder, or None when the cache is off."""
    value = os.environ.get(CACHE_ENV)
    if value is not None:
        return None if value.strip().lower() in ("", "off", "0", "no") else Path(value)
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "olisipo_pgm" / "ground"


def cache_key(domain_bytes: bytes, problem_bytes: bytes) -> str:
    """The key of two files' contents under this installation's versions."""
    from importlib.metadata import PackageNotFoundError, version

    from .. import __version__

    try:
        up_version = version("unified_planning")
    except PackageNotFoundError:  # pragma: no cover - a dependency
        up_version = "?"
    h = hashlib.sha256()
    for part in (__version__.encode(), up_version.encode(), sys.version.encode(),
                 domain_bytes, problem_bytes):
        h.update(len(part).to_bytes(8, "little"))
        h.update(part)
    return h.hexdigest()


def read_cached(folder: Path, key: str):
    """The problem kept under ``key``, or None (a miss; an unreadable entry is removed)."""
    path = folder / f"{key}.pickle"
    try:
        with open(path, "rb") as fh:
            problem = pickle.load(fh)
    except FileNotFoundError:
        return None
    except Exception:  # noqa: BLE001 - a truncated or foreign file is a miss, never an error
        path.unlink(missing_ok=True)
        return None
    try:
        os.utime(path)   # recently used
    except OSError:
        pass
    return problem


def write_cached(folder: Path, key: str, problem) -> bool:
    """Keep ``problem`` under ``key`` (atomically); return whether it was kept. Never raises on I/O."""
    try:
        data = pickle.dumps(problem, protocol=pickle.HIGHEST_PROTOCOL)
    except Exception:  # noqa: BLE001 - a problem that cannot be pickled is simply not kept
        return False
    if len(data) > MAX_ENTRY_BYTES:
        return False
    return write_entry(folder, f"{key}.pickle", data, MAX_ENTRIES)


def write_entry(folder: Path, name: str, data: bytes, keep: int) -> bool:
    """Write ``folder/name`` atomically, then keep the ``keep`` most recently written entries of its kind.

    The kind is the name's suffix (``*.pickle``, ``*.json``): the least recently used are dropped
    first.  Never raises on I/O: returns whether the entry was written (a cache that cannot be
    written is no cache, not an error).
    """
    tmp = None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".part")
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, folder / name)
        tmp = None
        entries = sorted(folder.glob(f"*{Path(name).suffix}"), key=lambda p: p.stat().st_mtime, reverse=True)
        for old in entries[keep:]:
            old.unlink(missing_ok=True)
    except OSError:
        return False
    finally:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
    return True
