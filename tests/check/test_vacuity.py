"""Vacuity is one rule, in the core (check/vacuity.py), used by parse, synth, the
pipeline and the audit: an init with no state and an assume that no environment run
satisfies are spec errors (FILE:LINE:COL, exit 2), never "realizable"; an environment
with no move from any initial state is a warning."""
from __future__ import annotations

from pathlib import Path

import pytest

from rimmp_fm import SpecError, load_spec
from rimmp_fm.check.vacuity import findings, refuse
from rimmp_fm.cli.main import main

SPECS = Path(__file__).resolve().parents[2] / "specs"


def _mission(*, init="s = 0", env="reset: s = 3 -> s' = 0\n    idle: true -> true",
             assume=None, guarantee="G F s = 3") -> str:
    return "\n".join([
        "spec v", "mission {", "  var s : 0..3", f"  init {init}",
        "  system {", "    climb: s < 3 -> s' = s + 1", "    rest: true -> true", "  }",
        "  environment {", f"    {env}", "  }",
        *([f"  assume {assume}"] if assume else []),
        f"  guarantee {guarantee}", "}", ""])


EMPTY_INIT = _mission(init="s = 0 & s = 1")
EMPTY_ASSUME = _mission(assume="G F s = 3 & G s = 0", guarantee="G false")
STUCK = _mission(env="never: false -> true")


def _line(text: str, start: str) -> int:
    return next(i for i, ln in enumerate(text.split("\n"), 1) if ln.strip().startswith(start))


def _kinds(text: str) -> list[tuple[str, str, int]]:
    return [(f.kind, f.severity, f.pos.line) for f in findings(load_spec(text).mission)]


def test_an_init_with_no_state_is_an_error_at_the_init():
    assert _kinds(EMPTY_INIT) == [("init", "error", 4)]


def test_an_assume_no_environment_run_satisfies_is_an_error_at_the_assume():
    assert _kinds(EMPTY_ASSUME) == [("assume", "error", _line(EMPTY_ASSUME, "assume"))]


def test_an_environment_with_no_move_is_a_warning():
    assert _kinds(STUCK) == [("environment", "warning", 2)]


def test_an_assume_the_system_may_break_is_not_vacuous():
    # only the system reaches s = 3; the environment alone can keep G s != 3: satisfiable
    assert _kinds(_mission(assume="G s != 3", guarantee="G false")) == []


def test_an_assume_the_environment_cannot_keep_is_vacuous():
    # the environment always resets to 0 from 3 and idles otherwise, so after the
    # system's any-move the state is arbitrary: but "G (s = 1 & s = 2)" has no state
    text = _mission(assume="G (s = 1 & s = 2)", guarantee="G false")
    assert _kinds(text) == [("assume", "error", _line(text, "assume"))]


def test_the_environment_moves_are_part_of_the_emptiness_check():
    # from s = 0 the environment's only move keeps s = 0, then the system may move
    # anywhere; "s = 0 & X s = 1" needs the environment to move 0 -> 1: impossible
    text = _mission(env="keep: true -> s' = s", assume="s = 0 & X s = 1", guarantee="G false")
    assert _kinds(text) == [("assume", "error", _line(text, "assume"))]
    # ... while after the system's move anything goes: X X s = 1 is satisfiable
    text = _mission(env="keep: true -> s' = s", assume="s = 0 & X X s = 1", guarantee="G false")
    assert _kinds(text) == []


@pytest.mark.parametrize("name", ["relay", "tug", "warehouse"])
def test_the_shipped_missions_are_not_vacuous(name):
    assert findings(load_spec(SPECS / f"{name}.rimmp").mission) == []


def test_refuse_raises_the_error_and_returns_the_warnings():
    with pytest.raises(SpecError, match="no mission state satisfies init"):
        refuse(load_spec(EMPTY_INIT).mission)
    assert [f.kind for f in refuse(load_spec(STUCK).mission)] == ["environment"]


@pytest.mark.parametrize("command", ["parse", "synth"])
@pytest.mark.parametrize("text,line,col,message", [
    (EMPTY_INIT, 4, 8, "no mission state satisfies init"),
    (EMPTY_ASSUME, _line(EMPTY_ASSUME, "assume"), 10,
     "no run of the environment satisfies the assume"),
])
def test_parse_and_synth_refuse_a_vacuous_mission(tmp_path, capsys, command, text, line, col,
                                                  message):
    path = tmp_path / "v.rimmp"
    path.write_text(text, encoding="utf-8")
    assert main([command, str(path), "--jobs", "1"] if command == "synth"
                else [command, str(path)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith(f"{path}:{line}:{col}: error: {message}")
    assert "Traceback" not in captured.err


def test_the_pipeline_refuses_a_vacuous_mission_before_any_work(tmp_path, capsys):
    path = tmp_path / "v.rimmp"
    path.write_text(EMPTY_ASSUME, encoding="utf-8")
    out = tmp_path / "bundle"
    assert main(["check", str(path), "--out", str(out), "--quiet"]) == 2
    assert not out.exists()
    assert "no run of the environment satisfies the assume" in capsys.readouterr().err


def test_parse_warns_about_a_stuck_environment(tmp_path, capsys):
    path = tmp_path / "v.rimmp"
    path.write_text(STUCK, encoding="utf-8")
    assert main(["parse", str(path)]) == 0
    assert f"{path}:2:1: warning: the environment has no move from any initial state" in \
        capsys.readouterr().err


def test_the_arena_refuses_an_empty_init_by_the_cores_rule():
    from rimmp_fm import synthesize
    with pytest.raises(SpecError, match="no mission state satisfies init") as info:
        synthesize(load_spec(EMPTY_INIT), jobs=1)
    assert info.value.line == 4


def test_a_state_space_beyond_the_work_bound_is_left_undecided_before_enumeration():
    import time
    # 2^17 states (within the bound), but the environment primes every variable: 2^17
    # moves per state are counted, not enumerated
    decls = "\n".join(f"  var b{i} : bool" for i in range(17))
    primes = " & ".join(f"(b{i}' | !b{i}')" for i in range(17))
    text = (f"spec big\nmission {{\n{decls}\n  init !b0\n  system {{\n    go: true -> true\n"
            f"  }}\n  environment {{\n    any: true -> {primes}\n  }}\n"
            "  assume G false\n  guarantee G b0\n}\n")
    t0 = time.process_time()
    assert _unchecked(findings(load_spec(text).mission))
    assert time.process_time() - t0 < 5


def _unchecked(found) -> bool:
    """``found`` is exactly the note that the vacuity was not checked (over the limit)."""
    return [(f.kind, f.severity) for f in found] == [("unchecked", "note")] and \
        found[0].message.startswith("vacuity not checked (over the limit)")


def test_a_vacuity_check_over_the_limit_says_not_checked_never_no_vacuity():
    # an empty assume (a real vacuity) beyond each of the three bounds: never [] ("none")
    text = EMPTY_ASSUME
    assert _kinds(text) == [("assume", "error", _line(text, "assume"))]
    mission = load_spec(text).mission
    said = set()
    for work in (3, 4, 5):       # the states (4), the initial moves (5), every state's (20)
        found = findings(mission, max_work=work)
        assert _unchecked(found), work
        said.add(found[0].message)
    assert len(said) == 3        # each bound says which count was over it
    assert _unchecked(refuse(mission, max_work=3))      # not raised: nothing was decided


def test_parse_says_a_mission_too_large_to_check_was_not_checked(tmp_path, capsys):
    decls = "\n".join(f"  var b{i} : bool" for i in range(19))     # 2^19 > 200,000 states
    text = (f"spec big\nmission {{\n{decls}\n  init !b0\n  system {{\n    go: true -> true\n"
            "  }\n  environment {\n    idle: true -> true\n  }\n  guarantee G F b0\n}\n")
    path = tmp_path / "big.rimmp"
    path.write_text(text, encoding="utf-8")
    assert main(["parse", str(path)]) == 0
    assert f"{path}:2:1: note: vacuity not checked (over the limit)" in capsys.readouterr().err
