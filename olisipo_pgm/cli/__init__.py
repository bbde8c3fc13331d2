"""The ``olisipo`` command line.

Each subcommand lives in its own module of this package and defines
``ORDER`` (its place in ``--help``) and ``register(subparsers)``, which adds a
parser whose ``func(args) -> int`` runs it.  :func:`main` catches
:class:`~olisipo_pgm.errors.OlisipoError`, prints its one line to stderr and
returns 2; any other exception is a bug and propagates.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from .. import __version__
from ..errors import OlisipoError

__all__ = ["main", "build_parser", "OlisipoArgumentParser"]


class OlisipoArgumentParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line with a hint, not argparse's usage block.

    Subcommand parsers inherit the class (``add_subparsers`` uses the parent's type).
    """

    def error(self, message: str):
        """Print ``olisipo: error: MESSAGE (see PROG --help)`` to stderr and exit with status 2."""
        message = " ".join(message.split())
        self.exit(2, f"olisipo: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser with every subcommand module registered."""
    parser = OlisipoArgumentParser(
        prog="olisipo",
        description="Execute PDDL 2.1 temporal plans robustly under uncertainty (OLISIPO, TIME 2021).")
    parser.add_argument("--version", action="version", version=f"olisipo_pgm {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    modules = []
    for info in pkgutil.iter_modules(__path__):
        if info.name.startswith("_") or info.name == "common":
            continue
        mod = importlib.import_module(f"{__name__}.{info.name}")
        modules.append(mod)
    for mod in sorted(modules, key=lambda m: (getattr(m, "ORDER", 100), m.__name__)):
        mod.register(sub)
    return parser


def _one_value_options(parser: argparse.ArgumentParser, command: str) -> set[str]:
    """The option strings of ``command`` that take exactly one value."""
    sub = next((a for a in parser._actions if isinstance(a, argparse._SubParsersAction)), None)
    chosen = None if sub is None else sub.choices.get(command)
    if chosen is None:
        return set()
    return {o for a in chosen._actions if a.option_strings and a.nargs is None
            and isinstance(a, (argparse._StoreAction, argparse._AppendAction)) for o in a.option_strings}


def _join_dash_values(parser: argparse.ArgumentParser, argv: list[str]) -> list[str]:
    """``--prior -1,nan`` as ``--prior=-1,nan``: argparse reads a value that starts with ``-`` as an option.

    Only for options that take one value, and only when the next word is not an option of the
    command (``--json``), so that the value reaches the option's own check and its message.
    """
    command = next((a for a in argv if not a.startswith("-")), None)
    options = _one_value_options(parser, command) if command else set()
    sub = next((a for a in parser._actions if isinstance(a, argparse._SubParsersAction)), None)
    known = set(sub.choices[command]._option_string_actions) if options else set()
    out, i = [], 0
    while i < len(argv):
        word = argv[i]
        if (word in options and i + 1 < len(argv) and argv[i + 1].startswith("-") and argv[i + 1] != "-"
                and argv[i + 1].split("=", 1)[0] not in known):
            out.append(f"{word}={argv[i + 1]}")
            i += 2
            continue
        out.append(word)
        i += 1
    return out


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status (0 success, 1 a failed run, 2 bad input, 130 interrupted)."""
    parser = build_parser()
    argv = _join_dash_values(parser, list(sys.argv[1:] if argv is None else argv))
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except OlisipoError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into head and the like
        return 0
