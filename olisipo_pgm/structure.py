"""The deterministic structure of Π^f's nodes, as PGen and its bounds read it.

PGen (:mod:`olisipo_pgm.search`) works with bit masks: a prefix is its used
nodes, the actions it leaves open and its deterministic state (docs/MODEL.md
section 5: every effect assumed to take place).  What the rest of an order may
still do from such a prefix depends only on these three, and this module
answers the questions the search and its bounds ask about it:

- :meth:`NodeStructure.dead_end`: no completion can be a solution, even in
  the delete relaxation;
- :meth:`NodeStructure.needed`: the unused nodes every completion contains
  (unique achievers, recursively), and :meth:`NodeStructure.fixed_length`:
  whether that is every unused node, so that every completion has the same
  length;
- :meth:`NodeStructure.fact_classes`: which facts' beliefs a completion still
  depends on (docs/MODEL.md section 9.5, merging);
- :meth:`NodeStructure.groups`: the unused nodes split into groups that
  touch disjoint facts (for the layer-price bound, :mod:`olisipo_pgm.layer_bound`).

Everything is exact and cached by its key; nothing here reads probabilities.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from .compiled import CompiledModel
from .pddl import Happening, HappeningKind

__all__ = ["NodeStructure"]

_START, _END, _INSTANT = 0, 1, 2
_CACHE_LIMIT = 1 << 18


def _bits(mask: int):
    """The indices of the set bits of ``mask``, lowest first."""
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


class NodeStructure:
    """Bit-mask facts about the nodes of one Π^f: what each reads, sets, needs.

    Parameters
    ----------
    cm : CompiledModel
    happenings : sequence of Happening
        The happening of each node index (PGen's order of Π^f's nodes).
    action_bits : Mapping[str, int]
        The bit of each action in PGen's open-set masks.

    Attributes
    ----------
    kind, action_bit, cond_pos, add, delete : tuple of int
        Per node: ``0`` start, ``1`` end, ``2`` instantaneous; its action's bit;
        its positive conditions; the facts it makes true and false.
    reads, sets : tuple of int
        Per node: the facts it reads (conditions and, for a start or an end,
        its action's over-all literals) and the facts it has an effect on.
    """

    def __init__(self, cm: CompiledModel, happenings: Sequence[Happening], action_bits: Mapping[str, int]):
        self.cm = cm
        kinds, bits, cond, add, delete, conds, reads, sets = [], [], [], [], [], [], [], []
        for h in happenings:
            c = cm.happening(h)
            kinds.append(_START if h.kind is HappeningKind.START else _END if h.kind is HappeningKind.END
                         else _INSTANT)
            bits.append(action_bits[h.action])
            cond.append(c.cond_pos)
            add.append(c.add)
            delete.append(c.delete)
            # what a needed node needs: its conditions and, for a start, its over-all literals, which
            # PGen checks after its effects (the start's own effects may make them true: then it is
            # their only achiever, or one of several, and nothing more is concluded)
            conds.append(c.conditions + (c.invariants if h.kind is HappeningKind.START else ()))
            r = 0
            for f, _ in (*c.conditions, *c.invariants):   # a start holds them from its layer on
                r |= 1 << f
            w = 0
            for f, _ in c.effects:
                w |= 1 << f
            reads.append(r)
            sets.append(w)
        self.kind, self.action_bit, self.cond_pos = tuple(kinds), tuple(bits), tuple(cond)
        self.add, self.delete, self.reads, self.sets = tuple(add), tuple(delete), tuple(reads), tuple(sets)
        self._conditions = tuple(conds)
        self.n = len(self.kind)
        self.full = (1 << self.n) - 1
        starts: dict[int, int] = {}
        ends: dict[int, int] = {}
        for k in range(self.n):
            if self.kind[k] == _START:
                starts[self.action_bit[k]] = starts.get(self.action_bit[k], 0) | 1 << k
            elif self.kind[k] == _END:
                ends[self.action_bit[k]] = ends.get(self.action_bit[k], 0) | 1 << k
        #: per action bit, the masks of its start and end nodes
        self.starts_of, self.ends_of = starts, ends
        self.goal_mask = 0
        for f, _ in cm.goal:
            self.goal_mask |= 1 << f
        # achievers of each literal (f, v): the nodes whose effects make f = v
        self._achievers: dict[tuple[int, bool], int] = {}
        for k in range(self.n):
            for f in _bits(self.add[k]):
                self._achievers[(f, True)] = self._achievers.get((f, True), 0) | 1 << k
            for f in _bits(self.delete[k] & ~self.add[k]):
                self._achievers[(f, False)] = self._achievers.get((f, False), 0) | 1 << k
        self._dead: dict[tuple[int, int, int], bool] = {}
        self._needed: dict[tuple[int, int, int], int] = {}
        self._classes: dict[int, tuple[int, int]] = {}
        self._groups: dict[int, tuple[tuple[int, int], ...]] = {}

    def dead_end(self, used: int, o: int, s: int) -> bool:
        """Whether no completion of a prefix ending in ``(used, open, state)`` can be a solution.

        The delete relaxation of the deterministic semantics, over the unused
        nodes: from ``s``, a node may fire once its positive conditions are
        reached (negative and over-all conditions, and deletes, are ignored) and,
        for an end, once its action is open or its start has fired; it adds its
        add effects.  A dead end is a state from which this relaxation reaches
        neither every positive goal fact nor, for every open action, an end.
        Every completion is a run of the relaxation, so pruning a dead end is
        exact.
        """
        key = (used, o, s)
        got = self._dead.get(key)
        if got is not None:
            return got
        kind, bit, cond, add = self.kind, self.action_bit, self.cond_pos, self.add
        rest = [k for k in range(self.n) if not used >> k & 1]
        reached = s
        fired_starts = o
        ended = 0
        changed = True
        while changed:
            changed = False
            left = []
            for k in rest:
                if reached & cond[k] != cond[k]:
                    left.append(k)
                    continue
                if kind[k] == _END:
                    if not fired_starts & bit[k]:
                        left.append(k)
                        continue
                    ended |= bit[k]
                elif kind[k] == _START:
                    fired_starts |= bit[k]
                reached |= add[k]
                changed = True
            rest = left
        gpos = self.cm.goal_pos
        got = reached & gpos != gpos or o & ~ended != 0
        if len(self._dead) >= _CACHE_LIMIT:
            self._dead.clear()
        self._dead[key] = got
        return got

    def needed(self, used: int, o: int, s: int) -> int:
        """The unused nodes every solution completing ``(used, open, state)`` contains (a bit mask).

        A node is needed when it is the only unused achiever of a literal that
        is false in the deterministic state and needed later (a goal literal,
        or a condition of a needed node, or an over-all literal of a needed
        start: the deterministic state changes only by effects, so some unused
        node must make it true), when it is the only
        unused end of an open action, or the only unused start (end) of an
        action whose end (start) is needed and that is not open (nothing is
        open at a solution's end).
        """
        key = (used, o, s)
        got = self._needed.get(key)
        if got is not None:
            return got
        rest = self.full & ~used
        need = 0
        todo: list[int] = []

        def one(mask: int) -> int | None:
            mask &= rest
            return mask.bit_length() - 1 if mask and mask & (mask - 1) == 0 else None

        def mark(k: int | None) -> None:
            nonlocal need
            if k is not None and not need >> k & 1:
                need |= 1 << k
                todo.append(k)

        for b in _bits(o):
            mark(one(self.ends_of.get(1 << b, 0)))
        literals = [(f, v) for f, v in self.cm.goal if v is not None]
        while literals or todo:
            while literals:
                f, v = literals.pop()
                if (s >> f & 1) != v:
                    mark(one(self._achievers.get((f, v), 0)))
            while todo:
                k = todo.pop()
                literals.extend(self._conditions[k])
                b = self.action_bit[k]
                if self.kind[k] == _END and not o & b:
                    mark(one(self.starts_of.get(b, 0)))
                elif self.kind[k] == _START:
                    mark(one(self.ends_of.get(b, 0)))
        if len(self._needed) >= _CACHE_LIMIT:
            self._needed.clear()
        self._needed[key] = need
        return need

    def fixed_length(self, used: int, o: int, s: int) -> bool:
        """Whether every solution completing ``(used, open, state)`` uses every unused node.

        Its length is then the number of unused nodes exactly, which lets
        merging fold goal facts into a prefix's value and the layer-price bound
        know the goal's layer.
        """
        return self.needed(used, o, s) == self.full & ~used

    def fact_classes(self, used: int) -> tuple[int, int]:
        """``(live, folded)``: the facts whose belief now a completion of a prefix using ``used`` depends on.

        Only facts some used node read or set (*touched*) are counted: an
        untouched fact has the same belief in every prefix of the same length.
        Of those, *live* facts are read by an unused node (its conditions, or
        the over-all literals of its action) or are goal facts an unused node
        may set; *folded* facts are goal facts no unused node reads or sets:
        they drift to the last layer, so their factor is a function of their
        belief now and of the number of layers left.  A touched fact in
        neither is irrelevant: nothing reads it again.
        """
        got = self._classes.get(used)
        if got is None:
            reads = sets = touched = 0
            for k in range(self.n):
                if used >> k & 1:
                    touched |= self.reads[k] | self.sets[k]
                else:
                    reads |= self.reads[k]
                    sets |= self.sets[k]
            goal = self.goal_mask
            got = ((reads | (goal & sets)) & touched, goal & ~reads & ~sets & touched)
            if len(self._classes) >= _CACHE_LIMIT:
                self._classes.clear()
            self._classes[used] = got
        return got

    def groups(self, used: int) -> tuple[tuple[int, int], ...]:
        """The unused nodes split into groups touching disjoint facts: ``((nodes, facts), ...)``.

        Two unused nodes are in one group when they read or set a common fact or
        belong to one action; ``facts`` are the facts a group's nodes read or
        set.  Groups come in the order of their lowest node.  No fact of one
        group is read or set by a node of another, so the groups' chain factors
        are separate factors of every completion's value (docs/MODEL.md section 3).
        """
        got = self._groups.get(used)
        if got is not None:
            return got
        parent = list(range(self.n))

        def find(x: int) -> int:
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        owner: dict[int, int] = {}     # fact -> a node touching it
        by_action: dict[int, int] = {}
        rest = [k for k in range(self.n) if not used >> k & 1]
        for k in rest:
            for f in _bits(self.reads[k] | self.sets[k]):
                j = owner.setdefault(f, k)
                if j != k:
                    parent[find(j)] = find(k)
            j = by_action.setdefault(self.action_bit[k], k)
            if j != k:
                parent[find(j)] = find(k)
        members: dict[int, list[int]] = {}
        for k in rest:
            members.setdefault(find(k), []).append(k)
        out = []
        for ks in sorted(members.values()):
            nodes = facts = 0
            for k in ks:
                nodes |= 1 << k
                facts |= self.reads[k] | self.sets[k]
            out.append((nodes, facts))
        got = tuple(out)
        if len(self._groups) >= _CACHE_LIMIT:
            self._groups.clear()
        self._groups[used] = got
        return got
