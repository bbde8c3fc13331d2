"""Ground, immutable PDDL 2.1 problems read with unified-planning.

The package, module by module: :mod:`~olisipo_pgm.pddl.vocabulary` (the value
types every stage reads: read it first), :mod:`~olisipo_pgm.pddl.text` (the
source text: positions, features, rewrites), :mod:`~olisipo_pgm.pddl.reading`
(unified-planning's parse and the places of its errors),
:mod:`~olisipo_pgm.pddl.grounding` (one entry point, :func:`ground`) and
:mod:`~olisipo_pgm.pddl.loading` (:func:`load_problem`: read, ground, check).
Every public name is importable from ``olisipo_pgm.pddl`` itself.

unified-planning's PDDL reader parses the files; this module grounds the
result into the project's own representation (docs/MODEL.md section 1): facts,
ground actions with at-start / over-all / at-end conditions and at-start /
at-end effects, happenings, the initial state and the goal, all printed in the
canonical strings ``(pred a1 a2)``, ``start (name a1 a2)``, ``end (name a1
a2)`` and ``(name a1 a2)``.

It also holds the deterministic semantics of happenings (every effect takes
place, nothing changes on its own), which the offline phase, the search and
the plan validator share.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> problem = load_problem(*bundled("sf3").pddl_paths())
>>> len(problem.facts), len(problem.actions)
(6, 3)
>>> start = Happening.parse("start (go_maintain_machine m1)")
>>> [str(lit) for lit in problem.conditions(start)]
['(machine_is_working m1)']
>>> sorted(problem.successor(problem.init, start) - problem.init)
[]
"""


from __future__ import annotations

from .vocabulary import (Action, GroundProblem, Happening, HappeningKind, Literal, OrderCheck, canonical_fact,
                         open_sets, parse_fact, parse_literal)
from .reading import domain_name, read_text_file
from .grounding import ground
from .loading import load_problem

__all__ = [
    "Literal",
    "HappeningKind",
    "Happening",
    "Action",
    "GroundProblem",
    "OrderCheck",
    "load_problem",
    "domain_name",
    "canonical_fact",
    "parse_fact",
    "parse_literal",
    "open_sets",
    "ground",
    "read_text_file",
]
