"""The SMT backend interface: a Protocol, capabilities as data, results with reasons.

A backend declares what it can do in a frozen
:class:`Capabilities`; a session is a :class:`SolverSession` (a
``typing.Protocol``); :class:`BaseSession` implements the public methods once
(validation, timing, error capture, running inside the session's own pySMT
``Environment``) and leaves the protected hooks ``_add``, ``_check``,
``_values`` and ``_close`` to each backend.

A solver crash, an error or a timeout is never "unsat": :meth:`BaseSession.check`
turns every exception of the hook into ``status="unknown"`` with the reason.

Each call runs inside ``with env:``, which pushes the session's environment
on pySMT's environment stack for the duration of the call, so that pySMT
internals that call ``get_env()`` (printers, parsers, ``FNode`` helpers) use
it rather than the global one.  That stack is process-global: use a session
from one thread at a time (parallelism across processes is fine).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Protocol, Sequence, runtime_checkable

from ..errors import RimmpError

STATUSES = ("sat", "unsat", "unknown")
#: Seconds from which a timeout means "no limit": z3 takes an unsigned 32-bit number
#: of milliseconds, so ``timeout=float("inf")`` or 1e9 would otherwise make the backend
#: refuse to start and every answer "unknown".
MAX_TIMEOUT = 2 ** 31 / 1000
LINEAR_LOGICS = frozenset({"QF_LRA", "QF_LIA", "QF_LIRA"})


class BackendError(RimmpError, ValueError):
    """A bad backend request: unknown name, unsupported logic, bad option."""


@dataclass(frozen=True)
class Capabilities:
    """What a backend offers through this interface (not what the solver could do)."""

    logics: frozenset[str] = LINEAR_LOGICS
    incremental: bool = True   # add assertions after a check and check again
    models: bool = True        # values of symbols after "sat"
    unsat_cores: bool = True   # the failed assumptions after "unsat"
    proofs: bool = False
    native: bool = True        # in-process API (False: external process or file)
    decides: bool = True       # answers sat/unsat at all (False: writes a script)
    templates: bool = False    # native instances of a converted template (substitution)
    proves_unsat: bool = False  # an "unsat" comes with a certificate the trusted core checks

    def lacks(self, req: "Requirements") -> list[str]:
        """What this backend lacks to serve ``req`` (empty: it fits)."""
        out = []
        if req.logic is not None and req.logic not in self.logics:
            out.append(f"logic {req.logic}")
        for flag in ("decides", "incremental", "models", "unsat_cores", "proofs",
                     "proves_unsat"):
            if getattr(req, flag) and not getattr(self, flag):
                out.append("solving" if flag == "decides" else flag.replace("_", " "))
        return out


#: What each backend offers, declared once as data (the session classes use these).
CAPABILITIES: dict[str, Capabilities] = {
    "z3": Capabilities(native=True, templates=True),
    "cvc5": Capabilities(native=True, templates=True),
    "yices": Capabilities(native=False, templates=True),
    "smtlib": Capabilities(incremental=False, models=False, unsat_cores=False,
                           native=False, decides=False),
    # the certifying producer (rimmp_fm.tmp.unsatcert): it solves the trusted core's
    # own clauses (exact rationals, QF_LRA with finite domains), not a pySMT session
    "certify": Capabilities(logics=frozenset({"QF_LRA"}), incremental=False, models=False,
                            unsat_cores=False, native=True, proves_unsat=True),
}


@dataclass(frozen=True)
class Requirements:
    """What a caller needs from a backend (matched against :class:`Capabilities`)."""

    logic: str | None = None
    decides: bool = True
    incremental: bool = False
    models: bool = False
    unsat_cores: bool = False
    proofs: bool = False
    proves_unsat: bool = False


@dataclass
class SolverResult:
    """One ``check``: status, the reason for "unknown", the failed assumptions, statistics."""

    status: str
    reason: str | None = None
    core: list | None = None  # the assumption literals in the core, or None (no cores)
    stats: dict[str, Any] = field(default_factory=dict)


@runtime_checkable
class SolverSession(Protocol):
    """One solver instance over one pySMT environment (conformance: tests/solvers)."""

    name: str
    capabilities: Capabilities
    env: Any

    def add(self, formula) -> None:
        """Assert ``formula`` (a pySMT boolean term of ``env``) permanently."""

    def check(self, assumptions: Sequence = (), label: str | None = None) -> SolverResult:
        """Satisfiability of the assertions under the assumption literals."""

    def values(self, symbols: Iterable) -> dict:
        """After "sat": symbol -> constant term, or None where the solver has no value."""

    def close(self) -> None:
        """Release the solver (idempotent)."""


class BaseSession:
    """Public methods validate, time and guard; backends implement the ``_`` hooks."""

    name = "base"
    capabilities = Capabilities()
    #: A deepening puts its boundary in a :meth:`push` / :meth:`pop` scope rather
    #: than under an assumption literal (where the backend is faster that way).
    scoped_boundary = False

    def __init__(self, env, logic: str, timeout: float | None = None):
        if logic not in self.capabilities.logics:
            raise BackendError(f"backend {self.name!r} does not support logic {logic} "
                               f"(it supports {', '.join(sorted(self.capabilities.logics))})")
        if timeout is not None and (isinstance(timeout, bool) or not timeout > 0):
            raise BackendError(f"timeout must be a positive number of seconds, not {timeout!r}")
        self.env = env
        self.logic = logic
        self.timeout = None if timeout is None or timeout >= MAX_TIMEOUT else timeout
        self.n_assertions = 0
        self.n_checks = 0
        self.broken: str | None = None  # why the solver can no longer be used
        self.last_status: str | None = None
        self._new = 0

    @property
    def alive(self) -> bool:
        return self.broken is None

    # ------------------------------------------------------------ public
    def add(self, formula) -> None:
        if self.broken:
            return
        try:
            with self.env:
                self._add(formula)
        except Exception as e:  # recorded; the next check answers "unknown"
            self.broken = f"{self.name} rejected an assertion: {type(e).__name__}: {e}"
        self.n_assertions += 1
        self._new += 1

    def check(self, assumptions: Sequence = (), label: str | None = None) -> SolverResult:
        assumptions = list(assumptions)
        self.n_checks += 1
        stats = {"backend": self.name, "assertions": self.n_assertions,
                 "new_assertions": self._new, "assumptions": len(assumptions)}
        self._new = 0
        t0 = time.perf_counter()
        if self.broken:
            res = SolverResult("unknown", self.broken)
        else:
            try:
                with self.env:
                    res = self._check(assumptions, label)
            except Exception as e:
                res = SolverResult("unknown", self._error_reason(e))
                if not self._recoverable(e):
                    self.broken = res.reason
        stats["seconds"] = time.perf_counter() - t0
        stats.update(res.stats)
        res.stats = stats
        if res.status not in STATUSES:  # an internal invariant of the backends
            raise AssertionError(f"backend {self.name} returned status {res.status!r}")
        self.last_status = res.status
        return res

    def template(self, formula, placeholders: Sequence):
        """``formula`` (over the placeholder symbols) converted once, for :meth:`add_instances`.

        Only for backends with ``capabilities.templates``.  An error breaks the
        session (the next check answers "unknown") and returns None."""
        if self.broken:
            return None
        try:
            with self.env:
                return self._template(formula, list(placeholders))
        except Exception as e:
            self.broken = f"{self.name} rejected a template: {type(e).__name__}: {e}"
            return None

    def add_instances(self, template, instances: Iterable[Sequence], guard=None) -> None:
        """Assert the conjunction of ``template`` with its placeholders replaced by each
        tuple of ``instances`` (pySMT symbols of ``env``, in placeholder order), all under
        ``guard`` (a pySMT literal) when one is given.  The same assertion as adding the
        substituted pySMT terms, without building or converting them term by term."""
        if self.broken or template is None:
            return
        try:
            with self.env:
                self._add_instances(template, [list(i) for i in instances], guard)
        except Exception as e:  # recorded; the next check answers "unknown"
            self.broken = f"{self.name} rejected an assertion: {type(e).__name__}: {e}"
        self.n_assertions += 1
        self._new += 1

    def push(self) -> None:
        """Open an assertion scope (backends with ``scoped_boundary``)."""
        self._scope(self._push, "push")

    def pop(self) -> None:
        """Drop the assertions of the innermost scope.  A failure breaks the session:
        the scope's assertions might still be there, so no later answer is trusted."""
        self._scope(self._pop, "pop")

    def _scope(self, hook, what: str) -> None:
        if self.broken:
            return
        try:
            with self.env:
                hook()
        except Exception as e:
            self.broken = f"{self.name} failed to {what}: {type(e).__name__}: {e}"

    def values(self, symbols: Iterable) -> dict:
        symbols = list(symbols)
        if self.last_status != "sat" or not self.capabilities.models:
            return {s: None for s in symbols}
        with self.env:
            return self._values(symbols)

    def close(self) -> None:
        if getattr(self, "_closed", False):
            return
        self._closed = True
        try:
            with self.env:
                self._close()
        except Exception:  # closing a crashed solver must not raise
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # ------------------------------------------------------------ hooks
    def _add(self, formula) -> None:
        raise NotImplementedError

    def _check(self, assumptions: list, label: str | None) -> SolverResult:
        raise NotImplementedError

    def _values(self, symbols: list) -> dict:
        raise NotImplementedError

    def _push(self) -> None:
        raise NotImplementedError(f"backend {self.name} has no scopes")

    def _pop(self) -> None:
        raise NotImplementedError(f"backend {self.name} has no scopes")

    def _template(self, formula, placeholders: list):
        raise NotImplementedError(f"backend {self.name} has no templates")

    def _add_instances(self, template, instances: list, guard) -> None:
        raise NotImplementedError(f"backend {self.name} has no templates")

    def _close(self) -> None:
        pass

    def _error_reason(self, e: Exception) -> str:
        return f"{self.name} failed: {type(e).__name__}: {e}"

    def _recoverable(self, e: Exception) -> bool:
        """Whether the solver can still be used after ``e`` (default: no)."""
        return False


def core_from(assumptions: Sequence, failed: Iterable, key=lambda t: t) -> list:
    """The assumptions whose ``key`` is among ``failed``, in assumption order."""
    failed = set(failed)
    return [a for a in assumptions if key(a) in failed]


def ms(seconds: float) -> int:
    """A timeout in whole milliseconds (at least 1)."""
    return max(1, int(round(seconds * 1000)))


def numeric_stats(items: Mapping) -> dict[str, Any]:
    """Solver statistics restricted to numbers (for JSON reports)."""
    return {str(k): v for k, v in items.items() if isinstance(v, (int, float))}
