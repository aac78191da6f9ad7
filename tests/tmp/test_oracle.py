"""ITMP and the plan checker against the brute-force oracles of :mod:`oracle`:
random worlds with polygonal, diagonal and thin obstacles (exact Euclidean
clearance of every plan, shortest K by an independent encoding), random task
languages (frame rule, primed-anywhere effects, domains, enums), tampered
tunnels the checker must not accept, gaps of exactly the robot diameter,
hand-known shortest horizons, tasks without actions, blame over every K."""
from __future__ import annotations

import dataclasses
from decimal import Decimal
from fractions import Fraction as F

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import rimmp_fm
from rimmp_fm.geometry import HalfPlane, HPolytope, convex_hull
from rimmp_fm.geometry._num import fmt_num
from rimmp_fm.logic.bmc import bounded_check
from rimmp_fm.check.plan import check_plan
from rimmp_fm.tmp.formulas import condition_groups, task_encoding

import cases
import oracle

SETTINGS = dict(deadline=None, suppress_health_check=list(HealthCheck))


def _load_or_none(text):
    try:
        return rimmp_fm.load_spec(text)
    except rimmp_fm.RimmpError:   # e.g. the start pose inside a C-obstacle
        return None


def _groups(spec, problem=None, source=None, target=None):
    task = spec.task(problem.task) if problem else spec.tasks[0]
    enc = task_encoding(spec, task)
    return list(enc.groups) + condition_groups(enc, problem, source, target), enc.types


def _assert_blame_explains_every_k(spec, res, problem=None, source=None, target=None):
    """The blamed groups on their own admit no plan at any K <= k_max."""
    groups, types = _groups(spec, problem, source, target)
    blamed = {n for n, _ in res.blame}
    sub = [g for g in groups if g[0] in blamed]
    assert sub, "an unsat answer blames nothing"
    for k in range(res.k_max + 1):
        assert bounded_check(sub, k, types=types).status == "unsat", (blamed, k)


# ------------------------------------------------------------ random worlds
@st.composite
def shapes(draw):
    kind = draw(st.sampled_from(["box", "poly", "poly", "thin"]))
    if kind == "box":
        x, y = draw(st.integers(0, 9)), draw(st.integers(0, 9))
        w, h = draw(st.integers(1, 4)), draw(st.integers(1, 6))
        return f"box({x}, {y}, {min(10, x + w)}, {min(10, y + h)})"
    if kind == "thin":   # a slanted wall, thinner than the robot
        x, y = draw(st.integers(0, 8)), draw(st.integers(0, 5))
        dx, dy = draw(st.integers(-3, 3)), draw(st.integers(1, 10 - y))
        t = F(draw(st.sampled_from(["0.1", "0.5", "1"])))
        x2 = min(max(0, x + dx), 9)
        pts = [(F(x), F(y)), (x + t, F(y)), (x2 + t, F(y + dy)), (F(x2), F(y + dy))]
    else:                # a random convex polygon: irrational facet norms
        pts = draw(st.lists(st.tuples(st.integers(0, 10), st.integers(0, 10)),
                            min_size=3, max_size=6, unique=True))
    hull = convex_hull(pts)
    if len(hull) < 3:
        hull = [(F(2), F(3)), (F(5), F(3)), (F(4), F(6))]
    return "polygon[" + ", ".join(f"({fmt_num(a)}, {fmt_num(b)})" for a, b in hull) + "]"


@st.composite
def motion_worlds(draw):
    obstacles = [f"obstacle b{i} {draw(shapes())}" for i in range(draw(st.integers(0, 3)))]
    r = draw(st.sampled_from(["0.5", "0.3", "0.25", "0.7", "0.333"]))
    sx = draw(st.sampled_from(["1", "0.7", "1.5", "5"]))
    sy = draw(st.sampled_from(["1", "0.7", "9", "5"]))
    gx, gy = draw(st.integers(0, 9)), draw(st.integers(0, 9))
    gw = F(draw(st.sampled_from(["0.5", "1", "2"])))
    gh = F(draw(st.sampled_from(["0.5", "1", "2", "0.1"])))
    goal = (F(gx), F(gy), min(F(10), gx + gw), min(F(10), gy + gh))
    step = draw(st.sampled_from([None, 2, 3, 5]))
    req = (f"require G (px' - px <= {step} & px - px' <= {step} & py' - py <= {step} "
           f"& py - py' <= {step})") if step else ""
    text = f"""spec rnd
workspace box(0, 0, 10, 10)
{chr(10).join(obstacles)}
region dest box({gx}, {gy}, {fmt_num(goal[2])}, {fmt_num(goal[3])})
robot Rb controllable {{ radius {r}  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start ({sx}, {sy}, 0) }}
task t for Rb {{ action move {{ }} }}
problem reach for Rb using t {{
  goal inside(dest)
  horizon 4
  {req}
}}
"""
    return text, goal, step


@settings(max_examples=80, **SETTINGS)
@given(motion_worlds())
def test_random_worlds_against_the_oracles(world):
    text, goal, step = world
    spec = _load_or_none(text)
    if spec is None:
        return
    res = rimmp_fm.plan(spec)
    assert res.k == oracle.shortest_k(spec, 4, goal, step)
    if res.status == "sat":
        assert oracle.motion_failures(spec, "Rb", res.waypoints) == []
    else:
        _assert_blame_explains_every_k(spec, res, spec.problems[0])


PRE = ["true", "b", "!b", "n = 0", "n = 2", "n >= 1", "n < 2", "e = x", "e != z",
       "inside(home)", "inside(dest)", "!inside(home)", "n = 1 | b"]
EFF = ["n' = n + 1", "n' = n - 1", "n' = 0", "b'", "!b'", "e' = y", "e' = z", "e' = e",
       "n' = 1 | b'", "(n' = 2 & e' = x) | !b'", "n' = n + 2", "b' <-> !b", "n' != n",
       "e' != e", "true", "px' = px"]


@st.composite
def task_worlds(draw, fixed_init: bool = False):
    acts = []
    for i in range(draw(st.integers(1, 4))):
        pre = " & ".join(draw(st.lists(st.sampled_from(PRE), min_size=1, max_size=2)))
        eff = " & ".join(draw(st.lists(st.sampled_from(EFF), min_size=1, max_size=2)))
        if draw(st.booleans()):
            eff = f"({eff}) & stay"
        acts.append(f"action a{i} {{ pre {pre}  eff {eff} }}")
    if draw(st.booleans()):
        acts.append("action move { }")
    obstacle = draw(st.sampled_from(["", "obstacle w box(4, 0, 6, 7)",
                                     "obstacle w polygon[(4, 0), (6, 0), (5, 8)]"]))
    init = " & ".join(draw(st.lists(st.sampled_from(["n = 0", "n = 2", "b", "!b", "e = x",
                                                     "e = y"]), max_size=2)))
    if fixed_init:
        init = "n = 0 & !b & e = x"
    goal = " & ".join(draw(st.lists(st.sampled_from(
        ["n = 2", "n = 0", "b", "!b", "e = z", "e = y", "inside(dest)", "inside(home)",
         "n >= 1 & e != x"]), min_size=1, max_size=3)))
    return f"""spec rt
workspace box(0, 0, 10, 10)
{obstacle}
region home box(0, 0, 2, 2)
region dest box(8, 0, 10, 2)
robot Rb controllable {{ radius 0.5  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }}
task t for Rb {{
  var n : 0..2
  var b : bool
  var e : {{x, y, z}}
  {chr(10).join(acts)}
}}
problem reach for Rb using t {{
  {"init " + init if init else ""}
  goal {goal}
  horizon 4
}}
"""


@settings(max_examples=60, **SETTINGS)
@given(task_worlds())
def test_random_task_languages_against_the_oracle(text):
    spec = rimmp_fm.load_spec(text)
    res = rimmp_fm.plan(spec)
    assert res.k == oracle.task_shortest_k(spec, "reach", 4), (res.actions, res.states)
    if res.status == "sat":
        assert oracle.motion_failures(spec, "Rb", res.waypoints) == []
    else:
        _assert_blame_explains_every_k(spec, res, spec.problems[0])


# ------------------------------------------------------------ tampered tunnels
def _norm_bounds(hx, hy):
    """(lower, upper) rational bounds of sqrt(hx² + hy²), equal when it is rational."""
    up = oracle._norm_up(hx, hy)
    q = hx * hx + hy * hy
    return (up, up) if up * up == q else (up - F(1, 10 ** 20), up)


@st.composite
def tampered_plans(draw):
    """Motion along a line parallel to an obstacle edge at a margin a little below,
    at or a little above r·‖h‖ (the robot's start pose aside), with the tunnels
    that edge's side and, for the other obstacles, any facet's side give."""
    text, _, _ = draw(motion_worlds())
    spec = _load_or_none(text)
    if spec is None or not spec.obstacles:
        return None
    r = F(spec.robots[0].radius)
    o = draw(st.sampled_from(spec.obstacles))
    if draw(st.booleans()):     # often the chosen obstacle alone, so that more plans pass
        spec = dataclasses.replace(spec, obstacles=(o,))
    vs = oracle._ccw(oracle._verts(o))
    j = draw(st.integers(0, len(vs) - 1))
    a, b = vs[j], vs[(j + 1) % len(vs)]
    hx, hy = b[1] - a[1], a[0] - b[0]                # outward normal of edge a→b
    c = hx * a[0] + hy * a[1]
    lo, up = _norm_bounds(hx, hy)
    margin = r * draw(st.sampled_from([lo, up, up + F(1, 1000), lo - F(1, 1000)]))
    off = margin / (hx * hx + hy * hy)               # h·(a + off·h) = c + margin
    ss = draw(st.lists(st.integers(-2, 10), min_size=2, max_size=4))
    pts = [(a[0] + F(t, 8) * (b[0] - a[0]) + off * hx, a[1] + F(t, 8) * (b[1] - a[1]) + off * hy)
           for t in ss]
    ws = [HalfPlane((fx, fy), fc - r * oracle._norm_up(fx, fy))
          for fx, fy, fc in oracle._facets(oracle._verts(spec.workspace))]
    strict = draw(st.booleans())
    tunnels = []
    for p, q in zip(pts, pts[1:]):
        hps = list(ws)
        for other in spec.obstacles:
            if other is o:
                hps.append(HalfPlane((-hx, -hy), -(c + margin), strict))
                continue
            for fx, fy, fc in oracle._facets(oracle._verts(other)):
                side = HalfPlane((-fx, -fy), -(fc + r * oracle._norm_up(fx, fy)), True)
                if side.contains(p) and side.contains(q):
                    hps.append(side)
                    break
        tunnels.append(HPolytope(tuple(hps)))
    states = [{"px": x, "py": y} for x, y in pts]
    return spec, cases.Plan("t", ["move"] * (len(pts) - 1), pts, tunnels, states)


@settings(max_examples=100, **SETTINGS)
@given(tampered_plans())
def test_the_checker_accepts_only_collision_free_motion(case):
    if case is None:
        return
    spec, plan = case
    res = check_plan(spec, plan, task="t")
    if all("starts at" in f.reason for f in res.failures):
        assert oracle.motion_failures(spec, "Rb", plan.waypoints) == []


def test_the_checker_rejects_a_margin_just_below_the_radius():
    # a triangle with a diagonal edge (6, 0) → (4, 2): h = (2, 2), c = 12, ‖h‖ = sqrt 8;
    # a step parallel to it at the margin r·n, n just below or just above ‖h‖
    spec = rimmp_fm.load_spec(cases.SIMPLE.replace("obstacle wall box(4, 0, 6, 6)",
                                                   "obstacle wall polygon[(4, 0), (6, 0), (4, 2)]"))
    r = F(1, 2)
    lo, up = _norm_bounds(F(2), F(2))
    for margin, ok in ((r * lo, False), (r * up, True)):
        off = margin / 8                       # h·(a + off·h) = c + margin
        p, q = (5 + 2 * off, 1 + 2 * off), (F("4.5") + 2 * off, F("1.5") + 2 * off)
        side = HalfPlane((F(-2), F(-2)), -(12 + margin), False)
        plan = cases.Plan("t", ["move"], [p, q], [HPolytope(tuple(cases._WS) + (side,))],
                          [{"px": x, "py": y, "flag": False, "n": 0} for x, y in (p, q)])
        res = check_plan(spec, plan, task="t")
        motion = [f for f in res.failures if "starts at" not in f.reason]
        assert (motion == []) is ok, res
        assert (oracle.motion_failures(spec, "Rb", [p, q]) == []) is ok


# ------------------------------------------------------------ strictness, exact gaps
def _corridor(obstacles: str, radius="0.5", goal="box(8, 4, 9.5, 6)", start="(1, 1, 0)",
              horizon=5, require=""):
    return f"""spec gap
workspace box(0, 0, 10, 10)
{obstacles}
region dest {goal}
robot Rb controllable {{ radius {radius}  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start {start} }}
task t for Rb {{ action move {{ }} }}
problem reach for Rb using t {{
  goal inside(dest)
  horizon {horizon}
  {require}
}}
"""


@pytest.mark.parametrize("obstacles, radius, goal, start, sat", [
    # a gap of exactly 2r between two walls is impassable, a wider one is not
    ("obstacle a box(4, 0, 6, 4)\nobstacle b box(4, 5, 6, 10)", "0.5", None, None, False),
    ("obstacle a box(4, 0, 6, 4)\nobstacle b box(4, 5.01, 6, 10)", "0.5", None, None, True),
    # between a wall and the workspace boundary: the disc may touch the boundary, not the wall
    ("obstacle a box(4, 1, 6, 10)", "0.5", None, None, False),
    ("obstacle a box(4, 1.01, 6, 10)", "0.5", None, None, True),
    # a diagonal slot (normal (3, 4), ‖h‖ = 5) of width exactly 0.6
    ("obstacle a polygon[(2, 0), (6, 0), (2, 3)]\nobstacle b polygon[(7, 0), (10, 0), (10, 3), "
     "(3, 3)]", "0.3", "box(6, 0, 7, 1)", "(1, 8, 0)", False),
    ("obstacle a polygon[(2, 0), (6, 0), (2, 3)]\nobstacle b polygon[(7, 0), (10, 0), (10, 3), "
     "(3, 3)]", "0.299", "box(6, 0, 7, 1)", "(1, 8, 0)", True),
], ids=["gap-2r", "gap-wider", "boundary-gap-2r", "boundary-gap-wider", "diagonal-slot-2r",
        "diagonal-slot-wider"])
def test_gaps_of_exactly_the_diameter_are_impassable(obstacles, radius, goal, start, sat):
    kw = {k: v for k, v in (("goal", goal), ("start", start)) if v is not None}
    spec = rimmp_fm.load_spec(_corridor(obstacles, radius, **kw))
    res = rimmp_fm.plan(spec)
    assert res.status == ("sat" if sat else "unsat")
    if sat:
        assert oracle.motion_failures(spec, "Rb", res.waypoints) == []
    else:
        _assert_blame_explains_every_k(spec, res, spec.problems[0])


STEP1 = "require G (px' - px <= 1 & px - px' <= 1 & py' - py <= 1 & py - py' <= 1)"


@pytest.mark.parametrize("obstacles, start, goal, require, k", [
    ("", "(1, 1, 0)", "box(8, 4, 9.5, 6)", "", 1),           # open workspace: a straight line
    ("", "(0.5, 0.5, 0)", "box(8, 4, 9.5, 6)", "", 1),       # start on the shrunk boundary
    # one wall (grown: 3.5 <= x <= 6.5, y <= 8.5): up its left side, then along its top
    ("obstacle w box(4, 0, 6, 8)", "(1, 1, 0)", "box(8, 8.6, 9.5, 9.5)", "", 2),
    # a goal on its right needs a third step: each step keeps one side of the wall
    ("obstacle w box(4, 0, 6, 8)", "(1, 1, 0)", "box(8, 4, 9.5, 6)", "", 3),
    ("", "(1, 5, 0)", "box(8, 4, 9.5, 6)", STEP1, 7),        # 7 = ceil((8 - 1) / 1)
    ("", "(8.5, 5, 0)", "box(8, 4, 9.5, 6)", "", 0),         # the goal holds at the start
])
def test_hand_known_shortest_horizons(obstacles, start, goal, require, k):
    spec = rimmp_fm.load_spec(_corridor(obstacles, start=start, goal=goal, horizon=8,
                                        require=require))
    res = rimmp_fm.plan(spec)
    assert res.status == "sat" and res.k == k and res.shortest
    assert oracle.motion_failures(spec, "Rb", res.waypoints) == []


# ------------------------------------------------------------ tasks without actions
NO_ACTIONS = """spec idle
workspace box(0, 0, 10, 10)
region home box(0, 0, 2, 2)
robot Rb controllable { radius 0.5  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }
task t for Rb {
  var f : bool
}
problem reach for Rb using t {
  goal inside(home) & GOAL
  horizon 3
}
"""


def test_a_task_without_actions_has_the_empty_plan():
    spec = rimmp_fm.load_spec(NO_ACTIONS.replace("GOAL", "!f"))
    res = rimmp_fm.plan(spec)
    assert res.status == "sat" and res.k == 0 and res.actions == [] and res.shortest
    assert check_plan(spec, res, "reach").ok
    same = rimmp_fm.plan(spec, source={"f": True}, target={"f": True}, k_max=3)
    assert same.status == "sat" and same.k == 0


def test_a_task_without_actions_cannot_take_a_step():
    spec = rimmp_fm.load_spec(NO_ACTIONS.replace("GOAL", "!f"))
    res = rimmp_fm.plan(spec, source={"f": True}, target={"f": False}, k_max=3, minimize=True)
    assert res.status == "unsat"
    assert {"actions", "source", "target"} <= {n for n, _ in res.blame}
    _assert_blame_explains_every_k(spec, res, None, {"f": True}, {"f": False})


# ------------------------------------------------------------ blame over every K
BOUNDED_K = """spec bounded
workspace box(0, 0, 10, 10)
obstacle wall box(4, 0, 6, 8)
region dest box(8, 0, 10, 2)
robot Rb controllable { radius 0.5  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }
task t for Rb { action move { } }
problem reach for Rb using t {
  goal inside(dest)
  horizon 4
  require X X false
}
"""


@pytest.mark.parametrize("minimize", [False, True])
def test_blame_explains_every_horizon(minimize):
    # `X X false` (K <= 1) alone is unsat only from K = 2 on; at K <= 1 the wall blocks
    spec = rimmp_fm.load_spec(BOUNDED_K)
    res = rimmp_fm.plan(spec, minimize=minimize)
    assert res.status == "unsat"
    names = {n for n, _ in res.blame}
    assert {"require 1", "obstacle wall", "goal"} <= names
    _assert_blame_explains_every_k(spec, res, spec.problems[0])


# ------------------------------------------------------------ mission-style queries
def test_mission_queries_against_the_oracle():
    spec = rimmp_fm.load_spec(cases.WAREHOUSE)
    for src, tgt in [({"loc[o1]": "W1", "loc[o2]": "away", "busy": False},
                      {"loc[o1]": "W3", "loc[o2]": "away", "busy": False}),
                     ({"loc[o1]": "W2", "loc[o2]": "W3", "busy": False},
                      {"loc[o1]": "W4", "loc[o2]": "W3", "busy": False})]:
        res = rimmp_fm.plan(spec, source=src, target=tgt)
        assert res.status == "sat" and res.k == oracle.task_shortest_k(spec, None, 12, src, tgt)
        assert res.waypoints[0] == res.waypoints[-1] == spec.robots[0].start[:2]
        assert oracle.motion_failures(spec, "R1", res.waypoints) == []


@pytest.mark.parametrize("source", [
    {"n": 4}, {"n": -1}, {"n": F(1, 2)}, {"n": True}, {"n": "1"}, {"n": 1.0}, {"flag": 1},
    {"nope": 1}, {"a": 1}, {"n": None}, {"px": None}, {"n": Decimal("NaN")},
    {"n": Decimal("Infinity")}, {"n": Decimal("1.5")}, [("n", 1)],
], ids=str)
def test_bad_source_values_are_rimmp_errors(source):
    spec = rimmp_fm.load_spec(cases.SIMPLE)
    with pytest.raises(rimmp_fm.RimmpError):
        rimmp_fm.plan(spec, source=source, target={}, k_max=3)
    with pytest.raises(rimmp_fm.RimmpError):
        rimmp_fm.plan(spec, source={}, target=source, k_max=3)


# ------------------------------------------------------------ regions, domains
@pytest.mark.parametrize("radius, sat", [("0.5", False), ("0.25", True)])
def test_a_goal_region_partly_inside_an_obstacle(radius, sat):
    # mid = [4, 6]²; the wall covers x <= 5.5 of it, grown by r: only x > 5.5 + r is free
    spec = rimmp_fm.load_spec(_corridor("obstacle o box(3, 3, 5.5, 7)", radius,
                                        goal="box(4, 4, 6, 6)"))
    res = rimmp_fm.plan(spec)
    assert res.status == ("sat" if sat else "unsat")
    if sat:
        assert res.waypoints[-1][0] > F("5.5") + F(radius)
        assert oracle.motion_failures(spec, "Rb", res.waypoints) == []


COUNTER = """spec counter
workspace box(0, 0, 10, 10)
robot Rb controllable { radius 0.5  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }
task t for Rb {
  var n : 0..3
  var e : {x, y}
  action inc { eff n' = n + 1 & stay }
  action reset { pre n >= 4  eff n' = 0 & stay }
  action flip { pre n = 3  eff e' = y & stay }
}
problem reach for Rb using t {
  init n = 3 & e = x
  goal GOAL
  horizon 4
}
"""


@pytest.mark.parametrize("goal, k", [("n = 0", None), ("e = y & n = 3", 1), ("e = y & n = 2", None)])
def test_bounded_ints_never_leave_their_domain(goal, k):
    spec = rimmp_fm.load_spec(COUNTER.replace("GOAL", goal))
    res = rimmp_fm.plan(spec)
    assert res.k == k == oracle.task_shortest_k(spec, "reach", 4)
    if res.status == "unsat":
        _assert_blame_explains_every_k(spec, res, spec.problems[0])


# ------------------------------------------------------------ tampered task plans
@st.composite
def tampered_task_plans(draw):
    spec = rimmp_fm.load_spec(draw(task_worlds(fixed_init=True)))
    res = rimmp_fm.plan(spec)
    if res.status != "sat" or res.k == 0:
        return None
    plan = cases.Plan("t", list(res.actions), list(res.waypoints), list(res.tunnels),
                      [dict(s) for s in res.states])
    k = draw(st.integers(0, res.k))
    what = draw(st.sampled_from(["n", "b", "e", "action", "none"]))
    if what == "none":   # the plan as found: the checker must accept it
        pass
    elif what == "action":
        names = [a.name for a in spec.tasks[0].actions]
        plan.actions[min(k, res.k - 1)] = draw(st.sampled_from(names))
    else:
        values = {"n": [-1, 0, 1, 2, 3], "b": [False, True], "e": ["x", "y", "z", "w"]}[what]
        plan.states[k][what] = draw(st.sampled_from(values))
    return spec, plan, what == "none"


@settings(max_examples=80, **SETTINGS)
@given(tampered_task_plans())
def test_the_checker_accepts_only_valid_task_plans(case):
    if case is None:
        return
    spec, plan, untouched = case
    ok = check_plan(spec, plan, "reach").ok
    assert ok or not untouched, "the checker rejects the planner's own plan"
    if ok:
        assert oracle.task_failures(spec, "reach", plan) == []
        assert oracle.motion_failures(spec, "Rb", plan.waypoints) == []
    else:
        # and what the checker rejects is invalid: nothing valid is turned away
        assert oracle.task_failures(spec, "reach", plan) != [] \
            or oracle.motion_failures(spec, "Rb", plan.waypoints) != []
