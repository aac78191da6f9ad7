"""Bounded checking of LTL_K formulas: ``bounded_check`` and the deepening ``BMCSession``.

``BMCSession(groups, ...).check(k)`` decides whether some trace s0 … sk
satisfies the conjunction of the named groups at instant 0 under the chosen
semantics (DESIGN.md "Semantics"), using the linear encoding of
:mod:`rimmp_fm.logic.encode`.  It is meant to be called for k = 0, 1, 2, …
(the ITMP loop, seed Alg. 2):

* *incremental* (default, when the backend is incremental): one solver for
  the whole session.  Instant-local constraints (variable domains, the
  definitions of the temporal literals at k < K) are asserted once and kept;
  the boundary at K (the last instant / the loop, and ``x@(K+j) = x@K`` for
  primed terms) is asserted under a fresh literal ``bound$K`` that is passed
  as an assumption, and retired (asserted false) when K grows.  A smaller k
  than the one already encoded starts over.
* *non-incremental*: a fresh solver and a complete encoding per k (the
  benchmark baseline; also what backends without incremental solving get).

Where the backend has templates (z3, cvc5: ``Capabilities.templates``) and
no script is recorded, the step and boundary constraints are not built per
instant: one generic instant over placeholders (:class:`~rimmp_fm.logic.encode.Templates`)
is converted once and instantiated per k by the solver's own substitution,
which gives the same terms (``tests/logic/test_templates.py``) at a fraction
of the cost of building and converting pySMT terms instant by instant.

Each group is asserted as ``grp$i → [[φ_i]]_0`` with ``grp$i`` assumed, so a
backend with unsat cores reports which groups are in the core
(:attr:`BMCResult.core`, with their origins in :attr:`BMCResult.core_origins`).
A solver error, crash or timeout is ``status="unknown"`` with a reason, never
"unsat"; an error of the encoding itself (ours, not the solver's) is raised.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping

from ..errors import RimmpError
from ..solvers import registry
from ..solvers.base import BackendError
from ..status import SolverStatus
from . import ast as A
from .encode import SEMANTICS, Encoder
from .groups import Group, logic_of, resolve_groups


@dataclass(frozen=True)
class BMCResult:
    """The answer for one bound k (``status`` a :class:`~rimmp_fm.status.SolverStatus`).

    ``trace`` (when "sat"): k+1 states, each mapping every variable (of the
    formula and of ``types``) to an exact value: bool, int, Fraction, or the
    enumeration value's name.  ``core`` (when "unsat" and the backend has
    cores): the names of the groups in the core; None otherwise.
    """

    status: SolverStatus
    k: int
    semantics: str
    backend: str
    trace: list[dict[str, Any]] | None = None
    reason: str | None = None
    core: list[str] | None = None
    core_origins: list[Any] | None = None
    stats: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", SolverStatus(self.status))

    @property
    def sat(self) -> bool:
        return self.status == "sat"

    @property
    def unsat(self) -> bool:
        return self.status == "unsat"


def as_groups(groups) -> list[Group]:
    """Normalise a formula (text or AST), a mapping name -> formula, or a list of
    :class:`Group` / ``(name, formula)`` / ``(name, formula, origin)``."""
    if isinstance(groups, (str, Group, A.Node)):
        groups = [groups]
    elif isinstance(groups, Mapping):
        groups = list(groups.items())
    out = []
    for i, g in enumerate(groups):
        if isinstance(g, Group):
            out.append(g)
        elif isinstance(g, tuple) and len(g) in (2, 3) and isinstance(g[0], str):
            out.append(Group(*g))
        elif isinstance(g, (str, A.Node)):
            out.append(Group("formula" if len(groups) == 1 else f"formula{i}", g))
        else:
            raise RimmpError(f"a formula group is (name, formula[, origin]), not {g!r}")
    if not out:
        raise RimmpError("nothing to check: the list of formula groups is empty")
    return out


class BMCSession:
    """Check ``groups`` at bounds k = 0, 1, … reusing the encoding (see the module doc).

    ``backend``: a registered backend name (:func:`rimmp_fm.solvers.available_backends`).
    ``timeout``: seconds per check.  ``smt2_dir``: also write each query as an
    SMT-LIB2 script ``<semantics>_kNNN.smt2`` there (the directory of the
    ``smtlib`` backend).  ``backend_options``: passed to the backend session.
    ``templates=False``: build every instant's terms even where the backend
    could instantiate templates (the reference path the tests compare with).
    """

    def __init__(self, groups, types=None, semantics: str = "finite", backend: str = "z3",
                 incremental: bool = True, timeout: float | None = None,
                 smt2_dir: str | os.PathLike | None = None,
                 backend_options: Mapping[str, Any] | None = None, templates: bool = True):
        if semantics not in SEMANTICS:
            raise RimmpError(f"unknown semantics {semantics!r} (expected 'finite' or 'lasso')")
        self.groups, self.types = resolve_groups(as_groups(groups), types)
        self.semantics = semantics
        self.backend = backend
        self.capabilities = registry.backend_info(backend).capabilities
        self._cls = registry.load(backend)  # SolverNotAvailable says what to install
        self.incremental = bool(incremental) and self.capabilities.incremental
        if timeout is not None and (isinstance(timeout, bool) or not timeout > 0):
            raise BackendError(f"timeout must be a positive number of seconds, not {timeout!r}")
        self.timeout = timeout
        self.smt2_dir = None if smt2_dir is None else os.fspath(smt2_dir)
        self.backend_options = dict(backend_options or {})
        self.templates = bool(templates)
        self._native = False
        self._handles: dict[str, Any] = {}
        if backend == "smtlib":
            self.backend_options.setdefault("directory", self.smt2_dir)
            if self.backend_options["directory"] is None:
                raise BackendError("backend 'smtlib' writes scripts: give smt2_dir=DIRECTORY")
        from pysmt.environment import Environment
        self.env = Environment()  # this session's own pySMT environment
        # pySMT type-checks every new node (a DAG walk each, a third of the encoding
        # time in a profile).  The encoder builds well-sorted terms by construction and
        # every solver checks sorts again on its side (a mismatch is its error, hence
        # "unknown", never an answer), so the check at creation is skipped; a type
        # asked for later (ToReal, printers) is still computed on demand.
        self.env.formula_manager._do_type_check = _no_type_check
        self.encoder: Encoder | None = None
        self.solver = None
        self.recorder = None
        self.history: list[BMCResult] = []
        self._bounds: dict[int, Any] = {}
        self._tracking: list = []
        self._selectors: dict[tuple[int, ...], Any] = {}
        self.constraints = 0  # constraints sent to the current solver

    @property
    def logic(self) -> str:
        return logic_of(self.types)

    # ------------------------------------------------------------ public
    def check(self, k: int, only: Iterable[int] | None = None,
              any_of: Iterable[int] | None = None, model: bool = True) -> BMCResult:
        """Is there a trace s0 … sk satisfying every group at instant 0?

        ``only``: the indices of the groups that must hold (default: all); the
        other groups are simply not assumed.  ``any_of``: indices of groups of
        which at least one must hold as well (one query for "some target": the
        mission graph's per-source sessions).  Both reuse the session's encoding.
        ``model=False``: a "sat" answer comes without its trace (reading the model
        costs as much as a short check; a caller that wants the status alone
        skips it).
        """
        if isinstance(k, bool) or not isinstance(k, int) or k < 0:
            raise RimmpError(f"the bound k must be an integer >= 0, not {k!r}")
        chosen = None if only is None else sorted(set(only))
        either = None if any_of is None else tuple(sorted(set(any_of)))
        for i in list(chosen or ()) + list(either or ()):
            if not (isinstance(i, int) and 0 <= i < len(self.groups)):
                raise RimmpError(f"no group with index {i!r}")
        if either is not None and not either:
            raise RimmpError("any_of needs at least one group")
        t0 = time.perf_counter()
        if (not self.incremental or self.solver is None or not self.solver.alive
                or k < self.encoder.K):
            self.close()
            # the encoding is ours: its errors are exceptions, not a solver's "unknown"
            self.encoder = Encoder(self.env, self.groups, self.types, self.semantics)
            try:
                self._start()
            except RimmpError:  # bad options, unsupported logic: the caller's to fix
                raise
            except Exception as e:  # the solver itself failed to start
                self.solver = None
                out = BMCResult(SolverStatus.UNKNOWN, k, self.semantics, self.backend,
                                reason=f"{self.backend} did not start: {type(e).__name__}: {e}")
                self.history.append(out)
                return out
        enc, m = self.encoder, self.env.formula_manager
        first = enc.K < 0
        if self._native:
            domains, steps = enc.extend_instances(k)
            self._add_all(domains)
            self._add_instances("step", steps)
        else:
            self._add_all(enc.extend(k))
        if first:
            self._tracking = [m.Symbol(f"grp${i}") for i in range(len(self.groups))]
            self._add_all(m.Implies(t, enc.group_literal(i)) for i, t in enumerate(self._tracking))
            self._selectors = {}
        assumptions = (list(self._tracking) if chosen is None
                       else [self._tracking[i] for i in chosen])
        if either is not None:
            assumptions.append(self._selector(either))
        # cvc5: the boundary in a push/pop scope (see CVC5Session.scoped_boundary); the
        # permanent constraints (steps, tracking, selectors) are all asserted above
        scoped = self.incremental and self._native and self.solver.scoped_boundary
        if scoped:
            self.solver.push()
            self._add_instances("boundary", [enc.boundary_instance(k)])
        elif self.incremental:
            assumptions.append(self._bound(k))
        elif self._native:
            self._add_instances("boundary", [enc.boundary_instance(k)])
        else:
            self._add_all(enc.boundary(k))
        encode_seconds = time.perf_counter() - t0
        label = f"{self.semantics}_k{k:03d}"
        res = self.solver.check(assumptions, label=label)
        stats = dict(res.stats, k=k, encode_seconds=encode_seconds, constraints=self.constraints,
                     incremental=self.incremental, logic=enc.logic)
        if self.recorder is not None:
            stats["smt2_file"] = self.recorder.check(assumptions, label=label).stats.get("file")
        trace, reason, core, origins = None, res.reason, None, None
        if res.status == "sat" and self.capabilities.models and model:
            try:
                values = self.solver.values(enc.state_symbols(k).values())
                trace = enc.trace(values, k)
            except Exception as e:  # sat stands; only the witness is missing
                reason = f"sat, but the model could not be read: {type(e).__name__}: {e}"
                self.solver.broken = reason
        if res.status == "unsat" and res.core is not None:
            failed = set(res.core)
            chosen = [g for g, t in zip(self.groups, self._tracking) if t in failed]
            core, origins = [g.name for g in chosen], [g.origin for g in chosen]
        if scoped:
            self.solver.pop()  # after the model and the core are read
        out = BMCResult(SolverStatus(res.status), k, self.semantics, self.backend, trace=trace,
                        reason=reason,
                        core=core, core_origins=origins, stats=stats)
        self.history.append(out)
        return out

    def check_upto(self, k_max: int, k_min: int = 0) -> BMCResult:
        """``check(k)`` for k = k_min … k_max, stopping at the first "sat" or "unknown"."""
        res = None
        for k in range(k_min, k_max + 1):
            res = self.check(k)
            if res.status != "unsat":
                break
        if res is None:
            raise RimmpError(f"empty range of bounds {k_min}..{k_max}")
        return res

    def model_trace(self) -> list[dict[str, Any]] | None:
        """The trace of the most recent "sat" answer (None if there was none)."""
        for r in reversed(self.history):
            if r.status == "sat":
                return r.trace
        return None

    def close(self) -> None:
        for s in (self.solver, self.recorder):
            if s is not None:
                s.close()
        self.solver = self.recorder = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # ------------------------------------------------------------ internals
    def _start(self) -> None:
        """A fresh solver (and script recorder) for the fresh ``self.encoder``."""
        logic = self.encoder.logic
        self.solver = self._cls(self.env, logic, timeout=self.timeout, **self.backend_options)
        if self.smt2_dir is not None and self.backend != "smtlib":
            self.recorder = registry.open_session("smtlib", self.env, logic,
                                                  directory=self.smt2_dir)
        self._bounds = {}
        self._handles = {}
        self.constraints = 0
        # templates instantiated natively where the backend can (scripts need the terms)
        self._native = (self.templates and self.recorder is None
                        and self.solver.capabilities.templates)

    def _add_instances(self, kind: str, instances: list, guard=None) -> None:
        """The step or boundary template at each instance (see :class:`Templates`)."""
        if not instances:
            return
        t = self.encoder.templates()
        n = t.n_step if kind == "step" else t.n_boundary
        self.constraints += n * len(instances)
        if not n:
            if guard is not None:  # an empty boundary: the guard still has to exist
                self._add_all([self.env.formula_manager.Implies(guard,
                                                                self.env.formula_manager.TRUE())])
            return
        h = self._handles.get(kind)
        if h is None:
            h = self._handles[kind] = self.solver.template(
                t.step if kind == "step" else t.boundary,
                t.step_placeholders if kind == "step" else t.boundary_placeholders)
        self.solver.add_instances(h, instances, guard)

    def _add_all(self, formulas: Iterable) -> None:
        formulas = list(formulas)
        self.constraints += len(formulas)
        if not formulas:
            return
        # one conjunction per batch: pySMT's per-assertion overhead dominates long horizons
        self.solver.add(formulas[0] if len(formulas) == 1
                        else self.env.formula_manager.And(formulas))
        if self.recorder is not None:  # scripts keep one assertion per constraint
            for f in formulas:
                self.recorder.add(f)

    def _selector(self, either: tuple[int, ...]):
        """A fresh literal implying that some group of ``either`` holds (kept per set)."""
        sel = self._selectors.get(either)
        if sel is None:
            m = self.env.formula_manager
            sel = m.Symbol(f"any${len(self._selectors)}")
            self._add_all([m.Implies(sel, m.Or([self.encoder.group_literal(i) for i in either]))])
            self._selectors[either] = sel
        return sel

    def _bound(self, k: int):
        """The assumption literal under which K = k is the boundary (old ones retired)."""
        m = self.env.formula_manager
        for old in [j for j in self._bounds if j < k]:
            self._add_all([m.Not(self._bounds.pop(old))])
        if k not in self._bounds:
            b = m.Symbol(f"bound${k}")
            if self._native:
                self._add_instances("boundary", [self.encoder.boundary_instance(k)], guard=b)
            else:
                self._add_all([m.Implies(b, m.And(self.encoder.boundary(k)))])
            self._bounds[k] = b  # only once its boundary is asserted
        return self._bounds[k]


def _no_type_check(formula) -> None:
    return None


def bounded_check(formula, k: int, semantics: str = "finite", backend: str = "z3",
                  types=None, timeout: float | None = None, **options) -> BMCResult:
    """Is there a trace s0 … sk that satisfies ``formula`` (text, AST or groups) at 0?

    One non-incremental query (a fresh solver and encoding); ``options`` go to
    :class:`BMCSession` (``smt2_dir``, ``backend_options``).
    """
    with BMCSession(formula, types=types, semantics=semantics, backend=backend,
                    incremental=False, timeout=timeout, **options) as session:
        return session.check(k)


__all__ = ["BMCResult", "BMCSession", "BackendError", "Group", "as_groups", "bounded_check"]
