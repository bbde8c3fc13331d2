"""One cache for values computed from immutable objects, keyed by the objects' identity.

Problems, models and planners are immutable and hashed slowly (or not at all),
so the tables compiled from them (the model's arithmetic, the world's tables,
the ceiling's, olisipo-plus's choices) are cached by ``id``.  An entry keeps
the objects themselves, so an id is never reused while its entry exists, and a
hit is checked to be the very same objects.

Examples
--------
>>> cache = IdentityCache(2)
>>> a, b = object(), object()
>>> cache.get_or_make((a,), ("k",), lambda: 1), cache.get_or_make((a,), ("k",), lambda: 2)
(1, 1)
>>> cache.put((b,), (), 3); cache.put((a,), (), 4); len(cache)   # the least recently used goes
2
>>> cache.get((a,), ("k",)) is None
True
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Any

__all__ = ["IdentityCache"]


class IdentityCache:
    """A least-recently-used cache keyed by the identity of some objects and a hashable key.

    Not locked: callers whose entries are shared by threads hold their own lock
    (olisipo-plus does); a lost race only computes a value twice.

    Parameters
    ----------
    size : int
        Entries kept; the least recently used one goes beyond it.
    """

    __slots__ = ("size", "_d")

    def __init__(self, size: int):
        self.size = int(size)
        self._d: OrderedDict[tuple, tuple[tuple, Any]] = OrderedDict()

    def get(self, refs: tuple, key: Hashable = ()) -> Any:
        """The value stored for ``(refs, key)``, or None."""
        k = (tuple(map(id, refs)), key)
        hit = self._d.get(k)
        if hit is None or not all(x is y for x, y in zip(hit[0], refs)):
            return None
        self._d.move_to_end(k)
        return hit[1]

    def put(self, refs: tuple, key: Hashable, value: Any) -> None:
        """Store ``value`` for ``(refs, key)``, keeping ``refs`` alive while it is stored."""
        self._d[(tuple(map(id, refs)), key)] = (refs, value)
        self._d.move_to_end((tuple(map(id, refs)), key))
        while len(self._d) > self.size:
            self._d.popitem(last=False)

    def get_or_make(self, refs: tuple, key: Hashable, make: Callable[[], Any]) -> Any:
        """The value stored for ``(refs, key)``, made by ``make()`` and stored on a miss."""
        value = self.get(refs, key)
        if value is None:
            value = make()
            self.put(refs, key, value)
        return value

    def clear(self) -> None:
        """Forget every entry."""
        self._d.clear()

    def __len__(self) -> int:
        return len(self._d)
