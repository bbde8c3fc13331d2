"""The adapter of a fixed plan read from a file (it cannot replan).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import PlannerError
from .base import DEFAULT_PLANNER_MEMORY, Planner, PlanRequest
from .plans import TimedPlan
from .text import read_plan_file


class PlanFilePlanner(Planner):
    """A fixed plan read from a file; it cannot replan from another state.

    Parameters
    ----------
    path : str or Path
    timeout, memory_mib : float, optional
        Ignored (reading a file takes no time or memory worth limiting).
    """

    def __init__(self, path: str | Path, timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY):
        super().__init__(timeout, memory_mib)
        self.path = str(path)
        self.name = self.path

    def _plan(self, request: PlanRequest) -> TimedPlan:
        if request.state is not None:
            raise PlannerError(f"plan file {self.path} cannot replan from an observed state: use a planner"
                               " (--planner NAME or --planner-cmd CMD) for runs that may replan")
        return read_plan_file(self.path, request.problem)
