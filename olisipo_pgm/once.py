"""Olisipo-once: the paper's executor with PGen run only when a plan is made (an ablation).

The paper (section 3) leaves open whether the PGen sub-phase needs repeating at
all.  The paper's Olisipo (:class:`~olisipo_pgm.executor.OlisipoExecutor`,
docs/MODEL.md section 5.2) runs PGen from the observed state whenever no layer
of the order Γ in use is compatible with the observation, and asks the planner
again only when PGen finds nothing.  Olisipo-once removes that repetition:

- PGen runs once per plan, right after the plan is made (the first plan and
  every replan), from the state and executing actions of that moment;
- afterwards PExec follows the stored Γ (its lattermost compatible layer,
  exactly as Olisipo's PExec does: skipping, repeating and going back within Γ);
- when no layer of Γ is compatible, it replans at once from the observed state,
  abandoning the executing actions (docs/MODEL.md section 4), as Olisipo does
  when PGen finds nothing; the replan counts as one (M2) and the budget
  ``max_replans`` applies.

So the only difference from Olisipo is what happens when Γ no longer fits:
Olisipo searches the same plan's Π^f again, Olisipo-once asks the planner.
``verification/once_vs_olisipo.py`` measures what the repetition wins.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> from olisipo_pgm.planning import make_planner
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> ex = OlisipoOnceExecutor(problem, load_model(b.model, problem), make_planner("tamer"))
>>> d = ex.next(Observation(problem.init, frozenset()))
>>> str(d.happening), ex.pgen_calls, ex.searches_skipped
('start (go_maintain_machine m3)', 1, 0)
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from .dispatch import DEFAULT_MAX_HAPPENINGS, DEFAULT_MAX_REPLANS, DEFAULT_PGEN_NODES, Observation
from .executor import OlisipoExecutor
from .model import ProbabilityModel
from .pddl import GroundProblem
from .search import SearchResult

__all__ = ["OlisipoOnceExecutor", "Observation"]


class OlisipoOnceExecutor(OlisipoExecutor):
    """Olisipo with PGen only when a plan is made; a Γ that no longer fits means a replan.

    Parameters are those of :class:`~olisipo_pgm.executor.OlisipoExecutor`.

    Attributes
    ----------
    searches_skipped : int
        The times Olisipo would have run PGen again on the same plan and this
        executor replanned instead.
    """

    name = "olisipo-once"

    @classmethod
    def create(cls, problem: GroundProblem, model: ProbabilityModel, planner, *,
               max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
               budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES) -> OlisipoOnceExecutor:
        """The registry's factory (:mod:`olisipo_pgm.dispatch`)."""
        return cls(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings,
                   budget=budget, max_nodes=max_nodes)

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, planner,
                 max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
                 budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES):
        super().__init__(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings,
                         budget=budget, max_nodes=max_nodes)
        self.searches_skipped = 0
        self._fresh_plan = False

    def _use_plan(self, plan) -> None:
        super()._use_plan(plan)
        self._fresh_plan = True

    def _search(self, state: frozenset[str], executing: frozenset[str],
                hints: Iterable[Sequence[int]], floors: Iterable[Sequence[int]] = ()) -> SearchResult:
        if self._fresh_plan:
            self._fresh_plan = False
            return super()._search(state, executing, hints, floors)
        # Γ no longer fits and no plan was made since it was: "nothing found", so that the
        # executor's own loop replans from the observed state (the one difference from Olisipo).
        self.searches_skipped += 1
        return SearchResult((), (), 0.0, 0.0, False)
