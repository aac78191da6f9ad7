"""The exception family of rimmp-fm.

Every error caused by user input is a :class:`RimmpError`; errors that point
into a spec file are :class:`SpecError` and carry the file, line, column and a
caret excerpt, so the CLI can print ``FILE:LINE:COL: error: message`` and exit
2 without a traceback.  :class:`SpecError` also subclasses :class:`ValueError`
(as pySMT's ``PysmtValueError`` does) so generic callers can catch it.
"""
from __future__ import annotations

from dataclasses import dataclass


class RimmpError(Exception):
    """Root of every error rimmp-fm raises for bad input or unmet requests."""


class SolverNotAvailable(RimmpError):
    """A backend's package or binary is missing; the message says what to install.

    Raised only by a backend's loader, and the only exception a backend
    registry catches (pySMT's ``SolverAPINotFound`` pattern).
    """


@dataclass(frozen=True)
class SourcePos:
    """A position in a source text: 1-based line and column."""

    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.line}:{self.column}"


class SpecError(RimmpError, ValueError):
    """An error located in a spec file (or a formula text)."""

    def __init__(self, message: str, line: int | None = None, column: int | None = None,
                 file: str | None = None, text: str | None = None):
        super().__init__(message)
        self.message = message
        self.line = line
        self.column = column
        self.file = file
        self.text = text

    def __reduce__(self) -> tuple[type[SpecError], tuple[object, ...]]:
        # keep the position across pickling (process pools)
        return (type(self), (self.message, self.line, self.column, self.file, self.text))

    def located(self, file: str | None, text: str | None) -> "SpecError":
        """Fill in the file name and source text if not yet known."""
        if self.file is None:
            self.file = file
        if self.text is None:
            self.text = text
        return self

    def context(self, span: int = 60) -> str:
        """The offending source line with a caret under the column ('' if unknown)."""
        if self.text is None or self.line is None:
            return ""
        lines = self.text.split("\n")  # the parser counts lines by "\n" alone
        if not 1 <= self.line <= len(lines):
            return ""
        src = lines[self.line - 1].rstrip("\r").expandtabs(1)
        col = max(1, self.column or 1)
        start = 0
        if len(src) > 2 * span:  # keep long lines readable around the column
            start = max(0, col - 1 - span)
            src = src[start:start + 2 * span]
        # control characters (ESC[2J clears a terminal) are shown escaped, not sent
        before = _printable(src[:col - 1 - start])
        return f"{_printable(src)}\n{' ' * len(before)}^"

    def location(self) -> str:
        """``FILE:LINE:COL`` (parts that are unknown are left out)."""
        parts = [self.file or "<string>"]
        if self.line is not None:
            parts.append(str(self.line))
            if self.column is not None:
                parts.append(str(self.column))
        return ":".join(parts)

    def __str__(self) -> str:
        return f"{self.location()}: error: {self.message}"


def _printable(s: str) -> str:
    """``s`` with control characters escaped (``\\x1b``), others unchanged."""
    if s.isprintable():
        return s
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in s)


def spec_error_at(pos: "SourcePos | None", message: str) -> SpecError:
    """A :class:`SpecError` at ``pos`` (which may be unknown)."""
    if pos is None:
        return SpecError(message)
    return SpecError(message, pos.line, pos.column)


def restore_pickling() -> None:
    """Undo third-party registrations of our exceptions in ``copyreg``.

    ``dask.distributed`` installs tblib's pickling support, which registers
    every exception class defined at that moment so that its traceback is
    pickled too; frames of our callers then fail to pickle ("cannot pickle
    'module' object") and a SpecError from a worker would lose its position.
    Our exceptions pickle by their own ``__reduce__`` (message and position).
    """
    import copyreg
    todo = [RimmpError]
    while todo:
        cls = todo.pop()
        copyreg.dispatch_table.pop(cls, None)
        todo.extend(cls.__subclasses__())
