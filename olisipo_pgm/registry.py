"""One registry mechanism: named entries whose targets are imported on first use.

The dispatchers (:data:`olisipo_pgm.dispatch.DISPATCHERS`), the plan sources
(:data:`olisipo_pgm.planning.PLANNERS`) and the exact inference methods
(:data:`olisipo_pgm.exact.METHODS`) are each a :class:`Registry`: a read-only
mapping, in registration order, from a name to a frozen :class:`Entry`.  An
entry names its object by a ``"package.module:attribute"`` target that is
imported only when the object is first needed, as unified-planning's engine
factory does, so that listing a registry imports no search engine, solver or
optional dependency.

Entries registered outside the package (a *plug-in*: a dispatcher or planner
of the user's own module) must reach every worker of a parallel or Dask
experiment, whose processes import the package but not the user's module.
:meth:`Registry.plugins` returns them as picklable :class:`Plugin` records;
the experiment sends those with every task and :func:`adopt` registers them in
the worker, whose first use of the entry then imports the target's module there.

Examples
--------
>>> colours = Registry("colour", "my_package.colours:COLOURS")
>>> colours.register(Entry("text", "builtins:str", "a colour by name"))
Entry(name='text', target='builtins:str', summary='a colour by name')
>>> list(colours), colours["text"].resolve()
(['text'], <class 'str'>)
>>> colours.lookup("blue")
Traceback (most recent call last):
...
olisipo_pgm.errors.InputError: unknown colour 'blue': expected one of text
"""

from __future__ import annotations

import importlib
import sys
import threading
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Generic, TypeVar

from .errors import InputError

__all__ = ["Entry", "Registry", "Plugin", "resolve_target", "check_target", "adopt", "PACKAGE"]

#: The package's own modules; an entry whose target lies elsewhere is a plug-in.
PACKAGE = "olisipo_pgm"


def check_target(target: str) -> tuple[str, str]:
    """Split ``"package.module:attribute"`` into its module and attribute, or raise ValueError.

    A target in ``__main__`` is refused: worker processes have another main
    module, so they could not import it.

    >>> check_target("olisipo_pgm.baselines:EsterelDispatcher")
    ('olisipo_pgm.baselines', 'EsterelDispatcher')
    >>> check_target("__main__:Mine")   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: target '__main__:Mine' is in the main script: define it in a module of its own ...
    """
    module, sep, attr = str(target).partition(":")
    if not sep or not module or not attr or ":" in attr:
        raise ValueError(f"target {target!r}: expected 'package.module:attribute'")
    if module == "__main__":
        raise ValueError(f"target {target!r} is in the main script: define it in a module of its own"
                         " (workers import the target by its module's name)")
    return module, attr


def resolve_target(target: str) -> Any:
    """Import the module of ``"package.module:attribute"`` and return the attribute (dots descend).

    >>> resolve_target("olisipo_pgm.registry:Registry.lookup").__name__
    'lookup'
    """
    module, attr = check_target(target)
    obj: Any = importlib.import_module(module)
    for part in attr.split("."):
        obj = getattr(obj, part)
    return obj


@dataclass(frozen=True, slots=True)
class Entry:
    """A registry entry: a name, where its object lives, and one line that says what it is.

    Attributes
    ----------
    name : str
    target : str
        ``"package.module:attribute"``, imported on first use (:meth:`resolve`).
    summary : str
        One line for help texts and the README.
    """

    name: str
    target: str
    summary: str

    def resolve(self) -> Any:
        """Import and return the target."""
        return resolve_target(self.target)

    def conflicts(self, other: Entry) -> bool:
        """Return whether ``other`` names a different object under the same name.

        The same target registered again (with another summary, say) is no conflict.
        """
        return self.target != other.target

    @property
    def plugin(self) -> bool:
        """Whether the target lies outside the package (a plug-in, sent to workers)."""
        module = self.target.partition(":")[0]
        return module != PACKAGE and not module.startswith(PACKAGE + ".")


E = TypeVar("E", bound=Entry)


@dataclass(frozen=True, slots=True)
class Plugin:
    """A plug-in entry and the registry it belongs to, as sent with an experiment's tasks.

    ``home`` is the registry's own target (``"olisipo_pgm.dispatch:DISPATCHERS"``),
    so that a worker imports the registry's module before registering the entry;
    ``root`` is the folder the target's module was imported from here (None if
    it was not imported), which a worker adds to its ``sys.path`` when missing: a
    pool's workers keep the path they started with.
    """

    home: str
    entry: Entry
    root: str | None = None


def _import_root(module: str) -> str | None:
    """The ``sys.path`` folder from which ``module`` (``a.b.c``) was imported in this process, or None."""
    mod = sys.modules.get(module)
    path = getattr(mod, "__file__", None)
    if not path:
        return None
    p = Path(path).resolve().parent
    for _ in range(module.count(".") + (Path(path).name == "__init__.py")):
        p = p.parent
    return str(p)


class Registry(Mapping[str, E], Generic[E]):
    """A read-only mapping from names to entries, in registration order, with one way to add to it.

    Parameters
    ----------
    kind : str
        What an entry is (``"dispatcher"``), for messages.
    home : str
        The target of this registry itself (``"olisipo_pgm.dispatch:DISPATCHERS"``),
        by which workers find it (:class:`Plugin`).
    conflict : type of Exception
        Raised by :meth:`register` when a name is taken by another target.
    unknown : type of Exception
        Raised by :meth:`lookup` for an unknown name.
    """

    def __init__(self, kind: str, home: str, conflict: type[Exception] = ValueError,
                 unknown: type[Exception] = InputError):
        check_target(home)
        self.kind = kind
        self.home = home
        self._conflict = conflict
        self._unknown = unknown
        self._entries: dict[str, E] = {}
        self._lock = threading.Lock()

    def register(self, entry: E) -> E:
        """Add ``entry``; the same target under the same name again replaces it (a new summary).

        Raises
        ------
        ValueError (or the registry's ``conflict`` class)
            If the name is taken by another target, or the target is malformed
            or in ``__main__``.
        """
        try:
            check_target(entry.target)
        except ValueError as exc:
            raise self._conflict(f"{self.kind} {entry.name!r}: {exc}") from None
        with self._lock:
            old = self._entries.get(entry.name)
            if old is not None and old.conflicts(entry):
                raise self._conflict(f"{self.kind} name {entry.name!r} is taken by {old.target}")
            self._entries[entry.name] = entry
        return entry

    def unregister(self, name: str) -> None:
        """Remove ``name`` (a test's or a session's own entry); absent names are ignored."""
        with self._lock:
            self._entries.pop(name, None)

    def lookup(self, name: str) -> E:
        """Return the entry of ``name``, or raise the registry's ``unknown`` error naming the choices."""
        entry = self._entries.get(name)
        if entry is None:
            raise self._unknown(f"unknown {self.kind} {name!r}: expected one of {', '.join(self._entries)}")
        return entry

    def plugins(self, names: Iterable[str]) -> tuple[Plugin, ...]:
        """The entries among ``names`` that are plug-ins, ready to send to workers (unknown names skipped)."""
        out = []
        for n in dict.fromkeys(names):
            entry = self._entries.get(n)
            if entry is not None and entry.plugin:
                out.append(Plugin(self.home, entry, _import_root(entry.target.partition(":")[0])))
        return tuple(out)

    def adopt(self, entry: E) -> None:
        """Register ``entry`` in a worker, from a :class:`Plugin` of a task.

        The task's entry is what the parent's registry holds now, so it replaces
        a plug-in of the same name that this worker adopted for an earlier run
        (a pool's workers outlive runs); a built-in entry is never replaced.

        Raises
        ------
        ValueError (or the registry's ``conflict`` class)
            If ``entry`` names a built-in entry's name with another target.
        """
        with self._lock:
            old = self._entries.get(entry.name)
            if old is not None and old.conflicts(entry) and not old.plugin:
                raise self._conflict(f"{self.kind} name {entry.name!r} is taken by {old.target} in this process")
            if old is None or old.conflicts(entry):
                check_target(entry.target)
                self._entries[entry.name] = entry

    def __getitem__(self, name: str) -> E:
        return self._entries[name]

    def __iter__(self) -> Iterator[str]:
        return iter(tuple(self._entries))

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __repr__(self) -> str:
        return f"{self.home.rpartition(':')[2]}({', '.join(self._entries)})"


def adopt(plugins: Iterable[Plugin]) -> None:
    """Register every plug-in in the registry it belongs to (what a worker does before its trials)."""
    for p in plugins:
        if p.root is not None and p.root not in sys.path and Path(p.root).is_dir():
            sys.path.append(p.root)
        resolve_target(p.home).adopt(p.entry)

