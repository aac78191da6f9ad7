"""Figure (h): what unsat certificates cost against production, and their size."""
from __future__ import annotations

from rimmp_fm.bench import families
from rimmp_fm.bench.unsat_figure import limits, measure


def test_the_figure_certifies_every_unsat_k_and_gives_the_ratios():
    f = measure(families.zigzag(1).text)
    assert f["unsat queries"] > 0 and f["not certified"] == 0
    assert f["with certificates s"] > f["production s"] > 0
    assert f["certificates/production"] == f["with certificates s"] / f["production s"]
    assert f["checking/solving"] == f["checking s"] / f["solving s"]
    assert f["certificate bytes max"] >= f["certificate bytes mean"] > 0
    assert f["producer/z3"] > 0


def test_the_suite_measures_only_its_smallest_zigzag():
    rows = limits([families.game(2), families.zigzag(2), families.zigzag(1)])
    assert [r.instance for r in rows] == ["zigzag1"]
    assert rows[0].figures["(h) not certified"] == 0
    assert rows[0].figures["(h) processes certificates/production"] > 0   # whole commands


def test_the_whole_commands_give_both_processes_and_their_ratio():
    from rimmp_fm.bench.unsat_figure import commands
    f = commands(families.zigzag(1).text)
    for key in ("plan process s", "plan --certify-unsat process s",
                "plan process cpu s", "plan --certify-unsat process cpu s"):
        assert f[key] > 0, key
    assert f["processes certificates/production"] == \
        f["plan --certify-unsat process s"] / f["plan process s"]
    assert f["processes certificates/production cpu"] == \
        f["plan --certify-unsat process cpu s"] / f["plan process cpu s"]


def test_a_command_that_fails_is_an_error_naming_it():
    import pytest
    from rimmp_fm.bench.unsat_figure import commands
    with pytest.raises(RuntimeError, match="plan .*: exit 2"):
        commands("this is not a spec\n")
