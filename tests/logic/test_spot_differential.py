"""The reference evaluator against Spot: LTL on lasso words, LTLf on finite words.

*lasso*: ``evaluate(f, trace, "lasso")`` must agree with whether the word
s0 … s(K-1) (sK)^ω is accepted by ``spot.translate(f)``.
*finite*: ``evaluate(f, trace, "finite")`` must agree with Spot's LTLf
reading, ``spot.from_ltlf(f)`` on the word where ``alive`` holds on 0..K and
never after.  In Spot's LTLf, ``X`` is the weak next (``X a`` becomes
``X(a | !alive)``) and ``X[!]`` the strong one, so our ``X`` is Spot's ``X``
and ``last`` is ``X 0`` (checked below on the translations themselves).
"""
from __future__ import annotations

import random

import pytest

spot = pytest.importorskip("spot")

from rimmp_fm import evaluate  # noqa: E402
from rimmp_fm.logic import ast as A  # noqa: E402
from rimmp_fm.logic.spot_bridge import from_spot, to_spot  # noqa: E402
from logic_cases import ATOMS, lasso_word, ltlf_word, random_formula, random_trace  # noqa: E402

N_SPOT_FORMULAS = 2000


@pytest.fixture(scope="module")
def bdd():
    return spot.make_bdd_dict()


def _accepts(aut, word: str, bdd) -> bool:
    return aut.intersects(spot.parse_word(word, bdd).as_automaton())


def _spot_formulas(n, seed, tree_size=15):
    return list(spot.randltl(list(ATOMS), n, seed=seed, tree_size=tree_size, simplify=0))


def test_lasso_semantics_agrees_with_spot_on_random_formulas(bdd):
    rng = random.Random(1)
    checked = 0
    for g in _spot_formulas(N_SPOT_FORMULAS, seed=11):
        f = from_spot(g)
        aut = spot.translate(g, dict=bdd)
        for _ in range(2):
            trace = random_trace(rng, rng.randint(1, 5))
            got = evaluate(f, trace, "lasso")
            want = _accepts(aut, lasso_word(trace), bdd)
            assert got == want, (g.to_str(), trace)
            checked += 1
    assert checked == 2 * N_SPOT_FORMULAS


def test_lasso_semantics_agrees_with_spot_on_our_formulas_with_last(bdd):
    rng = random.Random(2)
    for _ in range(400):
        f = random_formula(rng, size=rng.randint(1, 7))
        aut = spot.translate(spot.formula(to_spot(f)), dict=bdd)
        trace = random_trace(rng, rng.randint(1, 4))
        assert evaluate(f, trace, "lasso") == _accepts(aut, lasso_word(trace), bdd), \
            (to_spot(f), trace)


def test_finite_semantics_agrees_with_spot_ltlf(bdd):
    rng = random.Random(3)
    formulas = [from_spot(g) for g in _spot_formulas(600, seed=12)]
    formulas += [random_formula(rng, size=rng.randint(1, 7)) for _ in range(400)]
    for f in formulas:
        aut = spot.translate(spot.from_ltlf(spot.formula(to_spot(f))), dict=bdd)
        for _ in range(2):
            trace = random_trace(rng, rng.randint(1, 5))
            assert evaluate(f, trace, "finite") == _accepts(aut, ltlf_word(trace), bdd), \
                (to_spot(f), trace)


def test_spot_ltlf_next_is_weak_and_x_false_is_last():
    assert str(spot.from_ltlf(spot.formula("X a"))).startswith("alive & X(a | !alive)")
    assert str(spot.from_ltlf(spot.formula("X[!] a"))).startswith("alive & X(a & alive)")
    assert "X!alive" in str(spot.from_ltlf(spot.formula(to_spot(A.Last()))))


def test_strong_next_and_m_come_back_as_equivalent_formulas():
    for text in ("a M b", "X[!] a", "a xor b", "(a M (b W c)) R X[!] !c"):
        g = spot.formula(text)
        back = spot.formula(to_spot(from_spot(g)))
        if "X[!]" in text:  # an LTLf operator: compare the LTLf translations
            g, back = spot.from_ltlf(g), spot.from_ltlf(back)
        assert spot.are_equivalent(g, back), text


def test_bridge_round_trip_is_equivalent():
    for g in _spot_formulas(200, seed=13):
        assert spot.are_equivalent(spot.formula(to_spot(from_spot(g))), g), g.to_str()
