"""The discrete relaxation: position atoms are abstracted soundly, pruning is sound."""
import random

import pytest

import rimmp_fm
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.printer import to_str
from rimmp_fm.mission.relax import Relaxation, abstract
from rimmp_fm.mission.states import StateSpace

from mission_cases import SPECS

TYPES = {"px": "real", "py": "real", "lit": "bool"}


def ab(text: str) -> str:
    return to_str(abstract(rimmp_fm.parse_formula(text, TYPES)))


@pytest.mark.parametrize("text,expected", [
    ("px > 1 & lit", "lit"),
    ("!(px > 1) & lit", "lit"),
    ("!(px > 1 & !lit)", "true"),          # ¬a ∨ lit with a over the position
    ("(px > 1 -> lit') & !lit", "!lit"),
    ("(px > 1 <-> lit) & px = py", "lit | !lit"),
    ("!(px > 1 | lit)", "!lit"),
])
def test_position_literals_become_true_in_negation_normal_form(text, expected):
    assert ab(text) == expected


def test_stay_and_inside_are_abstracted_away():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    task = spec.task("carry")
    pick = next(a for a in task.actions if a.name == "pick(o1,W1)")
    assert not any(isinstance(n, (A.Inside, A.Stay)) for n in A.walk(abstract(pick.pre)))
    assert not any(isinstance(n, (A.Inside, A.Stay)) for n in A.walk(abstract(pick.eff)))


def test_relaxed_reachability_respects_the_horizon():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    task = spec.task("carry")
    space = StateSpace.of(task.variables)
    src = ("W1", "W2", False)
    one = Relaxation.of(task, space, 1).reachable(src)
    assert ("held", "W2", True) in one and ("W3", "W2", False) not in one
    assert ("W3", "W4", False) in Relaxation.of(task, space, 4).reachable(src)


@pytest.mark.parametrize("seed", range(6))
def test_pruned_pairs_have_no_plan(seed):
    """Soundness: ITMP finds no plan for a pair the relaxation prunes."""
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    task = spec.task("carry")
    space = StateSpace.of(task.variables)
    relax = Relaxation.of(task, space, spec.mission.horizon)
    rng = random.Random(seed)
    states = list(space.all_states())
    while True:
        s, t = rng.choice(states), rng.choice(states)
        if t not in relax.reachable(s):
            break
    res = rimmp_fm.plan(spec, source=space.as_dict(s), target=space.as_dict(t))
    assert res.status == "unsat", (s, t, res.actions)
