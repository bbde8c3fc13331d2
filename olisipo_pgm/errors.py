"""Exceptions of olisipo_pgm.

Every error caused by user input is an :class:`OlisipoError`.  Its message has
the form ``path:line:col: what was expected, what was found`` (line and column
where the input has them), so that the command line can print it as one line
and exit with status 2.  Any other exception is a bug.
"""

from __future__ import annotations

__all__ = [
    "OlisipoError",
    "InputError",
    "UnknownNameError",
    "PDDLError",
    "UnsupportedFeatureError",
    "PlanError",
    "PlannerError",
    "ModelError",
    "ExecutionError",
]


class OlisipoError(Exception):
    """Root of every error olisipo_pgm raises on bad input or an impossible request."""


class InputError(OlisipoError, ValueError):
    """An input file or value is malformed.

    It is also a :class:`ValueError`, the exception Python code expects for a
    bad value, so that callers that catch ``ValueError`` keep working.

    Parameters
    ----------
    message : str
        What was expected and what was found.
    path : str or None
        The file the input came from, if any.
    line, col : int or None
        1-based position in the file, where known.
    """

    def __init__(self, message: str, path: str | None = None,
                 line: int | None = None, col: int | None = None):
        self.message = message
        self.path = None if path is None else str(path)
        self.line = line
        self.col = col
        super().__init__(self.located())

    def located(self) -> str:
        """Return the message prefixed with ``path:line:col:`` where known."""
        parts = [p for p in (self.path, self.line, self.col) if p is not None]
        prefix = ":".join(str(p) for p in parts)
        return f"{prefix}: {self.message}" if prefix else self.message

    def __str__(self) -> str:
        return self.located()


class UnknownNameError(InputError, KeyError):
    """A name (a bundled problem, a pattern) is not known; also a :class:`KeyError`.

    >>> str(UnknownNameError("no bundled problem 'x'"))
    "no bundled problem 'x'"
    """


class PDDLError(InputError):
    """A PDDL domain or problem cannot be read."""


class UnsupportedFeatureError(PDDLError):
    """A PDDL file uses a feature outside docs/MODEL.md section 1."""


class PlanError(InputError):
    """A plan is malformed or does not solve its problem."""


class PlannerError(OlisipoError):
    """A planner is unknown, failed to run, or found no plan."""


class ModelError(InputError):
    """A probability file is malformed or names something the problem lacks."""


class ExecutionError(OlisipoError):
    """A request to an executor or the world is impossible (for example a state naming unknown facts)."""
