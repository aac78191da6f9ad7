"""TuLiP on hundreds of states: balanced formulas, no RecursionError in omega's parser."""
import pytest

import rimmp_fm
from rimmp_fm.mission import synthesize

pytest.importorskip("tulip")
from rimmp_fm.mission.games.tulip_game import _balanced, _runs  # noqa: E402

RELAY = """spec relaybig
mission {
  var s : 0..N
  init s = 0
  system {
    climb: s < N -> s' = s + 1
    rest:  true -> true
  }
  environment {
    reset: s = N -> s' = 0 | s' = 1
    idle:  true -> true
  }
  guarantee G F s = N
}
"""


def test_disjunctions_are_balanced_and_states_are_ranges():
    assert _balanced("|", ["a"]) == "a"
    assert _balanced("|", ["a", "b", "c"]) == "((a | b) | c)"
    deep = _balanced("|", [f"x{i}" for i in range(1024)])
    assert deep.count("(") == 1023 and deep.startswith("(" * 10 + "x0 ")
    assert _runs({5, 1, 2, 3, 7, 8}) == [(1, 3), (5, 5), (7, 8)]


def test_a_300_state_relay_is_solved_by_tulip_as_by_spot():
    spec = rimmp_fm.load_spec(RELAY.replace("N", "300"))
    res = synthesize(spec, game="tulip")
    assert res.status == "realizable" and res.check.ok
    assert synthesize(spec, game="spot").status == "realizable"
