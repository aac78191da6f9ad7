"""The four examples parse unchanged and mean what their comments say."""
from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction as F
from pathlib import Path

import pytest

from rimmp_fm import load_spec
from rimmp_fm.cli.main import main
from rimmp_fm.cli.summary import summary, summary_lines
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.types import BOOL, EnumType, IntType
from lang_cases import EXAMPLES, SPECS, WAREHOUSE_SCHEMAS

CLI = Path(sys.executable).with_name("rimmp-check")


def _load(name):
    return load_spec(SPECS / f"{name}.rimmp")


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_loads_without_warnings(name):
    spec = _load(name)
    assert spec.name == name
    assert spec.warnings == ()
    assert spec.file == str(SPECS / f"{name}.rimmp")


#: the four examples are the spec language's reference texts, which the grammar must
#: accept unchanged: pinned by their sha256, so an edit that makes them parse is seen
REFERENCE_SHA256 = {
    "relay": "a0034ef0c43c20a0b3b33e66aa5210b9fad132dfc4dce925ecd41cfb6e6369a8",
    "tug": "a5c045cc472af3fc4dff19c158f60ebccdfd420ccda193639ecc826bc764a1d1",
    "warehouse": "1e6138bd53a412807fc0cbb6f429fb3ed5aaf35eb81d2ce4b85a4ff313ced017",
    "zigzag": "cf1a7fb2f5bed4dcd06fdc253443b93d334ee08d1e1ba79e13961587eab853e5",
}


@pytest.mark.parametrize("name", EXAMPLES)
def test_the_examples_are_the_unchanged_reference_texts(name):
    import hashlib
    assert hashlib.sha256((SPECS / f"{name}.rimmp").read_bytes()).hexdigest() == \
        REFERENCE_SHA256[name]


# ------------------------------------------------------------------ warehouse
def test_warehouse_grounds_pick_and_drop_into_four_actions_each():
    spec = _load("warehouse")
    carry = spec.task("carry")
    assert carry.schema_counts() == WAREHOUSE_SCHEMAS
    names = {a.name for a in carry.actions}
    assert {"move", "pick(o1,W1)", "pick(o2,W2)", "drop(o1,W3)", "drop(o2,W4)"} <= names
    assert len(carry.actions) == 9


def test_warehouse_variables_and_mission():
    spec = _load("warehouse")
    places = ("away", "W1", "W2", "W3", "W4", "held")
    assert spec.task("carry").var_types() == {
        "loc[o1]": EnumType("places", places), "loc[o2]": EnumType("places", places),
        "busy": BOOL}
    m = spec.mission
    assert (m.robot, m.task, m.horizon, m.system) == ("R1", "carry", 12, None)
    assert m.valuation_count() == 72  # 6 * 6 * 2
    assert len(m.environment) == 9  # place 4 + ship 4 + idle
    assert m.environment_robot == "R2"
    assert {c.name for c in m.environment} >= {"place(o1,W1)", "ship(o2,W4)", "idle"}


def test_warehouse_pick_is_grounded_with_the_parameters_bound():
    pick = next(a for a in _load("warehouse").task("carry").actions if a.name == "pick(o2,W1)")
    atoms = list(A.walk(pick.pre))
    assert A.Inside("W1") in atoms
    assert A.Cmp("=", A.Var("loc[o2]"), A.Sym("W1")) in atoms
    assert A.Stay() in list(A.walk(pick.eff)) and not pick.is_motion


def test_warehouse_geometry_and_robots_are_exact():
    spec = _load("warehouse")
    assert [o.name for o in spec.obstacles] == ["rack_a", "rack_b", "dock"]
    assert [r.name for r in spec.regions] == ["R1H", "R2H", "W1", "W2", "W3", "W4"]
    r1 = spec.robot("R1")
    assert r1.radius == F(3, 10) and r1.accel == (F(-1), F(1, 2)) and r1.speed == (0, F(3, 4))
    assert (r1.braking, r1.max_accel, r1.turn, r1.delay) == (1, F(1, 2), F(3, 2), F(1, 10))
    assert r1.start == (F(3, 2), F(43, 4), 0)
    assert not spec.robot("R2").controllable and spec.robot("R3").radius == F(3, 10)
    assert spec.moving_obstacle_speed == F(4, 5)
    assert spec.sets == {"objects": ("o1", "o2"),
                         "places": ("away", "W1", "W2", "W3", "W4", "held")}


# ------------------------------------------------------------------ relay, tug, zigzag
@pytest.mark.parametrize("name, env", [("relay", {"reset", "idle"}), ("tug", {"pull", "idle"})])
def test_abstract_games_have_four_states(name, env):
    m = _load(name).mission
    assert m.task is None and m.var_types() == {"s": IntType(0, 3)}
    assert m.valuation_count() == 4
    assert {c.name for c in m.system} == {"climb", "rest"}
    assert {c.name for c in m.environment} == env
    assert m.init.formula == A.Cmp("=", A.Var("s"), A.Num(F(0)))


def test_relay_guarantee_is_g_f_s_equals_3():
    g = _load("relay").mission.guarantee.formula
    assert g == A.Always(A.Eventually(A.Cmp("=", A.Var("s"), A.Num(F(3)))))


def test_zigzag_problem():
    spec = _load("zigzag")
    p = spec.problem("reach")
    assert (p.robot, p.task, p.horizon) == ("R1", "go", 20)
    assert p.goal.formula == A.Inside("exit")
    assert len(p.require) == 1 and A.is_temporal(p.require[0].formula)
    assert [o.name for o in spec.obstacles] == ["w1", "w2", "w3", "w4"]
    assert spec.mission is None and spec.task("go").schema_counts() == {"move": 1}


# ------------------------------------------------------------------ summaries and the CLI
def test_summaries_state_the_facts():
    w = summary(_load("warehouse"))
    assert w["tasks"][0]["schemas"] == WAREHOUSE_SCHEMAS and w["tasks"][0]["actions"] == 9
    assert w["mission"]["states"] == 72 and w["mission"]["environment_moves"] == 9
    assert w["mission"]["system_moves"] == "computed"
    z = summary(_load("zigzag"))
    assert z["problems"] == [{"name": "reach", "robot": "R1", "task": "go", "horizon": 20,
                              "goal": "inside(exit)", "require": 1}]
    r = summary(_load("relay"))
    assert r["mission"]["states"] == 4 and r["mission"]["system_moves"] == 2
    assert r["mission"]["guarantee"] == "G F s = 3"
    text = "\n".join(summary_lines(w))
    assert "9 grounded actions (move 1, pick 4, drop 4)" in text and "72 states" in text


@pytest.mark.parametrize("name", EXAMPLES)
def test_parse_json_matches_the_summary(name, capsys):
    path = str(SPECS / f"{name}.rimmp")
    assert main(["parse", path, "--json"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    assert json.loads(out) == json.loads(json.dumps(summary(load_spec(path))))


def test_installed_cli_prints_the_json_summary():
    path = SPECS / "warehouse.rimmp"
    r = subprocess.run([str(CLI), "parse", str(path), "--json"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["spec"] == "warehouse" and data["mission"]["states"] == 72
    assert data["tasks"][0]["schemas"] == WAREHOUSE_SCHEMAS
    assert data["robots"][0] == {"name": "R1", "controllable": True, "radius": "0.3",
                                 "start": ["1.5", "10.75", "0"]}


def test_parse_prints_a_text_summary(capsys):
    assert main(["parse", str(SPECS / "zigzag.rimmp")]) == 0
    out = capsys.readouterr().out
    assert "problem reach for R1 using go: horizon 20, goal inside(exit), 1 require" in out


def test_a_mission_without_environment_moves_is_warned_about():
    from rimmp_fm.check.vacuity import findings  # the core's rule (check/vacuity.py)
    spec = load_spec("spec e\nmission {\n  var s : 0..1\n  system { a: true -> true }\n"
                              "  guarantee false\n}\n")
    assert [(f.kind, f.severity, f.pos.line) for f in findings(spec.mission)] == \
        [("environment", "warning", 2)]
