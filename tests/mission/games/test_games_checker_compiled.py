"""The strategy checker's compiled formulas (``moves.compile_holds``) give the
interpreter's (``moves.holds``) Kleene value on every formula and state pair,
unknown (None) included: a missing variable, a robot-position atom."""
from __future__ import annotations

import random
from fractions import Fraction

import pytest

from rimmp_fm.check import moves as M
from rimmp_fm.logic import ast as A

NAMES = ("a", "b", "n", "c")            # a, b: bool; n: 0..3; c: {red, green}


def _term(rng, depth):
    r = rng.random()
    if depth <= 0 or r < 0.4:
        return A.Var("n", primes=rng.choice((0, 0, 1))) if rng.random() < 0.6 else \
            A.Num(Fraction(rng.randint(-1, 4)))
    if r < 0.5:
        return A.Neg(_term(rng, depth - 1))
    op = rng.choice((A.Add, A.Sub, A.Mul))
    return op(_term(rng, depth - 1), _term(rng, depth - 1))


def _formula(rng, depth):
    r = rng.random()
    if depth <= 0 or r < 0.25:
        k = rng.randrange(7)
        if k == 0:
            return A.BoolConst(rng.random() < 0.5)
        if k in (1, 2):
            return A.Prop(rng.choice(("a", "b", "zz")), primes=rng.choice((0, 1)))
        if k == 3:
            return A.Cmp(rng.choice(("=", "!=")), A.Var("c", primes=rng.choice((0, 1))),
                         A.Sym(rng.choice(("red", "green"))))
        if k == 4:
            return A.In(A.Var("n"), tuple(A.Num(Fraction(v)) for v in rng.sample(range(4), 2)))
        if k == 5:
            return A.Inside("r")
        return A.Cmp(rng.choice(("<", "<=", "=", "!=", ">=", ">")), _term(rng, 2), _term(rng, 2))
    kind = rng.randrange(5)
    if kind == 0:
        return A.Not(_formula(rng, depth - 1))
    if kind in (1, 2):
        op = A.And if kind == 1 else A.Or
        return op(tuple(_formula(rng, depth - 1) for _ in range(rng.randint(2, 3))))
    if kind == 3:
        return A.Implies(_formula(rng, depth - 1), _formula(rng, depth - 1))
    return A.Iff(_formula(rng, depth - 1), _formula(rng, depth - 1))


def _state(rng, partial=False):
    s = {"a": rng.random() < 0.5, "b": rng.random() < 0.5, "n": rng.randrange(4),
         "c": rng.choice(("red", "green"))}
    if partial:
        del s[rng.choice(NAMES)]
    return s


@pytest.mark.parametrize("seed", range(4))
def test_compiled_formulas_agree_with_the_interpreter(seed):
    rng = random.Random(seed)
    seen = set()
    for _ in range(400):
        f = _formula(rng, 4)
        fn = M.compile_holds(f)
        for _ in range(6):
            s, s2 = _state(rng, rng.random() < 0.2), _state(rng, rng.random() < 0.2)
            want = M.holds(f, s, s2)
            assert fn(s, s2) == want and type(fn(s, s2)) is type(want), (f, s, s2)
            seen.add(want)
        s = _state(rng)
        assert fn(s) == M.holds(f, s)   # no s2: primed atoms are unknown
    assert seen == {True, False, None}


def test_a_formula_the_interpreter_refuses_is_refused_when_compiled():
    with pytest.raises(ValueError):
        M.compile_holds(A.Always(A.Prop("a")))
