"""Re-running the unsat claims of a bundle on two solvers (audit step 6).

"No plan within K_max", "no plan with K < k" and every refuted pair behind a
counter-strategy over computed moves have no witness: the audit regenerates
each query from the bundle's spec with the installed encoder
(:func:`rimmp_fm.tmp.plan`, ITMP) and asks two solvers now.  Agreement on
unsat at every K makes the claim *confirmed* (never *certified*: both runs
read the same encoding; the rule is :attr:`rimmp_fm.check.verdict.Rerun.confirmed`,
in the trusted core).  This module is outside the trusted core on purpose
and loads the encoder only when called.

With a ``deadline`` (the audit's solver budget) each backend's run is a forked
child process, killed when the deadline passes: the run is then ``budget``
(not re-checked), never an answer.
"""
from __future__ import annotations

from typing import Any, Mapping, Sequence

from ...check.verdict import Rerun
from ...status import SolverStatus
from ..braking.discharge import BUDGET_SPENT

RERUN_SOLVERS = ("z3", "cvc5")


def rerun(spec: Any, upto: int, *, problem: str | None = None,
          source: Mapping[str, Any] | None = None, target: Mapping[str, Any] | None = None,
          backends: Sequence[str] = RERUN_SOLVERS, timeout: float | None = 60.0,
          deadline: float | None = None) -> Rerun:
    """Re-ask "is there a plan with K < ``upto``?" on every backend (ITMP from K = 0);
    ``deadline`` (``time.monotonic()``): no run goes beyond it."""
    from ...tmp import plan
    answers: list[tuple[str, tuple[SolverStatus, ...]]] = []
    errors: list[tuple[str, str]] = []
    budget = False
    if deadline is not None and upto > 0:
        spec = _warm(spec, problem, source, target)
    for b in backends:
        if upto <= 0:
            answers.append((b, ()))
            continue
        query = dict(problem=problem, source=source, target=target, backend=b,
                     k_max=upto - 1, timeout=timeout)
        if deadline is not None:
            got = _before(deadline, plan, spec, query)
            if got is None:
                errors.append((b, BUDGET_SPENT))
                budget = True
                continue
            kind, value = got
            if kind == "error":
                errors.append((b, str(value)))
            else:
                statuses: Any = value      # the child sends a list of status strings
                answers.append((b, tuple(SolverStatus(x) for x in statuses)))
            continue
        try:
            res = plan(spec, **query)
        except Exception as e:     # a missing solver, a rejected model: not confirmed
            errors.append((b, f"{type(e).__name__}: {e}"))
            continue
        answers.append((b, tuple(SolverStatus(h.status) for h in res.horizons)))
    return Rerun(upto, tuple(answers), tuple(errors), budget)


def _warm(spec: Any, problem: Any, source: Any, target: Any) -> Any:
    """The loaded spec with its task encoding cached, built here once: every forked
    re-run inherits it instead of building it again for each backend."""
    from ...tmp.formulas import task_encoding
    from ...tmp.itmp import as_spec, resolve
    try:
        spec = as_spec(spec)
        task_encoding(spec, resolve(spec, problem, source, target)[1])
    except Exception:   # the re-run itself reports what is wrong, as before
        pass
    return spec


def _child(conn: Any, plan: Any, spec: Any, query: dict[str, Any]) -> None:
    try:
        res = plan(spec, **query)
        conn.send(("answers", [str(h.status) for h in res.horizons]))
    except BaseException as e:    # reported to the parent, which decides
        conn.send(("error", f"{type(e).__name__}: {e}"))
    finally:
        conn.close()


def _before(deadline: float, plan: Any, spec: Any, query: dict[str, Any]
            ) -> tuple[str, object] | None:
    """``plan(spec, **query)`` in a forked child: ("answers", statuses) or ("error",
    why), or None if the deadline passed first (the child is killed)."""
    import multiprocessing as mp
    import time
    left = deadline - time.monotonic()
    if left <= 0:
        return None
    if query.get("timeout") is None or query["timeout"] > left:
        query = {**query, "timeout": left}
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(child, plan, spec, query), daemon=True)
    proc.start()
    child.close()
    try:
        if parent.poll(max(0.0, deadline - time.monotonic())):
            try:
                got: tuple[str, object] = parent.recv()
                return got
            except EOFError:
                return "error", f"the re-run process ended (exit {proc.exitcode})"
        return None
    finally:
        if proc.is_alive():
            proc.kill()
        proc.join()
        parent.close()


__all__ = ["Rerun", "rerun", "RERUN_SOLVERS", "BUDGET_SPENT"]
