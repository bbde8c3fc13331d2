"""Loading a problem: read the files, ground them, refuse a goal no plan can reach.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from ..errors import PDDLError
from .cache import cache_dir, cache_key, read_cached, write_cached
from .grounding import ground
from .reading import _check_domain_name, _goal_place, _read_up, _unsupported, refuse_special
from .vocabulary import DeferredUPProblem, GroundProblem


class ParseLater(DeferredUPProblem):
    """unified-planning's parse of ``domain`` and ``problem``, made when ``up_problem`` is first read."""

    __slots__ = ("domain", "problem")

    def __init__(self, domain: str, problem: str):
        self.domain, self.problem = domain, problem

    def load(self):
        return _read_up(self.domain, self.problem)[0]



def load_problem(domain: str | Path, problem: str | Path) -> GroundProblem:
    """Read a PDDL 2.1 domain and problem and ground them (or read them from the cache, :mod:`.cache`).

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
    folder, key = cache_dir(), None
    if folder is not None:
        for p in paths:   # before the cache reads them: a FIFO would hang, a huge file be read whole
            refuse_special(p, "a PDDL file", PDDLError)
        try:
            key = cache_key(Path(domain).read_bytes(), Path(problem).read_bytes())
        except OSError:
            key = None   # a missing file is reported below, with its place
        else:
            kept = read_cached(folder, key)
            if isinstance(kept, GroundProblem):
                return dataclasses.replace(kept, domain_path=domain, problem_path=problem,
                                           up_problem=ParseLater(domain, problem))
    upp, rw = _read_up(domain, problem)
    names = rw.names
    _check_domain_name(domain, problem)
    if upp.timed_effects:
        raise _unsupported("timed initial literals", (problem, domain))
    if getattr(upp, "timed_goals", None):
        raise _unsupported("timed goals", paths)
    if getattr(upp, "trajectory_constraints", None):
        raise _unsupported("trajectory constraints (preferences / constraints)", paths)

    ground_problem = ground(upp, domain, problem, names, unions=rw.unions)
    # a goal no plan can reach from :init is the problem file's error, refused before any planner
    # searches for it (tamer grew to 20 GB on g and (not g), issue 13; docs/MODEL.md section 9.2)
    why = ground_problem.unreachable_goal()
    if why is not None:
        raise PDDLError(f"{why}: no plan can reach it", problem, *_goal_place(problem))
    if key is not None:
        write_cached(folder, key, dataclasses.replace(ground_problem,
                                                      up_problem=ParseLater(domain, problem)))
    return ground_problem
