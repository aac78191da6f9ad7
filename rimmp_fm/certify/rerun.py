"""Re-running the unsat claims of a bundle on two solvers (audit step 6).

"No plan within K_max", "no plan with K < k" and every refuted pair behind a
counter-strategy over computed moves have no witness: the audit regenerates
each query from the bundle's spec with the installed encoder
(:func:`rimmp_fm.tmp.plan`, ITMP) and asks two solvers now.  Agreement on
unsat at every K makes the claim *confirmed* (never *certified*: both runs
read the same encoding).  This module is outside the trusted core on purpose
and loads the encoder only when called.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..status import SolverStatus

RERUN_SOLVERS = ("z3", "cvc5")


@dataclass(frozen=True)
class Rerun:
    """Each backend's answers for K = 0, 1, … (it stops at the first sat)."""

    upto: int                                  # the claim: no plan with K < upto
    answers: tuple[tuple[str, tuple[SolverStatus, ...]], ...]
    errors: tuple[tuple[str, str], ...] = ()   # backend -> why it could not run

    @property
    def confirmed(self) -> bool:
        return not self.errors and len(self.answers) >= 2 and all(
            len(a) == self.upto and all(x == SolverStatus.UNSAT for x in a)
            for _, a in self.answers)

    @property
    def refuted_by(self) -> list[tuple[str, int]]:
        """(backend, K) where a backend found a plan within the claimed bound."""
        return [(b, a.index(SolverStatus.SAT)) for b, a in self.answers
                if SolverStatus.SAT in a]

    def summary(self) -> str:
        parts = [f"{b}: {', '.join(map(str, a)) or 'nothing'}" for b, a in self.answers]
        parts += [f"{b}: {why}" for b, why in self.errors]
        return "; ".join(parts)


def rerun(spec, upto: int, *, problem=None, source=None, target=None,
          backends=RERUN_SOLVERS, timeout: float | None = 60.0) -> Rerun:
    """Re-ask "is there a plan with K < ``upto``?" on every backend (ITMP from K = 0)."""
    from ..tmp import plan
    answers, errors = [], []
    for b in backends:
        if upto <= 0:
            answers.append((b, ()))
            continue
        try:
            res = plan(spec, problem=problem, source=source, target=target, backend=b,
                       k_max=upto - 1, timeout=timeout)
        except Exception as e:     # a missing solver, a rejected model: not confirmed
            errors.append((b, f"{type(e).__name__}: {e}"))
            continue
        answers.append((b, tuple(SolverStatus(h.status) for h in res.horizons)))
    return Rerun(upto, tuple(answers), tuple(errors))


__all__ = ["Rerun", "rerun", "RERUN_SOLVERS"]
