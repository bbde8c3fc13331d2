"""Arguments and loading shared by the subcommands.

Problems are given as ``DOMAIN PROBLEM`` paths or as one bundled name
(``sf3``, ``af3/p5``, ``delivery/w4_m3_g2``; see :mod:`olisipo_pgm.data`).  A
bundled name with a configuration (``sf3/p1``) also supplies ``--model``.

The rules every command follows:

* ``--model``: the commands that compute probabilities (``evaluate``,
  ``search``, ``simulate``, ``experiment``) need a model: a probability file,
  a bundled configuration name such as ``sf3/p1`` (given as the problem, it
  supplies its own), or ``deterministic`` (every happening and effect
  succeeds, nothing changes on its own).  ``check`` takes one optionally, to
  validate it; ``plan`` and ``graph`` use none.
* a state (``--state``): a file, ``-`` for standard input, or the facts inline;
  as PDDL-like text ``(robot_at m2) (machine_is_working m2)`` or as a YAML or
  JSON list ``["(robot_at m2)"]`` (:func:`read_state`).
* ``--planner``: the names of :data:`olisipo_pgm.planning.PLANNERS`, with
  what is installed on this machine; ``--planner-timeout`` and ``--planner-memory`` limit each call.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..data import Bundled, bundled, is_bundled
from ..dispatch import DEFAULT_PGEN_NODES
from ..errors import InputError
from ..files import check_regular

__all__ = ["MIN_NORMAL", "format_probability", "probability_json",
           "ProblemSpec", "add_problem_args", "add_plan_args", "add_model_arg", "add_json_arg",
           "add_state_arg", "problem_spec", "load_problem_from_args", "load_model_from_args",
           "planner_from_args", "plan_from_args", "emit_json", "resolve_path", "read_state",
           "parse_state_text", "no_plan_message", "first_plan_or_none", "plain_text", "DETERMINISTIC",
           "MODEL_REQUIRED_HELP",
           "domain_names", "number", "check_draw_path", "check_scheduler"]

#: The ``--model`` value that asks for the deterministic model.
DETERMINISTIC = "deterministic"

#: The ``--model`` help of the commands that need probabilities.
MODEL_REQUIRED_HELP = ("the probability model: a probability file (YAML or the original text format, see"
                       " docs/MODEL.md, section 6), a"
                       " bundled configuration such as sf3/p1, or 'deterministic'; required unless the"
                       " problem is a bundled configuration such as sf3/p1, which supplies its own")

_BUNDLED_EXAMPLES = "sf3, sf3/p1, af3/p5, delivery/w4_m3_g2, skip_door/r1_w3, ipc/depots/p02"


@dataclass(frozen=True, slots=True)
class ProblemSpec:
    """Where a problem comes from: two paths, plus what a bundled name implies."""

    domain: str
    problem: str
    model: str | None
    planner: str | None
    name: str


def number(kind: type = int, minimum: float | None = None, maximum: float | None = None,
           exclusive: bool = False, what: str = "a value"):
    """Return an argparse ``type=`` that reads a finite number within bounds.

    Parameters
    ----------
    kind : {int, float}
        ``int`` reads whole numbers (``3``, not ``3.5``); ``float`` any finite number.
    minimum, maximum : float, optional
        The bounds, inclusive unless ``exclusive`` (which applies to ``minimum``).
    exclusive : bool
        ``minimum`` itself is refused (a positive number of seconds).
    what : str
        What the flag gives, for the message (``"seconds"``, ``"the number of trials"``).

    Returns
    -------
    callable
        ``text -> int | float``, raising :class:`argparse.ArgumentTypeError`
        (argparse prints ``argument --flag: ...``) on ``nan``, ``inf``, a
        value out of range or text that is not a number.

    Examples
    --------
    >>> number(int, 1)("3")
    3
    >>> number(float, 0, exclusive=True, what="seconds")("nan")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: expected seconds: a finite number > 0, found 'nan'
    """
    cond = []
    if minimum is not None:
        cond.append(f"{'>' if exclusive else '>='} {minimum:g}")
    if maximum is not None:
        cond.append(f"<= {maximum:,}" if isinstance(maximum, int) else f"<= {maximum:g}")
    want = f"expected {what}: " + ("a whole number" if kind is int else "a finite number") + (
        " " + " and ".join(cond) if cond else "")

    def parse(text: str):
        try:
            x = int(text) if kind is int else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{want}, found {text!r}") from None
        if kind is float and not math.isfinite(x):
            raise argparse.ArgumentTypeError(f"{want}, found {text!r}")
        if minimum is not None and (x < minimum or (exclusive and x == minimum)):
            raise argparse.ArgumentTypeError(f"{want}, found {text!r}")
        if maximum is not None and x > maximum:
            raise argparse.ArgumentTypeError(f"{want}, found {text!r}")
        return x

    parse.__name__ = f"{kind.__name__}_in_range"   # argparse names the type in some messages
    return parse


#: The largest numbers the flags take (issue 21.4: every number a user gives is capped, so that a
#: typo such as 10**30 is refused in one line instead of running for ever or filling memory).
MAX_TRIALS = 10 ** 6           # per dispatcher and problem (the paper runs 2000)
MAX_WORKERS = 1024             # processes
MAX_BUDGET = 10 ** 6           # replans, happenings per trial
MAX_SECONDS = 10.0 ** 6        # about 11.6 days: a planner timeout, a PGen budget
MAX_MIB = float(1 << 30)       # 1 PiB of planner memory: no limit in practice, but a finite one

#: ``--seed``: numpy's seed sequences take non-negative integers.
SEED = number(int, 0, what="a seed")
#: ``--trials``: at least one.
TRIALS = number(int, 1, MAX_TRIALS, what="the number of trials")
#: ``--workers``: at least one.
WORKERS = number(int, 1, MAX_WORKERS, what="the number of worker processes")
#: ``--max-replans``: zero or more.
REPLANS = number(int, 0, MAX_BUDGET, what="the replan budget")
#: ``--max-happenings``: at least one.
HAPPENINGS = number(int, 1, MAX_BUDGET, what="the happening budget")
#: Seconds (``--planner-timeout``, ``--pgen-budget``): positive and finite.
SECONDS = number(float, 0, MAX_SECONDS, exclusive=True, what="seconds")
#: ``--planner-memory``: a positive, finite number of MiB.
MIB = number(float, 0, MAX_MIB, exclusive=True, what="MiB")


@dataclass(frozen=True, slots=True)
class PGenBudget:
    """What ``--pgen-budget`` asked for: nodes or seconds per PGen call, or neither (``none``).

    ``to_json()`` is what the results record; ``options()`` the searching
    dispatchers' options (``max_nodes``, ``budget``).
    """

    nodes: int | None
    seconds: float | None

    def options(self) -> dict:
        return {"max_nodes": self.nodes, "budget": self.seconds}

    def to_json(self) -> dict:
        return {"nodes": self.nodes, "seconds": self.seconds}

    def __str__(self) -> str:
        if self.nodes is not None:
            return f"{self.nodes} nodes per PGen call"
        if self.seconds is not None:
            return f"{self.seconds:g} s per PGen call"
        return "no PGen budget"


_PGEN_SECONDS = number(float, 0, MAX_SECONDS, exclusive=True, what="seconds")
_PGEN_NODES = number(int, 1, 10 ** 9, what="a number of nodes")


def pgen_budget(text: str) -> PGenBudget:
    """Read ``--pgen-budget``: ``10000nodes`` (or ``10000 nodes``), ``2s`` / ``2`` (seconds), or ``none``.

    >>> pgen_budget("5000nodes"), pgen_budget("0.5"), pgen_budget("2 s"), pgen_budget("none")
    (PGenBudget(nodes=5000, seconds=None), PGenBudget(nodes=None, seconds=0.5), \
PGenBudget(nodes=None, seconds=2.0), PGenBudget(nodes=None, seconds=None))
    """
    body = text.strip().lower()
    if body == "none":
        return PGenBudget(None, None)
    for suffix in ("nodes", "node"):
        if body.endswith(suffix):
            return PGenBudget(_PGEN_NODES(body[:-len(suffix)].strip()), None)
    if body.endswith("s"):
        body = body[:-1].strip()
    try:
        return PGenBudget(None, _PGEN_SECONDS(body))
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(
            f"expected a number of nodes (10000nodes), of seconds (2s, or 2) or none, found {text!r}") from None


#: ``--pgen-budget``'s default: the searching dispatchers' own default, DEFAULT_PGEN_NODES nodes per call.
DEFAULT_PGEN_BUDGET = PGenBudget(DEFAULT_PGEN_NODES, None)


def add_pgen_budget_arg(p: argparse.ArgumentParser, closed_loop: bool = False) -> None:
    """``--pgen-budget``, shared by ``experiment``, ``demo`` and ``simulate``."""
    p.add_argument("--pgen-budget", type=pgen_budget, default=None, metavar="BUDGET",
                   help=("closed loop: " if closed_loop else "")
                   + "the budget of every PGen call of the dispatchers that search (olisipo, olisipo-plus):"
                   f" NODESnodes (default {DEFAULT_PGEN_BUDGET.nodes}nodes: deterministic, the paper's"
                     " searches need a few hundred), SECONDS (2 or 2s; the outcomes then depend on the"
                     " machine's speed) or none (every search proven optimal, however long it takes);"
                     " recorded in the results")


def check_draw_path(value: str, option: str = "--draw") -> None:
    """Refuse, before any work, a drawing into a missing folder or in a format nothing here writes.

    Raises
    ------
    InputError
        If the folder of ``value`` does not exist (or is not a folder), or its suffix is
        neither ``.dot``/``.gv`` nor an image format matplotlib writes.
    """
    path = Path(value)
    folder = path.parent
    if not folder.is_dir():
        raise InputError(f"{option}: no such folder {str(folder)!r}: expected a file in an existing folder",
                         value)
    if path.is_dir():
        raise InputError(f"{option}: is a folder: expected a file such as dbn.png or dbn.dot", value)
    suffix = path.suffix.lower().lstrip(".")
    if suffix in ("dot", "gv"):
        return
    from matplotlib.backend_bases import FigureCanvasBase

    formats = FigureCanvasBase.get_supported_filetypes()
    if suffix not in formats:
        known = ", ".join("." + f for f in sorted(formats))
        raise InputError(f"{option}: expected a .dot, .gv or image file ({known}),"
                         f" found {'no suffix' if not suffix else '.' + suffix}", value)


def check_scheduler(address: str, timeout: float = 5.0) -> None:
    """Refuse a Dask scheduler address that cannot be reached within ``timeout`` seconds.

    Only ``tcp://HOST:PORT`` (or ``HOST:PORT``) addresses are probed, with a
    plain TCP connection; other schemes are left to Dask.

    Raises
    ------
    InputError
        If the address is malformed or nothing answers there.
    """
    import socket

    m = re.fullmatch(r"(?:tcp://)?\[?([^\]\s/]+?)\]?:(\d+)/?", address.strip())
    if m is None:
        if "://" in address and not address.startswith("tcp://"):
            return
        raise InputError(f"--scheduler: expected an address such as tcp://host:8786, found {address!r}")
    host, port = m.group(1), int(m.group(2))
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except OSError as exc:
        why = "timed out" if isinstance(exc, TimeoutError) else (exc.strerror or str(exc))
        raise InputError(f"--scheduler: cannot reach a Dask scheduler at {address} within {timeout:g} s:"
                         f" {why}") from None


def add_problem_args(p: argparse.ArgumentParser) -> None:
    """Add the positional ``DOMAIN PROBLEM`` (or one bundled ``NAME``)."""
    p.add_argument("pddl", metavar="DOMAIN|NAME",
                   help=f"the domain file, or one bundled name ({_BUNDLED_EXAMPLES})")
    p.add_argument("pddl_problem", metavar="PROBLEM", nargs="?",
                   help="the problem file (with a DOMAIN file; not with a bundled name)")


def add_plan_args(p: argparse.ArgumentParser, timeout: bool = True) -> None:
    """Add the plan source (``--planner``, ``--plan``, ``--planner-cmd``) and, with ``timeout``, its limits.

    The limits are ``--planner-timeout`` and ``--planner-memory``.
    """
    from ..planning import DEFAULT_PLANNER_MEMORY, DEFAULT_PLANNER_TIMEOUT, describe_planners

    g = p.add_argument_group("plan source (one of)")
    g = g.add_mutually_exclusive_group()
    g.add_argument("--planner", metavar="NAME",
                   help=f"a planner by name: {describe_planners()} (default: a bundled name's own; for files"
                        " tamer, or lpg where tamer does not support the problem's features, such as a"
                        " type hierarchy, and lpg is installed)")
    g.add_argument("--plan", metavar="FILE", help="a plan file in the POPF/OPTIC/LPG format (cannot replan)")
    g.add_argument("--planner-cmd", metavar="CMD",
                   help='an external planner command, e.g. "popf {domain} {problem}" (given absolute'
                        " paths; with {plan} it writes its plan there, else its output is read)")
    if not timeout:
        return
    p.add_argument("--planner-timeout", metavar="SECONDS", type=SECONDS, default=DEFAULT_PLANNER_TIMEOUT,
                   help=f"wall-clock limit of each planner call, replans included; a planner out of time"
                        f" found no plan (default {DEFAULT_PLANNER_TIMEOUT:g}; tamer and aries run in a"
                        " child process, killed when the time is up)")
    p.add_argument("--planner-memory", metavar="MIB", type=MIB, default=DEFAULT_PLANNER_MEMORY,
                   help=f"memory limit of each planner call in MiB (the address space of the planner's"
                        f" process; for tamer and aries what their child process adds to this one); a"
                        f" planner out of memory found no plan (default {DEFAULT_PLANNER_MEMORY:g})")


def add_model_arg(p: argparse.ArgumentParser, required: bool = True) -> None:
    """Add ``--model``; ``required`` says whether the command needs probabilities (see the module)."""
    p.add_argument("--model", metavar="FILE",
                   help=MODEL_REQUIRED_HELP if required else
                   "a probability file (YAML or the original text format) or a bundled configuration"
                   " such as sf3/p1, to validate against the problem (optional; a bundled configuration"
                   " given as the problem is checked too)")


def add_state_arg(p: argparse.ArgumentParser, what: str, default: str) -> None:
    """Add ``--state`` in the one format every command reads (:func:`read_state`)."""
    p.add_argument("--state", metavar="STATE",
                   help=f"{what}: a file ('-': standard input) or the facts inline, as"
                        " '(robot_at m2) (machine_is_working m2)' or a YAML/JSON list"
                        f' \'["(robot_at m2)"]\' (default: {default})')


def add_json_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


#: ``--up-validate``: unified-planning's second opinion, as :attr:`olisipo_pgm.planning.Planner.up_validate`.
UP_VALIDATE = {"auto": None, "always": True, "never": False}


def add_up_validate_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--up-validate", choices=tuple(UP_VALIDATE), default="auto",
                   help="after the project's own PDDL 2.1 validator, also ask unified-planning's"
                        " time-triggered validator: auto on plans of at most 200 steps (its time is quadratic"
                        " in the length), always, or never (default auto; trials never ask it)")


def add_quiet_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--quiet", action="store_true",
                   help="no progress bar on standard error (there is none either when standard error is not a"
                        " terminal)")


class TrialProgress:
    """A progress bar of trials on standard error: trials done, successes so far, the rate, the time left.

    Shown only when standard error is a terminal and ``quiet`` is false; a
    no-op otherwise, so results never depend on it (tqdm, a dependency).
    """

    def __init__(self, total: int, desc: str, quiet: bool = False):
        self.successes = 0
        self.done = 0
        self.bar = None
        if not progress_wanted(quiet):
            return
        try:
            from tqdm import tqdm
        except ImportError:  # pragma: no cover - tqdm is a dependency; a bar is not worth failing for
            return
        self.bar = tqdm(total=total, desc=desc, unit="trial", file=sys.stderr, leave=False, dynamic_ncols=True)

    def update(self, n: int) -> None:
        """Count ``n`` trials done (their successes unknown)."""
        self.done += n
        if self.bar is not None:
            self.bar.update(n)

    def outcomes(self, outcomes) -> None:
        """Count the successes of finished trials (objects with a ``success`` field)."""
        self.successes += sum(1 for o in outcomes if o.success)
        if self.bar is not None:
            self.bar.set_postfix_str(f"{self.successes} successes")

    def trial(self, succeeded: bool) -> None:
        """Count one finished trial and whether it succeeded (the postfix is refreshed every 50)."""
        self.done += 1
        self.successes += bool(succeeded)
        if self.bar is not None:
            self.bar.update(1)
            if self.done % 50 == 0 or self.done == self.bar.total:
                self.bar.set_postfix_str(f"{self.successes} successes", refresh=self.done == self.bar.total)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def progress_wanted(quiet: bool) -> bool:
    """Whether a progress bar is shown: standard error is a terminal and ``--quiet`` was not given."""
    return not quiet and sys.stderr.isatty()


class WorkProgress:
    """A progress bar on standard error for work whose loop is not ours to call back from (a search).

    A daemon thread reads ``status()`` every ``interval`` seconds and, once the
    work has run ``delay`` seconds (short work shows nothing), shows it with
    tqdm: ``status()`` returns ``(n, total, postfix)`` -- units done, their
    total (None: unknown), and what else is meaningful (the incumbent, the
    bound, the budget left) -- or None while there is nothing to show.  The
    thread only reads; shown only when :func:`progress_wanted` (a no-op
    otherwise, no thread started), so results never depend on it.  A context
    manager: the bar is gone when the block ends, before the results are printed.
    """

    def __init__(self, desc: str, status, unit: str = "it", quiet: bool = False, delay: float = 1.0,
                 interval: float = 0.25):
        import threading
        import time

        self.desc, self.status, self.unit, self.delay, self.interval = desc, status, unit, delay, interval
        self.bar = None
        self.shown = 0     # refreshes of the bar (for the tests)
        self._t0 = time.monotonic()
        self._t0_wall = time.time()   # tqdm's clock: the bar's elapsed time and rate count from here
        self._stop = threading.Event()
        self._thread = None
        if not progress_wanted(quiet):
            return
        self._thread = threading.Thread(target=self._run, name="olisipo-progress", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        import time

        while not self._stop.wait(self.interval):
            if time.monotonic() - self._t0 < self.delay:
                continue
            try:
                self.refresh()
            except Exception:  # noqa: BLE001 - a bar is not worth failing the work for
                return

    def refresh(self) -> None:
        """Show ``status()`` now (the thread calls this; the tests call it directly)."""
        got = self.status()
        if got is None:
            return
        n, total, postfix = got
        if self.bar is None:
            from tqdm import tqdm

            # the average rate since the work began (smoothing=0), not since the bar appeared
            self.bar = tqdm(total=total, desc=self.desc, unit=self.unit, file=sys.stderr, leave=False,
                            dynamic_ncols=True, smoothing=0)
            self.bar.start_t = self._t0_wall
        if total != self.bar.total:
            self.bar.total = total
        self.bar.set_postfix_str(postfix, refresh=False)
        self.bar.update(max(0, n - self.bar.n))
        self.bar.refresh()
        self.shown += 1

    def close(self) -> None:
        """Stop the thread and remove the bar."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
            self._thread = None
        if self.bar is not None:
            self.bar.close()
            self.bar = None

    def __enter__(self) -> WorkProgress:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def add_dispatcher_args(p: argparse.ArgumentParser) -> None:
    """``--dispatcher-option [D.]OPTION=VALUE`` and ``--plugin MODULE`` (experiment, simulate, demo)."""
    p.add_argument("--dispatcher-option", action="append", default=[], metavar="[D.]OPTION=VALUE",
                   help="an option of a dispatcher: a keyword parameter of its factory, e.g."
                        " olisipo-plus.rollouts=64 or olisipo.budget=none (without 'D.': for every dispatcher"
                        " that takes it); repeatable; an unknown one is refused, naming the dispatcher's options")
    p.add_argument("--plugin", action="append", default=[], metavar="MODULE",
                   help="import MODULE first (a module of yours, found from the current directory or the"
                        " Python path) so that its register_dispatcher / register_planner lines run;"
                        " repeatable")


def import_plugins(modules) -> None:
    """Import the ``--plugin`` modules (the current directory first on the path, as ``python -m`` has it).

    Raises
    ------
    InputError
        A module that cannot be imported.
    """
    import importlib
    import os
    import sys

    if modules and os.getcwd() not in sys.path and "" not in sys.path:
        sys.path.insert(0, os.getcwd())
    for name in modules:
        try:
            importlib.import_module(name)
        except ImportError as exc:
            raise InputError(f"--plugin {name}: cannot import it ({exc})") from None


def dispatcher_options_from_args(args: argparse.Namespace) -> dict:
    """The options of ``--pgen-budget`` and every ``--dispatcher-option``, as the experiment takes them."""
    from ..dispatch import parse_dispatcher_option

    budget = getattr(args, "pgen_budget", None)
    options = {} if budget is None else budget.options()
    for text in getattr(args, "dispatcher_option", None) or ():
        key, value = parse_dispatcher_option(text)
        options[key] = value
    return options


def problem_spec(args: argparse.Namespace) -> ProblemSpec:
    """Resolve the positional arguments (two paths or one bundled name)."""
    first = args.pddl
    second = getattr(args, "pddl_problem", None)
    if isinstance(first, list):   # a namespace built by hand with the old list form
        first, second = (first + [None])[:2] if len(first) <= 2 else (None, None)
        if first is None:
            raise InputError(f"expected DOMAIN PROBLEM or one bundled name, found {len(args.pddl)} arguments")
    if second is None:
        if not is_bundled(first):
            raise InputError(f"expected DOMAIN PROBLEM or a bundled name ({_BUNDLED_EXAMPLES}),"
                             f" found {first!r}", first)
        b: Bundled = bundled(first)
        return ProblemSpec(str(b.domain), str(b.problem), None if b.model is None else str(b.model),
                           b.planner, b.name)
    return ProblemSpec(first, second, None, None, Path(second).stem)


def resolve_path(value: str) -> str:
    """A path, or the model file of a bundled name such as ``sf3/p1``."""
    if not Path(value).exists() and is_bundled(value):
        b = bundled(value)
        if b.model is None:
            raise InputError(f"bundled name {value!r} has no probability file; try {value}/p1", value)
        return str(b.model)
    return value


#: The help of ``--world-model`` (``experiment``, ``simulate``).
WORLD_MODEL_HELP = ("the probability model the world follows (docs/MODEL.md section 10): a probability file, a"
                    " bundled configuration such as sf3/p5, or 'deterministic'; the dispatchers keep believing"
                    " the problem's model (--model or the bundled configuration's). Default: the same model")


def add_world_model_arg(p: argparse.ArgumentParser) -> None:
    """Add ``--world-model`` (docs/MODEL.md section 10)."""
    p.add_argument("--world-model", metavar="W", help=WORLD_MODEL_HELP)


def world_model_path(value: str | None) -> str | None:
    """The file ``--world-model`` names (a bundled name's model file), or ``deterministic``, or None.

    Raises
    ------
    InputError
        If the value names no file and no bundled configuration.
    """
    if value is None:
        return None
    if value == DETERMINISTIC and not Path(value).exists():
        return DETERMINISTIC
    path = resolve_path(value)
    if not Path(path).is_file():
        raise InputError("--world-model: no such file: expected a probability file, a bundled configuration"
                         " such as sf3/p5 or 'deterministic'", path)
    return path


def load_model_path(path: str | None, problem):
    """The model of a path from :func:`world_model_path` (None and ``deterministic``: the deterministic one)."""
    from ..model import ProbabilityModel, load_model

    if path is None or path == DETERMINISTIC:
        return ProbabilityModel.default(problem)
    return load_model(path, problem)


def load_problem_from_args(args: argparse.Namespace):
    from ..pddl import load_problem

    spec = problem_spec(args)
    return spec, load_problem(spec.domain, spec.problem)


def load_model_from_args(args: argparse.Namespace, spec: ProblemSpec, problem, required: bool = True):
    """The model ``--model`` names, else the bundled configuration's, else (not ``required``) the deterministic one.

    Raises
    ------
    InputError
        If the command needs a model and none was given.
    """
    from ..model import ProbabilityModel, load_model

    path = getattr(args, "model", None)
    if path is None:
        path = spec.model
    if path is None:
        if required:
            raise InputError(f"expected --model FILE (a probability file), a bundled configuration such as"
                             f" sf3/p1, or --model {DETERMINISTIC}: this command computes probabilities")
        return ProbabilityModel.default(problem)
    if path == DETERMINISTIC and not Path(path).exists():
        return ProbabilityModel.default(problem)
    return load_model(resolve_path(path), problem)


def planner_from_args(args: argparse.Namespace, spec: ProblemSpec, problem=None):
    """The planner the arguments ask for (an engine, a plan file or a command), with its limits.

    With no plan source named, a bundled name's planner is used; for files, the
    default depends on ``problem``'s features (:func:`olisipo_pgm.planning.default_planner`):
    ``lpg`` where tamer does not support them, said in one line on standard
    error and kept in the planner's ``chosen_because`` (``plan --json`` prints it).
    """
    from ..planning.plan_cache import cached_default_planner

    name = getattr(args, "planner", None)
    because = None
    by_default = False
    if name is None and not (getattr(args, "plan", None) or getattr(args, "planner_cmd", None)):
        name = spec.planner
        if name is None and problem is not None:
            name, because = cached_default_planner(problem)   # kept on disk: it needs unified-planning
            by_default = True
            if because is not None:
                print(f"olisipo: planner {name}: {because} (name one with --planner)", file=sys.stderr)
    planner = planner_named(args, name)
    planner.chosen_because = because
    planner.chosen_by_default = by_default
    return planner


def planner_named(args: argparse.Namespace, name: str | None):
    """The planner ``name`` (None: the plan file or command of the arguments) with the arguments' limits."""
    from ..planning import DEFAULT_PLANNER_MEMORY, make_planner

    planner = make_planner(name=name, plan_file=getattr(args, "plan", None),
                           command=getattr(args, "planner_cmd", None),
                           timeout=getattr(args, "planner_timeout", None),
                           memory_mib=getattr(args, "planner_memory", DEFAULT_PLANNER_MEMORY))
    if hasattr(planner, "up_validate"):
        planner.up_validate = UP_VALIDATE[getattr(args, "up_validate", "auto")]
    return planner


def plan_from_args(args: argparse.Namespace, spec: ProblemSpec, problem, state=None):
    """Plan the problem from ``:init`` (or ``state``) as the arguments ask, validated.

    Returns
    -------
    (TimedPlan or None, Planner)
        The plan, and the planner (whose ``last_failure`` says why there is no plan).

    A deterministic planner's plan from ``:init`` comes from the disk cache where it is kept
    (:mod:`olisipo_pgm.planning.plan_cache`): the same plan, without unified-planning's import.
    Where the default planner (none named) finds no plan from ``:init``, the other installed
    planners are asked in turn (:func:`~olisipo_pgm.planning.plan_cache.fallback_first_plan`);
    one that plans it is said on standard error and kept as the problem's default.
    """
    planner = planner_from_args(args, spec, problem)
    if state is not None or not planner.chosen_by_default:
        return first_plan_or_none(planner, problem, state), planner
    plan, planner, because = first_plan_or_fallback(args, planner, problem)
    if because is not None:
        print(f"olisipo: planner {planner.name}: {because} (name one with --planner)", file=sys.stderr)
        planner.chosen_because, planner.chosen_by_default = because, True
    return plan, planner


def first_plan_or_fallback(args: argparse.Namespace, planner, problem):
    """The default planner's plan from ``:init``, else the first other installed planner's.

    Returns ``(plan or None, planner, because)``: ``because`` is None when ``planner`` planned it
    (or nothing did); otherwise the planner is the one that planned it, the default's process is
    closed, and ``because`` says why (:func:`~olisipo_pgm.planning.plan_cache.fallback_first_plan`).
    """
    from ..planning.plan_cache import fallback_first_plan

    plan = first_plan_or_none(planner, problem)
    if plan is not None:
        return plan, planner, None
    plan, other, because = fallback_first_plan(planner, problem, lambda name: planner_named(args, name),
                                               first_plan_or_none, fallback_notice(planner))
    if plan is not None:
        planner.close()   # the default's child process, if it has one: the other one plans from here
    return plan, other, because


def fallback_notice(planner):
    """What a command says on standard error before it asks another planner than the default one."""
    def asking(name: str, why: str) -> None:
        print(f"olisipo: {planner.name}, the default planner, found no plan from :init ({why}); asking {name}",
              file=sys.stderr, flush=True)
    return asking


def first_plan_or_none(planner, problem, state=None):
    """The planner's first plan (:func:`~olisipo_pgm.planning.plan_cache.first_plan`), or None.

    A planner's invalid plan is its fault, not the user's input: it is "no plan"
    (exit status 1), with the reason in ``planner.last_failure``, as a planner
    that crashes or times out is.  An invalid plan from the user's own plan file
    (``--plan``) stays an input error (exit status 2, its file and line).
    """
    from ..errors import PlanError
    from ..planning.plan_cache import first_plan
    from ..planning.plan_file import PlanFilePlanner

    try:
        return first_plan(planner, problem, state)
    except PlanError as exc:
        if isinstance(planner, PlanFilePlanner):
            raise
        where = f" (line {exc.line} of its output)" if exc.line else ""
        why = exc.message.removeprefix("invalid plan: ")
        planner.last_failure = planner.last_error = f"planner {planner.name} gave an invalid plan{where}: {why}"
        return None


def no_plan_message(spec: ProblemSpec, planner) -> str:
    """``no plan found for NAME: why`` (the planner's reason where it gave one)."""
    why = getattr(planner, "last_failure", None)
    return f"no plan found for {spec.name}" + (f": {why}" if why else "")


# ------------------------------------------------------------------------------------------------
# States: one format for every option
# ------------------------------------------------------------------------------------------------

_FACT = re.compile(r"\([^()]*\)")


def read_state(value: str, problem, option: str = "--state") -> frozenset[str]:
    """Read an observed state (its true facts) from a file, standard input or inline text.

    ``value`` is a path, ``-`` for standard input, or the facts themselves
    (text with a parenthesis or a bracket that is not an existing file).  The
    text is read by :func:`parse_state_text`.

    Raises
    ------
    InputError
        A file that cannot be read, a malformed state or an unknown fact, with
        the file (or the option), line and column.
    """
    if value == "-":
        return parse_state_text(sys.stdin.read(), problem, "<stdin>")
    path = Path(value)
    if path.is_symlink() or (path.exists() and not path.is_dir()):
        check_regular(path, "a state file")
        try:
            text = path.read_text()
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError(f"cannot read the state file: {getattr(exc, 'strerror', None) or exc}",
                             value) from None
        return parse_state_text(text, problem, value)
    if path.is_dir():
        raise InputError("is a directory: expected a state file, '-' or the facts inline", value)
    if "(" in value or "[" in value:
        return parse_state_text(value, problem, option)
    raise InputError("no such file: expected a state file, '-' or the facts inline, e.g."
                     " '(robot_at m2) (machine_is_working m2)'", value)


def parse_state_text(text: str, problem, source: str) -> frozenset[str]:
    """Parse a state: PDDL-like facts ``(f a) (g b)`` or a YAML / JSON list of facts.

    The first line that is neither blank nor a comment decides: one starting
    with ``(`` begins facts in parentheses, with ``;`` comments; anything else
    is read as YAML (or JSON, a subset), with ``#`` comments, and must be a
    list of facts.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> p = load_problem(*bundled("af3").pddl_paths())
    >>> sorted(parse_state_text("(robot_at m2) ; here\\n(machine_is_working m2)", p, "s"))
    ['(machine_is_working m2)', '(robot_at m2)']
    >>> sorted(parse_state_text('["(robot_at m2)", "(machine_is_working m2)"]', p, "s"))
    ['(machine_is_working m2)', '(robot_at m2)']
    >>> sorted(parse_state_text('- (robot_at m2)\\n- machine_is_working#m2', p, "s"))
    ['(machine_is_working m2)', '(robot_at m2)']
    """
    first = next((ln.strip() for ln in text.splitlines()
                  if ln.strip() and not ln.strip().startswith(("#", ";"))), "")
    if first and not first.startswith("("):
        return _state_yaml(text, problem, source)
    facts = []
    for n, line in enumerate(text.splitlines(), 1):
        code = line.split(";", 1)[0]
        # blank out the facts (same length, so columns stay right) and complain about what is left
        rest = _FACT.sub(lambda m: " " * len(m.group(0)), code)
        if rest.strip():
            raise InputError(f"expected facts such as (pred a1 a2), found"
                             f" {' '.join(rest.split())!r}", source, n, len(rest) - len(rest.lstrip()) + 1)
        for m in _FACT.finditer(code):
            try:
                facts.append(problem.fact(m.group(0)))
            except InputError as exc:
                raise InputError(f"{exc.message}: expected a fact of problem {problem.name}", source, n,
                                 m.start() + 1) from None
    return frozenset(facts)


def _state_yaml(text: str, problem, source: str) -> frozenset[str]:
    import yaml

    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise InputError(f"YAML syntax error: {getattr(exc, 'problem', exc)}", source,
                         mark.line + 1 if mark else None, mark.column + 1 if mark else None) from None
    if data is None:
        data = []
    if not isinstance(data, list) or not all(isinstance(x, str) for x in data):
        raise InputError(f"expected a list of facts such as [\"(pred a1)\"] or facts (pred a1) (pred a2),"
                         f" found {type(data).__name__}", source)
    return problem.check_state(data, source=source)


def domain_names(configs) -> dict[str, str]:
    """``{name: PDDL domain name}`` of the configurations that are not bundled (for figure titles)."""
    from ..pddl import domain_name

    return {c.name: domain_name(c.domain) for c in configs if not is_bundled(c.name)}


_ROLE = re.compile(r":(?:func|class|meth|mod|data|attr|exc):`~?([^`]+)`")


def plain_text(doc: str) -> str:
    r"""Return a docstring as the plain text argparse prints: no reStructuredText markup.

    ````x```` becomes ``x``, a role such as ``:func:`~pkg.mod.name``` becomes
    ``name``, and a literal block's ``::`` becomes ``:``.

    >>> plain_text("Runs ``--trials`` trials (:func:`~olisipo_pgm.experiment.run_experiment`).\n\nExamples::")
    'Runs --trials trials (run_experiment).\n\nExamples:'
    """
    text = _ROLE.sub(lambda m: m.group(1).rsplit(".", 1)[-1], doc)
    text = text.replace("``", "")
    text = re.sub(r"(\S)::$", r"\1:", text, flags=re.MULTILINE)
    return text.strip()


def emit_json(obj: Any) -> None:
    json.dump(obj, sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")


#: The smallest positive normal float: a probability below it is reported by its log10.
MIN_NORMAL = 2.0 ** -1022


def format_probability(p: float, log10_p: float | None = None, fixed: bool = False) -> str:
    """Print a probability: ``.6g`` (``.6f`` with ``fixed`` above 1e-4), or ``10^x`` below the smallest float.

    ``log10_p`` is its ``log10`` where known (the evaluator keeps it beyond the
    smallest float, docs/MODEL.md section 9); a value below the smallest
    normal float is then printed as ``10^-330.120`` instead of 0.

    >>> format_probability(0.25, fixed=True), format_probability(1e-98, fixed=True), format_probability(0.0, -330.12)
    ('0.250000', '1e-98', '10^-330.120')
    """
    if p < MIN_NORMAL and log10_p is not None and log10_p > -math.inf:
        return f"10^{log10_p:.3f}"
    if fixed and (p == 0.0 or p >= 1e-4):
        return f"{p:.6f}"
    return f"{p:.6g}"


def probability_json(name: str, p: float, log10_p: float | None) -> dict:
    """``{name: p}``, or ``{name: None, "log10_" + name: log10_p}`` below the smallest normal float (not 0).

    >>> probability_json("p_success", 0.5, -0.30103), probability_json("p_success", 0.0, -400.5)
    ({'p_success': 0.5}, {'p_success': None, 'log10_p_success': -400.5})
    """
    if p < MIN_NORMAL and log10_p is not None and log10_p > -math.inf:
        return {name: None, "log10_" + name: log10_p}
    return {name: p}
