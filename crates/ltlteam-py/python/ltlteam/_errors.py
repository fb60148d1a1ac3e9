"""The exceptions of ltlteam.

Bad input raises one of these, with the message the command line prints
(the offending line and a caret where there is one). "Infeasible" and
"limit" are not errors: they are statuses of a :class:`ltlteam.Plan`.
"""

from __future__ import annotations

from typing import Optional


class MissionError(ValueError):
    """A mission that cannot be read, or whose task does not fit it.

    Attributes:
        message: what is wrong, in one sentence.
        line: the 1-based line in the mission's text, when known.
        column: the 1-based column, when known.
        path: the mission file, when the mission was read from one. For a
            mission made from a dict, ``line`` and ``column`` point into the
            dict's JSON text, which the message shows.
        help: a hint, such as the name probably meant.
    """

    def __init__(
        self,
        text: str,
        message: str,
        line: Optional[int] = None,
        column: Optional[int] = None,
        path: Optional[str] = None,
        help: Optional[str] = None,
    ) -> None:
        super().__init__(text)
        self.message = message
        self.line = line
        self.column = column
        self.path = path
        self.help = help

    def __reduce__(self):  # type: ignore[no-untyped-def]
        return (
            type(self),
            (self.args[0], self.message, self.line, self.column, self.path, self.help),
        )


class _TextError(ValueError):
    """An error at a line and column of a text (a formula, HOA)."""

    def __init__(self, text: str, message: str, line: int, column: int) -> None:
        super().__init__(text)
        self.message = message
        self.line = line
        self.column = column

    def __reduce__(self):  # type: ignore[no-untyped-def]
        return (type(self), (self.args[0], self.message, self.line, self.column))


class FormulaError(_TextError):
    """A formula that does not parse.

    Attributes:
        message: what is wrong, in one sentence.
        line: the 1-based line in the formula's text.
        column: the 1-based column (in characters) of the problem; the
            exception's text shows a caret under it.
    """


class AutomatonError(_TextError):
    """An automaton (HOA text) that cannot be read.

    Attributes:
        message: what is wrong, in one sentence.
        line: the 1-based line in the HOA text.
        column: the 1-based column.
    """


class RevisionError(ValueError):
    """A revision that names what the mission or the plan does not have
    (an unknown robot or region, a passage that is not an edge), places a
    robot where it cannot be, or gives a task that does not parse; the
    text says which keyword and, for a task, shows a caret under it."""
