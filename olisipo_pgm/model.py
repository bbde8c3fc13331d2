"""The probability model of docs/MODEL.md sections 2 and 6, and its two file formats.

A :class:`ProbabilityModel` answers ``success(a)``, ``effect(a, f)``,
``appear(f)``, ``disappear(f)`` and ``belief(f)`` for one ground problem.  It is
read from YAML (the project's format) or from the original experiments' text
format; both are validated against the problem, and every error names the file,
the line and the key.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> m = load_model(b.model, problem)
>>> m.success("(go_maintain_machine m1)"), m.effect("(go_maintain_machine m1)", "(machine_is_maintained m1)")
(0.75, 0.85)
>>> m.disappear("(machine_is_working m3)"), m.appear("(machine_is_working m3)")
(0.08, 0.0)
>>> m.belief("(machine_is_working m1)"), m.belief("(machine_is_maintained m1)")
(1.0, 0.0)
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

import yaml

from .errors import ModelError
from .pddl import GroundProblem, parse_fact, read_text_file

__all__ = ["ProbabilityModel", "load_model", "parse_model_text", "parse_model_yaml", "dump_model_yaml",
           "UniqueKeyLoader", "DuplicateKeyError"]


@dataclass(frozen=True, slots=True)
class ProbabilityModel:
    """Ground probabilities for one problem; anything not given takes docs/MODEL.md's default.

    Attributes
    ----------
    successes : Mapping[str, float]
        ``success(a)`` by ground action (default 1).
    effects : Mapping[tuple[str, str], float]
        ``effect(a, f)`` by (ground action, fact) (default 1).
    appears, disappears : Mapping[str, float]
        Spontaneous change per layer by fact (default 0).
    initial : Mapping[str, float]
        Overrides of the layer-0 belief (default: 1 for a fact in ``:init``, else 0).
    init : frozenset of str
        The problem's ``:init``.
    source : str or None
        The file it was read from.
    """

    successes: Mapping[str, float] = field(default_factory=dict)
    effects: Mapping[tuple[str, str], float] = field(default_factory=dict)
    appears: Mapping[str, float] = field(default_factory=dict)
    disappears: Mapping[str, float] = field(default_factory=dict)
    initial: Mapping[str, float] = field(default_factory=dict)
    init: frozenset[str] = frozenset()
    source: str | None = None

    @classmethod
    def default(cls, problem: GroundProblem) -> ProbabilityModel:
        """The deterministic model: every happening and effect succeeds, nothing changes on its own."""
        return cls(init=problem.init)

    def success(self, action: str) -> float:
        """Probability that a start (or instantaneous action) succeeds when its conditions hold."""
        return self.successes.get(action, 1.0)

    def effect(self, action: str, fact: str) -> float:
        """Probability that an effect of ``action`` on ``fact`` takes place, given the happening succeeded."""
        return self.effects.get((action, fact), 1.0)

    def appear(self, fact: str) -> float:
        """Probability that ``fact`` goes false -> true in one layer on its own."""
        return self.appears.get(fact, 0.0)

    def disappear(self, fact: str) -> float:
        """Probability that ``fact`` goes true -> false in one layer on its own."""
        return self.disappears.get(fact, 0.0)

    def belief(self, fact: str) -> float:
        """Probability that ``fact`` is true at layer 0 of a plan made from ``:init``."""
        if fact in self.initial:
            return self.initial[fact]
        return 1.0 if fact in self.init else 0.0

    def initial_belief(self, facts: Iterable[str]) -> dict[str, float]:
        """The layer-0 belief of every fact in ``facts`` (for a plan made from ``:init``)."""
        return {f: self.belief(f) for f in facts}

    def is_deterministic(self) -> bool:
        """Return whether every probability is 0 or 1 (then the DBN is the deterministic semantics)."""
        vals = [*self.successes.values(), *self.effects.values(), *self.appears.values(),
                *self.disappears.values(), *self.initial.values()]
        return all(v in (0.0, 1.0) for v in vals)


def belief_from_state(state: Iterable[str], facts: Iterable[str]) -> dict[str, float]:
    """The certain belief of a fully observed state: 1 for a true fact, 0 otherwise."""
    true = set(state)
    return {f: 1.0 if f in true else 0.0 for f in facts}


__all__.append("belief_from_state")


# ------------------------------------------------------------------------------------------------
# Resolution of predicate / schema entries to ground entries
# ------------------------------------------------------------------------------------------------


def world_actions(problem: GroundProblem, model: ProbabilityModel) -> list:
    r"""The ground actions the world of ``model`` can ever enable, sorted by name.

    Grounding keeps the actions relaxed reachability reaches from ``:init``
    (:mod:`olisipo_pgm.pddl.grounding`). The world can also make true a fact
    that reachability did not reach: one that ``appear``\ s, or one with a
    positive layer-0 belief. The actions reachable from those facts too are
    added here, so that whatever iterates over "every action" (the exact
    ceiling, olisipo-plus's rollouts) sees each one the world may enable.
    Without such facts this is ``list(problem.actions.values())``.
    """
    return _reachable_with(problem, (*model.appears, *(f for f, v in model.initial.items() if v > 0)))


def _reachable_with(problem: GroundProblem, maybe_true: Iterable[str]) -> list:
    """The actions reachable from ``:init`` together with ``maybe_true`` (facts the world may make true)."""
    acts = problem.actions
    reached = problem.reachable_facts
    if reached is None:
        return list(acts.values())
    outside = {f for f in maybe_true if f not in reached}
    return acts.widen(outside) if outside else list(acts.values())


class _Builder:
    """Accumulate entries, with ground entries overriding predicate / schema ones field by field."""

    def __init__(self, problem: GroundProblem, path: str):
        self.problem = problem
        self.path = path
        self.fact_general: dict[str, dict[str, float]] = {}
        self.fact_ground: dict[str, dict[str, float]] = {}
        self.act_general: dict[str, dict[str, Any]] = {}
        self.act_ground: dict[str, dict[str, Any]] = {}
        self.initial: dict[str, float] = {}

    def error(self, msg: str, line: int | None = None, col: int | None = None) -> ModelError:
        return ModelError(msg, self.path, line, col)

    def prob(self, value: Any, what: str, line: int | None, col: int | None = None) -> float:
        if isinstance(value, bool):  # YAML true/false are not probabilities (float(True) would be 1)
            raise self.error(f"{what}: expected a probability in [0, 1], found {value!r}", line, col)
        if not isinstance(value, (int, float)):
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise self.error(f"{what}: expected a probability in [0, 1], found {value!r}",
                                 line, col) from None
        v = float(value)
        if not (0.0 <= v <= 1.0) or math.isnan(v):
            raise self.error(f"{what}: expected a probability in [0, 1], found {value!r}", line, col)
        return v

    def fact_key(self, key: str, line: int | None, col: int | None = None) -> tuple[str, bool]:
        """Return (canonical key, is_ground) for a predicate name or a fact."""
        k = str(key).strip()
        if "(" in k or "#" in k:
            try:
                f = parse_fact(k)
            except ValueError:
                raise self.error(f"expected a predicate or a fact, found {key!r}", line, col) from None
            if f not in self.problem.fact_index:
                raise self.error(f"unknown fact {f} (key {key!r})", line, col)
            return f, True
        if k.lower() not in self.problem.predicates:
            raise self.error(f"unknown predicate {key!r}; the domain has "
                             + ", ".join(sorted(self.problem.predicates)), line, col)
        return k.lower(), False

    def action_key(self, key: str, line: int | None, col: int | None = None) -> tuple[str, bool]:
        k = str(key).strip()
        if "(" in k or "#" in k:
            try:
                a = parse_fact(k)
            except ValueError:
                raise self.error(f"expected an action schema or a ground action, found {key!r}",
                                 line, col) from None
            if a not in self.problem.actions:
                raise self.error(f"unknown action {a} (key {key!r})", line, col)
            return a, True
        if k.lower() not in self.problem.schemas:
            raise self.error(f"unknown action {key!r}; the domain has "
                             + ", ".join(sorted(self.problem.schemas)), line, col)
        return k.lower(), False

    def effect_key(self, action_key: str, ground: bool, key: str, line: int | None,
                   col: int | None = None) -> str:
        k, is_fact = self.fact_key(key, line, col)
        acts = [self.problem.actions[action_key]] if ground else [
            a for a in self.problem.actions.values() if a.schema == action_key]
        affected = {lit.fact for a in acts for lit in (*a.start_effects, *a.end_effects)}
        if is_fact:
            ok = k in affected
        else:
            ok = any(f == f"({k})" or f.startswith(f"({k} ") for f in affected)
        if not ok and not ground and hasattr(self.problem.actions, "effect_predicates"):
            # the schema's instances grounding left out (unreachable) may still affect it
            ok = (k[1:-1].split(" ", 1)[0] if is_fact else k) in self.problem.actions.effect_predicates(action_key)
        if not ok:
            raise self.error(f"action {action_key} has no effect on {k!r}", line, col)
        return k

    def _actions(self, appears: Mapping[str, float]) -> list:
        """The actions the model's tables cover: every reachable one, those reachable from a fact the world
        may make true (``appear``, a layer-0 belief) that grounding left out, and every ground key."""
        acts = self.problem.actions
        maybe_true = (*appears, *(f for f, v in self.initial.items() if v > 0))
        found = {a.name: a for a in _reachable_with(self.problem, maybe_true)}
        for name in self.act_ground:
            if name not in found:
                found[name] = acts[name]
        return [found[n] for n in sorted(found)]

    def build(self) -> ProbabilityModel:
        p = self.problem
        appears: dict[str, float] = {}
        disappears: dict[str, float] = {}
        for f in p.facts:
            pred = f[1:-1].split(" ", 1)[0]
            entry = {**self.fact_general.get(pred, {}), **self.fact_ground.get(f, {})}
            if entry.get("appear", 0.0) != 0.0:
                appears[f] = entry["appear"]
            if entry.get("disappear", 0.0) != 0.0:
                disappears[f] = entry["disappear"]
        successes: dict[str, float] = {}
        effects: dict[tuple[str, str], float] = {}
        for a in self._actions(appears):
            gen = self.act_general.get(a.schema, {})
            gnd = self.act_ground.get(a.name, {})
            if "success" in gnd or "success" in gen:
                s = gnd.get("success", gen.get("success"))
                if s != 1.0:
                    successes[a.name] = s
            gnd_e, gen_e = gnd.get("effects", {}), gen.get("effects", {})
            if gnd_e or gen_e:
                for lit in (*a.start_effects, *a.end_effects):
                    pred = lit.fact[1:-1].split(" ", 1)[0]
                    # Ground action over schema; within one entry, a fact key over a predicate key.
                    for table, key in ((gnd_e, lit.fact), (gnd_e, pred), (gen_e, lit.fact), (gen_e, pred)):
                        if key in table:
                            if table[key] != 1.0:
                                effects[(a.name, lit.fact)] = table[key]
                            break
        return ProbabilityModel(
            successes=MappingProxyType(successes),
            effects=MappingProxyType(effects),
            appears=MappingProxyType(appears),
            disappears=MappingProxyType(disappears),
            initial=MappingProxyType(dict(self.initial)),
            init=p.init,
            source=self.path,
        )


# ------------------------------------------------------------------------------------------------
# YAML
# ------------------------------------------------------------------------------------------------


def _mark(node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


class DuplicateKeyError(yaml.YAMLError):
    """A YAML mapping gives one key twice (PyYAML would keep the last value silently)."""

    def __init__(self, key: str, first, second):
        super().__init__(f"duplicate key {key!r}")
        self.key = key
        self.first = first      # the yaml Mark of the first occurrence
        self.second = second


class UniqueKeyLoader(yaml.SafeLoader):
    r"""A safe YAML loader that refuses a mapping with a key given twice, naming both lines.

    >>> yaml.load("a: 1\nb: 2\na: 3\n", Loader=UniqueKeyLoader)
    Traceback (most recent call last):
    ...
    olisipo_pgm.model.DuplicateKeyError: duplicate key 'a'
    """

    def compose_mapping_node(self, anchor):
        node = super().compose_mapping_node(anchor)
        seen: dict[Any, Any] = {}
        for knode, _ in node.value:
            if not isinstance(knode, yaml.ScalarNode):
                continue
            key = knode.value
            if key in seen:
                raise DuplicateKeyError(key, seen[key].start_mark, knode.start_mark)
            seen[key] = knode
        return node


def _check_unique_keys(root) -> None:
    """Raise :class:`DuplicateKeyError` as :class:`UniqueKeyLoader` would, on a composed tree.

    Mappings are checked in the order the Python composer completes them
    (children before their parent, left to right), so the first duplicate
    reported is the same.  Iterative, and each node once (aliases share nodes).
    """
    if root is None:
        return
    seen_nodes: set[int] = set()
    stack: list[tuple[Any, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        if done:
            seen: dict[Any, Any] = {}
            for knode, _ in node.value:
                if not isinstance(knode, yaml.ScalarNode):
                    continue
                if knode.value in seen:
                    raise DuplicateKeyError(knode.value, seen[knode.value].start_mark, knode.start_mark)
                seen[knode.value] = knode
            continue
        if id(node) in seen_nodes or isinstance(node, yaml.ScalarNode):
            continue
        seen_nodes.add(id(node))
        if isinstance(node, yaml.MappingNode):
            stack.append((node, True))
            children = [n for pair in node.value for n in pair]
        else:
            children = list(node.value)
        stack.extend((c, False) for c in reversed(children))


def _compose(text: str):
    """Compose a YAML document into nodes, refusing duplicate keys.

    With libyaml (PyYAML's C extension) composition takes a tenth of the time
    of the Python composer (8 s against 0.9 s on a 13,000-line Floortile or
    ZenoTravel probability file on the shared machine); the keys are then
    checked by :func:`_check_unique_keys`.  A document libyaml refuses is
    composed again by the Python loader, so that errors keep its words and places.
    """
    loader = getattr(yaml, "CSafeLoader", None)
    if loader is None:
        return yaml.compose(text, Loader=UniqueKeyLoader)
    try:
        root = yaml.compose(text, Loader=loader)
    except yaml.YAMLError:
        return yaml.compose(text, Loader=UniqueKeyLoader)
    _check_unique_keys(root)
    return root


@functools.lru_cache(maxsize=4096)
def _scalar_value(text: str) -> Any:
    """A scalar's text read as YAML (probabilities repeat, so each text is read once)."""
    return yaml.safe_load(text)


def _once(b: _Builder, seen: dict, key: Any, what: str, line: int | None, col: int | None) -> None:
    """Refuse a key already given in the same section (after canonicalisation), naming both places."""
    if key in seen:
        first = seen[key]
        raise b.error(f"{what}: {key if isinstance(key, str) else key[0]!r} given twice, first on line {first[0]}"
                      f" column {first[1]}: expected each key once", line, col)
    seen[key] = (line, col)


def _mapping(b: _Builder, node, what: str) -> list[tuple[Any, Any]]:
    if isinstance(node, yaml.ScalarNode) and node.value in ("", "~", "null"):
        return []
    if not isinstance(node, yaml.MappingNode):
        raise b.error(f"{what}: expected a mapping, found {node.id}", *_mark(node))
    return node.value


def _scalar(b: _Builder, node, what: str) -> Any:
    if not isinstance(node, yaml.ScalarNode):
        raise b.error(f"{what}: expected a number, found a {node.id}", *_mark(node))
    return _scalar_value(node.value) if node.value else None


def _yaml_problem(exc: yaml.YAMLError) -> str:
    """PyYAML's complaint in one line (a ReaderError spreads its own over two)."""
    if isinstance(exc, yaml.reader.ReaderError):
        return f"unacceptable character #x{exc.character:04x}: expected printable text"
    return " ".join(str(getattr(exc, "problem", None) or exc).split())


def _yaml_position(exc: yaml.YAMLError, text: str) -> tuple[int | None, int | None]:
    """1-based line and column of a YAML error (a ReaderError has only a character position)."""
    mark = getattr(exc, "problem_mark", None)
    if mark is not None:
        return mark.line + 1, mark.column + 1
    pos = getattr(exc, "position", None)
    if pos is None:
        return None, None
    head = text[:pos]
    return head.count("\n") + 1, pos - (head.rfind("\n") + 1) + 1


def parse_model_yaml(text: str, problem: GroundProblem, path: str = "<yaml>") -> ProbabilityModel:
    """Read a probability model in the YAML format of docs/MODEL.md section 6."""
    b = _Builder(problem, path)
    try:
        root = _compose(text)
    except DuplicateKeyError as exc:
        raise ModelError(f"duplicate key {exc.key!r}, first on line {exc.first.line + 1} column"
                         f" {exc.first.column + 1}: expected each key once in a mapping", path,
                         exc.second.line + 1, exc.second.column + 1) from None
    except yaml.YAMLError as exc:
        line, col = _yaml_position(exc, text)
        raise ModelError(f"YAML syntax error: {_yaml_problem(exc)}", path, line, col) from None
    if root is None:
        return b.build()
    for knode, vnode in _mapping(b, root, "the file"):
        section = knode.value
        seen: dict = {}    # canonical keys of this section: (robot_at m1) and robot_at#m1 are one key
        if section == "facts":
            for fk, fv in _mapping(b, vnode, "facts"):
                key, ground = b.fact_key(fk.value, *_mark(fk))
                _once(b, seen, (key, ground), "facts", *_mark(fk))
                entry: dict[str, float] = {}
                for ek, ev in _mapping(b, fv, f"facts.{fk.value}"):
                    if ek.value not in ("appear", "disappear"):
                        raise b.error(f"facts.{fk.value}: unknown field {ek.value!r}, expected appear or"
                                      " disappear", *_mark(ek))
                    entry[ek.value] = b.prob(_scalar(b, ev, ek.value), f"facts.{fk.value}.{ek.value}",
                                             *_mark(ev))
                target = b.fact_ground if ground else b.fact_general
                target.setdefault(key, {}).update(entry)
        elif section == "actions":
            for ak, av in _mapping(b, vnode, "actions"):
                key, ground = b.action_key(ak.value, *_mark(ak))
                _once(b, seen, (key, ground), "actions", *_mark(ak))
                entry = {}
                for ek, ev in _mapping(b, av, f"actions.{ak.value}"):
                    if ek.value == "success":
                        entry["success"] = b.prob(_scalar(b, ev, "success"),
                                                  f"actions.{ak.value}.success", *_mark(ev))
                    elif ek.value == "effects":
                        effs = {}
                        seen_e: dict = {}
                        for xk, xv in _mapping(b, ev, f"actions.{ak.value}.effects"):
                            fkey = b.effect_key(key, ground, xk.value, *_mark(xk))
                            _once(b, seen_e, fkey, f"actions.{ak.value}.effects", *_mark(xk))
                            effs[fkey] = b.prob(_scalar(b, xv, "effect"),
                                                f"actions.{ak.value}.effects.{xk.value}", *_mark(xv))
                        entry["effects"] = effs
                    else:
                        raise b.error(f"actions.{ak.value}: unknown field {ek.value!r}, expected success or"
                                      " effects", *_mark(ek))
                target = b.act_ground if ground else b.act_general
                old = target.setdefault(key, {})
                old.update({k: v for k, v in entry.items() if k != "effects"})
                old.setdefault("effects", {}).update(entry.get("effects", {}))
        elif section == "initial":
            for fk, fv in _mapping(b, vnode, "initial"):
                key, ground = b.fact_key(fk.value, *_mark(fk))
                if not ground:
                    raise b.error(f"initial: expected a fact such as (pred a1), found {fk.value!r}",
                                  *_mark(fk))
                _once(b, seen, key, "initial", *_mark(fk))
                b.initial[key] = b.prob(_scalar(b, fv, "belief"), f"initial.{fk.value}", *_mark(fv))
        else:
            raise b.error(f"unknown section {section!r}, expected facts, actions or initial", *_mark(knode))
    return b.build()


# ------------------------------------------------------------------------------------------------
# The original experiments' text format
# ------------------------------------------------------------------------------------------------


def parse_model_text(text: str, problem: GroundProblem, path: str = "<text>") -> ProbabilityModel:
    """Read the original format: ``pred#a1 P(F->T) P(T->F)`` lines, ``-``, then action lines.

    Action lines are ``act#a1#a2 P(success) pred%P(effect) ...``; effects are keyed by predicate.
    """
    b = _Builder(problem, path)
    in_actions = False
    seen_facts: dict = {}
    seen_actions: dict = {}
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        if line == "-":
            if in_actions:
                raise b.error("a second '-' separator: expected one between facts and actions", n, 1)
            in_actions = True
            continue
        toks = line.split()
        if not in_actions:
            if len(toks) != 3:
                raise b.error(f"expected 'pred#arg1#arg2 P(F->T) P(T->F)', found {line!r}", n, 1)
            key, ground = b.fact_key(toks[0], n, 1)
            _once(b, seen_facts, (key, ground), "fact line", n, 1)
            entry = {"appear": b.prob(toks[1], f"{toks[0]} P(F->T)", n, raw.find(toks[1]) + 1),
                     "disappear": b.prob(toks[2], f"{toks[0]} P(T->F)", n, raw.rfind(toks[2]) + 1)}
            (b.fact_ground if ground else b.fact_general).setdefault(key, {}).update(entry)
        else:
            if len(toks) < 2:
                raise b.error(f"expected 'action#arg1 P(success) pred%P(effect) ...', found {line!r}", n, 1)
            key, ground = b.action_key(toks[0], n, 1)
            _once(b, seen_actions, (key, ground), "action line", n, 1)
            entry = {"success": b.prob(toks[1], f"{toks[0]} P(success)", n, raw.find(toks[1]) + 1),
                     "effects": {}}
            seen_e: dict = {}
            for tok in toks[2:]:
                col = raw.find(tok) + 1
                if tok.count("%") != 1:
                    raise b.error(f"expected 'pred%P(effect)', found {tok!r}", n, col)
                pred, val = tok.split("%")
                fkey = b.effect_key(key, ground, pred, n, col)
                _once(b, seen_e, fkey, f"{toks[0]} effect", n, col)
                entry["effects"][fkey] = b.prob(val, f"{toks[0]} {pred}", n, col)
            target = b.act_ground if ground else b.act_general
            old = target.setdefault(key, {})
            old["success"] = entry["success"]
            old.setdefault("effects", {}).update(entry["effects"])
    return b.build()


def load_model(path: str | Path, problem: GroundProblem) -> ProbabilityModel:
    """Read a probability file, choosing the format by its content.

    Parameters
    ----------
    path : str or Path
        A ``.yaml``/``.yml`` file, or a file in the original text format.
    problem : GroundProblem
        The problem whose facts and actions the file must name.

    Raises
    ------
    ModelError
        With the file, line and key of the first problem found.
    """
    path = str(path)
    text = read_text_file(path, "the probability file", "a probability file (YAML or the original text format)",
                          ModelError)
    if _looks_like_text_format(path, text):
        return parse_model_text(text, problem, path)
    return parse_model_yaml(text, problem, path)


def _looks_like_text_format(path: str, text: str) -> bool:
    if path.endswith((".yaml", ".yml")):
        return False
    first = next((ln.strip() for ln in text.splitlines() if ln.strip() and not ln.startswith(("#", ";"))), "")
    return "#" in first.split(" ", 1)[0] or first == "-"


def dump_model_yaml(model: ProbabilityModel) -> str:
    """Write a model as ground YAML entries (the inverse of :func:`parse_model_yaml`)."""
    facts: dict[str, dict[str, float]] = {}
    for f, v in model.appears.items():
        facts.setdefault(f, {})["appear"] = v
    for f, v in model.disappears.items():
        facts.setdefault(f, {})["disappear"] = v
    actions: dict[str, dict[str, Any]] = {}
    for a, v in model.successes.items():
        actions.setdefault(a, {})["success"] = v
    for (a, f), v in model.effects.items():
        actions.setdefault(a, {}).setdefault("effects", {})[f] = v
    doc: dict[str, Any] = {"facts": dict(sorted(facts.items())), "actions": dict(sorted(actions.items()))}
    if model.initial:
        doc["initial"] = dict(sorted(model.initial.items()))
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)
