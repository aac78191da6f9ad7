"""Printing round-trips: ``parse_formula(to_str(f)) == f`` for random canonical ASTs.

Canonical means what the parser produces: ``&``/``|`` nodes have at least two
arguments (a nested one prints in parentheses), a negated number is a
``Num`` (never ``Neg(Num)``), division is a product with a rational constant,
products are linear (one side a number).
"""
from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rimmp_fm import parse_formula
from rimmp_fm.lang.parser import parse_formula_text
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.printer import fmt_number, to_str
from rimmp_fm.logic.types import EnumType

COLOURS = EnumType("colours", ("red", "green", "blue"))
TYPES = {"p": "bool", "q": "bool", "ready": "bool", "flag[a]": "bool",
         "s": "int", "n": "int", "x": "real", "y": "real", "loc[o1]": "real", "c": COLOURS}

numbers = st.fractions(min_value=-50, max_value=50, max_denominator=16)
primes = st.integers(0, 2)


def _var(name):
    base, _, index = name.partition("[")
    return st.builds(lambda k: A.Var(base, k, index[:-1] or None), primes)


def _prop(name):
    base, _, index = name.partition("[")
    return st.builds(lambda k: A.Prop(base, k, index[:-1] or None), primes)


num_leaf = st.builds(A.Num, numbers)
var_leaf = st.one_of(*(_var(v) for v in ("s", "n", "x", "y", "loc[o1]")))


def _extend_terms(inner):
    return st.one_of(
        st.builds(A.Add, inner, inner),
        st.builds(A.Sub, inner, inner),
        st.builds(A.Mul, inner, num_leaf),
        st.builds(A.Mul, num_leaf, inner),
        st.builds(A.Neg, inner.filter(lambda t: not isinstance(t, A.Num))),
    )


terms = st.recursive(st.one_of(num_leaf, var_leaf), _extend_terms, max_leaves=6)
ops = st.sampled_from(A.CMP_OPS)

enum_cmp = st.builds(
    lambda op, k, v, flip: (A.Cmp(op, A.Sym(v), A.Var("c", k)) if flip
                            else A.Cmp(op, A.Var("c", k), A.Sym(v))),
    st.sampled_from(("=", "!=")), primes, st.sampled_from(COLOURS.values), st.booleans())

atoms = st.one_of(
    st.builds(A.BoolConst, st.booleans()),
    *(_prop(p) for p in ("p", "q", "ready", "flag[a]")),
    st.builds(A.Last), st.builds(A.Stay), st.builds(A.Inside, st.sampled_from(("W1", "exit"))),
    st.builds(A.Cmp, ops, terms, terms),
    enum_cmp,
)


def _extend_formulas(inner):
    many = st.lists(inner, min_size=2, max_size=4).map(tuple)
    return st.one_of(
        st.builds(A.Not, inner), st.builds(A.Next, inner), st.builds(A.Eventually, inner),
        st.builds(A.Always, inner),
        st.builds(A.And, many), st.builds(A.Or, many),
        *(st.builds(cls, inner, inner)
          for cls in (A.Implies, A.Iff, A.Until, A.Release, A.WeakUntil)),
    )


formulas = st.recursive(atoms, _extend_formulas, max_leaves=12)


@settings(max_examples=400, deadline=None)
@given(formulas)
def test_parse_of_printed_formula_is_the_formula(f):
    text = to_str(f)
    assert parse_formula(text, TYPES) == f, text


@settings(max_examples=200, deadline=None)
@given(terms)
def test_parse_of_printed_term_is_the_term(t):
    f = A.Cmp("<", t, A.Num(Fraction(0)))
    assert parse_formula(to_str(f), TYPES) == f


# Spec-level sugar (quantifiers, membership) round-trips through the raw parser.
raw_atoms = st.one_of(
    st.builds(A.Prop, st.sampled_from(("p", "q"))),
    st.builds(A.Cmp, ops, terms, terms),
    st.builds(A.In, var_leaf, st.lists(st.one_of(num_leaf, var_leaf), min_size=1,
                                       max_size=3).map(tuple)),
)


def _extend_raw(inner):
    return st.one_of(
        _extend_formulas(inner),
        st.builds(A.Quant, st.sampled_from(("all", "some")), st.sampled_from(("o", "w")),
                  st.sampled_from(("objs", "places")), inner),
    )


@settings(max_examples=200, deadline=None)
@given(st.recursive(raw_atoms, _extend_raw, max_leaves=8))
def test_raw_parse_of_printed_sugar_is_the_formula(f):
    assert parse_formula_text(to_str(f)) == f, to_str(f)


@given(numbers)
def test_numbers_print_exactly(v):
    assert parse_formula(f"x = {fmt_number(v)}", {"x": "real"}).right == A.Num(v)


@pytest.mark.parametrize("text, canonical", [
    ("a & b & c", "a & b & c"), ("(a & b) & c", "(a & b) & c"), ("a & (b & c)", "a & (b & c)"),
    ("a -> b -> c", "a -> b -> c"), ("(a -> b) -> c", "(a -> b) -> c"),
    ("a <-> b <-> c", "a <-> b <-> c"), ("a U b U c", "a U b U c"), ("(a U b) U c", "(a U b) U c"),
    ("G F s = 3", "G F s = 3"), ("!x' - -3 > 2 / 4", "!x' - (-3) > 0.5"),
    ("x / 3 > 0", "x * (1 / 3) > 0"), ("-(x * 2) < -(1/3)", "-(x * 2) < (-1 / 3)"),
    ("X a U b & c", "X a U b & c"), ("!(a U b)", "!(a U b)"), ("F (a -> b)", "F (a -> b)"),
])
def test_canonical_printing(text, canonical):
    f = parse_formula(text)
    assert to_str(f) == canonical and parse_formula(canonical) == f


def test_printing_is_not_limited_by_the_recursion_depth():
    f, t = A.Prop("p"), A.Var("x")
    for _ in range(5000):
        f, t = A.Next(f), A.Add(t, A.Num(Fraction(1)))
    assert to_str(f) == "X " * 5000 + "p"
    assert to_str(A.Cmp("<", t, A.Num(Fraction(0)))) == "x" + " + 1" * 5000 + " < 0"
