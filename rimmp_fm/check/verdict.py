"""The verdict rules of an audit: what each claim part earns, and what the audit exits with.

A claim part is *certified* when a witness in the bundle was re-checked by this
core and every check it relies on ran and passed; *confirmed* when an unsat
question was re-run now and two solvers answered unsat at every K
(:attr:`Rerun.confirmed`); *not re-checked* when something it relies on did
not run (no solvers, a spent solver budget, or nothing is claimed); *failed*
otherwise.  A check that was skipped never counts as passed: a part whose
file failed an earlier check (its hash, say) is *failed*, and a verdict that
rests on a part that was not re-checked is at most *not re-checked* itself.

The audit exits 0 only when every claim part is certified or confirmed; with
no failure but a part not re-checked it exits 3 (:func:`exit_code`).
"""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Iterable, Mapping, Sequence

from ..status import CheckFailure, CheckStatus, ExitCode, SolverStatus


class Verdict(enum.StrEnum):
    CERTIFIED = "certified"            # a witness re-checked by the trusted core
    CONFIRMED = "confirmed"            # re-run now by two solvers, both unsat
    NOT_RECHECKED = "not re-checked"   # no solver run, a spent budget, or nothing claimed
    FAILED = "failed"


@dataclass(frozen=True)
class AuditFailure(CheckFailure):
    """A failure of the audit: ``where`` is the file, ``claim`` the claim it concerns."""

    claim: str | None = None

    @property
    def file(self) -> str:
        return self.where

    @property
    def reason(self) -> str:
        return self.detail

    def __str__(self) -> str:
        about = f" [{shown(self.claim)}]" if self.claim else ""
        return f"{shown(self.where)}{about}: {shown(self.detail)}"


def failure(file: str, reason: str, claim: str | None = None) -> AuditFailure:
    return AuditFailure("audit", file, reason, claim)


@dataclass(frozen=True)
class ClaimVerdict:
    claim: str          # the claim's id
    statement: str      # what is claimed (one part of the claim)
    verdict: Verdict
    detail: str = ""


SEE_FAILURES = "see the failures"
NO_SOLVERS = "no solvers were run"
NOTHING_CLAIMED = "nothing is claimed"
SKIPPED = "not checked: its file failed an earlier check"
#: a part that rests on no refuted pair: nothing was re-run, and nothing had to be
NOTHING_TO_CONFIRM = ("nothing to confirm: the counter-strategy relies on no refuted pair "
                      "(the trusted core's strategy check found none it needs)")


def budget_note(budget: float | None, what: str = "this re-run") -> str:
    shown = f" of {budget:g} s" if budget is not None else ""
    return (f"the audit's solver budget{shown} ran out before {what} finished "
            "(--solver-budget S gives more)")


@dataclass(frozen=True)
class Rerun:
    """Each backend's answers for K = 0, 1, … of one unsat question re-run now (a
    backend stops at its first sat)."""

    upto: int                                  # the claim: no plan with K < upto
    answers: tuple[tuple[str, tuple[SolverStatus, ...]], ...]
    errors: tuple[tuple[str, str], ...] = ()   # backend -> why it could not run
    budget: bool = False                       # a run was stopped by the deadline

    @property
    def confirmed(self) -> bool:
        """Two backends or more, none in error, each unsat at every K < upto."""
        return not self.errors and len(self.answers) >= 2 and all(
            len(a) == self.upto and all(x == SolverStatus.UNSAT for x in a)
            for _, a in self.answers)

    @property
    def refuted_by(self) -> list[tuple[str, int]]:
        """(backend, K) where a backend found a plan within the claimed bound."""
        return [(b, a.index(SolverStatus.SAT)) for b, a in self.answers
                if SolverStatus.SAT in a]

    @property
    def late(self) -> bool:
        """Not decided either way because the budget ran out (a found plan still counts)."""
        return self.budget and not self.refuted_by

    def summary(self) -> str:
        parts = [f"{b}: {', '.join(map(str, a)) or 'nothing'}" for b, a in self.answers]
        parts += [f"{b}: {why}" for b, why in self.errors]
        return "; ".join(parts)

    def why_not(self) -> str:
        """Why the question is not confirmed (for a failure)."""
        found = self.refuted_by
        if found:
            return f"{found[0][0]} finds a plan at K = {found[0][1]}"
        return f"not unsat on two solvers: {self.summary()}"


def witness(checked: bool, ok: bool) -> tuple[Verdict, str]:
    """A witness part (a plan, a strategy): certified only if its check ran and passed."""
    if not checked:
        return Verdict.FAILED, SKIPPED
    return (Verdict.CERTIFIED, "re-checked by the trusted core") if ok else \
        (Verdict.FAILED, SEE_FAILURES)


def rerun_verdict(r: Rerun, budget: float | None) -> tuple[Verdict, str]:
    """An unsat part from its re-run."""
    if r.late:
        return Verdict.NOT_RECHECKED, budget_note(budget)
    if r.confirmed:
        return Verdict.CONFIRMED, f"re-run now: unsat on {' and '.join(b for b, _ in r.answers)}"
    return Verdict.FAILED, r.why_not()


def pairs_verdict(used: int, bad: int, late: int, budget: float | None
                  ) -> tuple[Verdict, str]:
    """The refuted pairs a counter-strategy relies on, from their re-runs.  With no
    pair (``used == 0``) nothing was re-run: that is no confirmation, and is not said
    to be one; the part holds because the strategy check needs no pair."""
    if not used:
        return Verdict.CERTIFIED, NOTHING_TO_CONFIRM
    if bad:
        return Verdict.FAILED, f"{bad} pair(s) not confirmed"
    if late:
        return Verdict.NOT_RECHECKED, (
            f"{used - late} of {used} pair(s) re-run now and unsat on two solvers; "
            + budget_note(budget, "the rest"))
    return Verdict.CONFIRMED, f"every one of the {used} pair(s) re-run now: unsat on two solvers"


def resting_on(own: tuple[Verdict, str], parts: Sequence[Verdict]) -> tuple[Verdict, str]:
    """A verdict that relies on other parts: never better than the weakest of them
    (a counter-strategy over computed moves rests on its refuted pairs)."""
    verdict, detail = own
    if verdict != Verdict.CERTIFIED:
        return own
    if Verdict.FAILED in parts:
        return Verdict.FAILED, "a part it relies on failed: " + SEE_FAILURES
    if Verdict.NOT_RECHECKED in parts:
        return Verdict.NOT_RECHECKED, ("re-checked by the trusted core, but it relies on "
                                      "refuted pairs that were not re-run")
    return verdict, detail


def missing(claim_ids: Iterable[str], verdicts: Sequence[ClaimVerdict],
            failed: bool) -> list[ClaimVerdict]:
    """A line for every claim that got no verdict (a check that stopped early): failed
    if the audit found failures, else not re-checked; never silently absent."""
    have = {v.claim for v in verdicts}
    return [ClaimVerdict(c, "(no verdict reached)", Verdict.FAILED if failed
                         else Verdict.NOT_RECHECKED, SEE_FAILURES if failed else
                         "the audit reached no verdict for this claim")
            for c in claim_ids if c not in have]


def on_bad_files(verdicts: Sequence[ClaimVerdict], files: Mapping[str, Iterable[str]],
                 bad: Iterable[str]) -> list[ClaimVerdict]:
    """Every verdict, a certified or confirmed one made failed when a file its claim rests
    on (``files``: claim id -> its files) failed an earlier check (its hash, say)."""
    bad = set(bad)
    out = []
    for v in verdicts:
        hit = sorted(set(files.get(v.claim, ())) & bad)
        if hit and v.verdict in (Verdict.CERTIFIED, Verdict.CONFIRMED):
            v = ClaimVerdict(v.claim, v.statement, Verdict.FAILED,
                             f"{SKIPPED.removeprefix('not checked: ')}: {', '.join(hit)}")
        out.append(v)
    return out


def fully_checked(verdicts: Sequence[ClaimVerdict]) -> bool:
    """Every claim part certified or confirmed (and there is at least one)."""
    return bool(verdicts) and all(v.verdict in (Verdict.CERTIFIED, Verdict.CONFIRMED)
                                  for v in verdicts)


def exit_code(status: CheckStatus, verdicts: Sequence[ClaimVerdict]) -> int:
    """0 passed and fully checked; 3 passed but some part not re-checked; 1 failed;
    2 malformed."""
    if status == CheckStatus.MALFORMED:
        return int(ExitCode.USAGE)
    if status == CheckStatus.FAILED or any(v.verdict == Verdict.FAILED for v in verdicts):
        return int(ExitCode.FAILS)
    return int(ExitCode.OK) if fully_checked(verdicts) else int(ExitCode.UNKNOWN)


def shown(s: object) -> str:
    """Text from a bundle as it may be printed: control characters (ANSI escapes
    included), lone surrogates and other unprintable characters escaped."""
    # the rule of errors._printable (spec errors), kept apart on purpose: what the
    # audit prints of a hostile bundle is the trusted core's own rule
    text = str(s)
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in text)


__all__ = ["Verdict", "AuditFailure", "failure", "ClaimVerdict", "Rerun", "witness",
           "rerun_verdict", "pairs_verdict", "resting_on", "missing", "on_bad_files", "fully_checked",
           "exit_code", "shown", "budget_note", "SEE_FAILURES", "NO_SOLVERS",
           "NOTHING_CLAIMED", "NOTHING_TO_CONFIRM", "SKIPPED"]
