"""Discharge ``.smt2`` lemmas on two solvers, each reading the text with its own parser.

Every lemma script has two ``check-sat``: the witness of the hypotheses
(expected ``sat``: the lemma is not vacuous) and hypotheses ∧ ¬conclusion
(expected ``unsat``: the lemma holds).  Each solver runs in a process of its
own (:mod:`._solve`), one process for all the scripts, each script in a fresh
context; a script that takes more than ``timeout`` seconds is killed with its
process (cvc5's own time limits do not interrupt its NRA procedures), and a
new process goes on with the scripts after it.  A killed or failing run
answers ``unknown``, never ``unsat``.

cvc5 is a fixed two-configuration portfolio, tried in order: incremental
linearization (``nl-cov=false``: quick on these unsat lemmas, but it rarely
finds models of non-linear formulas) and then its default (cylindrical
algebraic coverings: complete, but it does not finish on the universal L2c).
A check answered by neither stays ``unknown``.  Every configuration but the
last gets at most :data:`FIRST_TRY` seconds.  z3 runs with its defaults.
"""
from __future__ import annotations

import queue
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

from ... import cancel

SOLVE = Path(__file__).with_name("_solve.py")
SOLVERS = ("z3", "cvc5")
#: the configurations of each solver, tried in order until every check is answered
CONFIGS: dict[str, list[dict[str, str]]] = {"z3": [{}], "cvc5": [{"nl-cov": "false"}, {}]}
DEFINITE = ("sat", "unsat")
FIRST_TRY = 15.0  # under load the process start alone can take seconds
BUDGET_SPENT = "the audit's solver budget ran out"
STOPPED = "stopped: the run that asked for it gave up"
POLL = 0.2        # seconds between two looks at a ``stop`` event while a solver works


@dataclass
class SolverRun:
    """One solver's answers to a script's checks (``unknown`` where it gave none);
    ``budget``: the run was cut short (or never started) because the caller's
    deadline passed, not because the script took longer than its timeout."""

    solver: str
    answers: list[str] = field(default_factory=list)
    version: str | None = None
    error: str | None = None
    seconds: float = 0.0
    budget: bool = False


def _reader(stream, q: "queue.Queue[str | None]") -> None:
    for line in stream:
        q.put(line)
    q.put(None)


def _stopped(runs: list[SolverRun], todo: Sequence[int]) -> list[SolverRun]:
    for i in todo:
        runs[i].error = runs[i].error or STOPPED
    return runs


def _run_batch(solver: str, paths: Sequence[Path], options: dict, timeout: float | None,
               deadline: float | None = None,
               stop: threading.Event | None = None) -> list[SolverRun]:
    """Run every script of ``paths`` on ``solver`` in one process (as few as possible):
    each script gets ``timeout`` seconds from its ``file:`` line; a script that
    takes longer is killed, and the process is started again on the scripts after
    it.  ``deadline`` (``time.monotonic()``): no script runs beyond it.  ``stop``:
    once set, the solver is killed within :data:`POLL` seconds and the scripts not
    answered are marked :data:`STOPPED` (the caller gave up on them)."""
    runs = [SolverRun(solver) for _ in paths]
    todo = list(range(len(paths)))
    opts = [f"{k}={v}" for k, v in options.items()]
    while todo:
        cancel.check()   # an interrupt killed the solver: never start another one
        if stop is not None and stop.is_set():
            return _stopped(runs, todo)
        if deadline is not None and time.monotonic() >= deadline:
            for i in todo:
                runs[i].error, runs[i].budget = BUDGET_SPENT, True
            break
        proc = subprocess.Popen([sys.executable, str(SOLVE), solver]
                                + [str(paths[i]) for i in todo] + opts,
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        q: "queue.Queue[str | None]" = queue.Queue()
        threading.Thread(target=_reader, args=(proc.stdout, q), daemon=True).start()
        cur, done, t0, version = None, 0, time.monotonic(), None
        while True:
            ends = [t for t in (t0 + timeout if timeout is not None else None, deadline)
                    if t is not None]
            wait = max(0.0, min(ends) - time.monotonic()) if ends else None
            if stop is not None:   # wake up to look at it
                wait = POLL if wait is None else min(wait, POLL)
            try:
                line = q.get(timeout=wait)
            except queue.Empty:
                if stop is not None and stop.is_set():
                    proc.kill()
                    proc.wait()
                    return _stopped(runs, todo[done if cur is None else cur:])
                if not ends or time.monotonic() < min(ends):
                    continue        # only a look at ``stop``: the script still has time
                proc.kill()
                proc.wait()
                pos = done if cur is None else cur
                late = deadline is not None and time.monotonic() >= deadline and (
                    timeout is None or deadline < t0 + timeout)
                run = runs[todo[pos]]
                run.seconds = time.monotonic() - t0
                run.error, run.budget = (BUDGET_SPENT, True) if late else (
                    f"timeout after {timeout} s", False)
                todo = todo[pos + 1:]
                break
            if line is None:
                rc = proc.wait()
                if cur is None and not done:     # it died before its first script
                    for i in todo:
                        runs[i].error = runs[i].error or f"the solver process ended (exit {rc})"
                    return runs
                if cur is not None:
                    runs[todo[cur]].error = runs[todo[cur]].error or \
                        f"the solver process ended (exit {rc})"
                    done = cur + 1
                todo = todo[done:] if done else []
                break
            key, _, val = line.rstrip("\n").partition(": ")
            if key == "file":
                cur, t0 = int(val), time.monotonic()
            elif key == "done" and cur is not None:
                runs[todo[cur]].seconds = time.monotonic() - t0
                cur, done, t0 = None, int(val) + 1, time.monotonic()
            elif key == "answer" and cur is not None:
                runs[todo[cur]].answers.append(val if val in DEFINITE else "unknown")
            elif key == "version":
                version = val
                if cur is not None:
                    runs[todo[cur]].version = val
            elif key == "error":
                if cur is None:          # before any file: the solver cannot run at all
                    for i in todo[done:]:
                        runs[i].error = val
                    proc.wait()
                    return runs
                runs[todo[cur]].error = val
        for r in runs:
            r.version = r.version or version
    return runs


def run_batch(solver: str, paths: Sequence[Path], checks: Sequence[int],
              timeout: float | None = 60.0, deadline: float | None = None,
              stop: threading.Event | None = None) -> list[SolverRun]:
    """``solver``'s answers to the ``checks[i]`` check-sat of each ``paths[i]`` (the
    portfolio of CONFIGS: a configuration runs, in one process, every script the
    previous ones left with an answer missing)."""
    best = [SolverRun(solver, ["unknown"] * c) for c in checks]
    errors: list[list[str]] = [[] for _ in paths]
    pending = list(range(len(paths)))
    configs = CONFIGS.get(solver, [{}])
    for j, options in enumerate(configs):
        limit = timeout if j == len(configs) - 1 or timeout is None else min(timeout, FIRST_TRY)
        runs = _run_batch(solver, [paths[i] for i in pending], options, limit, deadline, stop)
        for i, run in zip(pending, runs):
            b = best[i]
            b.version = b.version or run.version
            b.seconds += run.seconds
            b.budget = b.budget or run.budget
            if run.error:
                errors[i].append(run.error + (f" ({_opts(options)})" if options else ""))
            for k, ans in enumerate(run.answers[:checks[i]]):
                if b.answers[k] not in DEFINITE:
                    b.answers[k] = ans
        if any(r.error and "not installed" in r.error for r in runs) or \
                (stop is not None and stop.is_set()):
            break
        pending = [i for i in pending if not all(x in DEFINITE for x in best[i].answers)
                   and not best[i].budget]
        if not pending:
            break
    for b, errs in zip(best, errors):
        if any(x not in DEFINITE for x in b.answers) and errs:
            b.error = "; ".join(errs)
    return best


def run_solver(solver: str, path: Path, checks: int, timeout: float | None = 60.0) -> SolverRun:
    """``solver``'s answers to the ``checks`` check-sat of ``path`` (portfolio of CONFIGS)."""
    return run_batch(solver, [path], [checks], timeout)[0]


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
              jobs: int = 1, deadline: float | None = None,
              stop: threading.Event | None = None) -> list[dict[str, SolverRun]]:
    """Run every script on every solver: one process per solver for all the scripts
    (``jobs`` >= 2: the solvers side by side); ``timeout`` per script and
    configuration; ``deadline`` (``time.monotonic()``): nothing runs beyond it, and
    what did not fit is marked ``budget``; ``stop`` (an event): once set, every
    solver is killed and what it had not answered is marked :data:`STOPPED`."""
    paths = list(paths)
    checks = [len(e) for e in expects]
    with ThreadPoolExecutor(max_workers=max(1, min(jobs, len(solvers)))) as pool:
        by_solver = list(pool.map(lambda s: run_batch(s, paths, checks, timeout, deadline, stop),
                                  solvers))
    return [{s: runs[i] for s, runs in zip(solvers, by_solver)} for i in range(len(paths))]


__all__ = ["SolverRun", "run_solver", "run_batch", "verdict", "discharge", "SOLVERS", "CONFIGS",
           "BUDGET_SPENT", "STOPPED"]
