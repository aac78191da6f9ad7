"""Formula texts are parsed in lang; the logic layer takes ASTs only."""
from __future__ import annotations

from fractions import Fraction

import pytest

import rimmp_fm
from rimmp_fm import RimmpError, SpecError
from rimmp_fm.lang.text_api import parse_groups
from rimmp_fm.logic import ast as A
from rimmp_fm.logic import bmc as logic_bmc
from rimmp_fm.logic import semantics as logic_semantics
from rimmp_fm.logic.types import REAL


def test_the_logic_evaluator_refuses_a_text_and_says_where_to_go():
    with pytest.raises(RimmpError, match="rimmp_fm.evaluate"):
        logic_semantics.evaluate("p", [{"p": True}])  # type: ignore[arg-type]


def test_the_logic_session_refuses_a_text_group_and_says_where_to_go():
    with pytest.raises(RimmpError, match="rimmp_fm.BMCSession"):
        logic_bmc.BMCSession("p")


def test_the_package_evaluates_a_text():
    assert rimmp_fm.evaluate("G F s = 3", [{"s": 0}, {"s": 3}], semantics="lasso",
                             types={"s": "int"})


def test_texts_in_groups_share_one_typing():
    groups = parse_groups([("a", "x + 1 > 2"), ("b", "x < 2")])
    assert [g.name for g in groups] == ["a", "b"]
    assert all(isinstance(g.formula, A.Node) for g in groups)
    with rimmp_fm.BMCSession([("a", "x + 1 > 2"), ("b", "x < 2")]) as s:
        assert s.types == {"x": REAL}
        r = s.check(0)
    assert r.status == "sat" and 1 < r.trace[0]["x"] < 2 and isinstance(r.trace[0]["x"], Fraction)


def test_a_variable_real_in_one_group_cannot_be_an_atom_in_the_next():
    with pytest.raises(SpecError, match="not a boolean"):
        parse_groups([("a", "x + 1 > 0"), ("b", "x")])


def test_groups_of_asts_pass_through_untouched():
    f = A.Prop("p")
    (g,) = parse_groups(f)
    assert g.formula is f


def test_a_bad_semantics_is_reported_before_the_text_is_read():
    with pytest.raises(RimmpError, match="unknown semantics"):
        rimmp_fm.bounded_check("((", 1, semantics="weird")
