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


# ------------------------------------------------------------ random task languages
_TASK_HEAD = """spec t
workspace box(0, 0, 10, 4)
obstacle wall box(4.5, 0, 5.5, 2.5)
region A box(0.5, 0.5, 2, 2)
region B box(8, 0.5, 9.5, 2)
robot Bot controllable {
  radius 0.2  accel -1 .. 0.5  speed 0 .. 0.5  turn 1  delay 0.1  start (1, 3, 0)
}
robot Env environment
"""


def random_task_spec(seed: int) -> str:
    """A small random task language: position literals of both polarities in pre and
    eff, mixed with variable literals, disjunctive and negated effects, stay, x' = x ± 1."""
    r = random.Random(seed)
    vs = [(f"b{k}", None) if r.random() < 0.5 else (f"n{k}", r.choice((1, 2)))
          for k in range(r.choice((1, 2)))]

    def var_lit(primed=False):
        n, hi = r.choice(vs)
        p = "'" if primed else ""
        if hi is None:
            return f"{n}{p}" if r.random() < 0.5 else f"!{n}{p}"
        if primed and r.random() < 0.4:
            return f"{n}' = {n} {r.choice('+-')} 1"
        return f"{n}{p} {r.choice(['=', '!=', '<', '>='])} {r.randint(0, hi)}"

    def pos_lit(primed=False):
        if primed:
            return r.choice(["stay", f"px' > {r.randint(1, 9)}", "px' < px", "!stay"])
        return r.choice([f"inside({r.choice('AB')})", f"px > {r.randint(1, 9)}",
                         f"py < {r.randint(1, 3)}", f"!inside({r.choice('AB')})"])

    def pre():
        return r.choice(["true", var_lit(), f"{pos_lit()} & {var_lit()}",
                         f"({pos_lit()} | {var_lit()})", f"!({pos_lit()} & {var_lit()})"])

    def eff():
        return r.choice([f"{var_lit(True)} & stay", f"({var_lit(True)} | {var_lit(True)})",
                         f"({var_lit(True)} & {pos_lit(True)}) | {var_lit(True)}",
                         f"!({var_lit(True)} & {pos_lit(True)})",
                         f"({pos_lit()} -> {var_lit(True)})",
                         f"({var_lit(True)} <-> {pos_lit(True)})", var_lit(True)])
    acts = ["  action move { }"] if r.random() < 0.7 else []
    acts += [f"  action a{k} {{ pre {pre()}  eff {eff()} }}" for k in range(r.randint(1, 3))]
    decls = [f"  var {n} : {'bool' if hi is None else f'0..{hi}'}" for n, hi in vs]
    return (_TASK_HEAD + "task T for Bot {\n" + "\n".join(decls + acts) + "\n}\n"
            f"mission for Bot using T {{\n  horizon {r.choice((1, 2, 3))}\n"
            "  environment Env { idle: true -> true }\n  guarantee true\n}\n")


@pytest.mark.parametrize("seed", range(30))
def test_pruned_pairs_of_random_task_languages_have_no_plan(seed):
    """Soundness on random tasks: ITMP has no plan for a pruned pair, and every plan
    ITMP finds for a kept pair is a path of the relaxation."""
    spec = rimmp_fm.load_spec(random_task_spec(seed))
    task = spec.tasks[0]
    space = StateSpace.of(task.variables)
    relax = Relaxation.of(task, space, spec.mission.horizon)
    states = list(space.all_states())
    pairs = [(s, t) for s in states for t in states if s != t]
    random.Random(seed).shuffle(pairs)
    pruned = [p for p in pairs if p[1] not in relax.reachable(p[0])][:3]
    kept = [p for p in pairs if p[1] in relax.reachable(p[0])][:1]
    for s, t in pruned + kept:
        res = rimmp_fm.plan(spec, source=space.as_dict(s), target=space.as_dict(t))
        if (s, t) in pruned:
            assert res.status == "unsat", (s, t, res.actions)
        elif res.status == "sat":   # each step of the plan is a step of the relaxation
            by = {a.name: a for a in relax.actions}
            layer = {s}
            for name in res.actions:
                layer = {u2 for u in layer for u2 in by[name].successors(u)}
            assert t in layer, (s, t, res.actions)


def test_random_task_languages_prune_and_keep():
    counts = [0, 0]
    for seed in range(30):
        spec = rimmp_fm.load_spec(random_task_spec(seed))
        space = StateSpace.of(spec.tasks[0].variables)
        relax = Relaxation.of(spec.tasks[0], space, spec.mission.horizon)
        for s in space.all_states():
            reach = relax.reachable(s)
            counts[0] += space.size() - len(reach)
            counts[1] += len(reach) - 1
    assert counts[0] >= 30 and counts[1] >= 30


def test_the_checker_replays_the_same_relaxation():
    """verify.reachable (the independent check's own position-free replay) and the
    relaxation agree: the check of a counter-strategy asks ITMP answers for exactly
    the pairs the arena did not prune."""
    from rimmp_fm.check.strategy import reachable
    specs = [rimmp_fm.load_spec(random_task_spec(s)) for s in range(30)]
    specs.append(rimmp_fm.load_spec(SPECS / "warehouse.rimmp"))
    for spec in specs:
        task = spec.task(spec.mission.task)
        space = StateSpace.of(task.variables)
        relax = Relaxation.of(task, space, spec.mission.horizon)
        for s in space.all_states():
            mine = {tuple(sorted(space.as_dict(t).items())) for t in relax.reachable(s)}
            assert mine == reachable(task, space.as_dict(s), spec.mission.horizon,
                                     list(space.names)), (spec.name, s)
