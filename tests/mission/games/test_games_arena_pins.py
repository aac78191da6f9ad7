"""The arena builder enumerates a primed variable only over the values the
effect's equalities allow (``x' = t``, ``b'``, ``!b'``; intersected over ``&``,
united over ``|``): the successors are exactly those of the full domains."""
from __future__ import annotations

import functools
import sys
from pathlib import Path

import pytest

import rimmp_fm
from rimmp_fm.bench.families import game
from rimmp_fm.mission.states import CompiledCommand, StateSpace

sys.path.insert(0, str(Path(__file__).parent.parent))
from reference_game import RandomMission  # noqa: E402

SPECS = Path(__file__).parents[3] / "specs"

WIDE = """
spec wide
mission {
  var s : 0..9
  var t : 0..9
  var b : bool
  var c : {red, green, blue}
  init s = 0 & t = 0 & !b & c = red
  system {
    jump: s < 9 -> s' = s + 1 & (t' = s | t' = 9 - s) & b'
    both: true -> (s' = t & !b') | (c' = green & t' = t)
    mixed: b -> (s' = 3 | t' = 4) & c' = blue
    arith: s > 1 -> 2 * s' = s + s & t' + 1 = t + 1
    neg: true -> !(s' = 2) & s' = 2 | t' = 5
  }
  environment { idle: true -> true }
  guarantee G F s = 9
}
"""


@functools.cache
def _mission_list() -> tuple:
    """The 64 missions, built once (each case takes one of them)."""
    return tuple(_missions())


def _missions():
    yield rimmp_fm.load_spec(WIDE).mission
    for f in ("relay.rimmp", "tug.rimmp"):
        yield rimmp_fm.load_spec(SPECS / f).mission
    yield rimmp_fm.load_spec(game(30).text).mission
    for seed in range(60):
        yield RandomMission(seed).mission()


@pytest.mark.parametrize("k", range(64))
def test_pinned_enumeration_gives_the_successors_of_the_full_domains(k):
    mission = _mission_list()[k]
    space = StateSpace.of(mission.variables)
    cmds = [c for c in list(mission.environment) + list(mission.system or ())]
    for cmd in cmds:
        fast, full = CompiledCommand.of(cmd, space), CompiledCommand.of(cmd, space, pins=False)
        for s in space.all_states():
            assert fast.successors(s) == full.successors(s), (cmd.name, s)


def test_an_equality_pins_the_primed_variable():
    mission = rimmp_fm.load_spec(WIDE).mission
    space = StateSpace.of(mission.variables)
    jump = CompiledCommand.of(next(c for c in mission.system if c.name == "jump"), space)
    assert jump.pins is not None and all(p is not None for p in jump.pins)
