"""Grounding is counted before it is done: a few hundred bytes of spec that would
ground millions of actions or formula nodes are refused at once, at the schema
(``FILE:LINE:COL``, exit 2, naming the limit), by the loader and by the audit."""
from __future__ import annotations

import time

import pytest

from rimmp_fm import SpecError, load_spec
from rimmp_fm.check.limits import LIMITS
from rimmp_fm.cli.main import main
from rimmp_fm.lang.limits import GROUNDING, GroundingLimits, SpecLimitError, expanded_nodes

SET8 = "set S = {a, b, c, d, e, f, g, h}"


def _mission(command: str, guarantee: str = "G F s = 1") -> str:
    return "\n".join([
        "spec g", SET8, "mission {", "  var s : 0..1", "  init s = 0",
        "  system {", f"    {command}", "  }",
        "  environment {", "    idle: true -> true", "  }",
        f"  guarantee {guarantee}", "}", ""])


# 8^7 = 2,097,152 groundings of one command: the case of the report (400 bytes)
WIDE = _mission("c(p1 in S, p2 in S, p3 in S, p4 in S, p5 in S, p6 in S, p7 in S): "
                "true -> s' = 1")
# 8^7 conjuncts of one guarantee, by nested quantifiers
DEEP = _mission("go: true -> s' = 1", "G F (all x1 in S: all x2 in S: all x3 in S: "
                "all x4 in S: all x5 in S: all x6 in S: all x7 in S: s = 1)")


def test_a_schema_of_two_million_groundings_is_refused_before_grounding():
    assert len(WIDE.encode()) < 400
    t0 = time.process_time()
    with pytest.raises(SpecLimitError) as info:
        load_spec(WIDE)
    assert time.process_time() - t0 < 5      # counted, not built (it took 131 s)
    e = info.value
    assert (e.line, e.column) == (7, 5)      # the command schema
    assert "command 'c'" in e.message and f"{GROUNDING.actions:,}" in e.message
    assert "(8 x 8 x 8 x 8 x 8 x 8 x 8 = more than 10,000 groundings)" in e.message


def test_nested_quantifiers_beyond_the_node_limit_are_refused_before_expansion():
    with pytest.raises(SpecLimitError) as info:
        load_spec(DEEP)
    e = info.value
    assert e.line == 12 and "the guarantee" in e.message
    assert f"{GROUNDING.formula_nodes:,} nodes" in e.message


def test_a_spec_just_under_the_limit_loads():
    small = _mission("c(p1 in S, p2 in S, p3 in S): true -> s' = 1")   # 512 commands
    spec = load_spec(small)
    assert len(spec.mission.system) == 512


def test_the_limit_is_a_parameter_and_counts_over_every_schema():
    two = _mission("c(p1 in S, p2 in S): true -> s' = 1\n    d(p in S): true -> true")
    load_spec(two, limits=GroundingLimits(actions=73))            # 64 + 8 + idle
    with pytest.raises(SpecLimitError) as info:
        load_spec(two, limits=GroundingLimits(actions=71))
    assert "command 'd' (8 = 8 groundings) brings the spec's total to 72" in info.value.message


def test_expanded_nodes_multiplies_quantifiers_by_their_set():
    from rimmp_fm.logic import ast as A
    body = A.Cmp("=", A.Var("s"), A.Num(1))                      # 3 nodes
    f = A.Quant("all", "x", "S", A.Quant("all", "y", "T", body))
    sets = {"S": ("a", "b", "c"), "T": ("u", "v")}
    assert expanded_nodes(f, sets, 10**6) == 3 * 2 * 3
    assert expanded_nodes(f, sets, 10) == 11                      # capped: cap + 1
    assert expanded_nodes(A.Not(body), sets, 10**6) == 4


def test_the_cli_reports_file_line_column_and_exits_2(tmp_path, capsys):
    path = tmp_path / "wide.rimmp"
    path.write_text(WIDE, encoding="utf-8")
    assert main(["parse", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"{path}:7:5: error: grounding command 'c'")
    assert "Traceback" not in err


def test_the_audit_uses_the_same_limits():
    assert LIMITS.grounded_actions == GROUNDING.actions
    assert LIMITS.grounded_nodes == GROUNDING.formula_nodes
    assert issubclass(SpecLimitError, SpecError)
