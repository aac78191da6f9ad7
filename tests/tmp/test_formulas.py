"""φ_safe (seed Eq. (2)) and φ_T (seed Eq. (3)) as AST formulas, judged by the
reference semantics on hand-made traces."""
from __future__ import annotations

from fractions import Fraction as F

import pytest

import rimmp_fm
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.semantics import evaluate
from rimmp_fm.tmp.formulas import (condition_groups, expand, primed_vars, task_encoding,
                                   valuation)

import cases


@pytest.fixture(scope="module")
def simple():
    spec = cases.load(cases.SIMPLE)
    return spec, task_encoding(spec, spec.tasks[0])


def _trace(plan, enc):
    """The plan's states with the action variable a (1-based) set per step."""
    out = []
    for k, s in enumerate(plan.states):
        s = dict(s)
        name = plan.actions[k] if k < len(plan.actions) else plan.actions[-1]
        s[enc.action_var] = enc.actions.index(name) + 1
        out.append(s)
    return out


def _holds(groups, trace):
    return {name: evaluate(f, trace, "finite") for name, f, _ in groups}


def test_group_names_and_origins(simple):
    spec, enc = simple
    names = [g[0] for g in enc.groups]
    assert names[:2] == ["workspace", "obstacle wall"]
    assert "actions" in names and "pre mark" in names and "eff either" in names
    origin = {g[0]: g[2] for g in enc.groups}
    assert origin["obstacle wall"].line == cases.line_of(cases.SIMPLE, "obstacle wall")
    assert origin["workspace"].line == cases.line_of(cases.SIMPLE, "workspace")
    assert origin["pre mark"].line == cases.line_of(cases.SIMPLE, "pre  inside(home)")
    assert origin["eff mark"].line == cases.line_of(cases.SIMPLE, "eff  flag'")
    conds = {g[0]: g[2] for g in condition_groups(enc, spec.problem("reach"))}
    assert set(conds) == {"start", "goal"}
    assert conds["goal"].line == cases.line_of(cases.SIMPLE, "goal inside(dest)")


def test_good_plan_satisfies_every_group(simple):
    spec, enc = simple
    plan = cases.simple_good_plan()
    groups = list(enc.groups) + condition_groups(enc, spec.problem("reach"))
    assert all(_holds(groups, _trace(plan, enc)).values())


def test_cutting_through_the_wall_violates_only_the_obstacle(simple):
    spec, enc = simple
    plan = cases.simple_good_plan()
    # (1, 7) -> (9, 7) replaced by (1, 5) -> (9, 5): the segment crosses the C-obstacle
    bad = cases.with_point(cases.with_point(plan, 2, (F(1), F(5))), 3, (F(9), F(5)))
    held = _holds(list(enc.groups) + condition_groups(enc, spec.problem("reach")),
                  _trace(bad, enc))
    assert [n for n, ok in held.items() if not ok] == ["obstacle wall"]


def test_obstacle_clause_is_strict_and_binds_the_last_instant(simple):
    _, enc = simple
    obst = dict((g[0], g[1]) for g in enc.groups)["obstacle wall"]
    # grown wall: 3.5 <= x <= 6.5, y <= 6.5 -- touching the C-obstacle is a collision
    on_facet = [{"px": F(1), "py": F(1)}, {"px": F("3.5"), "py": F(1)}]
    assert not evaluate(obst, on_facet, "finite")
    # x' at K is x at K: a last position inside the C-obstacle is caught
    ends_inside = [{"px": F(5), "py": F(7)}, {"px": F(5), "py": F(6)}]
    assert not evaluate(obst, ends_inside, "finite")
    fine = [{"px": F(5), "py": F(7)}, {"px": F(6), "py": F("6.6")}]
    assert evaluate(obst, fine, "finite")


def test_workspace_is_shrunk_by_the_radius(simple):
    _, enc = simple
    ws = dict((g[0], g[1]) for g in enc.groups)["workspace"]
    assert evaluate(ws, [{"px": F("0.5"), "py": F("9.5")}], "finite")
    assert not evaluate(ws, [{"px": F("0.49"), "py": F(5)}], "finite")


def _step(enc, name, s0, s1):
    """Whether the action groups allow step s0 -> s1 with action ``name``."""
    a = enc.actions.index(name) + 1
    trace = [dict(s0, **{enc.action_var: a}), dict(s1, **{enc.action_var: a})]
    return all(evaluate(f, trace, "finite") for n, f, _ in enc.groups
               if n in ("actions", f"pre {name}", f"eff {name}"))


def _st(x, y, flag=False, n=0):
    return {"px": F(x), "py": F(y), "flag": flag, "n": n}


def test_frame_rule_and_stay(simple):
    _, enc = simple
    assert _step(enc, "move", _st(1, 1), _st(3, 3))            # move changes only p
    assert not _step(enc, "move", _st(1, 1), _st(3, 3, flag=True))
    assert not _step(enc, "move", _st(1, 1), _st(3, 3, n=1))
    assert _step(enc, "mark", _st(1, 1), _st(1, 1, flag=True))
    assert not _step(enc, "mark", _st(1, 1), _st(1, 2, flag=True))   # stay
    assert not _step(enc, "mark", _st(3, 3), _st(3, 3, flag=True))   # pre: inside(home)
    assert not _step(enc, "mark", _st(1, 1), _st(1, 1, flag=True, n=2))  # frame keeps n
    assert _step(enc, "count", _st(1, 1), _st(1, 1, n=1))


def test_primed_anywhere_in_eff_is_free(simple):
    _, enc = simple
    # eff n' = 0 | flag': both n and flag are constrained by eff alone
    assert _step(enc, "either", _st(1, 1, n=2), _st(4, 4, flag=True, n=3))
    assert _step(enc, "either", _st(1, 1, flag=True, n=2), _st(4, 4, flag=False, n=0))
    assert not _step(enc, "either", _st(1, 1, n=2), _st(4, 4, flag=False, n=3))


def test_last_instant_executes_no_action(simple):
    _, enc = simple
    # mark's pre fails at K (outside home), but K executes no action
    trace = [dict(_st(1, 1), **{enc.action_var: 1}),
             dict(_st(5, 8), **{enc.action_var: enc.actions.index("mark") + 1})]
    assert all(evaluate(f, trace, "finite") for n, f, _ in enc.groups if n != "obstacle wall")


def test_action_range(simple):
    _, enc = simple
    rng = dict((g[0], g[1]) for g in enc.groups)["actions"]
    assert evaluate(rng, [{enc.action_var: 4}], "finite")
    assert not evaluate(rng, [{enc.action_var: 5}], "finite")
    assert not evaluate(rng, [{enc.action_var: 0}], "finite")


def test_expand_inside_and_stay():
    spec = cases.load(cases.SIMPLE)
    regions = {r.name: r for r in spec.regions}
    f = expand(A.And((A.Inside("home"), A.Stay())), regions)
    assert not any(isinstance(n, (A.Inside, A.Stay)) for n in A.walk(f))
    assert primed_vars(f) == {"px", "py"}
    assert evaluate(f, [{"px": F(2), "py": F(0)}, {"px": F(2), "py": F(0)}], "finite")
    assert not evaluate(f, [{"px": F(2), "py": F(0)}, {"px": F(2), "py": F(1)}], "finite")
    assert not evaluate(f, [{"px": F(3), "py": F(0)}] * 2, "finite")
    deep = A.Inside("home")
    for _ in range(3000):   # iterative: no recursion limit
        deep = A.Not(deep)
    assert not any(isinstance(n, A.Inside) for n in A.walk(expand(deep, regions)))


def test_source_target_and_return():
    spec = rimmp_fm.load_spec(cases.WAREHOUSE)
    enc = task_encoding(spec, spec.task("carry"))
    groups = condition_groups(enc, None, {"loc[o1]": "W1", "busy": False}, {"loc[o1]": "W3"})
    assert [g[0] for g in groups] == ["start", "source", "target", "return"]
    for bad in ({"loc[o1]": "nowhere"}, {"busy": 1}, {"nope": True}):
        with pytest.raises(rimmp_fm.RimmpError):
            valuation(bad, enc.types)


def test_task_encoding_is_cached():
    spec = rimmp_fm.load_spec(cases.WAREHOUSE)
    t = spec.task("carry")
    assert task_encoding(spec, t) is task_encoding(spec, t)
    assert len(task_encoding(spec, t).actions) == 9
