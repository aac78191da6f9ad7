"""Ground truth of the spec language, shared by every test in tests/lang.

``BAD`` is one table of malformed specs (pySMT ``examples.py`` /
unified-planning ``up_test_cases`` style): each row is (name, spec text,
expected line, expected column, message substring).  The position is the one
a user should be shown: the offending token, number, vertex or name.
``EXAMPLES`` are the four specs of ``specs/`` with facts their comments state.
"""
from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

REPO = Path(__file__).resolve().parents[2]
SPECS = REPO / "specs"
EXAMPLES = ("relay", "tug", "warehouse", "zigzag")


class Bad(NamedTuple):
    name: str
    text: str
    line: int
    column: int
    message: str


def spec(*lines: str) -> str:
    return "\n".join(lines) + "\n"


# Common first lines (positions below count them: HEAD is lines 1-2, R1 line 3).
HEAD = ("spec t", "workspace box(0, 0, 10, 10)")
R1 = "robot R1 controllable { radius 0.5 accel -1 .. 1 speed 0 .. 1 delay 0.1 start (1, 1) }"
TASK = "task go for R1 {"


def robot(attrs: str) -> str:
    return spec(*HEAD, "robot R1 controllable { " + attrs + " }")


def task(*body: str) -> str:
    """Task 'go' for R1 (line 4) with ``body`` from line 5; then set objs and region W1."""
    return spec(*HEAD, R1, TASK, *body, "}", "set objs = {o1, o2}",
                "region W1 box(5, 5, 6, 6)")


def mission(*body: str) -> str:
    """An abstract mission (line 2) over ``var s : 0..3`` (line 3), ``body`` from line 4."""
    return spec("spec t", "mission {", "  var s : 0..3", *body, "}")


def over_task(*body: str) -> str:
    """Task 'go' (lines 4-6: var s, var b), a mission over it (line 7), ``body`` from line 8."""
    return spec(*HEAD, R1, TASK, "  var s : 0..3  var b : bool", "}",
                "mission for R1 using go {", *body, "}")


def problem(*body: str) -> str:
    """Task 'go' with var s (line 4), problem 'p' (line 5), ``body`` from line 6; region W1."""
    return spec(*HEAD, R1, TASK + " var s : 0..3 }", "problem p for R1 using go {", *body, "}",
                "region W1 box(5, 5, 6, 6)")


_GUARD_OK = "  system { up: s < 3 -> s' = s + 1 }"

BAD: tuple[Bad, ...] = (
    # ---------------------------------------------------------------- syntax
    Bad("syntax_unexpected_token", spec(*HEAD, "obstacle o box(1, 1, 2 2)"), 3, 24,
        "unexpected '2'; expected ','"),
    Bad("syntax_unexpected_character", spec(*HEAD, "obstacle o box(1, 1, 2, 2) $"), 3, 28,
        "unexpected character '$'"),
    Bad("syntax_unexpected_end_of_input", spec(*HEAD, "obstacle"), 3, 9,
        "unexpected end of input; expected a name"),
    Bad("syntax_missing_brace_at_end", spec(*HEAD, "robot R1 controllable {", "  radius 0.5"),
        3, 23, "'{' is never closed"),
    Bad("syntax_missing_brace_before_item",
        spec(*HEAD, R1, "task go for R1 {", "  action a { pre true", "}",
             "problem p for R1 using go { goal true }"), 7, 1,
        "the '{' at line 4, column 16 is not closed"),
    Bad("syntax_missing_spec_header", spec("workspace box(0, 0, 1, 1)"), 1, 1,
        "unexpected 'workspace'; expected 'spec'"),
    Bad("syntax_empty_text", "", 1, 1, "unexpected end of input; expected 'spec'"),
    Bad("syntax_reserved_word_as_name", spec(*HEAD, "region X box(1, 1, 2, 2)"), 3, 8,
        "'X' is a reserved word"),
    Bad("syntax_term_where_formula_expected", task("  var s : 0..3", "  action a { pre s + 1 }"),
        6, 18, "expected a formula"),
    Bad("syntax_division_by_variable",
        task("  var x : real  var y : real", "  action a { pre x / y > 1 }"), 6, 22,
        "can only divide by a constant"),
    # ---------------------------------------------------------------- undefined names
    Bad("undefined_robot", spec(*HEAD, R1, "task go for R2 { }"), 4, 13, "undefined robot 'R2'"),
    Bad("undefined_set", task("  var c : colours"), 5, 11, "undefined set 'colours'"),
    Bad("undefined_region_in_inside", problem("  goal inside(exit)"), 6, 15,
        "undefined region 'exit'"),
    Bad("undefined_task", spec(*HEAD, R1, "problem p for R1 using carry { goal true }"), 4, 24,
        "undefined task 'carry'"),
    Bad("undefined_variable", task("  var busy : bool", "  action a { pre !bsy }"), 6, 19,
        "undefined variable 'bsy' (did you mean 'busy'?)"),
    Bad("undefined_index", task("  var loc[o in objs] : bool", "  action a { pre loc[p] }"),
        6, 22, "undefined index 'p' of 'loc'"),
    Bad("undefined_set_in_quantifier", task("  var b : bool", "  action a { pre all x in xs: b }"),
        6, 27, "undefined set 'xs'"),
    Bad("undefined_mission_robot", mission(_GUARD_OK, "  environment R7 { e: true -> true }",
                                          "  guarantee true"), 5, 15, "undefined robot 'R7'"),
    # ---------------------------------------------------------------- duplicate names
    Bad("duplicate_obstacle_region_name",
        spec(*HEAD, "obstacle o box(1, 1, 2, 2)", "region o box(3, 3, 4, 4)"), 4, 8,
        "duplicate name 'o': it is already an obstacle"),
    Bad("duplicate_set_element", spec("spec t", "set objs = {o1, o2, o1}"), 2, 21,
        "duplicate element 'o1' in set 'objs'"),
    Bad("duplicate_variable", task("  var s : 0..3", "  var s : bool"), 6, 7,
        "duplicate variable 's'"),
    Bad("duplicate_action", task("  action a { }", "  action a { }"), 6, 10,
        "duplicate action 'a'"),
    Bad("duplicate_parameter", task("  action a(o in objs, o in objs) { }"), 5, 23,
        "duplicate parameter 'o'"),
    Bad("duplicate_command", mission("  system { up: true -> true  up: true -> true }",
                                     "  guarantee true"), 4, 30, "duplicate command 'up'"),
    Bad("duplicate_robot", spec(*HEAD, R1, "robot R1 environment"), 4, 7, "duplicate robot 'R1'"),
    Bad("duplicate_robot_attribute", robot("radius 0.5 radius 0.4"), 3, 36,
        "'radius' given twice"),
    Bad("two_workspaces", spec(*HEAD, "workspace box(0, 0, 5, 5)"), 3, 1,
        "a spec has one workspace"),
    # ---------------------------------------------------------------- wrong kind of name
    Bad("set_where_region_expected", problem("  goal inside(objs)").replace(
        "region W1", "set objs = {o1}\nregion W1"), 6, 15, "'objs' is a set, not a region"),
    Bad("region_where_set_expected", task("  var c : W1"), 5, 11, "'W1' is a region, not a set"),
    Bad("region_as_parameter_domain", task("  action a(w in W1) { }"), 5, 17,
        "'W1' is a region, not a set"),
    Bad("robot_where_task_expected", spec(*HEAD, R1, "problem p for R1 using R1 { goal true }"),
        4, 24, "'R1' is a robot, not a task"),
    Bad("controllable_robot_as_environment", over_task("  environment R1 { e: true -> true }",
                                                       "  guarantee true"), 8, 15,
        "'R1' is controllable, not an environment robot"),
    Bad("region_used_as_value", task("  var c : objs", "  action a { pre c = W1 }"), 6, 22,
        "'W1' is a region, not a variable or a value"),
    # ---------------------------------------------------------------- shapes
    Bad("polygon_not_convex",
        spec("spec t", "workspace polygon[(0, 0), (10, 0), (5, 2), (10, 10), (0, 10)]"), 2, 36,
        "reflex vertex (the polygon is not convex)"),
    Bad("polygon_self_intersecting_bow_tie",
        spec("spec t", "workspace polygon[(0, 0), (10, 10), (10, 0), (0, 10)]"), 2, 37,
        "self-intersecting"),
    Bad("polygon_all_collinear", spec("spec t", "workspace polygon[(0, 0), (5, 5), (10, 10)]"),
        2, 11, "collinear (zero area)"),
    Bad("polygon_redundant_collinear_vertex",
        spec("spec t", "workspace polygon[(0, 0), (5, 0), (10, 0), (10, 10)]"), 2, 27,
        "vertex 1 (5, 0) is collinear with its neighbours"),
    Bad("polygon_repeated_vertex",
        spec("spec t", "workspace polygon[(0, 0), (10, 0), (10, 0), (0, 10)]"), 2, 36,
        "repeats vertex 1"),
    Bad("polygon_too_few_vertices", spec("spec t", "workspace polygon[(0, 0), (10, 0)]"), 2, 11,
        "needs at least 3 vertices"),
    Bad("box_x1_not_above_x0", spec("spec t", "workspace box(0, 0, 0, 10)"), 2, 21,
        "x1 (0) must be greater than x0 (0)"),
    Bad("box_y1_below_y0", spec("spec t", "workspace box(0, 5, 10, 2.5)"), 2, 25,
        "y1 (2.5) must be greater than y0 (5)"),
    Bad("obstacle_outside_workspace", spec(*HEAD, "obstacle o box(8, 8, 11, 9)"), 3, 22,
        "obstacle 'o' is not inside the workspace: its corner (11, 8) is outside"),
    Bad("region_outside_workspace",
        spec(*HEAD, "region r polygon[(1, 1), (2, 1), (2, -0.5)]"), 3, 34,
        "region 'r' is not inside the workspace: its corner (2, -0.5) is outside"),
    Bad("obstacle_without_workspace", spec("spec t", "obstacle o box(1, 1, 2, 2)"), 2, 10,
        "no workspace"),
    Bad("task_without_workspace",
        spec("spec t", "robot R1 controllable { radius 0.5 accel -1 .. 1 speed 0 .. 1 "
             "delay 0.1 start (1, 1) }", "task go for R1 { }"), 3, 6, "needs a workspace"),
    # ---------------------------------------------------------------- robots
    Bad("start_inside_c_obstacle",  # 0.1 left of the obstacle's edge x = 4, radius 0.3
        spec(*HEAD, "obstacle o box(4, 4, 6, 6)", "robot R1 controllable { radius 0.3 "
             "accel -1 .. 1 speed 0 .. 1 delay 0.1 start (3.9, 5) }"), 4, 80,
        "inside obstacle 'o' grown by its radius 0.3"),
    Bad("start_outside_workspace", robot("radius 0.5 accel -1 .. 1 speed 0 .. 1 delay 0.1 "
                                         "start (11, 5)"), 3, 80, "outside the workspace"),
    Bad("start_within_radius_of_boundary",
        robot("radius 0.5 accel -1 .. 1 speed 0 .. 1 delay 0.1 start (5, 9.6)"), 3, 80,
        "closer than its radius 0.5 to the workspace boundary"),
    Bad("environment_robot_start_outside_workspace",
        spec(*HEAD, "robot R2 environment { start (10.5, 1) }"), 3, 31,
        "robot 'R2' starts at (10.5, 1), outside the workspace"),
    Bad("accel_lower_bound_not_negative",
        robot("radius 0.5 accel 0 .. 1 speed 0 .. 1 delay 0.1 start (1, 1)"), 3, 42,
        "accel lower bound must be negative"),
    Bad("delay_not_positive",
        robot("radius 0.5 accel -1 .. 1 speed 0 .. 1 delay 0 start (1, 1)"), 3, 69,
        "delay must be positive (found 0)"),
    Bad("radius_not_positive",
        robot("radius -0.5 accel -1 .. 1 speed 0 .. 1 delay 0.1 start (1, 1)"), 3, 32,
        "radius must be positive (found -0.5)"),
    Bad("speed_lower_bound_negative",
        robot("radius 0.5 accel -1 .. 1 speed -0.5 .. 1 delay 0.1 start (1, 1)"), 3, 56,
        "speed lower bound must be >= 0"),
    Bad("controllable_robot_without_start",
        robot("radius 0.5 accel -1 .. 1 speed 0 .. 1 delay 0.1"), 3, 7,
        "controllable robot 'R1' needs 'start'"),
    # ---------------------------------------------------------------- types
    Bad("arithmetic_on_bool", task("  var b : bool", "  action a { pre b + 1 > 0 }"), 6, 18,
        "arithmetic on boolean variable 'b'"),
    Bad("enum_compared_with_number", task("  var c : objs", "  action a { pre c = 1 }"), 6, 22,
        "cannot compare an enumeration value with a number"),
    Bad("enum_ordered_with_less_than", task("  var c : objs", "  action a { pre c < o2 }"),
        6, 20, "can only be compared with = or !="),
    Bad("int_value_outside_domain", task("  var s : 0..3", "  action a { pre s = 7 }"), 6, 22,
        "value 7 is outside the domain 0..3 of 's'"),
    Bad("enum_constant_not_in_domain",
        task("  var c : objs", "  action a { pre c = away }").replace(
            "set objs = {o1, o2}", "set objs = {o1, o2}\nset spots = {away}"), 6, 22,
        "value 'away' is not in the domain of 'c'"),
    Bad("non_linear_product", task("  var x : real  var y : real", "  action a { pre x * y > 1 }"),
        6, 20, "non-linear term"),
    Bad("bool_var_compared", task("  var b : bool  var s : 0..3", "  action a { pre s }"), 6, 18,
        "'s' is of type 0..3, not a boolean"),
    # ---------------------------------------------------------------- primes and temporal operators
    Bad("prime_in_precondition", task("  var s : 0..3", "  action a { pre s' = 1 }"), 6, 18,
        "primed variable s' is not allowed in a precondition"),
    Bad("prime_in_guard", mission("  system { up: s' = 1 -> true }", "  guarantee true"), 4, 16,
        "primed variable s' is not allowed in a guard"),
    Bad("prime_in_goal", problem("  goal s' = 1"), 6, 8,
        "primed variable s' is not allowed in the goal"),
    Bad("prime_in_init", problem("  init s' = 1  goal true"), 6, 8,
        "primed variable s' is not allowed in the init"),
    Bad("prime_in_guarantee", mission(_GUARD_OK, "  guarantee G s' = 3"), 5, 15,
        "primed variable s' is not allowed in the guarantee"),
    Bad("temporal_in_precondition", task("  var s : 0..3", "  action a { pre F s = 1 }"), 6, 18,
        "temporal operators are not allowed in a precondition"),
    Bad("temporal_in_effect", task("  var b : bool", "  action a { eff X b }"), 6, 18,
        "temporal operators are not allowed in an effect"),
    Bad("temporal_until_in_guard", mission("  system { up: s = 0 U s = 1 -> true }",
                                           "  guarantee true"), 4, 22,
        "temporal operators are not allowed in a guard"),
    Bad("stay_in_precondition", task("  action a { pre stay }"), 5, 18,
        "'stay' is not allowed in a precondition"),
    Bad("inside_in_guarantee", over_task("  guarantee G F inside(W1)"), 8, 24,
        "inside(W1) needs a robot position"),
    # ---------------------------------------------------------------- missions and problems
    Bad("environment_command_unknown_variable",
        mission(_GUARD_OK, "  environment { e: true -> t' = 0 }", "  guarantee true"), 5, 28,
        "undefined variable 't'"),
    Bad("system_command_unknown_variable",
        mission("  system { up: true -> u' = 1 }", "  guarantee true"), 4, 24,
        "undefined variable 'u'"),
    Bad("mission_without_guarantee", mission(_GUARD_OK), 2, 1, "the mission has no guarantee"),
    Bad("mission_without_task_or_system", mission("  guarantee true"), 2, 1,
        "needs a system block"),
    Bad("system_block_over_task", over_task("  system { a: true -> true }", "  guarantee true"),
        8, 3, "a mission over a task has no system block"),
    Bad("task_for_environment_robot", spec(*HEAD, "robot R2 environment", "task go for R2 { }"),
        4, 13, "task for environment robot 'R2'"),
    Bad("problem_without_goal", problem("  horizon 5"), 5, 9, "problem 'p' has no goal"),
    Bad("horizon_not_an_integer", problem("  goal true  horizon 2.5"), 6, 22,
        "horizon must be a non-negative integer (found 2.5)"),
    Bad("horizon_not_a_number", problem("  goal true  horizon K"), 6, 22,
        "unexpected 'K'; expected a number"),
    Bad("empty_int_range", task("  var s : 3..1"), 5, 11, "empty integer range 3..1"),
    Bad("horizon_in_abstract_mission", mission(_GUARD_OK, "  horizon 3", "  guarantee true"),
        5, 3, "horizon is for missions over a task"),
    Bad("two_missions", mission(_GUARD_OK, "  guarantee true") + "mission { }\n", 7, 1,
        "at most one mission"),
    Bad("parameter_named_like_variable", task("  var b : bool", "  action a(b in objs) { }"), 6, 12,
        "parameter 'b' has the name of a variable"),
    Bad("inside_of_parameter_that_is_not_a_region",
        task("  action a(o in objs) { pre inside(o) }"), 5, 36,
        "'o' takes the value 'o1', which is not a region"),
    Bad("array_without_index", task("  var loc[o in objs] : bool", "  action a { pre loc }"), 6, 18,
        "'loc' is an array variable; index it"),
    Bad("effect_looks_two_steps_ahead", task("  var s : 0..3", "  action a { eff s'' = 1 }"),
        6, 18, "s'' looks 2 steps ahead"),
    Bad("command_effect_looks_two_steps_ahead",
        mission("  system { up: true -> s'' = 1 }", "  guarantee true"), 4, 24,
        "one prime at most"),
    Bad("bool_compared_with_true", task("  var b : bool", "  action a { pre b = true }"), 6, 22,
        "cannot compare with true"),
    Bad("bool_compared_with_number", task("  var b : bool", "  action a { pre b = 1 }"), 6, 18,
        "'b' is a boolean and cannot be compared; write b or !b"),
    Bad("quantified_name_is_a_variable",
        task("  var b : bool  var loc[o in objs] : bool",
             "  action a { pre all b in objs: loc[b] }"),
        6, 22, "the quantified name 'b' is already a variable"),
    Bad("two_environment_robots",
        spec(*HEAD, R1, TASK + " var s : 0..3 }", "robot R2 environment", "robot R3 environment",
             "mission for R1 using go {", "  environment R2 { e: true -> true }",
             "  environment R3 { f: true -> true }", "  guarantee true", "}"), 9, 15,
        "the environment is already robot 'R2'"),
    Bad("duplicate_command_across_environment_blocks",
        mission(_GUARD_OK, "  environment { e: true -> true }",
                "  environment { e: s = 0 -> true }", "  guarantee true"), 6, 17,
        "duplicate command 'e' (already declared at line 5)"),
    Bad("formula_nested_too_deeply",
        task("  var b : bool", "  action a { pre " + "!" * 300 + "b }"),
        6, 218, "formula nested too deeply"),
)

#: facts the examples' comments state
WAREHOUSE_SCHEMAS = {"move": 1, "pick": 4, "drop": 4}
