"""The in-process backends: z3 and cvc5 through pySMT's native wrappers.

Each session owns one solver of pySMT's wrapper class for its backend
(:func:`pysmt_solver_class`, in the logic pySMT's factory would pick) over its
own ``Environment``; the factory itself is not used, as it imports every
solver pySMT knows before it answers.  The check itself calls the native API
(``z3.Solver.check(*assumptions)`` / ``cvc5.Solver.checkSatAssuming``) so
that an "unknown" keeps the solver's own reason (``reason_unknown()`` /
``getUnknownExplanation()``) and an "unsat" yields the failed assumptions
(``unsat_core()`` / ``getUnsatAssumptions()``) without pySMT's named-assertion
machinery.  Timeouts: z3's ``timeout`` and cvc5's ``tlimit-per`` options, in
milliseconds, per check.

Determinism.  pySMT's z3 wrapper builds every solver in z3's process-global
``main_ctx()``, and z3's search (hence the model of a "sat" answer) depends
on the ids of the terms in its context, i.e. on everything the process asked
z3 before: the same query twice in one process could return two different
traces.  :class:`Z3Session` therefore gives each session a private
``z3.Context`` (its solver and pySMT's converter are rebuilt in it, before
anything is asserted): the same sequence of assertions and checks then gives
the same model whatever the process did before, as it does in a fresh
process.  A context costs a few milliseconds to create and delete; a
benchmark that opens many short sessions and needs no reproducible traces
can pass ``backend_options={"private_context": False}``.  z3's statistics
(``statistics()``, one FFI call per key) cost about as much as the checks of
a long deepening, so they are collected only when asked for:
``backend_options={"statistics": True}`` puts them under ``stats["solver"]``.  cvc5 (a new
``cvc5.Solver`` per session) and yices (a process per session) need nothing
of the kind; ``tests/logic/test_bmc_adversarial.py`` checks all three.  This
holds as long as the solvers' own options are left alone (``random_seed``,
or z3's global ``z3.set_param``, change models too).
"""
from __future__ import annotations

from fractions import Fraction

from .base import CAPABILITIES, BaseSession, SolverResult, core_from, ms, numeric_stats


def _logic(name: str):
    from pysmt import logics
    return getattr(logics, name)


#: backend -> (pySMT wrapper module, class)
WRAPPERS = {"z3": ("pysmt.solvers.z3", "Z3Solver"), "cvc5": ("pysmt.solvers.cvcfive", "CVC5Solver")}


def pysmt_solver_class(name: str) -> type:
    """pySMT's solver class for backend ``name`` (ImportError, or pySMT's
    SolverAPINotFound, when the solver's Python API is missing)."""
    from importlib import import_module
    module, cls = WRAPPERS[name]
    solver_class: type = getattr(import_module(module), cls)
    return solver_class


class _PysmtNative(BaseSession):
    solver_name = ""

    def __init__(self, env, logic: str, timeout: float | None = None, **solver_options):
        super().__init__(env, logic, timeout)
        opts = dict(self._default_options())
        opts.update(solver_options)
        from pysmt.logics import get_closer_logic
        cls = pysmt_solver_class(self.solver_name)
        with env:   # what env.factory.Solver(name=..., logic=...) builds
            self.solver = self._build(cls, env, get_closer_logic(cls.LOGICS, _logic(logic)),
                                      opts)

    def _build(self, cls: type, env, logic, opts: dict):
        """The pySMT solver of class ``cls`` over ``env`` in ``logic``."""
        return cls(environment=env, logic=logic, solver_options=opts)

    def _default_options(self) -> dict:
        return {}

    def _add(self, formula) -> None:
        self.solver.add_assertion(formula)

    def _values(self, symbols: list) -> dict:
        return {s: self.solver.get_value(s) for s in symbols}

    def _close(self) -> None:
        self.solver.exit()


class Z3Session(_PysmtNative):
    """z3 over a private ``z3.Context`` (see the module doc: deterministic models)."""

    name = solver_name = "z3"
    capabilities = CAPABILITIES["z3"]

    def __init__(self, env, logic: str, timeout: float | None = None,
                 private_context: bool = True, statistics: bool = False, **solver_options):
        self.statistics = bool(statistics)
        self.context = None
        self._z3_logic = logic   # the name z3's SolverFor is asked with, as before
        import z3
        from .. import cancel
        if cancel.signals_taken():   # the command line handles Ctrl-C, not z3
            z3.set_param("ctrl_c", False)
        if private_context:   # else z3's global context: a few ms faster, not reproducible
            self.context = z3.Context()
        super().__init__(env, logic, timeout, **solver_options)
        if self.context is not None:
            cancel.track(self.context)  # an interrupt stops a running check (Context.interrupt)

    def _build(self, cls: type, env, logic, opts: dict):
        if self.context is None:
            return super()._build(cls, env, logic, opts)
        # pySMT's Z3Solver.__init__ (pysmt 0.9.6) with its z3 solver and converter in our
        # own context: through __init__ itself they would first be made in z3's global
        # context (created on first use, about 10 ms) and then thrown away
        import z3
        from pysmt.solvers.solver import IncrementalTrackingSolver
        s = cls.__new__(cls)
        IncrementalTrackingSolver.__init__(s, environment=env, logic=logic, solver_options=opts)
        name = self._z3_logic
        s.z3 = (z3.SolverFor(name, ctx=self.context)
                if name in cls.SOLVERFOR_LOGIC_NAMES else z3.Solver(ctx=self.context))
        s.options(s)  # model generation, random seed, timeout, user options
        s.declarations = set()
        from pysmt.solvers.z3 import Z3Converter
        s.converter = Z3Converter(env, z3_ctx=self.context)
        s.mgr = env.formula_manager
        s._name_cnt = 0
        return s

    def _default_options(self) -> dict:
        # z3's legacy simplex (arith.solver=2) instead of its newer lp core: in a
        # session that checks under assumptions again and again it is faster on every
        # family measured (zigzag 24 deepening from K = 25: 0.63 -> 0.41 s CPU; carry 3
        # 1.0 -> 0.7-0.9 s; random 100, zigzag 12, the warehouse graph equal or
        # better), while the z3 binary on one fresh script gains nothing from it.
        # Both are complete decision procedures for linear arithmetic: no answer changes.
        opts: dict = {"smt.arith.solver": 2}
        if self.timeout is not None:
            opts["timeout"] = ms(self.timeout)
        return opts

    def _add(self, formula) -> None:
        # straight to z3: pySMT's add_assertion first walks the whole term for its
        # type (z3 checks sorts itself), and records it for push/pop, which we never use
        self.solver.z3.add(self.solver.converter.convert(formula))

    def _check(self, assumptions, label) -> SolverResult:
        from .. import cancel
        cancel.check()  # after an interrupt no new check starts
        import z3
        from z3 import z3core
        z = self.solver.z3
        refs = [self._ref(a) for a in assumptions]   # alive (referenced) during the check
        conv = (z3.Ast * len(refs))()
        for i, t in enumerate(refs):
            conv[i] = t if isinstance(t, z3.Ast) else t.as_ast()
        # what z.check(*assumptions) calls, without casting every assumption to Bool again
        ref = z.ctx.ref()
        res = str(z3.CheckSatResult(z3core.Z3_solver_check_assumptions(ref, z.solver, len(refs),
                                                                      conv)))
        cancel.check()  # "canceled" by an interrupt is no answer: stop, do not report it
        stats = self._stats() if self.statistics else {}
        if res == "sat":
            return SolverResult("sat", stats=stats)
        if res == "unsat":
            by_id = {z3core.Z3_get_ast_id(ref, conv[i]): a for i, a in enumerate(assumptions)}
            failed = {by_id[t.get_id()] for t in z.unsat_core() if t.get_id() in by_id}
            return SolverResult("unsat", core=core_from(assumptions, failed), stats=stats)
        return SolverResult("unknown", f"z3: {z.reason_unknown()}", stats=stats)

    def _template(self, formula, placeholders: list):
        import z3
        body = self.solver.converter.convert(formula)
        src = (z3.Ast * len(placeholders))()
        for i, p in enumerate(placeholders):
            src[i] = self._ast(p)
        return body, src, len(placeholders)

    def _add_instances(self, template, instances: list, guard) -> None:
        # Z3_substitute directly: z3.substitute re-checks every pair's sorts in Python,
        # which the placeholders (symbols of the same sorts, by construction) do not need
        import z3
        from z3 import z3core
        body, src, n = template
        conv, ctx = self.solver.converter, self.context or z3.main_ctx()
        memo, ast = conv.memoization, self._ast  # raw ASTs, referenced by the converter
        parts = []
        for inst in instances:
            dst = (z3.Ast * n)()
            for i, a in enumerate(inst):
                d = memo.get(a)
                dst[i] = ast(a) if d is None else d
            parts.append(z3.BoolRef(z3core.Z3_substitute(ctx.ref(), body.as_ast(), n, src, dst),
                                    ctx))
        if not parts:
            return
        # Z3_mk_and / Z3_mk_implies / Z3_solver_assert directly: the Python API's And,
        # Implies and add cast every argument to Bool again (a sort comparison per
        # part, in Python); the terms made are the same
        term = parts[0]
        if len(parts) > 1:
            args = (z3.Ast * len(parts))()
            for i, t in enumerate(parts):
                args[i] = t.as_ast()
            term = z3.BoolRef(z3core.Z3_mk_and(ctx.ref(), len(parts), args), ctx)
        if guard is not None:
            term = z3.BoolRef(z3core.Z3_mk_implies(ctx.ref(), self._ast(guard), term.as_ast()),
                              ctx)
        z3core.Z3_solver_assert(ctx.ref(), self.solver.z3.solver, term.as_ast())

    def _ast(self, formula):
        """The raw z3 AST of ``formula`` as pySMT's converter makes and memoizes it.

        A symbol not converted yet is made here with exactly the calls of the
        converter's ``walk_symbol`` (string symbol, constant, one reference, kept in
        its memoization), so the context sees the same terms in the same order; what
        is skipped is the converter's generic walk around them (a DAG walker's
        stack, frames and type dispatch per symbol: the deepening converts every
        state variable and literal of every instant).  Any other term goes through
        the converter."""
        conv = self.solver.converter
        got = conv.memoization.get(formula)
        if got is not None:
            return got
        sort = formula.symbol_type() if formula.is_symbol() else None
        sort_ast = (None if sort is None else conv.z3BoolSort.ast if sort.is_bool_type()
                    else conv.z3RealSort.ast if sort.is_real_type()
                    else conv.z3IntSort.ast if sort.is_int_type() else None)
        if sort_ast is None:
            return conv.walk(formula)
        from z3 import z3core
        ref = conv.ctx.ref()
        res = z3core.Z3_mk_const(ref, z3core.Z3_mk_string_symbol(ref, formula.symbol_name()),
                                 sort_ast)
        z3core.Z3_inc_ref(ref, res)
        conv.memoization[formula] = res
        return res

    def _ref(self, formula):
        """A boolean symbol's raw AST (:meth:`_ast`, kept referenced by the converter's
        memoization), else ``converter.convert(formula)``."""
        if formula.is_symbol() and formula.symbol_type().is_bool_type():
            return self._ast(formula)
        return self.solver.converter.convert(formula)

    def _stats(self) -> dict:
        try:
            st = self.solver.z3.statistics()
            return {"solver": numeric_stats({k: st.get_key_value(k) for k in st.keys()})}
        except Exception:  # statistics are optional
            return {}

    def _values(self, symbols: list) -> dict:
        # z3's own model, read directly: pySMT's get_model/get_value walk every value
        # back through its converter (a third of the time of a long deepening's checks)
        import z3
        from z3 import z3core
        from z3.z3 import _to_expr_ref
        model = self.solver.z3.model()
        conv, mgr = self.solver.converter, self.env.formula_manager
        ctx = conv.ctx
        ref, m = ctx.ref(), model.model
        out = {}
        for s in symbols:
            # Z3_model_eval with completion, what model.eval(x, True) calls, on the raw AST
            r = (z3.Ast * 1)()
            if not z3core.Z3_model_eval(ref, m, self._ast(s), True, r):
                raise z3.Z3Exception("failed to evaluate expression in the model")
            v = _to_expr_ref(r[0], ctx)
            ty = s.symbol_type() if s.is_symbol() else None
            # by the symbol's sort: a boolean is true or false, an int an integer
            # numeral, a real a rational one (what the tests in turn decided before)
            if ty is not None and ty.is_bool_type() and (z3.is_true(v) or z3.is_false(v)):
                out[s] = mgr.Bool(z3.is_true(v))
            elif ty is not None and ty.is_int_type() and z3.is_int_value(v):
                out[s] = mgr.Int(v.as_long())
            elif ty is not None and ty.is_real_type() and z3.is_rational_value(v):
                out[s] = mgr.Real(Fraction(v.numerator_as_long(), v.denominator_as_long()))
            else:  # anything else (not in our linear logics): the general way
                out[s] = _value(mgr, conv, v)
        return out

    def _close(self) -> None:
        self._release_converted()
        super()._close()
        self.context = None  # the last reference: z3 frees the context now

    def _release_converted(self) -> None:
        """Give back the one reference pySMT's converter (and :meth:`_ast`) took on every
        term it made and memoized, which it never releases itself.

        z3 deletes a context whose terms are still referenced by forcing them free
        round after round, rescanning its whole term table each time: at 16 walls
        that was a sixth of the planner's instructions (``ast_manager::~ast_manager``,
        more than one of the two deciding queries costs the z3 binary).  Released,
        the terms go with the solver and the context as usual.  Only at the end of
        the session: nothing converted is used after it."""
        from z3 import z3core
        conv = getattr(self.solver, "converter", None)
        if self.context is None or conv is None:
            return   # z3's global context lives on: leave its terms alone
        ref = self.context.ref()
        memo, conv.memoization = conv.memoization, {}
        for ast in memo.values():
            z3core.Z3_dec_ref(ref, ast)


def _value(mgr, conv, v):
    """A pySMT constant of the z3 value ``v`` of any sort."""
    import z3
    if z3.is_true(v) or z3.is_false(v):
        return mgr.Bool(z3.is_true(v))
    if z3.is_int_value(v):
        return mgr.Int(v.as_long())
    if z3.is_rational_value(v):
        return mgr.Real(Fraction(v.numerator_as_long(), v.denominator_as_long()))
    return conv.back(v)


class CVC5Session(_PysmtNative):
    name = solver_name = "cvc5"
    capabilities = CAPABILITIES["cvc5"]
    # The deepening's boundary in a push/pop scope instead of under bound$K (retired
    # by asserting its negation): about a fifth less CPU on zigzag 12 from K = 13
    # (alternating runs, 1.07 -> 0.89 s mean) and zigzag 24 from K = 25 (9.0 ->
    # 7.4 s); carry 2 equal.  z3 showed no difference: it keeps the assumption.
    scoped_boundary = True

    def _push(self) -> None:
        self.solver.cvc5.push()

    def _pop(self) -> None:
        self.solver.cvc5.pop()

    def _default_options(self) -> dict:
        # pySMT turns ite-simp on, which cvc5 refuses together with unsat cores
        opts = {"produce-unsat-assumptions": "true", "ite-simp": "false",
                "simp-ite-compress": "false",
                # cvc5's non-clausal simplification ("batch") runs again over the
                # growing assertions at every check of an incremental session: off,
                # a deepening over zigzag 12 takes 1.2 s CPU instead of 2.5 s (fresh
                # solvers are unaffected, 3.7 s against 3.8 s).  A preprocessing
                # option: it changes no answer.
                "simplification": "none"}
        if self.timeout is not None:
            opts["tlimit-per"] = ms(self.timeout)
        return opts

    def _add(self, formula) -> None:
        # as for z3: no pySMT type walk of the whole term first (cvc5 checks sorts)
        self.solver.cvc5.assertFormula(self.solver.converter.convert(formula))

    def _check(self, assumptions, label) -> SolverResult:
        from .. import cancel
        cancel.check()  # after an interrupt no new check starts
        c = self.solver.cvc5
        conv = [self.solver.converter.convert(a) for a in assumptions]
        res = c.checkSatAssuming(*conv) if conv else c.checkSat()
        cancel.check()
        if res.isSat():
            return SolverResult("sat")
        if res.isUnsat():
            by_term = {str(t): a for t, a in zip(conv, assumptions)}
            failed = {by_term[str(t)] for t in c.getUnsatAssumptions() if str(t) in by_term}
            return SolverResult("unsat", core=core_from(assumptions, failed))
        return SolverResult("unknown", f"cvc5: {res.getUnknownExplanation()}")

    def _template(self, formula, placeholders: list):
        conv = self.solver.converter
        return conv.convert(formula), [conv.convert(p) for p in placeholders]

    def _add_instances(self, template, instances: list, guard) -> None:
        from cvc5 import Kind
        body, ph = template
        conv, c = self.solver.converter.convert, self.solver.cvc5
        parts = [body.substitute(ph, [conv(a) for a in inst]) for inst in instances]
        if not parts:
            return
        term = parts[0] if len(parts) == 1 else c.mkTerm(Kind.AND, *parts)
        if guard is not None:
            term = c.mkTerm(Kind.IMPLIES, conv(guard), term)
        c.assertFormula(term)

    def _recoverable(self, e: Exception) -> bool:
        return False
