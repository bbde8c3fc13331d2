"""Replanning from an observed state: the unified-planning problem re-initialised to it, and its PDDL.

A replan changes only the initial state.  :class:`ReplanTemplate`, built once
per :class:`GroundProblem` (:func:`replan_template`), keeps what every replan
shares: the boolean fluent expressions to set, each with its canonical fact,
and the PDDL text that unified-planning's writer gives, cut around the entries
of ``:init``.  A replan then clones the template's problem and sets only the
values that differ from it (:func:`problem_from_state`), or writes the problem
file by joining the template's lines (:meth:`ReplanTemplate.problem_text`),
without building a problem at all.  Both give exactly what the slow, readable
references :func:`problem_from_state_reference` and unified-planning's
``PDDLWriter`` on that problem give; the tests check it bit for bit.
"""

from __future__ import annotations

import itertools
import threading

from ..pddl import GroundProblem, canonical_fact

#: Ground problems whose template is kept (the oldest is dropped beyond this); a worker holds a few.
TEMPLATES_KEPT = 8

_TEMPLATES: dict[int, tuple[GroundProblem, ReplanTemplate]] = {}
_TEMPLATES_LOCK = threading.Lock()


def _boolean_entries(problem: GroundProblem, upp):
    """``[(FluentExp, fact)]``: every boolean fluent over the product of its parameters' object domains.

    The order is that of the fluents, then of :func:`itertools.product`: the
    order in which the reference sets them, hence the order of ``:init``.
    """
    em = upp.environment.expression_manager
    user = {v: k for k, v in problem.up_names.items()}   # renamed predicates: internal -> user's name
    out = []
    for fl in upp.fluents:
        if not fl.type.is_bool_type():
            continue
        domains = [list(upp.objects(prm.type)) for prm in fl.signature]
        pred = user.get(fl.name.lower(), fl.name)
        for combo in itertools.product(*domains):
            out.append((em.FluentExp(fl, combo), canonical_fact(pred, (o.name for o in combo))))
    return out


def problem_from_state_reference(problem: GroundProblem, state: frozenset[str]):
    """Return a clone of ``problem.up_problem`` whose boolean initial values are ``state`` (the slow reference).

    Numeric initial values (static durations) are kept; every boolean fluent
    over the product of its parameters' object domains is set, true if its
    fact is in ``state``, false otherwise (facts outside the ground problem's
    fact set included: a state names none of them, so they are false).
    Executing actions are abandoned on a replan (docs/MODEL.md section 4), so
    the state is facts only.  :func:`problem_from_state` gives the same problem
    faster; the tests hold it to this one.
    """
    state = problem.check_state(state)
    upp = problem.up_problem.clone()
    em = upp.environment.expression_manager
    for fx, fact in _boolean_entries(problem, upp):
        upp.set_initial_value(fx, em.TRUE() if fact in state else em.FALSE())
    return upp


def self_contradictory_bindings(upp) -> list[tuple[str, str, str]]:
    """``[(action, ?a, ?b)]``: durative actions whose instances with ``?a = ?b`` can never run (PDDL 2.1).

    Such an instance deletes a fact at its start that its own over-all
    condition needs (start deletes ``P(..?a..)``, over all needs ``P(..?b..)``,
    the arguments differing only there), so it breaks its own condition just
    after it starts.  The delivery domain's ``wait_load_at_machine ?r ?h ?m``
    with ``?r = ?h`` is one; LPG-td plans with it, and every such plan is
    invalid.  Found on the lifted schema, not on its ground instances.
    """
    out = []
    try:
        for act in upp.actions:
            if not hasattr(act, "duration"):
                continue
            dels = [e.fluent for t, effs in act.effects.items()
                    if t.is_from_start() and t.delay == 0 for e in effs if e.value.is_false()]
            adds = {e.fluent for t, effs in act.effects.items()
                    if t.is_from_start() and t.delay == 0 for e in effs if e.value.is_true()}
            needs = []
            for interval, conds in act.conditions.items():
                if interval.lower == interval.upper or not interval.lower.is_from_start() \
                        or not interval.upper.is_from_end():
                    continue
                for c in conds:
                    needs.extend(c.args if c.is_and() else (c,))
            for d in dels:
                for c in needs:
                    if not c.is_fluent_exp() or c.fluent() != d.fluent() or c == d or c in adds:
                        continue
                    diff = {(a, b) for a, b in zip(d.args, c.args) if a != b}
                    if len(diff) == 1:
                        a, b = next(iter(diff))
                        if a.is_parameter_exp() and b.is_parameter_exp() and a.type == b.type:
                            pair = (act.name, a.parameter().name, b.parameter().name)
                            if pair not in out:
                                out.append(pair)
    except (AttributeError, TypeError):   # a problem of another shape than PDDL 2.1's: nothing to exclude
        return []
    return out


class ReplanTemplate:
    """What every replan of one problem shares, built once (see :func:`replan_template`).

    Parameters
    ----------
    problem : GroundProblem

    Attributes
    ----------
    problem : GroundProblem
    base_state : frozenset of str
        The state the template's problem is initialised to (``problem.init``).
    up_problem : unified_planning.model.Problem
        The original problem with every boolean fluent of :func:`_boolean_entries`
        set explicitly to ``base_state``; never changed after construction.
    entries : list of (FNode, str)
        The boolean fluent expressions and their canonical facts, in ``:init`` order.
    domain_text : str
        The domain as unified-planning's ``PDDLWriter`` writes it (the same for every state).
    exclusions : list of (str, str, str)
        :func:`self_contradictory_bindings` of the problem.
    """

    def __init__(self, problem: GroundProblem):
        self.problem = problem
        self.base_state = frozenset(problem.init)
        upp = problem.up_problem
        self.entries = _boolean_entries(problem, upp)
        em = upp.environment.expression_manager
        self._true, self._false = em.TRUE(), em.FALSE()
        base = upp.clone()
        for fx, fact in self.entries:
            base.set_initial_value(fx, self._true if fact in self.base_state else self._false)
        self.up_problem = base
        self.exclusions = self_contradictory_bindings(upp)
        self._writer = None
        self._lines = None
        self._rerun_domain = None
        self._text_lock = threading.Lock()

    def problem_from_state(self, state: frozenset[str]):
        """A fresh clone of :attr:`up_problem` initialised to ``state`` (canonical facts, already checked).

        Only the facts where ``state`` and :attr:`base_state` differ are set;
        the clone keeps the template's order of initial values, so it equals
        :func:`problem_from_state_reference`'s problem, initial values in order.
        """
        upp = self.up_problem.clone()
        if state != self.base_state:
            changed = state ^ self.base_state
            for fx, fact in self.entries:
                if fact in changed:
                    upp.set_initial_value(fx, self._true if fact in state else self._false)
        return upp

    # -- the PDDL text -----------------------------------------------------------------------------

    def _text(self):
        """Write the template once: the writer (its names) and the problem text cut into lines."""
        with self._text_lock:
            if self._lines is None:
                from unified_planning.io import PDDLWriter

                # every boolean entry true: one init line per initial value, in the order the writer uses
                full = self.up_problem.clone()
                for fx, _ in self.entries:
                    full.set_initial_value(fx, self._true)
                writer = PDDLWriter(full)
                text = writer.get_problem()
                domain = writer.get_domain()
                keys = list(full.initial_values)
                facts = {fx: fact for fx, fact in self.entries}
                head, sep, rest = text.partition(" (:init")
                lines = rest.split("\n")
                # lines[0] is what follows " (:init" on its line (nothing); then one line per initial value
                if not sep or lines[0] != "" or len(lines) < len(keys) + 1:
                    self._writer, self.domain_text, self._lines = writer, domain, ()
                    return self._lines
                entries = [(facts.get(k), line) for k, line in zip(keys, lines[1:len(keys) + 1])]
                tail = lines[len(keys) + 1:]
                self._writer, self.domain_text = writer, domain
                self._lines = (head + sep, entries, "\n" + "\n".join(tail))
                # the check that the cut is right: the template's own state, against the writer; where it
                # fails (a writer unlike the one this was written for) every state is written by the writer
                if self._join(self.base_state) != PDDLWriter(self.up_problem).get_problem():
                    self._lines = ()
        return self._lines

    def _join(self, state: frozenset[str]) -> str:
        head, entries, tail = self._lines
        return head + "".join("\n" + line for fact, line in entries if fact is None or fact in state) + tail

    def problem_text(self, state: frozenset[str]) -> str:
        """The problem file for ``state``, as ``PDDLWriter(problem_from_state(...)).get_problem()`` writes it."""
        if not self._text():
            from unified_planning.io import PDDLWriter

            return PDDLWriter(self.problem_from_state(state)).get_problem()
        return self._join(state)

    def domain(self, rerun: bool = False) -> str:
        """The domain file's text (the writer's, the same for every state).

        With ``rerun``, the domain a stochastic planner's rerun gets after an
        invalid plan: each action of :attr:`exclusions` also has the start
        condition ``(not (= ?a ?b))``, and every over-all condition of a
        durative action is also required at its start.  Both only remove
        plans (every plan of this domain is one of the original's), so a
        rerun's plan is still a plan of the problem, and it is validated as
        every plan is.  They keep LPG-td away from the instances that break
        their own over-all condition, and from starting an action whose
        over-all condition does not hold (LPG-td checks the ``ditch`` of the
        delivery domain's over-all condition nowhere).
        """
        self._text()
        if not rerun:
            return self.domain_text
        with self._text_lock:
            if self._rerun_domain is None:
                self._rerun_domain = self._write_rerun_domain()
        return self._rerun_domain

    def _write_rerun_domain(self) -> str:
        from unified_planning.io import PDDLWriter
        from unified_planning.model import StartTiming

        upp = self.up_problem.clone()
        em = upp.environment.expression_manager
        for name, a, b in self.exclusions:
            act = upp.action(name)
            act.add_condition(StartTiming(), em.Not(em.Equals(act.parameter(a), act.parameter(b))))
        for act in upp.actions:
            if not hasattr(act, "duration"):
                continue
            at_start = {c for interval, conds in act.conditions.items()
                        if interval.lower == interval.upper and interval.lower.is_from_start()
                        and interval.lower.delay == 0 for c in conds}
            over_all = [c for interval, conds in list(act.conditions.items())
                        if interval.lower != interval.upper and interval.lower.is_from_start()
                        and interval.upper.is_from_end() for c in conds]
            for c in over_all:
                if c not in at_start:
                    act.add_condition(StartTiming(), c)
        return PDDLWriter(upp).get_domain()

    def rename(self, token: str) -> str:
        """The unified-planning name of a name in the written files (the writer may have changed it)."""
        self._text()
        return self._writer.get_item_named(token.lower()).name


def replan_template(problem: GroundProblem) -> ReplanTemplate:
    """The :class:`ReplanTemplate` of ``problem``, built on the first call and kept (:data:`TEMPLATES_KEPT`)."""
    with _TEMPLATES_LOCK:
        hit = _TEMPLATES.pop(id(problem), None)
        if hit is None or hit[0] is not problem:
            hit = (problem, ReplanTemplate(problem))
        _TEMPLATES[id(problem)] = hit   # most recent last; the problem is kept so that its id is not reused
        while len(_TEMPLATES) > TEMPLATES_KEPT:
            _TEMPLATES.pop(next(iter(_TEMPLATES)))
        return hit[1]


def problem_from_state(problem: GroundProblem, state: frozenset[str]):
    """Return a clone of ``problem.up_problem`` whose boolean initial values are ``state``.

    Numeric initial values (static durations) are kept; every boolean fluent
    not in ``state`` is false.  Executing actions are abandoned on a replan
    (docs/MODEL.md section 4), so the state is facts only.  Built from the
    problem's :class:`ReplanTemplate`; the same problem as
    :func:`problem_from_state_reference`.
    """
    state = problem.check_state(state)
    return replan_template(problem).problem_from_state(state)


def _quiet_up() -> None:
    from unified_planning.shortcuts import get_environment

    get_environment().credits_stream = None
