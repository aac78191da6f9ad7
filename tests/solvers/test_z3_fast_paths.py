"""Z3Session's shortcuts around pySMT's converter make the very terms the converter makes.

z3's models depend on the ids of the terms in its context, so a symbol made by
``Z3Session._ast`` must be the term, with the id, that pySMT's converter would have
made at that point; and a value read by ``_values`` must be the one the general
reading of a z3 value gives.
"""
from __future__ import annotations

from fractions import Fraction

import pytest

pytest.importorskip("z3")

from pysmt.environment import Environment  # noqa: E402
from pysmt.typing import BOOL, INT, REAL  # noqa: E402

from rimmp_fm.solvers.native import Z3Session, _value  # noqa: E402


def _session():
    env = Environment()
    return env, Z3Session(env, "QF_LIRA")


def _symbols(env):
    m = env.formula_manager
    return [m.Symbol("x@0", REAL), m.Symbol("G$3$0"), m.Symbol("n@1", INT),
            m.Symbol("x@1", REAL), m.Symbol("b@0", BOOL)]


def test_a_symbol_made_directly_is_the_converters_term_with_the_same_id():
    env_a, a = _session()
    env_b, b = _session()
    try:
        by_converter = [a.solver.converter.convert(s) for s in _symbols(env_a)]
        direct = [b._ast(s) for s in _symbols(env_b)]
        import z3
        got = [z3.Z3_get_ast_id(b.context.ref(), t) for t in direct]
        assert got == [t.get_id() for t in by_converter]
        assert [z3.Z3_ast_to_string(b.context.ref(), t) for t in direct] == \
            [t.sexpr() for t in by_converter]
        # memoized: the converter finds it, and asking again makes nothing new
        s = _symbols(env_b)[0]
        assert b.solver.converter.convert(s).get_id() == got[0]
        assert b._ast(s) is direct[0]
    finally:
        a.close()
        b.close()


def test_values_are_read_by_sort_as_the_general_reading_reads_them():
    env, s = _session()
    try:
        m = env.formula_manager
        x, p, n, y, b = _symbols(env)
        s.add(m.And(m.Equals(x, m.Real(Fraction(-7, 3))), p, m.Equals(n, m.Int(-4)),
                    m.Not(b)))
        assert s.check([]).status == "sat"
        got = s.values([x, p, n, y, b])
        assert got == {x: m.Real(Fraction(-7, 3)), p: m.TRUE(), n: m.Int(-4),
                       y: m.Real(0), b: m.FALSE()}
        model = s.solver.z3.model()
        conv = s.solver.converter
        for sym in (x, p, n, y, b):
            assert got[sym] == _value(m, conv, model.eval(conv.convert(sym),
                                                          model_completion=True))
    finally:
        s.close()


def test_closing_gives_back_the_converters_references_and_keeps_python_held_terms():
    """The converter takes a reference on every term it memoizes and never gives it
    back; z3 then deletes the context by rescanning its term table round after round.
    Closing releases exactly those references: a term Python still holds keeps its
    own and stays valid until it is dropped."""
    env, s = _session()
    m = env.formula_manager
    x, p, *_ = _symbols(env)
    s.add(m.And(m.LE(x, m.Real(3)), p))
    held = s.solver.converter.convert(m.LE(x, m.Real(3)))
    conv = s.solver.converter
    assert conv.memoization
    s.close()
    assert conv.memoization == {}
    assert held.sexpr() == "(<= x@0 3.0)"
