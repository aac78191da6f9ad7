"""The one traversal of formula DAGs: fold, transform, rebuild, children."""
from __future__ import annotations

from fractions import Fraction

import pytest

from rimmp_fm.logic import ast as A
from rimmp_fm.logic.printer import to_str


def _shared_chain(depth: int) -> A.Formula:
    """A DAG of ``depth`` levels where every level uses the one below twice (2**depth paths)."""
    f: A.Formula = A.Prop("p")
    for _ in range(depth):
        f = A.And((f, A.Not(f)))
    return f


def test_fold_visits_a_shared_subformula_once():
    calls = []
    f = _shared_chain(40)  # 2**40 paths: a fold without memo would never finish
    A.fold(f, lambda n, ks: calls.append(n) or 0)
    assert len(calls) == 1 + 2 * 40


def test_fold_finishes_children_left_to_right_before_their_parent():
    f = A.Or((A.Prop("a"), A.And((A.Prop("b"), A.Prop("c")))))
    order = []
    A.fold(f, lambda n, ks: order.append(to_str(n)))
    assert order == ["a", "b", "c", "b & c", "a | b & c"]


def test_fold_handles_formulas_deeper_than_the_recursion_limit():
    f: A.Formula = A.Prop("p")
    for _ in range(20000):
        f = A.Next(f)
    assert A.fold(f, lambda n, ks: 1 + max(ks, default=0)) == 20001


def test_fold_kids_stops_at_comparisons():
    f = A.And((A.Cmp("<", A.Var("x"), A.Num(Fraction(1))), A.Prop("b")))
    seen = []
    A.fold(f, lambda n, ks: seen.append(type(n).__name__),
           kids=lambda n: () if isinstance(n, A.Cmp) else A.children(n))
    assert seen == ["Cmp", "Prop", "And"]


def test_a_shared_memo_spans_several_roots():
    shared = A.Not(A.Prop("p"))
    memo: dict = {}
    calls = []
    for root in (A.Next(shared), A.Always(shared)):
        A.fold(root, lambda n, ks: calls.append(n), memo=memo)
    assert sum(1 for n in calls if n is shared) == 1


def test_transform_rebuilds_only_what_changes_and_keeps_positions():
    from rimmp_fm.errors import SourcePos
    pos = SourcePos(3, 4)
    untouched = A.Always(A.Prop("q"))
    f = A.And((A.Not(A.Prop("p"), pos=pos), untouched))
    g = A.transform(f, lambda n: A.Prop("r") if n == A.Prop("p") else n)
    assert g == A.And((A.Not(A.Prop("r")), untouched))
    assert g.args[0].pos == pos
    assert g.args[1] is untouched


def test_rebuild_refuses_the_wrong_number_of_children():
    with pytest.raises(ValueError):
        A.rebuild(A.Not(A.TRUE), [A.TRUE, A.FALSE])


def test_children_of_membership_are_the_term_then_the_values():
    f = A.In(A.Var("x"), (A.Num(Fraction(1)), A.Num(Fraction(2))))
    assert A.children(f) == (A.Var("x"), A.Num(Fraction(1)), A.Num(Fraction(2)))
    assert A.rebuild(f, [A.Var("y"), A.Num(Fraction(3)), A.Num(Fraction(4))]) == \
        A.In(A.Var("y"), (A.Num(Fraction(3)), A.Num(Fraction(4))))


def test_every_node_class_is_a_node():
    for cls in A.TERM_TYPES + (A.BoolConst, A.Prop, A.Cmp, A.Not, A.And, A.Or, A.Implies, A.Iff,
                               A.Next, A.Until, A.Release, A.WeakUntil, A.Eventually, A.Always,
                               A.Last) + A.SUGAR:
        assert issubclass(cls, A.Node), cls


def test_printing_a_heavily_shared_formula_is_fast_enough_to_finish():
    s = to_str(_shared_chain(12))
    assert s.count("p") == 2 ** 12
