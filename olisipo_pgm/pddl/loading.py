"""Loading a problem: read the files, ground them, refuse a goal no plan can reach.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import PDDLError
from .grounding import ground
from .reading import _check_domain_name, _goal_place, _read_up, _unsupported
from .vocabulary import GroundProblem


def load_problem(domain: str | Path, problem: str | Path) -> GroundProblem:
    """Read a PDDL 2.1 domain and problem and ground them.

    Parameters
    ----------
    domain, problem : str or Path
        Paths of the PDDL files.

    Returns
    -------
    GroundProblem

    Raises
    ------
    PDDLError
        A missing file or a syntax error (with file, line and column).
    UnsupportedFeatureError
        A feature outside docs/MODEL.md section 1, naming the feature and the file.
    """
    domain, problem = str(domain), str(problem)
    paths = (domain, problem)
    upp, rw = _read_up(domain, problem)
    names = rw.names
    _check_domain_name(domain, problem)
    if upp.timed_effects:
        raise _unsupported("timed initial literals", (problem, domain))
    if getattr(upp, "timed_goals", None):
        raise _unsupported("timed goals", paths)
    if getattr(upp, "trajectory_constraints", None):
        raise _unsupported("trajectory constraints (preferences / constraints)", paths)

    ground_problem = ground(upp, domain, problem, names)
    # a goal no plan can reach from :init is the problem file's error, refused before any planner
    # searches for it (tamer grew to 20 GB on g and (not g), issue 13; docs/MODEL.md section 9.2)
    why = ground_problem.unreachable_goal()
    if why is not None:
        raise PDDLError(f"{why}: no plan can reach it", problem, *_goal_place(problem))
    return ground_problem
