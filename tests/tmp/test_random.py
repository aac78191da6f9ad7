"""Random small worlds: every plan passes the independent checker and satisfies
every group under the reference semantics; backends agree on the shortest K."""
from __future__ import annotations

from fractions import Fraction as F

from hypothesis import HealthCheck, given, settings, strategies as st

import rimmp_fm
from rimmp_fm.logic.semantics import evaluate
from rimmp_fm.check.plan import check_plan
from rimmp_fm.tmp.formulas import condition_groups, task_encoding

coord = st.integers(0, 8)


@st.composite
def worlds(draw):
    obstacles = []
    for i in range(draw(st.integers(0, 3))):
        w, h = draw(st.integers(1, 3)), draw(st.integers(1, 6))
        x, y = draw(st.integers(0, 10 - w)), draw(st.integers(0, 10 - h))
        if x <= 2 and y <= 2:   # keep the start (1, 1) free
            continue
        obstacles.append(f"obstacle b{i} box({x}, {y}, {x + w}, {y + h})")
    gx, gy = draw(coord), draw(coord)
    step = draw(st.integers(2, 6))
    return f"""spec rnd
workspace box(0, 0, 10, 10)
{chr(10).join(obstacles)}
region dest box({gx}, {gy}, {gx + 2}, {gy + 2})
robot Rb controllable {{ radius 0.5  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }}
task t for Rb {{ action move {{ }} }}
problem reach for Rb using t {{
  goal inside(dest)
  horizon 4
  require G (px' - px <= {step} & px - px' <= {step} & py' - py <= {step} & py - py' <= {step})
}}
"""


def _trace(enc, res):
    return [dict(s, **{enc.action_var: enc.actions.index(res.actions[min(k, res.k - 1)]) + 1
                       if res.k else 1}) for k, s in enumerate(res.states)]


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(worlds(), st.sampled_from(["cvc5", "yices"]))
def test_random_worlds(text, other):
    spec = rimmp_fm.load_spec(text)
    res = rimmp_fm.plan(spec)
    again = rimmp_fm.plan(spec, backend=other)
    assert res.status == again.status and res.k == again.k
    if res.status != "sat":
        assert res.status == "unsat" and res.blame
        return
    assert check_plan(spec, res, "reach").ok and check_plan(spec, again, "reach").ok
    enc = task_encoding(spec, spec.tasks[0])
    groups = list(enc.groups) + condition_groups(enc, spec.problems[0])
    for r in (res, again):
        trace = _trace(enc, r)
        assert all(evaluate(f, trace, "finite") for _, f, _ in groups)
        assert all(isinstance(x, F) for p in r.waypoints for x in p)
