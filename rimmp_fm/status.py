"""The typed vocabulary every layer shares: statuses, exit codes, check failures.

A leaf module (it imports nothing of rimmp-fm), so the trusted checking core,
the encoder and the CLI all speak the same words.  The statuses are
:class:`enum.StrEnum`: they compare equal to their value (``Sat.SAT == "sat"``)
and serialise as plain strings, so JSON formats do not change.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass


class SolverStatus(enum.StrEnum):
    """A solver's (or a bounded search's) answer."""

    SAT = "sat"
    UNSAT = "unsat"
    UNKNOWN = "unknown"


class GameStatus(enum.StrEnum):
    """The answer of mission synthesis."""

    REALIZABLE = "realizable"
    UNREALIZABLE = "unrealizable"
    UNKNOWN = "unknown"


class CheckStatus(enum.StrEnum):
    """The verdict of a checker or of the audit."""

    PASSED = "passed"
    FAILED = "failed"
    MALFORMED = "malformed"


class ExitCode(enum.IntEnum):
    """The exit codes of every ``rimmp-check`` command (README "Commands")."""

    OK = 0            # the property holds / the check passed
    FAILS = 1         # the property does not hold / the check failed
    USAGE = 2         # bad input: spec error, usage error, malformed bundle, I/O error
    UNKNOWN = 3       # a solver answered unknown or timed out
    INTERNAL = 70     # a bug in rimmp-fm (EX_SOFTWARE)
    SIGINT = 130      # interrupted by Ctrl-C
    SIGTERM = 143     # terminated by SIGTERM


@dataclass(frozen=True)
class CheckFailure:
    """One failure found by a checker (plan checker, strategy checker, audit).

    ``code``: a stable machine-readable kind (e.g. ``"hash"``, ``"horizon"``,
    ``"segment-collides"``); ``where``: the file, step or claim it concerns;
    ``detail``: the human-readable reason.  Tests match ``code``, people read
    ``detail``.
    """

    code: str
    where: str
    detail: str

    def __str__(self) -> str:
        return f"{self.where}: {self.detail}" if self.where else self.detail


__all__ = ["SolverStatus", "GameStatus", "CheckStatus", "ExitCode", "CheckFailure"]
