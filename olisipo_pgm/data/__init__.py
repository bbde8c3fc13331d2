"""Bundled domains, problems, probability files and the paper's raw trials.

Names (usable wherever a command takes a path):

========================  ================================================================
``sf3``                    Simple Factory Robot, 3 machines (domain + problem)
``sf3/p1`` … ``sf3/p10``   the same problem with the paper's probability configuration K
``af3``                    Advanced Factory Robot, 3 machines
``af3/p1`` … ``af3/p8``    the same problem with configuration K
``delivery/wW_mM_gG``      robot delivery (Lima et al. 2020), W waypoints, M machines, G goals
``skip_door/rR_wW``        the door example: R robots, W waypoints
``ipc/DOMAIN/p01``, ``p02`` IPC temporal benchmarks (p01, p02), each with a probability file:
                           depots, driverlog, floortile, matchcellar, rovers, satellite,
                           zenotravel (:data:`IPC_DOMAINS`)
========================  ================================================================

See ``PROVENANCE.md`` in this folder for where each file comes from.

>>> b = bundled("af3/p5")
>>> b.domain.name, b.problem.name, b.model.name, b.planner
('domain.pddl', 'problem.pddl', 'p5.txt', 'tamer')
>>> bundled("delivery/w4_m3_g2").planner
'lpg'
>>> b = bundled("ipc/matchcellar/p01")
>>> b.problem.name, b.model.name, b.planner
('p01.pddl', 'p01.yaml', 'tamer')
"""

from __future__ import annotations

import fnmatch
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import UnknownNameError

__all__ = ["DATA_DIR", "IPC_DOMAINS", "Bundled", "bundled", "bundled_names", "is_bundled", "expand_names"]

DATA_DIR = Path(__file__).resolve().parent


@dataclass(frozen=True, slots=True)
class Bundled:
    """A bundled problem, optionally with a probability file."""

    name: str
    domain: Path
    problem: Path
    model: Path | None
    planner: str

    def pddl_paths(self) -> tuple[str, str]:
        return str(self.domain), str(self.problem)


def _factory(dom: str) -> list[Bundled]:
    d = DATA_DIR / dom
    base = Bundled(dom, d / "domain.pddl", d / "problem.pddl", None, "tamer")
    configs = sorted(d.glob("p*.txt"), key=lambda p: int(re.sub(r"\D", "", p.stem)))
    return [base] + [Bundled(f"{dom}/{p.stem}", base.domain, base.problem, p, "tamer") for p in configs]


#: The bundled IPC temporal domains (``data/ipc/<domain>/``) and the planner each defaults to: LPG
#: where the domain has a type hierarchy, which tamer (up-tamer) does not support, or where tamer
#: takes minutes; tamer where LPG finds no plan (Match Cellar).  See PROVENANCE.md.
IPC_DOMAINS: dict[str, str] = {
    "depots": "lpg",
    "driverlog": "lpg",
    "floortile": "lpg",
    "matchcellar": "tamer",
    "rovers": "lpg",
    "satellite": "tamer",
    "zenotravel": "lpg",
}


def _ipc() -> list[Bundled]:
    out = []
    for dom, planner in IPC_DOMAINS.items():
        d = DATA_DIR / "ipc" / dom
        for p in sorted(d.glob("p[0-9]*.pddl")):
            model = p.with_suffix(".yaml")
            out.append(Bundled(f"ipc/{dom}/{p.stem}", d / "domain.pddl", p,
                               model if model.is_file() else None, planner))
    return out


def _table() -> dict[str, Bundled]:
    out: list[Bundled] = _factory("sf3") + _factory("af3")
    # Tamer refuses the delivery domain's type hierarchy (machine - waypoint); LPG plans it.
    dd = DATA_DIR / "delivery"
    for p in sorted((dd / "free").glob("*.pddl")):
        out.append(Bundled(f"delivery/{p.stem}", dd / "domain.pddl", p, None, "lpg"))
    sd = DATA_DIR / "skip_door"
    for p in sorted(sd.glob("r*.pddl"), key=lambda p: [int(x) for x in re.findall(r"\d+", p.stem)]):
        out.append(Bundled(f"skip_door/{p.stem}", sd / "domain.pddl", p, None, "tamer"))
    out.extend(_ipc())
    return {b.name: b for b in out}


_TABLE: dict[str, Bundled] | None = None


def _names() -> dict[str, Bundled]:
    global _TABLE
    if _TABLE is None:
        _TABLE = _table()
    return _TABLE


def bundled_names() -> list[str]:
    """Return every bundled name, in a stable order."""
    return list(_names())


def is_bundled(name: str) -> bool:
    """Return whether ``name`` is a bundled name (and not a path)."""
    return str(name).lower() in _names()


def bundled(name: str) -> Bundled:
    """Return the bundled problem called ``name`` (case-insensitive).

    Raises
    ------
    UnknownNameError
        If there is no such name (an :class:`~olisipo_pgm.errors.InputError` and a ``KeyError``).
    """
    try:
        return _names()[str(name).lower()]
    except KeyError:
        raise UnknownNameError(f"no bundled problem {name!r}; names look like sf3, sf3/p1, af3/p5,"
                       " delivery/w4_m3_g2, skip_door/r1_w3") from None


def expand_names(patterns: list[str], with_model: bool = False) -> list[str]:
    """Expand shell-style patterns such as ``af3/*`` over the bundled names.

    Raises
    ------
    UnknownNameError
        If a pattern matches no bundled name.

    >>> expand_names(["sf3/p1", "af3/p[12]"])
    ['sf3/p1', 'af3/p1', 'af3/p2']
    """
    out: list[str] = []
    for pat in patterns:
        hits = [n for n in _names() if fnmatch.fnmatchcase(n, pat.lower())
                and (not with_model or _names()[n].model is not None)]
        if not hits:
            raise UnknownNameError(f"no bundled problem matches {pat!r}")
        out.extend(h for h in hits if h not in out)
    return out
