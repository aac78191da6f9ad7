"""The trusted core's own query (check/unsat_encode.py) means what production's
does: at every K up to the planner's shortest plan, z3 on the core's clauses
(here, in the test only) answers what ITMP answers."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

from rimmp_fm import load_spec
from rimmp_fm.check.unsat_encode import Unsupported, encode, norm_lower
from rimmp_fm.tmp import plan

sys.path.insert(0, str(Path(__file__).parent))
from unsat_specs import CARRY, CORRIDOR, TEMPORAL  # noqa: E402
from unsat_z3 import z3_status  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def _production(spec, **query) -> list[str]:
    return [str(h.status) for h in plan(spec, **query).horizons]


@pytest.mark.parametrize("text,problem", [(CORRIDOR, "reach"), (CARRY, "p"), (TEMPORAL, "p")])
def test_the_core_query_is_sat_exactly_when_the_planner_finds_a_plan(text, problem):
    spec = load_spec(text)
    answers = _production(spec, problem=problem)
    assert "sat" in answers    # each of these specs has a plan within its horizon
    for k, status in enumerate(answers):
        assert z3_status(encode(spec, k, problem)) == status, f"K = {k}"


def test_the_core_query_of_a_mission_pair_matches_the_planner():
    spec = load_spec(CARRY)
    source = {"loc[o1]": "A", "loc[o2]": "A", "busy": False, "n": 0, "fuel": 9}
    target = {"loc[o1]": "B", "loc[o2]": "A"}
    answers = _production(spec, source=source, target=target, k_max=9)
    assert answers[-1] == "sat"
    for k, status in enumerate(answers):
        assert z3_status(encode(spec, k, None, source, target, task="t")) == status, f"K = {k}"


def test_crowded_is_infeasible_at_every_k_for_the_core_and_the_planner():
    spec = load_spec(ROOT / "specs" / "crowded.rimmp")
    assert set(_production(spec, k_max=5)) == {"unsat"}
    for k in range(6):
        assert z3_status(encode(spec, k, "fill")) == "unsat"


def test_the_query_digest_names_the_spec_k_and_every_constraint():
    spec = load_spec(CORRIDOR)
    d = {k: encode(spec, k, "reach").digest for k in range(4)}
    assert len(set(d.values())) == 4
    assert encode(spec, 3, "reach").digest == d[3]    # deterministic
    other = load_spec(CORRIDOR.replace("goal inside(exit)", "goal true"))
    assert encode(other, 3, "reach").digest != d[3]


def test_an_integer_with_a_large_domain_is_not_encoded():
    spec = load_spec(CORRIDOR.replace("task go for R1 {", "task go for R1 { var big : 0..1000"))
    with pytest.raises(Unsupported, match="no small finite domain"):
        encode(spec, 1, "reach")


def test_the_norm_is_exact_when_rational_and_a_lower_bound_otherwise():
    from fractions import Fraction as F
    assert norm_lower(F(3), F(4)) == 5
    n = norm_lower(F(1), F(1))
    assert n * n < 2 < (n + F(1, 10 ** 13)) ** 2


def _random_world(seed: int) -> str:
    """A seeded world: two or three obstacles (one with slanted facets, whose norms
    are irrational), an exit region and a step bound."""
    import random
    rnd = random.Random(seed)
    lines = ["spec rnd", "workspace box(0, 0, 12, 8)"]
    for i, x in enumerate(rnd.sample([3, 5, 7, 9], rnd.choice([2, 3]))):
        lo, hi = (0, rnd.choice([4, 5, 6])) if i % 2 == 0 else (rnd.choice([2, 3, 4]), 8)
        if i == 0:
            lines.append(f"obstacle o{i} polygon[({x}, {lo}), ({x + 1}, {lo}), "
                         f"({x + 1.5}, {hi}), ({x - 0.5}, {hi})]")
        else:
            lines.append(f"obstacle o{i} box({x}, {lo}, {x + 1}, {hi})")
    step = rnd.choice([3, 4, 5])
    lines += ["region exit box(10.5, 0.5, 11.5, 1.5)",
              "robot R1 controllable {",
              "  radius 0.25  accel -1.0 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0)", "}",
              "task go for R1 { action move { } }",
              "problem reach for R1 using go {", "  goal inside(exit)", "  horizon 9",
              f"  require G (px' - px <= {step} & px - px' <= {step} & py' - py <= {step} "
              f"& py - py' <= {step})", "}"]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_core_query_agrees_with_the_planner_on_seeded_worlds(seed):
    spec = load_spec(_random_world(seed))
    answers = _production(spec, problem="reach")
    for k, status in enumerate(answers):
        assert z3_status(encode(spec, k, "reach")) == status, f"seed {seed}, K = {k}"



@pytest.mark.parametrize("text,problem,query", [
    (CORRIDOR, "reach", {}), (CARRY, "p", {}), (TEMPORAL, "p", {}),
    (CARRY, None, {"source": {"loc[o1]": "A", "loc[o2]": "A", "busy": False, "n": 0,
                              "fuel": 9}, "target": {"loc[o1]": "B"}, "task": "t"})])
def test_an_unrolling_gives_every_k_the_query_a_fresh_encoding_gives(text, problem, query):
    from rimmp_fm.check.unsat_encode import Unrolling, digest
    spec = load_spec(text)
    u = Unrolling(spec, problem, query.get("source"), query.get("target"), query.get("task"))
    for k in [0, 1, 2, 3, 5, 6, 2, 4]:          # in order, a skip, and back again
        a = u.query(k)
        b = encode(spec, k, problem, query.get("source"), query.get("target"), query.get("task"))
        assert (a.nvars, a.clauses, a.atoms, a.groups) == (b.nvars, b.clauses, b.atoms, b.groups)
        assert a.digest == b.digest == digest(b), k


def test_actions_unrolled_at_each_k_mean_what_the_steps_mean():
    """The fallback for actions that are not stepwise (the language allows none: a
    pre or eff is a state formula with one prime at most) answers as the steps do."""
    from rimmp_fm.check.unsat_encode import Unrolling
    spec = load_spec(TEMPORAL)
    steps, whole = Unrolling(spec, "p"), Unrolling(spec, "p")
    assert steps.e.stepwise
    whole.e.stepwise = False
    for k in range(6):
        a, b = steps.query(k), whole.query(k)
        assert a.digest != b.digest or k == 0
        assert z3_status(a) == z3_status(b), k
