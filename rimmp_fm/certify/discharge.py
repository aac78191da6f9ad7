"""Discharge ``.smt2`` lemmas on two solvers, each reading the text with its own parser.

Every lemma script has two ``check-sat``: the witness of the hypotheses
(expected ``sat``: the lemma is not vacuous) and hypotheses ∧ ¬conclusion
(expected ``unsat``: the lemma holds).  Each solver runs in its own process
(:mod:`._solve`), killed after ``timeout`` seconds (cvc5's own time limits do
not interrupt its NRA procedures); a killed or failing run answers
``unknown``, never ``unsat``.

cvc5 is a fixed two-configuration portfolio, tried in order: incremental
linearization (``nl-cov=false``: quick on these unsat lemmas, but it rarely
finds models of non-linear formulas) and then its default (cylindrical
algebraic coverings: complete, but it does not finish on the universal L2c).
A check answered by neither stays ``unknown``.  Every configuration but the
last gets at most :data:`FIRST_TRY` seconds.  z3 runs with its defaults.
"""
from __future__ import annotations

import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

SOLVE = Path(__file__).with_name("_solve.py")
SOLVERS = ("z3", "cvc5")
#: the configurations of each solver, tried in order until every check is answered
CONFIGS: dict[str, list[dict[str, str]]] = {"z3": [{}], "cvc5": [{"nl-cov": "false"}, {}]}
DEFINITE = ("sat", "unsat")
FIRST_TRY = 15.0  # under load the process start alone can take seconds


@dataclass
class SolverRun:
    """One solver's answers to a script's checks (``unknown`` where it gave none)."""

    solver: str
    answers: list[str] = field(default_factory=list)
    version: str | None = None
    error: str | None = None
    seconds: float = 0.0


def _run_once(solver: str, path: Path, options: dict, timeout: float | None) -> SolverRun:
    import time
    cmd = [sys.executable, str(SOLVE), solver, str(path)] + [f"{k}={v}" for k, v in options.items()]
    t0 = time.perf_counter()
    run = SolverRun(solver)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        out = proc.stdout
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        run.error = f"timeout after {timeout} s"
    for line in out.splitlines():
        key, _, val = line.partition(": ")
        if key == "answer":
            run.answers.append(val if val in DEFINITE else "unknown")
        elif key == "version":
            run.version = val
        elif key == "error":
            run.error = val
    run.seconds = time.perf_counter() - t0
    return run


def run_solver(solver: str, path: Path, checks: int, timeout: float | None = 60.0) -> SolverRun:
    """``solver``'s answers to the ``checks`` check-sat of ``path`` (portfolio of CONFIGS)."""
    best = SolverRun(solver, ["unknown"] * checks)
    errors = []
    configs = CONFIGS.get(solver, [{}])
    for j, options in enumerate(configs):
        limit = timeout if j == len(configs) - 1 or timeout is None else min(timeout, FIRST_TRY)
        run = _run_once(solver, path, options, limit)
        best.version = best.version or run.version
        best.seconds += run.seconds
        if run.error:
            errors.append(run.error + (f" ({_opts(options)})" if options else ""))
        for i, ans in enumerate(run.answers[:checks]):
            if best.answers[i] not in DEFINITE:
                best.answers[i] = ans
        if all(x in DEFINITE for x in best.answers) or (run.error and "not installed" in run.error):
            break
    if any(x not in DEFINITE for x in best.answers) and errors:
        best.error = "; ".join(errors)
    return best


def _opts(options: dict) -> str:
    return " ".join(f"--{k}={v}" for k, v in options.items())


def verdict(expect: Sequence[str], runs: dict[str, SolverRun]) -> tuple[str, str]:
    """(status, reason) of a lemma from every solver's answers.

    ``discharged``: every solver gives the expected answers; ``refuted``: some
    solver finds H ∧ ¬C satisfiable (a countermodel) where unsat was expected;
    ``vacuous``: some solver finds the hypotheses unsatisfiable; otherwise
    ``unknown`` (no countermodel, but not proved by every solver)."""
    why = []
    for name, run in runs.items():
        got = run.answers + ["unknown"] * (len(expect) - len(run.answers))
        if got[len(expect) - 1] == "sat" and expect[-1] == "unsat":
            return "refuted", f"{name} answers sat: the negated conclusion has a model"
        if got[0] == "unsat" and expect[0] == "sat":
            return "vacuous", f"{name} answers unsat for the hypotheses at the witness"
        if list(got[:len(expect)]) != list(expect):
            why.append(f"{name} answers {', '.join(got[:len(expect)])}"
                       + (f" ({run.error})" if run.error else ""))
    if why:
        return "unknown", "; ".join(why) + f" (expected {', '.join(expect)})"
    return "discharged", "unsat by " + " and ".join(runs) + "; the hypotheses are satisfiable"


def discharge(paths: Iterable[Path], expects: Sequence[Sequence[str]],
              solvers: Sequence[str] = SOLVERS, timeout: float | None = 60.0,
              jobs: int = 1) -> list[dict[str, SolverRun]]:
    """Run every script on every solver (``jobs`` runs at a time)."""
    paths = list(paths)
    tasks = [(i, s) for i in range(len(paths)) for s in solvers]
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        runs = list(pool.map(lambda job: run_solver(job[1], paths[job[0]],
                                                    len(expects[job[0]]), timeout), tasks))
    out: list[dict[str, SolverRun]] = [{} for _ in paths]
    for (i, s), run in zip(tasks, runs):
        out[i][s] = run
    return out


__all__ = ["SolverRun", "run_solver", "verdict", "discharge", "SOLVERS", "CONFIGS"]
