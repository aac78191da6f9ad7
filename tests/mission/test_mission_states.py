"""Mission states and guarded-command moves (frame rule, disjunctive effects, init)."""
import random

import pytest

import rimmp_fm
from rimmp_fm import RimmpError
from rimmp_fm.lang.model import Command, VarDecl
from rimmp_fm.logic.types import BOOL, EnumType, IntType, REAL
from rimmp_fm.mission.states import CompiledCommand, StateSpace, initial_states, moves

from mission_cases import RandomGame

SPACE_VARS = (VarDecl("s", IntType(0, 3)), VarDecl("b", BOOL),
              VarDecl("w", EnumType("places", ("away", "W1", "W2"))))
TYPES = {"s": IntType(0, 3), "b": BOOL, "w": EnumType("places", ("away", "W1", "W2"))}


def cmd(guard: str, effect: str, name: str = "c") -> Command:
    return Command(name, rimmp_fm.parse_formula(guard, TYPES),
                   rimmp_fm.parse_formula(effect, TYPES))


@pytest.fixture(scope="module")
def space():
    return StateSpace.of(SPACE_VARS)


def succ(space, guard, effect, state):
    return CompiledCommand.of(cmd(guard, effect), space).successors(state)


def test_unprimed_variables_keep_their_value(space):
    assert succ(space, "true", "s' = s + 1", (1, True, "W1")) == [(2, True, "W1")]


def test_a_variable_primed_anywhere_is_constrained_by_the_effect_alone(space):
    # s' = 1 | b' lets both s and b change (DESIGN.md "Task language")
    out = succ(space, "true", "s' = 1 | b'", (0, False, "away"))
    assert (1, False, "away") in out and (3, True, "away") in out
    assert all(s2[2] == "away" for s2 in out)
    assert len(out) == 2 + 4 - 1   # s' = 1 with b free, b' with s free, the overlap once


def test_a_disjunctive_effect_offers_every_disjunct(space):
    assert succ(space, "s = 3", "s' = 0 | s' = 1", (3, False, "W2")) == [(0, False, "W2"),
                                                                        (1, False, "W2")]


def test_a_disabled_command_has_no_successor(space):
    assert succ(space, "s = 3", "true", (0, False, "W2")) == []


def test_an_effect_leaving_the_domain_has_no_successor(space):
    assert succ(space, "true", "s' = s + 1", (3, False, "W2")) == []


def test_enum_effects_compare_by_name(space):
    assert succ(space, "w = away", "w' = W1", (0, False, "away")) == [(0, False, "W1")]


def test_moves_keep_the_first_command_reaching_each_state(space):
    cmds = [CompiledCommand.of(cmd(g, e, n), space)
            for n, g, e in (("up", "true", "s' = s + 1"), ("any", "true", "s' = 1"))]
    assert moves(cmds, (0, False, "away"), space) == [((1, False, "away"), "up")]


def test_init_is_a_predicate_every_satisfying_valuation_is_initial(space):
    init = rimmp_fm.parse_formula("s >= 2 & w != away", TYPES)
    got = initial_states(space, init)
    assert len(got) == 2 * 2 * 2 and all(s >= 2 and w != "away" for s, _, w in got)


def test_infinite_mission_variables_are_refused():
    with pytest.raises(RimmpError, match="finite"):
        StateSpace.of((VarDecl("x", REAL),))


def test_double_primes_in_a_command_are_refused(space):
    with pytest.raises(RimmpError, match="primes"):
        succ(space, "true", "s'' = 1", (0, False, "away"))


@pytest.mark.parametrize("seed", range(40))
def test_state_evaluation_agrees_with_the_reference_evaluator(seed):
    """Guards and effects over [s, s'] mean what rimmp_fm.evaluate says (finite semantics)."""
    game = RandomGame(seed)
    sp = StateSpace.of(game.vars)
    rng = random.Random(seed)
    formulas = [game.guard(), game.effect(), game.effect()]
    states = list(sp.all_states())
    for f in formulas:
        pred = sp.compile(f, step=True)
        for _ in range(10):
            s, s2 = rng.choice(states), rng.choice(states)
            trace = [sp.as_dict(s), sp.as_dict(s2)]
            assert pred(s, s2) == rimmp_fm.evaluate(f, trace, "finite"), (f, s, s2)
