"""Figure (b'): the whole ``rimmp-check plan`` process against the two deciding queries
solved alone on the project's own dumped scripts; (f)'s growth factor per object."""

import pytest

from rimmp_fm.bench import families
from rimmp_fm.bench.process_figure import whole_plan
from rimmp_fm.bench.suite import Cell, Limits, _growth


def test_the_whole_plan_process_is_set_against_the_two_deciding_queries():
    from rimmp_fm.bench.suite import _binary
    if _binary("z3") is None:
        pytest.skip("needs the z3 binary")
    fig = whole_plan(families.zigzag(2).text, "z3", timeout=300)
    assert fig is not None
    assert fig["plan process s"] > 0 and fig["deciding binary s"] > 0
    assert fig["process/deciding"] == pytest.approx(fig["plan process s"]
                                                    / fig["deciding binary s"])
    assert fig["process/deciding cpu"] == pytest.approx(fig["plan process cpu s"]
                                                        / fig["deciding binary cpu s"])
    # where the time goes: the import floor, the deepening the command reports, the rest
    assert 0 < fig["start-up s"] and 0 < fig["start-up cpu s"]
    assert fig["start-up/deciding cpu"] == pytest.approx(fig["start-up cpu s"]
                                                         / fig["deciding binary cpu s"])
    assert 0 < fig["deepening in process s"] < fig["plan process s"]
    assert fig["other s"] >= 0


def test_a_plan_that_is_not_sat_has_no_process_figure():
    from rimmp_fm.bench.suite import _binary
    if _binary("z3") is None:
        pytest.skip("needs the z3 binary")
    text = families.zigzag(2).text.replace("horizon", "horizon 1 #", 1)
    assert "horizon 1 #" in text      # the edit took: a horizon below the shortest plan
    # with the real binary, so only the plan's status can make it None
    assert whole_plan(text, "z3", timeout=300) is None


def _cell(size: int, seconds: float) -> Cell:
    return Cell(f"warehouse{size}", "warehouse", size, "mission", "z3", "jobs=1",
                status="realizable", seconds=[seconds])


def test_the_growth_per_object_is_the_root_of_the_ratio_to_the_next_smaller_size():
    cells = [_cell(1, 1.0), _cell(2, 4.0), _cell(4, 64.0)]
    limits = [Limits(c.instance, "mission") for c in cells]
    _growth(limits, cells)
    got = {lim.instance: lim.figures.get("growth per object") for lim in limits}
    assert got["warehouse1"] is None
    assert got["warehouse2"] == pytest.approx(4.0)
    assert got["warehouse4"] == pytest.approx(4.0)   # (64 / 4) ** (1 / 2)
